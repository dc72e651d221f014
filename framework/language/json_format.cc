#include "framework/language/json_format.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/text_position.h"

namespace rpd::language {

using nlohmann::json;

namespace {
json Vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json Sequence(const std::vector<Operator>& ops) {
  json a = json::array();
  for (const auto& op : ops) a.push_back(OperatorToJson(op));
  return a;
}
}  // namespace

json TermToJson(const Term& term) {
  switch (term.kind()) {
    case Term::Kind::kSymbol:
      return {{"symbol", term.name()}};
    case Term::Kind::kVariable:
      return {{"variable", term.name()}};
    case Term::Kind::kNumber:
      return {{"number", term.number()}};
    case Term::Kind::kPosition:
      return {{"position", Vector(term.position())}};
    case Term::Kind::kFrame: {
      json f = {{"p_WT", Vector(term.position())}};
      if (const auto& q = term.frame().q_WT)
        f["q_WT"] = json::array({q->w(), q->x(), q->y(), q->z()});
      return {{"frame", f}};
    }
  }
  return {};
}

json LiteralToJson(const Literal& literal) {
  json args = json::array();
  for (const auto& a : literal.atom.args) args.push_back(TermToJson(a));
  return {{"predicate", literal.atom.predicate}, {"args", args}, {"negated", literal.negated}};
}

json ConditionToJson(const Condition& condition) {
  json out = json::array();
  for (const auto& d : condition.disjuncts()) {
    json conj = json::array();
    for (const auto& lit : d) conj.push_back(LiteralToJson(lit));
    out.push_back(conj);
  }
  return out;
}

json BasicOperationToJson(const BasicOperation& bo) {
  json j = {{"bo", std::string(trace::BoName(bo.kind))}};
  if (bo.is_motion()) {
    j["source"] = TermToJson(bo.source);
    j["destination"] = TermToJson(bo.destination);
    return j;
  }
  if (bo.object) j["object"] = TermToJson(*bo.object);
  if (!bo.selection.is_true()) j["selection"] = ConditionToJson(bo.selection);
  if (bo.frame) j["frame"] = TermToJson(*bo.frame);
  if (bo.width_counts) j["width_counts"] = *bo.width_counts;
  return j;
}

json OperatorToJson(const Operator& op) {
  json j;
  switch (op.kind) {
    case Operator::Kind::kBasic:
      j["kind"] = "basic";
      j["bo"] = BasicOperationToJson(op.basic);
      break;
    case Operator::Kind::kIf:
      j["kind"] = "if";
      j["condition"] = ConditionToJson(op.condition);
      j["then"] = Sequence(op.body);
      j["else"] = Sequence(op.else_body);
      break;
    case Operator::Kind::kWhile:
      j["kind"] = "while";
      j["condition"] = ConditionToJson(op.condition);
      j["body"] = Sequence(op.body);
      break;
    case Operator::Kind::kRepeat:
      j["kind"] = "repeat";
      j["body"] = Sequence(op.body);
      j["until"] = ConditionToJson(op.condition);
      break;
    case Operator::Kind::kPlan:
      j["kind"] = "plan";
      j["name"] = op.name;
      j["params"] = op.params;
      j["body"] = Sequence(op.body);
      break;
    case Operator::Kind::kCall: {
      j["kind"] = "call";
      j["name"] = op.name;
      json args = json::array();
      for (const auto& a : op.args) args.push_back(TermToJson(a));
      j["args"] = args;
      break;
    }
  }
  j["pre"] = ConditionToJson(op.pre);
  j["post"] = ConditionToJson(op.post);
  return j;
}

json DocumentToJson(const Document& document) {
  json j = {{"format", "rpd-language"}, {"version", 1}};
  if (document.kind == Document::Kind::kCondition) {
    j["kind"] = "condition";
    j["condition"] = ConditionToJson(document.condition);
  } else {
    j["kind"] = "plans";
    j["plans"] = Sequence(document.plans.plans);
  }
  return j;
}

std::string FormatJson(const Document& document) { return DocumentToJson(document).dump(2) + "\n"; }

// ---------------------------------------------------------------------------------------------
// reading

namespace {

std::string TypeName(const json& j) { return j.type_name(); }

// what the text format can print and read back: NAME = [A-Za-z_][A-Za-z0-9_-]*
bool IsName(const std::string& s) {
  if (s.empty()) return false;
  auto start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!start(s[0])) return false;
  for (char c : s) {
    if (!start(c) && !(c >= '0' && c <= '9') && c != '-') return false;
  }
  return true;
}

bool IsReserved(const std::string& s) {
  static const std::set<std::string> k = {"plan", "if",     "then",  "else", "while",
                                          "do",   "repeat", "until", "not",  "v",
                                          "true", "false",  "equal", "nil"};
  return k.count(s) > 0;
}

// ---- source locations in JSON text

// Walks valid JSON text (json::parse accepted it) along a JSON pointer as the Reader builds them
// ("/plans/0/body/2", keys unescaped) without building anything: the byte offset of the value the
// pointer names, or of the key `key` in that object when `key` is not empty. Stops at the deepest
// value it reaches when a segment does not resolve. Linear in the text.
class JsonLocator {
 public:
  explicit JsonLocator(std::string_view text) : t_(text) {}

