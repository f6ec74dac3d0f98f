// laws/law.hpp -- what every contact law provides (checked at compile time).
//
// A law is a struct used as a namespace: constant Params, evolving State, a
// Result of one update, a pure update(params, state, geometry, dt), and a check
// of its parameters that returns the problems found (empty when valid).
// Stiffness is what the time-step estimate of theory.md §7.3 needs. Contact laws
// (ContactLaw) and bond laws (BondLaw) add the Result fields the step reads.
#pragma once
#include "core/check.hpp"
#include "geometry/contact_geometry.hpp"
#include "laws/bond_disk.hpp"

#include <concepts>
#include <vector>

namespace adem {

// Stiffnesses a law presents to the bodies it joins (theory.md §7.3).
struct PairStiffness {
    double normal = 0.0;    // [N/m]
    double shear = 0.0;     // [N/m]
    double bending = 0.0;   // [N m/rad]
    double twisting = 0.0;  // [N m/rad]
};

// Every law: one pure update, a check of its parameters, the stiffness it presents and
// the energy its springs store. The step (engine/step.cpp) relies on these Result fields:
//   state        the pair's new state, stored when the pair carries on
//   force_on_a   force on body a [N]; b receives its negative
//   couple_on_a  couple on a, besides the force's moment about a's centre [N m]
template <class L>
concept Law = requires(const typename L::Params& p, const typename L::State& s, const ContactGeometry& g,
                       double dt, const typename L::Result& r) {
    { L::update(p, s, g, dt) } -> std::same_as<typename L::Result>;
    { L::check(p) } -> std::same_as<std::vector<Problem>>;
    { L::stiffness(p) } -> std::same_as<PairStiffness>;
    { L::stored_energy(p, s) } -> std::same_as<double>;
    { r.state } -> std::convertible_to<typename L::State>;
    { r.force_on_a } -> std::convertible_to<Vec3>;
    { r.couple_on_a } -> std::convertible_to<Vec3>;
};

// The force a contact carries, as its last update left it (output: the force network).
struct ContactForce {
    double normal = 0.0;              // F_n on a, compression positive [N]
    Vec3 shear = Vec3::Zero();        // F_s on a, in the contact plane [N]
};

// A contact law acts only while its bodies touch:
//   active       the bodies touch and the loads apply (false: no load, no memory)
// and it reports the force of a stored state at the overlap U_n [m] of its last update.
template <class L>
concept ContactLaw = Law<L> && requires(const typename L::Params& p, const typename L::State& s,
                                        const typename L::Result& r, double overlap) {
    { r.active } -> std::convertible_to<bool>;
    { L::force(p, s, overlap) } -> std::same_as<ContactForce>;
};

// A bond law carries load until it breaks (seed Eqs. 6-7, theory.md §2.3):
//   broken       the bond broke in this update: it leaves its set and carries nothing
//   mode, sigma_max, tau_max   how it broke and the rim stresses that broke it [Pa]
// and it reports the loads and rim stresses of a stored state (output, measurement).
template <class L>
concept BondLaw = Law<L> && requires(const typename L::Params& p, const typename L::State& s,
                                     const typename L::Result& r) {
    { r.broken } -> std::convertible_to<bool>;
    { r.mode } -> std::convertible_to<BreakMode>;
    { r.sigma_max } -> std::convertible_to<double>;
    { r.tau_max } -> std::convertible_to<double>;
    { L::loads(s) } -> std::same_as<BondLoads>;
    { L::sigma_max(p, s) } -> std::same_as<double>;
    { L::tau_max(p, s) } -> std::same_as<double>;
};

// Series combination of two springs (PFC's rule, theory.md §1.1); a zero spring gives zero,
// an infinite one (rigid wall) gives the other.
inline double series(double k_a, double k_b)
{
    if (k_a == 0.0 || k_b == 0.0) return 0.0;
    if (std::isinf(k_a)) return k_b;
    if (std::isinf(k_b)) return k_a;
    return k_a * k_b / (k_a + k_b);
}

}  // namespace adem
