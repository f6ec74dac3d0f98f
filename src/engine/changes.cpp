// engine/changes.cpp -- see changes.hpp.
#include "engine/changes.hpp"

namespace adem {

void request_detection(World& w) { w.needs_detection = true; }

void request_preparation(World& w)
{
    w.needs_detection = true;
    w.prepared = false;
}

void forget_pairs(World& w)
{
    w.contacts.clear();
    w.burgers_contacts.clear();
    w.wall_contacts.clear();
    w.needs_detection = true;
    w.prepared = false;
}

void remove_wall(World& w, int k)
{
    w.walls.erase(w.walls.begin() + k);
    std::vector<WallPair<LinearContact>> kept;
    for (auto c : w.wall_contacts) {
        if (c.wall == k) continue;
        if (c.wall > k) --c.wall;
        kept.push_back(c);
    }
    w.wall_contacts = std::move(kept);   // still sorted by (wall, ball)
    if (!w.wall_points_at_detection.empty())
        w.wall_points_at_detection.erase(w.wall_points_at_detection.begin() + k);
    w.needs_detection = true;
}

void restart_at_rest(World& w)
{
    for (Ball& b : w.balls) {
        b.velocity = Vec3::Zero();
        b.spin = Vec3::Zero();
    }
    for (Wall& wall : w.walls) wall.velocity = Vec3::Zero();
    w.time = 0.0;
    w.step = 0;
    w.energy = {};
    w.breakages.clear();
    w.prepared = false;
    w.needs_detection = true;
}

}  // namespace adem
