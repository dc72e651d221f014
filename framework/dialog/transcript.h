#pragma once

// The transcript of a dialog: every question with what it offered and what was answered, and the
// interaction cost (DESIGN.md section 9). Written as YAML through the core archive:
//
//   oracle: perfect
//   cost: {questions: 9, items_answered: 41, corrections: 17}
//   entries:
//     - kind: intention
//       subject: OG1 (cyl1)
//       offered: ["position(cyl1,(-68 240 530))", ...]
//       answer: ["1", "2", "3"]          # 1-based numbers of the chosen items, then choices
//       items_answered: 4
//       corrections: 1
//       rejected: "..."                  # only on an answer that failed its check (re-asked)
//   refused: "..."                       # only when the re-ask bound was reached
//
// Costs: a question counts once; items_answered counts the items the answer decides (each offered
// atom or literal, each reviewed BO, the loop's yes/no and its condition); corrections counts the
// items where the answer departs from the proposal (the proposal is what accept_all answers:
// every atom intended, the whole criterion kept, no variables, the segmentation and the loop
// accepted as proposed). A re-ask (the question asked again because the answer failed its check,
// Session::AskChecked) is a question too: every asked attempt is an entry and counts once in
// `questions`; `reasks` counts the re-asks, also per kind (`reasks_by_kind`).

#include <optional>
#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/question.h"

namespace rpd::dialog {

struct InteractionCost {
  int questions = 0;
  int items_answered = 0;
  int corrections = 0;
  /// Questions asked again because the answer failed its check (each is also in `questions`).
  int reasks = 0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("questions", &questions, core::Range{0, 1e9});
    a->Visit("items_answered", &items_answered, core::Range{0, 1e9});
    a->Visit("corrections", &corrections, core::Range{0, 1e9});
    a->Visit("reasks", &reasks, core::Range{0, 1e9});
  }
  bool operator==(const InteractionCost&) const = default;
};

struct TranscriptEntry {
  std::string kind;     // segmentation, intention, criterion, loop, place
  std::string subject;  // "OG1 (cyl1)", "OG2-OG4", "BO sequence"
  std::vector<std::string> offered;
  std::vector<std::string> answer;
  int items_answered = 0;
  int corrections = 0;
  /// Why this answer was not used (it failed its check and the question was asked again, or the
  /// dialog refused); empty for a used answer.
  std::optional<std::string> rejected;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, core::OneOf{QuestionKindNames()});
    a->Visit("subject", &subject);
    a->Visit("offered", &offered);
    a->Visit("answer", &answer);
    a->Visit("items_answered", &items_answered, core::Range{0, 1e9});
    a->Visit("corrections", &corrections, core::Range{0, 1e9});
    a->Visit("rejected", &rejected, core::Doc{"why the answer was not used (it failed its check)"});
  }
};

struct Transcript {
  std::string oracle;
  InteractionCost cost;
  std::vector<TranscriptEntry> entries;
  /// Why the dialog refused (an answer still failed its check after the last allowed re-ask);
  /// empty when it did not.
  std::optional<std::string> refused;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("oracle", &oracle);
    a->Visit("cost", &cost);
    a->Visit("entries", &entries);
    a->Visit("refused", &refused, core::Doc{"why the dialog refused (the re-ask bound)"});
  }
  /// Appends an entry and adds it to the cost.
  void Add(TranscriptEntry entry);
  /// Re-asks of questions of `kind` ("intention", ...): the entries of that kind that were
  /// re-asked (rejected, and followed by another ask).
  int ReasksOf(const std::string& kind) const;
};

/// YAML text of the transcript; SaveTranscript writes it atomically (throws rpd::IoError).
std::string FormatTranscript(const Transcript& transcript);
void SaveTranscript(const Transcript& transcript, const std::string& path);
/// Reads a transcript file strictly (throws rpd::IoError, ParseError, ConfigError).
Transcript LoadTranscript(const std::string& path);

}  // namespace rpd::dialog
