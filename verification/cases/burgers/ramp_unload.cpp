// # Ramp, unloading at the same rate, and the zero-force time t0
//
// One Burger's channel is stretched at a constant rate v up to t1 and then driven back at the
// same rate. By superposition the force is F = v Phi(t) while loading and
// F = v [Phi(t) - 2 Phi(t - t1)] after the reversal, Phi the integral of the relaxation
// modulus (theory.md §5.2, check C5.3 of theory.md §10). Phi is strictly concave, so the force
// vanishes at a time t0 strictly between t1 and 2 t1, before the displacement returns to zero,
// and is tensile at 2 t1 (C5.2b).
//
// The case is sharp in two ways. The reversal is a kink in the input; the update stays second
// order only because the kink falls on a step boundary, and the DEM must then sit inside three
// times the ramp bound. And t0 is a single number known to ten digits, found three ways: by
// the oracle's root finder, by Newton on CVODE's force, and by interpolating the DEM rows.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "oracles/cvode_reference.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// The mastic of theory.md §9.2 (tau_m = 2 s, tau_k = 0.5 s), a reversal at 1.5 tau_m, and a
// whole number of steps to t1 so that the kink is on a step boundary.
constexpr double v = 1e-3;   // stretch rate before the reversal [m/s]
constexpr double t1 = 3.0;   // reversal time                    [s]
constexpr int n1 = 300;      // steps to t1                      [-]

// ## t0 from CVODE
//
// Newton's method on CVODE's force: from the CVODE state (t_a, y_a) just before the crossing,
// each iterate integrates afresh over (t_a, t]. No breakpoint lies inside that interval (the
// rate is -v throughout), so CVODE needs no stop. F' comes from the state equations of
// theory.md §5.1 at the iterate.
double cvode_zero_time(const Constants& c, double rate, double t_a, oracle::ChannelState y_a, double f_scale)
{
    const oracle::CvodeTolerances tol{1e-12, 1e-12 * f_scale, 1e-12 * f_scale / c.k_maxwell};
    double t = t_a;
    for (int it = 0; it < 8; ++it) {
        const oracle::ChannelState y =
            t > t_a ? oracle::integrate_displacement_driven(c, [rate](double) { return -rate; }, y_a, t_a, {t}, {}, tol)[0] : y_a;
        const double f_dot = c.k_maxwell * (-rate - y.force / c.c_maxwell - (y.force - c.k_kelvin * y.u_kelvin) / c.c_kelvin);
        t -= y.force / f_dot;
    }
    return t;
}

}  // namespace

