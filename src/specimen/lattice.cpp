#include "specimen/lattice.hpp"

#include <cmath>

namespace adem {

std::vector<Vec3> hcp_lattice(double r, const Vec3& lo, const Vec3& hi)
{
    // Rows along x at spacing 2r; rows in a layer offset by r, spaced sqrt(3) r in y;
    // layer B shifted by (r, r/sqrt(3)) and spaced 2 sqrt(2/3) r in z.
    std::vector<Vec3> out;
    const double dy = std::sqrt(3.0) * r, dz = 2.0 * std::sqrt(2.0 / 3.0) * r;
    for (int k = 0;; ++k) {
        const double z = lo.z() + r + k * dz;
        if (z + r > hi.z()) break;
        const double shift_x = (k % 2) ? r : 0.0, shift_y = (k % 2) ? r / std::sqrt(3.0) : 0.0;
        for (int j = 0;; ++j) {
            const double y = lo.y() + r + shift_y + j * dy;
            if (y + r > hi.y()) break;
            const double row_x = ((j % 2) ? r : 0.0) + shift_x;
            for (int i = 0;; ++i) {
                const double x = lo.x() + r + row_x + 2.0 * r * i;
                if (x + r > hi.x()) break;
                out.emplace_back(x, y, z);
            }
        }
    }
    return out;
}

std::vector<Vec3> fcc_lattice(double a, const Eigen::Vector3i& n, const Vec3& origin)
{
    const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    std::vector<Vec3> out;
    out.reserve(4 * n.prod());
    for (int k = 0; k < n.z(); ++k)
        for (int j = 0; j < n.y(); ++j)
            for (int i = 0; i < n.x(); ++i)
                for (const Vec3& b : basis) out.push_back(origin + a * (Vec3(i, j, k) + b));
    return out;
}

std::vector<Vec3> chain_positions(int n, double r, const Vec3& origin)
{
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) out.push_back(origin + Vec3(2.0 * r * i, 0.0, 0.0));
    return out;
}

}  // namespace adem