  size_t Locate(std::string_view pointer, std::string_view key) {
    i_ = 0;
    SkipSpace();
    size_t pos = 0;
    while (pos < pointer.size() && pointer[pos] == '/') {
      const size_t end = std::min(pointer.find('/', pos + 1), pointer.size());
      if (!Enter(pointer.substr(pos + 1, end - pos - 1))) return i_;
      pos = end;
    }
    if (!key.empty() && At('{')) {
      const size_t value = i_;
      const size_t found = FindMember(key, true);
      return found == kNone ? value : found;
    }
    return i_;
  }

 private:
  static constexpr size_t kNone = static_cast<size_t>(-1);

  bool At(char c) const { return i_ < t_.size() && t_[i_] == c; }
  void SkipSpace() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r'))
      ++i_;
  }
  void SkipString() {  // at the opening quote
    for (++i_; i_ < t_.size() && t_[i_] != '"'; ++i_) {
      if (t_[i_] == '\\') ++i_;
    }
    ++i_;
  }
  void SkipValue() {  // iterative: nesting depth is not bounded by the stack
    if (At('"')) return SkipString();
    if (At('{') || At('[')) {
      int depth = 0;
      do {
        if (At('"')) {
          SkipString();
          continue;
        }
        if (At('{') || At('[')) ++depth;
        if (At('}') || At(']')) --depth;
        ++i_;
      } while (depth > 0 && i_ < t_.size());
      return;
    }
    while (i_ < t_.size() && std::string_view(",]} \t\n\r").find(t_[i_]) == std::string_view::npos)
      ++i_;
  }
  // the decoded key at i_ (a string token)
  std::string ReadKey() {
    const size_t begin = i_;
    SkipString();
    const std::string_view token = t_.substr(begin, i_ - begin);
    if (token.find('\\') == std::string_view::npos) {
      return std::string(token.substr(1, token.size() - 2));
    }
    return json::parse(token).get<std::string>();
  }
  // In the object at i_: the offset of the last member named `name` (its key when `at_key`, else
  // its value; the last, as json::parse keeps the last of duplicate keys), or kNone. Leaves i_
  // after the object.
  size_t FindMember(std::string_view name, bool at_key) {
    size_t found = kNone;
    ++i_;
    for (SkipSpace(); At('"'); SkipSpace()) {
      const size_t key_pos = i_;
      const bool match = ReadKey() == name;
      SkipSpace();
      ++i_;  // ':'
      SkipSpace();
      if (match) found = at_key ? key_pos : i_;
      SkipValue();
      SkipSpace();
      if (At(',')) ++i_;
    }
    return found;
  }
  // moves i_ to the member or element `segment` of the value at i_
  bool Enter(std::string_view segment) {
    if (At('{')) {
      const size_t found = FindMember(segment, false);
      if (found == kNone) return false;
      i_ = found;
      return true;
    }
    if (!At('[')) return false;
    size_t index = 0;
    for (char c : segment) {
      if (c < '0' || c > '9') return false;
      index = index * 10 + static_cast<size_t>(c - '0');
    }
    const size_t array = i_;
    ++i_;
    SkipSpace();
    for (size_t k = 0; k < index; ++k) {
      if (At(']') || i_ >= t_.size()) {
        i_ = array;
        return false;
      }
      SkipValue();
      SkipSpace();
      if (At(',')) ++i_;
      SkipSpace();
    }
    if (At(']') || i_ >= t_.size()) {
      i_ = array;
      return false;
    }
    return true;
  }

