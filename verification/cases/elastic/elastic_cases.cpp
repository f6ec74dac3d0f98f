// cases/elastic/elastic_cases.cpp -- the elastic group's table (elastic_cases.hpp): name,
// title, where the reference comes from, whether the case is in the quick set.
#include "cases/elastic/elastic_cases.hpp"

namespace adem::verify {

std::vector<Case> elastic_cases()
{
    return {
        {"elastic_contact_stiffness", "Contact stiffness: 4 R E_c per ball, springs in series",
         "theory.md §1.1 (C1.1), seed Eqs. 1, 3", true, elastic_contact_stiffness},
        {"elastic_normal_overlap", "Normal overlap: F_n = K_n delta along an oblique normal",
         "theory.md §1.2 (C1.2), seed Eq. 1", true, elastic_normal_overlap},
        {"elastic_corotation_slip", "Co-rotation shear, Coulomb slip and elastic back-off",
         "theory.md §1.2-1.3 (C1.3), seed Eq. 1", true, elastic_corotation_slip},
        {"elastic_bond_disk", "Bond disk: A, I, J by quadrature; K_nb, K_sb, R_bar",
         "theory.md §2.1 (C2.1), seed Eqs. 2, 4, 5, 8", true, elastic_bond_disk},
        {"elastic_rim_stress", "Peripheral bond stresses: rim extremes of the stress fields",
         "theory.md §2.3 (C2.2), seed Eqs. 6, 7", true, elastic_rim_stress},
        {"elastic_two_ball_stretch", "Two bonded balls pulled apart", "theory.md §3 (a) (C3.1), seed Eq. 5", true,
         elastic_two_ball_stretch},
        {"elastic_two_ball_shear", "Two bonded balls sheared by co-rotation", "theory.md §3 (b) (C3.2), seed Eq. 5", true,
         elastic_two_ball_shear},
        {"elastic_two_ball_bending", "Two bonded balls bent by counter-rotation", "theory.md §3 (c) (C3.3)", true,
         elastic_two_ball_bending},
        {"elastic_two_ball_twist", "Two bonded balls twisted about the bond axis", "theory.md §3 (d) (C3.4)", true,
         elastic_two_ball_twist},
        {"elastic_two_ball_compression", "Bond and contact in parallel under compression", "theory.md §3 (f) (C3.7)",
         true, elastic_two_ball_compression},
        {"elastic_two_ball_break", "A bond stretched to failure", "theory.md §2.3, §3 (a) (C3.6), seed Eq. 6", true,
         elastic_two_ball_break},
        {"elastic_cantilever", "Bonded-ball cantilever by dynamic relaxation", "theory.md §4.1-4.3 (C4.8), §7.4", true,
         elastic_cantilever},
        {"elastic_normal_impact", "Head-on impact of two equal spheres", "theory.md §1.1-1.2, §7.1 (linear contact)",
         true, elastic_normal_impact},
        {"elastic_wall_impact", "A sphere bouncing on a rigid wall", "theory.md §1.1 (rigid wall), §7.1", true,
         elastic_wall_impact},
        {"elastic_oblique_impact", "Oblique impact with sliding friction", "theory.md §1.2 (Coulomb slip), §0.2", true,
         elastic_oblique_impact},
        {"elastic_central_difference", "Central difference: the discrete cosine and the limit omega dt = 2",
         "theory.md §7.1, §7.3 (C7.1)", true, elastic_central_difference},
        {"elastic_stability_limit", "The true stability limit 2/omega_max of a ball on a bond",
         "theory.md §7.3 (C7.3)", true, elastic_stability_limit},
        {"elastic_convergence_order", "Second-order convergence of the leapfrog", "theory.md §7.1, §7.3 (C7.1)", true,
         elastic_convergence_order},
        {"elastic_local_damping", "Local non-viscous damping: decay, period, free fall", "theory.md §7.4 (C7.5)", true,
         elastic_local_damping},
    };
}

}  // namespace adem::verify
