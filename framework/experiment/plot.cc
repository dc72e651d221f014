#include "framework/experiment/plot.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/safe_path.h"

#ifdef RPD_HAVE_PLPLOT
#include <plplot/plstream.h>
#endif

namespace rpd::experiment {

namespace fs = std::filesystem;

bool PlottingAvailable() {
#ifdef RPD_HAVE_PLPLOT
  return true;
#else
  return false;
#endif
}

#ifdef RPD_HAVE_PLPLOT
namespace {

std::optional<double> AsNumber(const std::string& s) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

// a colour-blind-safe palette (Okabe & Ito) after white background and black axes
constexpr PLINT kRed[] = {255, 0, 230, 86, 0, 240, 0, 213, 204};
constexpr PLINT kGreen[] = {255, 0, 159, 180, 158, 228, 114, 94, 121};
constexpr PLINT kBlue[] = {255, 0, 0, 233, 115, 66, 178, 0, 167};
constexpr int kColours = 7;

struct Series {
  std::string system;
  std::vector<std::string> labels;
  std::vector<double> x, mean, lo, hi;
};

void Draw(const std::string& device, const std::string& file, const std::string& metric,
          const std::string& x_label, const std::string& title, const std::vector<Series>& series,
          bool numeric_x, const std::vector<std::string>& categories) {
  plstream pls;
  pls.sdev(device.c_str());
  pls.sfnam(file.c_str());
  pls.spage(0, 0, 900, 600, 0, 0);
  pls.scmap0(kRed, kGreen, kBlue, 2 + kColours);
  pls.scolbg(255, 255, 255);
  pls.init();
  pls.adv(0);
  pls.schr(0, 1.0);

  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for (const auto& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.lo[i]);
      ymax = std::max(ymax, s.hi[i]);
    }
  }
  if (!numeric_x) {
    xmin = -0.5;
    xmax = static_cast<double>(categories.size()) - 0.5;
  } else if (xmin == xmax) {
    xmin -= 0.5;
    xmax += 0.5;
  } else {
    const double pad = 0.05 * (xmax - xmin);
    xmin -= pad;
    xmax += pad;
  }
  ymin = std::min(ymin, 0.0);
  if (ymax <= ymin) ymax = ymin + 1.0;
  ymax += 0.12 * (ymax - ymin);  // room for the legend

  pls.col0(1);
  pls.vpor(0.12, 0.95, 0.15, 0.9);
  pls.wind(xmin, xmax, ymin, ymax);
  pls.box(numeric_x ? "bcnst" : "bc", 0, 0, "bcnstv", 0, 0);
  pls.lab(x_label.c_str(), metric.c_str(), title.c_str());
  if (!numeric_x) {
    for (std::size_t i = 0; i < categories.size(); ++i) {
      pls.mtex("b", 1.5, (static_cast<double>(i) + 0.5) / static_cast<double>(categories.size()),
               0.5, categories[i].c_str());
    }
  }

  const double bar_group = 0.8;
  const double bar_width = bar_group / static_cast<double>(std::max<std::size_t>(1, series.size()));
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    pls.col0(2 + static_cast<PLINT>(k % kColours));
    pls.width(2.0);
    if (numeric_x) {
      pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.mean.data());
      pls.poin(static_cast<PLINT>(s.x.size()), s.x.data(), s.mean.data(), 17);
      pls.erry(static_cast<PLINT>(s.x.size()), s.x.data(), s.lo.data(), s.hi.data());
    } else {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double left = s.x[i] - bar_group / 2 + bar_width * static_cast<double>(k);
        const double bx[] = {left, left + bar_width * 0.9, left + bar_width * 0.9, left};
        const double by[] = {std::max(ymin, 0.0), std::max(ymin, 0.0), s.mean[i], s.mean[i]};
        pls.fill(4, bx, by);
        const double cx[] = {left + bar_width * 0.45};
        const double lo[] = {s.lo[i]};
        const double hi[] = {s.hi[i]};
        pls.col0(1);
        pls.erry(1, cx, lo, hi);
        pls.col0(2 + static_cast<PLINT>(k % kColours));
      }
    }
    // legend entry: a short line and the system's name at the top left
    const double lx0 = xmin + 0.03 * (xmax - xmin), lx1 = xmin + 0.08 * (xmax - xmin);
    const double ly = ymax - (0.04 + 0.05 * static_cast<double>(k)) * (ymax - ymin);
    const double lxs[] = {lx0, lx1}, lys[] = {ly, ly};
    pls.line(2, lxs, lys);
    pls.col0(1);
    pls.ptex(lx1 + 0.01 * (xmax - xmin), ly, 1.0, 0.0, 0.0, s.system.c_str());
  }
}

}  // namespace
#endif

std::vector<std::string> PlotTable(const Table& table, const std::string& out_dir,
                                   const std::string& title) {
#ifndef RPD_HAVE_PLPLOT
  (void)table;
  (void)out_dir;
  (void)title;
  throw ConfigError("rpd was built without PLplot (libplplot-dev); cannot plot");
#else
  if (table.rows.empty() || table.metrics.empty()) {
    throw ConfigError(fmt::format("{}: no results to plot", title));
  }
  fs::create_directories(out_dir);
  const std::string x_label = table.group_by.empty() ? "cell" : table.group_by.front();
  // x values: the first group-by column; numeric when every value parses as a number
  std::vector<std::string> categories;
  for (const auto& row : table.rows) {
    const std::string v = row.group.empty() ? "all" : row.group.front();
    if (std::find(categories.begin(), categories.end(), v) == categories.end()) {
      categories.push_back(v);
    }
  }
  const bool numeric_x = std::all_of(categories.begin(), categories.end(),
                                     [](const std::string& c) { return AsNumber(c).has_value(); });
  std::vector<std::string> written;
  for (const std::string& metric : table.metrics) {
    std::vector<Series> series;
    for (const auto& row : table.rows) {
      const Summary& s = row.metrics.at(metric);
      if (s.n == 0) continue;
      auto it = std::find_if(series.begin(), series.end(),
                             [&](const Series& x) { return x.system == row.system; });
      if (it == series.end()) {
        series.push_back(Series{row.system, {}, {}, {}, {}, {}});
        it = series.end() - 1;
      }
      const std::string c = row.group.empty() ? "all" : row.group.front();
      const double x =
          numeric_x ? *AsNumber(c)
                    : static_cast<double>(std::find(categories.begin(), categories.end(), c) -
                                          categories.begin());
      it->labels.push_back(c);
      it->x.push_back(x);
      it->mean.push_back(s.mean);
      it->lo.push_back(s.mean - s.ci95);
      it->hi.push_back(s.mean + s.ci95);
    }
    if (series.empty()) continue;
    for (const auto& [device, ext] : {std::pair<std::string, std::string>{"pngcairo", "png"},
                                      std::pair<std::string, std::string>{"svgcairo", "svg"}}) {
      const std::string file =
          core::JoinUnder(out_dir, fmt::format("{}.{}", metric, ext), "metric");
      Draw(device, file, metric, x_label, title, series, numeric_x, categories);
      if (!fs::exists(file)) throw IoError(fmt::format("{}: PLplot wrote nothing", file));
      written.push_back(file);
    }
  }
  return written;
#endif
}

}  // namespace rpd::experiment
