// laws/bond_disk.hpp -- what every bond law shares: the disk a bond occupies (seed Eqs. 5, 8),
// the extreme stresses on its rim (seed Eqs. 6-7) and the mode in which it breaks
// (theory.md §2.1, §2.3), and the loads a bond carries, whatever its law.
#pragma once
#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace adem {

enum class BreakMode : std::uint8_t { none = 0, tension = 1, shear = 2, both = 3 };

// The loads a bond carries on a, whatever its law (for output and measurement).
struct BondLoads {
    double force_n = 0.0;            // compression positive [N]
    Vec3 force_s = Vec3::Zero();     // [N]
    double moment_n = 0.0;           // [N m]
    Vec3 moment_s = Vec3::Zero();    // [N m]
};

// The disk a bond occupies, shared by every bond law (theory.md §2.1).
struct BondDisk {
    double radius = 0.0;    // R_bar = lambda min(R_a, R_b)  [m]
    double area = 0.0;      // A = pi R_bar^2                [m^2]
    double inertia = 0.0;   // I = pi R_bar^4 / 4            [m^4]
    double polar = 0.0;     // J = pi R_bar^4 / 2            [m^4]
};
inline BondDisk bond_disk(double radius_multiplier, double r_a, double r_b)
{
    BondDisk d;
    d.radius = radius_multiplier * std::min(r_a, r_b);     // seed Eq. 5: R_bar = lambda min(R_a, R_b)
    const double r2 = d.radius * d.radius;
    d.area = std::numbers::pi * r2;                         // seed Eq. 5: A = pi R_bar^2
    d.inertia = std::numbers::pi * r2 * r2 / 4.0;           // seed Eq. 8
    d.polar = std::numbers::pi * r2 * r2 / 2.0;             // J = 2 I, the disk's polar moment (theory.md §2.1)
    return d;
}

// Extreme stresses on the rim of a bond disk (radius R_bar, area A, moments I and J),
// shared by every bond law (seed Eqs. 6-7, moment factor 1; theory.md §2.3).
inline double rim_sigma_max(double area, double inertia, double radius, double force_n, const Vec3& moment_s)
{
    return -force_n / area + moment_s.norm() * radius / inertia;   // seed Eq. 6, tension positive
}
inline double rim_tau_max(double area, double polar, double radius, const Vec3& force_s, double moment_n)
{
    return force_s.norm() / area + std::abs(moment_n) * radius / polar;   // seed Eq. 7
}
inline BreakMode break_mode(double sigma_max, double tau_max, double sigma_c, double tau_c)
{
    const bool tension = sigma_max >= sigma_c, shear = tau_max >= tau_c;
    return tension && shear ? BreakMode::both : tension ? BreakMode::tension : shear ? BreakMode::shear : BreakMode::none;
}

}  // namespace adem
