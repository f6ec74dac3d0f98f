// engine/schedule.cpp -- timed changes (engine/schedule.hpp).
#include "engine/schedule.hpp"

#include "engine/step.hpp"

#include <cmath>

namespace adem {

namespace {

void apply(const ScheduledChange& c, World& w)
{
    for (BallId i : c.balls) {
        require(i >= 0 && static_cast<std::size_t>(i) < w.balls.size(), "scheduled change of a ball that does not exist");
        Ball& b = w.balls[i];
        require(b.fixed || (!c.velocity && !c.spin), "scheduled velocity or spin of a free ball");
        if (c.velocity) b.velocity = *c.velocity;
        if (c.spin) b.spin = *c.spin;
        if (c.force) b.applied_force = *c.force;
        if (c.moment) b.applied_moment = *c.moment;
    }
    // After prepare() the net loads at t^n already hold the old applied loads: recompute
    // them so the kick at t^n and the energy ledger see the new ones.
    if (!c.balls.empty() && (c.force || c.moment)) refresh_body_loads(w);
    if (c.wall >= 0) {
        require(static_cast<std::size_t>(c.wall) < w.walls.size(), "scheduled change of a wall that does not exist");
        if (c.velocity) w.walls[c.wall].velocity = *c.velocity;
    }
}

}  // namespace

void apply_due(Schedule& s, World& w)
{
    const double due = w.time + 1e-9 * w.settings.dt;
    while (s.next < s.changes.size() && s.changes[s.next].time <= due) apply(s.changes[s.next++], w);
}

double application_time(double time, double dt) { return std::ceil(time / dt - 1e-9) * dt; }

}  // namespace adem
