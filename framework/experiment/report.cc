#include "framework/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"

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

Summary Summarize(const std::vector<double>& values) {
  Summary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  const double sd = std::sqrt(ss / (s.n - 1));
  s.ci95 = StudentT975(s.n - 1) * sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

Table BuildTable(const ResultsDb& db, std::vector<std::string> group_by,
                 std::vector<std::string> metrics) {
  const auto cells = db.Cells();
  if (group_by.empty() && !cells.empty()) {
    for (const auto& [path, value] : cells.front().parameters) group_by.push_back(path);
  }
  const auto trials = db.Trials();
  if (metrics.empty()) {
    std::set<std::string> names;
    for (const auto& t : trials) {
      for (const auto& s : t.result.systems) {
        for (const auto& [name, value] : s.metrics) names.insert(name);
      }
    }
    metrics.assign(names.begin(), names.end());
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
      std::map<std::string, std::vector<double>> values;
      for (const auto& t : trials) {
        if (t.cell != cell.index) continue;
        for (const auto& s : t.result.systems) {
          if (s.system != system) continue;
          for (const auto& [name, value] : s.metrics) values[name].push_back(value);
          row.failures += static_cast<int>(s.failures.size());
          for (const auto& f : s.failures) ++row.failure_classes[f.kind];
        }
      }
      for (const auto& name : metrics) row.metrics[name] = Summarize(values[name]);
      table.rows.push_back(std::move(row));
    }
  }
  return table;
}

std::string FormatTable(const Table& table, const std::string& format) {
  if (format != "md" && format != "csv" && format != "latex") {
    throw ConfigError(fmt::format("--format: expected one of [md, csv, latex]; got '{}'", format));
  }
  std::vector<std::string> header = table.group_by;
  header.push_back("system");
  header.push_back("trials");
  header.push_back("crashed");
  header.push_back("failures");
  for (const auto& m : table.metrics) {
    if (format == "csv") {
      header.push_back(m + "_mean");
      header.push_back(m + "_ci95");
      header.push_back(m + "_n");
    } else {
      header.push_back(m);
    }
  }
  std::vector<std::vector<std::string>> body;
  for (const auto& row : table.rows) {
    std::vector<std::string> cells = row.group;
    cells.push_back(row.system);
    cells.push_back(std::to_string(row.trials));
    cells.push_back(std::to_string(row.crashed));
    cells.push_back(std::to_string(row.failures));
    for (const auto& m : table.metrics) {
      const Summary& s = row.metrics.at(m);
      if (format == "csv") {
        cells.push_back(s.n ? fmt::format("{}", s.mean) : "");
        cells.push_back(s.n > 1 ? fmt::format("{}", s.ci95) : "");
        cells.push_back(std::to_string(s.n));
      } else if (s.n == 0) {
        cells.push_back("-");
      } else if (s.n == 1) {
        cells.push_back(FormatNumber(s.mean));
      } else {
        cells.push_back(fmt::format("{} {} {}", FormatNumber(s.mean),
                                    format == "latex" ? "$\\pm$" : "±", FormatNumber(s.ci95)));
      }
    }
    body.push_back(std::move(cells));
  }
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
    for (std::size_t i = 0; i < header.size(); ++i)
      out += i < table.group_by.size() + 1 ? "---|" : "---:|";
    out += "\n";
    for (const auto& r : body) out += line(r);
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
    for (std::size_t i = 0; i < header.size(); ++i)
      out += i < table.group_by.size() + 1 ? "l" : "r";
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
  }
  // failures by class, when there are any
  std::set<std::string> classes;
  for (const auto& row : table.rows) {
    for (const auto& [k, n] : row.failure_classes) classes.insert(k);
  }
  if (!classes.empty() && format != "csv") {
    out += format == "md" ? "\nFailures by class:\n\n" : "\n% failures by class\n";
    Table f;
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
