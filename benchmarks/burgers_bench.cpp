// benchmarks/burgers_bench.cpp -- the modified Burger's bond (theory.md §6) against
// the closed form, and its cost against the parallel bond.
//
//   burgers_bench [--updates N]
//
// (a) Two balls, both with prescribed motion, pulled apart at constant rate v for
//     t1 = 2 tau_m, then pushed back at the same rate to 2 t1; the normal force of
//     BurgersBond::update (driven through ball_ball_geometry) against
//     v Phi(t) and v [Phi(t) - 2 Phi(t - t1)] (theory.md §5.2, C5.3; adem::oracle).
//     dt = tau_m/25 .. tau_m/800, halving; error = max |F - F_exact| / max |F_exact|;
//     order = log2 of successive error ratios (trapezoidal rule: 2, theory.md §5.4).
// (b) N updates of each law on the same random pair geometries, ns per update, ratio.
#include "geometry/contact_geometry.hpp"
#include "laws/burgers_bond.hpp"
#include "laws/parallel_bond.hpp"
#include "oracles/burgers_closed_form.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

using namespace adem;

namespace {

// Mastic-like fibre constants (Pa, Pa s) on two 1 mm balls; tau_m = 1 s, tau_k = 0.5 s.
constexpr double radius = 1.0e-3;
constexpr double e_maxwell = 1.0e8, eta_maxwell = 1.0e8, e_kelvin = 5.0e7, eta_kelvin = 2.5e7;

BurgersBond::Params bond_params()
{
    const double l = 2.0 * radius;                    // k = E/(R_a + R_b), theory.md §6.2 rule 4
    const BurgersFibre f{e_maxwell / l, eta_maxwell / l, e_kelvin / l, eta_kelvin / l};
    return burgers_bond_params(f, 2.0, 1.0, radius, radius, 1.0e30, 1.0e30);
}

struct ErrorRow {
    double dt = 0.0, error = 0.0;
};

// Largest relative error of the normal force over a load/unload cycle at step dt.
ErrorRow ramp_error(const BurgersBond::Params& p, double dt, double t1, double speed)
{
    const oracle::BurgersConstants c{p.normal.k_maxwell, p.normal.c_maxwell, p.normal.k_kelvin, p.normal.c_kelvin};
    const long n1 = std::lround(t1 / dt), n = 2 * n1;
    BodyMotion a, b;
    a.centre = Vec3::Zero();
    b.centre = Vec3(2.0 * radius, 0.0, 0.0);
    BurgersBond::State s;
    double worst = 0.0, peak = 0.0;
    for (long i = 1; i <= n; ++i) {
        // Ball b moves along +x (stretch) in the first half, back in the second; the
        // velocity is that of the step midpoint, the centre is x^n (leapfrog, theory.md §7).
        const double v = i <= n1 ? speed : -speed;
        a.velocity = Vec3(-0.5 * v, 0, 0);
        b.velocity = Vec3(0.5 * v, 0, 0);
        const ContactGeometry g = ball_ball_geometry(a, radius, b, radius);
        s = BurgersBond::update(p, s, g, dt).state;
        a.centre += a.velocity * dt;
        b.centre += b.velocity * dt;
        const double t = i * dt;
        // Approach rate is -speed: the channel's input rate (compression positive).
        const double exact = i <= n1 ? oracle::ramp_force(c, -speed, t) : oracle::ramp_unload_force(c, -speed, t1, t);
        worst = std::max(worst, std::abs(s.normal.force - exact));
        peak = std::max(peak, std::abs(exact));
    }
    return {dt, worst / peak};
}

// Random bonded-pair geometries: normals near x, small relative motion of every kind.
std::vector<ContactGeometry> random_geometries(std::size_t count)
{
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<ContactGeometry> out(count);
    for (ContactGeometry& g : out) {
        BodyMotion a, b;
        b.centre = Vec3(2.0 * radius * (1.0 + 1.0e-3 * u(rng)), 1.0e-4 * u(rng), 1.0e-4 * u(rng));
        a.velocity = 1.0e-3 * Vec3(u(rng), u(rng), u(rng));
        b.velocity = 1.0e-3 * Vec3(u(rng), u(rng), u(rng));
        a.spin = Vec3(u(rng), u(rng), u(rng));
        b.spin = Vec3(u(rng), u(rng), u(rng));
        g = ball_ball_geometry(a, radius, b, radius);
    }
    return out;
}

template <class Law>
double ns_per_update(const typename Law::Params& p, const std::vector<ContactGeometry>& geo, long updates, double dt,
                     double& sink)
{
    std::vector<typename Law::State> states(geo.size());
    const long rounds = std::max(1L, updates / static_cast<long>(geo.size()));
    const auto start = std::chrono::steady_clock::now();
    for (long r = 0; r < rounds; ++r)
        for (std::size_t i = 0; i < geo.size(); ++i) {
            const auto res = Law::update(p, states[i], geo[i], dt);
            states[i] = res.state;
            sink += res.force_on_a.x() + res.couple_on_a.y();
        }
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    return ns / (static_cast<double>(rounds) * static_cast<double>(geo.size()));
}

}  // namespace

