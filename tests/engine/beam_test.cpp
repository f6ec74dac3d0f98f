// Bonded chains as cantilevers (theory.md §4, checks C4.1-C4.8).
//
// BeamStatic*: the chain's exact discrete stiffness, assembled from the §4.1
// kinematics with the bond springs of parallel_bond_params, solved with Eigen and
// compared with the closed forms of §4.2-4.4 to 100 eps cond(K) (a backward-stable
// solve of K u = f has relative error <= c eps cond(K); c = 100 covers the
// assembly and the closed-form arithmetic).
// BeamRelaxation*: the same cantilever in the 3-D incremental engine, relaxed
// with local damping (C4.8), and its breaking tip load.
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <numbers>

namespace adem {
namespace {

using test::condition_number;
using test::prepare_at_fraction;

constexpr double pi = std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double radius = 1e-3;      // R [m]
constexpr double modulus = 1e9;      // E_bar [Pa]

// In-plane chain of N balls, ball 1 clamped: DOF (y_i, theta_i), i = 2..N (theory.md §4.1).
struct PlaneChain {
    int n_balls = 0;
    ParallelBond::Params bond;
    Eigen::MatrixXd k;   // 2m x 2m bending/shear stiffness
    Eigen::MatrixXd k_axial;   // m x m axial stiffness (x_i)
};

PlaneChain plane_chain(int n_balls, double lambda, double n_bar, double k_contact_axial = 0.0)
{
    PlaneChain c;
    c.n_balls = n_balls;
    const int m = n_balls - 1;
    c.bond = parallel_bond_params(modulus, n_bar, lambda, radius, radius, 1.0, 1.0);
    const PairStiffness s = ParallelBond::stiffness(c.bond);
    c.k = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    c.k_axial = Eigen::MatrixXd::Zero(m, m);
    // DOF index of ball i (1-based); ball 1 has none.
    auto y = [](int i) { return 2 * (i - 2); };
    auto th = [](int i) { return 2 * (i - 2) + 1; };
    for (int j = 1; j <= m; ++j) {
        // u_s = y_{j+1} - y_j - R (theta_j + theta_{j+1});  dtheta = theta_{j+1} - theta_j
        Eigen::VectorXd b_s = Eigen::VectorXd::Zero(2 * m), b_t = Eigen::VectorXd::Zero(2 * m);
        b_s[y(j + 1)] += 1.0;
        b_s[th(j + 1)] -= radius;
        b_t[th(j + 1)] += 1.0;
        if (j > 1) {
            b_s[y(j)] -= 1.0;
            b_s[th(j)] -= radius;
            b_t[th(j)] -= 1.0;
        }
        c.k += s.shear * b_s * b_s.transpose() + s.bending * b_t * b_t.transpose();
        Eigen::VectorXd b_a = Eigen::VectorXd::Zero(m);   // elongation x_{j+1} - x_j
        b_a[j - 1] += 1.0;
        if (j > 1) b_a[j - 2] -= 1.0;
        c.k_axial += (s.normal + k_contact_axial) * b_a * b_a.transpose();
    }
    return c;
}

Eigen::VectorXd solve(const Eigen::MatrixXd& k, const Eigen::VectorXd& f) { return k.ldlt().solve(f); }

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

const int chain_sizes[] = {2, 3, 4, 5, 8, 10, 16, 20, 32, 40, 50};
const double lambdas[] = {0.1, 0.25, 0.5, 1.0};
const double ratios[] = {1.0, 2.5, 10.0, 100.0};

// C4.1-C4.3: tip deflection, tip rotation, root stress of the exact discrete cantilever.
TEST(BeamStatic, TipForceMatchesExactDiscreteCantilever)
{
    double worst_cond = 0.0;
    for (int n_balls : chain_sizes)
        for (double lambda : lambdas)
            for (double n_bar : ratios) {
                const PlaneChain c = plane_chain(n_balls, lambda, n_bar);
                const int m = n_balls - 1;
                const double p = 1.0;   // tip force P along +y [N]
                Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * m);
                f[2 * (m - 1)] = p;
                const Eigen::VectorXd u = solve(c.k, f);
                const double cond = condition_number(c.k);
                worst_cond = std::max(worst_cond, cond);
                const double tol = 100.0 * eps * cond;   // backward-stable solve, see file head
                const double kb = c.bond.k_n * c.bond.inertia, ks = c.bond.k_s * c.bond.area;
                // theory.md §4.2, exact discrete
                const double delta = p * radius * radius * m * (4.0 * m * m - 1.0) / (3.0 * kb) + m * p / ks;
                const double theta = p * radius * m * m / kb;
                SCOPED_TRACE(testing::Message() << "N=" << n_balls << " lambda=" << lambda << " n_bar=" << n_bar
                                                << " cond=" << cond);
                EXPECT_LE(rel(u[2 * (m - 1)], delta), tol);
                EXPECT_LE(rel(u[2 * (m - 1) + 1], theta), tol);
                // Root bond (bond 1): M_1 = K_nb I dtheta_1, sigma_max = |M_1| R_bar / I (F_n = 0).
                const double m_1 = kb * u[1];
                const double sigma_1 = ParallelBond::sigma_max(c.bond, 0.0, Vec3(0.0, 0.0, m_1));
                const double sigma_want = 4.0 * p * radius * (2.0 * n_balls - 3.0) / (pi * std::pow(c.bond.radius, 3));
                EXPECT_LE(rel(sigma_1, sigma_want), tol);   // theory.md §4.3
                // Every bond carries shear P: tau_max = P / A (§4.3).
                for (int j = 1; j <= m; ++j) {
                    const double y_next = u[2 * (j - 1)], th_next = u[2 * (j - 1) + 1];
                    const double y_prev = j > 1 ? u[2 * (j - 2)] : 0.0, th_prev = j > 1 ? u[2 * (j - 2) + 1] : 0.0;
                    const double shear = ks * (y_next - y_prev - radius * (th_prev + th_next));
                    EXPECT_LE(rel(ParallelBond::tau_max(c.bond, Vec3(0.0, shear, 0.0), 0.0), p / c.bond.area), tol);
                }
            }
    // theory.md §4.4: cond reaches ~1e9 at N = 40, lambda = 0.1; a fixed 1e-12 would be wrong.
    EXPECT_GT(worst_cond, 1e8);
}

// C4.2: equivalent beam. The shear part and theta_tip are exact for every m; the
// bending part is the midpoint rule of Euler-Bernoulli, error 1/(4 m^2): order 2.
TEST(BeamStatic, BendingPartConvergesToEulerBernoulliAtOrderTwo)
{
    for (double lambda : lambdas)
        for (double n_bar : ratios) {
            std::vector<double> err;
            const int ms[] = {2, 4, 8, 16, 32};
            for (int m : ms) {
                const PlaneChain c = plane_chain(m + 1, lambda, n_bar);
                Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * m);
                const double p = 1.0;
                f[2 * (m - 1)] = p;
                const Eigen::VectorXd u = solve(c.k, f);
                const double tol = 100.0 * eps * condition_number(c.k);
                const double length = 2.0 * radius * m;
                const double e_eff = 2.0 * radius * c.bond.k_n;          // = E_bar, equal balls
                const double kga = 2.0 * radius * c.bond.k_s * c.bond.area;
                EXPECT_LE(rel(e_eff, modulus), 4 * eps);
                const double shear_part = p * length / kga;              // Timoshenko, exact
                const double eb = p * std::pow(length, 3) / (3.0 * e_eff * c.bond.inertia);
                const double bending_part = u[2 * (m - 1)] - shear_part;
                EXPECT_LE(rel(u[2 * (m - 1) + 1], p * length * length / (2.0 * e_eff * c.bond.inertia)), tol);
                // The subtraction loses at most delta/bending_part digits.
                const double amp = u[2 * (m - 1)] / bending_part;
                EXPECT_LE(rel(bending_part, eb * (1.0 - 1.0 / (4.0 * m * m))), tol * amp);
                err.push_back(std::abs(bending_part / eb - 1.0));
            }
            for (std::size_t k = 0; k + 1 < err.size(); ++k) {
                const double order = std::log2(err[k] / err[k + 1]);
                // err = 1/(4 m^2) exactly, so the order is 2 up to the solve's round-off
                EXPECT_NEAR(order, 2.0, 1e-3) << "lambda=" << lambda << " n_bar=" << n_bar << " k=" << k;
            }
        }
}