  std::string_view t_;
  size_t i_ = 0;
};

// Builds the DOM exactly as json::parse does, but reports a syntax error (and nlohmann's
// out_of_range.406, a number that overflows a double, which carries no position of its own) with
// the byte position where the parser stopped.
class DomBuilder {
 public:
  explicit DomBuilder(json* root) : root_(root) {}

  bool null() { return Put(nullptr) != nullptr; }
  bool boolean(bool v) { return Put(v) != nullptr; }
  bool number_integer(json::number_integer_t v) { return Put(v) != nullptr; }
  bool number_unsigned(json::number_unsigned_t v) { return Put(v) != nullptr; }
  bool number_float(json::number_float_t v, const json::string_t&) { return Put(v) != nullptr; }
  bool string(json::string_t& v) { return Put(std::move(v)) != nullptr; }
  bool binary(json::binary_t& v) { return Put(json::binary(std::move(v))) != nullptr; }
  bool start_object(std::size_t) {
    stack_.push_back(Put(json::object()));
    return true;
  }
  bool key(json::string_t& k) {
    key_ = std::move(k);
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    stack_.push_back(Put(json::array()));
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& e) {
    // `position` counts the bytes read, the offending one included: a syntax error is located at
    // that byte, a number overflow (406) at the start of the number
    error_offset_ = position > 0 ? position - 1 : 0;
    if (e.id == 406 && position >= last_token.size()) error_offset_ = position - last_token.size();
    error_ = e.what();
    return false;
  }

  /// The byte offset of the syntax error.
  size_t error_offset() const { return error_offset_; }
  const std::string& error() const { return error_; }

 private:
  json* Put(json value) {
    if (stack_.empty()) {
      *root_ = std::move(value);
      return root_;
    }
    json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    json& slot = parent[key_];
    slot = std::move(value);
    return &slot;
  }

  json* root_;
  std::vector<json*> stack_;
  std::string key_;
  size_t error_offset_ = 0;
  std::string error_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column
// 2: " prefix (the location is given in FILE:LINE:COL form) and on one line
std::string JsonErrorDetail(std::string_view what) {
  if (!what.empty() && what[0] == '[') {
    const size_t close = what.find("] ");
    if (close != std::string_view::npos) what.remove_prefix(close + 2);
  }
  if (what.substr(0, 11) == "parse error") {
    const size_t colon = what.find(": ");
    if (colon != std::string_view::npos) what.remove_prefix(colon + 2);
  }
  std::string out;
  for (char c : what) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

class Reader {
 public:
  explicit Reader(std::string_view file) : file_(file) {}
  /// With the text the JSON value was parsed from: messages locate the offending value.
  Reader(std::string_view file, std::string_view text)
      : file_(file), text_(text), has_text_(true) {}

  /// `key`: the offending key of the object at `path` (an unknown key), located instead of the
  /// object.
  [[noreturn]] void Fail(const std::string& path, std::string_view expected, std::string_view got,
                         std::string_view key = {}) const {
    std::string where = file_;
    if (has_text_) {
      const auto [line, column] = core::LineColumnAt(text_, JsonLocator(text_).Locate(path, key));
      where = rpd::FormatLocation(file_, line, column);
    }
    throw rpd::ParseError(fmt::format("{}: {}: expected {}; got {}", where,
                                      path.empty() ? "/" : path, expected, got));
  }

  const json& Object(const json& j, const std::string& path,
                     const std::set<std::string>& allowed) const {
    if (!j.is_object()) Fail(path, "an object", TypeName(j));
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!allowed.count(it.key())) {
        std::string keys;
        for (const auto& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
        Fail(path, fmt::format("one of the keys [{}]", keys), fmt::format("'{}'", it.key()),
             it.key());
      }
    }
    return j;
  }

  const json& Member(const json& j, const std::string& path, const char* key) const {
    auto it = j.find(key);
    if (it == j.end()) Fail(path, fmt::format("key '{}'", key), "none");
    return *it;
  }

  std::string String(const json& j, const std::string& path) const {
    if (!j.is_string()) Fail(path, "a string", TypeName(j));
    return j.get<std::string>();
  }

  double Number(const json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, "a number", TypeName(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) Fail(path, "a finite number", "a non-finite one");
    return x;
  }

  const json& Array(const json& j, const std::string& path) const {
    if (!j.is_array()) Fail(path, "an array", TypeName(j));
    return j;
  }

  std::vector<double> Numbers(const json& j, const std::string& path, size_t n) const {
    Array(j, path);
    if (j.size() != n) Fail(path, fmt::format("{} numbers", n), fmt::format("{}", j.size()));
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) out.push_back(Number(j[i], fmt::format("{}/{}", path, i)));
    return out;
  }

