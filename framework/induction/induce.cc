#include "framework/induction/induce.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"
#include "framework/induction/answer_check.h"
#include "framework/language/literal_index.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Operator;
using language::Term;

bool IsSensorLiteral(const Literal& l) {
  return l.atom.predicate == "grip_counts" || l.atom.predicate == "grip_frame";
}

// constants of some literals, first-appearance order, without `manipulator`
std::vector<Term> Constants(const Conjunction& literals) {
  std::vector<Term> out;
  for (const auto& l : literals) {
    for (const auto& t : l.atom.args) {
      if (t.is_variable()) continue;
      if (t.is_symbol() && t.name() == world::kManipulatorName) continue;
      const bool seen = std::any_of(out.begin(), out.end(), [&](const Term& x) {
        return x.kind() == t.kind() && language::TermsMatch(x, t);
      });
      if (!seen) out.push_back(t);
    }
  }
  return out;
}

// consistent variable names for constants across all questions
class Namer {
 public:
  std::string Suggest(const Term& t) {
    const std::string key = language::FormatTerm(t);
    auto it = names_.find(key);
    if (it != names_.end()) return it->second;
    std::string name;
    switch (t.kind()) {
      case Term::Kind::kSymbol:
        name = t.name();
        break;
      case Term::Kind::kPosition:
        name = fmt::format("p{}", ++positions_);
        break;
      case Term::Kind::kFrame:
        name = fmt::format("f{}", ++frames_);
        break;
      default:
        name = fmt::format("n{}", ++numbers_);
        break;
    }
    names_[key] = name;
    return name;
  }

 private:
  std::map<std::string, std::string> names_;
  int positions_ = 0, frames_ = 0, numbers_ = 0;
};

// constant -> variable replacements, applied to everything at the end
struct Replacements {
  std::vector<std::pair<Term, Term>> pairs;
  std::map<std::string, std::string> texts;

  void Add(const Term& from, const std::string& name) {
    const std::string key = language::FormatTerm(from);
    if (texts.count(key)) {
      if (texts[key] != name) {
        throw DataError(
            fmt::format("the constant {} was made variable ?{} and ?{}: contradictory "
                        "answers",
                        key, texts[key], name));
      }
      return;
    }
    // one variable stands for one constant (the same constant may be written differently
    // within the language's tolerance)
    for (const auto& [other, var] : pairs) {
      if (var.name() != name) continue;
      if (other.kind() == from.kind() && language::TermsMatch(other, from)) continue;
      throw DataError(
          fmt::format("the constants {} and {} were both made variable ?{}: "
                      "contradictory answers",
                      language::FormatTerm(other), key, name));
    }
    texts[key] = name;
    pairs.emplace_back(from, Term::Variable(name));
  }
  Condition Apply(Condition c) const {
    for (const auto& [from, to] : pairs) c = language::ReplaceTerm(c, from, to);
    return c;
  }
  Conjunction Apply(Conjunction c) const {
    for (const auto& [from, to] : pairs) c = language::ReplaceTerm(c, from, to);
    return c;
  }
  NamedConstants Named() const {
    NamedConstants out;
    for (const auto& [from, to] : pairs) out.emplace_back(from, to.name());
    return out;
  }
  Term Apply(const Term& t) const {
    for (const auto& [from, to] : pairs) {
      if (t.kind() == from.kind() && language::TermsMatch(t, from)) return to;
    }
    return t;
  }
};

// membership in a list of literals (LiteralsMatch), indexed; `literals` must outlive it
class LiteralLookup {
 public:
  explicit LiteralLookup(const std::vector<Literal>& literals)
      : literals_(literals), index_(literals.size()) {
    for (size_t i = 0; i < literals.size(); ++i) {
      index_.Insert(&literals[i].atom, static_cast<uint32_t>(i));
    }
  }
  bool Contains(const Literal& l) const {
    return index_.AnyMatch(l.atom, [&](uint32_t id) { return literals_[id].negated == l.negated; });
  }

 private:
  const std::vector<Literal>& literals_;
  language::AtomIndex index_;
};

