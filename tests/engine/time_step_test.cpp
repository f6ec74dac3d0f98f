// Time stepping and its stability (theory.md §7.1, §7.3; checks C7.1-C7.3).
//
// The single oscillator is a free ball bonded to a fixed ball, moving along the
// bond axis: a mass m on the spring k = K_nb A (the linear contact is switched
// off, so nothing else acts). Start (theory.md §7.3): x^0 at rest length, given
// v^0, first kick by dt/2, so v^{1/2} = v^0. The bond is incremental and starts
// unloaded, so after n steps it holds F = -k s^n with s^n = x^n - x^0 and
//   s^{n+1} - 2 s^n + s^{n-1} = -(omega dt)^2 s^n,  s^0 = 0,  s^1 = dt v^0,
// whose solution is s^n = dt v0 sin(n phi) / sin(phi), cos(phi) = 1 - (omega dt)^2/2
// for omega dt < 2 (the discrete cosine solution of the velocity), and
// s^n = dt v0 (r_1^n - r_2^n) / (r_1 - r_2) with real roots r_1 r_2 = 1 above 2.
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace adem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double radius = 1e-3;
constexpr double density = 2650.0;
constexpr double modulus = 1e9;

struct Spring {
    World w;
    double k = 0.0;       // [N/m]
    double mass = 0.0;    // [kg]
    double omega = 0.0;   // [rad/s]
    double v0 = 1e-3;     // v^{-1/2} along the bond [m/s]
};

Spring bonded_spring(double omega_dt, double lambda = 0.5, double n_bar = 2.5)
{
    Spring s;
    s.w = test::world_from_positions({Vec3::Zero(), Vec3(2.0 * radius, 0, 0)}, radius,
                                     test::material(density, 1e9, 2.5, 0.0));
    s.w.ball_ball_law = BallBallLaw::none;   // the bond alone: one linear spring in the axial mode
    s.w.balls[0].fixed = true;
    const double unbreakable = std::numeric_limits<double>::infinity();   // divergence tests overflow
    bond_pairs(s.w, test::bond_spec(modulus, n_bar, lambda, unbreakable, unbreakable), {{0, 1}});
    s.k = ParallelBond::stiffness(s.w.bonds[0].params).normal;
    s.mass = s.w.balls[1].mass;
    s.omega = std::sqrt(s.k / s.mass);
    s.w.balls[1].velocity = Vec3(s.v0, 0, 0);
    s.w.settings.dt_fixed = omega_dt / s.omega;
    s.w.settings.allow_unstable_dt = true;   // the sweep goes past the estimate on purpose
    return s;
}

// The discrete stretch s^{n+1} of the file head (both regimes), after n + 1 steps.
double discrete_stretch(double omega_dt, double dt_v0, int n)
{
    const double c = 1.0 - 0.5 * omega_dt * omega_dt;
    if (c > -1.0) {
        const double phi = std::acos(c);
        return dt_v0 * std::sin((n + 1) * phi) / std::sin(phi);
    }
    const double r1 = c - std::sqrt(c * c - 1.0), r2 = 1.0 / r1;   // |r1| > 1
    return dt_v0 * (std::pow(r1, n + 1) - std::pow(r2, n + 1)) / (r1 - r2);
}

// Stretch at step n from the bond's incremental force: F_n = -k s (tension negative).
double stretch(const Spring& s) { return -s.w.bonds[0].state.force_n / s.k; }

TEST(TimeStepSingleSpring, DiscreteSolutionOverTheStableRange)
{
    for (double omega_dt : {0.01, 0.1, 0.5, 1.0, 1.5, 1.9, 1.99, 1.999}) {
        Spring s = bonded_spring(omega_dt);
        prepare(s.w);
        const double dt_v0 = s.w.settings.dt * s.v0;
        const double amplitude = dt_v0 / std::sin(std::acos(1.0 - 0.5 * omega_dt * omega_dt));
        double worst = 0.0;
        for (int n = 0; n < 3000; ++n) {
            advance(s.w);
            worst = std::max(worst, std::abs(stretch(s) - discrete_stretch(omega_dt, dt_v0, n)));
        }
        // theory.md §7.3 C7.1: 1e-9 of the amplitude (round-off grows ~ n eps)
        EXPECT_LE(worst, 1e-9 * amplitude) << "omega dt = " << omega_dt;
        EXPECT_EQ(s.w.balls[1].position.y(), 0.0);   // the axial mode stays axial
    }
}

