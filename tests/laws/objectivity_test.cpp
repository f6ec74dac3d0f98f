// Objectivity of the laws (theory.md §0.3-0.4): C1.4 rigid rotation carries the
// stored in-plane vectors with second-order accuracy and keeps their length;
// C2.4 swapping the roles of a and b gives the same loads on each physical ball.
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"
#include "support/law_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace adem {
namespace {

using test::rel;

constexpr double dt = 1.0e-5;   // [s]

// Pair geometry shared by the rigid-rotation tests: oblique normal, unequal balls, overlap.
struct RotationSetup {
    double r_a = 1.0e-3, r_b = 2.5e-3, delta = 2.0e-5;
    Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
    Vec3 x_a = Vec3(1e-3, 2e-3, -1e-3);
    Vec3 x_b() const { return x_a + (r_a + r_b - delta) * n; }
    Vec3 centre = Vec3(-2e-3, 0.5e-3, 1e-3);   // common rotation point, off the pair
    // Axis with components along n and in the plane (along n alone the carry is exact).
    Vec3 axis_dir = (n + 0.9 * n.unitOrthogonal() + 0.4 * n.cross(n.unitOrthogonal())).normalized();
    Vec3 axis() const { return axis_dir; }
};

struct RotationOutcome {
    double error = 0.0;        // |w(N) - R(Phi) w(0)| / |w(0)|, worst stored vector
    double norm_drift = 0.0;   // max_k ||w(k)| - |w(0)|| / |w(0)|
    double velocity = 0.0;     // max_k |V| at the contact point [m/s]
    double spin = 0.0;         // max_k |omega_a - omega_b| [rad/s]
    double scalar_drift = 0.0; // bond: max change of F_n, M_n relative to their size
};

// Rotate the pair rigidly by phi [rad] about the setup's axis in `steps` steps.
template <class Law>
RotationOutcome rotate(const RotationSetup& su, const typename Law::Params& p, typename Law::State s,
                       double phi, int steps)
{
    const Vec3 omega = (phi / (steps * dt)) * su.axis();
    const Eigen::AngleAxisd total(phi, su.axis());
    const typename Law::State s0 = s;
    RotationOutcome out;
    auto vectors = [](const typename Law::State& st) {
        if constexpr (requires { st.shear_force; }) return std::vector<Vec3>{st.shear_force};
        else return std::vector<Vec3>{st.force_s, st.moment_s};
    };
    const std::vector<Vec3> w0 = vectors(s0);
    for (int k = 1; k <= steps; ++k) {
        const test::PairKinematics kin = test::rigid_rotation_step(su.x_a, su.x_b(), su.centre, omega, k, dt);
        const ContactGeometry g = test::geometry_of(kin, su.r_a, su.r_b);
        out.velocity = std::max(out.velocity, g.relative_velocity.norm());
        out.spin = std::max(out.spin, g.relative_spin.norm());
        s = Law::update(p, s, g, dt).state;
        const std::vector<Vec3> w = vectors(s);
        for (std::size_t i = 0; i < w.size(); ++i)
            out.norm_drift = std::max(out.norm_drift, std::abs(w[i].norm() - w0[i].norm()) / w0[i].norm());
        if constexpr (requires { s.moment_n; })
            out.scalar_drift = std::max({out.scalar_drift, rel(s.force_n, s0.force_n, std::abs(s0.force_n)),
                                         rel(s.moment_n, s0.moment_n, std::abs(s0.moment_n))});
    }
    const std::vector<Vec3> w = vectors(s);
    for (std::size_t i = 0; i < w.size(); ++i)
        out.error = std::max(out.error, rel(w[i], total * w0[i], w0[i].norm()));
    return out;
}

// Observed order from errors at N and 2N.
double order(double e_n, double e_2n) { return std::log2(e_n / e_2n); }

template <class Law>
void expect_second_order_carry(const RotationSetup& su, const typename Law::Params& p,
                               const typename Law::State& s0, double l_scale)
{
    const double phi = 1.0;   // theory.md §0.4, C1.4: Phi = 1 rad
    std::vector<double> errors;
    for (int steps : {16, 32, 64, 128, 256}) {
        const RotationOutcome o = rotate<Law>(su, p, s0, phi, steps);
        errors.push_back(o.error);
        // exact swing and twist rotations: |w| kept to round-off, ~ steps * eps
        EXPECT_LT(o.norm_drift, 1e-12) << steps;
        // omega x (x_c - x_a) - omega x (x_c - x_b) = 0: round-off, eps |omega| (|x - centre| + R)
        EXPECT_LT(o.velocity, 1e-14 * (phi / (steps * dt)) * l_scale) << steps;
        EXPECT_EQ(o.spin, 0.0);
        EXPECT_LT(o.scalar_drift, 1e-10) << steps;   // V ~ round-off: F_n, M_n unchanged
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
        EXPECT_GE(order(errors[i], errors[i + 1]), 1.9) << i;   // theory.md §0.4: order 2.00 observed
        EXPECT_LE(order(errors[i], errors[i + 1]), 2.1) << i;   // and not better: the test sees the error
    }
    ::testing::Test::RecordProperty("error_N16", std::to_string(errors.front()));
    ::testing::Test::RecordProperty("error_N256", std::to_string(errors.back()));
    ::testing::Test::RecordProperty("order_last", std::to_string(order(errors[3], errors[4])));
}

TEST(ObjectivityRigidRotation, ContactShearForceTurnsWithThePairC14)
{
    const RotationSetup su;
    const LinearContact::Params p{2e6, 8e5, 0.5};
    Vec3 f_s = su.n.unitOrthogonal() + 0.3 * su.n.cross(su.n.unitOrthogonal());
    f_s *= 0.6 * p.mu * p.k_n * su.delta / f_s.norm();   // inside the Coulomb cone: no slip
    expect_second_order_carry<LinearContact>(su, p, {f_s, su.n}, 8e-3);
}

TEST(ObjectivityRigidRotation, BondForceAndMomentTurnWithThePairC14)
{
    const RotationSetup su;
    const ParallelBond::Params p = parallel_bond_params(2e9, 2.5, 0.8, su.r_a, su.r_b, 1e30, 1e30);
    ParallelBond::State s;
    const Vec3 e1 = su.n.unitOrthogonal(), e2 = su.n.cross(e1);
    const double f = p.k_n * p.area * 1e-6;   // loads of order a micrometre of displacement
    s.normal = su.n;
    s.force_n = -0.7 * f;
    s.force_s = f * (0.4 * e1 - 0.9 * e2);
    s.moment_n = 0.3 * f * p.radius;
    s.moment_s = f * p.radius * (-0.8 * e1 + 0.2 * e2);
    expect_second_order_carry<ParallelBond>(su, p, s, 8e-3);
}

TEST(ObjectivityRigidRotation, AxisAlongOrAcrossTheNormalIsCarriedExactly)
{
    // Swing (axis across n) and twist (axis along n) are each exact rotations: the
    // only error of the carry is the splitting of a general rotation into the two.
    const LinearContact::Params p{2e6, 8e5, 0.5};
    for (int along = 0; along < 2; ++along) {
        RotationSetup su;
        su.axis_dir = along ? su.n : Vec3(su.n.unitOrthogonal());
        const Vec3 e1 = su.n.unitOrthogonal();
        const Vec3 f_s = 0.6 * p.mu * p.k_n * su.delta * (e1 + 0.5 * su.n.cross(e1)).normalized();
        const RotationOutcome o = rotate<LinearContact>(su, p, {f_s, su.n}, 1.0, 16);
        EXPECT_LT(o.error, 1e-13) << (along ? "along n" : "across n");   // round-off of 16 rotations
        EXPECT_LT(o.norm_drift, 1e-13);
    }
}

// The cheaper carry of [contacts] shear_carry = "project" (theory.md §0.4, last paragraph):
// F_s projected onto the new plane, as LAMMPS's gran/hooke/history does. Measured and
// reported, and held to what the projection must do:
//   pure swing (axis across n): the direction follows to first order, the length shrinks by
//       cos(theta) per step at most: error and length loss fall as 1/N (order 1);
//   pure twist (axis along n): the projection sees no change at all, so the twist Phi is
//       lost whole: error |R(Phi) w - w| / |w| = 2 sin(Phi/2), at every N;
//   the general axis of the C1.4 setup: the error does not fall with N (order ~0).
struct ProjectedLinear : LinearContact {
    static Result update(const Params& p, const State& s, const ContactGeometry& g, double dt)
    {
        return LinearContact::update<Carry::project>(p, s, g, dt);
    }
};

TEST(ObjectivityRigidRotation, ProjectedCarryIsFirstOrderAcrossTheNormalAndLosesTheTwist)
{
    const LinearContact::Params p{2e6, 8e5, 0.5};
    const double phi = 1.0;
    const auto shear_of = [&](const RotationSetup& su) {   // across the swing axis: the length is lost fastest
        const Vec3 axis_in_plane = su.axis_dir - su.axis_dir.dot(su.n) * su.n;
        const Vec3 dir = axis_in_plane.norm() > 0.0 ? Vec3(su.n.cross(axis_in_plane).normalized()) : Vec3(su.n.unitOrthogonal());
        return Vec3(0.6 * p.mu * p.k_n * su.delta * dir);
    };
    RotationSetup across, along, general;
    across.axis_dir = across.n.unitOrthogonal();
    along.axis_dir = along.n;
    std::vector<double> e_across, e_general;
    for (int steps : {16, 32, 64, 128, 256}) {
        const RotationOutcome a = rotate<ProjectedLinear>(across, p, {shear_of(across), across.n}, phi, steps);
        const RotationOutcome t = rotate<ProjectedLinear>(along, p, {shear_of(along), along.n}, phi, steps);
        const RotationOutcome g = rotate<ProjectedLinear>(general, p, {shear_of(general), general.n}, phi, steps);
        e_across.push_back(a.error);
        e_general.push_back(g.error);
        EXPECT_LE(a.norm_drift, phi * phi / (2.0 * steps)) << steps;   // (cos theta)^N >= 1 - Phi^2 / (2N)
        EXPECT_NEAR(t.error, 2.0 * std::sin(0.5 * phi), 1e-12) << steps;   // the twist lost whole
        std::printf("projected carry, %3d steps of Phi = 1 rad: error across n %.3e, along n %.3e, general %.3e\n",
                    steps, a.error, t.error, g.error);
    }
    for (std::size_t i = 0; i + 1 < e_across.size(); ++i) {
        EXPECT_GE(order(e_across[i], e_across[i + 1]), 0.9) << i;   // first order ...
        EXPECT_LE(order(e_across[i], e_across[i + 1]), 1.1) << i;   // ... and not the exact carry's second
        EXPECT_LT(std::abs(order(e_general[i], e_general[i + 1])), 0.2) << i;   // no convergence with N
    }
    EXPECT_GT(e_general.back(), 0.1);   // a tenth of the stored force turned wrong, at any N
    ::testing::Test::RecordProperty("projected_error_general_N256", std::to_string(e_general.back()));
    ::testing::Test::RecordProperty("projected_order_across_last", std::to_string(order(e_across[3], e_across[4])));
}

// ---------------------------------------------------------------- C2.4

struct PhysicalBall {
    double radius;
    BodyMotion m;
};

// Loads on the two physical balls from one ordering of the pair (bond + contact).
struct Ordering {
    bool swapped;
    LinearContact::State contact;
    ParallelBond::State bond;
    test::BallLoads step(const PhysicalBall& p0, const PhysicalBall& p1, const LinearContact::Params& cp,
                         const ParallelBond::Params& bp)
    {
        const PhysicalBall& a = swapped ? p1 : p0;
        const PhysicalBall& b = swapped ? p0 : p1;
        const ContactGeometry g = ball_ball_geometry(a.m, a.radius, b.m, b.radius);
        const LinearContact::Result rc = LinearContact::update(cp, contact, g, dt);
        const ParallelBond::Result rb = ParallelBond::update(bp, bond, g, dt);
        contact = rc.state;
        bond = rb.state;
        EXPECT_TRUE(rc.active);
        EXPECT_FALSE(rb.broken);
        test::BallLoads l = test::loads_on_balls(g, rc.force_on_a + rb.force_on_a, rc.couple_on_a + rb.couple_on_a);
        if (swapped) l = {l.force_b, l.moment_b, l.force_a, l.moment_a};   // back to (ball 0, ball 1)
        return l;
    }
};

TEST(ObjectivitySwap, ExchangingAAndBGivesTheSameLoadsOnEachBallC24)
{
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto random_vec = [&]() { return Vec3(u(rng), u(rng), u(rng)); };
    for (double ratio : {1.0, 10.0, 0.1}) {
        const double r0 = 1.0e-3, r1 = ratio * r0, r_min = std::min(r0, r1);
        const double delta = 0.01 * r_min;
        const Vec3 n0 = random_vec().normalized();
        PhysicalBall b0{r0, {random_vec() * 1e-3, Vec3::Zero(), Vec3::Zero()}};
        PhysicalBall b1{r1, {b0.m.centre + (r0 + r1 - delta) * n0, Vec3::Zero(), Vec3::Zero()}};
        const LinearContact::Params cp =
            linear_contact_params(ball_springs(r0, 5e8, 2.5, 0.3), ball_springs(r1, 5e8, 2.5, 0.3));
        const ParallelBond::Params bp = parallel_bond_params(2e9, 2.5, 0.7, r0, r1, 1e30, 1e30);
        Ordering forward{false, {}, {}}, backward{true, {}, {}};
        const int steps = 60;
        // Random velocities: tangential travel 0.03 d, normal travel 0.3 delta over the run;
        // random spins of 0.05 rad over the run (slip and the carry both exercised).
        const double d = r0 + r1, v_t = 0.03 * d / (steps * dt), v_n = 0.3 * delta / (steps * dt);
        const double w = 0.05 / (steps * dt);
        double err_f = 0.0, err_m = 0.0, f_scale = 0.0, m_scale = 0.0;
        for (int k = 0; k < steps; ++k) {
            for (PhysicalBall* b : {&b0, &b1}) {
                const Vec3 n = (b1.m.centre - b0.m.centre).normalized();
                Vec3 v = v_t * random_vec();
                v += (v_n * u(rng) - v.dot(n)) * n;
                b->m.velocity = 0.5 * v;
                b->m.spin = w * random_vec();
                b->m.centre += dt * b->m.velocity;   // central difference: x^k = x^{k-1} + dt v^{k-1/2}
            }
            const test::BallLoads lf = forward.step(b0, b1, cp, bp);
            const test::BallLoads lb = backward.step(b0, b1, cp, bp);
            f_scale = std::max(f_scale, lf.force_a.norm());
            m_scale = std::max(m_scale, lf.moment_a.norm());
            err_f = std::max({err_f, (lf.force_a - lb.force_a).norm(), (lf.force_b - lb.force_b).norm()});
            err_m = std::max({err_m, (lf.moment_a - lb.moment_a).norm(), (lf.moment_b - lb.moment_b).norm()});
        }
        // theory.md §0.3: identical to round-off; accumulated over 60 steps, ~1e-14
        EXPECT_LT(err_f, 1e-10 * f_scale) << "ratio " << ratio;
        EXPECT_LT(err_m, 1e-10 * m_scale) << "ratio " << ratio;
        EXPECT_GT(f_scale, 0.0);
    }
}

}  // namespace
}  // namespace adem
