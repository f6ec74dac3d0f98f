// # Limits of the Burger's channel
//
// Push one spring or dashpot of a Burger's channel towards zero or infinity and it turns into
// a simpler model (theory.md §5.3, check C5.4 of theory.md §10): C_m -> inf gives a standard
// linear solid; K_k -> inf or C_k -> inf the Maxwell element (K_m, C_m); C_k -> 0 a Maxwell
// element with the series spring K_m K_k/(K_m + K_k); C_m, C_k -> inf the spring K_m;
// C_m -> inf with C_k -> 0 the series spring; K_m -> inf a channel without instantaneous
// elasticity, whose creep starts from u = 0.
//
// The case is sharp because each limit model is written from its own mechanics
// (oracle::sls_spectrum, maxwell_spectrum, elastic_spectrum, and the creep compliance below),
// not by taking a limit of the Burger's formulas: both the DEM update and the Burger's closed
// form, evaluated with one constant 1e9 away from the base channel, must agree with it. The
// update must also stay finite where the literal form of theory.md §5.4 would form inf/inf.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// A base channel with tau_m = 2 s, tau_k = 0.5 s and K_k = K_m/2; one constant at a time is
// multiplied or divided by `ratio`. The ramp is slow and long enough to show each model's
// shape; the time step is fine enough that the trapezoid's own error, v sum w (r dt)^2/12 of
// the force, stays near 3e-8, well under the tolerance.
constexpr double km = 1e6;       // K_m [N/m]
constexpr double cm = 2e6;       // C_m [N s/m]
constexpr double kk = 5e5;       // K_k [N/m]
constexpr double ck = 2.5e5;     // C_k [N s/m]
constexpr double ratio = 1e9;    // how far one constant is pushed        [-]
constexpr double v = 1e-6;       // ramp rate                             [m/s]
constexpr double dt = 1e-4;      // time step                             [s]
constexpr double t_end = 6.0;    // ramp and creep duration, 3 tau_m      [s]
constexpr double f0 = 1.0;       // creep force of the K_m -> inf limit    [N]

struct Limit {
    std::string name;
    Constants c;                      // the Burger's channel with one constant pushed
    oracle::RelaxationSpectrum ref;   // the limit model
};

}  // namespace

