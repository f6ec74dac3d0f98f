// laws/burgers_channel.hpp -- one Burger's channel: a Maxwell element (K_m, C_m) in
// series with a Kelvin element (K_k parallel C_k) (physics.md §5).
//
// Driven by the total displacement increment du of one step; state (F, u_k).
// Trapezoidal (Crank-Nicolson) update, physics.md §5.4 (PFC style):
//   A = 1 + K_k dt/(2 C_k),  B = 1 - K_k dt/(2 C_k)
//   C = 1/K_m + dt/(2 C_m) + dt/(2 A C_k),  D = dt/(2 C_m) + dt/(2 A C_k) - 1/K_m
//   F' = (du + (1 - B/A) u_k - D F) / C,   u_k' = (B u_k + dt/(2 C_k) (F' + F)) / A
// Second order, A-stable (not L-stable: rings with |rho| -> 1 when tau << dt).
// Locked elements by infinities: C_m = inf (no Maxwell flow), C_k = inf (no Kelvin
// creep), K_m = inf (no instantaneous spring); never K_k = inf (inf/inf).
// "Displacement" and "force" stand for any channel: rotation and moment included.
// T is double (normal, twist) or Vec3 (shear, bending: in-plane vectors, updated
// component-wise; the update is linear).
#pragma once
#include "core/check.hpp"
#include "core/types.hpp"

#include <cmath>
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

    template <class T>
    static State<T> update(const Params& p, const State<T>& s, const T& du, double dt)
    {
        const double h = 0.5 * dt;                                   // physics.md §5.4
        const double a = 1.0 + p.k_kelvin * h / p.c_kelvin;
        const double b = 1.0 - p.k_kelvin * h / p.c_kelvin;
        const double c = 1.0 / p.k_maxwell + h / p.c_maxwell + h / (a * p.c_kelvin);
        const double d = h / p.c_maxwell + h / (a * p.c_kelvin) - 1.0 / p.k_maxwell;
        State<T> next;
        next.force = (du + (1.0 - b / a) * s.u_kelvin - d * s.force) / c;
        next.u_kelvin = (b * s.u_kelvin + (h / p.c_kelvin) * (next.force + s.force)) / a;
        return next;
    }

    // The displacement increment that produces force F' from state s (force-driven inverse).
    template <class T>
    static T increment_for(const Params& p, const State<T>& s, const T& next_force, double dt)
    {
        const double h = 0.5 * dt;
        const double a = 1.0 + p.k_kelvin * h / p.c_kelvin;
        const double b = 1.0 - p.k_kelvin * h / p.c_kelvin;
        const double c = 1.0 / p.k_maxwell + h / p.c_maxwell + h / (a * p.c_kelvin);
        const double d = h / p.c_maxwell + h / (a * p.c_kelvin) - 1.0 / p.k_maxwell;
        return T(c * next_force + d * s.force - (1.0 - b / a) * s.u_kelvin);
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
        return out;
    }
};

}  // namespace adem
