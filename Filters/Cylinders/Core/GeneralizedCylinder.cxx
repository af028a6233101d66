// SPDX-License-Identifier: BSD-3-Clause
// §4.1.2 — generalized-cylinder inference. The contract is in GeneralizedCylinder.h.
#include "GeneralizedCylinder.h"

#include "SmoothLocalSymmetry.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  int End = 0;                    ///< the axis end it lies at: 0 first, 1 last
  double Direction[2] = { 1, 0 }; ///< the axis' image direction there, first end to last
  double Cotangent = 0;           ///< cot γ: the axis' slope out of the image plane there
};

/// The projected axis' direction at one end (0 first, 1 last), oriented from the first end to
/// the last: from that end to the centre 3 % of the axis' image length along it (short: an axis
/// that curls at its end must not turn the direction's sign).
void EndDirection(const std::vector<SymmetryLine>& lines, int end, double direction[2])
{
  double total = 0;
  for (std::size_t i = 1; i < lines.size(); ++i)
  {
    total += std::hypot(
      lines[i].Centre[0] - lines[i - 1].Centre[0], lines[i].Centre[1] - lines[i - 1].Centre[1]);
  }
  const int n = int(lines.size()), step = end == 0 ? 1 : -1;
  int i = end == 0 ? 0 : n - 1;
  const SymmetryLine& e = lines[std::size_t(i)];
  double walked = 0;
  while (i + step >= 0 && i + step < n && walked < 0.03 * total)
  {
    walked += std::hypot(lines[std::size_t(i + step)].Centre[0] - lines[std::size_t(i)].Centre[0],
      lines[std::size_t(i + step)].Centre[1] - lines[std::size_t(i)].Centre[1]);
    i += step;
  }
  direction[0] = double(step) * (lines[std::size_t(i)].Centre[0] - e.Centre[0]);
  direction[1] = double(step) * (lines[std::size_t(i)].Centre[1] - e.Centre[1]);
  const double norm = std::hypot(direction[0], direction[1]);
  direction[0] = norm > 0 ? direction[0] / norm : 1.0;
  direction[1] = norm > 0 ? direction[1] / norm : 0.0;
}

std::string ShortNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2g", x);
  return text;
}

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
  if (f.Ratio < 0.02)
  {
    // a shallow traced arc fits an ellipse of no width (issue 17: a 13-point arc gave a ratio
    // of 2e-11, read as an axis exactly in the image plane, a tilt of 90°)
    throw GeneralizedCylinderError("the cross-section is nearly a straight line (its ellipse's "
                                   "minor/major axis ratio is " +
      ShortNumber(f.Ratio) +
      ", under 0.02): it fixes no ellipse; trace the cross-section's curve round its end of the "
      "part, at least its visible half");
  }
  if (f.Coverage < 0.15)
  {
    throw GeneralizedCylinderError("the cross-section covers " +
      std::to_string(int(std::lround(100 * f.Coverage))) +
      " % of its fitted ellipse (a short or shallow arc, nearly a line, fixes none): trace at "
      "least its visible half");
  }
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

SymmetryAxis LimbSymmetryAxis(const NurbsCurve& limb1, const NurbsCurve& limb2,
  std::size_t crossSections, const GeneralizedCylinderParameters& parameters)
{
  if (parameters.RingResolution < 3 || parameters.Samples < 8)
  {
    throw GeneralizedCylinderError("RingResolution must be at least 3 and Samples at least 8");
  }
  if (crossSections == 0 || crossSections > 2)
  {
    throw GeneralizedCylinderError("a part needs one or two cross-sections");
  }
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
  return symmetry;
}

GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections,
  const GeneralizedCylinderParameters& parameters)
{
  GeneralizedCylinderPart part;
  // 1. the projected axis and the sweep function from the limbs' symmetry lines (§4.1.1)
  const SymmetryAxis symmetry = LimbSymmetryAxis(limb1, limb2, crossSections.size(), parameters);
  // 2. the cross-sections' ellipses, each at the axis end nearest its centre
  std::vector<FittedSection> sections;
  for (const NurbsCurve& c : crossSections)
  {
    sections.push_back(FitSection(c, parameters.Samples));
  }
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
  for (FittedSection& f : sections)
  {
    const double toFirst = std::hypot(f.Centre[0] - first.Centre[0], f.Centre[1] - first.Centre[1]);
    const double toLast = std::hypot(f.Centre[0] - last.Centre[0], f.Centre[1] - last.Centre[1]);
    f.End = toLast <= toFirst ? 1 : 0;
    // the axis' direction in the image at that end: the ellipse's minor direction (a circle
    // orthogonal to the axis projects with its minor axis along the projected axis, however
    // the axis bends before it), oriented from the first axis end to the last by the symmetry
    // lines' centres near that end; for a near-circle (ratio > 0.95) the minor direction is
    // the fit's noise and the centres' direction is taken
    double c[2];
    EndDirection(symmetry.Lines, f.End, c);
    f.Direction[0] = -std::sin(f.Angle);
    f.Direction[1] = std::cos(f.Angle);
    if (f.Ratio > 0.95)
    {
      f.Direction[0] = c[0];
      f.Direction[1] = c[1];
    }
    else if (f.Direction[0] * c[0] + f.Direction[1] * c[1] < 0)
    {
      f.Direction[0] = -f.Direction[0];
      f.Direction[1] = -f.Direction[1];
    }
    const double g = std::acos(std::min(1.0, f.Ratio));
    if (std::sin(g) < 0.1) // γ < 5.7°: cot γ > 10 turns ellipse-fit noise into depth
    {
      throw GeneralizedCylinderError(
        "the cross-section is a circle: the axis points at the viewer and its depth cannot be "
        "inferred from it");
    }
    f.Cotangent = std::cos(g) / std::sin(g);
  }
  if (sections.size() == 2 && sections[0].End == sections[1].End)
  {
    throw GeneralizedCylinderError(std::string("both cross-sections lie at the ") +
      (sections[0].End ? "last" : "first") +
      " end of the axis: draw one at each end (a rim and a base), or only one");
  }
  // 3. the planar axis: z = DepthOffset + g·(c − c₀) for a plane of image gradient g, each
  //    section's equation g·m = σ cot γ (m its end's direction, σ = +1 when the axis runs
  //    towards the viewer there)
  double gradient[2] = { 0, 0 };
  const auto chordSlope = [&](double weightedSlope, double weightedProjection)
  {
    // the axis plane's steepest slope assumed along the chord: g = λ d
    gradient[0] = weightedSlope / weightedProjection * d[0];
    gradient[1] = weightedSlope / weightedProjection * d[1];
  };
  const auto facing = [&](const FittedSection& f)
  {
    // the section's cap faces the viewer when the axis runs out of the part towards the viewer
    const double slope = gradient[0] * f.Direction[0] + gradient[1] * f.Direction[1];
    return f.End == 1 ? slope > 0 : slope < 0;
  };
  if (sections.size() == 1)
  {
    const FittedSection& f = sections[0];
    const double along = f.Direction[0] * d[0] + f.Direction[1] * d[1];
    if (along < 0.5)
    {
      throw GeneralizedCylinderError("the axis at the cross-section's end turns " +
        std::to_string(int(std::lround(std::acos(std::clamp(along, -1.0, 1.0)) * 180 / M_PI))) +
        "° away from the axis chord: one cross-section cannot fix the plane of so bent an axis "
        "(draw the other end's cross-section too)");
    }
    // its end faces the viewer (the nearer end, a cup's rim seen from above)
    chordSlope((f.End == 1 ? 1.0 : -1.0) * f.Cotangent, along);
    part.Depth = GeneralizedCylinderDepth::OneSection;
    part.AxisPlaneAssumed = true;
  }
  else
  {
    const FittedSection &f0 = sections[0], &f1 = sections[1];
    const double coverageGap = f0.Coverage - f1.Coverage;
    const bool bothInPart =
      std::fabs(coverageGap) < 0.25 && f0.Coverage < 0.75 && f1.Coverage < 0.75;
    bool turnsBack = false;
    const double cross = f0.Direction[0] * f1.Direction[1] - f0.Direction[1] * f1.Direction[0];
    if (std::fabs(cross) < std::sin(10 * M_PI / 180))
    {
      // the ends' directions (nearly) parallel in the image: both sections measure the slope
      // along them, nothing across; the steepest slope is assumed along the chord, both
      // estimates averaged, weighted by the ellipses' sizes (a larger one is measured better).
      // The signs: a straight axis runs towards the viewer at both ends or away at both.
      double slope = 0, projection = 0;
      for (const FittedSection& f : sections)
      {
        const double along = f.Direction[0] * d[0] + f.Direction[1] * d[1];
        if (std::fabs(along) < 0.5)
        {
          throw GeneralizedCylinderError(
            "the axis at a cross-section's end turns more than 60° from the axis chord and the "
            "two ends run parallel in the image (a C-shaped part seen flat): the axis plane's "
            "slope along the chord is in neither ellipse");
        }
        slope += f.Major * f.Cotangent * std::fabs(along);
        projection += f.Major * along * along;
      }
      chordSlope(slope, projection);
      part.AxisPlaneAssumed = true;
    }
    else
    {
      // both equations, exactly: g·m₀ = cot γ₀, g·m₁ = ρ cot γ₁. ρ = +1: the axis runs towards
      // the viewer at both ends or away at both (its depth monotonic between them: one cap
      // faces the viewer, the other away, as on any straight part). ρ = −1 fits the two
      // ellipses as exactly: an axis turning back in depth, both caps facing the viewer or both
      // away. The ellipses cannot tell them apart; what was traced can when both sections are
      // seen in part (both caps face away: a whole cap would have been traced whole); two
      // whole ones are read as monotonic, as a straight part's (traced whole, one is hidden).
      // (The flatter of the two planes was the wrong one for 82 of 200 random oblique arches
      // and S-bends, measured.)
      turnsBack = bothInPart;
      const double b0 = f0.Cotangent, b1 = (turnsBack ? -1.0 : 1.0) * f1.Cotangent;
      gradient[0] = (b0 * f1.Direction[1] - b1 * f0.Direction[1]) / cross;
      gradient[1] = (f0.Direction[0] * b1 - f1.Direction[0] * b0) / cross;
    }
    // the sign (which way the axis runs in depth): the cross-section seen more completely
    // faces the viewer (a cup's whole rim, its base's visible half); when both are whole, or
    // both halves, that ties, and the one higher in the image faces the viewer (a part standing
    // on a table seen from above); for ends level in the image, the one on the right
    const FittedSection* front = nullptr;
    if (std::fabs(coverageGap) >= 0.25)
    {
      front = coverageGap > 0 ? &f0 : &f1;
      part.Depth = GeneralizedCylinderDepth::Coverage;
    }
    else if (turnsBack)
    {
      front = nullptr; // both caps face away
      if (facing(f0))
      {
        gradient[0] = -gradient[0];
        gradient[1] = -gradient[1];
      }
      part.Depth = GeneralizedCylinderDepth::BothSeenInPart;
    }
    else
    {
      const double dx = f1.Centre[0] - f0.Centre[0], dy = f1.Centre[1] - f0.Centre[1];
      front = (std::fabs(dy) >= 0.25 * std::fabs(dx) ? dy > 0 : dx > 0) ? &f1 : &f0;
      part.Depth = GeneralizedCylinderDepth::UpperSectionFaces;
    }
    if (front && !facing(*front))
    {
      gradient[0] = -gradient[0];
      gradient[1] = -gradient[1];
    }
  }
  if (parameters.FlipDepth)
  {
    gradient[0] = -gradient[0];
    gradient[1] = -gradient[1];
  }
  part.DepthFlipped = parameters.FlipDepth;
  part.AxisPlaneGradient[0] = gradient[0];
  part.AxisPlaneGradient[1] = gradient[1];
  // the main section (shape, reported ellipse): the one facing the viewer, seen whole
  std::size_t main = 0;
  if (sections.size() == 2)
  {
    main = facing(sections[1]) && !facing(sections[0]) ? 1 : 0;
    if (facing(sections[0]) == facing(sections[1]))
    {
      main = sections[1].Coverage > sections[0].Coverage ? 1 : 0;
    }
  }
  const FittedSection& section = sections[main];
  const std::vector<cv::Point2f>& samples = section.Samples;
  part.EllipseMajor = section.Major;
  part.EllipseMinor = section.Minor;
  part.EllipseAngle = section.Angle;
  part.EllipseCentre[0] = section.Centre[0];
  part.EllipseCentre[1] = section.Centre[1];
  const double ratio = section.Ratio;
  for (const SymmetryLine& l : symmetry.Lines)
  {
    const double dz =
      gradient[0] * (l.Centre[0] - first.Centre[0]) + gradient[1] * (l.Centre[1] - first.Centre[1]);
    part.Axis.push_back({ l.Centre[0], l.Centre[1], parameters.DepthOffset + dz });
    part.Radii.push_back(0.5 * l.Length);
  }
  {
    // the tilt of the chord, and the axis' 3-D direction at each end (from the ends' image
    // directions and the plane: a section's own direction where there is one)
    const double slope = gradient[0] * d[0] + gradient[1] * d[1];
    part.Tilt = std::atan2(1.0, std::fabs(slope));
    for (int end = 0; end < 2; ++end)
    {
      double m[2];
      EndDirection(symmetry.Lines, end, m);
      for (const FittedSection& f : sections)
      {
        if (f.End == end)
        {
          m[0] = f.Direction[0];
          m[1] = f.Direction[1];
        }
      }
      const double z = gradient[0] * m[0] + gradient[1] * m[1];
      const double n = std::sqrt(1 + z * z);
      part.EndTangents[end] = { m[0] / n, m[1] / n, z / n };
    }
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
