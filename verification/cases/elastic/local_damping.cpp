// # Local non-viscous damping: decay, period, free fall
//
// Local damping adds -alpha_d |F_i| sign(v_i) to each force component (theory.md §7.4). On
// an oscillator the outward quarter cycles then run at omega sqrt(1 + alpha_d) and the
// return quarters at omega sqrt(1 - alpha_d), so the amplitude falls by (1 - alpha_d) /
// (1 + alpha_d) per cycle and the period is T = (pi / omega)(1 / sqrt(1 + alpha_d) + 1 /
// sqrt(1 - alpha_d)). In free fall a ball accelerates at (1 - alpha_d) g, except in its
// first half kick from rest, where sign(0) = 0 leaves it undamped (theory.md §22.3; check
// C7.5 of theory.md §10).
//
// The case is sharp because the decay, the period and the free fall each test a different
// part of the damping: its size, the switch of its sign at the turning points, and the
// sign of a velocity that is still zero.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace adem::verify {

namespace {

constexpr double pi = std::numbers::pi;

// ## Parameters
//
// The oscillator runs at omega dt = 1e-3: the damping takes its sign from v^{n-1/2}, so at
// each turning point it switches up to one step late, a first-order period error of at most
// 4 alpha_d / (1 - alpha_d) omega dt / (2 pi) (theory.md §22.3), below 2e-3 at this step.
constexpr double v0 = 1.0e-3;                    // v^{1/2} of the oscillator [m/s]
constexpr double omega_dt = 1.0e-3;              // [-]
constexpr double alphas[] = {0.1, 0.3, 0.7};     // alpha_d [-]
constexpr double cycles = 3.2;                   // traced, in damped periods [-]
// The falling ball.
constexpr double fall_radius = 1e-3;             // [m]
constexpr double fall_density = 2650.0;          // [kg/m^3]
constexpr double fall_contact_modulus = 1e9;     // E_c [Pa]; it touches nothing
constexpr double fall_stiffness_ratio = 2.5;     // n [-]
constexpr double g = 9.81;                       // [m/s^2]
constexpr double fall_alpha = 0.7;               // alpha_d [-]
constexpr double fall_dt = 1e-5;                 // [s]
constexpr int fall_steps = 1000;

}  // namespace

CaseResult elastic_local_damping(const CaseContext& ctx)
{
    CaseResult r;
    std::vector<PlotSeries> curves;
    for (const double alpha : alphas) {
        // ## The damped oscillator, traced
        //
        // Peaks by a parabola through three samples, zero crossings by linear
        // interpolation: both errors are far below the tolerance at 6000 steps per period.
        Oscillator o = oscillator(omega_dt, alpha, Vec3(v0, 0, 0), Vec3::Zero());
        const double period = pi / o.omega * (1.0 / std::sqrt(1.0 + alpha) + 1.0 / std::sqrt(1.0 - alpha));
        std::vector<double> peaks, crossings;
        double u0 = 0, u1 = 0;
        Points trace;
        for (int n = 0; o.w.time < cycles * period; ++n) {
            advance(o.w);
            const double u2 = o.w.balls[1].position.x() - o.rest;
            if (n >= 2 && u1 > u0 && u1 >= u2) {
                const double den = u0 - 2 * u1 + u2, sh = 0.5 * (u0 - u2) / den;
                peaks.push_back(u1 - 0.25 * (u0 - u2) * sh);
            }
            if (n >= 1 && u1 < 0 && u2 >= 0) crossings.push_back(o.w.time - o.w.settings.dt * u2 / (u2 - u1));
            if (n % 50 == 0) trace.emplace_back(o.w.time / period, u2 * o.omega / v0);
            u0 = u1;
            u1 = u2;
        }

        // ## Comparison
        //
        // The amplitude ratio of the second and third peaks and the time between two upward
        // zero crossings, to relative 2e-3: the first-order period error of the late sign
        // switch stays below it at omega dt = 1e-3 (see the parameters).
        const std::string tag = " (alpha_d = " + format_number(alpha) + ")";
        if (peaks.size() < 3 || crossings.size() < 2) throw std::runtime_error("local_damping: too few cycles traced");
        r.checks.push_back(relative_check("amplitude ratio per cycle (1-a)/(1+a)" + tag, (1 - alpha) / (1 + alpha),
                                          peaks[2] / peaks[1], 2e-3));
        r.checks.push_back(relative_check("period [s]" + tag, period, crossings[1] - crossings[0], 2e-3));
        curves.push_back(series("alpha_d = " + format_number(alpha), trace));
    }

    // ## Free fall from rest
    //
    // After n steps v^{n-1/2} = -g dt (1/2 + (n - 1)(1 - alpha_d)) exactly (theory.md §22.3):
    // the leapfrog is exact for a constant acceleration, so only round-off (1e-12) remains.
    {
        World w;
        w.materials.push_back({.name = "stone", .density = fall_density, .contact_modulus = fall_contact_modulus,
                               .stiffness_ratio = fall_stiffness_ratio});
        w.balls.push_back(make_ball(Vec3::Zero(), fall_radius, fall_density, 0));
        w.settings.gravity = Vec3(0, 0, -g);
        w.settings.local_damping = fall_alpha;
        w.settings.dt_fixed = fall_dt;
        w.settings.allow_unstable_dt = true;   // no spring: the estimate's limit does not apply
        prepare(w);
        for (int k = 0; k < fall_steps; ++k) advance(w);
        const double expected = -g * fall_dt * (0.5 + (fall_steps - 1) * (1.0 - fall_alpha));
        r.checks.push_back(relative_check("free fall v after 1000 steps, (1 - alpha) g [m/s] (alpha_d = 0.7)", expected,
                                          w.balls[0].velocity.z(), 1e-12));
    }
    figure(ctx, r, "damped_oscillation.png",
           {"Local damping of one spring", "time / damped period T", "x omega / v0", curves, 1.0, 1.0});
    r.summary = "Oscillator of elastic_central_difference at omega dt = " + fmt(omega_dt) +
                ", alpha_d = 0.1, 0.3, 0.7; one falling ball.";
    return r;
}

}  // namespace adem::verify
