#pragma once
// Scalar and vector types shared by every chapter.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <complex>

namespace dec {

using Real = double;
using Complex = std::complex<double>;

// The one geometric vector type of the student-facing API.
using Vector3 = Eigen::Vector3d;
// Texture coordinates and other planar quantities.
using Vector2 = Eigen::Vector2d;

constexpr double PI = 3.14159265358979323846;

}  // namespace dec
