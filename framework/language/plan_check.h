#pragma once

// The work of `rpd plan check FILE`, as a library function so that it is testable without the
// rpd executable: parse a plan or condition file (text, or JSON when its name ends in .json),
// validate it, and print it normalized.

#include <string>

#include "framework/language/text_format.h"

namespace rpd::language {

struct CheckOptions {
  /// Sort literals and disjuncts of every condition (Condition::Canonical).
  bool canonical = false;
  /// Print the JSON form instead of the text form.
  bool json = false;
};

struct CheckResult {
  int exit_code = 0;   // 0: valid; 2: parse error or validation problems
  std::string output;  // the normalized document (empty on error)
  std::string errors;  // "FILE:LINE:COL: message" lines
};

/// Checks `text` as the contents of `file_name`. Never throws for bad input (the errors are in the
/// result).
CheckResult CheckDocumentText(const std::string& text, const std::string& file_name,
                              const CheckOptions& options = {});

/// Every condition of the document in canonical order.
void CanonicalizeDocument(Document* document);

}  // namespace rpd::language