TEST(TimeStepSingleSpring, BoundedAtTheLimitDivergentAbove)
{
    {   // omega dt = 1.999: bounded by the discrete amplitude over 1e5 steps
        Spring s = bonded_spring(1.999);
        // E_kin + E_stored of the energy check reaches E_0 / (1 - (omega dt / 2)^2) = 1000.25 E_0
        // here (TimeStepChecks.EnergyCheckMeasureStaysBelowItsBound), just above the default
        // factor 1e3, which covers omega dt < 1.999.
        s.w.settings.blowup_factor = 1e4;
        prepare(s.w);
        const double dt_v0 = s.w.settings.dt * s.v0;
        const double amplitude = dt_v0 / std::sin(std::acos(1.0 - 0.5 * 1.999 * 1.999));
        double peak = 0.0;
        for (int n = 0; n < 100000; ++n) {
            advance(s.w);
            peak = std::max(peak, std::abs(stretch(s)));
        }
        EXPECT_LE(peak, amplitude * (1.0 + 1e-8));   // round-off only
        EXPECT_GE(peak, amplitude * (1.0 - 1e-3));   // the sampled peak reaches the envelope
    }
    {   // omega dt = 2.01: grows as |r_1|^n, r_1 = c - sqrt(c^2 - 1), c = 1 - 2.01^2/2
        Spring s = bonded_spring(2.01);
        s.w.settings.energy_check_every = 0;
        prepare(s.w);
        const double dt_v0 = s.w.settings.dt * s.v0;
        for (int n = 0; n < 40; ++n) {   // |s| < R/10: the geometry stays linear
            advance(s.w);
            const double want = discrete_stretch(2.01, dt_v0, n);
            EXPECT_LE(std::abs(stretch(s) - want), 1e-9 * std::abs(want)) << n;
        }
        const double c = 1.0 - 0.5 * 2.01 * 2.01;
        EXPECT_GT(std::abs(stretch(s)), 1e3 * dt_v0);                        // it diverged ...
        EXPECT_NEAR(std::abs(c - std::sqrt(c * c - 1.0)), 1.2213, 1e-4);   // ... at 22 % per step
    }
}

// C7.1 order: the run against the continuous s(t) = (v0/omega) sin(omega (t + dt)) over one
// period; amplitude error (omega dt)^2/8 and phase error (omega dt)^2/24 omega t: order 2.
TEST(TimeStepSingleSpring, CentralDifferenceIsSecondOrder)
{
    std::vector<double> err;
    for (double omega_dt : {0.1, 0.05, 0.025, 0.0125}) {
        Spring s = bonded_spring(omega_dt);
        prepare(s.w);
        const double dt = s.w.settings.dt;
        const int steps = static_cast<int>(std::ceil(2.0 * pi / omega_dt));
        double worst = 0.0;
        for (int n = 0; n < steps; ++n) {
            advance(s.w);
            worst = std::max(worst, std::abs(stretch(s) - s.v0 / s.omega * std::sin(s.omega * (n + 1) * dt)));
        }
        err.push_back(worst / (s.v0 / s.omega));
    }
    for (std::size_t k = 0; k + 1 < err.size(); ++k)
        EXPECT_NEAR(std::log2(err[k] / err[k + 1]), 2.0, 0.05);   // next term is O(dt^4)
    // leading coefficient: at t = 2 pi the phase error is 2 pi (omega dt)^2/24
    EXPECT_NEAR(err.back() / (2.0 * pi * 0.0125 * 0.0125 / 24.0), 1.0, 0.05);
}

// ---- estimate vs the true limit 2/omega_max (C7.2) --------------------------------

double true_limit(const World& w) { return 2.0 / test::omega_max(test::linear_model(w)); }

double estimate(World& w)
{
    prepare(w);   // detects the contact candidates the estimate sums over
    return estimate_critical_time_step(w).dt;
}

