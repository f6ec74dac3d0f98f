// # Network creep: one channel shape gives the micro creep shape; a mixed network does not
//
// Every channel of a Burger's bond obeys the same operator up to a scale: with per-area
// constants and one ratio n_b, tau_m, tau_k and K_k/K_m are the same in all four channels and
// in every bond (theory.md §6.2). By the correspondence principle a network in which every
// deformable interaction carries that one normalised operator behaves as its elastic network
// (the springs K_m) with the operator applied to the response (theory.md §9.3): under any load
// history S(t) on the boundary the displacement is
//
//     u(t) = u_el int_0^t J_n(t - s) dS(s),   J_n(t) = K_m J(t) = 1 + t/tau_m + (K_m/K_k)(1 - exp(-t/tau_k)),
//
// the creep shape of one bond (J of theory.md §5.2) with ONE unknown scale u_el, however
// disordered the network. Once some interactions are elastic the argument fails. This case
// checks both (check C9.2 of theory.md §9.3 and §10) on a bonded block built here:
//
// - Burger's bonds only: the mean top displacement follows s g(t), g = J_n * dS, with one
//   least-squares scale s, to 1e-4 of its maximum, and the error converges at order 2;
// - half the bonds elastic (parallel bonds with the same instantaneous springs): the shape is
//   off by O(1).
//
// Why it is sharp: the reference has no free parameter but the scale, so wrong relaxation
// times, a channel fed the wrong increment or a bond carrying the wrong share show up as a
// shape error. The DEM is dynamic and the theory quasi-static: inertia (T_n/tau)^2 and the
// time steps (dt/tau)^2 are what is left, and both are refined together, which is what the
// order checks.
//
// The --full case (network_creep_full.cpp) runs the same program on a taller block with finer
// steps.
#include "cases/continuum/continuum_cases.hpp"

#include "cases/case_support.hpp"
#include "oracles/burgers_closed_form.hpp"

#include "engine/step.hpp"
#include "specimen/bonding.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace adem::verify {

