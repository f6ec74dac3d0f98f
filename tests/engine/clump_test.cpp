// Rigid clumps (theory.md §7.2, §7.3 clump paragraph, §7.4; checks C7.6, C7.7).
//
// Pebbles are ordinary balls with Ball::clump set; the clump integrates V and the
// space-frame angular momentum L with the quaternion predictor of §7.2.
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace adem {
namespace {

constexpr double pi = std::numbers::pi;

Material test_material(double friction = 0.5) { return test::material(2650.0, 1e8, 2.5, friction); }

// A World of the given balls, all pebbles of one clump.
World clump_world(const std::vector<Vec3>& centres, const std::vector<double>& radii, double friction = 0.5)
{
    World w = test::world_from_positions(centres, radii, test_material(friction));
    std::vector<BallId> pebbles;
    for (BallId i = 0; i < static_cast<BallId>(centres.size()); ++i) pebbles.push_back(i);
    w.clumps.push_back(make_clump(w.balls, pebbles, 0));
    return w;
}

double log2_ratio(double coarse, double fine) { return std::log2(coarse / fine); }

// ---- C7.6 mass properties -------------------------------------------------------------

TEST(ClumpMass, TwoBallInertiaIsTheClosedForm)
{
    const double r1 = 1.0e-3, r2 = 0.6e-3, d = 1.2e-3;
    const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
    const Vec3 x1(0.01, 0.02, -0.03);
    World w = clump_world({x1, x1 + d * axis}, {r1, r2});
    const Clump& c = w.clumps[0];
    const double m1 = w.balls[0].mass, m2 = w.balls[1].mass;
    const double mu = m1 * m2 / (m1 + m2);
    const double i_ax = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);   // theory.md §7.2
    const double i_t = i_ax + mu * d * d;
    // Round-off of sums and of a 3x3 symmetric eigen-solve: a few eps of the largest moment.
    EXPECT_NEAR(c.mass, m1 + m2, 1e-15 * (m1 + m2));
    EXPECT_LT((c.position - (m1 * x1 + m2 * (x1 + d * axis)) / (m1 + m2)).norm(), 1e-14 * x1.norm());
    EXPECT_NEAR(c.body_inertia[0], i_ax, 1e-14 * i_ax);
    EXPECT_NEAR(c.body_inertia[1], i_t, 1e-14 * i_t);
    EXPECT_NEAR(c.body_inertia[2], i_t, 1e-14 * i_t);
    // The smallest principal axis is the line of centres; offsets rebuild the pebbles.
    EXPECT_LT((c.orientation * Vec3::UnitX()).cross(axis).norm(), 1e-14);
    const Vec3 centres[2] = {x1, x1 + d * axis};
    for (int k = 0; k < 2; ++k)   // round-off of X and of the rotation, ~eps |x|
        EXPECT_LT((c.position + c.orientation * c.body_offsets[k] - centres[k]).norm(), 1e-15 * x1.norm());
    EXPECT_EQ(w.balls[0].clump, 0);
    EXPECT_EQ(w.balls[1].clump, 0);
}

// The union of two balls r at distance d, by Simpson quadrature of its cross-section
// along the axis (independent of the lens formula in two_ball_shape()).
double union_volume(double r, double d)
{
    const int n = 20000;   // Simpson, error ~ h^4 but the profile has sqrt ends: ~1e-9 relative
    const double z0 = -r, z1 = d + r, h = (z1 - z0) / n;
    auto area = [&](double z) {
        const double a = std::max(0.0, r * r - z * z), b = std::max(0.0, r * r - (z - d) * (z - d));
        return pi * std::max(a, b);
    };
    double s = area(z0) + area(z1);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * area(z0 + k * h);
    return s * h / 3.0;
}

TEST(ClumpMass, TwoBallShapeKeepsTheSphereVolumeAndMass)
{
    const double big_r = 2.0e-3, density = 2650.0;
    const double sphere = 4.0 / 3.0 * pi * big_r * big_r * big_r;
    for (double a : {1.0, 1.2, 1.5, 1.9, 2.5}) {
        const TwoBallShape s = two_ball_shape(big_r, a);
        EXPECT_NEAR((s.distance + 2.0 * s.radius) / (2.0 * s.radius), a, 1e-14);
        // Quadrature error of the sqrt-ended profile at 20000 panels is < 1e-7 relative.
        EXPECT_NEAR(union_volume(s.radius, s.distance), sphere, 1e-7 * sphere) << "aspect " << a;
        std::vector<Ball> balls;
        std::vector<Clump> clumps;
        const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
        const int k = add_two_ball_clump(balls, clumps, Vec3(1, 2, 3), big_r, a, q, density, 0);
        EXPECT_NEAR(clumps[k].mass, density * sphere, 1e-14 * density * sphere);   // true solid mass
        EXPECT_LT((clumps[k].position - Vec3(1, 2, 3)).norm(), 1e-15);
        EXPECT_NEAR((balls[1].position - balls[0].position).norm(), s.distance, 1e-15);
    }
}

// ---- C7.6 free symmetric top ------------------------------------------------------------

struct TopRun {
    double phase_error = 0.0;    // precession phase of the axis about L vs |L| t / I_t [rad]
    double l_drift = 0.0;        // max |L - L0| / |L0|
    double energy_error = 0.0;   // |E(T) - E(0)| / E(0)
};

TopRun symmetric_top(int steps)
{
    const double r = 1e-3, d = 1.2e-3;
    World w = clump_world({Vec3::Zero(), Vec3(d, 0, 0)}, {r, r});
    w.ball_ball_law = BallBallLaw::none;
    Clump& c = w.clumps[0];
    const double i_t = c.body_inertia[2];
    const Vec3 axis0 = c.orientation * Vec3::UnitX();
    // L at 50 degrees from the axis, precession one turn per second.
    const double rate = 2.0 * pi;
    const Vec3 l_dir = (std::cos(50.0 * pi / 180.0) * axis0 + std::sin(50.0 * pi / 180.0) * Vec3::UnitZ()).normalized();
    c.angular_momentum = rate * i_t * l_dir;
    const double t_end = 0.8;
    w.settings.dt_fixed = t_end / steps;
    prepare(w);
    const Vec3 l0 = c.angular_momentum;
    const double e0 = energies(w).kinetic;
    TopRun out;
    for (int n = 0; n < steps; ++n) {
        advance(w);
        out.l_drift = std::max(out.l_drift, (w.clumps[0].angular_momentum - l0).norm() / l0.norm());
    }
    // theory.md §7.2: the axis precesses about L at |L|/I_t.
    const Vec3 l_hat = l0.normalized();
    const Vec3 axis = w.clumps[0].orientation * Vec3::UnitX();
    const Vec3 e1 = (axis0 - axis0.dot(l_hat) * l_hat).normalized(), e2 = l_hat.cross(e1);
    const Vec3 a_perp = axis - axis.dot(l_hat) * l_hat;
    const double phase = std::atan2(a_perp.dot(e2), a_perp.dot(e1));
    const double expected = std::remainder(l0.norm() / i_t * t_end, 2.0 * pi);
    out.phase_error = std::abs(std::remainder(phase - expected, 2.0 * pi));
    out.energy_error = std::abs(energies(w).kinetic - e0) / e0;
    return out;
}

TEST(ClumpPrecession, SymmetricTopAxisPrecessesAboutLAtLOverIt)
{
    const TopRun a = symmetric_top(200), b = symmetric_top(400), c = symmetric_top(800);
    const double order1 = log2_ratio(a.phase_error, b.phase_error), order2 = log2_ratio(b.phase_error, c.phase_error);
    std::printf("precession phase error %.3e %.3e %.3e, orders %.3f %.3f; L drift %.1e; energy %.2e %.2e %.2e\n",
                a.phase_error, b.phase_error, c.phase_error, order1, order2, c.l_drift, a.energy_error,
                b.energy_error, c.energy_error);
    EXPECT_GT(order1, 1.8);   // theory.md §7.2: second order (C7.6)
    EXPECT_GT(order2, 1.8);
    EXPECT_LT(c.phase_error, 1e-3);   // and small: the phase itself is ~4 rad
    // Energy 1/2 omega^n . L^n: O(dt^2) at least (measured third order for the symmetric top).
    EXPECT_GT(log2_ratio(a.energy_error, b.energy_error), 1.8);
    EXPECT_LT(c.energy_error, 1e-7);
    // No torque: L^{n+1/2} = L^{n-1/2} exactly (C7.6: drift < 1e-14).
    EXPECT_LT(a.l_drift, 1e-14);
    EXPECT_LT(c.l_drift, 1e-14);
}

// ---- C7.7 asymmetric clump vs a reference ODE ----------------------------------------------

// Rigid-body ODE, space frame (Euler's equations in L form): X' = V, V' = F/M,
// L' = (R(q) rho_p) x F, q' = 1/2 (0, omega) q, omega = R I_b^-1 R^T L. F is a constant
// space-frame force on pebble p. Classical RK4 with a fine step.
struct RigidState {
    Vec3 x, v, l;
    Eigen::Vector4d q;   // w, x, y, z
};

Quat as_quat(const Eigen::Vector4d& q) { return Quat(q[0], q[1], q[2], q[3]).normalized(); }

RigidState reference_motion(const Clump& c, int pebble, const Vec3& force, double t_end, int steps)
{
    const Vec3 rho = c.body_offsets[pebble];
    auto rhs = [&](const RigidState& s) {
        const Quat q = as_quat(s.q);
        const Vec3 omega = clump_spin_of(q, c.body_inertia, s.l);
        const Quat dq = Quat(0.0, omega.x(), omega.y(), omega.z()) * q;
        RigidState d;
        d.x = s.v;
        d.v = force / c.mass;
        d.l = (q * rho).cross(force);
        d.q = 0.5 * Eigen::Vector4d(dq.w(), dq.x(), dq.y(), dq.z());
        return d;
    };
    auto axpy = [](const RigidState& s, double h, const RigidState& d) {
        return RigidState{s.x + h * d.x, s.v + h * d.v, s.l + h * d.l, s.q + h * d.q};
    };
    const Quat q0 = c.orientation;
    RigidState s{c.position, c.velocity, c.angular_momentum, Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z())};
    const double h = t_end / steps;
    for (int n = 0; n < steps; ++n) {
        const RigidState k1 = rhs(s), k2 = rhs(axpy(s, 0.5 * h, k1)), k3 = rhs(axpy(s, 0.5 * h, k2)),
                         k4 = rhs(axpy(s, h, k3));
        s.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
        s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
        s.l += h / 6.0 * (k1.l + 2.0 * k2.l + 2.0 * k3.l + k4.l);
        s.q += h / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
        s.q.normalize();
    }
    return s;
}

