// Parse + print throughput of the text format on the seed's Figure 13 condition and the Figure 12
// plan file (bytes per second of input); the cost of a long conjunction; the normal form, indexed
// against the pairwise reference (condition_reference.h) side by side.

#include <algorithm>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/language/condition_reference.h"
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

// a long conjunction: parse cost against the number of literals (linear: the normal form
// indexes the literals; it compared every pair until 2026-12)
void BM_ParseLongConjunction(benchmark::State& state) {
  std::string text;
  for (int i = 0; i < state.range(0); ++i) {
    text += (i ? " ^ " : "") + std::string("position(o") + std::to_string(i) + ",(1 2 3))";
  }
  for (auto _ : state) benchmark::DoNotOptimize(ParseCondition(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ParseLongConjunction)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Complexity();

// the normal form of one conjunction of n literals (n / 2 distinct objects, each twice, with
// positions 0.5 mm apart): the indexed NormalizeConjunction against the pairwise reference, side
// by side
Conjunction LongConjunction(int n) {
  Conjunction c;
  for (int i = 0; i < n; ++i) {
    const int k = i % std::max(1, n / 2);
    c.push_back(Literal::Positive(
        Atom{"position",
             {Term::Symbol(fmt::format("o{}", k)),
              Term::Position(Eigen::Vector3d(0.001 * k, 0.002, 0.003 + 0.0005 * (i / (n / 2))))}}));
  }
  return c;
}

template <bool kReference>
void BM_NormalizeConjunction(benchmark::State& state) {
  const Conjunction c = LongConjunction(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    Conjunction work = c;
    state.ResumeTiming();
    benchmark::DoNotOptimize(kReference ? reference::NormalizeConjunction(&work)
                                        : NormalizeConjunction(&work));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK_TEMPLATE(BM_NormalizeConjunction, true)
    ->Name("BM_NormalizeConjunction/pairwise")
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Complexity();
BENCHMARK_TEMPLATE(BM_NormalizeConjunction, false)
    ->Name("BM_NormalizeConjunction/indexed")
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Complexity();

// absorption among n one-literal disjuncts (the negation of an n-literal conjunction, half of
// them repeated): every pair of disjuncts against the index of the rarest literals
template <bool kReference>
void BM_Absorb(benchmark::State& state) {
  std::vector<Conjunction> ds;
  for (const Literal& l : LongConjunction(static_cast<int>(state.range(0)))) ds.push_back({l});
  for (auto _ : state) {
    if (kReference) {
      benchmark::DoNotOptimize(reference::NormalizeDisjuncts(ds));
    } else {
      benchmark::DoNotOptimize(Condition::FromDisjuncts(ds));
    }
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK_TEMPLATE(BM_Absorb, true)
    ->Name("BM_Absorb/pairwise")
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Complexity();
BENCHMARK_TEMPLATE(BM_Absorb, false)
    ->Name("BM_Absorb/indexed")
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Complexity();

}  // namespace
}  // namespace rpd::language
