// verification/cases/burgers.cpp -- the Burger's model, read top to bottom.
//
// A Burger's channel is a Maxwell element (spring K_m, dashpot C_m) in series with a
// Kelvin element (spring K_k parallel to dashpot C_k), theory.md §5. The DEM advances
// it one time step at a time with the trapezoidal update of §5.4 (laws/burgers_channel.hpp).
// These cases put that update, the bond and the contact built from it, and two shipped
// scenes next to two independent judges: the closed forms of verification/oracles
// (algebra) and SUNDIALS CVODE on the state equations (numerical integration).
//
// How the tolerances are reasoned. The trapezoidal rule on a decaying mode
// exp(-r t) makes a relative error of at most (r dt)^2 / (12 e) at its worst time, so:
//   relaxation from the post-jump state: |F - u0 G| <= u0 sum_i a_i (r_i dt)^2 / 12,
//   a ramp from rest: |F - v Phi| <= v sum_i w_i (r_i dt)^2 / 12 (w_i = a_i / r_i),
//   a ramp reversed at t1 (superposition of three ramps): three times that,
//   creep through the force-driven inverse: only the Kelvin element is discretised,
//   |u - F0 J| <= (F0 / K_k) (dt / tau_k)^2 / 12,
// with the spectrum (a_i, r_i, w_i) of oracle::relaxation_spectrum. The factor 1/e is
// kept as margin. CVODE runs with rtol 1e-12, so its error (10-100 rtol) is 1e3 below
// the 1e-9 of the verification matrix (theory.md §10).
#include "cases/burgers.hpp"

#include "cases/burgers/scene_reference.hpp"
#include "cases/shipped_scene.hpp"

#include "engine/step.hpp"
#include "io/plots.hpp"
#include "drivers/run.hpp"
#include "io/scene.hpp"
#include "laws/burgers_bond.hpp"
#include "laws/burgers_channel.hpp"
#include "laws/burgers_contact.hpp"
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"
#include "oracles/burgers_closed_form.hpp"
#include "oracles/cvode_reference.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace adem::verify {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

using Constants = oracle::BurgersConstants;
using ChannelState = BurgersChannel::State<double>;
using Points = std::vector<std::pair<double, double>>;

// ---------------------------------------------------------------- small tools

BurgersChannel::Params params_of(const Constants& c) { return {c.k_maxwell, c.c_maxwell, c.k_kelvin, c.c_kelvin}; }
double tau_m(const Constants& c) { return c.c_maxwell / c.k_maxwell; }
double tau_k(const Constants& c) { return c.c_kelvin / c.k_kelvin; }
Constants scaled(const Constants& c, double f) { return {c.k_maxwell * f, c.c_maxwell * f, c.k_kelvin * f, c.c_kelvin * f}; }

// The mastic of theory.md §9.2 read as one channel [N/m, N s/m]: tau_m = 2 s, tau_k = 0.5 s.
const Constants mastic{2.0e6, 4.0e6, 1.0e6, 0.5e6};

// A check whose error is a measure computed by the case (a maximum over a history, a
// normalised difference); reference and computed are the values at the worst point.
Check within(std::string quantity, double reference, double computed, double error, std::string kind, double tol)
{
    Check c{std::move(quantity), reference, computed, error, std::move(kind), tol, false};
    c.passed = std::isfinite(error) && error <= tol;
    return c;
}

std::string fmt(double x, int digits = 3)
{
    std::ostringstream s;
    s.precision(digits);
    s << x;
    return s.str();
}

void draw(const CaseContext& ctx, CaseResult& r, const std::string& stem, const PlotSpec& spec)
{
    const std::filesystem::path png = ctx.output_dir / (stem + ".png");
    plot_lines(png, spec);
    r.figures.push_back(png);
}

PlotSeries series(std::string title, Points p, std::string style = "lines") { return {std::move(title), std::move(p), std::move(style)}; }

// A vertical marker from (x, lo) to (x, hi).
PlotSeries marker(std::string title, double x, double lo, double hi)
{
    return {std::move(title), {{x, lo}, {x, hi}}, "lines dt 3"};
}

double observed_order(double coarse, double fine) { return std::log2(coarse / fine); }

// The channel's forces after steps 1..n from state s, fed increments du(k), k = 1..n.
std::vector<double> channel_forces(const BurgersChannel::Params& p, ChannelState s, const std::function<double(int)>& du,
                                   int n, double dt)
{
    std::vector<double> out;
    out.reserve(n);
    for (int k = 1; k <= n; ++k) {
        s = BurgersChannel::update(p, s, du(k), dt);
        out.push_back(s.force);
    }
    return out;
}

// Trapezoid bounds of the file head.
double relaxation_bound(const Constants& c, double u0, double dt)
{
    const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
    return u0 * (s.a1 * std::pow(s.r1 * dt, 2) + s.a2 * std::pow(s.r2 * dt, 2)) / 12.0;
}
double ramp_bound(const Constants& c, double v, double dt)
{
    const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
    return std::abs(v) * (s.w1 * std::pow(s.r1 * dt, 2) + s.w2 * std::pow(s.r2 * dt, 2)) / 12.0;
}
double creep_bound(const Constants& c, double f0, double dt)
{
    return std::abs(f0) / c.k_kelvin * std::pow(dt / tau_k(c), 2) / 12.0;
}

// The ramp reversed at t1 (theory.md §5.2): v Phi(t), then v [Phi(t) - 2 Phi(t - t1)].
double load_unload_force(const Constants& c, double v, double t1, double t)
{
    return t <= t1 ? oracle::ramp_force(c, v, t) : oracle::ramp_unload_force(c, v, t1, t);
}

// Linear interpolation of the first downward zero crossing of f after index `from`; NaN if none.
double zero_crossing(const std::vector<double>& t, const std::vector<double>& f, std::size_t from)
{
    for (std::size_t k = std::max<std::size_t>(from, 1); k < f.size(); ++k)
        if (f[k - 1] > 0.0 && f[k] <= 0.0) return t[k - 1] + (t[k] - t[k - 1]) * f[k - 1] / (f[k - 1] - f[k]);
    return std::numeric_limits<double>::quiet_NaN();
}

// Two balls of radius r, ball a at the origin and b at distance d along x.
World two_balls(double r_a, double r_b, double gap, double density)
{
    World w;
    Material m;
    m.name = "stone";
    m.density = density;
    m.contact_modulus = 1e9;
    m.stiffness_ratio = 2.0;
    m.friction = 0.5;
    w.materials.push_back(m);
    w.balls.push_back(make_ball(Vec3::Zero(), r_a, density, 0));
    w.balls.push_back(make_ball(Vec3(r_a + r_b + gap, 0, 0), r_b, density, 0));
    w.ball_ball_law = BallBallLaw::none;
    return w;
}

// ================================================================ C5.1, C5.2 creep and relaxation
//
// Creep: the channel is held at F = F0 from t = 0 (force-driven inverse of §5.4 from the
// post-jump state u = F0/K_m); u = F0 J(t). Relaxation: after a step u0 the channel starts
// from F = K_m u0, u_k = 0 and is held, F = u0 G(t). Both against the closed form and CVODE.

CaseResult creep_relaxation(const CaseContext& ctx)
{
    CaseResult res;
    const Constants& c = mastic;
    const BurgersChannel::Params p = params_of(c);
    const double dt = 5e-3, t_end = 6.0;   // tau_k / 100, three tau_m
    const int n = static_cast<int>(std::lround(t_end / dt));
    const int every = 10;                  // CVODE output every 10 steps
    std::vector<double> times;
    for (int k = every; k <= n; k += every) times.push_back(k * dt);

    // Creep, F0 = 1 kN.
    const double f0 = 1e3;
    ChannelState s{f0, 0.0};
    double u = f0 / c.k_maxwell, drift = 0.0, u_max = 0.0;
    Points dem_j, cf_j, cv_j;
    double worst = -1.0, worst_t = 0.0, worst_ref = 0.0, worst_got = 0.0;
    dem_j.emplace_back(0.0, 1.0);
    for (int k = 1; k <= n; ++k) {
        const double du = BurgersChannel::increment_for(p, s, f0, dt);
        s = BurgersChannel::update(p, s, du, dt);
        u += du;
        drift = std::max(drift, std::abs(s.force - f0) / f0);
        const double t = k * dt, ref = f0 * oracle::creep_compliance(c, t);
        u_max = std::max(u_max, ref);
        if (std::abs(u - ref) > worst) worst = std::abs(u - ref), worst_t = t, worst_ref = ref, worst_got = u;
        dem_j.emplace_back(t, u * c.k_maxwell / f0);
    }
    for (int k = 0; k <= 200; ++k) {
        const double t = t_end * k / 200.0;
        cf_j.emplace_back(t, c.k_maxwell * oracle::creep_compliance(c, t));
    }
    const auto cv_u = oracle::integrate_force_driven(c, [f0](double) { return f0; }, 0.0, times, {},
                                                     {1e-12, 1e-12 * f0 / c.k_kelvin, 1e-12 * f0 * t_end / c.c_maxwell});
    double cv_worst = 0.0, cv_ref = 0.0, cv_got = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double ref = f0 * oracle::creep_compliance(c, times[i]);
        if (std::abs(cv_u[i] - ref) >= cv_worst) cv_worst = std::abs(cv_u[i] - ref), cv_ref = ref, cv_got = cv_u[i];
        if (i % 4 == 3) cv_j.emplace_back(times[i], cv_u[i] * c.k_maxwell / f0);
    }
    res.checks.push_back(within("creep: CVODE vs closed form u = F0 J(t), 0-6 s [m]", cv_ref, cv_got, cv_worst / u_max,
                                "max abs error / max u", 1e-9));   // theory.md §10 C5.1
    const double creep_tol = creep_bound(c, f0, dt);
    res.checks.push_back(within("creep: DEM vs closed form at t = " + fmt(worst_t) + " s [m]", worst_ref, worst_got,
                                worst / creep_tol, "max abs error / Kelvin trapezoid bound (F0/K_k)(dt/tau_k)^2/12", 1.0));
    res.checks.push_back(at_most_check("creep: |F - F0|/F0 after inverse then update (round-off)", 1e-12, drift));

    // Relaxation after u0 = 1 mm.
    const double u0 = 1e-3, f_start = c.k_maxwell * u0;
    const auto forces = channel_forces(p, {f_start, 0.0}, [](int) { return 0.0; }, n, dt);
    Points dem_g{{0.0, 1.0}}, cf_g, cv_g;
    worst = -1.0;
    for (int k = 1; k <= n; ++k) {
        const double t = k * dt, ref = u0 * oracle::relaxation_modulus(c, t);
        if (std::abs(forces[k - 1] - ref) > worst)
            worst = std::abs(forces[k - 1] - ref), worst_t = t, worst_ref = ref, worst_got = forces[k - 1];
        dem_g.emplace_back(t, forces[k - 1] / f_start);
    }
    for (int k = 0; k <= 200; ++k) {
        const double t = t_end * k / 200.0;
        cf_g.emplace_back(t, oracle::relaxation_modulus(c, t) / c.k_maxwell);
    }
    const auto cv_f = oracle::integrate_displacement_driven(c, [](double) { return 0.0; }, {f_start, 0.0}, 0.0, times, {},
                                                            {1e-12, 1e-12 * f_start, 1e-12 * u0});
    cv_worst = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double ref = u0 * oracle::relaxation_modulus(c, times[i]);
        if (std::abs(cv_f[i].force - ref) >= cv_worst) cv_worst = std::abs(cv_f[i].force - ref), cv_ref = ref, cv_got = cv_f[i].force;
        if (i % 4 == 3) cv_g.emplace_back(times[i], cv_f[i].force / f_start);
    }
    res.checks.push_back(within("relaxation: CVODE vs closed form F = u0 G(t), 0-6 s [N]", cv_ref, cv_got,
                                cv_worst / f_start, "max abs error / (K_m u0)", 1e-9));   // theory.md §10 C5.2
    const double relax_tol = relaxation_bound(c, u0, dt);
    res.checks.push_back(within("relaxation: DEM vs closed form at t = " + fmt(worst_t) + " s [N]", worst_ref, worst_got,
                                worst / relax_tol, "max abs error / trapezoid bound u0 sum a_i (r_i dt)^2/12", 1.0));

    draw(ctx, res, "creep", {"C5.1 creep of one Burger's channel (mastic, F0 = 1 kN, dt = tau_k/100)", "t [s]",
                             "K_m u / F0 = K_m J(t) [-]",
                             {series("DEM trapezoid", dem_j), series("closed form", cf_j, "lines dt 2"),
                              series("CVODE", cv_j, "points pt 6 ps 1.5")}});
    draw(ctx, res, "relaxation", {"C5.2 relaxation after a step u0 (start F = K_m u0, u_k = 0)", "t [s]",
                                  "F / (K_m u0) = G(t)/K_m [-]",
                                  {series("DEM trapezoid", dem_g), series("closed form", cf_g, "lines dt 2"),
                                   series("CVODE", cv_g, "points pt 6 ps 1.5")}});
    res.summary = "DEM at " + fmt(res.checks[1].error) + " (creep) and " + fmt(res.checks[4].error) +
                  " (relaxation) of their trapezoid bounds; CVODE vs closed form " + fmt(res.checks[0].error) + ", " +
                  fmt(res.checks[3].error);
    return res;
}

