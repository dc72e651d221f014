#pragma once

// Test worlds drawn from a scenario's variation ranges (datasets/README.md, `variations:`).
//
// The draw, in this order (each step's random numbers come from `rng` in file order, so a world
// depends only on the scenario and the generator's state):
//  1. grids: each container's slot grid gets rows x cols (rounded draws, redrawn until the slot
//     count lies in [min_slots, max_slots]); the grid keeps its centre and pitch and the body is
//     resized to keep its margin around the grid;
//  2. compartments: each is occupied with its probability;
//  3. objects that no variation moves keep their initial pose (`at:` follows a resized grid);
//     occupants of occupied compartments stand where they start if they start in it, else at the
//     compartment's place point (new objects of occupant_type are named <compartment>_occupant1);
//  4. placements, occupants of free compartments (free_region; removed without one), count copies
//     (named name_prefix + k) and distractors (name_prefix + k) are drawn from their regions: a
//     draw whose object would collide with an object already placed or would not rest on a surface
//     (FindRestingPlace within rest_tolerance of the drawn z) is redrawn, up to max_draws times.
// Counts are rounded to the nearest integer and clamped at 0. A count variation sets how many
// objects of its template's type the world holds (compartment occupants aside): the template and
// then the other objects of the type in world order are kept up to the count, the rest removed,
// and copies of the template (named name_prefix + k, default the type) make up any shortfall.

#include <cstdint>
#include <string>

#include "framework/core/random.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/world.h"

namespace rpd::world {

struct TestWorldOptions {
  /// Draws per object (and per grid) before giving up.
  int max_draws = 500;
  RelationOptions relations;
};

/// Draws one test world from `scenario`'s variations (the initial world when there are none).
/// Throws rpd::DataError when an object finds no free resting place in max_draws draws, a grid
/// variation names a container without a slot grid, or no grid size within the slot bounds is
/// drawn.
World SampleTestWorld(const Scenario& scenario, core::RandomGenerator& rng,
                      const TestWorldOptions& options = {});

/// "world<index>" (index from 0): the name of test world `index` of a world seed.
std::string TestWorldName(int index);

/// Test world `index` of `world_seed`: SampleTestWorld on the stream
/// core::DeriveStream(world_seed, TestWorldName(index), "test_world"). The one way test worlds are
/// drawn: an experiment trial scores on worlds 0..N-1 of its world seed
/// (experiment::TrialWorldSeed), `rpd worlds --seed K --count N` writes worlds 0..N-1 of K, and
/// `rpd world sample --seed K --index I` world I of K. Throws what SampleTestWorld throws.
World DrawTestWorld(const Scenario& scenario, std::uint64_t world_seed, int index,
                    const TestWorldOptions& options = {});

}  // namespace rpd::world
