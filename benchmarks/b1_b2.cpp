// benchmarks/b1_b2.cpp -- scenes B1 and B2 of shared/benchmarks.md, timed, with a
// physics self-check each and a bitwise comparison across thread counts.
//
//   b1_b2 [--threads 1,2] [--quick] [--only B1|B2] [--trace] [--no-check] [--project]
//
// Prints one figure line per scene and thread count; exits non-zero when a check
// fails. --quick runs smaller blocks for fewer steps (CTest smoke run); --project runs B2
// with the projected shear carry (theory.md §0.4), as LAMMPS does.
#include "bonded_block.hpp"
#include "specimen/lattice.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace adem;

namespace {

using Clock = std::chrono::steady_clock;

// FNV-1a over the bytes of every double of the state: equal hashes <=> same bits.
struct Hash {
    std::uint64_t h = 1469598103934665603ull;
    void add(double x)
    {
        unsigned char bytes[sizeof x];
        std::memcpy(bytes, &x, sizeof x);
        for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    }
    void add(const Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
};

std::uint64_t state_hash(const World& w)
{
    Hash h;
    for (const Ball& b : w.balls) {
        h.add(b.position), h.add(b.velocity), h.add(b.spin);
        h.add(b.orientation.coeffs().x()), h.add(b.orientation.coeffs().w());
    }
    for (const auto& c : w.contacts) h.add(c.state.shear_force);
    for (const auto& c : w.wall_contacts) h.add(c.state.shear_force);
    for (const auto& b : w.bonds) h.add(b.state.force_n), h.add(b.state.force_s), h.add(b.state.moment_s);
    for (std::size_t i = 0; i < w.force.size(); ++i) h.add(w.force[i]), h.add(w.moment[i]);
    return h.h;
}

struct Outcome {
    bool ok = true;
    std::uint64_t hash = 0;
};

// ---------------------------------------------------------------------------
// B1: bonded HCP block, bottom layer fixed, top layer driven down at 0.01 m/s.

constexpr double b1_speed = bench::block_speed;   // top layer, downwards [m/s]

// Linear least-squares fit y = c + k x; returns k and the largest |residual|.
struct LineFit {
    double slope = 0.0, worst = 0.0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
    LineFit f;
    f.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double c = (sy - f.slope * sx) / n;
    for (std::size_t i = 0; i < x.size(); ++i) f.worst = std::max(f.worst, std::abs(y[i] - c - f.slope * x[i]));
    return f;
}

// Affine (Voigt) stiffness of the block between its fixed layers, theory.md §8.2: the
// uniform strain u/H along z costs sum_c l^2 (K_n n_z^4 + K_s n_z^2 (1 - n_z^2)) u^2 / (2 H^2)
// (bond and contact springs in parallel; contacts count where the strain closes them),
// and the relaxed block is never stiffer than that.
double affine_stiffness(const World& w, double height)
{
    double k = 0.0;
    for (std::size_t c = 0; c < w.bonds.size(); ++c) {
        const auto& bond = w.bonds[c];
        const Vec3 l = w.balls[bond.b].position - w.balls[bond.a].position;
        const double nz2 = l.z() * l.z() / l.squaredNorm();
        const PairStiffness kb = ParallelBond::stiffness(bond.params);
        const PairStiffness kc = nz2 > 0.0 ? LinearContact::stiffness(linear_contact_params(
                                                 w.springs_of(bond.a), w.springs_of(bond.b)))
                                           : PairStiffness{};
        k += l.squaredNorm() * ((kb.normal + kc.normal) * nz2 * nz2 + (kb.shear + kc.shear) * nz2 * (1.0 - nz2));
    }
    return k / (height * height);
}

// The timed run is `steps` long; a reference run (check_steps > steps) goes on, untimed,
// until the block responds quasi-statically and checks that the reaction on the fixed
// layer grows linearly with the top layer's displacement.
Outcome run_b1(int cube_in_radii, int steps, int check_steps, int threads, bool trace)
{
    bench::BondedBlock s = bench::make_bonded_block(cube_in_radii, threads);
    World& w = s.w;
    std::vector<double> u, f;   // top displacement [m], reaction on the fixed layer [N]
    Clock::duration spent{};
    Outcome o;
    for (int n = 0; n < std::max(steps, check_steps); ++n) {
        const auto t0 = Clock::now();
        advance(w);
        if (n < steps) spent += Clock::now() - t0;
        if (n + 1 == steps) o.hash = state_hash(w);
        double reaction = 0.0;   // push of the block on the bottom layer, along +z
        for (BallId i : s.bottom) reaction -= w.force[i].z();
        u.push_back(b1_speed * w.time);
        f.push_back(reaction);
        if (trace) std::printf("trace %d %.6e %.6e\n", n, u.back(), f.back());
    }
    const double wall = std::chrono::duration<double>(spent).count();
    std::printf("B1 spheres=%zu bonds=%zu steps=%d threads=%d wall_s=%.3f particle_steps_per_s=%.3g "
                "bond_steps_per_s=%.3g\n",
                w.balls.size(), w.bonds.size(), steps, threads, wall, w.balls.size() * steps / wall,
                w.bonds.size() * steps / wall);
    if (check_steps <= steps) return o;

    // The front reaches the fixed layer after a transit time T (first visible reaction).
    // An undamped elastic bar driven at v deviates from its quasi-static line K u by at
    // most +-Z v = +-K v T (the wave staircase); local damping only shrinks that. So fit
    // the second half of the run and require |residual| <= K v T.
    const auto first = static_cast<std::size_t>(check_steps / 2);
    const std::vector<double> u_late(u.begin() + first, u.end()), f_late(f.begin() + first, f.end());
    const LineFit line = fit_line(u_late, f_late);
    std::size_t arrival = 0;
    while (arrival < f.size() && f[arrival] < 1.0e-3 * f.back()) ++arrival;
    const double transit = (arrival + 1) * w.settings.dt;
    const double bound = line.slope * b1_speed * transit;
    double z_min = 1e300, z_max = -1e300;
    for (const Ball& b : w.balls) z_min = std::min(z_min, b.position.z()), z_max = std::max(z_max, b.position.z());
    const double k_affine = affine_stiffness(w, z_max - z_min + u.back());
    std::printf("B1 check: steps %zu-%d: reaction vs displacement slope %.4g N/m, linearity error "
                "max|res|/F_end = %.3e (bound K v T / F_end = %.3e, T = %zu steps); K / K_affine = %.3f\n",
                first, check_steps, line.slope, line.worst / f.back(), bound / f.back(), arrival + 1,
                line.slope / k_affine);
    o.ok = line.slope > 0.0 && line.worst <= bound;
    return o;
}

// ---------------------------------------------------------------------------
// B2: frictional FCC block, slightly overlapping, in a box of six fixed walls.

constexpr double b2_lattice = 2.0e-3;     // [m]
constexpr double b2_diameter = 1.4156e-3; // [m]
constexpr double b2_density = 2650.0;     // [kg/m^3]
constexpr double b2_kn = 1.0e6;           // contact normal stiffness [N/m]

World make_b2(int cells, int threads, bool projected)
{
    World w;
    const double r = 0.5 * b2_diameter;
    // The pair stiffness is the series of per-body springs (seed Eq. 1): every ball gets
    // k_n = 2 kn and every wall k_n^w = 2 kn, so ball-ball and ball-wall both give kn;
    // n = 3.5 gives k_s = 2/7 k_n for each spring and so for each series.
    const double k_body = 2.0 * b2_kn, ratio = 3.5, mu = 0.5;
    w.materials.push_back({"b2", b2_density, k_body / (4.0 * r), ratio, mu});   // k_n = 4 R E_c
    for (const Vec3& x : fcc_lattice(b2_lattice, Eigen::Vector3i::Constant(cells), Vec3::Zero()))
        w.balls.push_back(make_ball(x, r, b2_density, 0));
    const double lo = -r + 1.0e-6, hi = (cells - 0.5) * b2_lattice + r - 1.0e-6;   // 1e-6 m overlap
    for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
            Wall wall;
            wall.name = std::string(side ? "+" : "-") + "xyz"[d];
            wall.direction = Vec3::Unit(d) * (side ? -1.0 : 1.0);
            wall.point = Vec3::Unit(d) * (side ? hi : lo);
            wall.k_n = k_body;
            wall.k_s = k_body / ratio;
            wall.friction = mu;
            w.walls.push_back(wall);
        }
    w.settings.dt_fixed = 2.0e-7;
    w.settings.threads = threads;
    w.settings.shear_projected = projected;   // --project: the cheaper carry (theory.md §0.4)
    prepare(w);
    return w;
}

// After advance() the positions, contact states and loads refer to t^{n+1} and the
// velocities to t^{n+1/2} (engine/step.hpp).
//
// Work dissipated by Coulomb slip in the step just taken: for each sliding contact,
// |F_s| times the slip (|F_trial| - |F_s|) / K_s, F_trial being the law's update with
// no friction limit (theory.md §1.2). The engine's own geometry and law are re-run on
// the states from before the step (`old`, sorted by pair like the sets).
template <class Pair, class Key>
double slip_work_of(const std::vector<Pair>& now, const std::vector<Pair>& old, Key key,
                    const std::function<ContactGeometry(const Pair&)>& geometry, double dt)
{
    double work = 0.0;
    std::size_t o = 0;
    for (const Pair& c : now) {
        while (o < old.size() && key(old[o]) < key(c)) ++o;
        const LinearContact::State before = o < old.size() && key(old[o]) == key(c) ? old[o].state
                                                                                  : LinearContact::State{};
        const ContactGeometry g = geometry(c);
        const auto r = LinearContact::update(c.params, before, g, dt);
        if (!r.sliding) continue;
        LinearContact::Params stuck = c.params;
        stuck.mu = std::numeric_limits<double>::infinity();
        const double trial = LinearContact::update(stuck, before, g, dt).state.shear_force.norm();
        const double held = r.state.shear_force.norm();
        work += held * (trial - held) / c.params.k_s;
    }
    return work;
}

struct SlipMeter {
    std::vector<BallPair<LinearContact>> contacts;
    std::vector<WallPair<LinearContact>> wall_contacts;
    void before(const World& w) { contacts = w.contacts, wall_contacts = w.wall_contacts; }
    double after(const World& w) const
    {
        auto motion = [](const Ball& b) { return BodyMotion{b.position, b.velocity, b.spin}; };
        const std::function<ContactGeometry(const BallPair<LinearContact>&)> ball_ball =
            [&](const BallPair<LinearContact>& c) {
                const Ball& a = w.balls[c.a];
                const Ball& b = w.balls[c.b];
                return ball_ball_geometry(motion(a), a.radius, motion(b), b.radius);
            };
        const std::function<ContactGeometry(const WallPair<LinearContact>&)> ball_wall =
            [&](const WallPair<LinearContact>& c) {
                const Ball& a = w.balls[c.ball];
                const Wall& wall = w.walls[c.wall];
                double h;
                Vec3 normal;
                wall.surface(a.position, h, normal);
                return ball_surface_geometry(motion(a), a.radius, normal, h, wall.velocity);
            };
        const double dt = w.settings.dt;
        return slip_work_of(w.contacts, contacts, [](const auto& c) { return std::pair(c.a, c.b); }, ball_ball, dt)
             + slip_work_of(w.wall_contacts, wall_contacts, [](const auto& c) { return std::pair(c.wall, c.ball); },
                            ball_wall, dt);
    }
};

// The leapfrog's energy at t^n: springs at x^n plus 1/2 m v^{n-1/2}.v^{n+1/2}, the
// product of the half-step velocities around it, which the central difference conserves
// exactly for linear springs (theory.md §7.3 oscillator); 1/2 m |v^n|^2 with the
// synchronous velocity is off by dt^2/8 m |a|^2.
double kinetic_across(const World& w, const std::vector<Ball>& before)
{
    double e = 0.0;
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        const Ball& b = w.balls[i];
        if (!b.fixed)
            e += 0.5 * b.mass * before[i].velocity.dot(b.velocity) + 0.5 * b.inertia * before[i].spin.dot(b.spin);
    }
    return e;
}

