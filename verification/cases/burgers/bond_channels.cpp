// # Modified Burger's bond: fibre disk = four channels, elastic limit = parallel bond
//
// The modified Burger's bond gives the bond disk of theory.md §2.1 (radius R_bar, area A,
// moments I and J) four Burger's channels: normal on A, shear on A/n_b, twist on J/n_b and
// bending on I (theory.md §6.1). Two claims justify that choice (theory.md §6.2) and are
// checked here. C6.1: a disk of independent per-area Burger's fibres, each driven by the
// motion of its own point q, integrates exactly to those four channels, because every fibre
// obeys the same linear operator. C6.2: with both dashpots locked (C = inf) the bond is the
// parallel bond of theory.md §2 with K_nb = k_mn and K_sb = k_mn / n_b (checks C6.1, C6.2 of
// theory.md §10).
//
// The case is sharp because the fibre disk is an independent model of the same physics, built
// here fibre by fibre from BurgersChannel alone, and driven by a random history that mixes all
// four motions about an oblique normal; and because the elastic limit is compared with a
// different law (ParallelBond) through real two-ball kinematics, including a mixed motion whose
// normal turns.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include "geometry/contact_geometry.hpp"
#include "laws/burgers_bond.hpp"
#include "laws/parallel_bond.hpp"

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
// Unequal balls, so that R_bar = lambda min(R_a, R_b) and the sum R_a + R_b both matter; the
// mastic of theory.md §9.2 as fibres (burgers_case_support.hpp). The random increments are
// small against the radii (1e-7 m, 1e-4 rad per step), as in a real run.
constexpr double r_a = 1e-3;          // radius of ball a                  [m]
constexpr double r_b = 2e-3;          // radius of ball b                  [m]
constexpr double lambda = 0.5;        // radius multiplier                 [-]
constexpr double n_b = 2.5;           // bond stiffness ratio              [-]
constexpr double dt = 1e-3;           // time step                         [s]
constexpr unsigned seed = 61;         // of the random history             [-]
constexpr int random_steps = 300;     // steps of the random history       [-]
constexpr double du_max = 1e-7;       // largest displacement increment    [m]
constexpr double dtheta_max = 1e-4;   // largest rotation increment        [rad]
constexpr int disk_angles = 8;        // equal angles of the disk quadrature [-]
constexpr int motion_steps = 200;     // steps of each C6.2 motion         [-]

// One fibre of the disk: its point in the bond plane and its share of the area.
struct Fibre {
    Vec3 q;
    double weight;   // [m^2]
};

// ## The quadrature of the disk
//
// Three Gauss-Legendre radii times `disk_angles` equal angles. The fibre loads are affine in
// q, so the forces and moments summed over the disk are integrals of polynomials of degree at
// most 2 in q, times r for the area element: three Gauss points in r (exact to degree 5) and
// eight equal angles (exact for trigonometric degree below 8) integrate them exactly, and the
// sum over fibres equals the integral over the disk to round-off.
std::vector<Fibre> disk_fibres(double radius, const Vec3& e1, const Vec3& e2)
{
    std::vector<Fibre> disk;
    const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    for (int i = 0; i < 3; ++i) {
        const double rr = 0.5 * radius * (1.0 + gx[i]);
        for (int j = 0; j < disk_angles; ++j) {
            const double phi = 2.0 * pi * j / disk_angles;
            disk.push_back({rr * (std::cos(phi) * e1 + std::sin(phi) * e2), gw[i] * 0.5 * radius * rr * 2.0 * pi / disk_angles});
        }
    }
    return disk;
}

}  // namespace

