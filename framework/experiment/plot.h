#pragma once

// Figures from a results table through PLplot (cairo devices: PNG and SVG). One figure per metric:
// the metric's mean with its 95 % confidence interval against the first group-by path (a line per
// system when the path's values are numbers — success against oracle noise, learning curves —
// and grouped bars otherwise — the segmenter comparison).

#include <string>
#include <vector>

#include "framework/experiment/report.h"

namespace rpd::experiment {

/// Draws every metric of `table` into `out_dir`/METRIC.png and METRIC.svg (the folder is created).
/// Returns the files written. Throws IoError when a file cannot be written and ConfigError when
/// the table has nothing to plot.
std::vector<std::string> PlotTable(const Table& table, const std::string& out_dir,
                                   const std::string& title);

}  // namespace rpd::experiment
