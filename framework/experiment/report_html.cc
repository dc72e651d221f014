#include "framework/experiment/report_html.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/demo/trace_plot.h"
#include "framework/experiment/metric_catalogue.h"
#include "framework/experiment/plot.h"

namespace rpd::experiment {

namespace fs = std::filesystem;

namespace {

// text and attribute values: the five XML specials
std::string Esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        // control characters other than tab and line ends are not allowed in XML
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += "?";
        } else {
          out += c;
        }
    }
  }
  return out;
}

// an id fragment: letters, digits, '-' and '_' kept, anything else '-'
std::string IdPart(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    out += keep ? c : '-';
  }
  return out.empty() ? "none" : out;
}

std::string TrialId(int cell, int trial) { return fmt::format("trial-{}-{}", cell, trial); }
std::string TrialSystemId(int cell, int trial, const std::string& system) {
  return fmt::format("trial-{}-{}-{}", cell, trial, IdPart(system));
}
std::string ClassId(const std::string& kind) { return "class-" + IdPart(kind); }

constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; }
th { background: #f2f2f2; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr:target { background: #fff3c4; }
h3:target { background: #fff3c4; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
pre { background: #f7f7f7; border: 1px solid #ddd; padding: 0.6em; overflow-x: auto; }
p.legend { font-size: 0.85em; color: #444; }
.crashed { color: #a00; }
div.wide { overflow-x: auto; }
)css";

// a results table as HTML (the headline or the full style)
std::string HtmlTable(const Table& table, TableStyle style) {
  std::string out = "<div class=\"wide\"><table>\n<thead><tr>";
  for (const auto& g : table.group_by) out += "<th>" + Esc(g) + "</th>";
  out += "<th>system</th><th>trials</th>";
  if (style == TableStyle::kFull) out += "<th>crashed</th><th>failures</th>";
  for (const auto& m : table.metrics) {
    const MetricInfo* info = FindMetric(m);
    const std::string title = info ? info->help : m;
    out += fmt::format("<th title=\"{}\">{}</th>", Esc(title),
                       Esc(style == TableStyle::kFull ? m : MetricLabel(m)));
  }
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (const auto& g : row.group) out += "<td>" + Esc(g) + "</td>";
    out += "<td>" + Esc(row.system) + "</td>";
    out += fmt::format("<td class=\"num\">{}</td>", row.trials);
    if (style == TableStyle::kFull) {
      out += fmt::format("<td class=\"num\">{}</td><td class=\"num\">{}</td>", row.crashed,
                         row.failures);
    }
    for (const auto& m : table.metrics) {
      const Summary& s = row.metrics.at(m);
      const std::string title =
          s.rate ? fmt::format("{:g} of {:g} events, {} trials", s.successes, s.events, s.n)
                 : fmt::format("{} trials", s.n);
      out +=
          fmt::format("<td class=\"num\" title=\"{}\">{}</td>", Esc(title), Esc(FormatSummary(s)));
    }
    out += "</tr>\n";
  }
  out += "</tbody>\n</table></div>\n";
  // the legend of the text formats (its last paragraph)
  const std::string md = FormatTable(table, "md", style);
  const auto blank = md.find("\n\n");
  if (blank != std::string::npos) {
    std::string legend = md.substr(blank + 2);
    const auto failures = legend.find("\n\nFailures by class:");
    if (failures != std::string::npos) legend = legend.substr(0, failures);
    std::replace(legend.begin(), legend.end(), '\n', ' ');
    out += "<p class=\"legend\">" + Esc(legend) + "</p>\n";
  }
  return out;
}

std::string FigureCaption(const Table& table, const std::string& metric) {
  const MetricInfo* info = FindMetric(metric);
  const bool rate = info && info->kind == MetricKind::kRate;
  std::string what;
  switch (FigureKindOf(table)) {
    case FigureKind::kLinesWithBands:
      what = fmt::format("over {}, a line per system with its 95 % {} interval as a band",
                         table.group_by.front(), rate ? "Wilson" : "t");
      break;
    case FigureKind::kGroupedBars:
      what = fmt::format("per {}, bars per system with 95 % {} intervals", table.group_by.front(),
                         rate ? "Wilson" : "t");
      break;
    case FigureKind::kBarsPerSystem:
      what = fmt::format("per system with 95 % {} intervals", rate ? "Wilson" : "t");
      break;
  }
  return fmt::format("{}{}: {}.", MetricLabel(metric), info ? " (" + info->help + ")" : "", what);
}

}  // namespace

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string FormatHtmlReport(const ResultsDb& db, const std::vector<HtmlFigure>& figures,
                             const ReportSettings* report) {
  const std::string name = db.Meta("experiment");
  const ReportSettings settings = report ? *report : StoredReportSettings(db);
  const std::vector<std::string> headline = HeadlineMetrics(db, settings);
  const Table headline_table = BuildTable(db, settings.group_by, headline);
  const Table full_table = BuildTable(db, settings.group_by, settings.metrics);
  const auto cells = db.Cells();
  const auto trials = db.Trials();
  std::map<int, std::string> cell_keys;
  for (const auto& c : cells) cell_keys[c.index] = c.key;

  std::string description;
  if (!cells.empty()) {
    try {
      description =
          core::LoadYamlString<ExperimentConfig>(cells.front().config, db.path()).description;
    } catch (const Error&) {
      // an older config: no description
    }
  }

  std::string out;
  out += "<!DOCTYPE html>\n";
  out += "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n";
  out += "<meta charset=\"utf-8\"/>\n";
  out += fmt::format("<title>rpd report: {}</title>\n", Esc(name));
  out += fmt::format("<style>{}</style>\n</head>\n<body>\n", kStyle);
  out += fmt::format("<h1 id=\"top\">{}</h1>\n", Esc(name));
  if (!description.empty()) out += "<p>" + Esc(description) + "</p>\n";
  int crashed = 0;
  for (const auto& t : trials) crashed += t.result.crashed;
  out += fmt::format("<p>{} cell{}, {} trial{} stored ({} crashed); results: <code>{}</code></p>\n",
                     cells.size(), cells.size() == 1 ? "" : "s", trials.size(),
                     trials.size() == 1 ? "" : "s", crashed, Esc(db.path()));
  out +=
      "<nav><a href=\"#headline\">headline</a><a href=\"#figures\">figures</a>"
      "<a href=\"#all-metrics\">all metrics</a><a href=\"#failures\">failure classes</a>"
      "<a href=\"#trials\">trials</a><a href=\"#config\">config</a>"
      "<a href=\"#provenance\">provenance</a></nav>\n";

  // headline
  out += "<h2 id=\"headline\">Headline</h2>\n";
  out += HtmlTable(headline_table, TableStyle::kHeadline);

  // figures
  out += "<h2 id=\"figures\">Figures</h2>\n";
  if (figures.empty()) out += "<p>No figures (rpd was built without PLplot).</p>\n";
  for (const auto& f : figures) {
    out += fmt::format("<figure id=\"figure-{}\">\n", IdPart(f.metric));
    out += fmt::format("<img src=\"data:image/svg+xml;base64,{}\" alt=\"{}\"/>\n", Base64(f.svg),
                       Esc(MetricLabel(f.metric)));
    out += fmt::format("<figcaption>{}</figcaption>\n</figure>\n",
                       Esc(FigureCaption(headline_table, f.metric)));
  }

  // the full table
  out += "<h2 id=\"all-metrics\">All metrics</h2>\n";
  out += HtmlTable(full_table, TableStyle::kFull);

  // failure classes: counts per class and system, each linking to the failures of its class
  out += "<h2 id=\"failures\">Failure classes</h2>\n";
  std::set<std::string> classes;
  for (const auto& row : full_table.rows) {
    for (const auto& [k, n] : row.failure_classes) classes.insert(k);
  }
  if (classes.empty()) {
    out += "<p>No failed outcomes.</p>\n";
  } else {
    out += "<table>\n<thead><tr>";
    for (const auto& g : full_table.group_by) out += "<th>" + Esc(g) + "</th>";
    out += "<th>system</th>";
    for (const auto& c : classes) {
      out += fmt::format("<th><a href=\"#{}\">{}</a></th>", ClassId(c), Esc(c));
    }
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& row : full_table.rows) {
      out += "<tr>";
      for (const auto& g : row.group) out += "<td>" + Esc(g) + "</td>";
      out += "<td>" + Esc(row.system) + "</td>";
      for (const auto& c : classes) {
        const auto it = row.failure_classes.find(c);
        const int n = it == row.failure_classes.end() ? 0 : it->second;
        out += n == 0 ? "<td class=\"num\">0</td>"
                      : fmt::format("<td class=\"num\"><a href=\"#{}\">{}</a></td>", ClassId(c), n);
      }
      out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
    for (const auto& c : classes) {
      int count = 0;
      std::string rows;
      for (const auto& t : trials) {
        for (const auto& s : t.result.systems) {
          for (const auto& f : s.failures) {
            if (f.kind != c) continue;
            ++count;
            rows += fmt::format(
                "<tr><td>{}</td><td><a href=\"#{}\">{}</a></td><td>{}</td><td>{}</td><td>{}</td>"
                "</tr>\n",
                Esc(cell_keys[t.cell]), TrialSystemId(t.cell, t.trial, s.system), t.trial,
                Esc(s.system), Esc(f.world), Esc(f.reason));
          }
        }
      }
      out += fmt::format("<h3 id=\"{}\">{} ({})</h3>\n", ClassId(c), Esc(c), count);
      out +=
          "<table>\n<thead><tr><th>cell</th><th>trial</th><th>system</th><th>world</th>"
          "<th>reason</th></tr></thead>\n<tbody>\n" +
          rows + "</tbody>\n</table>\n";
    }
  }

  // every trial: a row per (trial, system) with the headline metrics
  out += "<h2 id=\"trials\">Trials</h2>\n";
  out +=
      "<div "
      "class=\"wide\"><table>\n<thead><tr><th>cell</th><th>trial</th><th>seed</th><th>status</th>"
      "<th>system</th>";
  for (const auto& m : headline) out += "<th>" + Esc(MetricLabel(m)) + "</th>";
  out += "<th>failures</th></tr></thead>\n<tbody>\n";
  for (const auto& t : trials) {
    const std::string status = t.result.crashed ? "crashed" : "ok";
    if (t.result.systems.empty()) {
      out += fmt::format(
          "<tr id=\"{}\"><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
          "<td class=\"{}\">{}</td><td colspan=\"{}\">{}</td></tr>\n",
          TrialId(t.cell, t.trial), Esc(cell_keys[t.cell]), t.trial, t.seed, status, status,
          headline.size() + 2, Esc(t.result.error));
      continue;
    }
    for (std::size_t k = 0; k < t.result.systems.size(); ++k) {
      const SystemResult& s = t.result.systems[k];
      out += fmt::format("<tr id=\"{}\">", TrialSystemId(t.cell, t.trial, s.system));
      out += k == 0 ? fmt::format("<td id=\"{}\">{}</td>", TrialId(t.cell, t.trial),
                                  Esc(cell_keys[t.cell]))
                    : "<td>" + Esc(cell_keys[t.cell]) + "</td>";
      out += fmt::format("<td class=\"num\">{}</td><td class=\"num\">{}</td>", t.trial, t.seed);
      out += fmt::format("<td class=\"{}\">{}</td><td>{}</td>", status, status, Esc(s.system));
      std::map<std::string, double> values = s.metrics;
      if (values.contains("induced")) {
        values["dialog_questions"] = s.dialog_cost.questions;
        values["dialog_items"] = s.dialog_cost.items;
        values["dialog_corrections"] = s.dialog_cost.corrections;
      }
      for (const auto& m : headline) {
        const auto it = values.find(m);
        out += "<td class=\"num\">" +
               (it == values.end() ? std::string("-") : fmt::format("{:.4g}", it->second)) +
               "</td>";
      }
      std::map<std::string, int> by_class;
      for (const auto& f : s.failures) ++by_class[f.kind];
      std::string failures;
      for (const auto& [kind, n] : by_class) {
        if (!failures.empty()) failures += ", ";
        failures += fmt::format("<a href=\"#{}\">{}</a> {}", ClassId(kind), Esc(kind), n);
      }
      out += "<td>" + (failures.empty() ? std::string("-") : failures) + "</td></tr>\n";
    }
  }
  out += "</tbody>\n</table></div>\n";

  // config and provenance
  out += "<h2 id=\"config\">Config</h2>\n";
  out += fmt::format("<p>As given (<code>{}</code>):</p>\n<pre>{}</pre>\n",
                     Esc(db.Meta("config_path")), Esc(db.Meta("config")));
  for (const auto& c : cells) {
    out += fmt::format(
        "<details><summary>cell {} ({}): the resolved config</summary>\n<pre>{}</pre>\n"
        "</details>\n",
        c.index, Esc(c.key), Esc(c.config));
  }
  out += "<h2 id=\"provenance\">Provenance</h2>\n<table>\n<tbody>\n";
  for (const char* key : {"experiment", "created", "schema_version"}) {
    out += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", key, Esc(db.Meta(key)));
  }
  for (const auto& [k, v] : db.Provenance()) {
    out += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", Esc(k), Esc(v));
  }
  out += "</tbody>\n</table>\n";
  out += "<p><a href=\"#top\">top</a></p>\n</body>\n</html>\n";
  return out;
}

void WriteHtmlReport(const ResultsDb& db, const std::string& out_path,
                     const HtmlReportOptions& options) {
  std::vector<HtmlFigure> figures;
  if (demo::PlottingAvailable()) {
    const ReportSettings settings = StoredReportSettings(db);
    const Table table =
        BuildTable(db, settings.group_by,
                   options.all_figures ? settings.metrics : HeadlineMetrics(db, settings));
    if (!table.rows.empty() && !table.metrics.empty()) {
      const fs::path parent = fs::absolute(out_path).parent_path();
      fs::create_directories(parent);
      const fs::path tmp = parent / fmt::format(".rpd-report-{}", ::getpid());
      try {
        for (const auto& file : PlotTable(table, tmp.string(), db.Meta("experiment"))) {
          if (fs::path(file).extension() != ".svg") continue;
          figures.push_back({fs::path(file).stem().string(), core::ReadFile(file)});
        }
      } catch (...) {
        fs::remove_all(tmp);
        throw;
      }
      fs::remove_all(tmp);
    }
  }
  core::WriteFileAtomically(out_path, FormatHtmlReport(db, figures));
}

}  // namespace rpd::experiment
