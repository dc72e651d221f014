#pragma once

// The decoding steps that turn per-vector labels or activations into BO segments, and the BO
// sequence with its parameters (seed Figure 8; the value type trace::BoSequence) built from them.
//
// BO graph (seed Figure 4), as states with the gripper free or holding:
//   transfer(free) -> approach(free) -> grip -> depart(holding) -> transfer(holding)
//   -> approach(holding) -> ungrip -> depart(free) -> transfer(free) ...
//   plus the interaction loop approach(holding) -> depart(holding) (the held object touches
//   another one without being released).
// A demonstration starts free with a transfer or an approach.

#include <vector>

#include <Eigen/Core>

#include "framework/analysis/filter.h"
#include "framework/trace/bo_kind.h"
#include "framework/trace/bo_sequence.h"

namespace rpd::analysis {

/// A run of vectors [first, last] (indices into the filtered trace, inclusive) of one BO.
struct BoSegment {
  trace::BoKind kind = trace::BoKind::kTransfer;
  int first = 0;
  int last = 0;
  int length() const { return last - first + 1; }
  bool operator==(const BoSegment&) const = default;
};

/// Runs of equal labels. Empty labels give no segments.
std::vector<BoSegment> SegmentsFromLabels(const std::vector<trace::BoKind>& labels);

/// Per-vector labels of `segments` (which must tile 0..n-1 in order; aborts otherwise).
std::vector<trace::BoKind> LabelsFromSegments(const std::vector<BoSegment>& segments, int n);

/// The BOs of `segments` of `filtered` (segments tile the trace; aborts otherwise), as seed
/// Figure 8 instantiates them: start = the position of the vector before the segment (the first
/// vector's own for the first BO), i.e. where the previous BO ended; end = the position at its
/// last vector; yaw (trace::ToolYaw), grip width and counts at its last vector; raw sample and
/// vector spans; group unknown (-1). Print them with trace::FormatBoSequence.
std::vector<trace::DemoBo> InstantiateSegments(const FilteredTrace& filtered,
                                               const std::vector<BoSegment>& segments);

/// Heuristic post-processing of per-vector labels along the BO graph (the seed's "heuristics
/// about possible operation sequences"), in this order:
///  1. a run shorter than `min_run` vectors between two runs of the same kind takes that kind,
///     unless it is a grip/ungrip run that contains a gripper event;
///  2. a grip/ungrip run is made grip when the gripper is free and ungrip when it holds;
///  3. an approach directly followed by a depart gets the missing grip/ungrip inserted: the vectors
///     with a gripper event at the junction, or else the approach's last vector;
///  4. a transfer directly followed by grip/ungrip: the transfer's last vector becomes the
///     missing approach (when the transfer has at least two vectors);
///  5. equal neighbours merge.
/// `grip_events` has one entry per vector (FilteredVector::grip_event). Returns segments tiling
/// the trace.
std::vector<BoSegment> PostProcessLabels(const std::vector<trace::BoKind>& labels,
                                         const std::vector<int>& grip_events, int min_run);

/// Viterbi decoding constrained by the BO graph: the best path through the graph's states given
/// per-vector log-scores `log_scores` (N x 5, column = BoIndex), where staying in a state costs 0
/// and moving along an edge costs `switch_penalty` (>= 0). Starts at transfer(free) or
/// approach(free); ends at depart(free) or transfer(free) when the trace is long enough to get
/// there, else at the best state. Returns segments tiling the trace (empty for N = 0).
std::vector<BoSegment> ViterbiDecode(const Eigen::MatrixXd& log_scores, double switch_penalty);

}  // namespace rpd::analysis
