// specimen/lattice.hpp -- regular packings for verification and benchmark scenes.
#pragma once
#include "core/types.hpp"

#include <vector>

namespace adem {

// Hexagonal close packing of spheres of radius r, nearest-neighbour distance exactly
// 2r, layers stacked along z (ABAB), every sphere wholly inside the box [lo, hi].
std::vector<Vec3> hcp_lattice(double r, const Vec3& lo, const Vec3& hi);

// Face-centred cubic lattice with constant a: n[0] x n[1] x n[2] unit cells, four
// sites per cell, the first site at `origin` (shared/benchmarks.md B2).
std::vector<Vec3> fcc_lattice(double a, const Eigen::Vector3i& n, const Vec3& origin);

// N touching balls of radius r along +x from `origin` (theory.md §4.1).
std::vector<Vec3> chain_positions(int n, double r, const Vec3& origin);

}  // namespace adem
