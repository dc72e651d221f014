#pragma once

// The input of the induction: a demonstration as a sequence of instantiated basic operations (BOs)
// with their parameters (the seed's Figure 8), and the ways to obtain one without a segmenter:
//  - from a scenario's demonstration script (GroundTruthFromScenario): each manipulation becomes
//    transfer -> approach -> grip -> depart -> transfer -> approach -> ungrip -> depart, with frames
//    from the object's and the target's positions, the tool pointing down;
//  - from a trace's ground-truth labels (GroundTruthFromTrace): runs of equal (label, group).
// A segmenter's output (framework/analysis BoOperation) converts to DemoBo field by field; the CLI
// does that, so this library does not depend on analysis.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/language/operator.h"
#include "framework/trace/trace.h"
#include "framework/world/scenario.h"

namespace rpd::induction {

/// One instantiated BO of a demonstration.
struct DemoBo {
  language::BoKind kind = language::BoKind::kTransfer;
  /// TCP position at the start and at the end of the BO (metres, world frame).
  Eigen::Vector3d p_start_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_end_W = Eigen::Vector3d::Zero();
  /// Tool yaw about world z at the end (radians; the tool points down).
  double yaw = 0.0;
  /// Gripper encoder at the end (counts) and jaw width at the end (metres); NaN when unknown.
  double grip_counts = std::numeric_limits<double>::quiet_NaN();
  double grip_width = std::numeric_limits<double>::quiet_NaN();
  /// Span in trace samples (inclusive); -1 when the BO did not come from a trace.
  int first_sample = -1;
  int last_sample = -1;
  /// Ground-truth object group (0-based) when known, else -1.
  int group = -1;
};
using BoSequence = std::vector<DemoBo>;

/// The gripper encoder's linear map between jaw width (metres) and counts. Defaults: the seed's
/// readings, ~4939 counts open at 80 mm and 2692 closed on its 18 mm cylinder.
struct GripperEncoder {
  double open_width = 0.08;
  double open_counts = 4939.0;
  double closed_width = 0.018;
  double closed_counts = 2692.0;
  double Counts(double width) const;
  double Width(double counts) const;
};

struct GroundTruthOptions {
  /// TCP height above the object's base at the grip, as a fraction of the object's height.
  double grasp_height_fraction = 0.5;
  /// Length of approaches and departs (vertical, metres; the seed's Figure 8: ~27 mm).
  double approach_distance = 0.03;
  GripperEncoder encoder;
};

/// The ground-truth BO sequence of a scenario's script, applied to a copy of its initial world
/// (world::PickAndPlace moves each object to ManipulationTarget). Throws rpd::DataError when a
/// manipulation cannot be carried out on the world model (its reason in the message).
BoSequence GroundTruthFromScenario(const world::Scenario& scenario,
                                   const GroundTruthOptions& options = {});

/// The ground-truth BO sequence of a labelled trace: one BO per run of samples with equal
/// (label, group); start = the TCP where the previous BO ended (the run's first sample for the
/// first BO), end = the TCP at the run's last sample, yaw from the quaternion when present,
/// grip_counts and grip_width at the run's last sample. Throws rpd::DataError when a sample has
/// no label.
BoSequence GroundTruthFromTrace(const trace::Trace& trace);

/// Recomputes a sequence's parameters from the samples of `trace` for given kinds and spans
/// (used after a segmentation review corrected the spans). Throws rpd::DataError when a span is
/// empty, out of range or does not follow the previous one.
BoSequence SequenceFromSpans(const trace::Trace& trace, const std::vector<language::BoKind>& kinds,
                             const std::vector<std::pair<int, int>>& spans);

/// The seed's Figure 8 form: "transfer((220,92,378),(220,223,402))", "grip((220,223,429),(2692))"
/// (millimetres rounded, counts rounded).
std::string FormatDemoBo(const DemoBo& bo);

}  // namespace rpd::induction
