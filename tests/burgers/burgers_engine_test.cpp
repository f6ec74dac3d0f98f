// The Burger's bond in the engine, through World, prepare and advance (theory.md §5.4,
// §6, §7.1, §7.3, §7.4; checks C7.4 and C6.3).
//
// Two balls of radius R, ball 0 fixed, ball 1 free, bonded by a modified Burger's bond
// (burgers_bond_params, theory.md §6.1); the linear contact is off (ball_ball_law =
// none), so the bond alone acts. The reference constants of each channel are typed here
// from the fibre constants and the disk of seed Eqs. 5, 8 (theory.md §2.1: R_bar = lambda R,
// A = pi R_bar^2, I = pi R_bar^4 / 4), not read back from the bond.
//
// C7.4, axial motion. z = (x, v, P, u_k): stretch x^n of the bond, velocity v^{n-1/2} of
// the free ball, tension P = -F_n of the normal channel and its Kelvin stretch u_k = -u_k,n.
// One engine step (theory.md §7.1 with the channel of §5.4 driven by du = x^{n+1} - x^n):
//   v' = v - dt P / m,  x' = x + dt v',  (P', u_k') = trapezoid(P, u_k; du = dt v'),
// a linear map z' = M z. The bond starts unloaded (P^0 = 0), so the engine's first half
// kick changes nothing and z^n = M^n z^0 from the first step on. x feeds nothing back
// (the channel is incremental): M has the eigenvalue 1 of x, and the (v, P, u_k) block M3.
//
// C6.3, bending. A constant moment M0 z about an axis normal to the bond (bond along x)
// turns ball 1 by theta about z; its contact point moves by -R theta y, which loads the
// shear channel, so the centre is dragged along y: two degrees of freedom (y, theta) with
// energy K_s (y - R theta)^2 / 2 + k_b theta^2 / 2 and inertias m, I. Quasi-statically the
// shear force is zero (no applied force), so the bending moment is M0 and
// theta(t) = M0 J_b(t) (theory.md §5.2 with the I-scaled channel), the centre following at
// y = R theta. The natural period T_n is the slow mode of that pair: the ball rolls about
// the bond (inertia near I + m R^2, not I alone: 2 pi sqrt(I / k_b) is 1.9 times too short
// here, see BendingNaturalPeriodIsTheRollingMode).
#include "oracles/burgers_closed_form.hpp"
#include "support/burgers_support.hpp"
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>

