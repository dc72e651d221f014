// Unification cost against world size: a three-literal, two-variable condition on worlds of 10,
// 100 and 1,000 objects whose facts look like the world's relation extraction (type, position,
// on/in, space per candidate place). Two conditions:
//  - Enumerate: `type(?o,cylinder) ^ on(?o,?s) ^ not in(?o,shelf1)`: every cylinder on a support,
//    so the output grows linearly with the world and the cost somewhat faster (the cost per
//    binding rises with the state's size, framework/language/README.md);
//  - Selective: `type(cyl7,?t) ^ position(cyl7,?p) ^ space(?t,?p)`-like lookups bound by a
//    constant, which the argument index answers without scanning (cost ~flat with size).
// Also a deliberately naive scan (every literal against every atom) as the baseline the index
// replaces. Run: build/bench/language/bench_language --benchmark_filter=Unify

#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "framework/core/random.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"

namespace rpd::language {
namespace {

using rpd::world::Fact;
using rpd::world::Value;

// n objects: half cylinders, half cubes; 3/4 on the tray, the rest in one of ten shelves; one
// space(T, p) per type at each object's place and at each shelf
std::vector<Fact> MakeFacts(int n) {
  core::RandomGenerator rng(12345);
  std::vector<Fact> facts;
  for (int i = 0; i < n; ++i) {
    const bool cylinder = i % 2 == 0;
    const std::string name = fmt::format("{}{}", cylinder ? "cyl" : "cub", i);
    const Eigen::Vector3d p(core::Uniform(rng, -0.3, 0.3), core::Uniform(rng, 0.0, 0.4), 0.46);
    facts.push_back({"type", {Value::Symbol(name), Value::Symbol(cylinder ? "cylinder" : "cube")}});
    facts.push_back({"position", {Value::Symbol(name), Value::Position(p)}});
    if (i % 4 != 3) {
      facts.push_back({"on", {Value::Symbol(name), Value::Symbol("tray")}});
    } else {
      facts.push_back({"in", {Value::Symbol(name), Value::Symbol(fmt::format("shelf{}", i % 10))}});
    }
    for (const char* t : {"cylinder", "cube"}) {
      facts.push_back(
          {"space", {Value::Symbol(t), Value::Position(p + Eigen::Vector3d(0, 0, 0.1))}});
    }
  }
  return facts;
}

void BM_UnifyEnumerate(benchmark::State& state) {
  const SymbolicState world(MakeFacts(static_cast<int>(state.range(0))));
  const Condition c = ParseCondition("type(?o,cylinder) ^ on(?o,?s) ^ not in(?o,shelf1)");
  size_t bindings = 0;
  for (auto _ : state) {
    auto b = Unify(c, world);
    bindings = b.size();
    benchmark::DoNotOptimize(b);
  }
  state.counters["atoms"] = static_cast<double>(world.size());
  state.counters["bindings"] = static_cast<double>(bindings);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_UnifyEnumerate)->Arg(10)->Arg(100)->Arg(1000)->Complexity();

void BM_UnifySelective(benchmark::State& state) {
  const SymbolicState world(MakeFacts(static_cast<int>(state.range(0))));
  const Condition c = ParseCondition("type(cyl6,?t) ^ on(cyl6,?s) ^ not in(cyl6,shelf1)");
  for (auto _ : state) benchmark::DoNotOptimize(Unify(c, world));
  state.counters["atoms"] = static_cast<double>(world.size());
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_UnifySelective)->Arg(10)->Arg(100)->Arg(1000)->Complexity();

// the baseline the index replaces: try every atom for every literal (nested loops)
void NaiveSolve(const std::vector<Atom>& atoms, const std::vector<Literal>& lits, size_t k,
                Binding* b, std::vector<Binding>* out) {
  if (k == lits.size()) {
    out->push_back(*b);
    return;
  }
  const Literal& lit = lits[k];
  if (lit.negated) {
    const Atom a = Substitute(Literal::Positive(lit.atom), *b).atom;
    for (const auto& f : atoms) {
      if (AtomsMatch(f, a)) return;
    }
    NaiveSolve(atoms, lits, k + 1, b, out);
    return;
  }
  for (const auto& f : atoms) {
    if (f.predicate != lit.atom.predicate || f.args.size() != lit.atom.args.size()) continue;
    Binding e = *b;
    bool ok = true;
    for (size_t i = 0; i < f.args.size() && ok; ++i) {
      const Term& p = lit.atom.args[i];
      if (p.is_variable()) {
        auto it = e.find(p.name());
        if (it == e.end()) {
          e.emplace(p.name(), f.args[i]);
        } else {
          ok = TermsMatch(it->second, f.args[i]);
        }
      } else {
        ok = TermsMatch(p, f.args[i]);
      }
    }
    if (ok) NaiveSolve(atoms, lits, k + 1, &e, out);
  }
}

void BM_UnifyEnumerateNaiveScan(benchmark::State& state) {
  const SymbolicState world(MakeFacts(static_cast<int>(state.range(0))));
  const Condition c = ParseCondition("type(?o,cylinder) ^ on(?o,?s) ^ not in(?o,shelf1)");
  for (auto _ : state) {
    std::vector<Binding> out;
    Binding b;
    NaiveSolve(world.atoms(), c.disjuncts()[0], 0, &b, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_UnifyEnumerateNaiveScan)->Arg(10)->Arg(100)->Arg(1000)->Complexity();

void BM_BuildState(benchmark::State& state) {
  const auto facts = MakeFacts(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(SymbolicState(facts));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_BuildState)->Arg(10)->Arg(100)->Arg(1000)->Complexity();

}  // namespace
}  // namespace rpd::language
