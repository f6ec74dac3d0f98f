// One Burger's channel as a pure update (physics.md §5): the closed forms used as
// references, C5.5 trapezoidal rule and order 2, C5.6 step as one increment, the
// constant-rate fixed point, C5.7 A-stability, C5.8 extremes of tau/dt, huge and tiny
// viscosities, C5.4 locked elements, check().
#include "laws/burgers_channel.hpp"
#include "oracles/cvode_reference.hpp"
#include "support/burgers_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace adem {
namespace {

using test::BurgersClosedForm;
using test::BurgersConstants;
using test::rel;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The mastic of physics.md §9.2 read as one channel: K_m 2e6 N/m, C_m 4e6 N s/m,
// K_k 1e6 N/m, C_k 0.5e6 N s/m (tau_m = 2 s, tau_k = 0.5 s).
const BurgersConstants mastic{2.0e6, 4.0e6, 1.0e6, 0.5e6};

// Max over the steps of |x_k - exact(t_k)|.
double max_error(const std::vector<double>& x, const std::function<double(double)>& exact, double dt)
{
    double e = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k)
        e = std::max(e, std::abs(x[k] - exact(static_cast<double>(k + 1) * dt)));
    return e;
}

// ---------------------------------------------------------------- the local closed forms

TEST(BurgersReference, OracleEqualsTheFormulasOfPhysicsMdAndItsNumbers)
{
    // The formulas of physics.md §5.1-5.2 typed here a second time, against the oracle.
    const BurgersClosedForm f(mastic);
    const BurgersConstants& c = mastic;
    const double p1 = c.c_m / c.k_m + c.c_m / c.k_k + c.c_k / c.k_k, p2 = c.c_m * c.c_k / (c.k_m * c.k_k);
    const double delta = std::sqrt(p1 * p1 - 4.0 * p2), r1 = 2.0 / (p1 + delta), r2 = (p1 + delta) / (2.0 * p2);
    const double pre = c.c_m / (p2 * (r2 - r1)), a1 = 1.0 - r1 * c.tau_k(), a2 = r2 * c.tau_k() - 1.0;
    EXPECT_LT(rel(f.r1, r1, r1), 1e-14);
    EXPECT_LT(rel(f.r2, r2, r2), 1e-14);
    for (double t : {1e-6, 0.01, 0.3, 1.0, 3.0, 10.0, 100.0}) {   // a few roundings each: 1e-13
        const double j = 1.0 / c.k_m + t / c.c_m - std::expm1(-t / c.tau_k()) / c.k_k;
        const double g = pre * (a1 * std::exp(-r1 * t) + a2 * std::exp(-r2 * t));
        const double phi = pre * (-a1 * std::expm1(-r1 * t) / r1 - a2 * std::expm1(-r2 * t) / r2);
        EXPECT_LT(rel(f.creep(t), j, j), 1e-13) << t;
        EXPECT_LT(rel(f.relaxation(t), g, c.k_m), 1e-13) << t;
        EXPECT_LT(rel(f.ramp(t), phi, phi), 1e-13) << t;
    }
    // G(0+) = K_m, Phi(inf) = C_m, r1 < 1/tau_k < r2 (physics.md §5.1-5.2).
    EXPECT_LT(rel(f.relaxation(0.0), c.k_m, c.k_m), 1e-14);
    EXPECT_LT(rel(f.ramp(1e3), c.c_m, c.c_m), 1e-14);
    EXPECT_LT(f.r1, 1.0 / c.tau_k());
    EXPECT_GT(f.r2, 1.0 / c.tau_k());
    // physics.md §9.2: with these constants and t1 = 3 s the unloading force is zero at
    // t0 - t1 = 1.667 s (four digits given there: 5e-4 s).
    EXPECT_NEAR(oracle::zero_force_time(f.o, 3.0) - 3.0, 1.667, 5e-4);
}

// ---------------------------------------------------------------- C5.5 trapezoidal rule

