// SPDX-License-Identifier: BSD-3-Clause
// §4.1.2 — generalized-cylinder inference. The contract is in GeneralizedCylinder.h.
#include "GeneralizedCylinder.h"

#include "SmoothLocalSymmetry.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace monocle
{

namespace
{
/// A cross-section's fitted ellipse (Fitzgibbon's direct fit, OpenCV) and how much of it the
/// curve covers (its length over the ellipse's perimeter, Ramanujan's approximation).
struct FittedSection
{
  std::vector<cv::Point2f> Samples;
  double Centre[2] = { 0, 0 };
  double Major = 0, Minor = 0, Angle = 0, Ratio = 0, Coverage = 0;
};

FittedSection FitSection(const NurbsCurve& crossSection, int count)
{
  if (crossSection.GetDimension() != 2)
  {
    throw GeneralizedCylinderError("the cross-section must be a 2-D curve");
  }
  FittedSection f;
  const double a = crossSection.GetFirstParameter(), b = crossSection.GetLastParameter();
  for (int k = 0; k < count; ++k)
  {
    const auto p = crossSection.Point(a + (b - a) * k / (count - 1));
    f.Samples.emplace_back(float(p[0]), float(p[1]));
  }
  {
    std::vector<cv::Point2f> distinct = f.Samples;
    std::sort(distinct.begin(), distinct.end(),
      [](const cv::Point2f& u, const cv::Point2f& v)
      { return u.x != v.x ? u.x < v.x : u.y < v.y; });
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() < 5)
    {
      throw GeneralizedCylinderError(
        "the cross-section has fewer than 5 distinct points: no ellipse");
    }
  }
  const cv::RotatedRect ellipse = cv::fitEllipseDirect(f.Samples);
  const bool widthMajor = ellipse.size.width >= ellipse.size.height;
  f.Major = 0.5 * std::max(ellipse.size.width, ellipse.size.height);
  f.Minor = 0.5 * std::min(ellipse.size.width, ellipse.size.height);
  f.Angle = (ellipse.angle + (widthMajor ? 0.0 : 90.0)) * M_PI / 180.0;
  f.Centre[0] = ellipse.center.x;
  f.Centre[1] = ellipse.center.y;
  f.Ratio = f.Major > 0 ? f.Minor / f.Major : NAN;
  if (!(f.Major >= 0.5) || !std::isfinite(f.Ratio))
  {
    throw GeneralizedCylinderError("the cross-section is too small or degenerate for an ellipse");
  }
  const double h =
    (f.Major - f.Minor) * (f.Major - f.Minor) / ((f.Major + f.Minor) * (f.Major + f.Minor));
  const double perimeter = M_PI * (f.Major + f.Minor) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  f.Coverage = crossSection.ArcLength() / perimeter;
  return f;
}
} // namespace

GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const NurbsCurve& crossSection,
  const GeneralizedCylinderParameters& parameters)
{
  return ReconstructGeneralizedCylinder(
    limb1, limb2, std::vector<NurbsCurve>{ crossSection }, parameters);
}

GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections,
  const GeneralizedCylinderParameters& parameters)
{
  if (parameters.RingResolution < 3 || parameters.Samples < 8)
  {
    throw GeneralizedCylinderError("RingResolution must be at least 3 and Samples at least 8");
  }
  if (crossSections.empty() || crossSections.size() > 2)
  {
    throw GeneralizedCylinderError("a part needs one or two cross-sections");
  }
  GeneralizedCylinderPart part;
  // 1. the projected axis and the sweep function from the limbs' symmetry lines (§4.1.1)
  SymmetryAxis symmetry;
  try
  {
    SymmetryParameters sp;
    sp.Samples = parameters.Samples;
    symmetry = ComputeSmoothLocalSymmetry(limb1, limb2, sp);
  }
  catch (const SymmetryError& e)
  {
    throw GeneralizedCylinderError(e.what());
  }
  if (symmetry.Lines.size() < 2)
  {
    throw GeneralizedCylinderError("the limbs give fewer than two symmetry lines: no axis (are "
                                   "the limb edges too short, or not facing each other? add "
                                   "clicks along them)");
  }
  // 2. the cross-sections' ellipses; the one seen most completely (a cup's whole rim, not its
  //    base's visible half) gives the shape and the nearer end
  std::vector<FittedSection> sections;
  for (const NurbsCurve& c : crossSections)
  {
    sections.push_back(FitSection(c, parameters.Samples));
  }
  const std::size_t main =
    sections.size() == 2 && sections[1].Coverage > sections[0].Coverage ? 1 : 0;
  const FittedSection& section = sections[main];
  const std::vector<cv::Point2f>& samples = section.Samples;
  part.EllipseMajor = section.Major;
  part.EllipseMinor = section.Minor;
  part.EllipseAngle = section.Angle;
  part.EllipseCentre[0] = section.Centre[0];
  part.EllipseCentre[1] = section.Centre[1];
  const double ratio = section.Ratio;
  // one cross-section: γ from its ratio; two: the axis plane's slope cot γ solved from both (their
  // estimates averaged, weighted by the ellipses' sizes: a larger ellipse is measured better)
  double cotangent = 0, weights = 0;
  for (const FittedSection& f : sections)
  {
    const double g = std::acos(std::min(1.0, f.Ratio));
    if (std::sin(g) < 0.1) // γ < 5.7°: cot γ > 10 turns ellipse-fit noise into depth
    {
      throw GeneralizedCylinderError(
        "the cross-section is a circle: the axis points at the viewer and its depth cannot be "
        "inferred from it");
    }
    cotangent += f.Major * std::cos(g) / std::sin(g);
    weights += f.Major;
  }
  cotangent /= weights;
  part.Tilt = std::atan2(1.0, cotangent);
  // 3. the planar axis sloping along the projected chord, the cross-section end nearer
  const SymmetryLine& first = symmetry.Lines.front();
  const SymmetryLine& last = symmetry.Lines.back();
  double d[2] = { last.Centre[0] - first.Centre[0], last.Centre[1] - first.Centre[1] };
  const double chord = std::hypot(d[0], d[1]);
  if (!(chord >= 0.5))
  {
    // (FuzzGeneralizedCylinder: a limb shrunk to a point gave an axis of coincident points and
    // NaN vertices)
    throw GeneralizedCylinderError("the projected axis is shorter than half a pixel: the limb "
                                   "edges do not outline a part");
  }
  d[0] /= chord;
  d[1] /= chord;
  const double toFirst =
    std::hypot(part.EllipseCentre[0] - first.Centre[0], part.EllipseCentre[1] - first.Centre[1]);
  const double toLast =
    std::hypot(part.EllipseCentre[0] - last.Centre[0], part.EllipseCentre[1] - last.Centre[1]);
  double sign = toLast <= toFirst ? 1.0 : -1.0;
  if (parameters.FlipDepth)
  {
    sign = -sign;
  }
  for (const SymmetryLine& l : symmetry.Lines)
  {
    const double along =
      (l.Centre[0] - first.Centre[0]) * d[0] + (l.Centre[1] - first.Centre[1]) * d[1];
    part.Axis.push_back(
      { l.Centre[0], l.Centre[1], parameters.DepthOffset + sign * along * cotangent });
    part.Radii.push_back(0.5 * l.Length);
  }
  // 4. the cross-section's shape, un-foreshortened, as a radius per angle (unit half-width)
  const double ux = std::cos(part.EllipseAngle), uy = std::sin(part.EllipseAngle);
  const int R = parameters.RingResolution;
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
  // the sweep: rings orthogonal to the 3-D axis, the shape's major direction across the axis
  const int n = int(part.Axis.size());
  double axisDirection[3] = { part.Axis.back()[0] - part.Axis.front()[0],
    part.Axis.back()[1] - part.Axis.front()[1], part.Axis.back()[2] - part.Axis.front()[2] };
  {
    const double norm = std::sqrt(axisDirection[0] * axisDirection[0] +
      axisDirection[1] * axisDirection[1] + axisDirection[2] * axisDirection[2]);
    for (double& c : axisDirection)
    {
      c /= norm; // the chord is at least half a pixel (checked above)
    }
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
      const double phi = 2 * M_PI * (j + 0.5) / R;
      const double x = shape[j] * std::cos(phi) * part.Radii[i];
      const double y = shape[j] * std::sin(phi) * part.Radii[i];
      const std::array<double, 3> v = { p[0] + x * e1[0] + y * e2[0], p[1] + x * e1[1] + y * e2[1],
        p[2] + x * e1[2] + y * e2[2] };
      part.Vertices.push_back(v);
      part.ImagePositions.push_back({ v[0], v[1] });
    }
  }
  part.Rings = n;
  // outward normals: the cross product of the mesh's two directions by central differences,
  // oriented away from the ring's axis point (robust where the radius varies or the shape is
  // not convex)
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
  return part;
}

