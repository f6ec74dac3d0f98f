// The CVODE reference against the closed forms (theory.md §5.2, §9.1-9.2; C5.1-C5.3, C9.1):
// two independent routes to the same Burger's response must agree to 1e-8.
#include "oracles/burgers_closed_form.hpp"
#include "oracles/cvode_reference.hpp"

#include "core/gsl_handle.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace adem::oracle {
namespace {

// tau_m = 2 s, tau_k = 1 s (tau_k/tau_m = 0.5, theory.md §10 C5.1-C5.3), K_k/K_m = 0.5.
const BurgersConstants channel{.k_maxwell = 2e6, .c_maxwell = 4e6, .k_kelvin = 1e6, .c_kelvin = 1e6};
// theory.md §9.2 example.
const BurgersMaterial binder{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};

// theory.md §9.1: rtol 1e-10, atol 1e-10 of each component's scale. The global error of BDF
// stays within ~10-100 rtol, so 1e-8 relative is the agreement asserted below.
CvodeTolerances tolerances(double force_scale, double displacement_scale)
{
    return {.rtol = 1e-10, .atol_0 = 1e-10 * force_scale, .atol_1 = 1e-10 * displacement_scale};
}

std::vector<double> linspace(double a, double b, int n)
{
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
    return v;
}

// max |a - b| / max |b| over a history.
double history_error(const std::vector<double>& a, const std::vector<double>& b)
{
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        diff = std::max(diff, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(b[i]));
    }
    return diff / scale;
}

std::vector<double> forces(const std::vector<ChannelState>& s)
{
    std::vector<double> f;
    for (const ChannelState& x : s) f.push_back(x.force);
    return f;
}

// Bracketing root of a scalar function on [lo, hi] (GSL Brent), to 1e-12 s.
template <class F>
double brent(F f, double lo, double hi)
{
    const GslErrorsAsStatus quiet;
    gsl_function fn{[](double x, void* p) { return (*static_cast<F*>(p))(x); }, &f};
    const GslHandle<gsl_root_fsolver> owned = gsl_owned(gsl_root_fsolver_alloc(gsl_root_fsolver_brent), gsl_root_fsolver_free);
    gsl_root_fsolver* s = owned.get();
    EXPECT_EQ(gsl_root_fsolver_set(s, &fn, lo, hi), GSL_SUCCESS);
    double root = 0.5 * (lo + hi);
    for (int i = 0; i < 200; ++i) {
        gsl_root_fsolver_iterate(s);
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-12, 0.0) == GSL_SUCCESS)
            break;
    }
    return root;
}

TEST(BurgersCvode, AnalyticJacobianEqualsFiniteDifferenceOfTheRates)
{
    // theory.md §9.1 Jacobian against central differences of the right-hand side. The rates are
    // linear in y, so the difference is exact up to round-off ~ eps |f| / h ~ 1e-10 relative.
    const Eigen::Vector2d y(3e3, 2e-3);
    const Eigen::Vector2d h(1e-2 * y[0], 1e-2 * y[1]);
    Eigen::Matrix2d fd_d, fd_f;
    for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d dy = Eigen::Vector2d::Unit(k) * h[k];
        fd_d.col(k) = (displacement_driven_rate(channel, 1e-4, y + dy) - displacement_driven_rate(channel, 1e-4, y - dy)) / (2.0 * h[k]);
        fd_f.col(k) = (force_driven_rate(channel, 5e3, y + dy) - force_driven_rate(channel, 5e3, y - dy)) / (2.0 * h[k]);
    }
    const Eigen::Matrix2d jd = displacement_driven_jacobian(channel), jf = force_driven_jacobian(channel);
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(jd(i, k), fd_d(i, k), 1e-9 * std::abs(jd(i, k))) << i << k;
            EXPECT_NEAR(jf(i, k), fd_f(i, k), 1e-9 * std::abs(jf(0, 0))) << i << k;
        }
}

