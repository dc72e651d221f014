#pragma once

// Segmentation metrics, per trace and pooled over a data set, overall and per BO.
//
//   frame accuracy   correct vectors / vectors; per BO: correct / vectors whose true label is it
//   edit score       100 * (1 - Levenshtein(predicted BO sequence, true BO sequence) /
//                    max(lengths)) (Lea et al. 2016); 100 when both are empty; overall only
//   F1@tau           segmental F1 (Lea et al. 2017): a predicted segment is a true positive when
//   its
//                    IoU with a true segment of the same BO is >= tau and that true segment is not
//                    matched yet (predicted segments in order, each against its best-IoU unmatched
//                    true segment); tau in {0.10, 0.25, 0.50}; per BO: segments of that BO only
//   exact match      1 when the predicted BO sequence equals the true one, else 0
//   boundary error   for every true boundary (the first vector of every true segment but the
//                    first), the distance in raw samples (FilteredVector::sample) to the nearest
//                    predicted boundary (or to the trace's start / end when there is none); per BO:
//                    boundaries where a segment of that BO starts
// Pooled over traces: accuracies and F1 from summed counts; edit score, exact match and boundary
// error as means over traces (boundary error: over all boundaries).

#include <array>
#include <string>
#include <vector>

#include "framework/analysis/bo_sequence.h"
#include "framework/trace/bo_kind.h"

namespace rpd::analysis {

inline constexpr std::array<double, 3> kF1Thresholds = {0.10, 0.25, 0.50};

/// Counts that pool over traces.
struct SegmentationCounts {
  long frames = 0, correct = 0;
  std::array<long, trace::kNumBoKinds> frames_per_bo{}, correct_per_bo{};
  /// [threshold][bo]: true positives, false positives, false negatives
  std::array<std::array<long, trace::kNumBoKinds>, 3> tp{}, fp{}, fn{};
  int traces = 0;
  double edit_sum = 0;
  int exact = 0;
  double boundary_error_sum = 0;
  long boundaries = 0;
  std::array<double, trace::kNumBoKinds> boundary_error_sum_per_bo{};
  std::array<long, trace::kNumBoKinds> boundaries_per_bo{};

  /// Adds another set of counts.
  void Add(const SegmentationCounts& other);
};

/// The counts of one trace: `predicted` and `truth` per vector (same length), `samples` the raw
/// sample index of every vector (same length, increasing). Requires equal lengths.
SegmentationCounts CountSegmentation(const std::vector<trace::BoKind>& predicted,
                                     const std::vector<trace::BoKind>& truth,
                                     const std::vector<int>& samples);

/// Metric values from counts. A per-BO value without any frames / segments / boundaries is NaN.
struct SegmentationMetrics {
  double frame_accuracy = 0;  // fraction in [0, 1]
  std::array<double, trace::kNumBoKinds> frame_accuracy_per_bo{};
  double edit_score = 0;       // 0..100
  std::array<double, 3> f1{};  // fraction, per threshold
  std::array<std::array<double, trace::kNumBoKinds>, 3> f1_per_bo{};
  double exact_match = 0;     // fraction of traces
  double boundary_error = 0;  // raw samples
  std::array<double, trace::kNumBoKinds> boundary_error_per_bo{};
  int traces = 0;
};

SegmentationMetrics ComputeMetrics(const SegmentationCounts& counts);

/// Levenshtein distance between two BO sequences.
int EditDistance(const std::vector<trace::BoKind>& a, const std::vector<trace::BoKind>& b);

/// A Markdown table: one row per (name, metrics), columns frame acc %, edit, F1@10/25/50 %, exact
/// %, boundary error (samples).
std::string FormatMetricsTable(
    const std::vector<std::pair<std::string, SegmentationMetrics>>& rows);

/// A Markdown table of the per-BO values of `m` (frame accuracy %, F1@10/25/50 %, boundary error).
std::string FormatPerBoTable(const SegmentationMetrics& m);

}  // namespace rpd::analysis
