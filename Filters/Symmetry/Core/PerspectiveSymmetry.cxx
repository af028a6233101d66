// SPDX-License-Identifier: BSD-3-Clause
#include "PerspectiveSymmetryInternal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace monocle
{
namespace
{
using perspective_detail::At;
using perspective_detail::FindVanishingPoint;
using perspective_detail::P2;
using perspective_detail::P3;
using perspective_detail::Vector3;

double Greville(const NurbsCurve& curve, int i)
{
  const auto& knots = curve.GetKnots();
  const int k = curve.GetOrder();
  double sum = 0;
  for (int m = 1; m < k; ++m)
  {
    sum += knots[std::size_t(i + m)];
  }
  const double g = sum / (k - 1);
  const double a = curve.GetFirstParameter(), b = curve.GetLastParameter();
  if (curve.IsClosed() && b > a)
  {
    return a + std::fmod(std::fmod(g - a, b - a) + (b - a), b - a); // one period
  }
  return std::clamp(g, a, b);
}

NurbsCurve WithControlPoints(const NurbsCurve& curve, std::vector<double> points)
{
  return NurbsCurve(curve.GetOrder(), curve.GetDimension(), curve.GetKnots(), std::move(points),
    curve.GetWeights(), curve.IsClosed());
}

P3 Mirror(const P3& x, const Vector3& n, double offset)
{
  const double d = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - offset;
  return { x[0] - 2 * d * n[0], x[1] - 2 * d * n[1], x[2] - 2 * d * n[2] };
}
/// The checks of the parameters that only the perspective reconstruction reads.
void CheckPerspectiveParameters(const PerspectiveSymmetricParameters& parameters)
{
  if (parameters.Symmetry.FlipDepth)
  {
    throw PerspectiveError("FlipDepth has no meaning under perspective: the vanishing point of "
                           "the symmetry lines fixes the symmetry plane (there is no Necker "
                           "reversal)");
  }
  if (parameters.MaxIterations < 1)
  {
    throw PerspectiveError("MaxIterations must be at least 1");
  }
  if (!(parameters.StallTolerance >= 0) || !std::isfinite(parameters.StallTolerance))
  {
    throw PerspectiveError("StallTolerance must be finite and at least 0");
  }
}

/// The curves' extent: the frame of the joins and the convergence test's scale.
struct CurvesFrame
{
  P2 Centre{};
  double Extent = 1;
};

CurvesFrame FrameOfCurves(const std::vector<SymmetricCurve>& curves)
{
  double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
  for (const SymmetricCurve& c : curves)
  {
    const auto& cp = c.Curve.GetControlPoints();
    for (std::size_t i = 0; i + 1 < cp.size(); i += 2)
    {
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], cp[i + std::size_t(k)]);
        hi[k] = std::max(hi[k], cp[i + std::size_t(k)]);
      }
    }
  }
  if (curves.empty() || !(hi[0] >= lo[0]))
  {
    throw SymmetryError("no curves");
  }
  CurvesFrame frame;
  frame.Centre = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]) };
  frame.Extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1.0 });
  return frame;
}

/// Contract 1: v given, or found from the joins (on the circle of the plane angle when given).
void VanishingPointOf(const std::vector<SymmetricCurve>& curves, const CurvesFrame& frame,
  const Camera& camera, const PerspectiveSymmetricParameters& parameters,
  PerspectiveSymmetricReconstruction& out)
{
  if (parameters.VanishingPoint)
  {
    out.VanishingPoint = *parameters.VanishingPoint;
    return;
  }
  std::optional<double> radius;
  if (parameters.PlaneAngle)
  {
    if (!(*parameters.PlaneAngle > 0 && *parameters.PlaneAngle < 90))
    {
      throw PerspectiveError("PlaneAngle must be in (0°, 90°)");
    }
    radius = camera.FocalLength * std::tan(*parameters.PlaneAngle * M_PI / 180);
  }
  out.VanishingPoint = FindVanishingPoint(curves, frame.Centre, frame.Extent, out.Joins,
    out.VanishingResidual, camera.PrincipalPoint, radius);
  out.VanishingPointEstimated = true;
}

