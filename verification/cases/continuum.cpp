// verification/cases/continuum.cpp -- the continuum group (see continuum.hpp):
// theory.md §8 (C8.1, C8.2) and §9 (C9.1, C9.2, the coupled check of §9.3).
#include "cases/continuum.hpp"

#include "oracles/cvode_reference.hpp"

#include "specimen/bonding.hpp"
#include "engine/step.hpp"
#include "io/plots.hpp"
#include "io/scene.hpp"
#include "lab/gauges.hpp"
#include "lab/lab_tests.hpp"
#include "specimen/preparation.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace adem::verify {

using oracle::BurgersConstants;
using oracle::BurgersMaterial;

namespace {

std::string fmt(const char* f, double a)
{
    char buf[128];
    std::snprintf(buf, sizeof buf, f, a);
    return buf;
}

template <class... T>
std::string format(const char* f, T... a)
{
    char buf[1024];
    std::snprintf(buf, sizeof buf, f, a...);
    return buf;
}

std::vector<std::pair<double, double>> zip(const std::vector<double>& x, const std::vector<double>& y)
{
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) out.emplace_back(x[i], y[i]);
    return out;
}

void plot(CaseResult& r, const CaseContext& ctx, const std::string& file, PlotSpec spec)
{
    const auto png = ctx.output_dir / file;
    plot_lines(png, spec);
    r.figures.push_back(png);
}

// theory.md §9.1 settings, 1e3 tighter than any assertion below that uses them.
oracle::CvodeTolerances continuum_tolerances(double stress_scale, double strain_scale)
{
    return {.rtol = 1e-10, .atol_0 = 1e-10 * stress_scale, .atol_1 = 1e-10 * strain_scale};
}

// Creep form, state (eps_k, eps_v): both strains, scales sigma/E2 and sigma t_end/eta1.
oracle::CvodeTolerances creep_tolerances(const BurgersMaterial& m, double sigma, double t_end)
{
    return {.rtol = 1e-10, .atol_0 = 1e-10 * sigma / m.e2, .atol_1 = 1e-10 * sigma * t_end / m.eta1};
}

// Stress under loading at eps_dot to t1, then unloading at -eps_dot (CVODE, stop at t1).
std::vector<double> cvode_load_unload(const BurgersMaterial& m, double eps_dot, double t1, const std::vector<double>& t)
{
    return oracle::integrate_strain_driven(
        m, [=](double s) { return s < t1 ? eps_dot : -eps_dot; }, 0.0, t, {t1},
        continuum_tolerances(eps_dot * m.eta1, eps_dot * t1));
}

// ---------------------------------------------------------------------------------------
// C9.1: CVODE (BDF, stop at t1) against the closed forms of §9.2.
CaseResult run_cvode_closed_form(const CaseContext& ctx)
{
    CaseResult r;
    const BurgersMaterial binder{.e1 = 2e9, .eta1 = 4e9, .e2 = 1e9, .eta2 = 0.5e9};   // theory.md §9.2
    const double eps_dot = 1e-5, t1 = 3.0, sigma0 = 1e5;                              // [1/s], [s], [Pa]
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
    // theory.md §9.3: closed form vs CVODE verified to 1e-8; asserted 1e-7 (C9.1).
    r.checks.push_back({"loading sigma(t), max |CVODE - closed form| / peak [-]", 0.0, err_load, err_load, "relative to peak",
                        1e-7, err_load <= 1e-7});
    r.checks.push_back({"unloading sigma(t) to t0, max |CVODE - closed form| / peak [-]", 0.0, err_unload, err_unload,
                        "relative to peak", 1e-7, err_unload <= 1e-7});

    // Zero-stress time of CVODE's unloading branch: Brent on sigma_CVODE(t) in (t1, 2 t1).
    struct Root { const BurgersMaterial* m; double eps_dot, t1; } root{&binder, eps_dot, t1};
    gsl_function f{[](double s, void* p) {
                       auto* q = static_cast<Root*>(p);
                       return cvode_load_unload(*q->m, q->eps_dot, q->t1, {s}).front();
                   },
                   &root};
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
    // C9.1: t0 to 1e-6 s (CVODE's global error 1e-9 of sigma moves t0 by ~1e-9 s).
    r.checks.push_back(absolute_check("zero-stress time t0 of CVODE vs closed form [s]", t0, t0_cv, 1e-6, "s"));
    // theory.md §9.2 states t0 - t1 = 1.667 s for this binder (4 digits given: 5e-4 s).
    r.checks.push_back(absolute_check("t0 - t1 vs theory.md §9.2's 1.667 s [s]", 1.667, t0 - t1, 5e-4, "s"));
    r.checks.push_back(at_least_check("t0 > t1 (stress vanishes before the strain) [s]", t1, t0));
    r.checks.push_back(at_most_check("t0 < 2 t1 [s]", 2.0 * t1, t0));

    // Creep eps = sigma0 J(t) over 0..20 s (5 tau_m).
    std::vector<double> tc;
    for (int i = 0; i <= 200; ++i) tc.push_back(0.1 * i);
    const std::vector<double> e_cv = oracle::integrate_stress_driven(
        binder, [=](double) { return sigma0; }, 0.0, tc, {}, creep_tolerances(binder, sigma0, tc.back()));
    double e_max = 0.0, err_creep = 0.0;
    std::vector<double> e_cf;
    for (double s : tc) {
        e_cf.push_back(sigma0 * oracle::creep_compliance(binder, s));
        e_max = std::max(e_max, e_cf.back());
    }
    for (std::size_t i = 0; i < tc.size(); ++i) err_creep = std::max(err_creep, std::abs(e_cv[i] - e_cf[i]) / e_max);
    r.checks.push_back({"creep eps(t), max |CVODE - sigma0 J(t)| / max [-]", 0.0, err_creep, err_creep, "relative to max",
                        1e-7, err_creep <= 1e-7});

    PlotSpec p{"C9.1 uniaxial Burger's binder: loading at 1e-5/s, unloading from t1 = 3 s", "time [s]", "stress [kPa]", {}, 1.0,
               1e-3};
    p.series.push_back({"closed form eps_dot [Phi(t) - 2 Phi(t - t1)]", zip(t, s_cf), "lines"});
    std::vector<double> t_sparse, s_sparse;
    for (std::size_t i = 0; i < t.size(); i += 10) {
        t_sparse.push_back(t[i]);
        s_sparse.push_back(s_cv[i]);
    }
    p.series.push_back({"CVODE (BDF, stop at t1)", zip(t_sparse, s_sparse), "points pt 7"});
    plot(r, ctx, "load_unload.png", p);
    PlotSpec q{"C9.1 creep under 100 kPa", "time [s]", "strain [1e-6]", {}, 1.0, 1e6};
    q.series.push_back({"closed form sigma0 J(t)", zip(tc, e_cf), "lines"});
    std::vector<double> tcs, ecs;
    for (std::size_t i = 0; i < tc.size(); i += 8) {
        tcs.push_back(tc[i]);
        ecs.push_back(e_cv[i]);
    }
    q.series.push_back({"CVODE (creep form)", zip(tcs, ecs), "points pt 7"});
    plot(r, ctx, "creep.png", q);
    r.summary = format("CVODE vs closed form: loading %.1e, unloading %.1e, creep %.1e; t0 - t1 = %.9f s (CVODE %.9f s)",
                       err_load, err_unload, err_creep, t0 - t1, t0_cv - t1);
    return r;
}

