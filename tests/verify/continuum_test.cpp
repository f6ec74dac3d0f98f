// tests/verify/continuum_test.cpp -- the continuum group of the verification suite
// (verification/cases/continuum/): the GSL fit recovers known Burger's constants from a
// closed-form curve, the affine Burger's extension is §8.1 applied per constant (theory.md
// §9.3), and each quick case passes and its teaching page shows a run of it.
#include "support/cli.hpp"
#include "cases/continuum/continuum_cases.hpp"
#include "cases/continuum/continuum_support.hpp"
#include "verify/page_check.hpp"

#include "specimen/bonding.hpp"
#include "specimen/lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace adem::verify {
namespace {

namespace fs = std::filesystem;

CaseContext context(const std::string& name)
{
    CaseContext c;
    c.output_dir = test::scratch_dir("continuum_" + name);   // removed when every test passed
    c.source_dir = ADEM_SOURCE_DIR;
    return c;
}

const Case& find_case(const std::string& name)
{
    static const std::vector<Case> cases = continuum_cases();
    for (const Case& c : cases)
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

void expect_passes(const std::string& name)
{
    const Case& c = find_case(name);
    const CaseResult r = c.run(context(name));
    std::printf("%s: %s\n", name.c_str(), r.summary.c_str());
    ASSERT_FALSE(r.skipped.has_value());
    ASSERT_FALSE(r.checks.empty());
    for (const Check& k : r.checks) {
        std::printf("  %-90s ref %.6g  got %.6g  err %.3g  tol %.3g  %s\n", k.quantity.c_str(), k.reference, k.computed, k.error,
                    k.tolerance, k.passed ? "ok" : "FAIL");
        EXPECT_TRUE(k.passed) << k.quantity;
    }
    for (const auto& f : r.figures) EXPECT_TRUE(fs::exists(f)) << f;
    expect_page_shows(default_source_dir() / "verification" / "pages", c.name, r);
}

}  // namespace

TEST(ContinuumFit, RecoversBurgersConstantsFromTheClosedForm)
{
    // A loading branch sigma = eps_dot Phi(t) (theory.md §9.2) of the §9.2 binder over
    // 0..t1 = 3 s (1.5 tau_m, 6 tau_k): noise-free, so the fit must return the constants
    // to the driver's tolerance; asserted 1e-6 with margin, measured ~1e-10.
    const oracle::BurgersMaterial truth{2e9, 4e9, 1e9, 0.5e9};
    const double eps_dot = 1e-5;
    std::vector<double> t, s;
    for (int i = 1; i <= 120; ++i) {
        t.push_back(3.0 * i / 120.0);
        s.push_back(oracle::ramp_stress(truth, eps_dot, t.back()));
    }
    const BurgersFit f = fit_burgers_constant_rate(t, s, eps_dot, {3.2e9, 2.4e9, 1.4e9, 0.35e9});
    std::printf("fit: E1 %.12e eta1 %.12e E2 %.12e eta2 %.12e, %zu iterations, rms %.2e Pa\n", f.material.e1,
                f.material.eta1, f.material.e2, f.material.eta2, f.fit.iterations, f.fit.rms_residual);
    EXPECT_EQ(f.fit.status, 0);
    EXPECT_NEAR(f.material.e1 / truth.e1, 1.0, 1e-6);
    EXPECT_NEAR(f.material.eta1 / truth.eta1, 1.0, 1e-6);
    EXPECT_NEAR(f.material.e2 / truth.e2, 1.0, 1e-6);
    EXPECT_NEAR(f.material.eta2 / truth.eta2, 1.0, 1e-6);
}

TEST(ContinuumFit, RecoversBurgersConstantsFromLoadingAndUnloading)
{
    // The same binder loaded to t1 = 3 s and unloaded at the same rate to its zero-stress
    // time t0 (theory.md §9.2, sigma = eps_dot [Phi(t) - 2 Phi(t - t1)]), fitted from each
    // of two starts, one of them far off (times x 10 and x 0.1): noise-free, so the best fit
    // must return the constants; asserted 1e-6 as above.
    const oracle::BurgersMaterial truth{2e9, 4e9, 1e9, 0.5e9};
    const double eps_dot = 1e-5, t1 = 3.0, t0 = oracle::zero_stress_time(truth, t1);
    std::vector<double> t, s;
    for (int i = 1; i <= 160; ++i) {
        t.push_back(t0 * i / 160.0);
        s.push_back(t.back() <= t1 ? oracle::ramp_stress(truth, eps_dot, t.back())
                                   : oracle::ramp_unload_stress(truth, eps_dot, t1, t.back()));
    }
    double first_over_best = 0.0;
    const BurgersFit f = fit_burgers_constant_rate_best(
        t, s, eps_dot, {{3e9, 30e9, 1.5e9, 0.04e9}, {3.2e9, 2.4e9, 1.4e9, 0.35e9}}, t1, &first_over_best);
    std::printf("fit: E1 %.12e eta1 %.12e E2 %.12e eta2 %.12e; chi2 of the far start / best %.3g\n", f.material.e1,
                f.material.eta1, f.material.e2, f.material.eta2, first_over_best);
    EXPECT_NEAR(f.material.e1 / truth.e1, 1.0, 1e-6);
    EXPECT_NEAR(f.material.eta1 / truth.eta1, 1.0, 1e-6);
    EXPECT_NEAR(f.material.e2 / truth.e2, 1.0, 1e-6);
    EXPECT_NEAR(f.material.eta2 / truth.eta2, 1.0, 1e-6);
    EXPECT_GE(first_over_best, 1.0);   // the best is never worse than the first start
}

TEST(ContinuumFit, StandardErrorsCoverTheTruthUnderNoise)
{
    // The same branch with 0.5 % of the peak as seeded Gaussian noise: the Jacobian standard
    // errors must cover the truth (|fit - truth| <= 4 s.e., a 6e-5 two-sided chance to fail
    // per constant for a correct s.e.) and must not be absurdly wide (s.e. < 20 % here).
    const oracle::BurgersMaterial truth{2e9, 4e9, 1e9, 0.5e9};
    const double eps_dot = 1e-5, peak = oracle::ramp_stress(truth, eps_dot, 3.0);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 5e-3 * peak);
    std::vector<double> t, s;
    for (int i = 1; i <= 200; ++i) {
        t.push_back(3.0 * i / 200.0);
        s.push_back(oracle::ramp_stress(truth, eps_dot, t.back()) + noise(rng));
    }
    const BurgersFit f = fit_burgers_constant_rate(t, s, eps_dot, {3e9, 3e9, 1.5e9, 0.4e9});
    const double fit[4] = {f.material.e1, f.material.eta1, f.material.e2, f.material.eta2};
    const double se[4] = {f.standard_error.e1, f.standard_error.eta1, f.standard_error.e2, f.standard_error.eta2};
    const double tr[4] = {truth.e1, truth.eta1, truth.e2, truth.eta2};
    for (int k = 0; k < 4; ++k) {
        std::printf("constant %d: fit %.4e truth %.4e s.e. %.2e (%.2f s.e. off)\n", k, fit[k], tr[k], se[k],
                    (fit[k] - tr[k]) / se[k]);
        EXPECT_LE(std::abs(fit[k] - tr[k]), 4.0 * se[k]);
        EXPECT_LT(se[k], 0.2 * tr[k]);
    }
    // RMS residual = the noise level (chi^2 / n -> sigma^2): within 15 % for n = 200.
    EXPECT_NEAR(f.fit.rms_residual / (5e-3 * peak), 1.0, 0.15);
}