CaseResult burgers_ramp_unload(const CaseContext& ctx)
{
    CaseResult res;
    const Constants& c = mastic;
    const double dt = t1 / n1;

    // ## The DEM run and the closed form
    //
    // The channel starts at rest and is fed +v dt for n1 steps, then -v dt for n1 more. We keep
    // the largest deviation from the closed form and where it occurs.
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

    // ## Comparison of the force
    //
    // The reversed ramp is three ramps superposed (+v from 0, -2v from t1), so the bound is
    // three times the ramp bound of one (burgers_case_support.hpp); a correct update sits well
    // inside it, since the three errors do not peak at the same time.
    const double f_tol = 3.0 * ramp_bound(c, v, dt);
    res.checks.push_back(within("DEM vs closed form F at t = " + fmt(worst_t) + " s [N]", worst_ref, worst_got,
                                worst / f_tol, "max abs error / trapezoid bound 3 v sum w_i (r_i dt)^2/12", 1.0));

    // ## CVODE on the same input
    //
    // The rate jumps at t1, so CVODE is told to stop there and restart (theory.md §9.1): no
    // step straddles the jump. With rtol 1e-12 its error is a thousand times below the 1e-9
    // of the verification matrix (C5.3). We also remember the last CVODE sample after t1 that
    // still has a positive force: Newton for t0 starts from it.
    std::vector<double> times;
    for (int k = 5; k <= 2 * n1; k += 5) times.push_back(k * dt);
    const oracle::CvodeTolerances tol{1e-12, 1e-12 * v * c.c_maxwell, 1e-12 * v * t1};
    const auto cv = oracle::integrate_displacement_driven(c, [&](double s) { return s < t1 ? v : -v; }, {}, 0.0, times,
                                                          {t1}, tol);
    double cv_worst = 0.0, cv_ref = 0.0, cv_got = 0.0;
    Points cvp;
    std::size_t before = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double ref = load_unload_force(c, v, t1, times[i]);
        if (std::abs(cv[i].force - ref) >= cv_worst) cv_worst = std::abs(cv[i].force - ref), cv_ref = ref, cv_got = cv[i].force;
        if (i % 4 == 3) cvp.emplace_back(times[i], cv[i].force);
        if (times[i] > t1 && cv[i].force > 0.0) before = i;
    }
    res.checks.push_back(within("CVODE vs closed form F, 0-2 t1 [N]", cv_ref, cv_got, cv_worst / peak,
                                "max abs error / max |F|", 1e-9));

    // ## The zero-force time t0
    //
    // The reference t0 is the oracle's root of v [Phi(t) - 2 Phi(t - t1)]. A force error e
    // moves a zero crossing by e / |F'(t0)|, so each tolerance on t0 is a force tolerance over
    // the slope there. For CVODE that is its 1e-9 of max |F|. For the DEM it is the force
    // bound f_tol, plus the error of reading the crossing off a chord between two rows,
    // dt^2 |F''| / (8 |F'|), with |F''| <= 3 v K_m r2 (|G'| <= K_m r2, three ramps).
    const double t0 = oracle::zero_force_time(c, t1);
    const oracle::RelaxationSpectrum sp = oracle::relaxation_spectrum(c);
    const double slope = std::abs(v * (oracle::relaxation_modulus(sp, t0) - 2.0 * oracle::relaxation_modulus(sp, t0 - t1)));
    const double t0_cv = cvode_zero_time(c, v, times[before], cv[before], v * c.c_maxwell);
    res.checks.push_back(within("t0: CVODE vs closed form [s]", t0, t0_cv, std::abs(t0_cv - t0),
                                "absolute [s]", 1e-9 * peak / slope));
    const double t0_dem = zero_crossing(t, f, n1 + 1);
    const double t0_tol = f_tol / slope + dt * dt * 3.0 * v * c.k_maxwell * sp.r2 / (8.0 * slope);
    res.checks.push_back(within("t0: DEM (rows linearly interpolated) vs closed form [s]", t0, t0_dem,
                                std::abs(t0_dem - t0), "absolute [s]", t0_tol));

    // ## The signs of theory.md §5.2
    //
    // Exact inequalities on the DEM's own crossing and final force: the force vanishes after
    // the reversal, before the displacement does, and is tensile at zero displacement.
    res.checks.push_back(at_least_check("t0 - t1 > 0 (force vanishes after the reversal) [s]", 0.0, t0_dem - t1));
    res.checks.push_back(at_most_check("t0 - 2 t1 < 0 (before the displacement does) [s]", 0.0, t0_dem - 2 * t1));
    res.checks.push_back(at_most_check("DEM F(2 t1) < 0: tensile at zero displacement [N]", 0.0, f.back()));

    // ## The figure
    //
    // The force against time, with K_m u (the Maxwell spring alone) dashed for comparison and
    // t0 marked: the force leaves the elastic line at once, bends towards v C_m, drops steeply
    // after the reversal and is through zero long before the displacement.
    figure(ctx, res, "ramp_unload.png",
           {"C5.3 ramp to t1 = 3 s and back at the same rate (mastic, v = 1 mm/s, dt = t1/300)", "t [s]", "F [kN]",
            {series("DEM trapezoid", dem), series("closed form", cf, "points pt 7 ps 0.6"),
             series("CVODE", cvp, "points pt 6 ps 1.5"), series("K_m u (elastic spring alone)", km_u, "lines dt 2"),
             marker("t0 = " + fmt(t0, 10) + " s", t0, -0.5 * peak, peak)},
            1.0, 1e-3});
    res.summary = "t0 = " + fmt(t0, 10) + " s (DEM " + fmt(t0_dem, 10) + ", CVODE " + fmt(t0_cv, 10) + "); F error " +
                  fmt(worst / peak) + " of max |F|";
    return res;
}

}  // namespace adem::verify
