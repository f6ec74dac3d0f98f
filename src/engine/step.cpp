// engine/step.cpp -- one time step, top to bottom (theory.md §7.1): detect, geometry, law,
// accumulate, integrate.
#include "engine/step.hpp"

#include "detect/neighbour_list.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <type_traits>

namespace adem {

namespace {

BodyMotion motion_of(const Ball& b) { return {b.position, b.velocity, b.spin}; }

// A loop over n items runs on Settings::threads threads when it is long enough to gain by
// it (a parallel region costs microseconds). Each item writes only its own outputs, and
// every sum over items runs in item order afterwards, so the threads cannot change a bit.
bool threaded(const World& w, std::size_t n) { return w.settings.threads > 1 && n > parallel_threshold; }

PairLoad pair_load(const ContactGeometry& g, const Vec3& f, const Vec3& m)
{
    PairLoad l;
    l.force = f;
    l.moment_a = g.branch_a.cross(f) + m;
    l.moment_b = g.branch_b.cross(-f) - m;
    l.active = true;
    return l;
}

// Stages 2-3 for one homogeneous ball-pair set, on threads: every pair updates its own
// state and writes its loads to its own slot; stage 4 then sums each ball's slots in set
// order. A bond that breaks keeps its old state and records in its slot how it broke
// (log_breakages() logs it and removes the bond). Returns how many bonds broke. `update` is
// the law's update (LawUpdate), or a variant of it such as the projected shear carry.
template <class Law>
struct LawUpdate {
    auto operator()(const typename Law::Params& p, const typename Law::State& s, const ContactGeometry& g,
                    double dt) const
    {
        return Law::update(p, s, g, dt);
    }
};

struct ProjectedLinearUpdate {   // theory.md §0.4, last paragraph: [contacts] shear_carry = "project"
    LinearContact::Result operator()(const LinearContact::Params& p, const LinearContact::State& s,
                                     const ContactGeometry& g, double dt) const
    {
        return LinearContact::update<LinearContact::Carry::project>(p, s, g, dt);
    }
};

template <class Law, class Update = LawUpdate<Law>>
std::int64_t update_ball_pairs(World& w, std::vector<BallPair<Law>>& pairs, std::vector<PairLoad>& loads, double dt,
                               Update update = {})
{
    loads.resize(pairs.size());
    const auto n = static_cast<std::int64_t>(pairs.size());
    std::int64_t broken = 0;
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, pairs.size())) \
    reduction(+ : broken)
    for (std::int64_t k = 0; k < n; ++k) {
        BallPair<Law>& p = pairs[k];
        const Ball& a = w.balls[p.a];
        const Ball& b = w.balls[p.b];
        const ContactGeometry g = ball_ball_geometry(motion_of(a), a.radius, motion_of(b), b.radius);
        const auto r = update(p.params, p.state, g, dt);
        if constexpr (BondLaw<Law>) {
            if (r.broken) {
                PairLoad& l = loads[k];
                l = PairLoad{};
                l.broken = true;
                l.mode = r.mode;
                l.sigma_max = r.sigma_max;
                l.tau_max = r.tau_max;
                l.point = g.point;
                ++broken;
                continue;
            }
            loads[k] = pair_load(g, r.force_on_a, r.couple_on_a);
        } else {
            static_assert(ContactLaw<Law>);
            loads[k] = r.active ? pair_load(g, r.force_on_a, r.couple_on_a) : PairLoad{};
        }
        p.state = r.state;
    }
    return broken;
}

