#include "framework/trace/trace_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::trace {
namespace {

constexpr int kFormatVersion = 1;
constexpr const char* kFormatName = "rpd-trace";

// column indices of the full form
enum Column : int {
  kT = 0,
  kBowlX = 1,  // .. kBowlX + 5 = bowl_rz
  kBowlGrip = 7,
  kTcpX = 8,
  kTcpQw = 11,
  kGripWidth = 15,
  kGripCounts = 16,
  kLabel = 17,
  kGroup = 18,
};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(Trim(line.substr(start)));
      break;
    }
    fields.push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
  return fields;
}

std::string Where(const std::string& file, int line) { return rpd::FormatLocation(file, line); }

double ParseNumber(std::string_view field, const std::string& file, int line,
                   const std::string& column) {
  double value = 0.0;
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  // from_chars rejects a leading '+'; accept it as people write it
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (field.empty() || ec == std::errc::invalid_argument || ptr != end) {
    throw ParseError(fmt::format("{}: column '{}': expected a number; got '{}'", Where(file, line),
                                 column, field));
  }
  if (ec == std::errc::result_out_of_range) {
    throw DataError(fmt::format("{}: column '{}': number out of range: '{}'", Where(file, line),
                                column, field));
  }
  if (std::isnan(value)) {
    throw DataError(fmt::format("{}: column '{}': NaN is not allowed; got '{}'", Where(file, line),
                                column, field));
  }
  if (std::isinf(value)) {
    throw DataError(fmt::format("{}: column '{}': expected a finite number; got '{}'",
                                Where(file, line), column, field));
  }
  return value;
}

std::optional<int> ParseGroup(std::string_view field, const std::string& file, int line) {
  if (field.empty()) return std::nullopt;
  int value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size()) {
    throw ParseError(fmt::format("{}: column 'group': expected an integer or empty; got '{}'",
                                 Where(file, line), field));
  }
  return value;
}

std::optional<BoKind> ParseLabel(std::string_view field, const std::string& file, int line) {
  if (field.empty()) return std::nullopt;
  const std::optional<BoKind> kind = ParseBoKind(field);
  if (!kind) {
    throw ParseError(fmt::format(
        "{}: column 'label': unknown label '{}'; expected one of transfer, approach, depart, grip, "
        "ungrip, or empty",
        Where(file, line), field));
  }
  return kind;
}

bool IsStateColumn(std::string_view name) {
  return name.rfind("q_", 0) == 0 || name.rfind("obj_", 0) == 0;
}

// Checks the state columns (after the base columns of the full form) and returns their joint and
// object names: q_JOINT columns first, then seven obj_OBJECT_{x,y,z,qw,qx,qy,qz} per object.
void ParseStateColumns(const std::vector<std::string_view>& names, size_t first,
                       const std::string& file, std::vector<std::string>* joints,
                       std::vector<std::string>* objects) {
  const std::vector<std::string>& suffixes = ObjectPoseSuffixes();
  size_t i = first;
  for (; i < names.size() && names[i].rfind("q_", 0) == 0; ++i) {
    if (names[i].size() == 2) {
      throw ParseError(fmt::format("{}: column {} is 'q_'; expected q_JOINT (a joint's name)",
                                   Where(file, 1), i + 1));
    }
    joints->emplace_back(names[i].substr(2));
  }
  while (i < names.size()) {
    const std::string first_name(names[i]);
    if (first_name.rfind("q_", 0) == 0) {
      throw ParseError(fmt::format(
          "{}: column {} is '{}'; the joint columns q_JOINT come before the object columns",
          Where(file, 1), i + 1, first_name));
    }
    const std::string tail = "_x";
    if (first_name.rfind("obj_", 0) != 0 || first_name.size() <= 4 + tail.size() ||
        first_name.compare(first_name.size() - tail.size(), tail.size(), tail) != 0) {
      throw ParseError(fmt::format(
          "{}: column {} is '{}'; expected obj_OBJECT_x, the first of an object's seven columns "
          "obj_OBJECT_x, _y, _z, _qw, _qx, _qy, _qz",
          Where(file, 1), i + 1, first_name));
    }
    const std::string object = first_name.substr(4, first_name.size() - 4 - tail.size());
    for (size_t k = 0; k < suffixes.size(); ++k, ++i) {
      const std::string expected = "obj_" + object + "_" + suffixes[k];
      if (i >= names.size() || names[i] != expected) {
        throw ParseError(fmt::format(
            "{}: column {} is '{}'; expected '{}' (an object's seven columns obj_OBJECT_x, _y, "
            "_z, _qw, _qx, _qy, _qz)",
            Where(file, 1), i + 1, i < names.size() ? std::string(names[i]) : "nothing", expected));
      }
    }
    objects->push_back(object);
  }
}

