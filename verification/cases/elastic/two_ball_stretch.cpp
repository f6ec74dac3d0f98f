// # Two bonded balls pulled apart
//
// Ball A is pulled away from the held ball B at the rate delta_dot: the bond carries
// F_n = -K_nb A delta (tension is negative in the compression-positive convention of
// theory.md §0.2) and the rim stress is sigma_max = K_nb delta, with no shear stress
// (theory.md §3 case (a), seed Eqs. 5-6; check C3.1 of theory.md §10).
//
// The case is sharp because the normal never turns: the incremental bond update of
// theory.md §2.2 has nothing to approximate and must give the closed form to round-off at
// every step, however far the balls are pulled.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

namespace adem::verify {

CaseResult elastic_two_ball_stretch(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_stretch.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_stretch", /*every_step=*/true);

    // ## The reference: closed forms from the scene's own constants
    //
    // K_nb and A follow from the [bonds] table's E_bar, n_bar and lambda and the two radii
    // (theory.md §2.1); the stretch rate is the pair's opening speed -(v_A - v_B) . n,
    // imposed by the scene, so delta = rate t.
    const TwoBallScene c = two_ball_scene(run.read);
    const double rate = -c.approach;

    // ## Comparison
    //
    // Relative 1e-9 at the end and at every row (theory.md §3): after ~1e3 increments the
    // round-off is ~1e-13, so the tolerance leaves room only for round-off. The shear
    // stress must stay exactly zero: nothing shears the bond.
    check_history(ctx, r, run,
                  {"bond.0-1.force_n", "F_n = -K_nb A delta [N]",
                   [&](double t) { return -c.bond.k_nb * c.bond.area * rate * t; },
                   "force_history.png", "Two-ball stretch: bond normal force", "F_n on A [N]"});
    check_history(ctx, r, run,
                  {"bond.0-1.sigma_max", "sigma_max = K_nb delta [Pa]",
                   [&](double t) { return c.bond.k_nb * rate * t; },
                   "sigma_history.png", "Two-ball stretch: rim tensile stress", "sigma_max [Pa]"});
    r.checks.push_back(absolute_check("tau_max [Pa]", 0.0, run["bond.0-1.tau_max"].back(), 0.0, "Pa"));
    r.summary = "verification/scenes/two_ball_stretch.toml, " + std::to_string(run.scene.steps) + " steps of " +
                fmt(run.scene.world.settings.dt * 1e6) + " us at " + fmt(rate * 1e3) + " mm/s.";
    return r;
}

}  // namespace adem::verify
