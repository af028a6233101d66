// SPDX-License-Identifier: BSD-3-Clause
#include "PerspectiveSymmetry.h"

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
using Vector3 = Eigen::Vector3d;
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

P2 At(const NurbsCurve& curve, double u)
{
  double out[2];
  curve.Evaluate(u, 0, out);
  return { out[0], out[1] };
}

/// One join of contract 1: the line through a and b, in centred, scaled homogeneous coordinates.
struct Join
{
  P2 A{}, B{};
  Vector3 Line;
};

/// the angle (radians) between a join and the direction from its midpoint to v (homogeneous)
double AngleTo(const Join& j, const Vector3& v)
{
  const double dx = j.B[0] - j.A[0], dy = j.B[1] - j.A[1];
  double tx, ty;
  if (std::fabs(v[2]) > 1e-12 * v.head<2>().norm())
  {
    tx = v[0] / v[2] - 0.5 * (j.A[0] + j.B[0]);
    ty = v[1] / v[2] - 0.5 * (j.A[1] + j.B[1]);
  }
  else
  {
    tx = v[0];
    ty = v[1];
  }
  const double c = std::fabs(dx * tx + dy * ty) / (std::hypot(dx, dy) * std::hypot(tx, ty));
  return std::acos(std::min(1.0, c));
}

