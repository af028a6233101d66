// SPDX-License-Identifier: BSD-3-Clause
// §4.1 under a perspective camera (beyond the paper; contract 3 of Perspective.h): a
// generalized cylinder from its limbs and the pose of a cross-section's circle.
#include "Perspective.h"

#include "PerspectiveInternal.h"
#include "SmoothLocalSymmetry.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace monocle
{
using namespace detail;

namespace
{
std::vector<std::array<double, 2>> Samples(const NurbsCurve& curve, int count)
{
  if (curve.GetDimension() != 2)
  {
    throw GeneralizedCylinderError("the cross-section must be a 2-D curve");
  }
  std::vector<std::array<double, 2>> out;
  const double a = curve.GetFirstParameter(), b = curve.GetLastParameter();
  for (int k = 0; k < count; ++k)
  {
    const auto q = curve.Point(a + (b - a) * k / (count - 1));
    out.push_back({ q[0], q[1] });
  }
  return out;
}

double Coverage(const NurbsCurve& curve, const ImageEllipse& e)
{
  const double h =
    (e.Major - e.Minor) * (e.Major - e.Minor) / ((e.Major + e.Minor) * (e.Major + e.Minor));
  return curve.ArcLength() /
    (M_PI * (e.Major + e.Minor) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))));
}
/// The cross-sections' ellipses and which one faces the viewer (the one seen more completely).
struct SectionEllipses
{
  std::vector<ImageEllipse> Ellipses;
  std::vector<double> Coverages;
  int Facing = 0;
};

SectionEllipses FitSectionEllipses(
  const std::vector<NurbsCurve>& crossSections, const GeneralizedCylinderParameters& parameters)
{
  SectionEllipses out;
  std::vector<ImageEllipse>& ellipses = out.Ellipses;
  std::vector<double>& coverages = out.Coverages;
  for (const NurbsCurve& c : crossSections)
  {
    ellipses.push_back(FitImageEllipse(Samples(c, parameters.Samples)));
    coverages.push_back(Coverage(c, ellipses.back()));
    if (coverages.back() < 0.15)
    {
      throw GeneralizedCylinderError("a cross-section covers under 15 % of its fitted ellipse: "
                                     "trace at least its visible half");
    }
  }
  out.Facing = ellipses.size() == 2 && coverages[1] > coverages[0] ? 1 : 0;
  return out;
}

/// How badly pose i of the facing section fits: with a second, coaxial section the angle to the
/// nearer of its two normals; with one section the relative taper of the sweep (|dR/ds| over the
/// stations' range, by the mean radius), since the wrong axis of a cylinder reads as a cone.
double PoseMisfit(const CirclePose& pose, const SectionEllipses& sections,
  const SymmetryAxis& symmetry, double f, const std::array<double, 2>& p)
{
  const Vector3 n = ToEigen(pose.Normal);
  if (sections.Ellipses.size() == 2)
  {
    double best = M_PI;
    for (const CirclePose& other : Poses(sections.Ellipses[1 - sections.Facing], f, p))
    {
      best = std::min(best, std::acos(std::min(1.0, std::fabs(n.dot(ToEigen(other.Normal))))));
    }
    return best;
  }
  const Vector3 c = ToEigen(pose.Centre);
  double sw = 0, ss = 0, sr = 0, sss = 0, ssr = 0, lo = INFINITY, hi = -INFINITY;
  for (const SymmetryLine& l : symmetry.Lines)
  {
    for (const double* q : { l.P1, l.P2 })
    {
      double st, radius;
      CommonPerpendicular(c, -n, RayOf({ q[0], q[1] }, f, p).normalized(), st, radius);
      sw += 1;
      ss += st;
      sr += radius;
      sss += st * st;
      ssr += st * radius;
      lo = std::min(lo, st);
      hi = std::max(hi, st);
    }
  }
  const double variance = sss / sw - (ss / sw) * (ss / sw);
  const double slope = variance > 0 ? (ssr / sw - (ss / sw) * (sr / sw)) / variance : 0;
  return std::fabs(slope) * (hi - lo) / (sr / sw);
}

/// The axis as a line in space from the facing section's centre, away from the camera's side:
/// each image point's station s along it (and its distance, the radius) by the common
/// perpendicular with its ray.
struct PerspectiveAxis
{
  Vector3 Start, Direction;
  double F;
  std::array<double, 2> P;

  void Station(const std::array<double, 2>& image, double& s, double& radius) const
  {
    CommonPerpendicular(
      this->Start, this->Direction, RayOf(image, this->F, this->P).normalized(), s, radius);
  }
};

/// The station of the axis' far end: where the coaxial far section's centre ray meets the axis,
/// or with one section the mean of the limbs' far ends' stations (they lie on the far rim).
double FarEndStation(const PerspectiveAxis& axis, const SectionEllipses& sections,
  const NurbsCurve& limb1, const NurbsCurve& limb2, const Vector3& normal,
  PerspectiveGeneralizedCylinder& out)
{
  double end = 0;
  if (sections.Ellipses.size() == 2)
  {
    const Matrix3 k = ImageOfRays(axis.F, axis.P);
    const Matrix3 q = k.transpose() * ConicOf(sections.Ellipses[1 - sections.Facing]) * k;
    Vector3 ray = q.inverse() * normal;
    if (ray[2] > 0)
    {
      ray = -ray;
    }
    double distance;
    CommonPerpendicular(axis.Start, axis.Direction, ray.normalized(), end, distance);
    out.FarEndFromSection = true;
  }
  else
  {
    const auto farEnd = [&](const NurbsCurve& limb)
    {
      const auto u = limb.Point(limb.GetFirstParameter()), v = limb.Point(limb.GetLastParameter());
      const auto c = sections.Ellipses[sections.Facing].Centre;
      const bool first =
        std::hypot(u[0] - c[0], u[1] - c[1]) > std::hypot(v[0] - c[0], v[1] - c[1]);
      return first ? std::array<double, 2>{ u[0], u[1] } : std::array<double, 2>{ v[0], v[1] };
    };
    double s1, s2, r;
    axis.Station(farEnd(limb1), s1, r);
    axis.Station(farEnd(limb2), s2, r);
    end = 0.5 * (s1 + s2);
  }
  if (!(end > 0))
  {
    throw PerspectiveError("the limbs lie in front of the facing cross-section: the axis cannot "
                           "run away from the camera's side");
  }
  return end;
}

