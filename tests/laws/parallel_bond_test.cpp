// Parallel bond as a pure update (theory.md §2-3; seed Eqs. 2, 4-8):
// C2.1 constants and disk quadrature, C2.2 rim stresses, C3.1-C3.5, C3.3b, C3.7
// two-ball cases, C3.6 breakage, extremes (§10), check().
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"
#include "support/law_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

namespace adem {
namespace {

using test::rel;
using std::numbers::pi;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double e_bar = 2.0e9;         // bond modulus [Pa]
constexpr double unbreakable = 1.0e30;  // strength no test load reaches [Pa]
constexpr double dt = 1.0e-6;           // [s]

struct Config {
    double r_a, r_b, lambda, n_bar, gap;
    std::string name() const
    {
        return "r_b/r_a " + std::to_string(r_b / r_a) + " lambda " + std::to_string(lambda) + " n_bar "
             + std::to_string(n_bar) + " gap " + std::to_string(gap);
    }
};

// theory.md §3 extremes: size ratio 1 and 10 both ways, lambda 0.1-1, n_bar 1-100, g = 0 and g > 0.
std::vector<Config> configs()
{
    std::vector<Config> out;
    const double r = 1.0e-3;
    for (double ratio : {1.0, 10.0, 0.1})
        for (double lambda : {0.1, 0.5, 1.0})
            for (double n_bar : {1.0, 2.5, 100.0})
                for (double gap_frac : {0.0, 0.05})
                    out.push_back({r, ratio * r, lambda, n_bar, gap_frac * std::min(r, ratio * r)});
    return out;
}

ParallelBond::Params bond(const Config& c, double sigma_c = unbreakable, double tau_c = unbreakable)
{
    return parallel_bond_params(e_bar, c.n_bar, c.lambda, c.r_a, c.r_b, sigma_c, tau_c);
}

// Closed-form constants of theory.md §2.1, computed here independently.
struct Closed {
    double k_nb, k_sb, r_bar, area, inertia, polar;
};
Closed closed(const Config& c)
{
    const double k_nb = e_bar / (c.r_a + c.r_b);                 // seed Eq. 2
    const double r_bar = c.lambda * std::min(c.r_a, c.r_b);      // seed Eq. 5
    return {k_nb, k_nb / c.n_bar, r_bar, pi * r_bar * r_bar, pi * std::pow(r_bar, 4) / 4.0,
            pi * std::pow(r_bar, 4) / 2.0};
}

test::TwoBalls two_balls(const Config& c)
{
    const Vec3 n = Vec3(1.0, 2.0, -0.5).normalized();
    const Vec3 t = n.cross(Vec3::UnitZ()).normalized();
    return {c.r_a, c.r_b, c.gap, n, t};
}

std::vector<test::Step<ParallelBond>> run(const ParallelBond::Params& p, const test::TwoBalls& balls,
                                          const test::TwoBallIncrements& inc, int steps)
{
    return test::drive<ParallelBond>(
        p, {}, balls.r_a, balls.r_b, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, steps, dt);
}

// ---------------------------------------------------------------- C2.1

TEST(BondStiffness, ConstantsOfEqs2To8)
{
    for (const Config& c : configs()) {
        const ParallelBond::Params p = bond(c, 3e6, 4e6);
        const Closed x = closed(c);
        // a handful of operations each: round-off 1e-15
        EXPECT_LT(rel(p.k_n, x.k_nb, x.k_nb), 1e-14) << c.name();
        EXPECT_LT(rel(p.k_s, x.k_sb, x.k_sb), 1e-14) << c.name();
        EXPECT_LT(rel(p.radius, x.r_bar, x.r_bar), 1e-14) << c.name();
        EXPECT_EQ(p.sigma_c, 3e6);
        EXPECT_EQ(p.tau_c, 4e6);
        const PairStiffness k = ParallelBond::stiffness(p);   // seed Eq. 5 and its moment analogues
        EXPECT_LT(rel(k.normal, x.k_nb * x.area, k.normal), 1e-14);
        EXPECT_LT(rel(k.shear, x.k_sb * x.area, k.shear), 1e-14);
        EXPECT_LT(rel(k.bending, x.k_nb * x.inertia, k.bending), 1e-14);
        EXPECT_LT(rel(k.twisting, x.k_sb * x.polar, k.twisting), 1e-14);
    }
}

TEST(BondStiffness, DiskQuadratureGivesAreaAndMoments)
{
    const Config c{1e-3, 3e-3, 0.7, 2.5, 0.0};
    const ParallelBond::Params p = bond(c);
    const Vec3 n = Vec3(0.2, -0.4, 1.0).normalized();
    Vec3 e1, e2;
    test::plane_basis(n, e1, e2);
    // Gauss-Legendre in r is exact for r^5, the trapezoid in angle for cos^2: C2.1 to 1e-12.
    const double area = test::disk_integral(p.radius, n, [](const Vec3&) { return 1.0; });
    const double inertia = test::disk_integral(p.radius, n, [&](const Vec3& q) { return std::pow(q.dot(e1), 2); });
    const double polar = test::disk_integral(p.radius, n, [](const Vec3& q) { return q.squaredNorm(); });
    EXPECT_LT(rel(area, p.area, p.area), 1e-12);
    EXPECT_LT(rel(inertia, p.inertia, p.inertia), 1e-12);
    EXPECT_LT(rel(polar, p.polar, p.polar), 1e-12);
    // The moment stiffnesses are the per-area springs integrated over the disk (theory.md §2.1):
    // a rotation theta_s tilts the normal springs, u_n(q) = (theta_s x q) . n;
    // a twist theta_n n shears them, u_s(q) = theta_n n x q.
    const Vec3 theta_s = 1e-3 * e1 - 2e-3 * e2;
    const Vec3 bending = test::disk_integral_vec(p.radius, n, [&](const Vec3& q) {
        return Vec3(q.cross(-p.k_n * theta_s.cross(q).dot(n) * n));
    });
    const double theta_n = 3e-3;
    const Vec3 twisting = test::disk_integral_vec(p.radius, n, [&](const Vec3& q) {
        return Vec3(q.cross(-p.k_s * theta_n * n.cross(q)));
    });
    const PairStiffness k = ParallelBond::stiffness(p);
    EXPECT_LT(rel(bending, -k.bending * theta_s, k.bending * theta_s.norm()), 1e-12);
    EXPECT_LT(rel(twisting, -k.twisting * theta_n * n, k.twisting * theta_n), 1e-12);
}

// ---------------------------------------------------------------- C2.2

TEST(BondStress, RimMaximaEqualEqs6And7AndFieldsIntegrateBack)
{
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Config c{1e-3, 1e-2, 0.5, 2.5, 0.0};
    const ParallelBond::Params p = bond(c);
    constexpr int rim_points = 1 << 14;
    for (int trial = 0; trial < 40; ++trial) {
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        const double scale_f = p.k_n * p.area * 1e-6;   // loads of order a micrometre of stretch
        ParallelBond::State s;
        s.normal = n;
        s.force_n = scale_f * u(rng);                    // random sign: tension or compression
        s.force_s = scale_f * Vec3(u(rng), u(rng), u(rng));
        s.force_s -= s.force_s.dot(n) * n;
        s.moment_n = scale_f * p.radius * u(rng);
        s.moment_s = scale_f * p.radius * Vec3(u(rng), u(rng), u(rng));
        s.moment_s -= s.moment_s.dot(n) * n;
        // theory.md §2.3: compressive normal stress and shear traction on A at q from the centre.
        auto compression = [&](const Vec3& q) { return s.force_n / p.area - s.moment_s.cross(q).dot(n) / p.inertia; };
        auto traction = [&](const Vec3& q) { return Vec3(s.force_s / p.area + (s.moment_n / p.polar) * n.cross(q)); };
        Vec3 e1, e2;
        test::plane_basis(n, e1, e2);
        double sigma_rim = -inf, tau_rim = 0.0;
        const double phase = u(rng);
        for (int j = 0; j < rim_points; ++j) {
            const double a = 2.0 * pi * (j + phase) / rim_points;
            const Vec3 q = p.radius * (std::cos(a) * e1 + std::sin(a) * e2);
            sigma_rim = std::max(sigma_rim, -compression(q));
            tau_rim = std::max(tau_rim, traction(q).norm());
        }
        // Update with no motion reports the rim stresses of the stored loads.
        const ContactGeometry g{.normal = n};
        const ParallelBond::Result r = ParallelBond::update(p, s, g, dt);
        const double sigma_eq6 = -s.force_n / p.area + s.moment_s.norm() * p.radius / p.inertia;   // seed Eq. 6
        const double tau_eq7 = s.force_s.norm() / p.area + std::abs(s.moment_n) * p.radius / p.polar;   // seed Eq. 7
        EXPECT_LT(rel(r.sigma_max, sigma_eq6, std::abs(sigma_eq6)), 1e-13);
        EXPECT_LT(rel(r.tau_max, tau_eq7, tau_eq7), 1e-13);
        // Sampling misses the peak by at most amplitude (1 - cos(pi / rim_points)) <= amp (pi/M)^2 / 2.
        const double miss = 0.5 * std::pow(pi / rim_points, 2);
        const double amp_sigma = s.moment_s.norm() * p.radius / p.inertia;
        EXPECT_LE(sigma_rim, sigma_eq6 + 1e-13 * amp_sigma);
        EXPECT_GE(sigma_rim, sigma_eq6 - miss * amp_sigma - 1e-13 * amp_sigma);
        EXPECT_LE(tau_rim, tau_eq7 * (1.0 + 1e-13));
        EXPECT_GE(tau_rim, tau_eq7 * (1.0 - miss - 1e-13));
        // The fields integrate back to the loads (exact quadrature: degree 2 in q).
        const double f_n = test::disk_integral(p.radius, n, compression);
        const Vec3 m_s = test::disk_integral_vec(p.radius, n, [&](const Vec3& q) {
            return Vec3(q.cross(-compression(q) * n));   // -sigma n on A at q
        });
        const Vec3 f_s = test::disk_integral_vec(p.radius, n, traction);
        const double m_n = test::disk_integral_vec(p.radius, n, [&](const Vec3& q) {
                               return Vec3(q.cross(traction(q)));
                           }).dot(n);
        EXPECT_LT(rel(f_n, s.force_n, scale_f), 1e-12);
        EXPECT_LT(rel(m_s, s.moment_s, scale_f * p.radius), 1e-12);
        EXPECT_LT(rel(f_s, s.force_s, scale_f), 1e-12);
        EXPECT_LT(rel(m_n, s.moment_n, scale_f * p.radius), 1e-12);
    }
}

// ---------------------------------------------------------------- C3.1-C3.5, C3.3b, C3.7

// Round-off of N = 40 summed increments is ~ N eps = 1e-14; theory.md §3 allows 1e-9.
constexpr double two_ball_tol = 1e-9;
constexpr int n_steps = 40;

TEST(BondTwoBalls, StretchC31)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        const double delta = 0.2 * std::min(c.r_a, c.r_b);   // any amplitude: the normal never turns
        test::TwoBallIncrements inc;
        inc.stretch = delta / n_steps;
        const auto steps = run(bond(c), balls, inc, n_steps);
        ASSERT_EQ(steps.size(), std::size_t(n_steps));
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double d_k = k * inc.stretch;
            const double f = x.k_nb * x.area * d_k;   // theory.md §3 (a): F_n = -K_nb A delta
            EXPECT_LT(rel(r.state.force_n, -f, f), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.force_on_a, f * balls.normal, f), two_ball_tol) << c.name();   // pulled towards B
            EXPECT_LT(r.couple_on_a.norm(), two_ball_tol * f * x.r_bar);
            EXPECT_LT(rel(r.sigma_max, x.k_nb * d_k, x.k_nb * d_k), two_ball_tol) << c.name();
            EXPECT_LT(r.tau_max, two_ball_tol * x.k_nb * d_k);
        }
    }
}

