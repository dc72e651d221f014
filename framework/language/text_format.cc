#include "framework/language/text_format.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::language {

// ---------------------------------------------------------------------------------------------
// printing

std::string FormatNumber(double value) { return fmt::format("{}", value + 0.0); }

std::string FormatMillimetres(double metres) {
  const double mm = std::round(metres * 1e9) / 1e6;
  return FormatNumber(mm);
}

namespace {
std::string FormatFrame(const Frame& f) {
  std::string out = fmt::format("({},{},{}", FormatMillimetres(f.p_WT.x()),
                                FormatMillimetres(f.p_WT.y()), FormatMillimetres(f.p_WT.z()));
  if (f.q_WT) {
    out += fmt::format(",{},{},{},{}", FormatNumber(f.q_WT->w()), FormatNumber(f.q_WT->x()),
                       FormatNumber(f.q_WT->y()), FormatNumber(f.q_WT->z()));
  }
  return out + ")";
}
}  // namespace

std::string FormatTerm(const Term& term) {
  switch (term.kind()) {
    case Term::Kind::kSymbol:
      return term.name();
    case Term::Kind::kVariable:
      return "?" + term.name();
    case Term::Kind::kNumber:
      return FormatNumber(term.number());
    case Term::Kind::kPosition:
      return fmt::format("({} {} {})", FormatMillimetres(term.position().x()),
                         FormatMillimetres(term.position().y()),
                         FormatMillimetres(term.position().z()));
    case Term::Kind::kFrame:
      return FormatFrame(term.frame());
  }
  return "";
}

std::string FormatAtom(const Atom& atom) {
  std::string out = atom.predicate + "(";
  for (size_t i = 0; i < atom.args.size(); ++i) {
    if (i) out += ",";
    out += FormatTerm(atom.args[i]);
  }
  return out + ")";
}

std::string FormatLiteral(const Literal& literal) {
  return (literal.negated ? "not " : "") + FormatAtom(literal.atom);
}

std::string FormatConjunction(const Conjunction& conjunction) {
  if (conjunction.empty()) return "true";
  std::string out;
  for (size_t i = 0; i < conjunction.size(); ++i) {
    if (i) out += " ^ ";
    out += FormatLiteral(conjunction[i]);
  }
  return out;
}

namespace {
std::string FormatDisjunct(const Conjunction& d, bool several) {
  if (several && d.size() > 1) return "(" + FormatConjunction(d) + ")";
  return FormatConjunction(d);
}

std::string FormatConditionWith(const Condition& c, std::string_view separator) {
  if (c.is_false()) return "false";
  const bool several = c.size() > 1;
  std::string out;
  for (size_t i = 0; i < c.size(); ++i) {
    if (i) out += separator;
    out += FormatDisjunct(c.disjuncts()[i], several);
  }
  return out;
}
}  // namespace

std::string FormatCondition(const Condition& condition) {
  return FormatConditionWith(condition, " v ");
}

std::string FormatConditionMultiline(const Condition& condition, std::string_view indent) {
  return FormatConditionWith(condition, fmt::format("\n{}v ", indent));
}

std::string FormatBasicOperation(const BasicOperation& bo) {
  std::string out(trace::BoName(bo.kind));
  out += "(";
  if (bo.is_motion()) {
    out += FormatTerm(bo.source) + "," + FormatTerm(bo.destination);
  } else {
    std::vector<std::string> parts;
    if (bo.object) {
      std::string part = FormatTerm(*bo.object);
      if (!bo.selection.is_true()) part += " | " + FormatCondition(bo.selection);
      parts.push_back(std::move(part));
    }
    if (bo.frame) parts.push_back(FormatTerm(*bo.frame));
    if (bo.width_counts) parts.push_back("(" + FormatNumber(*bo.width_counts) + ")");
    for (size_t i = 0; i < parts.size(); ++i) out += (i ? "," : "") + parts[i];
  }
  return out + ")";
}

