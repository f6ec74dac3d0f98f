// The two inputs of a Burger's bond (theory.md §6.2): the mastic's moduli, turned into
// per-area fibres by rule 4, and per-contact constants of the normal channel, turned into
// fibres by the bond's own disk (k = K / A). For one pair they make the same bond when
// K = k A; the moment channels follow from the disk (bending = normal I/A, twist = shear J/A);
// per-contact constants give every bond the same normal channel whatever its size.
#include "specimen/bonding.hpp"
#include "support/law_support.hpp"
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <utility>

namespace adem {
namespace {

using test::rel;
using std::numbers::pi;

constexpr double unbreakable = 1.0e30;                                   // [Pa]
constexpr double r_a = 1.0e-3, r_b = 2.0e-3, lambda = 0.5, n_b = 2.5;   // [m], [m], [-], [-]
const MasticBurgers mastic{2.0e9, 4.0e9, 1.0e9, 0.5e9};                  // E1, eta1, E2, eta2 [Pa, Pa s]

// The disk of seed Eq. 5 and theory.md §2.1, computed here.
const double r_bar = lambda * std::min(r_a, r_b);
const double area = pi * r_bar * r_bar;

// The per-contact constants the mastic gives this pair: K = A E / (R_a + R_b) (theory.md §6.2).
const double area_over_length = area / (r_a + r_b);
const PerContactBurgers same_pair{mastic.maxwell_modulus * area_over_length, mastic.maxwell_viscosity * area_over_length,
                                  mastic.kelvin_modulus * area_over_length, mastic.kelvin_viscosity * area_over_length};

BondSpec burgers_spec(const BurgersBondInput& input)
{
    BondSpec spec = test::bond_spec(0.0, n_b, lambda, unbreakable, unbreakable);
    spec.law = BondSpec::Law::burgers_bond;
    spec.burgers = input;
    return spec;
}

// The bond bond_pairs() makes between two touching balls of radii ra, rb.
BurgersBond::Params bond_of(const BurgersBondInput& input, double ra, double rb)
{
    const Material stone = test::material(2650.0, 1.0e9, 2.0, 0.5);
    World w = test::world_from_positions({Vec3(0.0, 0.0, 0.0), Vec3(ra + rb, 0.0, 0.0)}, {ra, rb}, stone);
    bond_pairs(w, burgers_spec(input), {{0, 1}});
    EXPECT_EQ(w.burgers_bonds.size(), 1u);
    return w.burgers_bonds.front().params;
}

using Channel = const BurgersChannel::Params BurgersBond::Params::*;
constexpr std::pair<Channel, const char*> channels[] = {{&BurgersBond::Params::normal, "normal"},
                                                        {&BurgersBond::Params::shear, "shear"},
                                                        {&BurgersBond::Params::twist, "twist"},
                                                        {&BurgersBond::Params::bending, "bending"}};

// Largest relative difference of the four constants of two channels.
double channel_difference(const BurgersChannel::Params& x, const BurgersChannel::Params& y)
{
    return std::max({rel(x.k_maxwell, y.k_maxwell, y.k_maxwell), rel(x.c_maxwell, y.c_maxwell, y.c_maxwell),
                     rel(x.k_kelvin, y.k_kelvin, y.k_kelvin), rel(x.c_kelvin, y.c_kelvin, y.c_kelvin)});
}

BurgersChannel::Params times(const BurgersChannel::Params& c, double factor)
{
    return {c.k_maxwell * factor, c.c_maxwell * factor, c.k_kelvin * factor, c.c_kelvin * factor};
}

TEST(BurgersBondPerContact, ConstantsOfKTimesAreaMakeTheMasticBond)
{
    const BurgersBond::Params from_mastic = bond_of(mastic, r_a, r_b);
    const BurgersBond::Params from_contact = bond_of(same_pair, r_a, r_b);
    // The 16 channel constants: each side a handful of roundings (E/L, x A; K/A, x A): 1e-14.
    for (const auto& [channel, name] : channels)
        EXPECT_LT(channel_difference(from_contact.*channel, from_mastic.*channel), 1e-14) << name;
    EXPECT_EQ(from_contact.area, from_mastic.area);   // the disk does not depend on the input
    EXPECT_EQ(from_contact.inertia, from_mastic.inertia);
    EXPECT_EQ(from_contact.polar, from_mastic.polar);
}

TEST(BurgersBondPerContact, NormalChannelIsTheGivenConstants)
{
    const BurgersBond::Params p = bond_of(same_pair, r_a, r_b);
    const BurgersChannel::Params given{same_pair.k_maxwell, same_pair.c_maxwell, same_pair.k_kelvin, same_pair.c_kelvin};
    EXPECT_LT(channel_difference(p.normal, given), 1e-15);   // (K / A) A: two roundings, 2.2e-16 each
    EXPECT_LT(channel_difference(p.shear, times(given, 1.0 / n_b)), 1e-15);   // theory.md §6.1: shear = normal / n_b
}

TEST(BurgersBondPerContact, MomentChannelsAreNormalTimesIOverAAndShearTimesJOverA)
{
    const BurgersBond::Params p = bond_of(same_pair, r_a, r_b);
    // theory.md §6.2: I/A = R_bar^2/4, J/A = R_bar^2/2 for the disk; a few roundings: 1e-14.
    EXPECT_LT(channel_difference(p.bending, times(p.normal, r_bar * r_bar / 4.0)), 1e-14);
    EXPECT_LT(channel_difference(p.twist, times(p.shear, r_bar * r_bar / 2.0)), 1e-14);
}

TEST(BurgersBondPerContact, SameConstantsGiveEveryBondTheSameNormalChannel)
{
    // Pairs of other sizes: the smaller radius sets A (seed Eq. 5), so A differs by 16x here.
    const BurgersChannel::Params given{same_pair.k_maxwell, same_pair.c_maxwell, same_pair.k_kelvin, same_pair.c_kelvin};
    for (const auto& [ra, rb] : {std::pair{1.0e-3, 2.0e-3}, std::pair{4.0e-3, 4.0e-3}, std::pair{5.0e-3, 0.25e-3}}) {
        const BurgersBond::Params p = bond_of(same_pair, ra, rb);
        EXPECT_LT(channel_difference(p.normal, given), 1e-15) << ra << " " << rb;   // (K / A) A: two roundings
        // The mastic route scales its normal channel with A / (R_a + R_b) (theory.md §6.2 rule 4).
        const double r = lambda * std::min(ra, rb);
        const double scale = pi * r * r / (ra + rb);
        const BurgersBond::Params m = bond_of(mastic, ra, rb);
        EXPECT_LT(rel(m.normal.k_maxwell, mastic.maxwell_modulus * scale, mastic.maxwell_modulus * scale), 1e-14);
    }
}

}  // namespace
}  // namespace adem
