#include "framework/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/logging.h"
#include "framework/experiment/metric_catalogue.h"

namespace rpd::experiment {

namespace {

// continued fraction of the incomplete beta function (modified Lentz)
double BetaContinuedFraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

// regularized incomplete beta I_x(a, b)
double IncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log(1.0 - x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

// P(T <= t) for Student's t with nu degrees of freedom, t >= 0
double StudentCdf(double t, double nu) {
  const double x = nu / (nu + t * t);
  return 1.0 - 0.5 * IncompleteBeta(nu / 2.0, 0.5, x);
}

std::string FormatNumber(double x) {
  if (x != 0.0 && (std::abs(x) >= 1e5 || std::abs(x) < 1e-3)) return fmt::format("{:.3g}", x);
  return fmt::format("{:.3f}", x);
}

std::string Escape(const std::string& s, const std::string& format) {
  std::string out;
  for (char c : s) {
    if (format == "latex" && (c == '_' || c == '%' || c == '&' || c == '#')) out += '\\';
    if (format == "md" && c == '|') out += '\\';
    out += c;
  }
  if (format == "csv" && s.find_first_of(",\"\n") != std::string::npos) {
    std::string quoted = "\"";
    for (char c : s) {
      if (c == '"') quoted += '"';
      quoted += c;
    }
    return quoted + "\"";
  }
  return out;
}

}  // namespace

double StudentT975(int dof) {
  RPD_DEMAND(dof >= 1, "StudentT975: dof must be >= 1");
  double lo = 0.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (StudentCdf(mid, dof) < 0.975) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

namespace {

constexpr const char* kDialogMetrics[] = {"dialog_questions", "dialog_items", "dialog_corrections"};

// a system's metrics in one trial, with the dialog cost of systems that ran an induction
std::map<std::string, double> TrialMetrics(const SystemResult& s) {
  std::map<std::string, double> m = s.metrics;
  if (m.contains("induced")) {
    m[kDialogMetrics[0]] = s.dialog_cost.questions;
    m[kDialogMetrics[1]] = s.dialog_cost.items;
    m[kDialogMetrics[2]] = s.dialog_cost.corrections;
  }
  return m;
}

std::string FormatRateNumber(double x) { return fmt::format("{:.2f}", x); }

std::string IntervalName(IntervalKind k) {
  switch (k) {
    case IntervalKind::kNone:
      return "";
    case IntervalKind::kStudentT:
      return "t";
    case IntervalKind::kWilson:
      return "wilson";
    case IntervalKind::kWilsonOverTrials:
      return "wilson_trials";
  }
  return "";
}

// greedy word wrap at `width` columns, every line starting with `prefix`; a "%" stays with the
// number before it
std::string Wrap(const std::string& text, std::size_t width, const std::string& prefix = "") {
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(start, end - start);
    if (!word.empty() && (word[0] == '%' || word.rfind("\\%", 0) == 0) && !words.empty()) {
      words.back() += " " + word;
    } else if (!word.empty()) {
      words.push_back(word);
    }
    start = end + 1;
  }
  std::string out, line = prefix;
  for (const std::string& word : words) {
    if (line.size() > prefix.size() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line = prefix;
    }
    if (line.size() > prefix.size()) line += ' ';
    line += word;
  }
  if (line.size() > prefix.size()) out += line + "\n";
  return out;
}

// "Rates (a, b): ...; values (c): ..." for the metrics of `table`
std::string Legend(const Table& table, TableStyle style, bool* over_trials) {
  std::vector<std::string> rates, values;
  *over_trials = false;
  for (const auto& m : table.metrics) {
    bool rate = false;
    for (const auto& row : table.rows) {
      const Summary& s = row.metrics.at(m);
      rate = rate || s.rate;
      *over_trials = *over_trials || s.interval == IntervalKind::kWilsonOverTrials;
    }
    if (!rate) {
      const MetricInfo* info = FindMetric(m);
      rate = info && info->kind == MetricKind::kRate;
    }
    (rate ? rates : values).push_back(style == TableStyle::kHeadline ? MetricLabel(m) : m);
  }
  std::string out;
  if (!rates.empty()) {
    out += fmt::format(
        "Rates ({}): pooled proportion of their events over the trials [95 % Wilson score "
        "interval].",
        fmt::join(rates, ", "));
  }
  if (!values.empty()) {
    if (!out.empty()) out += " ";
    out += fmt::format(
        "Values ({}): mean ± half-width of the 95 % Student-t interval over the "
        "trials.",
        fmt::join(values, ", "));
  }
  if (*over_trials) {
    out +=
        " *: the results do not record the rate's events per trial; each trial counts as one "
        "event (approximate).";
  }
  return out;
}

}  // namespace

Summary Summarize(const std::vector<double>& values) {
  Summary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  s.lo = s.hi = s.mean;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  const double sd = std::sqrt(ss / (s.n - 1));
  s.ci95 = StudentT975(s.n - 1) * sd / std::sqrt(static_cast<double>(s.n));
  s.lo = s.mean - s.ci95;
  s.hi = s.mean + s.ci95;
  s.interval = IntervalKind::kStudentT;
  return s;
}

Summary SummarizeRate(const std::vector<double>& rates, const std::vector<double>& events,
                      bool one_per_trial) {
  RPD_DEMAND(events.empty() || events.size() == rates.size(),
             "SummarizeRate: one event count per trial");
  Summary s;
  s.rate = true;
  s.n = static_cast<int>(rates.size());
  if (one_per_trial || events.empty()) {
    for (double r : rates) s.successes += std::clamp(r, 0.0, 1.0);
    s.events = s.n;
  } else {
    for (std::size_t i = 0; i < rates.size(); ++i) {
      const double e = std::max(0.0, events[i]);
      s.successes += std::clamp(std::round(rates[i] * e), 0.0, e);
      s.events += e;
    }
  }
  if (s.events <= 0.0) return s;
  s.mean = s.successes / s.events;
  const WilsonInterval w = Wilson95(s.successes, s.events);
  s.lo = w.lo;
  s.hi = w.hi;
  s.interval =
      one_per_trial || !events.empty() ? IntervalKind::kWilson : IntervalKind::kWilsonOverTrials;
  return s;
}

std::vector<std::string> RecordedMetrics(const ResultsDb& db) {
  std::set<std::string> names;
  for (const auto& t : db.Trials()) {
    for (const auto& s : t.result.systems) {
      for (const auto& [name, value] : TrialMetrics(s)) names.insert(name);
    }
  }
  std::vector<std::string> out;
  for (const MetricInfo& m : MetricCatalogue()) {
    if (names.erase(m.name)) out.push_back(m.name);
  }
  out.insert(out.end(), names.begin(), names.end());
  return out;
}

ReportSettings StoredReportSettings(const ResultsDb& db) {
  const auto cells = db.Cells();
  if (cells.empty()) return {};
  try {
    return core::LoadYamlString<ExperimentConfig>(cells.front().config, db.path()).report;
  } catch (const Error& e) {
    core::Logger().warn("{}: the stored config does not read ({}); default report settings",
                        db.path(), e.what());
    return {};
  }
}

std::vector<std::string> HeadlineMetrics(const ResultsDb& db, const ReportSettings& report) {
  const std::vector<std::string> recorded = RecordedMetrics(db);
  if (report.headline.empty()) return DefaultHeadline(recorded);
  std::vector<std::string> out;
  for (const auto& m : report.headline) {
    if (std::find(recorded.begin(), recorded.end(), m) != recorded.end()) {
      out.push_back(m);
    } else {
      core::Logger().warn("{}: report.headline: metric '{}' is not in the results; left out",
                          db.path(), m);
    }
  }
  return out;
}

std::string MetricLabel(const std::string& metric) {
  const MetricInfo* info = FindMetric(metric);
  return info ? info->label : metric;
}

Table BuildTable(const ResultsDb& db, std::vector<std::string> group_by,
                 std::vector<std::string> metrics) {
  const auto cells = db.Cells();
  if (group_by.empty() && !cells.empty()) {
    for (const auto& [path, value] : cells.front().parameters) group_by.push_back(path);
  }
  const auto trials = db.Trials();
  const std::vector<std::string> recorded = RecordedMetrics(db);
  if (metrics.empty()) {
    metrics = recorded;
  } else {
    for (const auto& m : metrics) {
      if (std::find(recorded.begin(), recorded.end(), m) == recorded.end()) {
        throw ConfigError(fmt::format("{}: metric '{}' is not in the results; they hold [{}]",
                                      db.path(), m, fmt::join(recorded, ", ")));
      }
    }
  }
  Table table;
  table.group_by = group_by;
  table.metrics = metrics;
  for (const auto& cell : cells) {
    std::vector<std::string> group;
    for (const auto& path : group_by) {
      std::string value = "";
      for (const auto& [p, v] : cell.parameters) {
        if (p == path) value = v;
      }
      group.push_back(value);
    }
    // systems in first-seen order
    std::vector<std::string> systems;
    int cell_trials = 0, cell_crashed = 0;
    for (const auto& t : trials) {
      if (t.cell != cell.index) continue;
      ++cell_trials;
      cell_crashed += t.result.crashed;
      for (const auto& s : t.result.systems) {
        if (std::find(systems.begin(), systems.end(), s.system) == systems.end()) {
          systems.push_back(s.system);
        }
      }
    }
    if (systems.empty() && cell_trials > 0) systems.push_back("");
    for (const auto& system : systems) {
      TableRow row;
      row.group = group;
      row.system = system;
      row.trials = cell_trials;
      row.crashed = cell_crashed;
      // each trial's metrics of this system
      std::vector<std::map<std::string, double>> per_trial;
      for (const auto& t : trials) {
        if (t.cell != cell.index) continue;
        for (const auto& s : t.result.systems) {
          if (s.system != system) continue;
          per_trial.push_back(TrialMetrics(s));
          row.failures += static_cast<int>(s.failures.size());
          for (const auto& f : s.failures) ++row.failure_classes[f.kind];
        }
      }
      for (const auto& name : metrics) {
        const MetricInfo* info = FindMetric(name);
        std::vector<double> values, events;
        bool events_known = info && info->kind == MetricKind::kRate && !info->denominator.empty();
        for (const auto& m : per_trial) {
          const auto it = m.find(name);
          if (it == m.end()) continue;
          values.push_back(it->second);
          if (!events_known) continue;
          const auto d = m.find(info->denominator);
          if (d == m.end()) {
            events_known = false;
          } else {
            events.push_back(d->second);
          }
        }
        if (info && info->kind == MetricKind::kRate) {
          if (!events_known) events.clear();
          row.metrics[name] = SummarizeRate(values, events, info->denominator.empty());
        } else {
          row.metrics[name] = Summarize(values);
        }
      }
      table.rows.push_back(std::move(row));
    }
  }
  return table;
}

std::string FormatSummary(const Summary& s) {
  if (s.n == 0) return "-";
  if (s.rate) {
    if (s.interval == IntervalKind::kNone) return "-";
    return fmt::format("{} [{}, {}]{}", FormatRateNumber(s.mean), FormatRateNumber(s.lo),
                       FormatRateNumber(s.hi),
                       s.interval == IntervalKind::kWilsonOverTrials ? "*" : "");
  }
  if (s.n == 1) return FormatNumber(s.mean);
  return fmt::format("{} ± {}", FormatNumber(s.mean), FormatNumber(s.ci95));
}

std::string FormatTable(const Table& table, const std::string& format, TableStyle style) {
  if (format != "md" && format != "csv" && format != "latex") {
    throw ConfigError(fmt::format("--format: expected one of [md, csv, latex]; got '{}'", format));
  }
  const bool full = style == TableStyle::kFull;
  bool any_crashed = false;
  for (const auto& row : table.rows) any_crashed = any_crashed || row.crashed > 0;
  std::vector<std::string> header = table.group_by;
  header.push_back("system");
  header.push_back("trials");
  if (full || any_crashed) header.push_back("crashed");
  if (full) header.push_back("failures");
  const std::size_t text_columns = table.group_by.size() + 1;
  for (const auto& m : table.metrics) {
    if (format == "csv") {
      for (const char* suffix : {"_mean", "_lo", "_hi", "_n", "_events", "_interval"}) {
        header.push_back(m + suffix);
      }
    } else {
      header.push_back(full ? m : MetricLabel(m));
    }
  }
  std::vector<std::vector<std::string>> body;
  for (const auto& row : table.rows) {
    std::vector<std::string> cells = row.group;
    cells.push_back(row.system);
    cells.push_back(std::to_string(row.trials));
    if (full || any_crashed) cells.push_back(std::to_string(row.crashed));
    if (full) cells.push_back(std::to_string(row.failures));
    for (const auto& m : table.metrics) {
      const Summary& s = row.metrics.at(m);
      if (format == "csv") {
        const bool defined = s.n > 0 && (!s.rate || s.events > 0);
        const bool interval = s.interval != IntervalKind::kNone;
        cells.push_back(defined ? fmt::format("{}", s.mean) : "");
        cells.push_back(interval ? fmt::format("{}", s.lo) : "");
        cells.push_back(interval ? fmt::format("{}", s.hi) : "");
        cells.push_back(std::to_string(s.n));
        cells.push_back(s.rate ? fmt::format("{}", s.events) : "");
        cells.push_back(IntervalName(s.interval));
      } else {
        std::string text = FormatSummary(s);
        if (format == "latex") {
          const auto pm = text.find("±");
          if (pm != std::string::npos) text.replace(pm, std::string("±").size(), "$\\pm$");
        }
        cells.push_back(text);
      }
    }
    body.push_back(std::move(cells));
  }
  bool over_trials = false;
  const std::string legend = Legend(table, style, &over_trials);
  std::string out;
  if (format == "md") {
    const auto line = [&](const std::vector<std::string>& cells) {
      std::string l = "|";
      for (const auto& c : cells) {
        l += " ";
        l += Escape(c, format);
        l += " |";
      }
      return l + "\n";
    };
    out += line(header);
    out += "|";
    for (std::size_t i = 0; i < header.size(); ++i) out += i < text_columns ? "---|" : "---:|";
    out += "\n";
    for (const auto& r : body) out += line(r);
    if (!legend.empty()) out += "\n" + Wrap(legend, 100);
  } else if (format == "csv") {
    const auto line = [&](const std::vector<std::string>& cells) {
      std::string l;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) l += ",";
        l += Escape(cells[i], format);
      }
      return l + "\n";
    };
    out += line(header);
    for (const auto& r : body) out += line(r);
  } else {
    out += "\\begin{tabular}{";
    for (std::size_t i = 0; i < header.size(); ++i) out += i < text_columns ? "l" : "r";
    out += "}\n\\hline\n";
    const auto line = [&](const std::vector<std::string>& cells) {
      std::string l;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) l += " & ";
        l += cells[i].find("$\\pm$") != std::string::npos ? cells[i] : Escape(cells[i], format);
      }
      return l + " \\\\\n";
    };
    out += line(header);
    out += "\\hline\n";
    for (const auto& r : body) out += line(r);
    out += "\\hline\n\\end{tabular}\n";
    if (!legend.empty()) {
      std::string text = Escape(legend, format);
      for (std::size_t p = text.find("±"); p != std::string::npos; p = text.find("±", p)) {
        text.replace(p, std::string("±").size(), "$\\pm$");
      }
      out += "\n\\par\\smallskip\n{\\footnotesize\n" + Wrap(text, 100) + "}\n";
    }
  }
  // failures by class, when there are any
  std::set<std::string> classes;
  for (const auto& row : table.rows) {
    for (const auto& [k, n] : row.failure_classes) classes.insert(k);
  }
  if (full && !classes.empty() && format != "csv") {
    out += format == "md" ? "\nFailures by class:\n\n" : "\n% failures by class\n";
    std::vector<std::string> h = table.group_by;
    h.push_back("system");
    for (const auto& c : classes) h.push_back(c);
    if (format == "md") {
      std::string l = "|";
      for (const auto& c : h) l += fmt::format(" {} |", Escape(c, format));
      out += l + "\n|";
      for (std::size_t i = 0; i < h.size(); ++i) out += "---|";
      out += "\n";
      for (const auto& row : table.rows) {
        std::string r = "|";
        for (const auto& g : row.group) r += fmt::format(" {} |", Escape(g, format));
        r += fmt::format(" {} |", Escape(row.system, format));
        for (const auto& c : classes) {
          const auto it = row.failure_classes.find(c);
          r += fmt::format(" {} |", it == row.failure_classes.end() ? 0 : it->second);
        }
        out += r + "\n";
      }
    } else {
      out += fmt::format("\\begin{{tabular}}{{{}}}\n\\hline\n", std::string(h.size(), 'l'));
      std::string l;
      for (std::size_t i = 0; i < h.size(); ++i) {
        if (i) l += " & ";
        l += Escape(h[i], format);
      }
      out += l + " \\\\\n\\hline\n";
      for (const auto& row : table.rows) {
        std::string r;
        for (const auto& g : row.group) r += Escape(g, format) + " & ";
        r += Escape(row.system, format);
        for (const auto& c : classes) {
          const auto it = row.failure_classes.find(c);
          r += fmt::format(" & {}", it == row.failure_classes.end() ? 0 : it->second);
        }
        out += r + " \\\\\n";
      }
      out += "\\hline\n\\end{tabular}\n";
    }
  }
  return out;
}

