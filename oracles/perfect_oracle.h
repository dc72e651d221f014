#pragma once

// The perfect oracle: answers from a scenario's true intention (goal atoms, criteria, loops,
// goal_variables; framework/world/scenario.h) and, for the segmentation review, from the
// ground-truth BO sequence.
//  - intention: selects the offered atoms that agree with a goal atom (positions within
//    `position_tolerance`); makes variables of the offered constants listed in goal_variables;
//  - criterion: keeps the literals listed in the object's `keep` (no entry for the object: keeps
//    every relational literal and drops the sensor literals grip_counts / grip_frame); makes
//    variables of its `variables`;
//  - loop: accepts when a scenario loop lists exactly the offered groups' manipulations (group k
//    is manipulation k+1), with its kind and condition; rejects otherwise;
//  - place: the scenario's `places` entry for the object (point / free / on_top / next_to), else
//    from the goal: free when it puts the object in / on the support it was released onto (on_top
//    when that support is the object placed before), else point (a position the goal gives along
//    with an in / on atom is not part of the task: execution::TaskGoal drops it; no goal relation
//    means next to, so next_to comes from an entry only); the offered option of that kind, point
//    when none is offered;
//  - segmentation: like a person checking the seed's Figure 9, the fewest edits (relabel, insert,
//    delete, move one boundary: dialog::ReviewEdits) that make the proposal agree with the ground
//    truth in the order and kinds of its BOs and in every boundary within `boundary_tolerance`
//    seconds (accepts when none is needed; an empty ground truth: accepts). Boundaries within the
//    tolerance stay as proposed.
// Variable names are the question's suggestions.

#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/oracle.h"
#include "framework/world/scenario.h"

namespace rpd::oracles {

struct PerfectOracleOptions {
  /// Positions of the scenario's text agree with offered ones within this distance (metres): a
  /// segmented demonstration does not put objects exactly where the script says.
  double position_tolerance = 0.01;
  /// Seconds of the trace within which a proposed BO boundary is accepted in the segmentation
  /// review (dialog::ReviewOptions explains the default).
  double boundary_tolerance = 0.3;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position_tolerance", &position_tolerance, core::Range{0.0, 1.0},
             core::Doc{"metres within which the scenario's positions agree with offered ones"});
    a->Visit("boundary_tolerance", &boundary_tolerance, core::Range{0.0, 60.0},
             core::Doc{"seconds within which a proposed BO boundary is accepted"});
  }
};

class PerfectOracle : public dialog::Oracle {
 public:
  /// Parses the scenario's intention; throws rpd::ParseError naming the scenario and the entry
  /// for text that is not in the planning language. `scenario` is copied.
  PerfectOracle(const world::Scenario& scenario, std::vector<dialog::ReviewItem> ground_truth,
                const PerfectOracleOptions& options = {});

  std::string name() const override { return "perfect"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override;
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override;
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override;
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override;
  dialog::PlaceAnswer Answer(const dialog::PlaceQuestion& q) override;

 private:
  struct Criterion {
    std::string object;
    std::vector<language::Literal> keep;
    std::vector<language::Term> variables;
  };
  std::string scenario_name_;
  std::vector<language::Literal> goal_;
  std::vector<language::Term> goal_variables_;
  std::vector<Criterion> criteria_;
  std::vector<world::LoopConfig> loops_;
  std::vector<world::PlaceConfig> places_;
  std::vector<dialog::ReviewItem> ground_truth_;
  PerfectOracleOptions options_;
};

}  // namespace rpd::oracles