TEST(BurgersTrapezoid, OneStepIsTheTrapezoidalRuleOfTheStateEquations)
{
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> decade(-3.0, 3.0), u(-1.0, 1.0), dec2(-2.0, 2.0);
    for (int trial = 0; trial < 500; ++trial) {
        const double k_m = std::pow(10.0, decade(rng));
        const BurgersConstants c = test::burgers_from_times(k_m, std::pow(10.0, decade(rng)),
                                                            std::pow(10.0, decade(rng)), std::pow(10.0, dec2(rng)));
        const double tau = std::min(c.tau_m(), c.tau_k());
        const double dt = tau * std::pow(10.0, dec2(rng));
        const BurgersChannel::State<double> s{u(rng), u(rng) / c.k_k};
        const double du = u(rng) / k_m;
        const BurgersChannel::State<double> next = BurgersChannel::update(c.params(), s, du, dt);
        const Eigen::Vector2d y = test::trapezoid_step(c, {s.force, s.u_kelvin}, du, dt);
        // 2x2 solve with cond(I - dt/2 Jac) <= ~1e4 here: 1e-12 of the force scale (physics.md §5.4, C5.5).
        const double scale = std::abs(s.force) + k_m * std::abs(du) + c.k_k * std::abs(s.u_kelvin);
        EXPECT_LT(rel(next.force, y(0), scale), 1e-12) << trial;
        EXPECT_LT(rel(c.k_k * next.u_kelvin, c.k_k * y(1), scale), 1e-12) << trial;
        // The force-driven inverse undoes the update: the same arithmetic backwards.
        const double back = BurgersChannel::increment_for(c.params(), s, next.force, dt);
        EXPECT_LT(rel(back, du, scale / k_m), 1e-12) << trial;
        // Vec3 channels are the scalar update per component (physics.md §6.1): round-off.
        const BurgersChannel::State<Vec3> sv{Vec3(s.force, -2 * s.force, 0.5), Vec3(s.u_kelvin, 0.0, -s.u_kelvin)};
        const BurgersChannel::State<Vec3> nv = BurgersChannel::update<Vec3>(c.params(), sv, Vec3(du, 3 * du, -du), dt);
        for (int i = 0; i < 3; ++i) {
            const BurgersChannel::State<double> si{sv.force(i), sv.u_kelvin(i)};
            const double dui = Vec3(du, 3 * du, -du)(i);
            const BurgersChannel::State<double> ni = BurgersChannel::update(c.params(), si, dui, dt);
            EXPECT_LT(rel(nv.force(i), ni.force, 4 * scale), 1e-15) << trial;
            EXPECT_LT(rel(nv.u_kelvin(i), ni.u_kelvin, 4 * scale / c.k_k), 1e-15) << trial;
        }
    }
}

// ---------------------------------------------------------------- C5.5 order 2

struct Refinement {
    std::vector<double> errors;
    void report(const char* what) const
    {
        for (std::size_t i = 0; i + 1 < errors.size(); ++i)
            std::printf("[ %s ] error %.3e -> %.3e, order %.4f\n", what, errors[i], errors[i + 1],
                        test::observed_order(errors[i], errors[i + 1]));
    }
    void expect_order(double order, double tolerance) const
    {
        for (std::size_t i = 0; i + 1 < errors.size(); ++i)
            EXPECT_NEAR(test::observed_order(errors[i], errors[i + 1]), order, tolerance) << "refinement " << i;
    }
};

TEST(BurgersConvergence, RampThenUnloadIsSecondOrder)
{
    const BurgersClosedForm f(mastic);
    const double v = 1e-3, t1 = 3.0;   // [m/s], [s]; compared up to 2 t1
    Refinement r;
    for (int n1 : {30, 60, 120, 240}) {                  // steps per t1: the kink falls on a step boundary
        const double dt = t1 / n1;
        const auto forces = test::channel_forces(
            mastic.params(), {}, [&](int k) { return k <= n1 ? v * dt : -v * dt; }, 2 * n1, dt);
        r.errors.push_back(max_error(forces, [&](double t) { return f.ramp_unload_force(v, t1, t); }, dt) / (v * mastic.c_m));
    }
    r.report("ramp/unload");
    r.expect_order(2.0, 0.2);   // physics.md §5.4 C5.5: observed 2.0
}

