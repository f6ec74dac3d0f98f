// oracles/burgers_closed_form.cpp -- closed forms of a Burger's channel (theory.md §5).
#include "oracles/burgers_closed_form.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace adem::oracle {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

bool kelvin_locked(const BurgersConstants& c) { return std::isinf(c.k_kelvin) || std::isinf(c.c_kelvin); }

// Two springs in series; exact when one of them is infinite.
double series(double k_a, double k_b) { return 1.0 / (1.0 / k_a + 1.0 / k_b); }

// Creep of a Kelvin element under unit force, with its limits (locked: 0; no dashpot: 1/k).
double kelvin_creep(double k, double c, double t)
{
    if (std::isinf(k) || std::isinf(c) || t <= 0.0) return 0.0;
    if (c == 0.0) return 1.0 / k;
    return -std::expm1(-t * k / c) / k;
}

double spectrum_term(double a, double r, double t)
{
    if (a == 0.0) return 0.0;
    if (std::isinf(r)) return t == 0.0 ? a : 0.0;   // instantaneous term: present only at t = 0
    if (r == 0.0) return a;                          // spring
    return a * std::exp(-r * t);
}

double spectrum_term_integral(double a, double r, double w, double t)
{
    if (a == 0.0 || t <= 0.0) return 0.0;
    if (std::isinf(r)) return w;       // all of the term's integral is at t = 0+
    if (r == 0.0) return a * t;        // spring
    return -w * std::expm1(-r * t);    // w (1 - exp(-r t)) without cancellation at small r t
}

void require_range(bool ok, const char* name, double value, const char* allowed)
{
    if (!ok)
        throw std::invalid_argument(std::string("BurgersConstants.") + name + " = " + std::to_string(value)
                                    + ": must be " + allowed);
}

}  // namespace

BurgersConstants as_constants(const BurgersMaterial& m)
{
    return {.k_maxwell = m.e1, .c_maxwell = m.eta1, .k_kelvin = m.e2, .c_kelvin = m.eta2};
}

void validate(const BurgersConstants& c)
{
    require_range(c.k_maxwell > 0.0, "k_maxwell", c.k_maxwell, "in (0, inf]");
    require_range(c.c_maxwell > 0.0, "c_maxwell", c.c_maxwell, "in (0, inf]");
    require_range(c.k_kelvin > 0.0, "k_kelvin", c.k_kelvin, "in (0, inf]");
    require_range(c.c_kelvin >= 0.0, "c_kelvin", c.c_kelvin, "in [0, inf]");   // NaN fails every test
}

OperatorCoefficients operator_coefficients(const BurgersConstants& c)
{
    const double tau_m = c.c_maxwell / c.k_maxwell;                  // theory.md §5.1
    const double tau_k = c.c_kelvin / c.k_kelvin;
    return {.p1 = tau_m + c.c_maxwell / c.k_kelvin + tau_k,
            .p2 = tau_m * tau_k,
            .q1 = c.c_maxwell,
            .q2 = c.c_maxwell * tau_k};
}

BurgersRates rates(const BurgersConstants& c)
{
    const RelaxationSpectrum s = relaxation_spectrum(c);
    return {.r1 = s.r1, .r2 = s.r2};
}