// Stages 2-3 for the ball-wall pairs, on threads like the ball pairs; then each wall's
// reaction, summed over its pairs in set order (the set is sorted by wall).
void update_wall_pairs(World& w, double dt)
{
    std::vector<PairLoad>& loads = w.scratch.wall_contacts.loads;
    loads.resize(w.wall_contacts.size());
    const auto n = static_cast<std::int64_t>(w.wall_contacts.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.wall_contacts.size()))
    for (std::int64_t k = 0; k < n; ++k) {
        auto& c = w.wall_contacts[k];
        const Ball& ball = w.balls[c.ball];
        const Wall& wall = w.walls[c.wall];
        double h;
        Vec3 normal;
        wall.surface(ball.position, h, normal);
        const ContactGeometry g = ball_surface_geometry(motion_of(ball), ball.radius, normal, h, wall.velocity);
        const auto r = w.settings.shear_projected ? ProjectedLinearUpdate{}(c.params, c.state, g, dt)
                                                  : LinearContact::update(c.params, c.state, g, dt);
        c.state = r.state;
        PairLoad& l = loads[k];
        l = PairLoad{};
        if (!r.active) continue;
        l.force = r.force_on_a;                                     // on the ball
        l.moment_a = g.branch_a.cross(r.force_on_a) + r.couple_on_a;
        l.active = true;
    }
    for (Wall& wall : w.walls) wall.force = Vec3::Zero();
    for (std::size_t k = 0; k < w.wall_contacts.size(); ++k)
        if (loads[k].active) w.walls[w.wall_contacts[k].wall].force -= loads[k].force;
}

// The per-ball term lists of a set (BallTerms) from its keys, by a counting sort that
// visits the pairs in set order, so each ball's entries come in set order.
template <class Set, class Ends>
void build_terms(BallTerms& t, const Set& set, std::size_t balls, int detection, Ends ends)
{
    require(set.size() < (std::size_t{1} << 31), "a pair set of more than 2^31 pairs");
    t.start.assign(balls + 1, 0);
    for (const auto& p : set) ends(p, [&](BallId i, std::uint32_t) { ++t.start[i + 1]; });
    for (std::size_t i = 0; i < balls; ++i) t.start[i + 1] += t.start[i];
    t.entry.resize(t.start[balls]);
    std::vector<std::uint32_t> fill(t.start.begin(), t.start.end() - 1);
    for (std::size_t k = 0; k < set.size(); ++k)
        ends(set[k], [&](BallId i, std::uint32_t side) { t.entry[fill[i]++] = 2 * static_cast<std::uint32_t>(k) + side; });
    t.detection = detection;
    t.pairs = set.size();
}

// The term lists of every set, rebuilt where the set may have changed since they were built.
void refresh_terms(World& w)
{
    const std::size_t n = w.balls.size();
    auto ball_pairs = [&](BallTerms& t, const auto& set) {
        if (t.detection == w.detections && t.pairs == set.size() && t.start.size() == n + 1) return;
        build_terms(t, set, n, w.detections, [](const auto& p, auto&& add) { add(p.a, 0), add(p.b, 1); });
    };
    ball_pairs(w.scratch.contacts.terms, w.contacts);
    ball_pairs(w.scratch.burgers_contacts.terms, w.burgers_contacts);
    ball_pairs(w.scratch.bonds.terms, w.bonds);
    ball_pairs(w.scratch.burgers_bonds.terms, w.burgers_bonds);
    BallTerms& t = w.scratch.wall_contacts.terms;
    if (t.detection != w.detections || t.pairs != w.wall_contacts.size() || t.start.size() != n + 1)
        build_terms(t, w.wall_contacts, n, w.detections, [](const auto& c, auto&& add) { add(c.ball, 0); });
}

// Ball i's terms of one set, added in set order: a gets F and branch_a x F + M, b gets -F
// and branch_b x (-F) - M (geometry/contact_geometry.hpp).
void add_terms(const PairSetScratch& s, std::size_t i, Vec3& force, Vec3& moment)
{
    for (std::uint32_t e = s.terms.start[i]; e < s.terms.start[i + 1]; ++e) {
        const std::uint32_t entry = s.terms.entry[e];
        const PairLoad& l = s.loads[entry >> 1];
        if (!l.active) continue;
        if (entry & 1) {
            force -= l.force;
            moment += l.moment_b;
        } else {
            force += l.force;
            moment += l.moment_a;
        }
    }
}

