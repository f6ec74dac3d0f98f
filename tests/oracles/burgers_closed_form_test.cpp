// Closed forms of a Burger's channel (theory.md §5, §9.2) checked against identities
// that do not use them: operator roots, interconversion, limit models, Fourier integrals.
#include "oracles/burgers_closed_form.hpp"

#include "core/gsl_handle.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace adem::oracle {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// tau_m = 2 s, tau_k = 0.5 s, K_k/K_m = 0.5: the continuum example of theory.md §9.2 per unit.
const BurgersConstants base{.k_maxwell = 2.0, .c_maxwell = 4.0, .k_kelvin = 1.0, .c_kelvin = 0.5};

double tau_k(const BurgersConstants& c) { return c.c_kelvin / c.k_kelvin; }

std::vector<double> linspace(double a, double b, int n)
{
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
    return v;
}

// int_a^b f with GSL QAG (61-point Gauss-Kronrod), relative target 1e-13.
double integrate(const std::function<double(double)>& f, double a, double b, double* abserr = nullptr)
{
    const GslErrorsAsStatus quiet;
    const GslHandle<gsl_integration_workspace> ws =
        gsl_owned(gsl_integration_workspace_alloc(2000), gsl_integration_workspace_free);
    auto call = [](double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); };
    gsl_function fn{call, const_cast<std::function<double(double)>*>(&f)};
    double result = 0.0, err = 0.0;
    const int status = gsl_integration_qag(&fn, a, b, 0.0, 1e-13, 2000, GSL_INTEG_GAUSS61, ws.get(), &result, &err);
    EXPECT_TRUE(status == GSL_SUCCESS || status == GSL_EROUND) << gsl_strerror(status);
    if (abserr) *abserr = err;
    return result;
}

