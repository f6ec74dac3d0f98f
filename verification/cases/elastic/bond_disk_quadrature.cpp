// # Bond disk: A, I, J by quadrature; K_nb, K_sb, R_bar
//
// A parallel bond is a disk of radius R_bar = lambda min(R_a, R_b) (seed Eq. 5) covered
// with springs per unit area, K_nb = E_bar / (R_a + R_b) normally (seed Eq. 2) and
// K_sb = K_nb / n_bar in shear (seed Eq. 4). Integrated over the disk they give the four
// bond springs K_nb A, K_sb A, K_nb I, K_sb J with A = pi R_bar^2, I = pi R_bar^4 / 4
// (seed Eq. 8) and J = pi R_bar^4 / 2 (theory.md §2.1, check C2.1 of theory.md §10).
//
// The case integrates the disk numerically, independently of the closed forms the engine
// uses, and compares with `parallel_bond_params`, the one function that derives a bond's
// constants in the engine. Size ratio 10, with the larger ball given first, is what tests
// the min() in R_bar and the sum in K_nb.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "laws/parallel_bond.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace adem::verify {

namespace {

constexpr double pi = std::numbers::pi;

// ## Parameters
constexpr double lambdas[] = {0.1, 0.5, 1.0};   // radius multiplier lambda [-]
constexpr double size_ratios[] = {1.0, 10.0};   // R_b / R_a [-]
constexpr double radius_a = 1.0e-3;             // R_a [m]
constexpr double e_bar = 1.0e9;                 // E_bar [Pa]
constexpr double n_bar = 2.5;                   // n_bar [-]
constexpr double strength = 1e6;                // sigma_c = tau_c [Pa]; they play no part here

}  // namespace

CaseResult elastic_bond_disk(const CaseContext&)
{
    CaseResult r;
    for (const double lambda : lambdas) {
        for (const double ratio : size_ratios) {
            const double r_a = radius_a, r_b = ratio * radius_a;
            const ParallelBond::Params p = parallel_bond_params(e_bar, n_bar, lambda, r_b, r_a, strength, strength);
            const double rb = lambda * std::min(r_a, r_b);   // seed Eq. 5

            // ## The reference: the disk integrals by quadrature
            //
            // A product rule of 3 Gauss-Legendre points in r and 16 equal angles: the
            // radial rule is exact for r p(r) up to degree 5 and the angles are exact for
            // sin^2, so int dA, int y^2 dA and int r^2 dA come out exact up to round-off.
            const DiskQuadrature q = disk_quadrature(rb);
            double a = 0, iy = 0, j = 0;
            for (std::size_t i = 0; i < q.r.size(); ++i)
                for (int t = 0; t < q.n_theta; ++t) {
                    const double th = 2.0 * pi * t / q.n_theta, wt = q.w_r[i] * 2.0 * pi / q.n_theta;
                    const double y = q.r[i] * std::sin(th);
                    a += wt;
                    iy += wt * y * y;
                    j += wt * q.r[i] * q.r[i];
                }

            // ## Comparison
            //
            // 48 weighted terms summed: round-off well below 1e-12 relative, the tolerance
            // for A, I, J. R_bar, K_nb and K_sb are one or two operations each, so they must
            // agree to 1e-15.
            const std::string tag = " (lambda = " + format_number(lambda) + ", R_b/R_a = " + format_number(ratio) + ")";
            r.checks.push_back(relative_check("A = int dA [m^2]" + tag, a, p.area, 1e-12));
            r.checks.push_back(relative_check("I = int y^2 dA [m^4]" + tag, iy, p.inertia, 1e-12));
            r.checks.push_back(relative_check("J = int r^2 dA [m^4]" + tag, j, p.polar, 1e-12));
            r.checks.push_back(relative_check("R_bar = lambda min(R_a, R_b) [m]" + tag, rb, p.radius, 1e-15));
            r.checks.push_back(relative_check("K_nb = E_bar/(R_a+R_b) [Pa/m]" + tag, e_bar / (r_a + r_b), p.k_n, 1e-15));
            r.checks.push_back(relative_check("K_sb = K_nb/n_bar [Pa/m]" + tag, e_bar / (r_a + r_b) / n_bar, p.k_s, 1e-15));
        }
    }
    r.summary = "Disk moments by 3 x 16 point quadrature (exact for these polynomials) against bond_disk().";
    return r;
}

}  // namespace adem::verify
