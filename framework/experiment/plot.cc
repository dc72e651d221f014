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
#include "framework/experiment/metric_catalogue.h"

#ifdef RPD_HAVE_PLPLOT
#include <plplot/plstream.h>
#endif

namespace rpd::experiment {

namespace fs = std::filesystem;

namespace {

std::optional<double> AsNumber(const std::string& s) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

// the x values: the first group-by column (or "all" without one)
std::vector<std::string> Categories(const Table& table) {
  std::vector<std::string> categories;
  for (const auto& row : table.rows) {
    const std::string v = row.group.empty() ? "all" : row.group.front();
    if (std::find(categories.begin(), categories.end(), v) == categories.end()) {
      categories.push_back(v);
    }
  }
  return categories;
}

}  // namespace

FigureKind FigureKindOf(const Table& table) {
  const std::vector<std::string> categories = Categories(table);
  if (table.group_by.empty() || categories.size() < 2) return FigureKind::kBarsPerSystem;
  const bool numeric = std::all_of(categories.begin(), categories.end(),
                                   [](const std::string& c) { return AsNumber(c).has_value(); });
  return numeric ? FigureKind::kLinesWithBands : FigureKind::kGroupedBars;
}

#ifdef RPD_HAVE_PLPLOT
namespace {

// white background, black axes, then a colour-blind-safe palette (Okabe & Ito); entry 15 is
// reused for translucent bands
constexpr int kColours = 7;
constexpr PLINT kRed[16] = {255, 0, 0, 230, 86, 0, 240, 213, 204, 0, 0, 0, 0, 0, 0, 0};
constexpr PLINT kGreen[16] = {255, 0, 114, 159, 180, 158, 228, 94, 121, 0, 0, 0, 0, 0, 0, 0};
constexpr PLINT kBlue[16] = {255, 0, 178, 0, 233, 115, 66, 0, 167, 0, 0, 0, 0, 0, 0, 0};
constexpr PLINT kBandColour = 15;

PLINT SeriesColour(std::size_t k) { return 2 + static_cast<PLINT>(k % kColours); }

// one line or set of bars: a system, with the values of the group-by paths after the first
struct Series {
  std::string name;
  std::vector<double> x, mean, lo, hi;
};

struct Figure {
  FigureKind kind = FigureKind::kBarsPerSystem;
  std::string title, x_label, y_label;
  bool rate = false;
  std::vector<std::string> categories;  // bars: the x labels
  std::vector<Series> series;
};

void Draw(const std::string& device, const std::string& file, const Figure& f) {
  plstream pls;
  pls.sdev(device.c_str());
  pls.sfnam(file.c_str());
  pls.spage(0, 0, 960, 560, 0, 0);
  pls.scmap0(kRed, kGreen, kBlue, 16);
  pls.init();
  pls.adv(0);
  pls.schr(0, 0.9);

  const bool lines = f.kind == FigureKind::kLinesWithBands;
  const bool legend = f.kind != FigureKind::kBarsPerSystem && !f.series.empty();
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = 0.0, ymax = f.rate ? 1.0 : -std::numeric_limits<double>::infinity();
  for (const auto& s : f.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.lo[i]);
      ymax = std::max(ymax, s.hi[i]);
    }
  }
  if (!lines) {
    xmin = -0.5;
    xmax = static_cast<double>(f.categories.size()) - 0.5;
  } else {
    const double pad = 0.04 * (xmax - xmin);
    xmin -= pad;
    xmax += pad;
  }
  if (!(ymax > ymin)) ymax = ymin + 1.0;
  ymax += (f.rate ? 0.05 : 0.08) * (ymax - ymin);