std::string FormatTrials(const ResultsDb& db, const std::string& format) {
  if (format != "md" && format != "csv") {
    throw ConfigError(fmt::format("trials table: expected one of [md, csv]; got '{}'", format));
  }
  std::map<int, std::string> keys;
  for (const auto& c : db.Cells()) keys[c.index] = c.key;
  const std::vector<std::string> header = {"cell",       "key",    "trial", "seed",
                                           "world_seed", "status", "error"};
  std::vector<std::vector<std::string>> rows;
  for (const StoredTrial& t : db.Trials()) {
    rows.push_back({std::to_string(t.cell), keys[t.cell], std::to_string(t.trial),
                    std::to_string(t.seed), std::to_string(t.result.world_seed),
                    t.result.crashed ? "crashed" : "ok", t.result.error});
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string l = format == "md" ? "|" : "";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (format == "md") {
        std::string cell = cells[i];
        std::replace(cell.begin(), cell.end(), '\n', ' ');  // one row a line
        l += fmt::format(" {} |", Escape(cell, format));
      } else {
        l += fmt::format("{}{}", i ? "," : "", Escape(cells[i], format));
      }
    }
    return l + "\n";
  };
  out += line(header);
  if (format == "md") out += "|---:|---|---:|---:|---:|---|---|\n";
  for (const auto& r : rows) out += line(r);
  return out;
}

}  // namespace rpd::experiment
