// SPDX-License-Identifier: BSD-3-Clause
// The synthetic ground-truth harness of §4.1 (case (a), exact projections), shared by the Core
// and filter tests and the benchmark: the orthographic image of a straight generalized
// cylinder whose axis runs from (x0, y0, 0) along (cos e, 0, sin e) — e the elevation out of
// the image plane — for `length`, with radius r(t), t in [0, 1].
#ifndef monocle_GeneralizedCylinderTruth_h
#define monocle_GeneralizedCylinderTruth_h

#include <cmath>
#include <vector>

namespace monocle
{
namespace testing
{
struct ProjectedGeneralizedCylinder
{
  std::vector<double> Upper, Lower; ///< the limbs, x y pairs, limbSamples + 1 points each
  std::vector<double> Rim;          ///< the far end's rim, x y pairs, rimSamples points
};

/// The limbs are the projected axis ± r(t) (exact for a cylinder; for a slowly varying radius
/// the error is second order in r'); the rim is the circle of radius r(1) in the plane
/// orthogonal to the axis (basis: the image's y and n × y = (−sin e, 0, cos e)), projected.
template <class Radius>
ProjectedGeneralizedCylinder ProjectStraightGeneralizedCylinder(double x0, double y0,
  double elevation, double length, Radius radius, int limbSamples = 400, int rimSamples = 360)
{
  const double c = std::cos(elevation), s = std::sin(elevation);
  ProjectedGeneralizedCylinder out;
  for (int i = 0; i <= limbSamples; ++i)
  {
    const double t = double(i) / limbSamples;
    out.Upper.insert(out.Upper.end(), { x0 + t * length * c, y0 + radius(t) });
    out.Lower.insert(out.Lower.end(), { x0 + t * length * c, y0 - radius(t) });
  }
  const double r1 = radius(1.0);
  for (int k = 0; k < rimSamples; ++k)
  {
    const double phi = 2 * M_PI * k / rimSamples;
    out.Rim.insert(
      out.Rim.end(), { x0 + length * c - r1 * std::sin(phi) * s, y0 + r1 * std::cos(phi) });
  }
  return out;
}
/// A bent tube of radius r: its axis A(t) = (x0, y0, 0) + t·length·d + bend·(1 − cos 2πt)/2·ŷ,
/// d = (cos e, 0, sin e), a planar curve (in the plane of d and the image's y) that leaves and
/// reaches its ends along d; its cross-sections are circles orthogonal to the local tangent.
/// Limbs: on each ring, the two points whose normal is orthogonal to the view (z); rim: the ring
/// at t = 1. Also the true axis, `limbSamples` + 1 points (x, y, z).
struct ProjectedBentTube : ProjectedGeneralizedCylinder
{
  std::vector<double> Axis; ///< x y z triples
};

inline ProjectedBentTube ProjectBentTube(double x0, double y0, double elevation, double length,
  double bend, double r, int limbSamples = 400, int rimSamples = 360)
{
  const double d[3] = { std::cos(elevation), 0, std::sin(elevation) };
  ProjectedBentTube out;
  const auto axis = [&](double t, double p[3], double tangent[3])
  {
    const double w = bend * (1 - std::cos(2 * M_PI * t)) / 2,
                 dw = bend * M_PI * std::sin(2 * M_PI * t);
    p[0] = x0 + t * length * d[0];
    p[1] = y0 + w;
    p[2] = t * length * d[2];
    tangent[0] = length * d[0];
    tangent[1] = dw;
    tangent[2] = length * d[2];
    const double n =
      std::sqrt(tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2]);
    for (int k = 0; k < 3; ++k)
    {
      tangent[k] /= n;
    }
  };
  // the ring's in-plane basis: u ⟂ T with u_z = 0 (a silhouette direction), v = T × u
  const auto ring = [&](double t, double phi, double q[3])
  {
    double p[3], T[3];
    axis(t, p, T);
    double u[3] = { -T[1], T[0], 0 };
    const double nu = std::hypot(u[0], u[1]);
    u[0] /= nu;
    u[1] /= nu;
    const double v[3] = { T[1] * u[2] - T[2] * u[1], T[2] * u[0] - T[0] * u[2],
      T[0] * u[1] - T[1] * u[0] };
    for (int k = 0; k < 3; ++k)
    {
      q[k] = p[k] + r * (std::cos(phi) * u[k] + std::sin(phi) * v[k]);
    }
  };
  for (int i = 0; i <= limbSamples; ++i)
  {
    const double t = double(i) / limbSamples;
    double q[3], p[3], T[3];
    // the normal at φ = 0 or π is ±u, orthogonal to z: those are the limbs' points
    ring(t, 0, q);
    out.Upper.insert(out.Upper.end(), { q[0], q[1] });
    ring(t, M_PI, q);
    out.Lower.insert(out.Lower.end(), { q[0], q[1] });
    axis(t, p, T);
    out.Axis.insert(out.Axis.end(), { p[0], p[1], p[2] });
  }
  for (int k = 0; k < rimSamples; ++k)
  {
    double q[3];
    ring(1, 2 * M_PI * k / rimSamples, q);
    out.Rim.insert(out.Rim.end(), { q[0], q[1] });
  }
  return out;
}
} // namespace testing
} // namespace monocle

#endif
