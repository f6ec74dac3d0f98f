// # Bending creep of a free ball on a Burger's bond
//
// Ball 1 of a bonded pair (ball 0 held) is loaded from t = 0 by a constant moment M0 about an
// axis normal to the bond. Quasi-statically the bending moment is M0 and the ball turns as
// theta = M0 J_b(t), J_b the creep compliance of the I-scaled bending channel (theory.md
// §6.4). Dynamically the sudden load rings first: the ball rolls about the bond and drags the
// shear channel along, so the period that matters, T_n, is that of the slow mode of
// (y, theta). Local damping (theory.md §7.4) acts on that ringing, and the Burger's dashpots
// remember what it did as a time lag behind M0 J_b. The verification matrix bounds the lag by
// 0.5 T_n (check C6.3 of theory.md §10) and asks it to scale as 1/tau_m.
//
// The case is sharp because it goes through the whole engine (World, prepare, advance) and
// measures a small, signed quantity: the lag must be behind, not ahead, below the bound, and
// halve when tau_m doubles. The time step is chosen so that the undamped ringing averages out
// exactly over the measuring window, so what is left is the lag alone.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "engine/step.hpp"
#include "laws/burgers_bond.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// Two equal balls of 1 mm, a bond with lambda = 0.5 and n_b = 2.5, a stiff fibre, and Burger's
// times set as multiples of the natural period: tau_m = `periods` T_n, tau_k = tau_m/4,
// K_k = K_m/2. The quick run measures alpha_d = 0.7 (PFC's default) at 50 and 100 T_n; --full
// adds alpha_d = 0 and 0.3 and 200 T_n.
constexpr double radius = 1e-3;       // both balls                      [m]
constexpr double density = 2650.0;    // of both balls                   [kg/m^3]
constexpr double lambda = 0.5;        // radius multiplier               [-]
constexpr double n_b = 2.5;           // bond stiffness ratio            [-]
constexpr double k_mn = 5e11;         // Maxwell fibre stiffness         [Pa/m]
constexpr double record_periods = 100.0;   // the figure: the last alpha_d at this tau_m / T_n [-]

// The runs: every alpha_d at every tau_m.
struct Sweep {
    std::vector<double> alphas;    // local damping alpha_d     [-]
    std::vector<double> periods;   // tau_m / T_n               [-]
};
const Sweep quick_sweep{{0.7}, {50.0, 100.0}};
const Sweep full_sweep{{0.0, 0.3, 0.7}, {50.0, 100.0, 200.0}};

// What one run measures.
struct CreepRun {
    double lag = 0.0;      // time lag / tau_m of theta behind M0 J_b (5-period means)
    Points theta, ref;     // theta / (M0/K_m,b) against t / tau_m
};

// ## One run
//
// The natural period: the energy K_s (y - R theta)^2/2 + k_b theta^2/2 with the instantaneous
// springs K_m of shear and bending, and the inertias m and 2/5 m R^2, give a 2 x 2 eigenproblem
// whose slow mode is the rolling mode of theory.md §6.4.
//
// The time step: a whole number N of steps per discrete slow period, omega dt = 2 sin(pi/N)
// (theory.md §7.3), the smallest N from 8 up that keeps dt within 0.9 of the engine's stable
// estimate.
// Then a mean over 5 whole periods cancels the undamped ringing exactly.
//
// The lag: from 3 tau_m = 12 tau_k on, when the Kelvin element has forgotten the transient,
// the mean deficit of theta behind M0 J_b over 5 periods, divided by the mean creep rate
// M0 J_b'(t): the time by which the ball runs behind the quasi-static answer.
CreepRun bending_creep(double periods, double alpha, bool record)
{
    const double r_bar = lambda * radius, inertia_disk = pi * std::pow(r_bar, 4) / 4.0, area = pi * r_bar * r_bar;
    const double mass = density * 4.0 / 3.0 * pi * std::pow(radius, 3), inertia = 0.4 * mass * radius * radius;
    const double k_s = k_mn * area / n_b, k_b = k_mn * inertia_disk;
    Eigen::Matrix2d k;
    k << k_s, -radius * k_s, -radius * k_s, radius * radius * k_s + k_b;
    const Eigen::Vector2d m_is(1.0 / std::sqrt(mass), 1.0 / std::sqrt(inertia));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m_is.asDiagonal() * k * m_is.asDiagonal());
    const double omega = std::sqrt(es.eigenvalues()(0));
    const double t_n = 2.0 * pi / omega, tm = periods * t_n, tk = 0.25 * tm;
    const BurgersFibre f{k_mn, tm * k_mn, 0.5 * k_mn, tk * 0.5 * k_mn};

    World w = bonded_balls(radius, radius, density, f, n_b, lambda, inf, inf);
    w.balls[0].fixed = true;
    const double dt_est = estimate_critical_time_step(w).dt;
    int n_per = 8;
    while (2.0 * std::sin(pi / n_per) / omega > 0.9 * dt_est) ++n_per;
    const double dt = 2.0 * std::sin(pi / n_per) / omega;
    w.settings.dt_fixed = dt;
    w.settings.local_damping = alpha;
    const Constants cb = scaled(per_area(f), inertia_disk);
    const double m0 = 1e-4 * cb.k_maxwell;   // theta ~ 1e-4 rad: small rotations
    w.balls[1].applied_moment = Vec3(0, 0, m0);
    prepare(w);
    auto j_rate = [&](double t) { return 1.0 / cb.c_maxwell + std::exp(-t / tau_k(cb)) / cb.c_kelvin; };
    const int start = static_cast<int>(std::lround(3.0 * periods)) * n_per, window = 5 * n_per;
    double theta = 0.0, sum_theta = 0.0, sum_ref = 0.0, sum_rate = 0.0;
    CreepRun r;
    const double unit = m0 / cb.k_maxwell;
    for (int s = 1; s <= start + window; ++s) {
        advance(w);
        theta += dt * w.balls[1].spin.z();
        const double t = s * dt;
        if (s > start) {
            sum_theta += theta;
            sum_ref += m0 * oracle::creep_compliance(cb, t);
            sum_rate += m0 * j_rate(t);
        }
        if (record && s % 4 == 0) r.theta.emplace_back(t / tm, theta / unit);
    }
    if (record)
        for (int i = 0; i <= 100; ++i) {
            const double t = (start + window) * dt * i / 100.0;
            r.ref.emplace_back(t / tm, m0 * oracle::creep_compliance(cb, t) / unit);
        }
    r.lag = (sum_ref - sum_theta) / sum_rate / tm;
    return r;
}

}  // namespace

