// Long sweep of C7.2 (theory.md §7.3): the per-body estimate stays below the true
// limit 2/omega_max of the assembled K, M for many random bonded clusters (with and
// without touching contacts, size ratio up to 10, n and n_bar 1-100, lambda 0.1-1).
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace adem {
namespace {

constexpr double radius = 1e-3;

TEST(TimeStepEstimateLong, BelowTrueLimitForManyRandomClusters)
{
    std::mt19937_64 rng(123457);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double lo = 1e9;
    for (int trial = 0; trial < 400; ++trial) {
        const double ratio = trial % 4 == 0 ? 10.0 : 1.0 + 9.0 * u(rng);
        const bool contacts = trial % 2 == 0;
        std::vector<Vec3> x{Vec3::Zero()};
        std::vector<double> r{radius * (1.0 + (ratio - 1.0) * u(rng))};
        const int n = 2 + trial % 14;
        while (static_cast<int>(x.size()) < n) {
            const double rn = radius * (1.0 + (ratio - 1.0) * u(rng));
            const std::size_t host = static_cast<std::size_t>(u(rng) * x.size()) % x.size();
            const Vec3 dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
            const double gap = contacts && u(rng) < 0.5 ? -1e-6 * radius : 0.02 * radius * u(rng);
            const Vec3 c = x[host] + (r[host] + rn + gap) * dir;
            bool clear = true;
            for (std::size_t j = 0; j < x.size(); ++j)
                if (j != host && (x[j] - c).norm() < r[j] + rn + 0.03 * radius) clear = false;
            if (!clear) continue;
            x.push_back(c);
            r.push_back(rn);
        }
        World w = test::world_from_positions(x, r, test::material(2650.0, 1e8 * std::pow(10.0, u(rng)),
                                                                  std::pow(100.0, u(rng)), 0.5));
        w.ball_ball_law = contacts ? BallBallLaw::linear : BallBallLaw::none;
        bond_close_pairs(w, test::bond_spec(1e9, std::pow(100.0, u(rng)), 0.1 + 0.9 * u(rng), 1e30, 1e30),
                         0.021 * radius);
        if (u(rng) < 0.5) w.balls[0].fixed = true;
        w.settings.dt_fixed = 1e-300;
        prepare(w);
        const double est = estimate_critical_time_step(w).dt;
        const double limit = 2.0 / test::omega_max(test::linear_model(w));
        EXPECT_LE(est, limit) << "trial " << trial;   // Rayleigh bound of theory.md §7.3
        lo = std::min(lo, limit / est);
    }
    std::printf("smallest (2/omega_max)/dt_est = %.3f\n", lo);
}

}  // namespace
}  // namespace adem
