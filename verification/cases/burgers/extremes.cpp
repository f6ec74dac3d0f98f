// # Extremes of tau/dt
//
// A real specimen mixes bonds whose Burger's times are millions of time steps long with
// contacts whose times are far shorter than one step. The update of theory.md §5.4 must behave
// at both ends (theory.md §5.5, check C5.8 of theory.md §10).
//
// Slow dashpots, tau >= 1e6 dt: under a ramp the channel is the spring K_m to first order in
// t/tau, F = K_m u [1 - t/2 (1/tau_m + K_m/(K_k tau_k))]; the DEM must reproduce the first-order
// deviation itself, not just the elastic force. Fast dashpots, tau <= 1e-4 dt: nothing may
// become non-finite or grow, but the trapezoid rings, rho ~ -1, so a relaxation has not
// relaxed after 200 steps although G(200 dt) is zero to any precision. What is right is the
// mean of two consecutive steps, which sits at the quasi-static value.
//
// The case is sharp because it asserts the ringing rather than hiding it: the force must equal
// the discrete modes a1 rho1^n + a2 rho2^n to round-off, change sign at every step, and still be
// at least half its start after 200 steps. A scheme that damped the ringing (an L-stable one)
// would fail here, and so would one that let it grow.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// Both dashpot times are the same multiple of dt in each run (tau_m = tau_k = tau), and the
// Kelvin spring is a tenth, one or ten times the Maxwell spring.
constexpr double long_taus[] = {1e6, 1e8};      // tau / dt of the slow runs      [-]
constexpr double short_taus[] = {1e-4, 1e-6};   // tau / dt of the fast runs      [-]
constexpr double k_ratios[] = {0.1, 1.0, 10.0}; // K_k / K_m                      [-]
constexpr double long_dt = 1e-3;                // time step of the slow runs     [s]
constexpr double long_rate = 1e-4;              // ramp rate of the slow runs     [m/s]
constexpr double long_k_m = 5e6;                // K_m of the slow runs           [N/m]
constexpr int long_steps = 1000;                // t/tau <= 1e-3 at the end       [-]
constexpr double short_dt = 1.0;                // time step of the fast runs     [s]
constexpr double short_u0 = 1e-3;               // relaxation step u0             [m]
constexpr double short_rate = 1e-3;             // ramp rate of the fast runs     [m/s]
constexpr double short_k_m = 1e6;               // K_m of the fast runs           [N/m]
constexpr int short_steps = 200;                // steps of each fast run         [-]

}  // namespace