// Stage 4, one ball at a time on threads: the contact set of the scene's law, the bond sets
// and the wall pairs, in that order.
void accumulate(World& w)
{
    refresh_terms(w);
    const EngineScratch& s = w.scratch;
    const bool linear = w.ball_ball_law == BallBallLaw::linear, burgers = w.ball_ball_law == BallBallLaw::burgers;
    const bool bonds = !w.bonds.empty(), burgers_bonds = !w.burgers_bonds.empty(), walls = w.ball_wall_law;
    const auto n = static_cast<std::int64_t>(w.balls.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.balls.size()))
    for (std::int64_t i = 0; i < n; ++i) {
        Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
        if (linear) add_terms(s.contacts, i, force, moment);
        if (burgers) add_terms(s.burgers_contacts, i, force, moment);
        if (bonds) add_terms(s.bonds, i, force, moment);
        if (burgers_bonds) add_terms(s.burgers_bonds, i, force, moment);
        if (walls) add_terms(s.wall_contacts, i, force, moment);
        w.force[i] = force;
        w.moment[i] = moment;
    }
}

// Broken bonds of a set, in set order: logged (theory.md §2.3, §6.3) and removed. Under
// Settings::bond_only their pairs go on under the contact law from a fresh contact.
template <class Law>
void log_breakages(World& w, std::vector<BallPair<Law>>& bonds, PairSetScratch& scratch)
{
    const std::vector<PairLoad>& loads = scratch.loads;
    scratch.terms.detection = -1;   // the set's keys change
    std::vector<std::pair<BallId, BallId>> freed;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        const auto& bond = bonds[k];
        if (const PairLoad& l = loads[k]; l.broken) {
            w.breakages.push_back({w.step, w.time, bond.a, bond.b, l.point, l.mode, l.sigma_max, l.tau_max});
            if (w.settings.bond_only) freed.emplace_back(bond.a, bond.b);
            continue;
        }
        if (kept != k) bonds[kept] = bond;
        ++kept;
    }
    bonds.resize(kept);
    if (!freed.empty()) add_fresh_contacts(w, freed);
}

double sign(double x) { return (x > 0.0) - (x < 0.0); }

// Gravity and applied loads on a clump's pebbles, about its centre of mass X^n.
void clump_external_load(const World& w, const Clump& c, Vec3& force, Vec3& moment)
{
    force = Vec3::Zero();
    moment = Vec3::Zero();
    for (BallId p : c.pebbles) {
        const Ball& b = w.balls[p];
        const Vec3 f = b.mass * w.settings.gravity + b.applied_force;
        force += f;
        moment += (b.position - c.position).cross(f) + b.applied_moment;
    }
}

[[noreturn]] void non_finite(const World& w, const char* what, std::size_t i)
{
    std::ostringstream msg;
    msg << "step " << w.step << " (t = " << w.time << " s): non-finite position or velocity of " << what << " "
        << i << "; likely cause: time step dt = " << w.settings.dt
        << " s above the stable limit, or a zero or non-finite mass or stiffness";
    throw InstabilityError(msg.str());
}

