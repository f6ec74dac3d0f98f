// One Burger's channel as a pure update (theory.md §5): the closed forms used as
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

// The mastic of theory.md §9.2 read as one channel: K_m 2e6 N/m, C_m 4e6 N s/m,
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
    // The formulas of theory.md §5.1-5.2 typed here a second time, against the oracle.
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
    // G(0+) = K_m, Phi(inf) = C_m, r1 < 1/tau_k < r2 (theory.md §5.1-5.2).
    EXPECT_LT(rel(f.relaxation(0.0), c.k_m, c.k_m), 1e-14);
    EXPECT_LT(rel(f.ramp(1e3), c.c_m, c.c_m), 1e-14);
    EXPECT_LT(f.r1, 1.0 / c.tau_k());
    EXPECT_GT(f.r2, 1.0 / c.tau_k());
    // theory.md §9.2: with these constants and t1 = 3 s the unloading force is zero at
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
        // 2x2 solve with cond(I - dt/2 Jac) <= ~1e4 here: 1e-12 of the force scale (theory.md §5.4, C5.5).
        const double scale = std::abs(s.force) + k_m * std::abs(du) + c.k_k * std::abs(s.u_kelvin);
        EXPECT_LT(rel(next.force, y(0), scale), 1e-12) << trial;
        EXPECT_LT(rel(c.k_k * next.u_kelvin, c.k_k * y(1), scale), 1e-12) << trial;
        // The force-driven inverse undoes the update: the same arithmetic backwards.
        const double back = BurgersChannel::increment_for(c.params(), s, next.force, dt);
        EXPECT_LT(rel(back, du, scale / k_m), 1e-12) << trial;
        // Vec3 channels are the scalar update per component (theory.md §6.1): round-off.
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
    r.expect_order(2.0, 0.2);   // theory.md §5.4 C5.5: observed 2.0
}

TEST(BurgersConvergence, CreepByTheForceDrivenInverseIsSecondOrder)
{
    const BurgersClosedForm f(mastic);
    const double f0 = 1e3, t_end = 3.0;
    Refinement r;
    double force_drift = 0.0;
    for (int n : {30, 60, 120, 240}) {
        const double dt = t_end / n;
        BurgersChannel::State<double> s{f0, 0.0};   // analytic post-jump state (theory.md §5.4)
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
    // the state equations of theory.md §5.1; each step is fed the exact increment of u.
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
    r.expect_order(1.0, 0.2);   // theory.md §5.4 C5.6: the jump is a ramp over dt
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
                // theory.md §5.4: exact for any dt; a few roundings per step
                EXPECT_LT(rel(s.force, v * c.c_m, v * c.c_m), 1e-13) << ratio << " " << dt_over_tau;
            }
        }
    // From rest at dt = 10 tau_m the error decays as |rho|^n (theory.md §5.4): after n steps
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
                EXPECT_LT(err, 1e-6) << tau_m << " " << tk_ratio << " " << kk_ratio;   // theory.md §5.4 C5.7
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
                // theory.md §5.5: within 1 % of the deviation from K_m u (next term ~ t/tau <= 1e-3 of it)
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
            // Discrete solution F^k = a1 rho1^k + a2 rho2^k through F^0 = f0 and F^1 (theory.md §5.4).
            const double a2 = (forces[0] - rho(0) * f0) / (rho(1) - rho(0)), a1 = f0 - a2;
            for (int k = 1; k <= n; ++k) {
                const double fk = forces[k - 1];
                ASSERT_TRUE(std::isfinite(fk));
                EXPECT_LE(std::abs(fk), f0);   // bounded by the start value (theory.md §5.5)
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
            EXPECT_LT(rel(s.force, v * c.c_m, v * c.c_m), 1e-13) << tiny;   // theory.md §5.4 fixed point
        }
    }
}

// ---------------------------------------------------------------- C5.4 locked elements

