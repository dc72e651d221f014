#include "framework/analysis/tdnn.h"

#include <cmath>
#include <cstdio>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "tests/analysis/test_seed.h"

namespace rpd::analysis {
namespace {

// random windows and targets
struct Problem {
  Eigen::MatrixXd x;
  std::vector<int> targets;
};

Problem RandomProblem(core::RandomGenerator& rng, int n, int window, int classes) {
  Problem p;
  p.x.resize(n, window);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < window; ++c) p.x(i, c) = core::Normal(rng, 0, 1);
  }
  for (int i = 0; i < n; ++i) {
    p.targets.push_back(static_cast<int>(core::UniformInt(rng, 0, classes - 1)));
  }
  return p;
}

// random feature sequences (raw units, as the features are: small displacements, a sparse
// gripper event, a distance), their scaling, and random targets
struct SequenceProblem {
  std::vector<FeatureMatrix> sequences;
  FeatureScaling scaling;
  std::vector<int> targets;
};

SequenceProblem RandomSequences(core::RandomGenerator& rng, const std::vector<int>& lengths,
                                int classes) {
  SequenceProblem p;
  for (int n : lengths) {
    FeatureMatrix f(n, kNumFeatures);
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) f(i, c) = core::Normal(rng, 0, 0.01);
      f(i, 3) = core::UniformInt(rng, 0, 9) == 0 ? (core::UniformInt(rng, 0, 1) ? 1.0 : -1.0) : 0;
      f(i, 4) = core::Uniform(rng, 0.05, 0.3);
      p.targets.push_back(static_cast<int>(core::UniformInt(rng, 0, classes - 1)));
    }
    p.sequences.push_back(f);
  }
  p.scaling = FeatureScaling::Fit(p.sequences);
  return p;
}

// the reference's input: every sequence's windows, concatenated
Eigen::MatrixXd AllWindows(const SequenceProblem& p, int delays,
                           TdnnWindow window = TdnnWindow::kCentred) {
  Eigen::Index rows = 0;
  for (const FeatureMatrix& f : p.sequences) rows += f.rows();
  Eigen::MatrixXd x(rows, kNumFeatures * delays);
  Eigen::Index r = 0;
  for (const FeatureMatrix& f : p.sequences) {
    x.middleRows(r, f.rows()) = BuildWindows(f, p.scaling, delays, window).cast<double>();
    r += f.rows();
  }
  return x;
}

// a net of `shape` with random weights and (so that their gradients are exercised at a generic
// point) random biases
Tdnn RandomNet(const TdnnShape& shape, core::RandomGenerator& rng) {
  Tdnn net(shape);
  net.Initialize(rng);
  TdnnParams<float>& p = net.mutable_params();
  for (Eigen::Index i = 0; i < p.b1.size(); ++i) p.b1[i] = core::Normal(rng, 0, 0.3);
  for (Eigen::Index i = 0; i < p.b2.size(); ++i) p.b2[i] = core::Normal(rng, 0, 0.3);
  return net;
}

std::vector<TdnnIsa> AvailableIsas() {
  std::vector<TdnnIsa> out;
  for (TdnnIsa isa : {TdnnIsa::kGeneric, TdnnIsa::kAvx2, TdnnIsa::kAvx512}) {
    if (TdnnIsaAvailable(isa)) out.push_back(isa);
  }
  return out;
}

double MaxAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

void CheckGradient(const TdnnShape& shape, std::uint64_t seed) {
  core::RandomGenerator rng(seed);
  const TdnnParams<double> params = RandomNet(shape, rng).params().Cast<double>();
  const int classes = shape.output == TdnnOutput::kSigmoid ? 2 : shape.outputs;
  const Problem p = RandomProblem(rng, 23, shape.window_size(), classes);

  TdnnParams<double> grad = TdnnParams<double>::Zero(shape);
  TdnnLossAndGradient<double>(params, shape.output, p.x, p.targets, &grad);
  const Eigen::VectorXd analytic = grad.Flatten();
  Eigen::VectorXd flat = params.Flatten();
  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index i = 0; i < flat.size(); ++i) {
    TdnnParams<double> plus = params, minus = params;
    Eigen::VectorXd fp = flat, fm = flat;
    fp[i] += h;
    fm[i] -= h;
    plus.Unflatten(fp);
    minus.Unflatten(fm);
    const double numeric =
        (TdnnLossAndGradient<double>(plus, shape.output, p.x, p.targets, nullptr) -
         TdnnLossAndGradient<double>(minus, shape.output, p.x, p.targets, nullptr)) /
        (2 * h);
    worst = std::max(worst, std::abs(numeric - analytic[i]) / std::max(1e-3, std::abs(numeric)));
  }
  EXPECT_LT(worst, 1e-5) << "relative gradient error";
}

