// core/types.hpp -- the vector types of the whole code. SI units throughout.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace adem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

using BallId = std::int32_t;   // index into World::balls; pairs are keyed smaller id first
using WallId = std::int32_t;   // index into World::walls

// Rotation by the rotation vector theta (axis * angle) [rad]: exp map of physics.md §7.2.
inline Quat rotation_from_vector(const Vec3& theta)
{
    const double angle = theta.norm();
    if (angle == 0.0) return Quat::Identity();
    return Quat(Eigen::AngleAxisd(angle, theta / angle));
}

}  // namespace adem