// ---------------------------------------------------------------------------------------
// C8.1: the affine algebra.
CaseResult run_voigt_algebra(const CaseContext& ctx)
{
    CaseResult r;
    const double k_n = 3.0e6, radius = 1.0e-3;   // [N/m], [m]
    // (a) FCC: the 12 neighbour branches of one ball (each contact shared by two balls: k/2),
    // volume per ball a^3/4; Z = 12, phi = pi/(3 sqrt 2): c = 3 Z phi / (2 pi R) (theory.md §8.1).
    const double a = 2.0 * std::sqrt(2.0) * radius;
    std::vector<Vec3> fcc;
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            for (int k = -1; k <= 1; ++k)
                if (std::abs(i) + std::abs(j) + std::abs(k) == 2) fcc.push_back(Vec3(i, j, k) * (a / 2.0));
    const double phi = std::numbers::pi / (3.0 * std::sqrt(2.0)), z = 12.0;
    const double c_closed = 3.0 * z * phi / (2.0 * std::numbers::pi * radius);
    // (b) icosahedron: a spherical 5-design, so its full tensor is isotropic.
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> ico;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0})
            for (const Vec3& v : {Vec3(0, s1, s2 * g), Vec3(s1, s2 * g, 0), Vec3(s2 * g, 0, s1)}) ico.push_back(v.normalized() * 2.0 * radius);
    double worst = 0.0;
    std::vector<double> alphas, e_fcc, nu_fcc, e_closed_curve, nu_closed_curve, a_curve;
    for (int i = 0; i <= 40; ++i) {
        const double al = 2.0 * i / 40.0;
        a_curve.push_back(al);
        e_closed_curve.push_back((2.0 + 3.0 * al) / (3.0 * (4.0 + al)));
        nu_closed_curve.push_back((1.0 - al) / (4.0 + al));
    }
    for (double alpha : {0.0, 0.25, 0.5, 1.0, 2.0}) {
        std::vector<AffineSpring> s;
        for (const Vec3& l : fcc) s.push_back({l, 0.5 * k_n, 0.5 * alpha * k_n});
        const AffineEstimate e = affine_estimate(s, a * a * a / 4.0);
        const double ck = c_closed * k_n;
        const double e_closed = ck / 3.0 * (2.0 + 3.0 * alpha) / (4.0 + alpha), nu_closed = (1.0 - alpha) / (4.0 + alpha);
        // C8.1 to 1e-5 (theory.md §8.2); the algebra is exact, so round-off (1e-15) is expected.
        r.checks.push_back(relative_check("FCC projection E, alpha = " + fmt("%.2f", alpha) + " [Pa]", e_closed, e.youngs, 1e-5));
        r.checks.push_back(absolute_check("FCC projection nu, alpha = " + fmt("%.2f", alpha) + " [-]", nu_closed, e.poisson, 1e-5, "-"));
        r.checks.push_back(relative_check("FCC bulk K = c K_n / 9, alpha = " + fmt("%.2f", alpha) + " [Pa]", ck / 9.0, e.bulk, 1e-5));
        alphas.push_back(alpha);
        e_fcc.push_back(e.youngs / ck);
        nu_fcc.push_back(e.poisson);
        std::vector<AffineSpring> si;
        for (const Vec3& l : ico) si.push_back({l, k_n, alpha * k_n});
        const double vol = 1e-8;
        const AffineEstimate ei = affine_estimate(si, vol);
        const double ci = 12.0 * 4.0 * radius * radius / vol * k_n;
        const double lam = ci * (1.0 - alpha) / 15.0, mu = ci * (2.0 + 3.0 * alpha) / 30.0;
        worst = std::max({worst, std::abs(ei.stiffness(0, 0) / (lam + 2.0 * mu) - 1.0), std::abs(ei.stiffness(3, 3) / mu - 1.0),
                          std::abs(ei.stiffness(2, 2) / (lam + 2.0 * mu) - 1.0)});
        if (alpha != 1.0) worst = std::max(worst, std::abs(ei.stiffness(0, 1) / lam - 1.0));
    }
    r.checks.push_back({"icosahedron (5-design): C_11 = lambda + 2 mu, C_12 = lambda, C_44 = mu, max rel. error [-]", 0.0, worst,
                        worst, "relative", 1e-5, worst <= 1e-5});
    PlotSpec p{"C8.1 affine estimate: E / (c K_n) and nu against alpha = K_s/K_n", "alpha = K_s / K_n [-]", "[-]", {}, 1.0, 1.0};
    p.series.push_back({"E/(c K_n) = (2 + 3 alpha)/(3 (4 + alpha))", zip(a_curve, e_closed_curve), "lines"});
    p.series.push_back({"nu = (1 - alpha)/(4 + alpha)", zip(a_curve, nu_closed_curve), "lines"});
    p.series.push_back({"FCC fabric, projected E", zip(alphas, e_fcc), "points pt 7 ps 1.5"});
    p.series.push_back({"FCC fabric, projected nu", zip(alphas, nu_fcc), "points pt 5 ps 1.5"});
    plot(r, ctx, "voigt_algebra.png", p);
    r.summary = format("isotropic projections equal theory.md §8.1 for the FCC fabric; icosahedron tensor isotropic to %.1e", worst);
    return r;
}

