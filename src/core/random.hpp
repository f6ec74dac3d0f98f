// core/random.hpp -- reproducible random streams: the same seed gives the same numbers on
// any machine and thread count. A stream's seed is mixed from the scene's seed and what the
// stream is for (a bond's pair and strength, the packing's placement, the grading's sample)
// by splitmix64, so streams do not depend on each other or on the order they are made in.
#pragma once
#include "core/gsl_handle.hpp"

#include <gsl/gsl_rng.h>

#include <cstdint>

namespace adem {

// splitmix64 (Steele, Lea & Flood 2014): mixes a 64-bit value into a well-spread one.
constexpr std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// A GSL generator of the given type (gsl_rng_mt19937, gsl_rng_taus2, ...) seeded with `seed`.
inline GslHandle<gsl_rng> seeded_rng(const gsl_rng_type* type, std::uint64_t seed)
{
    GslHandle<gsl_rng> r = gsl_owned(gsl_rng_alloc(type), gsl_rng_free);
    gsl_rng_set(r.get(), static_cast<unsigned long>(seed));
    return r;
}

}  // namespace adem
