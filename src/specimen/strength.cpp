#include "specimen/strength.hpp"

#include "core/random.hpp"

#include <cmath>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_gamma.h>
#include <memory>
#include <numbers>

namespace adem {

double draw_strength(const StrengthDistribution& d, std::uint64_t seed, std::int64_t a,
                     std::int64_t b, int stream)
{
    if (d.kind == StrengthDistribution::Kind::constant) return d.value;
    const std::uint64_t s =
        splitmix64(splitmix64(splitmix64(seed) ^ std::uint64_t(a)) ^ std::uint64_t(b)) ^ std::uint64_t(stream);
    const GslHandle<gsl_rng> rng = seeded_rng(gsl_rng_taus2, splitmix64(s));   // taus2: cheap to seed per bond
    if (d.kind == StrengthDistribution::Kind::normal) {
        double x;
        do x = d.mean + gsl_ran_gaussian(rng.get(), d.std);   // truncated to > 0 by redrawing
        while (!(x > 0.0));
        return x;
    }
    double x;
    do x = gsl_ran_weibull(rng.get(), d.scale, d.shape);   // x = eta (-ln U)^(1/k)
    while (!(x > 0.0));
    return x;
}

double StrengthDistribution::expected_mean() const
{
    switch (kind) {
    case Kind::constant: return value;
    case Kind::normal: {   // theory.md §2.4: mean + s Lambda
        const double a = -mean / std;
        const double lambda = gsl_ran_ugaussian_pdf(a) / gsl_cdf_ugaussian_Q(a);
        return mean + std * lambda;
    }
    case Kind::weibull: return scale * gsl_sf_gamma(1.0 + 1.0 / shape);
    }
    return 0.0;
}

double StrengthDistribution::expected_variance() const
{
    switch (kind) {
    case Kind::constant: return 0.0;
    case Kind::normal: {   // theory.md §2.4: s^2 (1 + a Lambda - Lambda^2)
        const double a = -mean / std;
        const double lambda = gsl_ran_ugaussian_pdf(a) / gsl_cdf_ugaussian_Q(a);
        return std * std * (1.0 + a * lambda - lambda * lambda);
    }
    case Kind::weibull: {
        const double g1 = gsl_sf_gamma(1.0 + 1.0 / shape);
        return scale * scale * (gsl_sf_gamma(1.0 + 2.0 / shape) - g1 * g1);
    }
    }
    return 0.0;
}

std::vector<Problem> StrengthDistribution::check(const std::string& field) const
{
    std::vector<Problem> out;
    auto positive = [&](const char* name, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            out.push_back({field + "." + name, format_number(v), "must be > 0 and finite [Pa]"});
    };
    switch (kind) {
    case Kind::constant: positive("value", value); break;
    case Kind::normal:
        positive("std", std);
        if (!std::isfinite(mean)) out.push_back({field + ".mean", format_number(mean), "must be finite [Pa]"});
        else if (std > 0.0 && mean / std < -5.0)   // acceptance of the redraw below 3e-7
            out.push_back({field + ".mean", format_number(mean), "must be >= -5 std (truncated normal would almost never draw > 0) [Pa]"});
        break;
    case Kind::weibull:
        if (!(shape > 0.0) || !std::isfinite(shape))
            out.push_back({field + ".shape", format_number(shape), "must be > 0 and finite [-]"});
        positive("scale", scale);
        break;
    }
    return out;
}

}  // namespace adem
