#pragma once

// Figures from a results table through PLplot (cairo devices: PNG and SVG), one per metric of the
// table (the caller picks them: the headline metrics by default, every metric with `rpd plot
// --all`). The figure's kind follows the sweep:
//   - a numeric first group-by path (oracle error rate, training demonstrations): a line per
//     system (and per value of the other group-by paths) with its 95 % interval as a shaded band;
//   - a categorical one (segmenter kind, scenario): grouped bars with interval whiskers;
//   - no sweep: one bar per system.
// Rates (metric_catalogue.h) are drawn on [0, 1] with their Wilson intervals, values with their
// t intervals. The legend sits to the right of the plot area, never over the data.

#include <string>
#include <vector>

#include "framework/experiment/report.h"

namespace rpd::experiment {

/// The figure kind PlotTable draws for `table`.
enum class FigureKind { kBarsPerSystem, kGroupedBars, kLinesWithBands };
FigureKind FigureKindOf(const Table& table);

/// Draws every metric of `table` into `out_dir`/METRIC.png and METRIC.svg (the folder is
/// created); a metric without any defined value is skipped. Returns the files written, PNG before
/// SVG per metric, in the table's metric order. Throws IoError when a file cannot be written and
/// ConfigError when the table has nothing to plot or rpd was built without PLplot.
std::vector<std::string> PlotTable(const Table& table, const std::string& out_dir,
                                   const std::string& title);

}  // namespace rpd::experiment