namespace adem {
namespace {

using test::BurgersConstants;

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double radius = 1e-3;        // R [m]
constexpr double density = 2650.0;     // [kg/m^3]
constexpr double lambda = 0.5;         // radius multiplier [-]
constexpr double shear_ratio = 2.5;    // n_b [-]
constexpr double k_mn = 5e11;          // Maxwell fibre stiffness, E1/(2R) with E1 = 1 GPa [Pa/m]

// Disk of seed Eqs. 5, 8 (theory.md §2.1), typed independently of bond_disk().
constexpr double r_bar = lambda * radius;
constexpr double disk_area = pi * r_bar * r_bar;
constexpr double disk_inertia = pi * r_bar * r_bar * r_bar * r_bar / 4.0;

struct BondedPair {
    World w;
    BurgersConstants normal;    // channel constants, typed from the fibre (theory.md §6.1)
    BurgersConstants shear;
    BurgersConstants bending;
    double mass = 0.0;          // of the free ball [kg]
    double inertia = 0.0;       // [kg m^2]
};

// Fibre with Maxwell time tau_m, Kelvin time tau_k and k_kn = kelvin_ratio k_mn; an
// infinite time locks that dashpot.
BondedPair bonded_pair(double tau_m, double tau_k, double kelvin_ratio)
{
    BondedPair b;
    b.w = test::world_from_positions({Vec3::Zero(), Vec3(2.0 * radius, 0, 0)}, radius,
                                     test::material(density, 1e9, 2.5, 0.0));
    b.w.ball_ball_law = BallBallLaw::none;
    b.w.balls[0].fixed = true;
    const BurgersFibre f{k_mn, tau_m * k_mn, kelvin_ratio * k_mn, tau_k * kelvin_ratio * k_mn};
    BallPair<BurgersBond> bond;
    bond.a = 0;
    bond.b = 1;
    bond.params = burgers_bond_params(f, shear_ratio, lambda, radius, radius, inf, inf);   // unbreakable
    b.w.burgers_bonds.push_back(bond);
    const BurgersConstants fibre{f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin};
    b.normal = fibre.scaled(disk_area);                      // theory.md §6.1 table
    b.shear = fibre.scaled(disk_area / shear_ratio);
    b.bending = fibre.scaled(disk_inertia);
    b.mass = density * 4.0 / 3.0 * pi * radius * radius * radius;
    b.inertia = 0.4 * b.mass * radius * radius;             // theory.md §7.1
    return b;
}

// ---------------------------------------------------------------- C7.4 axial stability

using Vec4 = Eigen::Vector4d;

// One engine step of the file head, with the channel update of theory.md §5.4 typed
// literally (A, B, C, D), independent of laws/burgers_channel.hpp.
Vec4 axial_step(const BurgersConstants& c, double m, double dt, const Vec4& z)
{
    const double v = z(1) - dt * z(2) / m;                   // theory.md §7.1
    const double du = dt * v;
    const double a = 1.0 + c.k_k * dt / (2.0 * c.c_k), b = 1.0 - c.k_k * dt / (2.0 * c.c_k);
    const double cc = 1.0 / c.k_m + dt / (2.0 * c.c_m) + dt / (2.0 * a * c.c_k);
    const double d = dt / (2.0 * c.c_m) + dt / (2.0 * a * c.c_k) - 1.0 / c.k_m;
    const double p = (du + (1.0 - b / a) * z(3) - d * z(2)) / cc;   // theory.md §5.4
    const double u_k = (b * z(3) + dt / (2.0 * c.c_k) * (p + z(2))) / a;
    return {z(0) + du, v, p, u_k};
}

Eigen::Matrix4d amplification(const BurgersConstants& c, double m, double dt)
{
    Eigen::Matrix4d a;
    for (int j = 0; j < 4; ++j) a.col(j) = axial_step(c, m, dt, Vec4::Unit(j));
    return a;
}

double spectral_radius(const Eigen::MatrixXd& a)
{
    const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
    return es.eigenvalues().cwiseAbs().maxCoeff();
}

// The engine's state z^n (file head).
Vec4 axial_state(const World& w)
{
    const auto& s = w.burgers_bonds.at(0).state.normal;
    return {w.balls[1].position.x() - 2.0 * radius, w.balls[1].velocity.x(), -s.force, -s.u_kelvin};
}

struct Sweep {
    double rho_max = 0.0;        // max spectral radius over the sweep
    double rho3_max = 0.0;       // of the (v, P, u_k) block
    double energy_max = 0.0;     // max E^n / E^0 over the runs
    double kappa2_max = 0.0;     // max bound kappa(V3)^2 used
    double map_error = 0.0;      // max |z_engine - M^n z^0| / max |z| (energy norm)
    int runs = 0, unstable_flag = 0;
};

// Energy-norm weights of (x, v, P, u_k): sqrt(K_m) x, sqrt(m) v, P / sqrt(K_m), sqrt(K_k) u_k.
Vec4 energy_weights(const BurgersConstants& c, double m)
{
    return {std::sqrt(c.k_m), std::sqrt(m), 1.0 / std::sqrt(c.k_m), std::sqrt(c.k_k)};
}

void run_axial(double beta, double tau_m_dt, double tau_k_dt, double kelvin_ratio, int steps, Sweep& out)
{
    // dt = beta sqrt(m / K_m) with K_m of the normal channel; times in units of dt.
    const BondedPair probe = bonded_pair(1.0, 1.0, kelvin_ratio);
    const double dt = beta * std::sqrt(probe.mass / probe.normal.k_m);
    BondedPair b = bonded_pair(tau_m_dt * dt, tau_k_dt * dt, kelvin_ratio);
    const BurgersConstants& c = b.normal;
    const double m = b.mass;
    const std::string where = "beta " + std::to_string(beta) + " tau_m/dt " + std::to_string(tau_m_dt) +
                              " tau_k/dt " + std::to_string(tau_k_dt) + " K_k/K_m " + std::to_string(kelvin_ratio);

    // Spectral radius of the one-step map (theory.md §7.3, C7.4: <= 1 within round-off).
    const Eigen::Matrix4d a = amplification(c, m, dt);
    const double rho = spectral_radius(a);
    EXPECT_LE(rho, 1.0 + 1e-9) << where;
    out.rho_max = std::max(out.rho_max, rho);
    out.rho3_max = std::max(out.rho3_max, spectral_radius(a.bottomRightCorner<3, 3>()));

    // The (v, P, u_k) block in energy coordinates; with rho <= 1 and eigenvectors V,
    // |M3^n| <= kappa(V) in the 2-norm, so E^n <= kappa(V)^2 E^0.
    const Vec4 wt = energy_weights(c, m);
    const Eigen::Matrix3d m3 = wt.tail<3>().asDiagonal() * a.bottomRightCorner<3, 3>()
                             * wt.tail<3>().cwiseInverse().asDiagonal();
    const Eigen::EigenSolver<Eigen::Matrix3d> es(m3);
    const Eigen::Matrix3cd v = es.eigenvectors();
    const Eigen::JacobiSVD<Eigen::Matrix3cd> svd(v);
    const double kappa = svd.singularValues()(0) / svd.singularValues()(2);
    out.kappa2_max = std::max(out.kappa2_max, kappa * kappa);

    // The engine: dt above the per-body estimate sqrt(m / (K_m,n + K_m,s)) (theory.md
    // §7.3; the shear spring counts too) needs allow_unstable_dt: beta >= 0.85 here.
    World& w = b.w;
    w.settings.dt_fixed = dt;
    w.settings.allow_unstable_dt = dt > estimate_critical_time_step(w).dt;
    out.unstable_flag += w.settings.allow_unstable_dt;
    const double v0 = 1e-3;                                   // [m/s], |x| << R throughout
    w.balls[1].velocity = Vec3(v0, 0, 0);
    prepare(w);
    Vec4 z = {0.0, v0, 0.0, 0.0};
    const double e0 = 0.5 * m * v0 * v0;
    double e_max = 0.0, err = 0.0, scale = 0.0;
    for (int n = 0; n < steps; ++n) {
        advance(w);
        z = axial_step(c, m, dt, z);
        const Vec4 got = axial_state(w);
        ASSERT_TRUE(got.allFinite()) << where;
        // (v, P, u_k) only: x is read back as |x_b| - 2R and carries the position's
        // round-off (eps 2R per step), not the map's.
        err = std::max(err, (wt.tail<3>().asDiagonal() * (got - z).tail<3>()).norm());
        scale = std::max(scale, (wt.tail<3>().asDiagonal() * z.tail<3>()).norm());
        EXPECT_LE(std::abs(got(0) - z(0)), 1e-12 * radius + 1e-9 * std::abs(z(0))) << where;
        const double e = 0.5 * m * got(1) * got(1) + 0.5 * got(2) * got(2) / c.k_m + 0.5 * c.k_k * got(3) * got(3);
        e_max = std::max(e_max, e);
        EXPECT_EQ(w.balls[1].position.y(), 0.0);              // axial stays axial
    }
    // E^n = m v^2/2 + P^2/(2 K_m) + K_k u_k^2/2 (half-step velocity): bounded by kappa^2 E^0.
    EXPECT_LE(e_max, kappa * kappa * e0 * (1.0 + 1e-9)) << where;
    out.energy_max = std::max(out.energy_max, e_max / e0);
    out.map_error = std::max(out.map_error, err / scale);
    // The engine is the map M to round-off: a few eps per step over 1000 steps, grown by
    // kappa (measured up to ~1e-13): 1e-11.
    EXPECT_LE(err, 1e-11 * scale) << where;
    ++out.runs;
}

TEST(BurgersEngineStability, MassOnTheChannelHasSpectralRadiusAtMostOne)
{
    // theory.md §7.3, C7.4: dt 0.01-1.9 sqrt(m/K_m), tau_m/dt and tau_k/dt 1e-4-1e6.
    Sweep s;
    for (double beta : {0.01, 0.5, 1.0, 1.5, 1.9})
        for (double tau_m : {1e-4, 1e-2, 1.0, 1e2, 1e6})
            for (double tau_k : {1e-4, 1e-2, 1.0, 1e2, 1e6})
                for (double ratio : {0.1, 1.0, 10.0}) run_axial(beta, tau_m, tau_k, ratio, 1000, s);
    // and the locked limits: elastic (C_m = C_k = inf), SLS (C_m = inf), Maxwell (C_k = inf)
    for (double beta : {0.01, 0.5, 1.0, 1.5, 1.9})
        for (auto [tm, tk] : {std::pair{inf, inf}, std::pair{inf, 1.0}, std::pair{1.0, inf}})
            run_axial(beta, tm, tk, 1.0, 1000, s);
    std::printf("[ C7.4 ] %d runs (%d with allow_unstable_dt): max spectral radius 1 %+.2e (x: exactly 1), "
                "of the (v, P, u_k) block 1 %+.2e; max E^n/E^0 %.3f, max bound kappa^2 %.3g, engine vs M^n z0 %.2e\n",
                s.runs, s.unstable_flag, s.rho_max - 1.0, s.rho3_max - 1.0, s.energy_max, s.kappa2_max, s.map_error);
}

TEST(BurgersEngineStability, ElasticChannelDivergesAboveTheSpringLimit)
{
    // C_m = C_k = inf: the spring K_m of the normal channel (theory.md §5.3); limit 2 sqrt(m/K_m).
    for (double beta : {2.1}) {
        BondedPair probe = bonded_pair(inf, inf, 1.0);
        const double dt = beta * std::sqrt(probe.mass / probe.normal.k_m);
        World& w = probe.w;
        w.settings.dt_fixed = dt;
        w.settings.allow_unstable_dt = true;    // far above the estimate on purpose
        w.settings.energy_check_every = 0;      // it blows up: that is the point
        const double v0 = 1e-3;
        w.balls[1].velocity = Vec3(v0, 0, 0);
        prepare(w);
        // Discrete solution (theory.md §7.3): x^n = dt v0 (r1^n - r2^n)/(r1 - r2),
        // r1 r2 = 1, r1 = c - sqrt(c^2 - 1), c = 1 - beta^2/2; |r1| = 1.877 at 2.1.
        const double c = 1.0 - 0.5 * beta * beta, r1 = c - std::sqrt(c * c - 1.0), r2 = 1.0 / r1;
        EXPECT_NEAR(spectral_radius(amplification(probe.normal, probe.mass, dt)), std::abs(r1), 1e-12);
        double x = 0.0;
        for (int n = 1; n <= 15; ++n) {   // |x| < R/10: the axial geometry is exactly linear anyway
            advance(w);
            x = w.balls[1].position.x() - 2.0 * radius;
            const double want = dt * v0 * (std::pow(r1, n) - std::pow(r2, n)) / (r1 - r2);
            EXPECT_LE(std::abs(x - want), 1e-9 * std::abs(want)) << n;   // round-off
        }
        EXPECT_GT(std::abs(x), 1e3 * dt * v0);   // diverged: |r1|^15 = 1.3e4
    }
}

// ---------------------------------------------------------------- C6.3 bending creep

// Slow and fast angular frequencies of the (y, theta) pair of the file head with the
// instantaneous springs K_m of the shear and bending channels [rad/s].
Eigen::Vector2d bending_frequencies(const BondedPair& b)
{
    const double k_s = b.shear.k_m, k_b = b.bending.k_m, r = radius;   // arm: touching balls
    Eigen::Matrix2d k;
    k << k_s, -r * k_s, -r * k_s, r * r * k_s + k_b;
    const Eigen::Vector2d m_inv_sqrt(1.0 / std::sqrt(b.mass), 1.0 / std::sqrt(b.inertia));
    const Eigen::Matrix2d a = m_inv_sqrt.asDiagonal() * k * m_inv_sqrt.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
    return es.eigenvalues().cwiseSqrt();   // ascending
}

TEST(BurgersEngineCreep, BendingNaturalPeriodIsTheRollingMode)
{
    // The slow mode against the rolling estimate sqrt(k_b / (I + m R^2)) and against I alone.
    const BondedPair b = bonded_pair(1.0, 1.0, 1.0);
    const Eigen::Vector2d omega = bending_frequencies(b);
    const double rolling = std::sqrt(b.bending.k_m / (b.inertia + b.mass * radius * radius));
    const double spinning = std::sqrt(b.bending.k_m / b.inertia);
    std::printf("[ C6.3 modes ] omega_slow / rolling = %.4f, omega_slow / sqrt(k_b/I) = %.4f, fast/slow = %.2f\n",
                omega(0) / rolling, omega(0) / spinning, omega(1) / omega(0));
    // Stiff shear: k_b / (K_s R^2) = n_b lambda^2 / 4 = 0.16, so the slow mode is the rolling one
    // softened by that ratio (Rayleigh: omega <= rolling) and well below sqrt(k_b / I).
    EXPECT_LE(omega(0), rolling);
    EXPECT_GT(omega(0), 0.85 * rolling);
    EXPECT_LT(omega(0), 0.55 * spinning);
}

struct CreepRun {
    double lag = 0.0;            // time lag / tau_m of theta behind M0 J_b (5-period means)
    double elastic_lag = 0.0;    // the same deficit over M0 / K_m,b
    double t_n = 0.0;            // [s]
    double ripple = 0.0;         // max - min of theta - M0 J_b in the window, over M0 / K_m,b
};

// theta(t) of ball 1 under M0 z from rest, bond unloaded at t = 0, tau_m = periods x T_n,
// tau_k = tau_m / 4, K_k = K_m / 2 (the mastic of theory.md §9.2 in shape).
CreepRun bending_creep(double periods, double alpha)
{
    const BondedPair shape = bonded_pair(1.0, 1.0, 0.5);
    const Eigen::Vector2d omega = bending_frequencies(shape);   // independent of the dashpots
    const double t_n = 2.0 * pi / omega(0);
    const double tau_m = periods * t_n;
    BondedPair b = bonded_pair(tau_m, 0.25 * tau_m, 0.5);
    World& w = b.w;
    // dt with a whole number N of steps per discrete slow period: leapfrog phase per step
    // 2 pi / N = acos(1 - (omega dt)^2/2), i.e. omega dt = 2 sin(pi / N) (theory.md §7.3),
    // so a mean over 5 N steps cancels the undamped oscillation exactly.
    const double dt_est = estimate_critical_time_step(w).dt;
    int n_per = 8;
    while (2.0 * std::sin(pi / n_per) / omega(0) > 0.9 * dt_est) ++n_per;
    const double dt = 2.0 * std::sin(pi / n_per) / omega(0);
    w.settings.dt_fixed = dt;
    w.settings.local_damping = alpha;
    const double m0 = 1e-4 * b.bending.k_m;                   // theta ~ 1e-4 rad: geometry linear
    w.balls[1].applied_moment = Vec3(0, 0, m0);
    prepare(w);

    const oracle::BurgersConstants o{b.bending.k_m, b.bending.c_m, b.bending.k_k, b.bending.c_k};
    const auto j = [&](double t) { return oracle::creep_compliance(o, t); };   // theory.md §5.2
    const auto j_rate = [&](double t) { return 1.0 / o.c_maxwell + std::exp(-t * o.k_kelvin / o.c_kelvin) / o.c_kelvin; };
    // Window: 5 slow periods from 3 tau_m = 12 tau_k. Then the oscillation is gone (alpha >= 0.3
    // leaves ((1 - alpha)/(1 + alpha))^150 of it; alpha = 0 relies on the mean) and so is the
    // Kelvin element's memory of the transient (e^-12): the deficit left is the Maxwell
    // dashpot's, (1/C_m) int (M0 - M) dt, a constant time lag.
    const int start = static_cast<int>(std::lround(3.0 * periods)) * n_per, window = 5 * n_per;
    double theta = 0.0, sum_theta = 0.0, sum_ref = 0.0, sum_rate = 0.0, lo = inf, hi = -inf;
    for (int n = 1; n <= start + window; ++n) {
        advance(w);
        theta += dt * w.balls[1].spin.z();                     // theta^n = theta^{n-1} + dt omega^{n-1/2}
        if (n > start) {
            const double t = n * dt;
            sum_theta += theta;
            sum_ref += m0 * j(t);
            sum_rate += m0 * j_rate(t);
            lo = std::min(lo, theta - m0 * j(t));
            hi = std::max(hi, theta - m0 * j(t));
        }
    }
    EXPECT_LT(std::abs(w.balls[1].spin.x()) + std::abs(w.balls[1].spin.y()), 1e-12 * std::abs(w.balls[1].spin.z()));
    CreepRun r;
    r.t_n = t_n;
    r.ripple = (hi - lo) / (m0 / b.bending.k_m);
    r.lag = (sum_ref - sum_theta) / sum_rate / tau_m;
    r.elastic_lag = (sum_ref - sum_theta) / window / (m0 / b.bending.k_m);
    return r;
}

TEST(BurgersEngineCreep, BendingCreepFollowsTheCreepComplianceWithinTheDampingLag)
{
    for (double alpha : {0.0, 0.3, 0.7}) {
        const CreepRun r50 = bending_creep(50.0, alpha), r100 = bending_creep(100.0, alpha);
        const CreepRun r200 = bending_creep(200.0, alpha);
        std::printf("[ C6.3 ] alpha_d %.1f: lag (time lag / tau_m) %.3e, %.3e, %.3e at 50, 100, 200 T_n, ratios %.3f, "
                    "%.3f; time lag / T_n %.3f, %.3f, %.3f; ripple / (M0/K_m) %.1e\n",
                    alpha, r50.lag, r100.lag, r200.lag, r50.lag / r100.lag, r100.lag / r200.lag, r50.lag * 50.0,
                    r100.lag * 100.0, r200.lag * 200.0, std::max({r50.ripple, r100.ripple, r200.ripple}));
        // theory.md §10 C6.3: lag < 0.5 T_n / tau_m (the ball trails by less than half a period).
        EXPECT_LT(std::abs(r50.lag), 0.5 / 50.0) << alpha;
        EXPECT_LT(std::abs(r100.lag), 0.5 / 100.0) << alpha;
        EXPECT_LT(std::abs(r200.lag), 0.5 / 200.0) << alpha;
        // The window mean is clean: what rings is below 1e-5 of M0/K_m (measured <= 3e-6).
        EXPECT_LT(std::max({r50.ripple, r100.ripple, r200.ripple}), 1e-5) << alpha;
        if (alpha == 0.0) {
            // No damping lag: what is left is the inertial offset of a mass on a Maxwell fluid,
            // (T_n/tau_m)^2, far below the C6.3 bound (measured ratio 4.00 per doubling).
            EXPECT_LT(std::abs(r50.lag), 0.01 * 0.5 / 50.0);
            EXPECT_NEAR(r50.lag / r100.lag, 4.0, 0.2);   // next term O(T_n/tau_m) ~ 2 %
            continue;
        }
        // A damping lag: the Maxwell dashpot's (1/C_m) int (M0 - M) dt over the transient, a
        // time lag of order alpha T_n, so lag ~ 1/tau_m: ratios 2 per doubling of tau_m. The
        // local damping stops acting on the ringing once its spin no longer reverses (spin
        // amplitude below the creep spin, which is ~ 1/tau_m): the ringing's phase at that
        // moment shifts with tau_m and scatters the time lag. alpha_d = 0.7 damps 0.18 per
        // cycle and freezes within a cycle: +-2.5 %, ratio 2 +- 0.1. alpha_d = 0.3 damps 0.54
        // per cycle: +-10 % (0.190, 0.225, 0.199 T_n measured), ratio 2 (1 +- 0.2) = 2 +- 0.4.
        const double tol = alpha > 0.5 ? 0.1 : 0.4;
        EXPECT_NEAR(r50.lag / r100.lag, 2.0, tol) << alpha;
        EXPECT_NEAR(r100.lag / r200.lag, 2.0, tol) << alpha;
        EXPECT_GT(r50.lag, 0.0) << alpha;   // behind, not ahead
    }
}

}  // namespace
}  // namespace adem
