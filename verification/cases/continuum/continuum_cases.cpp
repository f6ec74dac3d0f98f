// verification/cases/continuum/continuum_cases.cpp -- the table of the continuum group, in
// reading order (see continuum_cases.hpp).
#include "cases/continuum/continuum_cases.hpp"

namespace adem::verify {

std::vector<Case> continuum_cases()
{
    std::vector<Case> c;
    c.push_back({"continuum_cvode_closed_form", "Uniaxial Burger's continuum: CVODE against the closed forms",
                 "theory.md §9.1, §9.2 (C9.1)", true, continuum_cvode_closed_form});
    c.push_back({"continuum_voigt_algebra", "Affine (Voigt) estimate: the isotropic projections of §8.1",
                 "theory.md §8.1 (C8.1)", true, continuum_voigt_algebra});
    c.push_back({"continuum_voigt_trends", "Elastic bonded specimen against n = k_n/k_s: below the Voigt bound, E falls, nu rises",
                 "theory.md §8.2 (C8.2), seed Eqs. 2-4", true, continuum_voigt_trends});
    c.push_back({"continuum_voigt_trends_full", "Voigt trends, 40 mm specimen, five ratios n",
                 "theory.md §8.2 (C8.2), seed Eqs. 2-4", false, continuum_voigt_trends_full});
    c.push_back({"continuum_network_creep", "Network creep: one channel shape gives the micro creep shape; a mixed network does not",
                 "theory.md §9.3 (C9.2)", true, continuum_network_creep});
    c.push_back({"continuum_network_creep_full", "Network creep, taller block, finer time steps",
                 "theory.md §9.3 (C9.2)", false, continuum_network_creep_full});
    c.push_back({"continuum_coupled", "Graded Burger's specimen vs the homogeneous Burger's continuum (fitted and affine)",
                 "theory.md §9.3, paper/scenes/dense_graded.toml", true, continuum_coupled});
    c.push_back({"continuum_coupled_refined", "Coupled check refined: 40 mm specimen, half the time step",
                 "theory.md §9.3, paper/scenes/dense_graded.toml", false, continuum_coupled_refined});
    return c;
}

}  // namespace adem::verify
