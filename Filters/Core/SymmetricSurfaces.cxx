// SPDX-License-Identifier: BSD-3-Clause
// §4.2 of François & Medioni, its steps in order; each step lives with its section:
// SymmetricPairs.cxx (§4.2, §4.2.1, §4.2.2: direction, correspondences, depths of pairs),
// SymmetricCorners.cxx (the corners and seams), SymmetricSurfaceFit.cxx (§4.2.3: the surfaces),
// SymmetricMeshing.cxx (their meshes and mirror images), SymmetricClosing.cxx (Closed).
#include "SymmetricSurfaces.h"

#include "SymmetricSurfacesInternal.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace monocle
{
using namespace symmetry;

namespace
{
/// The labels and parameters the steps rely on, refused in the caller's words.
void CheckInput(const std::vector<SymmetricCurve>& curves,
  const std::vector<SymmetrySurface>& surfaces, const SymmetricParameters& parameters)
{
  if (!(parameters.PlaneAngle > 0 && parameters.PlaneAngle < 90))
  {
    throw SymmetryError("the symmetry plane's angle must be in (0°, 90°)");
  }
  if (parameters.Samples < 8)
  {
    throw SymmetryError("Samples must be at least 8");
  }
  if (!(parameters.CornerTolerance >= 0 && parameters.CornerTolerance <= 100))
  {
    throw SymmetryError("CornerTolerance must be in [0, 100] pixels");
  }
  const int n = int(curves.size());
  for (int i = 0; i < n; ++i)
  {
    const int j = curves[std::size_t(i)].Partner;
    if (curves[std::size_t(i)].Curve.GetDimension() != 2)
    {
      throw SymmetryError("curve " + std::to_string(i) + " is not a 2-D curve");
    }
    if (j >= n || j < -1 || (j >= 0 && curves[std::size_t(j)].Partner != i))
    {
      throw SymmetryError("curve " + std::to_string(i) + "'s partner " + std::to_string(j) +
        " is out of range or does not name it back");
    }
  }
  for (const auto& surface : surfaces)
  {
    for (int c : surface.Curves)
    {
      if (c < 0 || c >= n)
      {
        throw SymmetryError("surface " + std::to_string(surface.Id) + " names curve " +
          std::to_string(c) + ", which does not exist");
      }
    }
  }
}
} // namespace

namespace symmetry
{
Reconstruction::Reconstruction(const std::vector<SymmetricCurve>& curves_,
  const std::vector<SymmetrySurface>& surfaces_, const SymmetricParameters& parameters_)
  : curves(curves_)
  , surfaces(surfaces_)
  , parameters(parameters_)
  , n(int(curves_.size()))
{
}
} // namespace symmetry

std::array<double, 3> MirrorPoint(const std::array<double, 3>& x, const std::array<double, 2>& s,
  double planeAngleDegrees, double depthOffset)
{
  return Plane(s, planeAngleDegrees, depthOffset).Mirror(x);
}

SymmetricReconstruction ReconstructSymmetricSurfaces(const std::vector<SymmetricCurve>& curves,
  const std::vector<SymmetrySurface>& surfaces, const SymmetricParameters& parameters)
{
  CheckInput(curves, surfaces, parameters);
  Reconstruction r(curves, surfaces, parameters);
  r.ChooseDirection();
  r.MatchPairs();
  r.GroupSurfaces();
  r.OrientDirection();
  r.LiftPairs();
  r.FindCorners();
  r.MatchMirrorCorners();
  r.IndexCorners();
  r.FitSurfaces();
  r.DepthsOnSurfaces();
  r.PlaceCorners();
  r.BuildEdges();
  r.MeshSurfaces();
  if (parameters.Closed)
  {
    r.CloseModel();
  }
  return std::move(r.result);
}

double PlaneAngleFromLengthRatio(const std::array<double, 2>& s,
  const std::array<std::array<double, 2>, 2>& acrossPair,
  const std::array<std::array<double, 2>, 2>& inPlaneSegment, double ratio)
{
  const double norm = std::hypot(s[0], s[1]);
  if (!(norm > 0) || !(ratio > 0))
  {
    throw SymmetryError("PlaneAngleFromLengthRatio needs a direction and a positive ratio");
  }
  const P2 u{ s[0] / norm, s[1] / norm }, axis{ -u[1], u[0] };
  const double t = std::fabs(Dot(Sub(acrossPair[1], acrossPair[0]), u));
  const P2 dm = Sub(inPlaneSegment[1], inPlaneSegment[0]);
  const double du = Dot(axis, dm), dv = Dot(u, dm);
  const auto f = [&](double alpha)
  {
    const double a = alpha * Degree;
    const double across = t / std::sin(a);
    const double along = std::sqrt(du * du + dv * dv / (std::cos(a) * std::cos(a)));
    return across / along - ratio; // decreasing in α
  };
  double lo = 0.5, hi = 89.5;
  if (!(f(lo) >= 0 && f(hi) <= 0))
  {
    throw SymmetryError("no symmetry-plane angle in [0.5°, 89.5°] gives that length ratio");
  }
  while (hi - lo > 1e-10)
  {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double PlaneAngleFromCameraPolarAngle(const std::array<double, 2>& s, double polarAngleDegrees)
{
  const double norm = std::hypot(s[0], s[1]);
  if (!(norm > 0) || !std::isfinite(norm))
  {
    throw SymmetryError("PlaneAngleFromCameraPolarAngle needs a symmetry direction");
  }
  if (!(polarAngleDegrees > 0 && polarAngleDegrees <= 90))
  {
    throw SymmetryError("the camera's polar angle must be in (0°, 90°], not " +
      std::to_string(polarAngleDegrees) + "°");
  }
  const double theta = polarAngleDegrees * Degree;
  // the level normal's azimuth: s ∝ (cos ψ, sin ψ cos θ)
  const double psi = std::atan2(std::fabs(s[1]) / norm, std::fabs(s[0]) / norm * std::cos(theta));
  const double alpha =
    std::acos(std::min(1.0, std::sin(theta) * std::fabs(std::sin(psi)))) / Degree;
  if (!(alpha >= 0.5 && alpha <= 89.5))
  {
    throw SymmetryError("the view is accidental: the symmetry plane is seen " +
      std::string(alpha < 0.5 ? "face-on" : "edge-on") + " (α = " + std::to_string(alpha) + "°)");
  }
  return alpha;
}
} // namespace monocle
