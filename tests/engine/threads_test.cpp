// Results do not depend on the thread count (Settings::threads): the same run on 1, 2 and 3
// threads ends in the same bits, on scenes large enough (2916 balls, above parallel_threshold)
// that every threaded loop of the step is taken: detection, pair updates, the per-ball
// accumulation, body loads, integration. One scene per kind of work: parallel bonds that
// break, frictional contacts against walls, two-ball clumps, Burger's bonds.
#include "support/world_support.hpp"
#include "specimen/bonding.hpp"
#include "specimen/lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace adem {
namespace {

constexpr double radius = 1.0e-3;   // [m]

// An FCC block of 9^3 cells (2916 balls) at nearest distance `spacing` x 2R, shaken with
// random velocities and spins, under gravity and local damping.
World shaken_block(double spacing, double friction)
{
    const double a = 2.0 * std::sqrt(2.0) * radius * spacing;   // FCC constant
    World w = test::world_from_positions(fcc_lattice(a, Eigen::Vector3i(9, 9, 9), Vec3::Zero()), radius,
                                         test::material(2650.0, 1e8, 2.5, friction));
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 5e-2);
    for (Ball& b : w.balls) {
        b.velocity = Vec3(g(rng), g(rng), g(rng));
        b.spin = Vec3(g(rng), g(rng), g(rng)) / radius;
    }
    w.settings.gravity = Vec3(0, 0, -9.81);
    w.settings.local_damping = 0.3;
    return w;
}

// Runs `base` for `steps` steps on `threads` threads.
World run_on(const World& base, int threads, int steps)
{
    World w = base;
    w.settings.threads = threads;
    test::prepare_at_fraction(w, 0.5);
    for (int n = 0; n < steps; ++n) advance(w);
    return w;
}

template <class T>
bool same_bytes(const T& a, const T& b)
{
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Every ball's position, velocity, spin, orientation and loads, every clump's state, the
// energy ledger and the breakage log, compared bit for bit.
void expect_same_bits(const World& one, const World& other, int threads)
{
    ASSERT_EQ(one.balls.size(), other.balls.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < one.balls.size(); ++i) {
        const Ball& a = one.balls[i];
        const Ball& b = other.balls[i];
        differing += !same_bytes(a.position, b.position) || !same_bytes(a.velocity, b.velocity) ||
                     !same_bytes(a.spin, b.spin) || !same_bytes(a.orientation, b.orientation) ||
                     !same_bytes(one.force[i], other.force[i]) || !same_bytes(one.moment[i], other.moment[i]);
    }
    EXPECT_EQ(differing, 0u) << "balls differing on " << threads << " threads";
    ASSERT_EQ(one.clumps.size(), other.clumps.size());
    for (std::size_t k = 0; k < one.clumps.size(); ++k) {
        EXPECT_TRUE(same_bytes(one.clumps[k].position, other.clumps[k].position)) << "clump " << k;
        EXPECT_TRUE(same_bytes(one.clumps[k].angular_momentum, other.clumps[k].angular_momentum)) << "clump " << k;
    }
    EXPECT_TRUE(same_bytes(one.energy, other.energy)) << threads << " threads";
    EXPECT_EQ(one.breakages.size(), other.breakages.size());
    EXPECT_EQ(one.bond_count(), other.bond_count());
    EXPECT_EQ(one.contact_candidates(), other.contact_candidates());
}

void expect_independent_of_threads(const World& base, int steps)
{
    const World one = run_on(base, 1, steps);
    for (int threads : {2, 3}) expect_same_bits(one, run_on(base, threads, steps), threads);
}

TEST(ThreadCount, BondedBlockThatBreaksEndsInTheSameBitsOnOneTwoAndThreeThreads)
{
    World base = shaken_block(1.0, 0.5);
    ASSERT_GT(bond_close_pairs(base, test::bond_spec(1e8, 2.5, 0.5, 2e4, 2e4), 1e-9 * radius), 2048u);
    const World one = run_on(base, 1, 80);
    ASSERT_GT(one.breakages.size(), 0u);   // breakage is exercised
    for (int threads : {2, 3}) expect_same_bits(one, run_on(base, threads, 80), threads);
}

TEST(ThreadCount, FrictionalContactsAgainstWallsEndInTheSameBitsOnOneTwoAndThreeThreads)
{
    World base = shaken_block(0.999, 0.5);   // 0.1 % overlap with every neighbour
    Wall floor;
    floor.name = "floor";
    floor.point = Vec3(0, 0, -radius);
    floor.direction = Vec3::UnitZ();
    Wall mould;
    mould.name = "mould";
    mould.kind = Wall::Kind::cylinder;
    mould.point = Vec3(0.0125, 0.0125, 0.0);
    mould.direction = Vec3::UnitZ();
    mould.radius = 0.0125;
    base.walls = {floor, mould};
    const World one = run_on(base, 1, 80);
    ASSERT_GT(one.contact_candidates(), 2048u);
    ASSERT_GT(one.wall_contacts.size(), 0u);   // walls are touched
    for (int threads : {2, 3}) expect_same_bits(one, run_on(base, threads, 80), threads);
}

TEST(ThreadCount, ClumpsEndInTheSameBitsOnOneTwoAndThreeThreads)
{
    World base = shaken_block(0.999, 0.5);
    for (BallId i = 0; i + 1 < static_cast<BallId>(base.balls.size()); i += 2) {   // FCC basis pairs touch
        const int k = static_cast<int>(base.clumps.size());
        base.clumps.push_back(make_clump(base.balls, {i, i + 1}, k));
    }
    ASSERT_GT(base.clumps.size(), 1000u);
    expect_independent_of_threads(base, 60);
}

TEST(ThreadCount, BurgersBondsEndInTheSameBitsOnOneTwoAndThreeThreads)
{
    World base = shaken_block(1.0, 0.5);
    BondSpec spec;
    spec.law = BondSpec::Law::burgers_bond;
    spec.burgers = MasticBurgers{1e8, 1e4, 1e8, 1e3};   // E1 [Pa], eta1 [Pa s], E2 [Pa], eta2 [Pa s]
    spec.stiffness_ratio = 2.5;
    spec.radius_multiplier = 0.5;
    spec.tensile.value = 1e12;
    spec.shear.value = 1e12;
    ASSERT_GT(bond_close_pairs(base, spec, 1e-9 * radius), 2048u);
    ASSERT_GT(base.burgers_bonds.size(), 2048u);
    expect_independent_of_threads(base, 60);
}

}  // namespace
}  // namespace adem
