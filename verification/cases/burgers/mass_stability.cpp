// # A mass on a Burger's channel: spectral radius at most 1
//
// Ball 1 (mass m) hangs on the normal channel of a Burger's bond to a held ball and moves
// along the bond. With z = (x, v, P, u_k) (stretch, half-step velocity, tension -F_n, Kelvin
// stretch) one engine step is the leapfrog of theory.md §7.1 followed by the channel update of
// theory.md §5.4 driven by du = dt v': a linear map z' = M z. theory.md §7.3 states that its
// spectral radius is at most 1 for dt up to 1.9 sqrt(m/K_m) and every tau/dt in 1e-4..1e6
// (check C7.4 of theory.md §10): the dashpots never destabilise the explicit integrator, even
// where the elastic limit is near its edge of 2 sqrt(m/K_m).
//
// The case is sharp because the map is typed here from the literal A, B, C, D of theory.md
// §5.4, not from the law's rewritten form, and the engine, run beside it, must follow M^n z0 to
// round-off: the eigenvalues are then those of the engine itself.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "engine/step.hpp"
#include "laws/burgers_bond.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// Two equal balls of 1 mm and a stiff bond (k_mn = 5e11 Pa/m, lambda = 0.5). The sweep is in
// dimensionless numbers: dt as a fraction beta of sqrt(m/K_m), and tau_m/dt, tau_k/dt, K_k/K_m.
// The quick run takes the corners of the grid, --full the whole grid over more steps; both add
// the locked limits.
constexpr double radius = 1e-3;        // both balls                   [m]
constexpr double density = 2650.0;     // of both balls                [kg/m^3]
constexpr double k_mn = 5e11;          // Maxwell fibre stiffness      [Pa/m]
constexpr double lambda = 0.5;         // radius multiplier            [-]
constexpr double n_b = 2.5;            // bond stiffness ratio         [-]
constexpr double v0 = 1e-3;            // initial velocity of ball 1   [m/s]

// The grid of runs: every beta, tau_m/dt, tau_k/dt and K_k/K_m.
struct Grid {
    std::vector<double> betas;      // dt / sqrt(m/K_m)          [-]
    std::vector<double> taus;       // tau_m/dt and tau_k/dt     [-]
    std::vector<double> k_ratios;   // K_k / K_m                 [-]
    int steps = 0;                  // engine steps per run      [-]
};
const Grid quick_grid{{0.01, 1.0, 1.9}, {1e-4, 1.0, 1e6}, {1.0}, 300};
const Grid full_grid{{0.01, 0.5, 1.0, 1.5, 1.9}, {1e-4, 1e-2, 1.0, 1e2, 1e6}, {0.1, 1.0, 10.0}, 1000};

using Vec4 = Eigen::Vector4d;

// ## The map, typed from theory.md
//
// One step of z = (x, v, P, u_k): the kick and drift of theory.md §7.1 with the tension P as
// the only force, then F_n' and u_k' by the literal coefficients of theory.md §5.4 with
// du = dt v' (the channel carries P = -F_n).
Vec4 axial_step(const Constants& c, double m, double dt, const Vec4& z)
{
    const double v = z(1) - dt * z(2) / m, du = dt * v;
    const double a = 1.0 + c.k_kelvin * dt / (2.0 * c.c_kelvin), b = 1.0 - c.k_kelvin * dt / (2.0 * c.c_kelvin);
    const double cc = 1.0 / c.k_maxwell + dt / (2.0 * c.c_maxwell) + dt / (2.0 * a * c.c_kelvin);
    const double d = dt / (2.0 * c.c_maxwell) + dt / (2.0 * a * c.c_kelvin) - 1.0 / c.k_maxwell;
    const double p = (du + (1.0 - b / a) * z(3) - d * z(2)) / cc;
    const double u_k = (b * z(3) + dt / (2.0 * c.c_kelvin) * (p + z(2))) / a;
    return {z(0) + du, v, p, u_k};
}

// What one run measures.
struct StabilityRun {
    double rho = 0.0;         // spectral radius of M
    double rho3 = 0.0;        // spectral radius of its (v, P, u_k) block
    double map_error = 0.0;   // engine vs M^n z0, energy norm, relative to the largest |z|
};

