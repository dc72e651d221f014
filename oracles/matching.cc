#include "oracles/matching.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/text_format.h"

namespace rpd::oracles {

language::Literal ParseLiteral(std::string_view text, std::string_view file_name) {
  const language::Condition c = language::ParseCondition(text, file_name);
  if (c.size() != 1 || c.disjuncts()[0].size() != 1) {
    throw ParseError(fmt::format("{}: expected exactly one literal; got '{}'", file_name, text));
  }
  return c.disjuncts()[0][0];
}

language::Term ParseTerm(std::string_view text, std::string_view file_name) {
  const std::string wrapped = fmt::format("term_({})", text);
  const language::Literal l = ParseLiteral(wrapped, file_name);
  if (l.atom.args.size() != 1) {
    throw ParseError(fmt::format("{}: expected exactly one term; got '{}'", file_name, text));
  }
  return l.atom.args[0];
}

bool TermsAgree(const language::Term& a, const language::Term& b, double tol) {
  using K = language::Term::Kind;
  if (a.kind() != b.kind()) return false;
  if (a.kind() == K::kPosition || a.kind() == K::kFrame) {
    return (a.position() - b.position()).norm() <= tol;
  }
  return language::TermsMatch(a, b);
}

bool LiteralsAgree(const language::Literal& a, const language::Literal& b, double tol) {
  if (a.negated != b.negated || a.atom.predicate != b.atom.predicate ||
      a.atom.args.size() != b.atom.args.size()) {
    return false;
  }
  for (size_t i = 0; i < a.atom.args.size(); ++i) {
    if (!TermsAgree(a.atom.args[i], b.atom.args[i], tol)) return false;
  }
  return true;
}

int FindLiteral(const std::vector<language::Literal>& items, const language::Literal& x,
                double tol) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (LiteralsAgree(items[i], x, tol)) return static_cast<int>(i);
  }
  return -1;
}

int FindTerm(const std::vector<language::Term>& items, const language::Term& x, double tol) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (TermsAgree(items[i], x, tol)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace rpd::oracles
