// Walls: plane and cylinder contact, reaction force, moving platen (theory.md §0.2, §1.1).
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace adem {
namespace {

constexpr double radius = 1e-3;
constexpr double e_c = 1e8;
constexpr double inf = std::numeric_limits<double>::infinity();

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// Several separated balls pressed into one oblique plane with different overlaps and
// sliding velocities: the wall's reaction is minus the sum of the forces on the balls
// (Newton's third law, stage 4), and each normal part is K_n delta (theory.md §1.2).
TEST(WallPlane, ReactionEqualsSumOfBallForces)
{
    const Vec3 normal = Vec3(0.3, -0.2, 1.0).normalized();
    const Vec3 t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
    std::vector<Vec3> x;
    std::vector<double> overlaps;
    for (int i = 0; i < 5; ++i) {
        overlaps.push_back(1e-6 * radius * (i + 1));
        x.push_back((3.0 * radius * i) * t1 + (radius - overlaps.back()) * normal);
    }
    for (double k_w : {inf, 2e5}) {
        World w = test::world_from_positions(x, radius, test::material(2650.0, e_c, 2.5, 0.4));
        w.walls.push_back(test::plane(Vec3::Zero(), normal, 0.4, k_w, k_w));
        for (std::size_t i = 0; i < x.size(); ++i) w.balls[i].velocity = 1e-3 * (t1 * i - t2);
        w.settings.dt_fixed = 1e-9;
        prepare(w);
        advance(w);
        Vec3 sum = Vec3::Zero();
        double normal_sum = 0.0;
        const double k_n = series(4.0 * radius * e_c, k_w);   // ball spring and wall spring in series
        for (std::size_t i = 0; i < x.size(); ++i) {
            sum += w.force[i];
            const double delta = radius - (w.balls[i].position - w.walls[0].point).dot(normal);
            normal_sum += k_n * delta;
            EXPECT_LE(rel(w.force[i].dot(normal), k_n * delta), 1e-10) << i;   // total form F_n = K_n U_n
        }
        EXPECT_LE((w.walls[0].force + sum).norm(), 1e-14 * sum.norm());   // round-off of 5 sums
        EXPECT_LE(rel(-w.walls[0].force.dot(normal), normal_sum), 1e-10);
        EXPECT_GT((w.walls[0].force - w.walls[0].force.dot(normal) * normal).norm(), 0.0);   // friction present
    }
}

// A ball inside a cylinder (mould) of inner radius R_c, its centre at radial distance
// R_c - R + delta: force K_n delta radially inward, no torque (theory.md §0.2).
TEST(WallCylinder, InnerContactPushesRadiallyInward)
{
    const Vec3 axis = Vec3(0.1, 1.0, -0.3).normalized();
    const Vec3 origin(0.01, -0.02, 0.005);
    const double r_c = 10.0 * radius;
    const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    for (double k_w : {inf, 4.0 * radius * e_c})
        for (double angle : {0.0, 1.0, 2.5, 4.0}) {
            const Vec3 radial = std::cos(angle) * e1 + std::sin(angle) * e2;
            const double delta = 2e-6 * radius;
            const Vec3 c = origin + 0.7 * radius * axis + (r_c - radius + delta) * radial;
            World w = test::world_from_positions({c}, radius, test::material(2650.0, e_c, 2.5, 0.5));
            w.walls.push_back(test::cylinder(origin, axis, r_c, 0.5, k_w, k_w));
            w.settings.dt_fixed = 1e-9;
            prepare(w);
            advance(w);
            const double k_n = series(4.0 * radius * e_c, k_w);
            // the loads refer to the current position (the ball may have moved by ~dt^2 F/m)
            const Vec3 rel_x = w.balls[0].position - origin;
            const Vec3 rad = rel_x - rel_x.dot(axis) * axis;
            const double overlap = radius - (r_c - rad.norm());
            EXPECT_LE(rel(overlap, delta), 1e-6);
            const Vec3 want = -k_n * overlap * rad.normalized();
            EXPECT_LE((w.force[0] - want).norm(), 1e-9 * want.norm()) << angle;   // delta known to ~1e-10 rel
            EXPECT_LE(w.moment[0].norm(), 1e-12 * want.norm() * radius);         // central force
            EXPECT_LE((w.walls[0].force + w.force[0]).norm(), 1e-15 * want.norm());
        }
}

// A ball between a fixed plane (z = 0, normal +z) and a platen (z = 2R, normal -z)
// moving down at v. With the ball started at v/2 (the particular solution), each
// contact closes by v t / 2 and the force is K_series v t, K_series = K_n / 2
// (two equal contacts in series), at every step: the central difference is exact
// for motion linear in time.
TEST(WallPlaten, MovingPlatenCompressesBallAtSeriesStiffness)
{
    for (double k_w : {inf, 4.0 * radius * e_c}) {
        World w = test::world_from_positions({Vec3(0, 0, radius)}, radius, test::material(2650.0, e_c, 2.5, 0.3));
        w.walls.push_back(test::plane(Vec3::Zero(), Vec3::UnitZ(), 0.3, k_w, k_w));
        w.walls.push_back(test::plane(Vec3(0, 0, 2.0 * radius), -Vec3::UnitZ(), 0.3, k_w, k_w));
        const double v = 1e-3;
        w.walls[1].velocity = Vec3(0, 0, -v);
        w.balls[0].velocity = Vec3(0, 0, -0.5 * v);
        const double k_n = series(4.0 * radius * e_c, k_w);
        const double k_series = series(k_n, k_n);
        w.settings.dt_fixed = 0.05 * std::sqrt(w.balls[0].mass / (2.0 * k_n));
        prepare(w);
        double worst = 0.0;
        for (int n = 0; n < 400; ++n) {
            advance(w);
            const double want = k_series * v * w.time;
            worst = std::max(worst, std::abs(w.walls[1].force.z() - want) / want);
            EXPECT_LE(std::abs(w.walls[0].force.z() + want), 1e-9 * want) << n;   // bottom pushed down
        }
        EXPECT_LE(worst, 1e-9);   // positions ~ R, overlap ~ 1e-3 R: ~1e-13 / 1e-3 round-off
        EXPECT_LE(std::abs(w.force[0].z()), 1e-9 * k_series * v * w.time);   // ball in equilibrium
    }
}

// Started from rest instead, the ball oscillates about the quasi-static path with
// amplitude (v/2)/omega', omega' = sqrt(2 K_n / m): |F - K_series v t| <= K_n v / (2 omega').
TEST(WallPlaten, BallFromRestOscillatesAboutTheSeriesPath)
{
    World w = test::world_from_positions({Vec3(0, 0, radius)}, radius, test::material(2650.0, e_c, 2.5, 0.3));
    w.walls.push_back(test::plane(Vec3::Zero(), Vec3::UnitZ(), 0.3));
    w.walls.push_back(test::plane(Vec3(0, 0, 2.0 * radius), -Vec3::UnitZ(), 0.3));
    const double v = 1e-3;
    w.walls[1].velocity = Vec3(0, 0, -v);
    const double k_n = 4.0 * radius * e_c;
    const double omega = std::sqrt(2.0 * k_n / w.balls[0].mass);
    w.settings.dt_fixed = 0.01 / omega;
    prepare(w);
    double worst = 0.0;
    for (int n = 0; n < 2000; ++n) {
        advance(w);
        worst = std::max(worst, std::abs(w.walls[1].force.z() - 0.5 * k_n * v * w.time));
    }
    const double amp = k_n * 0.5 * v / omega;
    EXPECT_LE(worst, amp * 1.01);   // discrete amplitude error (omega dt)^2/8, plus contact onset
    EXPECT_GE(worst, amp * 0.95);   // the oscillation is really there (3 periods sampled)
}

}  // namespace
}  // namespace adem
