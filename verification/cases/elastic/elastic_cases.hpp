// cases/elastic/elastic_cases.hpp -- the elastic cases of `asphalt-dem verify`, one file each
// in verification/cases/elastic/: the contact and bond laws (seed Eqs. 1-8; theory.md
// §1-2), the shipped two-ball scenes (§3), the bonded cantilever (§4), impacts (§21), and
// the time stepping and local damping of a one-spring oscillator (§7, §22).
#pragma once
#include "suite/case.hpp"

#include <vector>

namespace adem::verify {

// The group's table, in reading order.
std::vector<Case> elastic_cases();

CaseResult elastic_contact_stiffness(const CaseContext& ctx);
CaseResult elastic_normal_overlap(const CaseContext& ctx);
CaseResult elastic_corotation_slip(const CaseContext& ctx);
CaseResult elastic_bond_disk(const CaseContext& ctx);
CaseResult elastic_rim_stress(const CaseContext& ctx);
CaseResult elastic_two_ball_stretch(const CaseContext& ctx);
CaseResult elastic_two_ball_shear(const CaseContext& ctx);
CaseResult elastic_two_ball_bending(const CaseContext& ctx);
CaseResult elastic_two_ball_twist(const CaseContext& ctx);
CaseResult elastic_two_ball_compression(const CaseContext& ctx);
CaseResult elastic_two_ball_break(const CaseContext& ctx);
CaseResult elastic_cantilever(const CaseContext& ctx);
CaseResult elastic_normal_impact(const CaseContext& ctx);
CaseResult elastic_wall_impact(const CaseContext& ctx);
CaseResult elastic_oblique_impact(const CaseContext& ctx);
CaseResult elastic_central_difference(const CaseContext& ctx);
CaseResult elastic_stability_limit(const CaseContext& ctx);
CaseResult elastic_convergence_order(const CaseContext& ctx);
CaseResult elastic_local_damping(const CaseContext& ctx);

}  // namespace adem::verify