// Checks the header and returns the form it declares; the state columns' names go to `trace`.
TraceForm ParseHeader(const std::vector<std::string_view>& names, const std::string& file,
                      Trace* trace, bool* bowl_grip) {
  const std::vector<std::string>& full = TraceColumns(TraceForm::kFull);
  const std::vector<std::string>& minimal = TraceColumns(TraceForm::kMinimal);
  const std::set<std::string> full_set(full.begin(), full.end());
  const std::set<std::string> minimal_set(minimal.begin(), minimal.end());
  std::set<std::string> seen;
  bool has_full_only = false;
  size_t first_state = names.size();
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string name(names[i]);
    if (!seen.insert(name).second) {
      throw ParseError(fmt::format("{}: duplicate column '{}'", Where(file, 1), name));
    }
    if (IsStateColumn(name)) {
      first_state = std::min(first_state, i);
      continue;
    }
    if (!full_set.contains(name)) {
      throw ParseError(fmt::format("{}: unknown column '{}'; expected the columns {}",
                                   Where(file, 1), name, fmt::join(full, ",")));
    }
    if (i > first_state) {
      throw ParseError(fmt::format(
          "{}: column {} is '{}'; the state columns (q_JOINT, obj_OBJECT_*) follow the columns "
          "of the full form",
          Where(file, 1), i + 1, name));
    }
    // bowl_grip may be in either form (the seed's recorded trace has it)
    if (!minimal_set.contains(name) && name != "bowl_grip") has_full_only = true;
  }
  const TraceForm form = has_full_only ? TraceForm::kFull : TraceForm::kMinimal;
  *bowl_grip = form == TraceForm::kFull || seen.contains("bowl_grip");
  const std::vector<std::string>& expected = TraceColumns(form, *bowl_grip);
  for (const std::string& name : expected) {
    if (!seen.contains(name)) {
      throw ParseError(fmt::format("{}: missing column '{}' ({} trace)", Where(file, 1), name,
                                   form == TraceForm::kFull ? "full" : "minimal"));
    }
  }
  for (size_t i = 0; i < expected.size(); ++i) {
    if (names[i] != expected[i]) {
      throw ParseError(fmt::format("{}: column {} is '{}'; expected '{}' (columns in the order {})",
                                   Where(file, 1), i + 1, names[i], expected[i],
                                   fmt::join(expected, ",")));
    }
  }
  if (first_state < names.size()) {
    if (form != TraceForm::kFull) {
      throw ParseError(fmt::format(
          "{}: column {} is '{}'; state columns need the full form (a minimal trace has none)",
          Where(file, 1), first_state + 1, names[first_state]));
    }
    ParseStateColumns(names, first_state, file, &trace->joint_names, &trace->object_names);
  }
  return form;
}

void CheckFinite(double value, size_t sample, const char* column) {
  if (!std::isfinite(value)) {
    throw DataError(fmt::format("cannot write trace: sample {} column '{}' is {}", sample, column,
                                std::isnan(value) ? "NaN" : "infinite"));
  }
}

