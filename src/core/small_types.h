// The engine's small common types, defined once: node numbers, points and vectors in 2D and 3D,
// 3x3 matrices, pi. Every stage includes this header rather than defining its own.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of Vec3
#include <cstdint>

namespace hb {

using Index = int32_t;  // node / edge / face / tet numbers (inputs above 2^31-1 are rejected)
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace hb
