#include "framework/demo/operator_model.h"

#include <cmath>
#include <numbers>

#include "framework/core/error.h"

namespace rpd::demo {

OperatorDynamics::OperatorDynamics(const OperatorParameters& params, double period,
                                   const OdeSolverConfig& ode)
    : params_(params),
      period_(period),
      omega_n_(2.0 * std::numbers::pi * params.neuromuscular_frequency),
      omega_t_(2.0 * std::numbers::pi * params.tremor_frequency),
      tremor_drive_(params.tremor_amplitude *
                    std::sqrt(4.0 * kTremorDamping / (omega_t_ * period))),
      y_(Eigen::VectorXd::Zero(kStateSize)),
      solver_(
          kStateSize,
          [this](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) { Rhs(y, ydot); }, ode) {
  RPD_DEMAND(period > 0.0, "OperatorDynamics: period must be positive");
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
  solver_.Reset(t_, y_);
  const OdeStatus status = solver_.AdvanceTo(t_ + period_, &y_);
  t_ = solver_.time();
  return status;
}

}  // namespace rpd::demo
