#include "framework/execution/instantiation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "framework/execution/backend.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/world/fact.h"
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

// Free places keep this far from a compartment's walls (metres): a part placed a little off
// still lies inside.
constexpr double kPlaceInset = 0.002;
// and this far from other objects (metres): in a compartment (packed) and on a support (room
// to spare; the simulated release lands a few millimetres off the target)
constexpr double kPlaceClearance = 0.001;
constexpr double kSupportClearance = 0.004;

// The shape a free spot must have room for: the object as it will be released (turned to `yaw`
// about world z, the demonstrated place yaw the tool sets it down with: ChooseGroupYaws), as an
// upright box around its footprint (a cylinder stays one), grown by `clearance`; the type's shape
// when no object is named.
std::optional<world::Shape> PlacingShape(const world::World& w, const std::string& object,
                                         const std::string& type, double yaw, double clearance) {
  const world::Object* obj = object.empty() ? nullptr : w.FindObject(object);
  std::optional<world::Shape> shape = obj != nullptr ? obj->shape : w.TypeShape(type);
  if (!shape) return std::nullopt;
  if (shape->kind == world::Shape::Kind::kCylinder) {
    return world::Shape::Cylinder(shape->radius + clearance, shape->height);
  }
  const world::Pose X(Eigen::Vector3d::Zero(),
                      Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
  const world::Aabb box = world::ComputeAabb(*shape, X);
  return world::Shape::Box(box.max.x() - box.min.x() + 2 * clearance,
                           box.max.y() - box.min.y() + 2 * clearance, shape->Height());
}

bool Room(const world::World& w, const world::Shape& shape, const Eigen::Vector3d& p,
          const std::string& object, const world::RelationOptions& relations) {
  const world::Pose X_WO(p);
  for (const world::Object& o : w.objects()) {
    if (o.name == object) continue;
    if (world::CollidesWith(shape, X_WO, o, relations)) return false;
  }
  return true;
}

// The free spot nearest to `seed` for `shape` on a grid over a rectangle (`X_WF` its
// centre, `half_size` its half size) with the shape's footprint inside, at height z.
// Compartments are searched on a 2.5 mm grid, supports (larger) on a 5 mm one.
constexpr double kFineStep = 0.0025;
constexpr double kCoarseStep = 0.005;

// the grid's values along one axis: -r, -r + step, ..., and r itself (the far edge)
std::vector<double> GridAxis(double r, double step) {
  std::vector<double> v;
  for (double x = -r; x < r - 1e-9; x += step) v.push_back(x);
  v.push_back(r);
  return v;
}

// p's footprint centre within `room` (half sizes) of the rectangle centred at X_WF
bool InRoom(const world::Pose& X_WF, const Eigen::Vector2d& room, const Eigen::Vector3d& p) {
  const Eigen::Vector3d local = X_WF.Inverse() * Eigen::Vector3d(p.x(), p.y(), X_WF.position.z());
  return std::abs(local.x()) <= room.x() + 1e-9 && std::abs(local.y()) <= room.y() + 1e-9;
}
std::optional<Eigen::Vector3d> FreeSpot(const world::World& w, const std::string& object,
                                        const world::Shape& shape, const world::Pose& X_WF,
                                        const Eigen::Vector2d& half_size, double z,
                                        const Eigen::Vector3d& seed, double step,
                                        const world::RelationOptions& relations) {
  const world::Aabb box = world::ComputeAabb(shape, world::Pose(Eigen::Vector3d::Zero()));
  const Eigen::Vector2d room = half_size - 0.5 * (box.max - box.min).head<2>();
  if (room.minCoeff() < 0.0) return std::nullopt;
  std::vector<std::pair<double, Eigen::Vector3d>> spots;
  // the seed itself first when the shape fits there (the demonstrated place on a support)
  if (InRoom(X_WF, room, seed)) spots.push_back({0.0, Eigen::Vector3d(seed.x(), seed.y(), z)});
  for (double x : GridAxis(room.x(), step)) {
    for (double y : GridAxis(room.y(), step)) {
      Eigen::Vector3d p = X_WF * Eigen::Vector3d(x, y, 0.0);
      p.z() = z;
      spots.push_back({(p - seed).norm(), p});
    }
  }
  std::stable_sort(spots.begin(), spots.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, p] : spots) {
    if (Room(w, shape, p, object, relations)) return p;
  }
  return std::nullopt;
}