TEST(BondTwoBalls, ShearByCoRotationC32)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        const double d = balls.distance();
        test::TwoBallIncrements inc;
        inc.co_rotation = 0.5 / n_steps;   // 0.5 rad: any amplitude, fixed centres
        const auto steps = run(bond(c), balls, inc, n_steps);
        const Vec3 dir = balls.tangent.cross(balls.normal);
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double phi = k * inc.co_rotation;
            const double f = x.k_sb * x.area * d * phi;   // theory.md §3 (b)
            EXPECT_LT(rel(r.state.force_s, -f * dir, f), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.force_on_a, -f * dir, f), two_ball_tol) << c.name();
            EXPECT_LT(r.couple_on_a.norm(), two_ball_tol * f * x.r_bar) << c.name();
            EXPECT_LT(rel(r.tau_max, x.k_sb * d * phi, x.k_sb * d * phi), two_ball_tol) << c.name();
            EXPECT_LT(std::abs(r.sigma_max), two_ball_tol * x.k_sb * d * phi) << c.name();
        }
    }
}

TEST(BondTwoBalls, BendingByCounterRotationC33)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        test::TwoBallIncrements inc;
        inc.bending = 0.3 / n_steps;
        const auto steps = run(bond(c), balls, inc, n_steps);
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double theta = k * inc.bending;
            const double m = x.k_nb * x.inertia * theta;   // theory.md §3 (c)
            EXPECT_LT(rel(r.state.moment_s, -m * balls.tangent, m), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.couple_on_a, -m * balls.tangent, m), two_ball_tol) << c.name();
            // no shear: F_s is round-off of rho_a omega_a + rho_b omega_b = 0
            EXPECT_LT(r.state.force_s.norm(), two_ball_tol * x.k_sb * x.area * c.r_a * theta) << c.name();
            EXPECT_LT(rel(r.sigma_max, x.k_nb * x.r_bar * theta, x.k_nb * x.r_bar * theta), two_ball_tol);
        }
    }
}

