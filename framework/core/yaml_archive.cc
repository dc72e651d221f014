#include "framework/core/yaml_archive.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "framework/core/text_position.h"

namespace rpd::core {

std::string YamlLocation(std::string_view file, const YAML::Mark& mark) {
  if (mark.is_null()) return std::string(file);
  return FormatLocation(file, mark.line + 1, mark.column + 1);
}

std::string DescribeYamlNode(const YAML::Node& node) {
  if (!node || node.IsNull()) return "null";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  return fmt::format("'{}'", node.Scalar());
}

std::string JoinKeyPath(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  return fmt::format("{}.{}", parent, key);
}

void ThrowConfigErrorAt(std::string_view file, const YAML::Mark& mark, std::string_view path,
                        std::string_view message) {
  if (path.empty()) throw ConfigError(fmt::format("{}: {}", YamlLocation(file, mark), message));
  throw ConfigError(fmt::format("{}: {}: {}", YamlLocation(file, mark), path, message));
}

YAML::Node ParseYaml(std::string_view text, std::string_view file_name) {
  // yaml-cpp stops reading at a NUL byte, which would silently drop the rest of the document
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto [line, column] = LineColumnAt(text, nul);
    throw ParseError(fmt::format("{}: expected YAML text; got a NUL byte",
                                 FormatLocation(file_name, line, column)));
  }
  // a directive line ("%..."): yaml-cpp ignores an unknown one and the document after it without
  // "---" (rpd's files never need directives other than %YAML and %TAG)
  // and directives must be followed by the document start "---" (YAML 1.2, 9.2); without it
  // yaml-cpp reads an empty document, which has no position to name
  {
    std::size_t start = 0;
    int directive_line = 0;  // the last directive not yet followed by "---"
    for (int line = 1; start <= text.size(); ++line) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const std::string_view l = text.substr(start, end - start);
      if (!l.empty() && l[0] == '%') {
        if (l.substr(0, 6) != "%YAML " && l.substr(0, 5) != "%TAG ") {
          throw ParseError(fmt::format("{}: expected a YAML setting; got the directive '{}'",
                                       FormatLocation(file_name, line, 1),
                                       l.substr(0, std::min<std::size_t>(l.size(), 40))));
        }
        directive_line = line;
      } else if (directive_line > 0) {
        const std::size_t first = l.find_first_not_of(" \t\r");
        if (first != std::string_view::npos && l[first] != '#') {
          if (l.substr(0, 3) != "---") {
            throw ParseError(fmt::format(
                "{}: expected the document start '---' after the directive on line {}; got '{}'",
                FormatLocation(file_name, line, 1), directive_line,
                l.substr(0, std::min<std::size_t>(l.size(), 40))));
          }
          directive_line = 0;
        }
      }
      if (end == text.size()) break;
      start = end + 1;
    }
    if (directive_line > 0) {
      throw ParseError(
          fmt::format("{}: expected the document start '---' after this directive; "
                      "got the end of the file",
                      FormatLocation(file_name, directive_line, 1)));
    }
  }
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    // yaml-cpp may place an error past the end of its line or of the text (an escape cut by the
    // end of the input; bytes it decodes as UTF-16 or UTF-32): name the nearest position that
    // exists
    YAML::Mark mark = e.mark;
    if (!mark.is_null()) {
      const auto [lines, _] = LineColumnAt(text, text.size());
      mark.line = std::clamp(mark.line, 0, lines - 1);
      std::size_t start = 0;
      for (int l = 0; l < mark.line; ++l) start = text.find('\n', start) + 1;
      const std::size_t end = std::min(text.find('\n', start), text.size());
      mark.column = std::clamp(mark.column, 0, static_cast<int>(end - start));
    }
    throw ParseError(
        fmt::format("{}: YAML syntax error: {}", YamlLocation(file_name, mark), e.msg));
  }
}

