#include "framework/trace/bo_sequence_io.h"

#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::trace {
namespace {

// a problem between consecutive BOs: the BO and the key it is found at
struct SpanProblem {
  size_t bo = 0;
  std::string key;
  std::string message;
};

// every BO has the span or none has; each starts after the previous one ends
std::optional<SpanProblem> FindSpanProblem(const std::vector<DemoBo>& bos) {
  struct Span {
    const char* what;
    int DemoBo::*first;
    int DemoBo::*last;
  };
  for (const Span& s : {Span{"sample", &DemoBo::first_sample, &DemoBo::last_sample},
                        Span{"vector", &DemoBo::first_vector, &DemoBo::last_vector}}) {
    const std::string key = std::string("first_") + s.what;
    for (size_t k = 1; k < bos.size(); ++k) {
      const int first = bos[k].*s.first;
      const int previous_last = bos[k - 1].*s.last;
      if ((first < 0) != (previous_last < 0)) {
        return SpanProblem{
            k, first < 0 ? "" : key,
            fmt::format("expected {} {} span, as bos[{}] has {}", first < 0 ? "a" : "no", s.what,
                        k - 1, first < 0 ? "one" : "none")};
      }
      if (first >= 0 && first <= previous_last) {
        return SpanProblem{k, key,
                           fmt::format("expected a {} after the previous BO's last ({}); got {}",
                                       s.what, previous_last, first)};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::string FormatBoSequenceFile(const BoSequence& sequence) {
  return core::SaveYamlString(sequence);
}

BoSequence ParseBoSequenceFile(std::string_view text, const std::string& file_name) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw ParseError(fmt::format("{}: expected a BO-sequence file (format: {}); got an empty file",
                                 FormatLocation(file_name, 1, 1), kBoSequenceFormat));
  }
  // YAML syntax, keys, types and ranges: the archive (located errors)
  const BoSequence sequence = core::LoadYamlString<BoSequence>(text, file_name);
  // the spans of consecutive BOs: located through the nodes of a second parse, made only for
  // the message (the text has parsed once already)
  if (const auto problem = FindSpanProblem(sequence.bos)) {
    const YAML::Node bo = YAML::Load(std::string(text))["bos"][problem->bo];
    const YAML::Node at = problem->key.empty() ? bo : bo[problem->key];
    const YAML::Mark mark = at.Mark();
    const std::string path = problem->key.empty()
                                 ? fmt::format("bos[{}]", problem->bo)
                                 : fmt::format("bos[{}].{}", problem->bo, problem->key);
    throw DataError(fmt::format("{}: {}: {}",
                                FormatLocation(file_name, mark.line + 1, mark.column + 1), path,
                                problem->message));
  }
  return sequence;
}

BoSequence ReadBoSequence(const std::string& path) {
  BoSequence sequence = ParseBoSequenceFile(core::ReadFile(path), path);
  const std::filesystem::path trace(sequence.trace);
  if (!sequence.trace.empty() && trace.is_relative()) {
    sequence.trace =
        (std::filesystem::path(path).parent_path() / trace).lexically_normal().string();
  }
  return sequence;
}

void WriteBoSequence(const BoSequence& sequence, const std::string& path) {
  BoSequence out = sequence;
  if (!sequence.trace.empty()) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(fs::path(path)).lexically_normal().parent_path();
    out.trace = fs::absolute(fs::path(sequence.trace))
                    .lexically_normal()
                    .lexically_proximate(folder)
                    .string();
  }
  core::WriteFileAtomically(path, FormatBoSequenceFile(out));
}

}  // namespace rpd::trace