Conjunction Without(const Conjunction& c, const std::vector<Literal>& drop) {
  if (drop.empty()) return c;
  const LiteralLookup dropped(drop);
  Conjunction out;
  for (const auto& l : c) {
    if (!dropped.Contains(l)) out.push_back(l);
  }
  return out;
}

Condition WithoutLiterals(const Condition& c, const std::vector<Literal>& drop) {
  if (drop.empty()) return c;
  const LiteralLookup dropped(drop);
  return language::DropLiterals(c, [&](const Literal& l) { return dropped.Contains(l); });
}

// anti-unification of group conditions (the loop body)
class AntiUnifier {
 public:
  std::optional<Term> Generalize(const Term& a, const Term& b) {
    if (a.kind() == b.kind() && language::TermsMatch(a, b)) return a;
    if (a.kind() != b.kind() && !a.is_variable()) return std::nullopt;
    const auto key = std::make_pair(language::FormatTerm(a), language::FormatTerm(b));
    auto it = vars_.find(key);
    if (it != vars_.end()) return Term::Variable(it->second);
    const std::string name = fmt::format("v{}", ++count_);
    vars_[key] = name;
    return Term::Variable(name);
  }
  std::optional<Conjunction> Generalize(const Conjunction& a, const Conjunction& b) {
    if (a.size() != b.size()) return std::nullopt;
    Conjunction out;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].negated != b[i].negated || a[i].atom.predicate != b[i].atom.predicate ||
          a[i].atom.args.size() != b[i].atom.args.size()) {
        return std::nullopt;
      }
      Literal l = a[i];
      for (size_t j = 0; j < l.atom.args.size(); ++j) {
        auto t = Generalize(a[i].atom.args[j], b[i].atom.args[j]);
        if (!t) return std::nullopt;
        l.atom.args[j] = *t;
      }
      out.push_back(std::move(l));
    }
    return out;
  }
  void NewRound() { vars_.clear(); }
  void set_count(int c) { count_ = c; }
  int count() const { return count_; }

 private:
  std::map<std::pair<std::string, std::string>, std::string> vars_;
  int count_ = 0;
};

Operator MakeBo(const trace::DemoBo& bo, const Term& object, const Condition& selection,
                bool keep_counts, bool keep_frame) {
  using language::BasicOperation;
  using trace::BoKind;
  language::Frame end{bo.p_end_W, {}};
  if (std::abs(bo.yaw) > 1e-9) {
    end.q_WT = world::Pose::ToolDown(bo.p_end_W, bo.yaw).rotation;
  }
  if (bo.kind == BoKind::kGrip || bo.kind == BoKind::kUngrip) {
    BasicOperation b = BasicOperation::GripObject(
        bo.kind, object, bo.kind == BoKind::kGrip ? selection : Condition::True());
    if (keep_frame) b.frame = Term::FrameTerm(end);
    if (keep_counts && std::isfinite(bo.grip_counts)) b.width_counts = std::round(bo.grip_counts);
    return Operator::Basic(std::move(b));
  }
  language::Frame start{bo.p_start_W, {}};
  return Operator::Basic(BasicOperation::Motion(bo.kind, start, end));
}

}  // namespace

std::string_view GroupRoleName(GroupRole role) {
  switch (role) {
    case GroupRole::kIntended:
      return "intended";
    case GroupRole::kConditioned:
      return "conditioned";
    case GroupRole::kSuperfluous:
      return "superfluous";
  }
  return "?";
}

