#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/core/yaml_archive.h"
#include "framework/demo/demonstrator.h"
#include "framework/demo/operator_model.h"
#include "framework/demo/operator_profile.h"

namespace rpd::demo {
namespace {

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::stoull(env) : 20260412;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

TEST(OperatorProfileTest, BuiltinProfilesRoundTripThroughYaml) {
  for (const std::string& name : BuiltinProfileNames()) {
    const OperatorProfile p = BuiltinProfile(name);
    const std::string text = core::SaveYamlString(p);
    const OperatorProfile q = core::LoadYamlString<OperatorProfile>(text, name + ".yaml");
    EXPECT_EQ(core::SaveYamlString(q), text);
    EXPECT_EQ(q.name, name);
    EXPECT_EQ(q.reaction_time, p.reaction_time);
    EXPECT_EQ(q.one_axis_probability, p.one_axis_probability);
  }
}

TEST(OperatorProfileTest, RejectsADistributionOutsideTheParameterRange) {
  try {
    core::LoadYamlString<OperatorProfile>(
        "name: x\nprediction: !Gaussian {mean: 0.5, stddev: 0.1}\n", "p.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "p.yaml:2:13: prediction: expected a distribution within [0, 1]; got !Gaussian "
                 "{mean: 0.5, stddev: 0.1}");
  }
}

TEST(OperatorProfileTest, RejectsAnUnknownProfileName) {
  try {
    LoadOperatorProfile("wizard");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "profile: expected one of [expert, novice] or an existing YAML file; got 'wizard'");
  }
}

TEST(OperatorProfileTest, SamplingIsDeterministicAndExpertsAreFaster) {
  const std::uint64_t seed = TestSeed();
  core::RandomGenerator a(seed), b(seed);
  const OperatorProfile novice = BuiltinProfile("novice");
  const OperatorParameters pa = SampleOperatorParameters(novice, a);
  const OperatorParameters pb = SampleOperatorParameters(novice, b);
  EXPECT_EQ(pa.Items(), pb.Items());
  const OperatorProfile expert = BuiltinProfile("expert");
  double expert_speed = 0, novice_speed = 0, expert_delay = 0, novice_delay = 0;
  for (int i = 0; i < 200; ++i) {
    const OperatorParameters e = SampleOperatorParameters(expert, a);
    const OperatorParameters n = SampleOperatorParameters(novice, a);
    expert_speed += e.preferred_speed;
    novice_speed += n.preferred_speed;
    expert_delay += e.perception_delay;
    novice_delay += n.perception_delay;
    for (const auto& [name, value] : n.Items()) EXPECT_TRUE(std::isfinite(value)) << name;
    EXPECT_GE(n.pause_probability, 0.0);
    EXPECT_LE(n.one_axis_probability, 1.0);
  }
  EXPECT_GT(expert_speed, 1.3 * novice_speed);
  EXPECT_LT(expert_delay, novice_delay);
}

TEST(OperatorDynamicsTest, StepResponseOvershootsAndSettles) {
  OperatorParameters p;
  p.tremor_amplitude = 0.0;
  p.neuromuscular_frequency = 2.0;
  p.neuromuscular_damping = 0.5;
  const double h = 0.01;
  OperatorDynamics dynamics(p, h, OdeSolverConfig{});
  double peak = 0.0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(dynamics.Advance(Eigen::Vector3d(0.5, 0.0, -0.2), {}).ok);
    peak = std::max(peak, dynamics.Deflection()[0]);
  }
  // second-order step: overshoot exp(-zeta pi / sqrt(1 - zeta^2)) = 16.3 % for zeta = 0.5
  EXPECT_NEAR(peak, 0.5 * (1.0 + std::exp(-0.5 * M_PI / std::sqrt(0.75))), 1e-3);
  EXPECT_NEAR(dynamics.Deflection()[0], 0.5, 1e-4);
  EXPECT_NEAR(dynamics.Deflection()[2], -0.2, 1e-4);
  EXPECT_NEAR(dynamics.time(), 3.0, 1e-9);
  // pushing along x tilts the knob about y (crosstalk)
  EXPECT_NEAR(dynamics.Deflection()[4], p.crosstalk * 0.5, 1e-4);
}

