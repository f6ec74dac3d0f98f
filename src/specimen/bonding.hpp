// specimen/bonding.hpp -- creating parallel bonds between ball pairs (theory.md §2).
#pragma once
#include "world/world.hpp"
#include "specimen/strength.hpp"

#include <cstdint>
#include <utility>
#include <variant>
#include <vector>

namespace adem {

// Moduli of the mastic a Burger's bond stands for (uniaxial Burger's E1, eta1, E2, eta2).
// Per-area fibre constants follow the rule of seed Eq. 2: k = E / (R_a + R_b) (theory.md §6.2).
struct MasticBurgers {
    double maxwell_modulus = 0.0;     // E1 [Pa]
    double maxwell_viscosity = 0.0;   // eta1 [Pa s]
    double kelvin_modulus = 0.0;      // E2 [Pa]
    double kelvin_viscosity = 0.0;    // eta2 [Pa s]
};

// Constants per contact of a Burger's bond's normal channel, as published PFC parameter sets
// give them. Per-area fibre constants are these over the bond's own disk: k = K / A, so every
// bond gets this normal channel whatever its size (theory.md §6.2).
struct PerContactBurgers {
    double k_maxwell = 0.0;   // K_m [N/m]
    double c_maxwell = 0.0;   // C_m [N s/m]
    double k_kelvin = 0.0;    // K_k [N/m]
    double c_kelvin = 0.0;    // C_k [N s/m]
};

// What a Burger's bond is made from: the mastic's moduli or per-contact constants (theory.md §6.2).
using BurgersBondInput = std::variant<MasticBurgers, PerContactBurgers>;

// What a scene says about its bonds (seed Eqs. 2, 4, 5 and theory.md §2.4, §6).
struct BondSpec {
    enum class Law { parallel_bond, burgers_bond };
    Law law = Law::parallel_bond;
    double modulus = 0.0;             // parallel bond: E_bar [Pa]
    BurgersBondInput burgers;         // Burger's bond: the mastic's moduli or per-contact constants
    double stiffness_ratio = 0.0;     // n_bar = K_nb / K_sb (Burger's: n_b, springs and dashpots) [-]
    double radius_multiplier = 0.0;   // lambda in (0, 1] [-]
    StrengthDistribution tensile;     // sigma_c [Pa]
    StrengthDistribution shear;       // tau_c [Pa]
    std::uint64_t seed = 1;           // strength draws
    bool bond_only = false;           // the bond replaces the pair's contact law until it breaks
                                      // (theory.md §6.3; sets Settings::bond_only)
};

// The per-area fibre constants of a Burger's bond between balls of radii r_a, r_b [m]
// with radius multiplier lambda [-] (theory.md §6.2).
BurgersFibre burgers_fibre(const BurgersBondInput& input, double radius_multiplier, double r_a, double r_b);

// Bond every ball pair whose gap is <= gap_tolerance [m] (touching or slightly
// apart); returns how many bonds were made. Bonds start unloaded.
std::size_t bond_close_pairs(World& w, const BondSpec& spec, double gap_tolerance);

// Bond the listed pairs (any order within a pair).
void bond_pairs(World& w, const BondSpec& spec, const std::vector<std::pair<BallId, BallId>>& pairs);

}  // namespace adem
