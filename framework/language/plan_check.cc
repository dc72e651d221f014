#include "framework/language/plan_check.h"

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/json_format.h"

namespace rpd::language {

namespace {

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void CanonicalizeSteps(std::vector<Operator>* steps) {
  for (auto& op : *steps) {
    op.pre = op.pre.Canonical();
    op.post = op.post.Canonical();
    op.condition = op.condition.Canonical();
    op.basic.selection = op.basic.selection.Canonical();
    CanonicalizeSteps(&op.body);
    CanonicalizeSteps(&op.else_body);
  }
}

}  // namespace

void CanonicalizeDocument(Document* document) {
  document->condition = document->condition.Canonical();
  CanonicalizeSteps(&document->plans.plans);
}

CheckResult CheckDocumentText(const std::string& text, const std::string& file_name,
                              const CheckOptions& options) {
  CheckResult result;
  Document doc;
  try {
    doc =
        EndsWith(file_name, ".json") ? ParseJson(text, file_name) : ParseDocument(text, file_name);
  } catch (const rpd::ParseError& e) {
    result.exit_code = 2;
    result.errors = std::string(e.what()) + "\n";
    return result;
  }
  if (doc.kind == Document::Kind::kPlanFile) {
    for (const auto& issue : Validate(doc.plans)) {
      result.errors += fmt::format("{}: {}\n", FormatLocation(file_name, issue.line, issue.column),
                                   issue.message);
    }
    if (!result.errors.empty()) {
      result.exit_code = 2;
      return result;
    }
  }
  if (options.canonical) CanonicalizeDocument(&doc);
  result.output = options.json ? FormatJson(doc) : FormatDocument(doc);
  return result;
}

}  // namespace rpd::language