TEST(BurgersConvergence, CreepByTheForceDrivenInverseIsSecondOrder)
{
    const BurgersClosedForm f(mastic);
    const double f0 = 1e3, t_end = 3.0;
    Refinement r;
    double force_drift = 0.0;
    for (int n : {30, 60, 120, 240}) {
        const double dt = t_end / n;
        BurgersChannel::State<double> s{f0, 0.0};   // analytic post-jump state (physics.md §5.4)
        double u = f0 / mastic.k_m, e = 0.0;
        for (int k = 1; k <= n; ++k) {
            const double du = BurgersChannel::increment_for(mastic.params(), s, f0, dt);
            s = BurgersChannel::update(mastic.params(), s, du, dt);
            u += du;
            force_drift = std::max(force_drift, std::abs(s.force - f0) / f0);
            e = std::max(e, std::abs(u - f0 * f.creep(k * dt)));
        }
        r.errors.push_back(e / (f0 / mastic.k_m));
    }
    EXPECT_LT(force_drift, 1e-12);   // inverse then update returns F0: round-off
    r.report("creep");
    r.expect_order(2.0, 0.2);
}

TEST(BurgersConvergence, RelaxationFromThePostJumpStateIsSecondOrder)
{
    const BurgersClosedForm f(mastic);
    const double u0 = 1e-3, t_end = 3.0;
    Refinement r;
    for (int n : {30, 60, 120, 240}) {
        const double dt = t_end / n;
        const auto forces = test::channel_forces(mastic.params(), {mastic.k_m * u0, 0.0}, [](int) { return 0.0; }, n, dt);
        r.errors.push_back(max_error(forces, [&](double t) { return u0 * f.relaxation(t); }, dt) / (mastic.k_m * u0));
    }
    r.report("relaxation");
    r.expect_order(2.0, 0.2);
}

TEST(BurgersConvergence, SmoothInputAgainstCvodeIsSecondOrder)
{
    // u = U sin(omega t) has no closed form here: the reference is CVODE (BDF, rtol 1e-11) on
    // the state equations of physics.md §5.1; each step is fed the exact increment of u.
    const double amp = 1e-3, omega = 2.0, t_end = 3.0;   // [m], [rad/s], [s]
    const oracle::BurgersConstants o{mastic.k_m, mastic.c_m, mastic.k_k, mastic.c_k};
    const oracle::CvodeTolerances tol{1e-11, 1e-11 * mastic.k_m * amp, 1e-11 * amp};
    Refinement r;
    for (int n : {30, 60, 120, 240}) {
        const double dt = t_end / n;
        std::vector<double> times;
        for (int k = 1; k <= n; ++k) times.push_back(k * dt);
        const auto ref = oracle::integrate_displacement_driven(
            o, [&](double t) { return amp * omega * std::cos(omega * t); }, {}, 0.0, times, {}, tol);
        const auto forces = test::channel_forces(
            mastic.params(), {}, [&](int k) { return amp * (std::sin(omega * k * dt) - std::sin(omega * (k - 1) * dt)); },
            n, dt);
        double e = 0.0;
        for (int k = 0; k < n; ++k) e = std::max(e, std::abs(forces[k] - ref[k].force));
        r.errors.push_back(e / (mastic.k_m * amp));
    }
    r.report("sine vs CVODE");
    r.expect_order(2.0, 0.2);   // CVODE error ~1e-10, far below the 1e-5 of the finest run
}

TEST(BurgersConvergence, StepFedAsOneIncrementIsFirstOrder)
{
    const BurgersClosedForm f(mastic);
    const double u0 = 1e-3, t_end = 3.0;
    Refinement r;
    for (int n : {60, 120, 240, 480}) {
        const double dt = t_end / n;
        const auto forces = test::channel_forces(mastic.params(), {}, [&](int k) { return k == 1 ? u0 : 0.0; }, n, dt);
        r.errors.push_back(max_error(forces, [&](double t) { return u0 * f.relaxation(t); }, dt) / (mastic.k_m * u0));
    }
    r.report("step as one increment");
    r.expect_order(1.0, 0.2);   // physics.md §5.4 C5.6: the jump is a ramp over dt
}