// Stage 5 for clump k (theory.md §7.2): V and L kicked by the net load, orientation by
// the predictor q* = exp(dt/2 omega(q^n)) q^n and q^{n+1} = exp(dt omega(q*)) q^n;
// then the pebbles are placed. Returns its work and damping increments like a ball's; the
// work of a pebble's (constant) gravity and applied force is f . (x_p^{n+1} - x_p^n),
// exact for any rotation, where f . (V + omega x arm) dt would be first order in the angle.
BodyIncrement integrate_clump(World& w, std::size_t k, double kick)
{
    const double dt = w.settings.dt;
    Clump& c = w.clumps[k];
    BodyIncrement inc;
    double& dw = inc.work;
    if (c.fixed) {   // prescribed motion: the contacts' load is work done by the driver
        dw = -(w.clump_force[k].dot(c.velocity) + w.clump_moment[k].dot(c.spin)) * dt;
    } else {
        c.velocity += kick * w.clump_net_force[k] / c.mass;
        c.angular_momentum += kick * w.clump_net_moment[k];                      // §7.2 step 1
        const Vec3 spin_n = clump_spin_of(c.orientation, c.body_inertia, c.angular_momentum);
        const Quat q_star = rotation_from_vector(0.5 * dt * spin_n) * c.orientation;   // step 2
        c.spin = clump_spin_of(q_star, c.body_inertia, c.angular_momentum);            // step 3
        Vec3 f_ext, m_ext;
        clump_external_load(w, c, f_ext, m_ext);
        const Vec3 f_damp = w.clump_net_force[k] - w.clump_force[k] - f_ext;
        const Vec3 m_damp = w.clump_net_moment[k] - w.clump_moment[k] - m_ext;
        inc.damping = (f_damp.dot(c.velocity) + m_damp.dot(c.spin)) * dt;
        for (BallId p : c.pebbles) dw += w.balls[p].applied_moment.dot(c.spin) * dt;
    }
    c.position += dt * c.velocity;
    c.orientation = (rotation_from_vector(dt * c.spin) * c.orientation).normalized();
    if (!c.fixed)
        for (std::size_t j = 0; j < c.pebbles.size(); ++j) {   // pebbles still at x_p^n
            const Ball& b = w.balls[c.pebbles[j]];
            const Vec3 x_new = c.position + c.orientation * c.body_offsets[j];
            dw += (b.mass * w.settings.gravity + b.applied_force).dot(x_new - b.position);
        }
    place_pebbles(c, w.balls);                                                       // step 4
    inc.finite = std::isfinite(c.position.squaredNorm() + c.velocity.squaredNorm() + c.angular_momentum.squaredNorm() +
                               c.spin.squaredNorm());
    return inc;
}

// Stage 5 for free or prescribed ball i (not a pebble): central difference (theory.md §7.1).
BodyIncrement integrate_ball(World& w, std::size_t i, double kick)
{
    const double dt = w.settings.dt;
    Ball& b = w.balls[i];
    BodyIncrement inc;
    if (b.fixed) {   // prescribed motion: the contacts' load is work done by the driver
        inc.work = -(w.force[i].dot(b.velocity) + w.moment[i].dot(b.spin)) * dt;
    } else {
        b.velocity += kick * w.net_force[i] / b.mass;
        b.spin += kick * w.net_moment[i] / b.inertia;
        const Vec3 external = b.mass * w.settings.gravity + b.applied_force;
        inc.work = (external.dot(b.velocity) + b.applied_moment.dot(b.spin)) * dt;
        const Vec3 f_damp = w.net_force[i] - w.force[i] - external;
        const Vec3 m_damp = w.net_moment[i] - w.moment[i] - b.applied_moment;
        inc.damping = (f_damp.dot(b.velocity) + m_damp.dot(b.spin)) * dt;
    }
    b.position += dt * b.velocity;
    b.orientation = (rotation_from_vector(dt * b.spin) * b.orientation).normalized();
    inc.finite = std::isfinite(b.position.squaredNorm() + b.velocity.squaredNorm() + b.spin.squaredNorm());
    return inc;
}

// Stage 4b for ball i: add gravity and applied loads, then local damping (theory.md §7.4,
// with the half-step velocity v^{n-1/2}); the result is what stage 5 integrates.
void ball_net_load(World& w, std::size_t i)
{
    const double alpha = w.settings.local_damping;
    const Ball& b = w.balls[i];
    if (b.fixed || b.clump >= 0) {   // a pebble's loads go to its clump
        w.net_force[i] = Vec3::Zero();
        w.net_moment[i] = Vec3::Zero();
        return;
    }
    Vec3 f = w.force[i] + b.mass * w.settings.gravity + b.applied_force;
    Vec3 m = w.moment[i] + b.applied_moment;
    if (alpha > 0.0)
        for (int d = 0; d < 3; ++d) {
            f[d] -= alpha * std::abs(f[d]) * sign(b.velocity[d]);
            m[d] -= alpha * std::abs(m[d]) * sign(b.spin[d]);
        }
    w.net_force[i] = f;
    w.net_moment[i] = m;
}