TEST(TimeStepEstimate, BelowTrueLimitForOneBondOrContact)
{
    double lo = 1e9, hi = 0.0;
    for (double ratio : {1.0, 10.0, 0.1})          // size ratio R_free / R_fixed, both ways
        for (double lambda : {0.1, 0.3, 1.0})
            for (double n_bar : {1.0, 2.5, 10.0, 100.0})
                for (bool bonded : {true, false}) {
                    const double r_b = radius * ratio;
                    const double overlap = bonded ? 0.0 : 1e-6 * radius;   // contact case: touching
                    World w = test::world_from_positions({Vec3::Zero(), Vec3(radius + r_b - overlap, 0, 0)},
                                                         {radius, r_b}, test::material(density, 1e8, n_bar, 0.5));
                    w.balls[0].fixed = true;
                    if (bonded) {
                        w.ball_ball_law = BallBallLaw::none;
                        bond_pairs(w, test::bond_spec(modulus, n_bar, lambda, 1e30, 1e30), {{0, 1}});
                    }
                    w.settings.dt_fixed = 1e-300;
                    const double est = estimate(w), limit = true_limit(w);
                    // theory.md §7.3: Rayleigh bound, dt_est <= 2 / omega_max (ratio >= 1)
                    EXPECT_LE(est, limit) << ratio << " " << lambda << " " << n_bar << " " << bonded;
                    lo = std::min(lo, limit / est);
                    hi = std::max(hi, limit / est);
                }
    std::printf("one spring set: (2/omega_max)/dt_est in [%.3f, %.3f]\n", lo, hi);
    EXPECT_GE(lo, 1.0);
}

// theory.md §7.3 per-body formula, exactly, for one free ball on one bond (plus a
// touching contact): k_t = K_n + K_s, k_r = K_s rho^2 + k_b + k_t.
TEST(TimeStepEstimate, PerBodyFormulaForOneBondAndContact)
{
    for (double ratio : {1.0, 10.0, 0.1})
        for (double n_bar : {1.0, 100.0}) {
            const double r_b = radius * ratio, overlap = 1e-6 * radius;
            World w = test::world_from_positions({Vec3::Zero(), Vec3(radius + r_b - overlap, 0, 0)}, {radius, r_b},
                                                 test::material(density, 1e8, 2.5, 0.5));
            w.balls[0].fixed = true;
            bond_pairs(w, test::bond_spec(modulus, n_bar, 0.5, 1e30, 1e30), {{0, 1}});
            w.settings.dt_fixed = 1e-300;
            const TimeStepEstimate est = [&] { prepare(w); return estimate_critical_time_step(w); }();
            const PairStiffness b = ParallelBond::stiffness(w.bonds[0].params);
            const LinearContact::Params c = linear_contact_params(w.springs_of(0), w.springs_of(1));
            const double rho = r_b - 0.5 * overlap;   // arm of the free ball (b of the pair)
            const double k_t = b.normal + b.shear + c.k_n + c.k_s;
            const double k_r = (b.shear + c.k_s) * rho * rho + b.bending + b.twisting;
            const Ball& free = w.balls[1];
            const double want = std::min(std::sqrt(free.mass / k_t), std::sqrt(free.inertia / k_r));
            EXPECT_NEAR(est.dt / want, 1.0, 1e-14) << ratio << " " << n_bar;
            EXPECT_EQ(est.ball, 1);
        }
}

// A random cluster of `n` balls, radii in [R, ratio R], each touching (gap in [0, 0.02 R_min])
// or slightly overlapping an earlier one, bonded where the gap is below 0.02 R_min.
World random_cluster(std::mt19937_64& rng, int n, double ratio, double lambda, double n_bar, double n_contact,
                     bool contacts)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> x;
    std::vector<double> r;
    x.push_back(Vec3::Zero());
    r.push_back(radius * (1.0 + (ratio - 1.0) * u(rng)));
    while (static_cast<int>(x.size()) < n) {
        const double rn = radius * (1.0 + (ratio - 1.0) * u(rng));
        const std::size_t host = static_cast<std::size_t>(u(rng) * x.size()) % x.size();
        Vec3 dir(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        dir.normalize();
        const double gap = contacts && u(rng) < 0.5 ? -1e-6 * radius : 0.02 * radius * u(rng);
        const Vec3 c = x[host] + (r[host] + rn + gap) * dir;
        bool clear = true;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j != host && (x[j] - c).norm() < r[j] + rn + 0.03 * radius) clear = false;
        if (!clear) continue;
        x.push_back(c);
        r.push_back(rn);
    }
    World w = test::world_from_positions(x, r, test::material(density, 2e8, n_contact, 0.5));
    w.ball_ball_law = contacts ? BallBallLaw::linear : BallBallLaw::none;
    bond_close_pairs(w, test::bond_spec(modulus, n_bar, lambda, 1e30, 1e30), 0.021 * radius);
    if (u(rng) < 0.5) w.balls[0].fixed = true;
    return w;
}

