// # Two bonded balls twisted about the bond axis
//
// Ball A spins about the bond axis n while B is held: the only relative motion is the twist
// phi = omega t. The bond carries M_n = -K_sb J phi and the rim shear stress is tau_max =
// K_sb R_bar phi (theory.md §3 case (d), seed Eq. 7; check C3.4 of theory.md §10).
//
// The case is sharp because a twist changes neither the normal nor the contact point: the
// incremental twisting spring must give the closed form to round-off at every step.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

namespace adem::verify {

CaseResult elastic_two_ball_twist(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_twist.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_twist", /*every_step=*/true);

    // ## The reference: closed forms from the scene's own constants
    //
    // K_sb, J and R_bar from the [bonds] table and the radii (theory.md §2.1); the twist rate
    // is the relative spin along n, (omega_A - omega_B) . n.
    const TwoBallScene c = two_ball_scene(run.read);
    const double twist_rate = (c.a.spin - c.b.spin).dot(c.normal);

    // ## Comparison
    //
    // Relative 1e-9 at the end and at every row (theory.md §3): round-off only.
    check_history(ctx, r, run,
                  {"bond.0-1.moment_n", "M_n = -K_sb J phi [N m]",
                   [&](double t) { return -c.bond.k_sb * c.bond.polar * twist_rate * t; },
                   "moment_history.png", "Two-ball twist: twisting moment", "M_n on A [N m]"});
    check_history(ctx, r, run,
                  {"bond.0-1.tau_max", "tau_max = K_sb R_bar phi [Pa]",
                   [&](double t) { return c.bond.k_sb * c.bond.r_bar * twist_rate * t; },
                   "tau_history.png", "Two-ball twist: rim shear stress", "tau_max [Pa]"});
    r.summary = "verification/scenes/two_ball_twist.toml: ball 0 spins at " + fmt(twist_rate) +
                " rad/s about the bond axis.";
    return r;
}

}  // namespace adem::verify
