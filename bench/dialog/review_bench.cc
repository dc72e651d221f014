// The segmentation review's edit distance (dialog::ReviewEdits) on long sequences: a true
// sequence of N BOs (10 to 30 samples each) and a proposal with about 5 % of its BOs wrong in
// kind, 5 % of its boundaries moved beyond the tolerance, 1 % of its BOs missing (merged into
// the one before) and 1 % extra (split off), the mix a poor segmenter makes. Target: N = 1,000
// under 1 ms.
//
//   build/release/bench/dialog/bench_dialog

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "framework/dialog/review.h"

namespace {

using rpd::dialog::ReviewItem;
using rpd::trace::BoKind;

struct Pair {
  std::vector<ReviewItem> truth, proposal;
};

Pair MakePair(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Pair p;
  int start = 0;
  for (int i = 0; i < n; ++i) {
    const int len = 10 + static_cast<int>(rng() % 21);
    p.truth.push_back({static_cast<BoKind>(rng() % 5), start, start + len - 1});
    start += len;
  }
  for (int i = 0; i < n; ++i) {
    ReviewItem item = p.truth[i];
    const unsigned r = static_cast<unsigned>(rng() % 100);
    if (r < 1 && !p.proposal.empty()) {  // missing: merged into the one before
      p.proposal.back().last = item.last;
      continue;
    }
    if (r < 6) item.kind = static_cast<BoKind>((static_cast<int>(item.kind) + 1) % 5);
    if (r >= 6 && r < 11 && i > 0 && item.last - item.first > 8) {  // boundary 6 samples late
      item.first += 6;
      p.proposal.back().last = item.first - 1;
    }
    if (r == 11 && item.last - item.first >= 4) {  // extra: a short BO split off its end
      ReviewItem extra{BoKind::kGrip, item.last - 1, item.last};
      item.last -= 2;
      p.proposal.push_back(item);
      p.proposal.push_back(extra);
      continue;
    }
    p.proposal.push_back(item);
  }
  return p;
}

void BM_ReviewEdits(benchmark::State& state) {
  const Pair p = MakePair(static_cast<int>(state.range(0)), 20261218);
  std::size_t edits = 0;
  for (auto _ : state) {
    const auto e = rpd::dialog::ReviewEdits(p.proposal, p.truth, 3);
    edits = e.size();
    benchmark::DoNotOptimize(e.data());
  }
  state.counters["edits"] = static_cast<double>(edits);
  state.counters["bos"] = static_cast<double>(p.proposal.size());
}
BENCHMARK(BM_ReviewEdits)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// a perfect proposal: the band's first pass proves the empty answer
void BM_ReviewEditsAccept(benchmark::State& state) {
  const Pair p = MakePair(static_cast<int>(state.range(0)), 7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rpd::dialog::ReviewEdits(p.truth, p.truth, 3).size());
  }
}
BENCHMARK(BM_ReviewEditsAccept)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
