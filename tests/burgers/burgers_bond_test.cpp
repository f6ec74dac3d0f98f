// The modified Burger's bond as a pure update (theory.md §6): C6.1 fibre disk,
// creep of each channel under a constant load (force-driven inverse) with its A, I, J
// scaling, constant-rate loading then unloading, C6.2 elastic limit = parallel bond,
// C6.4 rate-dependent breakage, no breakage in creep, check().
#include "laws/burgers_bond.hpp"
#include "laws/parallel_bond.hpp"
#include "support/burgers_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

namespace adem {
namespace {

using test::BurgersClosedForm;
using test::BurgersConstants;
using test::rel;
using std::numbers::pi;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double unbreakable = 1.0e30;   // [Pa]
constexpr double dt = 1.0e-3;            // tau_k / 500 [s]

// Two unequal balls and the mastic of theory.md §9.2 by rule 4 of §6.2:
// k = E/(R_a + R_b), c = eta/(R_a + R_b); tau_m = 2 s, tau_k = 0.5 s.
constexpr double r_a = 1.0e-3, r_b = 2.0e-3, lambda = 0.5, n_b = 2.5;   // [m], [m], [-], [-]
const BurgersFibre fibre{2.0e9 / (r_a + r_b), 4.0e9 / (r_a + r_b), 1.0e9 / (r_a + r_b), 0.5e9 / (r_a + r_b)};
const BurgersConstants per_area{fibre.k_maxwell, fibre.c_maxwell, fibre.k_kelvin, fibre.c_kelvin};

// The disk of seed Eqs. 5, 8, computed here (theory.md §2.1).
const double r_bar = lambda * std::min(r_a, r_b);
const double area = pi * r_bar * r_bar, inertia = pi * std::pow(r_bar, 4) / 4.0, polar = pi * std::pow(r_bar, 4) / 2.0;

// The four channels of the table of theory.md §6.1, scaled here independently of the law.
const BurgersConstants normal_ch = per_area.scaled(area);
const BurgersConstants shear_ch = per_area.scaled(area / n_b);
const BurgersConstants twist_ch = per_area.scaled(polar / n_b);
const BurgersConstants bending_ch = per_area.scaled(inertia);

BurgersBond::Params bond(double sigma_c = unbreakable, double tau_c = unbreakable, const BurgersFibre& f = fibre)
{
    return burgers_bond_params(f, n_b, lambda, r_a, r_b, sigma_c, tau_c);
}

test::TwoBalls two_balls()
{
    const Vec3 n = Vec3(1.0, 2.0, -0.5).normalized();
    return {r_a, r_b, 0.0, n, n.cross(Vec3::UnitZ()).normalized()};
}

// A bond driven through exact two-ball kinematics (theory.md §3), one increment at a time.
struct Driver {
    BurgersBond::Params p;
    BurgersBond::State s = {};
    test::TwoBalls balls = two_balls();
    double stretch = 0.0;        // total separation of A [m]
    ContactGeometry g = {};
    BurgersBond::Result r = {};
    BurgersBond::Result step(const test::TwoBallIncrements& inc)
    {
        stretch += inc.stretch;
        g = test::geometry_of(test::two_ball_kinematics(balls, stretch, inc, dt), balls.r_a, balls.r_b);
        r = BurgersBond::update(p, s, g, dt);
        s = r.state;
        return r;
    }
    // Loads on A split by channel (theory.md §0.2): F = -F_n n + F_s, M = M_n n + M_s.
    const Vec3& n() const { return balls.normal; }
    double force_n() const { return -r.force_on_a.dot(n()); }
    Vec3 force_s() const { return r.force_on_a + force_n() * n(); }
    double moment_n() const { return r.couple_on_a.dot(n()); }
    Vec3 moment_s() const { return r.couple_on_a - moment_n() * n(); }
};

// Kelvin-mode error of the trapezoid in creep: (F0/K_k) (dt/tau_k)^2 / (12 e) at most; 1/12 bounds it.
double creep_tolerance(const BurgersConstants& c, double load)
{
    return std::abs(load) / c.k_k * std::pow(dt / c.tau_k(), 2) / 12.0;
}

// ---------------------------------------------------------------- constants

TEST(BurgersBondConstants, ChannelsAreTheFibreConstantsOnAreaInertiaAndPolarMoment)
{
    const BurgersBond::Params p = bond(1e6, 2e6);
    const std::pair<const BurgersChannel::Params*, const BurgersConstants*> pairs[] = {
        {&p.normal, &normal_ch}, {&p.shear, &shear_ch}, {&p.twist, &twist_ch}, {&p.bending, &bending_ch}};
    for (const auto& [got, want] : pairs) {   // theory.md §6.1 table; a few roundings
        EXPECT_LT(rel(got->k_maxwell, want->k_m, want->k_m), 1e-14);
        EXPECT_LT(rel(got->c_maxwell, want->c_m, want->c_m), 1e-14);
        EXPECT_LT(rel(got->k_kelvin, want->k_k, want->k_k), 1e-14);
        EXPECT_LT(rel(got->c_kelvin, want->c_k, want->c_k), 1e-14);
    }
    EXPECT_LT(rel(p.radius, r_bar, r_bar), 1e-15);
    EXPECT_LT(rel(p.area, area, area), 1e-15);
    EXPECT_LT(rel(p.inertia, inertia, inertia), 1e-15);
    EXPECT_LT(rel(p.polar, polar, polar), 1e-15);
    // Same tau_m, tau_k in all four channels (theory.md §6.2 reason 2).
    for (const BurgersChannel::Params* c : {&p.normal, &p.shear, &p.twist, &p.bending}) {
        EXPECT_LT(rel(c->c_maxwell / c->k_maxwell, 2.0, 2.0), 1e-14);
        EXPECT_LT(rel(c->c_kelvin / c->k_kelvin, 0.5, 0.5), 1e-14);
    }
    const PairStiffness k = BurgersBond::stiffness(p);   // instantaneous springs K_m (theory.md §7.3)
    EXPECT_EQ(k.normal, p.normal.k_maxwell);
    EXPECT_EQ(k.shear, p.shear.k_maxwell);
    EXPECT_EQ(k.bending, p.bending.k_maxwell);
    EXPECT_EQ(k.twisting, p.twist.k_maxwell);
}

// ---------------------------------------------------------------- C6.1 fibre disk

TEST(BurgersBondFibre, DiskOfPerAreaFibresIntegratesToTheFourChannels)
{
    // Fixed normal, random increments of approach, shear, twist and bending for 300 steps.
    // Each fibre at q is a per-area channel: normal input du_n + (dtheta_s x q).n,
    // shear input -(du_s + dtheta_n n x q) (theory.md §6.2 reason 1, §2.1).
    const Vec3 n = Vec3(0.3, -1.0, 0.4).normalized();
    Vec3 e1, e2;
    test::plane_basis(n, e1, e2);
    const BurgersBond::Params p = bond();
    const std::vector<test::DiskPoint> fibres = test::disk_points(p.radius, n, 4, 16);
    std::vector<BurgersChannel::State<double>> f_n(fibres.size());
    std::vector<BurgersChannel::State<Vec3>> f_s(fibres.size());
    const BurgersChannel::Params fibre_n = per_area.params(), fibre_s = per_area.scaled(1.0 / n_b).params();
    std::mt19937_64 rng(61);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    BurgersBond::State s;
    double worst = 0.0;
    for (int k = 0; k < 300; ++k) {
        const double du_n = 1e-7 * u(rng), dth_n = 1e-4 * u(rng);   // [m], [rad]
        const Vec3 du_s = 1e-7 * (u(rng) * e1 + u(rng) * e2), dth_s = 1e-4 * (u(rng) * e1 + u(rng) * e2);
        ContactGeometry g;
        g.normal = n;
        g.relative_velocity = (du_n * n + du_s) / dt;
        g.relative_spin = (dth_n * n + dth_s) / dt;
        g.mean_spin_n = 0.0;   // the plane does not turn: fibres and bond share one frame
        const BurgersBond::Result r = BurgersBond::update(p, s, g, dt);
        s = r.state;
        double fn = 0.0, mn = 0.0;
        Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
        for (std::size_t i = 0; i < fibres.size(); ++i) {
            const Vec3& q = fibres[i].p;
            const double w = fibres[i].weight;
            f_n[i] = BurgersChannel::update(fibre_n, f_n[i], du_n + dth_s.cross(q).dot(n), dt);
            f_s[i] = BurgersChannel::update<Vec3>(fibre_s, f_s[i], Vec3(-(du_s + dth_n * n.cross(q))), dt);
            fn += w * f_n[i].force;
            ms += w * q.cross(Vec3(-f_n[i].force * n));
            fs += w * f_s[i].force;
            mn += w * q.cross(f_s[i].force).dot(n);
        }
        // Fibre loads are affine in q: the quadrature is exact; round-off ~1e-14 of each load.
        const double sf = std::max(std::abs(fn), fs.norm()) + 1e-30, sm = std::max(std::abs(mn), ms.norm()) + 1e-30;
        const double e = std::max({rel(s.normal.force, fn, sf), rel(s.shear.force, fs, sf),
                                   rel(s.twist.force, mn, sm), rel(s.bending.force, ms, sm)});
        worst = std::max(worst, e);
        ASSERT_LT(e, 1e-9) << "step " << k;   // theory.md §6.4 C6.1
    }
    std::printf("[ fibre disk ] 64 fibres, 300 random steps: max relative difference %.2e\n", worst);
}

// ---------------------------------------------------------------- creep, one channel at a time

TEST(BurgersBondCreep, NormalForceCreepsAsJOverArea)
{
    Driver d{bond()};
    const double f0 = -0.5e6 * area;   // tension [N]
    d.s.normal.force = f0;             // analytic post-jump state (theory.md §5.4)
    d.s.normal_dir = d.n();
    const BurgersClosedForm f(normal_ch);
    double u = f0 / normal_ch.k_m, e = 0.0, drift = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        const double du = BurgersChannel::increment_for(normal_ch.params(), d.s.normal, f0, dt);
        d.step({.stretch = -du});
        u += d.g.normal_velocity() * dt;   // approach seen by the law
        drift = std::max(drift, std::abs(d.force_n() - f0) / std::abs(f0));
        e = std::max(e, std::abs(u - f0 * f.creep(k * dt)));
        EXPECT_LT(d.force_s().norm() + std::abs(d.moment_n()) + d.moment_s().norm(), 1e-12 * std::abs(f0));
    }
    EXPECT_LT(drift, 1e-12);   // inverse of the A-scaled channel keeps F_n = F0: round-off
    EXPECT_LT(e, creep_tolerance(normal_ch, f0));   // u_n = F0 J_a(t) / A (theory.md §6.1)
    std::printf("[ creep normal ] error %.2e of tolerance %.2e\n", e, creep_tolerance(normal_ch, f0));
}

TEST(BurgersBondCreep, ShearForceCreepsAsNbTimesJOverArea)
{
    Driver d{bond()};
    const Vec3 dir = d.balls.tangent.cross(d.n());   // co-rotation shears A along t x n (theory.md §3 b)
    const Vec3 s0 = 0.3e6 * area * dir;
    d.s.shear.force = s0;
    d.s.normal_dir = d.n();
    const BurgersClosedForm f(shear_ch);
    Vec3 u_s = -s0 / shear_ch.k_m;   // F_s = -K u_s
    double e = 0.0, drift = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        const Vec3 x = BurgersChannel::increment_for<Vec3>(shear_ch.params(), d.s.shear, s0, dt);   // = -du_s
        d.step({.co_rotation = -x.dot(dir) / d.balls.distance()});
        u_s += d.g.shear_velocity() * dt;
        drift = std::max(drift, rel(d.force_s(), s0, s0.norm()));
        e = std::max(e, rel(u_s, Vec3(-s0 * f.creep(k * dt)), 1.0));
        EXPECT_LT(std::abs(d.force_n()) + std::abs(d.moment_n()), 1e-12 * s0.norm());
    }
    EXPECT_LT(drift, 1e-12);
    EXPECT_LT(e, creep_tolerance(shear_ch, s0.norm()));
    std::printf("[ creep shear ] error %.2e of tolerance %.2e\n", e, creep_tolerance(shear_ch, s0.norm()));
}