const std::set<std::string>& ReservedSidecarKeys() {
  static const std::set<std::string> kKeys = {"format",         "format_version",   "scenario",
                                              "seed",           "profile",          "robot",
                                              "sample_rate_hz", "setpoint_rate_hz", "versions"};
  return kKeys;
}

}  // namespace

std::string SidecarPath(const std::string& csv_path) {
  constexpr std::string_view kCsv = ".csv";
  if (csv_path.size() > kCsv.size() &&
      csv_path.compare(csv_path.size() - kCsv.size(), kCsv.size(), kCsv) == 0) {
    return csv_path.substr(0, csv_path.size() - kCsv.size()) + ".json";
  }
  return csv_path + ".json";
}

std::string FormatNumber(double value) {
  RPD_DEMAND(std::isfinite(value), "FormatNumber needs a finite value");
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  RPD_DEMAND(ec == std::errc(), "to_chars failed");
  return std::string(buffer, ptr);
}

std::string FormatTraceCsv(const Trace& trace) {
  if (trace.HasState() && trace.form != TraceForm::kFull) {
    throw DataError("cannot write trace: state columns need the full form");
  }
  const bool bowl_grip = HasBowlGrip(trace);
  if (!bowl_grip && trace.form == TraceForm::kMinimal) {
    for (size_t i = 0; i < trace.samples.size(); ++i) {
      if (std::isfinite(trace.samples[i].bowl_grip)) {
        throw DataError(fmt::format(
            "cannot write trace: sample {} of a minimal trace has a bowl_grip value; a minimal "
            "trace has the column in every sample or in none",
            i));
      }
    }
  }
  const std::vector<std::string> columns = TraceColumnsOf(trace);
  const size_t base_columns = TraceColumns(trace.form, bowl_grip).size();
  std::string out = fmt::format("{}\n", fmt::join(columns, ","));
  out.reserve(out.size() + trace.samples.size() * 160);
  const bool full = trace.form == TraceForm::kFull;
  static const char* kBowl[6] = {"bowl_x", "bowl_y", "bowl_z", "bowl_rx", "bowl_ry", "bowl_rz"};
  static const char* kTcp[3] = {"tcp_x", "tcp_y", "tcp_z"};
  static const char* kQ[4] = {"tcp_qw", "tcp_qx", "tcp_qy", "tcp_qz"};
  for (size_t i = 0; i < trace.samples.size(); ++i) {
    const TraceSample& s = trace.samples[i];
    auto put = [&](double v, const char* column) {
      CheckFinite(v, i, column);
      out += FormatNumber(v);
    };
    put(s.t, "t");
    for (int k = 0; k < 6; ++k) {
      out += ',';
      put(s.bowl[k], kBowl[k]);
    }
    if (bowl_grip) {
      out += ',';
      put(s.bowl_grip, "bowl_grip");
    }
    for (int k = 0; k < 3; ++k) {
      out += ',';
      put(s.p_WT[k], kTcp[k]);
    }
    if (full) {
      for (int k = 0; k < 4; ++k) {
        out += ',';
        put(s.q_WT[k], kQ[k]);
      }
      out += ',';
      put(s.grip_width, "grip_width");
    }
    out += ',';
    put(s.grip_counts, "grip_counts");
    if (full) {
      out += ',';
      if (s.label) out += BoName(*s.label);
      out += ',';
      if (s.group) out += std::to_string(*s.group);
    }
    if (s.joint_positions.size() != trace.joint_names.size() ||
        s.object_poses.size() != 7 * trace.object_names.size()) {
      throw DataError(fmt::format(
          "cannot write trace: sample {} has {} joint positions and {} object pose numbers; the "
          "trace names {} joints and {} objects (7 numbers each)",
          i, s.joint_positions.size(), s.object_poses.size(), trace.joint_names.size(),
          trace.object_names.size()));
    }
    size_t column = base_columns;
    for (double v : s.joint_positions) {
      out += ',';
      put(v, columns[column++].c_str());
    }
    for (double v : s.object_poses) {
      out += ',';
      put(v, columns[column++].c_str());
    }
    out += '\n';
  }
  return out;
}

