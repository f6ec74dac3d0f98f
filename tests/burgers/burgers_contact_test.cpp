// The Burger's point contact (src/laws/burgers_contact.hpp; theory.md §5 per channel):
// elastic limit = linear contact, normal channel under a constant approach rate
// (F = v Phi, order 2), shear channel (constants / n_b), unloading that cannot pull,
// Coulomb slip, memory dropped on separation; through the engine, creep of a ball
// pressed by a constant force (u = F0 J(t)); the scene keys and their errors.
#include "engine/step.hpp"
#include "io/scene.hpp"
#include "laws/burgers_contact.hpp"
#include "support/burgers_support.hpp"
#include "support/scene_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace adem {
namespace {

using test::BurgersClosedForm;
using test::BurgersConstants;
using test::rel;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double r_a = 1.0e-3, r_b = 1.5e-3;   // [m]
constexpr double n_b = 2.5;                    // normal-to-shear ratio [-]

// A mastic contact: K_m = 1e5 N/m, tau_m = 2 s, tau_k = 0.5 s, K_k = K_m / 2.
const BurgersConstants normal_ch = test::burgers_from_times(1.0e5, 2.0, 0.5, 0.5);
const BurgersConstants shear_ch = normal_ch.scaled(1.0 / n_b);   // theory.md §6.1 ratio rule, computed here

BurgersContact::Params contact(const BurgersConstants& c, double mu)
{
    return burgers_contact_params(c.params(), n_b, mu);
}

test::TwoBalls two_balls(double gap = 0.0)
{
    const Vec3 n = Vec3(1.0, 2.0, -0.5).normalized();
    return {r_a, r_b, gap, n, n.cross(Vec3::UnitZ()).normalized()};
}

// Normal force history under approach at speed v [m/s] from touching (gap 0 at t = 0).
std::vector<double> approach_forces(const BurgersContact::Params& p, double v, double dt, int steps)
{
    const test::TwoBalls balls = two_balls();
    const test::TwoBallIncrements inc{-v * dt};
    const auto run = test::drive<BurgersContact>(
        p, {}, r_a, r_b, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, steps, dt);
    std::vector<double> f;
    for (const auto& s : run) f.push_back(s.result.force_n);
    return f;
}

TEST(BurgersContactElastic, LockedDashpotsAreTheLinearContact)
{
    // C_m = C_k = inf: the channel is the spring K_m (theory.md §5.3), so the contact must
    // equal the linear contact with k_n = K_m, k_s = K_m / n_b through approach, rolling of A
    // (shear at the contact point), co-rotation (carry, theory.md §0.4) and slip.
    // Tolerance 1e-12: the normal channel sums increments, N = 400 round-offs of 1e-16.
    const BurgersConstants locked{normal_ch.k_m, inf, normal_ch.k_k, inf};
    const double mu = 0.3, dt = 1.0e-3;
    const BurgersContact::Params pb = contact(locked, mu);
    const LinearContact::Params pl{normal_ch.k_m, normal_ch.k_m / n_b, mu};
    const test::TwoBalls balls = two_balls();
    // Approach for 200 steps while rolling (F_s / F_n = 0.2 < mu: stick), then hold the
    // overlap while rolling on, so slip sets in part-way (near step 300). A also twists about
    // n, so the stored shear vectors are carried (theory.md §0.4).
    const auto motion = [&](int k) {
        const double approach = k <= 200 ? 2.0e-8 : 0.0;
        const test::TwoBallIncrements inc{-approach, 0.0, 0.0, 1.0e-4, 1.0e-5};
        return test::two_ball_kinematics(balls, -2.0e-8 * std::min(k, 200), inc, dt);
    };
    const auto b = test::drive<BurgersContact>(pb, {}, r_a, r_b, motion, 400, dt);
    const auto l = test::drive<LinearContact>(pl, {}, r_a, r_b, motion, 400, dt);
    ASSERT_EQ(b.size(), l.size());
    const double scale = l.back().result.force_on_a.norm();
    double worst = 0.0;
    int sliding = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
        worst = std::max(worst, rel(b[k].result.force_on_a, l[k].result.force_on_a, scale));
        EXPECT_EQ(b[k].result.sliding, l[k].result.sliding) << "step " << k + 1;
        sliding += l[k].result.sliding;
    }
    std::printf("elastic limit vs linear contact: %.2e over %zu steps (%d sliding)\n", worst, b.size(), sliding);
    EXPECT_LT(worst, 1.0e-12);
    EXPECT_GT(sliding, 0);   // the case reaches slip
    EXPECT_LT(sliding, static_cast<int>(b.size()));
}

