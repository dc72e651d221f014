// Analysis benchmarks: training the seed's five-net TDNN bank with Table 1's epochs on 10 synthetic
// pick&place sequences (single thread), backprop epochs of one net, bank inference throughput,
// filtering. The TDNN benchmarks' label is the kernels' instruction set (RPD_TDNN_ISA chooses it).
//
//   bench_analysis [google benchmark flags]
//   bench_analysis --export-training-set FILE   writes the training set (raw features + labels)
//                                               for the PyTorch reference (tdnn_torch.py)
//   bench_analysis --evaluate-variants N [EPOCHS_SCALE]
//                                               trains every variant on the 10 training sequences
//                                               and prints the metrics table on N held-out
//                                               synthetic traces (seed 2)

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/segmenter.h"
#include "framework/analysis/synthetic_traces.h"
#include "framework/core/atomic_file.h"
#include "framework/core/random.h"

namespace rpd::analysis {
namespace {

// the 10 training sequences: synthetic traces 0..9 of seed 1 (as `rpd synthesize-traces --seed 1`)
const std::vector<FilteredTrace>& TrainingSet() {
  static const std::vector<FilteredTrace> set = [] {
    std::vector<FilteredTrace> out;
    for (int i = 0; i < 10; ++i) {
      const std::uint64_t s = core::DeriveSeed(1, "synthetic", std::to_string(i));
      out.push_back(FilterTrace(GenerateSyntheticTrace({}, s)));
    }
    return out;
  }();
  return set;
}

void BM_TrainBankTable1(benchmark::State& state) {
  SegmenterConfig c;
  c.kind = "tdnn";
  c.epochs_scale = 1.0;
  long vectors = 0;
  for (const FilteredTrace& f : TrainingSet()) vectors += static_cast<long>(f.vectors.size());
  for (auto _ : state) {
    SegmenterModel model = TrainSegmenter(c, TrainingSet());
    benchmark::DoNotOptimize(model.nets.data());
  }
  state.counters["training_vectors"] = static_cast<double>(vectors);
  state.SetLabel(std::string(TdnnIsaName(ActiveTdnnIsa())));
}
BENCHMARK(BM_TrainBankTable1)->Unit(benchmark::kSecond)->Iterations(1);

// backprop epochs of one Table 1 net (state.range(0): BO index) on the training set, 200 per
// iteration (the counter counts the two layer-1 products per epoch, 4 N (5 delays) hidden flops)
void BM_TdnnEpochs(benchmark::State& state) {
  const TdnnShape shape = BankShape(trace::BoFromIndex(static_cast<int>(state.range(0))));
  std::vector<FeatureMatrix> features;
  std::vector<int> targets;
  for (const FilteredTrace& f : TrainingSet()) {
    features.push_back(ComputeFeatures(f));
    for (trace::BoKind k : f.Labels()) targets.push_back(trace::BoIndex(k) == state.range(0));
  }
  const FeatureScaling scaling = FeatureScaling::Fit(features);
  const TdnnFrames frames(features, scaling, 15);
  TdnnTrainOptions options;
  options.epochs = 200;
  for (auto _ : state) {
    core::RandomGenerator rng(1);
    Tdnn net(shape);
    net.Initialize(rng);
    benchmark::DoNotOptimize(net.Train(frames, targets, options));
  }
  const double flops =
      4.0 * static_cast<double>(frames.rows()) * shape.window_size() * shape.hidden;
  state.counters["flops"] =
      benchmark::Counter(flops * options.epochs * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.SetLabel(std::string(TdnnIsaName(ActiveTdnnIsa())));
}
BENCHMARK(BM_TdnnEpochs)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

const SegmenterModel& ShortModel() {
  static const SegmenterModel model = [] {
    SegmenterConfig c;
    c.epochs_scale = 0.01;
    return TrainSegmenter(c, TrainingSet());
  }();
  return model;
}

// inference of the whole bank (windows + five nets) on a long sequence of feature vectors
void BM_BankInference(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  core::RandomGenerator rng(3);
  FeatureMatrix f(n, kNumFeatures);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < kNumFeatures; ++c) f(i, c) = core::Normal(rng, 0, 0.01);
  }
  const SegmenterModel& model = ShortModel();
  for (auto _ : state) {
    Eigen::MatrixXd a = ComputeActivations(model, f);
    benchmark::DoNotOptimize(a.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetLabel(std::string(TdnnIsaName(ActiveTdnnIsa())));
}
BENCHMARK(BM_BankInference)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_FilterTrace(benchmark::State& state) {
  const trace::Trace t = GenerateSyntheticTrace({}, 9);
  for (auto _ : state) {
    FilteredTrace f = FilterTrace(t);
    benchmark::DoNotOptimize(f.vectors.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(t.samples.size()));
}
BENCHMARK(BM_FilterTrace);

void ExportTrainingSet(const std::string& path) {
  std::string text = "sequence,label,dx,dy,dz,grip_event,distance\n";
  const std::vector<FilteredTrace>& set = TrainingSet();
  for (size_t s = 0; s < set.size(); ++s) {
    const FeatureMatrix f = ComputeFeatures(set[s]);
    const std::vector<trace::BoKind> labels = set[s].Labels();
    for (Eigen::Index i = 0; i < f.rows(); ++i) {
      text += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", s,
                          trace::BoIndex(labels[i]), f(i, 0), f(i, 1), f(i, 2), f(i, 3), f(i, 4));
    }
  }
  core::WriteFileAtomically(path, text);
}

void EvaluateVariants(int count, double epochs_scale) {
  std::vector<NamedTrace> test;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t s = core::DeriveSeed(2, "synthetic", std::to_string(i));
    test.push_back({fmt::format("synthetic_{:03d}", i), GenerateSyntheticTrace({}, s)});
  }
  std::vector<std::pair<std::string, SegmentationMetrics>> rows;
  std::vector<std::pair<std::string, SegmentationMetrics>> per_bo;
  SegmenterConfig c;
  c.epochs_scale = epochs_scale;
  c.kind = "tdnn";
  const SegmenterModel bank = TrainSegmenter(c, TrainingSet());
  auto run = [&](const SegmenterModel& model) {
    const Evaluation e = EvaluateSegmenter(model, test);
    rows.emplace_back(model.config.kind, ComputeMetrics(e.counts));
    for (const std::string& f : e.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  };
  run(bank);
  SegmenterModel viterbi = bank;
  viterbi.config.kind = "tdnn_viterbi";
  run(viterbi);
  c.kind = "tdnn_multiclass";
  run(TrainSegmenter(c, TrainingSet()));
  for (const char* kind : {"foa", "rules", "ground_truth"}) {
    c.kind = kind;
    run(TrainSegmenter(c, TrainingSet()));
  }
  std::printf("held-out synthetic traces: %d (trained on 10, epochs scale %g)\n\n%s\n", count,
              epochs_scale, FormatMetricsTable(rows).c_str());
  for (const auto& [name, m] : rows) {
    if (name == "ground_truth") continue;
    std::printf("%s per BO:\n%s\n", name.c_str(), FormatPerBoTable(m).c_str());
  }
}

}  // namespace
}  // namespace rpd::analysis

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--export-training-set") == 0) {
    rpd::analysis::ExportTrainingSet(argv[2]);
    return 0;
  }
  if (argc >= 3 && std::strcmp(argv[1], "--evaluate-variants") == 0) {
    rpd::analysis::EvaluateVariants(std::atoi(argv[2]), argc >= 4 ? std::atof(argv[3]) : 1.0);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
