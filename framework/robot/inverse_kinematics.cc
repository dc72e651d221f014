#include "framework/robot/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/QR>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "framework/core/error.h"
#include "framework/robot/robot_model.h"

namespace rpd::robot {

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved:
      return "solved";
    case IkStatus::kUnreachable:
      return "unreachable";
    case IkStatus::kOutsideJointLimits:
      return "outside_joint_limits";
  }
  return "?";
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStructureTolerance = 1e-9;

// world axes and points on them at q = 0
struct ZeroGeometry {
  std::vector<Eigen::Vector3d> axis, point;
  Eigen::Isometry3d X_WT0;
};

ZeroGeometry CalcZeroGeometry(const KinematicChain& chain) {
  ZeroGeometry g;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const ChainJoint& j : chain.joints()) {
    X = X * j.X_PJ;
    g.axis.push_back((X.linear() * j.axis).normalized());
    g.point.push_back(X.translation());
  }
  g.X_WT0 = X * chain.X_LT();
  return g;
}

// closest points of two lines; false if (nearly) parallel
bool ClosestPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& d1, const Eigen::Vector3d& p2,
                   const Eigen::Vector3d& d2, Eigen::Vector3d* c1, Eigen::Vector3d* c2) {
  const double b = d1.dot(d2);
  const double denom = 1.0 - b * b;
  if (denom < 1e-12) return false;
  const Eigen::Vector3d w0 = p1 - p2;
  const double d = d1.dot(w0), e = d2.dot(w0);
  const double s = (b * e - d) / denom, t = (e - b * d) / denom;
  *c1 = p1 + s * d1;
  *c2 = p2 + t * d2;
  return true;
}

double PointLineDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& p,
                         const Eigen::Vector3d& d) {
  return (x - p - d * d.dot(x - p)).norm();
}

// Paden-Kahan subproblem 1: the angle that rotates u onto v about ω (vectors from a point on the
// axis)
double Subproblem1(const Eigen::Vector3d& w, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d up = u - w * w.dot(u), vp = v - w * w.dot(v);
  return std::atan2(w.dot(up.cross(vp)), up.dot(vp));
}

// subproblem 2: R(w1, t1) R(w2, t2) u = v with both axes through the origin; 0..2 solutions
std::vector<std::pair<double, double>> Subproblem2(const Eigen::Vector3d& w1,
                                                   const Eigen::Vector3d& w2,
                                                   const Eigen::Vector3d& u,
                                                   const Eigen::Vector3d& v) {
  std::vector<std::pair<double, double>> out;
  const double b = w1.dot(w2);
  const double denom = 1.0 - b * b;
  if (denom < 1e-12) return out;
  const double alpha = (w1.dot(v) - b * w2.dot(u)) / denom;
  const double beta = (w2.dot(u) - b * w1.dot(v)) / denom;
  const Eigen::Vector3d w12 = w1.cross(w2);
  double gamma2 =
      (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * b) / w12.squaredNorm();
  const double scale = std::max(1e-12, u.squaredNorm());
  if (gamma2 < -1e-10 * scale) return out;
  gamma2 = std::max(0.0, gamma2);
  const double gamma = std::sqrt(gamma2);
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector3d z = alpha * w1 + beta * w2 + sign * gamma * w12;
    out.emplace_back(Subproblem1(w1, z, v), Subproblem1(w2, u, z));
    if (gamma == 0.0) break;
  }
  return out;
}

// subproblem 3: angles t with |R(w, t) u - v| = delta (u, v from a point on the axis); 0..2
std::vector<double> Subproblem3(const Eigen::Vector3d& w, const Eigen::Vector3d& u,
                                const Eigen::Vector3d& v, double delta) {
  std::vector<double> out;
  const Eigen::Vector3d up = u - w * w.dot(u), vp = v - w * w.dot(v);
  const double axial = w.dot(u - v);
  const double dp2 = delta * delta - axial * axial;
  const double nu = up.norm(), nv = vp.norm();
  if (nu < 1e-12 || nv < 1e-12) return out;
  const double theta0 = std::atan2(w.dot(up.cross(vp)), up.dot(vp));
  double c = (nu * nu + nv * nv - dp2) / (2.0 * nu * nv);
  if (c > 1.0 + 1e-10 || c < -1.0 - 1e-10) return out;
  c = std::clamp(c, -1.0, 1.0);
  const double phi = std::acos(c);
  out.push_back(theta0 + phi);
  if (phi > 0.0) out.push_back(theta0 - phi);
  return out;
}