/// The rings: each symmetry line's station and radius (the mean of its two limb points'), swept
/// as circles of RingResolution vertices orthogonal to the straight axis, projected for the
/// texture.
void SweepPerspectiveRings(const PerspectiveAxis& axis, double end, const SymmetryAxis& symmetry,
  const Camera& camera, int resolution, GeneralizedCylinderPart& part)
{
  const Vector3& a = axis.Direction;
  std::vector<std::pair<double, double>> rings;
  for (const SymmetryLine& l : symmetry.Lines)
  {
    double s1, r1, s2, r2;
    axis.Station({ l.P1[0], l.P1[1] }, s1, r1);
    axis.Station({ l.P2[0], l.P2[1] }, s2, r2);
    rings.emplace_back(std::clamp(0.5 * (s1 + s2), 0.0, end), 0.5 * (r1 + r2));
  }
  std::sort(rings.begin(), rings.end());
  Vector3 u = a.cross(Vector3(0, 0, 1));
  if (u.norm() < 1e-9)
  {
    u = a.cross(Vector3(1, 0, 0));
  }
  u.normalize();
  const Vector3 v = a.cross(u);
  for (const auto& [s, radius] : rings)
  {
    const Vector3 centre = axis.Start + s * a;
    part.Axis.push_back(FromEigen(centre));
    part.Radii.push_back(radius);
    for (int j = 0; j < resolution; ++j)
    {
      const double phi = 2 * M_PI * j / resolution;
      const Vector3 radial = std::cos(phi) * u + std::sin(phi) * v;
      const Vector3 x = centre + radius * radial;
      part.Vertices.push_back(FromEigen(x));
      part.Normals.push_back(FromEigen(radial));
      try
      {
        part.ImagePositions.push_back(camera.Project(FromEigen(x)));
      }
      catch (const CameraError&)
      {
        throw PerspectiveError("the reconstructed part reaches behind the camera");
      }
    }
  }
  part.Rings = int(rings.size());
}
} // namespace

PerspectiveGeneralizedCylinder ReconstructPerspectiveGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections, const Camera& camera,
  const GeneralizedCylinderParameters& parameters)
{
  if (!camera.IsPerspective())
  {
    throw PerspectiveError("the perspective reconstruction needs a perspective camera");
  }
  const double f = camera.FocalLength;
  const std::array<double, 2> p = camera.PrincipalPoint;
  // §4.1.1's symmetry of the limbs, as under orthography (the image curves are the same)
  const SymmetryAxis symmetry = LimbSymmetryAxis(limb1, limb2, crossSections.size(), parameters);
  const SectionEllipses sections = FitSectionEllipses(crossSections, parameters);
  const ImageEllipse& facing = sections.Ellipses[sections.Facing];

  // Which of the two poses (contract 3). Both project the axis to the same image line, and the
  // plane through it and the camera centre mirrors one limb's rays onto the other's for either
  // axis, so the limbs' symmetry cannot choose. A second, coaxial section does (its ellipse has
  // the true normal among its two); with one section, the sweep nearer constant.
  const std::array<CirclePose, 2> poses = Poses(facing, f, p);
  const double rms[2] = { PoseMisfit(poses[0], sections, symmetry, f, p),
    PoseMisfit(poses[1], sections, symmetry, f, p) };
  const int kept = rms[1] < rms[0] ? 1 : 0;
  PerspectiveGeneralizedCylinder out;
  out.PoseAmbiguity = rms[kept] > 0 ? std::min(1e9, rms[1 - kept] / rms[kept]) : 1e9;
  // scale: the facing section's centre at distance f (one model unit a pixel there)
  const double scale = f / ToEigen(poses[kept].Centre).norm();
  const Vector3 normal = ToEigen(poses[kept].Normal);
  // the body lies behind the facing cap
  const PerspectiveAxis axis{ scale * ToEigen(poses[kept].Centre), -normal, f, p };
  out.Section = poses[kept];
  out.Section.Centre = FromEigen(axis.Start);
  out.Section.Radius = scale;

  const double end = FarEndStation(axis, sections, limb1, limb2, normal, out);
  const Vector3& a = axis.Direction;
  out.AxisStart = FromEigen(axis.Start);
  out.AxisEnd = FromEigen(axis.Start + end * a);
  out.Direction = FromEigen(a);

  GeneralizedCylinderPart& part = out.Part;
  part.Depth = sections.Ellipses.size() == 2 ? GeneralizedCylinderDepth::Coverage
                                             : GeneralizedCylinderDepth::OneSection;
  part.EllipseCentre[0] = facing.Centre[0];
  part.EllipseCentre[1] = facing.Centre[1];
  part.EllipseMajor = facing.Major;
  part.EllipseMinor = facing.Minor;
  part.EllipseAngle = facing.Angle;
  part.Tilt = std::acos(std::min(1.0, std::fabs(a[2])));
  part.EndTangents = { FromEigen(a), FromEigen(a) };
  SweepPerspectiveRings(axis, end, symmetry, camera, parameters.RingResolution, part);
  return out;
}

} // namespace monocle