/// Contract 2: n is the ray through v, facing the camera; the orthographic reconstruction's
/// direction s and plane angle follow from it.
Vector3 SymmetryPlaneNormal(
  const Camera& camera, PerspectiveSymmetricReconstruction& out, SymmetricParameters& symmetry)
{
  const double f = camera.FocalLength;
  const P2 p = camera.PrincipalPoint;
  Vector3 n(p[0] - out.VanishingPoint[0], p[1] - out.VanishingPoint[1], f);
  if (!(n.head<2>().norm() > 1e-9 * f) || !std::isfinite(n.norm()))
  {
    throw PerspectiveError("the vanishing point of the symmetry lines is at the principal point: "
                           "the symmetry plane faces the camera (α = 0°)");
  }
  n.normalize();
  out.Normal = { n[0], n[1], n[2] };
  out.PlaneAngle = std::acos(n[2]) * 180 / M_PI;
  if (!(out.PlaneAngle > 0 && out.PlaneAngle < 90))
  {
    throw PerspectiveError("the symmetry plane's angle to the image plane is outside (0°, 90°)");
  }
  const double planar = n.head<2>().norm();
  symmetry.Direction = std::array<double, 2>{ n[0] / planar, n[1] / planar };
  symmetry.PlaneAngle = out.PlaneAngle;
  return n;
}

/// Contract 3's start: the homography fixing p that sends v to infinity (the joins made parallel
/// to s), u − p = (x − p) / (1 + k·(x − p)), k = −(v − p)/|v − p|², read as the depths it
/// implies; z per control point.
std::vector<std::vector<double>> StartingDepths(
  const std::vector<SymmetricCurve>& curves, const Camera& camera, const P2& vanishingPoint)
{
  const double f = camera.FocalLength;
  const P2 p = camera.PrincipalPoint;
  const P2 w{ vanishingPoint[0] - p[0], vanishingPoint[1] - p[1] };
  const double w2 = w[0] * w[0] + w[1] * w[1];
  std::vector<std::vector<double>> depth(curves.size());
  for (std::size_t k = 0; k < curves.size(); ++k)
  {
    const auto& cp = curves[k].Curve.GetControlPoints();
    const std::size_t dimension = std::size_t(curves[k].Curve.GetDimension());
    depth[k].resize(std::size_t(curves[k].Curve.GetNumberOfControlPoints()));
    for (std::size_t i = 0; i < depth[k].size(); ++i)
    {
      const double along =
        ((cp[i * dimension] - p[0]) * w[0] + (cp[i * dimension + 1] - p[1]) * w[1]) / w2;
      // a point at or beyond v's line (v among the curves) has no such depth: kept near it
      depth[k][i] = f * (1 - 1 / std::max(0.1, 1 - along));
    }
  }
  return depth;
}

/// Contract 3's warp: each control point moved towards p by (f − z) / f, the scaled-orthographic
/// image of the curves at their depths; returns the largest move (pixels).
double WarpCurves(const std::vector<SymmetricCurve>& curves,
  const std::vector<std::vector<double>>& depth, const Camera& camera,
  std::vector<SymmetricCurve>& warped)
{
  const double f = camera.FocalLength;
  const P2 p = camera.PrincipalPoint;
  double change = 0;
  for (std::size_t k = 0; k < curves.size(); ++k)
  {
    std::vector<double> points = curves[k].Curve.GetControlPoints();
    const auto& old = warped[k].Curve.GetControlPoints();
    const int dimension = curves[k].Curve.GetDimension();
    for (std::size_t i = 0; i < depth[k].size(); ++i)
    {
      const double factor = (f - depth[k][i]) / f;
      for (int c = 0; c < 2; ++c)
      {
        double& x = points[i * std::size_t(dimension) + std::size_t(c)];
        x = p[std::size_t(c)] + (x - p[std::size_t(c)]) * factor;
        change = std::max(change, std::fabs(x - old[i * std::size_t(dimension) + std::size_t(c)]));
      }
    }
    warped[k].Curve = WithControlPoints(curves[k].Curve, std::move(points));
  }
  return change;
}