Eigen::Matrix3d Rot(const Eigen::Vector3d& w, double t) {
  return Eigen::AngleAxisd(t, w).toRotationMatrix();
}

// rigid motion about the world axis (w, p) by t
Eigen::Isometry3d Screw(const Eigen::Vector3d& w, const Eigen::Vector3d& p, double t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Rot(w, t);
  X.translation() = p - X.linear() * p;
  return X;
}

// the value of angle `a` (any turn) nearest `seed` inside [lo, hi], if any
std::optional<double> NearestTurn(double a, double seed, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    return a + 2.0 * kPi * std::round((seed - a) / (2.0 * kPi));
  }
  const double k_lo = std::ceil((lo - a) / (2.0 * kPi) - 1e-12);
  const double k_hi = std::floor((hi - a) / (2.0 * kPi) + 1e-12);
  if (k_lo > k_hi) return std::nullopt;
  const double k = std::clamp(std::round((seed - a) / (2.0 * kPi)), k_lo, k_hi);
  return std::clamp(a + 2.0 * kPi * k, lo, hi);
}

struct SphericalWrist {
  ZeroGeometry g;
  Eigen::Vector3d shoulder;  // intersection of axes 1 and 2
  Eigen::Vector3d wrist;     // intersection of axes 4, 5, 6 at q = 0
};

std::optional<SphericalWrist> AnalyzeStructure(const KinematicChain& chain) {
  if (chain.num_joints() != 6) return std::nullopt;
  for (const ChainJoint& j : chain.joints()) {
    if (j.type != JointType::kRevolute) return std::nullopt;
  }
  SphericalWrist s;
  s.g = CalcZeroGeometry(chain);
  const auto& a = s.g.axis;
  const auto& p = s.g.point;
  Eigen::Vector3d c1, c2;
  if (!ClosestPoints(p[0], a[0], p[1], a[1], &c1, &c2)) return std::nullopt;
  if ((c1 - c2).norm() > kStructureTolerance) return std::nullopt;
  s.shoulder = 0.5 * (c1 + c2);
  if (!ClosestPoints(p[3], a[3], p[4], a[4], &c1, &c2)) return std::nullopt;
  if ((c1 - c2).norm() > kStructureTolerance) return std::nullopt;
  s.wrist = 0.5 * (c1 + c2);
  if (PointLineDistance(s.wrist, p[5], a[5]) > kStructureTolerance) return std::nullopt;
  if (1.0 - std::abs(a[4].dot(a[5])) < 1e-9) return std::nullopt;
  // subproblem 3 needs the shoulder and the wrist off axis 3
  if (PointLineDistance(s.shoulder, p[2], a[2]) < 1e-9) return std::nullopt;
  if (PointLineDistance(s.wrist, p[2], a[2]) < 1e-9) return std::nullopt;
  return s;
}

double ConstrainedRotationError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_t, IkTask task) {
  switch (task) {
    case IkTask::kPose:
      return RotationError(R, R_t).norm();
    case IkTask::kPositionAndAxis: {
      const double c = std::clamp(R.col(2).dot(R_t.col(2)), -1.0, 1.0);
      return std::acos(c);
    }
    case IkTask::kPosition:
      return 0.0;
  }
  return 0.0;
}