TEST(BurgersBondCreep, TwistingMomentCreepsAsNbTimesJOverPolarMoment)
{
    Driver d{bond()};
    const double m0 = 0.3e6 * polar / r_bar;   // rim shear stress 0.3 MPa [N m]
    d.s.twist.force = m0;
    d.s.normal_dir = d.n();
    const BurgersClosedForm f(twist_ch);
    double theta = -m0 / twist_ch.k_m, e = 0.0, drift = 0.0;   // M_n = -K theta_n
    for (int k = 1; k <= 3000; ++k) {
        const double x = BurgersChannel::increment_for(twist_ch.params(), d.s.twist, m0, dt);   // = -dtheta_n
        d.step({.twist = -x});
        theta += d.g.relative_spin.dot(d.n()) * dt;
        drift = std::max(drift, std::abs(d.moment_n() - m0) / m0);
        e = std::max(e, std::abs(theta + m0 * f.creep(k * dt)));
    }
    EXPECT_LT(drift, 1e-12);
    EXPECT_LT(e, creep_tolerance(twist_ch, m0));
    std::printf("[ creep twist ] error %.2e of tolerance %.2e\n", e, creep_tolerance(twist_ch, m0));
}

TEST(BurgersBondCreep, BendingMomentCreepsAsJOverInertia)
{
    Driver d{bond()};
    const Vec3& t = d.balls.tangent;
    const Vec3 m0 = 0.4e6 * inertia / r_bar * t;   // rim stress 0.4 MPa [N m]
    d.s.bending.force = m0;
    d.s.normal_dir = d.n();
    const BurgersClosedForm f(bending_ch);
    Vec3 theta = -m0 / bending_ch.k_m;   // M_s = -K theta_s
    double e = 0.0, drift = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        const Vec3 x = BurgersChannel::increment_for<Vec3>(bending_ch.params(), d.s.bending, m0, dt);   // = -dtheta_s
        d.step({.bending = -x.dot(t)});
        const Vec3 spin = d.g.relative_spin * dt;
        theta += spin - spin.dot(d.n()) * d.n();
        drift = std::max(drift, rel(d.moment_s(), m0, m0.norm()));
        e = std::max(e, rel(theta, Vec3(-m0 * f.creep(k * dt)), 1.0));
        EXPECT_LT(d.force_s().norm(), 1e-12 * m0.norm() / r_bar);   // counter-rotation: no shear
    }
    EXPECT_LT(drift, 1e-12);
    EXPECT_LT(e, creep_tolerance(bending_ch, m0.norm()));
    std::printf("[ creep bending ] error %.2e of tolerance %.2e\n", e, creep_tolerance(bending_ch, m0.norm()));
}

