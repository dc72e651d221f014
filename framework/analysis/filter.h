#pragma once

// Filtering of a recorded trace (seed section 3.1, Figure 7): standstills ("zero movements") and
// redundant vectors are removed, samples that carry a gripper event are always kept, and every
// kept vector remembers the index of the sample it came from. Optional smoothing of the TCP path
// by penalized least squares (a Whittaker smoother solved with SuiteSparse CHOLMOD), off by
// default.
//
// Rules, applied in time order to the raw samples i = 0..n-1 (after optional smoothing). A kept
// vector is a real move or a gripper event, never a zero movement (the seed's rule):
//   - sample 0 is the origin (FilteredTrace::p_origin_W), not a vector: the first vector moves
//     away from it;
//   - sample i carries a gripper event when |grip_counts[i] - grip_counts[i-1]| >=
//     grip_event_threshold_counts; such a sample is always kept;
//   - a standstill: |p[i] - p[last kept]| < zero_threshold_m: dropped;
//   - a redundant vector: the path last kept -> i -> i+1 is straight (the angle between
//     p[i] - p[last kept] and p[i+1] - p[i] is below redundant_angle_rad) and
//     |p[i+1] - p[last kept]| <= max_step_m: dropped (so straight stretches become steps of at most
//     max_step_m, whatever the speed of the demonstrator);
//   - sample n-1 is kept when it is not a standstill (there is no next sample to merge with).
// "last kept" is the origin until the first vector is kept.

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "framework/core/yaml_archive.h"
#include "framework/trace/trace.h"

namespace rpd::analysis {

/// User settings of FilterTrace. Defaults are the documented ones (also in `rpd filter --help`).
struct FilterOptions {
  /// Displacement from the last kept vector below which a sample is a standstill, metres (2 mm).
  double zero_threshold_m = 0.002;
  /// Largest direction change, radians, for which a sample is redundant (0.2 rad, ~11.5 deg).
  double redundant_angle_rad = 0.2;
  /// Longest step, metres, that merging redundant samples may produce (25 mm).
  double max_step_m = 0.025;
  /// Change of the gripper encoder between two samples that is a gripper event, counts (20).
  double grip_event_threshold_counts = 20.0;
  /// Smoothing weight lambda of the penalized least-squares smoother (dimensionless, per squared
  /// second difference of the sample sequence); nullopt (the default) = no smoothing.
  std::optional<double> smooth_lambda;

  template <class Archive>
  void Serialize(Archive* a) {
    using core::Doc;
    using core::Range;
    a->Visit("zero_threshold_m", &zero_threshold_m, Range{0.0, 1.0},
             Doc{"standstill: displacement from the last kept vector below this, metres"});
    a->Visit("redundant_angle_rad", &redundant_angle_rad, Range{0.0, 3.14159},
             Doc{"largest direction change of a redundant vector, radians"});
    a->Visit("max_step_m", &max_step_m, Range{1e-6, 10.0},
             Doc{"longest step that merging redundant vectors may produce, metres"});
    a->Visit("grip_event_threshold_counts", &grip_event_threshold_counts, Range{1e-9, 1e9},
             Doc{"encoder change between two samples that is a gripper event, counts"});
    a->Visit("smooth_lambda", &smooth_lambda, Range{1e-9, 1e12},
             Doc{"penalized least-squares smoothing weight; absent: no smoothing"});
  }
};

/// One kept vector.
struct FilteredVector {
  /// Index of the raw sample it came from.
  int sample = 0;
  /// Time of that sample, seconds.
  double t = 0.0;
  /// TCP position (smoothed when smoothing is on), metres.
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
  /// TCP orientation (w, x, y, z) of that sample; NaN in a minimal trace.
  Eigen::Vector4d q_WT = Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Jaw width of that sample, metres; NaN in a minimal trace.
  double grip_width = std::numeric_limits<double>::quiet_NaN();
  /// Gripper encoder reading, counts.
  double grip_counts = 0.0;
  /// +1 when the gripper closes at this sample (counts drop by at least the threshold), -1 when it
  /// opens, 0 otherwise.
  int grip_event = 0;
  /// Ground truth of the raw sample, when the trace has it.
  std::optional<trace::BoKind> label;
  std::optional<int> group;
};

/// The filtered trace: kept vectors in time order.
struct FilteredTrace {
  std::vector<FilteredVector> vectors;
  /// The TCP at the trace's first sample (after smoothing; metres): where the first vector's
  /// movement starts. Zero for an empty trace.
  Eigen::Vector3d p_origin_W = Eigen::Vector3d::Zero();
  /// Number of raw samples of the trace it came from.
  int raw_sample_count = 0;

  /// True when every vector has a label (and there is at least one).
  bool HasLabels() const;
  /// The labels of all vectors; requires HasLabels() (aborts otherwise).
  std::vector<trace::BoKind> Labels() const;
};

/// Filters `trace` (see the file comment). Throws ConfigError when an option is out of range
/// (negative thresholds, angle outside [0, pi], non-positive max step or smoothing weight).
/// An empty trace gives an empty result.
FilteredTrace FilterTrace(const trace::Trace& trace, const FilterOptions& options = {});

/// Whittaker smoother: the n x 3 positions z minimizing |y - z|^2 + lambda |D2 z|^2, where D2 takes
/// second differences along the rows; solves the banded SPD system (I + lambda D2' D2) z = y with
/// CHOLMOD. `positions` is n x 3 (metres); n < 3 or lambda == 0 returns the input. Requires
/// lambda >= 0.
Eigen::MatrixX3d SmoothPositions(const Eigen::MatrixX3d& positions, double lambda);

/// The same solve with a dense Eigen LDLT (reference for tests; O(n^3)).
Eigen::MatrixX3d SmoothPositionsDense(const Eigen::MatrixX3d& positions, double lambda);

}  // namespace rpd::analysis
