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
//
// Costs: a question counts once; items_answered counts the items the answer decides (each offered
// atom or literal, each reviewed BO, the loop's yes/no and its condition); corrections counts the
// items where the answer departs from the proposal (the proposal is what accept_all answers:
// every atom intended, the whole criterion kept, no variables, the segmentation and the loop
// accepted as proposed).

#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"

namespace rpd::dialog {

struct InteractionCost {
  int questions = 0;
  int items_answered = 0;
  int corrections = 0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("questions", &questions, core::Range{0, 1e9});
    a->Visit("items_answered", &items_answered, core::Range{0, 1e9});
    a->Visit("corrections", &corrections, core::Range{0, 1e9});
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
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind,
             core::OneOf{{"segmentation", "intention", "criterion", "loop", "place"}});
    a->Visit("subject", &subject);
    a->Visit("offered", &offered);
    a->Visit("answer", &answer);
    a->Visit("items_answered", &items_answered, core::Range{0, 1e9});
    a->Visit("corrections", &corrections, core::Range{0, 1e9});
  }
};

struct Transcript {
  std::string oracle;
  InteractionCost cost;
  std::vector<TranscriptEntry> entries;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("oracle", &oracle);
    a->Visit("cost", &cost);
    a->Visit("entries", &entries);
  }
  /// Appends an entry and adds it to the cost.
  void Add(TranscriptEntry entry);
};

/// YAML text of the transcript; SaveTranscript writes it atomically (throws rpd::IoError).
std::string FormatTranscript(const Transcript& transcript);
void SaveTranscript(const Transcript& transcript, const std::string& path);
/// Reads a transcript file strictly (throws rpd::IoError, ParseError, ConfigError).
Transcript LoadTranscript(const std::string& path);

}  // namespace rpd::dialog
