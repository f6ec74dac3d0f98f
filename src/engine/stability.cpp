// engine/stability.cpp -- time-step estimate, energies, blow-up detection (theory.md §7.3).
#include "engine/step.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace adem {

std::string TimeStepEstimate::describe() const
{
    std::ostringstream out;
    if (clump >= 0) out << "set by the " << (rotation ? "rotation" : "translation") << " of clump " << clump;
    else if (ball < 0) out << "no moving ball";
    else out << "set by the " << (rotation ? "rotation" : "translation") << " of ball " << ball;
    return out.str();
}

TimeStepEstimate estimate_critical_time_step(const World& w)
{
    const std::size_t n = w.balls.size();
    std::vector<double> k_t(n, 0.0), k_r(n, 0.0);   // theory.md §7.3 sums per ball
    const std::size_t n_clumps = w.clumps.size();
    std::vector<double> clump_k_t(n_clumps, 0.0), clump_k_r(n_clumps, 0.0);   // and per clump
    // arm: ball centre -> contact point, along `normal`. A pebble's spring counts for its
    // clump with the arm r_c from the clump's centre of mass (the normal spring has a lever).
    auto add = [&](BallId i, const PairStiffness& k, double arm, const Vec3& normal) {
        const int c = w.balls[i].clump;
        if (c >= 0) {
            const Vec3 r_c = w.balls[i].position + arm * normal - w.clumps[c].position;
            clump_k_t[c] += k.normal + k.shear;
            clump_k_r[c] += (k.normal + k.shear) * r_c.squaredNorm() + k.bending + k.twisting;
            return;
        }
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
            const Vec3 normal = (b.position - a.position) / d;
            add(c.a, k, a.radius + 0.5 * gap, normal);
            add(c.b, k, b.radius + 0.5 * gap, -normal);
        }
    });
    for (const auto& c : w.wall_contacts) {
        const Ball& a = w.balls[c.ball];
        double h;
        Vec3 normal;
        w.walls[c.wall].surface(a.position, h, normal);
        add(c.ball, LinearContact::stiffness(c.params), 0.5 * (a.radius + std::min(h, a.radius)), normal);
    }
    for_each_bond_set(w, [&](const auto& set) {
        using Law = typename LawOf<std::decay_t<decltype(set.front())>>::type;
        for (const auto& bond : set) {
            const Ball& a = w.balls[bond.a];
            const Ball& b = w.balls[bond.b];
            const double d = (b.position - a.position).norm();
            const double gap = d - a.radius - b.radius;
            const PairStiffness k = Law::stiffness(bond.params);
            const Vec3 normal = (b.position - a.position) / d;
            add(bond.a, k, a.radius + 0.5 * gap, normal);
            add(bond.b, k, b.radius + 0.5 * gap, -normal);
        }
    });

    // A body without springs is bounded by one contact of ball i against a rigid wall (the
    // stiffest single contact it can meet), so a scene that starts apart is still checked:
    // k_n + k_s and k_s [N/m].
    auto lone_contact = [&](BallId i, double& k_sum, double& k_s) {
        const BallSprings s = w.springs_of(i);
        k_sum = s.k_n + s.k_s;
        k_s = s.k_s;
        if (w.ball_ball_law == BallBallLaw::burgers) {   // or one Burger's contact, if stiffer
            const BurgersContact::Params p = burgers_contact_params(w.burgers_contact.normal,
                                                                    w.burgers_contact.shear_ratio, 0.0);
            k_sum = std::max(k_sum, p.normal.k_maxwell + p.shear.k_maxwell);
            k_s = std::max(k_s, p.shear.k_maxwell);
        }
    };

    TimeStepEstimate est{std::numeric_limits<double>::infinity(), -1, false};
    for (std::size_t i = 0; i < n; ++i) {
        const Ball& b = w.balls[i];
        if (b.fixed || b.clump >= 0) continue;
        double kt = k_t[i], kr = k_r[i];
        if (kt == 0.0 && kr == 0.0 && w.detects_ball_pairs()) {
            double k_s;
            lone_contact(static_cast<BallId>(i), kt, k_s);
            kr = k_s * b.radius * b.radius;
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
    for (std::size_t k = 0; k < n_clumps; ++k) {   // theory.md §7.3, clump paragraph
        const Clump& c = w.clumps[k];
        if (c.fixed) continue;
        double kt = clump_k_t[k], kr = clump_k_r[k];
        if (kt == 0.0 && kr == 0.0 && w.detects_ball_pairs())
            for (BallId p : c.pebbles) {   // the stiffest lone contact at the farthest point of a pebble
                double k_sum, k_s;
                lone_contact(p, k_sum, k_s);
                const double arm = (w.balls[p].position - c.position).norm() + w.balls[p].radius;
                kt = std::max(kt, k_sum);
                kr = std::max(kr, k_sum * arm * arm);
            }
        const double i_min = c.body_inertia.minCoeff();
        if (kt > 0.0) {
            const double dt = std::sqrt(c.mass / kt);
            if (dt < est.dt) est = {dt, -1, false, static_cast<int>(k)};
        }
        if (kr > 0.0) {
            const double dt = std::sqrt(i_min / kr);
            if (dt < est.dt) est = {dt, -1, true, static_cast<int>(k)};
        }
    }
    return est;
}

Energies energies(const World& w)
{
    Energies e;
    const bool synchronous = w.net_force.size() == w.balls.size() &&   // loads known: v^n
                             w.clump_net_force.size() == w.clumps.size();
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        const Ball& b = w.balls[i];
        if (b.fixed || b.clump >= 0) continue;
        const Vec3 v = synchronous ? synchronous_velocity(w, static_cast<BallId>(i)) : b.velocity;
        const Vec3 s = synchronous ? synchronous_spin(w, static_cast<BallId>(i)) : b.spin;
        e.kinetic += 0.5 * b.mass * v.squaredNorm() + 0.5 * b.inertia * s.squaredNorm();
    }
    for (std::size_t k = 0; k < w.clumps.size(); ++k) {   // 1/2 M V^2 + 1/2 omega . L
        const Clump& c = w.clumps[k];
        if (c.fixed) continue;
        const int id = static_cast<int>(k);
        const Vec3 v = synchronous ? clump_synchronous_velocity(w, id) : c.velocity;
        const Vec3 l = synchronous ? clump_synchronous_angular_momentum(w, id) : c.angular_momentum;
        e.kinetic += 0.5 * c.mass * v.squaredNorm() + 0.5 * clump_spin_of(c.orientation, c.body_inertia, l).dot(l);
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