World asymmetric_clump()
{
    World w = clump_world({Vec3::Zero(), Vec3(1.3e-3, 0, 0), Vec3(0.2e-3, 1.1e-3, 0.3e-3)}, {1e-3, 0.7e-3, 0.5e-3});
    w.ball_ball_law = BallBallLaw::none;
    return w;
}

struct EulerRun {
    double rotation_error = 0.0;   // |R_dem - R_ref| (Frobenius) at T
    double position_error = 0.0;   // |X_dem - X_ref| / |X_ref - X_0|
    double energy_error = 0.0;     // |E_dem(T) - E_ref(T)| / E_ref(T)
    double ledger_error = 0.0;     // |E(T) - E(0) - W_in| / E(T)
};

EulerRun euler_run(int steps, const RigidState& ref, double t_end, const Vec3& force, const Vec3& spin0)
{
    World w = asymmetric_clump();
    set_clump_motion(w.clumps[0], w.balls, Vec3(0.01, 0, 0), spin0);
    w.balls[2].applied_force = force;
    w.settings.dt_fixed = t_end / steps;
    prepare(w);
    const Vec3 x0 = w.clumps[0].position;
    const double e0 = energies(w).kinetic;
    for (int n = 0; n < steps; ++n) advance(w);
    const Clump& c = w.clumps[0];
    EulerRun out;
    out.rotation_error = (c.orientation.toRotationMatrix() - as_quat(ref.q).toRotationMatrix()).norm();
    out.position_error = (c.position - ref.x).norm() / (ref.x - x0).norm();
    const double e_ref = 0.5 * c.mass * ref.v.squaredNorm() +
                         0.5 * clump_spin_of(as_quat(ref.q), c.body_inertia, ref.l).dot(ref.l);
    const double e = energies(w).kinetic;
    out.energy_error = std::abs(e - e_ref) / e_ref;
    out.ledger_error = std::abs(e - e0 - w.energy.work_in) / e;
    return out;
}

