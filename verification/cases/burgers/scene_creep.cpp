// # Shipped scene: creep of two balls on a Burger's bond
//
// verification/scenes/two_ball_burgers_creep.toml: a free ball is pulled by a constant force
// F0 away from a held ball on a Burger's bond. Quasi-statically the bond force is -F0 at once
// and the stretch creeps as F0 J(t), J the creep compliance of the bond's normal channel
// (theory.md §5.2, §6; check C5.1 of theory.md §10). Dynamically the sudden load rings at the
// natural period T_n = 2 pi sqrt(m/K_m) with amplitude F0/K_m about that curve, and the scene
// has no damping, so the ring stays.
//
// The case is sharp because it is the whole program with inertia: the scene is read and run
// as `asphalt-dem run` runs it, the closed form comes from the scene's own [bonds] table and
// load (cases/burgers/scene_reference.hpp), and the comparison is made on the mean over whole
// periods of the ring, which removes it exactly and leaves only what the integrator gets wrong.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"
#include "cases/burgers/scene_reference.hpp"
#include "cases/shipped_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// The comparison leaves out the first 0.01 s, about 100 of the run's 2272 periods. What a
// period mean keeps of the ring is proportional to its amplitude, which is largest at the
// start: counted from t = 0 the worst mean error would be 5.9e-4 F0/K_m instead of 4.7e-4.
constexpr double settle = 0.01;   // compare the period means from this time on [s]

}  // namespace

CaseResult burgers_scene_creep(const CaseContext& ctx)
{
    CaseResult res;

    // ## The DEM run
    //
    // The shipped scene, with the history rows its own [output] asks for.
    const SceneRun h = run_shipped(ctx, "two_ball_burgers_creep", /*every_step=*/false);
    const double dt = h.scene.world.settings.dt;

    // ## The reference: the closed form from the scene's constants
    //
    // scene_reference gives the tracked bond's normal channel (rule 4 of theory.md §6.2) and
    // the pull F0 along the bond; the stretch of the closed form is F0 J(t). The stretch the
    // DEM makes is read from the free ball's position (ball a of the bond, pulled along -x).
    const BondReference ref = bond_reference(h.read, BondReference::Load::creep, dt);
    const std::string bond = "bond." + std::to_string(ref.a) + "-" + std::to_string(ref.b);
    const auto t = h["time"];
    const auto x = h["ball." + std::to_string(ref.a) + ".position_x"];
    const auto f = h[bond + ".force_n"];
    std::vector<double> s(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) s[i] = ref.stretch(t[i]);
    const Constants& c = ref.normal;
    const double f0 = ref.pull, amplitude = f0 / c.k_maxwell;

    // ## The averaging window: one natural period
    //
    // T_n = 2 pi sqrt(m/K_m) with m = rho 4/3 pi R^3 of the free ball (its material's density
    // and its radius, as the scene gives them) and K_m of the bond's normal channel. The mean
    // over a period removes the ring only if a period is a whole number of history rows; the
    // shipped scene makes it so (dt = T_n/64, a row every 16 steps: 4 rows), and a scene that
    // does not is refused.
    const Ball& free_ball = h.read.world.balls[ref.a];
    const double mass = h.read.world.materials[free_ball.material].density * 4.0 / 3.0 * pi * std::pow(free_ball.radius, 3);
    const double row_time = dt * h.read.output.history_every;
    const double rows = 2.0 * pi * std::sqrt(mass / c.k_maxwell) / row_time;
    const std::size_t per = static_cast<std::size_t>(std::lround(rows));
    if (per == 0 || std::abs(rows - static_cast<double>(per)) > 1e-6 * rows)
        throw std::runtime_error("scene " + h.scene.name + ": the natural period T_n = 2 pi sqrt(m/K_m) spans " + fmt(rows, 8) +
                                 " history rows, not a whole number: the period mean would not remove the ring");

    // ## The creep is real
    //
    // At the end of the run the closed-form stretch must be well above its elastic part
    // F0/K_m (at least three times), or the comparison below would test a spring only.
    res.checks.push_back(at_least_check("final stretch / (F0/K_m): creep well above the elastic part", 3.0, s.back() / amplitude));

    // ## Comparison of the period means
    //
    // For every whole period of rows, the mean deviation of the DEM stretch from F0 J(t) and
    // of the bond force from -F0. What a period mean keeps of the ring, in units of F0/K_m (or
    // F0): the leapfrog's frequency shift (omega dt)^2/24 = 4e-4 (theory.md §7.3), the ring's
    // decay over one period, and its Maxwell drift 1/(omega tau_m) = 1.4e-4; the inertial lag
    // (T_n/tau)^2 and the trapezoid's (dt/tau)^2 are below 1e-6. Hence the tolerance 2e-3.
    double worst_s = 0.0, worst_f = 0.0;
    Points dem, mean, cf;
    for (std::size_t end = per; end < t.size(); end += per) {
        double ms = 0.0, mf = 0.0, mt = 0.0;
        for (std::size_t i = end - per; i < end; ++i) {
            ms += (-(x[i] - x[0]) - s[i]) / per;
            mf += (f[i] + f0) / per;
            mt += t[i] / per;
        }
        if (t[end] > settle) {
            worst_s = std::max(worst_s, std::abs(ms));
            worst_f = std::max(worst_f, std::abs(mf));
        }
        if ((end / per) % 20 == 0) mean.emplace_back(mt, (ms + f0 * oracle::creep_compliance(c, mt)) / amplitude);
    }
    for (std::size_t i = 0; i < t.size(); ++i) dem.emplace_back(t[i], -(x[i] - x[0]) / amplitude);
    for (int i = 0; i <= 100; ++i) {
        const double tt = t.back() * i / 100.0;
        cf.emplace_back(tt, f0 * oracle::creep_compliance(c, tt) / amplitude);
    }
    res.checks.push_back(within("period-mean stretch vs F0 J(t), t > " + fmt(settle) + " s [m]", 0.0, worst_s, worst_s / amplitude,
                                "max |mean error| / (F0/K_m)", 2e-3));
    res.checks.push_back(within("period-mean bond force vs -F0, t > " + fmt(settle) + " s [N]", -f0, -f0 + worst_f, worst_f / f0,
                                "max |mean error| / F0", 2e-3));

    // ## The figure
    //
    // The stretch over F0/K_m: every row (a band, the ring between about 0 and 2 at first)
    // around the dashed F0 J(t), and the period means on the curve.
    figure(ctx, res, "creep.png", {"two_ball_burgers_creep.toml: stretch of the pulled ball vs F0 J(t)", "t [s]",
                                   "stretch / (F0 / K_m) [-]",
                                   {series("DEM, every row (ringing at T_n)", dem), series("DEM period mean", mean, "points pt 7 ps 0.6"),
                                    series("F0 J(t)", cf, "lines dt 2")}});
    res.summary = "period-mean stretch error " + fmt(worst_s / amplitude) + " F0/K_m, force " + fmt(worst_f / f0) + " F0";
    return res;
}

}  // namespace adem::verify
