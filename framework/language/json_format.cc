#include "framework/language/json_format.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"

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
  json j = {{"bo", std::string(BoName(bo.kind))}};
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

class Reader {
 public:
  explicit Reader(std::string_view file) : file_(file) {}

  [[noreturn]] void Fail(const std::string& path, std::string_view expected,
                         std::string_view got) const {
    throw rpd::ParseError(fmt::format("{}: {}: expected {}; got {}", file_,
                                      path.empty() ? "/" : path, expected, got));
  }

  const json& Object(const json& j, const std::string& path,
                     const std::set<std::string>& allowed) const {
    if (!j.is_object()) Fail(path, "an object", TypeName(j));
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!allowed.count(it.key())) {
        std::string keys;
        for (const auto& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
        Fail(path, fmt::format("one of the keys [{}]", keys), fmt::format("'{}'", it.key()));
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
    auto kind = BoKindFromName(name);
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
    if (BoKindFromName(s))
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
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw rpd::ParseError(
        fmt::format("{}: invalid JSON at byte {}: {}", file_name, e.byte, e.what()));
  } catch (const json::exception& e) {
    // out_of_range.406: a number literal that overflows a double ("1e400").
    throw rpd::ParseError(fmt::format("{}: invalid JSON: {}", file_name, e.what()));
  }
  return DocumentFromJson(j, file_name);
}

}  // namespace rpd::language
