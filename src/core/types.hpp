// core/types.hpp -- the vector types of the whole code. SI units throughout.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

namespace adem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

using BallId = std::int32_t;   // index into World::balls; pairs are keyed smaller id first
using WallId = std::int32_t;   // index into World::walls

// Rotation by the rotation vector theta (axis * angle) [rad]: exp map of theory.md §7.2.
inline Quat rotation_from_vector(const Vec3& theta)
{
    const double angle = theta.norm();
    if (angle == 0.0) return Quat::Identity();
    double c, s_over_angle;   // cos(angle/2), sin(angle/2)/angle
    if (angle < 2.0e-3) {     // Taylor, exact to round-off (next terms < 1e-3^8/8!)
        const double h2 = 0.25 * angle * angle;   // (angle/2)^2
        c = 1.0 - 0.5 * h2 * (1.0 - h2 / 12.0 * (1.0 - h2 / 30.0));
        s_over_angle = 0.5 * (1.0 - h2 / 6.0 * (1.0 - h2 / 20.0 * (1.0 - h2 / 42.0)));
    } else {
        c = std::cos(0.5 * angle);
        s_over_angle = std::sin(0.5 * angle) / angle;
    }
    return Quat(c, s_over_angle * theta.x(), s_over_angle * theta.y(), s_over_angle * theta.z());
}

}  // namespace adem