namespace internal {

std::string FormatChoices(const std::vector<std::string>& choices) {
  return fmt::format("[{}]", fmt::join(choices, ", "));
}

namespace {

// the keys a tagged distribution may have
struct DistributionFields {
  std::optional<double> min, max, mean, stddev;
  template <class A>
  void Serialize(A* a) {
    a->Visit("min", &min);
    a->Visit("max", &max);
    a->Visit("mean", &mean);
    a->Visit("stddev", &stddev);
  }
};

const std::string& ScalarOrThrow(const YAML::Node& n, std::string_view file, std::string_view path,
                                 std::string_view expected) {
  if (!n.IsScalar()) {
    ThrowConfigErrorAt(file, n.Mark(), path,
                       fmt::format("expected {}; got {}", expected, DescribeYamlNode(n)));
  }
  return n.Scalar();
}

template <typename Int>
void ReadInteger(const YAML::Node& n, std::string_view file, std::string_view path, Int* out) {
  const std::string& s = ScalarOrThrow(n, file, path, "an integer");
  Int value{};
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && s[0] == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    ThrowConfigErrorAt(file, n.Mark(), path,
                       fmt::format("expected an integer in range; got '{}'", s));
  }
  if (ec != std::errc() || ptr != end || begin == end) {
    ThrowConfigErrorAt(file, n.Mark(), path, fmt::format("expected an integer; got '{}'", s));
  }
  *out = value;
}

}  // namespace

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, bool* out) {
  const std::string& s = ScalarOrThrow(n, file, path, "true or false");
  if (s == "true") {
    *out = true;
  } else if (s == "false") {
    *out = false;
  } else {
    ThrowConfigErrorAt(file, n.Mark(), path, fmt::format("expected true or false; got '{}'", s));
  }
}

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, int* out) {
  ReadInteger(n, file, path, out);
}
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::int64_t* out) {
  ReadInteger(n, file, path, out);
}
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::uint64_t* out) {
  if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-') {
    ThrowConfigErrorAt(file, n.Mark(), path,
                       fmt::format("expected a non-negative integer; got '{}'", n.Scalar()));
  }
  ReadInteger(n, file, path, out);
}

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, double* out) {
  const std::string& s = ScalarOrThrow(n, file, path, "a number");
  if (s == ".inf" || s == ".Inf" || s == "+.inf" || s == "inf") {
    *out = std::numeric_limits<double>::infinity();
    return;
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-inf") {
    *out = -std::numeric_limits<double>::infinity();
    return;
  }
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && s[0] == '+') ++begin;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end || std::isnan(value)) {
    ThrowConfigErrorAt(file, n.Mark(), path, fmt::format("expected a number; got '{}'", s));
  }
  *out = value;
}

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::string* out) {
  *out = ScalarOrThrow(n, file, path, "a string");
}

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                Distribution* out) {
  const std::string& tag = n.Tag();
  if (n.IsScalar() && (tag.empty() || tag == "?" || tag == "!")) {
    double x = 0.0;
    ReadScalar(n, file, path, &x);
    *out = Distribution::Constant(x);
    return;
  }
  const std::vector<std::string> kTags = {"!Uniform", "!Gaussian", "!TruncatedGaussian"};
  if (!n.IsMap() || (tag != kTags[0] && tag != kTags[1] && tag != kTags[2])) {
    ThrowConfigErrorAt(
        file, n.Mark(), path,
        fmt::format("expected a number or one of [!Uniform {{min, max}}, !Gaussian {{mean, "
                    "stddev}}, !TruncatedGaussian {{mean, stddev, min, max}}]; got {}{}",
                    tag.empty() || tag == "?" ? "" : tag + " ", DescribeYamlNode(n)));
  }
  DistributionFields f;
  YamlReadArchive archive(n, file, path);
  f.Serialize(&archive);
  archive.CheckNoUnknownKeys();
  const auto need = [&](const std::optional<double>& v, std::string_view key,
                        bool wanted) -> double {
    if (wanted && !v)
      ThrowConfigErrorAt(file, n.Mark(), JoinKeyPath(path, key), "required key is missing");
    if (!wanted && v) {
      ThrowConfigErrorAt(file, n.Mark(), JoinKeyPath(path, key),
                         fmt::format("unknown key for {}", tag));
    }
    return v.value_or(0.0);
  };
  // check the keys first (located errors), then let the factories check the values
  double lo = 0, hi = 0, mu = 0, sd = 0;
  if (tag == "!Uniform") {
    lo = need(f.min, "min", true);
    hi = need(f.max, "max", true);
    need(f.mean, "mean", false);
    need(f.stddev, "stddev", false);
  } else {
    mu = need(f.mean, "mean", true);
    sd = need(f.stddev, "stddev", true);
    const bool truncated = tag == "!TruncatedGaussian";
    lo = need(f.min, "min", truncated);
    hi = need(f.max, "max", truncated);
  }
  try {
    if (tag == "!Uniform") {
      *out = Distribution::Uniform(lo, hi);
    } else if (tag == "!Gaussian") {
      *out = Distribution::Gaussian(mu, sd);
    } else {
      *out = Distribution::TruncatedGaussian(mu, sd, lo, hi);
    }
  } catch (const ConfigError& e) {
    ThrowConfigErrorAt(file, n.Mark(), path, e.what());
  }
}

