#pragma once

// A dialog session: puts questions to an Oracle, checks each answer against its question and
// records both in the transcript. The induction talks to a Session, never to an Oracle directly.

#include <string>

#include "framework/dialog/oracle.h"
#include "framework/dialog/question.h"
#include "framework/dialog/transcript.h"

namespace rpd::dialog {

class Session {
 public:
  /// `oracle` must outlive the session.
  explicit Session(Oracle& oracle);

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

  const Transcript& transcript() const { return transcript_; }
  const std::string& oracle_name() const { return transcript_.oracle; }

 private:
  Oracle& oracle_;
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
