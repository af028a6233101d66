// SPDX-License-Identifier: BSD-3-Clause
#include "Perspective.h"

#include "PerspectiveInternal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace monocle
{
namespace detail
{
Matrix3 ConicOf(const ImageEllipse& e)
{
  if (!(e.Major > 0 && e.Minor > 0) || !std::isfinite(e.Major) || !std::isfinite(e.Minor))
  {
    throw PerspectiveError("an ellipse needs two positive half-axes");
  }
  const double c = std::cos(e.Angle), s = std::sin(e.Angle);
  Matrix3 t;
  t << c, s, -(c * e.Centre[0] + s * e.Centre[1]), -s, c, s * e.Centre[0] - c * e.Centre[1], 0, 0,
    1;
  const Matrix3 d =
    Eigen::Vector3d(1 / (e.Major * e.Major), 1 / (e.Minor * e.Minor), -1.0).asDiagonal();
  return t.transpose() * d * t;
}

/// contract 2 for a camera of focal f and principal point p, a circle of radius 1
std::array<CirclePose, 2> Poses(
  const ImageEllipse& ellipse, double f, const std::array<double, 2>& p)
{
  const Matrix3 k = ImageOfRays(f, p);
  Matrix3 q = k.transpose() * ConicOf(ellipse) * k;
  q /= q.norm();
  Eigen::SelfAdjointEigenSolver<Matrix3> eigen(q);
  Vector3 l = eigen.eigenvalues();
  Matrix3 e = eigen.eigenvectors();
  const int positive = int(l[0] > 0) + int(l[1] > 0) + int(l[2] > 0);
  if (positive == 1)
  {
    q = -q;
    // −Q's eigenvalues are −λ, ascending order reversed
    l = Vector3(-l[2], -l[1], -l[0]);
    e = (Matrix3() << e.col(2), e.col(1), e.col(0)).finished();
  }
  else if (positive != 2)
  {
    throw PerspectiveError("the ellipse's back-projected cone is not a real cone under this camera "
                           "(its eigenvalues are not of signature (2, 1))");
  }
  if (!(l[0] < 0 && l[1] > 0))
  {
    throw PerspectiveError("the ellipse's back-projected cone is degenerate");
  }
  // ascending: λ₃ = l[0] < 0 < λ₂ = l[1] ≤ λ₁ = l[2]
  const double l1 = l[2], l2 = l[1], l3 = l[0];
  const double a = std::sqrt(std::max(0.0, (l1 - l2) / (l1 - l3)));
  const double b = std::sqrt(std::max(0.0, (l2 - l3) / (l1 - l3)));
  const Matrix3 qInverse = q.inverse();
  const Vector3 edge = RayOf({ ellipse.Centre[0] + ellipse.Major * std::cos(ellipse.Angle),
                               ellipse.Centre[1] + ellipse.Major * std::sin(ellipse.Angle) },
    f, p);
  std::array<CirclePose, 2> out;
  for (int k2 = 0; k2 < 2; ++k2)
  {
    Vector3 n = (a * e.col(2) + (k2 == 0 ? b : -b) * e.col(0)).normalized();
    Vector3 centre = qInverse * n;
    if (centre[2] > 0)
    {
      centre = -centre;
    }
    if (n.dot(centre) > 0)
    {
      n = -n; // facing the camera
    }
    // scale from the radius: an ellipse point's ray meets the circle's plane at distance r
    const Vector3 onPlane = edge * (n.dot(centre) / n.dot(edge));
    const double r = (onPlane - centre).norm();
    if (!(r > 0) || !std::isfinite(r))
    {
      throw PerspectiveError("the circle's pose is degenerate (its plane passes through the "
                             "camera centre)");
    }
    out[k2].Centre = FromEigen(centre / r);
    out[k2].Normal = FromEigen(n);
    out[k2].Radius = 1;
  }
  return out;
}

/// closest points of the line X + s·a (a unit) and the ray t·u (u unit) from the origin
void CommonPerpendicular(
  const Vector3& x, const Vector3& a, const Vector3& u, double& s, double& distance)
{
  const double b = a.dot(u), d = a.dot(x), e = u.dot(x);
  const double denominator = 1 - b * b;
  if (!(denominator > 1e-12))
  {
    throw PerspectiveError("the axis is seen end on (along a line of sight)");
  }
  s = (b * e - d) / denominator;
  const double t = (e - b * d) / denominator;
  distance = (x + s * a - t * u).norm();
}
} // namespace detail

using namespace detail;

namespace
{
Vector3 Homogeneous(const std::array<double, 2>& p)
{
  return { p[0], p[1], 1.0 };
}

Vector3 LineThrough(const ImageLine& l)
{
  const double scale = std::max({ 1.0, std::fabs(l.A[0]), std::fabs(l.A[1]) });
  if (std::hypot(l.B[0] - l.A[0], l.B[1] - l.A[1]) <= 1e-12 * scale)
  {
    throw PerspectiveError("a line's two points coincide: it has no direction");
  }
  return Homogeneous(l.A).cross(Homogeneous(l.B));
}

/// contract 1's focal length from two vanishing points and the principal point
double FocalFromVanishing(
  const std::array<double, 2>& v1, const std::array<double, 2>& v2, const std::array<double, 2>& p)
{
  const double f2 = -((v1[0] - p[0]) * (v2[0] - p[0]) + (v1[1] - p[1]) * (v2[1] - p[1]));
  if (!(f2 > 0))
  {
    throw PerspectiveError("the two vanishing points give f² = " + std::to_string(f2) +
      " ≤ 0: the directions cannot be orthogonal with this principal point (lines paired "
      "wrongly, or the photo cropped off-centre)");
  }
  return std::sqrt(f2);
}

std::array<double, 2> Orthocentre(
  const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{
  // the altitudes from a and b: (h − a)·(c − b) = 0, (h − b)·(c − a) = 0
  Eigen::Matrix2d m;
  m << c[0] - b[0], c[1] - b[1], c[0] - a[0], c[1] - a[1];
  const Eigen::Vector2d r(
    a[0] * (c[0] - b[0]) + a[1] * (c[1] - b[1]), b[0] * (c[0] - a[0]) + b[1] * (c[1] - a[1]));
  const double scale = m.norm() * m.norm();
  if (!(std::fabs(m.determinant()) > 1e-12 * scale))
  {
    throw PerspectiveError("the three vanishing points are collinear: no principal point");
  }
  const Eigen::Vector2d h = m.partialPivLu().solve(r);
  return { h[0], h[1] };
}

/// the 16 or 24 endpoint coordinates of the pairs, in order
std::vector<double*> Coordinates(std::vector<ImageLinePair>& pairs)
{
  std::vector<double*> out;
  for (ImageLinePair& pair : pairs)
  {
    for (ImageLine* l : { &pair.First, &pair.Second })
    {
      for (std::array<double, 2>* q : { &l->A, &l->B })
      {
        out.push_back(&(*q)[0]);
        out.push_back(&(*q)[1]);
      }
    }
  }
  return out;
}

/// contract 1's uncertainty: σ·|∇f| by central differences over every endpoint coordinate
double Propagate(std::vector<ImageLinePair> pairs, double sigma,
  const std::function<double(const std::vector<ImageLinePair>&)>& focal)
{
  const double h = 1e-3;
  double sum = 0;
  for (double* x : Coordinates(pairs))
  {
    const double x0 = *x;
    *x = x0 + h;
    const double up = focal(pairs);
    *x = x0 - h;
    const double down = focal(pairs);
    *x = x0;
    const double g = (up - down) / (2 * h);
    sum += g * g;
  }
  return sigma * std::sqrt(sum);
}

void CheckSigma(double sigma)
{
  if (!(std::isfinite(sigma) && sigma >= 0))
  {
    throw PerspectiveError("the endpoints' pixel error must be finite and ≥ 0");
  }
}

} // namespace

std::array<double, 2> VanishingPoint(const ImageLinePair& pair)
{
  const Vector3 v = LineThrough(pair.First).cross(LineThrough(pair.Second));
  const double scale = std::max({ 1.0, std::fabs(pair.First.A[0]), std::fabs(pair.First.A[1]),
    std::fabs(pair.Second.A[0]), std::fabs(pair.Second.A[1]) });
  if (!(std::fabs(v[2]) * scale > 1e-9 * std::hypot(v[0], v[1])))
  {
    throw PerspectiveError("the two lines are parallel in the image: their vanishing point is at "
                           "infinity (the direction is parallel to the image plane and fixes no "
                           "focal length)");
  }
  return { v[0] / v[2], v[1] / v[2] };
}

VanishingPointCalibration CalibrateFromVanishingPoints(const ImageLinePair& direction1,
  const ImageLinePair& direction2, const std::array<double, 2>& principalPoint,
  double endpointSigma)
{
  CheckSigma(endpointSigma);
  if (!std::isfinite(principalPoint[0]) || !std::isfinite(principalPoint[1]))
  {
    throw PerspectiveError("the principal point must be finite");
  }
  VanishingPointCalibration c;
  c.PrincipalPoint = principalPoint;
  c.VanishingPoints = { VanishingPoint(direction1), VanishingPoint(direction2) };
  c.FocalLength = FocalFromVanishing(c.VanishingPoints[0], c.VanishingPoints[1], principalPoint);
  c.FocalLengthUncertainty = Propagate({ direction1, direction2 }, endpointSigma,
    [&](const std::vector<ImageLinePair>& p)
    { return FocalFromVanishing(VanishingPoint(p[0]), VanishingPoint(p[1]), principalPoint); });
  return c;
}

VanishingPointCalibration CalibrateFromThreeVanishingPoints(const ImageLinePair& direction1,
  const ImageLinePair& direction2, const ImageLinePair& direction3, double endpointSigma)
{
  CheckSigma(endpointSigma);
  const auto focal = [](const std::vector<ImageLinePair>& p)
  {
    const auto v1 = VanishingPoint(p[0]), v2 = VanishingPoint(p[1]), v3 = VanishingPoint(p[2]);
    return FocalFromVanishing(v1, v2, Orthocentre(v1, v2, v3));
  };
  VanishingPointCalibration c;
  c.VanishingPoints = { VanishingPoint(direction1), VanishingPoint(direction2),
    VanishingPoint(direction3) };
  c.PrincipalPoint = Orthocentre(c.VanishingPoints[0], c.VanishingPoints[1], c.VanishingPoints[2]);
  c.FocalLength = focal({ direction1, direction2, direction3 });
  c.FocalLengthUncertainty =
    Propagate({ direction1, direction2, direction3 }, endpointSigma, focal);
  return c;
}

ImageEllipse FitImageEllipse(const std::vector<std::array<double, 2>>& points)
{
  const int n = int(points.size());
  if (n < 5)
  {
    throw PerspectiveError("an ellipse needs at least 5 points, not " + std::to_string(n));
  }
  double mx = 0, my = 0;
  for (const auto& q : points)
  {
    mx += q[0] / n;
    my += q[1] / n;
  }
  double scale = 0;
  for (const auto& q : points)
  {
    scale = std::max(scale, std::hypot(q[0] - mx, q[1] - my));
  }
  if (!(scale > 0))
  {
    throw PerspectiveError("the ellipse's points coincide");
  }
  Eigen::MatrixXd d1(n, 3), d2(n, 3);
  for (int i = 0; i < n; ++i)
  {
    const double x = (points[i][0] - mx) / scale, y = (points[i][1] - my) / scale;
    d1.row(i) << x * x, x * y, y * y;
    d2.row(i) << x, y, 1;
  }
  // Halir and Flusser (1998): Fitzgibbon's constraint 4ac − b² = 1 on the reduced scatter
  const Matrix3 s1 = d1.transpose() * d1, s2 = d1.transpose() * d2, s3 = d2.transpose() * d2;
  const Eigen::FullPivLU<Matrix3> s3lu(s3);
  if (!s3lu.isInvertible())
  {
    throw PerspectiveError("the ellipse's points are collinear");
  }
  const Matrix3 t = -s3lu.solve(s2.transpose());
  const Matrix3 m = s1 + s2 * t;
  Matrix3 reduced;
  reduced.row(0) = m.row(2) / 2;
  reduced.row(1) = -m.row(1);
  reduced.row(2) = m.row(0) / 2;
  Eigen::EigenSolver<Matrix3> eigen(reduced);
  int best = -1;
  double bestCondition = 0;
  for (int k = 0; k < 3; ++k)
  {
    const Vector3 v = eigen.eigenvectors().col(k).real();
    const double condition = 4 * v[0] * v[2] - v[1] * v[1];
    if (condition > bestCondition)
    {
      bestCondition = condition;
      best = k;
    }
  }
  if (best < 0)
  {
    throw PerspectiveError("the points fit no ellipse");
  }
  const Vector3 a1 = eigen.eigenvectors().col(best).real();
  const Vector3 a2 = t * a1;
  const double A = a1[0], B = a1[1], C = a1[2], D = a2[0], E = a2[1], F = a2[2];
  Eigen::Matrix2d q;
  q << A, B / 2, B / 2, C;
  const Eigen::Vector2d centre = q.inverse() * Eigen::Vector2d(-D / 2, -E / 2);
  const double fc = F + 0.5 * (D * centre[0] + E * centre[1]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(q);
  const double h0 = -fc / axes.eigenvalues()[0], h1 = -fc / axes.eigenvalues()[1];
  if (!(h0 > 0 && h1 > 0))
  {
    throw PerspectiveError("the points fit no ellipse");
  }
  ImageEllipse e;
  e.Centre = { mx + scale * centre[0], my + scale * centre[1] };
  // ascending eigenvalues: the first has the longer half-axis
  e.Major = scale * std::sqrt(h0);
  e.Minor = scale * std::sqrt(h1);
  const Eigen::Vector2d major = axes.eigenvectors().col(0);
  e.Angle = std::atan2(major[1], major[0]);
  return e;
}

std::array<CirclePose, 2> CirclePosesFromEllipse(
  const ImageEllipse& ellipse, const Camera& camera, double radius)
{
  if (!camera.IsPerspective())
  {
    throw PerspectiveError("a circle's pose from its ellipse needs a perspective camera");
  }
  if (!(std::isfinite(radius) && radius > 0))
  {
    throw PerspectiveError("a circle's radius must be finite and > 0");
  }
  std::array<CirclePose, 2> poses = Poses(ellipse, camera.FocalLength, camera.PrincipalPoint);
  for (CirclePose& p : poses)
  {
    for (double& x : p.Centre)
    {
      x *= radius;
    }
    p.Radius = radius;
  }
  return poses;
}

CoaxialCalibration FocalLengthFromCoaxialCircles(const ImageEllipse& first,
  const ImageEllipse& second, const std::array<double, 2>& principalPoint)
{
  const auto residual = [&](double f)
  {
    const auto a = Poses(first, f, principalPoint), b = Poses(second, f, principalPoint);
    double best = M_PI;
    for (const CirclePose& x : a)
    {
      for (const CirclePose& y : b)
      {
        const double c = std::fabs(ToEigen(x.Normal).dot(ToEigen(y.Normal)));
        best = std::min(best, std::acos(std::min(1.0, c)));
      }
    }
    return best;
  };
  const double extent = std::max(first.Major, second.Major);
  if (!(extent > 0) || !std::isfinite(extent))
  {
    throw PerspectiveError("the two ellipses need positive half-axes");
  }
  // a coarse scan of log f (the residual need not be unimodal), then golden section
  const double lo = std::log(0.1 * extent), hi = std::log(100 * extent);
  const int steps = 400;
  double bestLog = lo, bestValue = INFINITY;
  for (int i = 0; i <= steps; ++i)
  {
    const double x = lo + (hi - lo) * i / steps;
    double value;
    try
    {
      value = residual(std::exp(x));
    }
    catch (const PerspectiveError&)
    {
      continue;
    }
    if (value < bestValue)
    {
      bestValue = value;
      bestLog = x;
    }
  }
  if (!std::isfinite(bestValue))
  {
    throw PerspectiveError("no focal length makes the two ellipses images of circles");
  }
  double a = bestLog - (hi - lo) / steps, b = bestLog + (hi - lo) / steps;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  const auto safe = [&](double x)
  {
    try
    {
      return residual(std::exp(x));
    }
    catch (const PerspectiveError&)
    {
      return double(INFINITY);
    }
  };
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = safe(c), fd = safe(d);
  for (int i = 0; i < 100 && b - a > 1e-12; ++i)
  {
    if (fc < fd)
    {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = safe(c);
    }
    else
    {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = safe(d);
    }
  }
  CoaxialCalibration out;
  out.FocalLength = std::exp(0.5 * (a + b));
  out.ResidualAngle = residual(out.FocalLength);
  if (out.ResidualAngle > bestValue)
  {
    out.FocalLength = std::exp(bestLog);
    out.ResidualAngle = bestValue;
  }
  return out;
}

} // namespace monocle
