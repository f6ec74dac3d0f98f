// engine/step.hpp -- one time step and the checks around it (theory.md §7).
#pragma once
#include "world/world.hpp"

#include <stdexcept>
#include <string>

namespace adem {

// Thrown by prepare() when Settings::dt_safety is set but nothing moves or has a spring,
// so there is no estimate to take a fraction of.
class NoTimeStepEstimate : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// First detection, the time step from the rule of Settings (dt_fixed, or dt_safety x the
// estimate), loads at rest, initial energy and the time-step check. Throws
// InstabilityError when dt is above the estimated limit and the scene did not set
// allow_unstable_dt, NoTimeStepEstimate as above.
void prepare(World& w);

// One central-difference step, t^n -> t^{n+1} (theory.md §7.1). Afterwards every
// quantity refers to t^{n+1}: positions, contact and bond states, loads (w.force); the
// stored velocities are v^{n+1/2}.
void advance(World& w);

// Recomputes the net loads at t^n (gravity, applied loads, local damping; clumps' totals)
// from the contact loads already in w.force / w.moment: after a change of applied loads
// between steps (engine/schedule.hpp), so the next kick and the energy ledger see it.
void refresh_body_loads(World& w);

// The velocity and spin at t^n, v^n = v^{n-1/2} + dt/2 a^n (theory.md §7.1); a clump's
// pebble moves with its clump: v_p^n = V^n + omega^n x (x_p - X) (theory.md §7.2).
Vec3 synchronous_velocity(const World& w, BallId i);
Vec3 synchronous_spin(const World& w, BallId i);

// A clump at t^n: V^n = V^{n-1/2} + dt/2 F^n/M, L^n = L^{n-1/2} + dt/2 M^n,
// omega^n = omega(q^n, L^n) (theory.md §7.2).
Vec3 clump_synchronous_velocity(const World& w, int c);
Vec3 clump_synchronous_angular_momentum(const World& w, int c);
Vec3 clump_synchronous_spin(const World& w, int c);

// theory.md §7.3: the per-body estimate and the body that sets it.
struct TimeStepEstimate {
    double dt = 0.0;          // [s]; infinite when nothing moves
    BallId ball = -1;         // the limiting ball (a clump: -1)
    bool rotation = false;    // limited by its rotation (true) or translation
    int clump = -1;           // the limiting clump
    std::string describe() const;
};
TimeStepEstimate estimate_critical_time_step(const World& w);

// dt = Settings::dt_safety x the estimate of the World as it is now (theory.md §7.3): the
// rule prepare() and every rebuild of a World with dt_follows_estimate apply, for code that
// changes the bodies between steps (packing grows the balls). Leaves dt unchanged when
// there is no finite estimate; returns the estimate.
TimeStepEstimate follow_estimate(World& w);


// Energies at the current step [J].
struct Energies {
    double kinetic = 0.0;    // free balls and clumps (1/2 M V^2 + 1/2 omega . L), at t^n
    double stored = 0.0;     // contact and bond springs
};
Energies energies(const World& w);

// Stops the run (InstabilityError) on a non-finite state or an energy blow-up.
void check_energy(const World& w);

}  // namespace adem