// ---------------------------------------------------------------------------------------
// C8.2: an elastic bonded specimen against n = k_n / k_s.

SpecimenSpec scene_specimen(const CaseContext& ctx, const std::string& scene, Scene* out, double mould, double phi)
{
    Scene s = read_scene((ctx.source_dir / "paper" / "scenes" / scene).string());
    SpecimenSpec spec = *s.specimen;
    spec.packing.mould_diameter_m = mould;   // as the studies' --quick sets (paper/studies/*.toml)
    spec.packing.mould_height_m = mould;
    spec.packing.solid_fraction = phi;
    if (out) *out = std::move(s);
    return spec;
}

World with_stiffness_ratio(const World& base, double n)
{
    World w = base;
    for (auto& c : w.contacts) c.params.k_s = c.params.k_n / n;
    for (auto& c : w.wall_contacts) c.params.k_s = c.params.k_n / n;
    for (auto& b : w.bonds) b.params.k_s = b.params.k_n / n;
    for (Material& m : w.materials) m.stiffness_ratio = n;   // prepare() takes dt from the specimen's rule
    return w;
}

// Least-squares slope and its standard error (GSL, from the scatter about the line).
struct LinearFit {
    double slope = 0.0, slope_se = 0.0;
};
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y)
{
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    return {c1, std::sqrt(cov11)};   // GSL estimates cov from the scatter about the line
}

CaseResult run_voigt_trends(const CaseContext& ctx, bool full)
{
    CaseResult r;
    SpecimenSpec spec = scene_specimen(ctx, "dense_graded_elastic.toml", nullptr, full ? 0.04 : 0.03, full ? 0.56 : 0.54);
    SpecimenReport rep;
    const World base = prepare_specimen(spec, rep);
    const std::vector<double> ns = full ? std::vector<double>{1.0, 1.5, 2.5, 4.0, 10.0} : std::vector<double>{1.0, 2.5, 10.0};
    std::vector<double> e, e_se, nu, ratio, e_v, nu_v;
    for (double n : ns) {
        World w = with_stiffness_ratio(base, n);
        for (auto& c : w.contacts) c.params.mu = 1e9;   // no slip: a linear elastic assembly (§8.2's premise)
        for (auto& c : w.wall_contacts) c.params.mu = 1e9;
        w.settings.local_damping = 0.0;
        const SpecimenGauges g = specimen_gauges(w);
        const AffineEstimate a = affine_estimate(affine_springs(w), g.area0 * g.height0);
        UniaxialSpec u;
        u.strain_rate = 0.1;       // quasi-static: loading over 2e-3 s, many wave transits (tests/lab LabVoigt)
        u.target_strain = 2.0e-4;  // small strain: no bond breaks, no slip, geometry nearly fixed
        u.record_every = 5;
        u.fit_fraction = 0.6;
        const UniaxialResult res = run_uniaxial(w, u);
        const double sigma_0 = res.records.front().stress;
        std::vector<double> ea, sa, er;
        for (const LabRecord& rec : res.records)
            if (rec.phase == 0 && rec.stress <= sigma_0 + u.fit_fraction * (res.peak_stress - sigma_0)
                && rec.axial_strain <= res.strain_at_peak) {
                ea.push_back(rec.axial_strain);
                sa.push_back(rec.stress);
                er.push_back(rec.radial_strain);
            }
        const LinearFit fe = linear_fit(ea, sa);
        const double ss = fe.slope_se;
        e.push_back(fe.slope);
        e_se.push_back(ss);
        nu.push_back(fitted_slope(ea, er));
        e_v.push_back(axial_modulus(a));
        nu_v.push_back(a.poisson);
        ratio.push_back(fe.slope / e_v.back());
        const std::string tag = "n = " + fmt("%.1f", n);
        // §8.2: E_DEM <= E_V (1 + 3 s.e.): the affine field is kinematically admissible.
        r.checks.push_back(at_most_check("E_DEM, " + tag + ", <= E_V (1 + 3 s.e./E) [Pa]", e_v.back() * (1.0 + 3.0 * ss / fe.slope),
                                         fe.slope));
        // §8.2 calibrated band 0.2 - 1 for E_DEM / E_V (never equality).
        r.checks.push_back(at_least_check("E_DEM / E_V, " + tag + ", >= 0.2 [-]", 0.2, ratio.back()));
        // Quasi-static: kinetic energy a small part of the work (inertia out of the comparison).
        r.checks.push_back(at_most_check("E_kin / W, " + tag + " [-]", 0.05, res.max_kinetic_to_work));
    }
    for (std::size_t i = 0; i + 1 < ns.size(); ++i) {
        const std::string tag = fmt("n = %.1f", ns[i]) + " -> " + fmt("%.1f", ns[i + 1]);
        // §8.2: E increasing with alpha = 1/n (falls with n), nu decreasing with alpha (rises with n).
        r.checks.push_back(at_least_check("E falls with n, E(" + tag + ") drop [Pa]", 0.0, e[i] - e[i + 1]));
        r.checks.push_back(at_least_check("nu rises with n, nu(" + tag + ") rise [-]", 0.0, nu[i + 1] - nu[i]));
    }
    std::vector<double> nc, ev_curve, nuv_curve;
    for (int i = 0; i <= 60; ++i) {
        const double n = std::pow(10.0, i / 60.0 * 1.2);   // 1 .. 16
        const double al = 1.0 / n;
        nc.push_back(n);
        nuv_curve.push_back((1.0 - al) / (4.0 + al));
        ev_curve.push_back(1.0);
    }
    PlotSpec p{"C8.2 elastic bonded specimen: E / E_V and nu against n = k_n / k_s", "n = k_n / k_s [-]", "[-]", {}, 1.0, 1.0};
    p.series.push_back({"E_V / E_V = 1 (affine bound)", zip(nc, ev_curve), "lines dt 2"});
    p.series.push_back({"nu, isotropic affine (1 - alpha)/(4 + alpha)", zip(nc, nuv_curve), "lines"});
    p.series.push_back({"nu, affine projection of this fabric", zip(ns, nu_v), "points pt 4 ps 1.5"});
    p.series.push_back({"DEM E / E_V", zip(ns, ratio), "linespoints pt 7 ps 1.5"});
    p.series.push_back({"DEM nu", zip(ns, nu), "linespoints pt 5 ps 1.5"});
    plot(r, ctx, "voigt_trends.png", p);
    std::string s = format("%zu balls, %zu bonds: ", base.balls.size(), base.bond_count());
    for (std::size_t i = 0; i < ns.size(); ++i) s += format("n=%.1f E/E_V=%.3f nu=%.3f; ", ns[i], ratio[i], nu[i]);
    r.summary = s;
    return r;
}