// ---------------------------------------------------------------- constant rate, then unloading

// Loads v [Phi(t) - 2 Phi(t - t1)] per channel, reversal at t1 = 2 s (theory.md §5.2, §6.1).
// Tolerance: BurgersConvergence measured 2.1e-5 of v C_m at dt = 0.0125 s, order 2:
// 1.4e-7 at dt = 1e-3 s; 1e-6 leaves a factor 7.
TEST(BurgersBondRamp, LoadingThenUnloadingFollowsPhiInEachChannel)
{
    constexpr int n1 = 2000;   // t1 = 2 s
    const double t1 = n1 * dt;
    struct Case {
        const char* name;
        test::TwoBallIncrements inc;   // per step while loading
        const BurgersConstants* ch;
        double rate;                   // input rate of the channel [m/s or rad/s]
    };
    const test::TwoBalls b = two_balls();
    const double w = 1e-6, phi = 2e-7, theta = 3e-6, psi = 4e-6;   // stretch [m/s], angles [rad/s]
    const Case cases[] = {
        {"normal", {.stretch = w * dt}, &normal_ch, -w},                         // input du_n = -w dt
        {"shear", {.co_rotation = phi * dt}, &shear_ch, -phi * b.distance()},    // input -du_s along t x n
        {"twist", {.twist = psi * dt}, &twist_ch, -psi},                         // input -dtheta_n
        {"bending", {.bending = theta * dt}, &bending_ch, -theta}};              // input -dtheta_s along t
    for (const Case& c : cases) {
        Driver d{bond()};
        const BurgersClosedForm f(*c.ch);
        const Vec3 dir = d.balls.tangent.cross(d.n());
        double e = 0.0;
        for (int k = 1; k <= 2 * n1; ++k) {
            test::TwoBallIncrements inc = c.inc;
            if (k > n1) inc = {-inc.stretch, -inc.co_rotation, -inc.bending, -inc.twist, 0.0};
            d.step(inc);
            const double want = f.ramp_unload_force(c.rate, t1, k * dt);
            const std::string name = c.name;
            const double got = name == "normal" ? d.force_n()
                             : name == "shear"  ? d.force_s().dot(dir)
                             : name == "twist"  ? d.moment_n()
                                                : d.moment_s().dot(d.balls.tangent);
            e = std::max(e, std::abs(got - want) / std::abs(c.rate * c.ch->c_m));
        }
        std::printf("[ ramp/unload %s ] max error %.2e of |v| C\n", c.name, e);
        EXPECT_LT(e, 1e-6) << c.name;
    }
}

