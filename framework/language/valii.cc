#include "framework/language/valii.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::language {
namespace {

using Kind = ValIIStatement::Kind;

struct Token {
  enum class Type { kWord, kNumber, kPunct, kEnd };
  Type type = Type::kEnd;
  std::string text;
  double number = 0.0;
  int column = 0;
};

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool IsWordStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '.'; }
bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_';
}

// One line (its comment already cut off) as tokens, ending with a kEnd token.
class LineParser {
 public:
  LineParser(std::string_view file, int line, std::string_view text)
      : file_(file), line_(line), text_(text) {
    Lex();
  }

  [[noreturn]] void Fail(int column, std::string_view expected, std::string_view got) const {
    throw rpd::ParseError(
        fmt::format("{}:{}:{}: expected {}; got '{}'", file_, line_, column, expected, got));
  }
  [[noreturn]] void FailAt(const Token& t, std::string_view expected) const {
    Fail(t.column, expected, t.type == Token::Type::kEnd ? "end of line" : t.text);
  }

  const Token& Peek() const { return tokens_[pos_]; }
  const Token& Take() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }

  std::string Word(std::string_view expected) {
    const Token& t = Take();
    if (t.type != Token::Type::kWord) FailAt(t, expected);
    return t.text;
  }
  // a location or program name: a letter, then letters, digits or '.', at most 15 characters
  std::string Name(std::string_view what) {
    const Token& t = Take();
    const std::string expected =
        fmt::format("{} (a letter, then at most 14 letters, digits or '.')", what);
    if (t.type != Token::Type::kWord || !std::isalpha(static_cast<unsigned char>(t.text[0])) ||
        t.text.size() > 15 || t.text.find('_') != std::string::npos) {
      FailAt(t, expected);
    }
    return t.text;
  }
  double Number(std::string_view expected) {
    const Token& t = Take();
    if (t.type != Token::Type::kNumber) FailAt(t, expected);
    return t.number;
  }
  void Punct(char c) {
    const Token& t = Take();
    if (t.type != Token::Type::kPunct || t.text[0] != c) FailAt(t, fmt::format("'{}'", c));
  }
  void End() {
    const Token& t = Peek();
    if (t.type != Token::Type::kEnd) FailAt(t, "the end of the statement");
  }
  int line() const { return line_; }

 private:
  void Lex() {
    size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      const int column = static_cast<int>(i) + 1;
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' ||
                 (c == '.' && i + 1 < text_.size() &&
                  std::isdigit(static_cast<unsigned char>(text_[i + 1])))) {
        size_t j = i + 1;
        while (j < text_.size() &&
               (std::isdigit(static_cast<unsigned char>(text_[j])) || text_[j] == '.')) {
          ++j;
        }
        const std::string s(text_.substr(i, j - i));
        double v = 0.0;
        const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
        const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
          Fail(column, "a number", s);
        }
        tokens_.push_back({Token::Type::kNumber, s, v, column});
        i = j;
      } else if (IsWordStart(c)) {
        size_t j = i + 1;
        while (j < text_.size() && IsWordChar(text_[j])) ++j;
        tokens_.push_back({Token::Type::kWord, std::string(text_.substr(i, j - i)), 0.0, column});
        i = j;
      } else if (c == '(' || c == ')' || c == ',' || c == '=') {
        tokens_.push_back({Token::Type::kPunct, std::string(1, c), 0.0, column});
        ++i;
      } else {
        Fail(column, "a VAL II statement", std::string(1, c));
      }
    }
    tokens_.push_back({Token::Type::kEnd, "", 0.0, static_cast<int>(text_.size()) + 1});
  }

  std::string_view file_;
  int line_;
  std::string_view text_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
};