// raw geometric solutions (angles in (-π, π]), before joint limits
std::vector<Eigen::Matrix<double, 6, 1>> GeometricSolutions(const SphericalWrist& s,
                                                            const Eigen::Isometry3d& X_t,
                                                            std::string* why_none) {
  std::vector<Eigen::Matrix<double, 6, 1>> out;
  const auto& a = s.g.axis;
  const auto& p = s.g.point;
  const Eigen::Vector3d p_TC = s.g.X_WT0.inverse() * s.wrist;  // wrist centre in the tool frame
  const Eigen::Vector3d p_c = X_t * p_TC;                      // target wrist centre
  const double delta = (p_c - s.shoulder).norm();
  const std::vector<double> t3s = Subproblem3(a[2], s.wrist - p[2], s.shoulder - p[2], delta);
  if (t3s.empty()) {
    *why_none = fmt::format(
        "the wrist centre ({:.4f}, {:.4f}, {:.4f}) m lies {:.4f} m from the shoulder: outside the "
        "arm's reach",
        p_c.x(), p_c.y(), p_c.z(), delta);
    return out;
  }
  const Eigen::Isometry3d X_T0_inv = s.g.X_WT0.inverse();
  for (double t3 : t3s) {
    const Eigen::Isometry3d E3 = Screw(a[2], p[2], t3);
    const Eigen::Vector3d pp = E3 * s.wrist;
    const auto t12s = Subproblem2(a[0], a[1], pp - s.shoulder, p_c - s.shoulder);
    for (const auto& [t1, t2] : t12s) {
      const Eigen::Isometry3d E123 = Screw(a[0], p[0], t1) * Screw(a[1], p[1], t2) * E3;
      const Eigen::Matrix3d R_G = (E123.inverse() * X_t * X_T0_inv).linear();
      const auto t45s = Subproblem2(a[3], a[4], a[5], R_G * a[5]);
      for (const auto& [t4, t5] : t45s) {
        // a vector normal to axis 6 fixes θ6
        Eigen::Vector3d n = a[5].unitOrthogonal();
        const Eigen::Vector3d target = (Rot(a[3], t4) * Rot(a[4], t5)).transpose() * R_G * n;
        const double t6 = Subproblem1(a[5], n, target);
        Eigen::Matrix<double, 6, 1> q;
        q << t1, t2, t3, t4, t5, t6;
        for (int i = 0; i < 6; ++i) q[i] = std::remainder(q[i], 2.0 * kPi);
        out.push_back(q);
      }
    }
  }
  if (out.empty()) *why_none = "no shoulder or wrist solution (degenerate target geometry)";
  return out;
}

}  // namespace

bool HasSphericalWristStructure(const KinematicChain& chain) {
  return AnalyzeStructure(chain).has_value();
}

namespace {

// the raw solutions verified by FK, moved to the turns nearest the seed, inside the limits, sorted
std::vector<Eigen::VectorXd> FilterSolutions(const KinematicChain& chain,
                                             const Eigen::Isometry3d& X_WT,
                                             const Eigen::VectorXd& q_seed,
                                             const std::vector<Eigen::Matrix<double, 6, 1>>& raw) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& r : raw) {
    const Eigen::Isometry3d X = chain.CalcToolPose(r);
    if ((X.translation() - X_WT.translation()).norm() > 1e-8 ||
        RotationError(X.linear(), X_WT.linear()).norm() > 1e-8) {
      continue;  // numerically degenerate branch
    }
    Eigen::VectorXd q(6);
    bool inside = true;
    for (int i = 0; i < 6 && inside; ++i) {
      const ChainJoint& j = chain.joint(i);
      const std::optional<double> v = NearestTurn(r[i], q_seed[i], j.lower, j.upper);
      if (!v) {
        inside = false;
      } else {
        q[i] = *v;
      }
    }
    if (!inside) continue;
    bool duplicate = false;
    for (const auto& other : out) duplicate = duplicate || (other - q).norm() < 1e-9;
    if (!duplicate) out.push_back(q);
  }
  std::sort(out.begin(), out.end(), [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return (x - q_seed).squaredNorm() < (y - q_seed).squaredNorm();
  });
  return out;
}

}  // namespace

std::vector<Eigen::VectorXd> SolveClosedFormIkAll(const KinematicChain& chain,
                                                  const Eigen::Isometry3d& X_WT,
                                                  const Eigen::VectorXd& q_seed) {
  const std::optional<SphericalWrist> s = AnalyzeStructure(chain);
  RPD_DEMAND(s.has_value(), "SolveClosedFormIkAll: the chain has no spherical-wrist structure");
  RPD_DEMAND(q_seed.size() == 6, "SolveClosedFormIkAll: the seed must have size 6");
  std::string why;
  return FilterSolutions(chain, X_WT, q_seed, GeometricSolutions(*s, X_WT, &why));
}

