#pragma once

// Data-set level helpers: reading a folder of traces, evaluating a segmenter on them.

#include <string>
#include <vector>

#include "framework/analysis/metrics.h"
#include "framework/analysis/segmenter.h"
#include "framework/trace/trace.h"

namespace rpd::analysis {

struct NamedTrace {
  std::string path;
  trace::Trace trace;
};

/// Every "*.csv" in `dir` (not recursive), sorted by file name, read with trace::ReadTrace.
/// Throws IoError when `dir` is not a folder or has no CSV file, and the reader's errors.
std::vector<NamedTrace> ReadTraceDirectory(const std::string& dir);

/// Filters every trace with `options`.
std::vector<FilteredTrace> FilterAll(const std::vector<NamedTrace>& traces,
                                     const FilterOptions& options);

/// The SegmentContext of a trace: object positions from its sidecar when present.
SegmentContext ContextOf(const trace::Trace& trace);

struct Evaluation {
  SegmentationCounts counts;
  /// Traces the segmenter refused (with reasons, "path: reason").
  std::vector<std::string> failures;
};

/// Filters each trace with the model's filter options, segments it and counts against its labels.
/// A failed segmentation counts every vector as wrong (predicted all transfer is NOT assumed: the
/// trace adds its frames and true segments with no predictions). Throws DataError for a trace
/// without labels.
Evaluation EvaluateSegmenter(const SegmenterModel& model, const std::vector<NamedTrace>& traces);

}  // namespace rpd::analysis
