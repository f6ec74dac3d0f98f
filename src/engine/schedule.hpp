// engine/schedule.hpp -- timed changes of prescribed motion and applied loads.
//
// A change applies between steps, at the first step boundary t^n >= its time: the
// velocity it sets on a prescribed ball or a wall is the motion over [t^n, t^{n+1}],
// so a reversal at t1 = k dt is a kink exactly on a step boundary (the trapezoidal
// Burger's update stays second order, theory.md §5.4). An applied load it sets is
// the load at t^n, used for the kick at t^n. The caller runs apply_due() before each
// advance(); the schedule is not part of the World.
#pragma once
#include "world/world.hpp"

#include <optional>
#include <vector>

namespace adem {

struct ScheduledChange {
    double time = 0.0;               // [s]
    std::size_t entry = 0;           // its index among the scene's [[schedule]] entries (for messages)
    std::vector<BallId> balls;       // balls it acts on (may be empty)
    int wall = -1;                   // wall it acts on (velocity only); -1: none
    std::optional<Vec3> velocity;    // prescribed balls and walls [m/s]
    std::optional<Vec3> spin;        // prescribed balls [rad/s]
    std::optional<Vec3> force;       // applied force of any ball [N]
    std::optional<Vec3> moment;      // applied moment of any ball [N m]
    std::optional<double> stress;    // new target of the wall's servo [Pa] (lab/lab_tests.hpp WallServo,
                                     // retarget(); apply_due() leaves it to the driver)
};

struct Schedule {
    std::vector<ScheduledChange> changes;   // sorted by time; equal times apply in list order
    std::size_t next = 0;                   // first change not yet applied
};

// Applies every change not yet applied whose time is <= w.time + 1e-9 dt (round-off
// of the summed time). Velocity or spin on a free ball is an invariant error.
void apply_due(Schedule& s, World& w);

// The step boundary at which a change at `time` applies: k dt with k = ceil(time/dt - 1e-9).
double application_time(double time, double dt);

}  // namespace adem
