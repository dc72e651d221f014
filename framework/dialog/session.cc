#include "framework/dialog/session.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"
#include "framework/language/text_format.h"

namespace rpd::dialog {
namespace {

void CheckIndices(const std::vector<int>& indices, size_t offered, const std::string& who,
                  const std::string& what) {
  std::set<int> seen;
  for (int i : indices) {
    if (i < 0 || static_cast<size_t>(i) >= offered) {
      throw DataError(fmt::format("{}: {}: item {} was not offered (expected 1..{})", who, what,
                                  i + 1, offered));
    }
    if (!seen.insert(i).second) {
      throw DataError(fmt::format("{}: {}: item {} answered twice", who, what, i + 1));
    }
  }
}

void CheckVariables(const std::vector<VariableChoice>& vars, size_t offered, const std::string& who,
                    const std::string& what) {
  std::set<int> seen;
  for (const auto& v : vars) {
    if (v.constant < 0 || static_cast<size_t>(v.constant) >= offered) {
      throw DataError(fmt::format("{}: {}: constant {} was not offered (expected 1..{})", who, what,
                                  v.constant + 1, offered));
    }
    if (!seen.insert(v.constant).second) {
      throw DataError(
          fmt::format("{}: {}: constant {} made a variable twice", who, what, v.constant + 1));
    }
    if (!IsValidVariableName(v.variable)) {
      throw DataError(
          fmt::format("{}: {}: expected a variable name (letter, then letters, "
                      "digits, _ or -); got '{}'",
                      who, what, v.variable));
    }
  }
}

std::string Numbers(const std::vector<int>& indices) {
  std::string out;
  for (int i : indices) {
    if (!out.empty()) out += ' ';
    out += std::to_string(i + 1);
  }
  return out;
}

std::vector<std::string> LiteralTexts(const std::vector<language::Literal>& literals) {
  std::vector<std::string> out;
  for (const auto& l : literals) out.push_back(language::FormatLiteral(l));
  return out;
}

std::vector<std::string> VariableTexts(const std::vector<VariableChoice>& vars,
                                       const std::vector<language::Term>& constants) {
  std::vector<std::string> out;
  for (const auto& v : vars) {
    out.push_back(
        fmt::format("{} -> ?{}", language::FormatTerm(constants[v.constant]), v.variable));
  }
  return out;
}

}  // namespace

bool IsValidVariableName(const std::string& name) {
  if (name.empty()) return false;
  auto start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!start(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return start(c) || (c >= '0' && c <= '9') || c == '-'; });
}

void ValidateAnswer(const SegmentationQuestion& q, const SegmentationAnswer& a,
                    const std::string& who) {
  if (a.accept) return;
  if (a.edits.empty()) {
    throw DataError(fmt::format(
        "{}: segmentation review: expected at least one edit (or accept); got none", who));
  }
  try {
    if (ApplyEdits(q.items, a.edits).empty()) {
      throw DataError("segmentation edits: they leave no BO");
    }
  } catch (const DataError& e) {
    throw DataError(fmt::format("{}: segmentation review: {}", who, e.what()));
  }
}

void ValidateAnswer(const IntentionQuestion& q, const IntentionAnswer& a, const std::string& who) {
  const std::string what = "intention " + q.group_name;
  CheckIndices(a.selected, q.atoms.size(), who, what);
  CheckVariables(a.variables, q.constants.size(), who, what);
}

void ValidateAnswer(const CriterionQuestion& q, const CriterionAnswer& a, const std::string& who) {
  const std::string what = "criterion " + q.group_name;
  CheckIndices(a.keep, q.literals.size(), who, what);
  CheckVariables(a.variables, q.constants.size(), who, what);
}

void ValidateAnswer(const LoopQuestion& q, const LoopAnswer& a, const std::string& who) {
  if (!a.accept) return;
  const std::string what = "loop " + (q.group_names.empty() ? "" : q.group_names.front()) + "-" +
                           (q.group_names.empty() ? "" : q.group_names.back());
  if (a.kind != "while" && a.kind != "repeat") {
    throw DataError(
        fmt::format("{}: {}: expected kind while or repeat; got '{}'", who, what, a.kind));
  }
  if (a.condition.empty()) {
    throw DataError(fmt::format("{}: {}: expected an end condition; got none", who, what));
  }
}

