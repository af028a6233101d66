// SPDX-License-Identifier: BSD-3-Clause
// Private to Perspective*.cxx (not installed): the camera geometry that the calibrations
// (Perspective.cxx) and §4.1 under perspective (PerspectiveCylinder.cxx) share.
#ifndef MonoclePerspectiveInternal_h
#define MonoclePerspectiveInternal_h

#include "Perspective.h"

#include <Eigen/Dense>

#include <array>

namespace monocle
{
namespace detail
{
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

inline Vector3 ToEigen(const std::array<double, 3>& v)
{
  return { v[0], v[1], v[2] };
}
inline std::array<double, 3> FromEigen(const Vector3& v)
{
  return { v[0], v[1], v[2] };
}

/// m ∝ K d: image (homogeneous) of the ray direction d (Camera.h's frame)
inline Matrix3 ImageOfRays(double f, const std::array<double, 2>& p)
{
  Matrix3 k;
  k << f, 0, -p[0], 0, f, -p[1], 0, 0, -1;
  return k;
}

/// the ray direction d = K⁻¹ m through image point m (z = −1)
inline Vector3 RayOf(const std::array<double, 2>& m, double f, const std::array<double, 2>& p)
{
  return { (m[0] - p[0]) / f, (m[1] - p[1]) / f, -1.0 };
}

/// the ellipse's conic matrix (image coordinates); PerspectiveError for a degenerate ellipse
Matrix3 ConicOf(const ImageEllipse& e);

/// contract 2 for a camera of focal f and principal point p, a circle of radius 1
std::array<CirclePose, 2> Poses(
  const ImageEllipse& ellipse, double f, const std::array<double, 2>& p);

/// closest points of the line X + s·a (a unit) and the ray t·u (u unit) from the origin
void CommonPerpendicular(
  const Vector3& x, const Vector3& a, const Vector3& u, double& s, double& distance);
} // namespace detail
} // namespace monocle

#endif
