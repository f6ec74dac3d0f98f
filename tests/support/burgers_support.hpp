// support/burgers_support.hpp -- builders for the Burger's law tests (tests/burgers/):
// closed forms of one channel (theory.md §5.1-5.3) from verification/oracles,
// independent of src/laws, the channel's state equations
// (for the trapezoidal rule solved directly), its update matrix at du = 0,
// drivers that feed a displacement history through BurgersChannel::update, and
// two-ball kinematics with a per-step increment that may change every step.
#pragma once
#include "laws/burgers_channel.hpp"
#include "oracles/burgers_closed_form.hpp"
#include "support/law_support.hpp"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace adem::test {

// Burger's constants of one channel (theory.md §5.1); infinities lock elements.
struct BurgersConstants {
    double k_m = 1.0;   // K_m [N/m]
    double c_m = 1.0;   // C_m [N s/m]
    double k_k = 1.0;   // K_k [N/m]
    double c_k = 1.0;   // C_k [N s/m]

    double tau_m() const { return c_m / k_m; }
    double tau_k() const { return c_k / k_k; }
    BurgersChannel::Params params() const { return {k_m, c_m, k_k, c_k}; }
    BurgersConstants scaled(double factor) const { return {k_m * factor, c_m * factor, k_k * factor, c_k * factor}; }
};

// Constants from K_m, the two times and K_k/K_m.
inline BurgersConstants burgers_from_times(double k_m, double tau_m, double tau_k, double kelvin_ratio)
{
    return {k_m, tau_m * k_m, kelvin_ratio * k_m, tau_k * kelvin_ratio * k_m};
}

// Closed forms of theory.md §5.2 by the independent oracle (verification/oracles).
struct BurgersClosedForm {
    BurgersConstants c;
    oracle::BurgersConstants o;
    double r1, r2;   // rates r1 < 1/tau_k < r2 [1/s]
    explicit BurgersClosedForm(const BurgersConstants& constants)
        : c(constants), o{constants.k_m, constants.c_m, constants.k_k, constants.c_k}
    {
        const oracle::BurgersRates r = oracle::rates(o);
        r1 = r.r1;
        r2 = r.r2;
    }
    double creep(double t) const { return oracle::creep_compliance(o, t); }        // J(t) [m/N]
    double relaxation(double t) const { return oracle::relaxation_modulus(o, t); }  // G(t) [N/m]
    double ramp(double t) const { return t > 0.0 ? oracle::relaxation_integral(o, t) : 0.0; }   // Phi(t)
    // Constant rate v from rest, reversed at t1 (theory.md §5.2): F = v [Phi(t) - 2 Phi(t - t1)].
    double ramp_unload_force(double v, double t1, double t) const { return oracle::ramp_unload_force(o, v, t1, t); }
};

// State equations y' = Jac y + b u' of y = (F, u_k) (theory.md §5.1).
Eigen::Matrix2d burgers_jacobian(const BurgersConstants& c);

// The trapezoidal rule applied to the state equations over one step with mean rate
// du/dt, solved directly as a 2x2 linear system: (I - h Jac) y' = (I + h Jac) y + K_m du e_1.
Eigen::Vector2d trapezoid_step(const BurgersConstants& c, const Eigen::Vector2d& y, double du, double dt);

// Matrix of BurgersChannel::update at du = 0, column by column (the update is linear).
Eigen::Matrix2d update_matrix(const BurgersChannel::Params& p, double dt);

// Eigenvalues of the trapezoidal update, (1 - r dt/2)/(1 + r dt/2), for r1 and r2.
Eigen::Vector2d trapezoid_eigenvalues(const BurgersClosedForm& f, double dt);

// Forces F^1..F^n of a channel driven by du(k), k = 1..n, from state s.
std::vector<double> channel_forces(const BurgersChannel::Params& p, BurgersChannel::State<double> s,
                                   const std::function<double(int)>& du, int steps, double dt);

// Order of convergence from errors at dt and dt/2.
inline double observed_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

// Two balls as in theory.md §3 moved by increments that may change every step:
// `total_stretch` is the separation of A from its start after the step (A at -total n),
// `inc` the increments of that step (as in two_ball_step).
PairKinematics two_ball_kinematics(const TwoBalls& balls, double total_stretch, const TwoBallIncrements& inc,
                                   double dt);

}  // namespace adem::test