// ---------------------------------------------------------------- C6.2 elastic limit

TEST(BurgersBondElastic, LockedDashpotsAreTheParallelBond)
{
    const BurgersFibre elastic{fibre.k_maxwell, inf, fibre.k_kelvin, inf};
    const BurgersBond::Params bp = bond(unbreakable, unbreakable, elastic);
    ParallelBond::Params pp;   // K_nb = k_mn, K_sb = k_mn / n_b (theory.md §6.2 reason 3)
    pp.k_n = fibre.k_maxwell;
    pp.k_s = fibre.k_maxwell / n_b;
    pp.radius = r_bar;
    pp.area = area;
    pp.inertia = inertia;
    pp.polar = polar;
    pp.sigma_c = pp.tau_c = unbreakable;
    const test::TwoBalls b = two_balls();
    auto compare = [&](const char* name, const test::Motion& motion, int steps) {
        const auto burgers = test::drive<BurgersBond>(bp, {}, r_a, r_b, motion, steps, dt);
        const auto parallel = test::drive<ParallelBond>(pp, {}, r_a, r_b, motion, steps, dt);
        ASSERT_EQ(burgers.size(), parallel.size());
        double f_scale = 0.0, m_scale = 0.0, e = 0.0;
        for (const auto& s : parallel) {
            f_scale = std::max(f_scale, s.result.force_on_a.norm());
            m_scale = std::max(m_scale, s.result.couple_on_a.norm());
        }
        for (std::size_t k = 0; k < parallel.size(); ++k) {
            const auto& x = burgers[k].result;
            const auto& y = parallel[k].result;
            e = std::max({e, rel(x.force_on_a, y.force_on_a, f_scale), rel(x.couple_on_a, y.couple_on_a, m_scale),
                          rel(x.sigma_max, y.sigma_max, std::abs(y.sigma_max) + 1e-300),
                          rel(x.tau_max, y.tau_max, y.tau_max + 1e-300)});
        }
        std::printf("[ elastic limit %s ] max relative difference %.2e\n", name, e);
        EXPECT_LT(e, 1e-12) << name;   // theory.md §6.4 C6.2: round-off over the steps
        EXPECT_GT(f_scale + m_scale, 0.0) << name;
    };
    auto two_ball = [&](test::TwoBallIncrements inc) {
        return [=](int k) { return test::two_ball_step(b, inc, k, dt); };
    };
    compare("stretch", two_ball({.stretch = 1e-8}), 200);
    compare("shear", two_ball({.co_rotation = 1e-5}), 200);
    compare("bending", two_ball({.bending = 1e-4}), 200);
    compare("twist", two_ball({.twist = 1e-4}), 200);
    // Mixed: both balls translate and spin, the normal turns every step (carry of §0.4 in both laws).
    const Vec3 xa0 = Vec3::Zero(), xb0 = b.distance() * b.normal;
    const Vec3 va(2e-6, -1e-6, 3e-6), vb(-1e-6, 2e-6, 0.5e-6), wa(0.3, -0.2, 0.1), wb(-0.1, 0.4, 0.2);
    compare("mixed", [&](int k) {
        test::PairKinematics m;
        m.a = {xa0 + (k * dt) * va, va, wa};
        m.b = {xb0 + (k * dt) * vb, vb, wb};
        return m;
    }, 400);
}