// ---------------------------------------------------------------- constant-rate fixed point

TEST(BurgersConvergence, ConstantRateFixedPointIsExactlyVTimesCm)
{
    const double v = 2e-3;
    for (double ratio : {0.1, 1.0, 10.0})
        for (double dt_over_tau : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
            const BurgersConstants c = test::burgers_from_times(3e5, 1.5, 0.4, ratio);
            const double dt = dt_over_tau * c.tau_k();
            BurgersChannel::State<double> s{v * c.c_m, v * c.c_m / c.k_k};   // F* = v C_m, u_k* = F*/K_k
            for (int k = 0; k < 20; ++k) {
                s = BurgersChannel::update(c.params(), s, v * dt, dt);
                // physics.md §5.4: exact for any dt; a few roundings per step
                EXPECT_LT(rel(s.force, v * c.c_m, v * c.c_m), 1e-13) << ratio << " " << dt_over_tau;
            }
        }
    // From rest at dt = 10 tau_m the error decays as |rho|^n (physics.md §5.4): after n steps
    // with |rho|max^n = 1e-15 it is round-off (1e-12 leaves room for the modal constants).
    const BurgersConstants c = test::burgers_from_times(3e5, 1.5, 0.4, 2.0);
    const double dt = 10.0 * 1.5;
    const double rho_max = test::trapezoid_eigenvalues(BurgersClosedForm(c), dt).cwiseAbs().maxCoeff();
    const int n = static_cast<int>(std::ceil(std::log(1e-15) / std::log(rho_max)));
    const auto forces = test::channel_forces(c.params(), {}, [&](int) { return v * dt; }, n, dt);
    EXPECT_LT(rel(forces.back(), v * c.c_m, v * c.c_m), 1e-12) << n << " steps";
}

// ---------------------------------------------------------------- C5.7 A-stability

TEST(BurgersStability, UpdateEigenvaluesAreTrapezoidalAndInsideTheUnitCircle)
{
    const double dt = 1.0;
    double worst = 0.0, largest = 0.0;
    int cases = 0;
    for (double tau_m = 1e-4; tau_m <= 1.01e6; tau_m *= 10.0)
        for (double tk_ratio : {1e-3, 1e-2, 0.1, 1.0, 10.0, 1e2, 1e3})
            for (double kk_ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
                const BurgersConstants c = test::burgers_from_times(1.0, tau_m * dt, tk_ratio * tau_m * dt, kk_ratio);
                const Eigen::Matrix2d m = test::update_matrix(c.params(), dt);
                const Eigen::EigenSolver<Eigen::Matrix2d> es(m);
                Eigen::Vector2d got = es.eigenvalues().real();
                const Eigen::Vector2d want = test::trapezoid_eigenvalues(BurgersClosedForm(c), dt);
                EXPECT_LT(es.eigenvalues().imag().cwiseAbs().maxCoeff(), 1e-6);   // real, distinct rates
                std::sort(got.data(), got.data() + 2);
                Eigen::Vector2d w = want;
                std::sort(w.data(), w.data() + 2);
                const double err = (got - w).cwiseAbs().maxCoeff();
                worst = std::max(worst, err);
                largest = std::max(largest, got.cwiseAbs().maxCoeff());
                EXPECT_LT(err, 1e-6) << tau_m << " " << tk_ratio << " " << kk_ratio;   // physics.md §5.4 C5.7
                EXPECT_LT(got.cwiseAbs().maxCoeff(), 1.0) << tau_m << " " << tk_ratio << " " << kk_ratio;
                ++cases;
            }
    std::printf("[ A-stability ] %d parameter sets, max eigenvalue error %.2e, max |rho| = 1 - %.2e\n", cases,
                worst, 1.0 - largest);
}

