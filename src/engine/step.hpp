// engine/step.hpp -- one time step and the checks around it (physics.md §7).
#pragma once
#include "engine/world.hpp"

#include <string>

namespace adem {

// First detection, loads at rest, initial energy and the time-step check.
// Throws InstabilityError when dt is above the estimated limit and the scene
// did not set allow_unstable_dt.
void prepare(World& w);

// One central-difference step, t^n -> t^{n+1} (physics.md §7.1). Afterwards every
// quantity refers to t^{n+1}: positions, contact and bond states, loads (w.force); the
// stored velocities are v^{n+1/2}.
void advance(World& w);

// The velocity and spin at t^n, v^n = v^{n-1/2} + dt/2 a^n (physics.md §7.1).
Vec3 synchronous_velocity(const World& w, BallId i);
Vec3 synchronous_spin(const World& w, BallId i);

// physics.md §7.3: the per-body estimate and the body that sets it.
struct TimeStepEstimate {
    double dt = 0.0;          // [s]; infinite when nothing moves
    BallId ball = -1;         // the limiting ball
    bool rotation = false;    // limited by its rotation (true) or translation
    std::string describe() const;
};
TimeStepEstimate estimate_critical_time_step(const World& w);

// Energies at the current step [J].
struct Energies {
    double kinetic = 0.0;    // free balls, synchronous velocities v^n
    double stored = 0.0;     // contact and bond springs
};
Energies energies(const World& w);

// Stops the run (InstabilityError) on a non-finite state or an energy blow-up.
void check_energy(const World& w);

}  // namespace adem
