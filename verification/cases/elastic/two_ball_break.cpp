// # A bond stretched to failure
//
// Case (a) of theory.md §3 continued to failure: the bond breaks in the step where its rim
// stress sigma_max = K_nb delta reaches the tensile strength sigma_c (theory.md §2.3, seed
// Eq. 6), i.e. at delta* = sigma_c / K_nb, and carries F* = sigma_c A just before. After
// breaking it applies no load, and the pair goes on under the linear contact (apart here).
// This is check C3.6 of theory.md §10.
//
// The case is sharp because it pins both the moment and the load of failure: a strength
// compared with the wrong stress (a missing factor A, the compressive sign) moves the break
// by many steps.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <stdexcept>

namespace adem::verify {

CaseResult elastic_two_ball_break(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_break.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_break", /*every_step=*/true);

    // ## The reference: the step and the load of failure
    //
    // sigma_c is the scene's constant tensile strength, K_nb and A follow from its [bonds]
    // table (theory.md §2.1), the opening rate from the imposed velocities and dt from the
    // prepared world: the bond must break in step delta* / (rate dt).
    const TwoBallScene c = two_ball_scene(run.read);
    if (run.read.bonds->tensile.kind != StrengthDistribution::Kind::constant)
        throw std::runtime_error("two_ball_break: the scene's tensile strength must be constant");
    const double sigma_c = run.read.bonds->tensile.value, rate = -c.approach, dt = run.scene.world.settings.dt;
    const double delta_star = sigma_c / c.bond.k_nb;       // theory.md §3 (a)
    const double step_star = delta_star / rate / dt;
    const auto& steps = run["step"];
    const auto& broken = run["bonds_broken"];
    const auto& force = run["bond.0-1.force_n"];
    double first = -1, last_force = 0;
    Points comp, ref;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        if (first < 0 && broken[k] > 0) first = steps[k];
        if (first < 0) last_force = force[k];
        if (k % 10 == 0) {
            comp.emplace_back(steps[k], force[k]);
            ref.emplace_back(steps[k], steps[k] <= step_star ? -c.bond.k_nb * c.bond.area * rate * steps[k] * dt : 0.0);
        }
    }

    // ## Comparison
    //
    // The break step within one step of step*: the flag may land on either side of the
    // exact crossing by round-off (theory.md §3, C3.6). The last force carried within one
    // load increment K_nb A rate dt of F* (with 1e-6 of it for round-off). After the break
    // the bond applies exactly nothing.
    r.checks.push_back(absolute_check("break step [-]", step_star, first, 1.0, "steps"));
    r.checks.push_back(absolute_check("F* carried before breaking, sigma_c A [N]", sigma_c * c.bond.area, -last_force,
                                      c.bond.k_nb * c.bond.area * rate * dt * (1 + 1e-6), "N"));
    r.checks.push_back(absolute_check("bond force after the break [N]", 0.0, force.back(), 0.0, "N"));
    figure(ctx, r, "force_history.png",
           {"Two-ball stretch to failure", "step", "bond F_n on A [N]",
            {series("engine", comp, "points pt 7 ps 0.5"),
             series("closed form: -K_nb A delta until delta* = sigma_c/K_nb", ref)},
            1.0, 1.0});
    r.summary = "verification/scenes/two_ball_break.toml: the bond breaks when K_nb delta reaches " +
                fmt(sigma_c * 1e-6) + " MPa (step " + fmt(step_star, 6) + ").";
    return r;
}

}  // namespace adem::verify