// ---------------------------------------------------------------------------------------
// C9.2: network creep. An FCC block of equal balls, bonded to a random 75 % of its nearest
// neighbours (non-affine relaxation), bottom layer fixed, top layer loaded by a smooth ramp
// to a constant total force. Burger's bonds only: the mean top displacement must be
// u(t) = s int J_n(t - s) dS, J_n = K_m J of one bond's normal channel (§9.3 correspondence).

struct NetworkRun {
    std::vector<double> t, u, shape;   // time, mean top displacement (down +), reference shape
    double dt = 0.0, error = 0.0, scale = 0.0, growth = 0.0, growth_ref = 0.0;
    std::size_t balls = 0, bonds = 0, steps = 0;
};

constexpr double net_tau_k = 5e-3, net_tau_m = 2e-2;   // the scene's time-scaled mastic [s]

NetworkRun run_network(double steps_per_tau_k, double elastic_fraction, int cells_xy, int cells_z, double hold_end)
{
    const double radius = 1e-3, a = 2.0 * std::sqrt(2.0) * radius, h = a / 2.0;
    World w;
    w.materials.push_back({"grain", 2650.0, 1e9, 2.5, 0.5});
    w.ball_ball_law = BallBallLaw::none;   // bonds alone carry load
    w.ball_wall_law = false;
    const int nx = 2 * cells_xy, nz = 2 * cells_z;
    std::vector<Eigen::Vector3i> site;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= nx; ++j)
            for (int i = 0; i <= nx; ++i)
                if ((i + j + k) % 2 == 0) {
                    site.emplace_back(i, j, k);
                    w.balls.push_back(make_ball(Vec3(i, j, k) * h, radius, 2650.0, 0));
                }
    std::vector<std::pair<BallId, BallId>> pairs;
    for (std::size_t p = 0; p < site.size(); ++p)
        for (std::size_t q = p + 1; q < site.size(); ++q) {
            const Eigen::Vector3i d = (site[q] - site[p]).cwiseAbs();
            if (d.sum() == 2 && d.maxCoeff() == 1) pairs.emplace_back(BallId(p), BallId(q));
        }
    // Dilute: drop a random 25 % of the bonds, keeping >= 4 per ball (rigid: each bond alone
    // holds six degrees of freedom).
    std::mt19937_64 rng(12345);
    std::shuffle(pairs.begin(), pairs.end(), rng);
    std::vector<int> degree(w.balls.size(), 0);
    for (auto [p, q] : pairs) ++degree[p], ++degree[q];
    std::vector<std::pair<BallId, BallId>> kept;
    std::size_t to_drop = pairs.size() / 4;
    for (auto [p, q] : pairs) {
        if (to_drop > 0 && degree[p] > 4 && degree[q] > 4) {
            --degree[p], --degree[q], --to_drop;
            continue;
        }
        kept.push_back({p, q});
    }
    BondSpec burgers;
    burgers.law = BondSpec::Law::burgers_bond;
    burgers.burgers = {2.0e9, 2.0e9 * net_tau_m, 1.0e9, 1.0e9 * net_tau_k};   // E1, eta1, E2, eta2 (dense_graded)
    burgers.stiffness_ratio = 2.5;
    burgers.radius_multiplier = 0.5;
    burgers.tensile = {StrengthDistribution::Kind::constant, 1e12};
    burgers.shear = {StrengthDistribution::Kind::constant, 1e12};
    BondSpec elastic = burgers;
    elastic.law = BondSpec::Law::parallel_bond;
    elastic.modulus = burgers.burgers.maxwell_modulus;   // the same instantaneous springs K_m
    std::vector<std::pair<BallId, BallId>> visco, elas;
    std::mt19937_64 pick(777);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (const auto& pq : kept) (u01(pick) < elastic_fraction ? elas : visco).push_back(pq);
    bond_pairs(w, burgers, visco);
    if (!elas.empty()) bond_pairs(w, elastic, elas);
    std::vector<BallId> top;
    for (std::size_t p = 0; p < site.size(); ++p) {
        if (site[p].z() == 0) w.balls[p].fixed = true;
        if (site[p].z() == nz) top.push_back(BallId(p));
    }
    // Density so that dt = 0.8 x estimate = tau_k / steps_per_tau_k (dt ~ sqrt(m)).
    World probe = w;
    probe.settings.dt_safety = 0.8;
    prepare(probe);
    const double dt0 = probe.settings.dt;
    const double target = net_tau_k / steps_per_tau_k;
    const double mass_factor = (target / dt0) * (target / dt0);
    for (Ball& b : w.balls) {
        b.mass *= mass_factor;
        b.inertia *= mass_factor;
    }
    w.settings.dt_fixed = target * 0.999999;   // just inside the estimate
    w.settings.local_damping = 0.0;
    // Load: total force F0 ramped smoothly (C1) over t_r, then held. Strain ~1e-6 (linear).
    const double area = (nx * h + 2 * radius) * (nx * h + 2 * radius), height = nz * h;
    const double f_total = 1e-6 * 1e9 * area;   // sigma ~ 1e-6 x the bonds' modulus order [N]
    const double t_r = net_tau_k, t_end = hold_end;
    auto ramp = [t_r](double t) {
        if (t >= t_r) return 1.0;
        return t / t_r - std::sin(2.0 * std::numbers::pi * t / t_r) / (2.0 * std::numbers::pi);
    };
    std::vector<double> z0;
    for (BallId b : top) z0.push_back(w.balls[b].position.z());
    prepare(w);
    NetworkRun out;
    out.dt = w.settings.dt;
    out.balls = w.balls.size();
    out.bonds = w.bond_count();
    const auto n_steps = static_cast<std::size_t>(std::llround(t_end / w.settings.dt));
    const std::size_t every = std::max<std::size_t>(1, n_steps / 400);
    for (std::size_t k = 0; k < n_steps; ++k) {
        const double f = f_total * ramp(w.time) / static_cast<double>(top.size());
        for (BallId b : top) w.balls[b].applied_force = Vec3(0.0, 0.0, -f);
        refresh_body_loads(w);
        advance(w);
        if ((k + 1) % every == 0) {
            double u = 0.0;
            for (std::size_t i = 0; i < top.size(); ++i) u += z0[i] - w.balls[top[i]].position.z();
            out.t.push_back(w.time);
            out.u.push_back(u / static_cast<double>(top.size()));
        }
    }
    out.steps = n_steps;
    (void)height;
    // Reference shape g(t) = int_0^min(t, t_r) J_n(t - s) S'(s) ds (GSL QAG), J_n = K_m J(t).
    const BurgersChannel::Params& ch = w.burgers_bonds.empty() ? BurgersChannel::Params{} : w.burgers_bonds.front().params.normal;
    const BurgersConstants c{ch.k_maxwell, ch.c_maxwell, ch.k_kelvin, ch.c_kelvin};
    gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
    struct Integrand { const BurgersConstants* c; double t, t_r; } in{&c, 0.0, t_r};
    gsl_function fn{[](double s, void* p) {
                        auto* q = static_cast<Integrand*>(p);
                        const double rate = (1.0 - std::cos(2.0 * std::numbers::pi * s / q->t_r)) / q->t_r;
                        return q->c->k_maxwell * oracle::creep_compliance(*q->c, q->t - s) * rate;
                    },
                    &in};
    for (double t : out.t) {
        in.t = t;
        double val = 0.0, abserr = 0.0;
        gsl_integration_qag(&fn, 0.0, std::min(t, t_r), 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &val, &abserr);
        out.shape.push_back(val);
    }
    gsl_integration_workspace_free(ws);
    // One scale by least squares; error max |u - s g| / max u.
    double sug = 0.0, sgg = 0.0, umax = 0.0;
    for (std::size_t i = 0; i < out.t.size(); ++i) {
        sug += out.u[i] * out.shape[i];
        sgg += out.shape[i] * out.shape[i];
        umax = std::max(umax, std::abs(out.u[i]));
    }
    out.scale = sug / sgg;
    for (std::size_t i = 0; i < out.t.size(); ++i) out.error = std::max(out.error, std::abs(out.u[i] - out.scale * out.shape[i]) / umax);
    // Creep growth from the end of the ramp to the end, against the reference's.
    const auto at_ramp = std::find_if(out.t.begin(), out.t.end(), [t_r](double t) { return t >= t_r; }) - out.t.begin();
    out.growth = out.u.back() / out.u[at_ramp];
    out.growth_ref = out.shape.back() / out.shape[at_ramp];
    return out;
}

