// rpd._core, second half: worlds and scenarios, the planning language's conditions and plans, the
// dialog (questions, answers, the Oracle interface a Python class can implement), the registered
// oracles, the induction, execution in worlds and experiments.

#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/error.h"
#include "framework/core/provenance.h"
#include "framework/core/safe_path.h"
#include "framework/demo/generate.h"
#include "framework/dialog/oracle.h"
#include "framework/dialog/question.h"
#include "framework/dialog/review.h"
#include "framework/dialog/session.h"
#include "framework/dialog/transcript.h"
#include "framework/execution/execution.h"
#include "framework/experiment/experiment_config.h"
#include "framework/experiment/pipeline.h"
#include "framework/experiment/runner.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/condition.h"
#include "framework/language/text_format.h"
#include "framework/robot/library_versions.h"
#include "framework/world/scenario.h"
#include "framework/world/world.h"
#include "framework/world/world_file.h"
#include "oracles/registry.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rpd::python {
namespace {

// An Oracle implemented in Python: each Answer overload calls the method of its question type
// (segmentation, intention, criterion, loop; place is optional).
class PyOracle : public dialog::Oracle {
 public:
  std::string name() const override { PYBIND11_OVERRIDE_PURE(std::string, dialog::Oracle, name); }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override {
    PYBIND11_OVERRIDE_PURE_NAME(dialog::SegmentationAnswer, dialog::Oracle, "segmentation", Answer,
                                q);
  }
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override {
    PYBIND11_OVERRIDE_PURE_NAME(dialog::IntentionAnswer, dialog::Oracle, "intention", Answer, q);
  }
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override {
    PYBIND11_OVERRIDE_PURE_NAME(dialog::CriterionAnswer, dialog::Oracle, "criterion", Answer, q);
  }
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override {
    PYBIND11_OVERRIDE_PURE_NAME(dialog::LoopAnswer, dialog::Oracle, "loop", Answer, q);
  }
  // optional in Python: without place(q) the proposal (the demonstrated point)
  dialog::PlaceAnswer Answer(const dialog::PlaceQuestion& q) override {
    PYBIND11_OVERRIDE_NAME(dialog::PlaceAnswer, dialog::Oracle, "place", Answer, q);
  }
};

// What induce() returns: the result, the scenario it was induced in and the dialog's transcript.
struct Induction {
  induction::InductionResult result;
  world::Scenario scenario;
  dialog::Transcript transcript;
};

const induction::InducedPlan& PlanOf(const Induction& i) {
  if (!i.result.ok) {
    throw DataError("Induction: no plan was induced: " + i.result.reason);
  }
  return i.result.plan;
}

world::Scenario LoadScenarioByName(const std::string& name_or_path) {
  return world::LoadScenario(demo::ResolveScenarioPath(name_or_path));
}

execution::ExecutionOptions MakeOptions(bool simulate, const std::string& select,
                                        const std::string& instantiate, std::uint64_t seed,
                                        const std::string& key, const std::string& robot) {
  execution::ExecutionOptions o;
  o.selection = execution::ParseSelectionPolicy(select);
  o.instantiation = execution::ParseInstantiationPolicy(instantiate);
  o.simulate = simulate;
  o.seed = seed;
  o.key = key;
  o.robot = robot.empty() ? nullptr : &CachedRobot(robot);
  if (simulate && o.robot == nullptr) {
    throw ConfigError("execute: simulate=True needs a robot (robot='' given)");
  }
  return o;
}

template <class T>
std::string Str(const T& value);
template <>
std::string Str(const language::Term& t) {
  return language::FormatTerm(t);
}
template <>
std::string Str(const language::Literal& l) {
  return language::FormatLiteral(l);
}

// an edit kind by its name; ConfigError naming the expected ones otherwise
dialog::EditKind ParseEditKindOrThrow(const std::string& name) {
  std::vector<std::string> names;
  for (int k = 0; k < dialog::kEditKinds; ++k) {
    const auto kind = static_cast<dialog::EditKind>(k);
    if (dialog::EditKindName(kind) == name) return kind;
    names.emplace_back(dialog::EditKindName(kind));
  }
  throw ConfigError(fmt::format("SegmentationEdit.kind: expected one of [{}]; got '{}'",
                                fmt::join(names, ", "), name));
}

trace::BoKind ParseBoKindOrThrow(const std::string& name, const std::string& what) {
  if (auto k = trace::ParseBoKind(name)) return *k;
  throw ConfigError(fmt::format("{}: expected a BO kind; got '{}'", what, name));
}

}  // namespace

