// tests/io/checkpoint_test.cpp -- a whole World to HDF5 and back (io/checkpoint.hpp).
//
// Oracle: identity. A checkpoint stores every member that a later step reads, in
// binary64, so (1) a World read back equals the one written member by member, bit
// for bit, and (2) a run restarted from a checkpoint repeats the same floating-point
// operations in the same order as the uninterrupted run, hence bitwise the same
// numbers (EXPECT on the bit patterns, no tolerance).
#include "io/checkpoint.hpp"

#include "engine/step.hpp"
#include "core/provenance.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_files.hpp"
#include "specimen/lattice.hpp"
#include "support/world_support.hpp"

#include "support/cli.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <fstream>
#include <cstring>
#include <map>
#include <sstream>

namespace adem {
namespace {

namespace fs = std::filesystem;

// ---- Bitwise comparison of two Worlds, every member ---------------------------------

// Collects mismatches; first() names the first one.
class Differ {
public:
    void d(const std::string& what, double x, double y)
    {
        if (std::bit_cast<std::uint64_t>(x) != std::bit_cast<std::uint64_t>(y)) {
            std::ostringstream s;
            s.precision(17);
            s << what << ": " << x << " vs " << y;
            miss(s.str());
        }
    }
    void d(const std::string& what, const Vec3& x, const Vec3& y)
    {
        for (int k = 0; k < 3; ++k) d(what + "[" + std::to_string(k) + "]", x[k], y[k]);
    }
    void d(const std::string& what, const Quat& x, const Quat& y)
    {
        for (int k = 0; k < 4; ++k) d(what + ".coeffs[" + std::to_string(k) + "]", x.coeffs()[k], y.coeffs()[k]);
    }
    template <class T>
        requires(std::is_integral_v<T> || std::is_enum_v<T>)
    void d(const std::string& what, T x, T y)
    {
        if (x != y)
            miss(what + ": " + std::to_string(static_cast<long long>(x)) + " vs "
                 + std::to_string(static_cast<long long>(y)));
    }
    void d(const std::string& what, const std::string& x, const std::string& y)
    {
        if (x != y) miss(what + ": \"" + x + "\" vs \"" + y + "\"");
    }
    void d(const std::string& what, const std::vector<Vec3>& x, const std::vector<Vec3>& y)
    {
        if (!size(what, x.size(), y.size())) return;
        for (std::size_t i = 0; i < x.size(); ++i) d(what + "[" + std::to_string(i) + "]", x[i], y[i]);
    }
    bool size(const std::string& what, std::size_t x, std::size_t y)
    {
        d(what + ".size()", x, y);
        return x == y;
    }
    const std::string& first() const { return first_; }
    std::size_t count() const { return count_; }

private:
    void miss(const std::string& s)
    {
        if (count_++ == 0) first_ = s;
    }
    std::string first_;
    std::size_t count_ = 0;
};

void diff_channel(Differ& f, const std::string& p, const BurgersChannel::Params& x, const BurgersChannel::Params& y)
{
    f.d(p + ".k_maxwell", x.k_maxwell, y.k_maxwell);
    f.d(p + ".c_maxwell", x.c_maxwell, y.c_maxwell);
    f.d(p + ".k_kelvin", x.k_kelvin, y.k_kelvin);
    f.d(p + ".c_kelvin", x.c_kelvin, y.c_kelvin);
}
template <class T>
void diff_channel(Differ& f, const std::string& p, const BurgersChannel::State<T>& x, const BurgersChannel::State<T>& y)
{
    f.d(p + ".force", x.force, y.force);
    f.d(p + ".u_kelvin", x.u_kelvin, y.u_kelvin);
}

void diff_law(Differ& f, const std::string& p, const LinearContact::Params& x, const LinearContact::Params& y)
{
    f.d(p + ".k_n", x.k_n, y.k_n);
    f.d(p + ".k_s", x.k_s, y.k_s);
    f.d(p + ".mu", x.mu, y.mu);
}
void diff_law(Differ& f, const std::string& p, const LinearContact::State& x, const LinearContact::State& y)
{
    f.d(p + ".shear_force", x.shear_force, y.shear_force);
    f.d(p + ".normal", x.normal, y.normal);
}
void diff_law(Differ& f, const std::string& p, const ParallelBond::Params& x, const ParallelBond::Params& y)
{
    f.d(p + ".k_n", x.k_n, y.k_n);
    f.d(p + ".k_s", x.k_s, y.k_s);
    f.d(p + ".radius", x.radius, y.radius);
    f.d(p + ".area", x.area, y.area);
    f.d(p + ".inertia", x.inertia, y.inertia);
    f.d(p + ".polar", x.polar, y.polar);
    f.d(p + ".sigma_c", x.sigma_c, y.sigma_c);
    f.d(p + ".tau_c", x.tau_c, y.tau_c);
}
void diff_law(Differ& f, const std::string& p, const ParallelBond::State& x, const ParallelBond::State& y)
{
    f.d(p + ".force_n", x.force_n, y.force_n);
    f.d(p + ".force_s", x.force_s, y.force_s);
    f.d(p + ".moment_n", x.moment_n, y.moment_n);
    f.d(p + ".moment_s", x.moment_s, y.moment_s);
    f.d(p + ".normal", x.normal, y.normal);
}
void diff_law(Differ& f, const std::string& p, const BurgersBond::Params& x, const BurgersBond::Params& y)
{
    diff_channel(f, p + ".normal", x.normal, y.normal);
    diff_channel(f, p + ".shear", x.shear, y.shear);
    diff_channel(f, p + ".twist", x.twist, y.twist);
    diff_channel(f, p + ".bending", x.bending, y.bending);
    f.d(p + ".radius", x.radius, y.radius);
    f.d(p + ".area", x.area, y.area);
    f.d(p + ".inertia", x.inertia, y.inertia);
    f.d(p + ".polar", x.polar, y.polar);
    f.d(p + ".sigma_c", x.sigma_c, y.sigma_c);
    f.d(p + ".tau_c", x.tau_c, y.tau_c);
}
void diff_law(Differ& f, const std::string& p, const BurgersBond::State& x, const BurgersBond::State& y)
{
    diff_channel(f, p + ".normal", x.normal, y.normal);
    diff_channel(f, p + ".shear", x.shear, y.shear);
    diff_channel(f, p + ".twist", x.twist, y.twist);
    diff_channel(f, p + ".bending", x.bending, y.bending);
    f.d(p + ".normal_dir", x.normal_dir, y.normal_dir);
}
void diff_law(Differ& f, const std::string& p, const BurgersContact::Params& x, const BurgersContact::Params& y)
{
    diff_channel(f, p + ".normal", x.normal, y.normal);
    diff_channel(f, p + ".shear", x.shear, y.shear);
    f.d(p + ".mu", x.mu, y.mu);
}
void diff_law(Differ& f, const std::string& p, const BurgersContact::State& x, const BurgersContact::State& y)
{
    diff_channel(f, p + ".normal", x.normal, y.normal);
    diff_channel(f, p + ".shear", x.shear, y.shear);
    f.d(p + ".overlap", x.overlap, y.overlap);
    f.d(p + ".normal_dir", x.normal_dir, y.normal_dir);
}

template <class Law>
void diff_set(Differ& f, const std::string& name, const std::vector<BallPair<Law>>& x, const std::vector<BallPair<Law>>& y)
{
    if (!f.size(name, x.size(), y.size())) return;
    for (std::size_t k = 0; k < x.size(); ++k) {
        const std::string p = name + "[" + std::to_string(k) + "]";
        f.d(p + ".a", x[k].a, y[k].a);
        f.d(p + ".b", x[k].b, y[k].b);
        diff_law(f, p + ".params", x[k].params, y[k].params);
        diff_law(f, p + ".state", x[k].state, y[k].state);
    }
}
template <class Law>
void diff_set(Differ& f, const std::string& name, const std::vector<WallPair<Law>>& x, const std::vector<WallPair<Law>>& y)
{
    if (!f.size(name, x.size(), y.size())) return;
    for (std::size_t k = 0; k < x.size(); ++k) {
        const std::string p = name + "[" + std::to_string(k) + "]";
        f.d(p + ".wall", x[k].wall, y[k].wall);
        f.d(p + ".ball", x[k].ball, y[k].ball);
        diff_law(f, p + ".params", x[k].params, y[k].params);
        diff_law(f, p + ".state", x[k].state, y[k].state);
    }
}

// Every member of World (world.hpp), written out here independently of checkpoint.cpp.
Differ diff_worlds(const World& x, const World& y)
{
    Differ f;
    if (f.size("materials", x.materials.size(), y.materials.size()))
        for (std::size_t i = 0; i < x.materials.size(); ++i) {
            const std::string p = "materials[" + std::to_string(i) + "]";
            const Material &a = x.materials[i], &b = y.materials[i];
            f.d(p + ".name", a.name, b.name);
            f.d(p + ".density", a.density, b.density);
            f.d(p + ".contact_modulus", a.contact_modulus, b.contact_modulus);
            f.d(p + ".stiffness_ratio", a.stiffness_ratio, b.stiffness_ratio);
            f.d(p + ".friction", a.friction, b.friction);
        }
    if (f.size("balls", x.balls.size(), y.balls.size()))
        for (std::size_t i = 0; i < x.balls.size(); ++i) {
            const std::string p = "balls[" + std::to_string(i) + "]";
            const Ball &a = x.balls[i], &b = y.balls[i];
            f.d(p + ".position", a.position, b.position);
            f.d(p + ".velocity", a.velocity, b.velocity);
            f.d(p + ".spin", a.spin, b.spin);
            f.d(p + ".orientation", a.orientation, b.orientation);
            f.d(p + ".radius", a.radius, b.radius);
            f.d(p + ".mass", a.mass, b.mass);
            f.d(p + ".inertia", a.inertia, b.inertia);
            f.d(p + ".material", a.material, b.material);
            [&](const auto& u, const auto& v) {   // clumps, when World has them
                if constexpr (requires { u.clump; }) f.d(p + ".clump", u.clump, v.clump);
            }(a, b);
            f.d(p + ".fixed", a.fixed, b.fixed);
            f.d(p + ".applied_force", a.applied_force, b.applied_force);
            f.d(p + ".applied_moment", a.applied_moment, b.applied_moment);
        }
    if (f.size("walls", x.walls.size(), y.walls.size()))
        for (std::size_t i = 0; i < x.walls.size(); ++i) {
            const std::string p = "walls[" + std::to_string(i) + "]";
            const Wall &a = x.walls[i], &b = y.walls[i];
            f.d(p + ".name", a.name, b.name);
            f.d(p + ".kind", a.kind, b.kind);
            f.d(p + ".point", a.point, b.point);
            f.d(p + ".direction", a.direction, b.direction);
            f.d(p + ".radius", a.radius, b.radius);
            f.d(p + ".velocity", a.velocity, b.velocity);
            f.d(p + ".k_n", a.k_n, b.k_n);
            f.d(p + ".k_s", a.k_s, b.k_s);
            f.d(p + ".friction", a.friction, b.friction);
            f.d(p + ".force", a.force, b.force);
        }
    [&](const auto& u, const auto& v) {
        if constexpr (requires { u.clumps; }) {
            if (f.size("clumps", u.clumps.size(), v.clumps.size()))
                for (std::size_t i = 0; i < u.clumps.size(); ++i) {
                    const std::string p = "clumps[" + std::to_string(i) + "]";
                    const auto &a = u.clumps[i], &b = v.clumps[i];
                    if (f.size(p + ".pebbles", a.pebbles.size(), b.pebbles.size()))
                        for (std::size_t k = 0; k < a.pebbles.size(); ++k)
                            f.d(p + ".pebbles[" + std::to_string(k) + "]", a.pebbles[k], b.pebbles[k]);
                    f.d(p + ".body_offsets", a.body_offsets, b.body_offsets);
                    f.d(p + ".position", a.position, b.position);
                    f.d(p + ".velocity", a.velocity, b.velocity);
                    f.d(p + ".angular_momentum", a.angular_momentum, b.angular_momentum);
                    f.d(p + ".spin", a.spin, b.spin);
                    f.d(p + ".orientation", a.orientation, b.orientation);
                    f.d(p + ".body_inertia", a.body_inertia, b.body_inertia);
                    f.d(p + ".mass", a.mass, b.mass);
                    f.d(p + ".fixed", a.fixed, b.fixed);
                }
            f.d("clump_force", u.clump_force, v.clump_force);
            f.d("clump_moment", u.clump_moment, v.clump_moment);
            f.d("clump_net_force", u.clump_net_force, v.clump_net_force);
            f.d("clump_net_moment", u.clump_net_moment, v.clump_net_moment);
        }
    }(x, y);
    const Settings &s = x.settings, &t = y.settings;
    f.d("settings.dt", s.dt, t.dt);
    f.d("settings.local_damping", s.local_damping, t.local_damping);
    f.d("settings.gravity", s.gravity, t.gravity);
    f.d("settings.allow_unstable_dt", s.allow_unstable_dt, t.allow_unstable_dt);
    f.d("settings.skin", s.skin, t.skin);
    f.d("settings.energy_check_every", s.energy_check_every, t.energy_check_every);
    f.d("settings.blowup_factor", s.blowup_factor, t.blowup_factor);
    f.d("settings.dt_fixed", s.dt_fixed, t.dt_fixed);
    f.d("settings.dt_safety", s.dt_safety, t.dt_safety);
    f.d("settings.dt_follows_estimate", s.dt_follows_estimate, t.dt_follows_estimate);
    f.d("settings.threads", s.threads, t.threads);
    f.d("ball_ball_law", x.ball_ball_law, y.ball_ball_law);
    diff_channel(f, "burgers_contact.normal", x.burgers_contact.normal, y.burgers_contact.normal);
    f.d("burgers_contact.shear_ratio", x.burgers_contact.shear_ratio, y.burgers_contact.shear_ratio);
    f.d("ball_wall_law", x.ball_wall_law, y.ball_wall_law);
    diff_set(f, "contacts", x.contacts, y.contacts);
    diff_set(f, "burgers_contacts", x.burgers_contacts, y.burgers_contacts);
    diff_set(f, "wall_contacts", x.wall_contacts, y.wall_contacts);
    diff_set(f, "bonds", x.bonds, y.bonds);
    diff_set(f, "burgers_bonds", x.burgers_bonds, y.burgers_bonds);
    if (f.size("breakages", x.breakages.size(), y.breakages.size()))
        for (std::size_t i = 0; i < x.breakages.size(); ++i) {
            const std::string p = "breakages[" + std::to_string(i) + "]";
            const Breakage &a = x.breakages[i], &b = y.breakages[i];
            f.d(p + ".step", a.step, b.step);
            f.d(p + ".time", a.time, b.time);
            f.d(p + ".a", a.a, b.a);
            f.d(p + ".b", a.b, b.b);
            f.d(p + ".point", a.point, b.point);
            f.d(p + ".mode", a.mode, b.mode);
            f.d(p + ".sigma_max", a.sigma_max, b.sigma_max);
            f.d(p + ".tau_max", a.tau_max, b.tau_max);
        }
    f.d("time", x.time, y.time);
    f.d("step", x.step, y.step);
    f.d("energy.initial", x.energy.initial, y.energy.initial);
    f.d("energy.work_in", x.energy.work_in, y.energy.work_in);
    f.d("energy.work_in_abs", x.energy.work_in_abs, y.energy.work_in_abs);
    f.d("energy.damping", x.energy.damping, y.energy.damping);
    f.d("force", x.force, y.force);
    f.d("moment", x.moment, y.moment);
    f.d("net_force", x.net_force, y.net_force);
    f.d("net_moment", x.net_moment, y.net_moment);
    f.d("needs_detection", x.needs_detection, y.needs_detection);
    f.d("positions_at_detection", x.positions_at_detection, y.positions_at_detection);
    f.d("wall_points_at_detection", x.wall_points_at_detection, y.wall_points_at_detection);
    f.d("skin", x.skin, y.skin);
    f.d("detections", x.detections, y.detections);
    f.d("prepared", x.prepared, y.prepared);
    return f;
}

#define EXPECT_SAME_WORLD(x, y)                                                    \
    do {                                                                           \
        const Differ diff_ = diff_worlds(x, y);                                    \
        EXPECT_EQ(diff_.count(), 0u) << "first mismatch: " << diff_.first();       \
    } while (0)

// ---- Scenes -------------------------------------------------------------------------

enum class Case { parallel_bond, burgers_bond, burgers_contact };

constexpr double radius = 1.0e-3;   // [m]

// A bonded fcc block of 3 x 3 x 3 cells (108 balls, 12-neighbour bonds) between a fixed
// bottom platen and a top platen moving down; gravity, local damping, a shaking initial
// velocity field, Weibull strengths so that a few bonds break while it is squeezed.
World bonded_block(Case c, const Eigen::Vector3i& cells = Eigen::Vector3i(3, 3, 3))
{
    const double a = 2.0 * std::sqrt(2.0) * radius;   // fcc constant: neighbours touch
    World w = test::world_from_positions(fcc_lattice(a, cells, Vec3::Constant(radius)), radius,
                                         test::material(2500.0, 1.0e8, 2.5, 0.5));
    BondSpec spec = test::bond_spec(1.0e8, 2.5, 0.5, 0.0, 0.0);
    spec.tensile = {StrengthDistribution::Kind::weibull, 0.0, 0.0, 0.0, 1.5, 6.0e6};
    spec.shear = {StrengthDistribution::Kind::weibull, 0.0, 0.0, 0.0, 1.5, 4.0e6};
    spec.seed = 7;
    if (c == Case::burgers_bond) {
        spec.law = BondSpec::Law::burgers_bond;
        spec.burgers = MasticBurgers{1.0e8, 1.0e4, 1.0e8, 5.0e3};   // tau_m = 1e-4 s: creeps within the run
    }
    bond_close_pairs(w, spec, 1.0e-6 * radius);
    if (c == Case::burgers_contact) {
        w.ball_ball_law = BallBallLaw::burgers;
        w.burgers_contact.normal = {4.0e5, 40.0, 4.0e5, 20.0};
        w.burgers_contact.shear_ratio = 2.5;
    }
    double z_lo = 1e9, z_hi = -1e9;
    for (const Ball& b : w.balls) {
        z_lo = std::min(z_lo, b.position.z());
        z_hi = std::max(z_hi, b.position.z());
    }
    w.walls.push_back(test::plane(Vec3(0, 0, z_lo - radius), Vec3::UnitZ(), 0.3));
    w.walls.push_back(test::plane(Vec3(0, 0, z_hi + radius), -Vec3::UnitZ(), 0.3, 1.0e6, 4.0e5));
    w.walls[1].velocity = Vec3(0.0, 0.0, -0.3);   // [m/s]
    for (std::size_t i = 0; i < w.balls.size(); ++i) {
        const double k = static_cast<double>(i);
        w.balls[i].velocity = 0.02 * Vec3(std::sin(1.3 * k), std::cos(2.1 * k), std::sin(0.7 * k));
        w.balls[i].spin = 5.0 * Vec3(std::cos(0.9 * k), std::sin(1.7 * k), std::cos(0.3 * k));
    }
    w.balls[0].applied_force = Vec3(1.0e-3, 0.0, 0.0);
    w.settings.local_damping = 0.1;
    w.settings.gravity = Vec3(0.0, 0.0, -9.81);
    w.settings.energy_check_every = 10;
    return w;
}

World prepared_block(Case c)
{
    World w = bonded_block(c);
    test::prepare_at_fraction(w, 0.5);
    return w;
}

fs::path scratch(const std::string& name)
{
    // One directory per process (ctest -j runs the cases of this file side by side), removed
    // when every test passed.
    static const fs::path dir = test::scratch_dir("checkpoint_test");
    const fs::path p = dir / name;
    std::error_code ec;
    fs::remove_all(p, ec);
    fs::path partial = p;
    partial += ".partial";
    fs::remove(partial, ec);
    return p;
}

void run(World& w, int steps)
{
    for (int k = 0; k < steps; ++k) advance(w);
}

std::string error_of(const fs::path& p)
{
    try {
        load_checkpoint(p);
    } catch (const CheckpointError& e) {
        return e.what();
    }
    return "no error";
}

// ---- Round trip --------------------------------------------------------------------

class CheckpointCase : public ::testing::TestWithParam<Case> {};

// Read back == written, every member bit for bit, after a run has filled the states;
// odd values (-0, inf, long UTF-8 names, a cylinder) where a lossy format would slip.
TEST_P(CheckpointCase, RoundTripEveryMemberExact)
{
    World w = prepared_block(GetParam());
    run(w, 60);
    w.materials[0].name = "mastic \xc3\xa9 with a long name to exceed any fixed-length field";
    w.walls.push_back(test::cylinder(Vec3(1e-3, 2e-3, 0), Vec3(0.1, 0.2, 1.0), 0.05, 0.2));
    w.walls.back().force = Vec3(-0.0, 1.0 / 3.0, std::numeric_limits<double>::denorm_min());
    w.wall_points_at_detection.push_back(Vec3(4.0, 5.0, 6.0));
    w.settings.allow_unstable_dt = true;
    w.settings.skin = 1.0 / 7.0;
    w.settings.energy_check_every = 37;
    w.settings.blowup_factor = 3.0e5;
    w.settings.dt_fixed = 1.0 / 11.0;
    w.settings.dt_safety = 0.7;
    w.settings.dt_follows_estimate = true;
    w.settings.threads = 2;
    w.balls[3].fixed = true;
    w.balls[5].applied_moment = Vec3(-0.0, 1e-300, -1e300);
    w.ball_wall_law = false;
    w.needs_detection = true;
    w.burgers_contact.shear_ratio = 2.0 / 3.0;
    w.breakages.push_back({12345678901LL, 1.0 / 3.0, 1, 2, Vec3(1, 2, 3), BreakMode::both, 1e7, 2e7});
    [](auto& ww) {   // a clump record of two pebbles, when World has clumps (data only, not run)
        if constexpr (requires { ww.clumps; }) {
            typename std::decay_t<decltype(ww.clumps)>::value_type c;
            c.pebbles = {10, 11};
            c.body_offsets = {Vec3(-1e-3, 1.0 / 3.0, 0.0), Vec3(1e-3, -0.0, 2e-300)};
            c.position = Vec3(1, 2, 3);
            c.velocity = Vec3(0.1, -0.2, 0.3);
            c.angular_momentum = Vec3(1e-9, 2e-9, -3e-9);
            c.spin = Vec3(4, 5, 6);
            c.orientation = Quat(0.5, -0.5, 0.5, 0.5);
            c.body_inertia = Vec3(1e-10, 2e-10, 2e-10);
            c.mass = 2e-5;
            c.fixed = true;
            ww.balls[10].clump = ww.balls[11].clump = static_cast<int>(ww.clumps.size());
            ww.clumps.push_back(c);
            ww.clump_force.resize(ww.clumps.size(), Vec3(7, 8, 9));
            ww.clump_moment.resize(ww.clumps.size(), Vec3(-7, 8, 9));
            ww.clump_net_force.resize(ww.clumps.size(), Vec3(7, -8, 9));
            ww.clump_net_moment.resize(ww.clumps.size(), Vec3(7, 8, -9));
        }
    }(w);
    ASSERT_FALSE(w.bond_count() == 0 || w.wall_contacts.empty() || w.contact_candidates() == 0);

    const fs::path p = scratch("round_trip.h5");
    const CheckpointInfo info{"[run]\ndt = 1e-7\n# \xc3\xa9\n", 0xFFFFFFFFFFFFFFF1ull, "round trip", {}};
    save_checkpoint(w, p, info);
    CheckpointInfo back;
    const World r = load_checkpoint(p, &back);
    EXPECT_SAME_WORLD(w, r);
    EXPECT_EQ(back.scene, info.scene);
    EXPECT_EQ(back.seed, info.seed);
    EXPECT_EQ(back.note, info.note);
}

// Restart identity: 2N steps straight == N steps, save, load into a fresh World, N
// steps. Same operations in the same order on the same bits, so EXPECT on bits.
TEST_P(CheckpointCase, RestartIsBitwiseTheUninterruptedRun)
{
    constexpr int n = 150;
    World straight = prepared_block(GetParam());
    World first = straight;   // the same start
    run(straight, 2 * n);

    run(first, n);
    const std::size_t broken_before = first.breakages.size();
    const fs::path p = scratch("restart.h5");
    save_checkpoint(first, p, {"", 7, "after N steps", {}});
    first = World{};          // nothing of the first half survives but the file
    World restarted = load_checkpoint(p);
    run(restarted, n);

    EXPECT_SAME_WORLD(straight, restarted);
    EXPECT_EQ(restarted.step, 2 * n);
    // The test covers what it claims: bonds broke, and broke after the restart too.
    if (GetParam() != Case::burgers_contact) {
        EXPECT_GT(broken_before, 0u);
        EXPECT_GT(restarted.breakages.size(), broken_before);
    }
    EXPECT_GT(straight.energy.damping, 0.0);
    EXPECT_NE(straight.energy.work_in, 0.0);
    std::printf("case %d: %zu balls, %zu bonds left, %zu breakages (%zu before the restart), %zu + %zu contacts, "
                "%d detections\n",
                static_cast<int>(GetParam()), straight.balls.size(), straight.bond_count(), straight.breakages.size(),
                broken_before, straight.contact_candidates(), straight.wall_contacts.size(), straight.detections);
}

// A specimen saved before prepare() is reused: load + prepare + run == prepare + run.
TEST_P(CheckpointCase, UnpreparedSpecimenReusedByTwoRuns)
{
    World w = bonded_block(GetParam());
    w.settings.dt_fixed = 2.0e-8;   // [s], well below the estimate (~1e-6 s)
    const fs::path p = scratch("specimen.h5");
    save_checkpoint(w, p);
    World direct = w;
    prepare(direct);
    run(direct, 40);
    for (int copy = 0; copy < 2; ++copy) {
        World r = load_checkpoint(p);
        EXPECT_FALSE(r.prepared);
        prepare(r);
        run(r, 40);
        EXPECT_SAME_WORLD(direct, r);
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, CheckpointCase,
                         ::testing::Values(Case::parallel_bond, Case::burgers_bond, Case::burgers_contact),
                         [](const auto& i) {
                             return std::string(i.param == Case::parallel_bond  ? "ParallelBond"
                                                : i.param == Case::burgers_bond ? "BurgersBond"
                                                                                : "BurgersContact");
                         });

// ---- Format -------------------------------------------------------------------------

// Readable layout: named datasets, N x 3 vectors, units, binary64 doubles.
TEST(CheckpointFormat, NamedColumnsWithUnitsAndBinary64)
{
    World w = prepared_block(Case::parallel_bond);
    const fs::path p = scratch("format.h5");
    save_checkpoint(w, p);
    h5::Id file = h5::open_file_read_only(p);
    const hid_t root = file.get();
    EXPECT_EQ(h5::read_int_attribute(root, "format_version"), checkpoint_format_version);
    const h5::DatasetInfo pos = h5::dataset_info(root, "balls/position");
    EXPECT_EQ(pos.dims, (std::vector<hsize_t>{w.balls.size(), 3}));
    EXPECT_EQ(pos.type_class, H5T_FLOAT);
    EXPECT_EQ(pos.type_size, 8u);   // binary64: the restart is bitwise
    EXPECT_EQ(h5::dataset_info(root, "balls/orientation").dims, (std::vector<hsize_t>{w.balls.size(), 4}));
    EXPECT_EQ(h5::dataset_info(root, "bonds/state/force_s").dims, (std::vector<hsize_t>{w.bonds.size(), 3}));
    EXPECT_TRUE(h5::dataset_info(root, "world/time").dims.empty());   // scalar
    h5::Id set(H5Dopen2(root, "balls/position", H5P_DEFAULT), H5Dclose);
    EXPECT_EQ(h5::read_string_attribute(set.get(), "units"), "m");
    h5::Id k(H5Dopen2(root, "bonds/params/k_n", H5P_DEFAULT), H5Dclose);
    EXPECT_EQ(h5::read_string_attribute(k.get(), "units"), "Pa/m");
}

// ---- Errors name the file and the dataset -------------------------------------------

TEST(CheckpointErrors, GarbageAndTruncatedFilesNameTheFile)
{
    const fs::path garbage = scratch("garbage.h5");
    std::ofstream(garbage) << "this is not HDF5\n";
    std::string e = error_of(garbage);
    EXPECT_NE(e.find(garbage.string()), std::string::npos) << e;

    World w = prepared_block(Case::parallel_bond);
    const fs::path whole = scratch("whole.h5");
    save_checkpoint(w, whole);
    const fs::path cut = scratch("truncated.h5");
    {
        std::ifstream in(whole, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    e = error_of(cut);
    EXPECT_NE(e.find(cut.string()), std::string::npos) << e;

    const fs::path none = scratch("does_not_exist.h5");
    e = error_of(none);
    EXPECT_NE(e.find(none.string()), std::string::npos) << e;
}

TEST(CheckpointErrors, MissingDatasetAndWrongVersionAreNamed)
{
    World w = prepared_block(Case::burgers_bond);
    const fs::path p = scratch("edited.h5");
    save_checkpoint(w, p);
    {
        h5::Id file(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
        ASSERT_TRUE(file.valid());
        ASSERT_GE(H5Ldelete(file.get(), "burgers_bonds/state/shear.u_kelvin", H5P_DEFAULT), 0);
    }
    std::string e = error_of(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find("/burgers_bonds/state/shear.u_kelvin"), std::string::npos) << e;
    EXPECT_NE(e.find("missing"), std::string::npos) << e;

    save_checkpoint(w, p);
    {
        h5::Id file(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
        ASSERT_GE(H5Adelete(file.get(), "format_version"), 0);
        h5::write_attribute(file.get(), "format_version", std::int64_t{checkpoint_format_version + 1});
    }
    e = error_of(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find("format_version " + std::to_string(checkpoint_format_version + 1)), std::string::npos) << e;

    save_checkpoint(w, p);   // a pair key out of range would crash a run: refused
    {
        h5::Id file(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
        h5::Id set(H5Dopen2(file.get(), "burgers_bonds/b", H5P_DEFAULT), H5Dclose);
        const std::int32_t big = 1 << 30;
        const hsize_t one = 1, at = 0;
        h5::Id space(H5Dget_space(set.get()), H5Sclose);
        H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &at, nullptr, &one, nullptr);
        h5::Id mem(H5Screate_simple(1, &one, nullptr), H5Sclose);
        ASSERT_GE(H5Dwrite(set.get(), H5T_NATIVE_INT32, mem.get(), space.get(), H5P_DEFAULT, &big), 0);
    }
    e = error_of(p);
    EXPECT_NE(e.find("/burgers_bonds"), std::string::npos) << e;
}

// A checkpoint is trusted only whole: one flipped byte anywhere (the checksum header, the
// HDF5 metadata, any number) is refused with a message, never restarted with other numbers.
// 97 offsets spread over the file, each flipped alone.
TEST(CheckpointTrust, FlippedByteAnywhereIsRefused)
{
    World w = prepared_block(Case::burgers_bond);
    const fs::path good = scratch("trusted.h5");
    save_checkpoint(w, good);
    std::string bytes;
    {
        std::ifstream in(good, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    ASSERT_GT(bytes.size(), 4096u);
    const fs::path bad = scratch("flipped.h5");
    for (std::size_t k = 0; k < 97; ++k) {
        const std::size_t at = k * (bytes.size() - 1) / 96;
        std::string b = bytes;
        b[at] = static_cast<char>(b[at] ^ 0x10);
        std::ofstream(bad, std::ios::binary | std::ios::trunc) << b;
        try {
            load_checkpoint(bad);
            ADD_FAILURE() << "byte " << at << " of " << bytes.size() << " flipped: accepted";
        } catch (const CheckpointError& e) {
            EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(load_checkpoint(good));
}

// A checkpoint of format 2 written before the Burger's point contact kept its gap (theory.md
// §20.1) has no /burgers_contacts/state/gap; it is read with gap 0, the value every contact
// had then (the old law never left its free end). The test removes the column and seals the
// file again with a fresh checksum, as such a file would be.
TEST(CheckpointTrust, BurgersContactGapOfAnOlderFileReadsAsZero)
{
    World w = prepared_block(Case::burgers_contact);
    ASSERT_FALSE(w.burgers_contacts.empty());
    for (auto& c : w.burgers_contacts) c.state.gap = 1.0e-9;   // so that a zero can only come from the rule
    const fs::path p = scratch("before_gap.h5");
    save_checkpoint(w, p);
    {
        h5::Id file(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
        ASSERT_GE(H5Ldelete(file.get(), "burgers_contacts/state/gap", H5P_DEFAULT), 0);
    }
    std::string bytes;
    {
        std::ifstream in(p, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::size_t header = 512;   // the user block of the format
    Fnv1a64 sum;
    sum.add(bytes.data() + header, bytes.size() - header);
    const std::size_t at = bytes.find("fnv1a64 ");
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + 8, sum.hex().size(), sum.hex());
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
    const World r = load_checkpoint(p);
    ASSERT_EQ(r.burgers_contacts.size(), w.burgers_contacts.size());
    for (std::size_t k = 0; k < r.burgers_contacts.size(); ++k) {
        EXPECT_EQ(r.burgers_contacts[k].state.gap, 0.0);
        EXPECT_EQ(r.burgers_contacts[k].state.normal.force, w.burgers_contacts[k].state.normal.force);
    }
}

// The build that wrote a checkpoint is recorded (core/provenance.hpp) and read back.
TEST(CheckpointTrust, VersionAndCommitOfTheWriterAreReadBack)
{
    const fs::path p = scratch("built.h5");
    save_checkpoint(prepared_block(Case::parallel_bond), p);
    CheckpointInfo info;
    load_checkpoint(p, &info);
    EXPECT_EQ(info.version, program_version());
    EXPECT_EQ(info.commit, build_commit());
}

// ---- Atomic write -------------------------------------------------------------------

TEST(CheckpointAtomic, NoPartialLeftAfterSuccess)
{
    World w = prepared_block(Case::parallel_bond);
    const fs::path p = scratch("atomic.h5");
    fs::path partial = p;
    partial += ".partial";
    save_checkpoint(w, p);
    EXPECT_TRUE(fs::is_regular_file(p));
    EXPECT_FALSE(fs::exists(partial));
    save_checkpoint(w, p);   // replacing an older checkpoint
    EXPECT_TRUE(fs::is_regular_file(p));
    EXPECT_FALSE(fs::exists(partial));
}

// Failures at the start (no directory) and at the very end (the rename: a directory
// sits at the final path, after the whole file was written) leave no file behind.
TEST(CheckpointAtomic, FailedSaveLeavesNoFile)
{
    World w = prepared_block(Case::parallel_bond);
    const fs::path nodir = scratch("no_such_dir") / "x.h5";
    EXPECT_THROW(save_checkpoint(w, nodir), CheckpointError);
    EXPECT_FALSE(fs::exists(nodir));

    const fs::path blocked = scratch("blocked.h5");
    fs::create_directories(blocked / "occupant");
    fs::path partial = blocked;
    partial += ".partial";
    try {
        save_checkpoint(w, blocked);
        ADD_FAILURE() << "save onto a non-empty directory succeeded";
    } catch (const CheckpointError& e) {
        EXPECT_NE(std::string(e.what()).find(blocked.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(partial));
    EXPECT_FALSE(fs::is_regular_file(blocked));
    fs::remove_all(blocked);
}

// ---- Coverage guard -----------------------------------------------------------------

// A member added to World or to a struct it holds must be saved (checkpoint.cpp field
// lists) and compared (diff_worlds above); these sizes (this ABI: libstdc++, x86-64)
// change first. Update them only after both places list the new member. (World::scratch
// is the engine's per-step scratch, meaningless between steps: it is not saved.)
TEST(CheckpointCoverage, WorldLayoutIsTheOneTheCheckpointSaves)
{
    constexpr bool clumps = requires(World w) { w.clumps; };   // rigid clumps (bodies/clump.hpp)
    EXPECT_EQ(sizeof(World), clumps ? 1200u : 1080u) << "World changed: save the new member in io/checkpoint.cpp";
    EXPECT_EQ(sizeof(Ball), clumps ? 208u : 192u) << "Ball changed: update Fields<Ball> in io/checkpoint.cpp";
    EXPECT_EQ(sizeof(Wall), 168u) << "Wall changed: update Fields<Wall>";
    EXPECT_EQ(sizeof(Material), 64u) << "Material changed: update Fields<Material>";
    EXPECT_EQ(sizeof(Settings), 104u) << "Settings changed: update Fields<Settings>";
    EXPECT_EQ(sizeof(Breakage), 72u) << "Breakage changed: update Fields<Breakage>";
    EXPECT_EQ(sizeof(BurgersContactSpec), 40u) << "BurgersContactSpec changed: update its Fields";
}

// ---- Size and speed of a 10 000-ball bonded specimen --------------------------------

// Contiguous binary64 columns: /balls holds exactly N x 181 bytes (3 x 3 + 4 + 3 + 2 x 3
// doubles, an int32 material, a uint8 fixed; + an int32 clump index when World has
// clumps), and the file adds only headers.
TEST(CheckpointSize, TenThousandBallBondedBlock)
{
    World w = bonded_block(Case::parallel_bond, Eigen::Vector3i(14, 14, 13));
    test::prepare_at_fraction(w, 0.5);
    const fs::path p = scratch("big.h5");
    const auto t0 = std::chrono::steady_clock::now();
    save_checkpoint(w, p);
    const auto t1 = std::chrono::steady_clock::now();
    const World r = load_checkpoint(p);
    const auto t2 = std::chrono::steady_clock::now();
    EXPECT_SAME_WORLD(w, r);

    h5::Id file = h5::open_file_read_only(p);
    struct Sum { hsize_t bytes = 0; std::map<std::string, hsize_t> group; } sum;
    H5Ovisit(file.get(), H5_INDEX_NAME, H5_ITER_NATIVE,
             [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
                 if (info->type != H5O_TYPE_DATASET) return 0;
                 auto& s = *static_cast<Sum*>(data);
                 const hid_t set = H5Dopen2(obj, name, H5P_DEFAULT);
                 const hsize_t n = H5Dget_storage_size(set);
                 H5Dclose(set);
                 s.bytes += n;
                 const std::string top(name, std::strcspn(name, "/"));
                 s.group[top] += n;
                 return 0;
             },
             &sum);
    const std::size_t nb = w.balls.size();
    constexpr bool clumps = requires(World x) { x.clumps; };
    EXPECT_EQ(sum.group["balls"], nb * (clumps ? 185u : 181u));
    EXPECT_EQ(sum.group["bonds"], w.bonds.size() * (2 * 4 + 8 * 8 + 11 * 8));
    EXPECT_EQ(sum.group["contacts"], w.contacts.size() * (2 * 4 + 3 * 8 + 6 * 8));
    const auto size = fs::file_size(p);
    EXPECT_LT(size, sum.bytes + 256u * 1024u);   // headers of ~150 datasets, well below 256 KiB
    std::printf("%zu balls, %zu bonds, %zu contacts, %zu wall contacts: file %.2f MB (data %.2f MB), "
                "save %.3f s, load %.3f s\n",
                nb, w.bonds.size(), w.contacts.size(), w.wall_contacts.size(), size / 1e6, sum.bytes / 1e6,
                std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
}

}  // namespace
}  // namespace adem
