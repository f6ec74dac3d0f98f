// geometry/contact_geometry.hpp -- the pair geometry every contact law sees.
//
// Conventions, stated once for every contact (theory.md §0.2, §0.3):
//  - pair (a, b): ball-ball, a has the smaller id; ball-wall, a is the ball, b the wall;
//  - normal points from a to b (ball-wall: from the ball centre to the wall);
//  - overlap = -gap > 0 when the bodies interpenetrate;
//  - velocities are those of a relative to b, taken at the contact point;
//  - laws return the force and the couple acting on a; engine/step.cpp adds the
//    lever arms: a gets branch_a x F + M, b gets branch_b x (-F) - M.
#pragma once
#include "core/types.hpp"

#include <cmath>

namespace adem {

struct ContactGeometry {
    Vec3   normal = Vec3::UnitX();          // unit vector, a -> b                        [-]
    double overlap = 0.0;                   // R_a + R_b - d (ball-wall: R - h)            [m]
    Vec3   point = Vec3::Zero();            // contact point, mid-gap or mid-overlap       [m]
    Vec3   branch_a = Vec3::Zero();         // point - centre of a                         [m]
    Vec3   branch_b = Vec3::Zero();         // point - centre of b (wall: zero)            [m]
    Vec3   relative_velocity = Vec3::Zero();  // V of a w.r.t. b at the point (§0.3)     [m/s]
    Vec3   relative_spin = Vec3::Zero();    // omega_a - omega_b                           [rad/s]
    double mean_spin_n = 0.0;               // (omega_a + omega_b)/2 . normal, twist rate  [rad/s]

    double normal_velocity() const { return relative_velocity.dot(normal); }   // > 0: approach
    Vec3   shear_velocity() const { return relative_velocity - normal_velocity() * normal; }
};

// Kinematics of one rigid body, as a contact sees it.
struct BodyMotion {
    Vec3 centre = Vec3::Zero();     // [m]
    Vec3 velocity = Vec3::Zero();   // [m/s]
    Vec3 spin = Vec3::Zero();       // [rad/s]
};

// cos and sin of an angle; the per-step angles of a DEM run are tiny, and below 1e-3 rad
// the Taylor polynomials are exact to round-off (next terms < 1e-3^8/8! ~ 2.5e-29).
inline void cos_sin(double x, double& c, double& s)
{
    if (std::abs(x) < 1.0e-3) {
        const double x2 = x * x;
        c = 1.0 - 0.5 * x2 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
        s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
        return;
    }
    c = std::cos(x);
    s = std::sin(x);
}

// Carry stored in-plane vectors w from the plane normal to n_old into the plane normal
// to n_new, then twist them about n_new by psi [rad] (theory.md §0.4). Exact rotations:
// |w| is kept to round-off. Set up once per pair and step, applied to each vector the
// pair stores in that plane (a bond carries two or four).
struct PlaneCarry {
    PlaneCarry(const Vec3& n_old, const Vec3& n_new, double psi)
        : axis(n_old.cross(n_new)), c(n_old.dot(n_new)), normal(n_new)
    {
        const double s2 = axis.squaredNorm();   // |axis| = sin, n_old . n_new = cos of the swing
        if (s2 > 0.0 && c > 0.0) {
            swing = Swing::small;
            one_plus_c = 1.0 + c;
        } else if (s2 > 0.0) {   // more than a quarter turn: not a contact, but stay exact
            swing = Swing::large;
            const double s = std::sqrt(s2);
            large = Eigen::AngleAxisd(std::atan2(s, c), axis / s);
        }
        if (psi != 0.0) {
            twist = true;
            cos_sin(psi, cos_psi, sin_psi);
            one_minus_cos_psi = 1.0 - cos_psi;
        }
    }

