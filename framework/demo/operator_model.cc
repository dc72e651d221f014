#include "framework/demo/operator_model.h"

#include <cmath>
#include <numbers>

#include <unsupported/Eigen/MatrixFunctions>

#include "framework/core/error.h"

namespace rpd::demo {

namespace {

// the first two rows of exp([[0, 1, 0], [-w^2, -2 z w, g], [0, 0, 0]] h): the exact step of
// x'' = -w^2 x - 2 z w x' + g c with c held
Eigen::Matrix<double, 2, 3> Step(double w, double z, double g, double h) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A(0, 1) = 1.0;
  A(1, 0) = -w * w;
  A(1, 1) = -2.0 * z * w;
  A(1, 2) = g;
  const Eigen::Matrix3d E = (A * h).exp();
  return E.topRows<2>();
}

}  // namespace

OperatorDynamics::OperatorDynamics(const OperatorParameters& params, double period)
    : params_(params),
      period_(period),
      omega_n_(2.0 * std::numbers::pi * params.neuromuscular_frequency),
      omega_t_(2.0 * std::numbers::pi * params.tremor_frequency),
      tremor_drive_(params.tremor_amplitude *
                    std::sqrt(4.0 * kTremorDamping / (omega_t_ * period))),
      y_(Eigen::VectorXd::Zero(kStateSize)) {
  RPD_DEMAND(period > 0.0, "OperatorDynamics: period must be positive");
  MakePropagators();
}

OperatorDynamics::OperatorDynamics(const OperatorParameters& params, double period,
                                   const OdeSolverConfig& ode)
    : OperatorDynamics(params, period) {
  solver_ = std::make_unique<OdeSolver>(
      kStateSize, [this](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) { Rhs(y, ydot); },
      ode);
}

OperatorDynamics::~OperatorDynamics() = default;

void OperatorDynamics::MakePropagators() {
  lag_ = Step(omega_n_, params_.neuromuscular_damping, omega_n_ * omega_n_, period_);
  tremor_ = Step(omega_t_, kTremorDamping, omega_t_ * omega_t_ * tremor_drive_, period_);
}

OdeStatistics OperatorDynamics::statistics() const {
  if (solver_) return solver_->statistics();
  OdeStatistics s;
  s.steps = 1;
  return s;
}

void OperatorDynamics::Rhs(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const {
  const double zn = params_.neuromuscular_damping;
  for (int a = 0; a < 3; ++a) {
    ydot[a] = y[3 + a];
    ydot[3 + a] = omega_n_ * omega_n_ * (u_[a] - y[a]) - 2.0 * zn * omega_n_ * y[3 + a];
  }
  for (int j = 0; j < 6; ++j) {
    const double xi = y[6 + j], chi = y[12 + j];
    ydot[6 + j] = chi;
    ydot[12 + j] = -omega_t_ * omega_t_ * xi - 2.0 * kTremorDamping * omega_t_ * chi +
                   omega_t_ * omega_t_ * tremor_drive_ * w_[j];
  }
}

std::array<double, 6> OperatorDynamics::Deflection() const {
  std::array<double, 6> d{};
  for (int a = 0; a < 3; ++a) d[a] = y_[a] + y_[6 + a];
  const double c = params_.crosstalk;
  d[3] = y_[9] - c * y_[1];
  d[4] = y_[10] + c * y_[0];
  d[5] = y_[11];
  return d;
}

OdeStatus OperatorDynamics::Advance(const Eigen::Vector3d& u, const std::array<double, 6>& w) {
  u_ = u;
  w_ = w;
  if (!solver_) {
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d z(y_[a], y_[3 + a], u[a]);
      const Eigen::Vector2d next = lag_ * z;
      y_[a] = next[0];
      y_[3 + a] = next[1];
    }
    for (int j = 0; j < 6; ++j) {
      const Eigen::Vector3d z(y_[6 + j], y_[12 + j], w[j]);
      const Eigen::Vector2d next = tremor_ * z;
      y_[6 + j] = next[0];
      y_[12 + j] = next[1];
    }
    t_ += period_;
    return {};
  }
  solver_->Reset(t_, y_);
  const OdeStatus status = solver_->AdvanceTo(t_ + period_, &y_);
  t_ = solver_->time();
  return status;
}

}  // namespace rpd::demo
