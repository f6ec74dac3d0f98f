// lab/affine.cpp -- theory.md §8.1 (see affine.hpp).
#include "lab/affine.hpp"

#include <array>

namespace adem {

namespace {

constexpr std::array<std::array<int, 2>, 6> voigt = {{{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};

}  // namespace

AffineEstimate affine_estimate(const std::vector<AffineSpring>& springs, double volume)
{
    double c[3][3][3][3] = {};
    for (const AffineSpring& s : springs) {
        const double l2 = s.branch.squaredNorm();
        const Vec3 n = s.branch / std::sqrt(l2);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) {
                        const double nnnn = n[i] * n[j] * n[k] * n[l];
                        // K_s n_i delta_jk n_l, symmetrised over (ij) and (kl)
                        const double sym = 0.25 * (n[i] * n[l] * (j == k) + n[i] * n[k] * (j == l)
                                                   + n[j] * n[l] * (i == k) + n[j] * n[k] * (i == l));
                        c[i][j][k][l] += l2 * (s.k_n * nnnn + s.k_s * (sym - nnnn)) / volume;
                    }
    }
    AffineEstimate e;
    e.interactions = springs.size();
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) e.stiffness(a, b) = c[voigt[a][0]][voigt[a][1]][voigt[b][0]][voigt[b][1]];
    double iijj = 0.0, ijij = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            iijj += c[i][i][j][j];
            ijij += c[i][j][i][j];
        }
    e.bulk = iijj / 9.0;
    e.shear = (ijij - iijj / 3.0) / 10.0;
    e.youngs = 9.0 * e.bulk * e.shear / (3.0 * e.bulk + e.shear);
    e.poisson = (3.0 * e.bulk - 2.0 * e.shear) / (2.0 * (3.0 * e.bulk + e.shear));
    return e;
}

std::vector<AffineSpring> affine_springs(const World& w)
{
    std::vector<AffineSpring> out;
    auto branch = [&](BallId a, BallId b) { return Vec3(w.balls[b].position - w.balls[a].position); };
    auto touching = [&](BallId a, BallId b) {
        return branch(a, b).norm() < w.balls[a].radius + w.balls[b].radius;
    };
    for (const auto& c : w.contacts)
        if (touching(c.a, c.b)) out.push_back({branch(c.a, c.b), c.params.k_n, c.params.k_s});
    for (const auto& c : w.burgers_contacts)
        if (touching(c.a, c.b))
            out.push_back({branch(c.a, c.b), c.params.normal.k_maxwell, c.params.shear.k_maxwell});
    for_each_bond_set(w, [&](const auto& set) {
        using Law = typename LawOf<std::decay_t<decltype(set.front())>>::type;
        for (const auto& bond : set) {
            const PairStiffness k = Law::stiffness(bond.params);
            out.push_back({branch(bond.a, bond.b), k.normal, k.shear});
        }
    });
    return out;
}

}  // namespace adem
