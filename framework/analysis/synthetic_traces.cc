#include "framework/analysis/synthetic_traces.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/random.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

// one piece of the continuous timeline
struct Phase {
  double t0 = 0, t1 = 0;
  BoKind label = BoKind::kTransfer;
  int group = 0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  double c0 = 0, c1 = 0;  // gripper counts, linear in time
  double bowl_grip = 0;
};

// minimum-jerk profile s(u), u in [0, 1]
double MinimumJerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

class Timeline {
 public:
  Timeline(Eigen::Vector3d start, double counts, double rate_hz)
      : p_(start), c_(counts), rate_hz_(rate_hz) {}

  void Move(const Eigen::Vector3d& target, double speed, BoKind label, int group) {
    const double duration = std::max(0.5, (target - p_).norm() / speed);
    Add(duration, label, group, target, c_);
  }
  void Pause(double duration, BoKind label, int group) {
    if (duration > 0) Add(duration, label, group, p_, c_);
  }
  // the gripper phase ends on a sample time, so the sample after it shows no further change
  void Gripper(double counts, double duration, BoKind label, int group) {
    const double end = std::ceil((t_ + duration) * rate_hz_ - 1e-9) / rate_hz_;
    Add(end - t_, label, group, p_, counts);
    phases_.back().t1 = end;
    t_ = end;
  }
  void set_bowl_grip(double v) { bowl_grip_ = v; }
  const Eigen::Vector3d& position() const { return p_; }
  double end_time() const { return t_; }
  const std::vector<Phase>& phases() const { return phases_; }

 private:
  void Add(double duration, BoKind label, int group, const Eigen::Vector3d& p1, double c1) {
    Phase ph;
    ph.t0 = t_;
    ph.t1 = t_ + duration;
    ph.label = label;
    ph.group = group;
    ph.p0 = p_;
    ph.p1 = p1;
    ph.c0 = c_;
    ph.c1 = c1;
    ph.bowl_grip = bowl_grip_;
    phases_.push_back(ph);
    t_ = ph.t1;
    p_ = p1;
    c_ = c1;
  }
  double t_ = 0;
  Eigen::Vector3d p_;
  double c_;
  double rate_hz_;
  double bowl_grip_ = 0;
  std::vector<Phase> phases_;
};

void CheckOptions(const SyntheticTraceOptions& o) {
  auto fail = [](const std::string& what) {
    throw ConfigError("synthetic trace options: " + what);
  };
  if (o.manipulations < 1)
    fail(fmt::format("manipulations: expected >= 1; got {}", o.manipulations));
  if (!(o.rate_hz > 0)) fail(fmt::format("rate_hz: expected > 0; got {}", o.rate_hz));
  if (!(o.speed_min_mps > 0) || !(o.speed_min_mps <= o.speed_max_mps)) {
    fail(fmt::format("speed range: expected 0 < min <= max; got [{}, {}]", o.speed_min_mps,
                     o.speed_max_mps));
  }
  if (!(o.approach_height_min_m > 0) || !(o.approach_height_min_m <= o.approach_height_max_m)) {
    fail("approach height range: expected 0 < min <= max");
  }
  if (!(o.grip_duration_min_s > 0) || !(o.grip_duration_min_s <= o.grip_duration_max_s)) {
    fail("grip duration range: expected 0 < min <= max");
  }
  if (!(o.closed_counts_min <= o.closed_counts_max) || !(o.closed_counts_max < o.open_counts)) {
    fail("gripper counts: expected closed_min <= closed_max < open");
  }
  for (double p : {o.pause_probability, o.mid_transfer_stop_probability, o.one_axis_probability}) {
    if (!(p >= 0 && p <= 1)) fail(fmt::format("probability: expected in [0, 1]; got {}", p));
  }
  if (!(o.speed_jitter >= 0 && o.speed_jitter < 1)) fail("speed_jitter: expected in [0, 1)");
  if (!(o.position_noise_m >= 0)) fail("position_noise_m: expected >= 0");
}

}  // namespace