CaseResult run_network_creep(const CaseContext& ctx, bool full)
{
    CaseResult r;
    const int cxy = 2, cz = full ? 4 : 3;
    const double base = full ? 4000.0 : 2000.0;   // steps per tau_k at the coarse level
    const double t_end = full ? 2.0 * net_tau_m : net_tau_m;   // creep hold to tau_m (2 tau_m)
    const NetworkRun coarse = run_network(base, 0.0, cxy, cz, t_end);
    const NetworkRun fine = run_network(2.0 * base, 0.0, cxy, cz, t_end);
    const NetworkRun mixed = run_network(base, 0.5, cxy, cz, t_end);   // O(1) deviation: the coarse level suffices
    const double order = std::log2(coarse.error / fine.error);
    // §9.3 / C9.2: one channel shape => the bulk creep shape is the micro J(t) with one scale;
    // the remaining error is inertia + the trapezoidal/central-difference steps, both O(h^2)
    // (h = dt/tau with dt/T_n fixed by mass scaling). Tolerance 1e-4 (theory.md §10 C9.2).
    r.checks.push_back({"Burger's bonds only: max |u - s J_n * dS| / max u, fine level [-]", 0.0, fine.error, fine.error,
                        "relative to max", 1e-4, fine.error <= 1e-4});
    // Order 2 (theory.md §10 C9.2): measured over one halving; 1.7 allows the constant floor
    // of geometric nonlinearity (~ strain 1e-6) and the ringing's phase.
    r.checks.push_back(at_least_check("convergence order of that error under dt, T_n -> /2 [-]", 1.7, order));
    // Mixed network (half the bonds elastic, same K_m): not a Burger's material; its creep
    // growth deviates from the micro shape by O(1) (theory.md §9.3 reports 62 % for its set-up).
    const double dev_growth = std::abs((mixed.growth - 1.0) / (mixed.growth_ref - 1.0) - 1.0);
    r.checks.push_back(at_least_check("mixed network: one-scale shape error (must be >> 1e-4) [-]", 1e-2, mixed.error));
    r.checks.push_back({"mixed network: creep growth after the ramp vs the micro shape's, relative deviation [-]", 0.0,
                        dev_growth, dev_growth, "reported (not bounded)", 1e300, std::isfinite(dev_growth)});
    PlotSpec p{"C9.2 network creep: FCC block, 75 % bonded, smooth ramp to a constant load", "time [ms]", "top displacement / scale [-]",
               {}, 1e3, 1.0};
    std::vector<double> uf, um;
    for (std::size_t i = 0; i < fine.t.size(); ++i) uf.push_back(fine.u[i] / fine.scale);
    for (std::size_t i = 0; i < mixed.t.size(); ++i) um.push_back(mixed.u[i] / mixed.scale);
    p.series.push_back({"micro shape K_m J * dS (one bond's normal channel)", zip(fine.t, fine.shape), "lines"});
    p.series.push_back({"DEM, Burger's bonds only (/ fitted scale)", zip(fine.t, uf), "lines dt 2"});
    p.series.push_back({"DEM, half the bonds elastic (/ fitted scale)", zip(mixed.t, um), "lines"});
    plot(r, ctx, "network_creep.png", p);
    r.summary = format("%zu balls, %zu bonds; error %.2e (dt %.2e s) -> %.2e (dt %.2e s), order %.2f; mixed: shape error %.3f, "
                       "growth %.3f vs %.3f (deviation %.1f %%)",
                       fine.balls, fine.bonds, coarse.error, coarse.dt, fine.error, fine.dt, order, mixed.error, mixed.growth,
                       mixed.growth_ref, 100.0 * dev_growth);
    return r;
}