TEST(BurgersContactNormal, ConstantApproachRateFollowsVPhiAtOrderTwo)
{
    // theory.md §5.2 C5.3: F_n = v Phi(t); kinks on step boundaries, so order 2 (§5.4).
    const BurgersClosedForm cf(normal_ch);
    const double v = 1.0e-6, t_end = 4.0;   // [m/s], [s] = 2 tau_m
    double err[2];
    for (int level = 0; level < 2; ++level) {
        const double dt = 2.0e-2 / (1 << level);   // tau_k / 25, / 50
        const int steps = static_cast<int>(std::lround(t_end / dt));
        const auto f = approach_forces(contact(normal_ch, 0.5), v, dt, steps);
        err[level] = 0.0;
        for (int k = 1; k <= steps; ++k)
            err[level] = std::max(err[level], rel(f[k - 1], v * cf.ramp(k * dt), v * normal_ch.c_m));
    }
    const double order = test::observed_order(err[0], err[1]);
    std::printf("normal channel, constant approach: error %.2e, %.2e; order %.3f\n", err[0], err[1], order);
    EXPECT_NEAR(order, 2.0, 0.2);                 // the measured order within +-0.2 of 2
    EXPECT_LT(err[1], 0.6 * std::pow(2.0e-2 / 2 / 0.5, 2));   // ~0.6 (dt/tau)^2 of max|F| (benchmarks/README.md), tau = tau_k
}

TEST(BurgersContactShear, ConstantRollingRateFollowsVPhiOfTheShearChannel)
{
    // Overlap held, A spins about t at omega: the contact point slides at v_s = omega (r_a - U/2)
    // (theory.md §0.3 arm), so |F_s| = v_s Phi_s(t) with the shear constants = normal / n_b.
    // mu huge: no slip. Tolerance: the order-2 error 0.6 (dt/tau_k)^2 of v_s C_m,s.
    const BurgersClosedForm cf(shear_ch);
    const double overlap = 1.0e-6, omega = 1.0e-3, dt = 1.0e-2, t_end = 4.0;
    const test::TwoBalls balls = two_balls(-overlap);
    const test::TwoBallIncrements inc{0.0, 0.0, 0.0, 0.0, omega * dt};
    const int steps = static_cast<int>(std::lround(t_end / dt));
    const auto run = test::drive<BurgersContact>(
        contact(normal_ch, 1.0e9), {}, r_a, r_b, [&](int k) { return test::two_ball_step(balls, inc, k, dt); },
        steps, dt);
    const double v_s = omega * (r_a - 0.5 * overlap);
    double worst = 0.0;
    for (int k = 1; k <= steps; ++k)
        worst = std::max(worst, rel(run[k - 1].result.state.shear.force.norm(), v_s * cf.ramp(k * dt), v_s * shear_ch.c_m));
    std::printf("shear channel, constant rolling: error %.2e\n", worst);
    EXPECT_LT(worst, 0.6 * std::pow(dt / 0.5, 2));
    // With the normal constants instead (a missing / n_b), the force would be n_b = 2.5 times larger.
    EXPECT_GT(v_s * cf.ramp(t_end) * n_b - run.back().result.state.shear.force.norm(), 0.5 * v_s * cf.ramp(t_end));
}

