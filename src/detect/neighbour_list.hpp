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
void update_neighbour_lists(World& w);

}  // namespace adem