std::string Trimmed(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

const std::map<std::string, Kind>& Instructions() {
  static const std::map<std::string, Kind> m = {
      {"SET", Kind::kSet},         {"MOVE", Kind::kMove},     {"MOVES", Kind::kMoves},
      {"APPRO", Kind::kAppro},     {"APPROS", Kind::kAppros}, {"DEPART", Kind::kDepart},
      {"DEPARTS", Kind::kDeparts}, {"OPENI", Kind::kOpen},    {"OPEN", Kind::kOpen},
      {"CLOSEI", Kind::kClose},    {"CLOSE", Kind::kClose},   {"SPEED", Kind::kSpeed},
  };
  return m;
}

constexpr const char* kInstructionList =
    "an instruction (SET, MOVE, MOVES, APPRO, APPROS, DEPART, DEPARTS, OPENI, CLOSEI, OPEN, "
    "CLOSE, SPEED) or .END";

// 1 mm .. 10 m of distance, the way VAL II programs for a table-top arm use them
constexpr double kMaxCoordinateMm = 1e5;

}  // namespace

Eigen::Quaterniond RotationFromValIIAngles(double o_deg, double a_deg, double t_deg) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(o_deg * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a_deg * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(t_deg * k, Eigen::Vector3d::UnitZ()))
      .normalized();
}

ValIIProgram ParseValII(std::string_view text, std::string_view file) {
  ValIIProgram out;
  out.file = std::string(file);
  bool started = false;
  bool ended = false;
  std::map<std::string, bool> defined;  // location names (upper case) SET so far
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    ++line_no;
    const bool last = nl == text.size();
    pos = nl + 1;
    if (const size_t semi = line.find(';'); semi != std::string_view::npos) {
      line = line.substr(0, semi);
    }
    LineParser p(file, line_no, line);
    if (p.Peek().type == Token::Type::kEnd) {
      if (last) break;
      continue;
    }
    const Token first = p.Peek();
    if (ended) p.FailAt(first, "nothing after .END (only comments and blank lines)");
    const std::string keyword = first.type == Token::Type::kWord ? Upper(first.text) : "";
    if (!started) {
      if (keyword != ".PROGRAM") p.FailAt(first, ".PROGRAM name");
      p.Take();
      out.name = p.Name("a program name");
      if (p.Peek().type == Token::Type::kPunct && p.Peek().text == "(") {
        p.Take();
        p.Punct(')');
      }
      p.End();
      started = true;
      if (last) break;
      continue;
    }
    if (keyword == ".END") {
      p.Take();
      p.End();
      ended = true;
      if (last) break;
      continue;
    }
    const auto it = Instructions().find(keyword);
    if (it == Instructions().end()) p.FailAt(first, kInstructionList);
    p.Take();
    ValIIStatement s;
    s.kind = it->second;
    s.line = line_no;
    s.column = first.column;
    s.text = Trimmed(line);
    s.immediate = keyword == "OPENI" || keyword == "CLOSEI";
    const auto use_location = [&]() {
      const Token& t = p.Peek();
      const int column = t.column;
      s.location = p.Name("a location name");
      if (!defined.count(Upper(s.location))) {
        p.Fail(column, "a location set before (SET name = TRANS(...))", s.location);
      }
    };
    const auto distance = [&]() {
      const Token& t = p.Peek();
      s.value = p.Number("a distance in mm");
      if (std::abs(s.value) > kMaxCoordinateMm) {
        p.Fail(t.column, fmt::format("a distance of at most {} mm", kMaxCoordinateMm), t.text);
      }
    };
    switch (s.kind) {
      case Kind::kSet: {
        s.location = p.Name("a location name");
        p.Punct('=');
        const Token& f = p.Peek();
        if (f.type != Token::Type::kWord || Upper(f.text) != "TRANS") {
          p.FailAt(f, "TRANS(x, y, z, o, a, t)");
        }
        p.Take();
        p.Punct('(');
        static const char* const kNames[6] = {"x (mm)",      "y (mm)",      "z (mm)",
                                              "o (degrees)", "a (degrees)", "t (degrees)"};
        for (int k = 0; k < 6; ++k) {
          if (k > 0) p.Punct(',');
          const Token& t = p.Peek();
          s.trans[k] = p.Number(kNames[k]);
          const double limit = k < 3 ? kMaxCoordinateMm : 720.0;
          if (std::abs(s.trans[k]) > limit) {
            p.Fail(t.column, fmt::format("{} within +-{}", kNames[k], limit), t.text);
          }
        }
        p.Punct(')');
        defined[Upper(s.location)] = true;
        break;
      }
      case Kind::kMove:
      case Kind::kMoves:
        use_location();
        break;
      case Kind::kAppro:
      case Kind::kAppros:
        use_location();
        p.Punct(',');
        distance();
        break;
      case Kind::kDepart:
      case Kind::kDeparts:
        distance();
        break;
      case Kind::kSpeed: {
        const Token& t = p.Peek();
        s.value = p.Number("a speed in percent");
        if (!(s.value > 0.0 && s.value <= 100.0)) p.Fail(t.column, "a speed in (0, 100]", t.text);
        break;
      }
      case Kind::kOpen:
      case Kind::kClose:
        break;
    }
    p.End();
    out.statements.push_back(std::move(s));
    if (last) break;
  }
  if (!started) {
    throw rpd::ParseError(
        fmt::format("{}:{}:1: expected .PROGRAM name; got the end of the file", file, line_no));
  }
  if (!ended) {
    throw rpd::ParseError(
        fmt::format("{}:{}:1: expected .END; got the end of the file", file, line_no));
  }
  return out;
}