TEST(BurgersContactNormal, UnloadingAtTheSameRateCannotPull)
{
    // Approach at v for t1, withdraw at v (theory.md §5.2): the channel alone would give
    // F = v [Phi(t) - 2 Phi(t - t1)], zero at t0 in (t1, 2 t1), tensile after. The contact
    // follows it up to t0 and then carries nothing (no tension) until it separates at 2 t1,
    // when its memory is dropped. Tolerance before t0: order-2 error 0.6 (dt/tau_k)^2.
    const BurgersClosedForm cf(normal_ch);
    const double v = 1.0e-6, t1 = 2.0, dt = 1.0e-2;
    const oracle::BurgersConstants o{normal_ch.k_m, normal_ch.c_m, normal_ch.k_k, normal_ch.c_k};
    const double t0 = oracle::zero_force_time(o, t1);
    ASSERT_GT(t0, t1);
    ASSERT_LT(t0, 2.0 * t1);
    const test::TwoBalls balls = two_balls();
    const int n1 = static_cast<int>(std::lround(t1 / dt)), steps = 2 * n1 + 20;
    BurgersContact::State s;
    const BurgersContact::Params p = contact(normal_ch, 0.5);
    double worst_before = 0.0, worst_after = 0.0, overlap_at_t0 = 0.0;
    for (int k = 1; k <= steps; ++k) {
        const double stretch_total = k <= n1 ? -v * dt * k : -v * dt * (2 * n1 - k);   // - overlap
        const double inc = k <= n1 ? -v * dt : v * dt;
        const ContactGeometry g =
            test::geometry_of(test::two_ball_kinematics(balls, stretch_total, {inc}, dt), r_a, r_b);
        const BurgersContact::Result r = BurgersContact::update(p, s, g, dt);
        s = r.state;
        const double t = k * dt;
        EXPECT_GE(r.force_n, 0.0) << "step " << k;
        if (t < t0 - dt) worst_before = std::max(worst_before, rel(r.force_n, cf.ramp_unload_force(v, t1, t), v * normal_ch.c_m));
        if (t > t0 + dt && k < 2 * n1) {
            worst_after = std::max(worst_after, std::abs(r.force_n));
            EXPECT_TRUE(r.active);
            if (overlap_at_t0 == 0.0) overlap_at_t0 = g.overlap;
        }
        if (k > 2 * n1) {
            EXPECT_FALSE(r.active) << "step " << k;
            EXPECT_TRUE(r.state.normal_dir.isZero());   // memory dropped on separation
        }
    }
    std::printf("unloading: error before t0 = %.4f s: %.2e; |F| after t0: %.1e N (overlap %.2e m left)\n", t0,
                worst_before, worst_after, overlap_at_t0);
    EXPECT_LT(worst_before, 0.6 * std::pow(dt / 0.5, 2));
    EXPECT_EQ(worst_after, 0.0);        // exactly zero: the clamp, not a small tension
    EXPECT_GT(overlap_at_t0, 0.0);     // the balls still overlap when the force vanishes
}