// ---------------------------------------------------------------- C5.8 extremes of tau/dt

TEST(BurgersExtremes, LongTimesAreElasticWithMaxwellSpring)
{
    const double dt = 1e-3, v = 1e-4;
    for (double tau_over_dt : {1e6, 1e8})
        for (double kk_ratio : {0.1, 1.0, 10.0}) {
            const BurgersConstants c = test::burgers_from_times(5e6, tau_over_dt * dt, tau_over_dt * dt, kk_ratio);
            const int n = 1000;
            const auto forces = test::channel_forces(c.params(), {}, [&](int) { return v * dt; }, n, dt);
            double worst = 0.0;
            for (int k = 1; k <= n; ++k) {
                const double t = k * dt, u = v * t;
                const double elastic = c.k_m * u;
                const double approx = elastic * (1.0 - 0.5 * t * (1.0 / c.tau_m() + c.k_m / (c.k_k * c.tau_k())));
                // physics.md §5.5: within 1 % of the deviation from K_m u (next term ~ t/tau <= 1e-3 of it)
                worst = std::max(worst, std::abs(forces[k - 1] - approx) / std::abs(elastic - approx));
            }
            EXPECT_LT(worst, 0.01) << tau_over_dt << " " << kk_ratio;
        }
}

TEST(BurgersExtremes, ShortTimesRingBoundedAndDecayOnlyByRho)
{
    const double dt = 1.0, u0 = 1e-3;
    for (double tau_over_dt : {1e-4, 1e-6})
        for (double kk_ratio : {0.1, 1.0, 10.0}) {
            const BurgersConstants c = test::burgers_from_times(1e6, tau_over_dt * dt, tau_over_dt * dt, kk_ratio);
            const BurgersClosedForm f(c);
            const Eigen::Vector2d rho = test::trapezoid_eigenvalues(f, dt);
            const double f0 = c.k_m * u0;
            const int n = 200;
            const auto forces = test::channel_forces(c.params(), {f0, 0.0}, [](int) { return 0.0; }, n, dt);
            // Discrete solution F^k = a1 rho1^k + a2 rho2^k through F^0 = f0 and F^1 (physics.md §5.4).
            const double a2 = (forces[0] - rho(0) * f0) / (rho(1) - rho(0)), a1 = f0 - a2;
            for (int k = 1; k <= n; ++k) {
                const double fk = forces[k - 1];
                ASSERT_TRUE(std::isfinite(fk));
                EXPECT_LE(std::abs(fk), f0);   // bounded by the start value (physics.md §5.5)
                const double modal = a1 * std::pow(rho(0), k) + a2 * std::pow(rho(1), k);
                EXPECT_LT(rel(fk, modal, f0), 1e-9) << k;   // round-off over 200 steps and in rho
                if (k > 1) {
                    EXPECT_LT(fk * forces[k - 2], 0.0) << k;   // period-2 ringing
                }
                if (k < n) {   // two-step mean near the quasi-static 0: initial deviation times 2/(r1 dt)
                    EXPECT_LE(std::abs(0.5 * (fk + forces[k])), f0 * 2.0 / (f.r1 * dt)) << k;
                }
            }
            // Not relaxed after 200 steps, though G(200 dt) = 0 in double: |F| = |a1| |rho1|^200.
            const double rho_max = rho.cwiseAbs().maxCoeff();
            EXPECT_GT(std::abs(forces.back()), 0.5 * std::abs(a1) * std::pow(rho_max, n));
            std::printf("[ ringing ] tau/dt %.0e K_k/K_m %.1f: |F^200|/(K_m u0) = %.4f, |rho|max = 1 - %.2e\n",
                        tau_over_dt, kk_ratio, std::abs(forces.back()) / f0, 1.0 - rho_max);

            // Ramp at rate v from rest: |F| below K_m |du|, two-step mean near v C_m.
            const double v = 1e-3;
            const auto ramp = test::channel_forces(c.params(), {}, [&](int) { return v * dt; }, n, dt);
            for (int k = 1; k <= n; ++k) {
                ASSERT_TRUE(std::isfinite(ramp[k - 1]));
                EXPECT_LE(std::abs(ramp[k - 1]), c.k_m * v * dt);
                if (k < n) {
                    EXPECT_LE(std::abs(0.5 * (ramp[k - 1] + ramp[k]) - v * c.c_m), v * c.c_m * 2.0 / (f.r1 * dt)) << k;
                }
            }
        }
}