TEST(BondTwoBalls, RotatingAAloneBendsAndShearsC33b)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        const double rho_a = c.r_a + 0.5 * c.gap;
        test::TwoBallIncrements inc;
        inc.a_rotation = 0.3 / n_steps;
        const auto steps = run(bond(c), balls, inc, n_steps);
        const Vec3 dir = balls.tangent.cross(balls.normal);
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double theta = k * inc.a_rotation;
            const double m = x.k_nb * x.inertia * theta;
            const double f = x.k_sb * x.area * rho_a * theta;   // theory.md §3 notes, C3.3b
            EXPECT_LT(rel(r.state.moment_s, -m * balls.tangent, m), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.state.force_s, -f * dir, f), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.tau_max, x.k_sb * rho_a * theta, x.k_sb * rho_a * theta), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.sigma_max, x.k_nb * x.r_bar * theta, x.k_nb * x.r_bar * theta), two_ball_tol);
        }
    }
}

TEST(BondTwoBalls, TwistC34)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        test::TwoBallIncrements inc;
        inc.twist = 0.8 / n_steps;
        const auto steps = run(bond(c), balls, inc, n_steps);
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double phi = k * inc.twist;
            const double m = x.k_sb * x.polar * phi;   // theory.md §3 (d)
            EXPECT_LT(rel(r.state.moment_n, -m, m), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.couple_on_a, -m * balls.normal, m), two_ball_tol) << c.name();
            EXPECT_LT(r.force_on_a.norm(), two_ball_tol * m / x.r_bar) << c.name();
            EXPECT_LT(rel(r.tau_max, x.k_sb * x.r_bar * phi, x.k_sb * x.r_bar * phi), two_ball_tol) << c.name();
        }
    }
}

