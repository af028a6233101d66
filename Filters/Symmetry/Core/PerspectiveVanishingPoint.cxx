// SPDX-License-Identifier: BSD-3-Clause
// §4.2 under perspective, contract 1 of PerspectiveSymmetry.h: the vanishing point of the
// symmetry lines from the joins of symmetric ends (a file of its own so that
// PerspectiveSymmetry.cxx, the reconstruction's other contracts, stays under 600 lines).
#include "PerspectiveSymmetryInternal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace monocle
{
namespace perspective_detail
{
namespace
{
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

/// Contract 1 with the plane angle known: v on the circle |v − p| = f tan α (radius), at the
/// azimuth the agreeing joins fit best (a scan of 3600 azimuths, then golden section in the best
/// one's step).
P2 OnPlaneAngleCircle(const std::vector<Join>& agreeing, const P2& centre, double scale,
  double& residualDegrees, const P2& principal, double radius)
{
  const P2 c{ (principal[0] - centre[0]) / scale, (principal[1] - centre[1]) / scale };
  const double r = radius / scale;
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
  return { principal[0] + radius * std::cos(phi), principal[1] + radius * std::sin(phi) };
}

} // namespace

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
    return OnPlaneAngleCircle(agreeing, centre, scale, residualDegrees, principal, *radius);
  }
  if (std::fabs(v[2]) <= 1e-9 * v.head<2>().norm())
  {
    throw PerspectiveError("the symmetry lines are parallel in the photo (their vanishing point "
                           "is at infinity): the symmetry plane is seen edge-on");
  }
  return { centre[0] + scale * v[0] / v[2], centre[1] + scale * v[1] / v[2] };
}
} // namespace perspective_detail
} // namespace monocle
