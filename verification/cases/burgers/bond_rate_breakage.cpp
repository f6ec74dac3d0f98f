// # Rate-dependent breakage of a Burger's bond
//
// Two held balls on a Burger's bond are moved apart at a constant stretch rate v, or spun in
// opposite senses at a constant relative rate theta' (pure bending). The rim stress is then
// sigma = v Phi_a(t), or R_bar theta' Phi_a(t), with Phi_a the Phi of theory.md §5.2 built from
// the per-area normal fibre (theory.md §6.4). Phi_a rises monotonically to c_mn, so the bond
// breaks if and only if the rate times c_mn exceeds the tensile strength sigma_c, and it breaks
// at the time t* that solves rate Phi_a(t*) = sigma_c (check C6.4 of theory.md §10).
//
// The case is sharp on both sides of the threshold. Above it (rate c_mn = 3 sigma_c) the
// engine must break the bond in the one step that contains t*; below it (0.8 sigma_c) it must
// not break in ten Maxwell times, although the stress climbs to more than three quarters of the
// strength. Stretch and bending reach the rim stress through different channels of the bond
// and must give the same answer.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "engine/step.hpp"
#include "laws/burgers_bond.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// Balls of 1 and 2 mm bonded by the mastic of theory.md §9.2 as fibres (rule 4 of theory.md
// §6.2, tau_m = 2 s, tau_k = 0.5 s); the shear strength is out of reach, so only sigma_c can
// break the bond. Each run lasts ten Maxwell times.
constexpr double r_a = 1e-3;           // radius of ball a           [m]
constexpr double r_b = 2e-3;           // radius of ball b           [m]
constexpr double lambda = 0.5;         // radius multiplier          [-]
constexpr double n_b = 2.5;            // bond stiffness ratio       [-]
constexpr double density = 2650.0;     // of both balls              [kg/m^3]
constexpr double sigma_c = 1e6;        // tensile strength           [Pa]
constexpr double tau_c = 1e30;         // shear strength, unreachable [Pa]
constexpr double dt = 1e-3;            // time step                  [s]
constexpr double run_time = 20.0;      // length of each run         [s]
constexpr double ratios[] = {3.0, 0.8};   // rate c_mn / sigma_c: above, then below [-]

// What one run measures.
struct BreakRun {
    int broke_step = -1;       // engine step whose update broke the bond (its state time is step dt)
    double sigma_error = 0.0;  // max |sigma_max - rate Phi_a| over the intact steps [Pa]
    double last_sigma = 0.0;   // sigma_max after the last intact step [Pa]
    Points sigma;              // sigma_max / sigma_c against t
};

// ## One run through the engine
//
// Both balls are prescribed. For stretch ball a moves away at v; for bending ball a spins at
// +rate/(2 R_bar) and ball b at -rate/(2 R_bar) about z, so the relative rotation rate is
// rate/R_bar and the rim moves at `rate`. The unequal radii make the bending also shear the contact point, which loads only
// tau_max, and its strength is out of reach. After each step we compare the bond's sigma_max
// with rate Phi_a(t) and stop at the first breakage.
BreakRun rate_break(const BurgersFibre& f, double rate, bool bending, int steps)
{
    World w = bonded_balls(r_a, r_b, density, f, n_b, lambda, sigma_c, tau_c);
    w.balls[0].fixed = w.balls[1].fixed = true;
    const double r_bar = w.burgers_bonds[0].params.radius;
    if (bending) {
        w.balls[0].spin = Vec3(0, 0, 0.5 * rate / r_bar);
        w.balls[1].spin = Vec3(0, 0, -0.5 * rate / r_bar);
    } else {
        w.balls[0].velocity = Vec3(-rate, 0, 0);
    }
    w.settings.dt_fixed = dt;
    prepare(w);
    const Constants fa = per_area(f);
    BreakRun out;
    for (int k = 1; k <= steps; ++k) {
        advance(w);
        if (!w.breakages.empty()) {
            out.broke_step = static_cast<int>(w.breakages.front().step);
            return out;
        }
        const auto& b = w.burgers_bonds.at(0);
        const double sigma = BurgersBond::sigma_max(b.params, b.state), t = k * dt;
        out.sigma_error = std::max(out.sigma_error, std::abs(sigma - rate * oracle::relaxation_integral(fa, t)));
        out.last_sigma = sigma;
        if (k % 10 == 0) out.sigma.emplace_back(t, sigma / sigma_c);
    }
    return out;
}

}  // namespace

