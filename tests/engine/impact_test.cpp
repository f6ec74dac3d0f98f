// Elastic impacts with the linear contact, undamped (alpha_d = 0; theory.md §1, §7.4).
//
// The contact is a linear spring K_n while U_n > 0, so a normal impact is half a
// period of the oscillator of reduced mass m* (m for a rigid wall): duration
// pi sqrt(m*/K_n), restitution 1, kinetic energy conserved. Two error sources in
// the discrete run (omega = sqrt(K_n/m*)):
//  - inside the contact, the central difference's phase error: the discrete half
//    period is longer by (omega dt)^2/24 (theory.md §7.3): the DURATION error is
//    second order, with that coefficient;
//  - the two steps in which the contact switches on and off between samples: the
//    force is continuous with a kink, so the kick F(x^n) dt misses the impulse by
//    up to K_n v dt^2 / 8 (contact closing at the sample, worst case), a relative
//    velocity error up to (omega dt)^2/8 per switch. The RESTITUTION and ENERGY
//    errors are therefore second order, bounded by (omega dt)^2/4, with a
//    coefficient that depends on where in a step the contact opens and closes.
//    When exit mirrors entry the two switch errors cancel (the scheme is time
//    reversible), leaving O(dt^3), and O(dt^4) for a mid-step entry with dt = T/M.
// Before and after contact the balls fly free, so the entry and exit times are
// found exactly by extending the free-flight lines.
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace adem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double radius = 1e-3;       // [m]
constexpr double density = 2650.0;    // [kg/m^3]
constexpr double e_c = 1e8;           // contact modulus [Pa]

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }
double order(double coarse, double fine) { return std::log2(coarse / fine); }   // dt halved

double ball_mass() { return make_ball(Vec3::Zero(), radius, density, 0).mass; }

struct Impact {
    double omega_dt = 0.0;      // omega dt of the contact oscillator
    double duration = 0.0;      // [s], from the free-flight lines
    double expected = 0.0;      // pi / omega [s]
    double restitution = 0.0;   // normal separation / approach speed
    double energy_ratio = 0.0;  // kinetic after / before
    Vec3 momentum_change = Vec3::Zero();   // total, two balls [kg m/s]
    Vec3 impulse = Vec3::Zero();           // on the ball, wall impacts [N s]
    Vec3 spin_change = Vec3::Zero();       // wall impacts [rad/s]
    double max_overlap = 0.0;              // [m]
};

// Two equal spheres head-on along x at approach speed v; dt = (pi/omega) / steps;
// the contact closes at `entry` (fraction of a step) after step 5.
Impact head_on(double steps, double entry)
{
    World w = test::world_from_positions({Vec3::Zero(), Vec3(2.0 * radius, 0, 0)}, radius,
                                         test::material(density, e_c, 2.5, 0.0));
    const double mass = w.balls[0].mass;
    const double k_n = 2.0 * radius * e_c;                  // equal balls, theory.md §1.1
    Impact r;
    r.expected = pi * std::sqrt(0.5 * mass / k_n);          // m* = m/2
    const double dt = r.expected / steps;
    r.omega_dt = pi / steps;
    const double v = 1e-2;                                  // approach speed [m/s]
    const double t_in = (5.0 + entry) * dt;
    w.balls[1].position.x() += v * t_in;
    w.balls[0].velocity = Vec3(0.5 * v, 0, 0);
    w.balls[1].velocity = Vec3(-0.5 * v, 0, 0);
    w.settings.dt_fixed = dt;
    prepare(w);
    const double ke0 = energies(w).kinetic;
    const Vec3 p0 = mass * (w.balls[0].velocity + w.balls[1].velocity);
    auto gap = [&] { return (w.balls[1].position - w.balls[0].position).norm() - 2.0 * radius; };
    bool touched = false;
    while (!(touched && gap() > 0.0)) {
        advance(w);
        touched = touched || gap() < 0.0;
    }
    advance(w);   // one free step: the half-step velocities are the post-impact ones
    const double v_out = w.balls[1].velocity.x() - w.balls[0].velocity.x();
    r.restitution = v_out / v;
    r.duration = (w.time - gap() / v_out) - t_in;   // free-flight line back to gap = 0
    r.energy_ratio = energies(w).kinetic / ke0;
    r.momentum_change = mass * (w.balls[0].velocity + w.balls[1].velocity) - p0;
    return r;
}

