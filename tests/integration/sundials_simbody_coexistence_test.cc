// Regression test for the symbol clash of ../shared/notes/dependencies.md: libSimTKmath.so bundles
// an old SUNDIALS and exports its C symbols. SUNDIALS 6.4 is linked statically with
// --exclude-libs,ALL into rpd::demo_ode (a shared library) so that a CVODE solve with the KLU
// linear solver and a Simbody CPodes integration work in the same process, in either order.

#include <cmath>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "framework/demo/ode_solver.h"

namespace {

// y' = A y with A = [[-1, 0, 0], [1, -100, 0], [0, 100, -0.5]] (stiff, lower triangular):
// the Jacobian goes to KLU as a CSC matrix.
Eigen::Matrix3d SystemMatrix() {
  Eigen::Matrix3d a;
  a << -1, 0, 0, 1, -100, 0, 0, 100, -0.5;
  return a;
}

// the exact solution for y(0) = (1, 0, 0), by the triangular structure
double Exact(int i, double t) {
  const double y0 = std::exp(-t);
  const double y1 = (std::exp(-t) - std::exp(-100.0 * t)) / 99.0;
  if (i == 0) return y0;
  if (i == 1) return y1;
  // y2' = 100 y1 - 0.5 y2
  const double a = 100.0 / 99.0;
  return a * ((std::exp(-t) - std::exp(-0.5 * t)) / (-0.5) -
              (std::exp(-100.0 * t) - std::exp(-0.5 * t)) / (-99.5));
}

void SolveWithCvodeKlu() {
  const Eigen::Matrix3d a = SystemMatrix();
  const Eigen::SparseMatrix<double> pattern = a.sparseView();
  rpd::demo::OdeSolverConfig config;
  config.linear_solver = "klu";
  config.relative_tolerance = 1e-10;
  config.absolute_tolerance = 1e-12;
  rpd::demo::OdeSolver solver(
      3, [&](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) { ydot = a * y; },
      [&](double, const Eigen::VectorXd&, Eigen::SparseMatrix<double>& jac) { jac = pattern; },
      pattern, config);
  solver.Reset(0.0, Eigen::Vector3d(1, 0, 0));
  Eigen::VectorXd y;
  const auto status = solver.AdvanceTo(2.0, &y);
  ASSERT_TRUE(status.ok) << status.reason;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], Exact(i, 2.0), 1e-8) << i;
  EXPECT_GT(solver.statistics().jacobian_evaluations, 0);

  // and the dense solver
  rpd::demo::OdeSolverConfig dense;
  dense.relative_tolerance = 1e-10;
  dense.absolute_tolerance = 1e-12;
  rpd::demo::OdeSolver dense_solver(
      3, [&](double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) { xdot = a * x; }, dense);
  dense_solver.Reset(0.0, Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(dense_solver.AdvanceTo(2.0, &y).ok);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], Exact(i, 2.0), 1e-8) << i;
}

void IntegratePendulumWithCpodes() {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, -9.81, 0));
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1e-3)));
  SimTK::MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(), body,
                                     SimTK::Transform(SimTK::Vec3(0, 0.5, 0)));
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  pendulum.setOneQ(state, 0, 0.5);
  system.realize(state, SimTK::Stage::Dynamics);
  const double e0 = system.calcEnergy(state);
  SimTK::CPodesIntegrator integrator(system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  integrator.setAccuracy(1e-8);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(1.0);
  const SimTK::State& end = integrator.getState();
  system.realize(end, SimTK::Stage::Dynamics);
  EXPECT_NEAR(end.getTime(), 1.0, 1e-12);
  EXPECT_NEAR(system.calcEnergy(end), e0, 1e-5 * std::abs(e0) + 1e-6);
  EXPECT_NE(pendulum.getOneQ(end, 0), 0.5);  // it moved
}

TEST(SundialsSimbodyCoexistenceTest, CvodeKluThenCpodes) {
  SolveWithCvodeKlu();
  IntegratePendulumWithCpodes();
}

TEST(SundialsSimbodyCoexistenceTest, CpodesThenCvodeKlu) {
  IntegratePendulumWithCpodes();
  SolveWithCvodeKlu();
}

}  // namespace