/// contract 1 in the centred, scaled frame of the joins (homogeneous result in that frame)
Vector3 Consensus(
  const std::vector<Join>& joins, int& kept, double& residualDegrees, std::vector<Join>& agreeing)
{
  const double tolerance = 2 * M_PI / 180;
  std::size_t bestCount = 0;
  double bestSum = INFINITY;
  Vector3 best = Vector3::Zero();
  for (std::size_t a = 0; a < joins.size(); ++a)
  {
    for (std::size_t b = a + 1; b < joins.size(); ++b)
    {
      Vector3 v = joins[a].Line.cross(joins[b].Line);
      if (!(v.norm() > 1e-12))
      {
        continue; // the same line twice
      }
      v.normalize();
      std::size_t count = 0;
      double sum = 0;
      for (const Join& j : joins)
      {
        const double angle = AngleTo(j, v);
        if (angle < tolerance)
        {
          ++count;
          sum += angle;
        }
      }
      if (count > bestCount || (count == bestCount && sum < bestSum))
      {
        bestCount = count;
        bestSum = sum;
        best = v;
      }
    }
  }
  if (bestCount < 2)
  {
    throw PerspectiveError("the joins of the symmetric pairs do not meet at a vanishing point "
                           "(fewer than two within 2° of any meeting point)");
  }
  // the least-squares refinement over the joins that agree (unit lines: Σ distance²)
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::vector<const Join*> inliers;
  for (const Join& j : joins)
  {
    if (AngleTo(j, best) < tolerance)
    {
      const Vector3 l = j.Line / j.Line.head<2>().norm();
      m += l * l.transpose();
      inliers.push_back(&j);
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  Vector3 v = solver.eigenvectors().col(0);
  // then the joins far beyond the others' agreement (> 5 × their median angle, and 0.02°: a
  // partly hidden edge's join that happened to pass within 2°) are dropped, and v refitted
  for (int round = 0; round < 3 && inliers.size() > 2; ++round)
  {
    std::vector<double> angles;
    for (const Join* j : inliers)
    {
      angles.push_back(AngleTo(*j, v));
    }
    std::vector<double> sorted = angles;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double limit = std::max(5 * sorted[sorted.size() / 2], 0.02 * M_PI / 180);
    std::vector<const Join*> kept;
    m.setZero();
    for (std::size_t k = 0; k < inliers.size(); ++k)
    {
      if (angles[k] <= limit)
      {
        const Vector3 l = inliers[k]->Line / inliers[k]->Line.head<2>().norm();
        m += l * l.transpose();
        kept.push_back(inliers[k]);
      }
    }
    if (kept.size() == inliers.size() || kept.size() < 2)
    {
      break;
    }
    inliers = kept;
    solver.compute(m);
    v = solver.eigenvectors().col(0);
  }
  double sum2 = 0;
  for (const Join* j : inliers)
  {
    sum2 += std::pow(AngleTo(*j, v), 2);
  }
  kept = int(inliers.size());
  agreeing.clear();
  for (const Join* j : inliers)
  {
    agreeing.push_back(*j);
  }
  residualDegrees = std::sqrt(sum2 / double(inliers.size())) * 180 / M_PI;
  return v;
}

/// Contract 1 on the photo's curves: v in the image frame; throws when at infinity.
P2 FindVanishingPoint(const std::vector<SymmetricCurve>& curves, const P2& centre, double scale,
  int& kept, double& residualDegrees, const P2& principal, std::optional<double> radius)
{
  std::vector<Join> joins;
  const auto add = [&](const P2& a, const P2& b)
  {
    const P2 sa{ (a[0] - centre[0]) / scale, (a[1] - centre[1]) / scale };
    const P2 sb{ (b[0] - centre[0]) / scale, (b[1] - centre[1]) / scale };
    if (std::hypot(sb[0] - sa[0], sb[1] - sa[1]) > 1e-9)
    {
      joins.push_back({ sa, sb, Vector3(sa[0], sa[1], 1).cross(Vector3(sb[0], sb[1], 1)) });
    }
  };
  for (std::size_t k = 0; k < curves.size(); ++k)
  {
    const int j = curves[k].Partner;
    if (j <= int(k) || j >= int(curves.size()) || curves[k].Curve.IsClosed() ||
      curves[std::size_t(j)].Curve.IsClosed())
    {
      continue; // each pair once; on the plane, unpaired or closed: no join
    }
    const NurbsCurve& c = curves[k].Curve;
    const NurbsCurve& d = curves[std::size_t(j)].Curve;
    const P2 a0 = At(c, c.GetFirstParameter()), a1 = At(c, c.GetLastParameter());
    const P2 b0 = At(d, d.GetFirstParameter()), b1 = At(d, d.GetLastParameter());
    const auto sine = [](const P2& p, const P2& q, const P2& r, const P2& s)
    {
      const double ux = q[0] - p[0], uy = q[1] - p[1], vx = s[0] - r[0], vy = s[1] - r[1];
      const double n = std::hypot(ux, uy) * std::hypot(vx, vy);
      // an end joined to itself (two rakes meeting at the ridge, on the plane) is its own
      // mirror: that pairing is the right one
      return n > 0 ? std::fabs(ux * vy - uy * vx) / n : 0.0;
    };
    if (sine(a0, b0, a1, b1) <= sine(a0, b1, a1, b0))
    {
      add(a0, b0);
      add(a1, b1);
    }
    else
    {
      add(a0, b1);
      add(a1, b0);
    }
  }
  if (joins.size() < 2)
  {
    throw PerspectiveError("the vanishing point of the symmetry lines needs at least two joins "
                           "of symmetric ends (one open pair), or PerspectiveSymmetricParameters::"
                           "VanishingPoint");
  }
  std::vector<Join> agreeing;
  const Vector3 v = Consensus(joins, kept, residualDegrees, agreeing);
  if (radius)
  {
    // the plane angle known: v on the circle |v − p| = f tan α, at the azimuth the agreeing
    // joins fit best (a scan of 3600 azimuths, then golden section in the best one's step)
    const P2 c{ (principal[0] - centre[0]) / scale, (principal[1] - centre[1]) / scale };
    const double r = *radius / scale;
    const auto cost = [&](double phi)
    {
      const Vector3 at(c[0] + r * std::cos(phi), c[1] + r * std::sin(phi), 1);
      double sum = 0;
      for (const Join& j : agreeing)
      {
        sum += std::pow(AngleTo(j, at), 2);
      }
      return sum;
    };
    const int steps = 3600;
    double best = 0, bestCost = INFINITY;
    for (int i = 0; i < steps; ++i)
    {
      const double phi = 2 * M_PI * i / steps;
      const double value = cost(phi);
      if (value < bestCost)
      {
        bestCost = value;
        best = phi;
      }
    }
    double a = best - 2 * M_PI / steps, b = best + 2 * M_PI / steps;
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int i = 0; i < 60; ++i)
    {
      const double x = b - g * (b - a), y = a + g * (b - a);
      if (cost(x) < cost(y))
      {
        b = y;
      }
      else
      {
        a = x;
      }
    }
    const double phi = 0.5 * (a + b);
    residualDegrees = std::sqrt(cost(phi) / double(agreeing.size())) * 180 / M_PI;
    return { principal[0] + *radius * std::cos(phi), principal[1] + *radius * std::sin(phi) };
  }
  if (std::fabs(v[2]) <= 1e-9 * v.head<2>().norm())
  {
    throw PerspectiveError("the symmetry lines are parallel in the photo (their vanishing point "
                           "is at infinity): the symmetry plane is seen edge-on");
  }
  return { centre[0] + scale * v[0] / v[2], centre[1] + scale * v[1] / v[2] };
}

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
  const double f = camera.FocalLength;
  const P2 p = camera.PrincipalPoint;
  out.Perspective = true;

  // the curves' extent: the frame of the joins and the convergence test's scale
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
  const P2 centre{ 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]) };
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1.0 });

  if (parameters.VanishingPoint)
  {
    out.VanishingPoint = *parameters.VanishingPoint;
  }
  else
  {
    std::optional<double> radius;
    if (parameters.PlaneAngle)
    {
      if (!(*parameters.PlaneAngle > 0 && *parameters.PlaneAngle < 90))
      {
        throw PerspectiveError("PlaneAngle must be in (0°, 90°)");
      }
      radius = camera.FocalLength * std::tan(*parameters.PlaneAngle * M_PI / 180);
    }
    out.VanishingPoint = FindVanishingPoint(
      curves, centre, extent, out.Joins, out.VanishingResidual, camera.PrincipalPoint, radius);
    out.VanishingPointEstimated = true;
  }
  // contract 2: n is the ray through v, facing the camera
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
  SymmetricParameters symmetry = parameters.Symmetry;
  const double planar = n.head<2>().norm();
  symmetry.Direction = std::array<double, 2>{ n[0] / planar, n[1] / planar };
  symmetry.PlaneAngle = out.PlaneAngle;

  // contract 3: the fixed point of the scaled-orthographic warp
  std::vector<SymmetricCurve> warped = curves;
  // the start: the homography fixing p that sends v to infinity (the joins made parallel to s),
  // u − p = (x − p) / (1 + k·(x − p)), k = −(v − p)/|v − p|², read as the depths it implies
  const P2 w{ out.VanishingPoint[0] - p[0], out.VanishingPoint[1] - p[1] };
  const double w2 = w[0] * w[0] + w[1] * w[1];
  std::vector<std::vector<double>> depth(curves.size()); // z per control point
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
  SymmetricReconstruction model;
  double meanDepth = 0, previousChange = INFINITY;
  bool damped = false;
  std::vector<double> changes; // per round, once damped
  for (int iteration = 1;; ++iteration)
  {
    out.Change = 0;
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
          out.Change =
            std::max(out.Change, std::fabs(x - old[i * std::size_t(dimension) + std::size_t(c)]));
        }
      }
      warped[k].Curve = WithControlPoints(curves[k].Curve, std::move(points));
    }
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
    meanDepth = 0;
    for (const P3& x : model.ModelPoints)
    {
      meanDepth += x[2] / double(model.ModelPoints.size());
    }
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
        meanDepth = 0;
        for (const P3& x : model.ModelPoints)
        {
          meanDepth += x[2] / double(model.ModelPoints.size());
        }
      }
      break;
    }
    damped = damped || (iteration > 2 && out.Change > 0.9 * previousChange);
    if (!damped)
    {
      changes.clear();
    }
    previousChange = out.Change;
    // the depth at each control point's Greville abscissa: of the curve's nearest visible point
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

  // contract 4: the u-frame translated into the camera's, images through the camera
  const P3 shift{ -p[0], -p[1], -meanDepth - f };
  const auto move = [&](P3& x)
  {
    for (int c = 0; c < 3; ++c)
    {
      x[std::size_t(c)] += shift[std::size_t(c)];
    }
  };
  // the plane n·X = cos α · DepthOffset of the u-frame, in the camera's
  const double offset = n[2] * symmetry.DepthOffset + n.dot(Vector3(shift[0], shift[1], shift[2]));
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
  out.Model = std::move(model);
  return out;
}
} // namespace monocle