TEST(BurgersExtremes, HugeAndTinyViscosities)
{
    const double dt = 1e-3, v = 1e-3, k_m = 1e7;
    // Huge: tau = 1e30 dt, a spring K_m to relative N dt / tau = 1e-27, i.e. round-off.
    const BurgersConstants huge = test::burgers_from_times(k_m, 1e30 * dt, 1e30 * dt, 1.0);
    const auto stiff = test::channel_forces(huge.params(), {}, [&](int) { return v * dt; }, 100, dt);
    for (int k = 1; k <= 100; ++k) EXPECT_LT(rel(stiff[k - 1], k_m * v * dt * k, k_m * v * dt * k), 1e-13);
    // Tiny: tau = 1e-30 dt (and 1e-200 dt): finite, bounded, fixed point v C_m held.
    for (double tiny : {1e-30, 1e-200}) {
        const BurgersConstants c = test::burgers_from_times(k_m, tiny * dt, tiny * dt, 1.0);
        const auto soft = test::channel_forces(c.params(), {}, [&](int) { return v * dt; }, 100, dt);
        for (double fk : soft) {
            ASSERT_TRUE(std::isfinite(fk));
            EXPECT_LE(std::abs(fk), k_m * v * dt);
        }
        BurgersChannel::State<double> s{v * c.c_m, v * c.c_m / c.k_k};
        for (int k = 0; k < 10; ++k) {
            s = BurgersChannel::update(c.params(), s, v * dt, dt);
            EXPECT_LT(rel(s.force, v * c.c_m, v * c.c_m), 1e-13) << tiny;   // physics.md §5.4 fixed point
        }
    }
}

// ---------------------------------------------------------------- C5.4 locked elements

TEST(BurgersLimits, LockedMaxwellDashpotIsTheStandardLinearSolid)
{
    BurgersConstants c = mastic;
    c.c_m = inf;
    const double k_sum = c.k_m + c.k_k, rate = k_sum / c.c_k;   // physics.md §5.3
    const double dt = 1e-3 / rate, u0 = 1e-3, f0 = 1e3;
    const int n = 5000;   // t = 5 / rate
    const auto forces = test::channel_forces(c.params(), {c.k_m * u0, 0.0}, [](int) { return 0.0; }, n, dt);
    const auto g_sls = [&](double t) {
        return c.k_m * c.k_k / k_sum + c.k_m * c.k_m / k_sum * std::exp(-t * rate);
    };
    // Trapezoid error of one mode: (rate dt)^2 / 12 = 8e-8 of its amplitude; 1e-6 leaves 10x.
    EXPECT_LT(max_error(forces, [&](double t) { return u0 * g_sls(t); }, dt) / (c.k_m * u0), 1e-6);
    // Creep by the inverse: J = 1/K_m + (1 - exp(-t/tau_k))/K_k; same error scale in dt/tau_k.
    const double dtc = 1e-3 * c.tau_k();
    BurgersChannel::State<double> s{f0, 0.0};
    double u = f0 / c.k_m, e = 0.0;
    for (int k = 1; k <= 5000; ++k) {
        const double du = BurgersChannel::increment_for(c.params(), s, f0, dtc);
        s = BurgersChannel::update(c.params(), s, du, dtc);
        u += du;
        e = std::max(e, std::abs(u - f0 * (1.0 / c.k_m - std::expm1(-k * dtc / c.tau_k()) / c.k_k)));
    }
    EXPECT_LT(e / (f0 / c.k_m), 1e-6);
}