double MeanDepth(const SymmetricReconstruction& model)
{
  double meanDepth = 0;
  for (const P3& x : model.ModelPoints)
  {
    meanDepth += x[2] / double(model.ModelPoints.size());
  }
  return meanDepth;
}

/// Contract 3's depths read back: at each control point's Greville abscissa, the depth of the
/// curve's nearest visible point of the round's model.
void ReadDepths(const SymmetricReconstruction& model, const std::vector<SymmetricCurve>& warped,
  double meanDepth, bool damped, std::vector<std::vector<double>>& depth)
{
  for (const SymmetricEdge& edge : model.Edges)
  {
    const std::size_t k = std::size_t(edge.Curve);
    const NurbsCurve& curve = warped[k].Curve;
    for (std::size_t i = 0; i < depth[k].size(); ++i)
    {
      const P2 at = At(curve, Greville(curve, int(i)));
      double best = INFINITY, z = depth[k][i];
      for (const SymmetricPoint& q : edge.Points)
      {
        const double d = std::hypot(q.Image[0] - at[0], q.Image[1] - at[1]);
        if (q.Source != SymmetricPoint::Occluded && d < best)
        {
          best = d;
          z = q.Position[2] - meanDepth;
        }
      }
      // halfway once the iteration stalls: the nearest point can alternate between two (a
      // corner's samples, the car's), a two-cycle the plain iteration never leaves
      depth[k][i] = damped ? 0.5 * (depth[k][i] + z) : z;
    }
  }
}

/// Contract 3: the fixed point of the scaled-orthographic warp. Returns the model of the last
/// round (in the u-frame) and its mean depth; out's Iterations and Change are the rounds'.
SymmetricReconstruction WarpToFixedPoint(const std::vector<SymmetricCurve>& curves,
  const std::vector<SymmetrySurface>& surfaces, const Camera& camera,
  const PerspectiveSymmetricParameters& parameters, const SymmetricParameters& symmetry,
  double extent, PerspectiveSymmetricReconstruction& out, double& meanDepth)
{
  std::vector<SymmetricCurve> warped = curves;
  std::vector<std::vector<double>> depth = StartingDepths(curves, camera, out.VanishingPoint);
  SymmetricReconstruction model;
  double previousChange = INFINITY;
  bool damped = false;
  std::vector<double> changes; // per round, once damped
  for (int iteration = 1;; ++iteration)
  {
    out.Change = WarpCurves(curves, depth, camera, warped);
    // the rounds before the fixed point only need the depths: the image is not yet one in which
    // the mirror corners line up along s, so the closing (which needs them) waits for the last
    const bool last = iteration > 1 && out.Change <= 1e-8 * extent;
    SymmetricParameters round = symmetry;
    round.Closed = symmetry.Closed && last;
    // an edge may pass within ParallelTolerance of s in the rounds' images and not in the last
    round.ParallelTolerance =
      last ? symmetry.ParallelTolerance : std::min(0.01, symmetry.ParallelTolerance);
    model = ReconstructSymmetricSurfaces(warped, surfaces, round);
    out.Iterations = iteration;
    meanDepth = MeanDepth(model);
    if (last)
    {
      break;
    }
    // damped for ten rounds without halving the change: a stall, which more rounds do not end
    changes.push_back(out.Change);
    const bool stalled = damped && changes.size() > 10 &&
      out.Change > 0.5 * changes[changes.size() - 11] && out.Change <= parameters.StallTolerance;
    if (stalled || iteration >= parameters.MaxIterations)
    {
      if (out.Change > parameters.StallTolerance)
      {
        throw PerspectiveError("the perspective symmetric reconstruction did not converge in " +
          std::to_string(parameters.MaxIterations) + " rounds (last change " +
          std::to_string(out.Change) + " px): the model's depth is too large for the focal length");
      }
      if (symmetry.Closed)
      {
        model = ReconstructSymmetricSurfaces(warped, surfaces, symmetry);
        meanDepth = MeanDepth(model);
      }
      break;
    }
    damped = damped || (iteration > 2 && out.Change > 0.9 * previousChange);
    if (!damped)
    {
      changes.clear();
    }
    previousChange = out.Change;
    ReadDepths(model, warped, meanDepth, damped, depth);
  }
  return model;
}

