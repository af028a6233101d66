// SPDX-License-Identifier: BSD-3-Clause
// §4.1.2 — generalized-cylinder inference. The contract is in GeneralizedCylinder.h.
#include "GeneralizedCylinder.h"

#include "GeneralizedCylinderInternal.h"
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

namespace
{
/// The cross-sections placed on the axis (step 2): the projected axis' unit chord, first end to
/// last, and each section's ellipse with the axis end it lies at, its image direction there and
/// cot γ.
struct PlacedSections
{
  std::vector<FittedSection> Sections;
  double Chord[2] = { 0, 0 }; ///< d: the axis chord's unit image direction
};

PlacedSections PlaceSections(const SymmetryAxis& symmetry,
  const std::vector<NurbsCurve>& crossSections, const GeneralizedCylinderParameters& parameters)
{
  PlacedSections placed;
  std::vector<FittedSection>& sections = placed.Sections;
  for (const NurbsCurve& c : crossSections)
  {
    sections.push_back(FitSection(c, parameters.Samples));
  }
  const SymmetryLine& first = symmetry.Lines.front();
  const SymmetryLine& last = symmetry.Lines.back();
  double* d = placed.Chord;
  d[0] = last.Centre[0] - first.Centre[0];
  d[1] = last.Centre[1] - first.Centre[1];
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
  return placed;
}

/// Whether a section's cap faces the viewer for the axis plane of image gradient g: the axis
/// runs out of the part towards the viewer there.
bool Faces(const double gradient[2], const FittedSection& f)
{
  const double slope = gradient[0] * f.Direction[0] + gradient[1] * f.Direction[1];
  return f.End == 1 ? slope > 0 : slope < 0;
}

/// The axis plane's steepest slope assumed along the chord: g = λ d.
void ChordSlope(
  double weightedSlope, double weightedProjection, const double d[2], double gradient[2])
{
  gradient[0] = weightedSlope / weightedProjection * d[0];
  gradient[1] = weightedSlope / weightedProjection * d[1];
}

/// Step 3 with one cross-section: its end faces the viewer (the nearer end, a cup's rim seen
/// from above), the plane's slope assumed along the chord.
void OneSectionAxisPlane(
  const PlacedSections& placed, GeneralizedCylinderPart& part, double gradient[2])
{
  const FittedSection& f = placed.Sections[0];
  const double* d = placed.Chord;
  const double along = f.Direction[0] * d[0] + f.Direction[1] * d[1];
  if (along < 0.5)
  {
    throw GeneralizedCylinderError("the axis at the cross-section's end turns " +
      std::to_string(int(std::lround(std::acos(std::clamp(along, -1.0, 1.0)) * 180 / M_PI))) +
      "° away from the axis chord: one cross-section cannot fix the plane of so bent an axis "
      "(draw the other end's cross-section too)");
  }
  ChordSlope((f.End == 1 ? 1.0 : -1.0) * f.Cotangent, along, d, gradient);
  part.Depth = GeneralizedCylinderDepth::OneSection;
  part.AxisPlaneAssumed = true;
}

/// Step 3 with two cross-sections: both equations (or, for ends parallel in the image, the
/// slope along the chord), then the sign from what was traced.
void TwoSectionAxisPlane(
  const PlacedSections& placed, GeneralizedCylinderPart& part, double gradient[2])
{
  const std::vector<FittedSection>& sections = placed.Sections;
  const double* d = placed.Chord;
  const FittedSection &f0 = sections[0], &f1 = sections[1];
  const double coverageGap = f0.Coverage - f1.Coverage;
  const bool bothInPart = std::fabs(coverageGap) < 0.25 && f0.Coverage < 0.75 && f1.Coverage < 0.75;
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
    ChordSlope(slope, projection, d, gradient);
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
    if (Faces(gradient, f0))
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
  if (front && !Faces(gradient, *front))
  {
    gradient[0] = -gradient[0];
    gradient[1] = -gradient[1];
  }
}

/// The main section (shape, reported ellipse): the one facing the viewer, seen whole.
const FittedSection& MainSection(
  const std::vector<FittedSection>& sections, const double gradient[2])
{
  std::size_t main = 0;
  if (sections.size() == 2)
  {
    main = Faces(gradient, sections[1]) && !Faces(gradient, sections[0]) ? 1 : 0;
    if (Faces(gradient, sections[0]) == Faces(gradient, sections[1]))
    {
      main = sections[1].Coverage > sections[0].Coverage ? 1 : 0;
    }
  }
  return sections[main];
}

/// The 3-D axis on its plane, the sweep's radii from the symmetry lines' lengths, the chord's
/// tilt, and the axis' 3-D direction at each end (from the ends' image directions and the
/// plane: a section's own direction where there is one).
void PlanarAxis(const SymmetryAxis& symmetry, const PlacedSections& placed,
  const double gradient[2], double depthOffset, GeneralizedCylinderPart& part)
{
  const SymmetryLine& first = symmetry.Lines.front();
  for (const SymmetryLine& l : symmetry.Lines)
  {
    const double dz =
      gradient[0] * (l.Centre[0] - first.Centre[0]) + gradient[1] * (l.Centre[1] - first.Centre[1]);
    part.Axis.push_back({ l.Centre[0], l.Centre[1], depthOffset + dz });
    part.Radii.push_back(0.5 * l.Length);
  }
  const double* d = placed.Chord;
  const double slope = gradient[0] * d[0] + gradient[1] * d[1];
  part.Tilt = std::atan2(1.0, std::fabs(slope));
  for (int end = 0; end < 2; ++end)
  {
    double m[2];
    EndDirection(symmetry.Lines, end, m);
    for (const FittedSection& f : placed.Sections)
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

} // namespace

GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections,
  const GeneralizedCylinderParameters& parameters)
{
  GeneralizedCylinderPart part;
  // 1. the projected axis and the sweep function from the limbs' symmetry lines (§4.1.1)
  const SymmetryAxis symmetry = LimbSymmetryAxis(limb1, limb2, crossSections.size(), parameters);
  // 2. the cross-sections' ellipses, each at the axis end nearest its centre
  const PlacedSections placed = PlaceSections(symmetry, crossSections, parameters);
  // 3. the planar axis: z = DepthOffset + g·(c − c₀) for a plane of image gradient g, each
  //    section's equation g·m = σ cot γ (m its end's direction, σ = +1 when the axis runs
  //    towards the viewer there)
  double gradient[2] = { 0, 0 };
  if (placed.Sections.size() == 1)
  {
    OneSectionAxisPlane(placed, part, gradient);
  }
  else
  {
    TwoSectionAxisPlane(placed, part, gradient);
  }
  if (parameters.FlipDepth)
  {
    gradient[0] = -gradient[0];
    gradient[1] = -gradient[1];
  }
  part.DepthFlipped = parameters.FlipDepth;
  part.AxisPlaneGradient[0] = gradient[0];
  part.AxisPlaneGradient[1] = gradient[1];
  const FittedSection& section = MainSection(placed.Sections, gradient);
  part.EllipseMajor = section.Major;
  part.EllipseMinor = section.Minor;
  part.EllipseAngle = section.Angle;
  part.EllipseCentre[0] = section.Centre[0];
  part.EllipseCentre[1] = section.Centre[1];
  PlanarAxis(symmetry, placed, gradient, parameters.DepthOffset, part);
  // 4. the cross-section's shape swept along the axis, scaled by the radii
  const int R = parameters.RingResolution;
  detail::SweepRings(detail::SectionShape(section.Samples, section.Ratio, R, part), R, part);
  detail::OutwardNormals(R, part);
  return part;
}

} // namespace monocle