TEST(ClumpEuler, AsymmetricClumpUnderAnOffCentreForceFollowsEulersEquations)
{
    World w = asymmetric_clump();
    const Clump& c0 = w.clumps[0];
    EXPECT_LT(c0.body_inertia[0] * 1.05, c0.body_inertia[1]);   // truly asymmetric: three distinct moments
    EXPECT_LT(c0.body_inertia[1] * 1.05, c0.body_inertia[2]);
    const Vec3 spin0(3.0, -7.0, 5.0);                 // [rad/s], ~ one turn per second
    set_clump_motion(w.clumps[0], w.balls, Vec3(0.01, 0, 0), spin0);
    const double l0 = w.clumps[0].angular_momentum.norm();
    const Vec3 force = Vec3(0.2, 1.0, -0.5).normalized() * (l0 / 1.0e-3);   // torque ~ |L0| per second
    const double t_end = 1.0;
    const RigidState ref = reference_motion(w.clumps[0], 2, force, t_end, 40000);   // RK4: error ~1e-13
    const EulerRun a = euler_run(400, ref, t_end, force, spin0), b = euler_run(800, ref, t_end, force, spin0),
                   c = euler_run(1600, ref, t_end, force, spin0);
    const double o1 = log2_ratio(a.rotation_error, b.rotation_error), o2 = log2_ratio(b.rotation_error, c.rotation_error);
    const double e1 = log2_ratio(a.energy_error, b.energy_error), e2 = log2_ratio(b.energy_error, c.energy_error);
    std::printf("rotation error %.3e %.3e %.3e, orders %.3f %.3f; energy error %.3e %.3e %.3e, orders %.3f %.3f; "
                "position %.2e; ledger %.2e %.2e %.2e\n",
                a.rotation_error, b.rotation_error, c.rotation_error, o1, o2, a.energy_error, b.energy_error,
                c.energy_error, e1, e2, c.position_error, a.ledger_error, b.ledger_error, c.ledger_error);
    EXPECT_GT(o1, 1.8);   // theory.md §7.2, C7.7: order 2
    EXPECT_GT(o2, 1.8);
    EXPECT_GT(e1, 1.8);   // energy error O(dt^2)
    EXPECT_GT(e2, 1.8);
    EXPECT_LT(c.rotation_error, 1e-2);
    // V' = F/M is integrated exactly by the leapfrog; what is left is the round-off of the
    // 40000-step RK4 reference (~ N eps = 1e-11).
    EXPECT_LT(c.position_error, 1e-11);
    // The ledger (work of the applied force on the pebble's displacement) closes at O(dt^2).
    EXPECT_GT(log2_ratio(a.ledger_error, c.ledger_error), 2.0 * 1.8);
}

