#include "framework/induction/forward_trace.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/literal_index.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

using language::Atom;
using language::Conjunction;
using language::Literal;
using language::Term;
using trace::BoKind;

Literal Pos(std::string predicate, std::vector<Term> args) {
  return Literal::Positive(Atom{std::move(predicate), std::move(args)});
}
Term Sym(const std::string& s) { return Term::Symbol(s); }
const std::string kManip(world::kManipulatorName);

bool Contains(const Conjunction& c, const Literal& l) {
  return std::any_of(c.begin(), c.end(), [&](const Literal& x) { return LiteralsMatch(x, l); });
}

void AddUnique(Conjunction* c, const Literal& l) {
  if (!Contains(*c, l)) c->push_back(l);
}

bool IsSpace(const Literal& l) {
  return l.atom.predicate == "space" && l.atom.args.size() == 2 &&
         l.atom.args[1].kind() == Term::Kind::kPosition;
}

bool SpacesOverlap(const Literal& a, const Literal& b, const SpaceOverlap& overlap) {
  if (!IsSpace(a) || !IsSpace(b)) return false;
  if (LiteralsMatch(a, b)) return true;
  if (!overlap) return false;
  return overlap(a.atom.args[0].name(), a.atom.args[1].position(), b.atom.args[0].name(),
                 b.atom.args[1].position());
}

Literal Space(const std::string& type, const Eigen::Vector3d& p) {
  return Pos("space", {Sym(type), Term::Position(p)});
}

// Where the held object comes to rest when released now: a part let go a few millimetres above
// its support falls onto it, so the place it needs free (space) is the resting one; where nothing
// is below, the release position itself.
Eigen::Vector3d RestPosition(const world::World& w, const world::Object& held,
                             const world::RelationOptions& ro) {
  const auto place = world::FindRestingPlace(w, held.name, held.X_WO, ro);
  return place ? place->X_WO.position : held.X_WO.position;
}

}  // namespace

std::string GroupName(int index) { return fmt::format("OG{}", index + 1); }

Conjunction Effects::Post() const {
  Conjunction out = add;
  for (const auto& d : del) out.push_back(Literal::Negative(d.atom));
  return out;
}

Effects Fuse(const Effects& first, const Effects& second, const SpaceOverlap& overlap) {
  // linear in the size of `first` (which grows when a whole demonstration is fused); each of
  // `first`'s lists is already free of duplicates and add and del are disjoint
  Effects out;
  out.pre = first.pre;
  for (const auto& p : second.pre) {
    if (!Contains(first.add, p) && !Contains(first.pre, p)) out.pre.push_back(p);
  }
  // adds of the first that the second does not undo
  out.add.reserve(first.add.size() + second.add.size());
  for (const auto& a : first.add) {
    const bool undone = std::any_of(second.del.begin(), second.del.end(), [&](const Literal& d) {
      return LiteralsMatch(a, d) || SpacesOverlap(a, d, overlap);
    });
    if (!undone && !Contains(second.add, a)) out.add.push_back(a);
  }
  for (const auto& a : second.add) AddUnique(&out.add, a);
  for (const auto& d : first.del) {
    if (!Contains(second.add, d) && !Contains(second.del, d)) out.del.push_back(d);
  }
  for (const auto& d : second.del) {
    // deleting what the first added: it was not there before the first (as far as the effects
    // tell), so the pair cancels; an atom both added and deleted by `second` counts as added
    if (!Contains(first.add, d) && !Contains(second.add, d)) AddUnique(&out.del, d);
  }
  return out;
}