namespace {

// ## The block, its bonds and its load
//
// Equal balls on FCC sites (cells of side a = 2 sqrt 2 R, whole top and bottom faces), 2 x 2
// cells across and 3 tall in the quick case. The balls' grain material only sets their mass
// before it is scaled below: there are no contacts, the bonds alone carry load.
constexpr NetworkCreepSize quick{.cells_z = 3, .steps_per_tau_k = 2000.0, .hold_in_tau_m = 1.0};
constexpr int cells_xy = 2;            // FCC cells across [-]
constexpr double ball_radius = 1e-3;   // R [m]
const Material grain{"grain", 2650.0, 1e9, 2.5, 0.5};   // density [kg/m^3], E_c [Pa], n [-], f [-]

// A random 25 % of the nearest-neighbour bonds is dropped, keeping at least four per ball (a
// bond holds all six relative degrees of freedom, so the block stays rigid), so that the
// relaxation is not affine: the correspondence must hold for a disordered network, not only
// for one where every ball follows the mean strain. The draws are seeded: the case is
// deterministic.
constexpr std::size_t drop_one_in = 4;    // one bond in four dropped [-]
constexpr int min_bonds_per_ball = 4;     // [-]
constexpr std::uint64_t dilution_seed = 12345, mixing_seed = 777;

// The mastic of paper/scenes/dense_graded.toml ([bonds]: E1 = 2 GPa, E2 = 1 GPa, and the
// viscosities time-scaled by 1e-2 so that tau_m = 20 ms and tau_k = 5 ms), with its n_b = 2.5 and
// lambda = 0.5. The bonds are unbreakable (strengths 1e12 Pa): the case is about linear creep.
constexpr double mastic_e1 = 2.0e9;     // Maxwell modulus E1 [Pa]
constexpr double mastic_e2 = 1.0e9;     // Kelvin modulus E2 [Pa]
constexpr double net_tau_m = 2e-2;      // eta1 / E1 [s]
constexpr double net_tau_k = 5e-3;      // eta2 / E2 [s]
constexpr double bond_ratio = 2.5;      // n_b [-]
constexpr double bond_lambda = 0.5;     // radius multiplier [-]
constexpr double mastic_time_scale = 1e-2;   // the scene's scene.time_scale: the times above stand for 100 x longer [-]
constexpr double unbreakable = 1e12;    // bond strengths [Pa]

// The mixed network: a random half of the bonds elastic (the coarse level suffices, its
// deviation is of order one).
constexpr double mixed_elastic_fraction = 0.5;   // [-]

// The load: a total force F0 on the top layer, ramped smoothly over t_r = tau_k (zero rate at
// both ends, so that the ramp excites little ringing), then held to the end. F0 gives a
// stress of 1e-6 of the bonds' modulus, a strain of the same order: linear, so geometric
// nonlinearity stays at the 1e-6 level.
constexpr double load_strain = 1e-6;        // F0 / (A x 1 GPa) [-]
constexpr double load_modulus = 1e9;        // the bonds' modulus order [Pa]
constexpr std::size_t records = 400;        // about this many records per run [-]

struct NetworkRun {
    std::vector<double> t, u, shape;   // time, mean top displacement (down +), reference shape
    double dt = 0.0, error = 0.0, scale = 0.0, growth = 0.0, growth_ref = 0.0;
    std::size_t balls = 0, bonds = 0;
};

NetworkRun run_network(double steps_per_tau_k, double elastic_fraction, int cells_z, double hold_end)
{
    // ## Building the block
    const double radius = ball_radius, a = 2.0 * std::sqrt(2.0) * radius, h = a / 2.0;
    World w;
    w.materials.push_back(grain);
    w.ball_ball_law = BallBallLaw::none;   // bonds alone carry load
    w.ball_wall_law = false;
    const int nx = 2 * cells_xy, nz = 2 * cells_z;
    std::vector<Eigen::Vector3i> site;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= nx; ++j)
            for (int i = 0; i <= nx; ++i)
                if ((i + j + k) % 2 == 0) {
                    site.emplace_back(i, j, k);
                    w.balls.push_back(make_ball(Vec3(i, j, k) * h, radius, grain.density, 0));
                }
    std::vector<std::pair<BallId, BallId>> pairs;
    for (std::size_t p = 0; p < site.size(); ++p)
        for (std::size_t q = p + 1; q < site.size(); ++q) {
            const Eigen::Vector3i d = (site[q] - site[p]).cwiseAbs();
            if (d.sum() == 2 && d.maxCoeff() == 1) pairs.emplace_back(BallId(p), BallId(q));
        }
    std::mt19937_64 rng(dilution_seed);
    std::shuffle(pairs.begin(), pairs.end(), rng);
    std::vector<int> degree(w.balls.size(), 0);
    for (auto [p, q] : pairs) ++degree[p], ++degree[q];
    std::vector<std::pair<BallId, BallId>> kept;
    std::size_t to_drop = pairs.size() / drop_one_in;
    for (auto [p, q] : pairs) {
        if (to_drop > 0 && degree[p] > min_bonds_per_ball && degree[q] > min_bonds_per_ball) {
            --degree[p], --degree[q], --to_drop;
            continue;
        }
        kept.push_back({p, q});
    }
    BondSpec burgers;
    burgers.law = BondSpec::Law::burgers_bond;
    burgers.burgers = MasticBurgers{mastic_e1, mastic_e1 * net_tau_m, mastic_e2, mastic_e2 * net_tau_k};   // E1, eta1, E2, eta2
    burgers.stiffness_ratio = bond_ratio;
    burgers.radius_multiplier = bond_lambda;
    burgers.tensile = {StrengthDistribution::Kind::constant, unbreakable};
    burgers.shear = {StrengthDistribution::Kind::constant, unbreakable};
    BondSpec elastic = burgers;
    elastic.law = BondSpec::Law::parallel_bond;
    elastic.modulus = mastic_e1;   // the same instantaneous springs K_m
    std::vector<std::pair<BallId, BallId>> visco, elas;
    std::mt19937_64 pick(mixing_seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (const auto& pq : kept) (u01(pick) < elastic_fraction ? elas : visco).push_back(pq);
    bond_pairs(w, burgers, visco);
    if (!elas.empty()) bond_pairs(w, elastic, elas);
    std::vector<BallId> top;
    for (std::size_t p = 0; p < site.size(); ++p) {
        if (site[p].z() == 0) w.balls[p].fixed = true;
        if (site[p].z() == nz) top.push_back(BallId(p));
    }

    // ## Refining inertia and time step together
    //
    // The masses are scaled so that dt = 0.8 x the estimated stable limit = tau_k /
    // steps_per_tau_k; since dt ~ sqrt(m), the natural period T_n scales with dt, and halving
    // dt halves T_n/tau as well. Both errors are O(h^2), so the total is, and its order can
    // be measured over one halving. The fixed step sits just inside the estimate.
    World probe = w;
    probe.settings.dt_safety = 0.8;
    prepare(probe);
    const double dt0 = probe.settings.dt;
    const double target = net_tau_k / steps_per_tau_k;
    const double mass_factor = (target / dt0) * (target / dt0);
    for (Ball& b : w.balls) {
        b.mass *= mass_factor;
        b.inertia *= mass_factor;
    }
    w.settings.dt_fixed = target * 0.999999;
    w.settings.local_damping = 0.0;

    // ## The DEM run: the smooth ramp S(t) = t/t_r - sin(2 pi t/t_r)/(2 pi), then the hold
    const double area = (nx * h + 2 * radius) * (nx * h + 2 * radius);
    const double f_total = load_strain * load_modulus * area;   // [N]
    const double t_r = net_tau_k, t_end = hold_end;
    auto ramp = [t_r](double t) {
        if (t >= t_r) return 1.0;
        return t / t_r - std::sin(2.0 * std::numbers::pi * t / t_r) / (2.0 * std::numbers::pi);
    };
    std::vector<double> z0;
    for (BallId b : top) z0.push_back(w.balls[b].position.z());
    prepare(w);
    NetworkRun out;
    out.dt = w.settings.dt;
    out.balls = w.balls.size();
    out.bonds = w.bond_count();
    const auto n_steps = static_cast<std::size_t>(std::llround(t_end / w.settings.dt));
    const std::size_t every = std::max<std::size_t>(1, n_steps / records);
    for (std::size_t k = 0; k < n_steps; ++k) {
        const double f = f_total * ramp(w.time) / static_cast<double>(top.size());
        for (BallId b : top) w.balls[b].applied_force = Vec3(0.0, 0.0, -f);
        refresh_body_loads(w);
        advance(w);
        if ((k + 1) % every == 0) {
            double u = 0.0;
            for (std::size_t i = 0; i < top.size(); ++i) u += z0[i] - w.balls[top[i]].position.z();
            out.t.push_back(w.time);
            out.u.push_back(u / static_cast<double>(top.size()));
        }
    }

    // ## The reference shape g(t) = int_0^min(t, t_r) J_n(t - s) S'(s) ds
    //
    // J_n = K_m J(t) of one bond's normal channel (the oracle's creep compliance), integrated by
    // GSL's adaptive Gauss-Kronrod rule (QAG, 61 points) to 1e-13 relative: far below the 1e-4
    // asserted, so the reference's own error does not enter.
    const BurgersChannel::Params& ch = w.burgers_bonds.empty() ? BurgersChannel::Params{} : w.burgers_bonds.front().params.normal;
    const oracle::BurgersConstants c{ch.k_maxwell, ch.c_maxwell, ch.k_kelvin, ch.c_kelvin};
    gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
    struct Integrand {
        const oracle::BurgersConstants* c;
        double t, t_r;
    } in{&c, 0.0, t_r};
    gsl_function fn{[](double s, void* p) {
                        auto* q = static_cast<Integrand*>(p);
                        const double rate = (1.0 - std::cos(2.0 * std::numbers::pi * s / q->t_r)) / q->t_r;
                        return q->c->k_maxwell * oracle::creep_compliance(*q->c, q->t - s) * rate;
                    },
                    &in};
    for (double t : out.t) {
        in.t = t;
        double val = 0.0, abserr = 0.0;
        gsl_integration_qag(&fn, 0.0, std::min(t, t_r), 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &val, &abserr);
        out.shape.push_back(val);
    }
    gsl_integration_workspace_free(ws);

    // ## One scale by least squares; the error is max |u - s g| / max u
    double sug = 0.0, sgg = 0.0, umax = 0.0;
    for (std::size_t i = 0; i < out.t.size(); ++i) {
        sug += out.u[i] * out.shape[i];
        sgg += out.shape[i] * out.shape[i];
        umax = std::max(umax, std::abs(out.u[i]));
    }
    out.scale = sug / sgg;
    for (std::size_t i = 0; i < out.t.size(); ++i) out.error = std::max(out.error, std::abs(out.u[i] - out.scale * out.shape[i]) / umax);
    // The creep growth from the end of the ramp to the end, and the reference's.
    const auto at_ramp = std::find_if(out.t.begin(), out.t.end(), [t_r](double t) { return t >= t_r; }) - out.t.begin();
    out.growth = out.u.back() / out.u[at_ramp];
    out.growth_ref = out.shape.back() / out.shape[at_ramp];
    return out;
}

}  // namespace

