#include "framework/dialog/transcript.h"

namespace rpd::dialog {

void Transcript::Add(TranscriptEntry entry) {
  cost.questions += 1;
  cost.items_answered += entry.items_answered;
  cost.corrections += entry.corrections;
  entries.push_back(std::move(entry));
}

std::string FormatTranscript(const Transcript& transcript) {
  return core::SaveYamlString(transcript);
}

void SaveTranscript(const Transcript& transcript, const std::string& path) {
  core::SaveYamlFile(transcript, path);
}

Transcript LoadTranscript(const std::string& path) { return core::LoadYamlFile<Transcript>(path); }

}  // namespace rpd::dialog
