// oracles/cvode_reference.hpp -- a stiff ODE reference: SUNDIALS CVODE (BDF, Newton,
// dense direct solver, caller's analytic Jacobian) behind one small RAII class, and the
// Burger's channel and uniaxial Burger's material driven through it (theory.md §9.1).
//
// Every SUNDIALS call is checked; a failure throws std::runtime_error naming the call,
// its flag and CVODE's own message. An exception thrown by the caller's right-hand side
// or Jacobian is carried across CVODE and rethrown.
//
// Breakpoints are times where the right-hand side may jump (the rate of a prescribed
// input). The solver stops exactly at each one (CVodeSetStopTime), restarts there
// (CVodeReInit) and never takes a step across it. Within a segment [t_a, t_b] the
// right-hand side is called with t clamped to the open interval (t_a, t_b), so a
// piecewise input is seen from the segment's own side whichever one-sided convention
// the caller's callable uses at the jump.
#pragma once

#include "oracles/burgers_closed_form.hpp"

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <vector>

namespace adem::oracle {

class CvodeReference {
public:
    using Rhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& y_dot)>;
    using Jacobian = std::function<void(double t, const Eigen::VectorXd& y, Eigen::MatrixXd& df_dy)>;

    struct Settings {
        double rtol = 1e-10;                 // relative tolerance
        Eigen::VectorXd atol;                // absolute tolerance per component (same size as y0)
        std::vector<double> breakpoints;     // times where the right-hand side may jump [s]
        long max_steps = 1000000;            // per call of advance_to
    };

    CvodeReference(Rhs rhs, Jacobian jacobian, double t0, const Eigen::VectorXd& y0, Settings settings);
    ~CvodeReference();
    CvodeReference(const CvodeReference&) = delete;
    CvodeReference& operator=(const CvodeReference&) = delete;

    // The state at t >= time(); stops and restarts at every breakpoint on the way.
    Eigen::VectorXd advance_to(double t);
    // The states at increasing times (each >= time()).
    std::vector<Eigen::VectorXd> solve_at(const std::vector<double>& times);

    double time() const;
    long steps() const;        // internal steps taken so far, over all segments
    long restarts() const;     // CVodeReInit calls (one per breakpoint crossed)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Tolerances for the Burger's drivers: rtol, and atol given per state component.
struct CvodeTolerances {
    double rtol = 1e-10;
    double atol_0 = 0.0;   // first state component  (F, or u_k for the force-driven form)
    double atol_1 = 0.0;   // second state component (u_k, or u_v)
};

// The right-hand sides the drivers below integrate, and their analytic Jacobians (exposed so
// a test can check one against the other). Displacement-driven y = (F, u_k) (theory.md §5.1,
// §9.1); force-driven creep form y = (u_k, u_v).
Eigen::Vector2d displacement_driven_rate(const BurgersConstants& c, double u_dot, const Eigen::Vector2d& y);
Eigen::Matrix2d displacement_driven_jacobian(const BurgersConstants& c);
Eigen::Vector2d force_driven_rate(const BurgersConstants& c, double force, const Eigen::Vector2d& y);
Eigen::Matrix2d force_driven_jacobian(const BurgersConstants& c);

// Displacement-driven channel (theory.md §5.1), state (F, u_k), analytic Jacobian of
// §9.1. u_dot(t) is the prescribed displacement rate; the initial state is the caller's
// (F = K_m u0, u_k = 0 just after a step u0). Returns (F, u_k) at each output time.
// Requires finite constants with C_k > 0.
struct ChannelState {
    double force = 0.0;      // F    [N]
    double u_kelvin = 0.0;   // u_k  [m]
};
std::vector<ChannelState> integrate_displacement_driven(const BurgersConstants& c,
                                                        const std::function<double(double)>& u_dot,
                                                        ChannelState initial, double t0,
                                                        const std::vector<double>& times,
                                                        const std::vector<double>& breakpoints,
                                                        const CvodeTolerances& tol);

// Force-driven channel in creep form (theory.md §9.1): state (u_k, u_v) with
// u_k' = (F - K_k u_k)/C_k, u_v' = F/C_m, from u_k = u_v = 0 at t0. Returns the total
// displacement u = F(t)/K_m + u_k + u_v at each output time (F at t taken from the right).
std::vector<double> integrate_force_driven(const BurgersConstants& c, const std::function<double(double)>& force,
                                           double t0, const std::vector<double>& times,
                                           const std::vector<double>& breakpoints, const CvodeTolerances& tol);

// The continuum (theory.md §9.1): strain-driven, state (sigma, eps_k), returns sigma;
// stress-driven creep form, returns eps. Same mathematics with E-parameters.
std::vector<double> integrate_strain_driven(const BurgersMaterial& m, const std::function<double(double)>& eps_dot,
                                            double t0, const std::vector<double>& times,
                                            const std::vector<double>& breakpoints, const CvodeTolerances& tol);
std::vector<double> integrate_stress_driven(const BurgersMaterial& m, const std::function<double(double)>& sigma,
                                            double t0, const std::vector<double>& times,
                                            const std::vector<double>& breakpoints, const CvodeTolerances& tol);

}  // namespace adem::oracle
