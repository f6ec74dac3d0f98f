// Linear contact law as a pure update (theory.md §1; seed Eqs. 1, 3):
// C1.1 stiffness, C1.2 normal overlap, C1.3 co-rotation slip, C1.5 wall drag,
// first touch and separation, extremes (§10), check().
#include "laws/linear_contact.hpp"
#include "support/law_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adem {
namespace {

using test::rel;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double e_c = 5.0e8;   // contact modulus [Pa]
constexpr double dt = 1.0e-6;   // any dt: the laws see increments only [s]

LinearContact::Params pair_params(double r_a, double r_b, double n, double f)
{
    return linear_contact_params(ball_springs(r_a, e_c, n, f), ball_springs(r_b, e_c, n, f));
}

// ---------------------------------------------------------------- C1.1

TEST(ContactStiffness, BallSpringsAreFourRadiusModulusAndRatio)
{
    for (double r : {1.0e-4, 2.0e-3, 0.05})
        for (double n : {1.0, 2.5, 100.0}) {
            const BallSprings s = ball_springs(r, e_c, n, 0.4);
            // seed Eqs. 1, 3; one multiplication and one division: round-off 1e-16
            EXPECT_LT(rel(s.k_n, 4.0 * r * e_c, 4.0 * r * e_c), 1e-15);
            EXPECT_LT(rel(s.k_s, 4.0 * r * e_c / n, 4.0 * r * e_c / n), 1e-15);
            EXPECT_EQ(s.friction, 0.4);
        }
}

TEST(ContactStiffness, SeriesOfUnequalBallsBothWays)
{
    const double r = 2.0e-3;
    for (double ratio : {1.0, 10.0, 0.1})
        for (double n : {1.0, 2.5, 100.0}) {
            const double r_a = r, r_b = ratio * r;
            // theory.md §1.1: K_n = k_a k_b / (k_a + k_b) = 4 E_c R_a R_b / (R_a + R_b)
            const double k_n = 4.0 * e_c * r_a * r_b / (r_a + r_b);
            const LinearContact::Params ab = pair_params(r_a, r_b, n, 0.5);
            const LinearContact::Params ba = pair_params(r_b, r_a, n, 0.5);
            EXPECT_LT(rel(ab.k_n, k_n, k_n), 1e-12);          // C1.1, round-off of a few operations
            EXPECT_LT(rel(ab.k_s, k_n / n, k_n / n), 1e-12);  // same n on both balls: K_s = K_n / n
            EXPECT_EQ(ab.k_n, ba.k_n);                        // series is symmetric, bit for bit
            EXPECT_EQ(ab.k_s, ba.k_s);
        }
}

TEST(ContactStiffness, SeriesShearWithDifferentRatiosAndSmallerFriction)
{
    const double r_a = 1.0e-3, r_b = 1.0e-2, n_a = 1.5, n_b = 40.0;
    const LinearContact::Params p = linear_contact_params(ball_springs(r_a, e_c, n_a, 0.7),
                                                          ball_springs(r_b, e_c, n_b, 0.2));
    // k_s = 4 E R / n per ball in series: 4 E R_a R_b / (n_b R_a + n_a R_b)
    const double k_s = 4.0 * e_c * r_a * r_b / (n_b * r_a + n_a * r_b);
    EXPECT_LT(rel(p.k_s, k_s, k_s), 1e-12);   // round-off
    EXPECT_EQ(p.mu, 0.2);                      // theory.md §1.2: mu = min(f_a, f_b)
}

TEST(ContactStiffness, EqualBallsGiveTwoRadiusModulus)
{
    for (double r : {1.0e-4, 2.0e-3, 0.05}) {
        const LinearContact::Params p = pair_params(r, r, 2.5, 0.5);
        EXPECT_LT(rel(p.k_n, 2.0 * r * e_c, 2.0 * r * e_c), 1e-12);   // theory.md §1.1, round-off
    }
}

TEST(ContactStiffness, WallInSeriesAndRigidWall)
{
    const double r = 2.0e-3, n = 2.5;
    const BallSprings ball = ball_springs(r, e_c, n, 0.6);
    const double k_b = 4.0 * r * e_c;
    const double k_w = 1.7e6, k_ws = 0.9e6;
    const LinearContact::Params finite = linear_contact_params(ball, {k_w, k_ws, 0.3});
    EXPECT_LT(rel(finite.k_n, k_b * k_w / (k_b + k_w), finite.k_n), 1e-12);             // series
    EXPECT_LT(rel(finite.k_s, (k_b / n) * k_ws / (k_b / n + k_ws), finite.k_s), 1e-12);
    EXPECT_EQ(finite.mu, 0.3);                                                          // min(f, f_w)
    const LinearContact::Params rigid = linear_contact_params(ball, {inf, inf, 0.9});
    EXPECT_EQ(rigid.k_n, k_b);           // theory.md §1.1: k^w = inf gives the ball's spring exactly
    EXPECT_EQ(rigid.k_s, k_b / n);
    EXPECT_EQ(rigid.mu, 0.6);
    // A rigid wall doubles the stiffness seen against an equal ball (theory.md §1.1).
    EXPECT_LT(rel(rigid.k_n, 2.0 * pair_params(r, r, n, 0.6).k_n, rigid.k_n), 1e-12);
}

// ---------------------------------------------------------------- C1.2

TEST(ContactNormal, ObliqueOverlapPushesAApartWithoutCouple)
{
    const Vec3 n = Vec3(1.0, -2.0, 0.7).normalized();
    const Vec3 x_a(0.3e-3, -0.1e-3, 0.2e-3);
    for (double ratio : {1.0, 10.0, 0.1}) {
        const double r_a = 2.0e-3, r_b = ratio * r_a;
        const double delta = 0.01 * std::min(r_a, r_b);
        const LinearContact::Params p = pair_params(r_a, r_b, 2.5, 0.5);
        BodyMotion a{x_a, Vec3::Zero(), Vec3::Zero()};
        BodyMotion b{x_a + (r_a + r_b - delta) * n, Vec3::Zero(), Vec3::Zero()};
        const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
        const LinearContact::Result res = LinearContact::update(p, {}, g, dt);
        const Vec3 f = -p.k_n * delta * n;   // theory.md §1.2, C1.2
        // overlap from positions: cancellation in d - R_a - R_b costs eps d / delta ~ 2e-14
        EXPECT_LT(rel(res.force_on_a, f, f.norm()), 1e-12);
        EXPECT_LT(rel(res.force_n, p.k_n * delta, p.k_n * delta), 1e-12);
        EXPECT_TRUE(res.active);
        EXPECT_FALSE(res.sliding);
        EXPECT_EQ(res.couple_on_a, Vec3::Zero());
        const test::BallLoads l = test::loads_on_balls(g, res.force_on_a, res.couple_on_a);
        // lever arm parallel to F: torque is round-off of a cross product, eps |arm| |F|
        EXPECT_LT(l.moment_a.norm(), 1e-14 * r_a * f.norm());
        EXPECT_LT(l.moment_b.norm(), 1e-14 * r_b * f.norm());
        EXPECT_EQ(l.force_b, -res.force_on_a);
    }
}

TEST(ContactNormal, GapGivesNoForce)
{
    const LinearContact::Params p = pair_params(1e-3, 1e-3, 2.5, 0.5);
    test::TwoBalls balls{1e-3, 1e-3, 1e-9};
    const ContactGeometry g = test::geometry_of(test::two_ball_step(balls, {}, 0, dt), 1e-3, 1e-3);
    const LinearContact::Result res = LinearContact::update(p, {{1.0, 2.0, 3.0}, Vec3::UnitX()}, g, dt);
    EXPECT_FALSE(res.active);
    EXPECT_EQ(res.force_on_a, Vec3::Zero());
    EXPECT_EQ(res.state.shear_force, Vec3::Zero());
}

// ---------------------------------------------------------------- C1.3

// Elastic-perfectly-plastic closed form of theory.md §1.3 along the loading
// direction s = -(t x n): each leg adds K_s d dphi and is clipped to +-mu K_n delta.
struct CoRotationCase {
    double r_a, r_b, n, f;
};

// Runs load (+phi_1), reverse (-2 phi_1), reload (+phi_1) in `steps` steps per phi_1 and
// returns the largest error of F_s against the closed form, relative to max(F_max, K_s d phi_1).
double co_rotation_cycle_error(const CoRotationCase& c, int steps, bool& all_finite, int& wrong_sliding)
{
    const LinearContact::Params p = pair_params(c.r_a, c.r_b, c.n, c.f);
    const double delta = 0.005 * std::min(c.r_a, c.r_b);
    const test::TwoBalls balls{c.r_a, c.r_b, -delta, Vec3(0.6, 0.0, 0.8), Vec3(0.0, 1.0, 0.0)};
    const double d = balls.distance();
    const double f_max = c.f * p.k_n * delta;
    // phi_1 such that a ball pair with f = 0.5 slips at 1/2.37 of the first leg
    const double phi_1 = 2.37 * 0.5 * p.k_n * delta / (p.k_s * d);
    const double dphi = phi_1 / steps;
    const Vec3 s_dir = -balls.tangent.cross(balls.normal);
    const double scale = std::max(f_max, p.k_s * d * phi_1);

    LinearContact::State s;
    double along = 0.0, err = 0.0;   // closed-form component along s_dir
    all_finite = true;
    wrong_sliding = 0;
    const int legs[3] = {steps, -2 * steps, steps};
    for (int leg : legs) {
        const double sign = leg > 0 ? 1.0 : -1.0;
        test::TwoBallIncrements inc;
        inc.co_rotation = sign * dphi;
        for (int k = 0; k < std::abs(leg); ++k) {
            const ContactGeometry g = test::geometry_of(test::two_ball_step(balls, inc, 0, dt), c.r_a, c.r_b);
            const LinearContact::Result r = LinearContact::update(p, s, g, dt);
            s = r.state;
            const double trial = along + sign * p.k_s * d * dphi;   // theory.md §1.3
            along = std::clamp(trial, -f_max, f_max);
            err = std::max(err, rel(r.state.shear_force, along * s_dir, scale));
            all_finite = all_finite && r.force_on_a.allFinite() && r.state.shear_force.allFinite();
            if (std::abs(std::abs(trial) - f_max) > 1e-9 * scale && r.sliding != (std::abs(trial) > f_max))
                ++wrong_sliding;
        }
    }
    return err;
}

TEST(ContactShear, CoRotationSlipBackOffAndReverseSlip)
{
    for (double f : {0.0, 0.5, 10.0}) {
        bool finite;
        int wrong_sliding;
        const double err = co_rotation_cycle_error({2e-3, 2e-3, 2.5, f}, 200, finite, wrong_sliding);
        // C1.3 to 1e-10: collinear increments, exact piecewise-linear law; round-off ~ steps * eps
        EXPECT_LT(err, 1e-10) << "f = " << f;
        EXPECT_EQ(wrong_sliding, 0) << "f = " << f;
    }
}

TEST(ContactShear, ZeroFrictionGivesExactlyZeroShear)
{
    const LinearContact::Params p = pair_params(2e-3, 2e-3, 2.5, 0.0);
    const test::TwoBalls balls{2e-3, 2e-3, -1e-5};
    test::TwoBallIncrements inc;
    inc.co_rotation = 1e-3;
    inc.a_rotation = 2e-3;
    inc.twist = 1e-3;
    const auto run = test::drive<LinearContact>(
        p, {}, 2e-3, 2e-3, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, 50, dt);
    for (const auto& st : run) {
        EXPECT_EQ(st.result.state.shear_force, Vec3::Zero());   // theory.md §1.2: f = 0, F_s == 0
        EXPECT_TRUE(st.result.active);
    }
}

// ---------------------------------------------------------------- C1.5

TEST(ContactWall, SlidingWallDragsBallUpToFrictionLimit)
{
    const double r = 2.0e-3, n = 2.5, delta = 1.0e-5, u = 0.05;
    const Vec3 normal = Vec3(0.0, 0.3, -1.0).normalized();   // ball centre -> wall
    const Vec3 t = normal.unitOrthogonal();                   // wall moves along t
    for (double k_w : {1.7e6, inf})
        for (double f_w : {0.0, 0.3, 10.0}) {
            const LinearContact::Params p = linear_contact_params(ball_springs(r, e_c, n, 10.0),
                                                                  {k_w, k_w / 2.0, f_w});
            const double f_max = f_w * p.k_n * delta;
            // duration: K_s u t reaches 2.37 x the limit of f_w = 0.3
            const int steps = 300;
            const double t_end = 2.37 * 0.3 * p.k_n * delta / (p.k_s * u);
            const double h = t_end / steps;
            const BodyMotion ball{Vec3(1e-3, 2e-3, 3e-3), Vec3::Zero(), Vec3::Zero()};
            LinearContact::State s;
            double err = 0.0;
            for (int k = 1; k <= steps; ++k) {
                const ContactGeometry g = ball_surface_geometry(ball, r, normal, r - delta, u * t);
                const LinearContact::Result res = LinearContact::update(p, s, g, h);
                s = res.state;
                const double drag = std::min(p.k_s * u * k * h, f_max);   // theory.md §1.3, C1.5
                const Vec3 f = -p.k_n * delta * normal + drag * t;         // pushed off the wall, dragged along
                err = std::max(err, rel(res.force_on_a, f, p.k_n * delta));
            }
            // round-off of `steps` collinear increments and of h = R - delta
            EXPECT_LT(err, 1e-10) << "k_w = " << k_w << ", f_w = " << f_w;
            if (f_w == 0.0) {
                EXPECT_EQ(s.shear_force, Vec3::Zero());
            }
        }
}

// ---------------------------------------------------------------- memory

TEST(ContactMemory, ForceIsContinuousAtFirstTouch)
{
    const double r = 2e-3, v = 0.1, omega = 20.0;   // one shear increment below mu F_n
    const LinearContact::Params p = pair_params(r, r, 2.5, 0.5);
    const test::TwoBalls balls{r, r, 3.6 * v * dt};   // touches 0.4 of a step into step 4
    test::TwoBallIncrements inc;
    inc.stretch = -v * dt;       // approach
    inc.a_rotation = omega * dt; // and shear at the contact
    const auto run = test::drive<LinearContact>(
        p, {}, r, r, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, 6, dt);
    for (int k = 0; k < 3; ++k) {
        EXPECT_FALSE(run[k].result.active);
        EXPECT_EQ(run[k].result.force_on_a, Vec3::Zero());
    }
    const LinearContact::Result& first = run[3].result;
    const double overlap = 0.4 * v * dt;
    ASSERT_TRUE(first.active);
    // The jump is K_n times the overlap reached inside one step, never the approach before touch.
    EXPECT_LT(rel(first.force_n, p.k_n * overlap, p.k_n * overlap), 1e-9);   // cancellation eps d / overlap ~ 2e-11
    EXPECT_LE(first.force_n, p.k_n * v * dt);
    // Shear memory starts at touch: one increment K_s rho omega dt, capped by mu F_n.
    const double one = p.k_s * run[3].geometry.branch_a.norm() * omega * dt;
    ASSERT_LT(one, p.mu * first.force_n);
    EXPECT_LT(rel(first.state.shear_force.norm(), one, one), 1e-9);   // as above
    EXPECT_FALSE(first.sliding);
}

TEST(ContactMemory, SeparationDropsShearMemory)
{
    const double r = 2e-3, delta = 1e-5;
    const LinearContact::Params p = pair_params(r, r, 2.5, 0.5);
    const test::TwoBalls balls{r, r, -delta};
    test::TwoBallIncrements load;
    load.co_rotation = 1e-4;
    auto run = test::drive<LinearContact>(
        p, {}, r, r, [&](int k) { return test::two_ball_step(balls, load, k, dt); }, 10, dt);
    const LinearContact::State loaded = run.back().result.state;
    ASSERT_GT(loaded.shear_force.norm(), 0.0);
    // Apart for one step (gap delta), then back at the old overlap with no shear motion.
    const test::TwoBalls apart{r, r, delta};
    const LinearContact::Result away =
        LinearContact::update(p, loaded, test::geometry_of(test::two_ball_step(apart, {}, 0, dt), r, r), dt);
    EXPECT_FALSE(away.active);
    EXPECT_EQ(away.state.shear_force, Vec3::Zero());   // theory.md §1.2: reset to 0
    EXPECT_EQ(away.state.normal, Vec3::Zero());
    const LinearContact::Result back =
        LinearContact::update(p, away.state, test::geometry_of(test::two_ball_step(balls, {}, 0, dt), r, r), dt);
    EXPECT_TRUE(back.active);
    EXPECT_EQ(back.state.shear_force, Vec3::Zero());
}

// ---------------------------------------------------------------- extremes, theory.md §10

TEST(ContactExtremes, StiffnessRatioSizeRatioFrictionSweep)
{
    for (double n : {1.0, 2.5, 10.0, 100.0})
        for (double ratio : {1.0, 10.0, 0.1})
            for (double f : {0.0, 0.05, 0.5, 10.0}) {
                bool finite;
                int wrong_sliding;
                const double err = co_rotation_cycle_error({2e-3, ratio * 2e-3, n, f}, 64, finite, wrong_sliding);
                EXPECT_TRUE(finite);
                EXPECT_LT(err, 1e-10) << "n " << n << " ratio " << ratio << " f " << f;   // as C1.3
                EXPECT_EQ(wrong_sliding, 0);
            }
}

// ---------------------------------------------------------------- check()

TEST(ContactCheck, RejectsZeroNegativeAndNonFiniteNamingTheField)
{
    const LinearContact::Params good{1e6, 4e5, 0.5};
    EXPECT_TRUE(LinearContact::check(good).empty());
    EXPECT_TRUE(LinearContact::check({1e6, 4e5, 0.0}).empty());   // frictionless is valid
    struct Bad {
        LinearContact::Params p;
        const char* field;
    };
    std::vector<Bad> bad;
    for (double v : {0.0, -1.0, nan, inf}) {
        bad.push_back({{v, 4e5, 0.5}, "k_n"});
        bad.push_back({{1e6, v, 0.5}, "k_s"});
    }
    for (double v : {-0.1, nan, inf}) bad.push_back({{1e6, 4e5, v}, "mu"});
    for (const Bad& b : bad) {
        const std::vector<Problem> probs = LinearContact::check(b.p);
        ASSERT_EQ(probs.size(), 1u) << b.field;
        EXPECT_EQ(probs[0].field, b.field);
        EXPECT_FALSE(probs[0].allowed.empty());
    }
    EXPECT_EQ(LinearContact::check({0.0, -1.0, nan}).size(), 3u);   // every problem, not the first
}

}  // namespace
}  // namespace adem
