// # Creep and relaxation of one Burger's channel
//
// One Burger's channel, no particles, two classic loadings. Creep: a force F0 is applied at
// t = 0 and held, and the channel stretches as u = F0 J(t), J the creep compliance of
// theory.md §5.2 (check C5.1 of theory.md §10). Relaxation: a displacement u0 is imposed at
// t = 0 and held, and the force decays as F = u0 G(t), G the relaxation modulus, a sum of two
// exponentials (C5.2). Each history is computed three ways: by the DEM's trapezoidal update
// (laws/burgers_channel.hpp, theory.md §5.4), by the closed form (verification/oracles), and by
// SUNDIALS CVODE integrating the state equations of theory.md §5.1.
//
// The case is sharp because the three judges know nothing of one another: the closed form is
// algebra, CVODE is an adaptive integrator with a tight tolerance, and the DEM is a fixed
// second-order step whose error has a bound we can compute in advance. The DEM must land
// inside that bound, not merely "close".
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
// The channel is the mastic of theory.md §9.2 (burgers_case_support.hpp: tau_m = 2 s,
// tau_k = 0.5 s). The time step resolves the faster time a hundred times over, and the run
// lasts three Maxwell times, long enough for the Kelvin element to settle and the Maxwell
// dashpot to show its steady flow.
constexpr double dt = 5e-3;       // DEM time step, tau_k / 100        [s]
constexpr double t_end = 6.0;     // length of both histories, 3 tau_m [s]
constexpr double f0 = 1e3;        // creep force F0                     [N]
constexpr double u0 = 1e-3;       // relaxation step u0                 [m]
constexpr int cvode_every = 10;   // CVODE reports every 10th DEM step  [-]

// ## The trapezoid's bounds
//
// A relaxation from the post-jump state is the sum of the modes a_i exp(-r_i t), each
// integrated by the trapezoidal rule with an error of at most (r_i dt)^2 / (12 e) of its
// amplitude (theory.md §5.4), so the force stays within u0 sum_i a_i (r_i dt)^2 / 12 of u0 G.
// In creep driven through the force-driven inverse only the Kelvin element is discretised
// (the force is exact by construction), so the displacement stays within
// (F0 / K_k) (dt / tau_k)^2 / 12 of F0 J. The 1/e is kept as a margin: a correct update sits
// at about 0.37 of either bound.
double relaxation_bound(const Constants& c, double step, double h)
{
    const oracle::RelaxationSpectrum s = oracle::relaxation_spectrum(c);
    return step * (s.a1 * std::pow(s.r1 * h, 2) + s.a2 * std::pow(s.r2 * h, 2)) / 12.0;
}

double creep_bound(const Constants& c, double force, double h)
{
    return std::abs(force) / c.k_kelvin * std::pow(h / tau_k(c), 2) / 12.0;
}

}  // namespace

