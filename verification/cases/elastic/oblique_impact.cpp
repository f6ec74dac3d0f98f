// # Oblique impact with sliding friction
//
// A ball hits a rigid plane with normal speed v_n and tangential speed v_t, friction mu.
// The normal impulse is J_n = 2 m v_n (restitution 1). If the contact slides throughout,
// which it does when v_t > 7 mu v_n, |F_s| = mu F_n at every instant, so the tangential
// impulse is J_t = mu J_n: v_t drops by 2 mu v_n and the friction torque spins the ball to
// R J_t / I = 5 J_t / (2 m R) (theory.md §21.2, §1.2).
//
// The case is sharp because the ratio |F_x| / F_z must equal mu at every step of the
// contact, to round-off: the Coulomb cap of theory.md §1.2 is reached at once and held.
// The spin is the one place with a known first-order shortfall: the contact point sits at
// mid-overlap (theory.md §0.2), so the torque arm is R - U_n / 2, not R.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <algorithm>
#include <cmath>

namespace adem::verify {

CaseResult elastic_oblique_impact(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/oblique_impact.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step; dt is the one the prepared world chose.
    const SceneRun run = run_shipped(ctx, "oblique_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;

    // ## The reference: the scene's ball and floor
    //
    // The ball's radius, mass and own spring, the rigid floor (z up), the pair's friction
    // mu = min(f, f_w) (theory.md §1.1) and the ball's velocity split into v_n (down, onto
    // the floor) and v_t (along x).
    const BallOnWall c = ball_on_wall(run.read.world);
    const ImpactBall& ball = c.ball;
    const double mu = std::min(ball.friction, c.wall.friction);
    const double v_n = c.v_n, v_t = ball.velocity.x(), omega = c.omega;
    const double tol = 2.0 * std::pow(omega * dt, 2);

    // ## Comparison
    //
    // The velocities after: v_z within 2 (omega dt)^2, eight times the bound of the force
    // switches (theory.md §21.1); v_x within mu times that, since the tangential impulse is mu
    // times the normal one, plus 1e-12 m/s of round-off (which alone remains at mu = 0). The
    // spin within 1.2 U_max / (2 R) = 1.2 v_n / (2 R omega) relative: the shortfall of the
    // torque arm, with 20 % room for its shape over the contact.
    r.checks.push_back(absolute_check("v_x after [m/s]", v_t - 2 * mu * v_n, run["ball.0.velocity_x"].back(),
                                      mu * tol + 1e-12, "m/s"));
    r.checks.push_back(absolute_check("v_z after [m/s]", v_n, run["ball.0.velocity_z"].back(), tol, "m/s"));
    const double spin = 5.0 * mu * 2.0 * v_n / (2.0 * ball.radius);
    r.checks.push_back(relative_check("spin_y after [rad/s]", spin, run["ball.0.spin_y"].back(),
                                      v_n / (2 * ball.radius * omega) * 1.2));

    // The friction ratio at every history row with contact, to round-off (1e-12).
    const auto& fx = run["ball.0.force_x"];
    const auto& fz = run["ball.0.force_z"];
    const auto& t = run["time"];
    double worst = 0;
    Points ratio;
    for (std::size_t k = 0; k < fx.size(); ++k)
        if (fz[k] != 0.0) {
            worst = std::max(worst, std::abs(std::abs(fx[k] / fz[k]) - mu));
            ratio.emplace_back(t[k], std::abs(fx[k] / fz[k]));
        }
    r.checks.push_back(absolute_check("largest | |F_x|/F_z - mu | while in contact", 0.0, worst, 1e-12, "-"));
    Points mu_line;
    if (!ratio.empty()) mu_line = {{ratio.front().first, mu}, {ratio.back().first, mu}};
    figure(ctx, r, "friction_ratio.png",
           {"Oblique impact: tangential / normal force during contact", "time [us]", "|F_x| / F_z [-]",
            {series("engine", ratio, "points pt 7 ps 0.6"), series("Coulomb mu = " + fmt(mu), mu_line)}, 1e6, 1.0});
    r.summary = "verification/scenes/oblique_impact.toml: v_n = " + fmt(v_n) + " m/s, v_t = " + fmt(v_t) +
                " m/s onto a rigid plane, friction " + fmt(mu) + ", slides throughout.";
    return r;
}

}  // namespace adem::verify
