#pragma once

// Tables from a results database (the table step reads only stored results, never reruns): one row
// per (cell, system) with a summary of each metric over the cell's trials, the trial count,
// crashed trials and failed outcomes; and a second table of failures by class. Markdown, CSV or
// LaTeX, as the full table (every metric) or the compact headline table (the few metrics that
// answer the experiment's question, `report.headline`).
//
// Rates (metric_catalogue.h: proportions of counted events) are summarized by the pooled
// proportion of their events over the cell's trials with a 95 % Wilson score interval, which stays
// inside [0, 1]; every other metric by its mean over the trials with a 95 % Student-t interval
// (n - 1 degrees of freedom).
//
// The trials themselves (seeds, world seeds, status) as one row each.

#include <map>
#include <string>
#include <vector>

#include "framework/experiment/experiment_config.h"
#include "framework/experiment/results_db.h"

namespace rpd::experiment {

enum class IntervalKind {
  kNone,      ///< no interval (n < 2 for a value, no events for a rate)
  kStudentT,  ///< mean ± t(0.975, n - 1) s / sqrt(n)
  kWilson,    ///< Wilson score interval of the pooled counts
  /// Wilson score interval with one event per trial: a rate whose per-trial event count is not
  /// recorded (results stored before its denominator metric existed); approximate, and marked.
  kWilsonOverTrials,
};

/// A metric summarized over a cell's trials.
struct Summary {
  /// Values: the mean over the trials. Rates: the pooled proportion successes / events.
  double mean = 0.0;
  /// Values: the half-width of the 95 % t interval (0 when n < 2). Rates: 0 (see lo, hi).
  double ci95 = 0.0;
  double lo = 0.0;  ///< lower bound of the 95 % interval (= mean without an interval)
  double hi = 0.0;  ///< upper bound
  int n = 0;        ///< trials that recorded the metric
  IntervalKind interval = IntervalKind::kNone;
  double successes = 0.0;  ///< rates: pooled successes
  double events = 0.0;     ///< rates: pooled events (0: the rate is undefined, shown as "-")
  bool rate = false;
};

/// Mean and t interval of `values` (empty: n = 0).
Summary Summarize(const std::vector<double>& values);

/// A rate pooled over trials: trial i contributed `rates[i]` of `events[i]` events (its successes
/// are rates[i] * events[i], rounded to an integer). `events` empty: the per-trial event count is
/// unknown, and each trial counts as one event with rates[i] successes (kWilsonOverTrials).
/// `one_per_trial`: the rate is a 0/1 outcome of each trial (kWilson, one event per trial).
Summary SummarizeRate(const std::vector<double>& rates, const std::vector<double>& events,
                      bool one_per_trial = false);

/// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (by bisection on the
/// regularized incomplete beta function).
double StudentT975(int dof);

/// One aggregated row.
struct TableRow {
  std::vector<std::string> group;  // values of the group-by paths
  std::string system;
  int trials = 0;
  int crashed = 0;
  int failures = 0;
  std::map<std::string, Summary> metrics;
  std::map<std::string, int> failure_classes;
};

struct Table {
  std::vector<std::string> group_by;  // column names of `group`
  std::vector<std::string> metrics;   // metric columns, in order
  std::vector<TableRow> rows;
};

/// Every metric the database holds, in catalogue order (metric_catalogue.h), then unknown ones
/// sorted; the dialog cost as dialog_questions, dialog_items, dialog_corrections.
std::vector<std::string> RecordedMetrics(const ResultsDb& db);

/// Aggregates the database per (cell, system). `group_by` defaults to the sweep paths, `metrics`
/// to RecordedMetrics(db). Throws ConfigError for a metric the database does not hold (naming the
/// ones it does).
Table BuildTable(const ResultsDb& db, std::vector<std::string> group_by = {},
                 std::vector<std::string> metrics = {});

/// The headline metrics of a results database: `report.headline` of its config when set, else
/// DefaultHeadline(RecordedMetrics(db)); those the database does not hold are left out.
std::vector<std::string> HeadlineMetrics(const ResultsDb& db, const ReportSettings& report);

/// The experiment's report settings as stored in the database (the config's `report:`), or the
/// defaults for a database without a config.
ReportSettings StoredReportSettings(const ResultsDb& db);

enum class TableStyle {
  kFull,      ///< every column under the metric's name, trials, crashed and failure counts
  kHeadline,  ///< short labels, the trial count (and crashed trials when there are any)
};

/// "md", "csv" or "latex"; throws ConfigError for another format. Markdown and LaTeX end with a
/// legend saying which columns are rates (Wilson) and which values (t), then the failures by
/// class (the full style only).
std::string FormatTable(const Table& table, const std::string& format,
                        TableStyle style = TableStyle::kFull);

/// The text of one summary as the Markdown table prints it ("0.83 [0.64, 0.93]", "2.000 ±
/// 0.500", "-").
std::string FormatSummary(const Summary& s);

/// The column label of a metric in the headline style (its catalogue label, or its name).
std::string MetricLabel(const std::string& metric);

/// One row per stored trial (`rpd table RESULTS --trials`): cell, cell key, trial, seed, world
/// seed (the seed of its test worlds: `rpd worlds --seed`), status and error. "md" or "csv";
/// throws ConfigError for another format.
std::string FormatTrials(const ResultsDb& db, const std::string& format);

}  // namespace rpd::experiment
