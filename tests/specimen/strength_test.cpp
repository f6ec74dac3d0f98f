// Bond strength sampling (theory.md §2.4, C2.3): truncated normal and Weibull
// moments against closed forms, positivity, reproducible per (seed, pair, stream).
#include "specimen/strength.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_sf_gamma.h>
#include <limits>
#include <vector>

namespace adem {
namespace {

constexpr int n_draws = 400000;   // theory.md §2.4 C2.3: 4e5 draws
constexpr double n_se = 4.5;      // C2.3: within 4.5 standard errors

// Mean, variance and fourth central moment of the distribution actually sampled.
struct Moments {
    double mean, variance, mu4;
};

// Normal(mu, s) truncated to x > 0. Z = (x - mu)/s truncated below at a = -mu/s has raw moments
// m_0 = 1, m_1 = L, m_k = (k - 1) m_{k-2} + a^{k-1} L, with L = phi(a) / (1 - Phi(a)).
Moments truncated_normal(double mu, double s)
{
    const double a = -mu / s;
    const double lambda = gsl_ran_ugaussian_pdf(a) / gsl_cdf_ugaussian_Q(a);
    double m[5] = {1.0, lambda, 0.0, 0.0, 0.0};
    for (int k = 2; k <= 4; ++k) m[k] = (k - 1) * m[k - 2] + std::pow(a, k - 1) * lambda;
    const double c4 = m[4] - 4 * m[3] * m[1] + 6 * m[2] * m[1] * m[1] - 3 * std::pow(m[1], 4);
    return {mu + s * m[1], s * s * (m[2] - m[1] * m[1]), std::pow(s, 4) * c4};
}

// Weibull(k, eta): E x^r = eta^r Gamma(1 + r/k).
Moments weibull(double k, double eta)
{
    double e[5];
    for (int r = 0; r <= 4; ++r) e[r] = std::pow(eta, r) * gsl_sf_gamma(1.0 + r / k);
    const double m = e[1];
    const double c4 = e[4] - 4 * e[3] * m + 6 * e[2] * m * m - 3 * std::pow(m, 4);
    return {m, e[2] - m * m, c4};
}

struct Sample {
    double mean = 0.0, variance = 0.0, min = std::numeric_limits<double>::infinity();
    std::vector<double> x;
};

Sample draw_many(const StrengthDistribution& d, std::uint64_t seed)
{
    Sample s;
    s.x.reserve(n_draws);
    for (int i = 0; i < n_draws; ++i) s.x.push_back(draw_strength(d, seed, i, i + 1, 0));   // a chain of bonds
    double sum = 0.0;
    for (double v : s.x) sum += v;
    s.mean = sum / n_draws;
    double ss = 0.0;
    for (double v : s.x) ss += (v - s.mean) * (v - s.mean);
    s.variance = ss / (n_draws - 1);
    s.min = *std::min_element(s.x.begin(), s.x.end());
    return s;
}

void expect_moments(const StrengthDistribution& d, const Moments& m, const Sample& s)
{
    const double n = n_draws;
    const double se_mean = std::sqrt(m.variance / n);
    // Var of the sample variance: (mu4 - sigma^4 (n - 3)/(n - 1)) / n
    const double se_var = std::sqrt((m.mu4 - m.variance * m.variance * (n - 3) / (n - 1)) / n);
    EXPECT_LT(std::abs(s.mean - m.mean), n_se * se_mean) << "mean " << s.mean << " vs " << m.mean;
    EXPECT_LT(std::abs(s.variance - m.variance), n_se * se_var) << "variance " << s.variance << " vs " << m.variance;
    EXPECT_GT(s.min, 0.0);   // no draw <= 0
    // The library's closed forms agree with the ones derived here (round-off of GSL special functions).
    EXPECT_LT(std::abs(d.expected_mean() - m.mean), 1e-12 * m.mean);
    EXPECT_LT(std::abs(d.expected_variance() - m.variance), 1e-12 * m.variance);
}

TEST(StrengthSampling, TruncatedNormalMeanAndVarianceC23)
{
    for (double ratio : {0.5, 3.3}) {   // mu/s
        StrengthDistribution d;
        d.kind = StrengthDistribution::Kind::normal;
        d.std = 2.0e6;
        d.mean = ratio * d.std;
        const Moments m = truncated_normal(d.mean, d.std);
        const Sample s = draw_many(d, 11);
        SCOPED_TRACE("mu/s = " + std::to_string(ratio));
        expect_moments(d, m, s);
        // theory.md §2.4: the mean exceeds mu; at mu/s = 0.5 by 0.51 s
        EXPECT_GT(m.mean, d.mean);
        if (ratio == 0.5) {
            EXPECT_NEAR((m.mean - d.mean) / d.std, 0.51, 0.005);
        }
    }
}

TEST(StrengthSampling, WeibullMeanVarianceAndScaleQuantileC23)
{
    for (double k : {1.5, 10.0}) {
        StrengthDistribution d;
        d.kind = StrengthDistribution::Kind::weibull;
        d.shape = k;
        d.scale = 3.0e6;
        const Moments m = weibull(k, d.scale);
        const Sample s = draw_many(d, 23);
        SCOPED_TRACE("k = " + std::to_string(k));
        expect_moments(d, m, s);
        // P(x <= eta) = 1 - 1/e for every k; binomial s.e. sqrt(p (1 - p) / n)
        const double p = 1.0 - std::exp(-1.0);
        const double below = double(std::count_if(s.x.begin(), s.x.end(), [&](double v) { return v <= d.scale; }));
        EXPECT_LT(std::abs(below / n_draws - p), n_se * std::sqrt(p * (1 - p) / n_draws));
    }
}

TEST(StrengthSeeding, SameSeedPairAndStreamGiveTheSameDraw)
{
    StrengthDistribution d;
    d.kind = StrengthDistribution::Kind::weibull;
    d.shape = 3.0;
    d.scale = 1e6;
    const double x = draw_strength(d, 7, 3, 9, 0);
    EXPECT_EQ(draw_strength(d, 7, 3, 9, 0), x);   // reproducible per bond, in any order
    EXPECT_NE(draw_strength(d, 7, 3, 10, 0), x);  // another pair
    EXPECT_NE(draw_strength(d, 7, 4, 9, 0), x);
    EXPECT_NE(draw_strength(d, 7, 3, 9, 1), x);   // the other strength of the same bond
    EXPECT_NE(draw_strength(d, 8, 3, 9, 0), x);   // another scene seed
    // Different pairs differ: 2000 bonds, all draws distinct.
    std::vector<double> v;
    for (int a = 0; a < 40; ++a)
        for (int b = a + 1; b <= a + 50; ++b) v.push_back(draw_strength(d, 7, a, b, 0));
    std::sort(v.begin(), v.end());
    EXPECT_EQ(std::adjacent_find(v.begin(), v.end()), v.end());
    // A constant distribution draws its value.
    StrengthDistribution c;
    c.value = 4.2e6;
    EXPECT_EQ(draw_strength(c, 7, 3, 9, 0), 4.2e6);
}

TEST(StrengthCheck, RejectsNonPositiveAndNonFiniteNamingTheField)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double v : {0.0, -1.0, nan, inf}) {
        StrengthDistribution c;
        c.value = v;
        auto probs = c.check("bonds.tensile");
        ASSERT_EQ(probs.size(), 1u);
        EXPECT_EQ(probs[0].field, "bonds.tensile.value");
        StrengthDistribution w;
        w.kind = StrengthDistribution::Kind::weibull;
        w.shape = v;
        w.scale = 1e6;
        probs = w.check("bonds.shear");
        ASSERT_EQ(probs.size(), 1u);
        EXPECT_EQ(probs[0].field, "bonds.shear.shape");
        w.shape = 2.0;
        w.scale = v;
        probs = w.check("bonds.shear");
        ASSERT_EQ(probs.size(), 1u);
        EXPECT_EQ(probs[0].field, "bonds.shear.scale");
        StrengthDistribution n;
        n.kind = StrengthDistribution::Kind::normal;
        n.mean = 1e6;
        n.std = v;
        probs = n.check("bonds.tensile");
        ASSERT_EQ(probs.size(), 1u);
        EXPECT_EQ(probs[0].field, "bonds.tensile.std");
    }
}

}  // namespace
}  // namespace adem
