// Parse + print throughput of the text format on the seed's Figure 13 condition and the Figure 12
// plan file (bytes per second of input).

#include <string>

#include <benchmark/benchmark.h>

#include "framework/core/atomic_file.h"
#include "framework/language/json_format.h"
#include "framework/language/text_format.h"

namespace rpd::language {
namespace {

std::string Data(const char* name) {
  return core::ReadFile(std::string(RPD_SOURCE_DIR) + "/tests/data/language/" + name);
}

void BM_ParsePrint(benchmark::State& state, const char* name) {
  const std::string text = Data(name);
  for (auto _ : state) benchmark::DoNotOptimize(FormatDocument(ParseDocument(text, name)));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK_CAPTURE(BM_ParsePrint, fig13_condition, "fig13_plan_pre.cond");
BENCHMARK_CAPTURE(BM_ParsePrint, fig12_plan_file, "fig12_plan.plan");

void BM_JsonRoundTrip(benchmark::State& state) {
  const std::string json = FormatJson(ParseDocument(Data("fig12_plan.plan")));
  for (auto _ : state) benchmark::DoNotOptimize(FormatJson(ParseJson(json)));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * json.size()));
}
BENCHMARK(BM_JsonRoundTrip);

// a long conjunction: parse cost against the number of literals (normalization is quadratic)
void BM_ParseLongConjunction(benchmark::State& state) {
  std::string text;
  for (int i = 0; i < state.range(0); ++i) {
    text += (i ? " ^ " : "") + std::string("position(o") + std::to_string(i) + ",(1 2 3))";
  }
  for (auto _ : state) benchmark::DoNotOptimize(ParseCondition(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ParseLongConjunction)->Arg(10)->Arg(100)->Arg(1000)->Complexity();

}  // namespace
}  // namespace rpd::language
