#include "framework/dialog/transcript.h"

namespace rpd::dialog {

void Transcript::Add(TranscriptEntry entry) {
  cost.questions += 1;
  cost.items_answered += entry.items_answered;
  cost.corrections += entry.corrections;
  if (!entries.empty() && entries.back().rejected) cost.reasks += 1;
  entries.push_back(std::move(entry));
}

int Transcript::ReasksOf(const std::string& kind) const {
  int n = 0;
  for (size_t i = 0; i + 1 < entries.size(); ++i) {
    n += entries[i].kind == kind && entries[i].rejected.has_value();
  }
  return n;
}

std::string FormatTranscript(const Transcript& transcript) {
  return core::SaveYamlString(transcript);
}

void SaveTranscript(const Transcript& transcript, const std::string& path) {
  core::SaveYamlFile(transcript, path);
}

Transcript LoadTranscript(const std::string& path) { return core::LoadYamlFile<Transcript>(path); }

}  // namespace rpd::dialog