std::string FormatTraceSidecar(const TraceMetadata& metadata) {
  if (!metadata.extra.is_object()) {
    throw DataError("cannot write trace sidecar: metadata.extra must be a JSON object");
  }
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : metadata.extra.items()) {
    if (ReservedSidecarKeys().contains(key)) {
      throw DataError(fmt::format(
          "cannot write trace sidecar: metadata.extra uses the reserved key '{}'", key));
    }
    j[key] = value;
  }
  j["format"] = kFormatName;
  j["format_version"] = kFormatVersion;
  j["scenario"] = metadata.scenario;
  j["seed"] = metadata.seed;
  j["profile"] = metadata.profile;
  j["robot"] = metadata.robot;
  j["sample_rate_hz"] = metadata.sample_rate_hz;
  j["setpoint_rate_hz"] = metadata.setpoint_rate_hz;
  j["versions"] = metadata.versions;
  return j.dump(2) + "\n";
}

Trace ParseTraceCsv(std::string_view text, const std::string& file_name) {
  Trace trace;
  int line_number = 0;
  size_t pos = 0;
  bool have_header = false;
  size_t field_count = 0;
  std::vector<std::string> columns;
  bool bowl_grip = false;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!have_header) {
      if (Trim(line).empty()) {
        throw ParseError(fmt::format("{}: empty header line; expected the column names",
                                     Where(file_name, line_number)));
      }
      trace.form = ParseHeader(SplitFields(line), file_name, &trace, &bowl_grip);
      columns = TraceColumnsOf(trace);  // no samples yet: a minimal trace has no state columns
      if (trace.form == TraceForm::kMinimal) columns = TraceColumns(trace.form, bowl_grip);
      if (pos < text.size()) {
        trace.samples.reserve(
            static_cast<size_t>(
                std::count(text.begin() + static_cast<std::ptrdiff_t>(pos), text.end(), '\n')) +
            1);
      }
      field_count = columns.size();
      have_header = true;
      continue;
    }
    if (Trim(line).empty()) {
      throw ParseError(fmt::format("{}: empty line; expected {} fields",
                                   Where(file_name, line_number), field_count));
    }
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != field_count) {
      throw ParseError(fmt::format("{}: expected {} fields; got {}", Where(file_name, line_number),
                                   field_count, fields.size()));
    }
    auto number = [&](int index) {
      return ParseNumber(fields[index], file_name, line_number, columns[index]);
    };
    TraceSample s;
    s.t = number(0);
    for (int k = 0; k < 6; ++k) s.bowl[k] = number(1 + k);
    if (trace.form == TraceForm::kFull) {
      s.bowl_grip = number(kBowlGrip);
      for (int k = 0; k < 3; ++k) s.p_WT[k] = number(kTcpX + k);
      for (int k = 0; k < 4; ++k) s.q_WT[k] = number(kTcpQw + k);
      s.grip_width = number(kGripWidth);
      s.grip_counts = number(kGripCounts);
      s.label = ParseLabel(fields[kLabel], file_name, line_number);
      s.group = ParseGroup(fields[kGroup], file_name, line_number);
    } else {
      const int shift = bowl_grip ? 1 : 0;
      if (bowl_grip) s.bowl_grip = number(7);
      for (int k = 0; k < 3; ++k) s.p_WT[k] = number(7 + shift + k);
      s.grip_counts = number(10 + shift);
    }
    if (trace.HasState()) {
      int column = static_cast<int>(TraceColumns(trace.form, bowl_grip).size());
      s.joint_positions.reserve(trace.joint_names.size());
      for (size_t k = 0; k < trace.joint_names.size(); ++k) {
        s.joint_positions.push_back(number(column++));
      }
      s.object_poses.reserve(7 * trace.object_names.size());
      for (size_t k = 0; k < 7 * trace.object_names.size(); ++k) {
        s.object_poses.push_back(number(column++));
      }
    }
    if (!trace.samples.empty() && !(s.t > trace.samples.back().t)) {
      throw DataError(fmt::format("{}: column 't': time not increasing: {} after {}",
                                  Where(file_name, line_number), fields[0],
                                  FormatNumber(trace.samples.back().t)));
    }
    trace.samples.push_back(s);
  }
  if (!have_header) {
    throw ParseError(fmt::format("{}: empty file; expected a header line", Where(file_name, 1)));
  }
  return trace;
}