// The timed run; a reference run (check = true) also books the slip work of every step,
// untimed, and checks E_kin + E_stored + slip work against the start.
Outcome run_b2(int cells, int steps, bool check, int threads, bool trace, bool projected)
{
    World w = make_b2(cells, threads, projected);
    const double at_rest = energies(w).stored;
    // The invariant at t^n needs v^{n-1/2}, so it is first taken at t^1; it differs from
    // the energy at rest by O((w dt)^2) of the early motion.
    double start = 0.0, worst = 0.0, worst_without = 0.0, slipped = 0.0, stored = 0.0, slipped_then = 0.0;
    int sampled = -1;                     // the step whose springs and velocities are kept
    std::vector<Ball> then;
    SlipMeter slip;
    Clock::duration spent{};
    for (int n = 1; n <= steps; ++n) {    // advance() number n ends at t^n
        if (check) slip.before(w);
        const auto t0 = Clock::now();
        advance(w);
        spent += Clock::now() - t0;
        if (!check) continue;
        slipped += slip.after(w);
        if (sampled == n - 1) {           // E at t^{n-1}
            const double e = stored + kinetic_across(w, then) + slipped_then;
            if (sampled == 1) start = e;
            worst = std::max(worst, std::abs(e - start) / start);
            worst_without = std::max(worst_without, std::abs(e - slipped_then - start) / start);
            if (trace) std::printf("trace %d %.3e %.3e\n", sampled, (e - start) / start, slipped_then / start);
        }
        if (n == 1 || n % 50 == 0 || n == steps - 1) {
            sampled = n, stored = energies(w).stored, slipped_then = slipped, then = w.balls;
        }
    }
    const double wall = std::chrono::duration<double>(spent).count();
    std::printf("B2 spheres=%zu steps=%d threads=%d wall_s=%.3f particle_steps_per_s=%.3g\n", w.balls.size(),
                steps, threads, wall, w.balls.size() * steps / wall);
    Outcome o;
    o.hash = state_hash(w);
    if (!check) return o;
    // Limit 1e-3 of the start (shared/benchmarks.md); with no slip (f = 1e9) the balance
    // closes to 1e-4, the contact and rotation nonlinearity of the leapfrog invariant.
    std::printf("B2 check: max |E_kin + E_stored + W_slip - E0|/E0 = %.3e (limit 1e-3); "
                "without W_slip %.3e; slip took %.3e of E0; E0 / E_rest - 1 = %.1e\n",
                worst, worst_without, slipped / start, start / at_rest - 1.0);
    o.ok = worst < 1.0e-3;
    return o;
}

