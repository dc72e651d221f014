// Full YAML round trips of the demonstrator configs: every field set to a non-default value.

#include <gtest/gtest.h>

#include "framework/core/distribution.h"
#include "framework/demo/demonstrator.h"
#include "framework/demo/ode_solver.h"
#include "framework/demo/operator_profile.h"
#include "framework/demo/teach_bowl.h"
#include "tests/core/config_round_trip.h"

namespace rpd::demo {
namespace {

using core::Distribution;

TeachBowlConfig NonDefaultBowl() {
  TeachBowlConfig b;
  b.full_scale_counts = 2048.0;
  b.deadband_counts = 12.5;
  b.max_linear_speed = 0.2 / 3.0;
  b.exponent = 2.25;
  return b;
}

OdeSolverConfig NonDefaultOde() {
  OdeSolverConfig o;
  o.method = "adams";
  o.linear_solver = "klu";
  o.nonlinear_solver = "fixed_point";
  o.relative_tolerance = 3e-7;
  o.absolute_tolerance = 1e-11;
  o.max_steps = 777;
  o.max_step = 0.004;
  return o;
}

TEST(DemoConfigRoundTripTest, TeachBowlConfig) {
  const TeachBowlConfig b = NonDefaultBowl();
  const TeachBowlConfig back = core::LoadYamlString<TeachBowlConfig>(test::ExpectFullRoundTrip(b));
  EXPECT_EQ(back.full_scale_counts, b.full_scale_counts);
  EXPECT_EQ(back.deadband_counts, b.deadband_counts);
  EXPECT_EQ(back.max_linear_speed, b.max_linear_speed);
  EXPECT_EQ(back.exponent, b.exponent);
}

TEST(DemoConfigRoundTripTest, OdeSolverConfig) {
  const OdeSolverConfig o = NonDefaultOde();
  const OdeSolverConfig back = core::LoadYamlString<OdeSolverConfig>(test::ExpectFullRoundTrip(o));
  EXPECT_EQ(back.method, o.method);
  EXPECT_EQ(back.linear_solver, o.linear_solver);
  EXPECT_EQ(back.nonlinear_solver, o.nonlinear_solver);
  EXPECT_EQ(back.relative_tolerance, o.relative_tolerance);
  EXPECT_EQ(back.absolute_tolerance, o.absolute_tolerance);
  EXPECT_EQ(back.max_steps, o.max_steps);
  EXPECT_EQ(back.max_step, o.max_step);
}

TEST(DemoConfigRoundTripTest, DemonstratorConfigWithItsNestedConfigs) {
  DemonstratorConfig c;
  c.setpoint_rate_hz = 250.0;
  c.sample_rate_hz = 12.5;
  c.teach_bowl = NonDefaultBowl();
  // against DemonstratorConfig's own defaults (DefaultOperatorOde), every ODE field differs too
  c.ode = NonDefaultOde();
  c.ode.method = "bdf";
  c.ode.nonlinear_solver = "newton";
  robot::SimulationConfig& s = c.simulation;
  s.integrator = "RungeKuttaFeldberg";
  s.accuracy = 2e-4;
  s.fixed_step = 0.0005;
  s.setpoint_rate_hz = 250.0;
  s.gravity = 9.80665;
  s.servo = false;
  s.servo_type = "pd_gravity";
  s.servo_bandwidth_hz = 6.5;
  s.effort_limits = true;
  s.servo_damping_ratio = 0.8;
  s.joint_stops = false;
  s.stop_frequency_hz = 40.0;
  s.stop_damping_ratio = 0.35;
  s.joint_damping = false;
  s.dls_damping = 0.015;
  s.cartesian_gain = 7.5;
  s.settle_time = 0.25;
  s.settle_tolerance = 5e-5;
  s.move_time_factor = 2.5;
  s.move_time_margin = 0.75;
  s.max_slowdowns = 5;
  s.time_budget = 900.0;
  s.max_steps_per_second = 2.5e4;
  c.ik_seed = {0.1, -0.2, 1.0 / 7.0, 0.0, 1.5, -3.0};
  c.grasp_height_fraction = 0.4;
  c.travel_clearance = 0.025;
  c.minimum_lift = 0.03;
  c.path_corridor = 0.035;
  c.release_gap = 0.0015;
  c.object_mass = 0.075;
  c.phase_timeout = 45.0;
  c.operator_solver = "cvode";
  c.manipulation_time_budget = 120.0;
  c.max_alignments = 3;
  c.still_speed = 0.003;
  c.nudge_speed = 0.005;
  c.jaw_alignment = 0.0004;
  c.workspace_margin = 0.015;
  c.record_state = false;
  const DemonstratorConfig back =
      core::LoadYamlString<DemonstratorConfig>(test::ExpectFullRoundTrip(c));
  EXPECT_EQ(back.teach_bowl.deadband_counts, c.teach_bowl.deadband_counts);
  EXPECT_EQ(back.ode.linear_solver, "klu");
  EXPECT_EQ(back.ode.max_step, c.ode.max_step);
  EXPECT_EQ(back.simulation.integrator, s.integrator);
  EXPECT_EQ(back.simulation.servo, false);
  EXPECT_EQ(back.simulation.settle_tolerance, s.settle_tolerance);
  EXPECT_EQ(back.ik_seed, c.ik_seed);
  EXPECT_EQ(back.workspace_margin, c.workspace_margin);
  EXPECT_EQ(back.record_state, c.record_state);
  EXPECT_EQ(back.simulation.time_budget, s.time_budget);
  EXPECT_EQ(back.max_alignments, c.max_alignments);
}

TEST(DemoConfigRoundTripTest, OperatorProfileWithEveryDistributionKind) {
  OperatorProfile p;
  p.name = "careful: novice";  // needs quoting
  p.reaction_time = Distribution::TruncatedGaussian(0.45, 0.1, 0.2, 1.5);
  p.perception_delay = Distribution::Uniform(0.05, 0.15);
  p.prediction = Distribution::Constant(0.3);
  p.position_gain = Distribution::TruncatedGaussian(2.5, 0.5, 1.0, 5.0);
  p.preferred_speed = Distribution::Uniform(0.02, 0.07);
  p.vertical_speed_factor = Distribution::Constant(0.45);
  p.neuromuscular_frequency = Distribution::Uniform(1.5, 3.5);
  p.neuromuscular_damping = Distribution::TruncatedGaussian(0.9, 0.1, 0.5, 1.5);
  p.tremor_amplitude = Distribution::Constant(0.0125);
  p.tremor_frequency = Distribution::Uniform(7.0, 11.0);
  p.arrival_tolerance = Distribution::TruncatedGaussian(0.002, 0.0005, 0.001, 0.004);
  p.aim_error = Distribution::Constant(1.0 / 1024.0);
  p.gain_mismatch = Distribution::Uniform(0.85, 1.15);
  p.pause_probability = Distribution::Constant(0.15);
  p.pause_duration = Distribution::TruncatedGaussian(1.2, 0.4, 0.0, 3.0);
  p.hesitation_rate = Distribution::Uniform(0.01, 0.05);
  p.hesitation_duration = Distribution::Constant(0.35);
  p.one_axis_probability = Distribution::Uniform(0.1, 0.3);
  p.approach_height = Distribution::TruncatedGaussian(0.045, 0.01, 0.02, 0.08);
  p.crosstalk = Distribution::Uniform(-0.03, 0.04);
  const OperatorProfile back = core::LoadYamlString<OperatorProfile>(test::ExpectFullRoundTrip(p));
  EXPECT_EQ(back.name, p.name);
  EXPECT_EQ(back.reaction_time, p.reaction_time);
  EXPECT_EQ(back.perception_delay, p.perception_delay);
  EXPECT_EQ(back.prediction, p.prediction);
  EXPECT_EQ(back.aim_error, p.aim_error);
  EXPECT_EQ(back.crosstalk, p.crosstalk);
}

}  // namespace
}  // namespace rpd::demo