TEST(ContinuumAffine, BurgersConstantsAreSection81PerConstant)
{
    // theory.md §9.3: E_i = f(alpha)/(3V) sum_c l_c^2 k_i A_c with f = (2 + 3 alpha)/(4 + alpha),
    // alpha = 1/n_b, for each Burger's constant; this is the isotropic projection of §8.1.
    // Equal balls on an FCC lattice, Burger's bonds to nearest neighbours. Exact algebra: 1e-12.
    World w;
    w.materials.push_back({"grain", 2650.0, 1e9, 2.5, 0.5});
    w.ball_ball_law = BallBallLaw::none;
    const double r = 1e-3, a = 2.0 * std::sqrt(2.0) * r;
    for (const Vec3& x : fcc_lattice(a, Eigen::Vector3i(2, 2, 2), Vec3::Zero())) w.balls.push_back(make_ball(x, r, 2650.0, 0));
    std::vector<std::pair<BallId, BallId>> pairs;
    for (std::size_t i = 0; i < w.balls.size(); ++i)
        for (std::size_t j = i + 1; j < w.balls.size(); ++j)
            if (std::abs((w.balls[i].position - w.balls[j].position).norm() - 2.0 * r) < 1e-9 * r) pairs.emplace_back(i, j);
    BondSpec b;
    b.law = BondSpec::Law::burgers_bond;
    b.burgers = MasticBurgers{2e9, 4e7, 1e9, 5e6};
    b.stiffness_ratio = 2.5;
    b.radius_multiplier = 0.5;
    b.tensile = {StrengthDistribution::Kind::constant, 1e12};
    b.shear = {StrengthDistribution::Kind::constant, 1e12};
    bond_pairs(w, b, pairs);
    const double volume = 1e-7;
    const auto e = affine_burgers_estimates(w, volume);
    const double alpha = 1.0 / 2.5, f = (2.0 + 3.0 * alpha) / (4.0 + alpha);
    const double area = w.burgers_bonds.front().params.area;
    const double per_area[4] = {2e9 / (2 * r), 4e7 / (2 * r), 1e9 / (2 * r), 5e6 / (2 * r)};   // §6.2 rule 4
    double sum_l2 = 0.0;
    for (auto [i, j] : pairs) sum_l2 += (w.balls[j].position - w.balls[i].position).squaredNorm();
    for (int k = 0; k < 4; ++k) {
        const double closed = f / (3.0 * volume) * sum_l2 * per_area[k] * area;
        std::printf("constant %d: projection %.12e, closed form %.12e\n", k, e[k].youngs, closed);
        EXPECT_NEAR(e[k].youngs / closed, 1.0, 1e-12);
        EXPECT_NEAR(e[k].poisson, (1.0 - alpha) / (4.0 + alpha), 1e-12);
        // Times unchanged: each tensor is the K_m tensor times the constant's ratio.
        EXPECT_NEAR(e[k].stiffness(2, 2) / e[0].stiffness(2, 2), per_area[k] / per_area[0], 1e-12);
    }
    // The K_m tensor is the affine estimate of the bonds' instantaneous springs (lab/affine.hpp).
    const AffineEstimate inst = affine_estimate(affine_springs(w), volume);
    EXPECT_NEAR(axial_modulus(e[0]) / axial_modulus(inst), 1.0, 1e-12);
    const oracle::BurgersMaterial m = affine_burgers_material(w, volume);
    EXPECT_NEAR((m.eta1 / m.e1) / (4e7 / 2e9), 1.0, 1e-12);   // tau_m of the mastic
    EXPECT_NEAR((m.eta2 / m.e2) / (5e6 / 1e9), 1.0, 1e-12);   // tau_k of the mastic
}

TEST(ContinuumCases, CvodeClosedForm) { expect_passes("continuum_cvode_closed_form"); }
TEST(ContinuumCases, VoigtAlgebra) { expect_passes("continuum_voigt_algebra"); }
TEST(ContinuumCases, NetworkCreep) { expect_passes("continuum_network_creep"); }
TEST(ContinuumCases, VoigtTrends) { expect_passes("continuum_voigt_trends"); }
TEST(ContinuumCases, Coupled) { expect_passes("continuum_coupled"); }

}  // namespace adem::verify