ValIIProgram LoadValII(const std::string& path) { return ParseValII(core::ReadFile(path), path); }

std::string ValIICommand::Where(const ValIIProgram& program) const {
  if (statement == nullptr) return program.file;
  return fmt::format("{}:{}:{}", program.file, statement->line, statement->column);
}

std::vector<ValIICommand> ValIICommands(const ValIIProgram& program,
                                        const Eigen::Isometry3d& X_WT_start) {
  std::map<std::string, Eigen::Isometry3d> locations;
  std::vector<ValIICommand> out;
  Eigen::Isometry3d current = X_WT_start;
  double speed = 100.0;
  const auto along_tool_z = [](const Eigen::Isometry3d& X, double mm) {
    Eigen::Isometry3d Y = X;
    Y.translation() += X.linear() * Eigen::Vector3d(0, 0, -mm / 1000.0);
    return Y;
  };
  for (const ValIIStatement& s : program.statements) {
    ValIICommand c;
    c.statement = &s;
    c.speed = speed;
    switch (s.kind) {
      case Kind::kSet: {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = RotationFromValIIAngles(s.trans[3], s.trans[4], s.trans[5]).toRotationMatrix();
        X.translation() = Eigen::Vector3d(s.trans[0], s.trans[1], s.trans[2]) / 1000.0;
        locations[Upper(s.location)] = X;
        continue;
      }
      case Kind::kSpeed:
        speed = s.value;
        continue;
      case Kind::kMove:
      case Kind::kMoves:
        c.kind = s.kind == Kind::kMove ? ValIICommand::Kind::kJoint : ValIICommand::Kind::kStraight;
        c.X_WT = locations.at(Upper(s.location));
        break;
      case Kind::kAppro:
      case Kind::kAppros:
        c.kind =
            s.kind == Kind::kAppro ? ValIICommand::Kind::kJoint : ValIICommand::Kind::kStraight;
        c.X_WT = along_tool_z(locations.at(Upper(s.location)), s.value);
        break;
      case Kind::kDepart:
      case Kind::kDeparts:
        c.kind =
            s.kind == Kind::kDepart ? ValIICommand::Kind::kJoint : ValIICommand::Kind::kStraight;
        c.X_WT = along_tool_z(current, s.value);
        c.depart = true;
        break;
      case Kind::kOpen:
      case Kind::kClose:
        c.kind = s.kind == Kind::kOpen ? ValIICommand::Kind::kOpen : ValIICommand::Kind::kClose;
        out.push_back(c);
        continue;
    }
    current = c.X_WT;
    out.push_back(c);
  }
  return out;
}

}  // namespace rpd::language