namespace {
std::string FormatAnnotation(const Operator& op) {
  if (op.pre.is_true() && op.post.is_true()) return "";
  if (op.post.is_true()) return "[pre: " + FormatCondition(op.pre) + "] ";
  if (op.pre.is_true()) return "[post: " + FormatCondition(op.post) + "] ";
  return "[pre: " + FormatCondition(op.pre) + "; post: " + FormatCondition(op.post) + "] ";
}

std::string FormatBody(const std::vector<Operator>& body, bool brace_if) {
  if (body.size() == 1 && !(brace_if && body[0].kind == Operator::Kind::kIf)) {
    return FormatStep(body[0]);
  }
  if (body.empty()) return "{ }";
  std::string out = "{ ";
  for (size_t i = 0; i < body.size(); ++i) {
    if (i) out += " ; ";
    out += FormatStep(body[i]);
  }
  return out + " }";
}
}  // namespace

std::string FormatStep(const Operator& op) {
  std::string out = FormatAnnotation(op);
  switch (op.kind) {
    case Operator::Kind::kBasic:
      out += FormatBasicOperation(op.basic);
      break;
    case Operator::Kind::kCall:
      out += op.name;
      if (!op.args.empty()) {
        out += "(";
        for (size_t i = 0; i < op.args.size(); ++i) out += (i ? "," : "") + FormatTerm(op.args[i]);
        out += ")";
      }
      break;
    case Operator::Kind::kIf:
      // a lone `if` as then-body is braced so that a following `else` cannot attach to it
      out += "if " + FormatCondition(op.condition) + " then " + FormatBody(op.body, true);
      if (!op.else_body.empty()) out += " else " + FormatBody(op.else_body, false);
      break;
    case Operator::Kind::kWhile:
      out += "while " + FormatCondition(op.condition) + " do " + FormatBody(op.body, false);
      break;
    case Operator::Kind::kRepeat:
      out += "repeat " + FormatBody(op.body, false) + " until " + FormatCondition(op.condition);
      break;
    case Operator::Kind::kPlan:
      out += "{ plan " + op.name + " }";  // plans are not steps; printed for diagnostics only
      break;
  }
  return out;
}

std::string FormatPlan(const Operator& plan) {
  std::string out = "plan " + plan.name;
  if (!plan.params.empty()) {
    out += "(";
    for (size_t i = 0; i < plan.params.size(); ++i) out += (i ? ",?" : "?") + plan.params[i];
    out += ")";
  }
  out += " {\n";
  out += "  pre: " + FormatConditionMultiline(plan.pre, "    ") + "\n";
  out += "  post: " + FormatConditionMultiline(plan.post, "    ") + "\n";
  out += "  body:\n";
  for (size_t i = 0; i < plan.body.size(); ++i) {
    out += "    " + FormatStep(plan.body[i]);
    out += i + 1 < plan.body.size() ? " ;\n" : "\n";
  }
  return out + "}\n";
}

std::string FormatPlanFile(const PlanFile& file) {
  std::string out;
  for (size_t i = 0; i < file.plans.size(); ++i) {
    if (i) out += "\n";
    out += FormatPlan(file.plans[i]);
  }
  return out;
}

std::string FormatDocument(const Document& document) {
  if (document.kind == Document::Kind::kPlanFile) return FormatPlanFile(document.plans);
  return FormatConditionMultiline(document.condition, "") + "\n";
}

// ---------------------------------------------------------------------------------------------
// lexing