TEST(BondTwoBalls, StretchPlusBendingC35)
{
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        test::TwoBallIncrements inc;
        inc.stretch = 0.1 * std::min(c.r_a, c.r_b) / n_steps;
        inc.bending = 0.2 / n_steps;
        const auto steps = run(bond(c), balls, inc, n_steps);
        for (int k = 1; k <= n_steps; ++k) {
            const ParallelBond::Result& r = steps[k - 1].result;
            const double delta = k * inc.stretch, theta = k * inc.bending;
            const double f = x.k_nb * x.area * delta, m = x.k_nb * x.inertia * theta;   // theory.md §3 (e)
            const double sigma = x.k_nb * (delta + x.r_bar * theta);
            EXPECT_LT(rel(r.state.force_n, -f, f), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.state.moment_s, -m * balls.tangent, m), two_ball_tol) << c.name();
            EXPECT_LT(rel(r.sigma_max, sigma, sigma), two_ball_tol) << c.name();
        }
    }
}

TEST(BondTwoBalls, CompressionWithContactInParallelC37)
{
    const double e_c = 5e8;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        const LinearContact::Params cp =
            linear_contact_params(ball_springs(c.r_a, e_c, 2.5, 0.5), ball_springs(c.r_b, e_c, 2.5, 0.5));
        const double k_n = 4.0 * e_c * c.r_a * c.r_b / (c.r_a + c.r_b);   // theory.md §1.1
        test::TwoBallIncrements inc;
        inc.stretch = -0.1 * std::min(c.r_a, c.r_b) / n_steps;   // approach
        const test::Motion motion = [&](int k) { return test::two_ball_step(balls, inc, k, dt); };
        const auto b = test::drive<ParallelBond>(bond(c), {}, c.r_a, c.r_b, motion, n_steps, dt);
        const auto l = test::drive<LinearContact>(cp, {}, c.r_a, c.r_b, motion, n_steps, dt);
        for (int k = 1; k <= n_steps; ++k) {
            const double delta = -k * inc.stretch;
            // theory.md §3 (f): (K_n + K_nb A) delta at g = 0; with g > 0 the contact joins at delta = g
            const double f = x.k_nb * x.area * delta + k_n * std::max(delta - c.gap, 0.0);
            const Vec3 total = b[k - 1].result.force_on_a + l[k - 1].result.force_on_a;
            // overlap from positions: cancellation eps d / delta ~ 1e-13
            EXPECT_LT(rel(total, -f * balls.normal, f), two_ball_tol) << c.name() << " step " << k;
        }
    }
}