CaseResult burgers_creep_relaxation(const CaseContext& ctx)
{
    CaseResult res;
    const Constants& c = mastic;
    const BurgersChannel::Params p = params_of(c);
    const int n = static_cast<int>(std::lround(t_end / dt));
    std::vector<double> times;
    for (int k = cvode_every; k <= n; k += cvode_every) times.push_back(k * dt);

    // ## Creep: the DEM against the closed form
    //
    // The channel starts from the state just after the load is applied (F = F0, u_k = 0,
    // u = F0/K_m): theory.md §5.4 asks a sudden input to start from its analytic post-jump
    // state, since feeding the jump as one increment would cost an order (see
    // burgers_convergence). We record the largest deviation from F0 J(t) and where it occurs,
    // and how far the force strays from F0 after each inverse-then-update step.
    const CreepHistory creep = channel_creep(c, f0, n, dt);
    double drift = 0.0, u_max = 0.0;
    Points dem_j, cf_j, cv_j;
    double worst = -1.0, worst_t = 0.0, worst_ref = 0.0, worst_got = 0.0;
    dem_j.emplace_back(0.0, 1.0);
    for (int k = 1; k <= n; ++k) {
        const double u = creep.u[k - 1];
        drift = std::max(drift, std::abs(creep.force[k - 1] - f0) / f0);
        const double t = k * dt, ref = f0 * oracle::creep_compliance(c, t);
        u_max = std::max(u_max, ref);
        if (std::abs(u - ref) > worst) worst = std::abs(u - ref), worst_t = t, worst_ref = ref, worst_got = u;
        dem_j.emplace_back(t, u * c.k_maxwell / f0);
    }
    for (int k = 0; k <= 200; ++k) {
        const double t = t_end * k / 200.0;
        cf_j.emplace_back(t, c.k_maxwell * oracle::creep_compliance(c, t));
    }

    // ## Creep: CVODE against the closed form
    //
    // CVODE integrates the force-driven state equations with rtol 1e-12 and absolute
    // tolerances 1e-12 of the Kelvin and Maxwell displacements. Its global error is then
    // 10-100 rtol, a thousand times below the 1e-9 of the verification matrix (theory.md §10),
    // so a failure here means the closed form or the ODE is wrong, not the integrator.
    const auto cv_u = oracle::integrate_force_driven(c, [](double) { return f0; }, 0.0, times, {},
                                                     {1e-12, 1e-12 * f0 / c.k_kelvin, 1e-12 * f0 * t_end / c.c_maxwell});
    double cv_worst = 0.0, cv_ref = 0.0, cv_got = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double ref = f0 * oracle::creep_compliance(c, times[i]);
        if (std::abs(cv_u[i] - ref) >= cv_worst) cv_worst = std::abs(cv_u[i] - ref), cv_ref = ref, cv_got = cv_u[i];
        if (i % 4 == 3) cv_j.emplace_back(times[i], cv_u[i] * c.k_maxwell / f0);
    }

    // ## Creep: comparison
    //
    // CVODE to 1e-9 of the largest displacement (C5.1); the DEM within its Kelvin trapezoid
    // bound (ratio at most 1); and the force held at F0 to round-off, 1e-12, because the
    // inverse is the exact algebraic inverse of the update.
    res.checks.push_back(within("creep: CVODE vs closed form u = F0 J(t), 0-6 s [m]", cv_ref, cv_got, cv_worst / u_max,
                                "max abs error / max u", 1e-9));
    const double creep_tol = creep_bound(c, f0, dt);
    res.checks.push_back(within("creep: DEM vs closed form at t = " + fmt(worst_t) + " s [m]", worst_ref, worst_got,
                                worst / creep_tol, "max abs error / Kelvin trapezoid bound (F0/K_k)(dt/tau_k)^2/12", 1.0));
    res.checks.push_back(at_most_check("creep: |F - F0|/F0 after inverse then update (round-off)", 1e-12, drift));

    // ## Relaxation: the DEM, CVODE and the closed form
    //
    // After the step u0 only the Maxwell spring has had time to deform, so the channel starts
    // from F = K_m u0, u_k = 0 and is then fed no increment at all. CVODE starts from the same
    // state with the same tight tolerances.
    const double f_start = c.k_maxwell * u0;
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

    // ## Relaxation: comparison
    //
    // CVODE to 1e-9 of the starting force K_m u0 (C5.2); the DEM within the trapezoid bound
    // of its two modes.
    res.checks.push_back(within("relaxation: CVODE vs closed form F = u0 G(t), 0-6 s [N]", cv_ref, cv_got,
                                cv_worst / f_start, "max abs error / (K_m u0)", 1e-9));
    const double relax_tol = relaxation_bound(c, u0, dt);
    res.checks.push_back(within("relaxation: DEM vs closed form at t = " + fmt(worst_t) + " s [N]", worst_ref, worst_got,
                                worst / relax_tol, "max abs error / trapezoid bound u0 sum a_i (r_i dt)^2/12", 1.0));

    // ## The figures
    //
    // Both histories normalised by their elastic value, so the jump at t = 0 is 1: creep then
    // rises over tau_k and flows straight on; relaxation falls towards zero, because a
    // Burger's channel is a fluid.
    figure(ctx, res, "creep.png", {"C5.1 creep of one Burger's channel (mastic, F0 = 1 kN, dt = tau_k/100)", "t [s]",
                                   "K_m u / F0 = K_m J(t) [-]",
                                   {series("DEM trapezoid", dem_j), series("closed form", cf_j, "lines dt 2"),
                                    series("CVODE", cv_j, "points pt 6 ps 1.5")}});
    figure(ctx, res, "relaxation.png", {"C5.2 relaxation after a step u0 (start F = K_m u0, u_k = 0)", "t [s]",
                                        "F / (K_m u0) = G(t)/K_m [-]",
                                        {series("DEM trapezoid", dem_g), series("closed form", cf_g, "lines dt 2"),
                                         series("CVODE", cv_g, "points pt 6 ps 1.5")}});
    res.summary = "DEM at " + fmt(res.checks[1].error) + " (creep) and " + fmt(res.checks[4].error) +
                  " (relaxation) of their trapezoid bounds; CVODE vs closed form " + fmt(res.checks[0].error) + ", " +
                  fmt(res.checks[3].error);
    return res;
}

}  // namespace adem::verify
