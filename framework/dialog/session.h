#pragma once

// A dialog session: puts questions to an Oracle, checks each answer against its question and
// records both in the transcript. The induction talks to a Session, never to an Oracle directly.
//
// Checked questions (AskChecked): besides the validation against the question (ValidateAnswer),
// the asker passes an AnswerCheck, which tests the answer against what the asker knows (the
// induction: the demonstration and the earlier answers; framework/induction/answer_check.h). A
// failed check records the answer with its reason (TranscriptEntry::rejected) and asks the same
// question again, with Question::reask set (attempt number, reason); after
// SessionOptions::max_reasks re-asks whose answers still fail, AskChecked returns nullopt and the
// session has refused (refusal()): the caller gives up with that reason.
//
// A new question type registers its check by (1) giving its question a `Reask reask` member and a
// QuestionKind, (2) an Oracle::Answer overload, a ValidateAnswer overload and a Record overload in
// session.cc (its transcript entry), (3) an AskChecked overload that calls the shared AskLoop, and
// (4) its check where the question is asked (for the induction: a method of
// induction::AnswerChecker, passed to AskChecked).

#include <functional>
#include <optional>
#include <string>

#include "framework/dialog/oracle.h"
#include "framework/dialog/question.h"
#include "framework/dialog/transcript.h"

namespace rpd::dialog {

/// Checks an answer against what the asker knows: empty when the answer may be used, else the
/// reason it may not (shown to the oracle when the question is asked again).
template <class Question, class Answer>
using AnswerCheck = std::function<std::string(const Question&, const Answer&)>;

struct SessionOptions {
  /// How often one question is asked again after its answer failed its check (0: never; the
  /// first failed answer refuses). Default 4.
  int max_reasks = 4;
};

class Session {
 public:
  /// `oracle` must outlive the session.
  explicit Session(Oracle& oracle, SessionOptions options = {});

  /// Each Ask forwards the question to the oracle, validates the answer and records it. Throws
  /// rpd::DataError "<oracle> oracle: <question>: ..." when the answer refers to an item that was
  /// not offered, repeats one, has an empty or invalid variable name, gives segmentation
  /// edits that do not apply to the proposal (dialog::ApplyEdits) or leave no BO, or a loop with a
  /// kind other than while/repeat or an empty condition; rethrows what the oracle throws.
  SegmentationAnswer Ask(const SegmentationQuestion& question);
  IntentionAnswer Ask(const IntentionQuestion& question);
  CriterionAnswer Ask(const CriterionQuestion& question);
  LoopAnswer Ask(const LoopQuestion& question);
  /// A place answer must name one of the offered options.
  PlaceAnswer Ask(const PlaceQuestion& question);

  /// As Ask, then `check` (may be empty: no check); a failed check re-asks with the reason, up to
  /// options().max_reasks times; nullopt when the last allowed answer still fails (refused() is
  /// then true, refusal() says why). Throws what Ask throws.
  std::optional<SegmentationAnswer> AskChecked(
      SegmentationQuestion question,
      const AnswerCheck<SegmentationQuestion, SegmentationAnswer>& check);
  std::optional<IntentionAnswer> AskChecked(
      IntentionQuestion question, const AnswerCheck<IntentionQuestion, IntentionAnswer>& check);
  std::optional<CriterionAnswer> AskChecked(
      CriterionQuestion question, const AnswerCheck<CriterionQuestion, CriterionAnswer>& check);
  std::optional<LoopAnswer> AskChecked(LoopQuestion question,
                                       const AnswerCheck<LoopQuestion, LoopAnswer>& check);
  std::optional<PlaceAnswer> AskChecked(PlaceQuestion question,
                                        const AnswerCheck<PlaceQuestion, PlaceAnswer>& check);

  const Transcript& transcript() const { return transcript_; }
  const std::string& oracle_name() const { return transcript_.oracle; }
  const SessionOptions& options() const { return options_; }
  bool refused() const { return transcript_.refused.has_value(); }
  /// "intention OG3 (cub2): no answer passed its check in 3 asks (at most 2 re-asks): ..."
  std::string refusal() const { return transcript_.refused.value_or(""); }

 private:
  template <class Q, class A>
  std::optional<A> AskLoop(Q question, const AnswerCheck<Q, A>& check);

  Oracle& oracle_;
  SessionOptions options_;
  Transcript transcript_;
};

/// Checks an answer against its question (what Session::Ask does); throws rpd::DataError with
/// `who` ("scripted oracle") as the message's prefix.
void ValidateAnswer(const SegmentationQuestion& q, const SegmentationAnswer& a,
                    const std::string& who);
void ValidateAnswer(const IntentionQuestion& q, const IntentionAnswer& a, const std::string& who);
void ValidateAnswer(const CriterionQuestion& q, const CriterionAnswer& a, const std::string& who);
void ValidateAnswer(const LoopQuestion& q, const LoopAnswer& a, const std::string& who);
void ValidateAnswer(const PlaceQuestion& q, const PlaceAnswer& a, const std::string& who);

/// True for names usable as a variable: a letter or '_' then letters, digits, '_' or '-'.
bool IsValidVariableName(const std::string& name);

}  // namespace rpd::dialog