  Term ReadTerm(const json& j, const std::string& path) const {
    Object(j, path, {"symbol", "variable", "number", "position", "frame"});
    if (j.size() != 1)
      Fail(path, "exactly one of symbol, variable, number, position, frame",
           fmt::format("{} keys", j.size()));
    const std::string key = j.begin().key();
    const json& value = j.begin().value();
    const std::string sub = path + "/" + key;
    if (key == "symbol") return Term::Symbol(Name(value, sub, false));
    if (key == "variable") return Term::Variable(Name(value, sub, false));
    if (key == "number") return Term::Number(Number(value, sub));
    if (key == "position") return Term::Position(Coordinates(value, sub));
    Object(value, sub, {"p_WT", "q_WT"});
    Frame f;
    f.p_WT = Coordinates(Member(value, sub, "p_WT"), sub + "/p_WT");
    if (value.contains("q_WT")) {
      auto q = Numbers(value["q_WT"], sub + "/q_WT", 4);
      f.q_WT = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (std::abs(f.q_WT->norm() - 1.0) > 1e-3) {
        Fail(sub + "/q_WT", "a unit quaternion [w, x, y, z]", "another one");
      }
    }
    return Term::FrameTerm(f);
  }

  // a name the text format can print: NAME syntax, and (for predicates and plans) not reserved
  std::string Name(const json& j, const std::string& path, bool not_reserved) const {
    const std::string s = String(j, path);
    if (!IsName(s) || (not_reserved && IsReserved(s))) {
      Fail(path,
           not_reserved ? "a name ([A-Za-z_][A-Za-z0-9_-]*, not a reserved word)"
                        : "a name ([A-Za-z_][A-Za-z0-9_-]*)",
           fmt::format("'{}'", s));
    }
    return s;
  }

  // metres, within the text format's ±1e9 mm
  Eigen::Vector3d Coordinates(const json& j, const std::string& path) const {
    auto v = Numbers(j, path, 3);
    for (double x : v) {
      if (std::abs(x) > 1e6) Fail(path, "coordinates within ±1e6 m", fmt::format("{}", x));
    }
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  // a frame (or, with variable_ok, a variable); with object a symbol or a variable
  Term ReadKind(const json& j, const std::string& path, bool variable_ok, bool object) const {
    Term t = ReadTerm(j, path);
    const bool ok = object ? (t.is_symbol() || t.is_variable())
                           : (t.kind() == Term::Kind::kFrame || (variable_ok && t.is_variable()));
    if (!ok) {
      Fail(path,
           object ? "a symbol or a variable" : (variable_ok ? "a frame or a variable" : "a frame"),
           "another kind of term");
    }
    return t;
  }

  Literal ReadLiteral(const json& j, const std::string& path) const {
    Object(j, path, {"predicate", "args", "negated"});
    Literal lit;
    lit.atom.predicate = Name(Member(j, path, "predicate"), path + "/predicate", true);
    const json& args = Array(Member(j, path, "args"), path + "/args");
    for (size_t i = 0; i < args.size(); ++i) {
      lit.atom.args.push_back(ReadTerm(args[i], fmt::format("{}/args/{}", path, i)));
    }
    if (j.contains("negated")) {
      if (!j["negated"].is_boolean()) Fail(path + "/negated", "a boolean", TypeName(j["negated"]));
      lit.negated = j["negated"].get<bool>();
    }
    return lit;
  }

  Condition ReadCondition(const json& j, const std::string& path) const {
    Array(j, path);
    std::vector<Conjunction> disjuncts;
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string dp = fmt::format("{}/{}", path, i);
      Array(j[i], dp);
      Conjunction c;
      for (size_t k = 0; k < j[i].size(); ++k) {
        c.push_back(ReadLiteral(j[i][k], fmt::format("{}/{}", dp, k)));
      }
      disjuncts.push_back(std::move(c));
    }
    return Condition::FromDisjuncts(std::move(disjuncts));
  }