/// Contract 4: the u-frame translated into the camera's, images through the camera; the
/// reprojection error measured on the photo's curves.
void IntoCameraFrame(const std::vector<SymmetricCurve>& curves, const Camera& camera,
  const Vector3& n, double depthOffset, double meanDepth, SymmetricReconstruction& model,
  PerspectiveSymmetricReconstruction& out)
{
  const double f = camera.FocalLength;
  const P2 p = camera.PrincipalPoint;
  const P3 shift{ -p[0], -p[1], -meanDepth - f };
  const auto move = [&](P3& x)
  {
    for (int c = 0; c < 3; ++c)
    {
      x[std::size_t(c)] += shift[std::size_t(c)];
    }
  };
  // the plane n·X = cos α · DepthOffset of the u-frame, in the camera's
  const double offset = n[2] * depthOffset + n.dot(Vector3(shift[0], shift[1], shift[2]));
  const auto project = [&](const P3& x)
  {
    try
    {
      return camera.Project(x);
    }
    catch (const CameraError&)
    {
      throw PerspectiveError("a point of the symmetric model lies behind the camera");
    }
  };
  for (P3& x : model.ModelPoints)
  {
    move(x);
  }
  const auto relocate = [&](SymmetricPoint& q, bool mirrored)
  {
    move(q.Position);
    q.Image = project(mirrored ? Mirror(q.Position, n, offset) : q.Position);
  };
  for (SymmetricEdge& edge : model.Edges)
  {
    const NurbsCurve& curve = curves[std::size_t(edge.Curve)].Curve;
    for (SymmetricPoint& q : edge.Points)
    {
      relocate(q, q.Source == SymmetricPoint::Occluded);
      if (q.Source != SymmetricPoint::Occluded)
      {
        double distance = 0;
        curve.ClosestParameter(q.Image.data(), &distance);
        out.ReprojectionError = std::max(out.ReprojectionError, distance);
      }
    }
  }
  for (SymmetricSurfaceMesh& mesh : model.Surfaces)
  {
    for (SymmetricPoint& q : mesh.Vertices)
    {
      relocate(q, mesh.Mirrored || q.Source == SymmetricPoint::Occluded);
    }
    // z = M0 x² + M1 xy + M2 y² + M3 x + M4 y + M5 with x = X + pₓ, y = Y + p_y, Z = z + shift
    const auto m = mesh.Model;
    const double px = p[0], py = p[1];
    mesh.Model[3] = m[3] + 2 * m[0] * px + m[1] * py;
    mesh.Model[4] = m[4] + m[1] * px + 2 * m[2] * py;
    mesh.Model[5] =
      m[0] * px * px + m[1] * px * py + m[2] * py * py + m[3] * px + m[4] * py + m[5] + shift[2];
    mesh.Plane = { mesh.Model[3], mesh.Model[4], mesh.Model[5] };
  }
}
} // namespace

PerspectiveSymmetricReconstruction ReconstructPerspectiveSymmetricSurfaces(
  const std::vector<SymmetricCurve>& curves, const std::vector<SymmetrySurface>& surfaces,
  const Camera& camera, const PerspectiveSymmetricParameters& parameters)
{
  PerspectiveSymmetricReconstruction out;
  if (!camera.IsPerspective())
  {
    out.Model = ReconstructSymmetricSurfaces(curves, surfaces, parameters.Symmetry);
    return out;
  }
  CheckPerspectiveParameters(parameters);
  out.Perspective = true;
  const CurvesFrame frame = FrameOfCurves(curves);
  VanishingPointOf(curves, frame, camera, parameters, out);
  SymmetricParameters symmetry = parameters.Symmetry;
  const Vector3 n = SymmetryPlaneNormal(camera, out, symmetry);
  double meanDepth = 0;
  SymmetricReconstruction model =
    WarpToFixedPoint(curves, surfaces, camera, parameters, symmetry, frame.Extent, out, meanDepth);
  IntoCameraFrame(curves, camera, n, symmetry.DepthOffset, meanDepth, model, out);
  out.Model = std::move(model);
  return out;
}
} // namespace monocle
