#pragma once

// The symbolic state of a geometric world (DESIGN.md section 5: nothing symbolic is stored that
// geometry can decide).
//   in:  a world (world::World) and the relation tolerances (world::RelationOptions);
//   out: a SymbolicState holding the world's extracted relations (world::ExtractRelations), with
//        `space(T, p)` for a known type T at any place p decided from the geometry when a query
//        asks (world::HasSpace), not only at the places the relations list.
// What induction, execution and the plan check unify their conditions with.

#include "framework/language/symbolic_state.h"
#include "framework/world/relations.h"
#include "framework/world/world.h"

namespace rpd::language {

/// The symbolic state of `world` (see the file comment). `world` must outlive the state.
SymbolicState StateOf(const world::World& world, const world::RelationOptions& options = {});

}  // namespace rpd::language