TEST(TimeStepEstimate, BelowTrueLimitForRandomBondedClusters)
{
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double lo = 1e9, hi = 0.0;
    for (int trial = 0; trial < 60; ++trial) {
        const double ratio = trial % 3 == 0 ? 10.0 : 1.0 + 2.0 * u(rng);
        const double lambda = 0.1 + 0.9 * u(rng);
        const double n_bar = std::pow(100.0, u(rng));   // 1 .. 100, log-uniform
        const double n_c = std::pow(100.0, u(rng));
        World w = random_cluster(rng, 3 + trial % 8, ratio, lambda, n_bar, n_c, trial % 2 == 0);
        w.settings.dt_fixed = 1e-300;
        const double est = estimate(w), limit = true_limit(w);
        EXPECT_LE(est, limit) << "trial " << trial;   // theory.md §7.3 bound
        lo = std::min(lo, limit / est);
        hi = std::max(hi, limit / est);
    }
    std::printf("random clusters: (2/omega_max)/dt_est in [%.3f, %.3f]\n", lo, hi);
}

// C7.3: the engine's true limit is 2/omega_max of the assembled K, M.
TEST(TimeStepCluster, BoundedBelowAndDivergentAboveTheTrueLimit)
{
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 3; ++trial) {
        World base = random_cluster(rng, 6, trial == 0 ? 10.0 : 2.0, 0.5, 2.5, 2.5, false);
        const double limit = true_limit(base);
        std::normal_distribution<double> g(0.0, 1e-6);
        for (Ball& b : base.balls)
            if (!b.fixed) {
                b.velocity = Vec3(g(rng), g(rng), g(rng));
                b.spin = Vec3(g(rng), g(rng), g(rng)) / b.radius;
            }
        for (double factor : {0.98, 1.02}) {
            World w = base;
            w.settings.dt_fixed = factor * limit;
            w.settings.allow_unstable_dt = true;
            prepare(w);
            const double e0 = energies(w).kinetic;
            double peak = 0.0;
            bool threw = false;
            try {
                for (int n = 0; n < 3000; ++n) {
                    advance(w);
                    peak = std::max(peak, energies(w).kinetic);
                }
            } catch (const InstabilityError&) {
                threw = true;
            }
            if (factor < 1.0) {
                EXPECT_FALSE(threw) << trial;
                // half-step energy exceeds the invariant by at most 1/(1 - (omega dt/2)^2) = 25.8
                EXPECT_LE(peak, 30.0 * e0) << trial;
            } else {
                // omega_max dt = 2.04: the top mode grows by 1.49 per step; the energy check
                // (every 100 steps, factor 1e3) must stop the run at step 100.
                EXPECT_TRUE(threw) << trial;
                EXPECT_EQ(w.step, 100) << trial;
            }
        }
    }
}

// ---- refusal and failure messages --------------------------------------------------

TEST(TimeStepChecks, PrepareRefusesDtAboveTheEstimate)
{
    Spring s = bonded_spring(0.1);
    s.w.settings.allow_unstable_dt = false;
    World probe = s.w;
    probe.settings.dt_fixed = 1e-300;
    const double est = estimate(probe);
    {
        World w = s.w;
        w.settings.dt_fixed = est * (1.0 + 1e-9);
        try {
            prepare(w);
            ADD_FAILURE() << "prepare accepted dt above the estimate";
        } catch (const InstabilityError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("exceeds the estimated stable limit"), std::string::npos) << msg;
            EXPECT_NE(msg.find("ball 1"), std::string::npos) << msg;   // the limiting ball
            EXPECT_NE(msg.find("allow_unstable_dt"), std::string::npos) << msg;
        }
    }
    {
        World w = s.w;
        w.settings.dt_fixed = est * (1.0 - 1e-9);
        EXPECT_NO_THROW(prepare(w));
    }
    {
        World w = s.w;
        w.settings.dt_fixed = 3.0 * est;
        w.settings.allow_unstable_dt = true;
        EXPECT_NO_THROW(prepare(w));
    }
}

