#include "framework/execution/selection.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "framework/core/random.h"
#include "framework/execution/instantiation.h"
#include "framework/execution/sequencing.h"
#include "framework/language/world_state.h"

namespace rpd::execution {

using language::Binding;
using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Operator;
using language::Term;

namespace {

// Extends `b` so that plan literal `p` (plan variables) equals goal literal `g` (goal variables
// match anything). false when impossible.
bool MatchLiteral(const Literal& p, const Literal& g, Binding* b) {
  if (p.negated != g.negated || p.atom.predicate != g.atom.predicate ||
      p.atom.args.size() != g.atom.args.size()) {
    return false;
  }
  Binding out = *b;
  for (size_t i = 0; i < p.atom.args.size(); ++i) {
    const Term& pt = p.atom.args[i];
    const Term& gt = g.atom.args[i];
    if (gt.is_variable()) continue;
    if (pt.is_variable()) {
      auto it = out.find(pt.name());
      if (it == out.end()) {
        out[pt.name()] = gt;
      } else if (!language::TermsMatch(it->second, gt)) {
        return false;
      }
    } else if (!language::TermsMatch(pt, gt)) {
      return false;
    }
  }
  *b = std::move(out);
  return true;
}

bool MatchAll(const Conjunction& post, const std::vector<const Literal*>& goal, size_t k,
              Binding* b) {
  if (k == goal.size()) return true;
  for (const Literal& p : post) {
    Binding trial = *b;
    if (MatchLiteral(p, *goal[k], &trial) && MatchAll(post, goal, k + 1, &trial)) {
      *b = std::move(trial);
      return true;
    }
  }
  return false;
}

}  // namespace

std::optional<Binding> MatchGoal(const Condition& post, const Condition& goal) {
  for (const Conjunction& gd : goal.disjuncts()) {
    std::vector<const Literal*> wanted;
    for (const Literal& l : gd) {
      if (!l.negated) wanted.push_back(&l);
    }
    for (const Conjunction& pd : post.disjuncts()) {
      Binding b;
      if (MatchAll(pd, wanted, 0, &b)) return b;
    }
  }
  return std::nullopt;
}

namespace {

// the dry-run TCP path of the plan under `b` (infinite when the dry run fails; then `why`, when
// given and still empty, gets the dry run's reason)
double EstimateCost(const ExecutablePlan& plan, const Binding& b, const world::World& world,
                    const Condition& goal, const ExecutionOptions& o, std::string* why = nullptr) {
  const ExecutionOutcome r = internal::RunInstantiated(plan, b, world, goal, o, /*dry_run=*/true);
  if (r.outcome != OutcomeClass::kSucceeded) {
    if (why != nullptr && why->empty()) *why = r.reason;
    return std::numeric_limits<double>::infinity();
  }
  return r.path_length;
}

}  // namespace

Selection SelectPlan(const std::vector<ExecutablePlan>& plans, const world::World& world,
                     const Condition& goal, const ExecutionOptions& options) {
  ExecutionOptions o = options;
  if (o.macros == nullptr) o.macros = &plans;
  Selection best;
  best.estimated_cost = std::numeric_limits<double>::infinity();
  const language::SymbolicState state = language::StateOf(world, o.relations);
  core::RandomGenerator rng = core::DeriveStream(o.seed, o.key, "instantiation");
  std::string first_failure;  // the first failed dry run's reason (joint refusals)
  for (size_t i = 0; i < plans.size(); ++i) {
    const Operator& main = plans[i].main();
    const std::optional<Binding> initial = MatchGoal(main.post, goal);
    if (!initial) continue;
    ++best.goal_matches;
    // space at a place that is not a point is asked where the group would put its object now
    const Condition pre =
        internal::RestatePlaces(main.pre, plans[i].entry.groups, world, o.relations);
    std::vector<Binding> bs = Instantiations(pre, *initial, state, o.max_bindings);
    if (bs.empty()) continue;
    size_t chosen = 0;
    double cost = 0.0;
    if (o.joint && o.instantiation != InstantiationPolicy::kCheapest) {
      // joint instantiation: the candidates in the policy's order, each checked by a dry run of
      // the whole plan (every precondition, branch and loop iteration reached along it); the
      // first that reaches the goal is taken
      std::vector<size_t> order(std::min(bs.size(), o.max_bindings));
      for (size_t k = 0; k < order.size(); ++k) order[k] = k;
      if (o.instantiation == InstantiationPolicy::kRandom) {
        for (size_t k = order.size(); k > 1; --k) {
          const auto j =
              static_cast<size_t>(core::UniformInt(rng, 0, static_cast<std::int64_t>(k) - 1));
          std::swap(order[k - 1], order[j]);
        }
      }
      std::optional<size_t> found;
      for (size_t k : order) {
        const double c = EstimateCost(plans[i], bs[k], world, goal, o, &first_failure);
        if (std::isfinite(c)) {
          found = k;
          cost = c;
          break;
        }
      }
      if (!found) {
        ++best.jointly_refused;
        continue;
      }
      chosen = *found;
      ++best.applicable_plans;
    } else if (o.instantiation == InstantiationPolicy::kCheapest) {
      ++best.applicable_plans;
      cost = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < bs.size() && k < o.max_bindings; ++k) {
        const double c = EstimateCost(plans[i], bs[k], world, goal, o, &first_failure);
        if (c < cost) {
          cost = c;
          chosen = k;
        }
      }
      if (o.joint && !std::isfinite(cost)) {
        ++best.jointly_refused;
        --best.applicable_plans;
        continue;
      }
    } else {
      ++best.applicable_plans;
      chosen = internal::ChooseIndex(bs.size(), o.instantiation, &rng);
      if (o.selection == SelectionPolicy::kCost) {
        cost = EstimateCost(plans[i], bs[chosen], world, goal, o);
      }
    }
    if (best.plan_index < 0 || cost < best.estimated_cost) {
      best.applicable = true;
      best.plan_index = static_cast<int>(i);
      best.binding = bs[chosen];
      best.bindings = bs.size();
      best.estimated_cost = cost;
    }
    if (o.selection == SelectionPolicy::kGreedy) break;
  }
  if (!best.applicable) {
    best.reason =
        best.jointly_refused > 0
            ? fmt::format(
                  "no binding of the precondition of the {} plan(s) matching the goal "
                  "reaches the goal in a dry run on the world model (at most {} tried "
                  "per plan){}",
                  best.goal_matches, o.max_bindings,
                  first_failure.empty() ? "" : "; the first stopped: " + first_failure)
        : best.goal_matches == 0
            ? fmt::format("no plan's postcondition matches the goal ({} plans)", plans.size())
            : fmt::format(
                  "the precondition of none of the {} plans matching the goal "
                  "holds in the world",
                  best.goal_matches);
  }
  return best;
}

}  // namespace rpd::execution