// ---------------------------------------------------------------- C3.6

// Break of a load ramp X_k = k dX against the closed-form threshold X*: the flagged
// step k* must satisfy (k* - 1) dX < X* <= k* dX, the load of step k* - 1 must be
// within one load increment below the closed-form load L*.
struct BreakCheck {
    int flagged = 0;           // step k* (1-based), 0: never
    BreakMode mode = BreakMode::none;
};
BreakCheck first_break(const std::vector<test::Step<ParallelBond>>& steps)
{
    for (std::size_t k = 0; k < steps.size(); ++k)
        if (steps[k].result.broken) return {int(k + 1), steps[k].result.mode};
    return {};
}

constexpr double break_fraction = 40.37;   // X* / dX, off the step grid
constexpr int break_steps = 60;

void expect_broken_state_cleared(const ParallelBond::Result& r)
{
    EXPECT_EQ(r.force_on_a, Vec3::Zero());   // theory.md §2.3: loads vanish in the breaking step
    EXPECT_EQ(r.couple_on_a, Vec3::Zero());
    EXPECT_EQ(r.state.force_n, 0.0);
    EXPECT_EQ(r.state.normal, Vec3::Zero());
}

TEST(BondBreakage, StretchBreaksAtTensileStrengthC36)
{
    const double sigma_c = 1.3e6;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const double delta_star = sigma_c / x.k_nb;    // theory.md §3 (a)
        const double f_star = sigma_c * x.area;
        test::TwoBallIncrements inc;
        inc.stretch = delta_star / break_fraction;
        const auto steps = run(bond(c, sigma_c), two_balls(c), inc, break_steps);
        const BreakCheck b = first_break(steps);
        ASSERT_GT(b.flagged, 1) << c.name();
        EXPECT_LT((b.flagged - 1) * inc.stretch, delta_star) << c.name();
        EXPECT_GE(b.flagged * inc.stretch, delta_star) << c.name();
        const double f_before = -steps[b.flagged - 2].result.state.force_n;
        EXPECT_LT(f_before, f_star);
        EXPECT_GT(f_before, f_star - x.k_nb * x.area * inc.stretch);
        EXPECT_EQ(b.mode, BreakMode::tension);
        EXPECT_GE(steps.back().result.sigma_max, sigma_c);
        expect_broken_state_cleared(steps.back().result);
    }
}