trace::Trace GenerateSyntheticTrace(const SyntheticTraceOptions& o, std::uint64_t seed) {
  CheckOptions(o);
  core::RandomGenerator rng = core::DeriveStream(seed, "synthetic_pick_place", "trace");

  // pick and place points, pairwise at least 12 cm apart horizontally
  std::vector<Eigen::Vector3d> points;
  const int point_count = 2 * o.manipulations;
  for (int attempt = 0; static_cast<int>(points.size()) < point_count; ++attempt) {
    RPD_DEMAND(attempt < 100000, "could not place synthetic objects");
    const Eigen::Vector3d p(core::Uniform(rng, -0.25, 0.30), core::Uniform(rng, 0.08, 0.35),
                            core::Uniform(rng, 0.30, 0.45));
    bool far = true;
    for (const Eigen::Vector3d& q : points) {
      if ((p - q).head<2>().norm() < 0.12) far = false;
    }
    if (far) points.push_back(p);
  }

  const double speed = core::Uniform(rng, o.speed_min_mps, o.speed_max_mps);
  auto move_speed = [&](double factor) {
    return factor * speed * (1 + core::Uniform(rng, -o.speed_jitter, o.speed_jitter));
  };
  auto maybe_pause = [&](Timeline& tl, BoKind label, int group) {
    if (core::Bernoulli(rng, o.pause_probability)) {
      tl.Pause(core::Uniform(rng, 0.1, o.pause_max_s), label, group);
    }
  };

  const Eigen::Vector3d start(core::Uniform(rng, -0.1, 0.2), core::Uniform(rng, 0.1, 0.3),
                              core::Uniform(rng, 0.50, 0.56));
  Timeline tl(start, o.open_counts, o.rate_hz);
  tl.Pause(core::Uniform(rng, 0.2, 1.0), BoKind::kTransfer, 0);

  auto transfer = [&](const Eigen::Vector3d& target, int group) {
    const Eigen::Vector3d from = tl.position();
    if (core::Bernoulli(rng, o.one_axis_probability)) {
      // one axis group at a time: horizontal then vertical, or vertical then horizontal
      const bool horizontal_first = core::Bernoulli(rng, 0.5);
      Eigen::Vector3d corner = horizontal_first ? Eigen::Vector3d(target.x(), target.y(), from.z())
                                                : Eigen::Vector3d(from.x(), from.y(), target.z());
      tl.Move(corner, move_speed(1.0), BoKind::kTransfer, group);
      tl.Move(target, move_speed(1.0), BoKind::kTransfer, group);
    } else if (core::Bernoulli(rng, o.mid_transfer_stop_probability)) {
      const double f = core::Uniform(rng, 0.3, 0.7);
      tl.Move(from + f * (target - from), move_speed(1.0), BoKind::kTransfer, group);
      tl.Pause(core::Uniform(rng, 0.3, 1.0), BoKind::kTransfer, group);
      tl.Move(target, move_speed(1.0), BoKind::kTransfer, group);
    } else {
      tl.Move(target, move_speed(1.0), BoKind::kTransfer, group);
    }
    maybe_pause(tl, BoKind::kTransfer, group);
  };
  auto down_and_gripper = [&](const Eigen::Vector3d& point, BoKind op, double counts, int group) {
    const double h_approach = core::Uniform(rng, o.approach_height_min_m, o.approach_height_max_m);
    transfer(point + Eigen::Vector3d(0, 0, h_approach), group);
    tl.Move(point, move_speed(o.vertical_speed_factor), BoKind::kApproach, group);
    maybe_pause(tl, BoKind::kApproach, group);
    tl.set_bowl_grip(op == BoKind::kGrip ? 1 : 0);
    tl.Gripper(counts, core::Uniform(rng, o.grip_duration_min_s, o.grip_duration_max_s), op, group);
    maybe_pause(tl, op, group);
    const double h_depart = core::Uniform(rng, 0.04, 0.10);
    tl.Move(point + Eigen::Vector3d(0, 0, h_depart), move_speed(o.vertical_speed_factor),
            BoKind::kDepart, group);
    maybe_pause(tl, BoKind::kDepart, group);
  };
  for (int g = 0; g < o.manipulations; ++g) {
    const double closed = std::round(core::Uniform(rng, o.closed_counts_min, o.closed_counts_max));
    down_and_gripper(points[2 * g], BoKind::kGrip, closed, g);
    down_and_gripper(points[2 * g + 1], BoKind::kUngrip, o.open_counts, g);
  }

  // sample the timeline
  trace::Trace trace;
  trace.form = trace::TraceForm::kFull;
  const std::vector<Phase>& phases = tl.phases();
  const double dt = 1.0 / o.rate_hz;
  const double end = tl.end_time();
  size_t ph = 0;
  auto position_at = [&](double t, size_t index) {
    const Phase& p = phases[index];
    const double u = p.t1 > p.t0 ? (t - p.t0) / (p.t1 - p.t0) : 1.0;
    return Eigen::Vector3d(p.p0 + MinimumJerk(u) * (p.p1 - p.p0));
  };
  Eigen::Vector3d previous_clean = start;
  constexpr double kBowlCountsPerMps = 500.0;
  constexpr double kWidthPerCount = 0.08 / 4939.0;
  for (int k = 0;; ++k) {
    const double t = k / o.rate_hz;
    if (t > end + 1e-9) break;
    // a sample at a phase's end time still belongs to it (its end state), so signal changes
    // and labels agree: the first sample with a changed gripper reading is in the gripper phase
    while (ph + 1 < phases.size() && t > phases[ph].t1) ++ph;
    const Phase& p = phases[ph];
    const double u = p.t1 > p.t0 ? std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0) : 1.0;
    const Eigen::Vector3d clean = position_at(t, ph);
    trace::TraceSample s;
    s.t = t;
    const Eigen::Vector3d v = (clean - previous_clean) / dt;
    previous_clean = clean;
    for (int a = 0; a < 3; ++a) s.bowl[a] = std::round(v[a] * kBowlCountsPerMps);
    for (int a = 3; a < 6; ++a) s.bowl[a] = std::round(core::Normal(rng, 0.0, 0.5));
    s.bowl_grip = p.bowl_grip;
    for (int a = 0; a < 3; ++a) s.p_WT[a] = clean[a] + core::Normal(rng, 0.0, o.position_noise_m);
    s.q_WT = Eigen::Vector4d(0, 1, 0, 0);  // tool pointing down
    s.grip_counts = std::round(p.c0 + u * (p.c1 - p.c0));
    s.grip_width = s.grip_counts * kWidthPerCount;
    s.label = p.label;
    s.group = p.group;
    trace.samples.push_back(s);
  }

  trace::TraceMetadata& m = trace.metadata;
  m.scenario = "synthetic_pick_place";
  m.seed = seed;
  m.profile = "synthetic";
  m.robot = "kinematic";
  m.sample_rate_hz = o.rate_hz;
  m.setpoint_rate_hz = 0;
  m.extra["generator"] = "rpd::analysis::GenerateSyntheticTrace (kinematic minimum-jerk)";
  nlohmann::json objects = nlohmann::json::array();
  for (const Eigen::Vector3d& q : points) objects.push_back({q.x(), q.y(), q.z()});
  m.extra["object_positions"] = objects;
  return trace;
}

std::vector<Eigen::Vector3d> ObjectPositionsFromMetadata(const trace::TraceMetadata& metadata) {
  if (!metadata.extra.contains("object_positions")) {
    throw DataError("trace sidecar has no field 'object_positions' (needed by the foa segmenter)");
  }
  const nlohmann::json& list = metadata.extra["object_positions"];
  std::vector<Eigen::Vector3d> out;
  if (!list.is_array()) {
    throw DataError("trace sidecar field 'object_positions': expected a list of [x, y, z]");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& p = list[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number()) {
      throw DataError(fmt::format(
          "trace sidecar field 'object_positions'[{}]: expected [x, y, z] in metres; got {}", i,
          p.dump()));
    }
    out.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  }
  return out;
}

}  // namespace rpd::analysis
