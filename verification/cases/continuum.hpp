// verification/cases/continuum.hpp -- the continuum group of `asphalt-dem verify`:
// the elastic micromechanics (physics.md §8: C8.1 the affine algebra, C8.2 the Voigt
// trends of an elastic bonded specimen) and the continuum check (§9: C9.1 CVODE against
// the closed forms, C9.2 network creep with one channel shape and the mixed case, and
// the coupled check of a graded Burger's specimen against the homogeneous Burger's
// continuum, fitted and affine-predicted).
#pragma once
#include "oracles/burgers_closed_form.hpp"
#include "suite/case.hpp"

#include "lab/continuum.hpp"

#include <vector>

namespace adem::verify {

std::vector<Case> continuum_cases();

// The Burger's continuum (E1, eta1, E2, eta2) fitted by least squares (lab/continuum.hpp,
// log-parameters) to a loading branch sigma(t) = eps_dot Phi(t) (physics.md §9.2), from
// `initial`. standard_error: of each modulus/viscosity (delta method).
struct BurgersFit {
    oracle::BurgersMaterial material;
    oracle::BurgersMaterial standard_error;
    PositiveFit fit;
};
BurgersFit fit_burgers_loading(const std::vector<double>& time, const std::vector<double>& stress,
                               double strain_rate, const oracle::BurgersMaterial& initial);

// physics.md §9.3 affine prediction: the axial modulus 1/S_33 of the affine tensor of each
// Burger's constant of the bonds of w (lab/continuum.hpp), volume V.
oracle::BurgersMaterial affine_burgers_material(const World& w, double volume);

}  // namespace adem::verify