void WriteScalar(YAML::Emitter& out, bool v) { out << (v ? "true" : "false"); }
void WriteScalar(YAML::Emitter& out, int v) { out << fmt::format("{}", v); }
void WriteScalar(YAML::Emitter& out, std::int64_t v) { out << fmt::format("{}", v); }
void WriteScalar(YAML::Emitter& out, std::uint64_t v) { out << fmt::format("{}", v); }
void WriteScalar(YAML::Emitter& out, double v) {
  if (std::isinf(v)) {
    out << (v > 0 ? ".inf" : "-.inf");
  } else {
    out << fmt::format("{}", v);  // shortest representation that reads back exactly
  }
}
void WriteScalar(YAML::Emitter& out, const std::string& v) {
  // quote what a YAML reader would otherwise take for something else
  const bool plain_ok = !v.empty() && v != "~" && v != "null" && v != "Null" && v != "NULL" &&
                        v.find_first_of(":#{}[],&*!|>'\"%@`") == std::string::npos &&
                        v.front() != ' ' && v.back() != ' ' && v.front() != '-' && v.front() != '?';
  if (plain_ok) {
    out << v;
  } else {
    out << YAML::DoubleQuoted << v;
  }
}
void WriteScalar(YAML::Emitter& out, const Distribution& d) {
  switch (d.kind()) {
    case Distribution::Kind::kConstant:
      WriteScalar(out, d.value());
      return;
    case Distribution::Kind::kUniform:
      out << YAML::LocalTag("Uniform") << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "min" << YAML::Value;
      WriteScalar(out, d.min());
      out << YAML::Key << "max" << YAML::Value;
      WriteScalar(out, d.max());
      out << YAML::EndMap;
      return;
    case Distribution::Kind::kGaussian:
    case Distribution::Kind::kTruncatedGaussian: {
      const bool truncated = d.kind() == Distribution::Kind::kTruncatedGaussian;
      out << YAML::LocalTag(truncated ? "TruncatedGaussian" : "Gaussian") << YAML::Flow
          << YAML::BeginMap;
      out << YAML::Key << "mean" << YAML::Value;
      WriteScalar(out, d.mean());
      out << YAML::Key << "stddev" << YAML::Value;
      WriteScalar(out, d.stddev());
      if (truncated) {
        out << YAML::Key << "min" << YAML::Value;
        WriteScalar(out, d.min());
        out << YAML::Key << "max" << YAML::Value;
        WriteScalar(out, d.max());
      }
      out << YAML::EndMap;
      return;
    }
  }
}

YamlReadArchive::YamlReadArchive(const YAML::Node& node, std::string_view file,
                                 std::string_view path)
    : node_(node), file_(file), path_(path) {
  if (node_.IsNull()) return;
  RPD_DEMAND(node_.IsMap(), "YamlReadArchive needs a map");
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      ThrowConfigErrorAt(file_, it->first.Mark(), path_,
                         fmt::format("expected a plain key; got {}", DescribeYamlNode(it->first)));
    }
    const std::string& key = it->first.Scalar();
    if (!seen.insert(key).second) {
      ThrowConfigErrorAt(file_, it->first.Mark(), JoinKeyPath(path_, key), "duplicate key");
    }
  }
}

YAML::Node YamlReadArchive::Find(const std::string& key) const {
  if (node_.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

void YamlReadArchive::Fail(std::string_view key, std::string_view message) const {
  const YAML::Node child = Find(std::string(key));
  ThrowConfigErrorAt(file_, child ? child.Mark() : node_.Mark(), JoinKeyPath(path_, key), message);
}

void YamlReadArchive::CheckNoUnknownKeys() const {
  if (node_.IsNull()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    if (std::find(visited_.begin(), visited_.end(), key) == visited_.end()) {
      ThrowConfigErrorAt(file_, it->first.Mark(), JoinKeyPath(path_, key),
                         fmt::format("unknown key; expected one of {}", FormatChoices(visited_)));
    }
  }
}

}  // namespace internal
}  // namespace rpd::core
