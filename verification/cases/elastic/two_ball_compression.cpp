// # Bond and contact in parallel under compression
//
// Touching balls (gap g = 0) pushed together at the rate delta_dot: the linear contact,
// active while they overlap, and the bond act side by side (theory.md §2.2), so the total
// normal force is F_n = (K_n + K_nb A) delta with K_n the series of the two balls' springs
// 4 R E_c, 2 R E_c for equal balls (theory.md §1.1, §3 case (f); check C3.7 of theory.md
// §10).
//
// The case is sharp because it is the one two-ball case where two laws act on one pair: a
// contact force dropped, doubled or applied to the wrong ball shows as an error of order 1,
// while the bond's own share must still follow K_nb A delta to round-off.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

namespace adem::verify {

CaseResult elastic_two_ball_compression(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/two_ball_compression.toml, run as `asphalt-dem run` runs it,
    // keeping a history row after every step.
    const SceneRun run = run_shipped(ctx, "two_ball_compression", /*every_step=*/true);

    // ## The reference: closed forms from the scene's own constants
    //
    // K_n from the balls' contact modulus and radii (theory.md §1.1), K_nb A from the [bonds]
    // table (theory.md §2.1); the approach rate (v_A - v_B) . n is imposed by the scene, so
    // delta = rate t.
    const TwoBallScene c = two_ball_scene(run.read);
    const double k_n = c.contact_k_n, rate = c.approach;

    // ## Comparison
    //
    // Relative 1e-9 at the end and at every row (theory.md §3). The contact's overlap is
    // computed from the centres, with a round-off of eps d / delta (~1e-10 in the first
    // steps), which is why this case's worst error is larger than the other two-ball
    // cases'; it still stays below the tolerance.
    check_history(ctx, r, run,
                  {"ball.0.force_x", "F = -(K_n + K_nb A) delta [N]",
                   [&](double t) { return -(k_n + c.bond.k_nb * c.bond.area) * rate * t; },
                   "force_history.png", "Two-ball compression: contact + bond in parallel", "force on ball 0 along x [N]"});
    check_history(ctx, r, run,
                  {"bond.0-1.force_n", "bond share F_n = K_nb A delta [N]",
                   [&](double t) { return c.bond.k_nb * c.bond.area * rate * t; },
                   "bond_share.png", "Two-ball compression: the bond's share", "bond F_n [N]"});
    r.summary = "verification/scenes/two_ball_compression.toml: touching balls pushed together at " + fmt(rate * 1e3) +
                " mm/s.";
    return r;
}

}  // namespace adem::verify