RelaxationSpectrum relaxation_spectrum(const BurgersConstants& c)
{
    validate(c);
    if (std::isinf(c.c_maxwell)) {                                    // theory.md §5.3, C_m -> inf
        if (kelvin_locked(c)) return elastic_spectrum(c.k_maxwell);
        return sls_spectrum(c.k_maxwell, c.k_kelvin, c.c_kelvin);
    }
    if (kelvin_locked(c)) return maxwell_spectrum(c.k_maxwell, c.c_maxwell);

    // Finite C_m, K_k, C_k (C_k may be 0, K_m may be inf). With a = tau_m, b = C_m/K_k,
    // c = tau_k: p1 = a + b + c, p2 = a c and p1^2 - 4 p2 = (a - c)^2 + b (b + 2a + 2c),
    // a sum of non-negative terms (theory.md §5.1, no cancellation).
    const double tau_m = c.c_maxwell / c.k_maxwell;
    const double tau_k = c.c_kelvin / c.k_kelvin;
    const double b = c.c_maxwell / c.k_kelvin;
    const double p1 = tau_m + b + tau_k;
    const double p2 = tau_m * tau_k;
    const double extra = b * (b + 2.0 * tau_m + 2.0 * tau_k);
    const double delta = std::hypot(tau_m - tau_k, std::sqrt(extra));
    // x = (tau_k - tau_m) + delta > 0, rationalised when the sum would cancel.
    const double s = tau_k - tau_m;
    const double x = s >= 0.0 ? s + delta : extra / (delta - s);
    const double w = b + x;              // 1 - r1 tau_k = 2b/w, r2 tau_k - 1 = w/(2 tau_m)
    const double scale = c.c_maxwell / delta;   // C_m / (p2 (r2 - r1))
    RelaxationSpectrum out;
    out.r1 = 2.0 / (p1 + delta);                                      // theory.md §5.1
    out.r2 = (p1 + delta) / (2.0 * p2);                               // inf when p2 = 0
    out.a1 = scale * (2.0 * b / w);                                   // theory.md §5.2, G(t)
    out.a2 = scale * (w / (2.0 * tau_m));                             // inf when K_m = inf
    out.w1 = out.a1 * (p1 + delta) / 2.0;                             // a1 / r1
    out.w2 = scale * w * tau_k / (p1 + delta);                        // a2 / r2, finite for K_m = inf
    return out;
}

double relaxation_modulus(const RelaxationSpectrum& s, double t)
{
    return spectrum_term(s.a1, s.r1, t) + spectrum_term(s.a2, s.r2, t);
}

double relaxation_integral(const RelaxationSpectrum& s, double t)
{
    return spectrum_term_integral(s.a1, s.r1, s.w1, t) + spectrum_term_integral(s.a2, s.r2, s.w2, t);
}

double creep_compliance(const BurgersConstants& c, double t)
{
    validate(c);
    return 1.0 / c.k_maxwell + t / c.c_maxwell + kelvin_creep(c.k_kelvin, c.c_kelvin, t);   // theory.md §5.2
}

double relaxation_modulus(const BurgersConstants& c, double t)
{
    return relaxation_modulus(relaxation_spectrum(c), t);
}

double relaxation_integral(const BurgersConstants& c, double t)
{
    return relaxation_integral(relaxation_spectrum(c), t);
}

double ramp_force(const BurgersConstants& c, double v, double t)
{
    return v * relaxation_integral(c, t);                             // theory.md §5.2, C5.3
}

double ramp_unload_force(const BurgersConstants& c, double v, double t1, double t)
{
    const RelaxationSpectrum s = relaxation_spectrum(c);
    const double phi = relaxation_integral(s, t);
    if (t <= t1) return v * phi;
    return v * (phi - 2.0 * relaxation_integral(s, t - t1));          // superposition, theory.md §5.2
}

