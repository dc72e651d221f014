#include "framework/analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

std::vector<BoKind> KindsOf(const std::vector<BoSegment>& segments) {
  std::vector<BoKind> kinds;
  for (const BoSegment& s : segments) kinds.push_back(s.kind);
  return kinds;
}

double Iou(const BoSegment& a, const BoSegment& b) {
  const int inter = std::min(a.last, b.last) - std::max(a.first, b.first) + 1;
  if (inter <= 0) return 0;
  const int uni = std::max(a.last, b.last) - std::min(a.first, b.first) + 1;
  return static_cast<double>(inter) / uni;
}

double Ratio(double num, double den) {
  return den > 0 ? num / den : std::numeric_limits<double>::quiet_NaN();
}

double F1(long tp, long fp, long fn) {
  if (tp + fp + fn == 0) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * tp / (2.0 * tp + fp + fn);
}

std::string Percent(double v) { return std::isnan(v) ? "n/a" : fmt::format("{:.1f}", 100 * v); }

}  // namespace

void SegmentationCounts::Add(const SegmentationCounts& o) {
  frames += o.frames;
  correct += o.correct;
  for (int k = 0; k < trace::kNumBoKinds; ++k) {
    frames_per_bo[k] += o.frames_per_bo[k];
    correct_per_bo[k] += o.correct_per_bo[k];
    boundary_error_sum_per_bo[k] += o.boundary_error_sum_per_bo[k];
    boundaries_per_bo[k] += o.boundaries_per_bo[k];
    for (int t = 0; t < 3; ++t) {
      tp[t][k] += o.tp[t][k];
      fp[t][k] += o.fp[t][k];
      fn[t][k] += o.fn[t][k];
    }
  }
  traces += o.traces;
  edit_sum += o.edit_sum;
  exact += o.exact;
  boundary_error_sum += o.boundary_error_sum;
  boundaries += o.boundaries;
}

int EditDistance(const std::vector<BoKind>& a, const std::vector<BoKind>& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

SegmentationCounts CountSegmentation(const std::vector<BoKind>& predicted,
                                     const std::vector<BoKind>& truth,
                                     const std::vector<int>& samples) {
  RPD_DEMAND(predicted.size() == truth.size() && truth.size() == samples.size(),
             "CountSegmentation: lengths differ");
  SegmentationCounts c;
  c.traces = 1;
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    const int k = trace::BoIndex(truth[i]);
    ++c.frames;
    ++c.frames_per_bo[k];
    if (predicted[i] == truth[i]) {
      ++c.correct;
      ++c.correct_per_bo[k];
    }
  }
  const std::vector<BoSegment> ps = SegmentsFromLabels(predicted);
  const std::vector<BoSegment> ts = SegmentsFromLabels(truth);
  const std::vector<BoKind> pk = KindsOf(ps), tk = KindsOf(ts);
  const size_t longest = std::max(pk.size(), tk.size());
  c.edit_sum = longest == 0 ? 100.0
                            : 100.0 * (1.0 - static_cast<double>(EditDistance(pk, tk)) /
                                                 static_cast<double>(longest));
  c.exact = pk == tk ? 1 : 0;

  for (int t = 0; t < 3; ++t) {
    std::vector<bool> matched(ts.size(), false);
    for (const BoSegment& p : ps) {
      double best = 0;
      int arg = -1;
      for (size_t j = 0; j < ts.size(); ++j) {
        if (matched[j] || ts[j].kind != p.kind) continue;
        const double iou = Iou(p, ts[j]);
        if (iou > best) {
          best = iou;
          arg = static_cast<int>(j);
        }
      }
      const int k = trace::BoIndex(p.kind);
      if (arg >= 0 && best >= kF1Thresholds[t]) {
        matched[arg] = true;
        ++c.tp[t][k];
      } else {
        ++c.fp[t][k];
      }
    }
    for (size_t j = 0; j < ts.size(); ++j) {
      if (!matched[j]) ++c.fn[t][trace::BoIndex(ts[j].kind)];
    }
  }

  // boundaries in raw samples
  std::vector<int> predicted_boundaries;
  for (size_t j = 1; j < ps.size(); ++j) predicted_boundaries.push_back(samples[ps[j].first]);
  for (size_t j = 1; j < ts.size(); ++j) {
    const int b = samples[ts[j].first];
    double err;
    if (predicted_boundaries.empty()) {
      err = std::min(b - samples.front(), samples.back() - b);
    } else {
      int best = std::numeric_limits<int>::max();
      for (int q : predicted_boundaries) best = std::min(best, std::abs(q - b));
      err = best;
    }
    const int k = trace::BoIndex(ts[j].kind);
    c.boundary_error_sum += err;
    ++c.boundaries;
    c.boundary_error_sum_per_bo[k] += err;
    ++c.boundaries_per_bo[k];
  }
  return c;
}

SegmentationMetrics ComputeMetrics(const SegmentationCounts& c) {
  SegmentationMetrics m;
  m.traces = c.traces;
  m.frame_accuracy = Ratio(c.correct, c.frames);
  for (int k = 0; k < trace::kNumBoKinds; ++k) {
    m.frame_accuracy_per_bo[k] = Ratio(c.correct_per_bo[k], c.frames_per_bo[k]);
    m.boundary_error_per_bo[k] = Ratio(c.boundary_error_sum_per_bo[k], c.boundaries_per_bo[k]);
  }
  for (int t = 0; t < 3; ++t) {
    long tp = 0, fp = 0, fn = 0;
    for (int k = 0; k < trace::kNumBoKinds; ++k) {
      tp += c.tp[t][k];
      fp += c.fp[t][k];
      fn += c.fn[t][k];
      m.f1_per_bo[t][k] = F1(c.tp[t][k], c.fp[t][k], c.fn[t][k]);
    }
    m.f1[t] = F1(tp, fp, fn);
  }
  m.edit_score = Ratio(c.edit_sum, c.traces);
  m.exact_match = Ratio(c.exact, c.traces);
  m.boundary_error =
      c.boundaries > 0 ? c.boundary_error_sum / static_cast<double>(c.boundaries) : 0;
  return m;
}

std::string FormatMetricsTable(
    const std::vector<std::pair<std::string, SegmentationMetrics>>& rows) {
  std::string out =
      "| segmenter | traces | frame acc % | edit | F1@10 % | F1@25 % | F1@50 % | exact % | "
      "boundary err (samples) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [name, m] : rows) {
    out += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {} | {} | {:.2f} |\n", name, m.traces,
                       Percent(m.frame_accuracy), m.edit_score, Percent(m.f1[0]), Percent(m.f1[1]),
                       Percent(m.f1[2]), Percent(m.exact_match), m.boundary_error);
  }
  return out;
}

std::string FormatPerBoTable(const SegmentationMetrics& m) {
  std::string out =
      "| BO | frame acc % | F1@10 % | F1@25 % | F1@50 % | boundary err (samples) |\n"
      "|---|---:|---:|---:|---:|---:|\n";
  for (trace::BoKind kind : trace::kAllBoKinds) {
    const int k = trace::BoIndex(kind);
    const double be = m.boundary_error_per_bo[k];
    out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", trace::BoName(kind),
                       Percent(m.frame_accuracy_per_bo[k]), Percent(m.f1_per_bo[0][k]),
                       Percent(m.f1_per_bo[1][k]), Percent(m.f1_per_bo[2][k]),
                       std::isnan(be) ? std::string("n/a") : fmt::format("{:.2f}", be));
  }
  return out;
}

}  // namespace rpd::analysis
