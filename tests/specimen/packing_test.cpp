// Packing: a graded specimen in a cylindrical mould by radius expansion (specimen/packing.hpp).
// Small specimen: 30 mm x 30 mm mould, dense grading above 4.75 mm (~60 balls, < 1 s each).
#include "specimen/packing.hpp"

#include "engine/step.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>

namespace adem {
namespace {

// Design gradation [PTF2025] (dense graded); source in tests/specimen/grading_test.cpp.
const std::vector<double> sieve_mm = {50, 37.5, 25, 19, 12.5, 9.5, 4.75, 2.36, 0.6, 0.3, 0.075};
const std::vector<double> dense_pct = {100, 100, 100, 100, 99, 90, 64, 41, 21, 16, 6.6};

PackingSpec spec(const std::vector<double>& pct, double cutoff, double d, double h, double phi, std::uint64_t seed = 1)
{
    PackingSpec s;
    for (double x : sieve_mm) s.grading.sieve_m.push_back(1e-3 * x);
    s.grading.passing = pct;
    s.grading.cutoff_m = cutoff;
    s.mould_diameter_m = d;
    s.mould_height_m = h;
    s.solid_fraction = phi;
    s.seed = seed;
    s.material = {"aggregate", 2650.0, 1e9, 2.5, 0.5};
    s.wall_friction = 0.3;
    return s;
}

PackingSpec small(double phi, std::uint64_t seed = 1) { return spec(dense_pct, 4.75e-3, 30e-3, 30e-3, phi, seed); }

double mould_volume(const PackingSpec& s) { return std::numbers::pi / 4.0 * s.mould_diameter_m * s.mould_diameter_m * s.mould_height_m; }

// Smallest (h - R) of any ball against any wall: < 0 is a penetration [m], and per radius.
double worst_wall_gap_over_radius(const World& w)
{
    double worst = 1e300;
    for (const Ball& b : w.balls)
        for (const Wall& wl : w.walls) {
            double h;
            Vec3 n;
            wl.surface(b.position, h, n);
            worst = std::min(worst, (h - b.radius) / b.radius);
        }
    return worst;
}

double worst_pair_gap_over_radius(const World& w)   // all pairs: a few dozen balls
{
    double worst = 1e300;
    for (std::size_t i = 0; i < w.balls.size(); ++i)
        for (std::size_t j = i + 1; j < w.balls.size(); ++j) {
            const Ball& a = w.balls[i];
            const Ball& b = w.balls[j];
            worst = std::min(worst, ((b.position - a.position).norm() - a.radius - b.radius) / std::min(a.radius, b.radius));
        }
    return worst;
}

// The stratified draw ends within half a particle of the target (grading.hpp); the last
// interval filled is 4.75-9.5 mm, so |phi - target| <= v(9.5 mm) / 2 / V_mould. The
// balls are at full size at the end, so the fraction is exactly that of the drawn sizes.
void expect_solid_fraction(const PackingSpec& s, const PackingReport& r, const World& w)
{
    double v = 0.0;
    for (const Ball& b : w.balls) v += 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    EXPECT_NEAR(v / mould_volume(s), r.solid_fraction, 1e-12);
    EXPECT_LE(std::abs(r.solid_fraction - s.solid_fraction), 0.5 * sphere_volume(9.5e-3) / mould_volume(s));
}

// Below the jamming fraction the specimen relaxes until no contact touches: the ratio is
// 0 by definition (no force anywhere), no ball overlaps another or a wall.
TEST(PackingLoose, ReachesFractionWithoutOverlap)
{
    const PackingSpec s = small(0.45);
    PackingReport r;
    const World w = pack_specimen(s, r);
    expect_solid_fraction(s, r, w);
    EXPECT_EQ(r.unbalanced_ratio, 0.0);
    EXPECT_EQ(r.mean_overlap_over_radius, 0.0);
    EXPECT_EQ(r.touching_contacts, 0u);
    EXPECT_GE(worst_wall_gap_over_radius(w), 0.0);
    EXPECT_GE(worst_pair_gap_over_radius(w), 0.0);
    // particle count and sizes: those the grading draws for phi x V_mould, largest first
    const std::vector<double> d = sample_diameters(s.grading, s.solid_fraction * mould_volume(s), s.seed);
    ASSERT_EQ(r.particles, d.size());
    ASSERT_EQ(w.balls.size(), d.size());
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(w.balls[i].radius, 0.5 * d[i]) << i;
    EXPECT_EQ(r.largest_d, d.front());
    EXPECT_EQ(r.smallest_d, d.back());
    std::cout << "loose: " << r.particles << " balls, phi " << r.solid_fraction << ", " << r.steps << " steps, "
              << r.seconds << " s\n";
}

// Just above this specimen's jamming fraction (0.54, seed 1, from a scan of 0.52-0.56:
// loose up to 0.53, stalled from 0.55; frictionless jamming leaves a narrow band) the
// contacts carry load in equilibrium. Mean overlap < 1 % of R: the linear law of seed
// Eq. 1 holds for U_n << R, and the lens volumes then change the solid fraction by
// < 1e-4. A wall penetration < 5 % of R: the largest of ~100 contact forces of an
// exponential-tailed distribution is ~ln(100) ~ 5 times the mean.
TEST(PackingProgress, ShowsOneLineRewrittenInPlace)
{
    PackingSpec s = small(0.45);
    std::ostringstream out;
    s.progress = &out;
    PackingReport r;
    pack_specimen(s, r);
    const std::string text = out.str();
    // core/progress.hpp: step, simulated time and what the packing has reached, on one line.
    EXPECT_EQ(text.rfind("\rpacking: step ", 0), 0u) << text;
    EXPECT_NE(text.find(", t = "), std::string::npos) << text;
    EXPECT_NE(text.find("solid fraction"), std::string::npos) << text;
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
}

TEST(PackingJammed, EquilibriumWithSmallOverlaps)
{
    const PackingSpec s = small(0.54);
    PackingReport r;
    World w = pack_specimen(s, r);
    expect_solid_fraction(s, r, w);
    EXPECT_GT(r.unbalanced_ratio, 0.0);   // jammed: contacts touch
    EXPECT_GT(r.touching_contacts, r.particles);
    EXPECT_LT(r.unbalanced_ratio, s.equilibrium_ratio);
    EXPECT_GT(r.mean_overlap_over_radius, 0.0);
    EXPECT_LT(r.mean_overlap_over_radius, 0.01);
    EXPECT_GT(worst_wall_gap_over_radius(w), -0.05);
    EXPECT_GT(worst_pair_gap_over_radius(w), -0.05);
    // Hand-over: mass of the final radius, pair springs of the final radii (seed Eq. 1,
    // k_n = 4 R E_c in series) and the specimen's friction, dt within the estimate.
    for (const Ball& b : w.balls)
        EXPECT_NEAR(b.mass, 2650.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3), 1e-14 * b.mass);
    for (const auto& c : w.contacts) {
        const double ka = 4.0 * w.balls[c.a].radius * 1e9, kb = 4.0 * w.balls[c.b].radius * 1e9;
        EXPECT_NEAR(c.params.k_n, ka * kb / (ka + kb), 1e-12 * c.params.k_n);
        EXPECT_EQ(c.params.mu, 0.5);
    }
    for (const auto& c : w.wall_contacts) {
        EXPECT_NEAR(c.params.k_n, 4.0 * w.balls[c.ball].radius * 1e9, 1e-12 * c.params.k_n);   // rigid wall
        EXPECT_EQ(c.params.mu, 0.3);
    }
    EXPECT_LE(w.settings.dt, estimate_critical_time_step(w).dt);
    // At rest in equilibrium, with friction now on: 1000 steps move no ball by more
    // than the mean overlap scale (1 % of the smallest radius).
    std::vector<Vec3> x0;
    for (const Ball& b : w.balls) x0.push_back(b.position);
    prepare(w);
    for (int k = 0; k < 1000; ++k) advance(w);
    for (std::size_t i = 0; i < x0.size(); ++i)
        EXPECT_LT((w.balls[i].position - x0[i]).norm(), 0.01 * 0.5 * r.smallest_d) << i;
    std::cout << "jammed: " << r.particles << " balls, phi " << r.solid_fraction << ", ratio " << r.unbalanced_ratio
              << ", mean overlap/R " << r.mean_overlap_over_radius << ", " << r.steps << " steps, " << r.seconds << " s\n";
}

TEST(PackingSeed, SameSeedSamePositionsOtherSeedDiffers)
{
    PackingReport r;
    const World a = pack_specimen(small(0.45, 5), r);
    const World b = pack_specimen(small(0.45, 5), r);
    const World c = pack_specimen(small(0.45, 6), r);
    ASSERT_EQ(a.balls.size(), b.balls.size());
    for (std::size_t i = 0; i < a.balls.size(); ++i) {
        EXPECT_EQ(a.balls[i].position, b.balls[i].position) << i;   // bit-identical
        EXPECT_EQ(a.balls[i].radius, b.balls[i].radius) << i;
    }
    bool differs = a.balls.size() != c.balls.size();
    for (std::size_t i = 0; i < std::min(a.balls.size(), c.balls.size()); ++i)
        differs = differs || a.balls[i].position != c.balls[i].position;
    EXPECT_TRUE(differs);
}

// Far above the jamming fraction (0.65 against ~0.54 here) the growth stalls in
// equilibrium with overlaps held above max_mean_overlap / 2: a clear runtime error.
TEST(PackingUnreachable, StallsWithMessage)
{
    PackingReport r;
    try {
        pack_specimen(small(0.65), r);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("growth stalled"), std::string::npos) << e.what();
    }
}

