#pragma once

// A kinematic synthetic pick&place trace generator: REAL TEST DATA of our own making, used to test
// and train the analysis stage until the simulated demonstrations of framework/demo (`rpd
// generate`) exist. It is not the demonstrator model of DESIGN.md section 7: no robot, no ODE; the
// TCP follows minimum-jerk moves between waypoints along the BO graph
//   transfer -> approach (down) -> grip -> depart (up) -> transfer -> approach -> ungrip -> depart
// per manipulation, with standstills (pauses), occasional stops inside a transfer, one-axis-at-a-
// time transfers, per-demonstration and per-move speed variation, Gaussian position noise and an
// integer gripper encoder that ramps between open and closed counts. Every sample carries its
// ground-truth label and group; a pause belongs to the BO it follows (the first one to the first
// transfer). The sidecar's extra field "object_positions" lists the pick and place points of the
// manipulations (metres), the input of the focus-of-attention segmenter.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "framework/trace/trace.h"

namespace rpd::analysis {

struct SyntheticTraceOptions {
  /// Pick&place manipulations per trace.
  int manipulations = 2;
  /// Sampling rate, Hz.
  double rate_hz = 10.0;
  /// Range of a demonstration's mean TCP speed, m/s; each move varies it by +-speed_jitter.
  double speed_min_mps = 0.05;
  double speed_max_mps = 0.15;
  double speed_jitter = 0.3;
  /// Approaches and departs run at this fraction of the transfer speed.
  double vertical_speed_factor = 0.5;
  /// Height of the approach start / depart end above the grasp point, metres.
  double approach_height_min_m = 0.03;
  double approach_height_max_m = 0.07;
  /// Probability of a pause after a move, and its longest duration, seconds.
  double pause_probability = 0.5;
  double pause_max_s = 1.5;
  /// Probability that a transfer stops once on the way, and that it moves one axis group at a time
  /// (first horizontally, then vertically, or the reverse).
  double mid_transfer_stop_probability = 0.2;
  double one_axis_probability = 0.2;
  /// Standard deviation of the position noise, metres.
  double position_noise_m = 0.0003;
  /// Duration range of gripper closing / opening, seconds.
  double grip_duration_min_s = 0.4;
  double grip_duration_max_s = 1.0;
  /// Encoder counts with the gripper open; closed counts are drawn in [closed_min, closed_max].
  double open_counts = 4939;
  double closed_counts_min = 2400;
  double closed_counts_max = 3300;
};

/// One synthetic demonstration with seed `seed` (same seed, same trace, bit for bit). The trace is
/// in the full form with labels and groups; metadata: scenario "synthetic_pick_place", the seed,
/// profile "synthetic", robot "kinematic", rates, and extra "object_positions" and "generator".
/// Throws ConfigError for invalid options (non-positive rate or speeds, min > max, probabilities
/// outside [0, 1], manipulations < 1).
trace::Trace GenerateSyntheticTrace(const SyntheticTraceOptions& options, std::uint64_t seed);

/// The object positions stored in a trace sidecar's extra field "object_positions" (a list of
/// [x, y, z] in metres). Throws DataError when the field is absent or malformed.
std::vector<Eigen::Vector3d> ObjectPositionsFromMetadata(const trace::TraceMetadata& metadata);

}  // namespace rpd::analysis
