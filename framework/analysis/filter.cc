#include "framework/analysis/filter.h"

#include <cmath>
#include <numbers>

#include <cholmod.h>
#include <fmt/format.h>
#include <Eigen/Dense>

#include "framework/core/error.h"

namespace rpd::analysis {
namespace {

void CheckOptions(const FilterOptions& o) {
  auto fail = [](const char* field, const std::string& expected, double got) {
    throw ConfigError(fmt::format("filter option {}: expected {}; got {}", field, expected, got));
  };
  if (!(o.zero_threshold_m >= 0)) fail("zero_threshold_m", ">= 0", o.zero_threshold_m);
  if (!(o.redundant_angle_rad >= 0 && o.redundant_angle_rad <= std::numbers::pi)) {
    fail("redundant_angle_rad", "in [0, pi]", o.redundant_angle_rad);
  }
  if (!(o.max_step_m > 0)) fail("max_step_m", "> 0", o.max_step_m);
  if (!(o.grip_event_threshold_counts > 0)) {
    fail("grip_event_threshold_counts", "> 0", o.grip_event_threshold_counts);
  }
  if (o.smooth_lambda && !(*o.smooth_lambda > 0)) fail("smooth_lambda", "> 0", *o.smooth_lambda);
}

// angle between two vectors, radians; pi when either is zero (never "straight")
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na == 0 || nb == 0) return std::numbers::pi;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

}  // namespace

bool FilteredTrace::HasLabels() const {
  if (vectors.empty()) return false;
  for (const FilteredVector& v : vectors) {
    if (!v.label) return false;
  }
  return true;
}

std::vector<trace::BoKind> FilteredTrace::Labels() const {
  RPD_DEMAND(HasLabels(), "FilteredTrace::Labels on a trace without labels");
  std::vector<trace::BoKind> labels;
  labels.reserve(vectors.size());
  for (const FilteredVector& v : vectors) labels.push_back(*v.label);
  return labels;
}

FilteredTrace FilterTrace(const trace::Trace& trace, const FilterOptions& options) {
  CheckOptions(options);
  FilteredTrace out;
  const int n = static_cast<int>(trace.samples.size());
  out.raw_sample_count = n;
  if (n == 0) return out;

  Eigen::MatrixX3d p(n, 3);
  for (int i = 0; i < n; ++i) p.row(i) = trace.samples[i].p_WT.transpose();
  if (options.smooth_lambda) p = SmoothPositions(p, *options.smooth_lambda);

  auto grip_event = [&](int i) {
    if (i == 0) return 0;
    const double change = trace.samples[i].grip_counts - trace.samples[i - 1].grip_counts;
    if (change <= -options.grip_event_threshold_counts) return 1;  // closing
    if (change >= options.grip_event_threshold_counts) return -1;  // opening
    return 0;
  };
  auto keep = [&](int i, int event) {
    const trace::TraceSample& s = trace.samples[i];
    FilteredVector v;
    v.sample = i;
    v.t = s.t;
    v.p_WT = p.row(i).transpose();
    v.q_WT = s.q_WT;
    v.grip_width = s.grip_width;
    v.grip_counts = s.grip_counts;
    v.grip_event = event;
    v.label = s.label;
    v.group = s.group;
    out.vectors.push_back(v);
  };

  // sample 0 is where the first movement starts
  out.p_origin_W = p.row(0).transpose();
  int last = 0;
  for (int i = 1; i < n; ++i) {
    const int event = grip_event(i);
    if (event != 0) {
      keep(i, event);
      last = i;
      continue;
    }
    const Eigen::Vector3d d = p.row(i) - p.row(last);
    if (d.norm() < options.zero_threshold_m) continue;  // standstill
    if (i == n - 1) {  // a real last move: nothing to merge it with
      keep(i, 0);
      break;
    }
    const Eigen::Vector3d next = p.row(i + 1) - p.row(i);
    const bool straight = AngleBetween(d, next) < options.redundant_angle_rad;
    const bool short_enough = (p.row(i + 1) - p.row(last)).norm() <= options.max_step_m;
    if (straight && short_enough) continue;  // redundant
    keep(i, 0);
    last = i;
  }
  return out;
}