CaseResult burgers_extremes(const CaseContext& ctx)
{
    CaseResult res;

    // ## Slow dashpots: the first-order elastic ramp
    //
    // We compare the DEM with the first-order expansion and divide by the deviation of that
    // expansion from K_m u, so what is measured is the error in the viscous correction itself.
    // The next term of the expansion is of relative size t/tau <= 1e-3 times the stiffness
    // ratios, hence the tolerance of 1 % of the deviation (theory.md §5.5).
    double long_worst = 0.0;
    for (double tau_dt : long_taus)
        for (double kk_ratio : k_ratios) {
            const double dt = long_dt, v = long_rate, km = long_k_m, kk = kk_ratio * km;
            const Constants c{km, tau_dt * dt * km, kk, tau_dt * dt * kk};
            const auto f = channel_forces(params_of(c), {}, [&](int) { return v * dt; }, long_steps, dt);
            for (int k = 1; k <= long_steps; ++k) {
                const double t = k * dt, elastic = km * v * t;
                const double approx = elastic * (1.0 - 0.5 * t * (1.0 / tau_m(c) + km / (kk * tau_k(c))));
                long_worst = std::max(long_worst, std::abs(f[k - 1] - approx) / std::abs(elastic - approx));
            }
        }
    res.checks.push_back(at_most_check("tau >= 1e6 dt: |F - first-order elastic| / deviation from K_m u", 0.01, long_worst));

    // ## Fast dashpots: relaxation and ramp
    //
    // Relaxation from F = K_m u0 and a ramp from rest, for each fast channel. The discrete
    // solution of the relaxation is a1 rho1^n + a2 rho2^n with rho_i of the oracle's rates
    // (theory.md §5.4); a1, a2 follow from F^0 and F^1. What is counted: non-finite forces;
    // forces above their bound (K_m u0 when relaxing, K_m |du| per step under the ramp); steps
    // without a sign change; two-step means off the quasi-static value (0, or v C_m) by more
    // than the initial deviation times 2/(r1 dt) (theory.md §5.5).
    int non_finite = 0, unbounded = 0, not_alternating = 0, mean_off = 0, ramp_unbounded = 0, ramp_mean_off = 0;
    double modal = 0.0, still = inf;
    Points ring, mean;
    for (double tau_dt : short_taus)
        for (double kk_ratio : k_ratios) {
            const double dt = short_dt, u0 = short_u0, km = short_k_m, kk = kk_ratio * km;
            const Constants c{km, tau_dt * dt * km, kk, tau_dt * dt * kk};
            const oracle::BurgersRates r = oracle::rates(c);
            const Eigen::Vector2d rho((1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt), (1 - 0.5 * r.r2 * dt) / (1 + 0.5 * r.r2 * dt));
            const double f0 = km * u0;
            const int n = short_steps;
            const auto f = channel_forces(params_of(c), {f0, 0.0}, [](int) { return 0.0; }, n, dt);
            const double a2 = (f[0] - rho(0) * f0) / (rho(1) - rho(0)), a1 = f0 - a2;
            for (int k = 1; k <= n; ++k) {
                const double fk = f[k - 1];
                non_finite += !std::isfinite(fk);
                unbounded += std::abs(fk) > f0;
                modal = std::max(modal, std::abs(fk - (a1 * std::pow(rho(0), k) + a2 * std::pow(rho(1), k))) / f0);
                if (k > 1) not_alternating += !(fk * f[k - 2] < 0.0);
                if (k < n) mean_off += std::abs(0.5 * (fk + f[k])) > f0 * 2.0 / (r.r1 * dt);
                if (tau_dt == short_taus[0] && kk_ratio == 1.0 && k <= 60) {
                    ring.emplace_back(k, fk / f0);
                    if (k < n) mean.emplace_back(k + 0.5, 0.5 * (fk + f[k]) / f0);
                }
            }
            still = std::min(still, std::abs(f.back()) / f0);
            const double v = short_rate;
            const auto fr = channel_forces(params_of(c), {}, [&](int) { return v * dt; }, n, dt);
            for (int k = 1; k <= n; ++k) {
                non_finite += !std::isfinite(fr[k - 1]);
                ramp_unbounded += std::abs(fr[k - 1]) > km * v * dt;
                if (k < n) ramp_mean_off += std::abs(0.5 * (fr[k - 1] + fr[k]) - v * c.c_maxwell) > v * c.c_maxwell * 2.0 / (r.r1 * dt);
            }
        }

    // ## Comparison
    //
    // The counts must be zero. The modal form is an identity of the linear map, so 1e-9 is
    // round-off over 200 powers of rho. The lower bound 0.5 on |F^200| is what makes the case
    // sharp: the ringing modes keep about 0.92 of K_m u0 after 200 steps here (theory.md §5.5),
    // and a scheme that damped them would give about 0.
    res.checks.push_back(at_most_check("tau <= 1e-4 dt: non-finite forces", 0.0, non_finite));
    res.checks.push_back(at_most_check("relaxation: steps with |F| > K_m u0", 0.0, unbounded));
    res.checks.push_back(at_most_check("relaxation vs the discrete modes a1 rho1^n + a2 rho2^n / (K_m u0) (round-off)", 1e-9, modal));
    res.checks.push_back(at_most_check("relaxation: steps without a sign change (period-2 ringing)", 0.0, not_alternating));
    res.checks.push_back(at_least_check("relaxation: min |F^200|/(K_m u0) (not relaxed, though G(200 dt) = 0)", 0.5, still));
    res.checks.push_back(at_most_check("relaxation: two-step means off 0 by more than K_m u0 2/(r1 dt)", 0.0, mean_off));
    res.checks.push_back(at_most_check("ramp: steps with |F| > K_m |du|", 0.0, ramp_unbounded));
    res.checks.push_back(at_most_check("ramp: two-step means off v C_m by more than v C_m 2/(r1 dt)", 0.0, ramp_mean_off));

    // ## The figure
    //
    // The first 60 steps of one fast relaxation: F^n alternates between about +1 and -1 of
    // K_m u0, while the two-step mean sits at 0. With tau << dt, read averages, not steps.
    figure(ctx, res, "ringing.png", {"C5.8 relaxation at tau = 1e-4 dt: the trapezoid rings, the two-step mean is relaxed",
                                     "step n", "F / (K_m u0) [-]",
                                     {series("F^n", ring, "linespoints pt 7 ps 0.5"),
                                      series("(F^n + F^(n+1))/2", mean, "linespoints pt 5 ps 0.5")}});
    res.summary = "long times: " + fmt(long_worst) + " of the deviation; short times: |F^200| >= " + fmt(still) +
                  " K_m u0, modal error " + fmt(modal);
    return res;
}

}  // namespace adem::verify