GroupingResult FormObjectGroups(const std::vector<trace::DemoBo>& bos) {
  GroupingResult r;
  bool holding = false;
  bool open = false;
  bool after_ungrip = false;
  ObjectGroup g;
  auto fail = [&](size_t i, const std::string& what) {
    r.ok = false;
    r.reason = fmt::format("BO {} ({}): {}", i + 1, trace::FormatBo(bos[i]), what);
    r.groups.clear();
    return r;
  };
  for (size_t i = 0; i < bos.size(); ++i) {
    const int k = static_cast<int>(i);
    switch (bos[i].kind) {
      case BoKind::kTransfer:
      case BoKind::kApproach:
        if (after_ungrip) {
          // the depart after the ungrip is missing: close the group at the ungrip
          g.last_bo = k - 1;
          r.groups.push_back(g);
          open = false;
          after_ungrip = false;
        }
        if (!open) {
          g = ObjectGroup{};
          g.first_bo = k;
          g.grip_bo = -1;
          open = true;
        }
        break;
      case BoKind::kGrip:
        if (holding) return fail(i, "grip while the gripper already holds an object");
        if (!open || i == 0 || bos[i - 1].kind != BoKind::kApproach) {
          return fail(i, "grip without an approach before it");
        }
        holding = true;
        g.grip_bo = k;
        break;
      case BoKind::kUngrip:
        if (!holding) return fail(i, "ungrip with a free gripper");
        holding = false;
        g.ungrip_bo = k;
        after_ungrip = true;
        break;
      case BoKind::kDepart:
        if (holding) break;  // leaving the old place or an interaction
        // a free approach and depart without a grip (hovering) belong to the group they open
        if (open && !after_ungrip && g.grip_bo < 0 && i > 0 &&
            bos[i - 1].kind == BoKind::kApproach) {
          break;
        }
        if (!after_ungrip) return fail(i, "depart with a free gripper that follows no ungrip");
        g.last_bo = k;
        r.groups.push_back(g);
        open = false;
        after_ungrip = false;
        break;
    }
  }
  if (holding) {
    r.ok = false;
    r.reason = "the demonstration ends while the gripper holds an object";
    r.groups.clear();
    return r;
  }
  if (after_ungrip) {
    g.last_bo = static_cast<int>(bos.size()) - 1;
    r.groups.push_back(g);
  }
  r.ok = true;
  return r;
}

Conjunction ObjectRelations(const world::World& world, const std::string& object,
                            const world::RelationOptions& options) {
  Conjunction out;
  const world::Object& o = world.GetObject(object);
  const double base_z = o.X_WO.position.z();
  for (const auto& other : world.objects()) {
    if (other.name == object) continue;
    // IsOn needs the base within rest_tolerance of the other's top face: a cheap filter first
    if (std::abs(other.TopZ() - base_z) > 2 * options.rest_tolerance + 1e-6) continue;
    if (world::IsOn(world, object, other.name, options)) {
      out.push_back(Pos("on", {Sym(object), Sym(other.name)}));
    }
  }
  for (const auto& c : world.Compartments()) {
    // IsIn needs the footprint inside the region: skip regions far away horizontally
    const Eigen::Vector3d d = c.FloorPose().position - o.X_WO.position;
    if (d.head<2>().norm() > c.compartment->size.head<2>().norm() + 0.2) continue;
    if (world::IsIn(world, object, c.compartment->name, options)) {
      out.push_back(Pos("in", {Sym(object), Sym(c.compartment->name)}));
    }
  }
  out.push_back(Pos("type", {Sym(object), Sym(o.type)}));
  out.push_back(Pos("position", {Sym(object), Term::Position(o.X_WO.position)}));
  return out;
}

SpaceOverlap WorldSpaceOverlap(const world::World& world, const world::RelationOptions& options) {
  // the types' shapes are read once: World::TypeShape scans the objects for a type that is not
  // declared, and the backward trace asks for every pair of space atoms it compares
  auto types = std::make_shared<world::World>();
  for (const std::string& type : world.MovableTypes()) {
    if (const auto shape = world.TypeShape(type)) types->DeclareType(type, *shape);
  }
  return [types, options](std::string_view ta, const Eigen::Vector3d& pa, std::string_view tb,
                          const Eigen::Vector3d& pb) {
    const auto& known = types->declared_types();
    if (!known.count(std::string(ta)) || !known.count(std::string(tb))) return false;
    return world::SpaceRegionsOverlap(*types, ta, pa, tb, pb, options);
  };
}