void BindPipeline(py::module_& m) {
  // ---- worlds, scenarios, conditions, plans
  py::class_<world::World>(m, "World", "A world model (objects, containers, compartments).")
      .def_property_readonly(
          "objects",
          [](const world::World& w) {
            std::vector<std::string> names;
            for (const auto& o : w.objects()) names.push_back(o.name);
            return names;
          },
          "The object names, in file order.")
      .def("to_yaml", &world::SaveWorldString, "The world file's text.")
      .def("save", &world::SaveWorldFile, py::arg("path"), "Writes a world file atomically.");
  m.def("load_world", &world::LoadWorldFile, py::arg("path"), "Reads a world file (strict).");

  py::class_<world::Scenario>(m, "Scenario",
                              "A scenario: the initial world, the demonstration script and the "
                              "true intention.")
      .def_property_readonly("name", &world::Scenario::name)
      .def_readonly("world", &world::Scenario::world, "The initial world.")
      .def("enabling_objects", &world::Scenario::EnablingObjects);
  m.def("load_scenario", &LoadScenarioByName, py::arg("name_or_path"),
        "A scenario by file or by name (datasets/scenarios/NAME.yaml under data_root()).");

  py::class_<language::Term>(m, "Term", "A term of the planning language.")
      .def("__str__", &Str<language::Term>)
      .def("__repr__", [](const language::Term& t) { return "<Term " + Str(t) + ">"; })
      .def(py::self == py::self);
  py::class_<language::Literal>(m, "Literal", "A literal: an atom, maybe negated.")
      .def_property_readonly("predicate",
                             [](const language::Literal& l) { return l.atom.predicate; })
      .def_property_readonly("args", [](const language::Literal& l) { return l.atom.args; })
      .def_readonly("negated", &language::Literal::negated)
      .def("__str__", &Str<language::Literal>)
      .def("__repr__", [](const language::Literal& l) { return "<Literal " + Str(l) + ">"; })
      .def(py::self == py::self);
  py::class_<language::Condition>(m, "Condition",
                                  "A condition in disjunctive normal form; == compares as sets "
                                  "(terms with the language's tolerance).")
      .def_property_readonly("disjuncts", &language::Condition::disjuncts)
      .def("__len__", &language::Condition::size)
      .def("__str__", &language::FormatCondition)
      .def("__repr__",
           [](const language::Condition& c) {
             return "<Condition " + language::FormatCondition(c) + ">";
           })
      .def("multiline", &language::FormatConditionMultiline, py::arg("indent") = "",
           "One disjunct per line, 'v ' before each but the first.")
      .def(py::self == py::self);
  m.def(
      "parse_condition",
      [](const std::string& text, const std::string& file) {
        return language::ParseCondition(text, file);
      },
      py::arg("text"), py::arg("file_name") = "<text>",
      "A condition in the text format (ParseError 'FILE:LINE:COL: ...').");
  py::class_<language::Operator>(m, "Plan", "One plan of a plan file.")
      .def_readonly("name", &language::Operator::name)
      .def_readonly("pre", &language::Operator::pre)
      .def_readonly("post", &language::Operator::post)
      .def_readonly("params", &language::Operator::params)
      .def("__str__", &language::FormatPlan);
  py::class_<language::PlanFile>(m, "PlanFile", "The plans of one file, in order.")
      .def_readonly("plans", &language::PlanFile::plans)
      .def(
          "find",
          [](const language::PlanFile& f, const std::string& name) -> const language::Operator* {
            return f.Find(name);
          },
          py::arg("name"), py::return_value_policy::copy, "The plan named `name`, or None.")
      .def("__str__", &language::FormatPlanFile)
      .def("__eq__", [](const language::PlanFile& a, const language::PlanFile& b) {
        return a.plans == b.plans;
      });
  m.def(
      "parse_plan_file",
      [](const std::string& text, const std::string& file) {
        return language::ParsePlanFile(text, file);
      },
      py::arg("text"), py::arg("file_name") = "<text>", "Plans in the text format.");

  // ---- the dialog
  py::class_<dialog::ReviewItem>(m, "ReviewItem", "One BO of a segmentation review.")
      .def(py::init([](const std::string& kind, int first, int last) {
             return dialog::ReviewItem{trace::ParseBoKind(kind).value_or(trace::BoKind::kTransfer),
                                       first, last};
           }),
           py::arg("kind"), py::arg("first") = -1, py::arg("last") = -1)
      .def_property(
          "kind", [](const dialog::ReviewItem& r) { return std::string(trace::BoName(r.kind)); },
          [](dialog::ReviewItem& r, const std::string& k) {
            const auto kind = trace::ParseBoKind(k);
            if (!kind) {
              throw ConfigError(fmt::format("ReviewItem.kind: expected one of [{}]; got '{}'",
                                            fmt::join(trace::BoNames(), ", "), k));
            }
            r.kind = *kind;
          })
      .def_readwrite("first", &dialog::ReviewItem::first)
      .def_readwrite("last", &dialog::ReviewItem::last)
      .def(py::self == py::self)
      .def("__repr__", [](const dialog::ReviewItem& r) {
        return fmt::format("ReviewItem('{}', {}, {})", trace::BoName(r.kind), r.first, r.last);
      });

  py::class_<dialog::SegmentationQuestion>(m, "SegmentationQuestion",
                                           "Here is the BO sequence found by a segmenter; "
                                           "correct it.")
      .def_readonly("items", &dialog::SegmentationQuestion::items)
      .def_readonly("lines", &dialog::SegmentationQuestion::lines, "Figure 8 lines, one per item");
  py::class_<dialog::SegmentationEdit>(m, "SegmentationEdit",
                                       "One edit of a segmentation review (relabel, insert, "
                                       "delete, move; framework/dialog/review.h).")
      .def(py::init(
               [](const std::string& kind, int index, const std::string& bo, int first, int last) {
                 dialog::SegmentationEdit e;
                 e.kind = ParseEditKindOrThrow(kind);
                 e.index = index;
                 e.bo = ParseBoKindOrThrow(bo, "SegmentationEdit.bo");
                 e.first = first;
                 e.last = last;
                 return e;
               }),
           py::arg("kind"), py::arg("index"), py::arg("bo") = "transfer", py::arg("first") = -1,
           py::arg("last") = -1)
      .def_property(
          "kind",
          [](const dialog::SegmentationEdit& e) {
            return std::string(dialog::EditKindName(e.kind));
          },
          [](dialog::SegmentationEdit& e, const std::string& k) {
            e.kind = ParseEditKindOrThrow(k);
          })
      .def_readwrite("index", &dialog::SegmentationEdit::index)
      .def_property(
          "bo", [](const dialog::SegmentationEdit& e) { return std::string(trace::BoName(e.bo)); },
          [](dialog::SegmentationEdit& e, const std::string& k) {
            e.bo = ParseBoKindOrThrow(k, "SegmentationEdit.bo");
          })
      .def_readwrite("first", &dialog::SegmentationEdit::first)
      .def_readwrite("last", &dialog::SegmentationEdit::last)
      .def(py::self == py::self);
  py::class_<dialog::SegmentationAnswer>(m, "SegmentationAnswer",
                                         "Accept, or the edits that correct the proposal.")
      .def(py::init([](bool accept, std::vector<dialog::SegmentationEdit> edits) {
             return dialog::SegmentationAnswer{accept, std::move(edits)};
           }),
           py::arg("accept") = true, py::arg("edits") = std::vector<dialog::SegmentationEdit>{})
      .def_readwrite("accept", &dialog::SegmentationAnswer::accept)
      .def_readwrite("edits", &dialog::SegmentationAnswer::edits);

  py::class_<dialog::VariableChoice>(m, "VariableChoice", "A constant that becomes a variable.")
      .def(py::init([](int constant, std::string variable) {
             return dialog::VariableChoice{constant, std::move(variable)};
           }),
           py::arg("constant"), py::arg("variable"))
      .def_readwrite("constant", &dialog::VariableChoice::constant,
                     "index into the question's constants")
      .def_readwrite("variable", &dialog::VariableChoice::variable, "name without '?'")
      .def(py::self == py::self);

  py::class_<dialog::IntentionQuestion>(m, "IntentionQuestion",
                                        "Here are the postcondition atoms of one object group; "
                                        "which did you intend?")
      .def_readonly("group", &dialog::IntentionQuestion::group)
      .def_readonly("group_name", &dialog::IntentionQuestion::group_name)
      .def_readonly("object", &dialog::IntentionQuestion::object)
      .def_readonly("atoms", &dialog::IntentionQuestion::atoms)
      .def_readonly("constants", &dialog::IntentionQuestion::constants)
      .def_readonly("suggested_names", &dialog::IntentionQuestion::suggested_names);
  py::class_<dialog::IntentionAnswer>(m, "IntentionAnswer",
                                      "The indices of the intended atoms (increasing, unique) "
                                      "and the constants that become variables.")
      .def(py::init([](std::vector<int> selected, std::vector<dialog::VariableChoice> variables) {
             return dialog::IntentionAnswer{std::move(selected), std::move(variables)};
           }),
           py::arg("selected") = std::vector<int>{},
           py::arg("variables") = std::vector<dialog::VariableChoice>{})
      .def_readwrite("selected", &dialog::IntentionAnswer::selected)
      .def_readwrite("variables", &dialog::IntentionAnswer::variables);

  py::class_<dialog::CriterionQuestion>(m, "CriterionQuestion",
                                        "Here is the tightest object selection criterion of the "
                                        "object gripped in a group.")
      .def_readonly("group", &dialog::CriterionQuestion::group)
      .def_readonly("group_name", &dialog::CriterionQuestion::group_name)
      .def_readonly("object", &dialog::CriterionQuestion::object)
      .def_readonly("literals", &dialog::CriterionQuestion::literals)
      .def_readonly("constants", &dialog::CriterionQuestion::constants)
      .def_readonly("suggested_names", &dialog::CriterionQuestion::suggested_names);
  py::class_<dialog::CriterionAnswer>(m, "CriterionAnswer",
                                      "The indices of the literals kept and the constants that "
                                      "become variables.")
      .def(py::init([](std::vector<int> keep, std::vector<dialog::VariableChoice> variables) {
             return dialog::CriterionAnswer{std::move(keep), std::move(variables)};
           }),
           py::arg("keep") = std::vector<int>{},
           py::arg("variables") = std::vector<dialog::VariableChoice>{})
      .def_readwrite("keep", &dialog::CriterionAnswer::keep)
      .def_readwrite("variables", &dialog::CriterionAnswer::variables);

  py::class_<dialog::LoopQuestion>(m, "LoopQuestion",
                                   "These consecutive groups look like repetitions; a loop?")
      .def_readonly("groups", &dialog::LoopQuestion::groups)
      .def_readonly("group_names", &dialog::LoopQuestion::group_names)
      .def_readonly("body", &dialog::LoopQuestion::body)
      .def_readonly("proposal", &dialog::LoopQuestion::proposal)
      .def_readonly("object_type", &dialog::LoopQuestion::object_type);
  py::class_<dialog::LoopAnswer>(m, "LoopAnswer",
                                 "Accept (kind 'while' or 'repeat' and the condition in the text "
                                 "format) or reject.")
      .def(py::init([](bool accept, std::string kind, std::string condition) {
             return dialog::LoopAnswer{accept, std::move(kind), std::move(condition)};
           }),
           py::arg("accept") = false, py::arg("kind") = "repeat", py::arg("condition") = "")
      .def_readwrite("accept", &dialog::LoopAnswer::accept)
      .def_readwrite("kind", &dialog::LoopAnswer::kind)
      .def_readwrite("condition", &dialog::LoopAnswer::condition);

  py::class_<dialog::PlaceMeaning>(m, "PlaceMeaning",
                                   "What a release place means: kind 'point', 'free' (on / in "
                                   "reference), 'on_top' (of reference, 'previous') or 'next_to' "
                                   "(reference, 'previous').")
      .def_readonly("kind", &dialog::PlaceMeaning::kind)
      .def_readonly("reference", &dialog::PlaceMeaning::reference)
      .def("__str__", &dialog::FormatPlaceMeaning);
  py::class_<dialog::PlaceQuestion>(m, "PlaceQuestion",
                                    "Where a group released its object; what does the place "
                                    "mean? options[0] is point.")
      .def_readonly("group", &dialog::PlaceQuestion::group)
      .def_readonly("group_name", &dialog::PlaceQuestion::group_name)
      .def_readonly("object", &dialog::PlaceQuestion::object)
      .def_readonly("place", &dialog::PlaceQuestion::place)
      .def_readonly("support", &dialog::PlaceQuestion::support)
      .def_readonly("options", &dialog::PlaceQuestion::options);
  py::class_<dialog::PlaceAnswer>(m, "PlaceAnswer", "The index of the chosen option.")
      .def(py::init([](int choice) { return dialog::PlaceAnswer{choice}; }), py::arg("choice") = 0)
      .def_readwrite("choice", &dialog::PlaceAnswer::choice);

  py::class_<dialog::Oracle, PyOracle>(
      m, "Oracle",
      "Whoever answers the induction's questions. Subclass it in Python and implement name(), "
      "segmentation(q), intention(q), criterion(q) and loop(q) (each returns the answer of its "
      "question type), optionally place(q) (default: the demonstrated point); call "
      "super().__init__() in __init__. make_oracle() gives the registered "
      "ones, whose methods can be called too (to delegate).")
      .def(py::init<>())
      .def("name", &dialog::Oracle::name)
      .def("segmentation",
           py::overload_cast<const dialog::SegmentationQuestion&>(&dialog::Oracle::Answer),
           py::arg("question"))
      .def("intention",
           py::overload_cast<const dialog::IntentionQuestion&>(&dialog::Oracle::Answer),
           py::arg("question"))
      .def("criterion",
           py::overload_cast<const dialog::CriterionQuestion&>(&dialog::Oracle::Answer),
           py::arg("question"))
      .def("loop", py::overload_cast<const dialog::LoopQuestion&>(&dialog::Oracle::Answer),
           py::arg("question"))
      .def("place", py::overload_cast<const dialog::PlaceQuestion&>(&dialog::Oracle::Answer),
           py::arg("question"));

  m.def(
      "oracle_kinds", [](bool with_console) { return oracles::OracleKinds(with_console); },
      py::arg("with_console") = false, "The registered oracles' names.");
  m.def(
      "make_oracle",
      [](const std::string& kind, const world::Scenario& scenario,
         const std::vector<dialog::ReviewItem>& ground_truth, double error_rate, std::uint64_t seed,
         const std::string& key, const std::string& answers, const std::string& reask) {
        if (reask != "revise" && reask != "redraw") {
          throw ConfigError(
              fmt::format("make_oracle: reask: expected one of [revise, redraw]; got '{}'", reask));
        }
        return oracles::MakeInductionOracle({kind, error_rate, seed, key, answers, 0.3, reask},
                                            scenario, ground_truth, std::cin, std::cerr);
      },
      py::arg("kind"), py::arg("scenario"), py::kw_only(),
      py::arg("ground_truth") = std::vector<dialog::ReviewItem>{}, py::arg("error_rate") = 0.1,
      py::arg("seed") = 0, py::arg("key") = "", py::arg("answers") = "",
      py::arg("reask") = "revise",
      "A registered oracle (`rpd list oracles`): perfect and noisy answer from the scenario's "
      "true intention and `ground_truth` (the true segmentation), noisy flips items with "
      "`error_rate` from stream (seed, key), scripted reads `answers`.");

  py::class_<dialog::InteractionCost>(m, "InteractionCost")
      .def_readonly("questions", &dialog::InteractionCost::questions)
      .def_readonly("items_answered", &dialog::InteractionCost::items_answered)
      .def_readonly("corrections", &dialog::InteractionCost::corrections);

  // ---- the induction
  m.def(
      "ground_truth_from_scenario",
      [](const world::Scenario& s) { return induction::GroundTruthFromScenario(s); },
      py::arg("scenario"), "The BO sequence of the scenario's script (source 'script').");
  m.def(
      "ground_truth_from_trace",
      [](const trace::Trace& t, const std::string& trace_file) {
        trace::BoSequence s = induction::GroundTruthFromTrace(t);
        s.trace = trace_file;
        return s;
      },
      py::arg("trace"), py::arg("trace_file") = "",
      "The BO sequence of a labelled trace's ground truth (source 'ground_truth').");
  m.def(
      "review_items", [](const trace::BoSequence& s) { return induction::ReviewItems(s.bos); },
      py::arg("sequence"), "What the segmentation review shows of a sequence.");

  py::class_<Induction>(m, "Induction", "What induce() produced.")
      .def_property_readonly("ok", [](const Induction& i) { return i.result.ok; })
      .def_property_readonly("reason", [](const Induction& i) { return i.result.reason; })
      .def_property_readonly(
          "outline", [](const Induction& i) { return induction::FormatPlanOutline(PlanOf(i)); },
          "The plan body in the seed's Figure 12 form.")
      .def_property_readonly(
          "precondition", [](const Induction& i) { return PlanOf(i).precondition; },
          "PreC(plan), the seed's Figure 13.")
      .def_property_readonly(
          "precondition_text",
          [](const Induction& i) { return induction::FormatPrecondition(PlanOf(i)); },
          "Figure 13's text: one disjunct a line.")
      .def_property_readonly(
          "postcondition_text",
          [](const Induction& i) { return induction::FormatDemonstrationPostcondition(PlanOf(i)); },
          "The demonstration's postcondition, the seed's Figure 10.")
      .def_property_readonly(
          "intention",
          [](const Induction& i) { return language::FormatConjunction(PlanOf(i).intention); },
          "The intention after generalization (Figure 11).")
      .def_property_readonly(
          "roles",
          [](const Induction& i) {
            std::vector<std::string> roles;
            for (auto r : PlanOf(i).roles) roles.emplace_back(induction::GroupRoleName(r));
            return roles;
          },
          "Per object group: intended, conditioned or superfluous.")
      .def_property_readonly(
          "groups",
          [](const Induction& i) {
            std::vector<std::pair<std::string, std::string>> groups;
            for (const auto& g : PlanOf(i).forward.groups) groups.emplace_back(g.name, g.object);
            return groups;
          },
          "(name, object) per object group.")
      .def_property_readonly(
          "plans", [](const Induction& i) { return PlanOf(i).plans; },
          "The plan file: plans[0] the plan, then its group plans.")
      .def_property_readonly(
          "sequence", [](const Induction& i) { return PlanOf(i).sequence; },
          "The BO sequence induced from (after the review).")
      .def_property_readonly(
          "cost", [](const Induction& i) { return i.transcript.cost; },
          "The dialog's interaction cost.")
      .def_property_readonly(
          "transcript", [](const Induction& i) { return dialog::FormatTranscript(i.transcript); },
          "The dialog's transcript (YAML text).")
      .def(
          "executable",
          [](const Induction& i, const std::string& name) {
            return execution::FromStored(induction::MakeStoredPlan(
                PlanOf(i), i.scenario.world, name.empty() ? i.scenario.name() : name,
                i.scenario.name()));
          },
          py::arg("name") = "",
          "The plan in its stored, objectified form, ready for execute() (name: the scenario's).")
      .def(
          "store",
          [](const Induction& i, const std::string& kb_dir, const std::string& name) {
            induction::KnowledgeBase kb(kb_dir);
            kb.Store(induction::MakeStoredPlan(PlanOf(i), i.scenario.world,
                                               name.empty() ? i.scenario.name() : name,
                                               i.scenario.name()));
          },
          py::arg("kb_dir"), py::arg("name") = "",
          "Stores the plan in a knowledge base folder (as `rpd induce --kb`).");

  m.def(
      "induce",
      [](const world::Scenario& scenario, const trace::BoSequence& bos, py::object oracle,
         const trace::Trace* segmented, std::optional<bool> review, bool ask_criteria,
         bool detect_loops, const std::string& plan_name) {
        induction::InductionOptions options;
        options.review_segmentation = review.value_or(bos.FromSegmenter());
        options.ask_criteria = ask_criteria;
        options.detect_loops = detect_loops;
        options.plan_name = plan_name;
        std::unique_ptr<dialog::Oracle> owned;
        dialog::Oracle* answering = nullptr;
        if (py::isinstance<py::str>(oracle)) {
          // a registered oracle by name, as `rpd induce --oracle KIND` makes it
          std::vector<dialog::ReviewItem> truth;
          if (options.review_segmentation && segmented && segmented->HasLabels()) {
            truth = induction::ReviewItems(induction::GroundTruthFromTrace(*segmented).bos);
          }
          owned = oracles::MakeInductionOracle(
              {py::cast<std::string>(oracle), 0.1, 0, scenario.name(), ""}, scenario, truth,
              std::cin, std::cerr);
          answering = owned.get();
        } else {
          answering = py::cast<dialog::Oracle*>(oracle);
        }
        dialog::Session session(*answering);
        Induction out;
        out.result = induction::Induce(scenario.world, bos, session, options, segmented);
        out.scenario = scenario;
        out.transcript = session.transcript();
        return out;
      },
      py::arg("scenario"), py::arg("bos"), py::arg("oracle"), py::kw_only(),
      py::arg("trace") = nullptr, py::arg("review_segmentation") = py::none(),
      py::arg("ask_criteria") = true, py::arg("detect_loops") = true,
      py::arg("plan_name") = "demonstration",
      "Induces a plan from `bos` in the scenario's initial world, asking `oracle` (an Oracle, "
      "a Python subclass of it, or a registered oracle's name). A segmenter's BOs are reviewed "
      "first (review_segmentation: default bos.from_segmenter()); `trace` is the trace they lie "
      "in. An answer the session refuses raises DataError; a Python oracle's exception "
      "propagates.");

  // ---- execution
  py::class_<execution::ExecutablePlan>(m, "ExecutablePlan",
                                        "A stored plan with its knowledge-base entry.")
      .def_property_readonly("name",
                             [](const execution::ExecutablePlan& p) { return p.main().name; })
      .def_readonly("file", &execution::ExecutablePlan::file);
  m.def(
      "load_plans",
      [](const std::string& kb_dir) {
        return execution::LoadPlans(induction::KnowledgeBase(kb_dir));
      },
      py::arg("kb_dir"), "Every plan of a knowledge base folder, in index order.");
  m.def("task_goal", &execution::TaskGoal, py::arg("scenario"),
        "The goal a scenario poses in its test worlds.");

  py::class_<execution::ExecutionOutcome>(m, "ExecutionOutcome", "One execution in one world.")
      .def_property_readonly(
          "outcome",
          [](const execution::ExecutionOutcome& o) {
            return std::string(execution::OutcomeClassName(o.outcome));
          },
          "succeeded, not_applicable, ik_unreachable, collision, grip_missed, object_dropped, "
          "goal_not_reached or simulation_failed")
      .def_readonly("reason", &execution::ExecutionOutcome::reason)
      .def_readonly("plan", &execution::ExecutionOutcome::plan)
      .def_readonly("applicable", &execution::ExecutionOutcome::applicable)
      .def_readonly("succeeded", &execution::ExecutionOutcome::succeeded)
      .def_readonly("needless_manipulations", &execution::ExecutionOutcome::needless_manipulations)
      .def_readonly("path_length", &execution::ExecutionOutcome::path_length, "metres")
      .def_readonly("execution_time", &execution::ExecutionOutcome::execution_time, "seconds")
      .def_readonly("final_world", &execution::ExecutionOutcome::final_world)
      .def_property_readonly(
          "groups", [](const execution::ExecutionOutcome& o) { return o.sequenced.groups.size(); },
          "manipulations executed")
      .def(
          "valii",
          [](const execution::ExecutionOutcome& o, const std::string& name) {
            return execution::ValIIProgram(o.sequenced.program, name);
          },
          py::arg("name") = "rpdprogram", "The VAL II text of the executed program.");

  py::class_<execution::LabelledWorld>(m, "LabelledWorld", "A test world and its label.")
      .def(py::init([](std::string name, world::World w, std::optional<bool> feasible) {
             return execution::LabelledWorld{std::move(name), std::move(w), feasible, ""};
           }),
           py::arg("name"), py::arg("world"), py::arg("feasible") = py::none())
      .def_readonly("name", &execution::LabelledWorld::name)
      .def_readonly("world", &execution::LabelledWorld::world)
      .def_readonly("feasible", &execution::LabelledWorld::feasible)
      .def_readonly("reason", &execution::LabelledWorld::reason);
  m.def(
      "draw_test_worlds",
      [](const world::Scenario& s, int count, std::uint64_t seed) {
        return execution::DrawTestWorlds(s, execution::TaskGoal(s), count, seed);
      },
      py::arg("scenario"), py::arg("count"), py::arg("seed"),
      "Test worlds 0..count-1 of world seed `seed`, labelled (as `rpd worlds`).");
  m.def("load_labelled_worlds", &execution::LoadLabelledWorlds, py::arg("dir"),
        "The worlds of a folder `rpd worlds` wrote.");

  py::class_<execution::AggregateMetrics>(m, "AggregateMetrics", "Metrics over many worlds.")
      .def_readonly("worlds", &execution::AggregateMetrics::worlds)
      .def_readonly("applicable", &execution::AggregateMetrics::applicable)
      .def_readonly("succeeded", &execution::AggregateMetrics::succeeded)
      .def_readonly("refused", &execution::AggregateMetrics::refused)
      .def_readonly("correctly_refused", &execution::AggregateMetrics::correctly_refused)
      .def_readonly("wrongly_refused", &execution::AggregateMetrics::wrongly_refused)
      .def_readonly("needless_manipulations", &execution::AggregateMetrics::needless_manipulations)
      .def_readonly("outcomes", &execution::AggregateMetrics::outcomes)
      .def_readonly("mean_path_length", &execution::AggregateMetrics::mean_path_length)
      .def_readonly("mean_execution_time", &execution::AggregateMetrics::mean_execution_time)
      .def_property_readonly("success_rate", &execution::AggregateMetrics::success_rate);

  const auto as_plans = [](const py::object& plans) {
    if (py::isinstance<execution::ExecutablePlan>(plans)) {
      return std::vector<execution::ExecutablePlan>{py::cast<execution::ExecutablePlan>(plans)};
    }
    return py::cast<std::vector<execution::ExecutablePlan>>(plans);
  };
  m.def(
      "execute",
      [as_plans](const py::object& plans, const world::World& w, const language::Condition& goal,
                 bool simulate, const std::string& select, const std::string& instantiate,
                 std::uint64_t seed, const std::string& key, const std::string& robot) {
        const std::vector<execution::ExecutablePlan> candidates = as_plans(plans);
        const execution::ExecutionOptions o =
            MakeOptions(simulate, select, instantiate, seed, key, robot);
        py::gil_scoped_release release;
        return execution::ExecuteInWorld(candidates, w, goal, o);
      },
      py::arg("plans"), py::arg("world"), py::arg("goal"), py::kw_only(),
      py::arg("simulate") = false, py::arg("select") = "greedy", py::arg("instantiate") = "random",
      py::arg("seed") = 0, py::arg("key") = "world",
      py::arg("robot") = "robots/puma260/puma260.urdf",
      "Selects, instantiates and executes (one plan or a list of candidates) in `world`: "
      "symbolic on the world model with IK (robot='' for none), or on the Simbody PUMA with "
      "simulate=True. Failures are outcomes, never exceptions.");
  m.def(
      "execute_direct_repetition",
      [](const trace::BoSequence& bos, const world::World& w, const language::Condition& goal,
         bool simulate, const std::string& robot) {
        const execution::ExecutionOptions o =
            MakeOptions(simulate, "greedy", "random", 0, "world", robot);
        py::gil_scoped_release release;
        return execution::ExecuteDirectRepetition(bos, w, goal, o);
      },
      py::arg("bos"), py::arg("world"), py::arg("goal"), py::kw_only(), py::arg("simulate") = false,
      py::arg("robot") = "robots/puma260/puma260.urdf",
      "The seed's direct repetition: the demonstrated BOs replayed unchanged.");
  m.def(
      "evaluate",
      [as_plans](const py::object& plans, const std::vector<execution::LabelledWorld>& worlds,
                 const language::Condition& goal, bool simulate, const std::string& select,
                 const std::string& instantiate, std::uint64_t seed, const std::string& robot) {
        const std::vector<execution::ExecutablePlan> candidates = as_plans(plans);
        const execution::ExecutionOptions o =
            MakeOptions(simulate, select, instantiate, seed, "world", robot);
        std::vector<execution::ExecutionOutcome> outcomes;
        py::gil_scoped_release release;
        execution::AggregateMetrics a =
            execution::EvaluatePlans(candidates, worlds, goal, o, &outcomes);
        return std::pair{a, outcomes};
      },
      py::arg("plans"), py::arg("worlds"), py::arg("goal"), py::kw_only(),
      py::arg("simulate") = false, py::arg("select") = "greedy", py::arg("instantiate") = "random",
      py::arg("seed") = 0, py::arg("robot") = "robots/puma260/puma260.urdf",
      "execute() in every world (key = the world's name): (AggregateMetrics, [ExecutionOutcome]).");

  // ---- experiments
  py::class_<experiment::Experiment>(m, "Experiment", "A loaded experiment config.")
      .def_property_readonly("name", [](const experiment::Experiment& e) { return e.base.name; })
      .def_readonly("path", &experiment::Experiment::path)
      .def_property_readonly(
          "cells",
          [](const experiment::Experiment& e) {
            std::vector<std::string> keys;
            for (const auto& c : e.cells) keys.push_back(c.key);
            return keys;
          },
          "The cells' keys ('base' without a sweep).");
  m.def("load_experiment", &experiment::LoadExperiment, py::arg("path"),
        "Reads and validates an experiment config (ConfigError FILE:LINE:COL).");
  py::class_<experiment::RunSummary>(m, "RunSummary")
      .def_readonly("total", &experiment::RunSummary::total)
      .def_readonly("skipped", &experiment::RunSummary::skipped, "already stored")
      .def_readonly("ran", &experiment::RunSummary::ran)
      .def_readonly("crashed", &experiment::RunSummary::crashed)
      .def_readonly("database", &experiment::RunSummary::database);
  m.def(
      "run_experiment",
      [](const std::string& config, const std::string& results, int jobs, bool fresh,
         bool save_worlds) {
        const experiment::Experiment e = experiment::LoadExperiment(config);
        experiment::RunOptions options;
        options.results_dir = core::JoinUnder(results, e.base.name, "name");
        options.jobs = jobs;
        options.fresh = fresh;
        options.progress = false;
        options.provenance = core::CoreProvenance();
        for (const auto& [name, version] : robot::LibraryVersions()) {
          options.provenance.emplace_back(name, version);
        }
        options.provenance.emplace_back("interface", "python");
        experiment::PipelineOptions pipeline;
        if (save_worlds) {
          pipeline.worlds_dir = core::JoinUnder(options.results_dir, "worlds", "worlds");
        }
        py::gil_scoped_release release;
        experiment::PipelineCache cache;
        return experiment::RunExperiment(
            e,
            [&cache, &pipeline](const experiment::Cell& cell, int trial, std::uint64_t seed) {
              return experiment::RunPipelineTrial(cell, trial, seed, cache, pipeline);
            },
            options);
      },
      py::arg("config"), py::kw_only(), py::arg("results") = "results", py::arg("jobs") = 0,
      py::arg("fresh") = false, py::arg("save_worlds") = false,
      "`rpd run CONFIG` without the tables: every trial not stored yet into "
      "RESULTS/NAME/results.sqlite (resumable; fresh: delete stored results first). Read it with "
      "rpd.results.load(summary.database).");
}

}  // namespace rpd::python