TEST(BurgersCvode, CreepUnderConstantForceMatchesCompliance)
{
    // C5.1: u = F0 J(t), force-driven creep form of theory.md §9.1, t in 0 .. 10 tau_m.
    const double f0 = 1e3;
    const std::vector<double> times = linspace(0.0, 20.0, 201);
    const std::vector<double> u =
        integrate_force_driven(channel, [&](double) { return f0; }, 0.0, times, {}, tolerances(f0 / 1e6, f0 / 1e6));
    std::vector<double> exact;
    for (double t : times) exact.push_back(f0 * creep_compliance(channel, t));
    const double err = history_error(u, exact);
    std::printf("C5.1 creep: CVODE vs closed form %.2e\n", err);
    EXPECT_LT(err, 1e-8);
}

TEST(BurgersCvode, RelaxationAfterStepMatchesModulus)
{
    // C5.2: from the post-jump state F = K_m u0, u_k = 0; F = u0 G(t).
    const double u0 = 1e-3;
    const std::vector<double> times = linspace(0.0, 20.0, 201);
    const auto s = integrate_displacement_driven(channel, [](double) { return 0.0; },
                                                 {.force = channel.k_maxwell * u0, .u_kelvin = 0.0}, 0.0, times, {},
                                                 tolerances(channel.k_maxwell * u0, u0));
    std::vector<double> exact;
    for (double t : times) exact.push_back(u0 * relaxation_modulus(channel, t));
    const double err = history_error(forces(s), exact);
    // Pointwise too: G falls to 0.013 K_m at 20 s, where a history-relative check is 75x blunter.
    double worst_pointwise = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) worst_pointwise = std::max(worst_pointwise, std::abs(s[i].force / exact[i] - 1.0));
    std::printf("C5.2 relaxation: CVODE vs closed form %.2e (pointwise %.2e)\n", err, worst_pointwise);
    EXPECT_LT(err, 1e-8);
    EXPECT_LT(worst_pointwise, 3e-8);   // F >= 0.013 K_m u0 on 0..20 s, so atol adds < 1e-8; BDF ~10-100 rtol
}

TEST(BurgersCvode, ConstantRateRampMatchesRelaxationIntegral)
{
    // C5.3: u = v t from rest, F = v Phi(t) -> v C_m.
    const double v = 1e-4;
    const std::vector<double> times = linspace(0.0, 30.0, 151);
    const auto s = integrate_displacement_driven(channel, [&](double) { return v; }, {}, 0.0, times, {},
                                                 tolerances(v * channel.c_maxwell, v * 30.0));
    std::vector<double> exact;
    for (double t : times) exact.push_back(ramp_force(channel, v, t));
    const double err = history_error(forces(s), exact);
    std::printf("C5.3 ramp: CVODE vs closed form %.2e\n", err);
    EXPECT_LT(err, 1e-8);
}

TEST(BurgersCvode, RampAndUnloadStopsAtReversalAndMatchesSuperposition)
{
    // C5.3: unloading at the same rate from t1, F = v [Phi(t) - 2 Phi(t - t1)]; CVODE stops at t1.
    const double v = 1e-4, t1 = 3.0;
    const std::vector<double> times = linspace(0.0, 2.0 * t1, 241);
    const double f_scale = v * channel.c_maxwell, u_scale = v * t1;
    const auto right = integrate_displacement_driven(channel, [&](double t) { return t < t1 ? v : -v; }, {}, 0.0, times,
                                                     {t1}, tolerances(f_scale, u_scale));
    std::vector<double> exact;
    for (double t : times) exact.push_back(ramp_unload_force(channel, v, t1, t));
    const double err = history_error(forces(right), exact);
    // The other one-sided convention at t1 gives the same answer: each segment sees its own side.
    const auto left = integrate_displacement_driven(channel, [&](double t) { return t <= t1 ? v : -v; }, {}, 0.0, times,
                                                    {t1}, tolerances(f_scale, u_scale));
    const double conventions = history_error(forces(left), forces(right));
    std::printf("C5.3 ramp/unload: CVODE vs closed form %.2e; the two conventions at t1 differ by %.2e\n", err,
                conventions);
    EXPECT_LT(err, 1e-8);
    EXPECT_LT(conventions, 1e-12);   // identical step sequence; only round-off in the 1-ulp clamp
}

