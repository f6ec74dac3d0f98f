// # Head-on impact of two equal spheres
//
// While two equal spheres overlap, the linear contact is one spring K_n = 2 R E_c (the two
// balls' springs 4 R E_c in series, theory.md §1.1) between two masses: their relative
// motion is half an oscillation of omega = sqrt(K_n / m*), m* = m / 2. The contact lasts
// pi / omega, the relative velocity is reversed (restitution 1), the kinetic energy after
// equals the energy before, and momentum is conserved exactly (theory.md §21.1, §7.1).
//
// The case is sharp because the leapfrog meets a force that switches on and off inside a
// step: each switch misses the impulse by at most (omega dt)^2 / 8 of the velocity
// (theory.md §21.1), so the errors are second order and bounded; a larger error means the
// contact force or the integration is wrong, not the time step.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace adem::verify {

namespace {
constexpr double pi = std::numbers::pi;
}

CaseResult elastic_normal_impact(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/normal_impact.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step; dt is the one the prepared world chose.
    const SceneRun run = run_shipped(ctx, "normal_impact", /*every_step=*/true);
    const double dt = run.scene.world.settings.dt;

    // ## The reference: the scene's balls
    //
    // Radius, mass and the ball's own spring 4 R E_c from the scene (theory.md §1.1). The
    // closed form and the momentum check below are for equal balls, so other balls are
    // refused. The relative velocity before is the scene's v_0 - v_1 along x, and the momentum
    // per unit mass before is v_0 + v_1.
    const ImpactBall a = impact_ball(run.read.world, 0), b = impact_ball(run.read.world, 1);
    if (a.radius != b.radius || a.mass != b.mass || a.k_n != b.k_n)
        throw std::runtime_error("normal_impact: the closed form is for two equal balls");
    const double k_n = a.k_n / 2.0, m_star = a.mass / 2.0;   // equal balls in series; reduced mass
    const double v_before = a.velocity.x() - b.velocity.x();

    // ## Comparison
    //
    // Energy and restitution to 2 (omega dt)^2, eight times the bound (omega dt)^2 / 4 that
    // theory.md §21.1 puts on the two switches, yet far below a first-order error ~omega dt.
    // The duration is counted between history rows, so it is known only to about two steps:
    // 2 dt / T_c on top of that. Momentum to 1e-12 m/s: the contact forces are equal and
    // opposite, so only round-off remains.
    const double omega = std::sqrt(k_n / m_star), tol = 2.0 * std::pow(omega * dt, 2);
    const auto& ke = run["kinetic_energy"];
    r.checks.push_back(relative_check("kinetic energy after / before [J]", ke.front(), ke.back(), tol));
    r.checks.push_back(absolute_check("restitution e = -v_rel after / v_rel before", 1.0,
                                      (run["ball.1.velocity_x"].back() - run["ball.0.velocity_x"].back()) / v_before,
                                      tol, "-"));
    const double p = run["ball.0.velocity_x"].back() + run["ball.1.velocity_x"].back();
    r.checks.push_back(absolute_check("momentum / m after [m/s]", a.velocity.x() + b.velocity.x(), p, 1e-12, "m/s"));
    const double duration = contact_duration(run, "ball.0.force_x");
    r.checks.push_back(relative_check("contact duration pi sqrt(m*/K_n) [s]", pi / omega, duration,
                                      2.0 * dt * omega / pi + tol));

    // ## The figure: ball 0's velocity against the half cosine
    //
    // The contact begins when the gap between the balls is closed at the relative speed
    // v_before; from then on v_0 = (v_before / 2) cos(omega s) for half a period.
    const double gap = (b.position - a.position).norm() - a.radius - b.radius;
    const auto half_cosine = [&](double s) {
        return 0.5 * v_before * (s < 0 ? 1.0 : s > pi / omega ? -1.0 : std::cos(omega * s));
    };
    figure(ctx, r, "velocity_history.png",
           {"Head-on impact: velocity of ball 0", "time [us]", "v_x [m/s]",
            through_contact(run, "ball.0.velocity_x", gap / v_before, omega, half_cosine,
                            "closed form cos(omega t), omega = sqrt(K_n/m*)"),
            1e6, 1.0});
    r.summary = "verification/scenes/normal_impact.toml: equal balls meet at " + fmt(0.5 * v_before) +
                " m/s each; tolerances 2 (omega dt)^2.";
    return r;
}

}  // namespace adem::verify
