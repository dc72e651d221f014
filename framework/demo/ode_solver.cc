#include "framework/demo/ode_solver.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::demo {

struct OdeSolver::Impl {
  int n = 0;
  OdeRhs rhs;
  OdeSparseJacobian jacobian;
  Eigen::SparseMatrix<double> pattern;  // column major (CSC), compressed
  OdeSolverConfig config;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  void* cvode = nullptr;
  double t = 0.0;
  std::string callback_error;
  Eigen::VectorXd y_buffer, ydot_buffer;

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (nonlinear) SUNNonlinSolFree(nonlinear);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->y_buffer = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), self->n);
      self->ydot_buffer.setZero(self->n);
      self->rhs(t, self->y_buffer, self->ydot_buffer);
      if (self->ydot_buffer.size() != self->n) {
        self->callback_error = "right-hand side resized ydot";
        return -1;
      }
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), self->n) = self->ydot_buffer;
      return 0;
    } catch (const std::exception& e) {
      self->callback_error = e.what();
      return -1;  // unrecoverable
    }
  }

  static int Jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector,
                 N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->y_buffer = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), self->n);
      Eigen::SparseMatrix<double> jac = self->pattern;
      self->jacobian(t, self->y_buffer, jac);
      if (jac.nonZeros() != self->pattern.nonZeros() || !jac.isCompressed()) {
        self->callback_error = "Jacobian changed its sparsity pattern";
        return -1;
      }
      sunindextype* colptr = SUNSparseMatrix_IndexPointers(J);
      sunindextype* rows = SUNSparseMatrix_IndexValues(J);
      sunrealtype* values = SUNSparseMatrix_Data(J);
      for (int c = 0; c <= self->n; ++c) colptr[c] = jac.outerIndexPtr()[c];
      for (Eigen::Index k = 0; k < jac.nonZeros(); ++k) {
        rows[k] = jac.innerIndexPtr()[k];
        values[k] = jac.valuePtr()[k];
      }
      return 0;
    } catch (const std::exception& e) {
      self->callback_error = e.what();
      return -1;
    }
  }

  void Create() {
    if (config.method != "bdf" && config.method != "adams") {
      throw ConfigError(
          fmt::format("ode.method: expected one of [bdf, adams]; got '{}'", config.method));
    }
    if (config.nonlinear_solver != "newton" && config.nonlinear_solver != "fixed_point") {
      throw ConfigError(
          fmt::format("ode.nonlinear_solver: expected one of [newton, fixed_point]; got '{}'",
                      config.nonlinear_solver));
    }
    RPD_DEMAND(SUNContext_Create(nullptr, &ctx) == 0, "SUNContext_Create failed");
    y = N_VNew_Serial(n, ctx);
    RPD_DEMAND(y != nullptr, "N_VNew_Serial failed");
    N_VConst(0.0, y);
    cvode = CVodeCreate(config.method == "bdf" ? CV_BDF : CV_ADAMS, ctx);
    RPD_DEMAND(cvode != nullptr, "CVodeCreate failed");
    RPD_DEMAND(CVodeInit(cvode, &Impl::Rhs, 0.0, y) == CV_SUCCESS, "CVodeInit failed");
    RPD_DEMAND(CVodeSetUserData(cvode, this) == CV_SUCCESS, "CVodeSetUserData failed");
    RPD_DEMAND(CVodeSStolerances(cvode, config.relative_tolerance, config.absolute_tolerance) ==
                   CV_SUCCESS,
               "CVodeSStolerances failed");
    CVodeSetMaxNumSteps(cvode, config.max_steps);
    if (config.max_step > 0) CVodeSetMaxStep(cvode, config.max_step);
    if (config.nonlinear_solver == "fixed_point") {
      nonlinear = SUNNonlinSol_FixedPoint(y, 0, ctx);
      RPD_DEMAND(nonlinear != nullptr, "SUNNonlinSol_FixedPoint returned NULL");
      RPD_DEMAND(CVodeSetNonlinearSolver(cvode, nonlinear) == CV_SUCCESS,
                 "CVodeSetNonlinearSolver failed");
      return;  // functional iteration needs neither a matrix nor a linear solver
    }
    if (config.linear_solver == "klu") {
      matrix = SUNSparseMatrix(n, n, pattern.nonZeros(), CSC_MAT, ctx);
      RPD_DEMAND(matrix != nullptr, "SUNSparseMatrix failed");
      solver = SUNLinSol_KLU(y, matrix, ctx);
      RPD_DEMAND(solver != nullptr, "SUNLinSol_KLU returned NULL (SUNDIALS symbol clash?)");
    } else {
      matrix = SUNDenseMatrix(n, n, ctx);
      RPD_DEMAND(matrix != nullptr, "SUNDenseMatrix failed");
      solver = SUNLinSol_Dense(y, matrix, ctx);
      RPD_DEMAND(solver != nullptr, "SUNLinSol_Dense returned NULL (SUNDIALS symbol clash?)");
    }
    RPD_DEMAND(CVodeSetLinearSolver(cvode, solver, matrix) == CV_SUCCESS,
               "CVodeSetLinearSolver failed");
    if (config.linear_solver == "klu") {
      RPD_DEMAND(CVodeSetJacFn(cvode, &Impl::Jac) == CV_SUCCESS, "CVodeSetJacFn failed");
    }
  }
};