// ================================================================ C5.3 ramp, unloading, t0
//
// u = v t up to t1, then back at the same rate: F = v Phi(t), then v [Phi(t) - 2 Phi(t - t1)].
// The force crosses zero at t0 in (t1, 2 t1), before the displacement does (theory.md §5.2).

// t0 from CVODE: Newton on the CVODE force from the state (t_a, y_a) just before the crossing,
// each iterate a fresh integration over (t_a, t] (no breakpoint inside: the rate is -v there).
double cvode_zero_time(const Constants& c, double v, double t_a, oracle::ChannelState y_a, double f_scale)
{
    const oracle::CvodeTolerances tol{1e-12, 1e-12 * f_scale, 1e-12 * f_scale / c.k_maxwell};
    double t = t_a;
    for (int it = 0; it < 8; ++it) {
        const oracle::ChannelState y =
            t > t_a ? oracle::integrate_displacement_driven(c, [v](double) { return -v; }, y_a, t_a, {t}, {}, tol)[0] : y_a;
        const double f_dot = c.k_maxwell * (-v - y.force / c.c_maxwell - (y.force - c.k_kelvin * y.u_kelvin) / c.c_kelvin);
        t -= y.force / f_dot;   // theory.md §5.1, F' of the state
    }
    return t;
}

CaseResult ramp_unload(const CaseContext& ctx)
{
    CaseResult res;
    const Constants& c = mastic;
    const double v = 1e-3, t1 = 3.0;   // [m/s], [s]
    const int n1 = 300;                // steps to t1: the kink falls on a step boundary
    const double dt = t1 / n1;
    const auto forces = channel_forces(params_of(c), {}, [&](int k) { return k <= n1 ? v * dt : -v * dt; }, 2 * n1, dt);
    std::vector<double> t(2 * n1 + 1), f(2 * n1 + 1, 0.0);
    double peak = 0.0, worst = -1.0, worst_t = 0.0, worst_ref = 0.0, worst_got = 0.0;
    Points dem, cf, km_u;
    dem.emplace_back(0.0, 0.0);
    for (int k = 0; k <= 2 * n1; ++k) {
        t[k] = k * dt;
        if (k > 0) f[k] = forces[k - 1];
        const double ref = load_unload_force(c, v, t1, t[k]);
        peak = std::max(peak, std::abs(ref));
        if (std::abs(f[k] - ref) > worst) worst = std::abs(f[k] - ref), worst_t = t[k], worst_ref = ref, worst_got = f[k];
        if (k > 0) dem.emplace_back(t[k], f[k]);
        if (k % 3 == 0) cf.emplace_back(t[k], ref);
        km_u.emplace_back(t[k], c.k_maxwell * v * (k <= n1 ? t[k] : 2 * t1 - t[k]));
    }
    const double f_tol = 3.0 * ramp_bound(c, v, dt);   // three ramps superposed
    res.checks.push_back(within("DEM vs closed form F at t = " + fmt(worst_t) + " s [N]", worst_ref, worst_got,
                                worst / f_tol, "max abs error / trapezoid bound 3 v sum w_i (r_i dt)^2/12", 1.0));

    // CVODE with a stop at t1 (the rate jumps there).
    std::vector<double> times;
    for (int k = 5; k <= 2 * n1; k += 5) times.push_back(k * dt);
    const oracle::CvodeTolerances tol{1e-12, 1e-12 * v * c.c_maxwell, 1e-12 * v * t1};
    const auto cv = oracle::integrate_displacement_driven(c, [&](double s) { return s < t1 ? v : -v; }, {}, 0.0, times,
                                                          {t1}, tol);
    double cv_worst = 0.0, cv_ref = 0.0, cv_got = 0.0;
    Points cvp;
    std::size_t before = 0;   // last CVODE sample with positive force after t1
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double ref = load_unload_force(c, v, t1, times[i]);
        if (std::abs(cv[i].force - ref) >= cv_worst) cv_worst = std::abs(cv[i].force - ref), cv_ref = ref, cv_got = cv[i].force;
        if (i % 4 == 3) cvp.emplace_back(times[i], cv[i].force);
        if (times[i] > t1 && cv[i].force > 0.0) before = i;
    }
    res.checks.push_back(within("CVODE vs closed form F, 0-2 t1 [N]", cv_ref, cv_got, cv_worst / peak,
                                "max abs error / max |F|", 1e-9));   // theory.md §10 C5.3

    // The zero-force time t0.
    const double t0 = oracle::zero_force_time(c, t1);
    const oracle::RelaxationSpectrum sp = oracle::relaxation_spectrum(c);
    const double slope = std::abs(v * (oracle::relaxation_modulus(sp, t0) - 2.0 * oracle::relaxation_modulus(sp, t0 - t1)));
    const double t0_cv = cvode_zero_time(c, v, times[before], cv[before], v * c.c_maxwell);
    res.checks.push_back(within("t0: CVODE vs closed form [s]", t0, t0_cv, std::abs(t0_cv - t0),
                                "absolute [s]", 1e-9 * peak / slope));   // the 1e-9 force tolerance over |F'(t0)|
    const double t0_dem = zero_crossing(t, f, n1 + 1);
    // The force error moves the crossing by f_tol/|F'|; the chord between two rows by dt^2 |F''| / (8 |F'|),
    // |F''| <= 3 v K_m r2 (|G'| <= K_m r2, three ramps).
    const double t0_tol = f_tol / slope + dt * dt * 3.0 * v * c.k_maxwell * sp.r2 / (8.0 * slope);
    res.checks.push_back(within("t0: DEM (rows linearly interpolated) vs closed form [s]", t0, t0_dem,
                                std::abs(t0_dem - t0), "absolute [s]", t0_tol));
    res.checks.push_back(at_least_check("t0 - t1 > 0 (force vanishes after the reversal) [s]", 0.0, t0_dem - t1));
    res.checks.push_back(at_most_check("t0 - 2 t1 < 0 (before the displacement does) [s]", 0.0, t0_dem - 2 * t1));
    res.checks.push_back(at_most_check("DEM F(2 t1) < 0: tensile at zero displacement [N]", 0.0, f.back()));

    draw(ctx, res, "ramp_unload",
         {"C5.3 ramp to t1 = 3 s and back at the same rate (mastic, v = 1 mm/s, dt = t1/300)", "t [s]", "F [kN]",
          {series("DEM trapezoid", dem), series("closed form", cf, "points pt 7 ps 0.6"),
           series("CVODE", cvp, "points pt 6 ps 1.5"), series("K_m u (elastic spring alone)", km_u, "lines dt 2"),
           marker("t0 = " + fmt(t0, 10) + " s", t0, -0.5 * peak, peak)},
          1.0, 1e-3});
    res.summary = "t0 = " + fmt(t0, 10) + " s (DEM " + fmt(t0_dem, 10) + ", CVODE " + fmt(t0_cv, 10) + "); F error " +
                  fmt(worst / peak) + " of max |F|";
    return res;
}

// ================================================================ C5.2b rates and signs
//
// 200 random channels with every constant log-uniform in 1e-3..1e3: r1 < 1/tau_k < r2,
// both amplitudes of G positive, G positive and decreasing, and the unloading force of a
// ramp reversed at t1 vanishes at t0 in (t1, 2 t1) and is tensile at 2 t1.