CaseResult burgers_bond_bending_creep(const CaseContext& ctx)
{
    CaseResult res;
    const Sweep& sweep = ctx.full ? full_sweep : quick_sweep;
    Points plot_theta, plot_ref;
    std::string summary;

    // ## The sweep and its checks
    //
    // For every alpha_d and tau_m: |lag| / tau_m below 0.5 T_n / tau_m (theory.md §10; the lag
    // measured in theory.md §7.4 is about 0.63 alpha_d T_n, so 0.44 T_n at alpha_d = 0.7), and,
    // with damping, the lag behind rather than ahead. Then the scaling: lag ~ alpha_d T_n /
    // tau_m halves per doubling of tau_m. The damping stops acting when the ringing's spin no
    // longer reverses, and the ringing's phase at that moment scatters the lag by about 10 % (a
    // round-off change of M0 moves the 200 T_n lag at alpha_d 0.7 from 2.19e-3 to 1.94e-3
    // tau_m), so the ratio is asked to be 2 within 0.4.
    for (double alpha : sweep.alphas) {
        std::vector<double> lags;
        for (double per : sweep.periods) {
            const bool record = alpha == sweep.alphas.back() && per == record_periods;
            CreepRun r = bending_creep(per, alpha, record);
            if (record) plot_theta = r.theta, plot_ref = r.ref;
            lags.push_back(r.lag);
            res.checks.push_back(at_most_check("alpha_d " + fmt(alpha) + ", tau_m = " + fmt(per) + " T_n: |time lag| / tau_m",
                                               0.5 / per, std::abs(r.lag)));
            if (alpha > 0.0) res.checks.push_back(at_least_check("alpha_d " + fmt(alpha) + ", tau_m = " + fmt(per) +
                                                                 " T_n: lag behind, not ahead", 0.0, r.lag));
        }
        if (alpha > 0.0)
            for (std::size_t i = 0; i + 1 < lags.size(); ++i)
                res.checks.push_back(absolute_check("alpha_d " + fmt(alpha) + ": lag ratio tau_m " + fmt(sweep.periods[i]) + " / " +
                                                        fmt(sweep.periods[i + 1]) + " T_n (lag ~ 1/tau_m)",
                                                    2.0, lags[i] / lags[i + 1], 0.4, "ratio"));
        summary.append("alpha ").append(fmt(alpha)).append(": lag/tau_m");
        for (double l : lags) summary.append(" ").append(fmt(l));
        summary.append("; ");
    }

    // ## The figure
    //
    // theta / (M0/K_m,b) against t / tau_m for the last alpha_d (0.7) and tau_m = 100 T_n: the
    // elastic jump, the damped ringing, then the DEM on the dashed quasi-static curve, a hair
    // behind it.
    figure(ctx, res, "bending_creep.png",
           {"C6.3 free ball under a constant moment: rotation vs M0 J_b(t) (alpha_d " + fmt(sweep.alphas.back()) +
                ", tau_m = " + fmt(record_periods) + " T_n)",
            "t / tau_m",
            "theta / (M0 / K_m,b) [-]",
            {series("DEM rotation", plot_theta), series("M0 J_b(t) (quasi-static)", plot_ref, "lines dt 2")}});
    res.summary = summary + "bound 0.5";
    return res;
}

}  // namespace adem::verify