// ---------------------------------------------------------------- objectivity (theory.md §0.4, §6.1)

TEST(BurgersBondObjectivity, RigidRotationCarriesForcesAndKelvinStates)
{
    // A loaded bond relaxing (no relative motion) while the pair turns rigidly about an axis
    // across n: the swing of §0.4 is then the exact rotation, so the state must be the
    // rotated state of the same relaxation without rotation, to round-off. Both vectors of
    // each vector channel are carried (theory.md §6.1); u_k is set across F to see it.
    const test::TwoBalls b = two_balls();
    const Vec3 n0 = b.normal, t0 = b.tangent, w0 = n0.cross(t0);
    BurgersBond::State s0;
    s0.normal = {-0.2, -1e-7};
    s0.twist = {3e-5, 2e-4};
    s0.shear = {0.1 * t0 - 0.05 * w0, Vec3(-2e-7 * t0 + 3e-7 * w0)};
    s0.bending = {Vec3(2e-5 * w0), Vec3(-1e-4 * t0 + 2e-4 * w0)};
    s0.normal_dir = n0;
    const BurgersBond::Params p = bond();
    const Vec3 omega = 0.5 * (0.6 * t0 + 0.8 * w0);   // [rad/s], across n
    const Vec3 xa0 = Vec3::Zero(), xb0 = b.distance() * n0;
    BurgersBond::State turned = s0, still = s0;
    ContactGeometry at_rest;
    at_rest.normal = n0;
    double e_f = 0.0, e_k = 0.0;
    for (int k = 1; k <= 1000; ++k) {   // 0.5 rad in all
        const ContactGeometry g = test::geometry_of(test::rigid_rotation_step(xa0, xb0, 0.5 * xb0, omega, k, dt), r_a, r_b);
        turned = BurgersBond::update(p, turned, g, dt).state;
        still = BurgersBond::update(p, still, at_rest, dt).state;
        const Eigen::AngleAxisd rot(k * omega.norm() * dt, omega.normalized());
        e_f = std::max({e_f, rel(turned.shear.force, Vec3(rot * still.shear.force), s0.shear.force.norm()),
                        rel(turned.bending.force, Vec3(rot * still.bending.force), s0.bending.force.norm()),
                        rel(turned.normal.force, still.normal.force, std::abs(s0.normal.force)),
                        rel(turned.twist.force, still.twist.force, std::abs(s0.twist.force))});
        e_k = std::max({e_k, rel(turned.shear.u_kelvin, Vec3(rot * still.shear.u_kelvin), s0.shear.u_kelvin.norm()),
                        rel(turned.bending.u_kelvin, Vec3(rot * still.bending.u_kelvin), s0.bending.u_kelvin.norm())});
    }
    EXPECT_LT(e_f, 1e-12);   // exact rotations, 1000 steps of round-off
    EXPECT_LT(e_k, 1e-12);
    EXPECT_GT(rel(still.shear.force, s0.shear.force, s0.shear.force.norm()), 0.1);   // it did relax meanwhile
}