// ---- Pebble kinematics for output ------------------------------------------------------------

// synchronous_velocity() of a pebble is the rigid field V^n + omega^n x (x_p - X) at t^n:
// it must agree with the central difference (x_p^{n+1} - x_p^{n-1}) / (2 dt) of the
// pebble's own path to O(dt^2), for a free asymmetric body tumbling at ~1 turn/s.
double pebble_velocity_error(int steps_per_second)
{
    World w = asymmetric_clump();
    set_clump_motion(w.clumps[0], w.balls, Vec3(0.01, 0.0, -0.02), Vec3(3.0, -7.0, 5.0));
    w.settings.dt_fixed = 1.0 / steps_per_second;
    prepare(w);
    for (int n = 0; n < steps_per_second / 2; ++n) advance(w);   // to t = 0.5 s
    const Vec3 before = w.balls[2].position;
    advance(w);
    const Vec3 v_sync = synchronous_velocity(w, 2);
    const Vec3 spin_sync = synchronous_spin(w, 2);
    EXPECT_EQ(spin_sync, clump_synchronous_spin(w, 0));
    advance(w);
    const Vec3 central = (w.balls[2].position - before) / (2.0 * w.settings.dt);
    return (v_sync - central).norm() / central.norm();
}

TEST(ClumpOutput, PebbleSynchronousVelocityIsTheRigidFieldAtStepN)
{
    const double a = pebble_velocity_error(400), b = pebble_velocity_error(800);
    std::printf("pebble v^n vs central difference: %.3e %.3e, order %.3f\n", a, b, log2_ratio(a, b));
    EXPECT_GT(log2_ratio(a, b), 1.8);   // both are second-order approximations of v(t^n)
    EXPECT_LT(b, 1e-3);
}