// The demonstrations' ODE settings (Adams with fixed-point iteration, restarted every period)
// against the closed-form step response of the neuromuscular lag, and against Newton iteration.
TEST(OperatorDynamicsTest, DefaultOdeMatchesTheClosedFormStepResponse) {
  OperatorParameters p;
  p.tremor_amplitude = 0.0;
  p.neuromuscular_frequency = 3.0;
  p.neuromuscular_damping = 0.6;
  p.crosstalk = 0.0;
  const double h = 0.01, u = 0.4;
  const OdeSolverConfig fixed_point = DefaultOperatorOde();
  ASSERT_EQ(fixed_point.nonlinear_solver, "fixed_point");
  OdeSolverConfig newton = fixed_point;
  newton.nonlinear_solver = "newton";
  OperatorDynamics a(p, h, fixed_point), b(p, h, newton);
  const double w = 2.0 * M_PI * p.neuromuscular_frequency, z = p.neuromuscular_damping;
  const double wd = w * std::sqrt(1.0 - z * z);
  double worst = 0.0, worst_ab = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_TRUE(a.Advance(Eigen::Vector3d(u, 0.0, 0.0), {}).ok);
    ASSERT_TRUE(b.Advance(Eigen::Vector3d(u, 0.0, 0.0), {}).ok);
    const double t = k * h;
    const double exact =
        u * (1.0 - std::exp(-z * w * t) *
                       (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t)));
    worst = std::max(worst, std::abs(a.Deflection()[0] - exact));
    worst_ab = std::max(worst_ab, std::abs(a.Deflection()[0] - b.Deflection()[0]));
  }
  // one device count is 2e-3 of full travel: both stay within a tenth of a count (the default
  // rtol 1e-4 gives ~1.2e-4 at the peak of the overshoot)
  EXPECT_LT(worst, 2e-4);
  EXPECT_LT(worst_ab, 2e-4);
  EXPECT_EQ(a.statistics().jacobian_evaluations, 0);
}

// The exact solution per period (the demonstrator's default) against the closed-form step
// response, to rounding.
TEST(OperatorDynamicsTest, ExactSolutionIsTheClosedFormStepResponse) {
  OperatorParameters p;
  p.tremor_amplitude = 0.0;
  p.neuromuscular_frequency = 3.0;
  p.neuromuscular_damping = 0.6;
  p.crosstalk = 0.0;
  const double h = 0.01, u = 0.4;
  OperatorDynamics exact(p, h);
  ASSERT_TRUE(exact.exact());
  const double w = 2.0 * M_PI * p.neuromuscular_frequency, z = p.neuromuscular_damping;
  const double wd = w * std::sqrt(1.0 - z * z);
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_TRUE(exact.Advance(Eigen::Vector3d(u, 0.0, 0.0), {}).ok);
    const double t = k * h;
    const double closed =
        u * (1.0 - std::exp(-z * w * t) *
                       (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t)));
    worst = std::max(worst, std::abs(exact.Deflection()[0] - closed));
  }
  std::printf("exact vs closed form: %.3g of full travel\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// Exact and CVODE (the demonstrator's former default, operator_solver: cvode) solve the same ODE
// with the same held inputs: over 10 s of random decisions and tremor they agree within CVODE's
// tolerance (a tenth of a device count, 2e-4 of full travel), on every bowl axis.
TEST(OperatorDynamicsTest, ExactSolutionAgreesWithCvode) {
  core::RandomGenerator draw(TestSeed());
  const OperatorParameters p = SampleOperatorParameters(BuiltinProfile("novice"), draw);
  const double h = 0.01;
  OperatorDynamics exact(p, h), cvode(p, h, DefaultOperatorOde());
  core::RandomGenerator rng(TestSeed() + 1);
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    if (k % 25 == 0) {
      for (int a = 0; a < 3; ++a) u[a] = core::Uniform(rng, -0.6, 0.6);
    }
    std::array<double, 6> w{};
    for (double& x : w) x = core::Normal(rng, 0.0, 1.0);
    ASSERT_TRUE(exact.Advance(u, w).ok);
    ASSERT_TRUE(cvode.Advance(u, w).ok);
    for (int j = 0; j < 6; ++j) {
      worst = std::max(worst, std::abs(exact.Deflection()[j] - cvode.Deflection()[j]));
    }
  }
  std::printf("exact vs CVODE over 10 s: %.3g of full travel\n", worst);
  EXPECT_LT(worst, 2e-4);
  EXPECT_NEAR(exact.time(), cvode.time(), 1e-9);
}

TEST(OperatorDynamicsTest, RejectsAnUnknownNonlinearSolver) {
  OdeSolverConfig c = DefaultOperatorOde();
  c.nonlinear_solver = "anderson";
  try {
    OperatorDynamics d(OperatorParameters{}, 0.01, c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "ode.nonlinear_solver: expected one of [newton, fixed_point]; got 'anderson'");
  }
}

TEST(OperatorDynamicsTest, TremorHasAboutTheRequestedAmplitude) {
  OperatorParameters p;
  p.tremor_amplitude = 0.01;
  const double h = 0.01;
  OperatorDynamics dynamics(p, h, DefaultOperatorOde());
  core::RandomGenerator rng(TestSeed());
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    std::array<double, 6> w{};
    for (double& x : w) x = core::Normal(rng, 0.0, 1.0);
    ASSERT_TRUE(dynamics.Advance(Eigen::Vector3d::Zero(), w).ok);
    if (k >= 500) {
      sum2 += dynamics.Deflection()[1] * dynamics.Deflection()[1];
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  EXPECT_GT(rms, 0.5 * p.tremor_amplitude);
  EXPECT_LT(rms, 2.0 * p.tremor_amplitude);
}

}  // namespace
}  // namespace rpd::demo