CaseResult continuum_network_creep(const CaseContext& ctx) { return network_creep_at(ctx, quick); }

CaseResult network_creep_at(const CaseContext& ctx, const NetworkCreepSize& size)
{
    CaseResult r;
    // ## Three runs: Burger's bonds at dt and dt/2, and the mixed network at dt
    const int cz = size.cells_z;
    const double base = size.steps_per_tau_k;
    const double t_end = size.hold_in_tau_m * net_tau_m;
    const NetworkRun coarse = run_network(base, 0.0, cz, t_end);
    const NetworkRun fine = run_network(2.0 * base, 0.0, cz, t_end);
    const NetworkRun mixed = run_network(base, mixed_elastic_fraction, cz, t_end);
    const double order = std::log2(coarse.error / fine.error);

    // ## Comparison
    //
    // With one channel shape the bulk creep shape is the micro J_n with one scale; what remains
    // is inertia and the trapezoidal and central-difference steps, both O(h^2). Tolerance 1e-4
    // at the fine level, the value of C9.2 (theory.md §9.3, §10).
    r.checks.push_back(within("Burger's bonds only: max |u - s J_n * dS| / max u, fine level [-]", 0.0, fine.error, fine.error,
                              "relative to max", 1e-4));
    // Order 2 (C9.2), measured over one halving; 1.7 allows for the constant floor of geometric
    // nonlinearity (of the order of the strain, 1e-6) and for the phase of the ringing.
    r.checks.push_back(at_least_check("convergence order of that error under dt, T_n -> /2 [-]", 1.7, order));
    // The mixed network is not a Burger's material: its one-scale error must be far above the
    // 1e-4 the uniform network meets (1e-2, a hundred times), or the check could not tell the
    // two apart. Its creep growth after the ramp against the micro shape's is reported only:
    // the number depends on the lattice, the share of elastic bonds and the load history
    // (theory.md §9.3, note).
    const double dev_growth = std::abs((mixed.growth - 1.0) / (mixed.growth_ref - 1.0) - 1.0);
    r.checks.push_back(at_least_check("mixed network: one-scale shape error (must be >> 1e-4) [-]", 1e-2, mixed.error));
    r.checks.push_back(within("mixed network: creep growth after the ramp vs the micro shape's, relative deviation [-]", 0.0,
                              dev_growth, dev_growth, "reported (not bounded)", 1e300));
    r.summary = format("%zu balls, %zu bonds; error %.2e (dt %.2e s) -> %.2e (dt %.2e s), order %.2f; mixed: shape error %.3f, "
                       "growth %.3f vs %.3f (deviation %.1f %%)",
                       fine.balls, fine.bonds, coarse.error, coarse.dt, fine.error, fine.dt, order, mixed.error, mixed.growth,
                       mixed.growth_ref, 100.0 * dev_growth);

    // ## The figure: the micro shape, and both networks divided by their fitted scales
    PlotSpec p{"C9.2 network creep: FCC block, 75 % bonded, smooth ramp to a constant load", "time [ms]", "top displacement / scale [-]",
               {}, 1e3, 1.0};
    std::vector<double> uf, um;
    for (std::size_t i = 0; i < fine.t.size(); ++i) uf.push_back(fine.u[i] / fine.scale);
    for (std::size_t i = 0; i < mixed.t.size(); ++i) um.push_back(mixed.u[i] / mixed.scale);
    p.note = time_scaling_note(mastic_time_scale);
    p.series.push_back(series("micro shape K_m J * dS (one bond's normal channel)", zip(fine.t, fine.shape), "lines"));
    p.series.push_back(series("DEM, Burger's bonds only (/ fitted scale)", zip(fine.t, uf), "lines dt 2"));
    p.series.push_back(series("DEM, half the bonds elastic (/ fitted scale)", zip(mixed.t, um), "lines"));
    figure(ctx, r, "network_creep.png", p);
    return r;
}

}  // namespace adem::verify
