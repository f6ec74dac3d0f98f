// # The true stability limit 2/omega_max of a ball on a bond
//
// The central-difference scheme is stable iff dt <= 2 / omega_max, omega_max^2 the largest
// eigenvalue of K phi = omega^2 M phi of the linearised model (theory.md §7.3). For a free
// ball on one bond to a held ball the 6 x 6 stiffness splits into the axial mode
// (K_nb A / m), the twist (K_sb J / I) and two coupled shear-rotation blocks, (u_y,
// theta_z) and (u_z, theta_y), with energy k_s (u + R theta)^2 / 2 + k_b theta^2 / 2 (check
// C7.3 of theory.md §10).
//
// The case is sharp because it brackets the limit tightly, at 0.98 and at 1.02 of the
// computed 2 / omega_max with every mode excited: a wrong omega_max, a mode the engine
// integrates differently, or a hidden extra stiffness moves the limit across one of them.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <algorithm>
#include <cmath>

namespace adem::verify {

namespace {

// ## Parameters
//
// An initial velocity and spin with components along every axis, so that all six modes
// ring; 2000 steps are enough for the divergent run (growth ~1.2 per step) to pass 1e6.
const Vec3 start_velocity(1e-3, -2e-3, 1.5e-3);   // [m/s]
const Vec3 start_spin(0.7, -1.1, 0.9);            // [rad/s]
constexpr double fractions[] = {0.98, 1.02};      // dt / (2 / omega_max) [-]
constexpr int steps = 2000;

// ## The reference: omega_max from the closed-form springs
//
// The four springs of the bond by theory.md §2.1 (k_n = K_nb A, k_s = K_sb A, k_b = K_nb I,
// k_t = K_sb J) and the ball's mass and moment of inertia. Each shear-rotation block has
// det(K - w^2 M) = m I w^4 - (k_s I + (k_s R^2 + k_b) m) w^2 + k_s k_b = 0; the larger
// root competes with the axial and twist modes.
double omega_max_one_bond(const Oscillator& o)
{
    const BondSprings& c = o.bond;
    const double m = o.mass, in = o.w.balls[1].inertia, rr = oscillator_radius;
    const double k_n = c.k_nb * c.area, k_s = c.k_sb * c.area, k_b = c.k_nb * c.inertia, k_t = c.k_sb * c.polar;
    const double b = k_s * in + (k_s * rr * rr + k_b) * m, disc = std::sqrt(b * b - 4 * m * in * k_s * k_b);
    const double w2_shear = (b + disc) / (2 * m * in);
    return std::sqrt(std::max({k_n / m, k_t / in, w2_shear}));
}

}  // namespace

CaseResult elastic_stability_limit(const CaseContext& ctx)
{
    CaseResult r;
    std::vector<PlotSeries> curves;
    for (const double fraction : fractions) {
        // ## The DEM runs at 0.98 and 1.02 of the limit
        //
        // The oscillator of elastic_support.hpp, with the engine's estimate-based refusal
        // of a too large dt switched off, so that the true limit can be crossed.
        Oscillator probe = oscillator(1.0, 0.0, start_velocity, start_spin);
        const double w_max = omega_max_one_bond(probe);
        Oscillator o = oscillator(fraction * 2.0 / w_max * probe.omega, 0.0, start_velocity, start_spin);
        const double x_scale = start_velocity.norm() / w_max;
        double largest = 0;
        Points amp;
        bool blew_up = false;
        for (int n = 1; n <= steps; ++n) {
            try {
                advance(o.w);
            } catch (const InstabilityError&) {
                blew_up = true;
                break;
            }
            const double disp = (o.w.balls[1].position - Vec3(o.rest, 0, 0)).norm() / x_scale;
            if (!std::isfinite(disp)) {
                blew_up = true;
                break;
            }
            largest = std::max(largest, disp);
            if (n % 10 == 0 && disp > 0.0) amp.emplace_back(n, disp);
        }

        // ## Comparison
        //
        // Below the limit the motion stays bounded: the discrete amplitude may exceed the
        // continuous one by 1 / sqrt(1 - (omega dt / 2)^2), about 5 at 0.98, so a bound of
        // 100 |v0| / omega_max leaves room without admitting growth. Above it the motion
        // must grow past 1e6 of that scale (or stop the engine as unstable).
        if (fraction < 1.0)
            r.checks.push_back(at_most_check("max |u| / (|v0|/omega_max) over 2000 steps at 0.98 of 2/omega_max", 100.0,
                                             largest));
        else
            r.checks.push_back(at_least_check("max |u| / (|v0|/omega_max) over 2000 steps at 1.02 of 2/omega_max",
                                              1e6, blew_up ? 1e300 : largest));
        curves.push_back(series(format_number(fraction) + " x 2/omega_max", amp));
    }
    figure(ctx, r, "stability.png",
           {"Free ball on one bond: all modes excited", "step", "|u| / (|v0|/omega_max) [-]", curves, 1.0, 1.0, false, true});
    r.summary = "omega_max from the 6-DOF stiffness of the ball on one bond (axial, twist, shear-rotation blocks).";
    return r;
}

}  // namespace adem::verify
