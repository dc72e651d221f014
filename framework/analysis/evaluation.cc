#include "framework/analysis/evaluation.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "framework/analysis/synthetic_traces.h"
#include "framework/core/error.h"
#include "framework/trace/trace_io.h"

namespace rpd::analysis {

std::vector<NamedTrace> ReadTraceDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(fmt::format("{}: not a folder", dir));
  std::vector<std::string> paths;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".csv") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) throw IoError(fmt::format("{}: no trace (*.csv) in the folder", dir));
  std::vector<NamedTrace> out;
  for (const std::string& p : paths) out.push_back({p, trace::ReadTrace(p)});
  return out;
}

std::vector<FilteredTrace> FilterAll(const std::vector<NamedTrace>& traces,
                                     const FilterOptions& options) {
  std::vector<FilteredTrace> out;
  for (const NamedTrace& t : traces) out.push_back(FilterTrace(t.trace, options));
  return out;
}

SegmentContext ContextOf(const trace::Trace& trace) {
  SegmentContext context;
  if (trace.metadata.extra.contains("object_positions")) {
    context.object_positions = ObjectPositionsFromMetadata(trace.metadata);
  }
  return context;
}

Evaluation EvaluateSegmenter(const SegmenterModel& model, const std::vector<NamedTrace>& traces) {
  Evaluation evaluation;
  for (const NamedTrace& t : traces) {
    const FilteredTrace filtered = FilterTrace(t.trace, model.config.filter);
    if (!filtered.HasLabels()) {
      throw DataError(
          fmt::format("{}: the trace has no ground-truth labels to evaluate against", t.path));
    }
    const std::vector<trace::BoKind> truth = filtered.Labels();
    std::vector<int> samples;
    for (const FilteredVector& v : filtered.vectors) samples.push_back(v.sample);
    const SegmentationResult result = Segment(model, filtered, ContextOf(t.trace));
    if (result.ok) {
      evaluation.counts.Add(CountSegmentation(result.labels, truth, samples));
    } else {
      evaluation.failures.push_back(fmt::format("{}: {}", t.path, result.reason));
      // no prediction: every frame wrong, every true segment missed
      SegmentationCounts c = CountSegmentation(truth, truth, samples);
      c.correct = 0;
      c.correct_per_bo.fill(0);
      for (int th = 0; th < 3; ++th) {
        for (int k = 0; k < trace::kNumBoKinds; ++k) {
          c.fn[th][k] += c.tp[th][k];
          c.tp[th][k] = 0;
          c.fp[th][k] = 0;
        }
      }
      c.edit_sum = 0;
      c.exact = 0;
      evaluation.counts.Add(c);
    }
  }
  return evaluation;
}

}  // namespace rpd::analysis