  // the plot area leaves the right part to the legend: a quarter, more for long series names
  // (about 0.8 % of the width per character at this text size, and the line sample)
  std::size_t longest = 0;
  for (const auto& s : f.series) longest = std::max(longest, s.name.size());
  const double right = std::max(0.45, std::min(0.7, 0.95 - (0.06 + 0.0078 * longest)));
  pls.col0(1);
  pls.vpor(0.1, legend ? right : 0.95, 0.15, 0.9);
  pls.wind(xmin, xmax, ymin, ymax);
  pls.box(lines ? "bcnst" : "bc", 0, 0, "bcnstv", 0, 0);
  pls.lab(f.x_label.c_str(), f.y_label.c_str(), f.title.c_str());
  if (!lines) {
    const double n = static_cast<double>(f.categories.size());
    for (std::size_t i = 0; i < f.categories.size(); ++i) {
      pls.mtex("b", 1.5, (static_cast<double>(i) + 0.5) / n, 0.5, f.categories[i].c_str());
    }
  }

  const double group_width = 0.8;
  const double bar_width =
      f.kind == FigureKind::kBarsPerSystem
          ? group_width
          : group_width / static_cast<double>(std::max<std::size_t>(1, f.series.size()));
  for (std::size_t k = 0; k < f.series.size(); ++k) {
    const Series& s = f.series[k];
    const PLINT colour = SeriesColour(k);
    if (lines) {
      // the band: the interval's polygon, translucent, under the line
      std::vector<double> bx(s.x.begin(), s.x.end()), by(s.hi.begin(), s.hi.end());
      bx.insert(bx.end(), s.x.rbegin(), s.x.rend());
      by.insert(by.end(), s.lo.rbegin(), s.lo.rend());
      pls.scol0a(kBandColour, kRed[colour], kGreen[colour], kBlue[colour], 0.22);
      pls.col0(kBandColour);
      if (s.x.size() > 1) pls.fill(static_cast<PLINT>(bx.size()), bx.data(), by.data());
      pls.col0(colour);
      pls.width(2.0);
      pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.mean.data());
      pls.poin(static_cast<PLINT>(s.x.size()), s.x.data(), s.mean.data(), 17);
      if (s.x.size() == 1) pls.erry(1, s.x.data(), s.lo.data(), s.hi.data());
      continue;
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double left = f.kind == FigureKind::kBarsPerSystem
                              ? s.x[i] - group_width / 2
                              : s.x[i] - group_width / 2 + bar_width * static_cast<double>(k);
      const double base = std::max(ymin, 0.0);
      const double bx[] = {left, left + bar_width * 0.9, left + bar_width * 0.9, left};
      const double by[] = {base, base, s.mean[i], s.mean[i]};
      pls.col0(colour);
      pls.fill(4, bx, by);
      const double cx[] = {left + bar_width * 0.45};
      const double lo[] = {s.lo[i]};
      const double hi[] = {s.hi[i]};
      pls.col0(1);
      pls.width(1.5);
      pls.erry(1, cx, lo, hi);
    }
  }

  if (legend) {
    const PLINT n = static_cast<PLINT>(f.series.size());
    std::vector<PLINT> opts(n, lines ? PL_LEGEND_LINE : PL_LEGEND_COLOR_BOX);
    std::vector<PLINT> colours(n), text_colours(n, 1), patterns(n, 0), styles(n, 1);
    std::vector<PLFLT> scales(n, 0.8), widths(n, 2.0);
    std::vector<const char*> text(n);
    for (PLINT k = 0; k < n; ++k) {
      colours[k] = SeriesColour(static_cast<std::size_t>(k));
      text[k] = f.series[k].name.c_str();
    }
    PLFLT width = 0.0, height = 0.0;
    pls.legend(&width, &height, PL_LEGEND_BACKGROUND,
               PL_POSITION_OUTSIDE | PL_POSITION_RIGHT | PL_POSITION_VIEWPORT, 0.02, 0.0, 0.06, 0,
               1, 1, 0, 0, n, opts.data(), 0.8, 0.8, 2.0, 0.0, text_colours.data(), text.data(),
               colours.data(), patterns.data(), scales.data(), widths.data(), colours.data(),
               styles.data(), widths.data(), nullptr, nullptr, nullptr, nullptr);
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
  const FigureKind kind = FigureKindOf(table);
  const std::vector<std::string> categories =
      kind == FigureKind::kBarsPerSystem ? std::vector<std::string>{} : Categories(table);
  std::vector<std::string> systems;
  for (const auto& row : table.rows) {
    if (std::find(systems.begin(), systems.end(), row.system) == systems.end()) {
      systems.push_back(row.system);
    }
  }
  std::vector<std::string> written;
  for (const std::string& metric : table.metrics) {
    Figure f;
    f.kind = kind;
    f.title = title;
    const MetricInfo* info = FindMetric(metric);
    f.rate = info && info->kind == MetricKind::kRate;
    f.y_label = fmt::format("{} ({})", MetricLabel(metric),
                            f.rate ? "95 % Wilson interval" : "mean, 95 % t interval");
    if (kind == FigureKind::kBarsPerSystem) {
      f.x_label = "system";
      f.categories = systems;
    } else {
      f.x_label = table.group_by.front();
      f.categories = categories;
    }
    for (const auto& row : table.rows) {
      const Summary& s = row.metrics.at(metric);
      if (s.n == 0 || (s.rate && s.events <= 0.0)) continue;
      // the series: bars per system have one series; otherwise the system and the values of the
      // other group-by paths
      std::string name = kind == FigureKind::kBarsPerSystem ? std::string("all") : row.system;
      for (std::size_t g = 1; g < row.group.size(); ++g) {
        // the path's last component names the value (kind=tdnn, not segmenter.kind=tdnn)
        const std::string& path = table.group_by[g];
        const std::size_t dot = path.rfind('.');
        name += fmt::format(", {}={}", dot == std::string::npos ? path : path.substr(dot + 1),
                            row.group[g]);
      }
      auto it = std::find_if(f.series.begin(), f.series.end(),
                             [&](const Series& x) { return x.name == name; });
      if (it == f.series.end()) {
        f.series.push_back(Series{name, {}, {}, {}, {}});
        it = f.series.end() - 1;
      }
      double x = 0.0;
      if (kind == FigureKind::kBarsPerSystem) {
        x = static_cast<double>(std::find(systems.begin(), systems.end(), row.system) -
                                systems.begin());
      } else {
        const std::string c = row.group.front();
        x = kind == FigureKind::kLinesWithBands
                ? *AsNumber(c)
                : static_cast<double>(std::find(categories.begin(), categories.end(), c) -
                                      categories.begin());
      }
      it->x.push_back(x);
      it->mean.push_back(s.mean);
      it->lo.push_back(s.lo);
      it->hi.push_back(s.hi);
    }
    if (f.series.empty()) continue;
    // bars per system: one colour per bar, so split the single series per system
    if (kind == FigureKind::kBarsPerSystem) {
      std::vector<Series> per_system(systems.size());
      const Series all = f.series.front();
      for (std::size_t i = 0; i < all.x.size(); ++i) {
        Series& s = per_system[static_cast<std::size_t>(all.x[i])];
        s.name = systems[static_cast<std::size_t>(all.x[i])];
        s.x.push_back(all.x[i]);
        s.mean.push_back(all.mean[i]);
        s.lo.push_back(all.lo[i]);
        s.hi.push_back(all.hi[i]);
      }
      f.series = per_system;
    }
    // lines: in increasing x
    for (auto& s : f.series) {
      std::vector<std::size_t> order(s.x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.x[a] < s.x[b]; });
      Series sorted{s.name, {}, {}, {}, {}};
      for (auto i : order) {
        sorted.x.push_back(s.x[i]);
        sorted.mean.push_back(s.mean[i]);
        sorted.lo.push_back(s.lo[i]);
        sorted.hi.push_back(s.hi[i]);
      }
      s = sorted;
    }
    for (const auto& [device, ext] : {std::pair<std::string, std::string>{"pngcairo", "png"},
                                      std::pair<std::string, std::string>{"svgcairo", "svg"}}) {
      const std::string file =
          core::JoinUnder(out_dir, fmt::format("{}.{}", metric, ext), "metric");
      std::error_code ec;
      fs::remove(file, ec);
      Draw(device, file, f);
      if (!fs::exists(file) || fs::file_size(file) == 0) {
        throw IoError(fmt::format("{}: PLplot wrote nothing", file));
      }
      written.push_back(file);
    }
  }
  return written;
#endif
}

}  // namespace rpd::experiment