// A fixed clump moves as prescribed: X = X0 + V t, q = exp(omega t) q0, pebbles on it.
TEST(ClumpOutput, PrescribedClumpFollowsItsPath)
{
    World w = asymmetric_clump();
    Clump& c = w.clumps[0];
    c.fixed = true;
    const Vec3 v(0.02, -0.01, 0.03), omega(4.0, 1.0, -2.0);
    set_clump_motion(c, w.balls, v, omega);
    const Vec3 x0 = c.position;
    const Quat q0 = c.orientation;
    w.settings.dt_fixed = 1e-3;
    prepare(w);
    const int steps = 500;
    for (int n = 0; n < steps; ++n) advance(w);
    const double t = steps * w.settings.dt;
    const Quat q = rotation_from_vector(omega * t) * q0;   // constant axis: exp maps compose exactly
    for (std::size_t k = 0; k < c.pebbles.size(); ++k) {
        const Vec3 expected = x0 + v * t + q * w.clumps[0].body_offsets[k];
        // round-off of 500 exp-map products and position sums: ~500 eps relative
        EXPECT_LT((w.balls[c.pebbles[k]].position - expected).norm(), 1e-13 * expected.norm());
        EXPECT_LT((synchronous_velocity(w, c.pebbles[k]) - (v + omega.cross(expected - x0 - v * t))).norm(),
                  1e-12 * v.norm());
    }
    EXPECT_EQ(energies(w).kinetic, 0.0);   // prescribed bodies carry no free kinetic energy
}

// ---- Contacts ---------------------------------------------------------------------------

TEST(ClumpContacts, PebblesOfOneClumpNeverTouchNorBond)
{
    const double r = 1e-3;
    // Two overlapping pebbles, and a free ball overlapping the second one.
    World w = clump_world({Vec3::Zero(), Vec3(1.2 * r, 0, 0)}, {r, r});
    w.balls.push_back(make_ball(Vec3(3.1 * r, 0, 0), r, 2650.0, 0));
    w.settings.dt_fixed = 1e-300;
    prepare(w);
    ASSERT_EQ(w.contacts.size(), 1u);   // only pebble 1 - ball 2
    EXPECT_EQ(w.contacts[0].a, 1);
    EXPECT_EQ(w.contacts[0].b, 2);
    EXPECT_EQ(bond_close_pairs(w, test::bond_spec(1e9, 2.5, 0.5, 1e30, 1e30), 0.1 * r), 1u);
    EXPECT_EQ(w.bonds[0].a, 1);
    EXPECT_THROW(bond_pairs(w, test::bond_spec(1e9, 2.5, 0.5, 1e30, 1e30), {{0, 1}}), InvariantError);
    // A clump spinning for many rebuilds: its own pair never enters.
    World s = clump_world({Vec3::Zero(), Vec3(1.2 * r, 0, 0)}, {r, r});
    set_clump_motion(s.clumps[0], s.balls, Vec3(0.5, 0, 0), Vec3(0, 0, 50.0));
    test::prepare_at_fraction(s, 0.5);
    const double e0 = energies(s).kinetic;
    for (int n = 0; n < 2000; ++n) {
        advance(s);
        ASSERT_TRUE(s.contacts.empty()) << "step " << n;
    }
    EXPECT_GT(s.detections, 10);
    EXPECT_NEAR(energies(s).kinetic, e0, 1e-3 * e0);   // free body: energy kept to O(dt^2)
}

