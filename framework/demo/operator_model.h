#pragma once

// The operator's hand on the teach bowl, as an ODE: solved exactly over each period (the default)
// or integrated with CVODE (rpd::demo::OdeSolver).
//
// State (18): per translational axis a in {x, y, z} the deflection delta_a and its rate eta_a; per
// bowl axis j in {x, y, z, rx, ry, rz} a tremor oscillator xi_j, chi_j.
//
//   neuromuscular lag (second order, underdamped for zeta_n < 1, so the hand overshoots the
//   deflection it intends and comes back):
//     d(delta_a)/dt = eta_a
//     d(eta_a)/dt   = omega_n^2 (u_a - delta_a) - 2 zeta_n omega_n eta_a
//   physiological tremor (a lightly damped oscillator at f_t driven by white noise, held over each
//   set-point period h; the drive s = A sqrt(4 zeta_t / (omega_t h)) makes the RMS of xi about A):
//     d(xi_j)/dt    = chi_j
//     d(chi_j)/dt   = -omega_t^2 xi_j - 2 zeta_t omega_t chi_j + omega_t^2 s w_j
//
// with omega_n = 2 pi f_n, omega_t = 2 pi f_t, zeta_t = 0.15, u (the intended deflection, from the
// operator's decisions in demonstrator.cc) and w (standard normal draws) held constant over a
// period. The bowl reads
//   translation  delta_a + xi_a
//   tilt         xi_{3+j} + crosstalk * (-delta_y, delta_x, 0)_j   (pushing the knob tilts it)
//
// The system is linear with constant coefficients and its inputs are held over a period, so its
// exact solution over a period is y(t + h) = Phi y(t) + Gamma (u, w): per axis a 2x2 block of the
// matrix exponential (computed once). That is the default (`OperatorDynamics(params, period)`,
// demonstrator option `operator_solver: exact`); it costs ~0.1 us per period against ~20 us for
// CVODE, which restarts at every period's start (the inputs jump there: each period is a smooth
// initial-value problem) and takes ~10 steps per period at the default tolerances
// (`operator_solver: cvode`; both agree within CVODE's tolerance, tests/demo/operator_test.cc).

#include <array>
#include <memory>

#include <Eigen/Core>

#include "framework/demo/ode_solver.h"
#include "framework/demo/operator_profile.h"

namespace rpd::demo {

/// Damping ratio of the tremor oscillator.
inline constexpr double kTremorDamping = 0.15;

class OperatorDynamics {
 public:
  static constexpr int kStateSize = 18;

  /// Solved exactly over each period. Starts at rest (no deflection, no tremor) at time 0.
  /// `period` > 0 is the set-point period in seconds.
  OperatorDynamics(const OperatorParameters& params, double period);
  /// Integrated with CVODE under `ode`. Throws ConfigError for an invalid ODE config.
  OperatorDynamics(const OperatorParameters& params, double period, const OdeSolverConfig& ode);
  ~OperatorDynamics();

  /// The bowl deflection (fractions of full travel) at time(): x, y, z, rx, ry, rz.
  std::array<double, 6> Deflection() const;

  /// Integrates over [time(), time() + period] with the intended translational deflection `u`
  /// and the tremor drive `w` (standard normal values) held. Returns CVODE's status (always ok
  /// when solved exactly).
  OdeStatus Advance(const Eigen::Vector3d& u, const std::array<double, 6>& w);

  double time() const { return t_; }
  const Eigen::VectorXd& state() const { return y_; }
  /// CVODE's statistics of the last period; solved exactly: one step, no evaluations.
  OdeStatistics statistics() const;
  bool exact() const { return solver_ == nullptr; }

 private:
  void Rhs(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const;
  void MakePropagators();

  OperatorParameters params_;
  double period_;
  double omega_n_, omega_t_, tremor_drive_;
  Eigen::Vector3d u_ = Eigen::Vector3d::Zero();
  std::array<double, 6> w_{};
  Eigen::VectorXd y_;
  double t_ = 0.0;
  std::unique_ptr<OdeSolver> solver_;  // null: solved exactly
  // the exact solution over a period of (delta_a, eta_a) under u_a and of (xi_j, chi_j) under
  // w_j: the first two rows of exp([[A, b], [0, 0]] period)
  Eigen::Matrix<double, 2, 3> lag_, tremor_;
};

}  // namespace rpd::demo
