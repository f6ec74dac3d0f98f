// # Peripheral bond stresses: rim extremes of the stress fields
//
// Treated as a short beam, the bond disk carries at the in-plane point p the compressive
// normal stress F_n / A - ((M_s x p) . n) / I and the shear traction F_s / A +
// (M_n / J) n x p (theory.md §2.3). Their extremes on the rim |p| = R_bar are seed Eqs.
// 6-7: sigma_max = -F_n / A + |M_s| R_bar / I (tension positive) and tau_max = |F_s| / A +
// |M_n| R_bar / J. This is check C2.2 of theory.md §10.
//
// The case is sharp in three ways: it evaluates the fields at the point where theory puts
// the extreme and compares with the engine's `ParallelBond::sigma_max` / `tau_max`; it
// samples the rim to show that nothing exceeds them; and it integrates the fields back over
// the disk to the loads, which pins the sign of the bending term. 50 random load sets, with
// F_n of either sign and a random normal, leave no sign convention untested.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "laws/parallel_bond.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace adem::verify {

namespace {

constexpr double pi = std::numbers::pi;

// ## Parameters
//
// A bond between balls of 1 and 2 mm with lambda = 0.5: R_bar = 0.5 mm. The loads are
// uniform in [-1, 1] N for the forces and [-1e-4, 1e-4] N m for the moments, so that both
// terms of each stress are of the same order.
constexpr double e_bar = 1.0e9, n_bar = 2.5, lambda = 0.5;   // [Pa], [-], [-]
constexpr double radius_a = 1e-3, radius_b = 2e-3;           // [m]
constexpr double strength = 1e6;                             // sigma_c = tau_c [Pa], unused here
constexpr double force_scale = 1.0;                          // [N]
constexpr double moment_scale = 1e-4;                        // [N m]
constexpr int load_sets = 50;
constexpr int rim_samples = 720;
constexpr std::uint64_t seed = 20261214;

}  // namespace

CaseResult elastic_rim_stress(const CaseContext& ctx)
{
    CaseResult r;
    const ParallelBond::Params p = parallel_bond_params(e_bar, n_bar, lambda, radius_a, radius_b, strength, strength);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst_sigma = 0, worst_tau = 0, worst_back = 0, worst_sampled = 0;
    Points sig_rim, sig_max;
    for (int trial = 0; trial < load_sets; ++trial) {
        // ## One random load set and the two fields of theory.md §2.3
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
        auto in_plane = [&](double s) { return Vec3(s * (u(rng) * e1 + u(rng) * e2)); };
        const double f_n = u(rng) * force_scale, m_n = u(rng) * moment_scale;
        const Vec3 f_s = in_plane(force_scale), m_s = in_plane(moment_scale);
        auto sigma_t = [&](const Vec3& pp) { return -(f_n / p.area - m_s.cross(pp).dot(n) / p.inertia); };
        auto tau = [&](const Vec3& pp) { return Vec3(f_s / p.area + (m_n / p.polar) * n.cross(pp)); };

        // ## The fields at their extreme points against seed Eqs. 6-7
        //
        // Tension is largest where p lies along n x M_s; the shear traction where n x p lies
        // along sign(M_n) F_s, i.e. at p = R_bar dir x n. Both sides are a few operations on
        // the same numbers: 1e-8 (the matrix's tolerance, theory.md §10) is far above their
        // round-off, about 1e-14.
        const Vec3 p_sig = m_s.norm() > 0 ? Vec3(p.radius * n.cross(m_s).normalized()) : Vec3(p.radius * e1);
        const Vec3 dir_t = (m_n >= 0 ? 1.0 : -1.0) * f_s.normalized();
        const Vec3 p_tau = p.radius * dir_t.cross(n);
        const double eq6 = ParallelBond::sigma_max(p, f_n, m_s), eq7 = ParallelBond::tau_max(p, f_s, m_n);
        worst_sigma = std::max(worst_sigma, std::abs(sigma_t(p_sig) - eq6) / std::abs(eq6));
        worst_tau = std::max(worst_tau, std::abs(tau(p_tau).norm() - eq7) / eq7);

        // ## The rim sampled at 720 angles
        //
        // No sample may exceed Eqs. 6-7 by more than round-off (1e-12 relative): an
        // extreme that theory put at the wrong point would show here as a sample above it.
        double sampled_s = -1e300, sampled_t = 0;
        for (int k = 0; k < rim_samples; ++k) {
            const double th = 2 * pi * k / double(rim_samples);
            const Vec3 pp = p.radius * (std::cos(th) * e1 + std::sin(th) * e2);
            sampled_s = std::max(sampled_s, sigma_t(pp));
            sampled_t = std::max(sampled_t, tau(pp).norm());
            if (trial == 0) sig_rim.emplace_back(th, sigma_t(pp));
            if (trial == 0) sig_max.emplace_back(th, eq6);
        }
        worst_sampled = std::max({worst_sampled, (sampled_s - eq6) / std::abs(eq6), (sampled_t - eq7) / eq7});

        // ## The fields integrated back to the loads
        //
        // int sigma_c dA = F_n, int p x (-sigma_c n) dA = M_s (on A) and int (p x tau) . n dA
        // = M_n, with the exact disk quadrature of elastic_bond_disk: tolerance 1e-8.
        const DiskQuadrature q = disk_quadrature(p.radius);
        double fn_back = 0, mn_back = 0;
        Vec3 ms_back = Vec3::Zero();
        for (std::size_t i = 0; i < q.r.size(); ++i)
            for (int t = 0; t < q.n_theta; ++t) {
                const double th = 2 * pi * t / q.n_theta, wt = q.w_r[i] * 2 * pi / q.n_theta;
                const Vec3 pp = q.r[i] * (std::cos(th) * e1 + std::sin(th) * e2);
                const double sc = -sigma_t(pp);
                fn_back += wt * sc;
                ms_back += wt * pp.cross(Vec3(-sc * n));
                mn_back += wt * pp.cross(tau(pp)).dot(n);
            }
        worst_back = std::max({worst_back, std::abs(fn_back - f_n) / std::abs(f_n), (ms_back - m_s).norm() / m_s.norm(),
                               std::abs(mn_back - m_n) / std::abs(m_n)});
    }

    // ## Comparison: the largest error of the 50 load sets
    const std::string kind = "relative, largest of 50 random load sets";
    r.checks.push_back(within("sigma_max of the field at its extreme point vs seed Eq. 6", 0.0, worst_sigma, worst_sigma,
                              kind, 1e-8));
    r.checks.push_back(within("tau_max of the field at its extreme point vs seed Eq. 7", 0.0, worst_tau, worst_tau, kind,
                              1e-8));
    r.checks.push_back(within("fields integrated back to F_n, M_s, M_n", 0.0, worst_back, worst_back, kind, 1e-8));
    r.checks.push_back(at_most_check("largest rim value sampled at 720 angles minus Eqs. 6-7 (relative)", 1e-12,
                                     worst_sampled));
    figure(ctx, r, "rim_stress.png",
           {"Tensile stress around the bond rim (one random load set)", "angle on the rim [rad]", "sigma [Pa]",
            {series("field of theory.md §2.3", sig_rim), series("sigma_max, seed Eq. 6", sig_max, "lines dt 2")},
            1.0, 1.0});
    r.summary = "50 random load sets (F_n of either sign, M_s, F_s, M_n) on a bond of R_bar = 0.5 mm.";
    return r;
}

}  // namespace adem::verify
