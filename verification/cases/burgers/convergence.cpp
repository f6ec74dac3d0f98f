// # The trapezoidal update: order 2, and order 1 for a step fed as one increment
//
// The update of theory.md §5.4 is claimed to be exactly the trapezoidal rule of the state
// equations of theory.md §5.1: with y = (F, u_k) and y' = A y + b u',
// (I - dt/2 A) y1 = (I + dt/2 A) y0 + b du (check C5.5 of theory.md §10). From that claim
// follow the rest: second order for smooth input and for piecewise-linear input whose kinks
// fall on step boundaries; first order only when a sudden jump is fed as one increment, which
// the rule treats as a ramp over one step (C5.6); and under a constant rate the discrete fixed
// point F* = v C_m exactly, for any dt.
//
// The case is sharp because it tests the claim itself to round-off on random channels, states
// and increments before it measures any order; an update that is merely "some second-order
// scheme" would pass the orders and fail the first check.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// The orders are measured on the mastic of theory.md §9.2 (tau_m = 2 s, tau_k = 0.5 s) over
// 3 s, on ladders of step counts that halve dt; the smoothly loaded ladder starts at
// dt = 0.1 s = tau_k/5, already in the asymptotic range, and the jump ladder one halving finer.
constexpr unsigned seed = 55;                       // of the random channels         [-]
constexpr int random_sets = 50;                     // channels for the rule check    [-]
constexpr double t_end = 3.0;                       // length of every ladder run     [s]
constexpr int ladder[] = {30, 60, 120, 240};        // steps: dt = t_end / n          [-]
constexpr int jump_ladder[] = {60, 120, 240, 480};  // steps of the jump ladder       [-]
constexpr double ramp_rate = 1e-3;                  // v of the reversed ramp         [m/s]
constexpr double creep_force = 1e3;                 // F0 of the creep                [N]
constexpr double step_u0 = 1e-3;                    // u0 of the relaxations          [m]
constexpr double fixed_rate = 2e-3;                 // v of the fixed-point check     [m/s]

// One rung of a ladder: its dt and its largest error, normalised by the history's scale.
struct Ladder {
    std::string name;
    std::vector<double> dt, error;
};

}  // namespace

