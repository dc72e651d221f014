#pragma once

// How oracles match text they were given (scenario intentions, answers files, console input)
// against the items a question offers.

#include <string>
#include <string_view>
#include <vector>

#include "framework/language/condition.h"
#include "framework/language/term.h"

namespace rpd::oracles {

/// Parses one literal of the text format ("in(cyl1,shelf9)", "not space(cube,(1 2 3))"). Throws
/// rpd::ParseError (with `file_name` and the position in `text`) when it is not exactly one
/// literal.
language::Literal ParseLiteral(std::string_view text, std::string_view file_name);
/// Parses one term ("cyl1", "(220 225 460)", "(220,225,480)", "?x"). Throws rpd::ParseError.
language::Term ParseTerm(std::string_view text, std::string_view file_name);

/// Equal predicates, polarity and arities; symbols and variables by name; numbers by the
/// language's tolerance; positions and frame positions within `position_tolerance` metres.
bool LiteralsAgree(const language::Literal& a, const language::Literal& b,
                   double position_tolerance);
bool TermsAgree(const language::Term& a, const language::Term& b, double position_tolerance);

/// Index of the first item agreeing with `x`, or -1.
int FindLiteral(const std::vector<language::Literal>& items, const language::Literal& x,
                double position_tolerance);
int FindTerm(const std::vector<language::Term>& items, const language::Term& x,
             double position_tolerance);

}  // namespace rpd::oracles
