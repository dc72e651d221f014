#pragma once

// The JSON form of the planning language, for tools (schema in README.md). SI units: positions and
// frames in metres (unlike the text format's millimetres), so a value -> JSON -> value round trip
// is exact. Reading is strict: unknown keys, missing keys and wrong types throw rpd::ParseError
// naming the file and the JSON pointer, and, when the text is at hand (ParseJson), the line and
// byte column of the offending value, or key for an unknown key
// (`plan.json:12:19: /plans/0/body/2/bo/bo: expected one of grip, ...`). Syntax errors:
// `plan.json:3:7: invalid JSON: syntax error while parsing ...`.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/text_format.h"

namespace rpd::language {

nlohmann::json TermToJson(const Term& term);
nlohmann::json LiteralToJson(const Literal& literal);
/// An array of disjuncts, each an array of literals: true is [[]], false is [].
nlohmann::json ConditionToJson(const Condition& condition);
nlohmann::json BasicOperationToJson(const BasicOperation& bo);
nlohmann::json OperatorToJson(const Operator& op);
/// {"format": "rpd-language", "version": 1, "kind": "condition"|"plans", ...}.
nlohmann::json DocumentToJson(const Document& document);

/// `file_name` is used in messages; throws rpd::ParseError.
Term TermFromJson(const nlohmann::json& j, std::string_view file_name = "<json>");
Condition ConditionFromJson(const nlohmann::json& j, std::string_view file_name = "<json>");
Operator OperatorFromJson(const nlohmann::json& j, std::string_view file_name = "<json>");
Document DocumentFromJson(const nlohmann::json& j, std::string_view file_name = "<json>");

/// DocumentToJson(document).dump(2) + "\n".
std::string FormatJson(const Document& document);
/// Parses JSON text then reads it as DocumentFromJson does; every rpd::ParseError it throws starts
/// with FILE:LINE:COL (1-based line, byte column).
Document ParseJson(std::string_view text, std::string_view file_name = "<json>");

}  // namespace rpd::language
