// cases/burgers/burgers_cases.hpp -- the Burger's cases of `asphalt-dem verify`, one file each
// in verification/cases/burgers/: one channel against its closed forms and CVODE (theory.md
// §5, C5.1-C5.8), the modified Burger's bond (§6, C6.1-C6.4), a mass on a channel (§7.3,
// C7.4), the Burger's point contact (§20), and the two shipped two-ball Burger's scenes.
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

// The group's table, in reading order; every case has its page verification/pages/NAME.md.
std::vector<Case> burgers_cases();

CaseResult burgers_creep_relaxation(const CaseContext& ctx);
CaseResult burgers_ramp_unload(const CaseContext& ctx);
CaseResult burgers_rates_signs(const CaseContext& ctx);
CaseResult burgers_limits(const CaseContext& ctx);
CaseResult burgers_convergence(const CaseContext& ctx);
CaseResult burgers_a_stability(const CaseContext& ctx);
CaseResult burgers_extremes(const CaseContext& ctx);
CaseResult burgers_bond_channels(const CaseContext& ctx);
CaseResult burgers_bond_bending_creep(const CaseContext& ctx);
CaseResult burgers_bond_rate_breakage(const CaseContext& ctx);
CaseResult burgers_mass_stability(const CaseContext& ctx);
CaseResult burgers_point_contact(const CaseContext& ctx);
CaseResult burgers_scene_creep(const CaseContext& ctx);
CaseResult burgers_scene_rate(const CaseContext& ctx);

}  // namespace adem::verify