// A two-ball clump, axis horizontal, falls flat on a rigid plane (no gravity, no
// damping, no friction): both pebbles touch at once, so it is one mass 2 m on two
// linear springs k_n: restitution 1 (theory.md §1, undamped), contact time pi/omega,
// omega = sqrt(2 k_n / M).
TEST(ClumpImpact, FlatDropOnAPlaneReboundsWithTheLinearContactRestitution)
{
    const double r = 1e-3, v = 0.1;
    World w = clump_world({Vec3(0, 0, 1.02 * r), Vec3(1.4 * r, 0, 1.02 * r)}, {r, r}, 0.0);
    w.walls.push_back(test::plane(Vec3::Zero(), Vec3::UnitZ()));
    set_clump_motion(w.clumps[0], w.balls, Vec3(0, 0, -v), Vec3::Zero());
    const double k_n = w.springs_of(0).k_n;
    const double omega = std::sqrt(2.0 * k_n / w.clumps[0].mass);
    w.settings.dt_fixed = 0.02 / omega;
    prepare(w);
    int in_contact = 0;
    for (int n = 0; n < 20000; ++n) {
        advance(w);
        if (w.balls[0].position.z() < r) ++in_contact;
        else if (in_contact > 0) break;
        ASSERT_LT(n, 19999) << "no rebound";
    }
    const double restitution = w.clumps[0].velocity.z() / v;
    const double duration = in_contact * w.settings.dt;
    std::printf("restitution %.12f, contact time %.6e vs pi/omega %.6e\n", restitution, duration, pi / omega);
    // Leapfrog on a spring switched on/off within a step: the energy error of the two
    // partial steps is O((omega dt)^2) = 4e-4 here (and exactly 0 if steps align).
    EXPECT_NEAR(restitution, 1.0, 0.02 * 0.02);
    EXPECT_NEAR(duration, pi / omega, 1.01 * w.settings.dt);   // counted in whole steps
    EXPECT_LT(w.clumps[0].spin.norm(), 1e-9 * omega);          // symmetric: no rotation
    EXPECT_LT(std::abs(w.clumps[0].velocity.x()) + std::abs(w.clumps[0].velocity.y()), 1e-12 * v);
}

// An oblique, spinning clump hits a free ball with friction: the pair forces are equal and
// opposite at one point, so P = sum m v^{n+1/2} and J = sum x^{n+1} x m v^{n+1/2} + L^{n+1/2}
// (x^{n+1} x v^{n+1/2} = x^n x v^{n+1/2}) are conserved by the scheme to round-off.
TEST(ClumpImpact, ClumpOnABallConservesLinearAndAngularMomentum)
{
    const double r = 1e-3;
    World w;
    w.materials.push_back(test_material(0.5));
    add_two_ball_clump(w.balls, w.clumps, Vec3::Zero(), r, 1.7, Quat(Eigen::AngleAxisd(0.6, Vec3(1, 1, 0).normalized())),
                       2650.0, 0);
    w.balls.push_back(make_ball(Vec3(2.4 * r, 0.3 * r, 0.2 * r), 0.8 * r, 2650.0, 0));
    set_clump_motion(w.clumps[0], w.balls, Vec3(1.0, 0.0, 0.0), Vec3(20.0, -40.0, 60.0));
    w.balls[2].spin = Vec3(0, 0, -30.0);
    test::prepare_at_fraction(w, 0.3);
    auto momenta = [&](Vec3& p, Vec3& j) {
        const Clump& c = w.clumps[0];
        const Ball& b = w.balls[2];
        p = c.mass * c.velocity + b.mass * b.velocity;
        j = c.position.cross(c.mass * c.velocity) + c.angular_momentum + b.position.cross(b.mass * b.velocity) +
            b.inertia * b.spin;
    };
    Vec3 p0, j0;
    momenta(p0, j0);
    const Vec3 v_ball0 = w.balls[2].velocity;
    double dp = 0.0, dj = 0.0;
    int touching = 0;
    for (int n = 0; n < 20000 && !(touching > 0 && w.force[2].norm() == 0.0); ++n) {
        advance(w);
        Vec3 p, j;
        momenta(p, j);
        dp = std::max(dp, (p - p0).norm() / p0.norm());
        dj = std::max(dj, (j - j0).norm() / j0.norm());
        if (std::abs(w.force[2].norm()) > 0.0) ++touching;
    }
    std::printf("momentum drift %.2e, angular momentum drift %.2e over %d contact steps (dt %.2e s)\n", dp, dj,
                touching, w.settings.dt);
    EXPECT_GT(touching, 10);                                           // they did collide
    EXPECT_GT((w.balls[2].velocity - v_ball0).norm(), 0.05);           // and exchanged momentum
    EXPECT_LT(dp, 1e-13);   // round-off of a few thousand steps of sums
    EXPECT_LT(dj, 1e-13);
}

// ---- Time step (theory.md §7.3, clump paragraph; C7.2, C7.3) --------------------------

Mat3 skew(const Vec3& r)
{
    Mat3 s;
    s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    return s;
}

// A two-ball clump squeezed between two rigid planes (preload overlap 1e-3 r on all four
// contacts, so small motions stay in contact): 6x6 linearised model of the clump, u_c =
// dX + theta x r_c at each contact point, K = sum B^T k B, M = diag(M, M, M, I_space).
// Preload terms cancel pairwise between floor and ceiling contacts of a pebble.
struct Squeezed {
    World w;
    double omega_max = 0.0;
};

