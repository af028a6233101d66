// SPDX-License-Identifier: BSD-3-Clause
// The synthetic ground-truth harness of §4.1 (case (a), exact projections), shared by the Core
// and filter tests and the benchmark: the orthographic image of a straight generalized
// cylinder whose axis runs from (x0, y0, 0) along (cos e, 0, sin e) — e the elevation out of
// the image plane — for `length`, with radius r(t), t in [0, 1].
#ifndef monocle_GeneralizedCylinderTruth_h
#define monocle_GeneralizedCylinderTruth_h

#include <algorithm>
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
/// Issue 17's tubes: a tube of radius r whose axis is a planar curve in any plane,
/// A(t) = origin + t·length·u + w(t)·v, t in [0, 1], u and v orthonormal 3-D vectors spanning
/// the axis plane (an oblique plane: v with a z component; the plane need not contain the
/// projected chord's perpendicular), w(t) the offset in the plane (w(0) = w(1) = 0 for a chord
/// along u). Cross-sections are circles orthogonal to the tangent. Limbs as ProjectBentTube's;
/// both end rings whole (Rim at t = 1, Base at t = 0, `rimSamples` points each), and each as it
/// is seen: whole when its cap's outward normal (+T at t = 1, −T at t = 0) faces the viewer
/// (z > 0), otherwise the half whose tube surface faces the viewer (RimSeen, BaseSeen, open
/// curves). Also the true axis and the unit tangents at both ends.
struct ProjectedTube : ProjectedBentTube
{
  std::vector<double> Base, RimSeen, BaseSeen;
  double Tangent0[3] = { 0, 0, 0 }, Tangent1[3] = { 0, 0, 0 };
  double Length = 0; ///< the 3-D axis' arc length
};

template <class Offset, class Slope>
ProjectedTube ProjectPlanarTube(const double origin[3], const double u[3], const double v[3],
  double length, Offset w, Slope dw, double r, int limbSamples = 400, int rimSamples = 360)
{
  ProjectedTube out;
  const auto axis = [&](double t, double p[3], double tangent[3])
  {
    double n = 0;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = origin[k] + t * length * u[k] + w(t) * v[k];
      tangent[k] = length * u[k] + dw(t) * v[k];
      n += tangent[k] * tangent[k];
    }
    for (int k = 0; k < 3; ++k)
    {
      tangent[k] /= std::sqrt(n);
    }
  };
  // the ring's basis: a ⟂ T with a_z = 0 (a silhouette direction), b = T × a
  const auto ring = [&](double t, double phi, double q[3], double radial[3])
  {
    double p[3], T[3];
    axis(t, p, T);
    double a[3] = { -T[1], T[0], 0 };
    const double na = std::hypot(a[0], a[1]);
    a[0] /= na;
    a[1] /= na;
    const double b[3] = { T[1] * a[2] - T[2] * a[1], T[2] * a[0] - T[0] * a[2],
      T[0] * a[1] - T[1] * a[0] };
    for (int k = 0; k < 3; ++k)
    {
      radial[k] = std::cos(phi) * a[k] + std::sin(phi) * b[k];
      q[k] = p[k] + r * radial[k];
    }
  };
  double previous[3] = { 0, 0, 0 };
  for (int i = 0; i <= limbSamples; ++i)
  {
    const double t = double(i) / limbSamples;
    double q[3], radial[3], p[3], T[3];
    ring(t, 0, q, radial);
    out.Upper.insert(out.Upper.end(), { q[0], q[1] });
    ring(t, M_PI, q, radial);
    out.Lower.insert(out.Lower.end(), { q[0], q[1] });
    axis(t, p, T);
    out.Axis.insert(out.Axis.end(), { p[0], p[1], p[2] });
    if (i > 0)
    {
      out.Length += std::sqrt((p[0] - previous[0]) * (p[0] - previous[0]) +
        (p[1] - previous[1]) * (p[1] - previous[1]) + (p[2] - previous[2]) * (p[2] - previous[2]));
    }
    std::copy(p, p + 3, previous);
    if (i == 0)
    {
      std::copy(T, T + 3, out.Tangent0);
    }
    if (i == limbSamples)
    {
      std::copy(T, T + 3, out.Tangent1);
    }
  }
  for (const double t : { 0.0, 1.0 })
  {
    auto& whole = t == 0 ? out.Base : out.Rim;
    auto& seen = t == 0 ? out.BaseSeen : out.RimSeen;
    const double outward = t == 0 ? -out.Tangent0[2] : out.Tangent1[2];
    // the seen half, as one open run: start where the surface turns away
    int start = 0;
    for (int k = 0; k < rimSamples; ++k)
    {
      double q[3], radial[3], qn[3], rn[3];
      ring(t, 2 * M_PI * k / rimSamples, q, radial);
      ring(t, 2 * M_PI * (k + 1) / rimSamples, qn, rn);
      if (radial[2] < 0 && rn[2] >= 0)
      {
        start = k + 1;
      }
    }
    for (int k = 0; k < rimSamples; ++k)
    {
      double q[3], radial[3];
      ring(t, 2 * M_PI * k / rimSamples, q, radial);
      whole.insert(whole.end(), { q[0], q[1] });
      ring(t, 2 * M_PI * (start + k) / rimSamples, q, radial);
      if (outward > 0 || radial[2] >= 0)
      {
        seen.insert(seen.end(), { q[0], q[1] });
      }
    }
  }
  return out;
}
} // namespace testing
} // namespace monocle

#endif