int main(int argc, char** argv)
{
    long updates = 20'000'000;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--updates") == 0 && i + 1 < argc) updates = std::atol(argv[++i]);

    const BurgersBond::Params p = bond_params();
    const double tau_m = p.normal.c_maxwell / p.normal.k_maxwell;
    const double t1 = 2.0 * tau_m, speed = 1.0e-6;   // 2 um over t1: linear, no breakage

    std::printf("(a) Burger's bond, normal channel, stretch at %.1e m/s for t1 = 2 tau_m, then back to 2 t1\n", speed);
    std::printf("    tau_m = %.3g s, tau_k = %.3g s, K_k/K_m = %.3g; error = max|F - F_exact| / max|F_exact|\n",
                tau_m, p.normal.c_kelvin / p.normal.k_kelvin, p.normal.k_kelvin / p.normal.k_maxwell);
    std::printf("    %-12s %-12s %-12s %s\n", "tau_m/dt", "dt [s]", "error", "order");
    bool ok = true;
    double previous = 0.0;
    for (int m = 25; m <= 800; m *= 2) {
        const ErrorRow row = ramp_error(p, tau_m / m, t1, speed);
        if (previous > 0.0) {
            const double order = std::log2(previous / row.error);
            std::printf("    %-12d %-12.4e %-12.4e %.3f\n", m, row.dt, row.error, order);
            ok = ok && order > 1.8 && order < 2.2;    // theory.md §5.4: second order
        } else {
            std::printf("    %-12d %-12.4e %-12.4e %s\n", m, row.dt, row.error, "-");
        }
        previous = row.error;
    }

    const ParallelBond::Params pb = parallel_bond_params(e_maxwell, 2.0, 1.0, radius, radius, 1.0e30, 1.0e30);
    const std::vector<ContactGeometry> geo = random_geometries(4096);
    double sink = 0.0;
    const double dt = 1.0e-7;
    ns_per_update<ParallelBond>(pb, geo, updates / 10, dt, sink);   // warm-up
    ns_per_update<BurgersBond>(p, geo, updates / 10, dt, sink);
    const double ns_pb = ns_per_update<ParallelBond>(pb, geo, updates, dt, sink);
    const double ns_bb = ns_per_update<BurgersBond>(p, geo, updates, dt, sink);
    std::printf("\n(b) cost per contact-step, %ld updates on %zu random pair geometries (one thread)\n", updates,
                geo.size());
    std::printf("    %-16s %s\n", "law", "ns/update");
    std::printf("    %-16s %.1f\n", "ParallelBond", ns_pb);
    std::printf("    %-16s %.1f\n", "BurgersBond", ns_bb);
    std::printf("    ratio Burgers/parallel = %.2f   (checksum %.3e)\n", ns_bb / ns_pb, sink);
    std::printf("\n%s\n", ok ? "order check: ok (1.8 < order < 2.2)" : "order check: FAILED");
    return ok ? 0 : 1;
}