  BasicOperation ReadBasic(const json& j, const std::string& path) const {
    Object(j, path,
           {"bo", "source", "destination", "object", "selection", "frame", "width_counts"});
    const std::string name = String(Member(j, path, "bo"), path + "/bo");
    auto kind = trace::ParseBoKind(name);
    if (!kind) {
      Fail(path + "/bo", "one of grip, ungrip, approach, depart, transfer",
           fmt::format("'{}'", name));
    }
    BasicOperation bo;
    bo.kind = *kind;
    if (bo.is_motion()) {
      for (const char* k : {"object", "selection", "frame", "width_counts"}) {
        if (j.contains(k)) Fail(path, "no key '" + std::string(k) + "' in a motion", "one");
      }
      bo.source = ReadKind(Member(j, path, "source"), path + "/source", true, false);
      bo.destination = ReadKind(Member(j, path, "destination"), path + "/destination", true, false);
      return bo;
    }
    for (const char* k : {"source", "destination"}) {
      if (j.contains(k)) Fail(path, "no key '" + std::string(k) + "' in grip/ungrip", "one");
    }
    if (j.contains("object")) bo.object = ReadKind(j["object"], path + "/object", false, true);
    if (j.contains("selection")) {
      if (!bo.object) Fail(path, "an 'object' with the 'selection'", "none");
      bo.selection = ReadCondition(j["selection"], path + "/selection");
    }
    if (j.contains("frame")) bo.frame = ReadKind(j["frame"], path + "/frame", false, false);
    if (j.contains("width_counts"))
      bo.width_counts = Number(j["width_counts"], path + "/width_counts");
    if (!bo.object && !bo.frame && !bo.width_counts) {
      Fail(path, "at least one of 'object', 'frame', 'width_counts'", "none");
    }
    return bo;
  }

  std::string PlanName(const json& j, const std::string& path) const {
    const std::string s = Name(j, path, true);
    if (trace::ParseBoKind(s))
      Fail(path, "a plan name (not a basic operation)", fmt::format("'{}'", s));
    return s;
  }

  std::vector<Operator> ReadSequence(const json& j, const std::string& path) const {
    Array(j, path);
    std::vector<Operator> out;
    for (size_t i = 0; i < j.size(); ++i) {
      out.push_back(ReadOperator(j[i], fmt::format("{}/{}", path, i)));
      if (out.back().kind == Operator::Kind::kPlan) {
        Fail(fmt::format("{}/{}/kind", path, i), "a step (basic, if, while, repeat, call)",
             "'plan' (plans are defined at the top level and used by a call)");
      }
    }
    return out;
  }

