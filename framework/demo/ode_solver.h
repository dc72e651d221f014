#pragma once

// A stiff/non-stiff ODE solver on SUNDIALS CVODE, behind an interface without SUNDIALS types.
//
// Why a shared library of its own (target rpd::demo_ode): libSimTKmath.so exports the C symbols of
// the old SUNDIALS copy it bundles, and SUNDIALS 6.4 exports the same names. In an executable the
// linker binds those names to whichever library comes first on the link line, which CMake does not
// let us control. This library links SUNDIALS from its static archives with --exclude-libs,ALL, so
// every SUNDIALS call inside it binds to its own copy, whatever else the process loads
// (../shared/notes/dependencies.md, and tests/integration/sundials_simbody_coexistence_test.cc).

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "framework/core/yaml_archive.h"

namespace rpd::demo {

struct OdeSolverConfig {
  std::string method = "bdf";           // bdf (stiff) or adams (non-stiff)
  std::string linear_solver = "dense";  // dense (finite-difference Jacobian) or klu (sparse)
  /// newton (with the linear solver above) or fixed_point (functional iteration, no Jacobian and
  /// no linear solver: the classical pairing with adams for non-stiff problems, much cheaper for
  /// small systems that are restarted often)
  std::string nonlinear_solver = "newton";
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  int max_steps = 100000;  // per AdvanceTo call
  double max_step = 0.0;   // seconds; 0 = no limit

  template <class Archive>
  void Serialize(Archive* a);
};

/// dy/dt = f(t, y). Fill `ydot` (already sized n). Throwing is allowed: the solve fails with the
/// exception's message.
using OdeRhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;

/// The Jacobian df/dy for the KLU solver, written into `jacobian`, whose sparsity pattern is the
/// one given to the OdeSolver constructor (set values only; the pattern must not change).
using OdeSparseJacobian =
    std::function<void(double t, const Eigen::VectorXd& y, Eigen::SparseMatrix<double>& jacobian)>;

struct OdeStatus {
  bool ok = true;
  std::string reason;  // when !ok: CVODE's flag name and message, or the callback's exception
};

struct OdeStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
};

class OdeSolver {
 public:
  /// A dense-Jacobian solver (config.linear_solver must be "dense"). Throws ConfigError on a bad
  /// config naming the field.
  OdeSolver(int size, OdeRhs rhs, const OdeSolverConfig& config = {});
  /// A sparse solver with KLU: `pattern` gives the Jacobian's non-zeros (values ignored).
  OdeSolver(int size, OdeRhs rhs, OdeSparseJacobian jacobian,
            const Eigen::SparseMatrix<double>& pattern, const OdeSolverConfig& config);
  ~OdeSolver();
  OdeSolver(const OdeSolver&) = delete;
  OdeSolver& operator=(const OdeSolver&) = delete;

  /// Restarts the integration at (t0, y0); y0 must have `size` entries.
  void Reset(double t0, const Eigen::VectorXd& y0);

  /// Integrates to time t (> current time) and returns the state there in `y`.
  OdeStatus AdvanceTo(double t, Eigen::VectorXd* y);

  double time() const;
  OdeStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The SUNDIALS version this library was built with, e.g. "6.4.1".
std::string SundialsVersion();

template <class Archive>
void OdeSolverConfig::Serialize(Archive* a) {
  a->Visit("method", &method, core::OneOf{{"bdf", "adams"}});
  a->Visit("linear_solver", &linear_solver, core::OneOf{{"dense", "klu"}});
  a->Visit("nonlinear_solver", &nonlinear_solver, core::OneOf{{"newton", "fixed_point"}});
  a->Visit("relative_tolerance", &relative_tolerance, core::Range{1e-14, 1.0});
  a->Visit("absolute_tolerance", &absolute_tolerance, core::Range{1e-16, 1.0});
  a->Visit("max_steps", &max_steps, core::Range{1, 1e9});
  a->Visit("max_step", &max_step, core::Range{0.0, 1e9});
}

}  // namespace rpd::demo
