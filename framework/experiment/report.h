#pragma once

// Tables from a results database (the table step reads only stored results, never reruns): one row
// per (cell, system) with the mean and the 95 % confidence interval of each metric over the cell's
// trials (Student t, n - 1 degrees of freedom), the trial count, crashed trials and failed
// outcomes; and a second table of failures by class. Markdown, CSV or LaTeX. The trials
// themselves (seeds, world seeds, status) as one row each.

#include <map>
#include <string>
#include <vector>

#include "framework/experiment/results_db.h"

namespace rpd::experiment {

/// Mean, half-width of the 95 % confidence interval (0 when n < 2) and n.
struct Summary {
  double mean = 0.0;
  double ci95 = 0.0;
  int n = 0;
};

/// Summary of `values` (empty: n = 0).
Summary Summarize(const std::vector<double>& values);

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

/// Aggregates the database per (cell, system). `group_by` defaults to the sweep paths, `metrics`
/// to every recorded metric (sorted).
Table BuildTable(const ResultsDb& db, std::vector<std::string> group_by = {},
                 std::vector<std::string> metrics = {});

/// "md", "csv" or "latex"; throws ConfigError for another format.
std::string FormatTable(const Table& table, const std::string& format);

/// One row per stored trial (`rpd table RESULTS --trials`): cell, cell key, trial, seed, world
/// seed (the seed of its test worlds: `rpd worlds --seed`), status and error. "md" or "csv";
/// throws ConfigError for another format.
std::string FormatTrials(const ResultsDb& db, const std::string& format);

}  // namespace rpd::experiment