CaseResult burgers_convergence(const CaseContext& ctx)
{
    CaseResult res;

    // ## One step is the trapezoidal rule
    //
    // For random channels (every constant log-uniform over six decades), random time steps
    // around the faster time, random states and increments, we solve the 2 x 2 trapezoidal
    // system with Eigen and compare with one call of the law. The law is written in a
    // rearranged form (laws/burgers_channel.hpp), so the two agree only to round-off: 1e-12
    // of the largest force in play.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> e(-3.0, 3.0), u(-1.0, 1.0);
    double rule = 0.0;
    for (int i = 0; i < random_sets; ++i) {
        const Constants c{std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng))};
        const double dt = std::pow(10.0, 0.5 * e(rng)) * std::min(tau_m(c), tau_k(c));
        const double du = u(rng), f0 = c.k_maxwell * u(rng), uk0 = u(rng);
        Eigen::Matrix2d a;
        a << -c.k_maxwell * (1.0 / c.c_maxwell + 1.0 / c.c_kelvin), c.k_maxwell * c.k_kelvin / c.c_kelvin,
            1.0 / c.c_kelvin, -c.k_kelvin / c.c_kelvin;   // theory.md §5.1
        const Eigen::Vector2d y0(f0, uk0), b(c.k_maxwell, 0.0);
        const Eigen::Matrix2d id = Eigen::Matrix2d::Identity();
        const Eigen::Vector2d y1 = (id - 0.5 * dt * a).partialPivLu().solve((id + 0.5 * dt * a) * y0 + b * du);
        const ChannelState s = BurgersChannel::update(params_of(c), ChannelState{f0, uk0}, du, dt);
        const double f_scale = std::max({std::abs(f0), std::abs(y1(0)), c.k_maxwell * std::abs(du), c.k_kelvin * std::abs(uk0)});
        rule = std::max({rule, std::abs(s.force - y1(0)) / f_scale, std::abs(s.u_kelvin - y1(1)) * c.k_kelvin / f_scale});
    }
    res.checks.push_back(at_most_check("one step vs the trapezoidal rule of §5.1, " + std::to_string(random_sets) +
                                           " random sets (round-off)",
                                       1e-12, rule));

    // ## Three smooth histories on a ladder of dt
    //
    // A ramp to t_end/2 and back (the kink on a step boundary), creep from the post-jump state
    // through the force-driven inverse, and relaxation from the post-jump state. Each error is
    // the largest deviation from the closed form over the run, normalised by the history's
    // own scale (v C_m, F0/K_m, K_m u0).
    const Constants& c = mastic;
    const BurgersChannel::Params p = params_of(c);
    Ladder ramp{"ramp/unload", {}, {}}, creep{"creep (inverse)", {}, {}}, relax{"relaxation", {}, {}},
        jump{"step as one increment", {}, {}};
    for (int n : ladder) {
        const double dt = t_end / n, v = ramp_rate, t1 = t_end / 2;
        const auto fr = channel_forces(p, {}, [&](int k) { return k <= n / 2 ? v * dt : -v * dt; }, n, dt);
        double er = 0.0;
        for (int k = 1; k <= n; ++k) er = std::max(er, std::abs(fr[k - 1] - load_unload_force(c, v, t1, k * dt)));
        ramp.dt.push_back(dt), ramp.error.push_back(er / (v * c.c_maxwell));

        const double f0 = creep_force;
        const CreepHistory ch = channel_creep(c, f0, n, dt);
        double ec = 0.0;
        for (int k = 1; k <= n; ++k) ec = std::max(ec, std::abs(ch.u[k - 1] - f0 * oracle::creep_compliance(c, k * dt)));
        creep.dt.push_back(dt), creep.error.push_back(ec / (f0 / c.k_maxwell));

        const double u0 = step_u0;
        const auto fx = channel_forces(p, {c.k_maxwell * u0, 0.0}, [](int) { return 0.0; }, n, dt);
        double ex = 0.0;
        for (int k = 1; k <= n; ++k) ex = std::max(ex, std::abs(fx[k - 1] - u0 * oracle::relaxation_modulus(c, k * dt)));
        relax.dt.push_back(dt), relax.error.push_back(ex / (c.k_maxwell * u0));
    }

    // ## The jump fed as one increment
    //
    // The same relaxation, but started from rest with the whole step u0 as the first
    // increment: the rule sees a ramp over one step instead of a jump (C5.6).
    for (int n : jump_ladder) {
        const double dt = t_end / n, u0 = step_u0;
        const auto fj = channel_forces(p, {}, [&](int k) { return k == 1 ? u0 : 0.0; }, n, dt);
        double ej = 0.0;
        for (int k = 1; k <= n; ++k) ej = std::max(ej, std::abs(fj[k - 1] - u0 * oracle::relaxation_modulus(c, k * dt)));
        jump.dt.push_back(dt), jump.error.push_back(ej / (c.k_maxwell * u0));
    }

    // ## Observed orders
    //
    // log2 of the error ratio between neighbouring rungs. Second order means 2; the matrix asks
    // at least 1.95 (C5.5), the room left for the higher-order terms at the coarsest rung. The
    // jump's order is read on the finest pair and must be 1 within 0.1, since the first-order
    // term dominates only once dt is well below tau_k.
    double min_order = inf;
    for (const Ladder* l : {&ramp, &creep, &relax})
        for (std::size_t i = 0; i + 1 < l->error.size(); ++i) {
            const double q = observed_order(l->error[i], l->error[i + 1]);
            min_order = std::min(min_order, q);
            res.checks.push_back(at_least_check("order of " + l->name + ", dt " + fmt(l->dt[i]) + " -> " + fmt(l->dt[i + 1]) + " s",
                                                1.95, q));
        }
    const double q_jump = observed_order(jump.error[2], jump.error[3]);
    res.checks.push_back(absolute_check("order of the step fed as one increment, dt " + fmt(jump.dt[2]) + " -> " + fmt(jump.dt[3]) + " s",
                                        1.0, q_jump, 0.1, "order"));

    // ## The fixed point under a constant rate
    //
    // Started on F* = v C_m (with the Kelvin spring at its steady stretch v C_m / K_k) and fed
    // v dt per step, the state must not move, for dt from 1e-4 to 1e4 tau_k: a state the
    // trapezoidal map leaves unchanged satisfies the steady equations themselves. Twenty steps
    // of a few roundings each: 1e-13.
    double fixed = 0.0;
    const double v = fixed_rate;
    for (double dt_tau : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
        const double dt = dt_tau * tau_k(c);
        ChannelState s{v * c.c_maxwell, v * c.c_maxwell / c.k_kelvin};
        for (int k = 0; k < 20; ++k) {
            s = BurgersChannel::update(p, s, v * dt, dt);
            fixed = std::max(fixed, std::abs(s.force - v * c.c_maxwell) / (v * c.c_maxwell));
        }
    }
    res.checks.push_back(at_most_check("|F - v C_m|/(v C_m) at the fixed point, dt/tau_k 1e-4..1e4 (round-off)", 1e-13, fixed));

    // ## The figure
    //
    // Each error against dt on log axes: the three smooth histories are parallel to the
    // slope-2 guide, the jump to the slope-1 guide.
    auto loglog = [](const Ladder& l) { return zip(l.dt, l.error); };
    auto guide = [](const Ladder& l, double slope) {   // through twice the first error
        const double x0 = l.dt.front(), x1 = l.dt.back(), y0 = 2.0 * l.error.front();
        return Points{{x0, y0}, {x1, y0 * std::pow(x1 / x0, slope)}};
    };
    figure(ctx, res, "order.png",
           {"C5.5 / C5.6 max error of the trapezoidal channel vs dt (mastic, 0-3 s)", "time step dt [s]",
            "max error (normalised) [-]",
            {series(ramp.name, loglog(ramp), "linespoints pt 7"), series(creep.name, loglog(creep), "linespoints pt 5"),
             series(relax.name, loglog(relax), "linespoints pt 9"), series("slope 2", guide(relax, 2.0), "lines dt 2"),
             series(jump.name, loglog(jump), "linespoints pt 13"), series("slope 1", guide(jump, 1.0), "lines dt 3")},
            1.0, 1.0, true, true});
    res.summary = "orders >= " + fmt(min_order, 4) + " (C5.5), step as one increment " + fmt(q_jump, 4) +
                  " (C5.6); one step = trapezoid to " + fmt(rule);
    return res;
}

}  // namespace adem::verify