Eigen::MatrixX3d SmoothPositions(const Eigen::MatrixX3d& positions, double lambda) {
  RPD_DEMAND(lambda >= 0, "SmoothPositions needs lambda >= 0");
  const int n = static_cast<int>(positions.rows());
  if (n < 3 || lambda == 0) return positions;

  // A = I + lambda D2' D2 is pentadiagonal; store its lower triangle (stype -1)
  cholmod_common common;
  cholmod_start(&common);
  common.print = 0;
  const size_t nnz = static_cast<size_t>(3 * n);
  cholmod_triplet* triplet = cholmod_allocate_triplet(n, n, nnz, -1, CHOLMOD_REAL, &common);
  RPD_DEMAND(triplet != nullptr, "cholmod_allocate_triplet failed");
  auto* ti = static_cast<int*>(triplet->i);
  auto* tj = static_cast<int*>(triplet->j);
  auto* tx = static_cast<double*>(triplet->x);
  size_t k = 0;
  auto add = [&](int row, int col, double value) {
    ti[k] = row;
    tj[k] = col;
    tx[k] = value;
    ++k;
  };
  // D2' D2 entries: each second difference r = z[m] - 2 z[m+1] + z[m+2], m = 0..n-3, adds
  // [1 -2 1]' [1 -2 1] at rows/cols m..m+2
  std::vector<double> diag(n, 1.0), off1(n, 0.0), off2(n, 0.0);
  for (int m = 0; m + 2 < n; ++m) {
    const double c[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a) diag[m + a] += lambda * c[a] * c[a];
    off1[m] += lambda * c[0] * c[1];
    off1[m + 1] += lambda * c[1] * c[2];
    off2[m] += lambda * c[0] * c[2];
  }
  for (int r = 0; r < n; ++r) {
    add(r, r, diag[r]);
    if (r + 1 < n) add(r + 1, r, off1[r]);
    if (r + 2 < n) add(r + 2, r, off2[r]);
  }
  triplet->nnz = k;
  cholmod_sparse* a = cholmod_triplet_to_sparse(triplet, k, &common);
  cholmod_factor* factor = cholmod_analyze(a, &common);
  cholmod_factorize(a, factor, &common);
  RPD_DEMAND(common.status == CHOLMOD_OK, "CHOLMOD factorization failed");
  cholmod_dense* b = cholmod_allocate_dense(n, 3, n, CHOLMOD_REAL, &common);
  auto* bx = static_cast<double*>(b->x);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < n; ++r) bx[c * n + r] = positions(r, c);
  }
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, b, &common);
  RPD_DEMAND(x != nullptr, "CHOLMOD solve failed");
  Eigen::MatrixX3d result(n, 3);
  const auto* xx = static_cast<const double*>(x->x);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < n; ++r) result(r, c) = xx[c * n + r];
  }
  cholmod_free_dense(&x, &common);
  cholmod_free_dense(&b, &common);
  cholmod_free_factor(&factor, &common);
  cholmod_free_sparse(&a, &common);
  cholmod_free_triplet(&triplet, &common);
  cholmod_finish(&common);
  return result;
}

Eigen::MatrixX3d SmoothPositionsDense(const Eigen::MatrixX3d& positions, double lambda) {
  RPD_DEMAND(lambda >= 0, "SmoothPositionsDense needs lambda >= 0");
  const int n = static_cast<int>(positions.rows());
  if (n < 3 || lambda == 0) return positions;
  Eigen::MatrixXd d2 = Eigen::MatrixXd::Zero(n - 2, n);
  for (int m = 0; m + 2 < n; ++m) {
    d2(m, m) = 1;
    d2(m, m + 1) = -2;
    d2(m, m + 2) = 1;
  }
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n) + lambda * d2.transpose() * d2;
  return a.ldlt().solve(positions);
}

}  // namespace rpd::analysis
