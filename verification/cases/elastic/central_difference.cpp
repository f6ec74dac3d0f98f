// # Central difference: the discrete cosine and the limit omega dt = 2
//
// For one mass on one spring the leapfrog of theory.md §7.1 is the recurrence
// x^{n+1} - 2 x^n + x^{n-1} = -(omega dt)^2 x^n (theory.md §7.3). Started at the rest
// position with v^{1/2} = v0 its exact solution is the discrete sine
//     x^n = v0 dt sin(n phi) / sin(phi),   cos(phi) = 1 - (omega dt)^2 / 2,
// bounded while omega dt <= 2. Above 2, cos(phi) < -1, and
//     x^n = (-1)^{n+1} v0 dt sinh(n psi) / sinh(psi),   cosh(psi) = (omega dt)^2 / 2 - 1,
// which grows without bound (theory.md §22.1; check C7.1 of theory.md §10).
//
// The case is sharp because it compares the engine with the exact solution of the scheme
// itself, not with the continuous oscillator: any difference is a defect of the
// integration (a wrong half kick, a load taken at the wrong time), never a time-step error.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <algorithm>
#include <cmath>

namespace adem::verify {

namespace {

// ## Parameters
//
// 0.1 m/s gives an amplitude of 0.5 um, small against R, yet 1e8 times the round-off of the
// ball's absolute position; the divergent run starts at 1 mm/s and stops after 50 steps,
// while |x| is still much smaller than R (beyond that the ball would pass through the held
// one and the geometry would no longer be linear).
constexpr double v0 = 0.1;                            // [m/s]
constexpr double omega_dts[] = {0.1, 1.0, 1.999};     // omega dt, stable runs [-]
constexpr int steps = 400;
constexpr double divergent_omega_dt = 2.01;           // [-]
constexpr double divergent_v0 = 1.0e-3;               // [m/s]
constexpr int divergent_steps = 50;                   // even: x^50 has the sign of -x^1

// The discrete sine of theory.md §22.1.
double discrete_sine(double v_start, double dt, double omega_dt, int n)
{
    const double phi = std::acos(1.0 - 0.5 * omega_dt * omega_dt);
    return v_start * dt * std::sin(n * phi) / std::sin(phi);
}

}  // namespace

CaseResult elastic_central_difference(const CaseContext& ctx)
{
    CaseResult r;
    std::vector<PlotSeries> curves;

    // ## The stable runs against the discrete sine
    //
    // The oscillator of elastic_support.hpp, 400 steps at each omega dt. The deviation is
    // measured against the discrete amplitude v0 dt / sin(phi) and must stay below 1e-9 of it
    // at every step (C7.1): round-off over 400 steps is ~1e-13. At omega dt = 1.999, just
    // below the limit, the motion must stay bounded by that amplitude.
    for (const double wdt : omega_dts) {
        Oscillator o = oscillator(wdt, 0.0, Vec3(v0, 0, 0), Vec3::Zero());
        const double dt = o.w.settings.dt;
        const double amp = v0 * dt / std::sin(std::acos(1.0 - 0.5 * wdt * wdt));
        double worst = 0, largest = 0;
        Points comp, ref;
        for (int n = 1; n <= steps; ++n) {
            advance(o.w);
            const double x = o.w.balls[1].position.x() - o.rest;   // x^n after n steps
            const double e = discrete_sine(v0, dt, wdt, n);
            worst = std::max(worst, std::abs(x - e) / amp);
            largest = std::max(largest, std::abs(x));
            if (wdt == 1.0 && n <= 60) {
                comp.emplace_back(n, x / amp);
                ref.emplace_back(n, e / amp);
            }
        }
        r.checks.push_back(within("x^n vs the discrete sine, omega dt = " + format_number(wdt) + " (400 steps)", 0.0,
                                  worst, worst, "relative to the amplitude, largest", 1e-9));
        if (wdt == 1.999)
            r.checks.push_back(at_most_check("max |x| / discrete amplitude at omega dt = 1.999 (bounded)", 1.0 + 1e-9,
                                             largest / amp));
        if (wdt == 1.0) {
            curves.push_back(series("engine, omega dt = 1", comp, "points pt 7"));
            curves.push_back(series("discrete sine, cos phi = 1 - (omega dt)^2/2", ref));
        }
    }

    // ## Above the limit: the sinh solution
    //
    // x^50 must equal the sinh solution to 1e-9 relative, like the stable runs, and must
    // have grown by more than 1e4 over x^1 (at omega dt = 2.01 each step multiplies it by
    // about 1.22, theory.md §22.1).
    {
        const double wdt = divergent_omega_dt;
        Oscillator o = oscillator(wdt, 0.0, Vec3(divergent_v0, 0, 0), Vec3::Zero());
        for (int n = 1; n <= divergent_steps; ++n) advance(o.w);
        const double psi = std::acosh(0.5 * wdt * wdt - 1.0), x1 = divergent_v0 * o.w.settings.dt;
        const double exact = -x1 * std::sinh(divergent_steps * psi) / std::sinh(psi);   // n even
        const double x = o.w.balls[1].position.x() - o.rest;
        r.checks.push_back(relative_check("x^50 at omega dt = 2.01 vs -v0 dt sinh(50 psi)/sinh(psi) [m]", exact, x, 1e-9));
        r.checks.push_back(at_least_check("growth |x^50| / |x^1| at omega dt = 2.01 (divergent)", 1e4, std::abs(x) / x1));
    }
    figure(ctx, r, "discrete_cosine.png",
           {"Central difference on one spring, omega dt = 1", "step n", "x^n / amplitude", curves, 1.0, 1.0});
    r.summary = "One ball on one bond (axial k = K_nb A), started from rest position with v^{1/2} = 0.1 m/s "
                "(1 mm/s above the limit).";
    return r;
}

}  // namespace adem::verify