TEST(BurgersCvode, NeverEvaluatesTheRightHandSideAcrossABreakpoint)
{
    // The solver stops at the breakpoint and restarts there: every right-hand side and
    // Jacobian call of the first segment sees t < b, every later one t > b (open segments).
    const double b = 0.3;
    double latest_before = -1.0, earliest_after = 1e9;
    bool restarted = false;
    auto rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
        (restarted ? earliest_after : latest_before) =
            restarted ? std::min(earliest_after, t) : std::max(latest_before, t);
        yd[0] = -10.0 * y[0] + (t < b ? 1.0 : -1.0);
    };
    auto jac = [](double, const Eigen::VectorXd&, Eigen::MatrixXd& j) { j(0, 0) = -10.0; };
    CvodeReference solver(rhs, jac, 0.0, Eigen::VectorXd::Zero(1),
                          {.rtol = 1e-10, .atol = Eigen::VectorXd::Constant(1, 1e-14), .breakpoints = {b}});
    const double y_b = solver.advance_to(b)[0];
    restarted = true;
    const double y_end = solver.advance_to(1.0)[0];
    EXPECT_LT(latest_before, b);
    EXPECT_GT(earliest_after, b);
    EXPECT_EQ(solver.restarts(), 1);
    // y' = -10 y +- 1: y(b) = (1 - e^{-10 b})/10, then relaxes towards -1/10.
    const double exact_b = (1.0 - std::exp(-10.0 * b)) / 10.0;
    const double exact_end = -0.1 + (exact_b + 0.1) * std::exp(-10.0 * (1.0 - b));
    EXPECT_LT(std::abs(y_b / exact_b - 1.0), 1e-8);       // 100 rtol: BDF global error
    EXPECT_LT(std::abs(y_end / exact_end - 1.0), 1e-8);
}

TEST(BurgersCvode, ZeroForceTimeOfUnloadingMatchesClosedForm)
{
    // C5.2b / C9.1: t0 where the unloading force vanishes; CVODE F(t) bracketed by Brent.
    const double v = 1e-4, t1 = 3.0;
    const CvodeTolerances tol = tolerances(v * channel.c_maxwell, v * t1);
    auto f = [&](double t) {
        return integrate_displacement_driven(channel, [&](double s) { return s < t1 ? v : -v; }, {}, 0.0, {t}, {t1}, tol)[0]
            .force;
    };
    const double t0_cvode = brent(f, t1 + 1e-3, 2.0 * t1);
    const double t0 = zero_force_time(channel, t1);
    std::printf("C5.2b t0: closed form %.12f s, CVODE %.12f s, difference %.2e s\n", t0, t0_cvode, t0_cvode - t0);
    EXPECT_NEAR(t0_cvode, t0, 1e-6);   // theory.md §9.3, C9.1: zero-stress time to 1e-6 s
}

// ---------------------------------------------------------------------------------------

TEST(ContinuumCvode, StrainRampAndUnloadMatchesClosedFormAndZeroStressTime)
{
    // C9.1: E1 = 2 GPa, eta1 = 4 GPa s, E2 = 1 GPa, eta2 = 0.5 GPa s, t1 = 3 s, strain rate 1e-5/s.
    const double eps_dot = 1e-5, t1 = 3.0;
    const CvodeTolerances tol = tolerances(eps_dot * binder.eta1, eps_dot * t1);
    auto rate = [&](double t) { return t < t1 ? eps_dot : -eps_dot; };
    const std::vector<double> times = linspace(0.0, 2.0 * t1, 301);
    const std::vector<double> sigma = integrate_strain_driven(binder, rate, 0.0, times, {t1}, tol);
    std::vector<double> exact;
    for (double t : times) exact.push_back(ramp_unload_stress(binder, eps_dot, t1, t));
    const double err = history_error(sigma, exact);
    auto s = [&](double t) { return integrate_strain_driven(binder, rate, 0.0, {t}, {t1}, tol)[0]; };
    const double t0_cvode = brent(s, t1 + 1e-3, 2.0 * t1);
    const double t0 = zero_stress_time(binder, t1);
    std::printf("C9.1 continuum: CVODE vs closed form %.2e; t0 - t1 closed %.9f s, CVODE %.9f s (diff %.2e s)\n", err,
                t0 - t1, t0_cvode - t1, t0_cvode - t0);
    EXPECT_LT(err, 1e-8);               // 1e-8, tighter than the 1e-7 of theory.md §9.1
    EXPECT_NEAR(t0_cvode, t0, 1e-6);    // theory.md §9.3
    EXPECT_NEAR(t0_cvode - t1, 1.667, 5e-4);
}

