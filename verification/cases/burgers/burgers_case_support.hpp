// cases/burgers/burgers_case_support.hpp -- what several Burger's cases share: one channel
// written as the oracle's four constants, the mastic of theory.md §9.2 as one channel and as
// bond fibres, the channel driven step by step, the trapezoid's error bound for a ramp, the
// reversed ramp's closed form, a zero crossing of a history, and two balls built in code, bonded
// or not.
//
// A Burger's channel is a Maxwell element (spring K_m, dashpot C_m) in series with a Kelvin
// element (spring K_k parallel to dashpot C_k), theory.md §5.1. The DEM advances it one time
// step at a time with the trapezoidal update of theory.md §5.4 (laws/burgers_channel.hpp). The
// cases of this folder put that update, the bond and the contact built from it, and two
// shipped scenes next to two independent judges: the closed forms of verification/oracles
// (algebra) and SUNDIALS CVODE on the state equations (numerical integration).
//
// How the tolerances are reasoned (theory.md §5.4, "Error size"). The trapezoidal rule on a
// decaying mode exp(-r t) makes an error of at most (r dt)^2 / (12 e) of the mode's amplitude,
// at its worst time t = 1/r. A ramp from rest is the sum of the modes w_i (1 - exp(-r_i t)),
// so it stays within v sum_i w_i (r_i dt)^2 / 12 of v Phi; a ramp reversed once is three
// ramps superposed, three times that. The factor 1/e is kept as a margin, so a case that is
// right sits near 0.37 of its bound.
#pragma once
#include "cases/case_support.hpp"

#include "laws/burgers_bond.hpp"
#include "laws/burgers_channel.hpp"
#include "oracles/burgers_closed_form.hpp"
#include "world/world.hpp"

#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace adem::verify::burgers {

inline constexpr double pi = std::numbers::pi;
inline constexpr double inf = std::numeric_limits<double>::infinity();

using Constants = oracle::BurgersConstants;          // K_m, C_m, K_k, C_k of one channel
using ChannelState = BurgersChannel::State<double>;  // (F, u_k) of a scalar channel

// The same four constants as the law's parameters, and the channel's two times.
BurgersChannel::Params params_of(const Constants& c);
double tau_m(const Constants& c);   // C_m / K_m  [s]
double tau_k(const Constants& c);   // C_k / K_k  [s]
// Every constant times f (a channel per area scaled by a disk integral, theory.md §6.1).
Constants scaled(const Constants& c, double f);

// The mastic of theory.md §9.2 read as one channel (its moduli below times 1e-3 m, which
// keeps both times): K_m = 2e6 N/m, C_m = 4e6 N s/m, K_k = 1e6 N/m, C_k = 0.5e6 N s/m, so
// tau_m = 2 s and tau_k = 0.5 s.
inline constexpr Constants mastic{2.0e6, 4.0e6, 1.0e6, 0.5e6};

// The same mastic as a uniaxial Burger's material (theory.md §9.2), and as the per-area
// fibres of a bond between two balls whose radii sum to r_sum, by rule 4 of theory.md §6.2:
// k_mn = E1/r_sum, c_mn = eta1/r_sum, k_kn = E2/r_sum, c_kn = eta2/r_sum.
inline constexpr double mastic_e1 = 2.0e9;     // E1, Maxwell modulus    [Pa]
inline constexpr double mastic_eta1 = 4.0e9;   // eta1, Maxwell viscosity [Pa s]
inline constexpr double mastic_e2 = 1.0e9;     // E2, Kelvin modulus     [Pa]
inline constexpr double mastic_eta2 = 0.5e9;   // eta2, Kelvin viscosity [Pa s]
BurgersFibre mastic_fibres(double r_sum);
// A fibre's four per-area constants read as one channel's (the channel of a unit area).
Constants per_area(const BurgersFibre& f);

// log2(coarse / fine): the order observed when dt halves between two errors.
double observed_order(double coarse, double fine);

// The channel's forces after steps 1..n from state s, fed the increments du(k), k = 1..n.
std::vector<double> channel_forces(const BurgersChannel::Params& p, ChannelState s, const std::function<double(int)>& du,
                                   int n, double dt);

// Creep under a constant force F0 from the post-jump state (F = F0, u_k = 0, u = F0/K_m,
// theory.md §5.4): each step asks the force-driven inverse for the increment that keeps F0,
// then updates with it. The displacement and the force after steps 1..n.
struct CreepHistory {
    std::vector<double> u;       // [m]
    std::vector<double> force;   // [N]
};
CreepHistory channel_creep(const Constants& c, double f0, int n, double dt);

// The trapezoid's bound for a ramp at rate v from rest: |v| sum_i w_i (r_i dt)^2 / 12.
double ramp_bound(const Constants& c, double v, double dt);

// The ramp reversed at t1 at the same rate (theory.md §5.2): v Phi(t), then
// v [Phi(t) - 2 Phi(t - t1)].
double load_unload_force(const Constants& c, double v, double t1, double t);

// The first downward zero crossing of f after index `from`, linearly interpolated between
// the two rows that bracket it; NaN if f never crosses.
double zero_crossing(const std::vector<double>& t, const std::vector<double>& f, std::size_t from);

// Two balls of radii r_a and r_b and one density, ball a at the origin and ball b on the
// x axis with the given gap between their surfaces; no ball-ball contact law. Their material
// (E_c = 1 GPa, n = 2, friction 0.5) acts only where a case switches a contact law on.
World two_balls(double r_a, double r_b, double gap, double density);
// The same two balls, touching, joined by one Burger's bond from ball 0 to ball 1 with the
// fibres f, shear ratio n_b, radius multiplier lambda and strengths sigma_c, tau_c [Pa].
World bonded_balls(double r_a, double r_b, double density, const BurgersFibre& f, double n_b, double lambda,
                   double sigma_c, double tau_c);

}  // namespace adem::verify::burgers
