// Packing of the proposed default specimen: 50 mm x 50 mm mould, cut-off 4.75 mm, solid
// fraction 0.58, with both design gradations [PTF2025] (source in grading_test.cpp).
// Dense jams at this fraction (its growth stalls at ~0.59), SMA stays loose (stalls at
// ~0.593 but relaxes apart at 0.58): both end in equilibrium. ~10 s and ~30 s.
#include "specimen/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace adem {
namespace {

const std::vector<double> sieve_mm = {50, 37.5, 25, 19, 12.5, 9.5, 4.75, 2.36, 0.6, 0.3, 0.075};
const std::vector<double> dense_pct = {100, 100, 100, 100, 99, 90, 64, 41, 21, 16, 6.6};
const std::vector<double> sma_pct = {100, 100, 100, 100, 90, 61, 26, 21, 15, 13, 9};

void pack_default(const std::vector<double>& pct, bool jammed)
{
    PackingSpec s;
    for (double x : sieve_mm) s.grading.sieve_m.push_back(1e-3 * x);
    s.grading.passing = pct;
    s.grading.cutoff_m = 4.75e-3;
    s.mould_diameter_m = 50e-3;
    s.mould_height_m = 50e-3;
    s.solid_fraction = 0.58;
    s.seed = 1;
    s.material = {"aggregate", 2650.0, 1e9, 2.5, 0.5};
    PackingReport r;
    const World w = pack_specimen(s, r);
    const double v_mould = std::numbers::pi / 4.0 * 50e-3 * 50e-3 * 50e-3;
    // stratified draw: within half a particle of the last interval (4.75-9.5 mm), grading.hpp
    EXPECT_LE(std::abs(r.solid_fraction - 0.58), 0.5 * sphere_volume(9.5e-3) / v_mould);
    EXPECT_EQ(r.particles, sample_diameters(s.grading, 0.58 * v_mould, 1).size());
    EXPECT_LT(r.unbalanced_ratio, s.equilibrium_ratio);
    EXPECT_LT(r.mean_overlap_over_radius, 0.01);   // U_n << R for seed Eq. 1, packing_test.cpp
    if (jammed) EXPECT_GT(r.touching_contacts, r.particles);
    else EXPECT_EQ(r.touching_contacts, 0u);
    for (const Ball& b : w.balls)
        for (const Wall& wl : w.walls) {
            double h;
            Vec3 n;
            wl.surface(b.position, h, n);
            EXPECT_GT(h - b.radius, -0.05 * b.radius);   // largest of ~1e3 contacts: ~ln(1e3) x mean
        }
    std::cout << r.particles << " balls, phi " << r.solid_fraction << ", ratio " << r.unbalanced_ratio
              << ", mean overlap/R " << r.mean_overlap_over_radius << ", touching " << r.touching_contacts << ", "
              << r.steps << " steps, " << r.seconds << " s\n";
}

TEST(PackingDefaultSpecimen, DenseJams) { pack_default(dense_pct, true); }
TEST(PackingDefaultSpecimen, SmaLoose) { pack_default(sma_pct, false); }

}  // namespace
}  // namespace adem
