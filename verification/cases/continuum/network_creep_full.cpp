// # Network creep, taller block, finer time steps
//
// The refinement of continuum_network_creep (network_creep.cpp, where the program is
// explained): the same checks of theory.md §9.3 (C9.2) on a taller block, creeping twice as
// long, at half the time step of each quick level. The one-scale error must stay below 1e-4
// and keep its order 2 when the block has more layers between the fixed and the loaded face
// (more room for non-affine relaxation) and the hold reaches 2 tau_m, where the Maxwell flow
// dominates the shape. Run by `asphalt-dem verify --full`.
#include "cases/continuum/continuum_cases.hpp"

namespace adem::verify {

namespace {

// ## The block and the time steps
//
// 4 FCC cells tall (the quick block: 3), tau_k/4000 at the coarse level and tau_k/8000 at the
// fine one (quick: 2000 and 4000), the creep held to 2 tau_m (quick: tau_m).
constexpr NetworkCreepSize full{.cells_z = 4, .steps_per_tau_k = 4000.0, .hold_in_tau_m = 2.0};

}  // namespace

CaseResult continuum_network_creep_full(const CaseContext& ctx) { return network_creep_at(ctx, full); }

}  // namespace adem::verify
