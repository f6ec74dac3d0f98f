// # Affine (Voigt) estimate: the isotropic projections of theory.md §8.1
//
// Under a uniform strain every interaction is stretched along its branch vector and turned by
// nothing (theory.md §8.1); the stiffness that follows, C_ijkl = V^-1 sum_c l_c^2 [K_n n n n n +
// K_s (...)], is the affine (Voigt) estimate the Voigt-trend and coupled cases bound a DEM
// specimen with. This case checks src/lab/affine.hpp against the closed forms of §8.1 on two
// fabrics built here (check C8.1 of theory.md §8.2 and §10):
//
// - FCC: the isotropic projections K = c K_n / 9, E = (c K_n / 3)(2 + 3 alpha)/(4 + alpha) and
//   nu = (1 - alpha)/(4 + alpha) hold for every fabric, with c = 3 Z phi / (2 pi R) for equal
//   spheres; the FCC fabric is cubic, not isotropic, so only the projections are compared.
// - The icosahedron's twelve vertices, a spherical 5-design: its fourth moments are those of
//   an isotropic fabric, so the whole tensor must be isotropic (C_11 = lambda + 2 mu,
//   C_12 = lambda, C_44 = mu).
//
// Why it is sharp: the algebra is exact, so any wrong factor or index (the symmetrisation over
// (ij) and (kl), the shear term's sign, engineering against tensor shear) shows as an O(1)
// error against a tolerance of 1e-5, where round-off (1e-15) is what a correct code leaves.
#include "cases/continuum/continuum_cases.hpp"

#include "cases/case_support.hpp"

#include "lab/affine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace adem::verify {

namespace {

// ## The springs and the fabrics
//
// One normal spring K_n and a ball radius R set the scale; the results are compared as
// ratios, so their values are arbitrary (a ball of 1 mm with a contact spring of a few MN/m,
// the order of the specimens' contacts). alpha = K_s/K_n runs from 0 (no shear springs)
// through 1 (nu = 0) to 2 (nu < 0).
constexpr double k_n = 3.0e6;      // normal spring of one interaction [N/m]
constexpr double radius = 1.0e-3;  // R, equal balls [m]
constexpr double icosahedron_volume = 1e-8;   // V of the icosahedron's twelve springs [m^3]

}  // namespace

CaseResult continuum_voigt_algebra(const CaseContext& ctx)
{
    CaseResult r;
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
    // (b) icosahedron: the vertices (0, +-1, +-g) and their cyclic permutations, g the golden
    // ratio, at the contact distance 2R.
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> ico;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0})
            for (const Vec3& v : {Vec3(0, s1, s2 * g), Vec3(s1, s2 * g, 0), Vec3(s2 * g, 0, s1)}) ico.push_back(v.normalized() * 2.0 * radius);

    // ## The closed-form curves of the figure, E/(c K_n) and nu against alpha
    std::vector<double> alphas, e_fcc, nu_fcc, e_closed_curve, nu_closed_curve, a_curve;
    for (int i = 0; i <= 40; ++i) {
        const double al = 2.0 * i / 40.0;
        a_curve.push_back(al);
        e_closed_curve.push_back((2.0 + 3.0 * al) / (3.0 * (4.0 + al)));
        nu_closed_curve.push_back((1.0 - al) / (4.0 + al));
    }

    // ## Comparison at five values of alpha
    //
    // Tolerance 1e-5 for every quantity, the value theory.md §8.2 states for C8.1: far above
    // the round-off of exact algebra, far below the O(1) of any wrong factor. For the
    // icosahedron the worst relative error of C_11, C_33, C_44 and C_12 is kept (C_12 = lambda
    // vanishes at alpha = 1, so it is compared only elsewhere).
    double worst = 0.0;
    for (double alpha : {0.0, 0.25, 0.5, 1.0, 2.0}) {
        std::vector<AffineSpring> s;
        for (const Vec3& l : fcc) s.push_back({l, 0.5 * k_n, 0.5 * alpha * k_n});
        const AffineEstimate e = affine_estimate(s, a * a * a / 4.0);
        const double ck = c_closed * k_n;
        const double e_closed = ck / 3.0 * (2.0 + 3.0 * alpha) / (4.0 + alpha), nu_closed = (1.0 - alpha) / (4.0 + alpha);
        r.checks.push_back(relative_check("FCC projection E, alpha = " + format("%.2f", alpha) + " [Pa]", e_closed, e.youngs, 1e-5));
        r.checks.push_back(absolute_check("FCC projection nu, alpha = " + format("%.2f", alpha) + " [-]", nu_closed, e.poisson, 1e-5, "-"));
        r.checks.push_back(relative_check("FCC bulk K = c K_n / 9, alpha = " + format("%.2f", alpha) + " [Pa]", ck / 9.0, e.bulk, 1e-5));
        alphas.push_back(alpha);
        e_fcc.push_back(e.youngs / ck);
        nu_fcc.push_back(e.poisson);
        std::vector<AffineSpring> si;
        for (const Vec3& l : ico) si.push_back({l, k_n, alpha * k_n});
        const AffineEstimate ei = affine_estimate(si, icosahedron_volume);
        const double ci = 12.0 * 4.0 * radius * radius / icosahedron_volume * k_n;
        const double lam = ci * (1.0 - alpha) / 15.0, mu = ci * (2.0 + 3.0 * alpha) / 30.0;
        worst = std::max({worst, std::abs(ei.stiffness(0, 0) / (lam + 2.0 * mu) - 1.0), std::abs(ei.stiffness(3, 3) / mu - 1.0),
                          std::abs(ei.stiffness(2, 2) / (lam + 2.0 * mu) - 1.0)});
        if (alpha != 1.0) worst = std::max(worst, std::abs(ei.stiffness(0, 1) / lam - 1.0));
    }
    r.checks.push_back(within("icosahedron (5-design): C_11 = lambda + 2 mu, C_12 = lambda, C_44 = mu, max rel. error [-]", 0.0,
                              worst, worst, "relative", 1e-5));
    r.summary = format("isotropic projections equal theory.md §8.1 for the FCC fabric; icosahedron tensor isotropic to %.1e", worst);

    // ## The figure: the closed forms as lines, the FCC fabric's projections as points on them
    PlotSpec p{"C8.1 affine estimate: E / (c K_n) and nu against alpha = K_s/K_n", "alpha = K_s / K_n [-]", "[-]", {}, 1.0, 1.0};
    p.series.push_back(series("E/(c K_n) = (2 + 3 alpha)/(3 (4 + alpha))", zip(a_curve, e_closed_curve), "lines"));
    p.series.push_back(series("nu = (1 - alpha)/(4 + alpha)", zip(a_curve, nu_closed_curve), "lines"));
    p.series.push_back(series("FCC fabric, projected E", zip(alphas, e_fcc), "points pt 7 ps 1.5"));
    p.series.push_back(series("FCC fabric, projected nu", zip(alphas, nu_fcc), "points pt 5 ps 1.5"));
    figure(ctx, r, "voigt_algebra.png", p);
    return r;
}

}  // namespace adem::verify