TEST(BurgersContactNormal, PulledPastZeroForceTheChannelRecoversFreeUntilTheSurfaceMeetsIt)
{
    // Approach at v for t1, then pull A back in one step to an overlap U1 that the channel,
    // once free of force, reaches only by recovering (theory.md §20.1-20.2). Exactly: at the
    // pull F drops to 0; the Maxwell dashpot stands still at u_d = U0 - F0/K_m - u_k0 (it moves
    // only under force); the Kelvin element recovers as u_k0 exp(-(t - t1)/tau_k); its free end
    // u_d + u_k meets the surface at t* = t1 + tau_k ln(u_k0 / (U1 - u_d)) = t1 + tau_k ln 2 for
    // U1 = u_d + u_k0 / 2. A channel that kept moving under the unclipped (tensile) force, or
    // whose dashpot took up the pull, carries force again at once.
    // Tolerances: the pull is a one-step ramp, during which the Kelvin element still feels
    // about F0/2 and the dashpot moves h F0/C_m: u_k is off by at most g F0 = h F0/(C_k + K_k h)
    // (h = dt/2), and t* by the time the Kelvin element needs to recover that and the dashpot's
    // move, both bounded below by a margin of 2 dt.
    const BurgersConstants& c = normal_ch;
    const double v = 1.0e-6, t1 = 2.0, dt = 1.0e-3;
    const int n1 = static_cast<int>(std::lround(t1 / dt));
    const BurgersContact::Params p = contact(c, 0.5);
    const test::TwoBalls balls = two_balls();
    BurgersContact::State s;
    double overlap = 0.0;
    const auto step = [&](double next_overlap) {
        const ContactGeometry g = test::geometry_of(
            test::two_ball_kinematics(balls, -next_overlap, {-(next_overlap - overlap)}, dt), r_a, r_b);
        overlap = next_overlap;
        const BurgersContact::Result r = BurgersContact::update(p, s, g, dt);
        s = r.state;
        return r;
    };
    for (int k = 1; k <= n1; ++k) step(v * dt * k);
    const double u0 = overlap, f0 = s.normal.force, uk0 = s.normal.u_kelvin;
    const double ud0 = u0 - f0 / c.k_m - uk0;   // the Maxwell dashpot's share of the overlap
    ASSERT_GT(f0, 0.0);
    ASSERT_GT(uk0, 0.0);
    ASSERT_GT(ud0, 0.0);
    const double u1 = ud0 + 0.5 * uk0;           // below the spring's unloaded length u0 - F0/K_m
    const double t_star = t1 + c.tau_k() * std::log(uk0 / (u1 - ud0));
    const double h = 0.5 * dt, g_f0 = h * f0 / (c.c_k + c.k_k * h);
    double t_meet = -1.0, worst_uk = 0.0;
    for (int k = n1 + 1; k <= n1 + static_cast<int>(std::lround(3.0 * c.tau_k() / dt)); ++k) {
        const BurgersContact::Result r = step(u1);
        if (r.force_n > 0.0) {
            t_meet = k * dt;
            break;
        }
        EXPECT_EQ(r.force_n, 0.0) << "step " << k;
        EXPECT_GT(r.state.gap, 0.0) << "step " << k;
        EXPECT_TRUE(r.active);
        worst_uk = std::max(worst_uk, std::abs(r.state.normal.u_kelvin - uk0 * std::exp(-(k * dt - t1) / c.tau_k())));
    }
    const double dt_bound = 2.0 * dt + c.tau_k() * 2.0 * g_f0 / (u1 - ud0) + (h * f0 / c.c_m) / (u1 - ud0) * c.tau_k();
    std::printf("pulled past zero: F0 %.4e N, u_k0 %.4e m, u_d %.4e m; t* %.4f s, met at %.4f s (bound %.1e s); "
                "u_k error %.2e m (bound %.2e m)\n",
                f0, uk0, ud0, t_star, t_meet, dt_bound, worst_uk, 2.0 * g_f0);
    ASSERT_GT(t_meet, 0.0) << "the surface never met the channel again";
    EXPECT_NEAR(t_meet, t_star, dt_bound);
    EXPECT_LT(worst_uk, 2.0 * g_f0);
    EXPECT_GT(t_meet - t1, 100.0 * dt);          // the free recovery is resolved, not one step
}

TEST(BurgersContactSlip, WhileSlidingTheKelvinElementFeelsTheCarriedForce)
{
    // Overlap held with an elastic normal channel (C_m = C_k = inf: F_n = K_m U), A spinning
    // about t so that the contact slides; the shear channel is a Burger's one. Once sliding, the
    // shear force is the constant mu F_n, and the Kelvin element under a constant force F_c
    // follows u_k(t) = F_c/K_k + (u_k(t_s) - F_c/K_k) exp(-(t - t_s)/tau_k) (theory.md §5.1),
    // which the trapezoidal update reproduces to (dt/tau_k)^2/(12e) of the decaying amplitude
    // (theory.md §5.4, error size). One fed by the unclipped force creeps further.
    const double mu = 0.2, dt = 1.0e-2, overlap = 1.0e-6;
    BurgersContact::Params p = contact(normal_ch, mu);
    p.normal = {normal_ch.k_m, inf, normal_ch.k_k, inf};
    const BurgersConstants sc = shear_ch;
    const test::TwoBalls balls = two_balls(-overlap);
    const test::TwoBallIncrements inc{0.0, 0.0, 0.0, 0.0, 1.0e-3 * dt};
    const auto run = test::drive<BurgersContact>(
        p, {}, r_a, r_b, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, 400, dt);
    int first = -1;
    double worst = 0.0, amplitude = 0.0, f_c = 0.0;
    for (int k = 0; k < static_cast<int>(run.size()); ++k) {
        const BurgersContact::Result& r = run[static_cast<std::size_t>(k)].result;
        if (first < 0 && r.sliding) {
            first = k;
            f_c = mu * r.force_n;
            amplitude = r.state.shear.u_kelvin.norm() - f_c / sc.k_k;
            continue;
        }
        if (first < 0) continue;
        ASSERT_TRUE(r.sliding) << "step " << k;
        const double t = (k - first) * dt;
        const double exact = f_c / sc.k_k + amplitude * std::exp(-t / sc.tau_k());
        worst = std::max(worst, std::abs(r.state.shear.u_kelvin.norm() - exact));
        EXPECT_LT(r.state.shear.u_kelvin.normalized().cross(r.state.shear.force.normalized()).norm(), 1.0e-12);
    }
    ASSERT_GT(first, 0);
    ASSERT_LT(first, 200);   // the slide covers several tau_k
    // The trapezoid's bound is its leading term, which the worst step reaches; the next term is
    // smaller by a factor dt/tau_k.
    const double bound = std::abs(amplitude) * std::pow(dt / sc.tau_k(), 2) / (12.0 * std::numbers::e)
                             * (1.0 + dt / sc.tau_k())
                       + 1.0e-12 * f_c / sc.k_k;
    std::printf("sliding from step %d: F_c %.3e N, amplitude %.3e m, u_k error %.2e m (bound %.2e m)\n", first, f_c,
                amplitude, worst, bound);
    EXPECT_LT(worst, bound);
}

