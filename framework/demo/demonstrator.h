#pragma once

// The demonstrator: a simulated person demonstrates a scenario's script with the teach bowl while
// the Simbody PUMA follows (DESIGN.md section 7, issue 5).
//
// Co-simulation, every set-point period h (10 ms by default), at t_k = k h:
//   1. read the bowl: the deflection of the operator ODE (operator_model.h) at t_k, quantized to
//      device counts (teach_bowl.h); record a trace sample if one is due (10 Hz by default);
//   2. the operator decides (phase logic below) the intended deflection u for [t_k, t_k + h] from
//      what it sees: the tool position delayed by tau, extrapolated by kappa tau v;
//   3. the robot is commanded by resolved-rate control with the twist the counts give and Simbody
//      is stepped over the period (robot::SimulatedRobot::StepTeleop);
//   4. CVODE advances the operator ODE over the period.
//
// Phases follow the seed's BO graph, per manipulation of the script (group g, 0-based):
//   transfer (to above the object) -> approach (down) -> grip -> depart (up to travel height)
//   -> transfer (to above the target) -> approach (down to just above the rest height) -> ungrip
//   -> depart (up)
// all translational, the tool pointing down. A motion phase starts with a reaction time (plus,
// sometimes, a pause: the seed's "zero movements"), then the operator drives the tool toward the
// phase's aim point: desired speed min(v_phase, K |e|) (at least a nudge beyond the deadband) along
// the perceived error e = aim - (p(t - tau) + kappa tau v(t - tau)); in a one-axis-at-a-time
// transfer only the axis with the largest error moves until it is within tolerance, then the next;
// random hesitations stop the hand for a while. The phase ends when the perceived position lies
// within the arrival tolerance of the aim and has come to rest. Grip and ungrip phases press or
// release the gripper button after the reaction time and end when the operator sees the jaws stop.
//
// Labels: each sample carries the BO of the phase being performed; the reaction time and pauses at
// the start of a phase belong to the BO before it (a standstill is part of what it follows), the
// start of the first transfer to the first transfer. `group` is the manipulation's index.
//
// Determinism: the demonstration depends only on (scenario, robot, profile, seed, config): the
// operator's parameters, decisions and tremor come from three streams derived from the seed
// ("demo", "parameters" | "behaviour" | "tremor"), and Simbody and CVODE are deterministic.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/yaml_archive.h"
#include "framework/demo/ode_solver.h"
#include "framework/demo/operator_profile.h"
#include "framework/demo/teach_bowl.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"
#include "framework/trace/trace.h"
#include "framework/world/scenario.h"
#include "framework/world/world.h"

namespace rpd::demo {

/// The ODE settings of the operator model: Adams (the model is not stiff), tolerances well below
/// one device count.
OdeSolverConfig DefaultOperatorOde();

/// The Simbody settings of demonstrations: robot::SimulationConfig's defaults (ExponentialEuler at
/// the set-point period; see framework/robot/README.md for the accuracy it keeps).
robot::SimulationConfig DefaultDemonstrationSimulation();

struct DemonstratorConfig {
  double setpoint_rate_hz = 100.0;  ///< Hz: operator/robot co-simulation rate (1 / h)
  double sample_rate_hz = 10.0;     ///< Hz: trace recording rate (<= setpoint_rate_hz)
  TeachBowlConfig teach_bowl;
  /// how the operator ODE advances over a period: "exact" (its exact solution: the ODE is linear
  /// and its inputs are held over the period) or "cvode" (CVODE with `ode`); see operator_model.h
  std::string operator_solver = "exact";
  OdeSolverConfig ode = DefaultOperatorOde();  ///< operator_solver: cvode
  /// Simbody settings; its setpoint_rate_hz is replaced by this config's.
  robot::SimulationConfig simulation = DefaultDemonstrationSimulation();
  /// Joint configuration that picks the start configuration among the IK solutions (radians;
  /// empty: the mid-range-clamped zero configuration).
  std::vector<double> ik_seed;
  double grasp_height_fraction = 0.5;  ///< TCP height above an object's base at a grasp / height
  double travel_clearance = 0.02;      ///< m: carried object's base above the tops on its way
  double minimum_lift = 0.02;          ///< m: the shortest depart after a grip
  double path_corridor = 0.03;         ///< m: objects this close to the path count for clearance
  double release_gap = 0.001;          ///< m: release at least this far above the rest height
  double object_mass = 0.05;           ///< kg, every object
  double phase_timeout = 60.0;         ///< s: a phase taking longer fails the demonstration
  /// s of simulated time per manipulation of the script: the demonstration in all may take the
  /// script's length times this (the robot's simulation.time_budget is cut to it as well)
  double manipulation_time_budget = 150.0;
  /// times the operator may centre the jaws on a part again before a grip (a grip whose jaws
  /// keep drifting off centre fails the demonstration)
  int max_alignments = 5;
  double still_speed = 0.004;  ///< m/s: the operator deems the tool at rest below this
  double nudge_speed = 0.004;  ///< m/s: smallest speed the operator commands to correct
  /// m: before a grip the operator centres the jaws on the object along their closing axis to
  /// within this (the simulated gripper does not push an off-centre part to the middle: README)
  double jaw_alignment = 0.0003;
  /// m: travel heights stay this far below the highest TCP the arm reaches with the tool down
  double workspace_margin = 0.01;
  /// record the state columns: the robot's joint positions and every movable object's pose per
  /// sample (trace.h; what `rpd export --format robomimic` needs)
  bool record_state = true;