double zero_force_time(const BurgersConstants& c, double t1)
{
    if (!(t1 > 0.0) || std::isinf(t1))
        throw std::invalid_argument("zero_force_time: t1 = " + std::to_string(t1) + ": must be finite and > 0 [s]");
    struct Data {
        RelaxationSpectrum s;
        double t1;
    } data{relaxation_spectrum(c), t1};
    // Unloading force per unit rate; positive at t1, <= 0 at 2 t1 because Phi is concave.
    auto f = [](double t, void* p) {
        const auto* d = static_cast<const Data*>(p);
        return relaxation_integral(d->s, t) - 2.0 * relaxation_integral(d->s, t - d->t1);
    };
    const double lo = t1;
    const double hi = 2.0 * t1;
    if (f(hi, &data) >= 0.0) return hi;   // linear Phi (elastic): zero force only when u = 0
    if (!(f(lo, &data) > 0.0))
        throw std::runtime_error("zero_force_time: unloading force not positive at t1 = " + std::to_string(t1));

    gsl_function fn{f, &data};
    const std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
        gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
    if (!solver) throw std::runtime_error("zero_force_time: gsl_root_fsolver_alloc failed");
    int status = gsl_root_fsolver_set(solver.get(), &fn, lo, hi);
    if (status != GSL_SUCCESS)
        throw std::runtime_error(std::string("zero_force_time: gsl_root_fsolver_set: ") + gsl_strerror(status));
    for (int iter = 0; iter < 500; ++iter) {
        status = gsl_root_fsolver_iterate(solver.get());
        if (status != GSL_SUCCESS)
            throw std::runtime_error(std::string("zero_force_time: gsl_root_fsolver_iterate: ") + gsl_strerror(status));
        const double a = gsl_root_fsolver_x_lower(solver.get());
        const double b = gsl_root_fsolver_x_upper(solver.get());
        if (gsl_root_test_interval(a, b, 0.0, 1e-14) == GSL_SUCCESS || a == b) return gsl_root_fsolver_root(solver.get());
    }
    throw std::runtime_error("zero_force_time: Brent did not converge in 500 iterations");
}

RelaxationSpectrum sls_spectrum(double k_m, double k_k, double c_k)
{
    // Spring k_m in series with (k_k || c_k). Relaxed: series(k_m, k_k); the excess
    // k_m - series = k_m^2/(k_m + k_k) relaxes through c_k seen by k_m + k_k.
    if (std::isinf(c_k) || std::isinf(k_k)) return elastic_spectrum(k_m);
    RelaxationSpectrum s;
    s.a1 = series(k_m, k_k);
    s.r1 = 0.0;
    s.w1 = inf;
    if (std::isinf(k_m)) {                                    // Kelvin solid: spring k_k plus dashpot c_k
        s.a2 = inf;
        s.r2 = inf;
        s.w2 = c_k;
        return s;
    }
    const double share = k_m / (k_m + k_k);
    s.a2 = k_m * share;
    s.r2 = (k_m + k_k) / c_k;                                 // inf when c_k = 0
    s.w2 = share * share * c_k;                               // a2 / r2
    return s;
}

double sls_creep_compliance(double k_m, double k_k, double c_k, double t)
{
    return 1.0 / k_m + kelvin_creep(k_k, c_k, t);
}

RelaxationSpectrum maxwell_spectrum(double k, double c)
{
    RelaxationSpectrum s;
    if (std::isinf(c)) return elastic_spectrum(k);
    s.a1 = k;
    s.r1 = k / c;          // inf for a bare dashpot (k = inf)
    s.w1 = c;
    s.a2 = 0.0;            // no second term
    s.r2 = inf;
    s.w2 = 0.0;
    return s;
}

double maxwell_creep_compliance(double k, double c, double t) { return 1.0 / k + t / c; }

RelaxationSpectrum elastic_spectrum(double k)
{
    RelaxationSpectrum s;
    s.a1 = k;
    s.r1 = 0.0;
    s.w1 = inf;
    s.a2 = 0.0;
    s.r2 = inf;
    s.w2 = 0.0;
    return s;
}

double elastic_creep_compliance(double k, double /*t*/) { return 1.0 / k; }

ComplexModulus complex_modulus(const BurgersConstants& c, double omega)
{
    validate(c);
    if (!(omega > 0.0) || std::isinf(omega))
        throw std::invalid_argument("complex_modulus: omega = " + std::to_string(omega) + ": must be finite and > 0 [rad/s]");
    using cplx = std::complex<double>;
    // Series compliance: each element's compliance adds (no cancellation: J' > 0, J'' < 0).
    cplx j(1.0 / c.k_maxwell, -1.0 / (omega * c.c_maxwell));
    if (!kelvin_locked(c)) j += 1.0 / cplx(c.k_kelvin, omega * c.c_kelvin);
    const cplx g = 1.0 / j;
    return {.storage = g.real(), .loss = g.imag(), .magnitude = std::abs(g), .phase = std::arg(g)};
}

}  // namespace adem::oracle
