#pragma once

// The text format of the planning language: printing and parsing of terms, conditions, basic
// operations, plans and plan files, in the seed's notation (grammar in README.md).
//
//   position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder)
//   (A ^ B) v (C ^ D)            not space(cylinder,(-70 180 530))
//   transfer((220,92,378),(220,223,402))      grip((220,223,429),(2692))
//   plan fig12 { pre: ... post: ... body: OG1 ; if not space(...) then OG2 ; OG4 }
//
// Positions `(x y z)` (spaces) and frames `(x,y,z)` / `(x,y,z,qw,qx,qy,qz)` (commas) are written in
// millimetres and held in metres. Printing writes millimetres rounded to 1e-6 mm with the shortest
// digits that read back to the same value, so print(parse(print(x))) == print(x) for every x, and a
// text printed by this module parses and prints back identically.
//
// On input the seed's forms are also accepted and printed in the canonical form:
// `(equal (C) nil)` for `not C`, redundant parentheses, `if C OG2` without `then`, steps without
// `;` between them, `;;` comments (as in the seed's Figure 12), and the symbols ∧ ∨ ¬.
//
// Every function that parses throws rpd::ParseError "FILE:LINE:COL: expected ...; got ..." on
// malformed input (and only that).

#include <string>
#include <string_view>

#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/term.h"

namespace rpd::language {

/// A parsed file: a condition file holds one condition; a plan file starts with `plan`.
struct Document {
  enum class Kind { kCondition, kPlanFile };
  Kind kind = Kind::kCondition;
  Condition condition;
  PlanFile plans;
};

/// Parses either kind of file (a plan file when its first word is `plan`).
Document ParseDocument(std::string_view text, std::string_view file_name = "<text>");
/// Parses one condition (the whole text).
Condition ParseCondition(std::string_view text, std::string_view file_name = "<text>");
/// Parses a file of plan definitions.
PlanFile ParsePlanFile(std::string_view text, std::string_view file_name = "<text>");
/// Parses one step of a plan body (a BO, a call, an if/while/repeat, with an optional
/// `[pre: ...; post: ...]` annotation in front).
Operator ParseStep(std::string_view text, std::string_view file_name = "<text>");
/// Parses a sequence of BOs separated by `;` (or newlines) into a program.
Program ParseProgram(std::string_view text, std::string_view file_name = "<text>");

/// Millimetres for a length in metres: rounded to 1e-6 mm, shortest round-trip digits.
std::string FormatMillimetres(double metres);
/// Shortest round-trip digits ("2692", "0.5", "1e+20").
std::string FormatNumber(double value);

std::string FormatTerm(const Term& term);
std::string FormatAtom(const Atom& atom);
std::string FormatLiteral(const Literal& literal);
/// Literals joined by " ^ " ("true" when empty).
std::string FormatConjunction(const Conjunction& conjunction);
/// One line: `A ^ B`, `(A ^ B) v C`, `true`, `false`. Multi-literal disjuncts are parenthesized
/// when there is more than one disjunct.
std::string FormatCondition(const Condition& condition);
/// Like FormatCondition, but with more than one disjunct each disjunct after the first starts a
/// new line: "\n" + indent + "v ".
std::string FormatConditionMultiline(const Condition& condition, std::string_view indent);
std::string FormatBasicOperation(const BasicOperation& bo);
/// One step on one line (nested bodies in braces when they hold more than one step).
std::string FormatStep(const Operator& op);
/// A plan definition, multi-line, ending with "}\n".
std::string FormatPlan(const Operator& plan);
/// The plans separated by blank lines.
std::string FormatPlanFile(const PlanFile& file);
/// A condition file (multi-line condition + "\n") or a plan file.
std::string FormatDocument(const Document& document);

}  // namespace rpd::language