void expect_one(const PackingSpec& s, const std::string& field, const std::string& says)
{
    const std::vector<Problem> p = check(s, "p");
    ASSERT_EQ(p.size(), 1u) << field;
    EXPECT_EQ(p[0].field, field);
    EXPECT_NE(p[0].allowed.find(says), std::string::npos) << p[0].allowed;
}

TEST(PackingCheck, EachBadInputNamesItsField)
{
    const double nan = std::nan("");
    EXPECT_TRUE(check(small(0.5), "p").empty());
    auto with = [](auto edit) { PackingSpec s = small(0.5); edit(s); return s; };
    // top size of the dense grading: 19 mm (smallest sieve passing 100 %)
    expect_one(with([](PackingSpec& s) { s.mould_diameter_m = 19e-3; }), "p.mould_diameter_m", "top size 0.019");
    expect_one(with([](PackingSpec& s) { s.mould_height_m = 18e-3; }), "p.mould_height_m", "top size 0.019");
    expect_one(with([](PackingSpec& s) { s.mould_height_m = -1.0; }), "p.mould_height_m", "> 0");
    expect_one(with([](PackingSpec& s) { s.solid_fraction = 0.0; }), "p.solid_fraction", "(0, 0.7]");
    expect_one(with([](PackingSpec& s) { s.solid_fraction = 0.71; }), "p.solid_fraction", "(0, 0.7]");
    expect_one(with([&](PackingSpec& s) { s.solid_fraction = nan; }), "p.solid_fraction", "(0, 0.7]");
    expect_one(with([](PackingSpec& s) { s.material.density = 0.0; }), "p.material.density", "> 0");
    expect_one(with([](PackingSpec& s) { s.material.contact_modulus = -1.0; }), "p.material.contact_modulus", "> 0");
    expect_one(with([](PackingSpec& s) { s.material.stiffness_ratio = 0.0; }), "p.material.stiffness_ratio", "> 0");
    expect_one(with([](PackingSpec& s) { s.material.friction = -0.1; }), "p.material.friction", ">= 0");
    expect_one(with([](PackingSpec& s) { s.wall_stiffness = 0.0; }), "p.wall_stiffness", "> 0");
    expect_one(with([](PackingSpec& s) { s.wall_friction = -1.0; }), "p.wall_friction", ">= 0");
    expect_one(with([&](PackingSpec& s) { s.friction_during_packing = nan; }), "p.friction_during_packing", ">= 0");
    expect_one(with([](PackingSpec& s) { s.equilibrium_ratio = 0.0; }), "p.equilibrium_ratio", "(0, 1)");
    expect_one(with([](PackingSpec& s) { s.initial_radius_factor = 1.5; }), "p.initial_radius_factor", "(0, 1]");
    expect_one(with([](PackingSpec& s) { s.local_damping = 1.0; }), "p.local_damping", "[0, 1)");
    expect_one(with([](PackingSpec& s) { s.dt_safety = 0.0; }), "p.dt_safety", "(0, 1]");
    expect_one(with([](PackingSpec& s) { s.growth_steps = 0.5; }), "p.growth_steps", ">= 1");
    expect_one(with([](PackingSpec& s) { s.max_mean_overlap = 0.2; }), "p.max_mean_overlap", "(0, 0.1]");
    expect_one(with([](PackingSpec& s) { s.max_steps = 0; }), "p.max_steps", "> 0");
    expect_one(with([](PackingSpec& s) { s.placement_attempts = 0; }), "p.placement_attempts", "> 0");
    expect_one(with([](PackingSpec& s) { s.grading.cutoff_m = 0.0; }), "p.grading.cutoff_m", "> 0");
    PackingReport r;
    EXPECT_THROW(pack_specimen(with([](PackingSpec& s) { s.mould_diameter_m = 10e-3; }), r), InputError);
}

// Placement that cannot succeed (initial size = full size at a fraction far above random
// sequential addition's ~0.38) fails after the bounded number of tries, naming the ball.
TEST(PackingPlacement, BoundedAttemptsFailClearly)
{
    PackingSpec s = small(0.6);
    s.initial_radius_factor = 1.0;
    s.placement_attempts = 200;
    PackingReport r;
    try {
        pack_specimen(s, r);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("could not place ball"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace adem
