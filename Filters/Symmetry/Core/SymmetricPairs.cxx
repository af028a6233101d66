// SPDX-License-Identifier: BSD-3-Clause
// §4.2 (the symmetry direction and its sign), §4.2.2 (the correspondences of a symmetric pair
// along it) and §4.2.1 (the depths of the paired points through the symmetry plane).
#include "SymmetricSurfacesInternal.h"

#include "Roots.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace monocle
{
namespace symmetry
{
Sampled Sample(const NurbsCurve& c, int K)
{
  Sampled s;
  const double a = c.GetFirstParameter(), b = c.GetLastParameter();
  // a closed curve's last sample stops short of its first
  for (int i = 0; i < K; ++i)
  {
    const double u = c.IsClosed() ? a + (b - a) * i / K : a + (b - a) * i / (K - 1);
    double d[4];
    c.Evaluate(u, 1, d);
    const double norm = std::hypot(d[2], d[3]);
    s.U.push_back(u);
    s.Points.push_back({ d[0], d[1] });
    s.Tangents.push_back(norm > 0 ? P2{ d[2] / norm, d[3] / norm } : P2{ 1, 0 });
  }
  return s;
}

P2 EndDirection(const NurbsCurve& c)
{
  const auto p0 = c.Point(c.GetFirstParameter()), p1 = c.Point(c.GetLastParameter());
  const double dx = p1[0] - p0[0], dy = p1[1] - p0[1], n = std::hypot(dx, dy);
  return n > 0 ? P2{ dx / n, dy / n } : P2{ 0, 0 };
}

namespace
{
/// Each symmetric pair's unit joins of corresponding end points (§4.2): the pairing of ends whose
/// joins are the most parallel; closed curves: their centroids' join.
std::vector<P2> PairJoins(const std::vector<SymmetricCurve>& curves)
{
  std::vector<P2> joins;
  for (std::size_t i = 0; i < curves.size(); ++i)
  {
    const int j = curves[i].Partner;
    if (j <= int(i))
    {
      continue;
    }
    const NurbsCurve& a = curves[i].Curve;
    const NurbsCurve& b = curves[std::size_t(j)].Curve;
    const auto unit = [](const P2& v)
    {
      const double n = std::hypot(v[0], v[1]);
      return n > 0 ? P2{ v[0] / n, v[1] / n } : P2{ 0, 0 };
    };
    const auto at = [](const NurbsCurve& c, double u)
    {
      const auto p = c.Point(u);
      return P2{ p[0], p[1] };
    };
    if (a.IsClosed() || b.IsClosed())
    {
      // closed curves: their centroids' join
      P2 ca{ 0, 0 }, cb{ 0, 0 };
      const Sampled sa = Sample(a, 64), sb = Sample(b, 64);
      for (int k = 0; k < 64; ++k)
      {
        ca = { ca[0] + sa.Points[k][0] / 64, ca[1] + sa.Points[k][1] / 64 };
        cb = { cb[0] + sb.Points[k][0] / 64, cb[1] + sb.Points[k][1] / 64 };
      }
      joins.push_back(unit(Sub(cb, ca)));
      continue;
    }
    const P2 a0 = at(a, a.GetFirstParameter()), a1 = at(a, a.GetLastParameter());
    const P2 b0 = at(b, b.GetFirstParameter()), b1 = at(b, b.GetLastParameter());
    // the pairing of ends whose joins are the most parallel
    const P2 s1 = unit(Sub(b0, a0)), s2 = unit(Sub(b1, a1));
    const P2 r1 = unit(Sub(b1, a0)), r2 = unit(Sub(b0, a1));
    if (std::fabs(Dot(s1, s2)) >= std::fabs(Dot(r1, r2)))
    {
      joins.push_back(s1);
      joins.push_back(s2);
    }
    else
    {
      joins.push_back(r1);
      joins.push_back(r2);
    }
  }
  return joins;
}
} // namespace

P2 EstimateDirection(const std::vector<SymmetricCurve>& curves, double& residual)
{
  std::vector<P2> joins = PairJoins(curves);
  if (joins.empty())
  {
    throw SymmetryError("the symmetry direction is to be estimated but no curve has a symmetric "
                        "partner: label at least one symmetric pair, or give the direction");
  }
  // consensus: a pair partly hidden joins a visible end to a point that is not its mirror, so
  // the axis is the candidate join that most others agree with (within 2°), refined over them
  const double agree = std::cos(2.0 * Degree);
  // ends that coincide join nothing (found by FuzzSymmetricSurfaces)
  joins.erase(std::remove_if(joins.begin(), joins.end(),
                [](const P2& v) { return !(std::hypot(v[0], v[1]) > 0.5); }),
    joins.end());
  if (joins.empty())
  {
    throw SymmetryError("the symmetric pairs' ends coincide: no symmetry direction can be "
                        "estimated from them; give the direction");
  }
  std::vector<P2> inliers;
  for (const P2& candidate : joins)
  {
    std::vector<P2> agreeing;
    for (const P2& v : joins)
    {
      if (std::fabs(Dot(v, candidate)) >= agree)
      {
        agreeing.push_back(v);
      }
    }
    if (agreeing.size() > inliers.size())
    {
      inliers = agreeing;
    }
  }
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const P2& v : inliers)
  {
    scatter += Eigen::Vector2d(v[0], v[1]) * Eigen::Vector2d(v[0], v[1]).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const Eigen::Vector2d axis = eigen.eigenvectors().col(1);
  P2 s{ axis[0], axis[1] };
  if (Dot(s, inliers[0]) < 0)
  {
    s = { -s[0], -s[1] };
  }
  double sum = 0;
  for (const P2& v : inliers)
  {
    const double angle = std::acos(std::min(1.0, std::fabs(Dot(v, s))));
    sum += angle * angle;
  }
  residual = std::sqrt(sum / double(inliers.size())) / Degree;
  return s;
}

/// Every parameter where `b` crosses the line through p along s: the sign changes of
/// s × (B(u) − p) between `bs`'s consecutive samples of b, refined by bisection on the curve to
/// 1e-9 of the bracket (Samples² cheap tests instead of a root search per sample over all spans).
std::vector<double> Crossings(const NurbsCurve& b, const Sampled& bs, const P2& p, const P2& s)
{
  // a crossing at a sample within rounding of zero counts as exact: the line through a point's
  // mirror image along s meets the partner's end sample there
  const auto g = [&](const P2& x)
  {
    const double v = (x[0] - p[0]) * s[1] - (x[1] - p[1]) * s[0];
    return std::fabs(v) < 1e-9 * (1 + std::fabs(x[0]) + std::fabs(x[1])) ? 0.0 : v;
  };
  std::vector<double> roots;
  const std::size_t m = bs.Points.size();
  const std::size_t spans = b.IsClosed() ? m : m - 1;
  double g0 = g(bs.Points[0]);
  for (std::size_t k = 0; k < spans; ++k)
  {
    const std::size_t next = (k + 1) % m;
    const double g1 = g(bs.Points[next]);
    if (g0 == 0)
    {
      roots.push_back(bs.U[k]);
    }
    else if ((g0 < 0) != (g1 < 0) && g1 != 0)
    {
      const auto onCurve = [&](double u)
      {
        double c[2];
        b.Evaluate(u, 0, c);
        return g({ c[0], c[1] });
      };
      roots.push_back(BisectRoot(onCurve, bs.U[k], next ? bs.U[next] : b.GetLastParameter(), g0,
        1e-9 * (bs.U.back() - bs.U.front() + 1)));
    }
    g0 = g1;
  }
  if (!b.IsClosed() && g0 == 0)
  {
    roots.push_back(bs.U.back());
  }
  return roots;
}

/// For each sample of `a`, the parameter on `b` of its partner along s, or NaN.
std::vector<double> Correspond(
  const Sampled& a, const NurbsCurve& b, const Sampled& bs, const P2& s)
{
  std::vector<double> partner(a.Points.size(), std::nan(""));
  double previous = std::nan("");
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    const std::vector<double> roots = Crossings(b, bs, a.Points[i], s);
    if (roots.empty())
    {
      previous = std::nan("");
      continue;
    }
    double best = roots[0];
    if (!std::isnan(previous))
    {
      // smoothness: the crossing continuing the previous match
      for (double r : roots)
      {
        if (std::fabs(r - previous) < std::fabs(best - previous))
        {
          best = r;
        }
      }
    }
    else
    {
      // tangent: the crossing where the partner runs most nearly parallel
      double bestScore = -1;
      for (double r : roots)
      {
        double d[4];
        b.Evaluate(r, 1, d);
        const double n = std::hypot(d[2], d[3]);
        const double score = n > 0 ? std::fabs(Dot(a.Tangents[i], { d[2] / n, d[3] / n })) : 0;
        if (score > bestScore)
        {
          bestScore = score;
          best = r;
        }
      }
    }
    partner[i] = best;
    previous = best;
  }
  return partner;
}

void Reconstruction::ChooseDirection()
{
  if (parameters.Direction)
  {
    const P2 d = *parameters.Direction;
    const double norm = std::hypot(d[0], d[1]);
    if (!(norm > 0) || !std::isfinite(norm))
    {
      throw SymmetryError("the symmetry direction is zero or not finite");
    }
    result.Direction = { d[0] / norm, d[1] / norm };
  }
  else
  {
    result.Direction = EstimateDirection(curves, result.DirectionResidual);
    result.DirectionEstimated = true;
  }
  for (const auto& c : curves)
  {
    samples.push_back(Sample(c.Curve, parameters.Samples));
  }
}

void Reconstruction::MatchPairs()
{
  // §4.2.2 correspondences: the lines along s do not depend on its sign
  match.assign(static_cast<std::size_t>(n), {});
  for (int i = 0; i < n; ++i)
  {
    const int j = partnerOf(i);
    if (j < 0)
    {
      continue;
    }
    const NurbsCurve& a = curves[std::size_t(i)].Curve;
    if (j != i && !a.IsClosed())
    {
      const P2 e = EndDirection(a);
      if (std::fabs(Dot(e, result.Direction)) > std::cos(parameters.ParallelTolerance * Degree))
      {
        std::ostringstream m;
        m << "curve " << i << " runs along the symmetry direction (within "
          << parameters.ParallelTolerance
          << "°): the lines through its points along s do not cross its partner";
        throw SymmetryError(m.str());
      }
    }
    if (j == i)
    {
      continue; // on the symmetry plane: every point is its own mirror image
    }
    match[std::size_t(i)] = Correspond(samples[std::size_t(i)], curves[std::size_t(j)].Curve,
      samples[std::size_t(j)], result.Direction);
    const bool none = std::all_of(match[std::size_t(i)].begin(), match[std::size_t(i)].end(),
      [](double v) { return std::isnan(v); });
    if (none && i < j)
    {
      // the other direction may still match (one curve entirely beyond the other's ends)
      const std::vector<double> back = Correspond(samples[std::size_t(j)],
        curves[std::size_t(i)].Curve, samples[std::size_t(i)], result.Direction);
      if (std::all_of(back.begin(), back.end(), [](double v) { return std::isnan(v); }))
      {
        throw SymmetryError("curves " + std::to_string(i) + " and " + std::to_string(j) +
          " are labelled symmetric but no line along the symmetry direction meets both: no "
          "correspondence");
      }
    }
  }
}

void Reconstruction::GroupSurfaces()
{
  members.assign(surfaces.size(), {});
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    members[f].insert(surfaces[f].Curves.begin(), surfaces[f].Curves.end());
  }
  // a surface holding both curves of a pair holds a segment and its mirror image: a plane
  // through them contains n and is its own mirror image (a gable, a car's bonnet)
  across.assign(surfaces.size(), false);
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    for (int c : surfaces[f].Curves)
    {
      across[f] = across[f] || (paired(c) && members[f].count(partnerOf(c)) > 0);
    }
  }
}

