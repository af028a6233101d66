// SPDX-License-Identifier: BSD-3-Clause
// The perspective truth harness of issue 18, shared by the Core and filter tests: a surface of
// revolution (a tilted cylinder, a cup with rim and base) projected exactly through a pinhole
// camera of a 35 mm-equivalent focal length (Filters/Camera/Core/Camera.h's frame), 640 × 480
// photo.
#ifndef monocle_PerspectiveTruth_h
#define monocle_PerspectiveTruth_h

#include "Camera.h"

#include <Eigen/Dense>

#include <cmath>
#include <utility>
#include <vector>

namespace monocle
{
namespace testing
{
using Vector3 = Eigen::Vector3d;
constexpr int Width = 640, Height = 480;
const double Lenses[] = { 24, 35, 50, 85 };

inline monocle::Camera LensCamera(double mm)
{
  return monocle::Camera::Perspective(
    monocle::FocalLengthFrom35mm(mm, Width, Height), 0.5 * (Width - 1), 0.5 * (Height - 1));
}

inline std::array<double, 2> Project(const monocle::Camera& c, const Vector3& x)
{
  return c.Project({ x[0], x[1], x[2] });
}

/// A surface of revolution r(s) = r0 + slope·s, s in [0, length], axis start + s·a: its rim
/// (s = 0, whole), its limbs (the contour generators seen from the camera centre) and the
/// visible front arc of its base (s = length), projected exactly.
struct RevolutionImage
{
  std::vector<double> Limb1, Limb2, Rim, Base;
};

inline RevolutionImage ProjectRevolution(const monocle::Camera& camera, const Vector3& start,
  const Vector3& a, double r0, double slope, double length)
{
  Vector3 u = a.cross(Vector3::UnitZ()).normalized();
  const Vector3 v = a.cross(u);
  const double wu = start.dot(u), wv = start.dot(v);
  const double rho = std::hypot(wu, wv), psi = std::atan2(wv, wu);
  const auto at = [&](double s, double theta)
  {
    const double r = r0 + slope * s;
    return Project(camera, start + s * a + r * (std::cos(theta) * u + std::sin(theta) * v));
  };
  // contour: start·e(θ) = r'(start·a + s) − r(s)
  const auto contour = [&](double s, int sign)
  {
    const double rhs = slope * (start.dot(a) + s) - (r0 + slope * s);
    return psi + sign * std::acos(rhs / rho);
  };
  RevolutionImage out;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
  {
    const double s = length * i / n;
    for (int sign : { 1, -1 })
    {
      const auto p = at(s, contour(s, sign));
      (sign > 0 ? out.Limb1 : out.Limb2)
        .insert((sign > 0 ? out.Limb1 : out.Limb2).end(), { p[0], p[1] });
    }
  }
  for (int k = 0; k < 360; ++k)
  {
    const auto p = at(0, 2 * M_PI * k / 360);
    out.Rim.insert(out.Rim.end(), { p[0], p[1] });
  }
  // the base's visible arc: from one contour point to the other through the near side
  const double t1 = contour(length, 1), t2 = contour(length, -1);
  const double near = psi + M_PI; // e(θ) most towards the camera (−start)
  double from = t2, to = t1;
  while (to < from)
  {
    to += 2 * M_PI;
  }
  double mid = near;
  while (mid < from)
  {
    mid += 2 * M_PI;
  }
  if (mid > to)
  {
    std::swap(from, to);
    while (to < from)
    {
      to += 2 * M_PI;
    }
  }
  for (int k = 0; k <= 180; ++k)
  {
    const auto p = at(length, from + (to - from) * k / 180);
    out.Base.insert(out.Base.end(), { p[0], p[1] });
  }
  return out;
}

struct Truth
{
  Vector3 Start, Direction;
  double Radius, Slope, Length;
  bool Base;
};

/// the cup: upright, seen from above at `elevation`, centred; the tilted cylinder: turned in
/// the image too, off-centre. Both fill about 60 % of the photo's height.
inline Truth TruthScene(bool cup, double focal)
{
  Truth t;
  if (cup)
  {
    const double elevation = 30 * M_PI / 180;
    t.Radius = 1;
    t.Slope = -0.12;
    t.Length = 2.2;
    t.Base = true;
    t.Direction = Vector3(0, -std::cos(elevation), -std::sin(elevation));
    const double distance = focal * (t.Length + 2 * t.Radius) / (0.6 * Height);
    t.Start = Vector3(0, 0, -distance) - 0.5 * t.Length * t.Direction;
  }
  else
  {
    const double elevation = 40 * M_PI / 180, turn = 35 * M_PI / 180;
    t.Radius = 1;
    t.Slope = 0;
    t.Length = 3;
    t.Base = false;
    t.Direction = Eigen::AngleAxisd(turn, Vector3::UnitZ()) *
      Vector3(0, -std::cos(elevation), -std::sin(elevation));
    const double distance = focal * (t.Length + 2 * t.Radius) / (0.6 * Height);
    t.Start = Vector3(0.12 * distance, 0.06 * distance, -distance) - 0.5 * t.Length * t.Direction;
  }
  return t;
}
} // namespace testing
} // namespace monocle

#endif
