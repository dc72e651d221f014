#pragma once

// What every metric of a trial means, for the reports: which metrics are rates (proportions of
// counted events, summarized by a Wilson score interval over the pooled counts) and which are
// values (summarized by the mean and a Student-t interval over the trials), their short labels for
// the compact tables and figures, and the default headline of an experiment. The pipeline
// (pipeline.cc) records the metrics; the dialog cost table adds dialog_questions, dialog_items
// and dialog_corrections. experiments/README.md lists the same catalogue.

#include <string>
#include <string_view>
#include <vector>

namespace rpd::experiment {

enum class MetricKind {
  kRate,   ///< a proportion in [0, 1] of counted events (successes among worlds, ...)
  kValue,  ///< any other number (counts, lengths, times, scores)
};

struct MetricInfo {
  std::string name;
  MetricKind kind = MetricKind::kValue;
  /// Rates: the metric holding each trial's number of events (the rate's denominator); empty
  /// when the rate is one event per trial (a 0/1 outcome such as `induced`).
  std::string denominator;
  std::string label;  ///< short column label ("success (feasible)")
  std::string help;   ///< one line: what it measures
};

/// Every metric rpd records, in pipeline order (demonstration, segmentation, induction,
/// execution, dialog).
const std::vector<MetricInfo>& MetricCatalogue();

/// The names of MetricCatalogue(), in order (the choices of `report.headline`).
std::vector<std::string> MetricNames();

/// The catalogue entry of `name`, or nullptr for a metric the catalogue does not know (it is
/// then reported as a value under its own name).
const MetricInfo* FindMetric(std::string_view name);

/// The default headline metrics (`report.headline` empty): success in feasible worlds, correct
/// refusals and dialog questions, preceded by the segmentation frame accuracy and the review's
/// edits when the results hold them (an experiment with a segmenter); those of them in `recorded`
/// (the metric names the results hold), or all of `recorded` when it holds none of them.
std::vector<std::string> DefaultHeadline(const std::vector<std::string>& recorded);

/// The 95 % Wilson score interval of a proportion: `successes` of `events` (events > 0, 0 <=
/// successes <= events; non-integer counts are accepted, for pooled fractional counts). Returns
/// (lo, hi) with 0 <= lo <= successes / events <= hi <= 1; lo is exactly 0 for 0 successes and hi
/// exactly 1 for events successes.
struct WilsonInterval {
  double lo = 0.0;
  double hi = 0.0;
};
WilsonInterval Wilson95(double successes, double events);

/// The 0.975 quantile of the standard normal distribution (z of a two-sided 95 % interval).
inline constexpr double kZ975 = 1.959963984540054;

}  // namespace rpd::experiment
