#include "framework/induction/answer_check.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "framework/world/relations.h"

namespace rpd::induction {
namespace {

using language::Conjunction;
using language::Literal;
using language::Term;

bool SameTerm(const Term& a, const Term& b) {
  return a.kind() == b.kind() && language::TermsMatch(a, b);
}

bool Contains(const std::vector<Term>& terms, const Term& t) {
  return std::any_of(terms.begin(), terms.end(), [&](const Term& x) { return SameTerm(x, t); });
}

bool AboutObject(const Literal& l, const std::string& object) {
  return !l.atom.args.empty() && l.atom.args[0].is_symbol() && l.atom.args[0].name() == object;
}

bool IsSensor(const Literal& l) {
  return l.atom.predicate == "grip_counts" || l.atom.predicate == "grip_frame";
}

std::string Subject(const std::string& group, const std::string& object) {
  return fmt::format("{} ({})", group, object);
}

}  // namespace

AnswerChecker::AnswerChecker(const world::World& initial, const std::vector<trace::DemoBo>& bos,
                             const ForwardTrace& forward, const ForwardOptions& options)
    : initial_(initial), forward_(forward), relations_(options.relations) {
  const auto& groups = forward.groups;
  worlds_.reserve(groups.size() + 1);
  worlds_.push_back(initial);
  std::vector<ObjectGroup> spans;
  for (size_t k = 1; k < groups.size(); ++k) {
    spans.push_back(groups[k - 1].span);
    const std::vector<trace::DemoBo> prefix(bos.begin(), bos.begin() + spans.back().last_bo + 1);
    ForwardTrace t = TraceForward(initial, prefix, spans, options);
    if (!t.ok) {
      throw DataError(fmt::format("answer checks: replaying the forward trace to {} failed: {}",
                                  groups[k].name, t.reason));
    }
    worlds_.push_back(std::move(t.final_world));
  }
  if (!groups.empty()) worlds_.push_back(forward.final_world);
  for (const auto& g : groups) {
    for (const auto& l : g.criterion) {
      if (l.atom.predicate == "position" && AboutObject(l, g.object) && l.atom.args.size() == 2) {
        grip_places_.push_back(l.atom.args[1]);
      }
    }
  }
}

void AnswerChecker::AllowVariable(const Term& constant) { allowed_.push_back(constant); }

std::string AnswerChecker::Variables(const std::vector<Term>& constants,
                                     const std::vector<dialog::VariableChoice>& choices,
                                     const NamedConstants& earlier) const {
  NamedConstants named = earlier;
  for (const auto& v : choices) {
    const Term& c = constants.at(static_cast<size_t>(v.constant));
    const std::string text = language::FormatTerm(c);
    // the earlier answers (and this one's earlier choices)
    for (const auto& [other, name] : named) {
      const bool same = SameTerm(other, c);
      if (same && name != v.variable) {
        return fmt::format(
            "{} is already the variable ?{} (an earlier answer), here ?{}: one "
            "constant, one variable",
            text, name, v.variable);
      }
      if (!same && name == v.variable) {
        return fmt::format(
            "?{} already stands for {}, here also for {}: one variable, one "
            "constant",
            v.variable, language::FormatTerm(other), text);
      }
    }
    named.emplace_back(c, v.variable);
    if (Contains(allowed_, c)) continue;
    // something the plan chooses anew in each world
    if (c.is_symbol()) {
      if (initial_.FindObject(c.name()) || initial_.FindCompartment(c.name())) continue;
      const std::vector<std::string> types = initial_.MovableTypes();
      if (std::find(types.begin(), types.end(), c.name()) != types.end()) {
        return fmt::format(
            "{} is a type, and the demonstration's grips select objects by their "
            "type: it cannot be a variable (drop the type literal instead)",
            text);
      }
      return fmt::format(
          "{} names no object, support or compartment of the world: it cannot be a "
          "variable",
          text);
    }
    if (c.kind() == Term::Kind::kPosition) {
      if (Contains(grip_places_, c)) continue;
      return fmt::format(
          "{} is where the demonstration put an object, not where it gripped one: "
          "the plan's motions go to that point, so it cannot be a variable",
          text);
    }
    return fmt::format(
        "{} is a measurement of a demonstrated grip (gripper width or frame), not "
        "something the plan chooses: it cannot be a variable",
        text);
  }
  return "";
}

std::string AnswerChecker::Intention(const dialog::IntentionQuestion& q,
                                     const dialog::IntentionAnswer& a,
                                     const NamedConstants& earlier) const {
  const std::string subject = Subject(q.group_name, q.object);
  if (!a.selected.empty()) {
    const Conjunction before =
        language::Conjunction(ObjectRelations(initial_, q.object, relations_));
    const auto held = [&](const Literal& l) {
      return std::any_of(before.begin(), before.end(),
                         [&](const Literal& b) { return language::LiteralsMatch(b, l); });
    };
    const std::set<int> chosen(a.selected.begin(), a.selected.end());
    bool reached = false, position = false;
    const Literal* relation = nullptr;
    std::vector<std::string> texts;
    for (int i : a.selected) {
      const Literal& l = q.atoms[i];
      texts.push_back(language::FormatLiteral(l));
      const bool own = AboutObject(l, q.object) && l.atom.predicate != "type";
      if (own && !held(l)) reached = true;
      if (own) {
        position = position || l.atom.predicate == "position";
        if (!relation) relation = &l;
      }
    }
    if (!reached) {
      return fmt::format(
          "{}: the demonstration does not reach what was chosen ({}): it held "
          "before the demonstration began, or is only the space {} left; choose "
          "a relation of {} the demonstration changed, or nothing",
          subject, fmt::join(texts, ", "), q.object, q.object);
    }
    for (size_t i = 0; i < q.atoms.size(); ++i) {
      if (chosen.count(static_cast<int>(i))) continue;
      const Literal& l = q.atoms[i];
      if (!AboutObject(l, q.object)) continue;
      if (position && (l.atom.predicate == "on" || l.atom.predicate == "in")) {
        return fmt::format(
            "{}: {}'s position was chosen but not {}, which holds wherever the "
            "demonstration put {}: choose both or neither",
            subject, q.object, language::FormatLiteral(l), q.object);
      }
      if (relation && l.atom.predicate == "type") {
        return fmt::format(
            "{}: {} was chosen but not {}: the demonstration put an object of "
            "that type there; choose it too",
            subject, language::FormatLiteral(*relation), language::FormatLiteral(l));
      }
    }
  }
  const std::string v = Variables(q.constants, a.variables, earlier);
  return v.empty() ? v : subject + ": " + v;
}

std::string AnswerChecker::Criterion(const dialog::CriterionQuestion& q,
                                     const dialog::CriterionAnswer& a,
                                     const NamedConstants& earlier) const {
  const std::string subject = Subject(q.group_name, q.object);
  const std::set<int> kept(a.keep.begin(), a.keep.end());
  // the variables of the earlier answers and of this one
  NamedConstants named = earlier;
  for (const auto& v : a.variables) named.emplace_back(q.constants.at(v.constant), v.variable);
  const auto variable_of = [&](const Term& t) -> const std::string* {
    for (const auto& [c, name] : named) {
      if (SameTerm(c, t)) return &name;
    }
    return nullptr;
  };
  // the grip frame fixes where the object is gripped
  for (int i : a.keep) {
    const Literal& frame = q.literals[i];
    if (frame.atom.predicate != "grip_frame") continue;
    int position = -1;
    for (size_t j = 0; j < q.literals.size(); ++j) {
      const Literal& l = q.literals[j];
      if (l.atom.predicate == "position" && AboutObject(l, q.object) && l.atom.args.size() == 2) {
        position = static_cast<int>(j);
      }
    }
    if (position >= 0 && !kept.count(position)) {
      return fmt::format(
          "{}: {} fixes where {} is gripped, but {} was dropped: keep both or "
          "drop the frame",
          subject, language::FormatLiteral(frame), q.object,
          language::FormatLiteral(q.literals[position]));
    }
    if (position >= 0) {
      const Term& p = q.literals[position].atom.args[1];
      if (const std::string* name = variable_of(p)) {
        return fmt::format(
            "{}: {} fixes where {} is gripped, but its position {} is the "
            "variable ?{}: drop the frame or keep the position constant",
            subject, language::FormatLiteral(frame), q.object, language::FormatTerm(p), *name);
      }
    }
  }
  const std::string v = Variables(q.constants, a.variables, earlier);
  if (!v.empty()) return subject + ": " + v;
  // the generalized criterion holds for the demonstrated object where it was gripped
  Conjunction criterion;
  for (int i : a.keep) {
    if (!IsSensor(q.literals[i])) criterion.push_back(q.literals[i]);
  }
  for (const auto& [c, name] : named) {
    criterion = language::ReplaceTerm(criterion, c, Term::Variable(name));
  }
  language::Binding binding;
  if (const std::string* name = variable_of(Term::Symbol(q.object))) {
    // the plan chooses the object by its criterion: it must say something about it
    const bool about = std::any_of(criterion.begin(), criterion.end(), [&](const Literal& l) {
      return std::any_of(l.atom.args.begin(), l.atom.args.end(),
                         [&](const Term& t) { return t.is_variable() && t.name() == *name; });
    });
    if (!about) {
      return fmt::format(
          "{}: ?{} stands for the object gripped, but the criterion keeps nothing "
          "about it: the plan could not choose it",
          subject, *name);
    }
    binding[*name] = Term::Symbol(q.object);
  }
  const language::SymbolicState state = language::StateOf(WorldBefore(q.group), relations_);
  language::UnifyOptions once;
  once.max_bindings = 1;
  if (language::Unify(criterion, state, binding, once).empty()) {
    return fmt::format(
        "{}: the criterion {} does not hold for {} where the demonstration "
        "gripped it",
        subject, language::FormatConjunction(criterion), q.object);
  }
  return "";
}

std::string AnswerChecker::Loop(const dialog::LoopQuestion& q, const dialog::LoopAnswer& a,
                                const std::vector<int>& dropped) const {
  if (!a.accept) return "";
  const std::string subject = q.group_names.empty()
                                  ? std::string("loop")
                                  : q.group_names.front() + "-" + q.group_names.back();
  language::Condition c;
  try {
    c = language::ParseCondition(a.condition, "loop condition");
  } catch (const ParseError& e) {
    return fmt::format("{}: the condition '{}' is not in the planning language ({})", subject,
                       a.condition, e.what());
  }
  for (size_t i = 0; i < q.groups.size(); ++i) {
    const int k = q.groups[i];
    const std::string& name = forward_.groups.at(static_cast<size_t>(k)).name;
    if (a.kind == "while") {
      if (!language::Holds(c, language::StateOf(WorldBefore(k), relations_))) {
        return fmt::format(
            "{}: while {} does not cover the demonstrated iterations: it does not "
            "hold before iteration {} ({})",
            subject, a.condition, i + 1, name);
      }
    } else if (i + 1 < q.groups.size()) {
      if (language::Holds(c, language::StateOf(WorldBefore(k + 1), relations_))) {
        return fmt::format(
            "{}: repeat until {} does not cover the demonstrated iterations: it "
            "holds after iteration {} ({}), so the loop would stop there",
            subject, a.condition, i + 1, name);
      }
    }
  }
  if (a.kind == "while") {
    // a needless group's object, left where that group found it, must not be taken by the loop
    const std::set<std::string> variables = language::Variables(c);
    for (int j : dropped) {
      const std::string& object = forward_.groups.at(static_cast<size_t>(j)).object;
      const language::SymbolicState state = language::StateOf(WorldBefore(j), relations_);
      for (const std::string& v : variables) {
        const language::Binding b = {{v, Term::Symbol(object)}};
        if (language::Holds(language::Substitute(c, b), state)) {
          return fmt::format(
              "{}: while {} also holds for {}, whose manipulation an earlier answer made "
              "needless: the plan leaves {} where it stands and the loop would move it",
              subject, a.condition, object, object);
        }
      }
    }
  }
  return "";
}

std::string AnswerChecker::Place(const dialog::PlaceQuestion& q,
                                 const dialog::PlaceAnswer& a) const {
  if (a.choice < 0 || a.choice >= static_cast<int>(q.options.size())) return "";
  const dialog::PlaceMeaning& m = q.options[static_cast<size_t>(a.choice)];
  const std::string subject = Subject(q.group_name, q.object);
  const std::string meaning = dialog::FormatPlaceMeaning(m);
  if (m.kind == "free" && m.reference != q.support) {
    return fmt::format("{}: {} contradicts the demonstration, which released {} on / in {}",
                       subject, meaning, q.object, q.support);
  }
  if (m.kind != "on_top" && m.kind != "next_to") return "";
  if (q.previous.empty()) {
    return fmt::format("{}: {}: no object was placed before {}", subject, meaning, q.object);
  }
  if (m.kind == "on_top") {
    if (q.support == q.previous) return "";
    return fmt::format(
        "{}: {} contradicts the demonstration, which released {} on / in {}, not on "
        "{}",
        subject, meaning, q.object, q.support, q.previous);
  }
  // next_to: beside the previous object, on the same support, in the world just after the group
  const world::World& after = WorldBefore(q.group + 1);
  const world::Object* o = after.FindObject(q.object);
  const world::Object* p = after.FindObject(q.previous);
  if (o == nullptr || p == nullptr) return "";
  const std::optional<world::RestingPlace> rest =
      world::FindRestingPlace(after, q.previous, p->X_WO, relations_);
  const std::string p_support = rest ? rest->support : std::string("nothing");
  if (p_support != q.support) {
    return fmt::format(
        "{}: {} contradicts the demonstration, which released {} on / in {} while {}, the object "
        "placed before it, rests on / in {} (next to: on the same support)",
        subject, meaning, q.object, q.support, q.previous, p_support);
  }
  const double gap = world::FootprintGap(o->shape, o->X_WO, p->shape, p->X_WO);
  if (gap > world::kNextToDistance) {
    return fmt::format(
        "{}: {} contradicts the demonstration, which released {} {:.0f} mm from {}, the object "
        "placed before it (next to: within {:.0f} mm of it)",
        subject, meaning, q.object, gap * 1000.0, q.previous, world::kNextToDistance * 1000.0);
  }
  return "";
}

}  // namespace rpd::induction