// the free spot in/on the compartment or fixed object `where`: a compartment that takes one such
// part (a slot) gives its place point when free; a larger one (a bin) is packed from its floor's
// corner nearest to `seed`; a support's top face gives the spot nearest to `seed`; the part turned
// to `yaw` (PlacingShape)
std::optional<Eigen::Vector3d> FreeSpotAt(const world::World& w, const std::string& where,
                                          const std::string& object, const std::string& type,
                                          double yaw, const Eigen::Vector3d& seed,
                                          const world::RelationOptions& relations) {
  const bool compartment = w.FindCompartment(where).has_value();
  const std::optional<world::Shape> shape =
      PlacingShape(w, object, type, yaw, compartment ? kPlaceClearance : kSupportClearance);
  if (!shape) return std::nullopt;
  const world::Aabb own = world::ComputeAabb(*shape, world::Pose(Eigen::Vector3d::Zero()));
  const Eigen::Vector2d size = (own.max - own.min).head<2>();
  if (auto c = w.FindCompartment(where)) {
    const world::Pose floor = c->FloorPose();
    const Eigen::Vector3d place = c->PlacePose().position;
    const Eigen::Vector2d half =
        0.5 * c->compartment->size.head<2>() - Eigen::Vector2d::Constant(kPlaceInset);
    if ((2.0 * half - size).maxCoeff() < size.minCoeff()) {
      if (Room(w, *shape, place, object, relations)) return place;
      return FreeSpot(w, object, *shape, floor, half, place.z(), place, kFineStep, relations);
    }
    const Eigen::Vector3d local = floor.Inverse() * seed;
    const Eigen::Vector2d room = half - 0.5 * size;
    const Eigen::Vector3d corner =
        floor * Eigen::Vector3d(local.x() < 0 ? -room.x() : room.x(),
                                local.y() < 0 ? -room.y() : room.y(), 0.0);
    return FreeSpot(w, object, *shape, floor, half, place.z(), corner, kFineStep, relations);
  }
  const world::Object* support = w.FindObject(where);
  if (support == nullptr || support->movable()) return std::nullopt;
  const world::Aabb box = world::ComputeAabb(support->shape, support->X_WO);
  const Eigen::Vector3d centre(0.5 * (box.min.x() + box.max.x()), 0.5 * (box.min.y() + box.max.y()),
                               box.max.z());
  return FreeSpot(w, object, *shape, world::Pose(centre), 0.5 * (box.max - box.min).head<2>(),
                  box.max.z(), seed, kCoarseStep, relations);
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

std::string GroupObject(const induction::KnowledgeGroup& kg, const Binding& gb) {
  const auto bound = gb.find(kg.object);
  return bound == gb.end() ? kg.object : bound->second.name();
}

std::optional<Eigen::Vector3d> NextToPlace(const world::World& w, const std::string& object,
                                           const std::string& type, double yaw,
                                           const std::string& beside_name,
                                           const Eigen::Vector3d& offset,
                                           const world::RelationOptions& relations,
                                           const PlaceSearch& search, std::string* reason) {
  const auto fail = [&](std::string why) -> std::optional<Eigen::Vector3d> {
    if (reason != nullptr) *reason = std::move(why);
    return std::nullopt;
  };
  if (beside_name == object) {
    return fail(fmt::format("{} cannot be put next to itself", object));
  }
  const world::Object* beside = w.FindObject(beside_name);
  if (beside == nullptr || !beside->movable()) {
    return fail(fmt::format("no object {} to put {} next to", beside_name, object));
  }
  const std::optional<world::RestingPlace> rest =
      world::FindRestingPlace(w, beside_name, beside->X_WO, relations);
  if (!rest)
    return fail(fmt::format("{} rests on nothing to put {} next to it", beside_name, object));
  // the surface S: a compartment's floor (inside its walls) or an object's top face
  const std::string& where = rest->support;
  const std::optional<world::CompartmentRef> compartment =
      rest->in_compartment ? w.FindCompartment(where) : std::nullopt;
  world::Pose X_WF;
  Eigen::Vector2d half;
  double z = 0.0;
  double step = kCoarseStep;
  double clearance = kSupportClearance;
  if (compartment) {
    X_WF = compartment->FloorPose();
    half = 0.5 * compartment->compartment->size.head<2>() - Eigen::Vector2d::Constant(kPlaceInset);
    z = X_WF.position.z();
    step = kFineStep;
    clearance = kPlaceClearance;
  } else {
    const world::Object* s = w.FindObject(where);
    if (s == nullptr) return fail(fmt::format("no support {} under {}", where, beside_name));
    const world::Aabb box = world::ComputeAabb(s->shape, s->X_WO);
    X_WF = world::Pose(Eigen::Vector3d(0.5 * (box.min.x() + box.max.x()),
                                       0.5 * (box.min.y() + box.max.y()), box.max.z()));
    half = 0.5 * (box.max - box.min).head<2>();
    z = box.max.z();
  }
  const world::Object* obj = object.empty() ? nullptr : w.FindObject(object);
  const std::optional<world::Shape> own =
      obj != nullptr ? std::optional(obj->shape) : w.TypeShape(type);
  const std::optional<world::Shape> shape = PlacingShape(w, object, type, yaw, clearance);
  if (!own || !shape) return fail(fmt::format("no shape for {}", object.empty() ? type : object));
  const world::Aabb box = world::ComputeAabb(*shape, world::Pose(Eigen::Vector3d::Zero()));
  const Eigen::Vector2d room = half - 0.5 * (box.max - box.min).head<2>();
  const std::string what = fmt::format("next to {} on / in {}", beside_name, where);
  if (room.minCoeff() < 0.0) return fail(fmt::format("{} does not fit {}", object, what));
  // candidates: the demonstrated spot, then the grid by distance from it
  const Eigen::Vector3d seed(beside->X_WO.position.x() + offset.x(),
                             beside->X_WO.position.y() + offset.y(), z);
  const auto next_to = [&](const Eigen::Vector3d& p) {
    return world::FootprintGap(*own, world::Pose::FromYaw(p, yaw), beside->shape, beside->X_WO) <=
           world::kNextToDistance + 1e-9;
  };
  std::vector<std::pair<double, Eigen::Vector3d>> spots;
  for (double x : GridAxis(room.x(), step)) {
    for (double y : GridAxis(room.y(), step)) {
      Eigen::Vector3d p = X_WF * Eigen::Vector3d(x, y, 0.0);
      p.z() = z;
      if (next_to(p)) spots.push_back({(p - seed).norm(), p});
    }
  }
  std::stable_sort(spots.begin(), spots.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (InRoom(X_WF, room, seed) && next_to(seed)) spots.insert(spots.begin(), {0.0, seed});
  int unreachable = 0;
  for (size_t i = 0; i < spots.size();) {
    // the run of equally distant candidates from i, in an order drawn from the stream
    size_t j = i + 1;
    while (j < spots.size() && spots[j].first - spots[i].first <= 1e-9) ++j;
    if (search.rng != nullptr && j - i > 1) {
      core::Shuffle(*search.rng, spots.begin() + static_cast<std::ptrdiff_t>(i),
                    spots.begin() + static_cast<std::ptrdiff_t>(j));
    }
    for (; i < j; ++i) {
      const Eigen::Vector3d& p = spots[i].second;
      if (!Room(w, *shape, p, object, relations)) continue;
      if (search.reachable && !search.reachable(p)) {
        ++unreachable;
        continue;
      }
      return p;
    }
  }
  if (unreachable > 0) {
    return fail(
        fmt::format("no place for {} {} that the robot reaches (within {:.0f} mm of it; "
                    "{} free ones out of reach)",
                    object, what, world::kNextToDistance * 1000.0, unreachable));
  }
  return fail(fmt::format("no free place for {} {} (within {:.0f} mm of it)", object, what,
                          world::kNextToDistance * 1000.0));
}

bool ReleaseReachable(const robot::RobotModel& robot, const language::Operator& group,
                      const induction::KnowledgeGroup& kg, const world::Shape& part,
                      const Eigen::Vector3d& place) {
  const std::vector<language::Operator>& body = group.body;
  int grip = -1;
  for (size_t k = 0; k < body.size() && grip < 0; ++k) {
    if (body[k].kind == language::Operator::Kind::kBasic &&
        body[k].basic.kind == trace::BoKind::kGrip) {
      grip = static_cast<int>(k);
    }
  }
  std::vector<Eigen::Vector3d> targets;
  double demo_yaw = 0.0;  // the demonstrated tool yaw at the release (the last frame before it)
  bool after_transfer = false;
  bool released = false;
  for (size_t k = 0; k < body.size(); ++k) {
    if (body[k].kind != language::Operator::Kind::kBasic) continue;
    const language::BasicOperation& b = body[k].basic;
    if (grip >= 0 && int(k) > grip && b.kind == trace::BoKind::kTransfer) after_transfer = true;
    if (grip >= 0 && int(k) > grip && b.kind == trace::BoKind::kUngrip) released = true;
    if (!b.is_motion() || b.destination.kind() != Term::Kind::kFrame) continue;
    const language::Frame& f = b.destination.frame();
    if (!released) {
      demo_yaw = f.q_WT ? world::YawOf(world::Pose(f.p_WT, f.q_WT->normalized())) : 0.0;
    }
    if (after_transfer && b.kind == trace::BoKind::kApproach) {
      targets.push_back(f.p_WT - kg.place + place);
    }
  }
  if (targets.empty()) return true;
  for (double yaw : EquivalentYaws(demo_yaw, YawPeriod(part), demo_yaw, 4)) {
    bool all = true;
    for (const Eigen::Vector3d& t : targets) {
      if (!robot::SolveIk(robot, IsometryOf(world::Pose::ToolDown(t, yaw)), robot.home).ok()) {
        all = false;
        break;
      }
    }
    if (all) return true;
  }
  return false;
}

std::optional<Eigen::Vector3d> MeaningPlace(const world::World& w, const language::Operator& group,
                                            const induction::KnowledgeGroup& kg, const Binding& gb,
                                            const std::string& previous,
                                            const world::RelationOptions& relations,
                                            std::string* reason, const PlaceSearch& search) {
  if (kg.place_meaning.empty()) return TargetPlace(w, group, kg, gb, relations);
  if (kg.place_meaning == "point") return kg.place;
  const std::string object = GroupObject(kg, gb);
  if (kg.place_meaning == "free") {
    // the support / compartment of the postcondition (a loop's slot bound), the reference first
    std::vector<std::string> where;
    for (const Literal& l : AllLiterals(language::Substitute(group.post, gb))) {
      if (l.negated || l.atom.args.size() != 2 || !l.atom.args[1].is_symbol() ||
          l.atom.args[0].is_variable() || l.atom.args[0].name() != object) {
        continue;
      }
      if (l.atom.predicate != "in" && l.atom.predicate != "on") continue;
      const std::string x = l.atom.args[1].name();
      if (x == kg.place_reference) {
        where.insert(where.begin(), x);
      } else if (l.atom.predicate == "in" && w.FindCompartment(x)) {
        where.insert(where.begin(), x);  // a compartment bound by a loop (a pallet's slot)
      } else {
        where.push_back(x);
      }
    }
    if (where.empty()) where.push_back(kg.place_reference);
    const world::Object* obj = w.FindObject(object);
    const std::string type = obj != nullptr ? obj->type : kg.type;
    if (auto p = FreeSpotAt(w, where.front(), object, type, kg.place_yaw, kg.place, relations)) {
      return p;
    }
    if (reason != nullptr) {
      *reason =
          fmt::format("{}: no free place for {} on / in {}", group.name, object, where.front());
    }
    return std::nullopt;
  }
  // on_top, next_to
  const std::string ref =
      kg.place_reference == "previous" || kg.place_reference.empty()
          ? previous
          : (gb.count(kg.place_reference) ? gb.at(kg.place_reference).name() : kg.place_reference);
  if (kg.place_meaning == "next_to") {
    if (ref.empty() || w.FindObject(ref) == nullptr) {
      if (reason != nullptr) {
        *reason =
            fmt::format("{}: no object placed before {} to put it next to", group.name, object);
      }
      return std::nullopt;
    }
    const world::Object* obj = w.FindObject(object);
    std::string why;
    auto p = NextToPlace(w, object, obj != nullptr ? obj->type : kg.type, kg.place_yaw, ref,
                         kg.place_offset, relations, search, &why);
    if (!p && reason != nullptr) *reason = fmt::format("{}: {}", group.name, why);
    return p;
  }
  const world::Object* below = ref.empty() ? nullptr : w.FindObject(ref);
  if (below == nullptr) {
    if (reason != nullptr) {
      *reason = fmt::format("{}: no object placed before {} to put it on", group.name, object);
    }
    return std::nullopt;
  }
  Eigen::Vector3d p = below->X_WO.position;
  p.z() = below->TopZ();
  p += kg.place_offset;
  const world::Object* obj = w.FindObject(object);
  const std::vector<std::string> ignore = {object};
  if (obj != nullptr && !world::HasSpace(w, obj->type, p, relations, ignore)) {
    if (reason != nullptr) {
      *reason = fmt::format("{}: no room for {} on top of {} at {} mm", group.name, object, ref,
                            world::FormatPositionMm(p));
    }
    return std::nullopt;
  }
  return p;
}

Condition RestatePlaces(const Condition& pre, const std::vector<induction::KnowledgeGroup>& groups,
                        const world::World& w, const world::RelationOptions& relations) {
  std::vector<Conjunction> out;
  for (const Conjunction& d : pre.disjuncts()) {
    Conjunction c;
    for (Literal l : d) {
      bool drop = false;
      if (!l.negated && l.atom.predicate == "space" && l.atom.args.size() == 2 &&
          l.atom.args[1].kind() == Term::Kind::kPosition) {
        for (const auto& kg : groups) {
          if (kg.place_meaning != "free" && kg.place_meaning != "on_top" &&
              kg.place_meaning != "next_to") {
            continue;
          }
          if ((l.atom.args[1].position() - kg.place).norm() > world::kPositionTolerance) continue;
          if (l.atom.args[0].is_symbol() && l.atom.args[0].name() != kg.type) continue;
          if (kg.place_meaning == "on_top" || kg.place_meaning == "next_to") {
            drop = true;
          } else if (auto p = FreeSpotAt(w, kg.place_reference, "", kg.type, kg.place_yaw, kg.place,
                                         relations)) {
            l.atom.args[1] = Term::Position(*p);
          }
          break;
        }
      }
      if (!drop) c.push_back(std::move(l));
    }
    out.push_back(std::move(c));
  }
  return Condition::FromDisjuncts(std::move(out));
}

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
  const std::string object = GroupObject(kg, gb);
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