// C4.4: axial chain, bonds in series: delta = m T / (K_nb A) = T L / (E_eff A); breaks at sigma_c A.
TEST(BeamStatic, AxialChainStiffnessIsBondsInSeries)
{
    for (int n_balls : chain_sizes)
        for (double lambda : lambdas) {
            const PlaneChain c = plane_chain(n_balls, lambda, 2.5);
            const int m = n_balls - 1;
            const double t = 1.0;   // tension [N]
            Eigen::VectorXd f = Eigen::VectorXd::Zero(m);
            f[m - 1] = t;
            const Eigen::VectorXd x = solve(c.k_axial, f);
            const double tol = 100.0 * eps * condition_number(c.k_axial);
            const double k_a = c.bond.k_n * c.bond.area;
            EXPECT_LE(rel(x[m - 1], m * t / k_a), tol);
            EXPECT_LE(rel(x[m - 1], t * 2.0 * radius * m / (2.0 * radius * c.bond.k_n * c.bond.area)), tol);
            // Every bond in tension F_n = -T: sigma_max = T/A, so T* = sigma_c A for any N.
            for (int j = 0; j < m; ++j) {
                const double elong = x[j] - (j > 0 ? x[j - 1] : 0.0);
                const double f_n = -k_a * elong;
                EXPECT_LE(rel(ParallelBond::sigma_max(c.bond, f_n, Vec3::Zero()), t / c.bond.area), tol);
            }
        }
}

