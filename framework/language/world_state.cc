#include "framework/language/world_state.h"

namespace rpd::language {

SymbolicState StateOf(const world::World& world, const world::RelationOptions& options) {
  SymbolicState state(world::ExtractRelations(world, options));
  state.SetEvaluator("space", [&world, options](const Atom& a) {
    if (a.args.size() != 2 || !a.args[0].is_symbol() || a.args[1].kind() != Term::Kind::kPosition) {
      return false;
    }
    if (!world.TypeShape(a.args[0].name())) return false;
    return world::HasSpace(world, a.args[0].name(), a.args[1].position(), options);
  });
  return state;
}

}  // namespace rpd::language
