#include "framework/analysis/tdnn.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "tests/analysis/test_seed.h"

namespace rpd::analysis {
namespace {

using MatrixXdR = Eigen::MatrixXd;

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

void CheckGradient(const TdnnShape& shape, std::uint64_t seed) {
  core::RandomGenerator rng(seed);
  Tdnn net(shape);
  net.Initialize(rng);
  TdnnParams<double> params = net.params().Cast<double>();
  // non-zero biases so that their gradients are exercised at a generic point
  for (Eigen::Index i = 0; i < params.b1.size(); ++i) params.b1[i] = core::Normal(rng, 0, 0.3);
  for (Eigen::Index i = 0; i < params.b2.size(); ++i) params.b2[i] = core::Normal(rng, 0, 0.3);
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

TEST(TdnnTest, FloatAndDoubleKernelsAgree) {
  core::RandomGenerator rng(testing::TestSeed(23));
  const TdnnShape shape{10, 9, 1, TdnnOutput::kSigmoid};
  Tdnn net(shape);
  net.Initialize(rng);
  const Problem p = RandomProblem(rng, 40, shape.window_size(), 2);
  const Eigen::MatrixXf out_f = net.Forward(p.x.cast<float>());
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

TEST(TdnnTest, BackpropAndLbfgsReduceTheLossDeterministically) {
  const std::uint64_t seed = testing::TestSeed(24);
  core::RandomGenerator rng(seed);
  const TdnnShape shape{8, 8, 1, TdnnOutput::kSigmoid};
  // a learnable target: the sign of the first input of the centre frame
  Problem p = RandomProblem(rng, 200, shape.window_size(), 2);
  for (int i = 0; i < 200; ++i) p.targets[i] = p.x(i, 4 * kNumFeatures) > 0 ? 1 : 0;
  const Eigen::MatrixXf x = p.x.cast<float>();
  for (TdnnOptimizer optimizer : {TdnnOptimizer::kBackprop, TdnnOptimizer::kLbfgs}) {
    Tdnn a(shape), b(shape);
    core::RandomGenerator r1(seed), r2(seed);
    a.Initialize(r1);
    b.Initialize(r2);
    TdnnTrainOptions o;
    o.epochs = 300;
    o.optimizer = optimizer;
    const TdnnTrainReport ra = a.Train(x, p.targets, o);
    const TdnnTrainReport rb = b.Train(x, p.targets, o);
    EXPECT_LT(ra.final_loss, 0.3 * ra.initial_loss);
    EXPECT_EQ(ra.final_loss, rb.final_loss);
    EXPECT_EQ(a.params().Flatten(), b.params().Flatten());
  }
}

TEST(TdnnTest, TrainingRejectsBadOptions) {
  Tdnn net({2, 2, 1, TdnnOutput::kSigmoid});
  const Eigen::MatrixXf x = Eigen::MatrixXf::Zero(3, 10);
  TdnnTrainOptions o;
  o.epochs = 0;
  try {
    net.Train(x, {0, 1, 0}, o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "TDNN training: epochs: expected >= 1; got 0");
  }
  o.epochs = 1;
  o.momentum = 1.0;
  EXPECT_THROW(net.Train(x, {0, 1, 0}, o), ConfigError);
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
