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
} // namespace testing
} // namespace monocle

#endif