void Reconstruction::OrientDirection()
{
  // The sign of s (§4.2.1: the Necker reversal). A pair's lifted points are at signed distance
  // (p − q)·s / (2 sin α) from the plane, positive on the viewer's side of it. A surface that
  // is not its own mirror image and whose mirror is hidden (a car's near side, a house's near
  // wall and roof) lies on the viewer's side: the estimated s is the one that puts its paired
  // points there — from the hidden half towards the visible one — whatever the curves' order.
  if (result.DirectionEstimated)
  {
    double vote = 0;
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      if (across[f] || !surfaces[f].Mirror)
      {
        continue;
      }
      for (int i : surfaces[f].Curves)
      {
        if (!paired(i) || members[f].count(partnerOf(i)))
        {
          continue;
        }
        const auto& partner = curves[std::size_t(partnerOf(i))].Curve;
        for (std::size_t k = 0; k < match[std::size_t(i)].size(); ++k)
        {
          if (!std::isnan(match[std::size_t(i)][k]))
          {
            const auto q = partner.Point(match[std::size_t(i)][k]);
            vote += Dot(Sub(point(i, k), { q[0], q[1] }), result.Direction);
          }
        }
      }
    }
    const P2& s = result.Direction;
    // no such surface: an image convention (s along +x, or +y when vertical), not the curve ids
    const bool flip = vote != 0 ? vote < 0 : (std::fabs(s[0]) > 1e-12 ? s[0] < 0 : s[1] < 0);
    if (flip)
    {
      result.Direction = { -s[0], -s[1] };
    }
  }
  if (parameters.FlipDepth)
  {
    result.Direction = { -result.Direction[0], -result.Direction[1] };
  }
  s = result.Direction;
  plane = Plane(s, parameters.PlaneAngle, parameters.DepthOffset);
  N = plane.Normal();
}

