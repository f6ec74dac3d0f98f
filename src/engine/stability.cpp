// engine/stability.cpp -- time-step estimate, energies, blow-up detection (physics.md §7.3).
#include "engine/step.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace adem {

std::string TimeStepEstimate::describe() const
{
    std::ostringstream out;
    if (ball < 0) out << "no moving ball";
    else out << "set by the " << (rotation ? "rotation" : "translation") << " of ball " << ball;
    return out.str();
}

TimeStepEstimate estimate_critical_time_step(const World& w)
{
    const std::size_t n = w.balls.size();
    std::vector<double> k_t(n, 0.0), k_r(n, 0.0);   // physics.md §7.3 sums per ball
    auto add = [&](BallId i, const PairStiffness& k, double arm) {
        k_t[i] += k.normal + k.shear;
        k_r[i] += k.shear * arm * arm + k.bending + k.twisting;
    };
    for_each_contact_set(w, [&](const auto& set) {
        using Law = typename LawOf<std::decay_t<decltype(set.front())>>::type;
        for (const auto& c : set) {
            const Ball& a = w.balls[c.a];
            const Ball& b = w.balls[c.b];
            // Every candidate pair (within the skin) counts: it may touch before the next
            // rebuild, where the estimate is checked again; so touching balls whose gap
            // turns negative by round-off cannot stop a run part-way.
            const double d = (b.position - a.position).norm();
            const double gap = std::min(0.0, d - a.radius - b.radius);
            const PairStiffness k = Law::stiffness(c.params);
            add(c.a, k, a.radius + 0.5 * gap);
            add(c.b, k, b.radius + 0.5 * gap);
        }
    });
    for (const auto& c : w.wall_contacts) {
        const Ball& a = w.balls[c.ball];
        double h;
        Vec3 normal;
        w.walls[c.wall].surface(a.position, h, normal);
        add(c.ball, LinearContact::stiffness(c.params), 0.5 * (a.radius + std::min(h, a.radius)));
    }
    for_each_bond_set(w, [&](const auto& set) {
        using Law = typename LawOf<std::decay_t<decltype(set.front())>>::type;
        for (const auto& bond : set) {
            const Ball& a = w.balls[bond.a];
            const Ball& b = w.balls[bond.b];
            const double gap = (b.position - a.position).norm() - a.radius - b.radius;
            const PairStiffness k = Law::stiffness(bond.params);
            add(bond.a, k, a.radius + 0.5 * gap);
            add(bond.b, k, b.radius + 0.5 * gap);
        }
    });

    TimeStepEstimate est{std::numeric_limits<double>::infinity(), -1, false};
    for (std::size_t i = 0; i < n; ++i) {
        const Ball& b = w.balls[i];
        if (b.fixed) continue;
        double kt = k_t[i], kr = k_r[i];
        if (kt == 0.0 && kr == 0.0 && w.detects_ball_pairs()) {
            // A free ball: bound it by one contact against a rigid wall (the stiffest
            // single contact it can meet), so a scene that starts apart is still checked.
            const BallSprings s = w.springs_of(static_cast<BallId>(i));
            kt = s.k_n + s.k_s;
            kr = s.k_s * b.radius * b.radius;
            if (w.ball_ball_law == BallBallLaw::burgers) {   // or one Burger's contact, if stiffer
                const BurgersContact::Params p = burgers_contact_params(w.burgers_contact.normal,
                                                                        w.burgers_contact.shear_ratio, 0.0);
                kt = std::max(kt, p.normal.k_maxwell + p.shear.k_maxwell);
                kr = std::max(kr, p.shear.k_maxwell * b.radius * b.radius);
            }
        }
        if (kt > 0.0) {
            const double dt = std::sqrt(b.mass / kt);
            if (dt < est.dt) est = {dt, static_cast<BallId>(i), false};
        }
        if (kr > 0.0) {
            const double dt = std::sqrt(b.inertia / kr);
            if (dt < est.dt) est = {dt, static_cast<BallId>(i), true};
        }
    }
    return est;
}

Energies energies(const World& w)
{
    Energies e;
    const bool synchronous = w.net_force.size() == w.balls.size();   // loads known: v^n
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        const Ball& b = w.balls[i];
        if (b.fixed) continue;
        const Vec3 v = synchronous ? synchronous_velocity(w, static_cast<BallId>(i)) : b.velocity;
        const Vec3 s = synchronous ? synchronous_spin(w, static_cast<BallId>(i)) : b.spin;
        e.kinetic += 0.5 * b.mass * v.squaredNorm() + 0.5 * b.inertia * s.squaredNorm();
    }
    for (const auto& c : w.contacts) {
        const Ball& a = w.balls[c.a];
        const Ball& b = w.balls[c.b];
        const double overlap = a.radius + b.radius - (b.position - a.position).norm();
        if (overlap > 0.0) e.stored += LinearContact::stored_energy(c.params, c.state, overlap);
    }
    for (const auto& c : w.burgers_contacts) e.stored += BurgersContact::stored_energy(c.params, c.state);
    for (const auto& c : w.wall_contacts) {
        const Ball& a = w.balls[c.ball];
        double h;
        Vec3 normal;
        w.walls[c.wall].surface(a.position, h, normal);
        if (a.radius > h) e.stored += LinearContact::stored_energy(c.params, c.state, a.radius - h);
    }
    for_each_bond_set(w, [&](const auto& set) {
        using Law = typename LawOf<std::decay_t<decltype(set.front())>>::type;
        for (const auto& bond : set) e.stored += Law::stored_energy(bond.params, bond.state);
    });
    return e;
}

void check_energy(const World& w)
{
    const Energies e = energies(w);
    const double total = e.kinetic + e.stored;
    // Damping and slip only remove energy, so E_kin + E_stored <= E_0 + W_in. The
    // leapfrog conserves a modified energy; the plain one can exceed it by up to
    // 1/(1 - (w dt/2)^2) (about 10 at w dt = 1.9, 1e3 at 1.999): hence the factor
    // (1e4 by default, bounded runs up to w dt = 1.9999) before calling it a blow-up. A true instability grows
    // geometrically and passes any such factor within a few dozen steps.
    const double budget = w.energy.initial + w.energy.work_in_abs;
    const bool blown = !std::isfinite(total) || (budget > 0.0 && total > w.settings.blowup_factor * budget);
    if (!blown) return;
    // Name the ball moving fastest as the likely seat of the instability.
    BallId worst = -1;
    double v2 = -1.0;
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        const double s = w.balls[i].velocity.squaredNorm();
        if (!(s <= v2)) { v2 = s; worst = static_cast<BallId>(i); }
    }
    const TimeStepEstimate est = estimate_critical_time_step(w);
    std::ostringstream msg;
    msg << "step " << w.step << " (t = " << w.time << " s): energy blow-up, E_kin + E_stored = " << total
        << " J against a budget of " << budget << " J (initial energy plus all work done); fastest ball "
        << worst << "; likely cause: time step dt = " << w.settings.dt << " s against the estimated limit "
        << est.dt << " s (" << est.describe() << ")";
    throw InstabilityError(msg.str());
}

}  // namespace adem