TEST(BurgersLimits, LockedKelvinDashpotIsMaxwell)
{
    BurgersConstants c = mastic;
    c.c_k = inf;
    const double dt = 1e-3 * c.tau_m(), u0 = 1e-3;
    const auto forces = test::channel_forces(c.params(), {c.k_m * u0, 0.0}, [](int) { return 0.0; }, 5000, dt);
    // G = K_m exp(-t/tau_m) (physics.md §5.3); trapezoid error (dt/tau_m)^2/12 of K_m u0.
    EXPECT_LT(max_error(forces, [&](double t) { return u0 * c.k_m * std::exp(-t / c.tau_m()); }, dt) / (c.k_m * u0), 1e-6);
}

TEST(BurgersLimits, BothDashpotsLockedIsTheSpringKm)
{
    BurgersConstants c = mastic;
    c.c_m = inf;
    c.c_k = inf;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e-4, 1e-4);
    BurgersChannel::State<double> s;
    double total = 0.0, scale = 0.0;
    for (int k = 0; k < 1000; ++k) {
        const double du = u(rng);
        total += du;
        scale = std::max(scale, c.k_m * std::abs(total));
        s = BurgersChannel::update(c.params(), s, du, 0.1);
        EXPECT_LT(rel(s.force, c.k_m * total, scale), 1e-12);   // physics.md §5.3: round-off over 1000 steps
        EXPECT_EQ(s.u_kelvin, 0.0);                              // the Kelvin element never moves
    }
}

TEST(BurgersLimits, InfiniteMaxwellSpringCreepsFromZero)
{
    BurgersConstants c = mastic;
    c.k_m = inf;
    const double f0 = 1e3, dt = 1e-3 * c.tau_k();
    BurgersChannel::State<double> s{f0, 0.0};
    double u = 0.0, e = 0.0;   // physics.md §5.3: no instantaneous elasticity
    for (int k = 1; k <= 3000; ++k) {
        const double du = BurgersChannel::increment_for(c.params(), s, f0, dt);
        s = BurgersChannel::update(c.params(), s, du, dt);
        u += du;
        const double t = k * dt;
        e = std::max(e, std::abs(u - f0 * (t / c.c_m - std::expm1(-t / c.tau_k()) / c.k_k)));
        EXPECT_LT(rel(s.force, f0, f0), 1e-12);
    }
    EXPECT_LT(e / (f0 / c.k_k), 1e-6);   // Kelvin mode error (dt/tau_k)^2/(12 e) = 3e-8
}

// ---------------------------------------------------------------- check()

TEST(BurgersCheck, RejectsNonPositiveAndNaNNamingTheField)
{
    const BurgersChannel::Params good = mastic.params();
    EXPECT_TRUE(BurgersChannel::check(good, "bond.").empty());
    using Field = double BurgersChannel::Params::*;
    const std::pair<Field, const char*> fields[] = {{&BurgersChannel::Params::k_maxwell, "k_maxwell"},
                                                    {&BurgersChannel::Params::c_maxwell, "c_maxwell"},
                                                    {&BurgersChannel::Params::k_kelvin, "k_kelvin"},
                                                    {&BurgersChannel::Params::c_kelvin, "c_kelvin"}};
    for (const auto& [field, name] : fields) {
        for (double v : {0.0, -1.0, -inf, nan}) {
            BurgersChannel::Params p = good;
            p.*field = v;
            const std::vector<Problem> probs = BurgersChannel::check(p, "bond.");
            ASSERT_EQ(probs.size(), 1u) << name << " = " << v;
            EXPECT_EQ(probs[0].field, std::string("bond.") + name);
            EXPECT_NE(probs[0].allowed.find("> 0"), std::string::npos);
        }
        BurgersChannel::Params p = good;
        p.*field = inf;   // infinite locks an element, except K_k (inf/inf, physics.md §5.4)
        EXPECT_EQ(BurgersChannel::check(p, "").size(), std::string(name) == "k_kelvin" ? 1u : 0u) << name;
    }
    EXPECT_EQ(BurgersChannel::check(BurgersChannel::Params{}, "").size(), 4u);   // defaults zero: all listed
}

}  // namespace
}  // namespace adem