CaseResult burgers_bond_rate_breakage(const CaseContext& ctx)
{
    CaseResult res;
    const BurgersFibre f = mastic_fibres(r_a + r_b);
    const Constants fa = per_area(f);
    const int steps = static_cast<int>(std::lround(run_time / dt));
    PlotSpec plot{"C6.4 rim stress under a constant stretch or bending rate (rate x c_mn = 3 and 0.8 sigma_c)", "t [s]",
                  "sigma_max / sigma_c [-]", {}};
    std::string summary;
    for (bool bending : {false, true}) {
        const std::string what = bending ? "bending" : "stretch";
        for (double ratio : ratios) {
            const double rate = ratio * sigma_c / f.c_maxwell;   // v [m/s], or R_bar theta'
            const BreakRun run = rate_break(f, rate, bending, steps);

            // ## The stress history
            //
            // The rim stress is a ramp of the per-area fibre, so the trapezoid's ramp bound
            // per area, rate sum w_i (r_i dt)^2/12 (burgers_case_support.hpp), bounds its
            // error over the intact steps.
            const double sigma_tol = ramp_bound(fa, rate, dt);
            res.checks.push_back(within(what + ", rate c_mn/sigma_c = " + fmt(ratio) + ": sigma_max vs rate Phi_a(t) [Pa]", 0.0,
                                        run.sigma_error, run.sigma_error / sigma_tol,
                                        "max abs error / trapezoid bound rate sum w_i (r_i dt)^2/12", 1.0));
            Points closed;
            for (int i = 0; i <= 100; ++i) {
                const double t = run_time * i / 100.0;
                closed.emplace_back(t, rate * oracle::relaxation_integral(fa, t) / sigma_c);
            }
            plot.series.push_back(series("DEM " + what + " " + fmt(ratio), run.sigma, "lines"));
            if (!bending) plot.series.push_back(series("rate Phi_a(t), " + fmt(ratio), closed, "lines dt 2"));

            if (ratio > 1.0) {
                // ## Above the threshold: the break time
                //
                // t* by bisection on rate Phi_a(t) = sigma_c (Phi_a increases). The bond is
                // tested after each update, so the breaking step's state time t_b must satisfy
                // t_b - dt < t* <= t_b. The stress error moves the crossing by
                // sigma_tol / (rate G_a(t*)), so the window is widened by that much; the error
                // is the distance outside the window, and must be zero.
                double lo = 0.0, hi = 100.0;
                for (int i = 0; i < 200; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (rate * oracle::relaxation_integral(fa, mid) < sigma_c ? lo : hi) = mid;
                }
                const double t_star = lo;
                const double t_break = run.broke_step * dt;
                const double slack = sigma_tol / (rate * oracle::relaxation_modulus(fa, t_star));
                Check c = within(what + ": break time (state time of the breaking step) vs t* [s]", t_star, t_break,
                                 run.broke_step < 0 ? inf : std::max(0.0, t_break - dt - slack - t_star) + std::max(0.0, t_star - t_break - slack),
                                 "outside (t* , t* + dt] widened by the stress error", 0.0);
                res.checks.push_back(c);
                if (!bending) plot.series.push_back(marker("t* = " + fmt(t_star, 6) + " s", t_star, 0.0, 1.2));
                summary += what + " t* = " + fmt(t_star, 6) + " s, broke at " + fmt(t_break, 6) + " s; ";
            } else {
                // ## Below the threshold
                //
                // No breakage over the whole run, and a final stress above 0.75 sigma_c: the
                // bond came close, so a law that broke early would have been caught.
                res.checks.push_back(at_most_check(what + ", below threshold: breakages in " + fmt(run_time / tau_m(fa)) + " tau_m",
                                                   0.0, run.broke_step >= 0 ? 1.0 : 0.0));
                res.checks.push_back(at_least_check(what + ", below threshold: sigma at " + fmt(run_time) +
                                                        " s / sigma_c (the test is sharp)",
                                                    0.75, run.last_sigma / sigma_c));
            }
        }
    }

    // ## The figure
    //
    // sigma_max / sigma_c against t: the fast runs climb through 1 at t* and stop (broken), the
    // slow ones saturate below 0.8; stretch and bending coincide.
    plot.series.push_back(series("sigma_c", {{0.0, 1.0}, {run_time, 1.0}}, "lines dt 4"));
    figure(ctx, res, "rate_breakage.png", plot);
    res.summary = summary;
    return res;
}

}  // namespace adem::verify
