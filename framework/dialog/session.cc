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

namespace {

// the transcript entry of an answer (also normalizes it: indices in increasing order)
TranscriptEntry Record(const SegmentationQuestion& q, SegmentationAnswer* a) {
  TranscriptEntry e;
  e.kind = "segmentation";
  e.subject = "BO sequence";
  e.offered = q.lines;
  e.items_answered = static_cast<int>(q.items.size());
  if (a->accept) {
    e.answer = {"accept"};
  } else {
    const int n = static_cast<int>(q.items.size());
    for (const auto& edit : a->edits) e.answer.push_back(FormatEdit(edit, n));
    e.corrections = static_cast<int>(a->edits.size());
  }
  return e;
}

TranscriptEntry Record(const IntentionQuestion& q, IntentionAnswer* a) {
  std::sort(a->selected.begin(), a->selected.end());
  TranscriptEntry e;
  e.kind = "intention";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  e.offered = LiteralTexts(q.atoms);
  e.answer = {Numbers(a->selected)};
  for (auto& v : VariableTexts(a->variables, q.constants)) e.answer.push_back(v);
  e.items_answered = static_cast<int>(q.atoms.size() + a->variables.size());
  e.corrections = static_cast<int>(q.atoms.size() - a->selected.size() + a->variables.size());
  return e;
}

TranscriptEntry Record(const CriterionQuestion& q, CriterionAnswer* a) {
  std::sort(a->keep.begin(), a->keep.end());
  TranscriptEntry e;
  e.kind = "criterion";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  e.offered = LiteralTexts(q.literals);
  e.answer = {Numbers(a->keep)};
  for (auto& v : VariableTexts(a->variables, q.constants)) e.answer.push_back(v);
  e.items_answered = static_cast<int>(q.literals.size() + a->variables.size());
  e.corrections = static_cast<int>(q.literals.size() - a->keep.size() + a->variables.size());
  return e;
}

TranscriptEntry Record(const LoopQuestion& q, LoopAnswer* a) {
  TranscriptEntry e;
  e.kind = "loop";
  e.subject = q.group_names.empty() ? "" : q.group_names.front() + "-" + q.group_names.back();
  e.offered = {q.body, q.proposal};
  if (a->accept) {
    e.answer = {"accept", a->kind, a->condition};
    e.items_answered = 2;
    e.corrections = a->condition == q.proposal ? 0 : 1;
  } else {
    e.answer = {"reject"};
    e.items_answered = 1;
    e.corrections = 1;
  }
  return e;
}

TranscriptEntry Record(const PlaceQuestion& q, PlaceAnswer* a) {
  TranscriptEntry e;
  e.kind = "place";
  e.subject = fmt::format("{} ({})", q.group_name, q.object);
  for (const PlaceMeaning& m : q.options) e.offered.push_back(FormatPlaceMeaning(m));
  e.answer = {FormatPlaceMeaning(q.options[static_cast<size_t>(a->choice)])};
  e.items_answered = 1;
  e.corrections = a->choice == 0 ? 0 : 1;
  return e;
}

}  // namespace

Session::Session(Oracle& oracle, SessionOptions options) : oracle_(oracle), options_(options) {
  if (options_.max_reasks < 0) {
    throw ConfigError(
        fmt::format("dialog: max_reasks: expected 0 or more; got {}", options_.max_reasks));
  }
  transcript_.oracle = oracle.name();
}

template <class Q, class A>
std::optional<A> Session::AskLoop(Q q, const AnswerCheck<Q, A>& check) {
  const std::string who = oracle_.name() + " oracle";
  for (int attempt = 0;; ++attempt) {
    q.reask.attempt = attempt;
    A a = oracle_.Answer(q);
    ValidateAnswer(q, a, who);
    TranscriptEntry e = Record(q, &a);
    const std::string reason = check ? check(q, a) : std::string();
    if (reason.empty()) {
      transcript_.Add(std::move(e));
      return a;
    }
    const std::string what = e.kind + " " + e.subject;
    e.rejected = reason;
    transcript_.Add(std::move(e));
    if (attempt >= options_.max_reasks) {
      transcript_.refused = fmt::format(
          "{}: no answer passed its check in {} asks (at most {} re-asks); the last: {}", what,
          attempt + 1, options_.max_reasks, reason);
      return std::nullopt;
    }
    q.reask.reason = reason;
  }
}

SegmentationAnswer Session::Ask(const SegmentationQuestion& q) {
  return *AskLoop<SegmentationQuestion, SegmentationAnswer>(q, {});
}
IntentionAnswer Session::Ask(const IntentionQuestion& q) {
  return *AskLoop<IntentionQuestion, IntentionAnswer>(q, {});
}
CriterionAnswer Session::Ask(const CriterionQuestion& q) {
  return *AskLoop<CriterionQuestion, CriterionAnswer>(q, {});
}
LoopAnswer Session::Ask(const LoopQuestion& q) { return *AskLoop<LoopQuestion, LoopAnswer>(q, {}); }
PlaceAnswer Session::Ask(const PlaceQuestion& q) {
  return *AskLoop<PlaceQuestion, PlaceAnswer>(q, {});
}

std::optional<SegmentationAnswer> Session::AskChecked(
    SegmentationQuestion q, const AnswerCheck<SegmentationQuestion, SegmentationAnswer>& check) {
  return AskLoop(std::move(q), check);
}
std::optional<IntentionAnswer> Session::AskChecked(
    IntentionQuestion q, const AnswerCheck<IntentionQuestion, IntentionAnswer>& check) {
  return AskLoop(std::move(q), check);
}
std::optional<CriterionAnswer> Session::AskChecked(
    CriterionQuestion q, const AnswerCheck<CriterionQuestion, CriterionAnswer>& check) {
  return AskLoop(std::move(q), check);
}
std::optional<LoopAnswer> Session::AskChecked(LoopQuestion q,
                                              const AnswerCheck<LoopQuestion, LoopAnswer>& check) {
  return AskLoop(std::move(q), check);
}
std::optional<PlaceAnswer> Session::AskChecked(
    PlaceQuestion q, const AnswerCheck<PlaceQuestion, PlaceAnswer>& check) {
  return AskLoop(std::move(q), check);
}

}  // namespace rpd::dialog
