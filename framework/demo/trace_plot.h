#pragma once

// A trace as the seed's Figure 9 draws it: the tool's x, y and z over time (millimetres), the
// gripper events (button presses or encoder changes) as vertical lines, and the labelled BO spans
// shaded and named. Drawn with PLplot (pngcairo / svgcairo devices).

#include <string>

#include "framework/trace/trace.h"

namespace rpd::demo {

struct TracePlotOptions {
  int width_px = 1400;
  int height_px = 600;
  std::string title;  ///< default: "<scenario> seed <seed> (<profile>)" or the file name
};

/// Whether rpd was built with PLplot (otherwise PlotTrace and experiment::PlotTable throw): one
/// answer for every figure of rpd, since framework/demo and framework/experiment link PLplot under
/// the same condition.
bool PlottingAvailable();

/// Draws `trace` into `out_path`; the device follows the extension (.png: pngcairo, .svg:
/// svgcairo). Throws ConfigError for another extension or an empty trace, IoError when the file
/// cannot be written, and Error when rpd was built without PLplot.
void PlotTrace(const trace::Trace& trace, const std::string& out_path,
               const TracePlotOptions& options = {});

}  // namespace rpd::demo
