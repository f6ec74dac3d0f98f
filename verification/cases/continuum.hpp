// verification/cases/continuum.hpp -- the continuum group of `asphalt-dem verify`:
// the elastic micromechanics (theory.md §8: C8.1 the affine algebra, C8.2 the Voigt
// trends of an elastic bonded specimen) and the continuum check (§9: C9.1 CVODE against
// the closed forms, C9.2 network creep with one channel shape and the mixed case, and
// the coupled check of a graded Burger's specimen against the homogeneous Burger's
// continuum, fitted and affine-predicted).
#pragma once
#include "oracles/burgers_closed_form.hpp"
#include "suite/case.hpp"

#include "lab/continuum.hpp"

#include <limits>
#include <vector>

namespace adem::verify {

std::vector<Case> continuum_cases();

// The Burger's continuum (E1, eta1, E2, eta2) fitted by least squares (lab/continuum.hpp,
// log-parameters) to a constant strain-rate test from `initial`: sigma(t) = eps_dot Phi(t)
// while loading (theory.md §9.2) and, for t > t_turn, the unloading at -eps_dot that
// follows, eps_dot [Phi(t) - 2 Phi(t - t_turn)]. The default t_turn fits a loading branch.
// standard_error: of each modulus/viscosity (delta method).
struct BurgersFit {
    oracle::BurgersMaterial material;
    oracle::BurgersMaterial standard_error;
    PositiveFit fit;
};
BurgersFit fit_burgers_constant_rate(const std::vector<double>& time, const std::vector<double>& stress,
                                     double strain_rate, const oracle::BurgersMaterial& initial,
                                     double t_turn = std::numeric_limits<double>::infinity());

// The fit from each of `starts` (not empty); returns the one of least chi^2 (the problem can
// have several local minima). first_over_best (optional) receives chi^2 of the first
// start's fit over the best chi^2.
BurgersFit fit_burgers_constant_rate_best(const std::vector<double>& time, const std::vector<double>& stress,
                                          double strain_rate, const std::vector<oracle::BurgersMaterial>& starts,
                                          double t_turn = std::numeric_limits<double>::infinity(),
                                          double* first_over_best = nullptr);

// theory.md §9.3 affine prediction: the axial modulus 1/S_33 of the affine tensor of each
// Burger's constant of the bonds of w (lab/continuum.hpp), volume V.
oracle::BurgersMaterial affine_burgers_material(const World& w, double volume);

}  // namespace adem::verify