TEST(TdnnTest, SigmoidGradientMatchesFiniteDifferences) {
  CheckGradient({15, 10, 1, TdnnOutput::kSigmoid}, testing::TestSeed(21));
}

TEST(TdnnTest, SoftmaxGradientMatchesFiniteDifferences) {
  CheckGradient({8, 6, 5, TdnnOutput::kSoftmax}, testing::TestSeed(22));
}

TEST(TdnnTest, FloatAndDoubleReferencesAgree) {
  core::RandomGenerator rng(testing::TestSeed(23));
  const TdnnShape shape{10, 9, 1, TdnnOutput::kSigmoid};
  const Tdnn net = RandomNet(shape, rng);
  const Problem p = RandomProblem(rng, 40, shape.window_size(), 2);
  const Eigen::MatrixXf out_f = TdnnForward<float>(net.params(), shape.output, p.x.cast<float>());
  const Eigen::MatrixXd out_d = TdnnForward<double>(net.params().Cast<double>(), shape.output, p.x);
  EXPECT_LT((out_f.cast<double>() - out_d).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(out_f.rows(), 40);
  EXPECT_EQ(out_f.cols(), 1);
}

TEST(TdnnTest, WindowsAreCentredAndPaddedWithTheScaledZeroVector) {
  FeatureMatrix f(3, kNumFeatures);
  f << 1, 2, 3, 4, 5,  //
      6, 7, 8, 9, 10,  //
      11, 12, 13, 14, 15;
  FeatureScaling s;
  s.mean << 1, 1, 1, 1, 1;
  s.inv_std << 2, 2, 2, 2, 2;
  // delays 4: offsets -2, -1, 0, 1
  const Eigen::MatrixXf x = BuildWindows(f, s, 4);
  ASSERT_EQ(x.rows(), 3);
  ASSERT_EQ(x.cols(), 20);
  // row 1: frames -1 (pad), 0, 1, 2
  EXPECT_FLOAT_EQ(x(1, 0), -2.0f);                 // pad: (0 - 1) * 2
  EXPECT_FLOAT_EQ(x(1, 5), (1 - 1) * 2.0f);        // frame 0, feature 0
  EXPECT_FLOAT_EQ(x(1, 10 + 4), (10 - 1) * 2.0f);  // frame 1, feature 4
  EXPECT_FLOAT_EQ(x(1, 15 + 2), (13 - 1) * 2.0f);  // frame 2, feature 2
  // row 2: frames 0, 1, 2, 3 (pad)
  EXPECT_FLOAT_EQ(x(2, 0), 0.0f);
  EXPECT_FLOAT_EQ(x(2, 19), -2.0f);
}

TEST(TdnnTest, FramesStoreEachSequenceOnceBetweenPadding) {
  FeatureMatrix a(2, kNumFeatures), b(3, kNumFeatures);
  a << 1, 2, 3, 4, 5,  //
      6, 7, 8, 9, 10;
  b.setConstant(3);
  FeatureScaling s;
  s.mean << 1, 1, 1, 1, 1;
  s.inv_std << 2, 2, 2, 2, 2;
  const TdnnFrames frames({a, FeatureMatrix(0, kNumFeatures), b}, s, 7);
  EXPECT_EQ(frames.rows(), 5);
  EXPECT_EQ(frames.max_delays(), 7);
  // reach 3 frames: [3 pad] a [3 pad] (empty) [3 pad] b [3 pad ...]
  EXPECT_THAT(frames.starts(), ::testing::ElementsAre(3, 8, 11));
  EXPECT_THAT(frames.lengths(), ::testing::ElementsAre(2, 0, 3));
  EXPECT_EQ(frames.row_begin(), 3);
  EXPECT_EQ(frames.tiles(), 1);  // positions 3 .. 13 in one tile of 16
  EXPECT_GE(frames.stride(), frames.row_begin() + 16 * frames.tiles() + 3);
  EXPECT_FLOAT_EQ(frames.column(0)[2], -2.0f);  // pad
  EXPECT_FLOAT_EQ(frames.column(0)[3], 0.0f);   // a(0, 0)
  EXPECT_FLOAT_EQ(frames.column(4)[4], 18.0f);  // a(1, 4)
  EXPECT_FLOAT_EQ(frames.column(2)[5], -2.0f);  // pad after a
  EXPECT_FLOAT_EQ(frames.column(1)[13], 4.0f);  // b(2, 1)
  EXPECT_FLOAT_EQ(frames.column(1)[14], -2.0f);
  std::vector<std::pair<long, long>> visited;
  frames.ForEachRowIn(4, 12, [&](long row, long p) { visited.emplace_back(row, p); });
  EXPECT_THAT(visited,
              ::testing::ElementsAre(std::pair<long, long>{1, 4}, std::pair<long, long>{2, 11}));

  // a block of a sequence reads the frames around it
  const TdnnFrames block(b, 1, 1, s, 3);
  EXPECT_EQ(block.rows(), 1);
  EXPECT_FLOAT_EQ(block.column(0)[0], 4.0f);  // b(0, 0), not padding
  EXPECT_FLOAT_EQ(block.column(0)[1], 4.0f);  // b(1, 0), the row
  EXPECT_FLOAT_EQ(block.column(0)[2], 4.0f);  // b(2, 0)
}

// The kernels (every available instruction set) against the Eigen reference in double, on
// several sequences whose lengths are no multiple of the 16-row tile (the first shorter than a
// window), frames built for longer windows than the net's. Tolerances: the kernels run in float
// (eps 6e-8); a gradient entry is a sum over ~300 rows of products of values of size ~1, whose
// rounding error is ~ sqrt(300) eps ~ 1e-6 relative at worst typical, 2e-7 observed: 1e-5 of the
// largest entry; activations (in [0, 1]) go through the kernels' own tanh and exp (a few float
// ulps each): 7e-8 observed, 1e-6 allowed.
void CheckKernelsAgainstReference(const TdnnShape& shape, int frames_delays, std::uint64_t seed) {
  core::RandomGenerator rng(seed);
  const Tdnn net = RandomNet(shape, rng);
  const int classes = shape.output == TdnnOutput::kSigmoid ? 2 : shape.outputs;
  const SequenceProblem p = RandomSequences(rng, {5, 37, 100, 161}, classes);
  const Eigen::MatrixXd x = AllWindows(p, shape.delays, shape.window);
  TdnnParams<double> ref_grad = TdnnParams<double>::Zero(shape);
  const double ref_loss = TdnnLossAndGradient<double>(net.params().Cast<double>(), shape.output, x,
                                                      p.targets, &ref_grad);
  const Eigen::MatrixXd ref_out = TdnnForward<double>(net.params().Cast<double>(), shape.output, x);
  const Eigen::VectorXd ref = ref_grad.Flatten();
  const TdnnFrames frames(p.sequences, p.scaling, frames_delays, shape.window);
  for (TdnnIsa isa : AvailableIsas()) {
    SCOPED_TRACE(std::string(TdnnIsaName(isa)));
    TdnnParams<float> grad;
    const double loss = TdnnFramesLossAndGradient(net, frames, p.targets, &grad, isa);
    EXPECT_NEAR(loss, ref_loss, 1e-6 * ref_loss);
    const Eigen::VectorXd g = grad.Flatten().cast<double>();
    ASSERT_EQ(g.size(), ref.size());
    EXPECT_LT(MaxAbs(g - ref) / MaxAbs(ref), 1e-5);
    const Eigen::MatrixXf out = net.Forward(frames, isa);
    ASSERT_EQ(out.rows(), ref_out.rows());
    ASSERT_EQ(out.cols(), ref_out.cols());
    EXPECT_LT((out.cast<double>() - ref_out).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(TdnnTest, KernelsMatchTheReferenceOnTheBankShapes) {
  const std::uint64_t seed = testing::TestSeed(25);
  CheckKernelsAgainstReference({10, 9, 1, TdnnOutput::kSigmoid}, 15, seed);
  CheckKernelsAgainstReference({15, 10, 1, TdnnOutput::kSigmoid}, 15, seed + 1);
  CheckKernelsAgainstReference({8, 8, 1, TdnnOutput::kSigmoid}, 15, seed + 2);
}

TEST(TdnnTest, KernelsMatchTheReferenceOnOtherShapes) {
  const std::uint64_t seed = testing::TestSeed(26);
  CheckKernelsAgainstReference({15, 16, 5, TdnnOutput::kSoftmax}, 15, seed);
  CheckKernelsAgainstReference({1, 1, 1, TdnnOutput::kSigmoid}, 1, seed + 1);
  CheckKernelsAgainstReference({2, 7, 1, TdnnOutput::kSigmoid}, 9, seed + 2);
  CheckKernelsAgainstReference({20, 13, 3, TdnnOutput::kSoftmax}, 21, seed + 3);
}

// the seed's delayed inputs: a causal window of 4 frames at t reads t-3 .. t, padding before
TEST(TdnnTest, CausalWindowsReadTheFrameAndItsPast) {
  FeatureMatrix f(3, kNumFeatures);
  f << 1, 2, 3, 4, 5,  //
      6, 7, 8, 9, 10,  //
      11, 12, 13, 14, 15;
  FeatureScaling s;
  s.mean << 1, 1, 1, 1, 1;
  s.inv_std << 2, 2, 2, 2, 2;
  EXPECT_EQ(WindowFirstOffset(TdnnWindow::kCausal, 4), -3);
  EXPECT_EQ(WindowFirstOffset(TdnnWindow::kCentred, 4), -2);
  const Eigen::MatrixXf x = BuildWindows(f, s, 4, TdnnWindow::kCausal);
  ASSERT_EQ(x.rows(), 3);
  // row 0: frames -3, -2, -1 (pad), 0
  for (int c = 0; c < 15; ++c) EXPECT_FLOAT_EQ(x(0, c), -2.0f);
  EXPECT_FLOAT_EQ(x(0, 15), 0.0f);  // frame 0, feature 0
  // row 2: frames -1 (pad), 0, 1, 2: the last position is the frame itself, never a later one
  EXPECT_FLOAT_EQ(x(2, 0), -2.0f);
  EXPECT_FLOAT_EQ(x(2, 5), 0.0f);
  EXPECT_FLOAT_EQ(x(2, 15 + 4), (15 - 1) * 2.0f);
  // the frames of a causal window pad max_delays - 1 before each sequence
  const TdnnFrames frames(std::vector<FeatureMatrix>{f, f}, s, 4, TdnnWindow::kCausal);
  EXPECT_EQ(frames.window(), TdnnWindow::kCausal);
  EXPECT_THAT(frames.starts(), ::testing::ElementsAre(3, 9));
}

TEST(TdnnTest, KernelsMatchTheReferenceOnCausalWindows) {
  const std::uint64_t seed = testing::TestSeed(28);
  CheckKernelsAgainstReference({10, 9, 1, TdnnOutput::kSigmoid, TdnnWindow::kCausal}, 15, seed);
  CheckKernelsAgainstReference({15, 16, 5, TdnnOutput::kSoftmax, TdnnWindow::kCausal}, 15,
                               seed + 1);
  CheckKernelsAgainstReference({8, 8, 1, TdnnOutput::kSigmoid, TdnnWindow::kCausal}, 8, seed + 2);
}

TEST(TdnnTest, BankForwardRunsTheNetsSideBySideAndBlockByBlock) {
  core::RandomGenerator rng(testing::TestSeed(27));
  const std::vector<Tdnn> nets = {RandomNet({10, 9, 1, TdnnOutput::kSigmoid}, rng),
                                  RandomNet({15, 16, 5, TdnnOutput::kSoftmax}, rng),
                                  RandomNet({8, 8, 1, TdnnOutput::kSigmoid}, rng)};
  // longer than two of TdnnSequenceActivations' 1,024-row blocks
  const SequenceProblem p = RandomSequences(rng, {2100}, 2);
  const TdnnFrames frames(p.sequences[0], p.scaling, 15);
  const Eigen::MatrixXf bank = TdnnBankForward(nets, frames);
  ASSERT_EQ(bank.rows(), 2100);
  ASSERT_EQ(bank.cols(), 7);
  // a row's arithmetic does not depend on its lane, block or neighbours: equal bits
  EXPECT_EQ(bank.col(0), nets[0].Forward(frames).col(0));
  EXPECT_EQ(bank.middleCols(1, 5), nets[1].Forward(frames));
  EXPECT_EQ(bank.col(6), nets[2].Forward(TdnnFrames(p.sequences[0], p.scaling, 8)).col(0));
  EXPECT_EQ(TdnnSequenceActivations(nets, p.sequences[0], p.scaling), bank.cast<double>());
}

TEST(TdnnTest, ScalingStandardizesFeatures) {
  FeatureMatrix a(2, kNumFeatures), b(2, kNumFeatures);
  a << 0, 0, 0, 0, 1,  //
      2, 0, 0, 0, 1;
  b << 4, 0, 0, 0, 1,  //
      6, 0, 0, 0, 1;
  const FeatureScaling s = FeatureScaling::Fit({a, b});
  EXPECT_DOUBLE_EQ(s.mean[0], 3.0);
  EXPECT_DOUBLE_EQ(s.inv_std[0], 1.0 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(s.inv_std[1], 1.0);  // constant feature
}

// a learnable problem: the target is whether feature 0 of the centre frame is positive
SequenceProblem LearnableProblem(core::RandomGenerator& rng) {
  SequenceProblem p = RandomSequences(rng, {90, 110}, 2);
  size_t r = 0;
  for (const FeatureMatrix& f : p.sequences) {
    for (Eigen::Index i = 0; i < f.rows(); ++i) p.targets[r++] = f(i, 0) > 0 ? 1 : 0;
  }
  return p;
}

TEST(TdnnTest, BackpropAndLbfgsReduceTheLossDeterministically) {
  const std::uint64_t seed = testing::TestSeed(24);
  core::RandomGenerator rng(seed);
  const TdnnShape shape{8, 8, 1, TdnnOutput::kSigmoid};
  const SequenceProblem p = LearnableProblem(rng);
  const TdnnFrames frames(p.sequences, p.scaling, shape.delays);
  for (TdnnOptimizer optimizer : {TdnnOptimizer::kBackprop, TdnnOptimizer::kLbfgs}) {
    Tdnn a(shape), b(shape);
    core::RandomGenerator r1(seed), r2(seed);
    a.Initialize(r1);
    b.Initialize(r2);
    TdnnTrainOptions o;
    o.epochs = 300;
    o.optimizer = optimizer;
    const TdnnTrainReport ra = a.Train(frames, p.targets, o);
    const TdnnTrainReport rb = b.Train(frames, p.targets, o);
    EXPECT_LT(ra.final_loss, 0.3 * ra.initial_loss);
    EXPECT_EQ(ra.final_loss, rb.final_loss);
    EXPECT_EQ(a.params().Flatten(), b.params().Flatten());
    // the report's losses are the kernels' loss of the final weights
    EXPECT_EQ(ra.final_loss, TdnnFramesLossAndGradient(a, frames, p.targets, nullptr));
  }
}

// AVX2 and AVX-512 round alike (same lane sums, same reduction tree, fused multiply-adds): the
// same bits. The portable path rounds every multiply-add twice: each kernel result differs by a
// few float ulps of its terms (the gradient bound of CheckKernelsAgainstReference), and 100
// epochs of a smooth descent keep the weights (of size ~3) within 1e-5 (2.4e-7 observed).
TEST(TdnnTest, InstructionSetsAgree) {
  const std::uint64_t seed = testing::TestSeed(28);
  core::RandomGenerator rng(seed);
  const TdnnShape shape{15, 10, 1, TdnnOutput::kSigmoid};
  const SequenceProblem p = LearnableProblem(rng);
  const TdnnFrames frames(p.sequences, p.scaling, shape.delays);
  const Tdnn start = RandomNet(shape, rng);
  auto train = [&](TdnnIsa isa) {
    Tdnn net = start;
    TdnnTrainOptions o;
    o.epochs = 100;
    o.isa = isa;
    net.Train(frames, p.targets, o);
    return net.params().Flatten();
  };
  const Eigen::VectorXf generic = train(TdnnIsa::kGeneric);
  for (TdnnIsa isa : AvailableIsas()) {
    SCOPED_TRACE(std::string(TdnnIsaName(isa)));
    const Eigen::VectorXf trained = train(isa);
    EXPECT_LT((trained - generic).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_EQ(trained, train(isa));  // rerun: the same bits
  }
  if (TdnnIsaAvailable(TdnnIsa::kAvx2) && TdnnIsaAvailable(TdnnIsa::kAvx512)) {
    EXPECT_EQ(train(TdnnIsa::kAvx2), train(TdnnIsa::kAvx512));
    TdnnParams<float> g2, g512;
    TdnnFramesLossAndGradient(start, frames, p.targets, &g2, TdnnIsa::kAvx2);
    TdnnFramesLossAndGradient(start, frames, p.targets, &g512, TdnnIsa::kAvx512);
    EXPECT_EQ(g2.Flatten(), g512.Flatten());
    EXPECT_EQ(start.Forward(frames, TdnnIsa::kAvx2), start.Forward(frames, TdnnIsa::kAvx512));
  } else {
    std::printf("this CPU lacks AVX2 or AVX-512: their bit-identity is not checked\n");
  }
}

TEST(TdnnTest, InstructionSetNamesParse) {
  EXPECT_EQ(ParseTdnnIsa("generic"), TdnnIsa::kGeneric);
  EXPECT_EQ(TdnnIsaName(TdnnIsa::kAvx512), "avx512");
  EXPECT_TRUE(TdnnIsaAvailable(TdnnIsa::kGeneric));
  EXPECT_TRUE(TdnnIsaAvailable(ActiveTdnnIsa()));
  try {
    ParseTdnnIsa("avx3");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "RPD_TDNN_ISA: expected one of generic, avx2, avx512; got 'avx3'");
  }
  for (TdnnIsa isa : {TdnnIsa::kAvx2, TdnnIsa::kAvx512}) {
    if (TdnnIsaAvailable(isa)) {
      EXPECT_EQ(ParseTdnnIsa(TdnnIsaName(isa)), isa);
    } else {
      EXPECT_THAT([&] { ParseTdnnIsa(TdnnIsaName(isa)); },
                  ::testing::ThrowsMessage<ConfigError>(
                      ::testing::HasSubstr("is not available on this CPU or build; available: ")));
    }
  }
}

TEST(TdnnTest, TrainingRejectsBadOptions) {
  Tdnn net({2, 2, 1, TdnnOutput::kSigmoid});
  const TdnnFrames frames(FeatureMatrix::Zero(3, kNumFeatures), FeatureScaling{}, 2);
  TdnnTrainOptions o;
  o.epochs = 0;
  try {
    net.Train(frames, {0, 1, 0}, o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "TDNN training: epochs: expected >= 1; got 0");
  }
  o.epochs = 1;
  o.momentum = 1.0;
  EXPECT_THROW(net.Train(frames, {0, 1, 0}, o), ConfigError);
}

TEST(TdnnTest, ParameterCountAndFlattenRoundTrip) {
  const TdnnShape shape{15, 10, 1, TdnnOutput::kSigmoid};
  EXPECT_EQ(shape.parameter_count(), 10 * 76 + 11);
  core::RandomGenerator rng(1);
  Tdnn net(shape);
  net.Initialize(rng);
  TdnnParams<float> copy = TdnnParams<float>::Zero(shape);
  copy.Unflatten(net.params().Flatten());
  EXPECT_EQ(copy.Flatten(), net.params().Flatten());
  EXPECT_EQ(copy.w1, net.params().w1);
}

}  // namespace
}  // namespace rpd::analysis
