// benchmarks/bonded_block.hpp -- the bonded HCP block of scene B1 (shared/benchmarks.md),
// at any size: b1_b2 times it at 40 radii, scaling from 1e3 to 1e6 balls.
//
// Balls of R = 1 mm on a hexagonal close packing inside the cube [0, side]^3, every touching
// pair bonded (no breakage), bottom layer fixed, top layer driven down at 0.01 m/s, local
// damping 0.7, dt = 0.5 x the estimate; the world is prepared (loads at x^0 computed).
#pragma once
#include "engine/step.hpp"
#include "specimen/bonding.hpp"
#include "specimen/lattice.hpp"

#include <algorithm>
#include <vector>

namespace adem::bench {

constexpr double block_radius = 1.0e-3;    // [m]
constexpr double block_density = 2650.0;   // [kg/m^3]
constexpr double block_speed = 0.01;       // top layer, downwards [m/s]

struct BondedBlock {
    World w;
    std::vector<BallId> bottom, top;
};

inline BondedBlock make_bonded_block(double side_in_radii, int threads)
{
    BondedBlock s;
    World& w = s.w;
    const double r = block_radius;
    // Ball springs k_n = 4 R E_c = 4e6 N/m, k_s = k_n / 2 (seed Eqs. 1, 3). Friction is
    // not part of the scene (the bonds carry the shear); 0.5 as in the peer's material.
    w.materials.push_back({"b1", block_density, 1.0e9, 2.0, 0.5});
    for (const Vec3& x : hcp_lattice(r, Vec3::Zero(), Vec3::Constant(side_in_radii * r)))
        w.balls.push_back(make_ball(x, r, block_density, 0));
    double z_min = w.balls[0].position.z(), z_max = z_min;
    for (const Ball& b : w.balls) z_min = std::min(z_min, b.position.z()), z_max = std::max(z_max, b.position.z());
    for (BallId i = 0; i < static_cast<BallId>(w.balls.size()); ++i) {
        Ball& b = w.balls[i];
        if (b.position.z() < z_min + 0.5 * r) b.fixed = true, s.bottom.push_back(i);
        if (b.position.z() > z_max - 0.5 * r) b.fixed = true, b.velocity = Vec3(0, 0, -block_speed), s.top.push_back(i);
    }
    BondSpec bond;                        // E_bar = 1e9 Pa, n_bar = 2, lambda = 1, no breakage
    bond.modulus = 1.0e9;
    bond.stiffness_ratio = 2.0;
    bond.radius_multiplier = 1.0;
    bond.tensile.value = 1.0e12;
    bond.shear.value = 1.0e12;
    bond_close_pairs(w, bond, 2.0 * r * 1.0e-6);   // centre distance <= 2R (1 + 1e-6)
    w.ball_wall_law = false;
    w.settings.local_damping = 0.7;
    w.settings.threads = threads;
    w.settings.dt_safety = 0.5;                    // dt = 0.5 x the estimate
    prepare(w);
    return s;
}

}  // namespace adem::bench