TEST(BurgersLimits, LockedMaxwellDashpotIsTheStandardLinearSolid)
{
    BurgersConstants c = mastic;
    c.c_m = inf;
    const double k_sum = c.k_m + c.k_k, rate = k_sum / c.c_k;   // theory.md §5.3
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
    // G = K_m exp(-t/tau_m) (theory.md §5.3); trapezoid error (dt/tau_m)^2/12 of K_m u0.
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
        EXPECT_LT(rel(s.force, c.k_m * total, scale), 1e-12);   // theory.md §5.3: round-off over 1000 steps
        EXPECT_EQ(s.u_kelvin, 0.0);                              // the Kelvin element never moves
    }
}

TEST(BurgersLimits, InfiniteMaxwellSpringCreepsFromZero)
{
    BurgersConstants c = mastic;
    c.k_m = inf;
    const double f0 = 1e3, dt = 1e-3 * c.tau_k();
    BurgersChannel::State<double> s{f0, 0.0};
    double u = 0.0, e = 0.0;   // theory.md §5.3: no instantaneous elasticity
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
        p.*field = inf;   // infinite locks an element, except K_k (inf/inf, theory.md §5.4)
        EXPECT_EQ(BurgersChannel::check(p, "").size(), std::string(name) == "k_kelvin" ? 1u : 0u) << name;
    }
    EXPECT_EQ(BurgersChannel::check(BurgersChannel::Params{}, "").size(), 4u);   // defaults zero: all listed
}

// ---------------------------------------------------------------- robust form of the update

// theory.md §5.4 typed literally (A, B, C, D), the form the header rewrites; R is double
// or long double (64-bit mantissa, eps 5.4e-20: the reference for the round-off of both).
template <class R>
struct LiteralState {
    R force = 0, u_kelvin = 0;
};
template <class R>
LiteralState<R> literal_update(const BurgersChannel::Params& p, const LiteralState<R>& s, R du, R dt)
{
    const R k_m = p.k_maxwell, c_m = p.c_maxwell, k_k = p.k_kelvin, c_k = p.c_kelvin;
    const R a = 1 + k_k * dt / (2 * c_k), b = 1 - k_k * dt / (2 * c_k);
    const R c = 1 / k_m + dt / (2 * c_m) + dt / (2 * a * c_k);
    const R d = dt / (2 * c_m) + dt / (2 * a * c_k) - 1 / k_m;
    LiteralState<R> next;
    next.force = (du + (1 - b / a) * s.u_kelvin - d * s.force) / c;
    next.u_kelvin = (b * s.u_kelvin + dt / (2 * c_k) * (next.force + s.force)) / a;
    return next;
}
template <class R>
R literal_increment(const BurgersChannel::Params& p, const LiteralState<R>& s, R f, R dt)
{
    const R k_m = p.k_maxwell, c_m = p.c_maxwell, k_k = p.k_kelvin, c_k = p.c_kelvin;
    const R a = 1 + k_k * dt / (2 * c_k), b = 1 - k_k * dt / (2 * c_k);
    const R c = 1 / k_m + dt / (2 * c_m) + dt / (2 * a * c_k);
    const R d = dt / (2 * c_m) + dt / (2 * a * c_k) - 1 / k_m;
    return c * f + d * s.force - (1 - b / a) * s.u_kelvin;
}