TEST(ContinuumCvode, StressCreepMatchesCompliance)
{
    // C9.1 creep form: y = (eps_k, eps_v), eps = sigma0/E1 + eps_k + eps_v = sigma0 J(t).
    const double sigma0 = 1e6;
    const std::vector<double> times = linspace(0.0, 10.0, 101);
    const std::vector<double> eps = integrate_stress_driven(binder, [&](double) { return sigma0; }, 0.0, times, {},
                                                            tolerances(sigma0 / 1e9, sigma0 / 1e9));
    std::vector<double> exact;
    for (double t : times) exact.push_back(sigma0 * creep_compliance(binder, t));
    const double err = history_error(eps, exact);
    std::printf("C9.1 continuum creep: CVODE vs closed form %.2e\n", err);
    EXPECT_LT(err, 1e-8);
}

TEST(ContinuumCvode, CreepRecoveryAfterUnloadingUsesTheBreakpoint)
{
    // Stress removed at t1: by superposition eps = sigma0 [J(t) - J(t - t1)]; the permanent
    // part sigma0 t1/eta1 remains. The force jumps, so CVODE must stop and restart at t1.
    const double sigma0 = 1e6, t1 = 2.0;
    const std::vector<double> times = linspace(0.0, 8.0, 161);
    const std::vector<double> eps = integrate_stress_driven(binder, [&](double t) { return t < t1 ? sigma0 : 0.0; }, 0.0,
                                                            times, {t1}, tolerances(sigma0 / 1e9, sigma0 / 1e9));
    std::vector<double> exact;
    for (double t : times) {
        double e = sigma0 * creep_compliance(binder, t);
        if (t >= t1) e -= sigma0 * creep_compliance(binder, t - t1);
        exact.push_back(e);
    }
    const double err = history_error(eps, exact);
    std::printf("C9.1 creep recovery: CVODE vs closed form %.2e\n", err);
    EXPECT_LT(err, 1e-8);
    EXPECT_LT(std::abs(eps.back() / (sigma0 * t1 / binder.eta1) - 1.0), 2e-4);   // Kelvin part ~ exp(-12) left
}

// ---------------------------------------------------------------------------------------

TEST(BurgersCvode, FailuresNameTheCallAndFlag)
{
    // A failing CVODE call throws with the call and the flag name; a throwing rhs is rethrown.
    const Eigen::VectorXd y0 = Eigen::VectorXd::Ones(1);
    auto decay = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) { yd = -1e3 * y; };
    auto jac = [](double, const Eigen::VectorXd&, Eigen::MatrixXd& j) { j(0, 0) = -1e3; };
    CvodeReference few(decay, jac, 0.0, y0, {.rtol = 1e-10, .atol = Eigen::VectorXd::Constant(1, 1e-12), .breakpoints = {}, .max_steps = 3});
    try {
        few.advance_to(10.0);
        FAIL() << "expected CV_TOO_MUCH_WORK";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("CVode failed with flag CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
    }
    auto bad = [](double t, const Eigen::VectorXd&, Eigen::VectorXd&) {
        if (t > 0.5) throw std::domain_error("rhs refused");
    };
    CvodeReference throwing(bad, jac, 0.0, y0, {.atol = Eigen::VectorXd::Constant(1, 1e-12), .breakpoints = {}});
    EXPECT_THROW(throwing.advance_to(1.0), std::domain_error);
    EXPECT_THROW(CvodeReference(decay, jac, 0.0, y0, {.atol = Eigen::VectorXd::Zero(1), .breakpoints = {}}), std::invalid_argument);
    CvodeReference ok(decay, jac, 0.0, y0, {.atol = Eigen::VectorXd::Constant(1, 1e-14), .breakpoints = {0.25, 0.5}});
    EXPECT_LT(std::abs(ok.advance_to(1e-3)[0] / std::exp(-1.0) - 1.0), 1e-8);   // exact solution exp(-1e3 t)
    ok.advance_to(1.0);
    EXPECT_EQ(ok.restarts(), 2);
    EXPECT_THROW(ok.advance_to(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace adem::oracle