// ---------------------------------------------------------------------------------------
// The coupled check (§9.3) on a small graded Burger's specimen (paper/scenes/dense_graded.toml).

struct Branch {
    std::vector<double> t, value;
};

double rms(const std::vector<double>& a, const std::vector<double>& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / static_cast<double>(a.size()));
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s = std::max(s, std::abs(a[i] - b[i]));
    return s;
}

struct CoupledNumbers {
    std::size_t balls = 0, bonds = 0;
    double seconds = 0.0;
    BurgersFit fit;
    BurgersMaterial affine;
    double e_v_inst = 0.0;   // affine axial modulus of all the instantaneous springs (bonds K_m + contacts)
    BurgersFit fit_loading;   // to the loading branch alone
    double fit_rms = 0.0, creep_max = 0.0;                                  // the fit to the whole test
    double loading_rms = 0.0, loading_unload = 0.0, loading_creep = 0.0;   // the loading-only fit
    double affine_load = 0.0, affine_unload = 0.0, affine_creep = 0.0, affine_scaled_load = 0.0;
    double t0_dem = 0.0, t0_fit = 0.0;
    double first_start_chi2_ratio = 1.0;   // chi^2 from the affine start alone / the best chi^2 [-]
};

CaseResult run_coupled(const CaseContext& ctx, bool full)
{
    CaseResult r;
    const auto start = std::chrono::steady_clock::now();
    Scene scene;
    SpecimenSpec spec = scene_specimen(ctx, "dense_graded.toml", &scene, full ? 0.04 : 0.03, full ? 0.56 : 0.54);
    if (full) spec.dt_safety = 0.4;   // refinement: half the time step
    SpecimenReport rep;
    const World specimen = prepare_specimen(spec, rep);
    UniaxialSpec u;
    CreepSpec cs;
    for (const LabTest& t : scene.tests) {
        if (t.kind == LabTest::Kind::uniaxial) u = t.uniaxial;
        if (t.kind == LabTest::Kind::creep) cs = t.creep;
    }
    u.record_every = 10;
    cs.record_every = 10;
    World wu = specimen;
    const UniaxialResult ur = run_uniaxial(wu, u);
    World wc = specimen;
    const CreepResult cr = run_creep(wc, cs);

    CoupledNumbers k;
    k.balls = specimen.balls.size();
    k.bonds = specimen.bond_count();
    const SpecimenGauges g = specimen_gauges(specimen);
    const double volume = g.area0 * g.height0;
    k.affine = affine_burgers_material(specimen, volume);
    k.e_v_inst = axial_modulus(affine_estimate(affine_springs(specimen), volume));

    // DEM branches: stress increment over the seating stress (a linear comparison).
    const double sigma_seat = ur.records.front().stress;
    const double eps_dot = u.strain_rate, t1 = u.target_strain / u.strain_rate;
    Branch load, unload;
    double t_turn = t1;
    for (const LabRecord& rec : ur.records) {
        if (rec.phase == 0) {
            if (rec.time > 0.0) load.t.push_back(rec.time), load.value.push_back(rec.stress - sigma_seat);
            t_turn = rec.time;
        } else {
            unload.t.push_back(rec.time);
            unload.value.push_back(rec.stress - sigma_seat);
        }
    }
    const double t1_dem = t_turn;   // the DEM turned at the first step with eps >= target
    double peak = 0.0;
    for (double s : load.value) peak = std::max(peak, s);

    // (a) Fits by least squares (GSL), each the best of nine starts: the affine times with
    // the modulus of the first records, and those times each times 0.1 and 10 (the problem
    // has local minima: a Maxwell fluid with the Kelvin unit locked, a solid with the
    // Maxwell dashpot locked).
    //  - to the whole constant-rate test, loading and unloading while the DEM stress is
    //    above the seating stress: the fit that predicts creep (asserted below);
    //  - to the loading branch alone, theory.md §9.3's recipe: reported. The loading branch
    //    does not pin the four constants down: the quick and refined specimens came out as
    //    a solid and as a fluid, whose creep predictions missed by 37 % and 65 %.
    const double secant = load.value[load.value.size() / 20] / (eps_dot * load.t[load.value.size() / 20]);
    const double s0 = secant / k.affine.e1;
    std::vector<BurgersMaterial> starts;
    for (double fm : {1.0, 0.1, 10.0})
        for (double fk : {1.0, 0.1, 10.0})
            starts.push_back({k.affine.e1 * s0, k.affine.eta1 * s0 * fm, k.affine.e2 * s0, k.affine.eta2 * s0 * fk});
    Branch whole = load;
    for (std::size_t i = 0; i < unload.t.size() && unload.value[i] > 0.0; ++i)
        whole.t.push_back(unload.t[i]), whole.value.push_back(unload.value[i]);
    k.fit = fit_burgers_constant_rate_best(whole.t, whole.value, eps_dot, starts, t1_dem, &k.first_start_chi2_ratio);
    k.fit_loading = fit_burgers_constant_rate_best(load.t, load.value, eps_dot, starts);
    const BurgersMaterial& m = k.fit.material;
    const BurgersMaterial& ml = k.fit_loading.material;

    // Predictions by CVODE on the DEM's own times.
    std::vector<double> t_all = load.t;
    t_all.insert(t_all.end(), unload.t.begin(), unload.t.end());
    auto predict_uniaxial = [&](const BurgersMaterial& mat) { return cvode_load_unload(mat, eps_dot, t1_dem, t_all); };
    const std::vector<double> s_fit = predict_uniaxial(m), s_load = predict_uniaxial(ml), s_aff = predict_uniaxial(k.affine);
    k.fit_rms = rms(std::vector<double>(s_fit.begin(), s_fit.begin() + whole.t.size()), whole.value) / peak;
    k.loading_rms = rms(std::vector<double>(s_load.begin(), s_load.begin() + load.t.size()), load.value) / peak;
    const std::vector<double> aff_load(s_aff.begin(), s_aff.begin() + load.t.size());
    k.affine_load = max_abs_diff(aff_load, load.value) / peak;
    double saa = 0.0, sad = 0.0;
    for (std::size_t i = 0; i < load.t.size(); ++i) saa += aff_load[i] * aff_load[i], sad += aff_load[i] * load.value[i];
    std::vector<double> aff_scaled;
    for (double s : aff_load) aff_scaled.push_back(s * sad / saa);
    k.affine_scaled_load = rms(aff_scaled, load.value) / peak;
    // Unloading of the loading-only fit and of the affine model up to their own zero-stress time t0.
    k.t0_fit = oracle::zero_stress_time(m, t1_dem);
    k.t0_dem = unload.t.empty() ? t1_dem : unload.t.back();
    const double t0_load = oracle::zero_stress_time(ml, t1_dem), t0_aff = oracle::zero_stress_time(k.affine, t1_dem);
    for (std::size_t i = 0; i < unload.t.size(); ++i) {
        const std::size_t j = load.t.size() + i;
        if (unload.t[i] <= t0_load) k.loading_unload = std::max(k.loading_unload, std::abs(s_load[j] - unload.value[i]) / peak);
        if (unload.t[i] <= t0_aff) k.affine_unload = std::max(k.affine_unload, std::abs(s_aff[j] - unload.value[i]) / peak);
    }
    // Creep: the DEM's stress history (ramp from its seating stress over ramp_time, then held),
    // as an increment; time from the start of the ramp.
    const double sigma_c0 = cr.records.front().target_stress, d_sigma = cs.stress - sigma_c0, tr = cs.ramp_time;
    Branch creep;
    for (const LabRecord& rec : cr.records)
        if (rec.time + tr > 0.0) creep.t.push_back(rec.time + tr), creep.value.push_back(rec.axial_strain - cr.records.front().axial_strain);
    auto predict_creep = [&](const BurgersMaterial& mat) {
        return oracle::integrate_stress_driven(
            mat, [=](double t) { return d_sigma * std::min(1.0, t / tr); }, 0.0, creep.t, {tr},
            creep_tolerances(mat, d_sigma, creep.t.back()));
    };
    const std::vector<double> e_fit = predict_creep(m), e_load = predict_creep(ml), e_aff = predict_creep(k.affine);
    const double e_end = creep.value.back();
    for (std::size_t i = 0; i < creep.t.size(); ++i)
        if (creep.t[i] >= tr) {   // the hold
            k.creep_max = std::max(k.creep_max, std::abs(e_fit[i] - creep.value[i]) / e_end);
            k.loading_creep = std::max(k.loading_creep, std::abs(e_load[i] - creep.value[i]) / e_end);
            k.affine_creep = std::max(k.affine_creep, std::abs(e_aff[i] - creep.value[i]) / e_end);
        }

    // Checks: theory.md §9.3 honest tolerances for a mixture with elastic aggregate contacts.
    r.checks.push_back({"fitted Burger's on loading and unloading: RMS residual / peak [-]", 0.0, k.fit_rms, k.fit_rms,
                        "relative to peak", 0.10, k.fit_rms <= 0.10});
    r.checks.push_back({"Burger's fitted to the loading branch alone: RMS residual / peak [-]", 0.0, k.loading_rms,
                        k.loading_rms, "relative to peak", 0.10, k.loading_rms <= 0.10});
    // Creep is a prediction from another test by a model the mixture is not (elastic contacts
    // in parallel make it partly a solid): the 50 % bound only catches a broken pipeline
    // (sign, factor 2, wrong time origin), which gives errors of order 100 %.
    r.checks.push_back({"creep predicted by the fit to loading and unloading: max error / final strain [-]", 0.0,
                        k.creep_max, k.creep_max, "relative to final strain", 0.5, k.creep_max <= 0.5});
    const double se_rel = k.fit.standard_error.e1 / m.e1;
    // §8.2/§9.3: the instantaneous modulus is bounded by the affine one of the springs it sees.
    r.checks.push_back(at_most_check("fitted E1 <= E_V,inst (1 + 3 s.e.) [Pa]", k.e_v_inst * (1.0 + 3.0 * se_rel), m.e1));
    r.checks.push_back(at_least_check("E1 / E_V,inst >= 0.2 (§8.2 calibrated band) [-]", 0.2, m.e1 / k.e_v_inst));
    k.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // Figures.
    PlotSpec p{"Coupled check: graded Burger's specimen, loading at " + fmt("%.2g", eps_dot) + "/s and unloading", "time [ms]",
               "axial stress - seating stress [kPa]", {}, 1e3, 1e-3};
    std::vector<double> dem_all = load.value;
    dem_all.insert(dem_all.end(), unload.value.begin(), unload.value.end());
    p.series.push_back({"DEM", zip(t_all, dem_all), "points pt 7 ps 0.6"});
    p.series.push_back({"continuum fitted to loading and unloading (CVODE)", zip(t_all, s_fit), "lines"});
    p.series.push_back({"continuum fitted to loading alone (CVODE)", zip(t_all, s_load), "lines dt 3"});
    p.series.push_back({"continuum, affine prediction (CVODE)", zip(t_all, s_aff), "lines dt 2"});
    p.key = "bottom left";
    plot(r, ctx, "coupled_uniaxial.png", p);
    PlotSpec q{"Coupled check: creep under " + fmt("%.0f", cs.stress * 1e-3) + " kPa (ramp " + fmt("%.0f", tr * 1e3) + " ms)",
               "time from the start of the ramp [ms]", "axial strain [1e-3]", {}, 1e3, 1e3};
    q.series.push_back({"DEM", zip(creep.t, creep.value), "points pt 7 ps 0.6"});
    q.series.push_back({"predicted by the fit to loading and unloading (CVODE)", zip(creep.t, e_fit), "lines"});
    q.series.push_back({"predicted by the fit to loading alone (CVODE)", zip(creep.t, e_load), "lines dt 3"});
    q.series.push_back({"continuum, affine prediction (CVODE)", zip(creep.t, e_aff), "lines dt 2"});
    plot(r, ctx, "coupled_creep.png", q);

    auto constants = [](const BurgersFit& f) {
        const BurgersMaterial& x = f.material;
        const BurgersMaterial& e = f.standard_error;
        return format("E1 = %.3g +- %.2g Pa, eta1 = %.3g +- %.2g Pa s, E2 = %.3g +- %.2g Pa, eta2 = %.3g +- %.2g Pa s "
                      "(tau_m %.3g ms, tau_k %.3g ms)",
                      x.e1, e.e1, x.eta1, e.eta1, x.e2, e.e2, x.eta2, e.eta2, 1e3 * x.eta1 / x.e1, 1e3 * x.eta2 / x.e2);
    };
    r.summary = format(
        "%zu balls, %zu bonds, %.0f s. Fit to loading and unloading: %s; RMS residual %.3f of peak, creep prediction %.3f "
        "of final strain, t0 %.3f ms (the DEM left the platen at %.3f ms); best of 9 starts (the affine start alone: "
        "chi^2 %.3g times the best). Fit to loading alone: %s; RMS %.3f, unloading prediction to its t0 %.3f, creep "
        "prediction %.3f. Affine: E1 = %.3g, eta1 = %.3g, E2 = %.3g, eta2 = %.3g (tau_m %.3g ms, tau_k %.3g ms), loading "
        "%.3f (one scale: RMS %.3f), unloading %.3f, creep %.3f; E_V,inst = %.3g Pa, E1/E_V,inst = %.3f, E1/E1_V = %.3f",
        k.balls, k.bonds, k.seconds, constants(k.fit).c_str(), k.fit_rms, k.creep_max, 1e3 * k.t0_fit, 1e3 * k.t0_dem,
        k.first_start_chi2_ratio, constants(k.fit_loading).c_str(), k.loading_rms, k.loading_unload, k.loading_creep,
        k.affine.e1, k.affine.eta1, k.affine.e2, k.affine.eta2, 1e3 * k.affine.eta1 / k.affine.e1,
        1e3 * k.affine.eta2 / k.affine.e2, k.affine_load, k.affine_scaled_load, k.affine_unload, k.affine_creep, k.e_v_inst,
        m.e1 / k.e_v_inst, m.e1 / k.affine.e1);
    return r;
}

}  // namespace

