// # Bonded-ball cantilever by dynamic relaxation
//
// A chain of N touching bonded balls, clamped at the first and loaded by P at the last, is a
// discrete beam (theory.md §4.1-4.2): every bond carries the shear P and the moment M_j =
// P R (2N - 2j - 1), so it turns by M_j / (K_nb I) and shears by P / (K_sb A). Summed along
// the chain, with m = N - 1 bonds,
//     delta_tip = P R^2 m (4 m^2 - 1) / (3 K_nb I) + m P / (K_sb A),
//     theta_tip = P R m^2 / (K_nb I),
// and the root bond carries M_1 = P R (2N - 3) (theory.md §4.3). Local damping cannot move
// a static equilibrium (theory.md §7.4), so a damped run must settle on exactly this answer
// (check C4.8 of theory.md §10).
//
// The case is sharp because it is the whole 3-D incremental engine (bond law, lever arms,
// rotations, damping) against the exact answer of the discrete chain, ball by ball, not
// only at the tip.
#include "cases/elastic/elastic_cases.hpp"
#include "cases/elastic/elastic_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace adem::verify {

CaseResult elastic_cantilever(const CaseContext& ctx)
{
    CaseResult r;

    // ## The DEM run
    //
    // verification/scenes/cantilever.toml, run as `asphalt-dem run` runs it, keeping a
    // history row after every step; its World holds the relaxed chain.
    const SceneRun run = run_shipped(ctx, "cantilever", /*every_step=*/true);
    const World& w = run.scene.world;
    const int n_balls = static_cast<int>(w.balls.size());
    const int m = n_balls - 1;

    // ## The reference: the discrete chain from the scene's own constants
    //
    // The radius of the chain's balls, the tip load P (the applied force on the last ball)
    // and the bond springs from the [bonds] table (theory.md §2.1). The recursion of §4.1
    // gives every ball's deflection; the tip formula of §4.2 must agree with it to
    // round-off (1e-12: a sum of nine terms).
    const World& read = run.read.world;
    const double radius = read.balls[0].radius, p = read.balls[m].applied_force.y();
    const BondSprings bond = bond_springs(*run.read.bonds, read.balls[0], read.balls[1]);
    const double k_nb = bond.k_nb, k_sb = bond.k_sb, area = bond.area, inertia = bond.inertia;
    std::vector<double> y(n_balls, 0.0), th(n_balls, 0.0);
    for (int j = 1; j <= m; ++j) {
        const double moment = p * radius * (2 * n_balls - 2 * j - 1);
        th[j] = th[j - 1] + moment / (k_nb * inertia);
        y[j] = y[j - 1] + p / (k_sb * area) + radius * (th[j - 1] + th[j]);
    }
    const double mm = m;
    const double tip = p * radius * radius * mm * (4 * mm * mm - 1) / (3 * k_nb * inertia) + mm * p / (k_sb * area);
    r.checks.push_back(relative_check("chain recursion vs the tip formula of §4.2 [m]", tip, y[m], 1e-12));

    // ## Comparison
    //
    // Tip deflection, tip rotation and root moment to relative 1e-3 (C4.8): the run stops
    // after a finite relaxation, and 1e-3 is what 30000 damped steps reliably reach (the
    // observed error is ~3e-7). Every ball's deflection to 1e-3 of the tip value.
    r.checks.push_back(relative_check("tip deflection [m]", tip, w.balls[m].position.y(), 1e-3));
    r.checks.push_back(relative_check("tip rotation [rad]", p * radius * mm * mm / (k_nb * inertia),
                                      run["ball." + std::to_string(m) + ".rotation_z"].back(), 1e-3));
    const double root = p * radius * (2 * n_balls - 3);   // §4.3
    r.checks.push_back(relative_check("root bond moment M_1 [N m]", root, run["bond.0-1.moment_s_z"].back(), 1e-3));
    double worst = 0;
    Points dem, disc, beam;
    for (int i = 0; i < n_balls; ++i) {
        const double x = w.balls[i].position.x() - w.balls[0].position.x();
        if (i > 0) worst = std::max(worst, std::abs(w.balls[i].position.y() - y[i]) / tip);
        dem.emplace_back(x, w.balls[i].position.y());
        disc.emplace_back(2 * radius * i, y[i]);
    }
    r.checks.push_back(within("deflection of every ball vs the discrete chain, / tip", 0.0, worst, worst,
                              "relative to the tip deflection, largest", 1e-3));

    // ## The figures
    //
    // Beside the chain, the equivalent Timoshenko beam of theory.md §4.2, E_eff = 2 R K_nb
    // and (kappa G A)_eff = 2 R K_sb A: the continuous limit the discrete chain approaches.
    const double l = 2 * radius * m, e_eff = 2 * radius * k_nb, kga = 2 * radius * k_sb * area;
    for (int k = 0; k <= 100; ++k) {
        const double x = l * k / 100.0;
        beam.emplace_back(x, p * x * x * (3 * l - x) / (6 * e_eff * inertia) + p * x / kga);
    }
    figure(ctx, r, "deflection.png",
           {"Cantilever of " + std::to_string(n_balls) + " bonded balls, tip load " + fmt(p * 1e3) + " mN", "x [mm]",
            "deflection y [um]",
            {series("engine, after dynamic relaxation", dem, "points pt 7 ps 1.2"),
             series("discrete chain, theory.md §4.1-4.2", disc, "linespoints pt 6"),
             series("Timoshenko beam, E_eff I and (kappa G A)_eff", beam, "lines dt 2")},
            1e3, 1e6});
    Points hist;
    const auto& t = run["time"];
    const auto& tip_y = run["ball." + std::to_string(m) + ".position_y"];
    for (std::size_t k = 0; k < t.size(); k += 100) hist.emplace_back(t[k], tip_y[k] / tip);
    figure(ctx, r, "relaxation.png",
           {"Dynamic relaxation of the tip (local damping " + fmt(w.settings.local_damping) + ")", "time [ms]",
            "tip deflection / static answer", {series("engine", hist)}, 1e3, 1.0});
    r.summary = "verification/scenes/cantilever.toml: " + std::to_string(run.scene.steps) + " steps with local damping " +
                fmt(w.settings.local_damping) + ".";
    return r;
}

}  // namespace adem::verify
