// engine/changes.hpp -- changes to a World between steps, made by code outside the engine
// (specimen preparation, tests): the engine keeps its own bookkeeping (neighbour lists,
// preparation) consistent with them.
#pragma once
#include "world/world.hpp"

namespace adem {

// The bodies changed in a way the neighbour lists cannot follow (balls added, replaced or
// resized beyond the skin); the next step rebuilds them.
void request_detection(World& w);

// The bodies and pair states stay, but the next run starts with prepare() again: neighbour
// lists, the time step from the rule of Settings, the loads and the energy ledger's start.
void request_preparation(World& w);

// Ball ids changed (balls replaced by clumps): every pair and its state is dropped, the
// lists are rebuilt and the World must be prepared again.
void forget_pairs(World& w);

// Removes wall k (e.g. the mould before an unconfined test): its contacts go, the other
// walls' contacts keep their states with their indices renumbered.
void remove_wall(World& w, int k);

// Velocities, spins and wall velocities zero, time and step 0, energy ledger and breakage
// log empty, neighbour lists stale: a new start, prepare() runs again.
void restart_at_rest(World& w);

}  // namespace adem
