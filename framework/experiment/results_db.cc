#include "framework/experiment/results_db.h"

#include <sqlite3.h>

#include <chrono>
#include <ctime>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "framework/core/error.h"

namespace rpd::experiment {

namespace {

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw IoError(fmt::format("{}: SQL error: {} (in: {})", path, sqlite3_errmsg(db), sql));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int i, int v) {
    sqlite3_bind_int(stmt_, i, v);
    return *this;
  }
  Statement& Bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  /// true while a row is available
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw IoError(fmt::format("{}: SQL error: {}", path_, sqlite3_errmsg(db_)));
  }
  void Run() {
    while (Step()) {
    }
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string Text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  int Int(int col) const { return sqlite3_column_int(stmt_, col); }
  double Double(int col) const { return sqlite3_column_double(stmt_, col); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS provenance(name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS cells(cell INTEGER PRIMARY KEY, key TEXT NOT NULL UNIQUE,
                                 parameters TEXT NOT NULL, config TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS trials(cell INTEGER NOT NULL, trial INTEGER NOT NULL,
                                  seed TEXT NOT NULL, world_seed TEXT NOT NULL,
                                  status TEXT NOT NULL, error TEXT NOT NULL,
                                  wall_seconds REAL NOT NULL, PRIMARY KEY(cell, trial));
CREATE TABLE IF NOT EXISTS metrics(cell INTEGER NOT NULL, trial INTEGER NOT NULL,
                                   system TEXT NOT NULL, name TEXT NOT NULL, value REAL NOT NULL,
                                   PRIMARY KEY(cell, trial, system, name));
CREATE TABLE IF NOT EXISTS dialog_cost(cell INTEGER NOT NULL, trial INTEGER NOT NULL,
                                       system TEXT NOT NULL, questions INTEGER NOT NULL,
                                       items INTEGER NOT NULL, corrections INTEGER NOT NULL,
                                       PRIMARY KEY(cell, trial, system));
CREATE TABLE IF NOT EXISTS failures(cell INTEGER NOT NULL, trial INTEGER NOT NULL,
                                    system TEXT NOT NULL, seq INTEGER NOT NULL, world TEXT NOT NULL,
                                    class TEXT NOT NULL, reason TEXT NOT NULL,
                                    PRIMARY KEY(cell, trial, system, seq));
)sql";

// a resolved config without its `report:` settings (they do not change results)
std::string WithoutReport(const std::string& yaml) {
  YAML::Node node = YAML::Load(yaml);
  if (node.IsMap()) node.remove("report");
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

std::string ParametersJson(const std::vector<std::pair<std::string, std::string>>& parameters) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [path, value] : parameters) j.push_back({path, value});
  return j.dump();
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path, bool read_only) : path_(path) {
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw IoError(fmt::format("{}: cannot open the results database: {}", path, message));
  }
  sqlite3_busy_timeout(db_, 10000);
  if (!read_only) {
    Exec("PRAGMA journal_mode=WAL;");
    Exec("PRAGMA synchronous=NORMAL;");
    Exec(kSchema);
  }
  // a database of another schema cannot be read or extended (its tables lack columns)
  const std::string version = Meta("schema_version");
  if (!version.empty() && version != std::to_string(kResultsSchemaVersion)) {
    throw ConfigError(fmt::format(
        "{}: results database schema version {}; this rpd reads and writes version {} (rerun "
        "with --fresh to start over)",
        path, version, kResultsSchemaVersion));
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::Exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw IoError(fmt::format("{}: SQL error: {}", path_, message));
  }
}

std::string ResultsDb::Meta(const std::string& key) const {
  Statement s(db_, "SELECT value FROM meta WHERE key = ?", path_);
  s.Bind(1, key);
  return s.Step() ? s.Text(0) : "";
}

void ResultsDb::InitializeOrCheck(const Experiment& experiment,
                                  const core::Provenance& provenance) {
  const std::string stored_name = Meta("experiment");
  if (stored_name.empty()) {
    Exec("BEGIN IMMEDIATE");
    try {
      const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
      char created[64];
      std::strftime(created, sizeof(created), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
      Statement meta(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", path_);
      const std::pair<std::string, std::string> entries[] = {
          {"schema_version", std::to_string(kResultsSchemaVersion)},
          {"experiment", experiment.base.name},
          {"config", experiment.text},
          {"config_path", experiment.path},
          {"created", created}};
      for (const auto& [k, v] : entries) meta.Bind(1, k).Bind(2, v).Run();
      Statement prov(db_, "INSERT OR REPLACE INTO provenance(name, value) VALUES(?, ?)", path_);
      for (const auto& [k, v] : provenance) prov.Bind(1, k).Bind(2, v).Run();
      Statement cell(db_, "INSERT INTO cells(cell, key, parameters, config) VALUES(?, ?, ?, ?)",
                     path_);
      for (const Cell& c : experiment.cells) {
        cell.Bind(1, c.index).Bind(2, c.key).Bind(3, ParametersJson(c.parameters));
        cell.Bind(4, c.resolved_yaml).Run();
      }
      Exec("COMMIT");
    } catch (...) {
      Exec("ROLLBACK");
      throw;
    }
    return;
  }
  if (stored_name != experiment.base.name) {
    throw ConfigError(
        fmt::format("{}: holds experiment '{}', not '{}'; rerun with --fresh to start over", path_,
                    stored_name, experiment.base.name));
  }
  const auto stored = Cells();
  for (const Cell& c : experiment.cells) {
    const StoredCell* match = nullptr;
    for (const auto& s : stored) {
      if (s.index == c.index) match = &s;
    }
    if (match == nullptr) {
      throw ConfigError(fmt::format(
          "{}: the config has cell {} ({}) that the stored results do not; the sweep changed; "
          "rerun with --fresh to start over",
          path_, c.index, c.key));
    }
    if (match->key != c.key || WithoutReport(match->config) != WithoutReport(c.resolved_yaml)) {
      throw ConfigError(fmt::format(
          "{}: cell {} ({}) changed since its results were stored; rerun with --fresh to start "
          "over",
          path_, c.index, c.key));
    }
  }
  // `report:` only says how results are shown: a change keeps the results and is stored
  std::vector<const Cell*> restyled;
  for (const Cell& c : experiment.cells) {
    for (const auto& s : stored) {
      if (s.index == c.index && s.config != c.resolved_yaml) restyled.push_back(&c);
    }
  }
  if (!restyled.empty()) {
    Exec("BEGIN IMMEDIATE");
    try {
      Statement update(db_, "UPDATE cells SET config = ? WHERE cell = ?", path_);
      for (const Cell* c : restyled) update.Bind(1, c->resolved_yaml).Bind(2, c->index).Run();
      Statement meta(db_, "UPDATE meta SET value = ? WHERE key = 'config'", path_);
      meta.Bind(1, experiment.text).Run();
      Exec("COMMIT");
    } catch (...) {
      Exec("ROLLBACK");
      throw;
    }
  }
  if (stored.size() != experiment.cells.size()) {
    throw ConfigError(fmt::format(
        "{}: the stored results have {} cells, the config {}; the sweep changed; rerun with "
        "--fresh to start over",
        path_, stored.size(), experiment.cells.size()));
  }
}

void ResultsDb::InitializeFrom(const ResultsDb& other) {
  if (!Meta("experiment").empty()) {
    if (Meta("config") != other.Meta("config")) {
      throw ConfigError(
          fmt::format("{}: holds a different config than {}; cannot merge", other.path(), path_));
    }
    return;
  }
  Exec("BEGIN IMMEDIATE");
  try {
    Statement meta(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", path_);
    Statement read_meta(other.db_, "SELECT key, value FROM meta ORDER BY rowid", other.path_);
    while (read_meta.Step()) meta.Bind(1, read_meta.Text(0)).Bind(2, read_meta.Text(1)).Run();
    Statement prov(db_, "INSERT OR REPLACE INTO provenance(name, value) VALUES(?, ?)", path_);
    for (const auto& [k, v] : other.Provenance()) prov.Bind(1, k).Bind(2, v).Run();
    Statement cell(db_, "INSERT INTO cells(cell, key, parameters, config) VALUES(?, ?, ?, ?)",
                   path_);
    for (const auto& c : other.Cells()) {
      cell.Bind(1, c.index).Bind(2, c.key).Bind(3, ParametersJson(c.parameters));
      cell.Bind(4, c.config).Run();
    }
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

std::set<std::pair<int, int>> ResultsDb::FinishedTrials() const {
  std::set<std::pair<int, int>> out;
  Statement s(db_, "SELECT cell, trial FROM trials", path_);
  while (s.Step()) out.emplace(s.Int(0), s.Int(1));
  return out;
}

void ResultsDb::StoreTrial(int cell, int trial, std::uint64_t seed, const TrialResult& result) {
  Exec("BEGIN IMMEDIATE");
  try {
    Statement t(db_,
                "INSERT INTO trials(cell, trial, seed, world_seed, status, error, wall_seconds) "
                "VALUES(?, ?, ?, ?, ?, ?, ?)",
                path_);
    t.Bind(1, cell).Bind(2, trial).Bind(3, std::to_string(seed));
    t.Bind(4, std::to_string(result.world_seed));
    t.Bind(5, std::string(result.crashed ? "crashed" : "ok")).Bind(6, result.error);
    t.Bind(7, result.wall_seconds).Run();
    Statement m(db_, "INSERT INTO metrics(cell, trial, system, name, value) VALUES(?, ?, ?, ?, ?)",
                path_);
    Statement d(db_,
                "INSERT INTO dialog_cost(cell, trial, system, questions, items, corrections) "
                "VALUES(?, ?, ?, ?, ?, ?)",
                path_);
    Statement f(db_,
                "INSERT INTO failures(cell, trial, system, seq, world, class, reason) "
                "VALUES(?, ?, ?, ?, ?, ?, ?)",
                path_);
    for (const SystemResult& s : result.systems) {
      for (const auto& [name, value] : s.metrics) {
        m.Bind(1, cell).Bind(2, trial).Bind(3, s.system).Bind(4, name).Bind(5, value).Run();
      }
      d.Bind(1, cell).Bind(2, trial).Bind(3, s.system).Bind(4, s.dialog_cost.questions);
      d.Bind(5, s.dialog_cost.items).Bind(6, s.dialog_cost.corrections).Run();
      for (std::size_t i = 0; i < s.failures.size(); ++i) {
        const Failure& x = s.failures[i];
        f.Bind(1, cell).Bind(2, trial).Bind(3, s.system).Bind(4, static_cast<int>(i));
        f.Bind(5, x.world).Bind(6, x.kind).Bind(7, x.reason).Run();
      }
    }
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

std::vector<StoredTrial> ResultsDb::Trials() const {
  std::vector<StoredTrial> out;
  Statement t(db_,
              "SELECT cell, trial, seed, world_seed, status, error, wall_seconds FROM trials "
              "ORDER BY cell, trial",
              path_);
  while (t.Step()) {
    StoredTrial s;
    s.cell = t.Int(0);
    s.trial = t.Int(1);
    s.seed = std::stoull(t.Text(2));
    s.result.world_seed = std::stoull(t.Text(3));
    s.result.crashed = t.Text(4) == "crashed";
    s.result.error = t.Text(5);
    s.result.wall_seconds = t.Double(6);
    out.push_back(std::move(s));
  }
  const auto find = [&](int cell, int trial, const std::string& system) -> SystemResult& {
    for (auto& s : out) {
      if (s.cell != cell || s.trial != trial) continue;
      for (auto& r : s.result.systems) {
        if (r.system == system) return r;
      }
      s.result.systems.push_back(SystemResult{system, {}, {}, {}});
      return s.result.systems.back();
    }
    throw DataError(
        fmt::format("{}: results for cell {} trial {} have no trial row", path_, cell, trial));
  };
  Statement d(db_,
              "SELECT cell, trial, system, questions, items, corrections FROM dialog_cost "
              "ORDER BY cell, trial, rowid",
              path_);
  while (d.Step()) {
    auto& r = find(d.Int(0), d.Int(1), d.Text(2));
    r.dialog_cost = {d.Int(3), d.Int(4), d.Int(5)};
  }
  Statement m(db_, "SELECT cell, trial, system, name, value FROM metrics ORDER BY cell, trial",
              path_);
  while (m.Step()) find(m.Int(0), m.Int(1), m.Text(2)).metrics[m.Text(3)] = m.Double(4);
  Statement f(db_,
              "SELECT cell, trial, system, world, class, reason FROM failures "
              "ORDER BY cell, trial, system, seq",
              path_);
  while (f.Step())
    find(f.Int(0), f.Int(1), f.Text(2)).failures.push_back({f.Text(3), f.Text(4), f.Text(5)});
  return out;
}

std::vector<ResultsDb::StoredCell> ResultsDb::Cells() const {
  std::vector<StoredCell> out;
  Statement s(db_, "SELECT cell, key, parameters, config FROM cells ORDER BY cell", path_);
  while (s.Step()) {
    StoredCell c;
    c.index = s.Int(0);
    c.key = s.Text(1);
    for (const auto& p : nlohmann::json::parse(s.Text(2))) {
      c.parameters.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    }
    c.config = s.Text(3);
    out.push_back(std::move(c));
  }
  return out;
}

core::Provenance ResultsDb::Provenance() const {
  core::Provenance out;
  Statement s(db_, "SELECT name, value FROM provenance ORDER BY rowid", path_);
  while (s.Step()) out.emplace_back(s.Text(0), s.Text(1));
  return out;
}

int ResultsDb::MergeFrom(const ResultsDb& other) {
  if (other.Meta("experiment") != Meta("experiment") || other.Meta("config") != Meta("config")) {
    throw ConfigError(fmt::format(
        "{}: holds a different experiment or config than {}; cannot merge", other.path(), path_));
  }
  const auto mine = Trials();
  int copied = 0;
  for (const StoredTrial& t : other.Trials()) {
    bool present = false;
    for (const StoredTrial& m : mine) {
      if (m.cell == t.cell && m.trial == t.trial) {
        present = true;
        if (m.seed != t.seed || m.result.world_seed != t.result.world_seed ||
            m.result.crashed != t.result.crashed || m.result.systems != t.result.systems) {
          throw DataError(fmt::format("{}: cell {} trial {} differs from the one in {}",
                                      other.path(), t.cell, t.trial, path_));
        }
      }
    }
    if (present) continue;
    StoreTrial(t.cell, t.trial, t.seed, t.result);
    ++copied;
  }
  return copied;
}

std::string TrialResultToJson(const TrialResult& r) {
  nlohmann::json j;
  j["crashed"] = r.crashed;
  j["error"] = r.error;
  j["wall_seconds"] = r.wall_seconds;
  j["world_seed"] = r.world_seed;
  j["systems"] = nlohmann::json::array();
  for (const auto& s : r.systems) {
    nlohmann::json js;
    js["system"] = s.system;
    js["metrics"] = s.metrics;
    js["dialog_cost"] = {s.dialog_cost.questions, s.dialog_cost.items, s.dialog_cost.corrections};
    js["failures"] = nlohmann::json::array();
    for (const auto& f : s.failures) js["failures"].push_back({f.world, f.kind, f.reason});
    j["systems"].push_back(js);
  }
  return j.dump();
}

TrialResult TrialResultFromJson(const std::string& text) {
  try {
    const auto j = nlohmann::json::parse(text);
    TrialResult r;
    r.crashed = j.at("crashed").get<bool>();
    r.error = j.at("error").get<std::string>();
    r.wall_seconds = j.at("wall_seconds").get<double>();
    r.world_seed = j.at("world_seed").get<std::uint64_t>();
    for (const auto& js : j.at("systems")) {
      SystemResult s;
      s.system = js.at("system").get<std::string>();
      s.metrics = js.at("metrics").get<std::map<std::string, double>>();
      const auto& c = js.at("dialog_cost");
      s.dialog_cost = {c.at(0).get<int>(), c.at(1).get<int>(), c.at(2).get<int>()};
      for (const auto& f : js.at("failures")) {
        s.failures.push_back(
            {f.at(0).get<std::string>(), f.at(1).get<std::string>(), f.at(2).get<std::string>()});
      }
      r.systems.push_back(std::move(s));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw DataError(fmt::format("trial result JSON: {}", e.what()));
  }
}

}  // namespace rpd::experiment