IkResult SolveClosedFormIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WT,
                           const Eigen::VectorXd& q_seed, const IkOptions& options) {
  IkResult r;
  const std::optional<SphericalWrist> s = AnalyzeStructure(chain);
  if (!s) {
    r.reason = "the chain has no closed-form (spherical wrist) structure";
    return r;
  }
  if (q_seed.size() != 6) {
    r.reason = fmt::format("seed of size {} for a 6-joint chain", q_seed.size());
    return r;
  }
  std::string why;
  const auto raw = GeometricSolutions(*s, X_WT, &why);
  if (raw.empty()) {
    r.status = IkStatus::kUnreachable;
    r.reason = why;
    return r;
  }
  const auto solutions = FilterSolutions(chain, X_WT, q_seed, raw);
  if (solutions.empty()) {
    r.status = IkStatus::kOutsideJointLimits;
    // name the joints that rule out the geometric solutions
    std::string joints;
    for (const auto& q : raw) {
      for (int i = 0; i < 6; ++i) {
        const ChainJoint& j = chain.joint(i);
        if (!NearestTurn(q[i], q_seed[i], j.lower, j.upper)) {
          if (joints.find("'" + j.name + "'") == std::string::npos) {
            joints += (joints.empty() ? "" : ", ") + ("'" + j.name + "'");
          }
        }
      }
    }
    r.reason = fmt::format("{} geometric solution(s), none within the joint limits (limiting: {})",
                           raw.size(), joints.empty() ? "numerical verification" : joints);
    return r;
  }
  r.status = IkStatus::kSolved;
  r.q = solutions.front();
  const Eigen::Isometry3d X = chain.CalcToolPose(r.q);
  r.position_error = (X.translation() - X_WT.translation()).norm();
  r.rotation_error = ConstrainedRotationError(X.linear(), X_WT.linear(), options.task);
  return r;
}