TraceMetadata ParseTraceSidecar(std::string_view text, const std::string& file_name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error and out_of_range (number overflow)
    throw ParseError(fmt::format("{}: invalid JSON: {}", file_name, e.what()));
  }
  if (!j.is_object()) {
    throw ParseError(fmt::format("{}: expected a JSON object; got {}", file_name, j.type_name()));
  }
  if (!j.contains("format") || j["format"] != kFormatName) {
    throw ParseError(fmt::format("{}: field 'format': expected \"{}\"; got {}", file_name,
                                 kFormatName,
                                 j.contains("format") ? j["format"].dump() : "nothing"));
  }
  if (!j.contains("format_version") || !j["format_version"].is_number_integer() ||
      j["format_version"].get<int>() != kFormatVersion) {
    throw ParseError(
        fmt::format("{}: field 'format_version': expected {}; got {}", file_name, kFormatVersion,
                    j.contains("format_version") ? j["format_version"].dump() : "nothing"));
  }
  TraceMetadata m;
  auto field_error = [&](const char* key, const char* expected) {
    return ParseError(fmt::format("{}: field '{}': expected {}; got {}", file_name, key, expected,
                                  j[key].dump()));
  };
  auto get_string = [&](const char* key, std::string* out) {
    if (!j.contains(key)) return;
    if (!j[key].is_string()) throw field_error(key, "a string");
    *out = j[key].get<std::string>();
  };
  auto get_number = [&](const char* key, double* out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number()) throw field_error(key, "a number");
    *out = j[key].get<double>();
  };
  get_string("scenario", &m.scenario);
  get_string("profile", &m.profile);
  get_string("robot", &m.robot);
  get_number("sample_rate_hz", &m.sample_rate_hz);
  get_number("setpoint_rate_hz", &m.setpoint_rate_hz);
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) throw field_error("seed", "an unsigned integer");
    m.seed = j["seed"].get<std::uint64_t>();
  }
  if (j.contains("versions")) {
    const nlohmann::json& v = j["versions"];
    if (!v.is_object()) throw field_error("versions", "an object of strings");
    for (const auto& [key, value] : v.items()) {
      if (!value.is_string()) throw field_error("versions", "an object of strings");
      m.versions[key] = value.get<std::string>();
    }
  }
  for (const auto& [key, value] : j.items()) {
    if (!ReservedSidecarKeys().contains(key)) m.extra[key] = value;
  }
  return m;
}

Trace ReadTrace(const std::string& csv_path) {
  Trace trace = ParseTraceCsv(rpd::core::ReadFile(csv_path), csv_path);
  const std::string sidecar = SidecarPath(csv_path);
  if (std::filesystem::exists(sidecar)) {
    trace.metadata = ParseTraceSidecar(rpd::core::ReadFile(sidecar), sidecar);
  }
  return trace;
}

void WriteTrace(const Trace& trace, const std::string& csv_path) {
  // format both first, so an error writes nothing
  const std::string csv = FormatTraceCsv(trace);
  const std::string sidecar = FormatTraceSidecar(trace.metadata);
  rpd::core::WriteFileAtomically(csv_path, csv);
  rpd::core::WriteFileAtomically(SidecarPath(csv_path), sidecar);
}

}  // namespace rpd::trace
