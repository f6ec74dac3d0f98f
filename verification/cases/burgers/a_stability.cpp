// # A-stability of the trapezoidal channel
//
// With no input (du = 0) one step of the update of theory.md §5.4 is a linear map of the
// state (F, u_k). The trapezoidal rule maps each relaxation mode exp(-r_i t) by
// rho_i = (1 - r_i dt/2)/(1 + r_i dt/2), which lies inside (-1, 1) for every dt > 0: the update
// is A-stable. It is not L-stable: rho -> -1 when r dt >> 1, so a very fast mode is not damped
// out but rings (check C5.7 of theory.md §10; the ringing is the subject of burgers_extremes).
//
// The case is sharp because the 2 x 2 matrix is read from the law itself, by feeding it the
// unit states (1, 0) and (0, 1), while the rates r_i come from the oracle: the eigenvalues of
// the one must be the formula of the other, over ten decades of tau_m/dt and six of
// tau_k/tau_m, and strictly inside the unit circle even at r dt ~ 1e9.
#include "cases/burgers/burgers_cases.hpp"
#include "cases/burgers/burgers_case_support.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace adem::verify {

using namespace burgers;

namespace {

// ## Parameters
//
// The update depends on dt only through tau/dt and the stiffness ratio, so dt = 1 s and
// K_m = 1 N/m lose nothing. tau_m/dt runs over whole decades from tau_m_lo to tau_m_hi.
constexpr double dt = 1.0;                                            // time step    [s]
constexpr double k_m = 1.0;                                           // K_m          [N/m]
constexpr double tau_m_lo = 1e-4;                                     // tau_m / dt   [-]
constexpr double tau_m_hi = 1e6;                                      // tau_m / dt   [-]
constexpr double tau_ratios[] = {1e-3, 1e-2, 0.1, 1.0, 10.0, 1e2, 1e3};   // tau_k / tau_m [-]
constexpr double k_ratios[] = {0.1, 0.3, 1.0, 3.0, 10.0};             // K_k / K_m    [-]

}  // namespace

CaseResult burgers_a_stability(const CaseContext& ctx)
{
    CaseResult res;
    double worst = 0.0, largest = 0.0, imag = 0.0;
    int sets = 0;
    Points law, formula;

    // ## The sweep: the law's matrix and its eigenvalues
    //
    // For each channel the two columns of the matrix are the law's answers to the unit
    // states. Its eigenvalues, sorted, are compared with the sorted formula values; the plot
    // pairs each eigenvalue with the rate whose formula value it matches.
    for (double tm = tau_m_lo; tm <= 1.01 * tau_m_hi; tm *= 10.0)
        for (double tk_ratio : tau_ratios)
            for (double kk_ratio : k_ratios) {
                const double km = k_m, kk = kk_ratio * km;
                const Constants c{km, tm * dt * km, kk, tk_ratio * tm * dt * kk};
                Eigen::Matrix2d m;
                for (int j = 0; j < 2; ++j) {
                    const ChannelState s = BurgersChannel::update(params_of(c), ChannelState{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0}, 0.0, dt);
                    m.col(j) << s.force, s.u_kelvin;
                }
                const Eigen::EigenSolver<Eigen::Matrix2d> es(m);
                imag = std::max(imag, es.eigenvalues().imag().cwiseAbs().maxCoeff());
                Eigen::Vector2d got = es.eigenvalues().real();
                const oracle::BurgersRates r = oracle::rates(c);
                Eigen::Vector2d want((1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt), (1 - 0.5 * r.r2 * dt) / (1 + 0.5 * r.r2 * dt));
                std::sort(got.data(), got.data() + 2);
                std::sort(want.data(), want.data() + 2);
                worst = std::max(worst, (got - want).cwiseAbs().maxCoeff());
                largest = std::max(largest, got.cwiseAbs().maxCoeff());
                const double x1 = r.r1 * dt, x2 = r.r2 * dt;
                const double w1 = (1 - 0.5 * r.r1 * dt) / (1 + 0.5 * r.r1 * dt);
                const bool first_is_r1 = std::abs(got(0) - w1) < std::abs(got(1) - w1);
                law.emplace_back(x1, first_is_r1 ? got(0) : got(1));
                law.emplace_back(x2, first_is_r1 ? got(1) : got(0));
                ++sets;
            }
    for (int k = 0; k <= 300; ++k) {
        const double x = -8.0 + 18.0 * k / 300.0, rd = std::pow(10.0, x);
        formula.emplace_back(rd, (1 - 0.5 * rd) / (1 + 0.5 * rd));
    }

    // ## Comparison
    //
    // The eigenvalues within 1e-6 of the formula, the tolerance of the verification matrix
    // (theory.md §10): a right update differs by round-off, a wrong one by order one, so the
    // loose tolerance costs nothing. The rates are real (theory.md §5.1), so the imaginary
    // parts must vanish to the same 1e-6. And |rho| must be strictly below 1: A-stability
    // admits no tolerance.
    res.checks.push_back(within("eigenvalues of the update vs (1 - r dt/2)/(1 + r dt/2), " + std::to_string(sets) + " sets",
                                0.0, worst, worst, "max abs difference", 1e-6));
    res.checks.push_back(at_most_check("max imaginary part of the eigenvalues (real rates)", 1e-6, imag));
    Check strict = at_most_check("max |rho| over the sweep (A-stable: strictly below 1)", 1.0, largest);
    strict.passed = largest < 1.0;
    res.checks.push_back(strict);

    // ## The figure
    //
    // rho against r dt (log axis): the formula falls from +1 through 0 at r dt = 2 towards -1, and
    // every eigenvalue of the law sits on it.
    figure(ctx, res, "eigenvalues.png",
           {"C5.7 eigenvalues of the trapezoidal channel update, tau/dt 1e-4..1e6, tau_k/tau_m 1e-3..1e3, K_k/K_m 0.1..10",
            "r dt [-]", "rho [-]",
            {series("(1 - r dt/2)/(1 + r dt/2)", formula), series("law's update matrix", law, "points pt 6 ps 0.8")},
            1.0, 1.0, true});
    res.summary = std::to_string(sets) + " sets: eigenvalue error " + fmt(worst) + ", max |rho| = 1 - " + fmt(1.0 - largest);
    return res;
}

}  // namespace adem::verify
