// # Voigt trends, 40 mm specimen, five ratios n
//
// The refinement of continuum_voigt_trends (voigt_trends.cpp, where the program is explained):
// the same checks of theory.md §8.2 (C8.2) on a larger specimen, with two more ratios between
// the quick ones. The bound E_DEM <= E_V and the band E_DEM/E_V >= 0.2 are then checked on a
// second packing, and each trend over smaller steps of n, where a drop or a rise is smaller
// and a wrong sign harder to hide. Run by `asphalt-dem verify --full`.
#include "cases/continuum/continuum_cases.hpp"

namespace adem::verify {

namespace {

// ## The specimen
//
// A 40 mm mould at solid fraction 0.56 holds more than twice as many balls as the quick 30 mm
// one; n = 1.5 and 4 lie between the quick 1, 2.5 and 10.
const VoigtTrendsSize full{.mould = 0.04, .solid_fraction = 0.56, .ratios = {1.0, 1.5, 2.5, 4.0, 10.0}};

}  // namespace

CaseResult continuum_voigt_trends_full(const CaseContext& ctx) { return voigt_trends_at(ctx, full); }

}  // namespace adem::verify