// C4.4: in compression with touching balls each joint is K_nb A + K_n in parallel.
TEST(BeamStatic, CompressedChainJointsAreBondAndContactInParallel)
{
    const double e_c = 3e8;
    const double k_n = 2.0 * radius * e_c;   // equal balls, theory.md §1.1
    for (int n_balls : {2, 5, 20}) {
        const PlaneChain c = plane_chain(n_balls, 0.5, 2.5, k_n);
        const int m = n_balls - 1;
        Eigen::VectorXd f = Eigen::VectorXd::Zero(m);
        f[m - 1] = -1.0;
        const Eigen::VectorXd x = solve(c.k_axial, f);
        const double tol = 100.0 * eps * condition_number(c.k_axial);
        EXPECT_LE(rel(x[m - 1], -m / (c.bond.k_n * c.bond.area + k_n)), tol);
    }
}

// C4.5-C4.6: pure end moment: uniform curvature, y_i = kappa x_i^2 / 2 exactly, zero shear.
TEST(BeamStatic, PureEndMomentGivesUniformCurvature)
{
    for (int n_balls : chain_sizes)
        for (double lambda : lambdas)
            for (double n_bar : ratios) {
                const PlaneChain c = plane_chain(n_balls, lambda, n_bar);
                const int m = n_balls - 1;
                const double m0 = 1e-3;   // [N m] about z
                Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * m);
                f[2 * (m - 1) + 1] = m0;
                const Eigen::VectorXd u = solve(c.k, f);
                const double tol = 100.0 * eps * condition_number(c.k);
                const double e_i = 2.0 * radius * c.bond.k_n * c.bond.inertia;
                const double kappa = m0 / e_i;
                SCOPED_TRACE(testing::Message() << "N=" << n_balls << " lambda=" << lambda << " n_bar=" << n_bar);
                for (int i = 2; i <= n_balls; ++i) {
                    const double x_i = 2.0 * radius * (i - 1);
                    EXPECT_LE(rel(u[2 * (i - 2)], 0.5 * kappa * x_i * x_i), tol);
                }
                EXPECT_LE(rel(u[2 * (m - 1) + 1], m0 * 2.0 * radius * m / e_i), tol);
                // every bond: dtheta = M0/(K_nb I), sigma_max = M0 R_bar / I; breaks at sigma_c I / R_bar
                for (int j = 1; j <= m; ++j) {
                    const double dth = u[2 * (j - 1) + 1] - (j > 1 ? u[2 * (j - 2) + 1] : 0.0);
                    const double mj = c.bond.k_n * c.bond.inertia * dth;
                    EXPECT_LE(rel(ParallelBond::sigma_max(c.bond, 0.0, Vec3(0, 0, mj)),
                                  m0 * c.bond.radius / c.bond.inertia), tol);
                }
            }
}