CaseResult rates_signs(const CaseContext& ctx)
{
    CaseResult res;
    std::mt19937_64 rng(52);
    std::uniform_real_distribution<double> e(-3.0, 3.0);
    int rate_order = 0, amplitudes = 0, g_sign = 0, t0_inside = 0, tensile = 0;
    double min_gap1 = inf, min_gap2 = inf;   // min of 1 - r1 tau_k and r2 tau_k - 1
    std::vector<std::pair<double, double>> r_tau;
    const int sets = 200;
    for (int i = 0; i < sets; ++i) {
        const Constants c{std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng))};
        const oracle::BurgersRates r = oracle::rates(c);
        const double tk = tau_k(c);
        rate_order += !(r.r1 < 1.0 / tk && 1.0 / tk < r.r2);
        min_gap1 = std::min(min_gap1, 1.0 - r.r1 * tk);
        min_gap2 = std::min(min_gap2, r.r2 * tk - 1.0);
        r_tau.emplace_back(std::log10(r.r1 * tk), std::log10(r.r2 * tk));
        const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
        amplitudes += !(s.a1 > 0.0 && s.a2 > 0.0);
        double prev = inf;
        for (int k = 0; k <= 400; ++k) {
            const double g = oracle::relaxation_modulus(s, 5.0 / r.r1 * k / 400.0);
            g_sign += !(g > 0.0 && g < prev);
            prev = g;
        }
        for (double t1 : {1.0 / r.r1, 1.0 / r.r2}) {
            const double t0 = oracle::zero_force_time(c, t1);
            t0_inside += !(t0 > t1 && t0 < 2.0 * t1);
            tensile += !(oracle::ramp_unload_force(c, 1.0, t1, 2.0 * t1) < 0.0);
        }
    }
    res.checks.push_back(at_most_check("sets violating r1 < 1/tau_k < r2 (of 200)", 0.0, rate_order));
    res.checks.push_back(at_least_check("min over sets of 1 - r1 tau_k", 0.0, min_gap1));
    res.checks.push_back(at_least_check("min over sets of r2 tau_k - 1", 0.0, min_gap2));
    res.checks.push_back(at_most_check("sets with an amplitude a_i <= 0 (of 200)", 0.0, amplitudes));
    res.checks.push_back(at_most_check("samples of G not positive or not decreasing (of 80200)", 0.0, g_sign));
    res.checks.push_back(at_most_check("reversals (t1 = 1/r1, 1/r2) with t0 outside (t1, 2 t1) (of 400)", 0.0, t0_inside));
    res.checks.push_back(at_most_check("reversals with F(2 t1) >= 0 (of 400)", 0.0, tensile));
    std::sort(r_tau.begin(), r_tau.end());
    Points p1, p2, zero;
    for (std::size_t i = 0; i < r_tau.size(); ++i) {
        p1.emplace_back(i, r_tau[i].first);
        p2.emplace_back(i, r_tau[i].second);
    }
    zero = {{0.0, 0.0}, {sets - 1.0, 0.0}};
    draw(ctx, res, "rates", {"C5.2b relaxation rates of 200 random channels (constants 1e-3..1e3)",
                             "parameter set (sorted by r1 tau_k)", "log10(r tau_k) [-]",
                             {series("r1 tau_k (slow)", p1, "points pt 7 ps 0.6"),
                              series("r2 tau_k (fast)", p2, "points pt 5 ps 0.6"), series("r = 1/tau_k", zero)}});
    res.summary = "200 sets: min 1 - r1 tau_k = " + fmt(min_gap1) + ", min r2 tau_k - 1 = " + fmt(min_gap2) +
                  "; no sign violation";
    return res;
}

// ================================================================ C5.4 limits
//
// Each dashpot or spring pushed by a factor 1e9 towards its limit; the DEM channel under a
// ramp and the Burger's closed form against the limit model written from its own mechanics
// (oracle::sls_spectrum, maxwell_spectrum, elastic_spectrum). Tolerance 1e-6 (theory.md
// §10); the limit is approached to t/(1e9 tau) ~ 1e-8 and the trapezoid at dt = 1e-4 s
// adds v sum w (r dt)^2/12 ~ 3e-8 of the force.

CaseResult limits(const CaseContext& ctx)
{
    CaseResult res;
    const double km = 1e6, cm = 2e6, kk = 5e5, ck = 2.5e5, big = 1e9;   // tau_m 2 s, tau_k 0.5 s
    const double ks = km * kk / (km + kk);
    struct Limit {
        std::string name;
        Constants c;
        oracle::RelaxationSpectrum ref;
    };
    const std::vector<Limit> cases = {
        {"C_m -> inf: standard linear solid", {km, big * cm, kk, ck}, oracle::sls_spectrum(km, kk, ck)},
        {"K_k -> inf: Maxwell (K_m, C_m)", {km, cm, big * kk, ck}, oracle::maxwell_spectrum(km, cm)},
        {"C_k -> inf: Maxwell (K_m, C_m)", {km, cm, kk, big * ck}, oracle::maxwell_spectrum(km, cm)},
        {"C_k -> 0: Maxwell (K_m K_k/(K_m+K_k), C_m)", {km, cm, kk, ck / big}, oracle::maxwell_spectrum(ks, cm)},
        {"C_m, C_k -> inf: spring K_m", {km, big * cm, kk, big * ck}, oracle::elastic_spectrum(km)},
        {"C_m -> inf, C_k -> 0: spring K_m K_k/(K_m+K_k)", {km, big * cm, kk, ck / big}, oracle::elastic_spectrum(ks)},
    };
    const double v = 1e-6, dt = 1e-4, t_end = 6.0;
    const int n = static_cast<int>(std::lround(t_end / dt));
    PlotSpec plot{"C5.4 limits: ramp force of channels with one constant pushed 1e9 to its limit", "t [s]",
                  "F / max F of the limit model [-]", {}};
    double worst_all = 0.0;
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
    // K_m -> inf: no instantaneous elasticity, creep starts from u = 0:
    // J = t/C_m + (1 - exp(-t/tau_k))/K_k (theory.md §5.3), through the force-driven inverse.
    {
        const Constants c{big * km, cm, kk, ck};
        const BurgersChannel::Params p = params_of(c);
        const double f0 = 1.0;
        ChannelState s{f0, 0.0};
        double u = f0 / c.k_maxwell, e = 0.0, peak = 0.0;
        auto j = [&](double t) { return t / cm + (1.0 - std::exp(-t * kk / ck)) / kk; };
        for (int k = 1; k <= n; ++k) peak = std::max(peak, f0 * j(k * dt));
        for (int k = 1; k <= n; ++k) {
            const double du = BurgersChannel::increment_for(p, s, f0, dt);
            s = BurgersChannel::update(p, s, du, dt);
            u += du;
            e = std::max(e, std::abs(u - f0 * j(k * dt)) / peak);
        }
        worst_all = std::max(worst_all, e);
        res.checks.push_back(within("K_m -> inf: DEM creep vs J = t/C_m + (1 - e^(-t/tau_k))/K_k, 0-6 s", f0 * j(t_end), u, e,
                                    "max abs error / max u", 1e-6));
    }
    draw(ctx, res, "limits", plot);
    res.summary = "7 limits at ratio 1e9: worst DEM error " + fmt(worst_all) + " of the limit model's max (tolerance 1e-6)";
    return res;
}

// ================================================================ C5.5, C5.6 the trapezoid's order
//
// One step of the update is exactly the trapezoidal rule of the state equations (§5.1):
// y = (F, u_k), y' = A y + b u', (I - dt/2 A) y1 = (I + dt/2 A) y0 + b du. Then the order 2
// for ramp/unload, creep and relaxation (each error halved dt -> quartered), the fixed point
// F* = v C_m under constant rate for any dt, and order 1 when a step is fed as one increment.

