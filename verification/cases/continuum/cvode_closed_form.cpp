// # Uniaxial Burger's continuum: CVODE against the closed forms
//
// The other continuum cases judge a DEM specimen by a homogeneous uniaxial Burger's material
// (theory.md §9): a Maxwell element (E1, eta1) in series with a Kelvin element (E2 parallel to
// eta2). They use two judges, the closed forms of theory.md §9.2 (built from Phi and J of
// §5.2) and the stiff ODE of §9.1 integrated by SUNDIALS CVODE. This case checks the judges
// against each other before they judge anything: check C9.1 of theory.md §9.3 and §10.
//
// Why it is sharp: the two are written independently (verification/oracles/
// burgers_closed_form.hpp sums exponentials, cvode_reference.hpp integrates the state
// equations), and the unloading branch needs the solver to stop exactly at the turn t1, where
// the strain rate jumps. A wrong sign, a missing factor 2 in Phi(t) - 2 Phi(t - t1), or a
// step straddling t1 shows up as an O(1) or O(dt) error, far above the 1e-7 asserted.
#include "cases/continuum/continuum_cases.hpp"

#include "cases/case_support.hpp"
#include "cases/continuum/continuum_support.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>

namespace adem::verify {

namespace {

// ## The material and the loads
//
// The binder of theory.md §9.2's example, whose zero-stress time the theory quotes
// (tau_m = 2 s, tau_k = 0.5 s). Loading at a constant strain rate to t1 = 1.5 tau_m bends the
// stress over well before the turn; the creep runs 10 tau_m (20 s), long enough for the Kelvin
// transient to die out and the steady Maxwell flow to show.
constexpr oracle::BurgersMaterial binder{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};   // [Pa], [Pa s]
constexpr double eps_dot = 1e-5;   // strain rate [1/s]
constexpr double t1 = 3.0;         // where the strain rate is reversed [s]
constexpr double sigma0 = 1e5;     // creep stress [Pa]

// Every n-th point of (x, y): the CVODE points drawn over the closed-form line.
Points every_nth(const std::vector<double>& x, const std::vector<double>& y, std::size_t n)
{
    Points out;
    for (std::size_t i = 0; i < x.size(); i += n) out.emplace_back(x[i], y[i]);
    return out;
}

}  // namespace

CaseResult continuum_cvode_closed_form(const CaseContext& ctx)
{
    CaseResult r;

    // ## Loading and unloading: sigma(t) = eps_dot [Phi(t) - 2 Phi(t - t1)]
    //
    // The comparison runs on 300 times up to the closed form's zero-stress time t0: beyond t0
    // a real specimen would leave the platens (theory.md §9.2). Errors are measured relative
    // to the peak stress, since the stress itself passes through zero.
    const double t0 = oracle::zero_stress_time(binder, t1);
    std::vector<double> t;
    for (int i = 1; i <= 300; ++i) t.push_back(t0 * i / 300.0);
    const std::vector<double> s_cv = cvode_load_unload(binder, eps_dot, t1, t);
    double peak = 0.0, err_load = 0.0, err_unload = 0.0;
    std::vector<double> s_cf;
    for (std::size_t i = 0; i < t.size(); ++i) {
        s_cf.push_back(t[i] <= t1 ? oracle::ramp_stress(binder, eps_dot, t[i])
                                  : oracle::ramp_unload_stress(binder, eps_dot, t1, t[i]));
        peak = std::max(peak, std::abs(s_cf.back()));
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double e = std::abs(s_cv[i] - s_cf[i]) / peak;
        (t[i] <= t1 ? err_load : err_unload) = std::max(t[i] <= t1 ? err_load : err_unload, e);
    }
    // The tolerance 1e-7: CVODE runs at rtol 1e-10, and its global error stays within 10-100
    // rtol (theory.md §9.1); the two were measured to agree to 1e-8 (§9.3). The restart at t1
    // must cost nothing, so unloading gets the same tolerance.
    r.checks.push_back(within("loading sigma(t), max |CVODE - closed form| / peak [-]", 0.0, err_load, err_load,
                              "relative to peak", 1e-7));
    r.checks.push_back(within("unloading sigma(t) to t0, max |CVODE - closed form| / peak [-]", 0.0, err_unload,
                              err_unload, "relative to peak", 1e-7));

    // ## The zero-stress time of CVODE's unloading branch
    //
    // GSL's Brent solver finds the root of sigma_CVODE(t) in (t1, 2 t1), each evaluation a fresh
    // CVODE run from rest, to 1e-12 s. Tolerance 1e-6 s: a stress error of 1e-9 of the peak
    // moves the root by about 1e-9 s, so 1e-6 s leaves three orders of margin.
    gsl_function f{[](double s, void*) { return cvode_load_unload(binder, eps_dot, t1, {s}).front(); }, nullptr};
    gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(solver, &f, t1 * 1.0001, 2.0 * t1);
    double t0_cv = t1;
    for (int it = 0; it < 100; ++it) {
        gsl_root_fsolver_iterate(solver);
        t0_cv = gsl_root_fsolver_root(solver);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 1e-12, 0.0)
            == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(solver);
    r.checks.push_back(absolute_check("zero-stress time t0 of CVODE vs closed form [s]", t0, t0_cv, 1e-6, "s"));
    // theory.md §9.2 prints t0 - t1 = 1.667 s for this binder: four digits, so half a unit of
    // the last one (5e-4 s). The bracket t1 < t0 < 2 t1 follows from Phi being concave (§5.2).
    r.checks.push_back(absolute_check("t0 - t1 vs theory.md §9.2's 1.667 s [s]", 1.667, t0 - t1, 5e-4, "s"));
    r.checks.push_back(at_least_check("t0 > t1 (stress vanishes before the strain) [s]", t1, t0));
    r.checks.push_back(at_most_check("t0 < 2 t1 [s]", 2.0 * t1, t0));

    // ## Creep: eps(t) = sigma0 J(t)
    //
    // The stress-driven form of §9.1, state (eps_k, eps_v), over 0..20 s every 0.1 s, against
    // the creep compliance J(t) of §5.2; relative to the largest strain, tolerance 1e-7 as for
    // loading (the same rtol).
    std::vector<double> tc;
    for (int i = 0; i <= 200; ++i) tc.push_back(0.1 * i);
    const std::vector<double> e_cv = oracle::integrate_stress_driven(
        binder, [](double) { return sigma0; }, 0.0, tc, {}, creep_tolerances(binder, sigma0, tc.back()));
    double e_max = 0.0, err_creep = 0.0;
    std::vector<double> e_cf;
    for (double s : tc) {
        e_cf.push_back(sigma0 * oracle::creep_compliance(binder, s));
        e_max = std::max(e_max, e_cf.back());
    }
    for (std::size_t i = 0; i < tc.size(); ++i) err_creep = std::max(err_creep, std::abs(e_cv[i] - e_cf[i]) / e_max);
    r.checks.push_back(within("creep eps(t), max |CVODE - sigma0 J(t)| / max [-]", 0.0, err_creep, err_creep,
                              "relative to max", 1e-7));

    r.summary = format("CVODE vs closed form: loading %.1e, unloading %.1e, creep %.1e; t0 - t1 = %.9f s (CVODE %.9f s)",
                       err_load, err_unload, err_creep, t0 - t1, t0_cv - t1);

    // ## The figures: the closed forms as lines, CVODE as points on them
    PlotSpec p{"C9.1 uniaxial Burger's binder: loading at 1e-5/s, unloading from t1 = 3 s", "time [s]", "stress [kPa]", {}, 1.0,
               1e-3};
    p.series.push_back(series("closed form eps_dot [Phi(t) - 2 Phi(t - t1)]", zip(t, s_cf), "lines"));
    p.series.push_back(series("CVODE (BDF, stop at t1)", every_nth(t, s_cv, 10), "points pt 7"));
    figure(ctx, r, "load_unload.png", p);
    PlotSpec q{"C9.1 creep under 100 kPa", "time [s]", "strain [1e-6]", {}, 1.0, 1e6};
    q.series.push_back(series("closed form sigma0 J(t)", zip(tc, e_cf), "lines"));
    q.series.push_back(series("CVODE (creep form)", every_nth(tc, e_cv, 8), "points pt 7"));
    figure(ctx, r, "creep.png", q);
    return r;
}

}  // namespace adem::verify