BurgersFit fit_burgers_constant_rate(const std::vector<double>& time, const std::vector<double>& stress,
                                     double strain_rate, const BurgersMaterial& initial, double t_turn)
{
    auto model = [&](const std::vector<double>& p, std::size_t i) {
        const BurgersMaterial m{p[0], p[1], p[2], p[3]};
        return time[i] <= t_turn ? oracle::ramp_stress(m, strain_rate, time[i])
                                 : oracle::ramp_unload_stress(m, strain_rate, t_turn, time[i]);
    };
    BurgersFit out;
    out.fit = fit_positive(model, stress, {initial.e1, initial.eta1, initial.e2, initial.eta2});
    const auto& p = out.fit.params;
    const auto& s = out.fit.standard_errors;
    out.material = {p[0], p[1], p[2], p[3]};
    out.standard_error = {s[0], s[1], s[2], s[3]};
    return out;
}

BurgersFit fit_burgers_constant_rate_best(const std::vector<double>& time, const std::vector<double>& stress,
                                          double strain_rate, const std::vector<BurgersMaterial>& starts, double t_turn,
                                          double* first_over_best)
{
    BurgersFit best;
    double first = 0.0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
        BurgersFit f = fit_burgers_constant_rate(time, stress, strain_rate, starts[i], t_turn);
        if (i == 0) first = f.fit.chi2;
        if (i == 0 || f.fit.chi2 < best.fit.chi2) best = std::move(f);
    }
    if (first_over_best) *first_over_best = best.fit.chi2 > 0.0 ? first / best.fit.chi2 : 1.0;
    return best;
}

