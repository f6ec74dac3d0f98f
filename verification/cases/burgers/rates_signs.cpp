// # Relaxation rates and signs of 200 random channels
//
// Every closed form of the Burger's channel rests on a few facts about its two relaxation
// rates r1 < r2, the roots of p2 r^2 - p1 r + 1 = 0 (theory.md §5.1): they are real, distinct
// and straddle the Kelvin rate, r1 < 1/tau_k < r2, because the polynomial equals -C_m/C_k < 0
// at r = 1/tau_k. It follows that both amplitudes of G are positive, that G is positive and
// decreasing, and that a ramp reversed at t1 has its zero-force time t0 in (t1, 2 t1) and is
// tensile at 2 t1 (theory.md §5.2; check C5.2b of theory.md §10).
//
// The case is sharp because it draws channels over six decades of every constant, which
// reaches sets where r1 tau_k or r2 tau_k come within a few parts per million of 1: a formula
// for the rates that cancelled digits would break exactly there. Every assertion is an exact
// inequality, counted over all sets; the expected count is zero.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// A fixed seed, so every run draws the same channels; each constant is 10^x with x uniform
// in [-3, 3] (in the constant's SI unit); G is sampled on 401 points out to 5/r1, where the
// slow mode has decayed to e^-5.
constexpr unsigned seed = 52;          // of the random draws                      [-]
constexpr int sets = 200;              // random channels                         [-]
constexpr double decades = 3.0;        // constants from 10^-3 to 10^3            [-]
constexpr int g_intervals = 400;       // G sampled at k/400 of 5/r1, k = 0..400  [-]

std::string of(int count) { return " (of " + std::to_string(count) + ")"; }

}  // namespace

CaseResult burgers_rates_signs(const CaseContext& ctx)
{
    CaseResult res;

    // ## The sweep
    //
    // For each channel: the rates and their distance from the Kelvin rate, the amplitudes of
    // G, G along its whole decay, and two reversals, at t1 = 1/r1 (slow) and t1 = 1/r2 (fast).
    // The oracle computes the rates without cancellation (theory.md §5.1); what is counted is
    // every violation of an inequality the theory proves.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> e(-decades, decades);
    int rate_order = 0, amplitudes = 0, g_sign = 0, t0_inside = 0, tensile = 0;
    double min_gap1 = inf, min_gap2 = inf;   // min of 1 - r1 tau_k and r2 tau_k - 1
    std::vector<std::pair<double, double>> r_tau;
    for (int i = 0; i < sets; ++i) {
        const Constants c{std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng))};
        const oracle::BurgersRates r = oracle::rates(c);
        const double tk = tau_k(c);
        rate_order += !(r.r1 < 1.0 / tk && 1.0 / tk < r.r2);
        min_gap1 = std::min(min_gap1, 1.0 - r.r1 * tk);
        min_gap2 = std::min(min_gap2, r.r2 * tk - 1.0);
        r_tau.emplace_back(r.r1 * tk, r.r2 * tk);
        const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
        amplitudes += !(s.a1 > 0.0 && s.a2 > 0.0);
        double prev = inf;
        for (int k = 0; k <= g_intervals; ++k) {
            const double g = oracle::relaxation_modulus(s, 5.0 / r.r1 * k / g_intervals);
            g_sign += !(g > 0.0 && g < prev);
            prev = g;
        }
        for (double t1 : {1.0 / r.r1, 1.0 / r.r2}) {
            const double t0 = oracle::zero_force_time(c, t1);
            t0_inside += !(t0 > t1 && t0 < 2.0 * t1);
            tensile += !(oracle::ramp_unload_force(c, 1.0, t1, 2.0 * t1) < 0.0);
        }
    }

    // ## Comparison
    //
    // Counts of violations at most 0, and the two smallest gaps at least 0: no tolerance, since
    // the theory leaves no room for any.
    res.checks.push_back(at_most_check("sets violating r1 < 1/tau_k < r2" + of(sets), 0.0, rate_order));
    res.checks.push_back(at_least_check("min over sets of 1 - r1 tau_k", 0.0, min_gap1));
    res.checks.push_back(at_least_check("min over sets of r2 tau_k - 1", 0.0, min_gap2));
    res.checks.push_back(at_most_check("sets with an amplitude a_i <= 0" + of(sets), 0.0, amplitudes));
    res.checks.push_back(at_most_check("samples of G not positive or not decreasing" + of(sets * (g_intervals + 1)), 0.0, g_sign));
    res.checks.push_back(at_most_check("reversals (t1 = 1/r1, 1/r2) with t0 outside (t1, 2 t1)" + of(2 * sets), 0.0, t0_inside));
    res.checks.push_back(at_most_check("reversals with F(2 t1) >= 0" + of(2 * sets), 0.0, tensile));

    // ## The figure
    //
    // r tau_k of both rates (log axis) for every set, sorted by the slow one: the slow rates lie
    // below the line r tau_k = 1, the fast ones above it, and the closest approaches are visible.
    std::sort(r_tau.begin(), r_tau.end());
    Points p1, p2, zero;
    for (std::size_t i = 0; i < r_tau.size(); ++i) {
        p1.emplace_back(i, r_tau[i].first);
        p2.emplace_back(i, r_tau[i].second);
    }
    zero = {{0.0, 1.0}, {sets - 1.0, 1.0}};
    figure(ctx, res, "rates.png", {"C5.2b relaxation rates of " + std::to_string(sets) + " random channels (constants 1e-3..1e3)",
                                   "parameter set (sorted by r1 tau_k)", "r tau_k [-]",
                                   {series("r1 tau_k (slow)", p1, "points pt 7 ps 0.6"),
                                    series("r2 tau_k (fast)", p2, "points pt 5 ps 0.6"), series("r = 1/tau_k", zero)},
                                   1.0, 1.0, false, true});
    res.summary = std::to_string(sets) + " sets: min 1 - r1 tau_k = " + fmt(min_gap1) + ", min r2 tau_k - 1 = " + fmt(min_gap2) +
                  "; no sign violation";
    return res;
}

}  // namespace adem::verify
