// detect/neighbour_list.hpp -- stage 1: which pairs can touch before the next rebuild.
//
// A cell grid (cell edge = largest diameter + skin) finds every ball pair whose
// gap is below the skin in O(N); the list is rebuilt only when some ball has
// moved more than half the skin (or a wall plus a ball more than the skin).
// Existing pairs keep their state across rebuilds; pairs that leave the list are
// apart by more than the skin, so their contact state is already empty.
#pragma once
#include "world/world.hpp"

#include <utility>
#include <vector>

namespace adem {

// All pairs (a < b) with |x_b - x_a| < r_a + r_b + skin, sorted; the search on `threads`
// threads gives the same list.
std::vector<std::pair<BallId, BallId>> find_close_pairs(const std::vector<Ball>& balls, double skin, int threads = 1);

// True when the list of `w` may have missed a pair since its last rebuild.
bool detection_is_stale(const World& w);

// Rebuild the ball-ball set of the scene's law (w.contacts or w.burgers_contacts) and w.wall_contacts, keeping the state of pairs that stay.
// With Settings::bond_only the ball-ball set leaves out every bonded pair (theory.md §6.3).
void update_neighbour_lists(World& w);

// Settings::bond_only (theory.md §6.3): remove the bonded pairs from the ball-ball set (after
// bonds were made), or add fresh contacts for pairs whose bonds just broke (sorted (a, b),
// a < b; a pair already in the set is left as it is). Both mark the set's term lists stale.
void drop_bonded_contacts(World& w);
void add_fresh_contacts(World& w, const std::vector<std::pair<BallId, BallId>>& pairs);

}  // namespace adem
