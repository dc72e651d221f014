// One paper_case demonstration per iteration with the novice profile (a new seed each time, so
// the operator differs as between people). Counters: demonstrations per second, simulated seconds
// per wall second (sim_to_wall), Simbody steps and CVODE steps per demonstration. Single thread.
// Floor (issue 5): one demonstration in <= 1 s wall on one core.

#include <benchmark/benchmark.h>

#include "framework/demo/demonstrator.h"

namespace {

using namespace rpd;

// The demonstrator's settings before issue 17 (Simbody's SemiExplicitEuler2 at accuracy 1e-2,
// CVODE for the operator ODE), for the side-by-side comparison of bench/demo/compare_speed.sh.
demo::DemonstratorConfig Before() {
  demo::DemonstratorConfig c;
  c.simulation.integrator = "SemiExplicitEuler2";
  c.simulation.accuracy = 1e-2;
  c.operator_solver = "cvode";
  return c;
}
// Only the operator ODE of before (CVODE), with today's robot: what CVODE costs.
demo::DemonstratorConfig CvodeOnly() {
  demo::DemonstratorConfig c;
  c.operator_solver = "cvode";
  return c;
}

void BM_PaperCaseDemonstration(benchmark::State& state, const char* profile_name,
                               demo::DemonstratorConfig config) {
  const world::Scenario scenario =
      world::LoadScenario(RPD_SOURCE_DIR "/datasets/scenarios/paper_case.yaml");
  const robot::RobotModel robot =
      robot::LoadRobotModel(RPD_SOURCE_DIR "/robots/puma260/puma260.urdf");
  const demo::OperatorProfile profile = demo::BuiltinProfile(profile_name);
  std::uint64_t index = 0;
  double simulated = 0.0, steps = 0.0, ode_steps = 0.0, failures = 0.0;
  for (auto _ : state) {
    const demo::Demonstration d = demo::GenerateDemonstration(
        scenario, robot, profile, demo::DemonstrationSeed(2026, static_cast<int>(index++)), config);
    benchmark::DoNotOptimize(d.trace.samples.data());
    simulated += d.simulated_time;
    steps += static_cast<double>(d.robot_steps);
    ode_steps += static_cast<double>(d.ode.steps);
    failures += d.ok ? 0.0 : 1.0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["demos_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["sim_to_wall"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_demo"] = simulated / n;
  state.counters["simbody_steps"] = steps / n;
  state.counters["cvode_steps"] = ode_steps / n;
  state.counters["failed"] = failures;
}
BENCHMARK_CAPTURE(BM_PaperCaseDemonstration, novice, "novice", demo::DemonstratorConfig{})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3)
    ->ReportAggregatesOnly(false);
BENCHMARK_CAPTURE(BM_PaperCaseDemonstration, expert, "expert", demo::DemonstratorConfig{})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3);
BENCHMARK_CAPTURE(BM_PaperCaseDemonstration, novice_before, "novice", Before())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3);
BENCHMARK_CAPTURE(BM_PaperCaseDemonstration, novice_cvode, "novice", CvodeOnly())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3);

}  // namespace