BurgersMaterial affine_burgers_material(const World& w, double volume)
{
    const auto e = affine_burgers_estimates(w, volume);
    return {axial_modulus(e[0]), axial_modulus(e[1]), axial_modulus(e[2]), axial_modulus(e[3])};
}

std::vector<Case> continuum_cases()
{
    std::vector<Case> c;
    c.push_back({"continuum_cvode_closed_form", "Uniaxial Burger's continuum: CVODE against the closed forms",
                 "theory.md §9.1, §9.2 (C9.1)", true, run_cvode_closed_form});
    c.push_back({"continuum_voigt_algebra", "Affine (Voigt) estimate: the isotropic projections of §8.1",
                 "theory.md §8.1 (C8.1)", true, run_voigt_algebra});
    c.push_back({"continuum_voigt_trends", "Elastic bonded specimen against n = k_n/k_s: below the Voigt bound, E falls, nu rises",
                 "theory.md §8.2 (C8.2), seed Eqs. 2-4", true, [](const CaseContext& x) { return run_voigt_trends(x, false); }});
    c.push_back({"continuum_voigt_trends_full", "Voigt trends, 40 mm specimen, five ratios n",
                 "theory.md §8.2 (C8.2), seed Eqs. 2-4", false, [](const CaseContext& x) { return run_voigt_trends(x, true); }});
    c.push_back({"continuum_network_creep", "Network creep: one channel shape gives the micro creep shape; a mixed network does not",
                 "theory.md §9.3 (C9.2)", true, [](const CaseContext& x) { return run_network_creep(x, false); }});
    c.push_back({"continuum_network_creep_full", "Network creep, taller block, finer time steps",
                 "theory.md §9.3 (C9.2)", false, [](const CaseContext& x) { return run_network_creep(x, true); }});
    c.push_back({"continuum_coupled", "Graded Burger's specimen vs the homogeneous Burger's continuum (fitted and affine)",
                 "theory.md §9.3, paper/scenes/dense_graded.toml", true, [](const CaseContext& x) { return run_coupled(x, false); }});
    c.push_back({"continuum_coupled_refined", "Coupled check refined: 40 mm specimen, half the time step",
                 "theory.md §9.3, paper/scenes/dense_graded.toml", false,
                 [](const CaseContext& x) { return run_coupled(x, true); }});
    return c;
}

}  // namespace adem::verify
