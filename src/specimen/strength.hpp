// specimen/strength.hpp -- bond strengths drawn once per bond (theory.md §2.4).
//
// constant; normal (mean, std) truncated to > 0 by redrawing; Weibull (shape k,
// scale eta), P(x <= X) = 1 - exp(-(X/eta)^k). Each bond's draw is seeded from
// (scene seed, pair, which strength), so it does not depend on the other bonds
// or on the order they were made in.
#pragma once
#include "core/check.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace adem {

struct StrengthDistribution {
    enum class Kind { constant, normal, weibull };
    Kind kind = Kind::constant;
    double value = 0.0;   // constant strength            [Pa]
    double mean = 0.0;    // normal: mean before truncation [Pa]
    double std = 0.0;     // normal: standard deviation      [Pa]
    double shape = 0.0;   // Weibull k                       [-]
    double scale = 0.0;   // Weibull eta                     [Pa]

    std::vector<Problem> check(const std::string& field) const;
    // Closed-form mean and variance of the distribution actually sampled (§2.4).
    double expected_mean() const;
    double expected_variance() const;
};

// One draw for the bond (a, b); `stream` separates the tensile (0) and shear (1) draws.
double draw_strength(const StrengthDistribution& d, std::uint64_t seed, std::int64_t a,
                     std::int64_t b, int stream);

}  // namespace adem