// ---------------------------------------------------------------- C6.4 rate-dependent breakage

struct BreakRun {
    int broken_at = 0;           // step that broke, 0: none
    double last_sigma = 0.0;     // sigma_max of the last intact step [Pa]
    double max_sigma_error = 0.0;
};

// Constant stretch rate (bending = false) or bending rate, sigma_max(t) = rate_term Phi_a(t).
BreakRun constant_rate(double sigma_c, double ratio, bool bending, int steps)
{
    Driver d{bond(sigma_c, sigma_c)};
    const BurgersClosedForm f(per_area);
    const double v = ratio * sigma_c / fibre.c_maxwell;   // v c_mn = ratio sigma_c (stretch) [m/s]
    const double theta_dot = v / r_bar;                   // R_bar theta' c_mn = ratio sigma_c [rad/s]
    test::TwoBallIncrements inc;
    if (bending) inc.bending = theta_dot * dt;
    else inc.stretch = v * dt;
    BreakRun out;
    for (int k = 1; k <= steps; ++k) {
        const BurgersBond::Result r = d.step(inc);
        if (r.broken) {
            EXPECT_EQ(r.mode, BreakMode::tension);
            EXPECT_TRUE(r.force_on_a.isZero() && r.couple_on_a.isZero());
            out.broken_at = k;
            return out;
        }
        out.last_sigma = r.sigma_max;
        out.max_sigma_error = std::max(out.max_sigma_error, std::abs(r.sigma_max - v * f.ramp(k * dt)) / sigma_c);
    }
    return out;
}

