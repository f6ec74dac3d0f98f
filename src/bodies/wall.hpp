// bodies/wall.hpp -- rigid boundaries: a plane (platen) and the inside of a
// cylinder (mould). Walls translate at a prescribed velocity and measure the
// force the balls exert on them (the reaction). They carry their own contact
// springs k_n^w, k_s^w (infinite = rigid) and friction f_w (theory.md §1.1).
#pragma once
#include "core/types.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace adem {

struct Wall {
    enum class Kind { plane, cylinder };
    std::string name;
    Kind kind = Kind::plane;
    Vec3 point = Vec3::Zero();        // plane: a point on it; cylinder: a point on the axis  [m]
    Vec3 direction = Vec3::UnitZ();   // plane: unit normal towards the balls; cylinder: unit axis
    double radius = 0.0;              // cylinder inner radius   [m]
    Vec3 velocity = Vec3::Zero();     // prescribed translation  [m/s]
    double k_n = std::numeric_limits<double>::infinity();   // wall normal spring  [N/m]
    double k_s = std::numeric_limits<double>::infinity();   // wall shear spring   [N/m]
    double friction = 0.0;            // f_w [-]
    Vec3 force = Vec3::Zero();        // force exerted on the wall by the balls, last step [N]

    // Distance h from a centre x to the surface and the unit normal from x towards it.
    // Plane: balls live on the side `direction` points to; cylinder: balls live inside.
    void surface(const Vec3& x, double& h, Vec3& normal) const
    {
        if (kind == Kind::plane) {
            h = (x - point).dot(direction);
            normal = -direction;
            return;
        }
        const Vec3 rel = x - point;
        const Vec3 radial = rel - rel.dot(direction) * direction;
        const double rho = radial.norm();
        h = radius - rho;
        // On the axis every direction is as good; pick one perpendicular to the axis.
        normal = rho > 0.0 ? Vec3(radial / rho) : Vec3(direction.unitOrthogonal());
    }
};

}  // namespace adem