// The energy check compares E = E_kin(v^n) + E_stored(step n) with the budget E_0 + W_in,
// v^n = v^{n-1/2} + dt/2 a^n. For one oscillator the leapfrog conserves exactly
// H = (m/2) v^{n+1/2} v^{n-1/2} + (k/2) s_n^2 = (m/2) (v^n)^2 + (k/2) s_n^2 (1 - (omega dt/2)^2),
// so E / H <= 1 / (1 - (omega dt/2)^2), and H = E_0 for a start from an unloaded spring.
// The sampled peak fills that bound.
TEST(TimeStepChecks, EnergyCheckMeasureStaysBelowItsBound)
{
    for (double omega_dt : {0.5, 1.9, 1.99}) {
        Spring s = bonded_spring(omega_dt);
        prepare(s.w);   // default check every 100 steps, factor 1e3
        const double e0 = s.w.energy.initial;
        double peak = 0.0;
        for (int n = 0; n < 20000; ++n) {
            advance(s.w);
            const Energies e = energies(s.w);
            peak = std::max(peak, (e.kinetic + e.stored) / e0);
        }
        const double bound = 1.0 / (1.0 - 0.25 * omega_dt * omega_dt);
        EXPECT_LE(peak, bound * (1.0 + 1e-9)) << omega_dt;   // exact invariant, round-off only
        EXPECT_GE(peak, bound * (1.0 - 1e-3)) << omega_dt;   // phases fill densely over 2e4 steps
    }
}

TEST(TimeStepChecks, RunAboveTheLimitStopsWithEnergyBlowUp)
{
    Spring s = bonded_spring(2.01);
    s.w.settings.energy_check_every = 100;
    prepare(s.w);
    try {
        for (int n = 0; n < 1000; ++n) advance(s.w);
        ADD_FAILURE() << "no InstabilityError";
    } catch (const InstabilityError& e) {
        const std::string msg = e.what();
        // The energy grows by |r_1|^2 = 1.49 per step, past 1e3 x budget well before step 100.
        EXPECT_EQ(s.w.step, 100);
        EXPECT_EQ(msg.rfind("step 100 ", 0), 0u) << msg;
        EXPECT_NE(msg.find("energy blow-up"), std::string::npos) << msg;
        EXPECT_NE(msg.find("fastest ball 1"), std::string::npos) << msg;
        EXPECT_NE(msg.find("estimated limit"), std::string::npos) << msg;
    }
}

TEST(TimeStepChecks, RunAboveTheLimitStopsAtNonFiniteState)
{
    Spring s = bonded_spring(2.01);
    s.w.settings.energy_check_every = 0;   // no energy check: the NaN/Inf guard must catch it
    prepare(s.w);
    // The linear divergence first has to carry the ball through the fixed one (|s| ~ 2R):
    // |s^n| ~ dt v0 |r_1|^n / |r_1 - r_2|; only then can the geometry degenerate.
    const double c = 1.0 - 0.5 * 2.01 * 2.01;
    const double r1 = std::abs(c - std::sqrt(c * c - 1.0));
    const double n_cross = std::log(2.0 * radius * (r1 + 1.0 / r1) / (s.w.settings.dt * s.v0)) / std::log(r1);
    try {
        for (int n = 0; n < 100000; ++n) advance(s.w);
        ADD_FAILURE() << "no InstabilityError";
    } catch (const InstabilityError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
        EXPECT_NE(msg.find("of ball 1"), std::string::npos) << msg;
        EXPECT_GE(static_cast<double>(s.w.step), n_cross - 1.0) << msg;
        EXPECT_EQ(msg.rfind("step " + std::to_string(s.w.step) + " ", 0), 0u) << msg;   // names the step
    }
}

}  // namespace
}  // namespace adem