  template <class Archive>
  void Serialize(Archive* a);
};

/// The outcome of one demonstration (an expected failure is a value with a reason).
struct Demonstration {
  bool ok = false;
  std::string reason;  ///< why it failed (empty when ok)
  trace::Trace trace;  ///< full form, labelled; metadata filled
  OperatorParameters operator_parameters;
  /// Each movable object's pose at the end as simulated (reference point = base centre, metres).
  std::map<std::string, world::Pose> final_object_poses;
  double simulated_time = 0.0;  ///< s
  long long robot_steps = 0;    ///< Simbody integrator steps
  OdeStatistics ode;            ///< CVODE statistics summed over the periods
};

/// Runs one demonstration of `scenario`'s script with an operator drawn from `profile`.
/// `scenario_label` goes into the sidecar (default: the scenario's name). Throws ConfigError for
/// an invalid config (sample rate above the set-point rate, ...) and DataError for a script that
/// names unknown objects; a demonstration that cannot be completed (unreachable start, a phase
/// that times out, a grip that catches nothing, a simulation failure) returns ok = false.
Demonstration GenerateDemonstration(const world::Scenario& scenario, const robot::RobotModel& robot,
                                    const OperatorProfile& profile, std::uint64_t seed,
                                    const DemonstratorConfig& config = {});

/// The world at the end of a demonstration from the simulated geometry: the scenario's initial
/// world with every movable object at its simulated final pose; objects that were moved are then
/// let fall onto their support (world::DropObject: Simbody does not simulate contact, so a part
/// released 1-3 mm above its support would otherwise float). `drop_heights` (optional) receives
/// how far each moved object fell (metres).
world::World FinalWorld(const world::Scenario& scenario, const Demonstration& demonstration,
                        std::map<std::string, double>* drop_heights = nullptr);

/// Compares `final_world` with what the script says: the world that results from applying the
/// script to the initial world on the world model (world::PickAndPlace). For every object the
/// script moves, its `in` relations (compartments) and `on` relations (any object) must be the
/// same, and its position must lie within `position_tolerance` (metres, horizontally) of the
/// scripted one. Returns one line per mismatch (empty: consistent).
std::vector<std::string> CheckScriptOutcome(const world::Scenario& scenario,
                                            const world::World& final_world,
                                            double position_tolerance = 0.008);

/// The seed of trace `index` of a batch generated with `batch_seed`:
/// DeriveSeed(batch_seed, "demo/<index>", "seed").
std::uint64_t DemonstrationSeed(std::uint64_t batch_seed, int index);

/// Library versions recorded in trace sidecars: core provenance (rpd, git, build, compiler,
/// Eigen, ...), Simbody/urdfdom/NLopt and SUNDIALS.
std::map<std::string, std::string> DemonstrationVersions();

template <class Archive>
void DemonstratorConfig::Serialize(Archive* a) {
  using core::Doc;
  using core::Range;
  a->Visit("setpoint_rate_hz", &setpoint_rate_hz, Range{1.0, 10000.0},
           Doc{"operator/robot co-simulation rate"});
  a->Visit("sample_rate_hz", &sample_rate_hz, Range{0.1, 10000.0}, Doc{"trace recording rate"});
  a->Visit("teach_bowl", &teach_bowl);
  a->Visit("operator_solver", &operator_solver, core::OneOf{{"exact", "cvode"}},
           Doc{"operator ODE: exact solution per period, or CVODE (ode)"});
  a->Visit("ode", &ode);
  a->Visit("simulation", &simulation);
  a->Visit("ik_seed", &ik_seed, Doc{"radians; empty: clamped zero configuration"});
  a->Visit("grasp_height_fraction", &grasp_height_fraction, Range{0.05, 0.95});
  a->Visit("travel_clearance", &travel_clearance, Range{0.0, 0.3}, Doc{"m"});
  a->Visit("minimum_lift", &minimum_lift, Range{0.0, 0.2}, Doc{"m, shortest depart after a grip"});
  a->Visit("path_corridor", &path_corridor, Range{0.0, 0.3}, Doc{"m"});
  a->Visit("release_gap", &release_gap, Range{0.0, 0.02}, Doc{"m"});
  a->Visit("object_mass", &object_mass, Range{1e-4, 10.0}, Doc{"kg"});
  a->Visit("phase_timeout", &phase_timeout, Range{1.0, 3600.0}, Doc{"s"});
  a->Visit("manipulation_time_budget", &manipulation_time_budget, Range{1.0, 1e6},
           Doc{"s of simulated time per manipulation of the script, in all"});
  a->Visit("max_alignments", &max_alignments, Range{0, 1000},
           Doc{"re-centrings of the jaws before one grip"});
  a->Visit("still_speed", &still_speed, Range{1e-5, 0.1}, Doc{"m/s"});
  a->Visit("nudge_speed", &nudge_speed, Range{1e-5, 0.1}, Doc{"m/s"});
  a->Visit("jaw_alignment", &jaw_alignment, Range{1e-5, 0.05}, Doc{"m"});
  a->Visit("workspace_margin", &workspace_margin, Range{0.0, 0.2}, Doc{"m"});
  a->Visit("record_state", &record_state,
           Doc{"write joint positions and object poses as trace state columns"});
  if (a->reading() && sample_rate_hz > setpoint_rate_hz) {
    a->Fail("sample_rate_hz", fmt::format("expected at most setpoint_rate_hz ({}); got {}",
                                          setpoint_rate_hz, sample_rate_hz));
  }
}

}  // namespace rpd::demo