TEST(BurgersRobustForm, EqualsTheLiteralFormOfPhysicsMd)
{
    using Long = long double;
    static_assert(std::numeric_limits<Long>::digits >= 64, "the reference needs extended precision");
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> decade(-3.0, 3.0), u(-1.0, 1.0);
    double worst_f = 0.0, worst_k = 0.0, worst_du = 0.0, worst_literal = 0.0, worst_lit_vs_new = 0.0;
    for (int trial = 0; trial < 20000; ++trial) {
        const double k_m = std::pow(10.0, decade(rng));
        BurgersConstants c = test::burgers_from_times(k_m, std::pow(10.0, decade(rng)), std::pow(10.0, decade(rng)),
                                                      std::pow(10.0, decade(rng)));
        const int lock = trial % 4;   // also the locked limits of theory.md §5.3 both forms support
        if (lock == 1) c.c_m = inf;
        if (lock == 2) c.c_k = inf;
        if (lock == 3) c.k_m = inf;
        const double dt = std::pow(10.0, decade(rng));
        const BurgersChannel::State<double> s{u(rng), u(rng) / c.k_k};
        const double du = u(rng) / k_m;
        const BurgersChannel::State<double> robust = BurgersChannel::update(c.params(), s, du, dt);
        const LiteralState<double> literal = literal_update<double>(c.params(), {s.force, s.u_kelvin}, du, dt);
        const LiteralState<Long> exact = literal_update<Long>(c.params(), {s.force, s.u_kelvin}, du, dt);
        // Force scale of the step: |F|, the incremental stiffness 1/C of §5.4 (K_m when no
        // dashpot acts, C_m/h-like when K_m = inf) times |du|, and K_k |u_k|.
        const double h = 0.5 * dt;
        const double k_step = 1.0 / (1.0 / c.k_m + h / c.c_m + h / (c.c_k + c.k_k * h));
        const double scale = std::abs(s.force) + k_step * std::abs(du) + c.k_k * std::abs(s.u_kelvin);
        worst_f = std::max(worst_f, double(std::abs(robust.force - exact.force)) / scale);
        worst_k = std::max(worst_k, double(std::abs(c.k_k * (robust.u_kelvin - exact.u_kelvin))) / scale);
        worst_literal = std::max(worst_literal, double(std::abs(literal.force - exact.force)) / scale);
        // The literal form's own rounding: 1 - B/A loses eps absolute when K_k dt/C_k << 1,
        // and it multiplies u_k with 1/C <= K_m: scale it by K_m |u_k| as well.
        const double literal_scale = scale + k_step * std::abs(s.u_kelvin);
        worst_lit_vs_new = std::max(worst_lit_vs_new, rel(robust.force, literal.force, literal_scale));
        const Long du_exact = literal_increment<Long>(c.params(), {s.force, s.u_kelvin}, robust.force, dt);
        worst_du = std::max(worst_du, double(std::abs(BurgersChannel::increment_for(c.params(), s, robust.force, dt)
                                                      - du_exact)) / (scale / k_step));
    }
    std::printf("[ robust vs literal ] vs §5.4 in long double, max error / scale: F %.2e, K_k u_k %.2e, du %.2e "
                "(literal form in double: F %.2e); robust vs literal in double %.2e\n",
                worst_f, worst_k, worst_du, worst_literal, worst_lit_vs_new);
    // Same algebra: the robust form is §5.4 to a few roundings of the terms (eps = 1.1e-16
    // each), 1e-15 of the scale |F| + |du|/C + K_k |u_k| (theory.md §5.4).
    EXPECT_LT(worst_f, 1e-15);
    EXPECT_LT(worst_k, 1e-15);
    EXPECT_LT(worst_du, 1e-15);
    EXPECT_LT(worst_lit_vs_new, 1e-15);   // and the double literal form within its own rounding
}