CaseResult burgers_limits(const CaseContext& ctx)
{
    CaseResult res;
    const double ks = km * kk / (km + kk);   // the two springs in series [N/m]
    const std::vector<Limit> cases = {
        {"C_m -> inf: standard linear solid", {km, ratio * cm, kk, ck}, oracle::sls_spectrum(km, kk, ck)},
        {"K_k -> inf: Maxwell (K_m, C_m)", {km, cm, ratio * kk, ck}, oracle::maxwell_spectrum(km, cm)},
        {"C_k -> inf: Maxwell (K_m, C_m)", {km, cm, kk, ratio * ck}, oracle::maxwell_spectrum(km, cm)},
        {"C_k -> 0: Maxwell (K_m K_k/(K_m+K_k), C_m)", {km, cm, kk, ck / ratio}, oracle::maxwell_spectrum(ks, cm)},
        {"C_m, C_k -> inf: spring K_m", {km, ratio * cm, kk, ratio * ck}, oracle::elastic_spectrum(km)},
        {"C_m -> inf, C_k -> 0: spring K_m K_k/(K_m+K_k)", {km, ratio * cm, kk, ck / ratio}, oracle::elastic_spectrum(ks)},
    };
    const int n = static_cast<int>(std::lround(t_end / dt));
    const std::string pushed = "1e" + std::to_string(std::lround(std::log10(ratio)));   // the ratio as text
    PlotSpec plot{"C5.4 limits: ramp force of channels with one constant pushed " + pushed + " to its limit", "t [s]",
                  "F / max F of the limit model [-]", {}};
    double worst_all = 0.0;

    // ## Six limits under a ramp
    //
    // Each channel is ramped from rest; the limit model's force is v Phi of its own spectrum.
    // The largest deviation over the run, in units of the limit model's largest force, must be
    // below 1e-6 (theory.md §10): the approach to the limit is first order in 1/ratio, about
    // t/(1e9 tau) ~ 1e-8 here, and the trapezoid adds ~3e-8, so 1e-6 leaves a wide margin while
    // a wrong limit (a spring missing, a wrong series value) misses by order one.
    for (const Limit& l : cases) {
        const auto forces = channel_forces(params_of(l.c), {}, [&](int) { return v * dt; }, n, dt);
        double peak = 0.0;
        for (int k = 1; k <= n; ++k) peak = std::max(peak, std::abs(v * oracle::relaxation_integral(l.ref, k * dt)));
        double e_dem = 0.0, e_cf = 0.0;
        Points dem, ref;
        for (int k = 1; k <= n; ++k) {
            const double t = k * dt, want = v * oracle::relaxation_integral(l.ref, t);
            e_dem = std::max(e_dem, std::abs(forces[k - 1] - want) / peak);
            e_cf = std::max(e_cf, std::abs(oracle::ramp_force(l.c, v, t) - want) / peak);
            if (k % 200 == 0) dem.emplace_back(t, forces[k - 1] / peak);
            if (k % 3000 == 0) ref.emplace_back(t, want / peak);
        }
        worst_all = std::max(worst_all, e_dem);
        res.checks.push_back(within(l.name + ": DEM ramp force vs the limit model, 0-6 s", v * oracle::relaxation_integral(l.ref, t_end),
                                    forces.back(), e_dem, "max abs error / max F", 1e-6));
        res.checks.push_back(within(l.name + ": Burger's closed form vs the limit model", v * oracle::relaxation_integral(l.ref, t_end),
                                    oracle::ramp_force(l.c, v, t_end), e_cf, "max abs error / max F", 1e-6));
        plot.series.push_back(series("DEM, " + l.name, dem));
        plot.series.push_back(series("limit model", ref, "points pt 6 ps 1.2"));
    }

    // ## K_m -> inf: creep without an instantaneous spring
    //
    // With a rigid first spring nothing responds at once: creep starts from u = 0 and follows
    // J = t/C_m + (1 - e^(-t/tau_k))/K_k (theory.md §5.3). The DEM creeps through the
    // force-driven inverse from the post-jump state u = F0/K_m, here a negligible 2e-10 of the
    // final creep; the same 1e-6, now of the largest displacement, applies.
    {
        const Constants c{ratio * km, cm, kk, ck};
        auto j = [&](double t) { return t / cm + (1.0 - std::exp(-t * kk / ck)) / kk; };
        double e = 0.0, peak = 0.0;
        for (int k = 1; k <= n; ++k) peak = std::max(peak, f0 * j(k * dt));
        const CreepHistory creep = channel_creep(c, f0, n, dt);
        for (int k = 1; k <= n; ++k) e = std::max(e, std::abs(creep.u[k - 1] - f0 * j(k * dt)) / peak);
        worst_all = std::max(worst_all, e);
        res.checks.push_back(within("K_m -> inf: DEM creep vs J = t/C_m + (1 - e^(-t/tau_k))/K_k, 0-6 s", f0 * j(t_end),
                                    creep.u.back(), e, "max abs error / max u", 1e-6));
    }

    // ## The figure
    //
    // Every limit's DEM force normalised by the limit model's maximum, the model's points on
    // it: the two springs are straight lines, the Maxwell curves saturate, the standard linear
    // solid relaxes towards its long-time stiffness.
    figure(ctx, res, "limits.png", plot);
    res.summary = "7 limits at ratio " + pushed + ": worst DEM error " + fmt(worst_all) + " of the limit model's max (tolerance 1e-6)";
    return res;
}

}  // namespace adem::verify