  Operator ReadOperator(const json& j, const std::string& path) const {
    if (!j.is_object()) Fail(path, "an object", TypeName(j));
    const std::string kind = String(Member(j, path, "kind"), path + "/kind");
    Operator op;
    if (kind == "basic") {
      Object(j, path, {"kind", "pre", "post", "bo"});
      op = Operator::Basic(ReadBasic(Member(j, path, "bo"), path + "/bo"));
    } else if (kind == "if") {
      Object(j, path, {"kind", "pre", "post", "condition", "then", "else"});
      op = Operator::If(
          ReadCondition(Member(j, path, "condition"), path + "/condition"),
          ReadSequence(Member(j, path, "then"), path + "/then"),
          j.contains("else") ? ReadSequence(j["else"], path + "/else") : std::vector<Operator>{});
    } else if (kind == "while") {
      Object(j, path, {"kind", "pre", "post", "condition", "body"});
      op = Operator::While(ReadCondition(Member(j, path, "condition"), path + "/condition"),
                           ReadSequence(Member(j, path, "body"), path + "/body"));
    } else if (kind == "repeat") {
      Object(j, path, {"kind", "pre", "post", "body", "until"});
      op = Operator::Repeat(ReadSequence(Member(j, path, "body"), path + "/body"),
                            ReadCondition(Member(j, path, "until"), path + "/until"));
    } else if (kind == "plan") {
      Object(j, path, {"kind", "pre", "post", "name", "params", "body"});
      op = Operator::Plan(PlanName(Member(j, path, "name"), path + "/name"),
                          ReadSequence(Member(j, path, "body"), path + "/body"));
      if (j.contains("params")) {
        const json& ps = Array(j["params"], path + "/params");
        for (size_t i = 0; i < ps.size(); ++i) {
          op.params.push_back(Name(ps[i], fmt::format("{}/params/{}", path, i), false));
        }
      }
    } else if (kind == "call") {
      Object(j, path, {"kind", "pre", "post", "name", "args"});
      std::vector<Term> args;
      if (j.contains("args")) {
        const json& as = Array(j["args"], path + "/args");
        for (size_t i = 0; i < as.size(); ++i) {
          args.push_back(ReadTerm(as[i], fmt::format("{}/args/{}", path, i)));
        }
      }
      op = Operator::Call(PlanName(Member(j, path, "name"), path + "/name"), std::move(args));
    } else {
      Fail(path + "/kind", "one of basic, if, while, repeat, plan, call",
           fmt::format("'{}'", kind));
    }
    if (j.contains("pre")) op.pre = ReadCondition(j["pre"], path + "/pre");
    if (j.contains("post")) op.post = ReadCondition(j["post"], path + "/post");
    return op;
  }

  Document ReadDocument(const json& j) const {
    Object(j, "", {"format", "version", "kind", "condition", "plans"});
    if (String(Member(j, "", "format"), "/format") != "rpd-language") {
      Fail("/format", "'rpd-language'", fmt::format("'{}'", j["format"].get<std::string>()));
    }
    if (Number(Member(j, "", "version"), "/version") != 1) {
      Fail("/version", "1", j["version"].dump());
    }
    const std::string kind = String(Member(j, "", "kind"), "/kind");
    Document doc;
    if (kind == "condition") {
      doc.kind = Document::Kind::kCondition;
      doc.condition = ReadCondition(Member(j, "", "condition"), "/condition");
    } else if (kind == "plans") {
      doc.kind = Document::Kind::kPlanFile;
      const json& plans = Array(Member(j, "", "plans"), "/plans");
      if (plans.empty()) Fail("/plans", "at least one plan", "none");
      for (size_t i = 0; i < plans.size(); ++i) {
        Operator op = ReadOperator(plans[i], fmt::format("/plans/{}", i));
        if (op.kind != Operator::Kind::kPlan) {
          Fail(fmt::format("/plans/{}/kind", i), "'plan'", "another kind");
        }
        doc.plans.plans.push_back(std::move(op));
      }
    } else {
      Fail("/kind", "one of condition, plans", fmt::format("'{}'", kind));
    }
    return doc;
  }

 private:
  std::string file_;
  std::string_view text_;
  bool has_text_ = false;
};

}  // namespace

Term TermFromJson(const json& j, std::string_view file_name) {
  return Reader(file_name).ReadTerm(j, "");
}
Condition ConditionFromJson(const json& j, std::string_view file_name) {
  return Reader(file_name).ReadCondition(j, "");
}
Operator OperatorFromJson(const json& j, std::string_view file_name) {
  return Reader(file_name).ReadOperator(j, "");
}
Document DocumentFromJson(const json& j, std::string_view file_name) {
  return Reader(file_name).ReadDocument(j);
}

Document ParseJson(std::string_view text, std::string_view file_name) {
  json j;
  DomBuilder builder(&j);
  if (!json::sax_parse(text.begin(), text.end(), &builder)) {
    const auto [line, column] = core::LineColumnAt(text, builder.error_offset());
    throw rpd::ParseError(fmt::format("{}: invalid JSON: {}",
                                      rpd::FormatLocation(file_name, line, column),
                                      JsonErrorDetail(builder.error())));
  }
  return Reader(file_name, text).ReadDocument(j);
}

}  // namespace rpd::language
