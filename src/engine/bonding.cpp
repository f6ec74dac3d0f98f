#include "engine/bonding.hpp"

#include "detect/neighbour_list.hpp"

#include <algorithm>

namespace adem {

void bond_pairs(World& w, const BondSpec& spec, const std::vector<std::pair<BallId, BallId>>& pairs)
{
    for (auto [a, b] : pairs) {
        if (a > b) std::swap(a, b);
        require(a != b && a >= 0 && b < static_cast<BallId>(w.balls.size()), "bond between invalid balls");
        BallPair<ParallelBond> bond;
        bond.a = a;
        bond.b = b;
        bond.params = parallel_bond_params(spec.modulus, spec.stiffness_ratio, spec.radius_multiplier,
                                           w.balls[a].radius, w.balls[b].radius,
                                           draw_strength(spec.tensile, spec.seed, a, b, 0),
                                           draw_strength(spec.shear, spec.seed, a, b, 1));
        w.bonds.push_back(bond);
    }
    std::sort(w.bonds.begin(), w.bonds.end(),
              [](const auto& x, const auto& y) { return std::pair(x.a, x.b) < std::pair(y.a, y.b); });
    w.bonds.erase(std::unique(w.bonds.begin(), w.bonds.end(),
                              [](const auto& x, const auto& y) { return x.a == y.a && x.b == y.b; }),
                  w.bonds.end());
}

std::size_t bond_close_pairs(World& w, const BondSpec& spec, double gap_tolerance)
{
    std::vector<std::pair<BallId, BallId>> keep;
    for (auto [a, b] : find_close_pairs(w.balls, gap_tolerance)) {
        const double gap = (w.balls[b].position - w.balls[a].position).norm() - w.balls[a].radius - w.balls[b].radius;
        if (gap <= gap_tolerance) keep.emplace_back(a, b);
    }
    const std::size_t before = w.bonds.size();
    bond_pairs(w, spec, keep);
    return w.bonds.size() - before;
}

}  // namespace adem
