// specimen/grading.hpp -- aggregate grading (sieve analysis) and particle sizes drawn from it.
//
// A grading gives the percent passing P(d) (by mass) at sieve openings d. Particles
// finer than the cut-off are mastic, not modelled: the modelled part is the mass
// between the cut-off and the top size, renormalised to 100 %.
//
// Between two sieves P is taken linear in log d (the semi-log grading chart), so the
// mass per unit log d is uniform inside an interval; the passing at a cut-off between
// sieves is interpolated the same way. Drawing inside an interval [a, b] follows the
// same rule: mass uniform in log d, i.e. number density p(d) ~ d^-4 on [a, b], drawn by
// inverting its CDF. Chosen so that the realised curve follows the interpolated chart
// everywhere, not only at the sieves (uniform-in-d by number would put the mass
// towards b and bend the curve inside each interval).
//
// Stratified draw: intervals in turn, largest first, each filled by mass to its
// share f_k V of the solid volume V, the shortfall or excess carried to the next
// interval. The last particle of an interval is kept when that leaves the running
// total nearer its target than leaving it out; so after each interval the cumulative
// volume is within half a particle of its target and the total within half a particle
// of the last interval (the realised passing at every sieve is exact to that).
// Leading sieves passing 100 % are allowed; the top size is the smallest of them.
#pragma once
#include "core/check.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace adem {

struct Grading {
    std::vector<double> sieve_m;   // sieve openings, any order given; sorted() gives them descending [m]
    std::vector<double> passing;   // percent passing at each sieve [%]
    double cutoff_m = 0.0;         // smaller particles are mastic, not modelled [m]
};

// Every problem with the grading: sizes > 0, finite, distinct; passing in [0, 100],
// non-increasing as the sieve size decreases, 100 at the largest sieve; cut-off in
// [smallest sieve, largest sieve) with passing there < 100 % and at least two sieves
// at or above it. Field names are prefix.sieve_m[i] etc., i in the given order.
std::vector<Problem> check(const Grading& g, const std::string& prefix);

// The same grading with (sieve, passing) pairs sorted by sieve, largest first.
Grading sorted(const Grading& g);

// Smallest sieve still passing 100 %: no particle is larger [m].
double top_size(const Grading& g);

// Percent passing at d, linear in log d between sieves; d within the sieve range [%].
double passing_at(const Grading& g, double d);

// One sieve interval of the modelled part; mass_fraction = delta P / (100 - P(cut-off)).
struct GradingInterval {
    double d_lo = 0.0;            // [m]
    double d_hi = 0.0;            // [m]
    double mass_fraction = 0.0;   // of the modelled (above cut-off) mass [-]
};
// Intervals from the top size down to the cut-off, largest first, empty ones left out.
std::vector<GradingInterval> modelled_intervals(const Grading& g);

// Volume of a sphere of diameter d [m^3].
double sphere_volume(double d);

// Diameters [m] of the modelled particles of solid volume `solid_volume_m3`, drawn as
// described above, deterministic from `seed` (GSL mt19937), largest first. Throws
// InputError when check() finds a problem or the volume is not > 0.
std::vector<double> sample_diameters(const Grading& g, double solid_volume_m3, std::uint64_t seed);

}  // namespace adem
