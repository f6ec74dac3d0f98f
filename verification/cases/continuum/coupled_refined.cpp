// # Coupled check refined: 40 mm specimen, half the time step
//
// The refinement of continuum_coupled (coupled.cpp, where the program is explained): the same
// checks of theory.md §9.3 and §16.3 on a larger specimen at half the time step, the refinement
// §9.3 asks for to confirm the error budget (half the time step, a second packing). The fit to
// the whole constant-rate test must still match it within 10 % of the peak and predict creep
// within the loose 50 %, with its E1 in the band below the instantaneous affine modulus. Run by
// `asphalt-dem verify --full`.
#include "cases/continuum/continuum_cases.hpp"

namespace adem::verify {

namespace {

// ## The specimen and the time step
//
// A 40 mm mould at solid fraction 0.56 (the quick case: 30 mm, 0.54), more than twice the
// balls, and half the scene's run.dt_safety, so the time step is half the stable-limit fraction
// the quick case runs at.
constexpr CoupledSize refined{.mould = 0.04, .solid_fraction = 0.56, .time_step_factor = 0.5};

}  // namespace

CaseResult continuum_coupled_refined(const CaseContext& ctx) { return coupled_at(ctx, refined); }

}  // namespace adem::verify