// theory.md §5.3 row "C_k -> 0": a Maxwell of spring K_s = K_m K_k/(K_m + K_k) and dashpot C_m.
// The Kelvin dashpot is free, so from rest (or from the post-jump state F = K_s u0,
// u_k = F/K_k) u_k = F/K_k at every step and the update is the Maxwell trapezoid
//   F' = (du + (1/K_s - h/C_m) F)/(1/K_s + h/C_m)   (theory.md §5.4 with C_k = inf, K_m -> K_s).
TEST(BurgersRobustForm, VanishingKelvinViscosityIsMaxwellWithTheSeriesSpring)
{
    const double dt = 1e-3 * mastic.tau_m(), u0 = 1e-3, v = 1e-3;
    for (double c_k : {1e-300, 5e-324}) {   // 5e-324: the smallest subnormal
        for (double k_k : {1e-3 * mastic.k_m, mastic.k_k, 1e3 * mastic.k_m}) {
            BurgersConstants c = mastic;
            c.k_k = k_k;
            c.c_k = c_k;
            EXPECT_TRUE(BurgersChannel::check(c.params(), "").empty());
            const double k_s = c.k_m * k_k / (c.k_m + k_k), h = 0.5 * dt;
            auto maxwell = [&](double f, double du) { return (du + (1.0 / k_s - h / c.c_m) * f) / (1.0 / k_s + h / c.c_m); };
            // relaxation from the post-jump state, and a ramp from rest
            for (bool ramp : {false, true}) {
                BurgersChannel::State<double> s{ramp ? 0.0 : k_s * u0, ramp ? 0.0 : k_s * u0 / k_k};
                double f_ref = s.force, e_discrete = 0.0, e_closed = 0.0;
                for (int k = 1; k <= 3000; ++k) {
                    const double du = ramp ? v * dt : 0.0;
                    s = BurgersChannel::update(c.params(), s, du, dt);
                    f_ref = maxwell(f_ref, du);
                    ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.u_kelvin)) << c_k << " " << k_k << " " << k;
                    const double t = k * dt, tau = c.c_m / k_s;
                    const double closed = ramp ? v * c.c_m * -std::expm1(-t / tau) : k_s * u0 * std::exp(-t / tau);
                    e_discrete = std::max(e_discrete, std::abs(s.force - f_ref));
                    e_closed = std::max(e_closed, std::abs(s.force - closed));
                    EXPECT_LT(rel(k_k * s.u_kelvin, s.force, std::abs(s.force) + k_s * u0), 1e-12);   // Kelvin at rest
                }
                const double scale = ramp ? v * c.c_m : k_s * u0;
                // Discrete Maxwell recursion: round-off, a few eps per step (F' = 2F - F (1 - dt/tau)
                // cancels) accumulated linearly over 3000 steps: 4 eps x 3000 = 3e-12.
                EXPECT_LT(e_discrete / scale, 3e-12) << c_k << " " << k_k << " " << ramp;
                // Closed form: trapezoid error (dt/tau)^2/12 per unit time constant, dt/tau <= 1e-3 x K_s/K_m.
                EXPECT_LT(e_closed / scale, 1e-7) << c_k << " " << k_k << " " << ramp;
            }
            // Creep by the inverse: u = F0 (1/K_s + t/C_m); the Kelvin spring takes F0/K_k at once.
            const double f0 = 1e3;
            BurgersChannel::State<double> s{f0, f0 / k_k};
            double u = f0 / k_s, e = 0.0;
            for (int k = 1; k <= 1000; ++k) {
                const double du = BurgersChannel::increment_for(c.params(), s, f0, dt);
                s = BurgersChannel::update(c.params(), s, du, dt);
                u += du;
                e = std::max(e, std::abs(u - f0 * (1.0 / k_s + k * dt / c.c_m)));
            }
            EXPECT_LT(e / (f0 / k_s), 1e-12) << c_k << " " << k_k;   // exact for a Maxwell creep: round-off
        }
    }
}

// theory.md §5.3 row "K_k -> inf": Maxwell (K_m, C_m); K_k = 1e300 with any C_k, including
// ones for which K_k dt/(2 C_k) overflows in the literal form (1e300/1e-300).
TEST(BurgersRobustForm, HugeKelvinSpringIsMaxwell)
{
    const double dt = 1e-3 * mastic.tau_m(), u0 = 1e-3;
    for (double c_k : {5e-324, 1e-300, 1.0, 1e300, inf}) {
        BurgersConstants c = mastic;
        c.k_k = 1e300;
        c.c_k = c_k;
        BurgersChannel::State<double> s{c.k_m * u0, 0.0};
        double e = 0.0;
        for (int k = 1; k <= 3000; ++k) {
            s = BurgersChannel::update(c.params(), s, 0.0, dt);
            ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.u_kelvin)) << c_k;
            e = std::max(e, std::abs(s.force - c.k_m * u0 * std::exp(-k * dt / c.tau_m())));
        }
        // G = K_m exp(-t/tau_m): trapezoid error (dt/tau_m)^2/12 ~ 1e-7, plus K_m/K_k = 1e-294.
        EXPECT_LT(e / (c.k_m * u0), 1e-6) << c_k;
    }
}

