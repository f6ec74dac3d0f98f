// lab/affine.hpp -- the affine (Voigt) estimate of the elastic stiffness of an assembly
// (theory.md §8.1): under a uniform strain eps every interaction c with branch vector
// l_c = l_c n_c (centre to centre) has relative displacement eps l_c, and
//   sigma_ij = V^-1 sum_c l_i f_j,  f = K_n (n.eps l) n + K_s (eps l - (n.eps l) n),
// so C_ijkl = V^-1 sum_c l^2 [K_n n_i n_j n_k n_l + K_s (n_i delta_jk n_l - n_i n_j n_k n_l)],
// symmetrised over (ij) and (kl). Isotropic projections: bulk K = C_iijj / 9, shear
// mu = (C_ijij - C_iijj / 3) / 10, then E = 9 K mu / (3 K + mu), nu = (3K - 2mu)/(2(3K + mu)).
// For an isotropic fabric these are the formulas of §8.1; for any fabric the projection
// is what §8.2 bounds: E_DEM <= E_V for a linear elastic assembly.
// Interactions: touching linear contacts (k_n, k_s), intact parallel bonds (K_nb A, K_sb A)
// and Burger's bonds and contacts with their instantaneous springs K_m (theory.md §7.3);
// bending and twisting springs do not enter (no relative rotation in a uniform strain).
#pragma once
#include "world/world.hpp"

#include <Eigen/Core>

namespace adem {

struct AffineEstimate {
    Eigen::Matrix<double, 6, 6> stiffness;   // Voigt notation (11, 22, 33, 23, 13, 12), engineering shear [Pa]
    double bulk = 0.0, shear = 0.0;          // isotropic projections [Pa]
    double youngs = 0.0, poisson = 0.0;      // [Pa], [-]
    std::size_t interactions = 0;
};

// One interaction's springs and branch vector.
struct AffineSpring {
    Vec3 branch;        // l = x_b - x_a [m]
    double k_n, k_s;    // [N/m]
};

AffineEstimate affine_estimate(const std::vector<AffineSpring>& springs, double volume);

// Every interaction of w that carries load in a uniform strain now (see the header).
std::vector<AffineSpring> affine_springs(const World& w);

}  // namespace adem
