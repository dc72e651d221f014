#include "oracles/perfect_oracle.h"

#include <algorithm>

#include <fmt/format.h>

#include "framework/dialog/review.h"
#include "oracles/matching.h"

namespace rpd::oracles {

PerfectOracle::PerfectOracle(const world::Scenario& scenario,
                             std::vector<dialog::ReviewItem> ground_truth,
                             const PerfectOracleOptions& options)
    : scenario_name_(scenario.name()), ground_truth_(std::move(ground_truth)), options_(options) {
  const auto& in = scenario.intention();
  for (size_t i = 0; i < in.goal.size(); ++i) {
    goal_.push_back(ParseLiteral(
        in.goal[i], fmt::format("scenario {}: intention.goal[{}]", scenario_name_, i)));
  }
  for (size_t i = 0; i < in.goal_variables.size(); ++i) {
    goal_variables_.push_back(
        ParseTerm(in.goal_variables[i],
                  fmt::format("scenario {}: intention.goal_variables[{}]", scenario_name_, i)));
  }
  for (size_t i = 0; i < in.criteria.size(); ++i) {
    Criterion c;
    c.object = in.criteria[i].object;
    for (size_t j = 0; j < in.criteria[i].keep.size(); ++j) {
      c.keep.push_back(ParseLiteral(
          in.criteria[i].keep[j],
          fmt::format("scenario {}: intention.criteria[{}].keep[{}]", scenario_name_, i, j)));
    }
    for (size_t j = 0; j < in.criteria[i].variables.size(); ++j) {
      c.variables.push_back(ParseTerm(
          in.criteria[i].variables[j],
          fmt::format("scenario {}: intention.criteria[{}].variables[{}]", scenario_name_, i, j)));
    }
    criteria_.push_back(std::move(c));
  }
  loops_ = in.loops;
  places_ = in.places;
}

dialog::SegmentationAnswer PerfectOracle::Answer(const dialog::SegmentationQuestion& q) {
  dialog::SegmentationAnswer a;
  a.edits =
      dialog::ReviewEdits(q.items, ground_truth_,
                          dialog::ToleranceSamples(options_.boundary_tolerance, q.sample_rate_hz));
  a.accept = a.edits.empty();
  return a;
}

namespace {
std::vector<dialog::VariableChoice> Choose(const std::vector<language::Term>& wanted,
                                           const std::vector<language::Term>& offered,
                                           const std::vector<std::string>& names, double tol) {
  std::vector<dialog::VariableChoice> out;
  for (const auto& w : wanted) {
    const int i = FindTerm(offered, w, tol);
    if (i < 0) continue;
    const bool dup = std::any_of(out.begin(), out.end(),
                                 [&](const dialog::VariableChoice& v) { return v.constant == i; });
    if (!dup) out.push_back({i, names[i]});
  }
  return out;
}
}  // namespace

dialog::IntentionAnswer PerfectOracle::Answer(const dialog::IntentionQuestion& q) {
  dialog::IntentionAnswer a;
  for (size_t i = 0; i < q.atoms.size(); ++i) {
    if (FindLiteral(goal_, q.atoms[i], options_.position_tolerance) >= 0) {
      a.selected.push_back(static_cast<int>(i));
    }
  }
  a.variables =
      Choose(goal_variables_, q.constants, q.suggested_names, options_.position_tolerance);
  return a;
}

dialog::CriterionAnswer PerfectOracle::Answer(const dialog::CriterionQuestion& q) {
  dialog::CriterionAnswer a;
  const auto it = std::find_if(criteria_.begin(), criteria_.end(),
                               [&](const Criterion& c) { return c.object == q.object; });
  for (size_t i = 0; i < q.literals.size(); ++i) {
    const auto& l = q.literals[i];
    bool keep;
    if (it == criteria_.end()) {
      keep = l.atom.predicate != "grip_counts" && l.atom.predicate != "grip_frame";
    } else {
      keep = FindLiteral(it->keep, l, options_.position_tolerance) >= 0;
    }
    if (keep) a.keep.push_back(static_cast<int>(i));
  }
  if (it != criteria_.end()) {
    a.variables =
        Choose(it->variables, q.constants, q.suggested_names, options_.position_tolerance);
  }
  return a;
}

dialog::LoopAnswer PerfectOracle::Answer(const dialog::LoopQuestion& q) {
  dialog::LoopAnswer a;
  std::vector<int> manipulations;
  for (int g : q.groups) manipulations.push_back(g + 1);
  for (const auto& loop : loops_) {
    if (loop.manipulations == manipulations) {
      a.accept = true;
      a.kind = loop.kind;
      a.condition = loop.condition;
      return a;
    }
  }
  a.accept = false;
  return a;
}

dialog::PlaceAnswer PerfectOracle::Answer(const dialog::PlaceQuestion& q) {
  std::string kind;
  for (const auto& p : places_) {
    if (p.object == q.object) kind = p.meaning;
  }
  if (kind.empty()) {
    bool onto_support = false;  // the goal puts it in / on what it was released onto
    for (const auto& l : goal_) {
      if (l.negated || l.atom.args.size() != 2 || !l.atom.args[0].is_symbol() ||
          l.atom.args[0].name() != q.object) {
        continue;
      }
      if ((l.atom.predicate == "in" || l.atom.predicate == "on") && l.atom.args[1].is_symbol() &&
          l.atom.args[1].name() == q.support) {
        onto_support = true;
      }
    }
    // a position the goal also places in / on a support is not part of the task (TaskGoal
    // drops it): any free place there
    // (no relation of the planning language means "next to": next_to only comes from an entry)
    kind = onto_support ? "free" : "point";
    if (kind == "free" &&
        std::none_of(q.options.begin(), q.options.end(),
                     [](const dialog::PlaceMeaning& m) { return m.kind == "free"; })) {
      kind = "on_top";  // put on an object, not on a fixed support
    }
  }
  dialog::PlaceAnswer a;
  for (size_t i = 0; i < q.options.size(); ++i) {
    if (q.options[i].kind == kind) a.choice = static_cast<int>(i);
  }
  return a;
}

}  // namespace rpd::oracles