Squeezed squeezed_clump(double yaw, double aspect, double stiffness_ratio)
{
    const double big_r = 1e-3;
    Squeezed s;
    s.w.materials.push_back(test::material(2650.0, 1e8, stiffness_ratio, 0.5));
    add_two_ball_clump(s.w.balls, s.w.clumps, Vec3::Zero(), big_r, aspect,
                       Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())), 2650.0, 0);
    const double r = s.w.balls[0].radius, preload = 1e-3 * r;
    s.w.walls.push_back(test::plane(Vec3(0, 0, -(r - preload)), Vec3::UnitZ()));
    s.w.walls.push_back(test::plane(Vec3(0, 0, r - preload), -Vec3::UnitZ()));
    s.w.settings.dt_fixed = 1e-300;
    prepare(s.w);
    const Clump& c = s.w.clumps[0];
    Eigen::Matrix<double, 6, 6> k = Eigen::Matrix<double, 6, 6>::Zero(), m = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& wc : s.w.wall_contacts) {
        const Ball& b = s.w.balls[wc.ball];
        double h;
        Vec3 n;
        s.w.walls[wc.wall].surface(b.position, h, n);
        if (h >= b.radius) continue;
        const Vec3 r_c = b.position + 0.5 * (b.radius + h) * n - c.position;   // theory.md §0.2
        const PairStiffness ps = LinearContact::stiffness(wc.params);
        const Mat3 kc = ps.normal * n * n.transpose() + ps.shear * (Mat3::Identity() - n * n.transpose());
        Eigen::Matrix<double, 3, 6> bm;
        bm << Mat3::Identity(), -skew(r_c);
        k += bm.transpose() * kc * bm;
    }
    const Mat3 rot = c.orientation.toRotationMatrix();
    m.topLeftCorner<3, 3>() = c.mass * Mat3::Identity();
    m.bottomRightCorner<3, 3>() = rot * c.body_inertia.asDiagonal() * rot.transpose();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(k, m);
    s.omega_max = std::sqrt(eig.eigenvalues().maxCoeff());
    return s;
}

// Largest growth of a tiny perturbation of the squeezed clump at dt = factor x 2/omega_max.
double growth(double yaw, double aspect, double stiffness_ratio, double factor)
{
    Squeezed s = squeezed_clump(yaw, aspect, stiffness_ratio);
    World& w = s.w;
    Clump& c = w.clumps[0];
    const Vec3 x0 = c.position;
    const Quat q0 = c.orientation;
    const double r = w.balls[0].radius, amp = 1e-9 * r;   // 1e-6 of the preload overlap
    c.position += amp * Vec3(0.3, -0.2, 0.9);
    c.orientation = (rotation_from_vector(amp / r * Vec3(0.7, 0.5, -0.4)) * c.orientation).normalized();
    w.settings.dt_fixed = factor * 2.0 / s.omega_max;
    w.settings.allow_unstable_dt = true;
    w.settings.energy_check_every = 0;
    prepare(w);
    auto deviation = [&] {
        const Quat dq = w.clumps[0].orientation * q0.conjugate();
        return (w.clumps[0].position - x0).norm() + r * 2.0 * dq.vec().norm();
    };
    const double d0 = deviation();
    double worst = 0.0;
    try {
        for (int n = 0; n < 600 && worst < 1e6; ++n) {
            advance(w);
            worst = std::max(worst, deviation() / d0);
        }
    } catch (const InstabilityError&) {
        return std::numeric_limits<double>::infinity();
    }
    return worst;
}

TEST(TimeStepClump, EstimateIsBelowTheTrueLimitOfTheLinearisedClump)
{
    for (double aspect : {1.2, 1.6, 2.4})
        for (double ratio : {1.0, 2.5, 100.0}) {
            Squeezed s = squeezed_clump(0.4, aspect, ratio);
            const TimeStepEstimate est = estimate_critical_time_step(s.w);
            const double limit = 2.0 / s.omega_max;
            std::printf("aspect %.1f n %.1f: true limit / estimate = %.3f (%s)\n", aspect, ratio, limit / est.dt,
                        est.describe().c_str());
            EXPECT_EQ(est.clump, 0);
            EXPECT_LE(est.dt, limit) << "aspect " << aspect << " n " << ratio;   // theory.md §7.3 bound
        }
    // The 6x6 model is the engine's: bounded at 0.98 and divergent at 1.02 of 2/omega_max (C7.3).
    for (double aspect : {1.2, 2.4}) {
        const double below = growth(0.4, aspect, 2.5, 0.98), above = growth(0.4, aspect, 2.5, 1.02);
        std::printf("aspect %.1f: growth at 0.98 %.2e, at 1.02 %.2e\n", aspect, below, above);
        EXPECT_LT(below, 1e2);   // leapfrog at omega dt = 1.96: amplitude factor <= 1/sqrt(1 - 0.98^2) ~ 5
        EXPECT_GT(above, 1e6);   // |lambda| ~ 1.5 per step: 1e6 within ~40 steps
    }
}

