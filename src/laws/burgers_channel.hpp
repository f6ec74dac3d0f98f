// laws/burgers_channel.hpp -- one Burger's channel: a Maxwell element (K_m, C_m) in
// series with a Kelvin element (K_k parallel C_k) (theory.md §5).
//
// Driven by the total displacement increment du of one step; state (F, u_k).
// Trapezoidal (Crank-Nicolson) update of theory.md §5.4 (PFC style), written with
// h = dt/2 and the Kelvin element's step compliance g = h/(C_k + K_k h), x = K_k g:
//   h/(A C_k) = g,  1 - B/A = 2x,  B/A = 1 - 2x,
//   1/C = k_s = 1/(1/K_m + h/C_m + g),  D/C = 1 - 2y,  y = 1/(1 + K_m (h/C_m + g)),
//   F' = k_s (du + 2x u_k) - (1 - 2y) F,   u_k' = (1 - 2x) u_k + g (F' + F),
// algebraically the A, B, C, D form; every coefficient lies in [0, 1] or is a
// compliance/stiffness that saturates at 0 or the largest double instead of giving
// inf/inf, so tiny or subnormal C_k, C_m, huge K_k stay finite (C_k -> 0: x = 1,
// g = 1/K_k, a Maxwell of spring K_m K_k/(K_m + K_k), theory.md §5.3).
// Second order, A-stable (not L-stable: rings with |rho| -> 1 when tau << dt).
// Locked elements by infinities: C_m = inf (no Maxwell flow), C_k = inf (no Kelvin
// creep), K_m = inf (no instantaneous spring); never K_k = inf (inf/inf), never
// K_m = C_m = inf (rigid Maxwell element; with C_k = inf also 0/0): check() says so.
// "Displacement" and "force" stand for any channel: rotation and moment included.
// T is double (normal, twist) or Vec3 (shear, bending: in-plane vectors, updated
// component-wise; the update is linear).
#pragma once
#include "core/check.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace adem {

// Zero of a channel value type (Eigen vectors are not zeroed by T{}).
template <class T>
T zero_value()
{
    if constexpr (std::is_same_v<T, double>) return 0.0;
    else return T::Zero();
}

struct BurgersChannel {
    struct Params {
        double k_maxwell = 0.0;   // K_m  [N/m or N m/rad]
        double c_maxwell = 0.0;   // C_m  [N s/m or N m s/rad]
        double k_kelvin = 0.0;    // K_k  [N/m or N m/rad]
        double c_kelvin = 0.0;    // C_k  [N s/m or N m s/rad]
    };
    template <class T>
    struct State {
        T force = zero_value<T>();      // F, the channel's force (or moment)
        T u_kelvin = zero_value<T>();   // u_k, the Kelvin element's displacement (or rotation)
    };

    // Per-step coefficients of the update (theory.md §5.4 rewritten, see the head).
    struct Coefficients {
        double x = 0.0;         // K_k g = K_k h/(C_k + K_k h) = (1 - B/A)/2, in [0, 1]  [-]
        double g = 0.0;         // h/(A C_k) = h/(C_k + K_k h)  [m/N or rad/(N m)]
        double k_s = 0.0;       // 1/C, the incremental stiffness of the step, <= K_m  [N/m]
        double y = 0.0;         // (1 - D/C)/2 = k_s/K_m, in [0, 1]  [-]
    };
    static Coefficients coefficients(const Params& p, double dt)
    {
        constexpr double big = std::numeric_limits<double>::max();
        const double h = 0.5 * dt;
        const double kh = std::min(p.k_kelvin * h, big);           // no inf: C_k = inf gives x = 0
        Coefficients c;
        c.x = 1.0 / (1.0 + p.c_kelvin / kh);                        // C_k/kh: 0 (x = 1) to inf (x = 0)
        c.g = std::min(h / (p.c_kelvin + kh), big);                 // no inf: g (F' + F) = 0 when F' = -F
        const double a_c = h / p.c_maxwell;                         // Maxwell dashpot over the step
        c.k_s = 1.0 / (1.0 / p.k_maxwell + a_c + c.g);
        c.y = 1.0 / (1.0 + p.k_maxwell * (a_c + c.g));              // K_m = inf: 0
        return c;
    }

    template <class T>
    static State<T> update(const Params& p, const State<T>& s, const T& du, double dt)
    {
        const Coefficients c = coefficients(p, dt);                  // theory.md §5.4
        State<T> next;
        next.force = c.k_s * (du + 2.0 * c.x * s.u_kelvin) - (1.0 - 2.0 * c.y) * s.force;
        next.u_kelvin = (1.0 - 2.0 * c.x) * s.u_kelvin + c.g * (next.force + s.force);
        return next;
    }

    // The state after a step whose force is prescribed as F' (a force the contact actually
    // carried, after a no-tension or slip limit): the Kelvin element moves under that force
    // (theory.md §5.4, the u_k line), as it does in every other step.
    template <class T>
    static State<T> carrying(const Params& p, const State<T>& s, const T& carried_force, double dt)
    {
        const Coefficients c = coefficients(p, dt);
        return {carried_force, T((1.0 - 2.0 * c.x) * s.u_kelvin + c.g * (carried_force + s.force))};
    }

    // The displacement increment that produces force F' from state s (force-driven
    // inverse, theory.md §5.4: du = C F' + D F - (1 - B/A) u_k), as the sum of the
    // Maxwell spring, the Maxwell dashpot and the Kelvin element's increments.
    template <class T>
    static T increment_for(const Params& p, const State<T>& s, const T& next_force, double dt)
    {
        const Coefficients c = coefficients(p, dt);
        const T sum = next_force + s.force;
        return T((next_force - s.force) / p.k_maxwell + (0.5 * dt) * sum / p.c_maxwell
                 + c.g * sum - 2.0 * c.x * s.u_kelvin);
    }

    // Energy held in the two springs (the dashpots hold none).
    static double stored_energy(const Params& p, double force_sq, double u_kelvin_sq)
    {
        return 0.5 * force_sq / p.k_maxwell + 0.5 * p.k_kelvin * u_kelvin_sq;
    }

    static std::vector<Problem> check(const Params& p, const std::string& prefix)
    {
        std::vector<Problem> out;
        auto positive = [&](const char* name, double v, bool inf_ok) {
            if (!(v > 0.0) || (!inf_ok && std::isinf(v)) || std::isnan(v))
                out.push_back({prefix + name, format_number(v),
                               inf_ok ? "must be > 0 (infinite locks the element)" : "must be > 0 and finite"});
        };
        positive("k_maxwell", p.k_maxwell, true);
        positive("c_maxwell", p.c_maxwell, true);
        positive("k_kelvin", p.k_kelvin, false);
        positive("c_kelvin", p.c_kelvin, true);
        // The only infinities left that lock the whole Maxwell element: K_m = C_m = inf leaves
        // a bare Kelvin element with infinite instantaneous stiffness (dt_est = 0), and with
        // C_k = inf as well the update is 0/0 (1/C = 1/0, y = 1/(1 + inf 0)).
        if (std::isinf(p.k_maxwell) && std::isinf(p.c_maxwell) && p.k_maxwell > 0.0 && p.c_maxwell > 0.0)
            out.push_back({prefix + "k_maxwell", format_number(p.k_maxwell),
                           "must be finite when " + prefix + "c_maxwell is infinite too (rigid Maxwell element: "
                           "no instantaneous spring and no flow)"});
        return out;
    }
};

}  // namespace adem
