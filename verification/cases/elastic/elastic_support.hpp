// cases/elastic/elastic_support.hpp -- what several elastic cases share: the closed-form
// springs of a contact and of a parallel bond (theory.md §1.1, §2.1), the constants a
// shipped two-ball or impact scene gives its closed form, the history comparison of the
// two-ball cases, the exact quadrature of the bond disk, and the one-spring oscillator of
// the time-stepping cases (theory.md §7.3, §22).
//
// Every closed form here is computed from the scene's moduli, radii and motions by the
// rules of theory.md, never from the constants the engine derived for itself, so that a
// wrong rule in the engine shows up as a failed check instead of being copied.
#pragma once
#include "cases/case_support.hpp"
#include "cases/shipped_scene.hpp"

#include "io/scene.hpp"
#include "specimen/bonding.hpp"

#include <functional>
#include <string>
#include <vector>

namespace adem::verify {

// Two springs in series, k_a k_b / (k_a + k_b); an infinite spring (a rigid wall) leaves the
// other one (theory.md §1.1).
double in_series(double k_a, double k_b);

// The springs of one parallel bond by theory.md §2.1 (seed Eqs. 2, 4, 5, 8).
struct BondSprings {
    double k_nb = 0.0;      // K_nb = E_bar / (R_a + R_b)        [Pa/m]
    double k_sb = 0.0;      // K_sb = K_nb / n_bar                [Pa/m]
    double r_bar = 0.0;     // R_bar = lambda min(R_a, R_b)       [m]
    double area = 0.0;      // A = pi R_bar^2                     [m^2]
    double inertia = 0.0;   // I = pi R_bar^4 / 4                 [m^4]
    double polar = 0.0;     // J = pi R_bar^4 / 2                 [m^4]
};
BondSprings bond_springs(double e_bar, double n_bar, double lambda, double r_a, double r_b);
// The same for the [bonds] table of a scene (its modulus, stiffness ratio and lambda).
BondSprings bond_springs(const BondSpec& spec, const Ball& a, const Ball& b);

// A shipped two-ball scene as read: the first tracked bond joins A (ball `a` of the pair)
// and B; its springs, the pair's geometry and the linear contact the pair would have.
// Throws std::runtime_error naming the scene when it has no [bonds] parallel bond or no
// tracked bond, so a case never compares a scene with the wrong closed form.
struct TwoBallScene {
    Ball a, b;                     // as the scene gives them (velocities and spins imposed)
    BondSprings bond;
    Vec3 normal = Vec3::UnitX();   // n = (x_B - x_A) / d, from A to B                      [-]
    double distance = 0.0;         // d = |x_B - x_A|                                       [m]
    double approach = 0.0;         // (v_A - v_B) . n: > 0 closes the pair, < 0 opens it    [m/s]
    double contact_k_n = 0.0;      // 4 R_a E_c,a and 4 R_b E_c,b in series (theory.md §1.1) [N/m]
};
TwoBallScene two_ball_scene(const Scene& read);

// The two-ball cases' tolerance, relative: none of their motions turns the normal, so the
// incremental bond must give its closed form to round-off (theory.md §3).
constexpr double two_ball_tolerance = 1e-9;

// One column of a two-ball history against its closed form f(t), as two checks: `what` at
// the end, and the largest relative deviation over every row with a non-zero reference, both
// to two_ball_tolerance. Draws `file`: the engine's points (every tenth row) on the closed
// form, against time in ms.
struct HistoryCheck {
    std::string column;                          // history column, e.g. "bond.0-1.force_n"
    std::string what;                            // the quantity, with its unit
    std::function<double(double)> closed_form;   // of the time [s]
    std::string file, title, y_label;            // the figure
};
void check_history(const CaseContext& ctx, CaseResult& r, const SceneRun& run, const HistoryCheck& h);

// A ball of a shipped impact scene as read: the constants of theory.md §21.
struct ImpactBall {
    double radius = 0.0;            // R                                          [m]
    double mass = 0.0;              // m = rho 4/3 pi R^3                         [kg]
    double k_n = 0.0;               // its own normal spring 4 R E_c (seed Eq. 1) [N/m]
    double friction = 0.0;          // f of its material                          [-]
    Vec3 position = Vec3::Zero();   // as given                                   [m]
    Vec3 velocity = Vec3::Zero();   // as given: v^0                              [m/s]
};
ImpactBall impact_ball(const World& read, BallId i);

// Time between the first and the last history row with a non-zero force in the column [s].
double contact_duration(const SceneRun& run, const std::string& force_column);

// The two series of an impact figure: the history column against the closed form f(s) of
// the time s = t - t_contact since first touch, from 0.3 to 1.3 half periods pi / omega
// around it.
std::vector<PlotSeries> through_contact(const SceneRun& run, const std::string& column, double t_contact,
                                        double omega, const std::function<double(double)>& closed_form,
                                        const std::string& closed_form_title);

// A ball dropped on the first wall of a shipped impact scene: the ball's own spring in series
// with the wall's (theory.md §1.1) and the half oscillation it makes while they overlap
// (theory.md §21.1).
struct BallOnWall {
    ImpactBall ball;       // ball 0 as read
    Wall wall;             // wall 0 as read
    double k_n = 0.0;      // K_n of the pair                        [N/m]
    double omega = 0.0;    // sqrt(K_n / m)                          [rad/s]
    double v_n = 0.0;      // speed onto the wall, -v . wall normal  [m/s]
};
BallOnWall ball_on_wall(const World& read);

// Nodes and weights of a product quadrature of the disk of radius R: 3-point Gauss-Legendre
// in r (weights include r dr), n_theta equal angles. Exact for the integrands r and r^3 of A,
// I and J and for the linear stress fields of theory.md §2.3.
struct DiskQuadrature {
    std::vector<double> r, w_r;
    int n_theta = 16;
};
DiskQuadrature disk_quadrature(double radius);

// The oscillator of the time-stepping cases: a free ball bonded to a held ball of the same
// size, linear contact off, no gravity. Its axial mode is one spring k = K_nb A (theory.md
// §7.3); the bond is strong enough never to break.
constexpr double oscillator_radius = 1.0e-3;           // R of both balls          [m]
constexpr double oscillator_density = 2650.0;          // rho                      [kg/m^3]
constexpr double oscillator_contact_modulus = 1.0e9;   // E_c (contact is off)     [Pa]
constexpr double oscillator_contact_ratio = 2.5;       // n                        [-]
constexpr double oscillator_bond_modulus = 1.0e9;      // E_bar                    [Pa]
constexpr double oscillator_bond_ratio = 2.5;          // n_bar                    [-]
constexpr double oscillator_lambda = 0.5;              // lambda                   [-]

struct Oscillator {
    World w;               // prepared, dt = omega_dt / omega
    BondSprings bond;      // of the one bond, by theory.md §2.1
    double k = 0.0;        // axial spring K_nb A     [N/m]
    double mass = 0.0;     // of the free ball        [kg]
    double omega = 0.0;    // sqrt(k / mass)          [rad/s]
    double rest = 0.0;     // x of the free ball at rest, 2 R [m]
};
// The free ball starts at its rest position with v^{1/2} = v0 and spin0; local damping alpha.
Oscillator oscillator(double omega_dt, double alpha, const Vec3& v0, const Vec3& spin0);

}  // namespace adem::verify