// omega int_0^inf G(s) {sin, cos}(omega s) ds by GSL QAWF (Fourier integral on [0, inf)).
double fourier(const BurgersConstants& c, double omega, gsl_integration_qawo_enum kind)
{
    const GslErrorsAsStatus quiet;
    const RelaxationSpectrum s = relaxation_spectrum(c);
    auto g = [](double t, void* p) { return relaxation_modulus(*static_cast<const RelaxationSpectrum*>(p), t); };
    gsl_function fn{g, const_cast<RelaxationSpectrum*>(&s)};
    const auto ws = gsl_owned(gsl_integration_workspace_alloc(2000), gsl_integration_workspace_free);
    const auto cycles = gsl_owned(gsl_integration_workspace_alloc(2000), gsl_integration_workspace_free);
    const auto table = gsl_owned(gsl_integration_qawo_table_alloc(omega, 1.0, kind, 25), gsl_integration_qawo_table_free);
    double result = 0.0, err = 0.0;
    const int status = gsl_integration_qawf(&fn, 0.0, 1e-12 * c.k_maxwell / omega, 2000, ws.get(), cycles.get(),
                                            table.get(), &result, &err);
    EXPECT_TRUE(status == GSL_SUCCESS || status == GSL_EROUND) << gsl_strerror(status);
    return omega * result;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// ---------------------------------------------------------------------------------------

TEST(BurgersClosedForm, RatesAreTheOperatorRoots)
{
    // theory.md §5.1: r1, r2 solve p2 r^2 - p1 r + 1 = 0; Vieta: r1 r2 = 1/p2, r1 + r2 = p1/p2.
    const OperatorCoefficients p = operator_coefficients(base);
    const BurgersRates r = rates(base);
    EXPECT_NEAR(p.p1, 2.0 + 4.0 + 0.5, 1e-15);   // tau_m + C_m/K_k + tau_k
    EXPECT_NEAR(p.p2, 2.0 * 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(p.q1, 4.0);
    EXPECT_DOUBLE_EQ(p.q2, 4.0 * 0.5);
    EXPECT_LT(rel(r.r1 * r.r2, 1.0 / p.p2), 4e-16);   // a few roundings of O(1) numbers
    EXPECT_LT(rel(r.r1 + r.r2, p.p1 / p.p2), 4e-16);
}

TEST(BurgersClosedForm, RelaxationStartsAtMaxwellSpringAndIntegratesToMaxwellDashpot)
{
    // theory.md §5.2: G(0+) = K_m, Phi(inf) = C_m, initial slope of Phi is K_m.
    const RelaxationSpectrum s = relaxation_spectrum(base);
    EXPECT_LT(rel(relaxation_modulus(base, 0.0), base.k_maxwell), 1e-15);   // round-off
    EXPECT_LT(rel(s.w1 + s.w2, base.c_maxwell), 1e-15);
    EXPECT_LT(rel(relaxation_integral(base, 1e3), base.c_maxwell), 1e-15);   // exp(-r1 1e3) ~ 1e-60
    // Early expansion Phi = K_m t [1 - t/2 (1/tau_m + K_m/(K_k tau_k))] + O(t^3): the relative
    // remainder G''(0) t^2/(6 K_m) ~ 5e-10 at t = 1e-5 s (G''(0) = a1 r1^2 + a2 r2^2 ~ 56).
    const double t = 1e-5;
    const double c1 = 1.0 / 2.0 + base.k_maxwell / (base.k_kelvin * tau_k(base));
    const double early = base.k_maxwell * t * (1.0 - 0.5 * t * c1);
    EXPECT_LT(rel(relaxation_integral(base, t), early), 2e-9);
}

TEST(BurgersClosedForm, InterconversionIntegralEqualsTime)
{
    // theory.md §5.2: int_0^t G(s) J(t - s) ds = t (GSL QAG, relative target 1e-13).
    double worst = 0.0;
    for (double t : {0.01, 0.3, 1.0, 4.0, 20.0}) {
        const double value =
            integrate([&](double s) { return relaxation_modulus(base, s) * creep_compliance(base, t - s); }, 0.0, t);
        EXPECT_LT(rel(value, t), 1e-12) << "t = " << t;   // quadrature target 1e-13, ~10 evaluations of round-off
        worst = std::max(worst, rel(value, t));
    }
    // A fast Kelvin element (tau_k/tau_m = 1e-3) and a slow one (1e3).
    for (double ck : {1e-3, 1e3}) {
        BurgersConstants c = base;
        c.c_kelvin = ck;
        const double t = 3.0;
        const double value =
            integrate([&](double s) { return relaxation_modulus(c, s) * creep_compliance(c, t - s); }, 0.0, t);
        EXPECT_LT(rel(value, t), 1e-11) << "c_kelvin = " << ck;   // sharp 1e-3 s layer: QAG still to 1e-12
        worst = std::max(worst, rel(value, t));
    }
    std::printf("interconversion int G J = t: worst relative error %.2e\n", worst);
}

TEST(BurgersClosedForm, RelaxationIntegralIsTheIntegralOfTheModulus)
{
    // Phi(t) = int_0^t G by quadrature (independent of the closed-form integration).
    for (double t : {0.05, 1.0, 7.0}) EXPECT_LT(rel(integrate([](double s) { return relaxation_modulus(base, s); }, 0.0, t),
                                                    relaxation_integral(base, t)),
                                                1e-13);   // QAG target 1e-13
}

TEST(BurgersClosedForm, CreepComplianceHasItsThreeParts)
{
    // theory.md §5.2: J = 1/K_m + t/C_m + (1 - exp(-t/tau_k))/K_k, checked at 0, tau_k and late.
    EXPECT_DOUBLE_EQ(creep_compliance(base, 0.0), 1.0 / base.k_maxwell);
    EXPECT_LT(rel(creep_compliance(base, 0.5), 0.5 + 0.5 / 4.0 + (1.0 - std::exp(-1.0))), 1e-15);
    EXPECT_LT(rel(creep_compliance(base, 100.0), 0.5 + 25.0 + 1.0), 1e-15);   // exp(-200) vanishes
}

TEST(BurgersClosedForm, UnloadingForceVanishesInsideTheUnloadingInterval)
{
    // theory.md §5.2: F = v [Phi(t) - 2 Phi(t - t1)] is zero at t0 in (t1, 2 t1), tensile after.
    const double v = 1e-3, t1 = 3.0;
    const double t0 = zero_force_time(base, t1);
    EXPECT_GT(t0, t1);
    EXPECT_LT(t0, 2.0 * t1);
    const double f_scale = v * relaxation_integral(base, t1);
    EXPECT_LT(std::abs(ramp_unload_force(base, v, t1, t0)), 1e-14 * f_scale);   // Brent to 1e-14 in t
    EXPECT_GT(ramp_unload_force(base, v, t1, t0 - 1e-6), 0.0);
    EXPECT_LT(ramp_unload_force(base, v, t1, t0 + 1e-6), 0.0);
    EXPECT_LT(ramp_unload_force(base, v, t1, 2.0 * t1), 0.0);
    // Continuous at t1 and equal to the loading branch before it.
    EXPECT_DOUBLE_EQ(ramp_unload_force(base, v, t1, 2.0), ramp_force(base, v, 2.0));
    EXPECT_LT(rel(ramp_unload_force(base, v, t1, std::nextafter(t1, 10.0)), ramp_force(base, v, t1)), 1e-14);
}

TEST(ContinuumClosedForm, ExampleZeroStressTimeIsOnePointSixSixSevenSecondsAfterReversal)
{
    // theory.md §9.2: E1 = 2 GPa, eta1 = 4 GPa s, E2 = 1 GPa, eta2 = 0.5 GPa s, t1 = 3 s.
    const BurgersMaterial m{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};
    const double t1 = 3.0;
    const double t0 = zero_stress_time(m, t1);
    EXPECT_NEAR(t0 - t1, 1.667, 5e-4);   // the three decimals theory.md §9.2 quotes
    // The material is the channel with renamed constants; dividing every constant by 1e9 scales
    // stresses and leaves the times (hence t0) unchanged.
    EXPECT_EQ(t0, zero_force_time(as_constants(m), t1));
    EXPECT_LT(std::abs(zero_force_time(base, t1) - t0), 1e-12);   // base = m / 1e9: same times
    EXPECT_LT(rel(ramp_stress(m, 1e-4, 2.0), 1e9 * 1e-4 * relaxation_integral(base, 2.0)), 1e-14);
    EXPECT_LT(rel(creep_compliance(m, 2.0), 1e-9 * creep_compliance(base, 2.0)), 1e-15);
}

// ---------------------------------------------------------------------------------------

TEST(BurgersRates, TwoHundredRandomSetsKeepTheirOrderAndSigns)
{
    // C5.2b: r1 < 1/tau_k < r2, both Prony amplitudes positive, G > 0 and decreasing,
    // G(0) = K_m, Phi(inf) = C_m, t0 in (t1, 2 t1); constants and t1 log-uniform in 1e-3..1e3.
    std::mt19937_64 gen(20140801);
    std::uniform_real_distribution<double> exponent(-3.0, 3.0);
    auto draw = [&] { return std::pow(10.0, exponent(gen)); };
    double worst_vieta = 0.0, worst_g0 = 0.0, worst_phi = 0.0;
    for (int set = 0; set < 200; ++set) {
        const BurgersConstants c{.k_maxwell = draw(), .c_maxwell = draw(), .k_kelvin = draw(), .c_kelvin = draw()};
        const double t1 = draw();
        const RelaxationSpectrum s = relaxation_spectrum(c);
        const OperatorCoefficients p = operator_coefficients(c);
        SCOPED_TRACE(::testing::Message() << "set " << set << ": K_m " << c.k_maxwell << " C_m " << c.c_maxwell
                                          << " K_k " << c.k_kelvin << " C_k " << c.c_kelvin << " t1 " << t1);
        ASSERT_LT(s.r1, 1.0 / tau_k(c));
        ASSERT_LT(1.0 / tau_k(c), s.r2);
        ASSERT_GT(s.a1, 0.0);
        ASSERT_GT(s.a2, 0.0);
        worst_vieta = std::max({worst_vieta, rel(s.r1 * s.r2, 1.0 / p.p2), rel(s.r1 + s.r2, p.p1 / p.p2)});
        worst_g0 = std::max(worst_g0, rel(relaxation_modulus(s, 0.0), c.k_maxwell));
        worst_phi = std::max(worst_phi, rel(s.w1 + s.w2, c.c_maxwell));
        // G on 0 .. 20/r1 (exp(-20) stays well above underflow); samples 0.2/r1 apart, so each
        // step drops G by >= 18 %, far above round-off.
        double previous = inf;
        for (double t : linspace(0.0, 20.0 / s.r1, 101)) {
            const double g = relaxation_modulus(s, t);
            ASSERT_GT(g, 0.0) << "t = " << t;
            ASSERT_LT(g, previous) << "t = " << t;
            previous = g;
        }
        const double t0 = zero_force_time(c, t1);
        ASSERT_GT(t0, t1);
        ASSERT_LT(t0, 2.0 * t1);
    }
    // Cancellation-free forms: Vieta and the two sum rules hold to a few ulps even when
    // p1^2 >> 4 p2 (ratios up to 1e12 here), where (p1 - Delta)/(2 p2) would lose all digits.
    EXPECT_LT(worst_vieta, 1e-14);
    EXPECT_LT(worst_g0, 1e-14);
    EXPECT_LT(worst_phi, 1e-14);
    std::printf("C5.2b 200 sets: worst Vieta %.2e, G(0)=K_m %.2e, Phi(inf)=C_m %.2e\n", worst_vieta, worst_g0, worst_phi);
}

// ---------------------------------------------------------------------------------------
// C5.4: each limit of theory.md §5.3 reached by a finite ratio R and compared with the limit
// model written from its own mechanics. The deviation is first order in 1/R: it must be below
// 1e-6 at R = 1e9 and shrink by ~1e3 from R = 1e6 to 1e9 (between 300x and 3000x).

struct LimitDeviation {
    double g = 0.0;   // max relative deviation of G
    double j = 0.0;   // max relative deviation of J
};

LimitDeviation deviation(const BurgersConstants& c, const RelaxationSpectrum& limit,
                         const std::function<double(double)>& limit_j, const std::vector<double>& times)
{
    LimitDeviation d;
    for (double t : times) {
        d.g = std::max(d.g, rel(relaxation_modulus(c, t), relaxation_modulus(limit, t)));
        d.j = std::max(d.j, rel(creep_compliance(c, t), limit_j(t)));
    }
    return d;
}

void expect_first_order_limit(const std::function<BurgersConstants(double)>& at_ratio, const RelaxationSpectrum& limit,
                              const std::function<double(double)>& limit_j, const std::vector<double>& times,
                              const char* name)
{
    const LimitDeviation d6 = deviation(at_ratio(1e6), limit, limit_j, times);
    const LimitDeviation d9 = deviation(at_ratio(1e9), limit, limit_j, times);
    std::printf("C5.4 %-26s R=1e6: G %.2e J %.2e   R=1e9: G %.2e J %.2e\n", name, d6.g, d6.j, d9.g, d9.j);
    EXPECT_LT(d9.g, 1e-6) << name;   // theory.md §10 C5.4
    EXPECT_LT(d9.j, 1e-6) << name;
    for (auto [a, b] : {std::pair{d6.g, d9.g}, std::pair{d6.j, d9.j}}) {
        if (a < 1e-13) continue;   // exact already (e.g. J in a limit that leaves it unchanged)
        EXPECT_GT(a / b, 300.0) << name;
        EXPECT_LT(a / b, 3000.0) << name;
    }
}

TEST(BurgersLimits, StiffMaxwellDashpotGivesStandardLinearSolid)
{
    const auto c = [](double r) { BurgersConstants x = base; x.c_maxwell *= r; return x; };
    expect_first_order_limit(c, sls_spectrum(2.0, 1.0, 0.5), [](double t) { return sls_creep_compliance(2.0, 1.0, 0.5, t); },
                             linspace(0.0, 5.0, 51), "C_m -> inf: SLS");
}

TEST(BurgersLimits, LockedKelvinElementGivesMaxwell)
{
    const auto stiff = [](double r) { BurgersConstants x = base; x.k_kelvin *= r; x.c_kelvin *= r; return x; };
    const auto viscous = [](double r) { BurgersConstants x = base; x.c_kelvin *= r; return x; };
    const auto j = [](double t) { return maxwell_creep_compliance(2.0, 4.0, t); };
    // K_k -> inf at fixed tau_k would leave a fast term; K_k and C_k grow together (tau_k fixed) so
    // the Kelvin compliance 1/K_k vanishes. C_k -> inf alone: the Kelvin dashpot never moves.
    expect_first_order_limit(stiff, maxwell_spectrum(2.0, 4.0), j, linspace(0.0, 10.0, 51), "K_k, C_k -> inf: Maxwell");
    expect_first_order_limit(viscous, maxwell_spectrum(2.0, 4.0), j, linspace(0.0, 10.0, 51), "C_k -> inf: Maxwell");
}

TEST(BurgersLimits, StiffKelvinSpringGivesMaxwell)
{
    // K_k -> inf at fixed C_k: tau_k -> 0 and 1/K_k -> 0; Maxwell (K_m, C_m) for t >> tau_k.
    const auto c = [](double r) { BurgersConstants x = base; x.k_kelvin *= r; return x; };
    expect_first_order_limit(c, maxwell_spectrum(2.0, 4.0), [](double t) { return maxwell_creep_compliance(2.0, 4.0, t); },
                             linspace(1e-3, 10.0, 51), "K_k -> inf: Maxwell");
}

TEST(BurgersLimits, VanishingKelvinDashpotGivesMaxwellWithSeriesSpring)
{
    // C_k -> 0: Maxwell with K_m K_k/(K_m + K_k) = 2/3 and C_m, for t >> C_k/(K_m + K_k).
    const auto c = [](double r) { BurgersConstants x = base; x.c_kelvin /= r; return x; };
    expect_first_order_limit(c, maxwell_spectrum(2.0 / 3.0, 4.0), [](double t) { return maxwell_creep_compliance(2.0 / 3.0, 4.0, t); },
                             linspace(1e-3, 10.0, 51), "C_k -> 0: Maxwell series");
}

TEST(BurgersLimits, LockedDashpotsGiveSprings)
{
    const auto locked = [](double r) { BurgersConstants x = base; x.c_maxwell *= r; x.c_kelvin *= r; return x; };
    expect_first_order_limit(locked, elastic_spectrum(2.0), [](double t) { return elastic_creep_compliance(2.0, t); },
                             linspace(0.0, 10.0, 51), "C_m, C_k -> inf: spring K_m");
    const auto fluid_kelvin = [](double r) { BurgersConstants x = base; x.c_maxwell *= r; x.c_kelvin /= r; return x; };
    expect_first_order_limit(fluid_kelvin, elastic_spectrum(2.0 / 3.0), [](double t) { return elastic_creep_compliance(2.0 / 3.0, t); },
                             linspace(1e-3, 10.0, 51), "C_m -> inf, C_k -> 0: series");
}

TEST(BurgersLimits, StiffMaxwellSpringRemovesInstantaneousElasticity)
{
    // K_m -> inf: creep starts from u = 0; the ramp force jumps to v C_m C_k/(C_m + C_k) (two
    // dashpots in series) and the slow rate is K_k/(C_m + C_k); large finite K_m against K_m = inf.
    BurgersConstants rigid = base;
    rigid.k_maxwell = inf;
    EXPECT_EQ(creep_compliance(rigid, 0.0), 0.0);
    EXPECT_LT(rel(relaxation_integral(rigid, 1e-300), 4.0 * 0.5 / 4.5), 1e-15);
    const RelaxationSpectrum s = relaxation_spectrum(rigid);
    EXPECT_LT(rel(s.r1, base.k_kelvin / (base.c_maxwell + base.c_kelvin)), 1e-15);
    const auto c = [](double r) { BurgersConstants x = base; x.k_maxwell *= r; return x; };
    double d6 = 0.0, d9 = 0.0;
    for (double t : linspace(1e-3, 10.0, 51)) {
        d6 = std::max({d6, rel(relaxation_integral(c(1e6), t), relaxation_integral(rigid, t)),
                       rel(creep_compliance(c(1e6), t), creep_compliance(rigid, t))});
        d9 = std::max({d9, rel(relaxation_integral(c(1e9), t), relaxation_integral(rigid, t)),
                       rel(creep_compliance(c(1e9), t), creep_compliance(rigid, t))});
    }
    std::printf("C5.4 K_m -> inf              R=1e6: Phi,J %.2e   R=1e9: %.2e\n", d6, d9);
    EXPECT_LT(d9, 1e-6);
    EXPECT_GT(d6 / d9, 300.0);
    EXPECT_LT(d6 / d9, 3000.0);
}

TEST(BurgersLimits, ExactInfinitiesGiveTheLimitModelsWithoutNaN)
{
    // The general functions accept the limits themselves (theory.md §5.3) and match the models.
    struct Case {
        BurgersConstants c;
        RelaxationSpectrum limit;
    };
    const std::vector<Case> cases{
        {{2.0, inf, 1.0, 0.5}, sls_spectrum(2.0, 1.0, 0.5)},
        {{2.0, 4.0, inf, 0.5}, maxwell_spectrum(2.0, 4.0)},
        {{2.0, 4.0, 1.0, inf}, maxwell_spectrum(2.0, 4.0)},
        {{2.0, 4.0, 1.0, 0.0}, maxwell_spectrum(2.0 / 3.0, 4.0)},
        {{2.0, inf, 1.0, inf}, elastic_spectrum(2.0)},
        {{2.0, inf, 1.0, 0.0}, elastic_spectrum(2.0 / 3.0)},
    };
    for (const Case& k : cases) {
        for (double t : {1e-3, 0.5, 3.0}) {
            const double g = relaxation_modulus(k.c, t), phi = relaxation_integral(k.c, t), j = creep_compliance(k.c, t);
            ASSERT_TRUE(std::isfinite(g) && std::isfinite(phi) && std::isfinite(j));
            // C_k = 0 leaves exp(-(K_m + K_k) t / 0) = 0 exactly; all others are algebraically equal.
            EXPECT_LT(rel(g, relaxation_modulus(k.limit, t)), 1e-15) << t;
            EXPECT_LT(rel(phi, relaxation_integral(k.limit, t)), 1e-15) << t;
        }
        EXPECT_DOUBLE_EQ(relaxation_modulus(k.c, 0.0), 2.0);   // G(0) = K_m in every limit
    }
    EXPECT_THROW(relaxation_spectrum(BurgersConstants{2.0, 0.0, 1.0, 0.5}), std::invalid_argument);
    EXPECT_THROW(creep_compliance(BurgersConstants{2.0, 4.0, -1.0, 0.5}, 1.0), std::invalid_argument);
    EXPECT_THROW(complex_modulus(BurgersConstants{2.0, 4.0, 1.0, std::nan("")}, 1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------

TEST(BurgersComplexModulus, LowFrequencyIsViscousWithSteadyStateCompliance)
{
    // omega -> 0: G'' -> omega C_m, G' -> omega^2 C_m^2 (1/K_m + 1/K_k), delta -> pi/2. The
    // relative corrections are O(omega tau) with tau <= p1 = 6.5 s: at omega = 1e-6 below 1e-5.
    const double omega = 1e-6;
    const ComplexModulus g = complex_modulus(base, omega);
    EXPECT_LT(rel(g.loss, omega * base.c_maxwell), 1e-5);
    EXPECT_LT(rel(g.magnitude, omega * base.c_maxwell), 1e-5);
    EXPECT_LT(rel(g.storage, omega * omega * 16.0 * (0.5 + 1.0)), 1e-5);
    EXPECT_LT(std::abs(g.phase - M_PI / 2.0), 1e-5);
}

TEST(BurgersComplexModulus, HighFrequencyIsTheMaxwellSpring)
{
    // omega -> inf: G' -> K_m, G'' -> K_m^2 (1/C_m + 1/C_k)/omega; corrections O(1/(omega tau)),
    // tau >= 1/r2 ~ 0.16 s: at omega = 1e7, below 1e-5.
    const double omega = 1e7;
    const ComplexModulus g = complex_modulus(base, omega);
    EXPECT_LT(rel(g.storage, base.k_maxwell), 1e-5);
    EXPECT_LT(rel(g.loss, 4.0 * (0.25 + 2.0) / omega), 1e-5);
    EXPECT_LT(g.phase, 1e-5);
}

TEST(BurgersComplexModulus, EqualsFourierTransformOfRelaxationModulusAndOperatorRatio)
{
    // G*(omega) = i omega int_0^inf G(s) exp(-i omega s) ds  (QAWF), and
    // G*(omega) = (q1 i omega + q2 (i omega)^2) / (1 + p1 i omega + p2 (i omega)^2)  (theory.md §5.1).
    const OperatorCoefficients p = operator_coefficients(base);
    double worst_fourier = 0.0, worst_operator = 0.0;
    for (double omega : {0.03, 0.3, 1.0, 3.0, 30.0}) {
        const ComplexModulus g = complex_modulus(base, omega);
        const std::complex<double> iw(0.0, omega);
        const std::complex<double> op = (p.q1 * iw + p.q2 * iw * iw) / (1.0 + p.p1 * iw + p.p2 * iw * iw);
        worst_operator = std::max({worst_operator, rel(g.storage, op.real()), rel(g.loss, op.imag())});
        const double storage = fourier(base, omega, GSL_INTEG_SINE);
        const double loss = fourier(base, omega, GSL_INTEG_COSINE);
        worst_fourier = std::max({worst_fourier, rel(g.storage, storage), rel(g.loss, loss)});
        EXPECT_LT(rel(g.magnitude, std::hypot(g.storage, g.loss)), 1e-15);
        EXPECT_LT(std::abs(g.phase - std::atan2(g.loss, g.storage)), 1e-15);
    }
    std::printf("G*: worst vs operator ratio %.2e, vs QAWF Fourier integral of G %.2e\n", worst_operator, worst_fourier);
    EXPECT_LT(worst_operator, 1e-14);   // both exact, a few roundings
    EXPECT_LT(worst_fourier, 1e-9);     // QAWF absolute target 1e-12 K_m/omega against G' >= 2e-3 K_m
}

TEST(BurgersComplexModulus, LimitsAcceptInfiniteConstants)
{
    // Locked Maxwell dashpot and Kelvin element: a spring, G* = K_m for every omega.
    const ComplexModulus spring = complex_modulus(BurgersConstants{2.0, inf, 1.0, inf}, 5.0);
    EXPECT_EQ(spring.storage, 2.0);
    EXPECT_EQ(spring.loss, 0.0);
    // Maxwell (K_k = inf): G* = K_m i omega tau / (1 + i omega tau).
    const double omega = 0.7, tau = 2.0;
    const ComplexModulus maxwell = complex_modulus(BurgersConstants{2.0, 4.0, inf, 0.5}, omega);
    const std::complex<double> expect = 2.0 * std::complex<double>(0.0, omega * tau) / std::complex<double>(1.0, omega * tau);
    EXPECT_LT(rel(maxwell.storage, expect.real()), 1e-15);
    EXPECT_LT(rel(maxwell.loss, expect.imag()), 1e-15);
}

}  // namespace
}  // namespace adem::oracle