TEST(BondBreakage, ShearBreaksAtShearStrengthC36)
{
    const double tau_c = 2.1e6;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const test::TwoBalls balls = two_balls(c);
        const double phi_star = tau_c / (x.k_sb * balls.distance());   // theory.md §3 (b)
        const double s_star = tau_c * x.area;
        test::TwoBallIncrements inc;
        inc.co_rotation = phi_star / break_fraction;
        const auto steps = run(bond(c, unbreakable, tau_c), balls, inc, break_steps);
        const BreakCheck b = first_break(steps);
        ASSERT_GT(b.flagged, 1) << c.name();
        EXPECT_LT((b.flagged - 1) * inc.co_rotation, phi_star);
        EXPECT_GE(b.flagged * inc.co_rotation, phi_star);
        const double s_before = steps[b.flagged - 2].result.state.force_s.norm();
        EXPECT_LT(s_before, s_star);
        EXPECT_GT(s_before, s_star - x.k_sb * x.area * balls.distance() * inc.co_rotation);
        EXPECT_EQ(b.mode, BreakMode::shear);
        expect_broken_state_cleared(steps.back().result);
    }
}

TEST(BondBreakage, BendingBreaksAtTensileStrengthC36)
{
    const double sigma_c = 1.3e6;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const double theta_star = sigma_c / (x.k_nb * x.r_bar);           // theory.md §3 (c)
        const double m_star = sigma_c * pi * std::pow(x.r_bar, 3) / 4.0;
        test::TwoBallIncrements inc;
        inc.bending = theta_star / break_fraction;
        const auto steps = run(bond(c, sigma_c), two_balls(c), inc, break_steps);
        const BreakCheck b = first_break(steps);
        ASSERT_GT(b.flagged, 1) << c.name();
        EXPECT_LT((b.flagged - 1) * inc.bending, theta_star);
        EXPECT_GE(b.flagged * inc.bending, theta_star);
        const double m_before = steps[b.flagged - 2].result.state.moment_s.norm();
        EXPECT_LT(m_before, m_star);
        EXPECT_GT(m_before, m_star - x.k_nb * x.inertia * inc.bending);
        EXPECT_EQ(b.mode, BreakMode::tension);
        expect_broken_state_cleared(steps.back().result);
    }
}

TEST(BondBreakage, TwistBreaksAtShearStrengthC36)
{
    const double tau_c = 2.1e6;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        const double phi_star = tau_c / (x.k_sb * x.r_bar);               // theory.md §3 (d)
        const double t_star = tau_c * pi * std::pow(x.r_bar, 3) / 2.0;
        test::TwoBallIncrements inc;
        inc.twist = phi_star / break_fraction;
        const auto steps = run(bond(c, unbreakable, tau_c), two_balls(c), inc, break_steps);
        const BreakCheck b = first_break(steps);
        ASSERT_GT(b.flagged, 1) << c.name();
        EXPECT_LT((b.flagged - 1) * inc.twist, phi_star);
        EXPECT_GE(b.flagged * inc.twist, phi_star);
        const double t_before = std::abs(steps[b.flagged - 2].result.state.moment_n);
        EXPECT_LT(t_before, t_star);
        EXPECT_GT(t_before, t_star - x.k_sb * x.polar * inc.twist);
        EXPECT_EQ(b.mode, BreakMode::shear);
        expect_broken_state_cleared(steps.back().result);
    }
}