namespace {

constexpr int kMaxDepth = 200;
constexpr double kMaxMillimetres = 1e9;

struct Token {
  enum class Type { kName, kVariable, kNumber, kPunct, kEnd };
  Type type = Type::kEnd;
  // name (without '?' for variables), number text, or the punctuation char: a view of the text
  // being parsed (or of a literal), which outlives the parser
  std::string_view text;
  double number = 0.0;
  int line = 1;
  int column = 1;
};

bool IsNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsNameChar(char c) { return IsNameStart(c) || (c >= '0' && c <= '9') || c == '-'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

std::string Describe(const Token& t) {
  switch (t.type) {
    case Token::Type::kEnd:
      return "end of input";
    case Token::Type::kVariable:
      return "'?" + std::string(t.text) + "'";
    default:
      return "'" + std::string(t.text) + "'";
  }
}

[[noreturn]] void Fail(std::string_view file, int line, int column, std::string_view expected,
                       std::string_view got) {
  throw rpd::ParseError(fmt::format("{}: expected {}; got {}",
                                    rpd::FormatLocation(file, line, column), expected, got));
}

std::vector<Token> Lex(std::string_view text, std::string_view file) {
  std::vector<Token> tokens;
  tokens.reserve(text.size() / 2 + 16);  // about one token per two bytes in typical text
  size_t i = 0;
  int line = 1;
  int column = 1;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      advance(1);
      continue;
    }
    if (c == '#' || (c == ';' && i + 1 < text.size() && text[i + 1] == ';')) {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    Token t;
    t.line = line;
    t.column = column;
    // the logical symbols as UTF-8: ∧ (e2 88 a7), ∨ (e2 88 a8), ¬ (c2 ac)
    if (text.substr(i, 3) == "\xe2\x88\xa7" || text.substr(i, 3) == "\xe2\x88\xa8") {
      const bool is_and = text[i + 2] == '\xa7';
      t.type = is_and ? Token::Type::kPunct : Token::Type::kName;
      t.text = is_and ? "^" : "v";
      tokens.push_back(t);
      i += 3;
      column += 1;
      continue;
    }
    if (text.substr(i, 2) == "\xc2\xac") {
      t.type = Token::Type::kName;
      t.text = "not";
      tokens.push_back(t);
      i += 2;
      column += 1;
      continue;
    }
    if (IsNameStart(c)) {
      size_t j = i;
      while (j < text.size() && IsNameChar(text[j])) ++j;
      t.type = Token::Type::kName;
      t.text = text.substr(i, j - i);
      tokens.push_back(t);
      advance(j - i);
      continue;
    }
    if (c == '?') {
      size_t j = i + 1;
      if (j >= text.size() || !IsNameStart(text[j])) {
        Fail(file, line, column + 1, "a variable name after '?'",
             j >= text.size() ? "end of input" : fmt::format("'{}'", text[j]));
      }
      while (j < text.size() && IsNameChar(text[j])) ++j;
      t.type = Token::Type::kVariable;
      t.text = text.substr(i + 1, j - i - 1);
      tokens.push_back(t);
      advance(j - i);
      continue;
    }
    if (IsDigit(c) || ((c == '-' || c == '+') && i + 1 < text.size() && IsDigit(text[i + 1]))) {
      size_t j = i + 1;
      while (j < text.size() && IsDigit(text[j])) ++j;
      if (j < text.size() && text[j] == '.') {
        ++j;
        while (j < text.size() && IsDigit(text[j])) ++j;
      }
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && IsDigit(text[k])) {
          while (k < text.size() && IsDigit(text[k])) ++k;
          j = k;
        }
      }
      t.type = Token::Type::kNumber;
      t.text = text.substr(i, j - i);
      const char* begin = t.text.data() + (t.text[0] == '+' ? 1 : 0);
      const auto result = std::from_chars(begin, t.text.data() + t.text.size(), t.number);
      if (result.ec == std::errc::result_out_of_range) {
        // underflow (subnormal or below) is a value, overflow is not
        t.number = std::strtod(std::string(t.text).c_str(), nullptr);
      }
      if ((result.ec != std::errc() && result.ec != std::errc::result_out_of_range) ||
          !std::isfinite(t.number)) {
        Fail(file, line, column, "a finite number", "'" + std::string(t.text) + "'");
      }
      t.number += 0.0;
      tokens.push_back(t);
      advance(j - i);
      continue;
    }
    if (std::string_view("(),;:[]{}^|").find(c) != std::string_view::npos) {
      t.type = Token::Type::kPunct;
      t.text = text.substr(i, 1);
      tokens.push_back(t);
      advance(1);
      continue;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    Fail(file, line, column, "a name, a number, a variable or one of ( ) , ; : [ ] { } ^ | v not",
         (u >= 0x20 && u < 0x7f) ? fmt::format("'{}'", c) : fmt::format("byte 0x{:02x}", u));
  }
  Token end;
  end.line = line;
  end.column = column;
  tokens.push_back(end);
  return tokens;
}

// ---------------------------------------------------------------------------------------------
// parsing

