// The shipped Burger's bond scenes through `asphalt-dem run`: the simulated history against
// the closed forms (adem::oracle) evaluated here from the scene's constants, theory.md §5.2
// and §6.
#include "io/text_file.hpp"
#include "oracles/burgers_closed_form.hpp"
#include "support/cli.hpp"

#include <algorithm>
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

// Constant stretch rate, both balls prescribed, reversed at the same speed at t1 = 2 s by a
// [[schedule]] change on a step boundary: F_n = v Phi(t), then v [Phi(t) - 2 Phi(t - t1)]
// (C5.3, theory.md §5.2). The trapezoidal update is order 2 with error 0.59 (dt/tau_m)^2
// of max |F| over this very cycle (benchmarks/README.md, burgers_bench (a)); dt = tau_m/400,
// tolerance (dt/tau_m)^2.
TEST(BondBurgersScene, RateFollowsLoadUnloadClosedForm)
{
    const Columns h = run_scene("two_ball_burgers_rate");
    const auto& t = h.at("time");
    const auto& f = h.at("bond.0-1.force_n");
    // The scene's moduli: fibres E/(R_a + R_b) on A = pi (0.5 mm)^2 (theory.md §6.2 rule 4).
    const double a_over_l = std::numbers::pi * 0.25e-6 / 2.0e-3;
    const oracle::BurgersMaterial mastic{1.0e8, 1.0e8, 5.0e7, 2.5e7};   // scene [bonds]
    const oracle::BurgersConstants c{mastic.e1 * a_over_l, mastic.eta1 * a_over_l, mastic.e2 * a_over_l,
                                     mastic.eta2 * a_over_l};
    const double v = -1.0e-6, t1 = 2.0, dt = 2.5e-3;   // scene: approach rate, [[schedule]] at, run.dt
    ASSERT_NEAR(t.back(), 2.0 * t1, 1e-9);              // loads to t1, unloads to 2 t1
    std::vector<double> ref(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
        ref[i] = t[i] <= t1 + 0.5 * dt ? oracle::ramp_force(c, v, t[i]) : oracle::ramp_unload_force(c, v, t1, t[i]);
    double peak = 0.0;
    for (double x : ref) peak = std::max(peak, std::abs(x));
    ASSERT_GT(peak, 1.0e-2);   // -2.0e-2 N at t1 (scene header)
    double worst = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) worst = std::max(worst, std::abs(f[i] - ref[i]));
    const double tol = std::pow(dt / 1.0, 2);   // (dt/tau_m)^2, order 2 (theory.md §5.4)
    EXPECT_LT(worst / peak, tol) << "max relative error " << worst / peak;
    // The zero-force time: the simulated crossing (rows one step apart, linear in between)
    // within one step of the closed form's t0, and t0 in (t1, 2 t1) (C5.2b). The force error
    // (< 6.3e-6 peak) over the slope |dF/dt| ~ 2e-2 N/s there moves it by ~1e-8 s << dt.
    const double t0 = oracle::zero_force_time(c, t1);
    std::size_t k = 1;
    while (k < f.size() && !(t[k - 1] > t1 && f[k - 1] < 0.0 && f[k] >= 0.0)) ++k;
    ASSERT_LT(k, f.size()) << "the simulated force never crosses zero after t1";
    const double t0_sim = t[k - 1] + (t[k] - t[k - 1]) * -f[k - 1] / (f[k] - f[k - 1]);
    EXPECT_NEAR(t0_sim, t0, dt) << "closed form t0 = " << t0;
    EXPECT_GT(t0_sim, t1);
    EXPECT_LT(t0_sim, 2.0 * t1);
    EXPECT_GT(f.back(), 0.0);   // compression at zero stretch (Phi concave, theory.md §5.2)
    // The prescribed motion: the stretch -(x_0 - x_0(0)) is -v t, then -v (2 t1 - t), to the
    // round-off of the stretch at t1.
    const auto& x = h.at("ball.0.position_x");
    const double max_stretch = -v * t1;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double stretch = t[i] <= t1 + 0.5 * dt ? -v * t[i] : -v * (2.0 * t1 - t[i]);
        EXPECT_NEAR(-(x[i] - x[0]), stretch, 1e-12 * max_stretch);
    }
}

