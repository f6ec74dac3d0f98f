// # A sphere bouncing on a rigid wall
//
// Against a rigid wall the ball's own spring acts alone, k_n = 4 R E_c (the series rule of
// theory.md §1.1 with an infinite wall spring). While the ball overlaps the wall it is half
// an oscillation of omega = sqrt(k_n / m): the contact lasts pi / omega, the contact force
// is k_n (v / omega) sin(omega s), and the ball leaves at the speed it came, with the
// kinetic energy it came with (theory.md §21.1, §7.1).
//
// The case is sharp because a rigid wall doubles the stiffness a ball sees compared with
// an equal ball (theory.md §1.1): a wall combined like a ball would give a duration too
// long by sqrt(2), far outside the tolerance.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <cmath>
#include <numbers>

namespace adem::verify {

namespace {
constexpr double pi = std::numbers::pi;
}

CaseResult elastic_wall_impact(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/wall_impact.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step; dt is the one the prepared world chose.
    const SceneRun run = run_shipped(ctx, "wall_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;

    // ## The reference: the scene's ball and wall
    //
    // The ball's radius, mass and own spring 4 R E_c, in series with the wall's spring
    // (infinite for the scene's rigid floor); the speed of approach is the ball's velocity
    // against the wall's normal.
    const BallOnWall c = ball_on_wall(run.read.world);
    const ImpactBall& ball = c.ball;
    const double k_n = c.k_n, omega = c.omega, v_in = c.v_n;

    // ## Comparison
    //
    // Energy and rebound speed to 2 (omega dt)^2, eight times the bound (omega dt)^2 / 4 of the
    // two force switches of theory.md §21.1; the duration, counted between history rows, to
    // 2 dt / T_c on top.
    const double tol = 2.0 * std::pow(omega * dt, 2);
    const auto& ke = run["kinetic_energy"];
    r.checks.push_back(relative_check("kinetic energy after / before [J]", ke.front(), ke.back(), tol));
    r.checks.push_back(absolute_check("rebound velocity v_z [m/s] (restitution 1)", v_in, run["ball.0.velocity_z"].back(),
                                      tol, "m/s"));
    const double duration = contact_duration(run, "ball.0.force_z");
    r.checks.push_back(relative_check("contact duration pi sqrt(m/k_n) [s]", pi / omega, duration,
                                      2.0 * dt * omega / pi + tol));

    // ## The figure: the contact force against the half sine
    //
    // Contact begins when the gap between ball and wall is closed at v_in.
    const double gap = (ball.position - c.wall.point).dot(c.wall.direction) - ball.radius;
    const auto half_sine = [&](double s) {
        return s < 0 || s > pi / omega ? 0.0 : k_n * v_in * std::sin(omega * s) / omega;
    };
    figure(ctx, r, "force_history.png",
           {"Ball on a rigid wall: contact force", "time [us]", "F_z on the ball [N]",
            through_contact(run, "ball.0.force_z", gap / v_in, omega, half_sine,
                            "closed form k_n (v/omega) sin(omega t)"),
            1e6, 1.0});
    r.summary = "verification/scenes/wall_impact.toml: drop at " + fmt(v_in) + " m/s on a plane, K_n = " + fmt(k_n) +
                " N/m (4 R E_c against a rigid wall).";
    return r;
}

}  // namespace adem::verify
