// SPDX-License-Identifier: BSD-3-Clause
// §4.1.2 — generalized-cylinder inference: the sweep of the cross-section's shape along the 3-D
// axis (step 4 of GeneralizedCylinder.h's contract) and the mesh's outward normals. The axis, its
// plane and the main section are found in GeneralizedCylinder.cxx.
#include "GeneralizedCylinderInternal.h"

#include <algorithm>
#include <cmath>

namespace monocle
{
namespace detail
{
/// Step 4: the cross-section's shape, un-foreshortened, as a radius per angle (R bins, unit
/// half-width).
std::vector<double> SectionShape(
  const std::vector<cv::Point2f>& samples, double ratio, int R, const GeneralizedCylinderPart& part)
{
  const double ux = std::cos(part.EllipseAngle), uy = std::sin(part.EllipseAngle);
  std::vector<double> shape(R, 0.0), weight(R, 0.0);
  // the limbs touch the cross-section where it is widest across the axis, so the shape is
  // scaled to unit half-width along the major direction (for an ellipse, its major half-axis;
  // a square-ish section is wider than its fitted ellipse's major half-axis suggests at the sides)
  double halfWidth = 0;
  for (const cv::Point2f& q : samples)
  {
    const double qx = q.x - part.EllipseCentre[0], qy = q.y - part.EllipseCentre[1];
    halfWidth = std::max(halfWidth, std::fabs(qx * ux + qy * uy) / part.EllipseMajor);
  }
  if (!(halfWidth > 0))
  {
    halfWidth = 1;
  }
  for (const cv::Point2f& q : samples)
  {
    const double qx = q.x - part.EllipseCentre[0], qy = q.y - part.EllipseCentre[1];
    const double x = (qx * ux + qy * uy) / (part.EllipseMajor * halfWidth);
    const double y = (-qx * uy + qy * ux) / (part.EllipseMajor * ratio * halfWidth);
    double phi = std::atan2(y, x);
    if (phi < 0)
    {
      phi += 2 * M_PI;
    }
    const int bin = std::min(R - 1, int(phi / (2 * M_PI) * R));
    shape[bin] += std::hypot(x, y);
    weight[bin] += 1;
  }
  for (int j = 0; j < R; ++j)
  {
    // unseen directions: the ellipse
    shape[j] = weight[j] > 0 ? shape[j] / weight[j] : 1.0 / halfWidth;
  }
  return shape;
}

/// The sweep: rings orthogonal to the 3-D axis, the shape's major direction across the axis.
void SweepRings(const std::vector<double>& shape, int R, GeneralizedCylinderPart& part)
{
  const double ux = std::cos(part.EllipseAngle), uy = std::sin(part.EllipseAngle);
  const int n = int(part.Axis.size());
  double axisDirection[3] = { part.Axis.back()[0] - part.Axis.front()[0],
    part.Axis.back()[1] - part.Axis.front()[1], part.Axis.back()[2] - part.Axis.front()[2] };
  {
    const double norm = std::sqrt(axisDirection[0] * axisDirection[0] +
      axisDirection[1] * axisDirection[1] + axisDirection[2] * axisDirection[2]);
    for (double& c : axisDirection)
    {
      c /= norm; // the chord is at least half a pixel (checked in PlaceSections,
                 // GeneralizedCylinder.cxx)
    }
  }
  // the ring's profile at unit radius, once (issue 17: a sine and cosine per vertex were a
  // fourteenth of the part's time)
  std::vector<double> ringX(R), ringY(R);
  for (int j = 0; j < R; ++j)
  {
    const double phi = 2 * M_PI * (j + 0.5) / R;
    ringX[j] = shape[j] * std::cos(phi);
    ringY[j] = shape[j] * std::sin(phi);
  }
  part.Vertices.reserve(size_t(n) * R);
  part.ImagePositions.reserve(size_t(n) * R);
  for (int i = 0; i < n; ++i)
  {
    const auto& p = part.Axis[i];
    const auto& before = part.Axis[std::max(0, i - 1)];
    const auto& after = part.Axis[std::min(n - 1, i + 1)];
    double t[3] = { after[0] - before[0], after[1] - before[1], after[2] - before[2] };
    double tn = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (!(tn > 1e-9))
    {
      // neighbours at one point (symmetry lines sharing a centre): the axis's own direction
      t[0] = axisDirection[0];
      t[1] = axisDirection[1];
      t[2] = axisDirection[2];
      tn = 1;
    }
    for (double& c : t)
    {
      c /= tn;
    }
    // e1 = t × z (in the image plane, across the axis), towards the ellipse's major direction
    double e1[3] = { t[1], -t[0], 0.0 };
    double e1n = std::hypot(e1[0], e1[1]);
    if (!(e1n > 1e-9))
    {
      e1[0] = axisDirection[1]; // t along the view: across the projected chord instead
      e1[1] = -axisDirection[0];
      e1n = std::hypot(e1[0], e1[1]);
    }
    e1[0] /= e1n;
    e1[1] /= e1n;
    if (e1[0] * ux + e1[1] * uy < 0)
    {
      e1[0] = -e1[0];
      e1[1] = -e1[1];
    }
    const double e2[3] = { t[1] * e1[2] - t[2] * e1[1], t[2] * e1[0] - t[0] * e1[2],
      t[0] * e1[1] - t[1] * e1[0] };
    for (int j = 0; j < R; ++j)
    {
      const double x = ringX[j] * part.Radii[i];
      const double y = ringY[j] * part.Radii[i];
      const std::array<double, 3> v = { p[0] + x * e1[0] + y * e2[0], p[1] + x * e1[1] + y * e2[1],
        p[2] + x * e1[2] + y * e2[2] };
      part.Vertices.push_back(v);
      part.ImagePositions.push_back({ v[0], v[1] });
    }
  }
  part.Rings = n;
}

/// Outward normals: the cross product of the mesh's two directions by central differences,
/// oriented away from the ring's axis point (robust where the radius varies or the shape is
/// not convex).
void OutwardNormals(int R, GeneralizedCylinderPart& part)
{
  const int n = part.Rings;
  part.Normals.resize(part.Vertices.size());
  const auto at = [&](int i, int j) -> const std::array<double, 3>&
  { return part.Vertices[size_t(std::clamp(i, 0, n - 1)) * R + size_t((j + R) % R)]; };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < R; ++j)
    {
      const auto &a0 = at(i, j - 1), &a1 = at(i, j + 1), &b0 = at(i - 1, j), &b1 = at(i + 1, j);
      const double u[3] = { a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2] };
      const double w[3] = { b1[0] - b0[0], b1[1] - b0[1], b1[2] - b0[2] };
      double c[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0] };
      const auto& v = at(i, j);
      const double out[3] = { v[0] - part.Axis[i][0], v[1] - part.Axis[i][1],
        v[2] - part.Axis[i][2] };
      double cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (!(cn > 0)) // a zero radius: the direction from the axis, else the view direction
      {
        std::copy(out, out + 3, c);
        cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        if (!(cn > 0))
        {
          c[0] = c[1] = 0;
          c[2] = cn = 1;
        }
      }
      const double sign = (c[0] * out[0] + c[1] * out[1] + c[2] * out[2]) < 0 ? -1.0 : 1.0;
      part.Normals[size_t(i) * R + j] = { sign * c[0] / cn, sign * c[1] / cn, sign * c[2] / cn };
    }
  }
}
} // namespace detail
} // namespace monocle
