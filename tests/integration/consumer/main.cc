// A program outside rpd built against an installed rpd (find_package(rpd), rpd::framework): it
// calls into rpd::core, the Simbody-linked rpd::robot, the shared rpd::demo_ode (SUNDIALS CVODE)
// and rpd::demo, so the installed tree is shown to link and run for each of them.
// Usage: consumer URDF

#include <cmath>
#include <cstdio>
#include <exception>

#include "framework/core/provenance.h"
#include "framework/core/random.h"
#include "framework/demo/demonstrator.h"
#include "framework/demo/ode_solver.h"
#include "framework/demo/teach_bowl.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"

namespace {

int Run(const char* urdf) {
  // core
  auto rng = rpd::core::DeriveStream(42, "trial/3", "demo");
  std::printf("rpd %s first %llx\n", rpd::core::FrameworkVersion().c_str(),
              static_cast<unsigned long long>(rng()));

  // robot: URDF, forward kinematics, and a short Simbody simulation holding the arm
  const rpd::robot::RobotModel model = rpd::robot::LoadRobotModel(urdf);
  const Eigen::Vector3d p0 =
      model.chain.CalcToolPose(Eigen::VectorXd::Zero(model.chain.num_joints())).translation();
  std::printf("robot %s joints %d tool at zero (%.4f, %.4f, %.4f)\n", model.name.c_str(),
              model.chain.num_joints(), p0.x(), p0.y(), p0.z());
  auto robot = rpd::robot::SimulatedRobot::Create(model);
  const Eigen::Vector3d before = robot->ToolPose().translation();
  const rpd::robot::MotionResult held = robot->Advance(0.05);
  const double drift = (robot->ToolPose().translation() - before).norm();
  std::printf("simulated %.3f s, %lld steps, ok %d, drift %.2e m\n", robot->time(),
              robot->num_steps(), held.ok() ? 1 : 0, drift);
  if (!held.ok() || robot->num_steps() <= 0 || !(drift < 1e-3)) return 1;

  // demo_ode: CVODE on y' = -y from y(0) = 1 to t = 1
  rpd::demo::OdeSolver ode(
      1, [](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) { ydot = -y; });
  ode.Reset(0.0, Eigen::VectorXd::Ones(1));
  Eigen::VectorXd y;
  const rpd::demo::OdeStatus status = ode.AdvanceTo(1.0, &y);
  const double error = std::abs(y[0] - std::exp(-1.0));
  std::printf("cvode %s: y(1) error %.1e\n", rpd::demo::SundialsVersion().c_str(), error);
  if (!status.ok || !(error < 1e-4)) return 1;

  // demo: the teach bowl's response and the versions recorded in trace sidecars
  const rpd::demo::TeachBowlConfig bowl;
  const Eigen::Vector3d v = rpd::demo::CommandedVelocity(bowl, {500, 0, -500, 0, 0, 0});
  const auto versions = rpd::demo::DemonstrationVersions();
  std::printf("teach bowl full deflection %.3f m/s; sidecar versions %zu (sundials %s)\n", v.x(),
              versions.size(), versions.count("sundials") ? versions.at("sundials").c_str() : "-");
  return versions.count("sundials") && std::abs(v.x() - bowl.max_linear_speed) < 1e-12 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer URDF\n");
    return 2;
  }
  try {
    return Run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 3;
  }
}