// ## One run: the map's eigenvalues, and the engine beside it
//
// M is assembled column by column from the unit vectors. The engine runs two balls with the
// bond alone, ball 1 started at v0 along the bond; where dt exceeds the engine's own estimate
// (which counts the shear spring too) the run is allowed past it, since the axial motion alone
// is what is tested. The engine's state is compared with M^n z0 in the energy norm
// (sqrt(m) v, P / sqrt(K_m), sqrt(K_k) u_k), relative to the largest norm of z.
StabilityRun mass_on_channel(double beta, double tm_dt, double tk_dt, double kk_ratio, int steps)
{
    const double area = pi * (lambda * lambda) * radius * radius;
    const double mass = density * 4.0 / 3.0 * pi * std::pow(radius, 3);
    const double km = k_mn * area, dt = beta * std::sqrt(mass / km);
    const double tm = tm_dt * dt, tk = tk_dt * dt;
    const BurgersFibre f{k_mn, tm * k_mn, kk_ratio * k_mn, tk * kk_ratio * k_mn};
    const Constants c = scaled(per_area(f), area);
    Eigen::Matrix4d a;
    for (int j = 0; j < 4; ++j) a.col(j) = axial_step(c, mass, dt, Vec4::Unit(j));
    StabilityRun out;
    out.rho = Eigen::EigenSolver<Eigen::Matrix4d>(a).eigenvalues().cwiseAbs().maxCoeff();
    out.rho3 = Eigen::EigenSolver<Eigen::Matrix3d>(a.bottomRightCorner<3, 3>()).eigenvalues().cwiseAbs().maxCoeff();

    World w = bonded_balls(radius, radius, density, f, n_b, lambda, inf, inf);
    w.balls[0].fixed = true;
    w.settings.dt_fixed = dt;
    w.settings.allow_unstable_dt = dt > estimate_critical_time_step(w).dt;
    w.balls[1].velocity = Vec3(v0, 0, 0);
    prepare(w);
    Vec4 z(0.0, v0, 0.0, 0.0);
    const Eigen::Vector3d wt(std::sqrt(mass), 1.0 / std::sqrt(c.k_maxwell), std::sqrt(c.k_kelvin));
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

}  // namespace

CaseResult burgers_mass_stability(const CaseContext& ctx)
{
    CaseResult res;
    const Grid& grid = ctx.full ? full_grid : quick_grid;
    double rho = 0.0, rho3 = 0.0, map = 0.0;
    int runs = 0;
    PlotSpec plot{"C7.4 spectral radius of a mass on a Burger's channel (engine map), over tau_m/dt and tau_k/dt",
                  "tau_m / dt [-] (x 10^(small offset) per tau_k/dt)", "1 - spectral radius of the (v, P, u_k) block [-]", {},
                  1.0, 1.0, true, true};

    // ## The grid
    //
    // Every beta, tau_m/dt, tau_k/dt and stiffness ratio; the plot keeps 1 - rho of the
    // (v, P, u_k) block (log axes), exactly 1 shown as 1e-17.
    for (double beta : grid.betas) {
        Points pts;
        for (double tm : grid.taus)
            for (std::size_t ik = 0; ik < grid.taus.size(); ++ik)
                for (double ratio : grid.k_ratios) {
                    const StabilityRun r = mass_on_channel(beta, tm, grid.taus[ik], ratio, grid.steps);
                    rho = std::max(rho, r.rho), rho3 = std::max(rho3, r.rho3), map = std::max(map, r.map_error);
                    pts.emplace_back(tm * std::pow(10.0, 0.08 * (ik - 0.5 * (grid.taus.size() - 1.0))),
                                     std::max(1.0 - r.rho3, 1e-17));
                    ++runs;
                }
        plot.series.push_back(series("dt = " + fmt(beta) + " sqrt(m/K_m)", pts, "points pt 7 ps 0.8"));
    }

    // ## The locked limits
    //
    // The elastic channel (both dashpots infinite), the standard linear solid (C_m infinite)
    // and the Maxwell element (C_k infinite), at every beta.
    for (double beta : grid.betas)
        for (auto [tm, tk] : {std::pair{inf, inf}, std::pair{inf, 1.0}, std::pair{1.0, inf}}) {
            const StabilityRun r = mass_on_channel(beta, tm, tk, 1.0, grid.steps);
            rho = std::max(rho, r.rho), rho3 = std::max(rho3, r.rho3), map = std::max(map, r.map_error);
            ++runs;
        }

    // ## Comparison
    //
    // The spectral radius at most 1 + 1e-9 (theory.md §10): the displacement has the eigenvalue
    // 1 exactly (a shift of x changes nothing else), so the bound is met with equality and the
    // 1e-9 is room for the eigen-solver's round-off; the (v, P, u_k) block likewise. The engine
    // is the map to round-off, a few eps per step grown by the eigenvector conditioning over
    // the run: 1e-11.
    res.checks.push_back(at_most_check("max spectral radius over " + std::to_string(runs) + " runs (1 + 1e-9)", 1.0 + 1e-9, rho));
    res.checks.push_back(at_most_check("max spectral radius of the (v, P, u_k) block (1 + 1e-9)", 1.0 + 1e-9, rho3));
    res.checks.push_back(at_most_check("engine vs M^n z0 over " + std::to_string(grid.steps) + " steps (energy norm, relative)", 1e-11, map));

    // ## The figure
    //
    // 1 - rho of the block against tau_m/dt on log axes, one colour per beta: every point at
    // or below rho = 1; short and long times sit near 1 (ringing dashpots, undamped springs).
    figure(ctx, res, "spectral_radius.png", plot);
    res.summary = std::to_string(runs) + " runs: max spectral radius 1 " + (rho >= 1.0 ? "+ " : "- ") + fmt(std::abs(rho - 1.0)) +
                  ", engine vs map " + fmt(map);
    return res;
}

}  // namespace adem::verify
