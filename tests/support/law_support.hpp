// support/law_support.hpp -- builders for the pure law tests (tests/laws/):
// two-ball kinematics, prescribed motions driven step by step through a law's
// update with the state fed back, the engine's lever-arm rule, disk quadrature.
//
// Every motion is given as the kinematics at step k = 1..N: positions x^k and
// the velocities and spins of the increment that led there (theory.md §0.3).
// Positions are moved with the motion, so the geometry the law sees is exact.
#pragma once
#include "geometry/contact_geometry.hpp"
#include "laws/linear_contact.hpp"
#include "laws/parallel_bond.hpp"

#include <functional>
#include <vector>

namespace adem::test {

// Kinematics of both balls at one step.
struct PairKinematics {
    BodyMotion a, b;
};

// Two balls as in theory.md §3: A at the origin, B at d n, d = r_a + r_b + gap.
struct TwoBalls {
    double r_a = 1.0;                // [m]
    double r_b = 1.0;                // [m]
    double gap = 0.0;                // initial gap, < 0 for an overlap [m]
    Vec3 normal = Vec3::UnitX();     // n, unit
    Vec3 tangent = Vec3::UnitY();    // t, unit, perpendicular to n
    double distance() const { return r_a + r_b + gap; }
};

// Per-step increments of the motions of the table of theory.md §3 (any combination).
struct TwoBallIncrements {
    double stretch = 0.0;      // A moves by -stretch n per step (negative: approach)   [m]
    double co_rotation = 0.0;  // both balls spin about t by this angle per step, fixed centres [rad]
    double bending = 0.0;      // relative rotation about t per step by counter-rotation, no shear [rad]
    double twist = 0.0;        // A spins about n by this angle per step                [rad]
    double a_rotation = 0.0;   // A alone spins about t by this angle per step (C3.3b)  [rad]
};

// Kinematics at step k (k = 0: the initial rest state) of the increments above.
PairKinematics two_ball_step(const TwoBalls& balls, const TwoBallIncrements& inc, int k, double dt);

// Rigid rotation of the pair about `centre` with spin `omega` [rad/s]: positions at step k
// from the exact rotation by k |omega| dt, velocities omega x (x^k - centre), spins omega,
// so the relative velocity at the contact point vanishes (theory.md §0.4).
PairKinematics rigid_rotation_step(const Vec3& x_a0, const Vec3& x_b0, const Vec3& centre,
                                   const Vec3& omega, int k, double dt);

inline ContactGeometry geometry_of(const PairKinematics& k, double r_a, double r_b)
{
    return ball_ball_geometry(k.a, r_a, k.b, r_b);
}

// The same physical pair seen with the roles of a and b exchanged.
inline PairKinematics swapped(const PairKinematics& k) { return {k.b, k.a}; }

using Motion = std::function<PairKinematics(int k)>;

// One step of a drive: the geometry seen and the law's result.
template <class Law>
struct Step {
    ContactGeometry geometry;
    typename Law::Result result;
};

// Drive `steps` increments of `motion` through Law::update, feeding the state back.
// A parallel bond stops at the step it breaks (that step is the last entry).
template <class Law>
std::vector<Step<Law>> drive(const typename Law::Params& p, typename Law::State s, double r_a,
                             double r_b, const Motion& motion, int steps, double dt)
{
    std::vector<Step<Law>> out;
    out.reserve(static_cast<std::size_t>(steps));
    for (int k = 1; k <= steps; ++k) {
        const ContactGeometry g = geometry_of(motion(k), r_a, r_b);
        const typename Law::Result r = Law::update(p, s, g, dt);
        out.push_back({g, r});
        s = r.state;
        if constexpr (requires { r.broken; })
            if (r.broken) break;
    }
    return out;
}

// Loads on the two physical balls from a pair's force and couple on a, by the
// engine's rule (geometry/contact_geometry.hpp, theory.md §0.2).
struct BallLoads {
    Vec3 force_a, moment_a, force_b, moment_b;   // [N], [N m] about each centre
};
inline BallLoads loads_on_balls(const ContactGeometry& g, const Vec3& force_on_a, const Vec3& couple_on_a)
{
    return {force_on_a, g.branch_a.cross(force_on_a) + couple_on_a, -force_on_a,
            g.branch_b.cross(-force_on_a) - couple_on_a};
}

// Quadrature points of the disk |p| <= radius normal to `normal` (Gauss-Legendre in r,
// midpoint trapezoid in angle, as disk_integral): weights sum to the area; exact for
// polynomials of degree <= 2 radial - 2 in p and angular/2 - 1 in the angle.
struct DiskPoint {
    Vec3 p;          // in-plane position from the disk centre [m]
    double weight;   // area element [m^2]
};
std::vector<DiskPoint> disk_points(double radius, const Vec3& normal, int radial, int angular);

// Integral of f(p) over the disk |p| <= radius in the plane normal to `normal`
// (Gauss-Legendre in r, trapezoid in angle): exact to round-off for polynomials of
// degree <= 2 * radial_points - 2 in p and angular_points/2 - 1 in the angle.
double disk_integral(double radius, const Vec3& normal, const std::function<double(const Vec3&)>& f,
                     int radial_points = 8, int angular_points = 32);
Vec3 disk_integral_vec(double radius, const Vec3& normal, const std::function<Vec3(const Vec3&)>& f,
                       int radial_points = 8, int angular_points = 32);

// Two unit vectors spanning the plane normal to n (right-handed with n).
void plane_basis(const Vec3& n, Vec3& e1, Vec3& e2);

// Relative difference |x - y| / scale, the measure every law test asserts on.
inline double rel(const Vec3& x, const Vec3& y, double scale) { return (x - y).norm() / scale; }
inline double rel(double x, double y, double scale) { return std::abs(x - y) / scale; }

}  // namespace adem::test
