// # Shipped scene: constant stretch rate, reversed, on a Burger's bond
//
// verification/scenes/two_ball_burgers_rate.toml: two prescribed balls on a Burger's bond are
// pulled apart at a constant speed and, by a [[schedule]] entry at t1, pushed back at the same
// speed. With v the approach rate (negative while stretching) the bond's normal force is
// F_n = v Phi(t) up to t1 and v [Phi(t) - 2 Phi(t - t1)] after it (theory.md §5.2, §6; check
// C5.3 of theory.md §10). It vanishes at t0 in (t1, 2 t1), before the stretch does, and is
// compressive when the stretch is back at zero.
//
// The case is sharp because it is the whole program: the scene is read by the normal scene
// reader and run as `asphalt-dem run` runs it, the [[schedule]] change is applied by the engine
// at a step boundary, and the closed form is computed from the scene's own [bonds] table and
// ball motions (cases/burgers/scene_reference.hpp), not from numbers typed here.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"
#include "cases/burgers/scene_reference.hpp"
#include "cases/shipped_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace adem::verify {

using namespace burgers;

CaseResult burgers_scene_rate(const CaseContext& ctx)
{
    CaseResult res;

    // ## The DEM run
    //
    // The shipped scene, with the history rows its own [output] asks for: every step in the
    // shipped scene, so t0 is bracketed by rows one step apart.
    const SceneRun h = run_shipped(ctx, "two_ball_burgers_rate", /*every_step=*/false);
    const double dt = h.scene.world.settings.dt;

    // ## The reference: the closed form from the scene's constants
    //
    // scene_reference reads the first tracked bond, its normal channel's constants by rule 4 of
    // theory.md §6.2 (fibres E/(R_a + R_b) over the disk A = pi (lambda min R)^2), the approach
    // rate from the balls' velocities, and the reversal time from the [[schedule]] entry (the
    // step boundary at which the engine applies it). It refuses a scene it cannot describe.
    const BondReference ref = bond_reference(h.read, BondReference::Load::rate, dt);
    const auto t = h["time"];
    const auto f = h["bond." + std::to_string(ref.a) + "-" + std::to_string(ref.b) + ".force_n"];
    const Constants& c = ref.normal;
    const double t1 = ref.reversal.value_or(t.back());
    double peak = 0.0, worst = -1.0, w_t = 0.0, w_ref = 0.0, w_got = 0.0;
    Points dem, cf;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double exact = ref.force_n(t[i]);
        peak = std::max(peak, std::abs(exact));
        if (std::abs(f[i] - exact) > worst) worst = std::abs(f[i] - exact), w_t = t[i], w_ref = exact, w_got = f[i];
        dem.emplace_back(t[i], -f[i]);
        if (i % 20 == 0) cf.emplace_back(t[i], -exact);
    }

    // ## Comparison of the force
    //
    // First, the run covers the whole cycle, to 2 t1 (round-off of the summed steps, 1e-12).
    // Then the force, the largest deviation over the run in units of max |F|. The update is
    // second order and the kink is on a step boundary, so the error is C (dt/tau_m)^2 of
    // max |F|; on this cycle benchmarks/burgers_bench measured C = 0.59, and the tolerance takes
    // C = 1.
    res.checks.push_back(relative_check("simulated time = 2 t1 [s]", 2.0 * t1, t.back(), 1e-12));
    const double tol = std::pow(dt / tau_m(c), 2);
    res.checks.push_back(within("bond F_n vs closed form at t = " + fmt(w_t) + " s [N]", w_ref, w_got, worst / peak,
                                "max abs error / max |F|, bound (dt/tau_m)^2", tol));

    // ## The zero-force time t0
    //
    // F_n is tensile (negative) while loading and crosses zero upwards after t1; we find that
    // crossing in the rows after t1, interpolated linearly. One row is one step, so the
    // interpolated t0 must be within dt of the closed form's; and it must lie inside (t1, 2 t1)
    // with the force compressive at 2 t1, exact inequalities of theory.md §5.2.
    const double t0 = oracle::zero_force_time(c, t1);
    std::vector<double> neg(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) neg[i] = -f[i];
    std::size_t from = 0;
    while (from < t.size() && t[from] <= t1) ++from;
    const double t0_sim = zero_crossing(t, neg, from);
    res.checks.push_back(absolute_check("zero-force time t0: rows interpolated vs closed form [s]", t0, t0_sim, dt, "s"));
    res.checks.push_back(at_least_check("t0 - t1 [s]", 0.0, t0_sim - t1));
    res.checks.push_back(at_most_check("t0 - 2 t1 [s]", 0.0, t0_sim - 2.0 * t1));
    res.checks.push_back(at_least_check("F_n at 2 t1: compression at zero stretch [N]", 0.0, f.back()));

    // ## The figure
    //
    // The bond's tension -F_n against t, the closed form's points on it, t0 marked: the
    // tension rises towards v C_m, falls steeply after the reversal and crosses zero well
    // before the stretch is gone.
    figure(ctx, res, "rate.png",
           {"two_ball_burgers_rate.toml: bond tension under stretch at " + fmt(-ref.rate * 1e6) + " um/s, reversed at t1 = " +
                fmt(t1) + " s",
            "t [s]", "-F_n (tension) [mN]",
            {series("DEM bond", dem), series("closed form -v[Phi(t) - 2 Phi(t - t1)]", cf, "points pt 6 ps 1.0"),
             marker("t0 = " + fmt(t0, 6) + " s", t0, -0.6 * peak, peak)},
            1.0, 1e3});
    res.summary = "max error " + fmt(worst / peak) + " of max |F| (bound " + fmt(tol) + "); t0 = " + fmt(t0_sim, 6) + " s vs " +
                  fmt(t0, 6) + " s";
    return res;
}

}  // namespace adem::verify