TEST(BurgersBondBreak, BreaksUnderConstantStretchOrBendingRateAtTStar)
{
    const double sigma_c = 1e6;
    const BurgersClosedForm f(per_area);
    for (bool bending : {false, true}) {
        const double ratio = 3.0;
        const double v = ratio * sigma_c / fibre.c_maxwell;
        double lo = 0.0, hi = 100.0;   // v Phi_a(t*) = sigma_c (theory.md §6.4), Phi_a increasing
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (v * f.ramp(mid) < sigma_c ? lo : hi) = mid;
        }
        const double t_star = lo;
        const BreakRun run = constant_rate(sigma_c, ratio, bending, 20000);
        ASSERT_GT(run.broken_at, 0) << bending;
        const double t_k = run.broken_at * dt;
        // sigma error <= 1e-6 sigma_c (order-2 bound of BurgersBondRamp) shifts the crossing by
        // 1e-6 sigma_c / (v G_a(t*)); the break step must bracket t* within that slack.
        const double slack = 1e-6 * sigma_c / (v * f.relaxation(t_star));
        EXPECT_GT(t_star, t_k - dt - slack) << bending;
        EXPECT_LE(t_star, t_k + slack) << bending;
        EXPECT_LT(run.max_sigma_error, 1e-6) << bending;
        std::printf("[ break %s ] t* = %.6f s, broke in step %d (t = %.3f s)\n", bending ? "bending" : "stretch",
                    t_star, run.broken_at, t_k);
    }
}

TEST(BurgersBondBreak, NoBreakWhenRateTimesViscosityIsBelowStrength)
{
    const double sigma_c = 1e6, ratio = 0.8;
    for (bool bending : {false, true}) {
        const BreakRun run = constant_rate(sigma_c, ratio, bending, 20000);   // 20 s = 10 tau_m
        EXPECT_EQ(run.broken_at, 0) << bending;   // sigma rises monotonically to 0.8 sigma_c (theory.md §6.4)
        EXPECT_LT(run.max_sigma_error, 1e-6) << bending;
        EXPECT_GT(run.last_sigma, 0.75 * sigma_c) << bending;   // close to the limit: the test is sharp
        EXPECT_LT(run.last_sigma, ratio * sigma_c) << bending;
    }
}

