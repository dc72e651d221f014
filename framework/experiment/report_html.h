#pragma once

// `rpd report RESULTS -o report.html`: one self-contained page for a results database. It holds
// the experiment's config, its provenance, the headline table, every figure (SVG images embedded
// as data URIs), the full table, the failure classes (counts per class and system, each count
// linking to the failures of that class, each failure linking to its trial's row) and a table of
// every trial. The page is XHTML (well-formed XML, served as HTML5): inline CSS, no scripts, no
// external references.

#include <string>
#include <vector>

#include "framework/experiment/report.h"
#include "framework/experiment/results_db.h"

namespace rpd::experiment {

/// A figure of the page: the metric it shows and its SVG document.
struct HtmlFigure {
  std::string metric;
  std::string svg;
};

struct HtmlReportOptions {
  /// Every metric gets a figure (default: the headline metrics only).
  bool all_figures = false;
};

/// The page for `db`, with `figures` embedded in their order. Pure: reads the database only.
/// `report`: the report settings to use (default: those stored with the results).
std::string FormatHtmlReport(const ResultsDb& db, const std::vector<HtmlFigure>& figures,
                             const ReportSettings* report = nullptr);

/// Draws the figures (plot.h; none when rpd was built without PLplot) into a temporary folder
/// beside `out_path`, formats the page and writes it atomically to `out_path`. Throws IoError
/// when the page cannot be written.
void WriteHtmlReport(const ResultsDb& db, const std::string& out_path,
                     const HtmlReportOptions& options = {});

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace rpd::experiment
