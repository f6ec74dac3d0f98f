// Every shipped scene runs through `asphalt-dem run`, writes its HDF5, CSV and XDMF,
// and its history matches the closed form the scene's header comment states.
#include "support/cli.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <sstream>

namespace adem {
namespace {

using test::Columns;

Columns run_scene(const std::string& name) { return test::run_shipped_scene(name); }

// The two-ball scenes share: R = 1 mm, E_bar = 1e9 Pa, n_bar = 2.5, lambda = 0.5 (theory.md §2.1).
constexpr double radius = 1.0e-3, k_nb = 1.0e9 / (2.0 * radius), k_sb = k_nb / 2.5, r_bar = 0.5e-3;
const double area = std::numbers::pi * r_bar * r_bar, inertia = area * r_bar * r_bar / 4.0, polar = 2.0 * inertia;
constexpr double round_off = 1e-9;   // 1500 increments summed: ~1e-13 relative; 1e-9 per theory.md §3

TEST(SceneTwoBall, StretchGivesTensionKnbADelta)
{
    const Columns h = run_scene("two_ball_stretch");
    const double delta = 1.0e-3 * h.at("time").back();   // 1 mm/s; theory.md §3 (a)
    EXPECT_NEAR(h.at("bond.0-1.force_n").back(), -k_nb * area * delta, round_off * k_nb * area * delta);
    EXPECT_NEAR(h.at("bond.0-1.sigma_max").back(), k_nb * delta, round_off * k_nb * delta);
}

TEST(SceneTwoBall, CoRotationGivesExactShear)
{
    const Columns h = run_scene("two_ball_shear");
    const double phi = 1.0e-3 * h.at("time").back(), d = 2.0 * radius;   // theory.md §3 (b)
    // F_s = -K_sb A d phi (t x n) with t = y, n = x: along +z.
    EXPECT_NEAR(h.at("bond.0-1.force_s_z").back(), k_sb * area * d * phi, round_off * k_sb * area * d * phi);
    EXPECT_NEAR(h.at("bond.0-1.tau_max").back(), k_sb * d * phi, round_off * k_sb * d * phi);
}

TEST(SceneTwoBall, CounterRotationGivesPureBending)
{
    const Columns h = run_scene("two_ball_bending");
    const double theta = 2.0 * 1.0e-3 * h.at("time").back();   // theory.md §3 (c), rho_a = rho_b
    EXPECT_NEAR(h.at("bond.0-1.moment_s_y").back(), -k_nb * inertia * theta, round_off * k_nb * inertia * theta);
    EXPECT_NEAR(h.at("bond.0-1.sigma_max").back(), k_nb * r_bar * theta, round_off * k_nb * r_bar * theta);
    EXPECT_EQ(h.at("bond.0-1.force_s_z").back(), 0.0);
}

TEST(SceneTwoBall, TwistGivesKsbJPhi)
{
    const Columns h = run_scene("two_ball_twist");
    const double phi = 1.0e-3 * h.at("time").back();   // theory.md §3 (d)
    EXPECT_NEAR(h.at("bond.0-1.moment_n").back(), -k_sb * polar * phi, round_off * k_sb * polar * phi);
    EXPECT_NEAR(h.at("bond.0-1.tau_max").back(), k_sb * r_bar * phi, round_off * k_sb * r_bar * phi);
}

TEST(SceneTwoBall, CompressionAddsContactAndBond)
{
    const Columns h = run_scene("two_ball_compression");
    const double delta = 1.0e-3 * h.at("time").back();   // theory.md §3 (f): K_n = 2 R E_c
    const double k_n = 2.0 * radius * 1.0e9;
    // Contact load on ball 0 along x: -(K_n + K_nb A) delta.
    const double expected = -(k_n + k_nb * area) * delta;
    EXPECT_NEAR(h.at("ball.0.force_x").back(), expected, round_off * std::abs(expected));
}

TEST(SceneTwoBall, BreaksWithinOneStepOfDeltaStar)
{
    const Columns h = run_scene("two_ball_break");
    // delta* = sigma_c / K_nb = 2 um at 1 mm/s and 1 us steps: step 2000 (theory.md §3, C3.6).
    const double step_star = (1.0e6 / k_nb) / 1.0e-3 / 1.0e-6;
    const auto& steps = h.at("step");
    const auto& broken = h.at("bonds_broken");
    double first_broken = -1;
    for (std::size_t k = 0; k < steps.size(); ++k)
        if (broken[k] > 0) { first_broken = steps[k]; break; }
    // History every 10 steps: the first row showing it is within 10 steps after the break step.
    EXPECT_GE(first_broken, step_star - 1);
    EXPECT_LE(first_broken, step_star + 10);
    double last_force = 0.0;   // the force carried in the last recorded row before breaking
    for (std::size_t k = 0; k < steps.size() && broken[k] == 0; ++k) last_force = h.at("bond.0-1.force_n")[k];
    EXPECT_NEAR(-last_force, 1.0e6 * area, 11 * k_nb * area * 1e-9);   // F* within the 10-step history gap
}

TEST(SceneCantilever, DynamicRelaxationReachesTheDiscreteStaticDeflection)
{
    const Columns h = run_scene("cantilever");
    // theory.md §4.2 with m = 9, P = 4 mN, R_bar = R: bending + shear parts.
    const double p = 4.0e-3, m = 9.0, r_bar1 = radius;
    const double i1 = std::numbers::pi * std::pow(r_bar1, 4) / 4.0, a1 = std::numbers::pi * r_bar1 * r_bar1;
    const double delta = p * radius * radius * m * (4 * m * m - 1) / (3 * k_nb * i1) + m * p / (k_sb * a1);
    EXPECT_NEAR(h.at("ball.9.position_y").back(), delta, 1e-3 * delta);   // C4.8 tolerance
    const double root_moment = p * radius * (2 * 10 - 3);                  // theory.md §4.3
    EXPECT_NEAR(h.at("bond.0-1.moment_s_z").back(), root_moment, 1e-3 * root_moment);
}

// The leapfrog meets a force that switches on and off inside a step: each switch
// misplaces at most k (v dt)^2 / 2 of energy, so |e - 1| and |dE/E| stay below 2 (w dt)^2
// with w^2 = k/m* (here 4 R E_c / m for the head-on pair and for the rigid wall alike).
double impact_tolerance(const Columns& h)
{
    const double dt = h.at("time")[1] - h.at("time")[0];
    const double mass = 2650.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
    const double omega = std::sqrt(4.0 * radius * 1.0e9 / mass);
    return 2.0 * std::pow(omega * dt, 2);
}

TEST(SceneImpact, HeadOnIsElasticAndConservesEnergy)
{
    const Columns h = run_scene("normal_impact");
    const double tol = impact_tolerance(h);
    const auto& ke = h.at("kinetic_energy");
    EXPECT_NEAR(ke.back(), ke.front(), tol * ke.front());
    EXPECT_NEAR(h.at("ball.0.velocity_x").back(), -1.0, tol);   // restitution 1
    EXPECT_NEAR(h.at("ball.1.velocity_x").back(), 1.0, tol);
    EXPECT_NEAR(h.at("ball.0.position_x").back() + h.at("ball.1.position_x").back(), 2.1e-3, 1e-15);   // momentum
}

TEST(SceneImpact, WallBounceReversesVelocity)
{
    const Columns h = run_scene("wall_impact");
    const double tol = impact_tolerance(h);
    EXPECT_NEAR(h.at("ball.0.velocity_z").back(), 1.0, tol);
    EXPECT_NEAR(h.at("kinetic_energy").back(), h.at("kinetic_energy").front(), tol * h.at("kinetic_energy").front());
}

TEST(SceneImpact, ObliqueSlidingImpulseIsFrictionTimesNormal)
{
    const Columns h = run_scene("oblique_impact");
    const double tol = impact_tolerance(h);
    // Sliding throughout: J_t = mu J_n = 0.1 * 2 m v_n, so v_x drops by 0.2 m/s, and the
    // friction torque spins the ball about +y to 5 J_t / (2 m R) = 0.5 / R. The torque arm is
    // R - U_n/2 (mid-overlap contact point, theory.md §0.2): the spin is short by up to
    // U_max / (2R) = v_n / (2 R w) = 8.3e-4, hence 1e-3 relative on the spin.
    EXPECT_NEAR(h.at("ball.0.velocity_x").back(), 0.8, 0.2 * tol + 1e-12);
    EXPECT_NEAR(h.at("ball.0.spin_y").back(), 0.5 / radius, 1e-3 * 0.5 / radius);
    EXPECT_LT(h.at("ball.0.spin_y").back(), 0.5 / radius);   // the shorter arm can only lose spin
}

TEST(SceneDefault, BondedBlockCompressionWritesResults)
{
    const Columns h = run_scene("bonded_block_compression");
    // Newton's third law at quasi-static rate: the platens carry equal and opposite loads
    // once the wave has crossed (here: final rows, within 5 % at 10 mm/s with alpha_d = 0.7).
    const double top = h.at("wall.top.force_z").back(), bottom = h.at("wall.bottom.force_z").back();
    EXPECT_GT(top, 0.0);
    EXPECT_NEAR(-bottom, top, 0.05 * top);
}

TEST(SceneUnstable, StopsWithAMessageAndWritesNothing)
{
    const auto dir = test::scratch_dir("scene_unstable");
    const auto scene = test::source_path("verification/scenes/unstable_time_step.toml");
    const test::CliResult r = test::run_cli("run '" + scene.string() + "' -o out", dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("energy blow-up"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ball 0"), std::string::npos) << r.output;
    EXPECT_EQ(test::list_files(dir), "");
}

}  // namespace
}  // namespace adem