// A sphere on the plane z = 0 (normal +z), approach v_n, tangential v_t along x;
// wall spring k_w (infinite: rigid), friction mu for ball and wall.
Impact on_plane(double steps, double entry, double v_n, double v_t, double mu,
                double k_w = std::numeric_limits<double>::infinity())
{
    World w = test::world_from_positions({Vec3(0, 0, radius)}, radius, test::material(density, e_c, 2.5, mu));
    w.walls.push_back(test::plane(Vec3::Zero(), Vec3::UnitZ(), mu, k_w, k_w));
    const double mass = w.balls[0].mass;
    const double k_n = series(4.0 * radius * e_c, k_w);    // ball spring and wall spring, theory.md §1.1
    Impact r;
    r.expected = pi * std::sqrt(mass / k_n);
    const double dt = r.expected / steps;
    r.omega_dt = pi / steps;
    const double t_in = (5.0 + entry) * dt;
    w.balls[0].position.z() += v_n * t_in;
    w.balls[0].velocity = Vec3(v_t, 0, -v_n);
    w.settings.dt_fixed = dt;
    prepare(w);
    const double ke0 = energies(w).kinetic;
    const Vec3 v0 = w.balls[0].velocity, w0 = w.balls[0].spin;
    auto gap = [&] { return w.balls[0].position.z() - radius; };
    bool touched = false;
    while (!(touched && gap() > 0.0)) {
        advance(w);
        touched = touched || gap() < 0.0;
        r.max_overlap = std::max(r.max_overlap, -gap());
    }
    advance(w);
    const double v_out = w.balls[0].velocity.z();
    r.restitution = v_out / v_n;
    r.duration = (w.time - gap() / v_out) - t_in;
    r.energy_ratio = energies(w).kinetic / ke0;
    r.impulse = mass * (w.balls[0].velocity - v0);
    r.spin_change = w.balls[0].spin - w0;
    return r;
}

// The misaligned sequences: dt = T/(M + 0.37), entry at a step (worst switch error).
const double misaligned[] = {20.37, 40.37, 80.37, 160.37};

TEST(ImpactHeadOn, DurationErrorIsThePhaseErrorOfCentralDifference)
{
    for (double entry : {0.0, 0.25, 0.5})
        for (double shift : {0.0, 0.37}) {
            std::vector<double> err;
            for (double m : {20.0, 40.0, 80.0, 160.0}) {
                const Impact r = head_on(m + shift, entry);
                const double e = rel(r.duration, r.expected);
                err.push_back(e);
                // theory.md §7.3: (omega dt)^2/24 + O(dt^3); 3 % at omega dt <= pi/80
                if (m >= 80.0) {
                    EXPECT_NEAR(e / (r.omega_dt * r.omega_dt / 24.0), 1.0, 0.03) << m << " " << entry;
                }
                // Equal and opposite contact forces: momentum is conserved to round-off.
                EXPECT_LE(r.momentum_change.norm(), 1e-14 * ball_mass() * 1e-2);
                // Equal masses and exact momentum: the energy ratio is restitution squared.
                EXPECT_NEAR(r.energy_ratio, r.restitution * r.restitution, 1e-12);
            }
            for (std::size_t k = 0; k + 1 < err.size(); ++k)
                EXPECT_NEAR(order(err[k], err[k + 1]), 2.0, 0.05) << "entry " << entry << " shift " << shift;
        }
}

TEST(ImpactHeadOn, RestitutionAndEnergyErrorsAreSecondOrder)
{
    for (double entry : {0.0, 0.1, 0.25, 0.75}) {
        std::vector<double> err_e, err_k;
        for (double m : misaligned) {
            const Impact r = head_on(m, entry);
            // Two switch steps, each at most (omega dt)^2/8 (file head).
            EXPECT_LE(std::abs(r.restitution - 1.0), r.omega_dt * r.omega_dt / 4.0) << m;
            err_e.push_back(std::abs(r.restitution - 1.0));
            err_k.push_back(std::abs(r.energy_ratio - 1.0));
        }
        for (std::size_t k = 0; k + 1 < err_e.size(); ++k) {
            // second order; +-0.3 since the switch coefficient drifts with the exit fraction
            EXPECT_NEAR(order(err_e[k], err_e[k + 1]), 2.0, 0.3) << "entry " << entry << " k " << k;
            EXPECT_NEAR(order(err_k[k], err_k[k + 1]), 2.0, 0.3) << "entry " << entry << " k " << k;
        }
    }
}