// ---- Local damping (theory.md §7.4) -----------------------------------------------------

TEST(DampingClump, FreeFallAcceleratesAtOneMinusAlphaG)
{
    const double alpha = 0.7, g = 9.81;
    World w;
    w.materials.push_back(test_material());
    add_two_ball_clump(w.balls, w.clumps, Vec3::Zero(), 1e-3, 1.5, Quat(Eigen::AngleAxisd(0.9, Vec3(1, -2, 1).normalized())),
                       2650.0, 0);
    w.ball_ball_law = BallBallLaw::none;
    w.settings.gravity = Vec3(0, 0, -g);
    w.settings.local_damping = alpha;
    w.settings.dt_fixed = 1e-4;
    prepare(w);
    const int steps = 500;
    for (int n = 0; n < steps; ++n) advance(w);
    // First step from rest undamped (sign(0) = 0) with the half kick, then (1 - alpha) g.
    const double dt = w.settings.dt;
    const double expected = -g * (0.5 * dt + (steps - 1) * dt * (1.0 - alpha));
    EXPECT_NEAR(w.clumps[0].velocity.z(), expected, 1e-13 * std::abs(expected));   // round-off of 500 sums
    EXPECT_LT(w.clumps[0].spin.norm(), 1e-9);   // gravity has no torque about the centre of mass
    // Every pebble moves with the clump.
    for (BallId p : {0, 1}) EXPECT_NEAR(synchronous_velocity(w, p).z(), expected - 0.5 * dt * (1 - alpha) * g,
                                        1e-12 * std::abs(expected));
}

// A clump translating along y under a pure couple: equal and opposite forces on its two
// pebbles. The clump's total force is zero, so local damping (on the totals, §7.4) leaves V
// alone and scales each torque increment by (1 - alpha) once the spin has a sign. Damping
// per pebble instead would brake the translation by 2 alpha f.
TEST(DampingClump, ActsOnTheClumpTotalsNotOnEachPebble)
{
    const double alpha = 0.3, f = 1e-4, v = 0.05;
    World w;
    w.materials.push_back(test_material());
    add_two_ball_clump(w.balls, w.clumps, Vec3::Zero(), 1e-3, 1.6, Quat::Identity(), 2650.0, 0);
    w.ball_ball_law = BallBallLaw::none;
    set_clump_motion(w.clumps[0], w.balls, Vec3(0, v, 0), Vec3::Zero());
    w.balls[0].applied_force = Vec3(0, f, 0);
    w.balls[1].applied_force = Vec3(0, -f, 0);
    w.settings.local_damping = alpha;
    w.settings.dt_fixed = 1e-4;
    prepare(w);
    Vec3 l_expected = Vec3::Zero();
    for (int n = 0; n < 300; ++n) {
        const Clump& c = w.clumps[0];
        Vec3 torque = Vec3::Zero();
        for (BallId p : c.pebbles) torque += (w.balls[p].position - c.position).cross(w.balls[p].applied_force);
        for (int d = 0; d < 3; ++d) {
            const double s = (c.spin[d] > 0.0) - (c.spin[d] < 0.0);
            const double kick = n == 0 ? 0.5 * w.settings.dt : w.settings.dt;
            l_expected[d] += kick * (torque[d] - alpha * std::abs(torque[d]) * s);
        }
        advance(w);
    }
    EXPECT_NEAR(w.clumps[0].velocity.y(), v, 1e-15 * v);   // zero total force: V untouched
    EXPECT_LT((w.clumps[0].angular_momentum - l_expected).norm(), 1e-12 * l_expected.norm());
    EXPECT_GT(w.energy.damping, 0.0);
}

}  // namespace
}  // namespace adem