namespace
{
// The depth of `axis` at the point of its image polyline nearest to (x, y); *distance gets the
// image distance.
double AxisDepthNear(
  const std::vector<std::array<double, 3>>& axis, double x, double y, double* distance)
{
  double best = std::numeric_limits<double>::infinity(), depth = axis.front()[2];
  for (size_t i = 0; i < axis.size(); ++i)
  {
    const auto& a = axis[i];
    const auto& b = axis[std::min(i + 1, axis.size() - 1)];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / l2, 0.0, 1.0) : 0;
    const double d = std::hypot(a[0] + t * dx - x, a[1] + t * dy - y);
    if (d < best)
    {
      best = d;
      depth = a[2] + t * (b[2] - a[2]);
    }
  }
  *distance = best;
  return depth;
}
} // namespace

void AttachParts(
  std::vector<GeneralizedCylinderPart>& parts, const std::vector<PartAttachment>& attachments)
{
  const int n = int(parts.size());
  std::vector<int> parent(n, -1);
  for (const PartAttachment& a : attachments)
  {
    if (a.Child < 0 || a.Child >= n || a.Parent < 0 || a.Parent >= n)
    {
      throw GeneralizedCylinderError("An attachment names part " +
        std::to_string(a.Child < 0 || a.Child >= n ? a.Child : a.Parent) + " of " +
        std::to_string(n) + " parts.");
    }
    if (a.Child == a.Parent)
    {
      throw GeneralizedCylinderError("Part " + std::to_string(a.Child) + " is attached to itself.");
    }
    if (parent[a.Child] >= 0 && parent[a.Child] != a.Parent)
    {
      throw GeneralizedCylinderError("Part " + std::to_string(a.Child) +
        " is attached to two parents (" + std::to_string(parent[a.Child]) + " and " +
        std::to_string(a.Parent) + ").");
    }
    parent[a.Child] = a.Parent;
  }
  // parents before children: the depth of each part below a root, found by walking up
  std::vector<int> depth(n, -1);
  for (int p = 0; p < n; ++p)
  {
    int steps = 0;
    for (int q = p; parent[q] >= 0; q = parent[q])
    {
      if (++steps > n)
      {
        throw GeneralizedCylinderError(
          "The attachments of part " + std::to_string(p) + " form a cycle.");
      }
    }
    depth[p] = steps;
  }
  std::vector<int> order(n);
  for (int p = 0; p < n; ++p)
  {
    order[p] = p;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  for (const int child : order)
  {
    if (parent[child] < 0 || parts[child].Axis.empty() || parts[parent[child]].Axis.empty())
    {
      continue;
    }
    const auto& axis = parts[parent[child]].Axis;
    double firstDistance, lastDistance;
    const auto& c = parts[child].Axis;
    const double first = AxisDepthNear(axis, c.front()[0], c.front()[1], &firstDistance);
    const double last = AxisDepthNear(axis, c.back()[0], c.back()[1], &lastDistance);
    const double shift = firstDistance <= lastDistance ? first - c.front()[2] : last - c.back()[2];
    for (auto& a : parts[child].Axis)
    {
      a[2] += shift;
    }
    for (auto& v : parts[child].Vertices)
    {
      v[2] += shift;
    }
  }
}

} // namespace monocle