void ValidateAnswer(const PlaceQuestion& q, const PlaceAnswer& a, const std::string& who) {
  if (a.choice < 0 || a.choice >= static_cast<int>(q.options.size())) {
    throw DataError(fmt::format("{}: place {}: expected an option 1..{}; got {}", who, q.group_name,
                                q.options.size(), a.choice + 1));
  }
}

Session::Session(Oracle& oracle) : oracle_(oracle) { transcript_.oracle = oracle.name(); }

SegmentationAnswer Session::Ask(const SegmentationQuestion& q) {
  SegmentationAnswer a = oracle_.Answer(q);
  ValidateAnswer(q, a, oracle_.name() + " oracle");
  TranscriptEntry e;
  e.kind = "segmentation";
  e.subject = "BO sequence";
  e.offered = q.lines;
  e.items_answered = static_cast<int>(q.items.size());
  if (a.accept) {
    e.answer = {"accept"};
  } else {
    const int n = static_cast<int>(q.items.size());
    for (const auto& edit : a.edits) e.answer.push_back(FormatEdit(edit, n));
    e.corrections = static_cast<int>(a.edits.size());
  }
  transcript_.Add(std::move(e));
  return a;
}

IntentionAnswer Session::Ask(const IntentionQuestion& q) {
  IntentionAnswer a = oracle_.Answer(q);
  ValidateAnswer(q, a, oracle_.name() + " oracle");
  std::sort(a.selected.begin(), a.selected.end());
  TranscriptEntry e;
  e.kind = "intention";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  e.offered = LiteralTexts(q.atoms);
  e.answer = {Numbers(a.selected)};
  for (auto& v : VariableTexts(a.variables, q.constants)) e.answer.push_back(v);
  e.items_answered = static_cast<int>(q.atoms.size() + a.variables.size());
  e.corrections = static_cast<int>(q.atoms.size() - a.selected.size() + a.variables.size());
  transcript_.Add(std::move(e));
  return a;
}

CriterionAnswer Session::Ask(const CriterionQuestion& q) {
  CriterionAnswer a = oracle_.Answer(q);
  ValidateAnswer(q, a, oracle_.name() + " oracle");
  std::sort(a.keep.begin(), a.keep.end());
  TranscriptEntry e;
  e.kind = "criterion";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  e.offered = LiteralTexts(q.literals);
  e.answer = {Numbers(a.keep)};
  for (auto& v : VariableTexts(a.variables, q.constants)) e.answer.push_back(v);
  e.items_answered = static_cast<int>(q.literals.size() + a.variables.size());
  e.corrections = static_cast<int>(q.literals.size() - a.keep.size() + a.variables.size());
  transcript_.Add(std::move(e));
  return a;
}

LoopAnswer Session::Ask(const LoopQuestion& q) {
  LoopAnswer a = oracle_.Answer(q);
  ValidateAnswer(q, a, oracle_.name() + " oracle");
  TranscriptEntry e;
  e.kind = "loop";
  e.subject = q.group_names.empty() ? "" : q.group_names.front() + "-" + q.group_names.back();
  e.offered = {q.body, q.proposal};
  if (a.accept) {
    e.answer = {"accept", a.kind, a.condition};
    e.items_answered = 2;
    e.corrections = a.condition == q.proposal ? 0 : 1;
  } else {
    e.answer = {"reject"};
    e.items_answered = 1;
    e.corrections = 1;
  }
  transcript_.Add(std::move(e));
  return a;
}

PlaceAnswer Session::Ask(const PlaceQuestion& q) {
  PlaceAnswer a = oracle_.Answer(q);
  ValidateAnswer(q, a, oracle_.name() + " oracle");
  TranscriptEntry e;
  e.kind = "place";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  for (const PlaceMeaning& m : q.options) e.offered.push_back(FormatPlaceMeaning(m));
  e.answer = {FormatPlaceMeaning(q.options[static_cast<size_t>(a.choice)])};
  e.items_answered = 1;
  e.corrections = a.choice == 0 ? 0 : 1;
  transcript_.Add(std::move(e));
  return a;
}

}  // namespace rpd::dialog
