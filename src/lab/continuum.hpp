// lab/continuum.hpp -- pieces of the continuum check (theory.md §9.3):
//
// 1. A nonlinear least-squares fit of positive parameters (GSL gsl_multifit_nlinear,
//    trust region with Levenberg-Marquardt steps, finite-difference Jacobian), done in
//    the parameters' logarithms so they stay positive. Standard errors from the
//    Jacobian at the optimum: cov = s^2 (J^T J)^-1 with s^2 = chi^2 / (n - p), for the
//    log-parameters, and by the delta method s.e.(p) = p s.e.(log p).
// 2. The affine (Voigt) estimate of §8.1 applied to each Burger's constant of the bonds
//    (§9.3): the four affine tensors built from (K_m, C_m, K_k, C_k) of the normal and
//    shear channels of every intact Burger's bond. With one channel shape and one n_b
//    they are proportional, so the affine continuum has the micro times and a scaled
//    modulus. Each constant's tensor is exactly affine_estimate() of that constant.
#pragma once
#include "lab/affine.hpp"

#include <array>
#include <functional>
#include <vector>

namespace adem {

struct PositiveFit {
    std::vector<double> params;            // fitted values (> 0)
    std::vector<double> standard_errors;   // of params, delta method (same units)
    std::vector<double> log_standard_errors;   // of log(params) [-]
    double rms_residual = 0.0;             // sqrt(chi^2 / n) in y's unit
    double chi2 = 0.0;
    std::size_t iterations = 0;
    int status = 0;                        // GSL status of the driver (0 = GSL_SUCCESS)
    int convergence = 0;                   // 1: small step, 2: small gradient (GSL info)
};

// Fits y[i] ~ model(p, i), i < y.size(), over p > 0 starting from `initial` (> 0).
// `model` must be smooth in log p. Tolerances of the driver: xtol on the log-step.
PositiveFit fit_positive(const std::function<double(const std::vector<double>& p, std::size_t i)>& model,
                         const std::vector<double>& y, const std::vector<double>& initial,
                         double xtol = 1e-12, std::size_t max_iterations = 500);

// The affine tensors of each Burger's constant over the intact Burger's bonds of w
// (index 0: K_m, 1: C_m, 2: K_k, 3: C_k; normal channel -> k_n, shear channel -> k_s).
// The units are those of the constant per metre (Pa, Pa s). Volume V [m^3].
std::array<AffineEstimate, 4> affine_burgers_estimates(const World& w, double volume);

// Axial modulus 1 / S_33 of an affine tensor (uniaxial stress along z; theory.md §8.2
// bounds it: the relaxed assembly is softer, S_33 larger).
double axial_modulus(const AffineEstimate& e);

}  // namespace adem
