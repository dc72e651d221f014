#include "framework/demo/trace_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "framework/core/error.h"

#ifdef RPD_HAVE_PLPLOT
#include <plplot/plstream.h>
#endif

namespace rpd::demo {

bool PlottingAvailable() {
#ifdef RPD_HAVE_PLPLOT
  return true;
#else
  return false;
#endif
}

#ifdef RPD_HAVE_PLPLOT
namespace {

using trace::BoKind;

// colour map 0 indices
enum Colour {
  kBackground = 0,
  kInk = 1,
  kX = 2,
  kY = 3,
  kZ = 4,
  kClose = 5,
  kOpen = 6,
  kSpan0 = 7,  // + BoIndex
};

struct Rgb {
  int r, g, b;
};
constexpr Rgb kSpanColours[trace::kNumBoKinds] = {
    {232, 236, 246},  // transfer: pale blue
    {205, 205, 205},  // approach: grey, as in the seed's Figure 9
    {222, 240, 222},  // depart: pale green
    {255, 226, 196},  // grip: pale orange
    {234, 222, 247},  // ungrip: pale violet
};

struct Event {
  double t;
  bool close;
};

std::vector<Event> GripperEvents(const trace::Trace& trace) {
  std::vector<Event> events;
  const auto& s = trace.samples;
  const bool has_button = !s.empty() && !std::isnan(s.front().bowl_grip);
  for (size_t i = 1; i < s.size(); ++i) {
    if (has_button) {
      if (s[i].bowl_grip != s[i - 1].bowl_grip) {
        events.push_back({s[i].t, s[i].bowl_grip > s[i - 1].bowl_grip});
      }
    } else {
      // encoder: the start of a change in direction
      const double d = s[i].grip_counts - s[i - 1].grip_counts;
      const double before = i >= 2 ? s[i - 1].grip_counts - s[i - 2].grip_counts : 0.0;
      if (d != 0.0 && (before == 0.0 || (d > 0) != (before > 0))) {
        events.push_back({s[i - 1].t, d < 0});
      }
    }
  }
  return events;
}

}  // namespace

void PlotTrace(const trace::Trace& trace, const std::string& out_path,
               const TracePlotOptions& options) {
  namespace fs = std::filesystem;
  const std::string ext = fs::path(out_path).extension().string();
  const char* device = ext == ".png" ? "pngcairo" : ext == ".svg" ? "svgcairo" : nullptr;
  if (device == nullptr) {
    throw ConfigError(fmt::format("{}: expected an output file ending in .png or .svg", out_path));
  }
  const auto& s = trace.samples;
  if (s.size() < 2) {
    throw ConfigError(
        fmt::format("{}: a trace needs at least 2 samples to plot; got {}", out_path, s.size()));
  }
  std::vector<double> t(s.size()), x(s.size()), y(s.size()), z(s.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < s.size(); ++i) {
    t[i] = s[i].t;
    x[i] = 1000.0 * s[i].p_WT.x();
    y[i] = 1000.0 * s[i].p_WT.y();
    z[i] = 1000.0 * s[i].p_WT.z();
    lo = std::min({lo, x[i], y[i], z[i]});
    hi = std::max({hi, x[i], y[i], z[i]});
  }
  const double pad = std::max(5.0, 0.06 * (hi - lo));
  lo -= pad;
  hi += 2.5 * pad;  // room for the span names
  const double t0 = t.front(), t1 = t.back();

  // draw into a temporary file next to the target, then rename (no partial plots)
  const std::string tmp = out_path + ".tmp" + ext;
  {
    auto pls = std::make_unique<plstream>();
    pls->sdev(device);
    pls->sfnam(tmp.c_str());
    pls->spage(0.0, 0.0, options.width_px, options.height_px, 0, 0);
    pls->scolbg(255, 255, 255);
    pls->init();
    pls->scol0(kInk, 0, 0, 0);
    pls->scol0(kX, 31, 119, 180);
    pls->scol0(kY, 214, 39, 40);
    pls->scol0(kZ, 120, 190, 90);  // the lightest curve, as in the seed
    pls->scol0(kClose, 200, 95, 0);
    pls->scol0(kOpen, 110, 60, 170);
    for (int k = 0; k < trace::kNumBoKinds; ++k) {
      pls->scol0(kSpan0 + k, kSpanColours[k].r, kSpanColours[k].g, kSpanColours[k].b);
    }
    pls->adv(0);
    pls->vpor(0.075, 0.98, 0.12, 0.90);
    pls->wind(t0, t1, lo, hi);
    pls->schr(0.0, 0.9);

    // labelled BO spans, shaded, with their names
    if (trace.HasLabels()) {
      size_t first = 0;
      for (size_t i = 1; i <= s.size(); ++i) {
        if (i < s.size() && s[i].label == s[first].label && s[i].group == s[first].group) continue;
        const double a = s[first].t;
        const double b = i < s.size() ? s[i].t : t1;
        const int k = trace::BoIndex(*s[first].label);
        const double px[4] = {a, b, b, a}, py[4] = {lo, lo, hi, hi};
        pls->col0(kSpan0 + k);
        pls->fill(4, px, py);
        const std::string_view name = trace::BoName(*s[first].label);
        const std::string text = (b - a) > 0.045 * (t1 - t0)
                                     ? std::string(name)
                                     : std::string(1, static_cast<char>(std::toupper(name[0])));
        pls->col0(kInk);
        pls->schr(0.0, 0.7);
        pls->ptex(0.5 * (a + b), hi - 0.6 * pad, 1.0, 0.0, 0.5, text.c_str());
        pls->schr(0.0, 0.9);
        first = i;
      }
    }

    // gripper events
    pls->width(1.5);
    for (const Event& e : GripperEvents(trace)) {
      pls->col0(e.close ? kClose : kOpen);
      pls->lsty(2);
      pls->join(e.t, lo, e.t, hi - 1.2 * pad);
    }
    pls->lsty(1);

    // the tool's coordinates
    pls->col0(kInk);
    pls->width(1.0);
    pls->box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls->width(2.0);
    pls->col0(kX);
    pls->line(static_cast<int>(t.size()), t.data(), x.data());
    pls->col0(kY);
    pls->line(static_cast<int>(t.size()), t.data(), y.data());
    pls->col0(kZ);
    pls->width(2.6);
    pls->line(static_cast<int>(t.size()), t.data(), z.data());
    pls->width(1.0);

    pls->col0(kInk);
    pls->lab("time [s]", "TCP position [mm]", "");
    std::string title = options.title;
    if (title.empty()) {
      const trace::TraceMetadata& m = trace.metadata;
      title = m.scenario.empty()
                  ? fs::path(out_path).stem().string()
                  : fmt::format("{}  seed {}  profile {}", m.scenario, m.seed, m.profile);
    }
    pls->mtex("t", 1.2, 0.0, 0.0, title.c_str());
    // legend along the top
    const struct {
      int colour;
      const char* text;
    } legend[] = {{kX, "x"}, {kY, "y"}, {kZ, "z"}, {kClose, "close"}, {kOpen, "open"}};
    double pos = 0.72;
    for (const auto& item : legend) {
      pls->col0(item.colour);
      pls->mtex("t", 1.2, pos, 0.0, item.text);
      pos += 0.055;
    }
  }  // the stream is closed (file written) here
  std::error_code ec;
  fs::rename(tmp, out_path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(fmt::format("{}: cannot write the plot", out_path));
  }
}

#else

void PlotTrace(const trace::Trace&, const std::string& out_path, const TracePlotOptions&) {
  throw Error(fmt::format("{}: rpd was built without PLplot (libplplot-dev)", out_path));
}

#endif

}  // namespace rpd::demo
