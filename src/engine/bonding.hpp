// engine/bonding.hpp -- creating parallel bonds between ball pairs (physics.md §2).
#pragma once
#include "engine/world.hpp"
#include "laws/strength.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace adem {

// What a scene says about its bonds (seed Eqs. 2, 4, 8 and physics.md §2.4).
struct BondSpec {
    double modulus = 0.0;             // E_bar [Pa]
    double stiffness_ratio = 0.0;     // n_bar = K_nb / K_sb [-]
    double radius_multiplier = 0.0;   // lambda in (0, 1] [-]
    StrengthDistribution tensile;     // sigma_c [Pa]
    StrengthDistribution shear;       // tau_c [Pa]
    std::uint64_t seed = 1;           // strength draws
};

// Bond every ball pair whose gap is <= gap_tolerance [m] (touching or slightly
// apart); returns how many bonds were made. Bonds start unloaded.
std::size_t bond_close_pairs(World& w, const BondSpec& spec, double gap_tolerance);

// Bond the listed pairs (any order within a pair).
void bond_pairs(World& w, const BondSpec& spec, const std::vector<std::pair<BallId, BallId>>& pairs);

}  // namespace adem