CaseResult burgers_bond_channels(const CaseContext& ctx)
{
    CaseResult res;
    const BurgersFibre fibre = mastic_fibres(r_a + r_b);
    const BurgersBond::Params p = burgers_bond_params(fibre, n_b, lambda, r_a, r_b, inf, inf);
    const Vec3 n = Vec3(0.3, -1.0, 0.4).normalized();
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    const std::vector<Fibre> disk = disk_fibres(p.radius, e1, e2);

    // ## The quadrature's area
    //
    // The weights must add up to pi R_bar^2 to round-off, 1e-14: a first check that the disk is
    // the bond's disk.
    double area = 0.0;
    for (const Fibre& f : disk) area += f.weight;
    res.checks.push_back(relative_check("quadrature area sum w = pi R_bar^2 [m^2]", pi * p.radius * p.radius, area, 1e-14));

    // ## C6.1: the bond against the sum of its fibres
    //
    // Each step draws random increments of approach, shear, twist and bending. The bond is
    // updated once with them; each fibre is updated with the motion of its own point, normally
    // du_n + (dtheta_s x q) . n and in shear -(du_s + dtheta_n n x q) (theory.md §6.2 rule 1),
    // with the per-area constants (divided by n_b in shear). The plane does not turn, so fibres
    // and bond share one frame. Their force and moment sums must equal the four channels to
    // 1e-9 of the loads (theory.md §10); the quadrature is exact, so what remains is round-off.
    const BurgersChannel::Params fn_p = params_of(per_area(fibre));
    const BurgersChannel::Params fs_p{fibre.k_maxwell / n_b, fibre.c_maxwell / n_b, fibre.k_kelvin / n_b, fibre.c_kelvin / n_b};
    std::vector<ChannelState> f_n(disk.size());
    std::vector<BurgersChannel::State<Vec3>> f_s(disk.size());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    BurgersBond::State s;
    double worst = 0.0;
    Points bond_fn, fibre_fn, bond_ms, fibre_ms;
    for (int k = 1; k <= random_steps; ++k) {
        const double du_n = du_max * u(rng), dth_n = dtheta_max * u(rng);
        const Vec3 du_s = du_max * (u(rng) * e1 + u(rng) * e2), dth_s = dtheta_max * (u(rng) * e1 + u(rng) * e2);
        ContactGeometry g;
        g.normal = n;
        g.relative_velocity = (du_n * n + du_s) / dt;
        g.relative_spin = (dth_n * n + dth_s) / dt;
        g.mean_spin_n = 0.0;
        s = BurgersBond::update(p, s, g, dt).state;
        double fn = 0.0, mn = 0.0;
        Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
        for (std::size_t i = 0; i < disk.size(); ++i) {
            const Vec3& q = disk[i].q;
            const double w = disk[i].weight;
            f_n[i] = BurgersChannel::update(fn_p, f_n[i], du_n + dth_s.cross(q).dot(n), dt);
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
    res.checks.push_back(at_most_check("C6.1 fibre disk vs the four channels, " + std::to_string(random_steps) +
                                           " random steps (max relative)",
                                       1e-9, worst));

    // ## C6.2: the locked bond against the parallel bond
    //
    // Both dashpots infinite leave only the Maxwell springs. The parallel bond gets
    // K_nb = k_mn and K_sb = k_mn / n_b directly (going through a modulus and back could
    // differ by an ulp). Five motions of two balls, through ball_ball_geometry: stretch, shear,
    // bending, twist, and a mixed one whose normal turns. Both laws carry their state into the
    // turning plane in the same way, so they must agree to round-off, 1e-12 of the load.
    BurgersFibre locked = fibre;
    locked.c_maxwell = inf, locked.c_kelvin = inf;
    const BurgersBond::Params pb = burgers_bond_params(locked, n_b, lambda, r_a, r_b, inf, inf);
    ParallelBond::Params pp = parallel_bond_params(fibre.k_maxwell * (r_a + r_b), n_b, lambda, r_a, r_b, inf, inf);
    pp.k_n = fibre.k_maxwell;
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
        for (int k = 1; k <= motion_steps; ++k) {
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

    // ## The figures
    //
    // fibre_disk.png: the bond's F_n and |M_s|/R_bar over the random history with the fibre
    // sums on them; elastic_limit.png: |F| of both bonds in the mixed motion.
    figure(ctx, res, "fibre_disk.png",
           {"C6.1 random history: bond channels vs the sum over " + std::to_string(3 * disk_angles) + " fibres", "step",
            "F_n [N], |M_s|/R_bar [N]",
            {series("bond F_n", bond_fn), series("fibres F_n", fibre_fn, "points pt 6 ps 0.6"),
             series("bond |M_s|/R_bar", bond_ms), series("fibres |M_s|/R_bar", fibre_ms, "points pt 4 ps 0.6")}});
    figure(ctx, res, "elastic_limit.png", {"C6.2 mixed motion: |F on A| of the locked Burger's bond and of the parallel bond",
                                           "step", "|F| [N]",
                                           {series("Burger's bond, C = inf", mixed_b), series("parallel bond", mixed_p, "points pt 6 ps 0.8")}});
    res.summary = "fibre disk " + fmt(worst) + ", elastic limit " + fmt(elastic) + " (relative)";
    return res;
}

}  // namespace adem::verify