BackwardResult BackwardTrace(const std::vector<Effects>& effects, const Conjunction& intention,
                             const language::MatchOptions& match) {
  BackwardResult r;
  const size_t n = effects.size();
  r.roles.assign(n, GroupRole::kSuperfluous);
  r.conditions.assign(n, Condition::True());
  // UI stays one conjunction, and so does UPreC until the first conditioned group: both are kept
  // indexed (language::IndexedConjunction), so a group costs the size of its own effects rather
  // than that of everything the later groups require; the same results as the Condition algebra
  language::IndexedConjunction ui(Condition::FromConjunction(intention), match.space_reach);
  language::IndexedConjunction upre_single(Condition::True(), match.space_reach);
  bool single = true;  // UPreC is upre_single; else upre
  Condition upre = Condition::True();
  for (size_t k = n; k-- > 0;) {
    const Conjunction post = effects[k].Post();
    Condition pre = Condition::FromConjunction(effects[k].pre);
    // Meets(post, UI), and then UI := UI - post: subtracting removes literals exactly when it meets
    if (!intention.empty() && ui.Subtract(post, match) > 0) {
      r.roles[k] = GroupRole::kIntended;
      if (single) {
        upre_single.Subtract(post, match);
        upre_single.ConjoinFront(pre);
      } else {
        upre = language::Conjoin(std::move(pre), language::Subtract(std::move(upre), post, match));
      }
    } else if (single ? upre_single.Meets(post, match) : language::Meets(post, upre, match)) {
      r.roles[k] = GroupRole::kConditioned;
      if (single) {
        upre = upre_single.ToCondition();
        upre_single = language::IndexedConjunction();
        single = false;
      }
      const Conjunction met = language::MetLiterals(post, upre, match);
      r.conditions[k] = language::Negate(Condition::FromConjunction(met));
      // (UPreC - post) first: the later groups' requirements precede the branch group's own, as
      // in the seed's Figure 13 (its second disjunct: cyl2's literals, then cub1's)
      Condition branch = language::Conjoin(language::Subtract(upre, post, match), std::move(pre));
      upre = language::Disjoin(std::move(upre), std::move(branch));
    }
  }
  r.precondition = single ? upre_single.ToCondition() : std::move(upre);
  r.unsatisfied_intention = ui.ToCondition();
  return r;
}

