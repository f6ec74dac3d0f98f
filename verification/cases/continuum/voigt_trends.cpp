// # Elastic bonded specimen against n = k_n/k_s: below the Voigt bound, E falls, nu rises
//
// The affine field of theory.md §8.1 satisfies the boundary strain, so it is kinematically
// admissible: a linear elastic assembly (nothing slides, nothing breaks, small strain),
// relaxed to equilibrium, stores no more energy than the affine one, and its axial modulus
// obeys E_DEM <= E_V = 1/S_33 of the affine tensor of its own fabric (theory.md §8.2, the
// Voigt bound). The affine E rises and the affine nu falls with alpha = k_s/k_n = 1/n (§8.1);
// the relaxed specimen follows the same trends, at a fraction E_DEM/E_V of the bound that
// depends on the packing. This case checks both on a graded specimen with elastic parallel
// bonds (seed Eqs. 2-4), check C8.2 of theory.md §8.2 and §10; E and nu are the slopes of
// theory.md §11.3, and the test's quasi-static ratio that of §11.4.
//
// Why it is sharp: the bound holds for any fabric, so a wrong affine tensor, a stiffness ratio
// not applied to every spring, or a test not quasi-static (inertia adds apparent stiffness)
// breaks it; and the two trends together catch a k_s that is k_n * n instead of k_n / n.
//
// The --full case (voigt_trends_full.cpp) runs the same program on a larger specimen with more
// ratios.
#include "cases/continuum/continuum_cases.hpp"

#include "cases/case_support.hpp"
#include "cases/continuum/continuum_support.hpp"

#include "lab/gauges.hpp"
#include "lab/lab_tests.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>

