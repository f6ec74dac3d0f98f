// cases/burgers/scene_reference.hpp -- the closed form a two-ball Burger's scene follows,
// computed here from the scene's own constants (never from the engine's).
//
// The first tracked bond ([output] track_bonds) of the scene must be a Burger's bond. Its
// normal channel's constants are the [bonds] table's per-contact constants, or follow from
// its mastic moduli and the two balls' radii by the rule of theory.md §6.2 (fibres
// k = E/(R_a + R_b) over the disk area A = pi (lambda min(R_a, R_b))^2). Two load histories have a closed form (theory.md §5.2):
//   creep: the free ball of the pair pulled by its constant applied force F0 from t = 0,
//          no [[schedule]] change of either ball: F_n = -F0, stretch = F0 J(t) (inertia
//          ignored: the quasi-static answer);
//   rate:  both balls prescribed, approach rate v = (v_a - v_b) . n, reversed at most once
//          at the same speed by a [[schedule]] velocity change applied at the step boundary
//          t1: F_n = v Phi(t), stretch = -v t, then F_n = v [Phi(t) - 2 Phi(t - t1)],
//          stretch = -v (2 t1 - t).
// Anything else (a second change, another speed, a spin or load change) is refused with
// one problem naming the [[schedule]] entry, so a case never compares with the wrong answer.
#pragma once
#include "io/scene.hpp"
#include "oracles/burgers_closed_form.hpp"

#include <optional>

namespace adem::verify {

struct BondReference {
    enum class Load { creep, rate };
    Load load = Load::creep;
    BallId a = 0, b = 0;                     // the tracked bond
    oracle::BurgersConstants normal;         // its normal channel [N/m, N s/m]
    double pull = 0.0;                       // creep: F0 pulling the pair apart [N]
    double rate = 0.0;                       // rate: approach rate v (< 0 stretches) [m/s]
    std::optional<double> reversal;          // rate: t1, the step boundary of the reversal [s]

    double force_n(double t) const;          // compression positive [N]
    double stretch(double t) const;          // d - d0 [m]
};

// The reference of scene `s` (as read, not yet run) for the load `load`, at time step dt
// (the step boundary of a reversal depends on it). Throws InputError naming s.path and
// every field that keeps the scene from following the closed form.
BondReference bond_reference(const Scene& s, BondReference::Load load, double dt);

}  // namespace adem::verify