double WorldSpaceReach(const world::World& world, const world::RelationOptions& options) {
  // overlapping regions have overlapping bounding boxes (world/shape.h: the test is exact for
  // upright shapes and falls back to the boxes otherwise), and a region of type T at p is T's
  // shape at Pose(p)
  double extent = 0.0;
  for (const std::string& type : world.MovableTypes()) {
    const auto shape = world.TypeShape(type);
    if (!shape) continue;
    const world::Aabb box = world::ComputeAabb(*shape, world::Pose());
    extent = std::max({extent, box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff()});
  }
  // regions overlap when they interpenetrate by more than the contact margin: a negative margin
  // lets them overlap that far apart
  return 2.0 * extent + std::max(0.0, -options.contact_margin) + 1e-3;
}

namespace {

std::string SupportOf(const Conjunction& relations) {
  for (const auto& l : relations) {
    if (l.atom.predicate == "in") return l.atom.args[1].name();
  }
  for (const auto& l : relations) {
    if (l.atom.predicate == "on") return l.atom.args[1].name();
  }
  return "";
}

// post order of the seed's Figure 10: position, on/in, type
Conjunction PostOrder(const Conjunction& relations) {
  Conjunction out;
  for (const auto& l : relations) {
    if (l.atom.predicate == "position") out.push_back(l);
  }
  for (const auto& l : relations) {
    if (l.atom.predicate == "on" || l.atom.predicate == "in") out.push_back(l);
  }
  for (const auto& l : relations) {
    if (l.atom.predicate == "type") out.push_back(l);
  }
  return out;
}

// Fuse(Fuse(Fuse(E1, E2), E3), ...) for the demonstration, kept in place with its literals
// indexed: a step costs the size of the group's effects (and a scan of the freed spaces still
// listed, for the overlap test), not that of everything fused so far. Gives exactly what folding
// Fuse gives (tests/induction/properties_test.cc compares them).
class FusedEffects {
 public:
  // `reach`: WorldSpaceReach's promise for `overlap`
  FusedEffects(const SpaceOverlap& overlap, double reach)
      : overlap_(overlap), reach_(reach), add_(reach) {}

  // *this = Fuse(*this, second, overlap)
  void Append(const Effects& second) {
    // the decisions that read `first` as it was before this step
    std::vector<char> new_pre(second.pre.size()), new_del(second.del.size());
    for (size_t i = 0; i < second.pre.size(); ++i) {
      new_pre[i] = !add_.Contains(second.pre[i]) && !pre_.Contains(second.pre[i]);
    }
    for (size_t i = 0; i < second.del.size(); ++i) {
      new_del[i] = !add_.Contains(second.del[i]) && !Contains(second.add, second.del[i]);
    }
    // adds of the first that the second undoes (a delete, an overlapping occupied place) or adds
    // again (it comes again in the second's order)
    for (const auto& d : second.del) {
      add_.Kill(d);
      if (!IsSpace(d)) continue;
      add_.ForEachLiveSpaceNear(d.atom.args[1].position(), reach_,
                                [&](const Literal& a) { return SpacesOverlap(a, d, overlap_); });
    }
    for (const auto& a : second.add) add_.Kill(a);
    for (const auto& x : second.add) del_.Kill(x);
    for (const auto& x : second.del) del_.Kill(x);
    for (size_t i = 0; i < second.pre.size(); ++i) {
      if (new_pre[i]) pre_.Push(second.pre[i]);
    }
    for (const auto& a : second.add) {
      if (!add_.Contains(a)) add_.Push(a);
    }
    for (size_t i = 0; i < second.del.size(); ++i) {
      if (new_del[i] && !del_.Contains(second.del[i])) del_.Push(second.del[i]);
    }
  }

  Effects Get() const { return Effects{pre_.Live(), add_.Live(), del_.Live()}; }

