// laws/law.hpp -- what every contact law provides (checked at compile time).
//
// A law is a struct used as a namespace: constant Params, evolving State, a
// Result of one update, a pure update(params, state, geometry, dt), and a check
// of its parameters that returns the problems found (empty when valid).
// Stiffness is what the time-step estimate of physics.md §7.3 needs.
#pragma once
#include "core/check.hpp"
#include "geometry/contact_geometry.hpp"

#include <concepts>
#include <vector>

namespace adem {

// Stiffnesses a law presents to the bodies it joins (physics.md §7.3).
struct PairStiffness {
    double normal = 0.0;    // [N/m]
    double shear = 0.0;     // [N/m]
    double bending = 0.0;   // [N m/rad]
    double twisting = 0.0;  // [N m/rad]
};

template <class L>
concept ContactLaw = requires(const typename L::Params& p, const typename L::State& s,
                              const ContactGeometry& g, double dt) {
    { L::update(p, s, g, dt) } -> std::same_as<typename L::Result>;
    { L::check(p) } -> std::same_as<std::vector<Problem>>;
    { L::stiffness(p) } -> std::same_as<PairStiffness>;
    { L::stored_energy(p, s) } -> std::same_as<double>;
};

// Series combination of two springs (seed Eq. 1); a zero spring gives zero,
// an infinite one (rigid wall) gives the other.
inline double series(double k_a, double k_b)
{
    if (k_a == 0.0 || k_b == 0.0) return 0.0;
    if (std::isinf(k_a)) return k_b;
    if (std::isinf(k_b)) return k_a;
    return k_a * k_b / (k_a + k_b);
}

}  // namespace adem