CaseResult convergence(const CaseContext& ctx)
{
    CaseResult res;
    // One step = trapezoidal rule, 50 random channels, states and increments.
    std::mt19937_64 rng(55);
    std::uniform_real_distribution<double> e(-3.0, 3.0), u(-1.0, 1.0);
    double rule = 0.0;
    for (int i = 0; i < 50; ++i) {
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
    res.checks.push_back(at_most_check("one step vs the trapezoidal rule of §5.1, 50 random sets (round-off)", 1e-12, rule));

    const Constants& c = mastic;
    const BurgersChannel::Params p = params_of(c);
    const double t_end = 3.0;
    struct Ladder {
        std::string name;
        std::vector<double> dt, error;
    };
    Ladder ramp{"ramp/unload", {}, {}}, creep{"creep (inverse)", {}, {}}, relax{"relaxation", {}, {}},
        jump{"step as one increment", {}, {}};
    for (int n : {30, 60, 120, 240}) {
        const double dt = t_end / n, v = 1e-3, t1 = t_end / 2;
        // ramp to t1 = 1.5 s and back to 3 s, the kink on a step boundary
        const auto fr = channel_forces(p, {}, [&](int k) { return k <= n / 2 ? v * dt : -v * dt; }, n, dt);
        double er = 0.0;
        for (int k = 1; k <= n; ++k) er = std::max(er, std::abs(fr[k - 1] - load_unload_force(c, v, t1, k * dt)));
        ramp.dt.push_back(dt), ramp.error.push_back(er / (v * c.c_maxwell));
        // creep from the post-jump state
        const double f0 = 1e3;
        ChannelState s{f0, 0.0};
        double uu = f0 / c.k_maxwell, ec = 0.0;
        for (int k = 1; k <= n; ++k) {
            const double du = BurgersChannel::increment_for(p, s, f0, dt);
            s = BurgersChannel::update(p, s, du, dt);
            uu += du;
            ec = std::max(ec, std::abs(uu - f0 * oracle::creep_compliance(c, k * dt)));
        }
        creep.dt.push_back(dt), creep.error.push_back(ec / (f0 / c.k_maxwell));
        // relaxation from the post-jump state
        const double u0 = 1e-3;
        const auto fx = channel_forces(p, {c.k_maxwell * u0, 0.0}, [](int) { return 0.0; }, n, dt);
        double ex = 0.0;
        for (int k = 1; k <= n; ++k) ex = std::max(ex, std::abs(fx[k - 1] - u0 * oracle::relaxation_modulus(c, k * dt)));
        relax.dt.push_back(dt), relax.error.push_back(ex / (c.k_maxwell * u0));
    }
    for (int n : {60, 120, 240, 480}) {   // C5.6: the jump u0 fed as the first increment
        const double dt = t_end / n, u0 = 1e-3;
        const auto fj = channel_forces(p, {}, [&](int k) { return k == 1 ? u0 : 0.0; }, n, dt);
        double ej = 0.0;
        for (int k = 1; k <= n; ++k) ej = std::max(ej, std::abs(fj[k - 1] - u0 * oracle::relaxation_modulus(c, k * dt)));
        jump.dt.push_back(dt), jump.error.push_back(ej / (c.k_maxwell * u0));
    }
    double min_order = inf;
    for (const Ladder* l : {&ramp, &creep, &relax})
        for (std::size_t i = 0; i + 1 < l->error.size(); ++i) {
            const double q = observed_order(l->error[i], l->error[i + 1]);
            min_order = std::min(min_order, q);
            res.checks.push_back(at_least_check("order of " + l->name + ", dt " + fmt(l->dt[i]) + " -> " + fmt(l->dt[i + 1]) + " s",
                                                1.95, q));   // theory.md §10 C5.5
        }
    const double q_jump = observed_order(jump.error[2], jump.error[3]);
    res.checks.push_back(absolute_check("order of the step fed as one increment, dt " + fmt(jump.dt[2]) + " -> " + fmt(jump.dt[3]) + " s",
                                        1.0, q_jump, 0.1, "order"));   // theory.md §5.4 C5.6: the jump is a ramp over dt

    // Fixed point under constant rate: exactly v C_m for any dt (a few roundings per step).
    double fixed = 0.0;
    const double v = 2e-3;
    for (double dt_tau : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
        const double dt = dt_tau * tau_k(c);
        ChannelState s{v * c.c_maxwell, v * c.c_maxwell / c.k_kelvin};
        for (int k = 0; k < 20; ++k) {
            s = BurgersChannel::update(p, s, v * dt, dt);
            fixed = std::max(fixed, std::abs(s.force - v * c.c_maxwell) / (v * c.c_maxwell));
        }
    }
    res.checks.push_back(at_most_check("|F - v C_m|/(v C_m) at the fixed point, dt/tau_k 1e-4..1e4 (round-off)", 1e-13, fixed));

    auto loglog = [](const Ladder& l) {
        Points pts;
        for (std::size_t i = 0; i < l.dt.size(); ++i) pts.emplace_back(std::log10(l.dt[i]), std::log10(l.error[i]));
        return pts;
    };
    auto guide = [](const Ladder& l, double slope) {
        const double x0 = std::log10(l.dt.front()), x1 = std::log10(l.dt.back()), y0 = std::log10(l.error.front()) + 0.3;
        return Points{{x0, y0}, {x1, y0 + slope * (x1 - x0)}};
    };
    draw(ctx, res, "order",
         {"C5.5 / C5.6 max error of the trapezoidal channel vs dt (mastic, 0-3 s)", "log10 dt [s]",
          "log10 max error (normalised) [-]",
          {series(ramp.name, loglog(ramp), "linespoints pt 7"), series(creep.name, loglog(creep), "linespoints pt 5"),
           series(relax.name, loglog(relax), "linespoints pt 9"), series("slope 2", guide(relax, 2.0), "lines dt 2"),
           series(jump.name, loglog(jump), "linespoints pt 13"), series("slope 1", guide(jump, 1.0), "lines dt 3")}});
    res.summary = "orders >= " + fmt(min_order, 4) + " (C5.5), step as one increment " + fmt(q_jump, 4) +
                  " (C5.6); one step = trapezoid to " + fmt(rule);
    return res;
}

// ================================================================ C5.7 A-stability
//
// With du = 0 the update is linear in (F, u_k). Its 2 x 2 matrix, read from the law by
// feeding the unit states, has the eigenvalues rho_i = (1 - r_i dt/2)/(1 + r_i dt/2) in
// (-1, 1) for every dt: A-stable, not L-stable (rho -> -1 when r dt >> 1).

CaseResult a_stability(const CaseContext& ctx)
{
    CaseResult res;
    const double dt = 1.0;
    double worst = 0.0, largest = 0.0, imag = 0.0;
    int sets = 0;
    Points law, formula;
    for (double tm = 1e-4; tm <= 1.01e6; tm *= 10.0)
        for (double tk_ratio : {1e-3, 1e-2, 0.1, 1.0, 10.0, 1e2, 1e3})
            for (double kk_ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
                const double km = 1.0, kk = kk_ratio * km;
                const Constants c{km, tm * dt * km, kk, tk_ratio * tm * dt * kk};
                Eigen::Matrix2d m;
                for (int j = 0; j < 2; ++j) {
                    const ChannelState s = BurgersChannel::update(params_of(c), ChannelState{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0}, 0.0, dt);
                    m.col(j) << s.force, s.u_kelvin;
                }
                const Eigen::EigenSolver<Eigen::Matrix2d> es(m);
                imag = std::max(imag, es.eigenvalues().imag().cwiseAbs().maxCoeff());
                Eigen::Vector2d got = es.eigenvalues().real();
                const oracle::BurgersRates r = oracle::rates(c);
                Eigen::Vector2d want((1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt), (1 - 0.5 * r.r2 * dt) / (1 + 0.5 * r.r2 * dt));
                std::sort(got.data(), got.data() + 2);
                std::sort(want.data(), want.data() + 2);
                worst = std::max(worst, (got - want).cwiseAbs().maxCoeff());
                largest = std::max(largest, got.cwiseAbs().maxCoeff());
                // each eigenvalue of the law at the rate whose formula value it matches
                const double x1 = std::log10(r.r1 * dt), x2 = std::log10(r.r2 * dt);
                const double w1 = (1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt);
                const bool first_is_r1 = std::abs(got(0) - w1) < std::abs(got(1) - w1);
                law.emplace_back(x1, first_is_r1 ? got(0) : got(1));
                law.emplace_back(x2, first_is_r1 ? got(1) : got(0));
                ++sets;
            }
    for (int k = 0; k <= 300; ++k) {
        const double x = -8.0 + 18.0 * k / 300.0, rd = std::pow(10.0, x);
        formula.emplace_back(x, (1 - 0.5 * rd) / (1 + 0.5 * rd));
    }
    res.checks.push_back(within("eigenvalues of the update vs (1 - r dt/2)/(1 + r dt/2), " + std::to_string(sets) + " sets",
                                0.0, worst, worst, "max abs difference", 1e-6));   // theory.md §10 C5.7
    res.checks.push_back(at_most_check("max imaginary part of the eigenvalues (real rates)", 1e-6, imag));
    Check strict = at_most_check("max |rho| over the sweep (A-stable: strictly below 1)", 1.0, largest);
    strict.passed = largest < 1.0;
    res.checks.push_back(strict);
    draw(ctx, res, "eigenvalues",
         {"C5.7 eigenvalues of the trapezoidal channel update, tau/dt 1e-4..1e6, tau_k/tau_m 1e-3..1e3, K_k/K_m 0.1..10",
          "log10(r dt) [-]", "rho [-]",
          {series("(1 - r dt/2)/(1 + r dt/2)", formula), series("law's update matrix", law, "points pt 6 ps 0.8")}});
    res.summary = std::to_string(sets) + " sets: eigenvalue error " + fmt(worst) + ", max |rho| = 1 - " + fmt(1.0 - largest);
    return res;
}

// ================================================================ C5.8 extremes of tau/dt
//
// tau >= 1e6 dt: the ramp force is elastic with K_m to first order in t/tau,
// F = K_m u [1 - t/2 (1/tau_m + K_m/(K_k tau_k))], within 1 % of the deviation.
// tau <= 1e-4 dt: no NaN, |F| bounded by its start (relaxation) or by K_m |du| (ramp), a
// period-2 ringing that decays only by |rho| per step, and the two-step mean at the
// quasi-static limit within the initial deviation times 2/(r1 dt) (theory.md §5.5).

CaseResult extremes(const CaseContext& ctx)
{
    CaseResult res;
    double long_worst = 0.0;
    for (double tau_dt : {1e6, 1e8})
        for (double kk_ratio : {0.1, 1.0, 10.0}) {
            const double dt = 1e-3, v = 1e-4, km = 5e6, kk = kk_ratio * km;
            const Constants c{km, tau_dt * dt * km, kk, tau_dt * dt * kk};
            const auto f = channel_forces(params_of(c), {}, [&](int) { return v * dt; }, 1000, dt);
            for (int k = 1; k <= 1000; ++k) {
                const double t = k * dt, elastic = km * v * t;
                const double approx = elastic * (1.0 - 0.5 * t * (1.0 / tau_m(c) + km / (kk * tau_k(c))));
                long_worst = std::max(long_worst, std::abs(f[k - 1] - approx) / std::abs(elastic - approx));
            }
        }
    res.checks.push_back(at_most_check("tau >= 1e6 dt: |F - first-order elastic| / deviation from K_m u", 0.01, long_worst));

    int non_finite = 0, unbounded = 0, not_alternating = 0, mean_off = 0, ramp_unbounded = 0, ramp_mean_off = 0;
    double modal = 0.0, still = inf;
    Points ring, mean;
    for (double tau_dt : {1e-4, 1e-6})
        for (double kk_ratio : {0.1, 1.0, 10.0}) {
            const double dt = 1.0, u0 = 1e-3, km = 1e6, kk = kk_ratio * km;
            const Constants c{km, tau_dt * dt * km, kk, tau_dt * dt * kk};
            const oracle::BurgersRates r = oracle::rates(c);
            const Eigen::Vector2d rho((1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt), (1 - 0.5 * r.r2 * dt) / (1 + 0.5 * r.r2 * dt));
            const double f0 = km * u0;
            const int n = 200;
            const auto f = channel_forces(params_of(c), {f0, 0.0}, [](int) { return 0.0; }, n, dt);
            const double a2 = (f[0] - rho(0) * f0) / (rho(1) - rho(0)), a1 = f0 - a2;
            for (int k = 1; k <= n; ++k) {
                const double fk = f[k - 1];
                non_finite += !std::isfinite(fk);
                unbounded += std::abs(fk) > f0;
                modal = std::max(modal, std::abs(fk - (a1 * std::pow(rho(0), k) + a2 * std::pow(rho(1), k))) / f0);
                if (k > 1) not_alternating += !(fk * f[k - 2] < 0.0);
                if (k < n) mean_off += std::abs(0.5 * (fk + f[k])) > f0 * 2.0 / (r.r1 * dt);
                if (tau_dt == 1e-4 && kk_ratio == 1.0 && k <= 60) {
                    ring.emplace_back(k, fk / f0);
                    if (k < n) mean.emplace_back(k + 0.5, 0.5 * (fk + f[k]) / f0);
                }
            }
            still = std::min(still, std::abs(f.back()) / f0);
            const double v = 1e-3;
            const auto fr = channel_forces(params_of(c), {}, [&](int) { return v * dt; }, n, dt);
            for (int k = 1; k <= n; ++k) {
                non_finite += !std::isfinite(fr[k - 1]);
                ramp_unbounded += std::abs(fr[k - 1]) > km * v * dt;
                if (k < n) ramp_mean_off += std::abs(0.5 * (fr[k - 1] + fr[k]) - v * c.c_maxwell) > v * c.c_maxwell * 2.0 / (r.r1 * dt);
            }
        }
    res.checks.push_back(at_most_check("tau <= 1e-4 dt: non-finite forces", 0.0, non_finite));
    res.checks.push_back(at_most_check("relaxation: steps with |F| > K_m u0", 0.0, unbounded));
    res.checks.push_back(at_most_check("relaxation vs the discrete modes a1 rho1^n + a2 rho2^n / (K_m u0) (round-off)", 1e-9, modal));
    res.checks.push_back(at_most_check("relaxation: steps without a sign change (period-2 ringing)", 0.0, not_alternating));
    res.checks.push_back(at_least_check("relaxation: min |F^200|/(K_m u0) (not relaxed, though G(200 dt) = 0)", 0.5, still));
    res.checks.push_back(at_most_check("relaxation: two-step means off 0 by more than K_m u0 2/(r1 dt)", 0.0, mean_off));
    res.checks.push_back(at_most_check("ramp: steps with |F| > K_m |du|", 0.0, ramp_unbounded));
    res.checks.push_back(at_most_check("ramp: two-step means off v C_m by more than v C_m 2/(r1 dt)", 0.0, ramp_mean_off));
    draw(ctx, res, "ringing", {"C5.8 relaxation at tau = 1e-4 dt: the trapezoid rings, the two-step mean is relaxed",
                               "step n", "F / (K_m u0) [-]",
                               {series("F^n", ring, "linespoints pt 7 ps 0.5"), series("(F^n + F^(n+1))/2", mean, "linespoints pt 5 ps 0.5")}});
    res.summary = "long times: " + fmt(long_worst) + " of the deviation; short times: |F^200| >= " + fmt(still) +
                  " K_m u0, modal error " + fmt(modal);
    return res;
}

// ================================================================ C6.1, C6.2 the bond's channels
//
// C6.1: a disk of independent per-area Burger's fibres, each driven by the motion of its
// own point q of the disk, integrates to the four channels of theory.md §6.1. The loads
// are affine in q, so a polar quadrature (3 Gauss radii x 8 angles) is exact.
// C6.2: with both dashpots locked (C = inf) the bond is the parallel bond of §2 with
// K_nb = k_mn, K_sb = k_mn / n_b, for stretch, shear, bending, twist and a mixed motion.

CaseResult bond_channels(const CaseContext& ctx)
{
    CaseResult res;
    const double r_a = 1e-3, r_b = 2e-3, lambda = 0.5, n_b = 2.5, dt = 1e-3;
    const BurgersFibre fibre{2e9 / (r_a + r_b), 4e9 / (r_a + r_b), 1e9 / (r_a + r_b), 0.5e9 / (r_a + r_b)};
    const BurgersBond::Params p = burgers_bond_params(fibre, n_b, lambda, r_a, r_b, inf, inf);
    const Vec3 n = Vec3(0.3, -1.0, 0.4).normalized();
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    struct Fibre {
        Vec3 q;
        double weight;
    };
    std::vector<Fibre> disk;
    const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    for (int i = 0; i < 3; ++i) {
        const double rr = 0.5 * p.radius * (1.0 + gx[i]);
        for (int j = 0; j < 8; ++j) {
            const double phi = 2.0 * pi * j / 8.0;
            disk.push_back({rr * (std::cos(phi) * e1 + std::sin(phi) * e2), gw[i] * 0.5 * p.radius * rr * 2.0 * pi / 8.0});
        }
    }
    double area = 0.0;
    for (const Fibre& f : disk) area += f.weight;
    res.checks.push_back(relative_check("quadrature area sum w = pi R_bar^2 [m^2]", pi * p.radius * p.radius, area, 1e-14));

    const BurgersChannel::Params fn_p{fibre.k_maxwell, fibre.c_maxwell, fibre.k_kelvin, fibre.c_kelvin};
    const BurgersChannel::Params fs_p{fibre.k_maxwell / n_b, fibre.c_maxwell / n_b, fibre.k_kelvin / n_b, fibre.c_kelvin / n_b};
    std::vector<ChannelState> f_n(disk.size());
    std::vector<BurgersChannel::State<Vec3>> f_s(disk.size());
    std::mt19937_64 rng(61);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    BurgersBond::State s;
    double worst = 0.0;
    Points bond_fn, fibre_fn, bond_ms, fibre_ms;
    for (int k = 1; k <= 300; ++k) {
        const double du_n = 1e-7 * u(rng), dth_n = 1e-4 * u(rng);
        const Vec3 du_s = 1e-7 * (u(rng) * e1 + u(rng) * e2), dth_s = 1e-4 * (u(rng) * e1 + u(rng) * e2);
        ContactGeometry g;
        g.normal = n;
        g.relative_velocity = (du_n * n + du_s) / dt;
        g.relative_spin = (dth_n * n + dth_s) / dt;
        g.mean_spin_n = 0.0;   // the plane does not turn: fibres and bond share one frame
        s = BurgersBond::update(p, s, g, dt).state;
        double fn = 0.0, mn = 0.0;
        Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
        for (std::size_t i = 0; i < disk.size(); ++i) {
            const Vec3& q = disk[i].q;
            const double w = disk[i].weight;
            f_n[i] = BurgersChannel::update(fn_p, f_n[i], du_n + dth_s.cross(q).dot(n), dt);   // fibre approach
            f_s[i] = BurgersChannel::update<Vec3>(fs_p, f_s[i], Vec3(-(du_s + dth_n * n.cross(q))), dt);
            fn += w * f_n[i].force;
            ms += w * q.cross(Vec3(-f_n[i].force * n));
            fs += w * f_s[i].force;
            mn += w * q.cross(f_s[i].force).dot(n);
        }
        const double sf = std::max(std::abs(fn), fs.norm()) + 1e-300, sm = std::max(std::abs(mn), ms.norm()) + 1e-300;
        worst = std::max({worst, std::abs(s.normal.force - fn) / sf, (s.shear.force - fs).norm() / sf,
                          std::abs(s.twist.force - mn) / sm, (s.bending.force - ms).norm() / sm});
        bond_fn.emplace_back(k, s.normal.force), fibre_fn.emplace_back(k, fn);
        bond_ms.emplace_back(k, s.bending.force.norm() / p.radius), fibre_ms.emplace_back(k, ms.norm() / p.radius);
    }
    res.checks.push_back(at_most_check("C6.1 fibre disk vs the four channels, 300 random steps (max relative)", 1e-9, worst));

    // C6.2: the elastic limit against the parallel bond, through two-ball kinematics.
    BurgersFibre locked = fibre;
    locked.c_maxwell = inf, locked.c_kelvin = inf;
    const BurgersBond::Params pb = burgers_bond_params(locked, n_b, lambda, r_a, r_b, inf, inf);
    ParallelBond::Params pp = parallel_bond_params(fibre.k_maxwell * (r_a + r_b), n_b, lambda, r_a, r_b, inf, inf);
    pp.k_n = fibre.k_maxwell;   // K_nb = k_mn exactly (the modulus round trip may differ by an ulp)
    pp.k_s = fibre.k_maxwell / n_b;
    struct Motion {
        std::string name;
        Vec3 va, vb, wa, wb;
    };
    const std::vector<Motion> motions = {
        {"stretch", Vec3(-1e-4, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()},
        {"shear", Vec3(0, 1e-4, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()},
        {"bending", Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 0.05), Vec3(0, 0, -0.05)},
        {"twist", Vec3::Zero(), Vec3::Zero(), Vec3(0.05, 0, 0), Vec3(-0.05, 0, 0)},
        {"mixed", Vec3(-3e-5, 2e-5, 4e-5), Vec3(1e-5, -2e-5, 0), Vec3(0.02, -0.03, 0.05), Vec3(-0.01, 0.04, 0.02)},
    };
    double elastic = 0.0;
    Points mixed_b, mixed_p;
    for (const Motion& m : motions) {
        BodyMotion a{Vec3::Zero(), m.va, m.wa}, b{Vec3(r_a + r_b, 0, 0), m.vb, m.wb};
        BurgersBond::State sb;
        ParallelBond::State sp;
        double worst_m = 0.0;
        for (int k = 1; k <= 200; ++k) {
            const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
            const BurgersBond::Result rb = BurgersBond::update(pb, sb, g, dt);
            const ParallelBond::Result rp = ParallelBond::update(pp, sp, g, dt);
            sb = rb.state, sp = rp.state;
            const double sf = rp.force_on_a.norm() + 1e-300, sm = rp.couple_on_a.norm() + 1e-300;
            worst_m = std::max({worst_m, (rb.force_on_a - rp.force_on_a).norm() / sf, (rb.couple_on_a - rp.couple_on_a).norm() / sm});
            if (m.name == "mixed") mixed_b.emplace_back(k, rb.force_on_a.norm()), mixed_p.emplace_back(k, rp.force_on_a.norm());
            a.centre += dt * a.velocity, b.centre += dt * b.velocity;
        }
        elastic = std::max(elastic, worst_m);
        res.checks.push_back(at_most_check("C6.2 " + m.name + ": locked Burger's bond vs parallel bond (max relative)", 1e-12, worst_m));
    }
    draw(ctx, res, "fibre_disk", {"C6.1 random history: bond channels vs the sum over 24 fibres", "step",
                                  "F_n [N], |M_s|/R_bar [N]",
                                  {series("bond F_n", bond_fn), series("fibres F_n", fibre_fn, "points pt 6 ps 0.6"),
                                   series("bond |M_s|/R_bar", bond_ms), series("fibres |M_s|/R_bar", fibre_ms, "points pt 4 ps 0.6")}});
    draw(ctx, res, "elastic_limit", {"C6.2 mixed motion: |F on A| of the locked Burger's bond and of the parallel bond",
                                     "step", "|F| [N]",
                                     {series("Burger's bond, C = inf", mixed_b), series("parallel bond", mixed_p, "points pt 6 ps 0.8")}});
    res.summary = "fibre disk " + fmt(worst) + ", elastic limit " + fmt(elastic) + " (relative)";
    return res;
}

// ================================================================ C6.3 bending creep of a free ball
//
// Ball 1 of a bonded pair (ball 0 held) under a constant moment M0 about an axis normal
// to the bond creeps as theta = M0 J_b(t), J_b the creep compliance of the I-scaled
// bending channel, once the transient is gone. The ball rolls about the bond and drags
// the shear channel along, so its natural period T_n is the slow mode of (y, theta).
// Local damping stores a time lag: below 0.5 T_n/tau_m, proportional to 1/tau_m.

struct CreepRun {
    double lag = 0.0;      // time lag / tau_m of theta behind M0 J_b (5-period means)
    Points theta, ref;     // theta / (M0/K_m,b) against t / tau_m
};

CreepRun bending_creep(double periods, double alpha, bool record)
{
    const double radius = 1e-3, density = 2650.0, lambda = 0.5, n_b = 2.5, k_mn = 5e11;
    const double r_bar = lambda * radius, inertia_disk = pi * std::pow(r_bar, 4) / 4.0, area = pi * r_bar * r_bar;
    const double mass = density * 4.0 / 3.0 * pi * std::pow(radius, 3), inertia = 0.4 * mass * radius * radius;
    // slow mode of (y, theta): springs K_s (y - R theta)^2/2 + k_b theta^2/2 (K_m of shear and bending)
    const double k_s = k_mn * area / n_b, k_b = k_mn * inertia_disk;
    Eigen::Matrix2d k;
    k << k_s, -radius * k_s, -radius * k_s, radius * radius * k_s + k_b;
    const Eigen::Vector2d m_is(1.0 / std::sqrt(mass), 1.0 / std::sqrt(inertia));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m_is.asDiagonal() * k * m_is.asDiagonal());
    const double omega = std::sqrt(es.eigenvalues()(0));
    const double t_n = 2.0 * pi / omega, tm = periods * t_n, tk = 0.25 * tm;
    const BurgersFibre f{k_mn, tm * k_mn, 0.5 * k_mn, tk * 0.5 * k_mn};

    World w = two_balls(radius, radius, 0.0, density);
    w.balls[0].fixed = true;
    BallPair<BurgersBond> bond;
    bond.a = 0, bond.b = 1;
    bond.params = burgers_bond_params(f, n_b, lambda, radius, radius, inf, inf);
    w.burgers_bonds.push_back(bond);
    // dt with a whole number N of steps per discrete slow period (theory.md §7.3:
    // omega dt = 2 sin(pi/N)), so a 5-period mean cancels the undamped ringing exactly.
    const double dt_est = estimate_critical_time_step(w).dt;
    int n_per = 8;
    while (2.0 * std::sin(pi / n_per) / omega > 0.9 * dt_est) ++n_per;
    const double dt = 2.0 * std::sin(pi / n_per) / omega;
    w.settings.dt_fixed = dt;
    w.settings.local_damping = alpha;
    const Constants cb = scaled({f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin}, inertia_disk);
    const double m0 = 1e-4 * cb.k_maxwell;   // theta ~ 1e-4 rad
    w.balls[1].applied_moment = Vec3(0, 0, m0);
    prepare(w);
    auto j_rate = [&](double t) { return 1.0 / cb.c_maxwell + std::exp(-t / tau_k(cb)) / cb.c_kelvin; };
    // Window: 5 periods from 3 tau_m = 12 tau_k, when the Kelvin memory of the transient is gone.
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

CaseResult bond_bending_creep(const CaseContext& ctx)
{
    CaseResult res;
    std::vector<double> alphas = ctx.full ? std::vector<double>{0.0, 0.3, 0.7} : std::vector<double>{0.7};
    std::vector<double> ps = ctx.full ? std::vector<double>{50.0, 100.0, 200.0} : std::vector<double>{50.0, 100.0};
    Points plot_theta, plot_ref;
    Points lag_points;
    std::string summary;
    for (double alpha : alphas) {
        std::vector<double> lags;
        for (double per : ps) {
            const bool record = alpha == 0.7 && per == 100.0;
            CreepRun r = bending_creep(per, alpha, record);
            if (record) plot_theta = r.theta, plot_ref = r.ref;
            lags.push_back(r.lag);
            res.checks.push_back(at_most_check("alpha_d " + fmt(alpha) + ", tau_m = " + fmt(per) + " T_n: |time lag| / tau_m",
                                               0.5 / per, std::abs(r.lag)));   // theory.md §10 C6.3
            if (alpha > 0.0) res.checks.push_back(at_least_check("alpha_d " + fmt(alpha) + ", tau_m = " + fmt(per) +
                                                                 " T_n: lag behind, not ahead", 0.0, r.lag));
            if (alpha == 0.7) lag_points.emplace_back(per, r.lag * per);
        }
        if (alpha > 0.0)
            for (std::size_t i = 0; i + 1 < lags.size(); ++i)
                // lag ~ alpha T_n / tau_m: halves per doubling of tau_m. The damping stops acting
                // when the ringing's spin no longer reverses; the ringing's phase at that moment
                // scatters the lag by ~10 % (a round-off change of M0 moves the 200 T_n lag at
                // alpha 0.7 from 2.19e-3 to 1.94e-3 tau_m), so the ratio is 2 (1 +- 0.2).
                res.checks.push_back(absolute_check("alpha_d " + fmt(alpha) + ": lag ratio tau_m " + fmt(ps[i]) + " / " +
                                                        fmt(ps[i + 1]) + " T_n (lag ~ 1/tau_m)",
                                                    2.0, lags[i] / lags[i + 1], 0.4, "ratio"));
        summary += "alpha " + fmt(alpha) + ": lag/tau_m";
        for (double l : lags) summary += " " + fmt(l);
        summary += "; ";
    }
    draw(ctx, res, "bending_creep",
         {"C6.3 free ball under a constant moment: rotation vs M0 J_b(t) (alpha_d 0.7, tau_m = 100 T_n)", "t / tau_m",
          "theta / (M0 / K_m,b) [-]",
          {series("DEM rotation", plot_theta), series("M0 J_b(t) (quasi-static)", plot_ref, "lines dt 2")}});
    res.summary = summary + "bound 0.5";
    return res;
}

// ================================================================ C6.4 rate-dependent breakage
//
// Two held balls, one moved at a constant stretch rate v (or the two spun at -+theta'/2, a
// pure bending rate): the rim stress is sigma = v Phi_a(t) (or R_bar theta' Phi_a(t)) with
// Phi_a of the per-area normal fibre; it rises to v c_mn, so the bond breaks iff
// v c_mn > sigma_c, at t* with v Phi_a(t*) = sigma_c (theory.md §6.4), within one step.

struct BreakRun {
    int broke_step = -1;       // engine step whose update broke the bond (advance() counts it first: state time step dt)
    double sigma_error = 0.0;  // max |sigma_max - rate Phi_a| over the intact steps [Pa]
    double last_sigma = 0.0;
    Points sigma;
};

BreakRun rate_break(const BurgersFibre& f, double sigma_c, double rate, bool bending, int steps, double dt)
{
    const double r_a = 1e-3, r_b = 2e-3, lambda = 0.5;
    World w = two_balls(r_a, r_b, 0.0, 2650.0);
    w.balls[0].fixed = w.balls[1].fixed = true;
    BallPair<BurgersBond> bond;
    bond.a = 0, bond.b = 1;
    bond.params = burgers_bond_params(f, 2.5, lambda, r_a, r_b, sigma_c, 1e30);
    const double r_bar = bond.params.radius;
    w.burgers_bonds.push_back(bond);
    if (bending) {
        // relative spin rate/R_bar about z; the unequal radii also shear the contact point,
        // which loads only tau_max (its strength is out of reach)
        w.balls[0].spin = Vec3(0, 0, 0.5 * rate / r_bar);
        w.balls[1].spin = Vec3(0, 0, -0.5 * rate / r_bar);
    } else {
        w.balls[0].velocity = Vec3(-rate, 0, 0);
    }
    w.settings.dt_fixed = dt;
    prepare(w);
    const Constants fa{f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin};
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

CaseResult bond_rate_breakage(const CaseContext& ctx)
{
    CaseResult res;
    const double r_sum = 3e-3, dt = 1e-3, sigma_c = 1e6;   // tau_m 2 s, tau_k 0.5 s (mastic, rule 4 of §6.2)
    const BurgersFibre f{2e9 / r_sum, 4e9 / r_sum, 1e9 / r_sum, 0.5e9 / r_sum};
    const Constants fa{f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin};
    PlotSpec plot{"C6.4 rim stress under a constant stretch or bending rate (rate x c_mn = 3 and 0.8 sigma_c)", "t [s]",
                  "sigma_max / sigma_c [-]", {}};
    std::string summary;
    for (bool bending : {false, true}) {
        const std::string what = bending ? "bending" : "stretch";
        // rate: v [m/s] for stretch, R_bar theta' for bending; sigma = rate Phi_a(t)
        for (double ratio : {3.0, 0.8}) {
            const double rate = ratio * sigma_c / f.c_maxwell;
            const int steps = 20000;   // 20 s = 10 tau_m
            const BreakRun run = rate_break(f, sigma_c, rate, bending, steps, dt);
            const double sigma_tol = ramp_bound(fa, rate, dt);   // the ramp bound per area
            res.checks.push_back(within(what + ", rate c_mn/sigma_c = " + fmt(ratio) + ": sigma_max vs rate Phi_a(t) [Pa]", 0.0,
                                        run.sigma_error, run.sigma_error / sigma_tol,
                                        "max abs error / trapezoid bound rate sum w_i (r_i dt)^2/12", 1.0));
            Points closed;
            for (int i = 0; i <= 100; ++i) {
                const double t = 20.0 * i / 100.0;
                closed.emplace_back(t, rate * oracle::relaxation_integral(fa, t) / sigma_c);
            }
            plot.series.push_back(series("DEM " + what + " " + fmt(ratio), run.sigma, "lines"));
            if (!bending) plot.series.push_back(series("rate Phi_a(t), " + fmt(ratio), closed, "lines dt 2"));
            if (ratio > 1.0) {
                double lo = 0.0, hi = 100.0;   // v Phi_a(t*) = sigma_c, Phi_a increasing
                for (int i = 0; i < 200; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (rate * oracle::relaxation_integral(fa, mid) < sigma_c ? lo : hi) = mid;
                }
                const double t_star = lo;
                const double t_break = run.broke_step * dt;   // the state time of the breaking update
                // the stress error moves the crossing by sigma_tol / (rate G_a(t*))
                const double slack = sigma_tol / (rate * oracle::relaxation_modulus(fa, t_star));
                Check c = within(what + ": break time (state time of the breaking step) vs t* [s]", t_star, t_break,
                                 run.broke_step < 0 ? inf : std::max(0.0, t_break - dt - slack - t_star) + std::max(0.0, t_star - t_break - slack),
                                 "outside (t* , t* + dt] widened by the stress error", 0.0);
                res.checks.push_back(c);
                if (!bending) plot.series.push_back(marker("t* = " + fmt(t_star, 6) + " s", t_star, 0.0, 1.2));
                summary += what + " t* = " + fmt(t_star, 6) + " s, broke at " + fmt(t_break, 6) + " s; ";
            } else {
                res.checks.push_back(at_most_check(what + ", below threshold: breakages in 10 tau_m", 0.0, run.broke_step >= 0 ? 1.0 : 0.0));
                res.checks.push_back(at_least_check(what + ", below threshold: sigma at 20 s / sigma_c (the test is sharp)", 0.75,
                                                    run.last_sigma / sigma_c));
            }
        }
    }
    plot.series.push_back(series("sigma_c", {{0.0, 1.0}, {20.0, 1.0}}, "lines dt 4"));
    draw(ctx, res, "rate_breakage", plot);
    res.summary = summary;
    return res;
}

// ================================================================ C7.4 a mass on a Burger's channel
//
// Ball 1 (mass m) on the normal channel of a bond to a held ball, moving along the bond:
// z = (x, v, P, u_k) (stretch, half-step velocity, tension -F_n, Kelvin stretch). One engine
// step (theory.md §7.1 with the channel of §5.4 driven by du = dt v') is a linear map z' = M z,
// typed here with the literal A, B, C, D of §5.4. Its spectral radius must not exceed 1 for
// dt up to 1.9 sqrt(m/K_m) and every tau/dt in 1e-4..1e6, and the engine must follow the map.

using Vec4 = Eigen::Vector4d;

Vec4 axial_step(const Constants& c, double m, double dt, const Vec4& z)
{
    const double v = z(1) - dt * z(2) / m, du = dt * v;   // theory.md §7.1
    const double a = 1.0 + c.k_kelvin * dt / (2.0 * c.c_kelvin), b = 1.0 - c.k_kelvin * dt / (2.0 * c.c_kelvin);
    const double cc = 1.0 / c.k_maxwell + dt / (2.0 * c.c_maxwell) + dt / (2.0 * a * c.c_kelvin);
    const double d = dt / (2.0 * c.c_maxwell) + dt / (2.0 * a * c.c_kelvin) - 1.0 / c.k_maxwell;
    const double p = (du + (1.0 - b / a) * z(3) - d * z(2)) / cc;   // theory.md §5.4
    const double u_k = (b * z(3) + dt / (2.0 * c.c_kelvin) * (p + z(2))) / a;
    return {z(0) + du, v, p, u_k};
}

struct StabilityRun {
    double rho = 0.0, rho3 = 0.0, map_error = 0.0;
};

StabilityRun mass_on_channel(double beta, double tm_dt, double tk_dt, double kk_ratio, int steps)
{
    const double radius = 1e-3, density = 2650.0, k_mn = 5e11;
    const double area = pi * 0.25 * radius * radius;   // lambda = 0.5
    const double mass = density * 4.0 / 3.0 * pi * std::pow(radius, 3);
    const double km = k_mn * area, dt = beta * std::sqrt(mass / km);
    const double tm = tm_dt * dt, tk = tk_dt * dt;
    const BurgersFibre f{k_mn, tm * k_mn, kk_ratio * k_mn, tk * kk_ratio * k_mn};
    const Constants c = scaled({f.k_maxwell, f.c_maxwell, f.k_kelvin, f.c_kelvin}, area);
    Eigen::Matrix4d a;
    for (int j = 0; j < 4; ++j) a.col(j) = axial_step(c, mass, dt, Vec4::Unit(j));
    StabilityRun out;
    out.rho = Eigen::EigenSolver<Eigen::Matrix4d>(a).eigenvalues().cwiseAbs().maxCoeff();
    out.rho3 = Eigen::EigenSolver<Eigen::Matrix3d>(a.bottomRightCorner<3, 3>()).eigenvalues().cwiseAbs().maxCoeff();

    World w = two_balls(radius, radius, 0.0, density);
    w.balls[0].fixed = true;
    BallPair<BurgersBond> bond;
    bond.a = 0, bond.b = 1;
    bond.params = burgers_bond_params(f, 2.5, 0.5, radius, radius, inf, inf);
    w.burgers_bonds.push_back(bond);
    w.settings.dt_fixed = dt;
    w.settings.allow_unstable_dt = dt > estimate_critical_time_step(w).dt;   // the shear spring counts in the estimate
    const double v0 = 1e-3;
    w.balls[1].velocity = Vec3(v0, 0, 0);
    prepare(w);
    Vec4 z(0.0, v0, 0.0, 0.0);
    const Eigen::Vector3d wt(std::sqrt(mass), 1.0 / std::sqrt(c.k_maxwell), std::sqrt(c.k_kelvin));   // energy norm
    double err = 0.0, scale = 0.0;
    for (int n = 0; n < steps; ++n) {
        advance(w);
        z = axial_step(c, mass, dt, z);
        const auto& s = w.burgers_bonds.at(0).state.normal;
        const Eigen::Vector3d got(w.balls[1].velocity.x(), -s.force, -s.u_kelvin);
        err = std::max(err, (wt.asDiagonal() * (got - z.tail<3>())).norm());
        scale = std::max(scale, (wt.asDiagonal() * z.tail<3>()).norm());
    }
    out.map_error = err / scale;
    return out;
}

CaseResult mass_stability(const CaseContext& ctx)
{
    CaseResult res;
    const std::vector<double> betas = ctx.full ? std::vector<double>{0.01, 0.5, 1.0, 1.5, 1.9} : std::vector<double>{0.01, 1.0, 1.9};
    const std::vector<double> taus = ctx.full ? std::vector<double>{1e-4, 1e-2, 1.0, 1e2, 1e6} : std::vector<double>{1e-4, 1.0, 1e6};
    const std::vector<double> ratios = ctx.full ? std::vector<double>{0.1, 1.0, 10.0} : std::vector<double>{1.0};
    const int steps = ctx.full ? 1000 : 300;
    double rho = 0.0, rho3 = 0.0, map = 0.0;
    int runs = 0;
    PlotSpec plot{"C7.4 spectral radius of a mass on a Burger's channel (engine map), over tau_m/dt and tau_k/dt",
                  "log10(tau_m / dt) (+ small offset per tau_k/dt)", "log10(1 - spectral radius of the (v, P, u_k) block) [-]", {}};
    for (double beta : betas) {
        Points pts;
        for (double tm : taus)
            for (std::size_t ik = 0; ik < taus.size(); ++ik)
                for (double ratio : ratios) {
                    const StabilityRun r = mass_on_channel(beta, tm, taus[ik], ratio, steps);
                    rho = std::max(rho, r.rho), rho3 = std::max(rho3, r.rho3), map = std::max(map, r.map_error);
                    pts.emplace_back(std::log10(tm) + 0.08 * (ik - 0.5 * (taus.size() - 1.0)),
                                     std::log10(std::max(1.0 - r.rho3, 1e-17)));   // 1e-17: exactly 1
                    ++runs;
                }
        plot.series.push_back(series("dt = " + fmt(beta) + " sqrt(m/K_m)", pts, "points pt 7 ps 0.8"));
    }
    for (double beta : betas)   // the locked limits: elastic, SLS (C_m = inf), Maxwell (C_k = inf)
        for (auto [tm, tk] : {std::pair{inf, inf}, std::pair{inf, 1.0}, std::pair{1.0, inf}}) {
            const StabilityRun r = mass_on_channel(beta, tm, tk, 1.0, steps);
            rho = std::max(rho, r.rho), rho3 = std::max(rho3, r.rho3), map = std::max(map, r.map_error);
            ++runs;
        }
    res.checks.push_back(at_most_check("max spectral radius over " + std::to_string(runs) + " runs (1 + 1e-9)", 1.0 + 1e-9, rho));
    res.checks.push_back(at_most_check("max spectral radius of the (v, P, u_k) block (1 + 1e-9)", 1.0 + 1e-9, rho3));
    // The engine is the map to round-off: a few eps per step, grown by the eigenvector conditioning.
    res.checks.push_back(at_most_check("engine vs M^n z0 over " + std::to_string(steps) + " steps (energy norm, relative)", 1e-11, map));
    draw(ctx, res, "spectral_radius", plot);
    res.summary = std::to_string(runs) + " runs: max spectral radius 1 " + (rho >= 1.0 ? "+ " : "- ") + fmt(std::abs(rho - 1.0)) +
                  ", engine vs map " + fmt(map);
    return res;
}

// ================================================================ the Burger's point contact
//
// Normal and shear Burger's channels at a contact point, active while the balls overlap
// (laws/burgers_contact.hpp). With both dashpots locked it is the linear contact of §1 with
// k_n = K_m, k_s = K_m/n_b (approach, shear, slip, unloading); under a constant approach
// rate v from touching the normal force is F = v Phi(t), order 2 in dt (through the engine).

CaseResult point_contact(const CaseContext& ctx)
{
    CaseResult res;
    const double r_a = 1e-3, r_b = 1.5e-3, n_b = 2.0, mu = 0.4, dt = 1e-4;
    const Constants c{1e5, 2e5, 5e4, 2.5e4};   // tau_m = 2 s, tau_k = 0.5 s, K_k = K_m/2
    // Elastic limit against the linear contact over approach, shear to slip, unloading.
    const BurgersContact::Params pb = burgers_contact_params({c.k_maxwell, inf, c.k_kelvin, inf}, n_b, mu);
    const LinearContact::Params pl{c.k_maxwell, c.k_maxwell / n_b, mu};
    BodyMotion a{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, b{Vec3(r_a + r_b, 0, 0), Vec3::Zero(), Vec3::Zero()};
    BurgersContact::State sb;
    LinearContact::State sl;
    double worst = 0.0, peak = 0.0;
    int slid = 0;
    Points el_b, el_l;
    for (int k = 1; k <= 600; ++k) {
        // approach 200 steps, then shear with a slow spin, then separate
        a.velocity = k <= 200 ? Vec3(1e-4, 0, 0) : k <= 400 ? Vec3(2e-5, 3e-4, -1e-4) : Vec3(-1.6e-4, 1e-4, 0);
        a.spin = k > 200 ? Vec3(0.5, 0.2, -0.3) : Vec3::Zero();
        const ContactGeometry g = ball_ball_geometry(a, r_a, b, r_b);
        const BurgersContact::Result rb = BurgersContact::update(pb, sb, g, dt);
        const LinearContact::Result rl = LinearContact::update(pl, sl, g, dt);
        sb = rb.state, sl = rl.state;
        slid += rl.sliding;
        peak = std::max(peak, rl.force_on_a.norm());
        worst = std::max(worst, (rb.force_on_a - rl.force_on_a).norm());
        el_b.emplace_back(k, rb.force_on_a.norm()), el_l.emplace_back(k, rl.force_on_a.norm());
        a.centre += dt * a.velocity;
    }
    // The Burger's normal force sums overlap increments, the linear one takes the overlap:
    // round-off of a few eps of the peak per step over 600 steps.
    worst /= peak;
    res.checks.push_back(at_most_check("elastic limit vs linear contact, 600 steps incl. slip and separation (max / peak |F|)", 1e-12, worst));
    res.checks.push_back(at_least_check("steps in Coulomb slip (the history reaches slip)", 1.0, slid));

    // Constant approach through the engine: two held balls, one moving at v from touching.
    const double v = 1e-6, t_end = 4.0;
    Points dem, cf;
    std::vector<double> errors, dts;
    for (int n : {100, 200, 400}) {
        const double h = t_end / n;
        World w = two_balls(r_a, r_b, 0.0, 2650.0);
        w.ball_ball_law = BallBallLaw::burgers;
        w.burgers_contact = {params_of(c), n_b};
        w.balls[0].fixed = w.balls[1].fixed = true;
        w.balls[0].velocity = Vec3(v, 0, 0);
        w.settings.dt_fixed = h;
        prepare(w);
        double e = 0.0, peak = 0.0;
        for (int k = 1; k <= n + 1; ++k) {
            advance(w);
            if (w.burgers_contacts.empty() || w.burgers_contacts[0].state.normal_dir.isZero()) continue;
            const auto& s = w.burgers_contacts[0].state;
            const double t = s.overlap / v;   // the state's time: the overlap grows as v t
            const double want = oracle::ramp_force(c, v, t);
            peak = std::max(peak, want);
            e = std::max(e, std::abs(s.normal.force - want));
            if (n == 100) dem.emplace_back(t, s.normal.force), cf.emplace_back(t, want);
        }
        errors.push_back(e / peak), dts.push_back(h);
        if (n == 100)
            res.checks.push_back(within("engine: F_n vs v Phi(t), dt = " + fmt(h) + " s", 0.0, e, e / ramp_bound(c, v, h),
                                        "max abs error / trapezoid bound v sum w_i (r_i dt)^2/12", 1.0));
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i)
        res.checks.push_back(at_least_check("order of F_n = v Phi, dt " + fmt(dts[i]) + " -> " + fmt(dts[i + 1]) + " s", 1.95,
                                            observed_order(errors[i], errors[i + 1])));
    draw(ctx, res, "approach", {"Burger's point contact approached at a constant rate v = 1 um/s (engine, dt = 0.04 s)",
                                "t [s]", "F_n [mN]",
                                {series("DEM", dem, "linespoints pt 7 ps 0.5"), series("v Phi(t)", cf, "lines dt 2")}, 1.0, 1e3});
    draw(ctx, res, "elastic_limit", {"Elastic limit of the Burger's contact: |F on A| against the linear contact",
                                     "step", "|F| [N]",
                                     {series("Burger's contact, C = inf", el_b), series("linear contact", el_l, "points pt 6 ps 0.6")}});
    res.summary = "elastic limit " + fmt(worst) + "; F = v Phi error " + fmt(errors[0]) + " of max F, order " +
                  fmt(observed_order(errors[1], errors[2]), 4);
    return res;
}

// ================================================================ the two shipped scenes
//
// verification/scenes/two_ball_burgers_{creep,rate}.toml run as `asphalt-dem run` runs them
// (cases/shipped_scene.hpp), the rows of their NAME.csv; the closed form of the tracked bond
// from the scene's own constants (cases/burgers/scene_reference.hpp).

// Constant stretch rate, reversed at the same speed at t1 = 2 s on a step boundary:
// F_n = v Phi(t), then v [Phi(t) - 2 Phi(t - t1)]. Error bound (dt/tau_m)^2 of max |F|
// (order 2; measured 0.59 (dt/tau_m)^2 on this cycle by benchmarks/burgers_bench).
CaseResult scene_rate(const CaseContext& ctx)
{
    CaseResult res;
    const SceneRun h = run_shipped(ctx, "two_ball_burgers_rate", /*every_step=*/false);
    const double dt = h.scene.world.settings.dt;
    const BondReference ref = bond_reference(h.read, BondReference::Load::rate, dt);
    const auto t = h["time"];
    const auto f = h["bond." + std::to_string(ref.a) + "-" + std::to_string(ref.b) + ".force_n"];
    const Constants& c = ref.normal;
    const double t1 = ref.reversal.value_or(t.back());
    double peak = 0.0, worst = -1.0, w_t = 0.0, w_ref = 0.0, w_got = 0.0;
    Points dem, cf;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double exact = ref.force_n(t[i]);
        peak = std::max(peak, std::abs(exact));
        if (std::abs(f[i] - exact) > worst) worst = std::abs(f[i] - exact), w_t = t[i], w_ref = exact, w_got = f[i];
        dem.emplace_back(t[i], -f[i]);
        if (i % 20 == 0) cf.emplace_back(t[i], -exact);
    }
    res.checks.push_back(relative_check("simulated time = 2 t1 [s]", 2.0 * t1, t.back(), 1e-12));
    const double tol = std::pow(dt / tau_m(c), 2);
    res.checks.push_back(within("bond F_n vs closed form at t = " + fmt(w_t) + " s [N]", w_ref, w_got, worst / peak,
                                "max abs error / max |F|, bound (dt/tau_m)^2", tol));
    // F_n is tensile (negative) while loading; it crosses zero upward after t1.
    const double t0 = oracle::zero_force_time(c, t1);
    std::vector<double> neg(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) neg[i] = -f[i];
    std::size_t from = 0;
    while (from < t.size() && t[from] <= t1) ++from;
    const double t0_sim = zero_crossing(t, neg, from);
    res.checks.push_back(absolute_check("zero-force time t0: rows interpolated vs closed form [s]", t0, t0_sim, dt, "s"));
    res.checks.push_back(at_least_check("t0 - t1 [s]", 0.0, t0_sim - t1));
    res.checks.push_back(at_most_check("t0 - 2 t1 [s]", 0.0, t0_sim - 2.0 * t1));
    res.checks.push_back(at_least_check("F_n at 2 t1: compression at zero stretch [N]", 0.0, f.back()));
    draw(ctx, res, "rate", {"two_ball_burgers_rate.toml: bond tension under stretch at 1 um/s, reversed at t1 = 2 s",
                            "t [s]", "-F_n (tension) [mN]",
                            {series("DEM bond", dem), series("closed form -v[Phi(t) - 2 Phi(t - t1)]", cf, "points pt 6 ps 1.0"),
                             marker("t0 = " + fmt(t0, 6) + " s", t0, -0.6 * peak, peak)},
                            1.0, 1e3});
    res.summary = "max error " + fmt(worst / peak) + " of max |F| (bound " + fmt(tol) + "); t0 = " + fmt(t0_sim, 6) + " s vs " +
                  fmt(t0, 6) + " s";
    return res;
}

// Creep of the free ball under a constant pull F0: stretch = F0 J(t). The sudden load rings
// at T_n = 64 dt with amplitude F0/K_m about the creep curve; 4 rows span a period, so the
// period mean removes it. What the mean keeps: leapfrog frequency shift (omega dt)^2/24 =
// 4e-4, the ring's decay over a period 2e-3/(2 pi), its Maxwell drift 1/(omega tau_m) =
// 1.4e-4 (all of F0/K_m); inertia lag (T_n/tau)^2 and trapezoid (dt/tau)^2 < 1e-6.
// Tolerance 2e-3 F0/K_m.
CaseResult scene_creep(const CaseContext& ctx)
{
    CaseResult res;
    const SceneRun h = run_shipped(ctx, "two_ball_burgers_creep", /*every_step=*/false);
    const BondReference ref = bond_reference(h.read, BondReference::Load::creep, h.scene.world.settings.dt);
    const std::string bond = "bond." + std::to_string(ref.a) + "-" + std::to_string(ref.b);
    const auto t = h["time"];
    const auto x = h["ball." + std::to_string(ref.a) + ".position_x"];
    const auto f = h[bond + ".force_n"];
    std::vector<double> s(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) s[i] = ref.stretch(t[i]);
    const Constants& c = ref.normal;
    const double f0 = ref.pull, amplitude = f0 / c.k_maxwell;
    res.checks.push_back(at_least_check("final stretch / (F0/K_m): creep well above the elastic part", 3.0, s.back() / amplitude));
    double worst_s = 0.0, worst_f = 0.0;
    Points dem, mean, cf;
    const std::size_t per = 4;
    for (std::size_t end = per; end < t.size(); end += per) {
        double ms = 0.0, mf = 0.0, mt = 0.0;
        for (std::size_t i = end - per; i < end; ++i) {
            ms += (-(x[i] - x[0]) - s[i]) / per;
            mf += (f[i] + f0) / per;
            mt += t[i] / per;
        }
        if (t[end] > 0.01) {   // after the first 100 periods (the run is 2272 periods)
            worst_s = std::max(worst_s, std::abs(ms));
            worst_f = std::max(worst_f, std::abs(mf));
        }
        if ((end / per) % 20 == 0) mean.emplace_back(mt, (ms + f0 * oracle::creep_compliance(c, mt)) / amplitude);
    }
    for (std::size_t i = 0; i < t.size(); ++i) dem.emplace_back(t[i], -(x[i] - x[0]) / amplitude);
    for (int i = 0; i <= 100; ++i) {
        const double tt = t.back() * i / 100.0;
        cf.emplace_back(tt, f0 * oracle::creep_compliance(c, tt) / amplitude);
    }
    res.checks.push_back(within("period-mean stretch vs F0 J(t), t > 0.01 s [m]", 0.0, worst_s, worst_s / amplitude,
                                "max |mean error| / (F0/K_m)", 2e-3));
    res.checks.push_back(within("period-mean bond force vs -F0, t > 0.01 s [N]", -f0, -f0 + worst_f, worst_f / f0,
                                "max |mean error| / F0", 2e-3));
    draw(ctx, res, "creep", {"two_ball_burgers_creep.toml: stretch of the pulled ball vs F0 J(t)", "t [s]",
                             "stretch / (F0 / K_m) [-]",
                             {series("DEM, every row (ringing at T_n)", dem), series("DEM period mean", mean, "points pt 7 ps 0.6"),
                              series("F0 J(t)", cf, "lines dt 2")}});
    res.summary = "period-mean stretch error " + fmt(worst_s / amplitude) + " F0/K_m, force " + fmt(worst_f / f0) + " F0";
    return res;
}

}  // namespace

std::vector<Case> burgers_cases()
{
    return {
        {"burgers_creep_relaxation", "Creep and relaxation of one Burger's channel: DEM, closed form, CVODE",
         "theory.md §5.2 (C5.1, C5.2)", true, creep_relaxation},
        {"burgers_ramp_unload", "Ramp and unloading at the same rate; the zero-force time t0",
         "theory.md §5.2 (C5.3, C5.2b t0)", true, ramp_unload},
        {"burgers_rates_signs", "Relaxation rates and signs of 200 random channels", "theory.md §5.1-5.2 (C5.2b)", true,
         rates_signs},
        {"burgers_limits", "Limits: standard linear solid, Maxwell, Kelvin as a spring, spring", "theory.md §5.3 (C5.4)",
         true, limits},
        {"burgers_convergence", "The trapezoidal update: one step is the trapezoidal rule, order 2; a step as one increment, order 1",
         "theory.md §5.4 (C5.5, C5.6)", true, convergence},
        {"burgers_a_stability", "A-stability: eigenvalues of the update", "theory.md §5.4 (C5.7)", true, a_stability},
        {"burgers_extremes", "Extremes of tau/dt from 1e-4 to 1e8", "theory.md §5.5 (C5.8)", true, extremes},
        {"burgers_bond_channels", "Modified Burger's bond: fibre disk = four channels; elastic limit = parallel bond",
         "theory.md §6.1-6.2 (C6.1, C6.2)", true, bond_channels},
        {"burgers_bond_bending_creep", "Bending creep of a free ball on a Burger's bond, within the damping lag",
         "theory.md §6.4, §7.4 (C6.3)", true, bond_bending_creep},
        {"burgers_bond_rate_breakage", "Rate-dependent breakage of a Burger's bond", "theory.md §6.4 (C6.4)", true,
         bond_rate_breakage},
        {"burgers_mass_stability", "A mass on a Burger's channel: spectral radius at most 1", "theory.md §7.3 (C7.4)", true,
         mass_stability},
        {"burgers_point_contact", "Burger's point contact: elastic limit = linear contact; constant approach F = v Phi",
         "theory.md §5.2, §6.2; laws/burgers_contact.hpp", true, point_contact},
        {"burgers_scene_creep", "Shipped scene two_ball_burgers_creep.toml against F0 J(t)", "theory.md §5.2, §6 (C5.1)",
         true, scene_creep},
        {"burgers_scene_rate", "Shipped scene two_ball_burgers_rate.toml against v Phi and t0", "theory.md §5.2, §6 (C5.3)",
         true, scene_rate},
    };
}

}  // namespace adem::verify