// C4.7: breaking tip load P* = min(sigma_c pi R_bar^3 / (4 R (2N-3)), tau_c pi R_bar^2),
// from the solve: the load factor that first brings some bond to a strength.
TEST(BeamStatic, BreakingTipLoadIsTheSmallerOfRootTensionAndShear)
{
    int tension_governed = 0, shear_governed = 0;
    for (int n_balls : chain_sizes)
        for (double lambda : lambdas) {
            const PlaneChain c = plane_chain(n_balls, lambda, 2.5);
            const int m = n_balls - 1;
            Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * m);
            f[2 * (m - 1)] = 1.0;   // unit tip load; stresses scale linearly
            const Eigen::VectorXd u = solve(c.k, f);
            const double tol = 100.0 * eps * condition_number(c.k);
            const double rb = c.bond.radius;
            const double sigma_c = 1e6;
            const double tau_c = 3e4 / lambda;   // shear governs the short, thick chains
            const double kb = c.bond.k_n * c.bond.inertia, ks = c.bond.k_s * c.bond.area;
            double p_star = std::numeric_limits<double>::infinity();
            for (int j = 1; j <= m; ++j) {
                const double y1 = u[2 * (j - 1)], t1 = u[2 * (j - 1) + 1];
                const double y0 = j > 1 ? u[2 * (j - 2)] : 0.0, t0 = j > 1 ? u[2 * (j - 2) + 1] : 0.0;
                const double s = ParallelBond::sigma_max(c.bond, 0.0, Vec3(0, 0, kb * (t1 - t0)));
                const double t = ParallelBond::tau_max(c.bond, Vec3(0, ks * (y1 - y0 - radius * (t0 + t1)), 0), 0.0);
                p_star = std::min({p_star, sigma_c / s, tau_c / t});
            }
            const double p_tension = sigma_c * pi * rb * rb * rb / (4.0 * radius * (2.0 * n_balls - 3.0));
            const double p_shear = tau_c * pi * rb * rb;
            (p_tension < p_shear ? tension_governed : shear_governed)++;
            EXPECT_LE(rel(p_star, std::min(p_tension, p_shear)), tol) << "N=" << n_balls << " lambda=" << lambda;
        }
    EXPECT_GT(tension_governed, 0);   // both branches of the min are exercised
    EXPECT_GT(shear_governed, 0);
}

// ---- C4.8: dynamic relaxation in the 3-D engine ---------------------------------

struct Relaxed {
    double tip_deflection = 0.0;   // y of the tip centre [m]
    double root_bond_moment = 0.0; // |M_s| of bond (1,2) [N m]
    Vec3 clamp_force, clamp_moment;
    std::int64_t steps = 0;
};

Relaxed relax_cantilever(World& w, double p)
{
    const int n = static_cast<int>(w.balls.size());
    w.balls[n - 1].applied_force = Vec3(0.0, p, 0.0);
    w.settings.local_damping = 0.7;   // theory.md §7.4: statics unaffected by alpha_d
    prepare_at_fraction(w, 0.8);
    double last = 0.0;
    for (int chunk = 0; chunk < 400; ++chunk) {
        for (int k = 0; k < 500; ++k) advance(w);
        const double y = w.balls[n - 1].position.y();
        if (chunk > 4 && std::abs(y - last) < 1e-9 * std::abs(y)) break;
        last = y;
    }
    Relaxed r;
    r.tip_deflection = w.balls[n - 1].position.y();
    r.root_bond_moment = w.bonds.front().state.moment_s.norm();
    r.clamp_force = w.force[0];
    r.clamp_moment = w.moment[0];
    r.steps = w.step;
    return r;
}