std::vector<int> parse_list(const std::string& text)
{
    std::vector<int> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) out.push_back(std::stoi(item));
    return out;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<int> threads{1, 2};
    bool quick = false, trace = false, do_b1 = true, do_b2 = true, checks = true, projected = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--threads" && i + 1 < argc) threads = parse_list(argv[++i]);
        else if (arg == "--quick") quick = true;
        else if (arg == "--trace") trace = true;                  // per-step series, for study
        else if (arg == "--no-check") checks = false;             // timing only, for profiling
        else if (arg == "--project") projected = true;            // B2 with shear_carry = "project"
        else if (arg == "--only" && i + 1 < argc) do_b1 = argv[++i] == std::string("B1"), do_b2 = !do_b1;
        else {
            std::fprintf(stderr, "usage: b1_b2 [--threads 1,2] [--quick] [--only B1|B2] [--trace] [--no-check] [--project]\n");
            return 2;
        }
    }
    bool ok = true;
    std::uint64_t b1_hash = 0, b2_hash = 0;
    for (std::size_t k = 0; k < threads.size(); ++k) {
        Outcome b1, b2;
        const bool reference = k == 0 && checks;   // the others must match it bit for bit
        if (do_b1)   // the check runs on until the response is quasi-static (~7 transits)
            b1 = quick ? run_b1(16, 150, reference ? 600 : 0, threads[k], trace)
                       : run_b1(40, 300, reference ? 1200 : 0, threads[k], trace);
        if (do_b2) b2 = quick ? run_b2(6, 400, reference, threads[k], trace, projected)
                         : run_b2(13, 2000, reference, threads[k], trace, projected);
        ok = ok && b1.ok && b2.ok;
        if (k == 0) b1_hash = b1.hash, b2_hash = b2.hash;
        const bool same = b1.hash == b1_hash && b2.hash == b2_hash;
        if (k > 0)
            std::printf("threads=%d vs threads=%d: %s (state hashes B1 %016llx, B2 %016llx)\n", threads[k],
                        threads[0], same ? "bitwise identical" : "DIFFERENT results",
                        static_cast<unsigned long long>(b1.hash), static_cast<unsigned long long>(b2.hash));
        ok = ok && same;
    }
    std::printf("%s\n", ok ? "all checks passed" : "CHECK FAILED");
    return ok ? 0 : 1;
}
