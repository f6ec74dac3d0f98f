// # Two bonded balls bent by counter-rotation
//
// Ball A spins at omega_A about t = y and ball B at omega_B = -(rho_A / rho_B) omega_A; for
// equal radii, -omega_A. The two contact points then move together, so the bond is not
// sheared, only bent by the relative rotation theta = phi_A - phi_B = phi_A (1 + rho_A /
// rho_B). The bond carries M_s = -K_nb I theta t and the rim stress is sigma_max = K_nb
// R_bar theta (theory.md §3 case (c), seed Eqs. 6, 8; check C3.3 of theory.md §10).
//
// The case is sharp because the normal never turns: the incremental bending spring must
// give the closed form to round-off at every step, and the shear force must stay exactly
// zero (a wrong lever arm in the relative velocity would shear the bond).
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

namespace adem::verify {

CaseResult elastic_two_ball_bending(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_bending.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_bending", /*every_step=*/true);

    // ## The reference: closed forms from the scene's own constants
    //
    // K_nb, I and R_bar from the [bonds] table and the radii (theory.md §2.1); the rate of
    // the relative rotation about y is omega_A - omega_B, imposed by the scene.
    const TwoBallScene c = two_ball_scene(run.read);
    const double theta_rate = c.a.spin.y() - c.b.spin.y();

    // ## Comparison
    //
    // Relative 1e-9 at the end and at every row (theory.md §3): round-off only. With no
    // shear motion at all the shear force must be exactly zero.
    check_history(ctx, r, run,
                  {"bond.0-1.moment_s_y", "M_s = -K_nb I theta [N m]",
                   [&](double t) { return -c.bond.k_nb * c.bond.inertia * theta_rate * t; },
                   "moment_history.png", "Two-ball counter-rotation: bending moment", "M_s,y on A [N m]"});
    check_history(ctx, r, run,
                  {"bond.0-1.sigma_max", "sigma_max = K_nb R_bar theta [Pa]",
                   [&](double t) { return c.bond.k_nb * c.bond.r_bar * theta_rate * t; },
                   "sigma_history.png", "Two-ball bending: rim tensile stress", "sigma_max [Pa]"});
    r.checks.push_back(absolute_check("shear force F_s,z [N] (no shear)", 0.0, run["bond.0-1.force_s_z"].back(), 0.0, "N"));
    r.summary = "verification/scenes/two_ball_bending.toml: omega_a = " + fmt(c.a.spin.y()) + ", omega_b = " +
                fmt(c.b.spin.y()) + " rad/s about y.";
    return r;
}

}  // namespace adem::verify
