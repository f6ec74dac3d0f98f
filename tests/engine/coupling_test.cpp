// What acts at a bonded pair that also overlaps (Settings::bond_only, scene [bonds] coupling;
// theory.md §6.3). Two prescribed balls are bonded while they overlap by U0 and then pulled
// apart at a constant rate, so that the bond's incremental force turns tensile and the bond
// breaks by tension while the balls still overlap:
//  - bond and contact: F_n = k_n U + K_n (U - U0): the linear contact, from the whole overlap
//    (theory.md §1.2), beside the bond's incremental force (theory.md §2.2);
//  - bond only: F_n = K_n (U - U0) while the bond is intact and no contact is in the set; from
//    the step after the break the pair carries a fresh linear contact, k_n U.
// Both: after the break F_n = k_n U. Tolerance 1e-12 relative: a sum of two products.
#include "detect/neighbour_list.hpp"
#include "engine/step.hpp"
#include "support/world_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace adem {
namespace {

constexpr double radius = 1.0e-3;          // [m]
constexpr double overlap0 = 1.0e-2 * radius;   // U0 [m]
constexpr double speed = 2.5e-2;           // pull-back rate [m/s]

struct Pulled {
    World w;
    double k_n = 0.0;   // the linear contact's k_n [N/m]
    double k_b = 0.0;   // the bond's K_n = k_bar_n A [N/m]
    std::size_t contacts_after_bonding = 0;   // the contact set right after bond_pairs, before any rebuild
};

Pulled bonded_overlapping_pair(bool bond_only)
{
    Pulled p;
    p.w = test::world_from_positions({Vec3::Zero(), Vec3(2.0 * radius - overlap0, 0, 0)}, radius,
                                     test::material(2650.0, 1.0e9, 2.5, 0.5));
    for (Ball& b : p.w.balls) b.fixed = true;
    p.w.balls[1].velocity = Vec3(speed, 0, 0);
    // sigma_c: the bond breaks once the pull has taken back about half the overlap.
    BondSpec spec = test::bond_spec(1.0e9, 2.5, 0.5, 1.0, 1.0e30);
    spec.bond_only = bond_only;
    p.w.settings.dt_fixed = 1.0e-7;   // 2.5e-9 m per step: the break after about 2000 steps
    prepare(p.w);   // the contact set of the overlapping pair, before the bond is made
    bond_pairs(p.w, spec, {{0, 1}});
    p.contacts_after_bonding = p.w.contacts.size();
    p.k_b = ParallelBond::stiffness(p.w.bonds[0].params).normal;
    const double area = p.w.bonds[0].params.area;
    p.w.bonds[0].params.sigma_c = 0.5 * p.k_b * overlap0 / area;
    p.k_n = linear_contact_params(p.w.springs_of(0), p.w.springs_of(1)).k_n;
    prepare(p.w);
    return p;
}

void pull_until_broken_and_check(bool bond_only)
{
    Pulled p = bonded_overlapping_pair(bond_only);
    World& w = p.w;
    EXPECT_EQ(p.contacts_after_bonding, bond_only ? 0u : 1u) << "bonding takes the pair out of the set under bond_only";
    EXPECT_EQ(w.contacts.empty(), bond_only) << "a bonded pair is in the contact set only beside its bond";
    int intact_steps = 0, after_steps = 0;
    double worst_intact = 0.0, worst_after = 0.0;
    bool broke = false;
    for (int n = 0; n < 5000 && after_steps < 20; ++n) {
        const bool intact_before = !w.bonds.empty();
        advance(w);   // ends with the loads at the new positions
        const double overlap = 2.0 * radius - (w.balls[1].position - w.balls[0].position).norm();
        ASSERT_GT(overlap, 0.0) << "the balls separated before the bond broke";
        const double f_n = -w.force[0].x();   // compression positive; ball 0 is pushed towards -x
        if (intact_before && !w.bonds.empty()) {
            const double bond = p.k_b * (overlap - overlap0);
            const double expected = bond_only ? bond : p.k_n * overlap + bond;
            worst_intact = std::max(worst_intact, std::abs(f_n - expected) / (p.k_n * overlap0));
            EXPECT_EQ(w.contacts.empty(), bond_only) << "step " << n;
            ++intact_steps;
        } else if (broke) {
            worst_after = std::max(worst_after, std::abs(f_n - p.k_n * overlap) / (p.k_n * overlap0));
            ++after_steps;
        }
        if (intact_before && w.bonds.empty()) {
            broke = true;
            ASSERT_EQ(w.contacts.size(), 1u) << "the broken bond's pair goes on under the contact law";
            EXPECT_TRUE(w.contacts[0].state.shear_force.isZero()) << "a fresh contact";
        }
    }
    ASSERT_TRUE(broke);
    EXPECT_GT(intact_steps, 100);
    EXPECT_EQ(after_steps, 20);
    EXPECT_LT(worst_intact, 1.0e-12);
    EXPECT_LT(worst_after, 1.0e-12);
}

TEST(BondCoupling, BondAndContactCarryTheSumUntilTheBondBreaks) { pull_until_broken_and_check(false); }

TEST(BondCoupling, BondOnlyCarriesTheBondAloneThenAFreshContact) { pull_until_broken_and_check(true); }

// The set keeps the rule across neighbour-list rebuilds: a rebuild neither brings a bonded
// pair back into the contact set nor drops a freed one that still overlaps.
TEST(BondCoupling, RebuildsKeepBondedPairsOutOfTheContactSet)
{
    Pulled p = bonded_overlapping_pair(true);
    for (int n = 0; n < 5; ++n) {
        update_neighbour_lists(p.w);
        EXPECT_TRUE(p.w.contacts.empty());
    }
    p.w.bonds.clear();
    update_neighbour_lists(p.w);
    EXPECT_EQ(p.w.contacts.size(), 1u);
}

}  // namespace
}  // namespace adem