TEST(BurgersContactSlip, ShearForceIsBoundedByMuTimesTheNormalForce)
{
    // Coulomb (theory.md §1.2): |F_s| <= mu F_n at every step, equality while sliding
    // (to round-off, 1e-14 relative), and sliding sets in as the relaxing F_n falls.
    const double mu = 0.2, dt = 1.0e-2, overlap = 1.0e-6;
    const test::TwoBalls balls = two_balls(-overlap);
    const test::TwoBallIncrements inc{0.0, 0.0, 0.0, 0.0, 1.0e-3 * dt};
    const auto run = test::drive<BurgersContact>(
        contact(normal_ch, mu), {}, r_a, r_b, [&](int k) { return test::two_ball_step(balls, inc, k, dt); }, 400, dt);
    int sliding = 0;
    for (const auto& s : run) {
        const double fs = s.result.state.shear.force.norm(), limit = mu * s.result.force_n;
        EXPECT_LE(fs, limit * (1.0 + 1.0e-14));
        if (s.result.sliding) {
            ++sliding;
            EXPECT_NEAR(fs, limit, 1.0e-14 * limit);
        }
    }
    EXPECT_GT(sliding, 0);
}

TEST(BurgersContactEngine, BallPressedByAConstantForceCreepsAsF0J)
{
    // Ball 0 free, pressed against the fixed ball 1 by F0 (contacts.ball_ball = burgers).
    // Quasi-static creep (theory.md §5.2 C5.1): overlap = F0 J(t). Damped (alpha_d = 0.7),
    // tau_k = 1000 T_n. The damped ball follows its creeping equilibrium like a first-order
    // follower whose time constant is the e-folding time of the damped oscillation,
    // T_n / ln((1 + alpha_d)/(1 - alpha_d)) (log decrement per cycle, theory.md §7.4), and a
    // follower lags a ramp by its time constant: assert the time lag (F0 J - U) / (F0 J')
    // lies in [0, that time] once the start transient has decayed (100 T_n).
    World w;
    w.materials.push_back({"stone", 2650.0, 1.0e9, 2.0, 0.5});
    w.balls.push_back(make_ball(Vec3::Zero(), r_a, 2650.0, 0));
    w.balls.push_back(make_ball(Vec3(r_a + r_b, 0.0, 0.0), r_b, 2650.0, 0));
    w.balls[1].fixed = true;
    const double m = w.balls[0].mass;
    const double t_n = 2.0 * std::numbers::pi * std::sqrt(m / normal_ch.k_m);   // natural period [s]
    const BurgersConstants c = test::burgers_from_times(normal_ch.k_m, 4000.0 * t_n, 1000.0 * t_n, 0.5);
    w.ball_ball_law = BallBallLaw::burgers;
    w.burgers_contact = {c.params(), n_b};
    w.ball_wall_law = false;
    const double f0 = 1.0e-2;   // [N]
    w.balls[0].applied_force = Vec3(f0, 0.0, 0.0);
    w.settings.dt_fixed = 0.05 * t_n;
    w.settings.local_damping = 0.7;
    prepare(w);
    const BurgersClosedForm cf(c);
    const int steps = static_cast<int>(std::lround(3000.0 * t_n / w.settings.dt));
    double lag_min = inf, lag_max = -inf;   // [s]
    for (int k = 1; k <= steps; ++k) {
        advance(w);
        if (w.time < 100.0 * t_n) continue;   // start transient
        const double u = r_a + r_b - (w.balls[1].position - w.balls[0].position).norm();
        const double rate = 1.0 / c.c_m + std::exp(-w.time / c.tau_k()) / c.c_k;   // J'(t) [m/(N s)]
        const double lag = (f0 * cf.creep(w.time) - u) / (f0 * rate);
        lag_min = std::min(lag_min, lag);
        lag_max = std::max(lag_max, lag);
    }
    const double follower = t_n / std::log((1.0 + 0.7) / (1.0 - 0.7));   // [s]
    std::printf("creep through the engine: time lag %.3f to %.3f T_n (bound %.3f T_n)\n", lag_min / t_n,
                lag_max / t_n, follower / t_n);
    ASSERT_EQ(w.burgers_contacts.size(), 1u);
    EXPECT_GE(lag_min, 0.0);   // the damped creep lags, never leads
    EXPECT_LT(lag_max, follower);
    // The creep is real: the overlap more than doubled from the instantaneous F0 / K_m.
    EXPECT_GT(cf.creep(w.time) * c.k_m, 2.0);
}