TEST(BondBreakage, StretchPlusBendingBreaksOnTheInteractionLineC36)
{
    const double sigma_c = 1.3e6;
    for (const Config& c : configs()) {
        const Closed x = closed(c);
        // Proportional loading: sigma_max = K_nb (delta + R_bar theta), half from each part.
        const double per_step = sigma_c / break_fraction / x.k_nb;   // delta + R_bar theta per step
        test::TwoBallIncrements inc;
        inc.stretch = 0.5 * per_step;
        inc.bending = 0.5 * per_step / x.r_bar;
        const auto steps = run(bond(c, sigma_c), two_balls(c), inc, break_steps);
        const BreakCheck b = first_break(steps);
        ASSERT_GT(b.flagged, 1) << c.name();
        EXPECT_EQ(b.flagged, int(std::ceil(break_fraction))) << c.name();
        // Force control: the loads carried just before lie within one increment below
        // F/A + M R_bar/I = sigma_c (theory.md §3 (e)).
        const ParallelBond::State& s = steps[b.flagged - 2].result.state;
        const double interaction = -s.force_n / x.area + s.moment_s.norm() * x.r_bar / x.inertia;
        EXPECT_LT(interaction, sigma_c);
        EXPECT_GT(interaction, sigma_c - x.k_nb * per_step * (1.0 + 1e-12));
        EXPECT_EQ(b.mode, BreakMode::tension);
    }
}

TEST(BondBreakage, StretchPlusTwistInOneIncrementBreaksInBothModes)
{
    const Config c{1e-3, 1e-3, 0.5, 2.5, 0.0};
    const Closed x = closed(c);
    const double sigma_c = 1.3e6, tau_c = 2.1e6;
    test::TwoBallIncrements inc;
    inc.stretch = sigma_c / x.k_nb / 40.37;             // delta* at 40.37 increments
    inc.twist = tau_c / (x.k_sb * x.r_bar) / 40.81;     // phi* at 40.81: both in step 41
    const auto steps = run(bond(c, sigma_c, tau_c), two_balls(c), inc, break_steps);
    const BreakCheck b = first_break(steps);
    EXPECT_EQ(b.flagged, 41);
    EXPECT_EQ(b.mode, BreakMode::both);
}

// ---------------------------------------------------------------- check()

TEST(BondCheck, RejectsZeroNegativeAndNonFiniteNamingTheField)
{
    const ParallelBond::Params good = bond({1e-3, 2e-3, 0.5, 2.5, 0.0}, 1e6, 2e6);
    EXPECT_TRUE(ParallelBond::check(good).empty());
    using Field = double ParallelBond::Params::*;
    const std::pair<Field, const char*> fields[] = {
        {&ParallelBond::Params::k_n, "k_n"},         {&ParallelBond::Params::k_s, "k_s"},
        {&ParallelBond::Params::radius, "radius"},   {&ParallelBond::Params::area, "area"},
        {&ParallelBond::Params::inertia, "inertia"}, {&ParallelBond::Params::polar, "polar"},
        {&ParallelBond::Params::sigma_c, "sigma_c"}, {&ParallelBond::Params::tau_c, "tau_c"}};
    for (const auto& [field, name] : fields)
        for (double v : {0.0, -1.0, nan, inf}) {
            ParallelBond::Params p = good;
            p.*field = v;
            const std::vector<Problem> probs = ParallelBond::check(p);
            ASSERT_EQ(probs.size(), 1u) << name << " = " << v;
            EXPECT_EQ(probs[0].field, name);
        }
    EXPECT_EQ(ParallelBond::check(ParallelBond::Params{}).size(), 8u);   // defaults are zero: all listed
}

}  // namespace
}  // namespace adem