void Reconstruction::LiftPairs()
{
  // §4.2.1 depths: of pairs, and of the curves on the plane
  depth.assign(static_cast<std::size_t>(n), {});
  weight.assign(static_cast<std::size_t>(n), {});
  source.assign(static_cast<std::size_t>(n), {});
  for (int i = 0; i < n; ++i)
  {
    const std::size_t m = samples[std::size_t(i)].Points.size();
    depth[std::size_t(i)].assign(m, std::nan(""));
    weight[std::size_t(i)].assign(m, 1.0);
    source[std::size_t(i)].assign(m, -1);
    const int j = partnerOf(i);
    if (j < 0)
    {
      continue;
    }
    int matched = 0;
    for (std::size_t k = 0; k < m; ++k)
    {
      const P2& p = point(i, k);
      P2 q = p;
      if (j != i)
      {
        if (std::isnan(match[std::size_t(i)][k]))
        {
          continue;
        }
        const auto b = curves[std::size_t(j)].Curve.Point(match[std::size_t(i)][k]);
        q = { b[0], b[1] };
        // beyond the paper: a pixel across the edge moves the match along it by 1 / sin θ
        // (θ between the edge and s), so such points weigh sin² θ in the surface fits
        const P2& t = samples[std::size_t(i)].Tangents[k];
        const double sine = std::fabs(t[0] * s[1] - t[1] * s[0]);
        weight[std::size_t(i)][k] = std::max(1e-3, sine * sine);
      }
      double zp, zq;
      plane.Lift(p, q, zp, zq);
      depth[std::size_t(i)][k] = zp;
      source[std::size_t(i)][k] = SymmetricPoint::Paired;
      ++matched;
    }
    result.Correspondences += j != i ? matched : 0;
  }
}
} // namespace symmetry
} // namespace monocle