namespace internal {

double IkObjective(const KinematicChain& chain, const Eigen::Isometry3d& X_target, IkTask task,
                   double orientation_length, const Eigen::VectorXd& q, Eigen::VectorXd* gradient) {
  Eigen::Isometry3d X;
  Eigen::MatrixXd J;
  chain.CalcToolPoseAndJacobian(q, &X, &J);
  const Eigen::Vector3d e_p = X.translation() - X_target.translation();
  const double w2 = orientation_length * orientation_length;
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Matrix3d& R_t = X_target.linear();
  double f = e_p.squaredNorm();
  if (gradient) *gradient = 2.0 * J.bottomRows<3>().transpose() * e_p;
  if (task == IkTask::kPose) {
    // 2 (3 - tr(R_tᵀ R)) = |R - R_t|²_F; d tr(R_tᵀ R)/dq_j = ω_j · a with a from M = R R_tᵀ
    f += w2 * 2.0 * (3.0 - (R_t.transpose() * R).trace());
    if (gradient) {
      const Eigen::Matrix3d M = R * R_t.transpose();
      const Eigen::Vector3d a(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
      *gradient -= 2.0 * w2 * J.topRows<3>().transpose() * a;
    }
  } else if (task == IkTask::kPositionAndAxis) {
    const Eigen::Vector3d z = R.col(2), z_t = R_t.col(2);
    f += w2 * (z - z_t).squaredNorm();
    // dz/dq_j = ω_j × z, so d|z - z_t|²/dq_j = 2 ω_j · (z × (z - z_t)) = -2 ω_j · (z × z_t)
    if (gradient) *gradient -= 2.0 * w2 * J.topRows<3>().transpose() * z.cross(z_t);
  }
  return f;
}

}  // namespace internal

namespace {

// radical-inverse (Halton) coordinate of index k in base b
double Halton(int k, int base) {
  double f = 1.0, r = 0.0;
  while (k > 0) {
    f /= base;
    r += f * (k % base);
    k /= base;
  }
  return r;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

struct NloptData {
  const KinematicChain* chain;
  const Eigen::Isometry3d* target;
  IkTask task;
  double length;
  int evaluations = 0;
};

double NloptObjective(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<NloptData*>(data);
  ++d->evaluations;
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  Eigen::VectorXd g;
  const double f =
      internal::IkObjective(*d->chain, *d->target, d->task, d->length, q, grad ? &g : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  return f;
}

// Gauss-Newton refinement after the optimizer: drives the residual to roundoff, keeps the bounds
Eigen::VectorXd Polish(const KinematicChain& chain, const Eigen::Isometry3d& X_t, IkTask task,
                       Eigen::VectorXd q, const std::vector<double>& lo,
                       const std::vector<double>& hi) {
  auto residual = [&](const Eigen::VectorXd& x, Eigen::MatrixXd* Jr) {
    Eigen::Isometry3d X;
    Eigen::MatrixXd J;
    chain.CalcToolPoseAndJacobian(x, &X, &J);
    const Eigen::Vector3d e_p = X_t.translation() - X.translation();
    Eigen::VectorXd r;
    if (task == IkTask::kPosition) {
      r = e_p;
      if (Jr) *Jr = J.bottomRows<3>();
    } else {
      const Eigen::Vector3d e_r =
          task == IkTask::kPose ? RotationError(X_t.linear(), X.linear())
                                : Eigen::Vector3d(X.linear().col(2).cross(X_t.linear().col(2)));
      r.resize(6);
      r << e_r, e_p;
      if (Jr) *Jr = J;
    }
    return r;
  };
  Eigen::MatrixXd Jr;
  Eigen::VectorXd r = residual(q, &Jr);
  for (int it = 0; it < 10 && r.norm() > 1e-15; ++it) {
    const Eigen::VectorXd dq = Jr.completeOrthogonalDecomposition().solve(r);
    Eigen::VectorXd next = q + dq;
    for (int i = 0; i < next.size(); ++i) next[i] = std::clamp(next[i], lo[i], hi[i]);
    Eigen::MatrixXd J_next;
    const Eigen::VectorXd r_next = residual(next, &J_next);
    if (!(r_next.norm() < r.norm())) break;
    q = next;
    r = r_next;
    Jr = J_next;
  }
  return q;
}

}  // namespace

IkResult SolveNumericIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WT,
                        const Eigen::VectorXd& q_seed, const IkOptions& options) {
  IkResult best;
  best.status = IkStatus::kUnreachable;
  const int n = chain.num_joints();
  if (q_seed.size() != n) {
    best.reason = fmt::format("seed of size {} for a {}-joint chain", q_seed.size(), n);
    return best;
  }
  std::vector<double> lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joint(i);
    // a continuous joint searches one turn either side of the seed
    lo[i] = std::isfinite(j.lower) ? j.lower : q_seed[i] - 2.0 * kPi;
    hi[i] = std::isfinite(j.upper) ? j.upper : q_seed[i] + 2.0 * kPi;
  }
  NloptData data{&chain, &X_WT, options.task, options.orientation_length};
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_q;
  int starts = 0;
  for (int start = 0; start < options.max_starts; ++start) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) {
      x[i] = start == 0 ? std::clamp(q_seed[i], lo[i], hi[i])
                        : lo[i] + (hi[i] - lo[i]) * Halton(start, kPrimes[i % 16]);
    }
    nlopt::opt opt(nlopt::LD_LBFGS, n);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(NloptObjective, &data);
    const double tol = std::min(options.position_tolerance,
                                options.rotation_tolerance * options.orientation_length);
    opt.set_stopval(0.01 * tol * tol);
    opt.set_ftol_abs(1e-4 * tol * tol);
    opt.set_xtol_rel(1e-14);
    opt.set_maxeval(options.max_evaluations_per_start);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // a failed run (roundoff limited, ...) still leaves its best point in x
      f = NloptObjective(n, x.data(), nullptr, &data);
    }
    ++starts;
    Eigen::VectorXd q =
        Polish(chain, X_WT, options.task, Eigen::Map<Eigen::VectorXd>(x.data(), n), lo, hi);
    const Eigen::Isometry3d X = chain.CalcToolPose(q);
    const double pe = (X.translation() - X_WT.translation()).norm();
    const double re = ConstrainedRotationError(X.linear(), X_WT.linear(), options.task);
    const double cost = pe / options.position_tolerance + re / options.rotation_tolerance;
    if (cost < best_cost) {
      best_cost = cost;
      best_q = q;
      best.position_error = pe;
      best.rotation_error = re;
    }
    if (pe <= options.position_tolerance && re <= options.rotation_tolerance) break;
  }
  best.q = chain.Clamp(best_q);
  if (best.position_error <= options.position_tolerance &&
      best.rotation_error <= options.rotation_tolerance) {
    best.status = IkStatus::kSolved;
    return best;
  }
  best.reason = fmt::format(
      "no configuration within the joint limits reaches the target: best position error {:.3g} m, "
      "rotation error {:.3g} rad after {} start(s), {} evaluations",
      best.position_error, best.rotation_error, starts, data.evaluations);
  return best;
}

IkResult SolveIk(const RobotModel& model, const Eigen::Isometry3d& X_WT,
                 const Eigen::VectorXd& q_seed, const IkOptions& options) {
  if (model.ik_solver == IkSolverKind::kClosedFormSphericalWrist && options.task == IkTask::kPose) {
    return SolveClosedFormIk(model.chain, X_WT, q_seed, options);
  }
  return SolveNumericIk(model.chain, X_WT, q_seed, options);
}

}  // namespace rpd::robot
