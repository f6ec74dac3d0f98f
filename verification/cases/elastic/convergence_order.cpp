// # Second-order convergence of the leapfrog
//
// The leapfrog of theory.md §7.1 is second order: with the consistent start v^{1/2} = v^0 +
// dt a^0 / 2, the error of x(T) falls as dt^2. For one spring the leading error is known in
// closed form: the discrete sine v0 dt sin(n phi) / sin(phi) has the amplitude error
// (omega dt)^2 / 8 and the phase error (omega T)(omega dt)^2 / 24, so at omega T the error
// relative to v0 / omega is (omega dt)^2 |sin(omega T) / 8 + omega T cos(omega T) / 24|
// (theory.md §7.3, §22.2; check C7.1 of theory.md §10).
//
// The case is sharp twice over: the observed order must be 2, and the error itself must
// equal its leading term, which pins the coefficient and not only the slope.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include "engine/step.hpp"

#include <cmath>
#include <iterator>

namespace adem::verify {

namespace {

// ## Parameters
constexpr double v0 = 1.0e-3;                                        // v^{1/2} [m/s]
constexpr double omega_t = 10.0;                                     // omega T [-]
constexpr double omega_dts[] = {0.2, 0.1, 0.05, 0.025, 0.0125};      // omega dt, halved [-]

}  // namespace

CaseResult elastic_convergence_order(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM runs against (v0 / omega) sin(omega t)
    //
    // The oscillator of elastic_support.hpp, run to omega T = 10 at each omega dt; the
    // error is relative to the amplitude v0 / omega.
    Points errs;
    std::vector<double> e;
    for (const double wdt : omega_dts) {
        Oscillator o = oscillator(wdt, 0.0, Vec3(v0, 0, 0), Vec3::Zero());
        const int n = static_cast<int>(std::lround(omega_t / wdt));
        for (int k = 0; k < n; ++k) advance(o.w);
        const double exact = v0 / o.omega * std::sin(o.omega * n * o.w.settings.dt);   // v(0) = v0 at x = 0
        e.push_back(std::abs(o.w.balls[1].position.x() - o.rest - exact) / (v0 / o.omega));
        errs.emplace_back(wdt, e.back());
    }

    // ## Comparison
    //
    // The order from the last halving, 2 within 0.05: the next term is O(dt^4), so at
    // omega dt = 0.0125 the observed order differs from 2 by ~1e-3. The error at the finest
    // step equals the leading term to 1 %: what is left is that O(dt^4) term.
    const double order = std::log2(e[e.size() - 2] / e.back());
    r.checks.push_back(absolute_check("observed order of x(T), last halving", 2.0, order, 0.05, "-"));
    const double wdt = omega_dts[std::size(omega_dts) - 1];
    const double lead = wdt * wdt * std::abs(std::sin(omega_t) / 8.0 + omega_t * std::cos(omega_t) / 24.0);
    r.checks.push_back(relative_check("error at omega dt = 0.0125 vs (omega dt)^2 |sin(wT)/8 + wT cos(wT)/24|", lead,
                                      e.back(), 0.01));
    Points slope;
    for (const auto& pt : errs) slope.emplace_back(pt.first, e.back() * std::pow(pt.first / wdt, 2.0));
    figure(ctx, r, "convergence.png",
           {"Leapfrog convergence at omega T = 10", "omega dt [-]", "|x - x_exact| / amplitude [-]",
            {series("engine", errs, "linespoints pt 7"), series("slope 2", slope, "lines dt 2")}, 1.0, 1.0, true, true});
    r.summary = "Error of x(T) at omega dt = 0.2, 0.1, 0.05, 0.025, 0.0125: order " + format_number(order) + ".";
    return r;
}

}  // namespace adem::verify