// Stage 4b for clump k (theory.md §7.2, §7.4): its pebbles' loads about X^n, then as a ball.
void clump_net_load(World& w, std::size_t k)
{
    const double alpha = w.settings.local_damping;
    const Clump& c = w.clumps[k];
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();
    for (BallId p : c.pebbles) {
        f += w.force[p];
        m += w.moment[p] + (w.balls[p].position - c.position).cross(w.force[p]);
    }
    w.clump_force[k] = f;
    w.clump_moment[k] = m;
    if (c.fixed) {
        w.clump_net_force[k] = Vec3::Zero();
        w.clump_net_moment[k] = Vec3::Zero();
        return;
    }
    Vec3 f_ext, m_ext;
    clump_external_load(w, c, f_ext, m_ext);
    f += f_ext;
    m += m_ext;
    if (alpha > 0.0)   // on the clump's totals, with V^{n-1/2} and omega^{n-1/2}
        for (int d = 0; d < 3; ++d) {
            f[d] -= alpha * std::abs(f[d]) * sign(c.velocity[d]);
            m[d] -= alpha * std::abs(m[d]) * sign(c.spin[d]);
        }
    w.clump_net_force[k] = f;
    w.clump_net_moment[k] = m;
}

// Stage 4b for every body, on threads.
void body_loads(World& w)
{
    const auto n = static_cast<std::int64_t>(w.balls.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.balls.size()))
    for (std::int64_t i = 0; i < n; ++i) ball_net_load(w, i);
    const auto n_clumps = static_cast<std::int64_t>(w.clumps.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.clumps.size()))
    for (std::int64_t k = 0; k < n_clumps; ++k) clump_net_load(w, k);
}

// Stage 5: central difference (theory.md §7.1), every body on threads; the ledger's sums
// then run in body order, clumps, balls, walls. The first step kicks by dt/2, so the given
// initial velocity is v^0 and v^{1/2} = v^0 + dt/2 a^0 (theory.md §7.3).
void integrate(World& w)
{
    const double dt = w.settings.dt;
    const double kick = w.step == 0 ? 0.5 * dt : dt;
    std::vector<BodyIncrement>& clumps = w.scratch.clumps;
    std::vector<BodyIncrement>& balls = w.scratch.balls;
    clumps.resize(w.clumps.size());
    balls.resize(w.balls.size());
    const auto n_clumps = static_cast<std::int64_t>(w.clumps.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.clumps.size()))
    for (std::int64_t k = 0; k < n_clumps; ++k) clumps[k] = integrate_clump(w, k, kick);
    for (std::size_t k = 0; k < clumps.size(); ++k)
        if (!clumps[k].finite) non_finite(w, "clump", k);
    const auto n = static_cast<std::int64_t>(w.balls.size());
#pragma omp parallel for schedule(static) num_threads(w.settings.threads) if (threaded(w, w.balls.size()))
    for (std::int64_t i = 0; i < n; ++i)
        if (w.balls[i].clump < 0) balls[i] = integrate_ball(w, i, kick);   // a pebble is placed by its clump
    double work = 0.0, work_abs = 0.0, damping = 0.0;
    for (std::size_t k = 0; k < clumps.size(); ++k) {
        work += clumps[k].work;
        work_abs += std::abs(clumps[k].work);
        if (!w.clumps[k].fixed) damping -= clumps[k].damping;
    }
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const Ball& b = w.balls[i];
        if (b.clump >= 0) continue;
        if (!balls[i].finite) non_finite(w, "ball", i);
        work += balls[i].work;
        work_abs += std::abs(balls[i].work);
        if (!b.fixed) damping -= balls[i].damping;
    }
    for (Wall& wall : w.walls) {
        const double dw = -wall.force.dot(wall.velocity) * dt;   // the wall pushes the balls with -force
        work += dw;
        work_abs += std::abs(dw);
        wall.point += dt * wall.velocity;
    }
    w.energy.work_in += work;
    w.energy.work_in_abs += work_abs;
    w.energy.damping += damping;
}

