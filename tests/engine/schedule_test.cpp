// Timed changes (engine/schedule.hpp): a change applies at the first step boundary at or
// after its time, as the motion over the coming step (prescribed balls, walls) or the load
// at that boundary (applied loads); a reversal on a step boundary keeps the trapezoidal
// Burger's update second order (theory.md §5.2, §5.4, §7.1).
#include "engine/schedule.hpp"
#include "oracles/burgers_closed_form.hpp"
#include "support/burgers_support.hpp"
#include "support/world_support.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>

namespace adem {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Two fixed balls far apart (no contact): the schedule alone moves ball 0.
World two_far_fixed_balls(double dt)
{
    World w = test::world_from_positions({Vec3(0.1, 0.2, 0.3), Vec3(1.0, 0.0, 0.0)}, 1.0e-3,
                                         test::material(2650.0, 1.0e9, 2.0, 0.5));
    for (Ball& b : w.balls) b.fixed = true;
    w.settings.dt_fixed = dt;
    return w;
}

ScheduledChange velocity_change(double time, BallId ball, const Vec3& v)
{
    ScheduledChange c;
    c.time = time;
    c.balls = {ball};
    c.velocity = v;
    return c;
}

// Runs n steps with apply_due before each; returns the step at which each change applied.
std::vector<std::int64_t> run(World& w, Schedule& s, int n)
{
    std::vector<std::int64_t> applied_at;
    for (int k = 0; k < n; ++k) {
        const std::size_t before = s.next;
        apply_due(s, w);
        for (std::size_t j = before; j < s.next; ++j) applied_at.push_back(w.step);
        advance(w);
    }
    return applied_at;
}

// A prescribed ball moves by dt v per step (step.cpp integrate): with the velocity changed
// at t1 = k dt, x^N = x^0 + v0 t1 + v1 (t_N - t1) exactly up to the round-off of N sums.
TEST(ScheduleKink, PrescribedBallFollowsPiecewiseLinearPath)
{
    const double dt = 1.0e-3;
    const int k = 10, n = 25;
    World w = two_far_fixed_balls(dt);
    const Vec3 x0 = w.balls[0].position, v0(1.0e-2, 2.0e-2, 0.0), v1(-3.0e-2, 5.0e-3, 1.0e-2);
    w.balls[0].velocity = v0;
    Schedule s;
    s.changes = {velocity_change(k * dt, 0, v1)};
    prepare(w);
    const auto applied = run(w, s, n);
    ASSERT_EQ(applied.size(), 1u);
    EXPECT_EQ(applied[0], k);
    const Vec3 exact = x0 + v0 * (k * dt) + v1 * ((n - k) * dt);
    // n additions of increments << |x|: each rounds by eps |x|/2; tolerance n eps |x|.
    EXPECT_LT((w.balls[0].position - exact).norm(), n * eps * exact.norm()) << (w.balls[0].position - exact).transpose();
    // The reported velocity of a prescribed ball is the prescribed one (v^n = the motion now).
    EXPECT_EQ(synchronous_velocity(w, 0), v1);
    EXPECT_EQ(w.balls[1].position, Vec3(1.0, 0.0, 0.0));   // not listed: untouched
}

// "At or after": a time between boundaries applies at the next one; a time on a boundary
// applies there although the summed w.time falls short of it by round-off (ten steps of
// 0.1 s sum to 1 - 1.1e-16 s; 1e-9 dt covers it); equal times apply in list order (the last
// one wins).
TEST(ScheduleKink, ChangeAppliesAtTheFirstBoundaryAtOrAfterItsTime)
{
    const double dt = 0.1;
    double summed = 0.0;
    for (int k = 0; k < 10; ++k) summed += dt;
    ASSERT_LT(summed, 1.0);   // the case the tolerance is for
    World w = two_far_fixed_balls(dt);
    const Vec3 x0 = w.balls[0].position, v0(1.0e-2, 0.0, 0.0), v1(0.0, 1.0e-2, 0.0), v2(0.0, 0.0, 1.0e-2),
               v3(-1.0e-2, 0.0, 0.0);
    w.balls[0].velocity = v0;
    Schedule s;
    s.changes = {velocity_change(0.43, 0, v1), velocity_change(1.0, 0, v3), velocity_change(1.0, 0, v2)};
    prepare(w);
    const auto applied = run(w, s, 15);
    ASSERT_EQ(applied.size(), 3u);
    EXPECT_EQ(applied[0], 5);   // ceil(4.3)
    EXPECT_EQ(applied[1], 10);
    EXPECT_EQ(applied[2], 10);
    EXPECT_DOUBLE_EQ(application_time(0.43, dt), 0.5);
    EXPECT_DOUBLE_EQ(application_time(1.0, dt), 1.0);
    const Vec3 exact = x0 + v0 * (5 * dt) + v1 * (5 * dt) + v2 * (5 * dt);
    EXPECT_LT((w.balls[0].position - exact).norm(), 15 * eps * exact.norm());
}

// A wall translates by dt v per step (step.cpp integrate): the same piecewise-linear path.
TEST(ScheduleWall, VelocityChangeMovesTheWallPiecewiseLinearly)
{
    const double dt = 1.0e-3;
    const int k = 7, n = 20;
    World w = two_far_fixed_balls(dt);
    w.walls.push_back(test::plane(Vec3(0.0, 0.0, -0.5), Vec3::UnitZ()));
    const Vec3 p0 = w.walls[0].point, v0(0.0, 0.0, 2.0e-2), v1(1.0e-2, 0.0, -3.0e-2);
    w.walls[0].velocity = v0;
    Schedule s;
    ScheduledChange c;
    c.time = k * dt;
    c.wall = 0;
    c.velocity = v1;
    s.changes = {c};
    prepare(w);
    const auto applied = run(w, s, n);
    ASSERT_EQ(applied.size(), 1u);
    EXPECT_EQ(applied[0], k);
    const Vec3 exact = p0 + v0 * (k * dt) + v1 * ((n - k) * dt);
    EXPECT_LT((w.walls[0].point - exact).norm(), n * eps * exact.norm());
    EXPECT_EQ(w.walls[0].velocity, v1);
}

// A free ball under an applied force F0, changed to F1 at t1 = k dt. Leapfrog with the load
// at t^n (theory.md §7.1, half kick at the start §7.3) is exact for constant acceleration,
// so x^k = x0 + v0 t1 + a0 t1^2/2; the kick at t^k uses the new load, giving, tau = t - t1,
//   x = x^k + tau (v0 + a0 t1) + a1 tau^2/2 + tau dt (a1 - a0)/2.
// With local damping 0 the ledger's damping work stays exactly 0 (theory.md §7.4): the
// net load at t^k is refreshed with the change, not left at F0.
TEST(ScheduleLoad, AppliedForceChangeIsTheLoadAtItsStep)
{
    const double dt = 1.0e-3;
    const int k = 12, n = 30;
    World w = test::world_from_positions({Vec3(0.0, 0.0, 0.0)}, 1.0e-3, test::material(2650.0, 1.0e9, 2.0, 0.5));
    w.settings.dt_fixed = dt;
    w.settings.allow_unstable_dt = true;   // a lone ball: no spring acts, the estimate's k_n never does
    Ball& ball = w.balls[0];
    const Vec3 v0(1.0e-3, 0.0, -2.0e-3), f0(1.0e-6, 0.0, 0.0), f1(-2.0e-6, 3.0e-6, 0.0);
    ball.velocity = v0;
    ball.applied_force = f0;
    const Vec3 a0 = f0 / ball.mass, a1 = f1 / ball.mass;
    Schedule s;
    ScheduledChange c;
    c.time = k * dt;
    c.balls = {0};
    c.force = f1;
    s.changes = {c};
    prepare(w);
    run(w, s, n);
    const double t1 = k * dt, tau = (n - k) * dt;
    const Vec3 xk = v0 * t1 + 0.5 * a0 * t1 * t1;
    const Vec3 exact = xk + tau * (v0 + a0 * t1) + 0.5 * a1 * tau * tau + 0.5 * tau * dt * (a1 - a0);
    // Round-off of n sums of increments of size |exact|/n: tolerance 4 n eps |exact|.
    EXPECT_LT((w.balls[0].position - exact).norm(), 4 * n * eps * exact.norm())
        << (w.balls[0].position - exact).transpose() << "; kick a dt = " << (a1 - a0).norm() * dt * dt;
    EXPECT_EQ(w.energy.damping, 0.0);
    EXPECT_EQ(w.balls[0].applied_force, f1);
}

// Two prescribed balls with a Burger's bond: ball 0 moves away at 1e-6 m/s, reversed at
// t1 = 2 tau_m on a step boundary, to 2 t1. Bond normal force against v [Phi(t) - 2 Phi(t - t1)]
// (theory.md §5.2): max error over the cycle relative to max |F|, at dt, dt/2, dt/4.
// The trapezoidal update is order 2 for piecewise-linear input with kinks on step
// boundaries (theory.md §5.4, C5.5); asserted 2 +- 0.2 (benchmarks/README.md: 2.00).
double load_unload_error(double dt)
{
    World w = test::world_from_positions({Vec3(0.0, 0.0, 0.0), Vec3(2.0e-3, 0.0, 0.0)}, 1.0e-3,
                                         test::material(2650.0, 1.0e9, 2.0, 0.5));
    for (Ball& b : w.balls) b.fixed = true;
    w.settings.dt_fixed = dt;
    BondSpec spec = test::bond_spec(0.0, 2.0, 0.5, 1.0e9, 1.0e9);
    spec.law = BondSpec::Law::burgers_bond;
    spec.burgers = MasticBurgers{1.0e8, 1.0e8, 5.0e7, 2.5e7};   // tau_m = 1 s, tau_k = 0.5 s
    bond_pairs(w, spec, {{0, 1}});
    const double v = -1.0e-6, t1 = 2.0;           // approach rate (separating), reversal time
    w.balls[0].velocity = Vec3(v, 0.0, 0.0);
    Schedule s;
    s.changes = {velocity_change(t1, 0, Vec3(-v, 0.0, 0.0))};
    const auto& p = w.burgers_bonds.at(0).params.normal;
    const oracle::BurgersConstants c{p.k_maxwell, p.c_maxwell, p.k_kelvin, p.c_kelvin};
    prepare(w);
    const int n = static_cast<int>(std::lround(2.0 * t1 / dt));
    double worst = 0.0, peak = 0.0;
    for (int k = 1; k <= n; ++k) {
        apply_due(s, w);
        advance(w);
        const double t = k * dt;
        const double exact = k <= n / 2 ? oracle::ramp_force(c, v, t) : oracle::ramp_unload_force(c, v, t1, t);
        const double f = BurgersBond::loads(w.burgers_bonds.at(0).state).force_n;
        worst = std::max(worst, std::abs(f - exact));
        peak = std::max(peak, std::abs(exact));
    }
    EXPECT_EQ(s.next, 1u);
    EXPECT_GT(peak, 1.0e-2);   // v Phi(t1) = -2.0e-2 N
    return worst / peak;
}

TEST(ScheduleConvergence, BurgersBondLoadUnloadIsSecondOrder)
{
    const double e1 = load_unload_error(1.0 / 50), e2 = load_unload_error(1.0 / 100), e3 = load_unload_error(1.0 / 200);
    const double o1 = test::observed_order(e1, e2), o2 = test::observed_order(e2, e3);
    EXPECT_NEAR(o1, 2.0, 0.2) << "errors " << e1 << " " << e2;
    EXPECT_NEAR(o2, 2.0, 0.2) << "errors " << e2 << " " << e3;
    // The bound of the shipped scene, (dt/tau_m)^2 (benchmarks/README.md: 0.59 (dt/tau_m)^2).
    EXPECT_LT(e3, std::pow(1.0 / 200, 2));
    std::printf("load/unload error dt = tau_m/50, /100, /200: %.4e %.4e %.4e; orders %.4f %.4f\n", e1, e2, e3, o1, o2);
}

}  // namespace
}  // namespace adem