InductionResult Induce(const world::World& initial, const trace::BoSequence& sequence,
                       dialog::Session& session, const InductionOptions& options,
                       const trace::Trace* segmented_trace) {
  InductionResult result;
  InducedPlan& plan = result.plan;
  plan.sequence = sequence;
  std::vector<trace::DemoBo>& bos = plan.sequence.bos;

  // 0. segmentation review
  if (options.review_segmentation) {
    dialog::SegmentationQuestion q;
    q.items = ReviewItems(bos);
    for (const auto& bo : bos) q.lines.push_back(trace::FormatBo(bo));
    q.sample_rate_hz = sequence.sample_rate_hz.value_or(0.0);
    const dialog::SegmentationAnswer a = session.Ask(q);
    plan.reviewed_bos = static_cast<int>(q.items.size());
    if (!a.accept) {
      plan.review_edits = a.edits;
      const std::vector<dialog::ReviewItem> corrected = dialog::ApplyEdits(q.items, a.edits);
      if (segmented_trace) {
        std::vector<trace::BoKind> kinds;
        std::vector<std::pair<int, int>> spans;
        for (const auto& item : corrected) {
          kinds.push_back(item.kind);
          spans.emplace_back(item.first, item.last);
        }
        std::vector<trace::DemoBo> fresh = SequenceFromSpans(*segmented_trace, kinds, spans);
        // a BO whose span the review left is the proposal's (its vector span and frames)
        size_t p = 0;
        for (size_t i = 0; i < fresh.size(); ++i) {
          while (p < bos.size() && bos[p].first_sample < corrected[i].first) ++p;
          if (p < bos.size() && bos[p].first_sample == corrected[i].first &&
              bos[p].last_sample == corrected[i].last) {
            fresh[i] = bos[p];
            fresh[i].kind = corrected[i].kind;
          }
          if (i > 0) fresh[i].p_start_W = fresh[i - 1].p_end_W;
        }
        bos = std::move(fresh);
      } else {
        const bool relabels_only = std::all_of(a.edits.begin(), a.edits.end(), [](const auto& e) {
          return e.kind == dialog::EditKind::kRelabel;
        });
        if (!relabels_only) {
          throw DataError(
              "segmentation review: without the trace a correction may only relabel BOs; got "
              "an insert, delete or move");
        }
        for (size_t i = 0; i < corrected.size(); ++i) bos[i].kind = corrected[i].kind;
      }
      plan.sequence.source = trace::kReviewSource;
    }
  }

  // 1. object groups, 2. forward trace
  const GroupingResult grouping = FormObjectGroups(bos);
  if (!grouping.ok) {
    result.reason = "not segmentable into object groups: " + grouping.reason;
    return result;
  }
  ForwardOptions fo = options.forward;
  fo.relations = options.relations;
  plan.forward = TraceForward(initial, bos, grouping.groups, fo);
  if (!plan.forward.ok) {
    result.reason = "forward trace failed: " + plan.forward.reason;
    return result;
  }
  const auto& groups = plan.forward.groups;
  const int n = static_cast<int>(groups.size());
  Namer namer;
  Replacements replace;
  std::optional<AnswerChecker> checker;
  if (options.check_answers) checker.emplace(initial, bos, plan.forward, fo);
  const auto refuse = [&]() {
    result.reason = "the dialog refused: " + session.refusal();
    return result;
  };

  // 3. intention
  Conjunction intention;
  const LiteralLookup lasting(plan.forward.demonstration.add);
  for (int k = 0; k < n; ++k) {
    dialog::IntentionQuestion q;
    q.group = k;
    q.group_name = groups[k].name;
    q.object = groups[k].object;
    // the demonstration's lasting changes made by this group (seed: "the postconditions of the
    // demonstration that are related to the same Object Group")
    for (const auto& l : groups[k].effects.add) {
      if (lasting.Contains(l)) q.atoms.push_back(l);
    }
    q.constants = Constants(q.atoms);
    for (const auto& c : q.constants) q.suggested_names.push_back(namer.Suggest(c));
    dialog::AnswerCheck<dialog::IntentionQuestion, dialog::IntentionAnswer> check;
    if (checker) {
      check = [&](const dialog::IntentionQuestion& q, const dialog::IntentionAnswer& a) {
        return checker->Intention(q, a, replace.Named());
      };
    }
    const std::optional<dialog::IntentionAnswer> answer = session.AskChecked(q, check);
    if (!answer) return refuse();
    const dialog::IntentionAnswer& a = *answer;
    for (int i : a.selected) intention.push_back(q.atoms[i]);
    for (const auto& v : a.variables) replace.Add(q.constants[v.constant], v.variable);
  }

  // 4. backward trace (determine-branches)
  std::vector<Effects> effects;
  for (const auto& g : groups) effects.push_back(g.effects);
  language::MatchOptions match;
  match.space_overlap = WorldSpaceOverlap(initial, options.relations);
  match.space_reach = WorldSpaceReach(initial, options.relations);
  const BackwardResult back = BackwardTrace(effects, intention, match);
  plan.roles = back.roles;
  Condition precondition = back.precondition;

  // 5. object selection criteria
  std::vector<std::vector<Literal>> drops(n);
  std::vector<Condition> selections(n, Condition::True());
  std::vector<bool> keep_counts(n, true), keep_frame(n, true);
  for (int k = 0; k < n; ++k) {
    if (back.roles[k] == GroupRole::kSuperfluous) continue;
    Conjunction kept = groups[k].criterion;
    if (options.ask_criteria) {
      dialog::CriterionQuestion q;
      q.group = k;
      q.group_name = groups[k].name;
      q.object = groups[k].object;
      q.literals = groups[k].criterion;
      q.constants = Constants(q.literals);
      for (const auto& c : q.constants) q.suggested_names.push_back(namer.Suggest(c));
      dialog::AnswerCheck<dialog::CriterionQuestion, dialog::CriterionAnswer> check;
      if (checker) {
        check = [&](const dialog::CriterionQuestion& q, const dialog::CriterionAnswer& a) {
          return checker->Criterion(q, a, replace.Named());
        };
      }
      const std::optional<dialog::CriterionAnswer> answer = session.AskChecked(q, check);
      if (!answer) return refuse();
      const dialog::CriterionAnswer& a = *answer;
      kept.clear();
      std::set<int> keep(a.keep.begin(), a.keep.end());
      for (size_t i = 0; i < q.literals.size(); ++i) {
        if (keep.count(static_cast<int>(i))) {
          kept.push_back(q.literals[i]);
        } else if (!IsSensorLiteral(q.literals[i])) {
          drops[k].push_back(q.literals[i]);
        }
      }
      for (const auto& v : a.variables) replace.Add(q.constants[v.constant], v.variable);
    }
    Conjunction relational;
    keep_counts[k] = keep_frame[k] = false;
    for (const auto& l : kept) {
      if (l.atom.predicate == "grip_counts") {
        keep_counts[k] = true;
      } else if (l.atom.predicate == "grip_frame") {
        keep_frame[k] = true;
      } else {
        relational.push_back(l);
      }
    }
    selections[k] = Condition::FromConjunction(relational);
  }
  {
    std::vector<Literal> all_drops;
    for (const auto& d : drops) all_drops.insert(all_drops.end(), d.begin(), d.end());
    precondition = WithoutLiterals(precondition, all_drops);
  }

  // the generalized pieces
  plan.intention = replace.Apply(intention);
  plan.variables = replace.texts;
  plan.branch_conditions.resize(n);
  plan.object_terms.resize(n);
  std::vector<Operator> group_plans(n);
  for (int k = 0; k < n; ++k) {
    plan.branch_conditions[k] = replace.Apply(back.conditions[k]);
    plan.object_terms[k] = replace.Apply(Term::Symbol(groups[k].object));
    if (back.roles[k] == GroupRole::kSuperfluous) continue;
    const Condition selection = replace.Apply(selections[k]);
    std::vector<Operator> body;
    for (int i = groups[k].span.first_bo; i <= groups[k].span.last_bo; ++i) {
      Operator op = MakeBo(bos[i], plan.object_terms[k], selection, keep_counts[k], keep_frame[k]);
      const Effects& e = plan.forward.bos[i];
      op.pre = replace.Apply(Condition::FromConjunction(Without(e.pre, drops[k])));
      op.post = replace.Apply(Condition::FromConjunction(e.Post()));
      body.push_back(std::move(op));
    }
    Operator g = Operator::Plan(groups[k].name, std::move(body));
    g.pre = replace.Apply(Condition::FromConjunction(Without(groups[k].effects.pre, drops[k])));
    g.post = replace.Apply(Condition::FromConjunction(groups[k].effects.Post()));
    group_plans[k] = std::move(g);
  }
  precondition = replace.Apply(precondition);

  // the plan body: calls, branches
  struct Step {
    Operator op;
    std::vector<int> groups;
  };
  std::vector<Step> steps;
  for (int k = 0; k < n; ++k) {
    if (back.roles[k] == GroupRole::kIntended) {
      steps.push_back({Operator::Call(groups[k].name), {k}});
    } else if (back.roles[k] == GroupRole::kConditioned) {
      steps.push_back(
          {Operator::If(plan.branch_conditions[k], {Operator::Call(groups[k].name)}), {k}});
    }
  }

  // 6. loops over runs of consecutive intended calls with the same structure
  std::vector<bool> looped(n, false);
  if (options.detect_loops) {
    std::vector<Step> out;
    AntiUnifier au;
    size_t s = 0;
    while (s < steps.size()) {
      auto structure = [&](int k) {
        std::string sig = groups[k].type + ":";
        for (int i = groups[k].span.first_bo; i <= groups[k].span.last_bo; ++i) {
          sig += std::string(trace::BoName(bos[i].kind)) + ",";
        }
        return sig;
      };
      // the longest run starting at s that anti-unifies
      size_t e = s;
      std::optional<Conjunction> pre_g, post_g;
      std::optional<Term> object_g;
      const int start_count = au.count();
      if (steps[s].op.kind == Operator::Kind::kCall) {
        const int k0 = steps[s].groups[0];
        Conjunction pre = group_plans[k0].pre.disjuncts().empty()
                              ? Conjunction{}
                              : group_plans[k0].pre.disjuncts()[0];
        Conjunction post = group_plans[k0].post.disjuncts().empty()
                               ? Conjunction{}
                               : group_plans[k0].post.disjuncts()[0];
        Term object = plan.object_terms[k0];
        // keep extending while the next call generalizes
        while (e + 1 < steps.size() && steps[e + 1].op.kind == Operator::Kind::kCall) {
          const int k = steps[e + 1].groups[0];
          if (structure(k) != structure(k0)) break;
          const auto& gp = group_plans[k];
          if (gp.pre.size() != 1 || gp.post.size() != 1) break;
          au.NewRound();
          auto p = au.Generalize(pre, gp.pre.disjuncts()[0]);
          auto q = p ? au.Generalize(post, gp.post.disjuncts()[0]) : std::nullopt;
          auto o = q ? au.Generalize(object, plan.object_terms[k]) : std::nullopt;
          if (!o) break;
          pre = *p;
          post = *q;
          object = *o;
          ++e;
          pre_g = pre;
          post_g = post;
          object_g = object;
        }
      }
      const int run = static_cast<int>(e - s + 1);
      if (run >= options.min_loop_groups && pre_g) {
        const int k0 = steps[s].groups[0];
        dialog::LoopQuestion q;
        for (size_t i = s; i <= e; ++i) {
          q.groups.push_back(steps[i].groups[0]);
          q.group_names.push_back(groups[steps[i].groups[0]].name);
        }
        q.object_type = groups[k0].type;
        Conjunction go_on;
        for (const auto& l : *pre_g) {
          const bool about_object =
              std::any_of(l.atom.args.begin(), l.atom.args.end(), [&](const Term& t) {
                return t.kind() == object_g->kind() && language::TermsMatch(t, *object_g);
              });
          if (about_object && !l.negated && l.atom.predicate != "position") go_on.push_back(l);
        }
        q.proposal = language::FormatConjunction(go_on);
        q.body =
            fmt::format("{}: pre: {} post: {}", groups[k0].name,
                        language::FormatConjunction(*pre_g), language::FormatConjunction(*post_g));
        dialog::AnswerCheck<dialog::LoopQuestion, dialog::LoopAnswer> check;
        std::vector<int> dropped;
        for (int j = 0; j < n; ++j) {
          if (back.roles[j] == GroupRole::kSuperfluous) dropped.push_back(j);
        }
        if (checker) {
          check = [&](const dialog::LoopQuestion& q, const dialog::LoopAnswer& a) {
            return checker->Loop(q, a, dropped);
          };
        }
        const std::optional<dialog::LoopAnswer> answer = session.AskChecked(q, check);
        if (!answer) return refuse();
        const dialog::LoopAnswer& a = *answer;
        if (a.accept) {
          InducedLoop loop;
          loop.groups = q.groups;
          loop.kind = a.kind;
          loop.condition = language::ParseCondition(a.condition, "loop answer");
          loop.body_plan = groups[k0].name;
          // the precondition: the looped groups' own requirements are now the loop's
          std::vector<Literal> own;
          for (int k : q.groups) {
            for (const auto& d : group_plans[k].pre.disjuncts()) {
              own.insert(own.end(), d.begin(), d.end());
            }
            if (k != k0) looped[k] = true;
          }
          precondition = WithoutLiterals(precondition, own);
          // the generalized body replaces the first group's plan
          Operator& body_plan = group_plans[k0];
          body_plan.pre = Condition::FromConjunction(*pre_g);
          body_plan.post = Condition::FromConjunction(*post_g);
          for (auto& op : body_plan.body) {
            if (op.kind == Operator::Kind::kBasic && op.basic.object) op.basic.object = *object_g;
            if (op.kind == Operator::Kind::kBasic && !op.basic.selection.is_true()) {
              op.basic.selection =
                  language::ReplaceTerm(op.basic.selection, plan.object_terms[k0], *object_g);
            }
            op.pre = language::ReplaceTerm(op.pre, plan.object_terms[k0], *object_g);
            op.post = language::ReplaceTerm(op.post, plan.object_terms[k0], *object_g);
          }
          if (loop.kind == "repeat") {
            precondition = language::Conjoin(Condition::FromConjunction(*pre_g), precondition);
          }
          Operator op = loop.kind == "repeat"
                            ? Operator::Repeat({Operator::Call(loop.body_plan)}, loop.condition)
                            : Operator::While(loop.condition, {Operator::Call(loop.body_plan)});
          out.push_back({std::move(op), q.groups});
          plan.loops.push_back(std::move(loop));
          s = e + 1;
          continue;
        }
      }
      au.set_count(start_count);
      out.push_back(steps[s]);
      ++s;
    }
    steps = std::move(out);
  }

  // 7. places: what each kept group's release place means (a loop's body once, from its first
  // demonstrated group)
  plan.places.assign(static_cast<size_t>(n), PlaceChoice{});
  if (options.ask_places) {
    for (int k = 0; k < n; ++k) {
      if (back.roles[k] == GroupRole::kSuperfluous || looped[k]) continue;
      const GroupTrace& g = groups[k];
      dialog::PlaceQuestion q;
      q.group = k;
      q.group_name = g.name;
      q.object = g.object;
      q.place = Term::Position(g.X_WO_end.position);
      q.support = g.support_end;
      q.options.push_back({"point", ""});
      const world::Object* support = initial.FindObject(g.support_end);
      const bool movable_support = support != nullptr && support->movable();
      if (!g.support_end.empty() && !movable_support) q.options.push_back({"free", g.support_end});
      if (k > 0 && groups[k - 1].object != g.object) q.previous = groups[k - 1].object;
      // on top of the object the group before released (the tower's top)
      const world::Object* below = nullptr;
      if (movable_support && k > 0 && groups[k - 1].object == g.support_end) {
        below = support;
        q.options.push_back({"on_top", "previous"});
      }
      // next to it: offered when both rest on the same fixed support / in the same compartment
      // and the plan runs the group before (execution's "previous" is the object the last group
      // run released); the answer check (answer_check.h) says whether the demonstration put it
      // beside it
      if (!q.previous.empty() && !g.support_end.empty() && !movable_support &&
          groups[k - 1].support_end == g.support_end &&
          back.roles[k - 1] != GroupRole::kSuperfluous) {
        q.options.push_back({"next_to", "previous"});
      }
      dialog::AnswerCheck<dialog::PlaceQuestion, dialog::PlaceAnswer> check;
      if (checker) {
        check = [&](const dialog::PlaceQuestion& pq, const dialog::PlaceAnswer& pa) {
          return checker->Place(pq, pa);
        };
      }
      const std::optional<dialog::PlaceAnswer> answer = session.AskChecked(q, check);
      if (!answer) return refuse();
      const dialog::PlaceAnswer& a = *answer;
      PlaceChoice& c = plan.places[static_cast<size_t>(k)];
      c.meaning = q.options[static_cast<size_t>(a.choice)];
      if (c.meaning.kind == "on_top" && below != nullptr) {
        Eigen::Vector3d top = groups[k - 1].X_WO_end.position;
        top.z() += below->shape.Height();
        c.offset = g.X_WO_end.position - top;
      }
      if (c.meaning.kind == "next_to") {
        c.offset = g.X_WO_end.position - groups[k - 1].X_WO_end.position;
      }
    }
  }

  // assemble
  std::vector<Operator> body;
  for (auto& s : steps) body.push_back(std::move(s.op));
  Operator main = Operator::Plan(options.plan_name, std::move(body));
  main.pre = precondition;
  main.post = Condition::FromConjunction(plan.intention);
  plan.precondition = precondition;
  plan.plans.plans.push_back(std::move(main));
  for (int k = 0; k < n; ++k) {
    if (back.roles[k] == GroupRole::kSuperfluous || looped[k]) continue;
    plan.plans.plans.push_back(std::move(group_plans[k]));
  }
  result.ok = true;
  return result;
}

std::string FormatPlanOutline(const InducedPlan& plan) {
  std::string out;
  for (const auto& step : plan.main().body) {
    if (!out.empty()) out += " ; ";
    out += language::FormatStep(step);
  }
  return out.empty() ? "(empty plan)" : out;
}

std::string FormatPrecondition(const InducedPlan& plan) {
  return language::FormatConditionMultiline(plan.precondition, "");
}

std::string FormatDemonstrationPostcondition(const InducedPlan& plan) {
  return language::FormatConjunction(plan.forward.demonstration.add);
}

}  // namespace rpd::induction
