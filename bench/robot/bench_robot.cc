// Benchmarks of rpd::robot (single thread):
//  - FK, Jacobian, closed-form IK, numeric IK: ns per call (PUMA 260; numeric IK also on arm4);
//  - the free arm (servo off, gravity and stops on) and resolved-rate teleoperation of the PUMA
//    (a 0.1 m/s circle commanded every 10 ms for 2 s) at 100 Hz and 1 kHz set-point rates with
//    each integrator: counter sim_x = simulated seconds per wall-clock second (single thread;
//    UseRealTime, so Google Benchmark's Time column is wall time too), sim_x_cpu = the same per
//    second of thread CPU time (what an idle core would give on this shared machine), err_mm =
//    largest tool-point distance from a reference run (RungeKuttaMerson, accuracy 1e-9, same rate),
//    track_mm = largest distance from the commanded pose.
// Run with --benchmark_repetitions=3 --benchmark_report_aggregates_only=true for medians.
#include <time.h>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"

namespace rpd::robot {
namespace {

const RobotModel& Puma() {
  static const RobotModel m = LoadRobotModel(RPD_SOURCE_DIR "/robots/puma260/puma260.urdf");
  return m;
}
const RobotModel& Arm4() {
  static const RobotModel m = LoadRobotModel(RPD_SOURCE_DIR "/tests/data/robot/arm4.urdf");
  return m;
}

// thread CPU time, s
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// wall-clock time, s (the issue asks for simulated seconds per wall-clock second)
double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Eigen::VectorXd Q0() {
  Eigen::VectorXd q(6);
  q << 0.8, 0.5, -1.8, 0.1, 1.3, 0.2;
  return q;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Eigen::VectorXd q = Q0();
  for (auto _ : state) benchmark::DoNotOptimize(Puma().chain.CalcToolPose(q));
}
BENCHMARK(BM_ForwardKinematics);

void BM_Jacobian(benchmark::State& state) {
  const Eigen::VectorXd q = Q0();
  Eigen::Isometry3d X;
  Eigen::MatrixXd J;
  for (auto _ : state) {
    Puma().chain.CalcToolPoseAndJacobian(q, &X, &J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Jacobian);

void BM_ClosedFormIk(benchmark::State& state) {
  const Eigen::Isometry3d X = Puma().chain.CalcToolPose(Q0());
  const Eigen::VectorXd seed = Q0() + Eigen::VectorXd::Constant(6, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(SolveClosedFormIk(Puma().chain, X, seed));
}
BENCHMARK(BM_ClosedFormIk);

void BM_ClosedFormIkAllBranches(benchmark::State& state) {
  const Eigen::Isometry3d X = Puma().chain.CalcToolPose(Q0());
  for (auto _ : state) benchmark::DoNotOptimize(SolveClosedFormIkAll(Puma().chain, X, Q0()));
}
BENCHMARK(BM_ClosedFormIkAllBranches);

// seeded 0.05 rad away per joint (what a path-following step sees), full pose
void BM_NumericIk(benchmark::State& state) {
  const Eigen::Isometry3d X = Puma().chain.CalcToolPose(Q0());
  const Eigen::VectorXd seed = Q0() + Eigen::VectorXd::Constant(6, 0.05);
  for (auto _ : state) {
    const IkResult r = SolveNumericIk(Puma().chain, X, seed);
    if (!r.ok()) state.SkipWithError(r.reason.c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_NumericIk);

void BM_NumericIkArm4Position(benchmark::State& state) {
  const Eigen::Vector4d q(0.3, 0.05, 0.4, -0.3);
  const Eigen::Isometry3d X = Arm4().chain.CalcToolPose(q);
  IkOptions options;
  options.task = IkTask::kPosition;
  const Eigen::VectorXd seed = q + Eigen::Vector4d::Constant(0.05);
  for (auto _ : state) benchmark::DoNotOptimize(SolveNumericIk(Arm4().chain, X, seed, options));
}
BENCHMARK(BM_NumericIkArm4Position);

// ----- simulation -------------------------------------------------------------------------------

struct Variant {
  std::string name;
  std::string integrator;
  double accuracy = 1e-3;
  bool fixed_at_setpoint_period = false;  // fixed step = 1 / setpoint rate
  double fixed_step = 0.0;
};

const std::vector<Variant>& Variants() {
  static const std::vector<Variant> v = {
      {"ExponentialEuler_tick", "ExponentialEuler", 1e-3, false, 0.0},
      {"ExponentialEuler_fixed1ms", "ExponentialEuler", 1e-3, false, 1e-3},
      {"RKMerson_acc1e-3", "RungeKuttaMerson", 1e-3, false, 0.0},
      {"RKMerson_fixed_tick", "RungeKuttaMerson", 1e-3, true, 0.0},
      {"RK3_fixed_tick", "RungeKutta3", 1e-3, true, 0.0},
      {"RKFeldberg_acc1e-3", "RungeKuttaFeldberg", 1e-3, false, 0.0},
      {"SemiExplicitEuler_fixed1ms", "SemiExplicitEuler", 1e-3, false, 1e-3},
      {"SemiExplicitEuler2_acc1e-3", "SemiExplicitEuler2", 1e-3, false, 0.0},
      {"SemiExplicitEuler_fixed_tick", "SemiExplicitEuler", 1e-3, true, 0.0},
      {"SemiExplicitEuler2_acc1e-2", "SemiExplicitEuler2", 1e-2, false, 0.0},
      {"Verlet_acc1e-3", "Verlet", 1e-3, false, 0.0},
  };
  return v;
}

// fixed-step variants step at the set-point period in teleoperation; the free arm, which hits its
// stiff stops (50 Hz), steps at 2 ms at most
SimulationConfig MakeConfig(const Variant& v, double rate_hz, bool free_arm = false) {
  SimulationConfig c;
  c.integrator = v.integrator;
  c.accuracy = v.accuracy;
  c.fixed_step = v.fixed_at_setpoint_period ? 1.0 / rate_hz : v.fixed_step;
  if (free_arm && c.fixed_step > 0.0) c.fixed_step = std::min(c.fixed_step, 2e-3);
  c.setpoint_rate_hz = rate_hz;
  return c;
}

constexpr double kTeleopSeconds = 2.0;
constexpr double kPeriod = 0.01;

Eigen::Isometry3d StartPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.20, 0.20, 0.45);
  return X;
}

Eigen::VectorXd StartConfiguration() {
  const IkResult r = SolveIk(Puma(), StartPose(), Q0());
  return r.q;
}

// the teleoperation run: a 0.1 m/s circle of radius 4 cm with a slow yaw; tool points every period
std::vector<Eigen::Vector3d> RunTeleop(const SimulationConfig& config, double* track_error) {
  auto robot = SimulatedRobot::Create(Puma(), config, StartConfiguration());
  std::vector<Eigen::Vector3d> points;
  const int periods = static_cast<int>(std::lround(kTeleopSeconds / kPeriod));
  double worst = 0.0;
  for (int k = 0; k < periods; ++k) {
    const double t = k * kPeriod;
    const double w = 0.1 / 0.04;
    Eigen::Matrix<double, 6, 1> V;
    V << 0, 0, 0.2 * std::sin(t), -0.1 * std::sin(w * t), 0.1 * std::cos(w * t), 0.0;
    const TeleopReport rep = robot->StepTeleop(V, kPeriod);
    worst = std::max(worst, rep.position_error);
    points.push_back(robot->ToolPose().translation());
  }
  if (track_error) *track_error = worst;
  return points;
}

const std::vector<Eigen::Vector3d>& Reference(double rate_hz) {
  static std::map<double, std::vector<Eigen::Vector3d>> cache;
  auto it = cache.find(rate_hz);
  if (it == cache.end()) {
    SimulationConfig c;
    c.integrator = "RungeKuttaMerson";
    c.accuracy = 1e-9;
    c.setpoint_rate_hz = rate_hz;
    it = cache.emplace(rate_hz, RunTeleop(c, nullptr)).first;
  }
  return it->second;
}

void BM_Teleop(benchmark::State& state, Variant v, double rate_hz) {
  const SimulationConfig config = MakeConfig(v, rate_hz);
  const auto& reference = Reference(rate_hz);
  double wall = 0.0, cpu = 0.0, err = 0.0, track = 0.0;
  int runs = 0;
  for (auto _ : state) {
    const double t0 = WallSeconds(), c0 = CpuSeconds();
    const auto points = RunTeleop(config, &track);
    wall += WallSeconds() - t0;
    cpu += CpuSeconds() - c0;
    ++runs;
    err = 0.0;
    for (size_t k = 0; k < points.size(); ++k)
      err = std::max(err, (points[k] - reference[k]).norm());
  }
  state.counters["sim_x"] = kTeleopSeconds * runs / wall;
  state.counters["sim_x_cpu"] = kTeleopSeconds * runs / cpu;
  state.counters["err_mm"] = err * 1e3;
  state.counters["track_mm"] = track * 1e3;
}

// the free arm: servo off, gravity, stops and damping on, released from rest for 1 s
void BM_FreeArm(benchmark::State& state, Variant v) {
  SimulationConfig config = MakeConfig(v, 100.0, true);
  config.servo = false;
  double wall = 0.0, cpu = 0.0;
  int runs = 0;
  for (auto _ : state) {
    auto robot = SimulatedRobot::Create(Puma(), config, StartConfiguration());
    const double t0 = WallSeconds(), c0 = CpuSeconds();
    const MotionResult r = robot->Advance(1.0);
    wall += WallSeconds() - t0;
    cpu += CpuSeconds() - c0;
    ++runs;
    if (!r.ok()) state.SkipWithError(r.reason.c_str());
  }
  state.counters["sim_x"] = 1.0 * runs / wall;
  state.counters["sim_x_cpu"] = 1.0 * runs / cpu;
}

const bool kRegistered = [] {
  for (const Variant& v : Variants()) {
    benchmark::RegisterBenchmark(("BM_FreeArm/" + v.name).c_str(), BM_FreeArm, v)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    for (double rate : {100.0, 1000.0}) {
      benchmark::RegisterBenchmark(
          ("BM_Teleop/" + std::to_string(static_cast<int>(rate)) + "Hz/" + v.name).c_str(),
          BM_Teleop, v, rate)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Iterations(1);
    }
  }
  return true;
}();

}  // namespace
}  // namespace rpd::robot