const std::set<std::string, std::less<>>& Keywords() {
  static const std::set<std::string, std::less<>> k = {"plan", "if",     "then",  "else", "while",
                                                       "do",   "repeat", "until", "not",  "v",
                                                       "true", "false",  "equal", "nil"};
  return k;
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view file) : file_(file), tokens_(Lex(text, file)) {}

  bool AtEnd() const { return Peek().type == Token::Type::kEnd; }
  const Token& Peek(size_t ahead = 0) const {
    const size_t k = std::min(pos_ + ahead, tokens_.size() - 1);
    return tokens_[k];
  }
  bool PeekName(std::string_view name, size_t ahead = 0) const {
    return Peek(ahead).type == Token::Type::kName && Peek(ahead).text == name;
  }
  bool PeekPunct(char c, size_t ahead = 0) const {
    return Peek(ahead).type == Token::Type::kPunct && Peek(ahead).text[0] == c;
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  [[noreturn]] void FailAt(const Token& t, std::string_view expected) const {
    Fail(file_, t.line, t.column, expected, Describe(t));
  }
  void ExpectPunct(char c) {
    if (!PeekPunct(c)) FailAt(Peek(), fmt::format("'{}'", c));
    Next();
  }
  void ExpectName(std::string_view name) {
    if (!PeekName(name)) FailAt(Peek(), fmt::format("'{}'", name));
    Next();
  }
  void ExpectEnd(std::string_view what) {
    if (!AtEnd()) FailAt(Peek(), what);
  }

  // --- conditions ---------------------------------------------------------------------------

  Condition ParseCondition() {
    const Token& start = Peek();
    try {
      return ParseDisjunction();
    } catch (const rpd::DataError& e) {
      Fail(file_, start.line, start.column, "a condition of at most 4096 disjuncts in DNF",
           "a larger one");
    }
  }

  // --- terms --------------------------------------------------------------------------------

  // '(' already peeked: a position (x y z) or a frame (x,y,z[,qw,qx,qy,qz]); with allow_width a
  // single number (n) is returned as a number term
  Term ParseTuple(bool allow_position, bool allow_frame, bool allow_width) {
    const Token& open = Next();
    (void)open;
    std::vector<double> values;
    const Token& first = Peek();
    if (first.type != Token::Type::kNumber) FailAt(first, "a number");
    values.push_back(Next().number);
    if (PeekPunct(')')) {
      if (!allow_width) FailAt(Peek(), allow_frame ? "','" : "a number");
      Next();
      return Term::Number(values[0]);
    }
    const bool is_frame = PeekPunct(',');
    if (is_frame && !allow_frame) FailAt(Peek(), allow_position ? "a number" : "')'");
    if (!is_frame && !allow_position) FailAt(Peek(), allow_width ? "',' or ')'" : "','");
    while (!PeekPunct(')')) {
      if (is_frame) ExpectPunct(',');
      const Token& t = Peek();
      if (t.type != Token::Type::kNumber) FailAt(t, "a number");
      values.push_back(Next().number);
      if (!is_frame && values.size() > 3) FailAt(t, "')' after three coordinates");
      if (is_frame && values.size() > 7) FailAt(t, "')' after seven frame values");
    }
    const Token& close = Peek();
    if (!is_frame && values.size() != 3) FailAt(close, "a number (a position has three)");
    if (is_frame && values.size() != 3 && values.size() != 7) {
      FailAt(close, "',' (a frame has three coordinates, or three and a quaternion qw,qx,qy,qz)");
    }
    for (size_t k = 0; k < 3; ++k) {
      if (std::abs(values[k]) > kMaxMillimetres) {
        Fail(file_, first.line, first.column, "coordinates within ±1e9 mm",
             fmt::format("'{}'", FormatNumber(values[k])));
      }
    }
    Next();  // ')'
    const Eigen::Vector3d p(values[0] / 1000.0, values[1] / 1000.0, values[2] / 1000.0);
    if (!is_frame) return Term::Position(p);
    Frame frame;
    frame.p_WT = p;
    if (values.size() == 7) {
      const Eigen::Quaterniond q(values[3], values[4], values[5], values[6]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        Fail(file_, first.line, first.column, "a unit quaternion (qw,qx,qy,qz)",
             fmt::format("one of norm {}", FormatNumber(q.norm())));
      }
      frame.q_WT = q;
    }
    return Term::FrameTerm(frame);
  }

  Term ParseTerm() {
    const Token& t = Peek();
    switch (t.type) {
      case Token::Type::kName:
        Next();
        return Term::Symbol(std::string(t.text));
      case Token::Type::kVariable:
        Next();
        return Term::Variable(std::string(t.text));
      case Token::Type::kNumber:
        Next();
        return Term::Number(t.number);
      case Token::Type::kPunct:
        if (t.text[0] == '(') return ParseTuple(true, true, false);
        break;
      case Token::Type::kEnd:
        break;
    }
    FailAt(t, "a term (a name, ?variable, number, (x y z) position or (x,y,z) frame)");
  }

  Atom ParseAtom() {
    const Token& name = Peek();
    if (name.type != Token::Type::kName || Keywords().count(name.text)) {
      FailAt(name, "a literal (a predicate such as in(a,b), or not, true, false, '(')");
    }
    Next();
    Atom atom;
    atom.predicate = std::string(name.text);
    if (!PeekPunct('(')) FailAt(Peek(), fmt::format("'(' after predicate '{}'", name.text));
    Next();
    if (!PeekPunct(')')) {
      atom.args.push_back(ParseTerm());
      while (PeekPunct(',')) {
        Next();
        atom.args.push_back(ParseTerm());
      }
    }
    ExpectPunct(')');
    return atom;
  }

 private:
  struct DepthGuard {
    DepthGuard(Parser* p, const Token& t) : parser(p) {
      if (++parser->depth_ > kMaxDepth) {
        parser->FailAt(t, fmt::format("at most {} levels of nesting", kMaxDepth));
      }
    }
    ~DepthGuard() { --parser->depth_; }
    Parser* parser;
  };

  Condition ParseDisjunction() {
    std::vector<Conjunction> disjuncts;
    auto add = [&](Condition c) {
      if (disjuncts.size() + c.size() > kMaxDisjuncts) {
        throw rpd::DataError("condition too large");
      }
      std::vector<Conjunction> more = std::move(c).TakeDisjuncts();
      if (disjuncts.empty()) {
        disjuncts = std::move(more);
      } else {
        disjuncts.insert(disjuncts.end(), std::make_move_iterator(more.begin()),
                         std::make_move_iterator(more.end()));
      }
    };
    add(ParseConjunction());
    while (PeekName("v")) {
      Next();
      add(ParseConjunction());
    }
    return Condition::FromDisjuncts(std::move(disjuncts));
  }

  Condition ParseConjunction() {
    std::vector<Conjunction> product = {Conjunction{}};
    auto multiply = [&](Condition c) {
      if (product.size() * c.size() > kMaxDisjuncts) throw rpd::DataError("condition too large");
      std::vector<Conjunction> factor = std::move(c).TakeDisjuncts();
      if (factor.size() == 1) {
        // one disjunct (a literal, the common case): extend every product in place, so a long
        // conjunction is read in linear time
        Conjunction& b = factor[0];
        for (size_t i = 0; i + 1 < product.size(); ++i) {
          product[i].insert(product[i].end(), b.begin(), b.end());
        }
        if (!product.empty()) {
          product.back().insert(product.back().end(), std::make_move_iterator(b.begin()),
                                std::make_move_iterator(b.end()));
        }
        return;
      }
      std::vector<Conjunction> next;
      next.reserve(product.size() * factor.size());
      for (const auto& a : product) {
        for (const auto& b : factor) {
          Conjunction d = a;
          d.insert(d.end(), b.begin(), b.end());
          next.push_back(std::move(d));
        }
      }
      product = std::move(next);
    };
    multiply(ParseUnary());
    while (PeekPunct('^')) {
      Next();
      multiply(ParseUnary());
    }
    return Condition::FromDisjuncts(std::move(product));
  }

  Condition ParseUnary() {
    const Token& t = Peek();
    DepthGuard guard(this, t);
    if (PeekName("not")) {
      Next();
      return Negate(ParseUnary());
    }
    if (PeekName("true")) {
      Next();
      return Condition::True();
    }
    if (PeekName("false")) {
      Next();
      return Condition::False();
    }
    if (PeekPunct('(')) {
      Next();
      if (PeekName("equal")) {  // the seed's (equal C nil): C is false
        Next();
        Condition inner = ParseUnary();
        ExpectName("nil");
        ExpectPunct(')');
        return Negate(inner);
      }
      Condition inner = ParseDisjunction();
      ExpectPunct(')');
      return inner;
    }
    return Condition::FromLiteral(Literal::Positive(ParseAtom()));
  }

 public:
  // --- operators ------------------------------------------------------------------------------

  bool StartsStep() const {
    const Token& t = Peek();
    if (t.type == Token::Type::kPunct) return t.text[0] == '[';
    if (t.type != Token::Type::kName) return false;
    static const std::set<std::string, std::less<>> not_starts = {
        "then", "else", "do", "until", "not", "v", "true", "false", "equal", "nil", "plan"};
    return !not_starts.count(t.text);
  }

  // A plan is not a step: plans are defined at the top level only, and a body uses one by a call
  // of its name. `plan` where a sequence could go on is that mistake (nothing else may follow a
  // sequence with it), so it gets its own message.
  void RejectNestedPlan() const {
    if (PeekName("plan")) {
      FailAt(Peek(), "a step (plans are defined at the top level and used by a call)");
    }
  }

  std::vector<Operator> ParseSequence() {
    std::vector<Operator> steps;
    RejectNestedPlan();
    if (!StartsStep()) return steps;
    steps.push_back(ParseStep());
    while (true) {
      RejectNestedPlan();
      if (PeekPunct(';')) {
        Next();
        RejectNestedPlan();
        if (!StartsStep()) FailAt(Peek(), "a step after ';'");
        steps.push_back(ParseStep());
      } else if (StartsStep()) {
        steps.push_back(ParseStep());
      } else {
        return steps;
      }
    }
  }

  std::vector<Operator> ParseBody() {
    DepthGuard guard(this, Peek());
    if (PeekPunct('{')) {
      Next();
      std::vector<Operator> body = ParseSequence();
      ExpectPunct('}');
      return body;
    }
    if (!StartsStep()) FailAt(Peek(), "a step or '{'");
    std::vector<Operator> body;
    body.push_back(ParseStep());
    return body;
  }

  Operator ParseStep() {
    Condition pre;
    Condition post;
    if (PeekPunct('[')) {
      Next();
      bool any = false;
      if (PeekName("pre") && PeekPunct(':', 1)) {
        Next();
        Next();
        pre = ParseCondition();
        any = true;
        if (PeekPunct(';')) Next();
      }
      if (PeekName("post") && PeekPunct(':', 1)) {
        Next();
        Next();
        post = ParseCondition();
        any = true;
      }
      if (!any) FailAt(Peek(), "'pre:' or 'post:'");
      ExpectPunct(']');
    }
    const Token& start = Peek();
    Operator op = ParseStatement();
    op.line = start.line;
    op.column = start.column;
    op.pre = std::move(pre);
    op.post = std::move(post);
    return op;
  }

  Operator ParseStatement() {
    const Token& t = Peek();
    if (t.type != Token::Type::kName || !StartsStep() || PeekPunct('[')) {
      FailAt(t, "a step (a basic operation, a plan name, if, while or repeat)");
    }
    if (t.text == "if") {
      Next();
      Condition c = ParseCondition();
      if (PeekName("then")) Next();
      std::vector<Operator> then_body = ParseBody();
      std::vector<Operator> else_body;
      if (PeekName("else")) {
        Next();
        else_body = ParseBody();
      }
      return Operator::If(std::move(c), std::move(then_body), std::move(else_body));
    }
    if (t.text == "while") {
      Next();
      Condition c = ParseCondition();
      ExpectName("do");
      return Operator::While(std::move(c), ParseBody());
    }
    if (t.text == "repeat") {
      Next();
      std::vector<Operator> body = ParseBody();
      ExpectName("until");
      return Operator::Repeat(std::move(body), ParseCondition());
    }
    if (auto kind = trace::ParseBoKind(t.text)) {
      Next();
      return Operator::Basic(ParseBasicArgs(*kind));
    }
    Next();
    std::vector<Term> args;
    if (PeekPunct('(')) {
      Next();
      if (!PeekPunct(')')) {
        args.push_back(ParseTerm());
        while (PeekPunct(',')) {
          Next();
          args.push_back(ParseTerm());
        }
      }
      ExpectPunct(')');
    }
    return Operator::Call(std::string(t.text), std::move(args));
  }

  BasicOperation ParseBasicArgs(trace::BoKind kind) {
    BasicOperation bo;
    bo.kind = kind;
    ExpectPunct('(');
    if (bo.is_motion()) {
      bo.source = ParseMotionArg();
      ExpectPunct(',');
      bo.destination = ParseMotionArg();
      ExpectPunct(')');
      return bo;
    }
    while (true) {
      const Token& t = Peek();
      if (PeekPunct('(')) {
        Term tuple = ParseTuple(false, true, true);
        if (tuple.kind() == Term::Kind::kNumber) {
          if (bo.width_counts) FailAt(t, "at most one gripper width (n)");
          bo.width_counts = tuple.number();
        } else {
          if (bo.frame) FailAt(t, "at most one frame");
          bo.frame = tuple;
        }
      } else if (t.type == Token::Type::kName || t.type == Token::Type::kVariable) {
        if (bo.object) FailAt(t, "at most one object");
        Next();
        bo.object = t.type == Token::Type::kName ? Term::Symbol(std::string(t.text))
                                                 : Term::Variable(std::string(t.text));
        if (PeekPunct('|')) {
          Next();
          bo.selection = ParseCondition();
        }
      } else {
        FailAt(t, "an object, a ?variable, a (x,y,z) frame or a (n) gripper width");
      }
      if (PeekPunct(',')) {
        Next();
        continue;
      }
      ExpectPunct(')');
      return bo;
    }
  }

  Term ParseMotionArg() {
    const Token& t = Peek();
    if (t.type == Token::Type::kVariable) {
      Next();
      return Term::Variable(std::string(t.text));
    }
    if (!PeekPunct('(')) FailAt(t, "a (x,y,z) frame or a ?variable");
    return ParseTuple(false, true, false);
  }

  Operator ParsePlan() {
    const Token& start = Peek();
    ExpectName("plan");
    const Token& name = Peek();
    if (name.type != Token::Type::kName || Keywords().count(name.text) ||
        trace::ParseBoKind(name.text)) {
      FailAt(name, "a plan name");
    }
    Next();
    Operator plan = Operator::Plan(std::string(name.text), {});
    plan.line = start.line;
    plan.column = start.column;
    if (PeekPunct('(')) {
      Next();
      if (!PeekPunct(')')) {
        while (true) {
          const Token& v = Peek();
          if (v.type != Token::Type::kVariable) FailAt(v, "a parameter ?variable");
          Next();
          plan.params.push_back(std::string(v.text));
          if (!PeekPunct(',')) break;
          Next();
        }
      }
      ExpectPunct(')');
    }
    ExpectPunct('{');
    if (PeekName("pre") && PeekPunct(':', 1)) {
      Next();
      Next();
      plan.pre = ParseCondition();
    }
    if (PeekName("post") && PeekPunct(':', 1)) {
      Next();
      Next();
      plan.post = ParseCondition();
    }
    if (PeekName("body") && PeekPunct(':', 1)) {
      Next();
      Next();
      plan.body = ParseSequence();
    }
    if (!PeekPunct('}')) {
      FailAt(Peek(), plan.body.empty() ? "'pre:', 'post:', 'body:' or '}'" : "';' or '}'");
    }
    Next();
    return plan;
  }

  PlanFile ParsePlans() {
    PlanFile file;
    while (!AtEnd()) {
      if (!PeekName("plan")) FailAt(Peek(), "'plan' or end of input");
      file.plans.push_back(ParsePlan());
    }
    return file;
  }

 private:
  std::string file_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Condition ParseCondition(std::string_view text, std::string_view file_name) {
  Parser p(text, file_name);
  Condition c = p.ParseCondition();
  p.ExpectEnd("'^', 'v' or end of input");
  return c;
}

PlanFile ParsePlanFile(std::string_view text, std::string_view file_name) {
  Parser p(text, file_name);
  return p.ParsePlans();
}

Document ParseDocument(std::string_view text, std::string_view file_name) {
  Parser p(text, file_name);
  Document doc;
  if (p.PeekName("plan")) {
    doc.kind = Document::Kind::kPlanFile;
    doc.plans = p.ParsePlans();
  } else {
    doc.kind = Document::Kind::kCondition;
    doc.condition = p.ParseCondition();
    p.ExpectEnd("'^', 'v' or end of input");
  }
  return doc;
}

Operator ParseStep(std::string_view text, std::string_view file_name) {
  Parser p(text, file_name);
  Operator op = p.ParseStep();
  p.ExpectEnd("end of input");
  return op;
}

Program ParseProgram(std::string_view text, std::string_view file_name) {
  Parser p(text, file_name);
  Program program;
  const Token first = p.Peek();
  std::vector<Operator> steps = p.ParseSequence();
  p.ExpectEnd("';', a basic operation or end of input");
  for (auto& op : steps) {
    if (op.kind != Operator::Kind::kBasic) {
      Fail(file_name, first.line, first.column, "only basic operations in a program",
           "'" + FormatStep(op) + "'");
    }
    program.push_back(std::move(op.basic));
  }
  return program;
}

}  // namespace rpd::language