// ---- the scene keys ------------------------------------------------------------------------
const std::string scene_text = R"(
[scene]
name = "burgers_contact_case"
[run]
steps = 10
dt = 1.0e-6
[materials.stone]
density = 2650.0
contact_modulus = 1.0e9
stiffness_ratio = 2.0
friction = 0.4
[[balls]]
position = [0.0, 0.0, 0.0]
radius = 1.0e-3
material = "stone"
[[balls]]
position = [2.0e-3, 0.0, 0.0]
radius = 1.0e-3
material = "stone"
fixed = true
[contacts]
ball_ball = "burgers"
[contacts.burgers]
k_maxwell = 1.0e5
c_maxwell = 2.0e5
k_kelvin = 5.0e4
c_kelvin = 2.5e4
shear_ratio = 2.5
)";

using test::problems_of;

std::string edited(const std::string& from, const std::string& to)
{
    std::string s = scene_text;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    return s;
}

TEST(BurgersContactInput, TheSceneBuildsTheContactWithTheBallsFriction)
{
    Scene s = parse_scene(scene_text, "case.toml");
    prepare(s.world);
    ASSERT_EQ(s.world.burgers_contacts.size(), 1u);
    EXPECT_TRUE(s.world.contacts.empty());   // the linear set is not built
    const BurgersContact::Params& p = s.world.burgers_contacts[0].params;
    EXPECT_EQ(p.normal.c_maxwell, 2.0e5);
    EXPECT_EQ(p.shear.k_kelvin, 5.0e4 / 2.5);
    EXPECT_EQ(p.mu, 0.4);
}

TEST(BurgersContactInput, BadOrMissingConstantsAreOneClearProblemEach)
{
    struct Case {
        std::string from, to, field;
    };
    const Case cases[] = {
        {"k_maxwell = 1.0e5", "k_maxwell = -1.0e5", "contacts.burgers.k_maxwell"},
        {"c_maxwell = 2.0e5", "c_maxwell = 0.0", "contacts.burgers.c_maxwell"},
        {"k_kelvin = 5.0e4\n", "", "contacts.burgers.k_kelvin"},
        {"c_kelvin = 2.5e4", "c_kelvin = nan", "contacts.burgers.c_kelvin"},
        {"shear_ratio = 2.5", "shear_ratio = 0.0", "contacts.burgers.shear_ratio"},
        {"[contacts.burgers]", "[contacts.burger]", "contacts.burger"},
        {"ball_ball = \"burgers\"", "ball_ball = \"linear\"", "contacts.burgers"},
    };
    for (const Case& c : cases) {
        const auto problems = problems_of(edited(c.from, c.to));
        ASSERT_FALSE(problems.empty()) << c.to;
        bool named = false;
        for (const Problem& p : problems) named = named || p.field.find(c.field) != std::string::npos;
        EXPECT_TRUE(named) << c.to << ": first problem " << problems[0].field;
    }
    // The table is required with the law.
    std::string missing = scene_text.substr(0, scene_text.find("[contacts.burgers]"));
    const auto problems = problems_of(missing);
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problems[0].field.find("contacts.burgers"), std::string::npos) << problems[0].field;
}

}  // namespace
}  // namespace adem
