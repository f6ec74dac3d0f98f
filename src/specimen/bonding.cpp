#include "specimen/bonding.hpp"

#include "detect/neighbour_list.hpp"

#include <algorithm>

namespace adem {

namespace {

template <class Pair>
void sort_unique(std::vector<Pair>& set)
{
    std::sort(set.begin(), set.end(), [](const auto& x, const auto& y) { return std::pair(x.a, x.b) < std::pair(y.a, y.b); });
    set.erase(std::unique(set.begin(), set.end(), [](const auto& x, const auto& y) { return x.a == y.a && x.b == y.b; }),
              set.end());
}

}  // namespace

BurgersFibre burgers_fibre(const BurgersBondInput& input, double radius_multiplier, double r_a, double r_b)
{
    if (const auto* m = std::get_if<MasticBurgers>(&input)) {
        const double length = r_a + r_b;                                   // theory.md §6.2 rule 4 (as seed Eq. 2)
        return {m->maxwell_modulus / length, m->maxwell_viscosity / length, m->kelvin_modulus / length,
                m->kelvin_viscosity / length};
    }
    const auto& c = std::get<PerContactBurgers>(input);
    const double area = bond_disk(radius_multiplier, r_a, r_b).area;       // theory.md §6.2: k = K / A
    return {c.k_maxwell / area, c.c_maxwell / area, c.k_kelvin / area, c.c_kelvin / area};
}

void bond_pairs(World& w, const BondSpec& spec, const std::vector<std::pair<BallId, BallId>>& pairs)
{
    for (auto [a, b] : pairs) {
        if (a > b) std::swap(a, b);
        require(a != b && a >= 0 && b < static_cast<BallId>(w.balls.size()), "bond between invalid balls");
        require(w.balls[a].clump < 0 || w.balls[a].clump != w.balls[b].clump, "bond between pebbles of one clump");
        const double r_a = w.balls[a].radius, r_b = w.balls[b].radius;
        const double sigma_c = draw_strength(spec.tensile, spec.seed, a, b, 0);
        const double tau_c = draw_strength(spec.shear, spec.seed, a, b, 1);
        if (spec.law == BondSpec::Law::parallel_bond) {
            BallPair<ParallelBond> bond;
            bond.a = a;
            bond.b = b;
            bond.params = parallel_bond_params(spec.modulus, spec.stiffness_ratio, spec.radius_multiplier, r_a, r_b,
                                               sigma_c, tau_c);
            w.bonds.push_back(bond);
        } else {
            const BurgersFibre fibre = burgers_fibre(spec.burgers, spec.radius_multiplier, r_a, r_b);
            BallPair<BurgersBond> bond;
            bond.a = a;
            bond.b = b;
            bond.params = burgers_bond_params(fibre, spec.stiffness_ratio, spec.radius_multiplier, r_a, r_b, sigma_c, tau_c);
            w.burgers_bonds.push_back(bond);
        }
    }
    sort_unique(w.bonds);
    sort_unique(w.burgers_bonds);
    w.settings.bond_only = spec.bond_only;
    if (spec.bond_only) drop_bonded_contacts(w);   // theory.md §6.3
}

std::size_t bond_close_pairs(World& w, const BondSpec& spec, double gap_tolerance)
{
    std::vector<std::pair<BallId, BallId>> keep;
    for (auto [a, b] : find_close_pairs(w.balls, gap_tolerance)) {
        const double gap = (w.balls[b].position - w.balls[a].position).norm() - w.balls[a].radius - w.balls[b].radius;
        if (gap <= gap_tolerance) keep.emplace_back(a, b);
    }
    const std::size_t before = w.bond_count();
    bond_pairs(w, spec, keep);
    return w.bond_count() - before;
}

}  // namespace adem