namespace adem::verify {

namespace {

// ## The specimen and the test
//
// paper/scenes/dense_graded_elastic.toml as read (grading, aggregate contacts, parallel bonds,
// seed), packed in a smaller mould as the studies' --quick versions are (paper/studies/*.toml:
// 30 mm and solid fraction 0.54), so that it takes about a second. Its own uniaxial test
// (0.2/s to 0.5 %) is not the test here: the bound needs a linear elastic assembly, so the case
// loads at 0.1/s to 2e-4 strain, slowly enough for many wave transits over the 2 ms of loading
// (as tests/lab LabVoigt does), and small enough that no bond breaks and the geometry hardly
// changes. E and nu are fitted over the records up to 60 % of the peak (theory.md §11.3).
const VoigtTrendsSize quick{.mould = 0.03, .solid_fraction = 0.54, .ratios = {1.0, 2.5, 10.0}};
constexpr double test_strain_rate = 0.1;     // eps_dot [1/s]
constexpr double test_target_strain = 2.0e-4;   // [-]
constexpr int test_record_every = 5;          // steps between records [-]
constexpr double test_fit_fraction = 0.6;     // [-]
constexpr double no_slip_friction = 1e9;      // contact friction, so that nothing slides [-]

// The specimen with every shear spring set to k_n / n: contacts, wall contacts and bonds.
// The materials' ratio changes with them, since prepare() estimates the time step from it.
World with_stiffness_ratio(const World& base, double n)
{
    World w = base;
    for (auto& c : w.contacts) c.params.k_s = c.params.k_n / n;
    for (auto& c : w.wall_contacts) c.params.k_s = c.params.k_n / n;
    for (auto& b : w.bonds) b.params.k_s = b.params.k_n / n;
    for (Material& m : w.materials) m.stiffness_ratio = n;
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
    return {c1, std::sqrt(cov11)};
}

}  // namespace

CaseResult continuum_voigt_trends(const CaseContext& ctx) { return voigt_trends_at(ctx, quick); }

CaseResult voigt_trends_at(const CaseContext& ctx, const VoigtTrendsSize& size)
{
    CaseResult r;
    // ## One specimen, prepared once, for every ratio n
    //
    // The same packing for all n isolates the effect of the ratio: what changes from one n to
    // the next is the springs, not the fabric.
    SpecimenSpec spec = scene_specimen(ctx, "dense_graded_elastic.toml", nullptr, size.mould, size.solid_fraction);
    SpecimenReport rep;
    const World base = prepare_specimen(spec, rep);
    const std::vector<double>& ns = size.ratios;
    std::vector<double> e, nu, ratio, e_v, nu_v;
    for (double n : ns) {
        // ## The DEM test and the affine bound at one n
        //
        // Friction so high that nothing slides and no damping: §8.2's premise of a linear
        // elastic assembly. E_V is the axial modulus of the affine tensor of this specimen's
        // fabric (bonds and touching contacts, lab/affine.hpp) over the volume between the
        // platens; E's standard error comes from the scatter of the records about the line.
        World w = with_stiffness_ratio(base, n);
        for (auto& c : w.contacts) c.params.mu = no_slip_friction;
        for (auto& c : w.wall_contacts) c.params.mu = no_slip_friction;
        w.settings.local_damping = 0.0;
        const SpecimenGauges g = specimen_gauges(w);
        const AffineEstimate a = affine_estimate(affine_springs(w), g.area0 * g.height0);
        UniaxialSpec u;
        u.strain_rate = test_strain_rate;
        u.target_strain = test_target_strain;
        u.record_every = test_record_every;
        u.fit_fraction = test_fit_fraction;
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
        nu.push_back(fitted_slope(ea, er));
        e_v.push_back(axial_modulus(a));
        nu_v.push_back(a.poisson);
        ratio.push_back(fe.slope / e_v.back());
        const std::string tag = "n = " + format("%.1f", n);
        // The bound, with three standard errors of the fitted slope as its only slack: the
        // fit's own uncertainty, not a tolerance on the physics.
        r.checks.push_back(at_most_check("E_DEM, " + tag + ", <= E_V (1 + 3 s.e./E) [Pa]", e_v.back() * (1.0 + 3.0 * ss / fe.slope),
                                         fe.slope));
        // The calibrated band 0.2 - 1 of §8.2 for E_DEM / E_V (never equality): below 0.2 the
        // specimen is not the bonded assembly the bound speaks of (a loose ball, a broken path).
        r.checks.push_back(at_least_check("E_DEM / E_V, " + tag + ", >= 0.2 [-]", 0.2, ratio.back()));
        // Quasi-static (theory.md §11.4): the kinetic energy at most 5 % of the work, so that
        // inertia stays out of the comparison with a static bound.
        r.checks.push_back(at_most_check("E_kin / W, " + tag + " [-]", 0.05, res.max_kinetic_to_work));
    }

    // ## The trends from each n to the next
    //
    // E increases with alpha = 1/n and nu decreases with it (§8.1), so from each n to the next
    // E must drop and nu rise: a sign check, tolerance 0.
    for (std::size_t i = 0; i + 1 < ns.size(); ++i) {
        const std::string tag = format("n = %.1f", ns[i]) + " -> " + format("%.1f", ns[i + 1]);
        r.checks.push_back(at_least_check("E falls with n, E(" + tag + ") drop [Pa]", 0.0, e[i] - e[i + 1]));
        r.checks.push_back(at_least_check("nu rises with n, nu(" + tag + ") rise [-]", 0.0, nu[i + 1] - nu[i]));
    }
    std::string s = format("%zu balls, %zu bonds: ", base.balls.size(), base.bond_count());
    for (std::size_t i = 0; i < ns.size(); ++i) s += format("n=%.1f E/E_V=%.3f nu=%.3f; ", ns[i], ratio[i], nu[i]);
    r.summary = s;

    // ## The figure: E/E_V under the bound 1, and nu against the isotropic affine nu
    std::vector<double> nc, ev_curve, nuv_curve;
    for (int i = 0; i <= 60; ++i) {
        const double n = std::pow(10.0, i / 60.0 * 1.2);   // 1 .. 16
        const double al = 1.0 / n;
        nc.push_back(n);
        nuv_curve.push_back((1.0 - al) / (4.0 + al));
        ev_curve.push_back(1.0);
    }
    PlotSpec p{"C8.2 elastic bonded specimen: E / E_V and nu against n = k_n / k_s", "n = k_n / k_s [-]", "[-]", {}, 1.0, 1.0};
    p.series.push_back(series("E_V / E_V = 1 (affine bound)", zip(nc, ev_curve), "lines dt 2"));
    p.series.push_back(series("nu, isotropic affine (1 - alpha)/(4 + alpha)", zip(nc, nuv_curve), "lines"));
    p.series.push_back(series("nu, affine projection of this fabric", zip(ns, nu_v), "points pt 4 ps 1.5"));
    p.series.push_back(series("DEM E / E_V", zip(ns, ratio), "linespoints pt 7 ps 1.5"));
    p.series.push_back(series("DEM nu", zip(ns, nu), "linespoints pt 5 ps 1.5"));
    figure(ctx, r, "voigt_trends.png", p);
    return r;
}

}  // namespace adem::verify
