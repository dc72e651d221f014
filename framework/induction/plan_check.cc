#include "framework/induction/plan_check.h"

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/text_format.h"
#include "framework/world/manipulation.h"

namespace rpd::induction {

language::SymbolicState StateOf(const world::World& world, const world::RelationOptions& options) {
  language::SymbolicState state(world::ExtractRelations(world, options));
  state.SetEvaluator("space", [&world, options](const language::Atom& a) {
    if (a.args.size() != 2 || !a.args[0].is_symbol() ||
        a.args[1].kind() != language::Term::Kind::kPosition) {
      return false;
    }
    if (!world.TypeShape(a.args[0].name())) return false;
    return world::HasSpace(world, a.args[0].name(), a.args[1].position(), options);
  });
  return state;
}

namespace {

struct Walker {
  const InducedPlan& plan;
  const world::RelationOptions& options;
  world::World w;
  PlanCheck* out;

  int GroupIndex(const std::string& name) const {
    for (size_t k = 0; k < plan.forward.groups.size(); ++k) {
      if (plan.forward.groups[k].name == name) return static_cast<int>(k);
    }
    return -1;
  }
  const language::Operator* GroupPlan(const std::string& name) const {
    return plan.plans.Find(name);
  }
  bool Holds(const language::Condition& c) const {
    const world::World snapshot = w;
    return language::Holds(c, StateOf(snapshot, options));
  }
  bool Fail(std::string reason) {
    if (out->reason.empty()) out->reason = std::move(reason);
    return false;
  }
  bool RunGroup(int k, const language::Operator& group_plan) {
    if (!Holds(group_plan.pre)) {
      return Fail(fmt::format("{}: precondition {} does not hold", plan.forward.groups[k].name,
                              language::FormatCondition(group_plan.pre)));
    }
    const GroupTrace& g = plan.forward.groups[k];
    const auto r = world::PickAndPlace(w, g.object, g.X_WO_end);
    if (!r.ok) return Fail(fmt::format("{}: {}", g.name, r.reason));
    out->executed_groups.push_back(k);
    return true;
  }
  bool Run(const std::vector<language::Operator>& body) {
    for (const auto& op : body) {
      switch (op.kind) {
        case language::Operator::Kind::kCall: {
          const int k = GroupIndex(op.name);
          const auto* gp = GroupPlan(op.name);
          if (k < 0 || !gp) return Fail("unknown group plan " + op.name);
          if (!RunGroup(k, *gp)) return false;
          break;
        }
        case language::Operator::Kind::kIf:
          if (Holds(op.condition)) {
            if (!Run(op.body)) return false;
          } else if (!Run(op.else_body)) {
            return false;
          }
          break;
        case language::Operator::Kind::kWhile:
        case language::Operator::Kind::kRepeat: {
          const InducedLoop* loop = nullptr;
          for (const auto& l : plan.loops) {
            if (!op.body.empty() && l.body_plan == op.body[0].name) loop = &l;
          }
          if (!loop) return Fail("a loop the induction did not make");
          const auto* gp = GroupPlan(loop->body_plan);
          for (int k : loop->groups) {
            if (op.kind == language::Operator::Kind::kWhile && !Holds(op.condition)) {
              return Fail(fmt::format("while condition {} false before {}",
                                      language::FormatCondition(op.condition),
                                      plan.forward.groups[k].name));
            }
            if (!RunGroup(k, *gp)) return false;
          }
          break;
        }
        default:
          return Fail("unexpected step " + language::FormatStep(op));
      }
    }
    return true;
  }
};

}  // namespace

namespace {
void CollectPositions(const language::Condition& c, std::vector<Eigen::Vector3d>* out) {
  for (const auto& d : c.disjuncts()) {
    for (const auto& l : d) {
      for (const auto& t : l.atom.args) {
        if (t.kind() == language::Term::Kind::kPosition) out->push_back(t.position());
      }
    }
  }
}
void CollectPositions(const std::vector<language::Operator>& body,
                      std::vector<Eigen::Vector3d>* out) {
  for (const auto& op : body) {
    CollectPositions(op.pre, out);
    CollectPositions(op.post, out);
    CollectPositions(op.condition, out);
    CollectPositions(op.body, out);
    CollectPositions(op.else_body, out);
  }
}
}  // namespace

PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& relation_options) {
  PlanCheck out;
  // space atoms with a variable type are enumerated from the stored atoms: report them for
  // every place the plan mentions
  world::RelationOptions options = relation_options;
  for (const auto& p : plan.plans.plans) {
    CollectPositions(p.pre, &options.extra_places);
    CollectPositions(p.post, &options.extra_places);
    CollectPositions(p.body, &options.extra_places);
  }
  Walker walker{plan, options, initial, &out};
  out.precondition_holds = walker.Holds(plan.precondition);
  if (!out.precondition_holds) walker.Fail("the plan's precondition does not hold initially");
  const bool ran = walker.Run(plan.main().body);
  out.intention_reached =
      walker.Holds(language::Condition::FromConjunction(plan.intention));
  if (ran && !out.intention_reached) walker.Fail("the intention does not hold at the end");
  out.ok = out.precondition_holds && ran && out.intention_reached;
  out.final_world = walker.w;
  return out;
}

}  // namespace rpd::induction