 private:
  // one list of Effects, with the removed literals marked
  class List {
   public:
    explicit List(double reach = std::numeric_limits<double>::infinity()) : spaces_(reach) {}
    bool Contains(const Literal& l) const {
      return index_.AnyMatch(
          l.atom, [&](uint32_t id) { return alive_[id] && items_[id].negated == l.negated; });
    }
    // removes every listed literal that matches l
    void Kill(const Literal& l) {
      index_.ForEachMatch(l.atom, [&](uint32_t id) {
        if (items_[id].negated == l.negated) alive_[id] = 0;
      });
    }
    // removes every listed space literal within `reach` of p for which remove(literal) is true
    template <class Remove>
    void ForEachLiveSpaceNear(const Eigen::Vector3d& p, double reach, Remove&& remove) {
      spaces_.ForEachNear(p, reach, [&](uint32_t id) {
        if (alive_[id] && remove(items_[id])) alive_[id] = 0;
      });
    }
    void Push(const Literal& l) {
      items_.push_back(l);
      const uint32_t id = static_cast<uint32_t>(items_.size() - 1);
      alive_.push_back(1);
      index_.Insert(&items_.back().atom, id);
      if (IsSpace(l)) spaces_.Insert(l.atom.args[1].position(), id);
    }
    Conjunction Live() const {
      Conjunction out;
      for (size_t i = 0; i < items_.size(); ++i) {
        if (alive_[i]) out.push_back(items_[i]);
      }
      return out;
    }

   private:
    std::deque<Literal> items_;  // stable addresses for the index
    std::vector<char> alive_;
    language::SpaceGrid spaces_;
    language::AtomIndex index_;
  };

  const SpaceOverlap& overlap_;
  double reach_;
  List pre_, add_, del_;
};

}  // namespace

