// Long sweep of C4.8 (theory.md §4, §7.4): dynamic relaxation of bonded cantilevers in
// the 3-D engine over lambda, n_bar and N up to 20. Label "long" (ctest -L long).
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace adem {
namespace {

constexpr double radius = 1e-3;

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

TEST(BeamRelaxationLong, SweepLambdaStiffnessRatioAndLength)
{
    const Material mat = test::material(2650.0, 1e7, 2.5, 0.5);   // see beam_test.cpp on E_c
    for (int n_balls : {3, 10, 20})
        for (double lambda : {0.25, 1.0})
            for (double n_bar : {1.0, 100.0}) {
                World w = test::bonded_chain(n_balls, radius, mat, test::bond_spec(1e9, n_bar, lambda, 1e30, 1e30));
                const ParallelBond::Params& b = w.bonds.front().params;
                const int m = n_balls - 1;
                const double kb = b.k_n * b.inertia, ks = b.k_s * b.area;
                const double compliance = radius * radius * m * (4.0 * m * m - 1.0) / (3.0 * kb) + m / ks;   // §4.2
                const double p = 1e-3 * 2.0 * radius * m / compliance;   // delta/L = 1e-3
                w.balls[n_balls - 1].applied_force = Vec3(0.0, p, 0.0);
                w.settings.local_damping = 0.7;
                test::prepare_at_fraction(w, 0.8);
                double last = 0.0;
                for (int chunk = 0; chunk < 2000; ++chunk) {
                    for (int k = 0; k < 500; ++k) advance(w);
                    const double y = w.balls[n_balls - 1].position.y();
                    if (chunk > 4 && std::abs(y - last) < 1e-9 * std::abs(y)) break;
                    last = y;
                }
                SCOPED_TRACE(testing::Message() << "N=" << n_balls << " lambda=" << lambda << " n_bar=" << n_bar
                                                << " steps=" << w.step);
                // theory.md §4.4 C4.8: 1e-3 for delta/L <= 1e-3
                EXPECT_LE(rel(w.balls[n_balls - 1].position.y(), p * compliance), 1e-3);
                EXPECT_LE(rel(w.bonds.front().state.moment_s.norm(), p * radius * (2.0 * n_balls - 3.0)), 1e-3);
            }
}

}  // namespace
}  // namespace adem
