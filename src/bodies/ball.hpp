// bodies/ball.hpp -- a rigid sphere and the material it is made of.
#pragma once
#include "core/types.hpp"

#include <string>

namespace adem {

// Ball material: contact springs of seed Eqs. 1, 3 and friction (theory.md §1).
struct Material {
    std::string name;
    double density = 0.0;           // [kg/m^3]
    double contact_modulus = 0.0;   // E_c, gives k_n = 4 R E_c (seed Eq. 1)   [Pa]
    double stiffness_ratio = 0.0;   // n = k_n / k_s (seed Eq. 3)               [-]
    double friction = 0.0;          // f, ball-ball friction coefficient       [-]
};

// State at step n: position x^n, velocity and spin at the half step n - 1/2
// (theory.md §7.1). A `fixed` ball has its whole motion prescribed: velocity
// and spin stay as given, and its contact load is measured, not integrated.
struct Ball {
    Vec3 position = Vec3::Zero();         // [m]
    Vec3 velocity = Vec3::Zero();         // v^{n-1/2}      [m/s]
    Vec3 spin = Vec3::Zero();             // omega^{n-1/2}  [rad/s]
    Quat orientation = Quat::Identity();  // body frame -> space frame
    double radius = 0.0;                  // [m]
    double mass = 0.0;                    // [kg]
    double inertia = 0.0;                 // 2/5 m R^2     [kg m^2]
    int material = 0;                     // index into World::materials
    int clump = -1;                       // index into World::clumps of its clump, -1: free ball
    bool fixed = false;                   // motion prescribed (all six degrees of freedom)
    Vec3 applied_force = Vec3::Zero();    // constant external force   [N]
    Vec3 applied_moment = Vec3::Zero();   // constant external moment  [N m]
};

// A ball of uniform density (theory.md §7.1: I = 2/5 m R^2).
inline Ball make_ball(const Vec3& position, double radius, double density, int material)
{
    Ball b;
    b.position = position;
    b.radius = radius;
    b.mass = density * 4.0 / 3.0 * 3.14159265358979323846 * radius * radius * radius;
    b.inertia = 0.4 * b.mass * radius * radius;
    b.material = material;
    return b;
}

}  // namespace adem
