#include "specimen/grading.hpp"

#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_rng.h>
#include <memory>
#include <numbers>
#include <numeric>

namespace adem {

namespace {



std::string at(const std::string& prefix, const char* field, std::size_t i)
{
    return prefix + "." + field + "[" + std::to_string(i) + "]";
}

// Indices of the sieves, largest opening first.
std::vector<std::size_t> descending(const Grading& g)
{
    std::vector<std::size_t> order(g.sieve_m.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return g.sieve_m[a] > g.sieve_m[b]; });
    return order;
}

// Number density ~ d^-4 on [a, b] (mass uniform in log d): inverse CDF at u in [0, 1).
double draw_in_interval(double a, double b, double u)
{
    const double ia = 1.0 / (a * a * a), ib = 1.0 / (b * b * b);
    return std::cbrt(1.0 / (ia - u * (ia - ib)));
}

}  // namespace

std::vector<Problem> check(const Grading& g, const std::string& prefix)
{
    std::vector<Problem> out;
    const std::size_t n = g.sieve_m.size();
    if (g.passing.size() != n) {
        out.push_back({prefix + ".passing", std::to_string(g.passing.size()) + " values",
                       "must have one value per sieve (" + std::to_string(n) + " sieves) [%]"});
        return out;
    }
    bool values_ok = true;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(g.sieve_m[i] > 0.0) || !std::isfinite(g.sieve_m[i])) {
            out.push_back({at(prefix, "sieve_m", i), format_number(g.sieve_m[i]), "must be > 0 and finite [m]"});
            values_ok = false;
        }
        if (!(g.passing[i] >= 0.0 && g.passing[i] <= 100.0)) {
            out.push_back({at(prefix, "passing", i), format_number(g.passing[i]), "must be in [0, 100] [%]"});
            values_ok = false;
        }
    }
    const std::vector<std::size_t> order = descending(g);
    for (std::size_t k = 1; k < n; ++k)
        if (g.sieve_m[order[k]] == g.sieve_m[order[k - 1]]) {
            out.push_back({at(prefix, "sieve_m", std::max(order[k], order[k - 1])), format_number(g.sieve_m[order[k]]),
                           "must be distinct: equals " + at(prefix, "sieve_m", std::min(order[k], order[k - 1])) + " [m]"});
            values_ok = false;
        }
    const double cut = g.cutoff_m;
    if (!(cut > 0.0) || !std::isfinite(cut)) {
        out.push_back({prefix + ".cutoff_m", format_number(cut), "must be > 0 and finite [m]"});
        values_ok = false;
    }
    if (n < 2) {
        out.push_back({prefix + ".sieve_m", std::to_string(n) + " sieves", "must hold at least two sieves at or above the cut-off"});
        return out;
    }
    if (!values_ok) return out;

    for (std::size_t k = 1; k < n; ++k) {
        const std::size_t big = order[k - 1], small = order[k];
        if (g.passing[small] > g.passing[big])
            out.push_back({at(prefix, "passing", small), format_number(g.passing[small]),
                           "must be <= " + format_number(g.passing[big]) + " % passing at the larger sieve "
                               + at(prefix, "sieve_m", big) + " = " + format_number(g.sieve_m[big])
                               + " m: passing cannot increase as the sieve size decreases (sieve "
                               + format_number(g.sieve_m[small]) + " m) [%]"});
    }
    if (g.passing[order[0]] != 100.0)
        out.push_back({at(prefix, "passing", order[0]), format_number(g.passing[order[0]]),
                       "must be 100 at the largest sieve (" + format_number(g.sieve_m[order[0]])
                           + " m), which then defines the top size; add a larger sieve passing 100 % [%]"});
    if (!out.empty()) return out;

    const double largest = g.sieve_m[order[0]], smallest = g.sieve_m[order[n - 1]];
    std::size_t at_or_above = 0;
    for (double d : g.sieve_m) at_or_above += d >= cut;
    if (!(cut < largest))
        out.push_back({prefix + ".cutoff_m", format_number(cut),
                       "must be below the largest sieve " + format_number(largest) + " m [m]"});
    else if (!(cut >= smallest))
        out.push_back({prefix + ".cutoff_m", format_number(cut),
                       "must be >= the smallest sieve " + format_number(smallest)
                           + " m (the passing below it is unknown) [m]"});
    else if (at_or_above < 2)
        out.push_back({prefix + ".cutoff_m", format_number(cut),
                       "must have at least two sieves at or above it (" + std::to_string(at_or_above) + " are) [m]"});
    else if (!(passing_at(g, cut) < 100.0))
        out.push_back({prefix + ".cutoff_m", format_number(cut),
                       "must be below the top size " + format_number(top_size(g))
                           + " m: 100 % passes there, nothing would be modelled [m]"});
    return out;
}