// Every accepted combination of extreme values and infinities gives finite states, for
// relaxation, a ramp and the force-driven inverse, at dt from 1e-6 to 1e6.
TEST(BurgersRobustForm, ExtremeParametersStayFinite)
{
    const double values[] = {5e-324, 1e-300, 1.0, 1e300, inf};
    int accepted = 0, rejected = 0;
    for (double k_m : values)
        for (double c_m : values)
            for (double k_k : {1e-300, 1.0, 1e300})
                for (double c_k : values)
                    for (double dt : {1e-6, 1.0, 1e6}) {
                        const BurgersChannel::Params p{k_m, c_m, k_k, c_k};
                        if (!BurgersChannel::check(p, "").empty()) {
                            ++rejected;
                            continue;
                        }
                        // Skip only where the exact coefficients leave the double range: the
                        // Kelvin step compliance h/(C_k + K_k h) or 1/K_m above 1e308.
                        const double h = 0.5 * dt;
                        if (h / (c_k + k_k * h) > 1e300 || 1.0 / k_m > 1e300 || h / c_m > 1e300) continue;
                        ++accepted;
                        const double f0 = 1.0, du = 1e-3;
                        BurgersChannel::State<double> s{f0, 0.0}, r{}, q{f0, 0.0};
                        for (int k = 0; k < 20; ++k) {
                            s = BurgersChannel::update(p, s, 0.0, dt);
                            r = BurgersChannel::update(p, r, du, dt);
                            const double x = BurgersChannel::increment_for(p, q, f0, dt);
                            q = BurgersChannel::update(p, q, x, dt);
                            ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.u_kelvin) && std::isfinite(r.force)
                                        && std::isfinite(r.u_kelvin) && std::isfinite(x) && std::isfinite(q.force))
                                << k_m << " " << c_m << " " << k_k << " " << c_k << " " << dt;
                            // A-stable (theory.md §5.4): |F| of the relaxation never above its start
                            // beyond round-off; the incremental stiffness 1/C <= K_m bounds the ramp.
                            EXPECT_LE(std::abs(s.force), f0 * (1.0 + 1e-12));
                            EXPECT_LE(std::abs(r.force), std::min(k_m, 1e308) * du * (k + 1) * (1.0 + 1e-12) + 1e-300);
                        }
                    }
    std::printf("[ extremes ] %d accepted sets finite, %d rejected by check()\n", accepted, rejected);
    EXPECT_GT(accepted, 500);
}

TEST(BurgersCheck, RejectsARigidMaxwellElementNamingBothFields)
{
    for (double c_k : {mastic.c_k, inf}) {
        BurgersChannel::Params p = mastic.params();
        p.k_maxwell = inf;
        p.c_maxwell = inf;
        p.c_kelvin = c_k;
        const std::vector<Problem> probs = BurgersChannel::check(p, "bending.");
        ASSERT_EQ(probs.size(), 1u) << c_k;
        EXPECT_EQ(probs[0].field, "bending.k_maxwell");
        EXPECT_EQ(probs[0].value, "inf");
        EXPECT_NE(probs[0].allowed.find("bending.c_maxwell"), std::string::npos) << probs[0].allowed;
    }
    // With C_k = inf as well the update is 0/0 (nothing gives: 1/C = 1/0), the reason for
    // the rule; every other combination of infinities is accepted and finite.
    BurgersChannel::Params rigid{inf, inf, mastic.k_k, inf};
    EXPECT_TRUE(std::isnan(BurgersChannel::update(rigid, BurgersChannel::State<double>{1.0, 0.0}, 0.0, 1e-3).force));
    for (int mask = 0; mask < 8; ++mask) {
        BurgersChannel::Params p = mastic.params();
        if (mask & 1) p.k_maxwell = inf;
        if (mask & 2) p.c_maxwell = inf;
        if (mask & 4) p.c_kelvin = inf;
        const bool rigid_maxwell = (mask & 3) == 3;
        EXPECT_EQ(BurgersChannel::check(p, "").size(), rigid_maxwell ? 1u : 0u) << mask;
        if (rigid_maxwell) continue;
        const BurgersChannel::State<double> s = BurgersChannel::update(p, BurgersChannel::State<double>{1.0, 1e-6}, 1e-6, 1e-3);
        EXPECT_TRUE(std::isfinite(s.force) && std::isfinite(s.u_kelvin)) << mask;
    }
}

}  // namespace
}  // namespace adem
