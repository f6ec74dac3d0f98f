// # Two bonded balls sheared by co-rotation
//
// Both balls spin at the same rate omega about t = y with fixed centres. Their contact
// points then move together sideways, d omega (t x n) (theory.md §1.3): pure shear of the
// bond, with no relative rotation. The bond carries F_s = -K_sb A d phi (t x n), here along
// +z since t x n = y x x = -z, and the rim shear stress is tau_max = K_sb d phi (theory.md §3
// case (b), seed Eqs. 4-5, 7; check C3.2 of theory.md §10).
//
// The case is sharp because neither the centres nor the normal move: the incremental shear
// spring is exact at any amplitude, so the engine must follow the closed form to round-off,
// and the bending moment must stay zero.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <cmath>
#include <stdexcept>

namespace adem::verify {

CaseResult elastic_two_ball_shear(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_shear.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_shear", /*every_step=*/true);

    // ## The reference: closed forms from the scene's own constants
    //
    // K_sb and A from the [bonds] table and the radii (theory.md §2.1), d from the centres,
    // and the spin rate omega about y from ball A; phi = omega t. The closed form holds only
    // for co-rotation, so a scene whose balls spin differently is refused.
    const TwoBallScene c = two_ball_scene(run.read);
    if (c.a.spin != c.b.spin) throw std::runtime_error("two_ball_shear: the two balls must spin alike (co-rotation)");
    const double d = c.distance, omega = c.a.spin.y();

    // ## Comparison
    //
    // Relative 1e-9 at the end and at every row (theory.md §3): ~1e3 increments leave a
    // round-off of ~1e-13. The bending moment has no source at all; 1e-30 N m only
    // absorbs the sign of a zero.
    check_history(ctx, r, run,
                  {"bond.0-1.force_s_z", "F_s = K_sb A d phi [N]",
                   [&](double t) { return c.bond.k_sb * c.bond.area * d * omega * t; },
                   "force_history.png", "Two-ball co-rotation: bond shear force", "F_s,z on A [N]"});
    check_history(ctx, r, run,
                  {"bond.0-1.tau_max", "tau_max = K_sb d phi [Pa]",
                   [&](double t) { return c.bond.k_sb * d * omega * t; },
                   "tau_history.png", "Two-ball co-rotation: rim shear stress", "tau_max [Pa]"});
    r.checks.push_back(absolute_check("bending moment |M_s,y| [N m]", 0.0, std::abs(run["bond.0-1.moment_s_y"].back()),
                                      1e-30, "N m"));
    r.summary = "verification/scenes/two_ball_shear.toml: both balls spin at " + fmt(omega) +
                " rad/s about y, fixed centres.";
    return r;
}

}  // namespace adem::verify
