// verification/cases/continuum/continuum_support.hpp -- what several continuum cases share:
// the uniaxial Burger's continuum integrated by CVODE under loading and unloading (theory.md
// §9.1), its four constants fitted by least squares to a constant-rate test (theory.md §16)
// and predicted by the affine estimate (theory.md §9.3), and a small graded specimen made from
// a paper scene.
#pragma once
#include "oracles/burgers_closed_form.hpp"
#include "oracles/cvode_reference.hpp"
#include "suite/case.hpp"

#include "io/scene.hpp"
#include "lab/continuum.hpp"
#include "specimen/preparation.hpp"

#include <limits>
#include <string>
#include <vector>

namespace adem::verify {

// CVODE settings of theory.md §9.1 for the strain-driven form, state (sigma, eps_k):
// rtol 1e-10 and atol 1e-10 of a typical stress and strain, 1e3 tighter than any check that
// uses them.
oracle::CvodeTolerances continuum_tolerances(double stress_scale, double strain_scale);

// The same for the stress-driven (creep) form, state (eps_k, eps_v): the scales are sigma/E2
// and sigma t_end/eta1.
oracle::CvodeTolerances creep_tolerances(const oracle::BurgersMaterial& m, double sigma, double t_end);

// The stress at the times t under loading at eps_dot to t1, then unloading at -eps_dot
// (CVODE, stopped and restarted at t1).
std::vector<double> cvode_load_unload(const oracle::BurgersMaterial& m, double eps_dot, double t1,
                                      const std::vector<double>& t);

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

// The [specimen] of paper/scenes/SCENE made smaller, as the studies' --quick versions do
// (paper/studies/*.toml): a mould `mould` [m] wide and high, packed to `solid_fraction`.
// `out` (optional) receives the scene as read (its bonds, tests, run settings).
SpecimenSpec scene_specimen(const CaseContext& ctx, const std::string& scene, Scene* out, double mould,
                            double solid_fraction);

}  // namespace adem::verify