Grading sorted(const Grading& g)
{
    Grading s;
    s.cutoff_m = g.cutoff_m;
    for (std::size_t i : descending(g)) {
        s.sieve_m.push_back(g.sieve_m[i]);
        s.passing.push_back(g.passing[i]);
    }
    return s;
}

double top_size(const Grading& g)
{
    const Grading s = sorted(g);
    double top = s.sieve_m.front();
    for (std::size_t k = 0; k < s.sieve_m.size() && s.passing[k] >= 100.0; ++k) top = s.sieve_m[k];
    return top;
}

double passing_at(const Grading& g, double d)
{
    const Grading s = sorted(g);
    const std::size_t n = s.sieve_m.size();
    require(n >= 1 && d <= s.sieve_m.front() && d >= s.sieve_m.back(), "passing_at: d outside the sieve range");
    for (std::size_t k = 1; k < n; ++k) {
        const double hi = s.sieve_m[k - 1], lo = s.sieve_m[k];
        if (d >= lo) {
            const double t = std::log(d / lo) / std::log(hi / lo);   // linear in log d
            return s.passing[k] + t * (s.passing[k - 1] - s.passing[k]);
        }
    }
    return s.passing.back();
}

std::vector<GradingInterval> modelled_intervals(const Grading& g)
{
    const Grading s = sorted(g);
    const double p_cut = passing_at(s, s.cutoff_m);
    const double modelled = 100.0 - p_cut;
    std::vector<GradingInterval> out;
    for (std::size_t k = 1; k < s.sieve_m.size(); ++k) {
        const double hi = s.sieve_m[k - 1];
        if (hi <= s.cutoff_m) break;
        const double lo = std::max(s.sieve_m[k], s.cutoff_m);
        const double p_lo = lo == s.sieve_m[k] ? s.passing[k] : p_cut;
        const double dp = s.passing[k - 1] - p_lo;
        if (dp > 0.0) out.push_back({lo, hi, dp / modelled});
    }
    return out;
}

double sphere_volume(double d) { return std::numbers::pi / 6.0 * d * d * d; }

std::vector<double> sample_diameters(const Grading& g, double solid_volume_m3, std::uint64_t seed)
{
    std::vector<Problem> problems = check(g, "grading");
    if (!(solid_volume_m3 > 0.0) || !std::isfinite(solid_volume_m3))
        problems.push_back({"solid_volume", format_number(solid_volume_m3), "must be > 0 and finite [m^3]"});
    if (!problems.empty()) throw InputError("sample_diameters", problems);

    const GslHandle<gsl_rng> rng = seeded_rng(gsl_rng_mt19937, splitmix64(seed));
    std::vector<double> d;
    double carry = 0.0;   // target not yet filled (negative: overfilled) [m^3]
    for (const GradingInterval& iv : modelled_intervals(g)) {
        const double target = iv.mass_fraction * solid_volume_m3 + carry;
        double filled = 0.0;
        while (filled < target) {
            const double x = draw_in_interval(iv.d_lo, iv.d_hi, gsl_rng_uniform(rng.get()));
            const double v = sphere_volume(x);
            if (filled + v > target && filled + v - target > target - filled) break;   // nearer without it
            d.push_back(x);
            filled += v;
            if (filled >= target) break;
        }
        carry = target - filled;
    }
    std::sort(d.begin(), d.end(), std::greater<>());
    return d;
}

}  // namespace adem