// The one time-step rule (theory.md §7.3): dt = dt_safety x the estimated stable limit.
void set_time_step(World& w, const TimeStepEstimate& est)
{
    w.settings.dt = w.settings.dt_safety * est.dt;
}

// At every rebuild: refuse a dt above the estimate, or (dt_follows_estimate) follow it.
// A changed dt applies from the next step on; the kick of that step uses the new dt
// (first order at the change, as any variable-step leapfrog without averaging).
void check_time_step(World& w)
{
    if (w.settings.allow_unstable_dt) return;
    const TimeStepEstimate est = estimate_critical_time_step(w);
    if (w.settings.dt_follows_estimate && std::isfinite(est.dt)) {
        set_time_step(w, est);
        return;
    }
    if (w.settings.dt > est.dt) {
        std::ostringstream msg;
        msg << "step " << w.step << ": time step dt = " << w.settings.dt
            << " s exceeds the estimated stable limit " << est.dt << " s (" << est.describe()
            << "); lower run.dt or run.dt_safety, or set run.allow_unstable_dt = true for a stability study";
        throw InstabilityError(msg.str());
    }
}

// The time step a run starts with, from the rule the caller set (Settings).
void start_time_step(World& w)
{
    const Settings& st = w.settings;
    require((st.dt_fixed > 0.0) != (st.dt_safety > 0.0),
            "exactly one of Settings::dt_fixed and Settings::dt_safety must be > 0");
    if (st.dt_fixed > 0.0) {
        w.settings.dt = st.dt_fixed;
        return;
    }
    const TimeStepEstimate est = estimate_critical_time_step(w);
    if (!std::isfinite(est.dt))
        throw NoTimeStepEstimate("no ball moves or has a spring, so there is no time-step estimate to take "
                                 "a fraction of: give a fixed time step");
    set_time_step(w, est);
}

// Stages 1-4 at the current positions x^n, with increments over `dt_increments`
// (the step just taken; zero at the start, when nothing has moved yet).
void compute_loads(World& w, double dt_increments)
{
    if (detection_is_stale(w)) {                     // 1 detect: pairs in, pairs out
        update_neighbour_lists(w);
        check_time_step(w);
    }
    const double dt = dt_increments;                 // 2-3 geometry and law, into the sets' slots
    EngineScratch& s = w.scratch;
    if (w.ball_ball_law == BallBallLaw::linear && w.settings.shear_projected)
        update_ball_pairs(w, w.contacts, s.contacts.loads, dt, ProjectedLinearUpdate{});
    else if (w.ball_ball_law == BallBallLaw::linear)
        update_ball_pairs(w, w.contacts, s.contacts.loads, dt);
    if (w.ball_ball_law == BallBallLaw::burgers) update_ball_pairs(w, w.burgers_contacts, s.burgers_contacts.loads, dt);
    const std::int64_t broken = w.bonds.empty() ? 0 : update_ball_pairs(w, w.bonds, s.bonds.loads, dt);
    const std::int64_t broken_burgers =
        w.burgers_bonds.empty() ? 0 : update_ball_pairs(w, w.burgers_bonds, s.burgers_bonds.loads, dt);
    if (w.ball_wall_law) update_wall_pairs(w, dt);
    accumulate(w);                                   // 4 accumulate, per ball
    if (broken > 0) log_breakages(w, w.bonds, s.bonds);
    if (broken_burgers > 0) log_breakages(w, w.burgers_bonds, s.burgers_bonds);
    body_loads(w);
}

}  // namespace

TimeStepEstimate follow_estimate(World& w)
{
    const TimeStepEstimate est = estimate_critical_time_step(w);
    if (std::isfinite(est.dt)) set_time_step(w, est);
    return est;
}

void refresh_body_loads(World& w)
{
    if (w.prepared && w.net_force.size() == w.balls.size()) body_loads(w);   // else prepare() computes them
}