TEST(ImpactHeadOn, MirroredSwitchStepsCancelToHigherOrder)
{
    // dt = T/M: the exit fraction equals the entry fraction up to the O(dt) phase drift.
    for (double entry : {0.0, 0.25}) {
        std::vector<double> err;
        for (double m : {20.0, 40.0, 80.0, 160.0}) err.push_back(std::abs(head_on(m, entry).restitution - 1.0));
        for (std::size_t k = 0; k + 1 < err.size(); ++k) EXPECT_NEAR(order(err[k], err[k + 1]), 3.0, 0.15);
    }
    std::vector<double> err;   // mid-step entry: symmetric about the sample points
    for (double m : {20.0, 40.0, 80.0}) err.push_back(std::abs(head_on(m, 0.5).restitution - 1.0));
    for (std::size_t k = 0; k + 1 < err.size(); ++k) EXPECT_GT(order(err[k], err[k + 1]), 3.8);
}

TEST(ImpactWall, NormalImpactOnRigidAndSoftPlane)
{
    for (double k_w : {std::numeric_limits<double>::infinity(), 4.0 * radius * e_c, 0.25 * radius * e_c}) {
        std::vector<double> err_t, err_e;
        for (double m : misaligned) {
            const Impact r = on_plane(m, 0.0, 1e-2, 0.0, 0.0, k_w);
            err_t.push_back(rel(r.duration, r.expected));
            err_e.push_back(std::abs(r.restitution - 1.0));
            if (m > 80.0) {
                EXPECT_NEAR(err_t.back() / (r.omega_dt * r.omega_dt / 24.0), 1.0, 0.03);   // §7.3
            }
            EXPECT_LE(err_e.back(), r.omega_dt * r.omega_dt / 4.0);   // two switch steps
            EXPECT_NEAR(r.energy_ratio, r.restitution * r.restitution, 1e-12);   // one moving body
            EXPECT_EQ(r.impulse.x(), 0.0);   // no tangential motion, no friction
        }
        for (std::size_t k = 0; k + 1 < err_t.size(); ++k) {
            EXPECT_NEAR(order(err_t[k], err_t[k + 1]), 2.0, 0.05);
            EXPECT_NEAR(order(err_e[k], err_e[k + 1]), 2.0, 0.3);
        }
    }
}

// Oblique impact, sliding throughout: the slip speed v_t - R omega drops by
// 3.5 mu J_n / m = 7 mu v_n (solid sphere, I = 2/5 m R^2, J_n = 2 m v_n), so
// v_t = 20 mu v_n keeps it sliding; then every step has |F_s| = mu F_n and the
// tangential impulse is exactly -mu J_n.
TEST(ImpactWall, ObliqueSlidingImpulseIsCoulombBoundAndSpinFollows)
{
    const double mass = ball_mass();
    const double inertia = 0.4 * mass * radius * radius;
    for (double mu : {0.1, 0.3, 1.0}) {
        const double v_n = 1e-2, v_t = 20.0 * mu * v_n;
        const Impact r = on_plane(200.0, 0.3, v_n, v_t, mu);
        const double j_n = r.impulse.z(), j_t = r.impulse.x();
        EXPECT_LE(rel(j_n, 2.0 * mass * v_n), r.omega_dt * r.omega_dt / 4.0);   // restitution 1 (normal)
        EXPECT_LE(rel(-j_t, mu * j_n), 1e-12);   // sum of per-step equalities; round-off
        EXPECT_NEAR(r.impulse.y(), 0.0, 1e-15 * j_n);
        // Delta omega_y = sum rho F_s dt / I with arm rho = R - U_n/2 in [R - U_max/2, R]:
        const double ratio = r.spin_change.y() * inertia / (radius * -j_t);
        EXPECT_LE(ratio, 1.0 + 1e-12);
        EXPECT_GE(ratio, 1.0 - r.max_overlap / (2.0 * radius) - 1e-12);
        EXPECT_LT(r.max_overlap / radius, 1e-3);   // so the check above is sharp
        EXPECT_NEAR(r.spin_change.x(), 0.0, 1e-12 * std::abs(r.spin_change.y()));
        EXPECT_NEAR(r.spin_change.z(), 0.0, 1e-12 * std::abs(r.spin_change.y()));
    }
}

}  // namespace
}  // namespace adem
