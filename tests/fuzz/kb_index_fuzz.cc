// libFuzzer target for knowledge-base indexes (KB/index.yaml, framework/induction/
// knowledge_base.h): a rejection is an rpd::Error "FILE:LINE:COL: key.path: ...", never another
// exception or a crash; every accepted entry's name is a plan name and its file a plain name (so
// that loading it never reads outside the knowledge base).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "framework/core/safe_path.h"
#include "framework/induction/knowledge_base.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rpd;
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  induction::KnowledgeIndex index;
  if (!fuzz::Accepts(
          [&] { index = core::LoadYamlString<induction::KnowledgeIndex>(text, "fuzz.yaml"); },
          "fuzz.yaml", text, fuzz::Position::kLineColumn)) {
    return 0;
  }
  for (const auto& e : index.plans) {
    if (!core::IsPlainName(e.file))
      fuzz::Finding("an accepted plan file is a path", e.file, std::string(text));
  }
  return 0;
}