    Vec3 operator()(const Vec3& w) const
    {
        Vec3 out = w;
        // Swing about axis/|axis| by the angle between the unit normals, Rodrigues' formula
        // without trig or roots: (1 - cos)/sin^2 = 1/(1 + cos) since cos^2 + sin^2 = 1.
        if (swing == Swing::small) out = c * w + axis.cross(w) + axis * (axis.dot(w) / one_plus_c);
        else if (swing == Swing::large) out = large * out;
        if (twist)   // twist by psi about n_new, Rodrigues' formula
            out = cos_psi * out + sin_psi * normal.cross(out) + (one_minus_cos_psi * normal.dot(out)) * normal;
        return out;
    }

private:
    enum class Swing { none, small, large };
    Vec3 axis;                        // n_old x n_new
    double c;                         // n_old . n_new
    Vec3 normal;                      // n_new
    Swing swing = Swing::none;
    double one_plus_c = 0.0;
    Eigen::AngleAxisd large;
    bool twist = false;
    double cos_psi = 1.0, sin_psi = 0.0, one_minus_cos_psi = 0.0;
};

// One vector carried as PlaneCarry does.
inline Vec3 carried_into_plane(const Vec3& w, const Vec3& n_old, const Vec3& n_new, double psi)
{
    return PlaneCarry(n_old, n_new, psi)(w);
}

// Ball a (radius r_a) against ball b (radius r_b); theory.md §0.2-0.3.
inline ContactGeometry ball_ball_geometry(const BodyMotion& a, double r_a,
                                          const BodyMotion& b, double r_b)
{
    ContactGeometry g;
    const Vec3 ab = b.centre - a.centre;
    const double d = ab.norm();
    g.normal = ab / d;
    const double gap = d - r_a - r_b;
    g.overlap = -gap;
    g.branch_a = (r_a + 0.5 * gap) * g.normal;
    g.branch_b = -(r_b + 0.5 * gap) * g.normal;
    g.point = a.centre + g.branch_a;
    g.relative_velocity = (a.velocity + a.spin.cross(g.branch_a))
                        - (b.velocity + b.spin.cross(g.branch_b));
    g.relative_spin = a.spin - b.spin;
    g.mean_spin_n = 0.5 * (a.spin + b.spin).dot(g.normal);
    return g;
}

// Ball against a wall surface: `normal` from the ball centre towards the surface,
// `distance` h from the centre to the surface, `wall_velocity` of the surface
// (walls translate only). Shared by the plane and the cylinder (theory.md §0.2).
inline ContactGeometry ball_surface_geometry(const BodyMotion& a, double r_a, const Vec3& normal,
                                             double distance, const Vec3& wall_velocity)
{
    ContactGeometry g;
    g.normal = normal;
    const double gap = distance - r_a;
    g.overlap = -gap;
    g.branch_a = (r_a + 0.5 * gap) * normal;
    g.branch_b = Vec3::Zero();
    g.point = a.centre + g.branch_a;
    g.relative_velocity = a.velocity + a.spin.cross(g.branch_a) - wall_velocity;
    g.relative_spin = a.spin;
    g.mean_spin_n = 0.5 * a.spin.dot(normal);
    return g;
}

// The relative motion of a with respect to b over one step dt, split on the normal (theory.md
// §0.3): approach du_n (> 0 closes the pair), shear displacement du_s (in the plane), twist
// dtheta_n about n and bending dtheta_s (in the plane). What every bond law integrates.
struct StepIncrements {
    double du_n = 0.0;                // [m]
    Vec3 du_s = Vec3::Zero();         // [m]
    double dtheta_n = 0.0;            // [rad]
    Vec3 dtheta_s = Vec3::Zero();     // [rad]
};
inline StepIncrements step_increments(const ContactGeometry& g, double dt)
{
    StepIncrements d;
    d.du_n = g.normal_velocity() * dt;
    d.du_s = g.shear_velocity() * dt;
    const Vec3 dtheta = g.relative_spin * dt;
    d.dtheta_n = dtheta.dot(g.normal);
    d.dtheta_s = dtheta - d.dtheta_n * g.normal;
    return d;
}

}  // namespace adem