// The same cycle with per-contact constants of the normal channel in place of the mastic's
// moduli (theory.md §6.2): the bond's normal channel is those constants, whatever its disk, so
// F_n = v Phi(t) with Phi built from them directly. The same times (tau_m = 1 s, tau_k = 0.5 s)
// and K_k/K_m = 0.5 as the mastic's, so the same trapezoidal bound: (dt/tau_m)^2 of max |F|.
TEST(BondBurgersScene, PerContactRateFollowsTheClosedFormOfItsConstants)
{
    std::string scene = read_input_file(test::source_path("verification/scenes/two_ball_burgers_rate.toml"));
    const auto from = scene.find("\nmaxwell_modulus") + 1, to = scene.find("\nstiffness_ratio", from) + 1;
    const std::string mastic = scene.substr(from, to - from);
    ASSERT_NE(mastic.find("kelvin_viscosity"), std::string::npos) << mastic;   // the four lines, nothing else
    scene.replace(scene.find(mastic), mastic.size(),
                  "contact_k_maxwell = 4.0e4\ncontact_c_maxwell = 4.0e4\ncontact_k_kelvin = 2.0e4\n"
                  "contact_c_kelvin = 1.0e4\n");
    const auto dir = test::scratch_dir("scene_per_contact_rate");
    std::ofstream(dir / "per_contact_rate.toml") << scene;
    const test::CliResult r = test::run_cli("run -q per_contact_rate.toml -o out", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Columns h = test::read_history(dir / "out" / "two_ball_burgers_rate.csv");
    const auto& t = h.at("time");
    const auto& f = h.at("bond.0-1.force_n");
    const oracle::BurgersConstants c{4.0e4, 4.0e4, 2.0e4, 1.0e4};   // the constants above, not scaled by A
    const double v = -1.0e-6, t1 = 2.0, dt = 2.5e-3;                 // scene: approach rate, [[schedule]] at, run.dt
    ASSERT_NEAR(t.back(), 2.0 * t1, 1e-9);
    double peak = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double ref = t[i] <= t1 + 0.5 * dt ? oracle::ramp_force(c, v, t[i]) : oracle::ramp_unload_force(c, v, t1, t[i]);
        peak = std::max(peak, std::abs(ref));
        worst = std::max(worst, std::abs(f[i] - ref));
    }
    ASSERT_GT(peak, 1.0e-2);   // v Phi(t1) ~ -2e-2 N: K_m = 4e4 N/m is near the mastic's 3.9e4
    EXPECT_LT(worst / peak, std::pow(dt / 1.0, 2)) << "max relative error " << worst / peak;   // theory.md §5.4
}

// Creep of a free ball under a constant pull F0 (C5.1): stretch = F0 J(t). The sudden load
// rings at T_n = 64 dt with amplitude F0/K_m about the creep curve; 4 rows span a period
// exactly, so the period mean removes it. What is left of the ring in that mean:
// leapfrog frequency shift (omega dt)^2/24 = 4e-4, decay over a period T_n K_m/(2 C_k)
// = 2e-3/(2 pi), Maxwell drift of the ring 1/(omega tau_m) = 1.4e-4, all relative to
// F0/K_m; inertia lag (T_n/tau)^2 and trapezoid error (dt/tau)^2 < 1e-6. Tolerance 2e-3 F0/K_m.
TEST(BondBurgersScene, CreepFollowsComplianceClosedForm)
{
    const Columns h = run_scene("two_ball_burgers_creep");
    const auto& t = h.at("time");
    const auto& x = h.at("ball.0.position_x");
    const auto& f = h.at("bond.0-1.force_n");
    const double f0 = 1.0e-2, k_m = 1.0e8 / 2.0e-3 * std::numbers::pi * 0.25e-6;   // scene header: E1/(2R) A
    const double amplitude = f0 / k_m, per_period = 4;
    // The scene's moduli (theory.md §6.2 rule 4): stretch F0 J(t), bond force -F0.
    const double a_over_l = std::numbers::pi * 0.25e-6 / 2.0e-3;
    const oracle::BurgersConstants c{1.0e8 * a_over_l, 1.2e7 * a_over_l, 5.0e7 * a_over_l, 3.0e6 * a_over_l};
    std::vector<double> s(t.size()), ref_f(t.size(), -f0);
    for (std::size_t i = 0; i < t.size(); ++i) s[i] = f0 * oracle::creep_compliance(c, t[i]);
    ASSERT_GT(s.back(), 3.0 * amplitude);   // the creep is well above the elastic part
    for (double fraction : {0.25, 0.5, 1.0}) {
        const std::size_t end = static_cast<std::size_t>(fraction * (x.size() - 1));
        const std::size_t begin = end - per_period;
        double mean_stretch = 0.0, mean_force = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            mean_stretch += (-(x[i] - x[0]) - s[i]) / per_period;
            mean_force += (f[i] - ref_f[i]) / per_period;
        }
        EXPECT_LT(std::abs(mean_stretch), 2.0e-3 * amplitude) << "t = " << h.at("time")[end];
        // Bond force: the ring's force amplitude is F0; the same residual fractions apply.
        EXPECT_LT(std::abs(mean_force), 2.0e-3 * f0) << "t = " << h.at("time")[end];
    }
}

}  // namespace
}  // namespace adem
