// bodies/clump.hpp -- a rigid clump of overlapping balls (pebbles), theory.md §7.2.
//
// Choices:
//  - Pebbles are ordinary `Ball`s in World::balls with `Ball::clump` = the clump's
//    index (-1 for a free ball), so detection, contact laws, walls and output see
//    balls. Pairs inside one clump are never contacts or bonds (detect/, bonding.cpp).
//  - Mass properties (theory.md §7.2 choice): pebble masses and inertias summed
//    with the parallel-axis theorem; an overlap is counted in each pebble that holds
//    it. The true solid mass of the union is obtained by scaling the pebble density
//    (two_ball_shape(): density_factor).
//  - The body frame is the principal frame: `orientation` maps principal axes to
//    space, `body_inertia` holds the principal moments in ascending order, and
//    `body_offsets` are the pebble centres rho_p in that frame.
//  - State at step n: X^n, q^n; V^{n-1/2}, L^{n-1/2} (space frame) and the spin
//    omega^{n-1/2} = omega(q*) of the last step (theory.md §7.2), used by local
//    damping and for pebble velocities. At the start `spin` = omega(q^0, L^0).
//  - A `fixed` clump has its motion prescribed: V and spin stay as given.
//  - Loads applied to a pebble (Ball::applied_force/moment) act on the clump with
//    their lever arm about X; gravity acts on each pebble's mass.
#pragma once
#include "bodies/ball.hpp"

#include <vector>

namespace adem {

struct Clump {
    std::vector<BallId> pebbles;
    std::vector<Vec3> body_offsets;             // rho_p, pebble centre in the body frame  [m]
    Vec3 position = Vec3::Zero();               // X^n, centre of mass           [m]
    Vec3 velocity = Vec3::Zero();               // V^{n-1/2}                     [m/s]
    Vec3 angular_momentum = Vec3::Zero();       // L^{n-1/2}, space frame, about X  [kg m^2/s]
    Vec3 spin = Vec3::Zero();                   // omega^{n-1/2}                 [rad/s]
    Quat orientation = Quat::Identity();        // q^n: principal body frame -> space frame
    Vec3 body_inertia = Vec3::Zero();           // principal moments, ascending  [kg m^2]
    double mass = 0.0;                          // [kg]
    bool fixed = false;                         // motion prescribed
};

// omega(q) = R(q) I_b^{-1} R(q)^T L (theory.md §7.2) [rad/s].
inline Vec3 clump_spin_of(const Quat& q, const Vec3& body_inertia, const Vec3& angular_momentum)
{
    const Mat3 r = q.toRotationMatrix();
    return r * (r.transpose() * angular_momentum).cwiseQuotient(body_inertia);
}

// L = R(q) I_b R(q)^T omega [kg m^2/s].
inline Vec3 clump_angular_momentum_of(const Quat& q, const Vec3& body_inertia, const Vec3& spin)
{
    const Mat3 r = q.toRotationMatrix();
    return r * (r.transpose() * spin).cwiseProduct(body_inertia);
}

// A clump of the listed balls, at rest, from their present centres, masses and
// inertias (theory.md §7.2); marks them Ball::clump = index. Needs >= 1 pebble and
// a non-degenerate inertia (all principal moments > 0).
Clump make_clump(std::vector<Ball>& balls, const std::vector<BallId>& pebbles, int index);

// Pebbles from the clump's state (theory.md §7.2 step 4): x_p = X + R(q) rho_p,
// v_p = V + omega x (x_p - X), spin omega, orientation q.
void place_pebbles(const Clump& c, std::vector<Ball>& balls);

// Sets V, omega (and L = R I_b R^T omega) and the pebble velocities.
void set_clump_motion(Clump& c, std::vector<Ball>& balls, const Vec3& velocity, const Vec3& spin);

// Two equal pebbles that replace a sphere of radius R with aspect ratio
// a = length/width = (d + 2r)/(2r) >= 1 (d = centre distance). Choice: "same
// volume" is the union volume (two balls minus their lens) = 4/3 pi R^3; the true
// solid mass rho 4/3 pi R^3 is kept by giving the pebbles the density
// rho x density_factor (theory.md §7.2 counts the lens in each pebble).
struct TwoBallShape {
    double radius = 0.0;           // pebble radius r [m]
    double distance = 0.0;         // centre distance d = 2 r (a - 1) [m]
    double density_factor = 0.0;   // union volume / (2 x pebble volume) [-]
};
TwoBallShape two_ball_shape(double sphere_radius, double aspect_ratio);

// Appends the two pebbles (axis along orientation * x) and their clump, centred at
// `centre`, solid density `density` (true mass of the union); returns the clump index.
int add_two_ball_clump(std::vector<Ball>& balls, std::vector<Clump>& clumps, const Vec3& centre,
                       double sphere_radius, double aspect_ratio, const Quat& orientation, double density,
                       int material);

}  // namespace adem