TEST(BeamRelaxation, StaticTipDeflectionAndRootMoment)
{
    // E_c is irrelevant to the statics (touching, g = 0: the contact acts only at a
    // second-order overlap), but a contact that closes by round-off enters the
    // time-step check at the next detection; K_n = 2 R E_c = 2e4 N/m stays well
    // below the bond's K_nb A = 3.9e5 N/m, so dt = 0.8 x estimate keeps its margin.
    const Material mat = test::material(2650.0, 1e7, 2.5, 0.5);
    for (int n_balls : {2, 5, 10}) {
        const double lambda = 0.5, n_bar = 2.5;
        World w = test::bonded_chain(n_balls, radius, mat, test::bond_spec(modulus, n_bar, lambda, 1e30, 1e30));
        const ParallelBond::Params& b = w.bonds.front().params;
        const int m = n_balls - 1;
        const double kb = b.k_n * b.inertia, ks = b.k_s * b.area;
        const double compliance = radius * radius * m * (4.0 * m * m - 1.0) / (3.0 * kb) + m / ks;   // §4.2
        const double length = 2.0 * radius * m;
        const double p = 1e-3 * length / compliance;   // delta_tip / L = 1e-3
        const Relaxed r = relax_cantilever(w, p);
        // theory.md §4.4 C4.8: 1e-3 when delta/L <= 1e-3 (geometric nonlinearity ~ delta/L)
        EXPECT_LE(rel(r.tip_deflection, p * compliance), 1e-3) << "N=" << n_balls << " steps=" << r.steps;
        EXPECT_LE(rel(r.root_bond_moment, p * radius * (2.0 * n_balls - 3.0)), 1e-3) << "N=" << n_balls;
        // The chain loads the clamp with +P and the moment P L about z (the clamp reacts
        // with the opposite; equilibrium of the free balls).
        EXPECT_LE(rel(r.clamp_force.y(), p), 1e-3);
        EXPECT_LE(rel(r.clamp_moment.z(), p * length), 1e-3);
        std::printf("N=%d steps=%lld tip err %.2e root err %.2e\n", n_balls, (long long)r.steps,
                    rel(r.tip_deflection, p * compliance), rel(r.root_bond_moment, p * radius * (2.0 * n_balls - 3.0)));
    }
}

// C4.7 in the engine: a slowly ramped tip load breaks the root bond in tension at P*.
TEST(BeamRelaxation, RampedTipLoadBreaksRootBondAtClosedFormLoad)
{
    const Material mat = test::material(2650.0, 1e7, 2.5, 0.5);
    for (double ramp_periods : {25.0, 50.0}) {
        const int n_balls = 5, m = n_balls - 1;
        const double lambda = 0.5, n_bar = 2.5;
        // Strength chosen so that delta_tip / L = 1e-3 at P* (small-displacement regime).
        World probe = test::bonded_chain(n_balls, radius, mat, test::bond_spec(modulus, n_bar, lambda, 1.0, 1.0));
        const ParallelBond::Params& b = probe.bonds.front().params;
        const double kb = b.k_n * b.inertia, ks = b.k_s * b.area;
        const double compliance = radius * radius * m * (4.0 * m * m - 1.0) / (3.0 * kb) + m / ks;
        const double length = 2.0 * radius * m;
        const double p_star = 1e-3 * length / compliance;
        const double sigma_c = p_star * 4.0 * radius * (2.0 * n_balls - 3.0) / (pi * std::pow(b.radius, 3));   // §4.3
        World w = test::bonded_chain(n_balls, radius, mat, test::bond_spec(modulus, n_bar, lambda, sigma_c, 1e30));
        const double t_1 = 2.0 * pi / test::omega_min(test::linear_model(w));   // fundamental period
        w.settings.local_damping = 0.7;
        prepare_at_fraction(w, 0.8);
        const double rate = p_star / (ramp_periods * t_1);   // P reaches P* after ramp_periods T_1
        double p_break = -1.0;
        while (w.time < 1.2 * ramp_periods * t_1) {
            const double p = rate * w.time;
            w.balls[n_balls - 1].applied_force = Vec3(0.0, p, 0.0);
            advance(w);
            if (!w.breakages.empty()) {
                p_break = p;
                break;
            }
        }
        ASSERT_FALSE(w.breakages.empty());
        const Breakage& first = w.breakages.front();
        EXPECT_EQ(first.a, 0);   // the root bond
        EXPECT_EQ(first.b, 1);
        EXPECT_EQ(first.mode, BreakMode::tension);
        std::printf("ramp %g T1: P_break/P* - 1 = %.3e\n", ramp_periods, p_break / p_star - 1.0);
        // Quasi-static lag of a damped ramp: the load leads the response by about one
        // damped period's worth of ramp, ~ 1/ramp_periods; margin 2/ramp_periods.
        EXPECT_LE(rel(p_break, p_star), 2.0 / ramp_periods);
    }
}

}  // namespace
}  // namespace adem