OdeSolver::OdeSolver(int size, OdeRhs rhs, const OdeSolverConfig& config)
    : impl_(std::make_unique<Impl>()) {
  if (config.linear_solver != "dense") {
    throw ConfigError(fmt::format(
        "ode.linear_solver: '{}' needs a Jacobian; use the sparse constructor or 'dense'",
        config.linear_solver));
  }
  RPD_DEMAND(size > 0, "OdeSolver: size must be positive");
  impl_->n = size;
  impl_->rhs = std::move(rhs);
  impl_->config = config;
  impl_->Create();
}

OdeSolver::OdeSolver(int size, OdeRhs rhs, OdeSparseJacobian jacobian,
                     const Eigen::SparseMatrix<double>& pattern, const OdeSolverConfig& config)
    : impl_(std::make_unique<Impl>()) {
  if (config.linear_solver != "klu") {
    throw ConfigError(fmt::format("ode.linear_solver: the sparse constructor needs 'klu'; got '{}'",
                                  config.linear_solver));
  }
  if (config.nonlinear_solver != "newton") {
    throw ConfigError(fmt::format(
        "ode.nonlinear_solver: the sparse constructor (a KLU Jacobian) needs 'newton'; got '{}'",
        config.nonlinear_solver));
  }
  RPD_DEMAND(size > 0 && pattern.rows() == size && pattern.cols() == size,
             "OdeSolver: the Jacobian pattern must be size x size");
  impl_->n = size;
  impl_->rhs = std::move(rhs);
  impl_->jacobian = std::move(jacobian);
  impl_->pattern = pattern;
  impl_->pattern.makeCompressed();
  impl_->config = config;
  impl_->Create();
}

OdeSolver::~OdeSolver() = default;

void OdeSolver::Reset(double t0, const Eigen::VectorXd& y0) {
  RPD_DEMAND(y0.size() == impl_->n, "OdeSolver::Reset: wrong state size");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n) = y0;
  RPD_DEMAND(CVodeReInit(impl_->cvode, t0, impl_->y) == CV_SUCCESS, "CVodeReInit failed");
  impl_->t = t0;
}

OdeStatus OdeSolver::AdvanceTo(double t, Eigen::VectorXd* y) {
  impl_->callback_error.clear();
  sunrealtype reached = impl_->t;
  const int flag = CVode(impl_->cvode, t, impl_->y, &reached, CV_NORMAL);
  OdeStatus status;
  if (flag < 0) {
    status.ok = false;
    status.reason =
        impl_->callback_error.empty()
            ? fmt::format("CVODE failed at t = {}: {}", reached, CVodeGetReturnFlagName(flag))
            : fmt::format("CVODE failed at t = {}: {}", reached, impl_->callback_error);
  }
  impl_->t = reached;
  *y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n);
  return status;
}

double OdeSolver::time() const { return impl_->t; }

OdeStatistics OdeSolver::statistics() const {
  OdeStatistics s;
  CVodeGetNumSteps(impl_->cvode, &s.steps);
  CVodeGetNumRhsEvals(impl_->cvode, &s.rhs_evaluations);
  if (impl_->solver != nullptr) {  // no linear solver with fixed-point iteration
    CVodeGetNumJacEvals(impl_->cvode, &s.jacobian_evaluations);
  }
  CVodeGetNumErrTestFails(impl_->cvode, &s.error_test_failures);
  return s;
}

std::string SundialsVersion() { return SUNDIALS_VERSION; }

}  // namespace rpd::demo