ForwardTrace TraceForward(const world::World& initial, const std::vector<trace::DemoBo>& bos,
                          const std::vector<ObjectGroup>& groups, const ForwardOptions& options) {
  ForwardTrace ft;
  ft.final_world = initial;
  world::World& w = ft.final_world;
  const auto& ro = options.relations;
  const SpaceOverlap overlap = WorldSpaceOverlap(initial, ro);
  ft.bos.resize(bos.size());
  FusedEffects demonstration(overlap, WorldSpaceReach(initial, ro));
  auto fail = [&](size_t i, const std::string& what) {
    ft.ok = false;
    ft.reason = fmt::format("BO {} ({}): {}", i + 1, trace::FormatBo(bos[i]), what);
    ft.demonstration = demonstration.Get();
    return ft;
  };
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const ObjectGroup& span = groups[gi];
    GroupTrace gt;
    gt.name = GroupName(static_cast<int>(gi));
    gt.span = span;
    std::string object;
    bool at_rest = true;
    try {
      for (int i = span.first_bo; i <= span.last_bo; ++i) {
        const trace::DemoBo& bo = bos[i];
        Effects& e = ft.bos[i];
        const bool held = w.manipulator().held.has_value();
        switch (bo.kind) {
          case BoKind::kTransfer:
            w.SetToolPose(world::Pose::ToolDown(bo.p_end_W, bo.yaw));
            break;
          case BoKind::kApproach: {
            w.SetToolPose(world::Pose::ToolDown(bo.p_end_W, bo.yaw));
            if (!held) {
              if (i + 1 <= span.last_bo && bos[i + 1].kind == BoKind::kGrip) {
                const auto found = world::FindObjectAtTool(w, ro);
                if (!found) return fail(i, "no object between the jaws at the end of the approach");
                object = *found;
                e.pre = ObjectRelations(w, object, ro);
                e.add.push_back(Pos("enclosed", {Sym(object), Sym(kManip)}));
              }
            } else if (i + 1 <= span.last_bo && bos[i + 1].kind == BoKind::kUngrip) {
              const world::Object& o = w.GetObject(*w.manipulator().held);
              e.pre.push_back(Space(o.type, RestPosition(w, o, ro)));
            }
            break;
          }
          case BoKind::kGrip: {
            if (held) return fail(i, "grip while holding");
            if (object.empty()) return fail(i, "grip without an object between the jaws");
            const world::Object& o = w.GetObject(object);
            gt.object = object;
            gt.type = o.type;
            gt.X_WO_start = o.X_WO;
            gt.p_grip_W = bo.p_end_W;
            double width = bo.grip_width;
            if (!std::isfinite(width) && std::isfinite(bo.grip_counts)) {
              width = options.encoder.Width(bo.grip_counts);
            }
            gt.grip_counts =
                std::isfinite(bo.grip_counts) ? bo.grip_counts : options.encoder.Counts(width);
            const Conjunction relations = ObjectRelations(w, object, ro);
            gt.support_start = SupportOf(relations);
            gt.criterion.push_back(
                Pos("grip_counts", {Sym(object), Term::Number(std::round(gt.grip_counts))}));
            gt.criterion.push_back(
                Pos("grip_frame", {Sym(object), Term::FrameTerm(language::Frame{bo.p_end_W, {}})}));
            for (const auto& l : relations) gt.criterion.push_back(l);
            e.pre.push_back(Pos("enclosed", {Sym(object), Sym(kManip)}));
            e.add.push_back(Pos("holds", {Sym(kManip), Sym(object)}));
            w.Attach(object);
            if (std::isfinite(width)) {
              w.SetOpening(std::clamp(width, 0.0, w.manipulator().max_opening));
            }
            at_rest = true;
            break;
          }
          case BoKind::kDepart: {
            if (held && at_rest) {
              const world::Object& o = w.GetObject(*w.manipulator().held);
              const Eigen::Vector3d old = o.X_WO.position;
              Conjunction old_relations = ObjectRelations(w, o.name, ro);
              const std::string type = o.type;
              const std::string name = o.name;
              w.SetToolPose(world::Pose::ToolDown(bo.p_end_W, bo.yaw));
              e.pre.push_back(Pos("holds", {Sym(kManip), Sym(name)}));
              for (const auto& l : old_relations) {
                if (l.atom.predicate != "type") e.del.push_back(l);
              }
              const std::vector<std::string> ignore = {name};
              if (world::HasSpace(w, type, old, ro, ignore)) e.add.push_back(Space(type, old));
              at_rest = false;
            } else {
              w.SetToolPose(world::Pose::ToolDown(bo.p_end_W, bo.yaw));
              if (!held && !object.empty()) {
                e.del.push_back(Pos("enclosed", {Sym(object), Sym(kManip)}));
              }
            }
            break;
          }
          case BoKind::kUngrip: {
            if (!held) return fail(i, "ungrip with a free gripper");
            const std::string name = *w.manipulator().held;
            const world::Object& o = w.GetObject(name);
            e.pre.push_back(Pos("holds", {Sym(kManip), Sym(name)}));
            e.del.push_back(Pos("holds", {Sym(kManip), Sym(name)}));
            w.Detach();
            world::DropObject(w, name, ro);
            // the place it now occupies: where it came to rest (RestPosition's prediction)
            e.del.push_back(Space(o.type, o.X_WO.position));
            w.SetOpening(w.manipulator().max_opening);
            const Conjunction relations = ObjectRelations(w, name, ro);
            // the place depends on what it rests on when that is a movable object (stacking)
            for (const auto& l : relations) {
              if (l.atom.predicate != "on") continue;
              const world::Object* support = w.FindObject(l.atom.args[1].name());
              if (support && support->movable()) {
                e.pre.push_back(
                    Pos("position", {Sym(support->name), Term::Position(support->X_WO.position)}));
              }
            }
            gt.X_WO_end = w.GetObject(name).X_WO;
            gt.support_end = SupportOf(relations);
            e.add = PostOrder(relations);
            break;
          }
        }
      }
    } catch (const Error& error) {
      ft.ok = false;
      ft.reason = fmt::format("{}: {}", gt.name, error.what());
      ft.demonstration = demonstration.Get();
      return ft;
    }
    Effects fused;
    for (int i = span.first_bo; i <= span.last_bo; ++i) fused = Fuse(fused, ft.bos[i], overlap);
    // the seed's Figure 10 order: the new relations first, the freed space last
    std::stable_partition(fused.add.begin(), fused.add.end(),
                          [](const Literal& l) { return l.atom.predicate != "space"; });
    gt.effects = std::move(fused);
    demonstration.Append(gt.effects);
    ft.groups.push_back(std::move(gt));
  }
  ft.demonstration = demonstration.Get();
  ft.ok = true;
  return ft;
}

}  // namespace rpd::induction
