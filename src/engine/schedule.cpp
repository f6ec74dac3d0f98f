// engine/schedule.cpp -- timed changes (engine/schedule.hpp).
#include "engine/schedule.hpp"

#include <cmath>

namespace adem {

namespace {

double sign(double x) { return (x > 0.0) - (x < 0.0); }

// After prepare() the net load at t^n (stage 4b of step.cpp, physics.md §7.4) already
// holds the old applied load; recompute it for ball i so the kick at t^n and the
// energy ledger both see the new one.
void refresh_net_load(World& w, BallId i)
{
    if (!w.prepared || w.net_force.size() != w.balls.size()) return;   // prepare() will compute it
    const Ball& b = w.balls[i];
    if (b.fixed) return;
    Vec3 f = w.force[i] + b.mass * w.settings.gravity + b.applied_force;
    Vec3 m = w.moment[i] + b.applied_moment;
    const double alpha = w.settings.local_damping;
    if (alpha > 0.0)
        for (int d = 0; d < 3; ++d) {
            f[d] -= alpha * std::abs(f[d]) * sign(b.velocity[d]);
            m[d] -= alpha * std::abs(m[d]) * sign(b.spin[d]);
        }
    w.net_force[i] = f;
    w.net_moment[i] = m;
}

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
        if (c.force || c.moment) refresh_net_load(w, i);
    }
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
