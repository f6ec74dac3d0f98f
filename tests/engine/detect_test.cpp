// Neighbour list (detect/) and thread-count independence (engine/step.cpp: pair slots summed in
// pair order).
#include "support/world_support.hpp"

#include "detect/neighbour_list.hpp"
#include "specimen/lattice.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace adem {
namespace {

constexpr double radius = 1e-3;

std::vector<std::pair<BallId, BallId>> brute_force(const std::vector<Ball>& balls, double skin)
{
    std::vector<std::pair<BallId, BallId>> out;
    for (BallId a = 0; a < static_cast<BallId>(balls.size()); ++a)
        for (BallId b = a + 1; b < static_cast<BallId>(balls.size()); ++b) {
            const double reach = balls[a].radius + balls[b].radius + skin;
            if ((balls[b].position - balls[a].position).squaredNorm() < reach * reach) out.emplace_back(a, b);
        }
    return out;
}

// The cell grid must find exactly the pairs an O(N^2) search finds, including across
// a size ratio of 10 (cell edge from the largest diameter) and in sparse, clustered sets.
TEST(DetectNeighbourList, EqualsBruteForceWithSizeRatioTen)
{
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int total_pairs = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const int n = 50 + 40 * trial;
        const double box = radius * (8.0 + 2.0 * trial) * (trial % 3 == 2 ? 10.0 : 1.0);   // last: sparse
        std::vector<Ball> balls;
        for (int i = 0; i < n; ++i) {
            const double r = radius * (trial % 2 ? 1.0 + 9.0 * u(rng) : (u(rng) < 0.1 ? 10.0 : 1.0));
            balls.push_back(make_ball(Vec3(u(rng), u(rng), u(rng)) * box, r, 2650.0, 0));
        }
        for (double skin : {0.0, 0.1 * radius, 2.0 * radius}) {
            const auto got = find_close_pairs(balls, skin);
            const auto want = brute_force(balls, skin);
            EXPECT_EQ(got, want) << "trial " << trial << " skin " << skin;
            total_pairs += static_cast<int>(want.size());
        }
    }
    EXPECT_GT(total_pairs, 1000);   // the comparison is not vacuous
}

// A bonded FCC block with contacts, random velocities and gravity: the same run on 1 and
// 2 threads must give bitwise identical states (results are summed in pair order).
TEST(DetectThreads, BondedBlockIsBitwiseIdenticalOnOneAndTwoThreads)
{
    const double a = 2.0 * std::sqrt(2.0) * radius;   // FCC constant: nearest distance 2R
    const std::vector<Vec3> x = fcc_lattice(a, Eigen::Vector3i(5, 5, 5), Vec3::Zero());
    World base = test::world_from_positions(x, radius, test::material(2650.0, 1e8, 2.5, 0.5));
    const std::size_t n_bonds = bond_close_pairs(base, test::bond_spec(1e8, 2.5, 0.5, 2e4, 2e4), 1e-9 * radius);
    ASSERT_GT(n_bonds, 2048u);   // above the force loop's parallel threshold
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 5e-2);
    for (Ball& b : base.balls) {
        b.velocity = Vec3(g(rng), g(rng), g(rng));
        b.spin = Vec3(g(rng), g(rng), g(rng)) / radius;
    }
    base.settings.gravity = Vec3(0, 0, -9.81);
    base.settings.local_damping = 0.3;
    World one = base, two = base;
    one.settings.threads = 1;
    two.settings.threads = 2;
    test::prepare_at_fraction(one, 0.5);
    test::prepare_at_fraction(two, 0.5);
    for (int n = 0; n < 120; ++n) {
        advance(one);
        advance(two);
    }
    ASSERT_GT(one.breakages.size(), 0u);   // the run exercises breakage too
    EXPECT_EQ(one.breakages.size(), two.breakages.size());
    EXPECT_EQ(one.bonds.size(), two.bonds.size());
    for (std::size_t i = 0; i < one.balls.size(); ++i) {
        EXPECT_EQ(std::memcmp(one.balls[i].position.data(), two.balls[i].position.data(), sizeof(Vec3)), 0) << i;
        EXPECT_EQ(std::memcmp(one.balls[i].velocity.data(), two.balls[i].velocity.data(), sizeof(Vec3)), 0) << i;
        EXPECT_EQ(std::memcmp(one.balls[i].spin.data(), two.balls[i].spin.data(), sizeof(Vec3)), 0) << i;
    }
    EXPECT_EQ(std::memcmp(&one.energy, &two.energy, sizeof(EnergyLedger)), 0);
}

}  // namespace
}  // namespace adem
