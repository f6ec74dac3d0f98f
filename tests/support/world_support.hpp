// support/world_support.hpp -- builders for engine tests: a World from positions,
// a material, bonds, walls, and the linearised stiffness of a bonded cluster
// (an oracle built from theory.md §2.1, §0.3 and §7.3, independent of step.cpp).
#pragma once
#include "specimen/bonding.hpp"
#include "engine/step.hpp"

#include <Eigen/Dense>

#include <utility>
#include <vector>

namespace adem::test {

// A ball material (theory.md §1.1).
Material material(double density, double contact_modulus, double stiffness_ratio, double friction);

// Balls of one material at the given centres; radius per ball (or one for all).
World world_from_positions(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                           const Material& mat);
World world_from_positions(const std::vector<Vec3>& centres, double radius, const Material& mat);

// Bond constants with constant strengths (theory.md §2.1, §2.4).
BondSpec bond_spec(double modulus, double stiffness_ratio, double lambda, double sigma_c, double tau_c);

// A plane through `point` with unit normal `normal` towards the balls; rigid unless k_n given.
Wall plane(const Vec3& point, const Vec3& normal, double friction = 0.0,
           double k_n = std::numeric_limits<double>::infinity(),
           double k_s = std::numeric_limits<double>::infinity());
// The inside of a cylinder (mould) of inner radius `radius` about the axis (point, axis).
Wall cylinder(const Vec3& point, const Vec3& axis, double radius, double friction = 0.0,
              double k_n = std::numeric_limits<double>::infinity(),
              double k_s = std::numeric_limits<double>::infinity());

// N touching balls of radius r along +x from the origin (theory.md §4.1), each
// neighbour pair bonded, ball 0 fixed (the clamp).
World bonded_chain(int n, double r, const Material& mat, const BondSpec& spec);

// prepare(w) with a provisional tiny dt, then dt = fraction x the engine's estimate
// (theory.md §7.3, which needs the contact candidates that prepare() detects).
// Returns the estimate [s].
double prepare_at_fraction(World& w, double fraction);

// Linearised, undamped model of the current World about its present (unloaded)
// configuration: 6 DOF per free ball (u, theta), fixed balls removed. Springs:
// every bond (K_nb A, K_sb A, K_nb I, K_sb J) and every linear-contact candidate
// with overlap > 0 (K_n, K_s); arms branch = (R + g/2) n (theory.md §0.2).
// Pre-stress (geometric stiffness) is not included: use unloaded configurations.
struct LinearModel {
    Eigen::MatrixXd stiffness;      // K [N/m, N/rad, N m/rad]
    Eigen::VectorXd mass;           // diagonal of M [kg, kg m^2]
    std::vector<BallId> ball_of;    // DOF block k (6 DOF) belongs to this ball
};
LinearModel linear_model(const World& w);

// Largest omega of K phi = omega^2 M phi [rad/s] (theory.md §7.3).
double omega_max(const LinearModel& m);
// Smallest nonzero omega [rad/s].
double omega_min(const LinearModel& m);

// Condition number of a symmetric positive definite matrix (ratio of extreme eigenvalues).
double condition_number(const Eigen::MatrixXd& k);

}  // namespace adem::test