void prepare(World& w)
{
    w.force.assign(w.balls.size(), Vec3::Zero());
    w.moment.assign(w.balls.size(), Vec3::Zero());
    w.net_force.assign(w.balls.size(), Vec3::Zero());
    w.net_moment.assign(w.balls.size(), Vec3::Zero());
    w.clump_force.assign(w.clumps.size(), Vec3::Zero());
    w.clump_moment.assign(w.clumps.size(), Vec3::Zero());
    w.clump_net_force.assign(w.clumps.size(), Vec3::Zero());
    w.clump_net_moment.assign(w.clumps.size(), Vec3::Zero());
    for (std::size_t k = 0; k < w.clumps.size(); ++k) {   // omega^0 = omega(q^0, L^0); pebbles follow
        Clump& c = w.clumps[k];
        for (BallId p : c.pebbles)
            require(p >= 0 && p < static_cast<BallId>(w.balls.size()) && w.balls[p].clump == static_cast<int>(k),
                    "clump pebble does not name its clump");
        if (c.fixed) c.angular_momentum = clump_angular_momentum_of(c.orientation, c.body_inertia, c.spin);
        else c.spin = clump_spin_of(c.orientation, c.body_inertia, c.angular_momentum);
        place_pebbles(c, w.balls);
    }
    w.needs_detection = true;
    update_neighbour_lists(w);
    start_time_step(w);
    check_time_step(w);
    compute_loads(w, 0.0);                           // loads at x^0: contacts exist, nothing moved
    const Energies e = energies(w);
    w.energy.initial = e.kinetic + e.stored;
    w.prepared = true;
}

// After advance(): positions x^{n+1}, loads and contact states at t^{n+1}, velocities
// v^{n+1/2} (synchronous_velocity() gives v^{n+1}).
void advance(World& w)
{
    require(w.prepared, "advance() called before prepare()");
    integrate(w);                                    // 5 integrate with the loads at t^n
    w.time += w.settings.dt;
    ++w.step;
    compute_loads(w, w.settings.dt);                 // 1-4 at the new positions
    if (w.settings.energy_check_every > 0 && w.step % w.settings.energy_check_every == 0) check_energy(w);
}

Vec3 clump_synchronous_velocity(const World& w, int k)
{
    const Clump& c = w.clumps[k];
    return c.fixed || w.step == 0 ? c.velocity : Vec3(c.velocity + 0.5 * w.settings.dt * w.clump_net_force[k] / c.mass);
}

Vec3 clump_synchronous_angular_momentum(const World& w, int k)
{
    const Clump& c = w.clumps[k];
    if (c.fixed) return clump_angular_momentum_of(c.orientation, c.body_inertia, c.spin);
    return w.step == 0 ? c.angular_momentum : Vec3(c.angular_momentum + 0.5 * w.settings.dt * w.clump_net_moment[k]);
}

Vec3 clump_synchronous_spin(const World& w, int k)
{
    const Clump& c = w.clumps[k];
    if (c.fixed) return c.spin;
    return clump_spin_of(c.orientation, c.body_inertia, clump_synchronous_angular_momentum(w, k));
}

Vec3 synchronous_velocity(const World& w, BallId i)
{
    const Ball& b = w.balls[i];   // at step 0 the stored value is the given v^0 itself
    if (b.clump >= 0)
        return clump_synchronous_velocity(w, b.clump) +
               clump_synchronous_spin(w, b.clump).cross(b.position - w.clumps[b.clump].position);
    return b.fixed || w.step == 0 ? b.velocity : Vec3(b.velocity + 0.5 * w.settings.dt * w.net_force[i] / b.mass);
}

Vec3 synchronous_spin(const World& w, BallId i)
{
    const Ball& b = w.balls[i];
    if (b.clump >= 0) return clump_synchronous_spin(w, b.clump);
    return b.fixed || w.step == 0 ? b.spin : Vec3(b.spin + 0.5 * w.settings.dt * w.net_moment[i] / b.inertia);
}

}  // namespace adem
