// Grading: checks of a sieve analysis, and particle diameters drawn from it by mass.
//
// Test data: design gradations of FHWA Turner-Fairbank Pavement Testing Facility
// mixtures, sheet "Gradation" of Data.xlsx in the public repository
// TFHRC-ABML/Pub_TRB_PolymerModified_PTF (GPL-3.0 licence file) [PTF2025]:
// dense = 9.5 mm nominal dense-graded mixture (lanes 1, 3, 4), sma = stone matrix asphalt (lane 2).
#include "specimen/grading.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace adem {
namespace {

const std::vector<double> sieve_mm = {50, 37.5, 25, 19, 12.5, 9.5, 4.75, 2.36, 0.6, 0.3, 0.075};   // [PTF2025]
const std::vector<double> dense_pct = {100, 100, 100, 100, 99, 90, 64, 41, 21, 16, 6.6};           // [PTF2025]
const std::vector<double> sma_pct = {100, 100, 100, 100, 90, 61, 26, 21, 15, 13, 9};               // [PTF2025]

Grading grading(const std::vector<double>& pct, double cutoff_m)
{
    Grading g;
    for (double d : sieve_mm) g.sieve_m.push_back(1e-3 * d);
    g.passing = pct;
    g.cutoff_m = cutoff_m;
    return g;
}

double volume_of(const std::vector<double>& d, double lo, double hi)   // particles with lo <= d < hi
{
    double v = 0.0;
    for (double x : d)
        if (x >= lo && x < hi) v += sphere_volume(x);
    return v;
}

double total_volume(const std::vector<double>& d) { return volume_of(d, 0.0, 1.0); }

// The stratified draw (grading.hpp) leaves each cumulative target within half its last
// particle, and that particle is at most the interval's top size: so the realised mass
// of interval k is off by at most (v(d_hi,k) + v(d_hi,k-1))/2 (carry in and out).
// An independent (unstratified) draw would be off by ~sqrt(N_k) particles instead.
TEST(GradingSample, DenseMassPerIntervalWithinOneParticle)
{
    const double v_target = 2e-4;   // m^3: ~2.5e4 particles above 2.36 mm
    const Grading g = grading(dense_pct, 2.36e-3);
    const std::vector<double> d = sample_diameters(g, v_target, 7);
    // Intervals above the cut-off 2.36 mm (41 % passing): delta P / (100 - 41), by hand.
    const std::vector<double> hi = {19e-3, 12.5e-3, 9.5e-3, 4.75e-3}, lo = {12.5e-3, 9.5e-3, 4.75e-3, 2.36e-3};
    const std::vector<double> fraction = {1.0 / 59, 9.0 / 59, 26.0 / 59, 23.0 / 59};
    for (std::size_t k = 0; k < hi.size(); ++k) {
        const double bound = 0.5 * (sphere_volume(hi[k]) + (k ? sphere_volume(hi[k - 1]) : 0.0));
        EXPECT_LE(std::abs(volume_of(d, lo[k], hi[k]) - fraction[k] * v_target), bound) << "interval " << k;
    }
    EXPECT_LE(std::abs(total_volume(d) - v_target), 0.5 * sphere_volume(4.75e-3));
    EXPECT_LE(d.front(), 19e-3);   // top size: smallest sieve passing 100 %
    EXPECT_GE(d.back(), 2.36e-3);
    EXPECT_TRUE(std::is_sorted(d.begin(), d.end(), std::greater<>()));
}

// Realised passing P_r(d) = P_cut + (100 - P_cut) V(< d) / V at every sieve above a
// cut-off inside an interval (SMA, 1 mm between 0.6 and 2.36 mm, P_cut linear in log d).
// Bound: above-sieve carry c_k and total carry c_f give |dP| <= (100 - P_cut)(|c_k| + |c_f|)/(V - |c_f|).
TEST(GradingSample, SmaPassingCurveMatchesAtSieves)
{
    const double cut = 1e-3, v_target = 2e-5;
    const Grading g = grading(sma_pct, cut);
    const double p_cut = 15.0 + std::log(cut / 0.6e-3) / std::log(2.36 / 0.6) * (21.0 - 15.0);
    EXPECT_NEAR(passing_at(g, cut), p_cut, 1e-12);
    const std::vector<double> d = sample_diameters(g, v_target, 11);
    const double v = total_volume(d);
    const double c_f = 0.5 * sphere_volume(2.36e-3);
    for (std::size_t k = 3; k <= 7; ++k) {   // 19 ... 2.36 mm
        const double dk = 1e-3 * sieve_mm[k];
        const double realised = p_cut + (100.0 - p_cut) * volume_of(d, 0.0, dk) / v;
        const double c_k = 0.5 * sphere_volume(1e-3 * sieve_mm[k - 1]);
        EXPECT_LE(std::abs(realised - sma_pct[k]), (100.0 - p_cut) * (c_k + c_f) / (v_target - c_f))
            << "sieve " << sieve_mm[k] << " mm";
    }
}

// Inside [a, b] the mass is uniform in log d (grading.hpp): half of it lies below
// sqrt(a b). Ratio estimator R = sum v 1[d < g] / sum v over N draws of p(d) ~ d^-4:
// sd(R) = sqrt(E[v^2] / (4 N)) / E[v], with E[d^3] = 3 ln(b/a)/(a^-3 - b^-3) and
// E[d^6] = (b^3 - a^3)/(a^-3 - b^-3); tolerance 4 sd plus the last particle's share.
TEST(GradingSample, MassUniformInLogDiameterInsideInterval)
{
    const Grading g = grading(dense_pct, 0.6e-3);
    const std::vector<double> d = sample_diameters(g, 5e-4, 3);
    const std::vector<double> hi = {9.5e-3, 4.75e-3, 2.36e-3}, lo = {4.75e-3, 2.36e-3, 0.6e-3};
    for (std::size_t k = 0; k < hi.size(); ++k) {
        const double a = lo[k], b = hi[k], mid = std::sqrt(a * b);
        const double n = static_cast<double>(std::count_if(d.begin(), d.end(), [&](double x) { return x >= a && x < b; }));
        const double ia = std::pow(a, -3), ib = std::pow(b, -3);
        const double e3 = 3.0 * std::log(b / a) / (ia - ib), e6 = (b * b * b - a * a * a) / (ia - ib);
        const double sd = std::sqrt(e6 / (4.0 * n)) / e3;
        const double m = volume_of(d, a, b);
        const double r = volume_of(d, a, mid) / m;
        EXPECT_GT(n, 500.0) << k;   // enough draws for the normal approximation
        EXPECT_LE(std::abs(r - 0.5), 4.0 * sd + sphere_volume(b) / m) << "interval " << k << ", sd " << sd;
    }
}

TEST(GradingSample, DeterministicFromSeedAndOrderOfInput)
{
    const Grading g = grading(dense_pct, 4.75e-3);
    const std::vector<double> a = sample_diameters(g, 1e-5, 42);
    EXPECT_EQ(a, sample_diameters(g, 1e-5, 42));   // bit-identical
    EXPECT_NE(a, sample_diameters(g, 1e-5, 43));
    Grading shuffled = g;   // any order given
    std::reverse(shuffled.sieve_m.begin(), shuffled.sieve_m.end());
    std::reverse(shuffled.passing.begin(), shuffled.passing.end());
    std::swap(shuffled.sieve_m[2], shuffled.sieve_m[7]);
    std::swap(shuffled.passing[2], shuffled.passing[7]);
    EXPECT_TRUE(check(shuffled, "g").empty());
    EXPECT_EQ(a, sample_diameters(shuffled, 1e-5, 42));
    EXPECT_DOUBLE_EQ(top_size(shuffled), 19e-3);
}

// Each bad input gives exactly one problem naming its field.
void expect_one(const Grading& g, const std::string& field, const std::string& says = "")
{
    const std::vector<Problem> p = check(g, "g");
    ASSERT_EQ(p.size(), 1u) << field;
    EXPECT_EQ(p[0].field, field);
    EXPECT_NE(p[0].allowed.find(says), std::string::npos) << p[0].allowed;
}

TEST(GradingCheck, EachBadInputNamesItsField)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const Grading good = grading(dense_pct, 2.36e-3);
    EXPECT_TRUE(check(good, "g").empty());
    auto with = [&](auto edit) { Grading g = good; edit(g); return g; };
    expect_one(with([](Grading& g) { g.sieve_m[5] = 0.0; }), "g.sieve_m[5]", "> 0");
    expect_one(with([](Grading& g) { g.sieve_m[5] = -1e-3; }), "g.sieve_m[5]", "> 0");
    expect_one(with([&](Grading& g) { g.sieve_m[0] = inf; }), "g.sieve_m[0]", "finite");
    expect_one(with([&](Grading& g) { g.sieve_m[6] = nan; }), "g.sieve_m[6]", "finite");
    expect_one(with([](Grading& g) { g.sieve_m[6] = 9.5e-3; }), "g.sieve_m[6]", "distinct");
    expect_one(with([](Grading& g) { g.passing[6] = 101.0; }), "g.passing[6]", "[0, 100]");
    expect_one(with([](Grading& g) { g.passing[10] = -1.0; }), "g.passing[10]", "[0, 100]");
    expect_one(with([&](Grading& g) { g.passing[8] = nan; }), "g.passing[8]", "[0, 100]");
    // 4.75 mm passing more than 9.5 mm: the pair is named
    expect_one(with([](Grading& g) { g.passing[6] = 95.0; }), "g.passing[6]", "g.sieve_m[5] = 0.0095");
    expect_one(with([](Grading& g) { g.passing.pop_back(); }), "g.passing", "one value per sieve");
    // largest sieve below 100 %: the top size is undefined
    expect_one(with([](Grading& g) {
        g.sieve_m.erase(g.sieve_m.begin(), g.sieve_m.begin() + 4);
        g.passing.erase(g.passing.begin(), g.passing.begin() + 4);
    }), "g.passing[0]", "100 at the largest sieve");
    expect_one(with([](Grading& g) { g.cutoff_m = 0.0; }), "g.cutoff_m", "> 0");
    expect_one(with([&](Grading& g) { g.cutoff_m = nan; }), "g.cutoff_m", "> 0");
    expect_one(with([](Grading& g) { g.cutoff_m = 50e-3; }), "g.cutoff_m", "below the largest sieve");
    expect_one(with([](Grading& g) { g.cutoff_m = 0.05e-3; }), "g.cutoff_m", "smallest sieve");
    expect_one(with([](Grading& g) { g.cutoff_m = 30e-3; }), "g.cutoff_m", "100 % passes");   // between 100 % sieves
    expect_one(with([](Grading& g) { g.sieve_m = {19e-3, 1e-3}; g.passing = {100, 10}; g.cutoff_m = 5e-3; }),
               "g.cutoff_m", "at least two sieves");
    expect_one(with([](Grading& g) { g.sieve_m = {19e-3}; g.passing = {100}; }), "g.sieve_m", "at least two");
}

TEST(GradingCheck, SampleRefusesBadInput)
{
    Grading g = grading(dense_pct, 2.36e-3);
    EXPECT_THROW(sample_diameters(g, 0.0, 1), InputError);
    EXPECT_THROW(sample_diameters(g, std::numeric_limits<double>::quiet_NaN(), 1), InputError);
    g.passing[6] = 95.0;
    EXPECT_THROW(sample_diameters(g, 1e-5, 1), InputError);
}

}  // namespace
}  // namespace adem