TEST(BurgersBondBreak, IsolatedBondNeverBreaksInCreep)
{
    const double sigma_c = 1e6;
    Driver d{bond(sigma_c, sigma_c)};
    const double f0 = -0.9 * sigma_c * area;   // constant tension at 0.9 sigma_c
    d.s.normal.force = f0;
    d.s.normal_dir = d.n();
    for (int k = 1; k <= 20000; ++k) {   // 20 s = 10 tau_m
        const double du = BurgersChannel::increment_for(normal_ch.params(), d.s.normal, f0, dt);
        const BurgersBond::Result r = d.step({.stretch = -du});
        ASSERT_FALSE(r.broken) << k;
        EXPECT_LT(rel(r.sigma_max, 0.9 * sigma_c, sigma_c), 1e-12);   // constant load, constant stress
    }
    // Meanwhile the bond stretched J(20 s) K_m = 1 + t/tau_m + (K_m/K_k)(1 - e^-40) = 13 times its
    // elastic extension (creep_tolerance bounds the discretisation error).
    const double elastic = -f0 / normal_ch.k_m;
    const double total = elastic + d.stretch;
    EXPECT_LT(std::abs(total + f0 * BurgersClosedForm(normal_ch).creep(20.0)), creep_tolerance(normal_ch, f0));
    EXPECT_NEAR(total / elastic, 13.0, 1e-9);
    std::printf("[ creep without break ] extension / elastic = %.6f\n", total / elastic);
}

// ---------------------------------------------------------------- check()

TEST(BurgersBondCheck, RejectsNonPositiveAndNaNNamingTheField)
{
    const BurgersBond::Params good = bond(1e6, 2e6);
    EXPECT_TRUE(BurgersBond::check(good).empty());
    using Field = double BurgersChannel::Params::*;
    const std::pair<Field, const char*> fields[] = {{&BurgersChannel::Params::k_maxwell, "k_maxwell"},
                                                    {&BurgersChannel::Params::c_maxwell, "c_maxwell"},
                                                    {&BurgersChannel::Params::k_kelvin, "k_kelvin"},
                                                    {&BurgersChannel::Params::c_kelvin, "c_kelvin"}};
    using Channel = BurgersChannel::Params BurgersBond::Params::*;
    const std::pair<Channel, const char*> channels[] = {{&BurgersBond::Params::normal, "normal."},
                                                        {&BurgersBond::Params::shear, "shear."},
                                                        {&BurgersBond::Params::twist, "twist."},
                                                        {&BurgersBond::Params::bending, "bending."}};
    for (const auto& [channel, prefix] : channels)
        for (const auto& [field, name] : fields)
            for (double v : {0.0, -1.0, nan}) {
                BurgersBond::Params p = good;
                (p.*channel).*field = v;
                const std::vector<Problem> probs = BurgersBond::check(p);
                ASSERT_EQ(probs.size(), 1u) << prefix << name << " = " << v;
                EXPECT_EQ(probs[0].field, std::string(prefix) + name);
            }
    using Scalar = double BurgersBond::Params::*;
    const std::pair<Scalar, const char*> scalars[] = {
        {&BurgersBond::Params::radius, "radius"},   {&BurgersBond::Params::area, "area"},
        {&BurgersBond::Params::inertia, "inertia"}, {&BurgersBond::Params::polar, "polar"},
        {&BurgersBond::Params::sigma_c, "sigma_c"}, {&BurgersBond::Params::tau_c, "tau_c"}};
    for (const auto& [field, name] : scalars)
        for (double v : {0.0, -1.0, nan}) {
            BurgersBond::Params p = good;
            p.*field = v;
            const std::vector<Problem> probs = BurgersBond::check(p);
            ASSERT_EQ(probs.size(), 1u) << name << " = " << v;
            EXPECT_EQ(probs[0].field, name);
        }
    // A normal-to-shear ratio n_b <= 0 or NaN shows in the shear and twist channels only.
    for (double ratio : {0.0, -2.5, nan}) {
        const BurgersBond::Params p = burgers_bond_params(fibre, ratio, lambda, r_a, r_b, 1e6, 2e6);
        const std::vector<Problem> probs = BurgersBond::check(p);
        EXPECT_FALSE(probs.empty()) << ratio;
        for (const Problem& q : probs)
            EXPECT_TRUE(q.field.starts_with("shear.") || q.field.starts_with("twist.")) << ratio << " " << q.field;
    }
}

}  // namespace
}  // namespace adem
