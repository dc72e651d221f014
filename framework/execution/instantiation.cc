#include "framework/execution/instantiation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "framework/world/relations.h"

namespace rpd::execution {

using language::Binding;
using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Term;

std::vector<Binding> Instantiations(const Condition& pre, const Binding& initial,
                                    const language::SymbolicState& state,
                                    std::size_t max_bindings) {
  language::UnifyOptions uo;
  uo.max_bindings = max_bindings;
  std::vector<Binding> bs;
  const Condition bound = language::Substitute(pre, initial);
  for (const Conjunction& d : bound.disjuncts()) {
    for (Binding& b : language::Unify(d, state, {}, uo)) {
      internal::MergeBinding(initial, &b);
      bs.push_back(std::move(b));
    }
  }
  std::sort(bs.begin(), bs.end(),
            [](const Binding& a, const Binding& b) { return language::CompareBindings(a, b) < 0; });
  bs.erase(std::unique(bs.begin(), bs.end(),
                       [](const Binding& a, const Binding& b) {
                         return language::CompareBindings(a, b) == 0;
                       }),
           bs.end());
  return bs;
}

namespace internal {

std::vector<Literal> AllLiterals(const Condition& c) {
  std::vector<Literal> out;
  for (const Conjunction& d : c.disjuncts()) out.insert(out.end(), d.begin(), d.end());
  return out;
}

}  // namespace internal

std::map<std::string, std::string> MapLoopVariables(const Condition& loop,
                                                    const language::Operator& body) {
  using internal::AllLiterals;
  std::vector<Literal> loop_lits = AllLiterals(loop);
  std::stable_partition(loop_lits.begin(), loop_lits.end(),
                        [](const Literal& l) { return !l.negated; });
  std::vector<Literal> body_lits = AllLiterals(body.pre);
  for (const auto& l : AllLiterals(body.post)) body_lits.push_back(l);
  std::map<std::string, std::string> map;
  std::set<std::string> used;
  for (const auto& l : loop_lits) {
    for (const auto& g : body_lits) {
      if (g.atom.predicate != l.atom.predicate || g.atom.args.size() != l.atom.args.size()) {
        continue;
      }
      bool compatible = true;
      for (size_t i = 0; i < l.atom.args.size() && compatible; ++i) {
        const Term& a = l.atom.args[i];
        const Term& b = g.atom.args[i];
        if (a.is_variable() != b.is_variable()) compatible = false;
        if (!a.is_variable() && !language::TermsMatch(a, b)) compatible = false;
      }
      if (!compatible) continue;
      for (size_t i = 0; i < l.atom.args.size(); ++i) {
        const Term& a = l.atom.args[i];
        const Term& b = g.atom.args[i];
        if (!a.is_variable() || map.count(a.name()) || used.count(b.name())) continue;
        map[a.name()] = b.name();
        used.insert(b.name());
      }
    }
  }
  return map;
}

namespace internal {

std::size_t ChooseIndex(std::size_t n, InstantiationPolicy policy, core::RandomGenerator* rng) {
  if (n <= 1 || policy != InstantiationPolicy::kRandom || rng == nullptr) return 0;
  return static_cast<std::size_t>(core::UniformInt(*rng, 0, static_cast<std::int64_t>(n) - 1));
}

void MergeBinding(const Binding& from, Binding* into) {
  for (const auto& [k, v] : from) into->emplace(k, v);
}

namespace {

// Where the group's object goes in compartment c: its place point when that is free, else the
// free spot nearest to it on the compartment's floor (a bin takes several parts: "any place in
// the bin will do"), searched on a 5 mm grid with the object's footprint, turned to `yaw`, inside
// the floor. The place point itself when nothing is free (the collision check then reports it).
Eigen::Vector3d FreePlaceIn(const world::World& w, const world::CompartmentRef& c,
                            const std::string& object, double yaw,
                            const world::RelationOptions& relations) {
  const Eigen::Vector3d place = c.PlacePose().position;
  const world::Object* obj = w.FindObject(object);
  if (obj == nullptr) return place;
  // the object at p, turned to yaw, collides with nothing but itself (space(type, p) for the
  // turned footprint)
  const auto fits = [&](const Eigen::Vector3d& p) {
    const world::Pose X_WO = world::Pose::FromYaw(p, yaw);
    for (const world::Object& other : w.objects()) {
      if (other.name == object) continue;
      if (world::CollidesWith(obj->shape, X_WO, other, relations)) return false;
    }
    return true;
  };
  if (fits(place)) return place;
  const world::Pose floor = c.FloorPose();
  const world::Aabb box = world::ComputeAabb(
      obj->shape, world::Pose::FromYaw(Eigen::Vector3d::Zero(), yaw - world::YawOf(floor)));
  const Eigen::Vector2d half = 0.5 * (box.max - box.min).head<2>();
  const Eigen::Vector2d room = 0.5 * c.compartment->size.head<2>() - half;
  if (room.minCoeff() < 0.0) return place;
  const double step = 0.005;
  std::optional<Eigen::Vector3d> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (double x = -room.x(); x <= room.x() + 1e-9; x += step) {
    for (double y = -room.y(); y <= room.y() + 1e-9; y += step) {
      Eigen::Vector3d p = floor * Eigen::Vector3d(x, y, 0.0);
      p.z() = place.z();
      const double d = (p - place).norm();
      if (d < best_distance && fits(p)) {
        best = p;
        best_distance = d;
      }
    }
  }
  return best ? *best : place;
}

// x wrapped into (-pi, pi]
double Wrap(double x) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(x, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

// x modulo a half turn, into (-pi/2, pi/2]
double WrapHalf(double x) {
  double a = Wrap(x);
  if (a > std::numbers::pi / 2) a -= std::numbers::pi;
  if (a <= -std::numbers::pi / 2) a += std::numbers::pi;
  return a;
}

double FirstReachable(const std::vector<double>& candidates,
                      const std::function<bool(double)>& reachable) {
  for (double c : candidates) {
    if (!reachable || reachable(c)) return c;
  }
  return candidates.front();
}

}  // namespace

double YawPeriod(const world::Shape& shape) {
  if (shape.kind != world::Shape::Kind::kBox) return 0.0;
  const double a = shape.size.x();
  const double b = shape.size.y();
  return std::abs(a - b) <= 1e-9 * std::max({1.0, a, b}) ? std::numbers::pi / 2 : std::numbers::pi;
}

std::vector<double> EquivalentYaws(double yaw, double period, double near, int count) {
  std::vector<double> out;
  if (period <= 0.0) {
    const int steps[] = {0, 1, -1, 2, -2, 3, -3, 4};
    for (int j : steps) out.push_back(Wrap(near + j * std::numbers::pi / 4));
  } else {
    const int n = std::max(1, int(std::lround(2.0 * std::numbers::pi / period)));
    for (int k = 0; k < n; ++k) out.push_back(Wrap(yaw + k * period));
    std::sort(out.begin(), out.end(), [&](double a, double b) {
      const double da = std::abs(Wrap(a - near));
      const double db = std::abs(Wrap(b - near));
      if (std::abs(da - db) > 1e-12) return da < db;
      return a < b;
    });
  }
  if (int(out.size()) > count) out.resize(std::max(1, count));
  return out;
}

GroupYaws ChooseGroupYaws(const world::Object& part, const DemoYaws& demo, double tool_yaw,
                          const std::function<bool(double)>& pick_reachable,
                          const std::function<bool(double)>& place_reachable) {
  const double period = YawPeriod(part.shape);
  const double part_now = world::YawOf(part.X_WO);
  GroupYaws y;
  // the grasp relative to the part as demonstrated, turned with the part
  y.grip = FirstReachable(
      EquivalentYaws(demo.tool_grip - demo.part_pick + part_now, period, tool_yaw), pick_reachable);
  // the part turns with the tool: placed at the demonstrated place yaw (modulo its period)
  y.release = FirstReachable(EquivalentYaws(y.grip + demo.part_place - part_now, period, y.grip),
                             place_reachable);
  y.pick_turn = WrapHalf(y.grip - demo.tool_grip);
  y.place_turn = WrapHalf(y.release - demo.tool_release);
  y.placed = Wrap(part_now + y.release - y.grip);
  return y;
}

Eigen::Vector3d TargetPlace(const world::World& w, const language::Operator& group,
                            const induction::KnowledgeGroup& kg, const Binding& gb,
                            const world::RelationOptions& relations) {
  const Condition post = language::Substitute(group.post, gb);
  const std::string object = gb.at(kg.object).name();
  std::optional<Eigen::Vector3d> place;
  for (const Literal& l : AllLiterals(post)) {
    if (l.negated || l.atom.args.size() != 2) continue;
    const Term& o = l.atom.args[0];
    if (o.is_variable() || o.name() != object) continue;
    const Term& t = l.atom.args[1];
    if (l.atom.predicate == "in" && t.is_symbol()) {
      if (auto c = w.FindCompartment(t.name())) {
        place = FreePlaceIn(w, *c, object, kg.place_yaw, relations);
      }
    }
  }
  if (!place) {
    for (const Literal& l : AllLiterals(post)) {
      if (l.negated || l.atom.predicate != "position" || l.atom.args.size() != 2) continue;
      if (l.atom.args[1].kind() == Term::Kind::kPosition && !l.atom.args[0].is_variable() &&
          l.atom.args[0].name() == object) {
        place = l.atom.args[1].position();
      }
    }
  }
  return place ? *place : kg.place;
}

}  // namespace internal
}  // namespace rpd::execution
