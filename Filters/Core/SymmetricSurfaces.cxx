// SPDX-License-Identifier: BSD-3-Clause
#include "SymmetricSurfaces.h"

#include "Roots.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <list>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace monocle
{
namespace
{
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;
constexpr double Degree = M_PI / 180.0;

double Dot(const P2& a, const P2& b)
{
  return a[0] * b[0] + a[1] * b[1];
}

P2 Sub(const P2& a, const P2& b)
{
  return { a[0] - b[0], a[1] - b[1] };
}

/// The symmetry plane of §4.2.1: normal n = (sin α s, cos α) through (0, 0, D).
struct Plane
{
  P2 S{};
  double SinA = 0, CosA = 0, TanA = 0, D = 0;

  Plane(const P2& s, double alphaDegrees, double depthOffset)
    : S(s)
    , SinA(std::sin(alphaDegrees * Degree))
    , CosA(std::cos(alphaDegrees * Degree))
    , TanA(std::tan(alphaDegrees * Degree))
    , D(depthOffset)
  {
  }

  /// z of p and of its mirror partner q (§4.2.1)
  void Lift(const P2& p, const P2& q, double& zp, double& zq) const
  {
    const double t = Dot(Sub(q, p), this->S);
    const P2 m{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]) };
    const double base = this->D - this->TanA * Dot(this->S, m);
    zp = base - 0.5 * t * this->CosA / this->SinA;
    zq = base + 0.5 * t * this->CosA / this->SinA;
  }

  P3 Normal() const { return { this->SinA * this->S[0], this->SinA * this->S[1], this->CosA }; }

  P3 Mirror(const P3& x) const
  {
    const P3 n = this->Normal();
    const double h = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - this->CosA * this->D;
    return { x[0] - 2 * h * n[0], x[1] - 2 * h * n[1], x[2] - 2 * h * n[2] };
  }
};

struct Sampled
{
  std::vector<P2> Points;
  std::vector<P2> Tangents; // unit
  std::vector<double> U;
};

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

P2 EstimateDirection(const std::vector<SymmetricCurve>& curves, double& residual)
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

/// z over the image plane: a plane (C[0..2] = 0) or a quadric
/// z = C0 x² + C1 xy + C2 y² + C3 x + C4 y + C5.
struct SurfaceFit
{
  std::array<double, 6> C{};
  double Depth(double x, double y) const
  {
    return C[0] * x * x + C[1] * x * y + C[2] * y * y + C[3] * x + C[4] * y + C[5];
  }
  P3 Normal(double x, double y) const
  {
    const double zx = 2 * C[0] * x + C[1] * y + C[3], zy = C[1] * x + 2 * C[2] * y + C[4];
    const double n = std::sqrt(zx * zx + zy * zy + 1);
    return { -zx / n, -zy / n, 1 / n }; // towards the viewer
  }
};

/// A point of known depth and its weight in the surface fit.
struct Known
{
  double X = 0, Y = 0, Z = 0, W = 1;
};

enum class SurfaceModel
{
  Plane,       ///< z = a x + b y + c
  Quadric,     ///< beyond the paper: a curved panel
  Parallel,    ///< beyond the paper: parallel to the symmetry plane (one unknown)
  AcrossPlane, ///< a plane that is its own mirror image: it contains n (two unknowns)
};

/// Weighted least squares (Eigen) through `known` in centred and scaled coordinates, then —
/// beyond the paper, for hand-placed corners — Tukey's biweight on the residuals (scale: 1.4826 ×
/// their median), five reweightings: a few points off the others' surface (the ends of
/// an edge drawn from a corner clicked a pixel off) stop pulling it. Refuses too few points, or
/// points that do not fix the model: within a pixel (or 2 % of their extent) of one image line
/// (for AcrossPlane: of one line along s), or a rank-deficient system.
SurfaceFit FitSurface(
  const std::vector<Known>& known, SurfaceModel model, const Plane& plane, int id, bool robust)
{
  const P3 n = plane.Normal();
  SurfaceFit fit;
  if (model == SurfaceModel::Parallel)
  {
    if (known.empty())
    {
      throw SymmetryError("surface " + std::to_string(id) +
        " (parallel to the symmetry plane) has no point of known depth: it needs a symmetric "
        "curve whose partner is visible, a curve on the symmetry plane, or a curve or corner it "
        "shares with a surface whose depth is known");
    }
  }
  double cx = 0, cy = 0, scale = 1, total = 0;
  for (const Known& p : known)
  {
    cx += p.X;
    cy += p.Y;
  }
  cx /= double(std::max<std::size_t>(1, known.size()));
  cy /= double(std::max<std::size_t>(1, known.size()));
  for (const Known& p : known)
  {
    scale = std::max(scale, std::max(std::fabs(p.X - cx), std::fabs(p.Y - cy)));
    total += p.W;
  }
  // the design: z − offset(x, y) = Σ c_k φ_k(x', y'), x' = (x − cx) / scale
  const P2 across{ -plane.S[1], plane.S[0] };
  const double cot = plane.CosA / plane.SinA;
  const int unknowns = model == SurfaceModel::Quadric ? 6
    : model == SurfaceModel::Plane                    ? 3
    : model == SurfaceModel::AcrossPlane              ? 2
                                                      : 1;
  const auto row = [&](const Known& p, double* phi, double& target)
  {
    const double x = (p.X - cx) / scale, y = (p.Y - cy) / scale;
    switch (model)
    {
      case SurfaceModel::Quadric:
        phi[0] = x * x, phi[1] = x * y, phi[2] = y * y, phi[3] = x, phi[4] = y, phi[5] = 1;
        target = p.Z;
        break;
      case SurfaceModel::Plane:
        phi[0] = x, phi[1] = y, phi[2] = 1;
        target = p.Z;
        break;
      case SurfaceModel::AcrossPlane:
        // z = cot α (s·p) + λ (s⊥·p) + c: the normal (−∂z/∂x, −∂z/∂y, 1) is ⟂ n
        phi[0] = across[0] * x + across[1] * y, phi[1] = 1;
        target = p.Z - cot * (plane.S[0] * p.X + plane.S[1] * p.Y);
        break;
      case SurfaceModel::Parallel:
        // n·X = d: z = (d − n_x x − n_y y) / n_z
        phi[0] = 1 / n[2];
        target = p.Z + (n[0] * p.X + n[1] * p.Y) / n[2];
        break;
    }
  };
  bool ok = int(known.size()) >= unknowns && total > 0;
  if (ok && (model == SurfaceModel::Plane || model == SurfaceModel::Quadric))
  {
    // points on (or within a pixel of) one image line leave the tilt about that line to noise:
    // a fitted curve's wiggles would pass the rank test and give a silently wrong surface
    double sxx = 0, sxy = 0, syy = 0;
    for (const Known& p : known)
    {
      sxx += (p.X - cx) * (p.X - cx) / double(known.size());
      sxy += (p.X - cx) * (p.Y - cy) / double(known.size());
      syy += (p.Y - cy) * (p.Y - cy) / double(known.size());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(
      (Eigen::Matrix2d() << sxx, sxy, sxy, syy).finished());
    const Eigen::Vector2d minorAxis = eigen.eigenvectors().col(0);
    const double major = std::sqrt(std::max(0.0, eigen.eigenvalues()[1]));
    double off = 0;
    for (const Known& p : known)
    {
      off = std::max(off, std::fabs(minorAxis[0] * (p.X - cx) + minorAxis[1] * (p.Y - cy)));
    }
    ok = off >= std::max(1.0, 0.02 * major);
  }
  if (ok && model == SurfaceModel::AcrossPlane)
  {
    double lo = 1e300, hi = -1e300;
    for (const Known& p : known)
    {
      const double u = across[0] * p.X + across[1] * p.Y;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    ok = hi - lo >= 1.0;
  }
  std::vector<double> weights(known.size());
  for (std::size_t k = 0; k < known.size(); ++k)
  {
    weights[k] = known[k].W;
  }
  Eigen::VectorXd c;
  const auto solve = [&]() -> bool
  {
    Eigen::MatrixXd A(long(known.size()), unknowns);
    Eigen::VectorXd z(long(known.size()));
    double phi[6], target = 0;
    for (std::size_t k = 0; k < known.size(); ++k)
    {
      row(known[k], phi, target);
      const double w = std::sqrt(weights[k]);
      for (int u = 0; u < unknowns; ++u)
      {
        A(long(k), u) = w * phi[u];
      }
      z[long(k)] = w * target;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
    qr.setThreshold(1e-9);
    qr.compute(A);
    if (qr.rank() != unknowns)
    {
      return false;
    }
    c = qr.solve(z);
    return c.allFinite();
  };
  ok = ok && solve();
  if (!ok)
  {
    throw SymmetryError("surface " + std::to_string(id) + " has " + std::to_string(known.size()) +
      " points of known depth, not " +
      (model == SurfaceModel::Quadric          ? "six spread out"
          : model == SurfaceModel::AcrossPlane ? "two off one line along the symmetry direction"
                                               : "three off one line") +
      ": it needs symmetric curves whose partners are visible, a curve on the symmetry plane "
      "(its own partner), or curves and corners it shares with surfaces whose depth is known" +
      (model == SurfaceModel::Plane ? " (a side parallel to the symmetry plane: model parallel)"
                                    : ""));
  }
  for (int iteration = 0; robust && iteration < 5 && int(known.size()) > 2 * unknowns; ++iteration)
  {
    std::vector<double> r(known.size()), magnitude(known.size());
    double phi[6], target = 0;
    for (std::size_t k = 0; k < known.size(); ++k)
    {
      row(known[k], phi, target);
      double value = 0;
      for (int u = 0; u < unknowns; ++u)
      {
        value += phi[u] * c[u];
      }
      r[k] = target - value;
      magnitude[k] = std::fabs(r[k]);
    }
    // the median residual (nth_element: linear, the fits run for every surface and round)
    auto middle = magnitude.begin() + long(magnitude.size() / 2);
    std::nth_element(magnitude.begin(), middle, magnitude.end());
    const double median = *middle;
    const double sigma = 1.4826 * median;
    if (!(sigma > 1e-9 * scale))
    {
      break; // an exact fit: nothing to reject
    }
    const double cut = 4.685 * sigma;
    const std::vector<double> previous = weights;
    for (std::size_t k = 0; k < known.size(); ++k)
    {
      const double u = r[k] / cut;
      weights[k] = std::fabs(u) < 1 ? known[k].W * (1 - u * u) * (1 - u * u) : 0.0;
    }
    const Eigen::VectorXd kept = c;
    if (!solve())
    {
      weights = previous; // the inliers alone do not fix it: keep the last fit
      c = kept;
      break;
    }
  }
  // back to image coordinates
  switch (model)
  {
    case SurfaceModel::Quadric:
    {
      const double a = c[0] / (scale * scale), b = c[1] / (scale * scale);
      const double d = c[2] / (scale * scale), e = c[3] / scale, g = c[4] / scale;
      fit.C = { a, b, d, e - 2 * a * cx - b * cy, g - 2 * d * cy - b * cx,
        c[5] - e * cx - g * cy + a * cx * cx + b * cx * cy + d * cy * cy };
      break;
    }
    case SurfaceModel::Plane:
    {
      const double e = c[0] / scale, g = c[1] / scale;
      fit.C = { 0, 0, 0, e, g, c[2] - e * cx - g * cy };
      break;
    }
    case SurfaceModel::AcrossPlane:
    {
      const double l = c[0] / scale;
      fit.C = { 0, 0, 0, cot * plane.S[0] + l * across[0], cot * plane.S[1] + l * across[1],
        c[1] - l * (across[0] * cx + across[1] * cy) };
      break;
    }
    case SurfaceModel::Parallel:
      fit.C = { 0, 0, 0, -n[0] / n[2], -n[1] / n[2], c[0] / n[2] };
      break;
  }
  return fit;
}

// CGAL: constrained Delaunay triangulation with an "inside" flag per face
struct FaceInfo
{
  int Nesting = -1;
  bool Inside() const { return this->Nesting % 2 == 1; }
};
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase0 = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBase0>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

/// Marks the faces by how many constraints separate them from the infinite face: odd = inside.
void MarkNesting(CDT& cdt)
{
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
  {
    f->info().Nesting = -1;
  }
  std::list<CDT::Edge> border;
  const auto flood = [&](CDT::Face_handle start, int level)
  {
    if (start->info().Nesting != -1)
    {
      return;
    }
    std::list<CDT::Face_handle> queue{ start };
    while (!queue.empty())
    {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().Nesting != -1)
      {
        continue;
      }
      f->info().Nesting = level;
      for (int i = 0; i < 3; ++i)
      {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().Nesting == -1)
        {
          if (cdt.is_constrained(CDT::Edge(f, i)))
          {
            border.push_back(CDT::Edge(f, i));
          }
          else
          {
            queue.push_back(n);
          }
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty())
  {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().Nesting == -1)
    {
      flood(n, e.first->info().Nesting + 1);
    }
  }
}

/// A vertex of the model: a corner (A: corner index), a kept curve sample (A: curve, B: sample)
/// or an inner grid vertex of a quadric (A: surface, B: index); Mirrored: its mirror image.
struct VertexKey
{
  int Kind = 0, A = 0, B = 0, Mirrored = 0;
  bool operator<(const VertexKey& o) const
  {
    return std::tie(Kind, A, B, Mirrored) < std::tie(o.Kind, o.A, o.B, o.Mirrored);
  }
  bool operator==(const VertexKey& o) const
  {
    return Kind == o.Kind && A == o.A && B == o.B && Mirrored == o.Mirrored;
  }
};
constexpr int CornerKey = 0, SampleKey = 1, GridKey = 2;

/// The curves' vertex chains joined end to end into one polygon: a piece whose end is the
/// polygon's last vertex first, else the piece with the nearest end.
std::vector<std::pair<VertexKey, P2>> ChainPolygon(
  std::vector<std::vector<std::pair<VertexKey, P2>>> pieces)
{
  std::vector<std::pair<VertexKey, P2>> polygon;
  if (pieces.empty())
  {
    return polygon;
  }
  polygon = pieces[0];
  pieces.erase(pieces.begin());
  while (!pieces.empty() && !polygon.empty())
  {
    const auto& end = polygon.back();
    std::size_t best = 0;
    bool reverse = false;
    double bestDistance = 1e300;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
      if (pieces[k].empty())
      {
        continue;
      }
      const auto distance = [&](const std::pair<VertexKey, P2>& v)
      {
        return v.first == end.first
          ? -1.0
          : std::hypot(v.second[0] - end.second[0], v.second[1] - end.second[1]);
      };
      const double d0 = distance(pieces[k].front()), d1 = distance(pieces[k].back());
      if (std::min(d0, d1) < bestDistance)
      {
        bestDistance = std::min(d0, d1);
        best = k;
        reverse = d1 < d0;
      }
    }
    auto piece = pieces[best];
    if (reverse)
    {
      std::reverse(piece.begin(), piece.end());
    }
    polygon.insert(polygon.end(), piece.begin(), piece.end());
    pieces.erase(pieces.begin() + long(best));
  }
  // drop repeated vertices (shared corners) and the closing repeat
  std::vector<std::pair<VertexKey, P2>> clean;
  const auto same = [](const std::pair<VertexKey, P2>& a, const std::pair<VertexKey, P2>& b)
  {
    return a.first == b.first ||
      std::hypot(a.second[0] - b.second[0], a.second[1] - b.second[1]) <= 1e-6;
  };
  for (const auto& p : polygon)
  {
    if (clean.empty() || !same(p, clean.back()))
    {
      clean.push_back(p);
    }
  }
  while (clean.size() > 1 && same(clean.front(), clean.back()))
  {
    clean.pop_back();
  }
  return clean;
}

/// The samples of a curve kept as polygon vertices: those cv::approxPolyDP keeps at 0.05 px (a
/// planar surface needs only its corners, and the texture mapping is affine on each triangle
/// whatever their number), the ends of an open curve always. Chosen once per curve, so the
/// surfaces a curve bounds share its vertices (no T-junction, no seam).
std::vector<int> KeptSamples(const Sampled& s, bool closed)
{
  std::vector<int> kept;
  const int m = int(s.Points.size());
  if (m < 4)
  {
    for (int k = 0; k < m; ++k)
    {
      kept.push_back(k);
    }
    return kept;
  }
  // approxPolyDP takes floats: it picks the samples, the doubles are kept
  std::vector<cv::Point2f> in, out;
  for (const P2& p : s.Points)
  {
    in.emplace_back(float(p[0]), float(p[1]));
  }
  cv::approxPolyDP(in, out, 0.05, closed);
  int next = 0;
  for (const auto& p : out)
  {
    for (int k = next; k < m; ++k)
    {
      if (in[std::size_t(k)] == p)
      {
        kept.push_back(k);
        next = k + 1;
        break;
      }
    }
  }
  if (!closed)
  {
    if (kept.empty() || kept.front() != 0)
    {
      kept.insert(kept.begin(), 0);
    }
    if (kept.back() != m - 1)
    {
      kept.push_back(m - 1);
    }
  }
  if (kept.size() < (closed ? 3u : 2u))
  {
    kept.clear();
    for (int k = 0; k < m; ++k)
    {
      kept.push_back(k);
    }
  }
  return kept;
}
} // namespace

std::array<double, 3> MirrorPoint(const std::array<double, 3>& x, const std::array<double, 2>& s,
  double planeAngleDegrees, double depthOffset)
{
  return Plane(s, planeAngleDegrees, depthOffset).Mirror(x);
}

SymmetricReconstruction ReconstructSymmetricSurfaces(const std::vector<SymmetricCurve>& curves,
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
  const auto partnerOf = [&](int i) { return curves[std::size_t(i)].Partner; };
  const auto paired = [&](int i) { return partnerOf(i) >= 0 && partnerOf(i) != i; };
  const auto onPlane = [&](int i) { return partnerOf(i) == i; };
  SymmetricReconstruction result;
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
  std::vector<Sampled> samples;
  for (const auto& c : curves)
  {
    samples.push_back(Sample(c.Curve, parameters.Samples));
  }
  const auto point = [&](int c, std::size_t k) -> const P2&
  { return samples[std::size_t(c)].Points[k]; };

  // §4.2.2 correspondences: the lines along s do not depend on its sign
  std::vector<std::vector<double>> match(static_cast<std::size_t>(n));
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
  std::vector<std::set<int>> members(surfaces.size());
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    members[f].insert(surfaces[f].Curves.begin(), surfaces[f].Curves.end());
  }
  // a surface holding both curves of a pair holds a segment and its mirror image: a plane
  // through them contains n and is its own mirror image (a gable, a car's bonnet)
  std::vector<bool> across(surfaces.size(), false);
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    for (int c : surfaces[f].Curves)
    {
      across[f] = across[f] || (paired(c) && members[f].count(partnerOf(c)) > 0);
    }
  }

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
  const P2 s = result.Direction;
  const Plane plane(s, parameters.PlaneAngle, parameters.DepthOffset);
  const P3 N = plane.Normal();

  // §4.2.1 depths: of pairs, and of the curves on the plane
  std::vector<std::vector<double>> depth(static_cast<std::size_t>(n)),
    weight(static_cast<std::size_t>(n));
  std::vector<std::vector<int>> source(static_cast<std::size_t>(n));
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

  // corners: curve ends within CornerTolerance of each other are one corner of the model
  std::vector<std::array<int, 2>> cornerOf(static_cast<std::size_t>(n), { -1, -1 });
  std::vector<P2> cornerImage;
  {
    std::vector<std::pair<int, int>> ends; // (curve, 0 first / 1 last)
    for (int i = 0; i < n; ++i)
    {
      if (!curves[std::size_t(i)].Curve.IsClosed())
      {
        ends.push_back({ i, 0 });
        ends.push_back({ i, 1 });
      }
    }
    const auto at = [&](const std::pair<int, int>& e) -> const P2&
    {
      const auto& pts = samples[std::size_t(e.first)].Points;
      return e.second ? pts.back() : pts.front();
    };
    std::vector<int> root(ends.size());
    for (std::size_t k = 0; k < ends.size(); ++k)
    {
      root[k] = int(k);
    }
    const std::function<int(int)> find = [&](int k)
    { return root[std::size_t(k)] == k ? k : root[std::size_t(k)] = find(root[std::size_t(k)]); };
    for (std::size_t a = 0; a < ends.size(); ++a)
    {
      for (std::size_t b = a + 1; b < ends.size(); ++b)
      {
        const P2 d = Sub(at(ends[a]), at(ends[b]));
        if (std::hypot(d[0], d[1]) <= parameters.CornerTolerance)
        {
          root[std::size_t(find(int(a)))] = find(int(b));
        }
      }
    }
    std::map<int, int> cornerOfRoot;
    std::vector<int> count;
    for (std::size_t k = 0; k < ends.size(); ++k)
    {
      const int r = find(int(k));
      if (!cornerOfRoot.count(r))
      {
        cornerOfRoot[r] = int(cornerImage.size());
        cornerImage.push_back({ 0, 0 });
        count.push_back(0);
      }
      const int c = cornerOfRoot[r];
      cornerImage[std::size_t(c)][0] += at(ends[k])[0];
      cornerImage[std::size_t(c)][1] += at(ends[k])[1];
      ++count[std::size_t(c)];
      cornerOf[std::size_t(ends[k].first)][std::size_t(ends[k].second)] = c;
    }
    for (std::size_t c = 0; c < cornerImage.size(); ++c)
    {
      cornerImage[c] = { cornerImage[c][0] / count[c], cornerImage[c][1] / count[c] };
    }
  }
  const int corners = int(cornerImage.size());
  // a corner's mirror image: the partner's end on the line along s through it (within twice the
  // tolerance: both placed by hand; the 3-D test below catches the rest), the corner itself on
  // the plane, −1 when hidden
  std::vector<int> mirrorCorner(static_cast<std::size_t>(corners), -1);
  for (int i = 0; i < n; ++i)
  {
    const int j = partnerOf(i);
    if (j < 0 || curves[std::size_t(i)].Curve.IsClosed() || curves[std::size_t(j)].Curve.IsClosed())
    {
      continue;
    }
    int best[2] = { -1, -1 };
    double offset[2] = { 1e300, 1e300 };
    for (int e = 0; e < 2; ++e)
    {
      const int c = cornerOf[std::size_t(i)][std::size_t(e)];
      for (int f = 0; j != i && f < 2; ++f)
      {
        const int d = cornerOf[std::size_t(j)][std::size_t(f)];
        const P2 v = Sub(cornerImage[std::size_t(d)], cornerImage[std::size_t(c)]);
        // d == c: the pair meets there, on the plane (a gable's apex)
        const double off = d == c ? 0.0 : std::fabs(v[0] * s[1] - v[1] * s[0]);
        if (off < offset[e])
        {
          offset[e] = off;
          best[e] = d;
        }
      }
    }
    for (int e = 0; e < 2; ++e)
    {
      const int c = cornerOf[std::size_t(i)][std::size_t(e)];
      if (j == i)
      {
        mirrorCorner[std::size_t(c)] = c;
        continue;
      }
      if (offset[e] <= 2 * parameters.CornerTolerance + 1e-9 && mirrorCorner[std::size_t(c)] < 0 &&
        mirrorCorner[std::size_t(best[e])] < 0)
      {
        mirrorCorner[std::size_t(c)] = best[e];
        mirrorCorner[std::size_t(best[e])] = c;
      }
    }
  }
  std::vector<std::vector<int>> cornerCurves(
    static_cast<std::size_t>(corners)); // curves ending there
  for (int i = 0; i < n; ++i)
  {
    for (int e = 0; e < 2; ++e)
    {
      if (cornerOf[std::size_t(i)][std::size_t(e)] >= 0)
      {
        cornerCurves[std::size_t(cornerOf[std::size_t(i)][std::size_t(e)])].push_back(i);
      }
    }
  }
  std::vector<std::set<int>> surfaceCorners(surfaces.size());
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    for (int c : surfaces[f].Curves)
    {
      for (int e = 0; e < 2; ++e)
      {
        if (cornerOf[std::size_t(c)][std::size_t(e)] >= 0)
        {
          surfaceCorners[f].insert(cornerOf[std::size_t(c)][std::size_t(e)]);
        }
      }
    }
  }

  // §4.2.3 surfaces, beyond the paper's one surface at a time: depth propagates from surface to
  // surface through the curves and corners they share (a roof takes the eave's depths from the
  // wall under it), in rounds; every surface fitted in a round uses what the previous rounds
  // knew, so the order of the surfaces does not matter
  const auto modelOf = [&](std::size_t f)
  {
    return surfaces[f].Parallel ? SurfaceModel::Parallel
      : surfaces[f].Quadric     ? SurfaceModel::Quadric
      : across[f]               ? SurfaceModel::AcrossPlane
                                : SurfaceModel::Plane;
  };
  std::vector<SurfaceFit> fits(surfaces.size());
  std::vector<bool> fitted(surfaces.size(), false);
  // the depth the fitted surfaces other than `f` give a point of curve c (NaN: none)
  const auto neighbourDepth = [&](int c, std::size_t f, const P2& p,
                                const std::vector<SurfaceFit>& from, const std::vector<bool>& done)
  {
    double sum = 0;
    int count = 0;
    for (std::size_t g = 0; g < surfaces.size(); ++g)
    {
      if (g != f && done[g] && members[g].count(c))
      {
        sum += from[g].Depth(p[0], p[1]);
        ++count;
      }
    }
    return count ? sum / count : std::nan("");
  };
  const auto cornerDepth = [&](int corner, std::size_t f, const std::vector<SurfaceFit>& from,
                             const std::vector<bool>& done)
  {
    double sum = 0;
    int count = 0;
    const P2& x = cornerImage[std::size_t(corner)];
    for (std::size_t g = 0; g < surfaces.size(); ++g)
    {
      if (g != f && done[g] && surfaceCorners[g].count(corner))
      {
        sum += from[g].Depth(x[0], x[1]);
        ++count;
      }
    }
    for (int c : cornerCurves[std::size_t(corner)])
    {
      // a paired end of a curve that does not bound f
      const std::size_t k =
        cornerOf[std::size_t(c)][0] == corner ? 0 : depth[std::size_t(c)].size() - 1;
      if ((f >= surfaces.size() || !members[f].count(c)) &&
        source[std::size_t(c)][k] == SymmetricPoint::Paired)
      {
        sum += depth[std::size_t(c)][k];
        ++count;
      }
    }
    return count ? sum / count : std::nan("");
  };
  const auto collect = [&](std::size_t f, const std::vector<SurfaceFit>& from,
                         const std::vector<bool>& done, bool withOccluded)
  {
    std::vector<Known> known;
    for (int c : surfaces[f].Curves)
    {
      for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
      {
        const P2& p = point(c, k);
        if (source[std::size_t(c)][k] == SymmetricPoint::Paired)
        {
          // a quadric needs its curvature evidence where the edges run along s (a barrel's
          // crown): it takes every paired point at full weight
          known.push_back({ p[0], p[1], depth[std::size_t(c)][k],
            surfaces[f].Quadric ? 1.0 : weight[std::size_t(c)][k] });
        }
        else
        {
          const double z = neighbourDepth(c, f, p, from, done);
          if (!std::isnan(z))
          {
            known.push_back({ p[0], p[1], z, 1.0 });
          }
        }
      }
      const int j = partnerOf(c);
      if (!withOccluded || !paired(c))
      {
        continue;
      }
      // the mirrors of the partner's points that have no visible partner (§4.2.3)
      for (std::size_t k = 0; k < samples[std::size_t(j)].Points.size(); ++k)
      {
        if (source[std::size_t(j)][k] != SymmetricPoint::Paired)
        {
          const P2& q = point(j, k);
          const double z = neighbourDepth(j, surfaces.size(), q, from, done);
          if (!std::isnan(z))
          {
            const P3 x = plane.Mirror({ q[0], q[1], z });
            known.push_back({ x[0], x[1], x[2], 1.0 });
          }
        }
      }
    }
    for (int corner : surfaceCorners[f])
    {
      const double z = cornerDepth(corner, f, from, done);
      if (!std::isnan(z))
      {
        const P2& x = cornerImage[std::size_t(corner)];
        known.push_back({ x[0], x[1], z, 1.0 });
      }
    }
    return known;
  };
  for (bool progress = true; progress;)
  {
    progress = false;
    const std::vector<SurfaceFit> before = fits;
    const std::vector<bool> doneBefore = fitted;
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      if (doneBefore[f])
      {
        continue;
      }
      try
      {
        fits[f] = FitSurface(collect(f, before, doneBefore, false), modelOf(f), plane,
          surfaces[f].Id, parameters.RobustFit);
        fitted[f] = true;
        progress = true;
      }
      catch (const SymmetryError&)
      {
        // not yet: perhaps after its neighbours
      }
    }
  }
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    if (!fitted[f])
    {
      // the error of the first surface that could not be fitted, in its own words
      FitSurface(
        collect(f, fits, fitted, false), modelOf(f), plane, surfaces[f].Id, parameters.RobustFit);
    }
  }
  {
    // refitted with the occluded points the mirrors add to their curves (§4.2.3)
    const std::vector<SurfaceFit> before = fits;
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      fits[f] = FitSurface(
        collect(f, before, fitted, true), modelOf(f), plane, surfaces[f].Id, parameters.RobustFit);
    }
  }
  // every point without a visible partner: on its surfaces (the mean where a curve bounds several)
  for (int c = 0; c < n; ++c)
  {
    for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
    {
      if (source[std::size_t(c)][k] != SymmetricPoint::Paired)
      {
        const double z = neighbourDepth(c, surfaces.size(), point(c, k), fits, fitted);
        if (!std::isnan(z))
        {
          depth[std::size_t(c)][k] = z;
          source[std::size_t(c)][k] = SymmetricPoint::Surface;
        }
      }
    }
  }
  // Seams: one 3-D position per corner, shared by every surface it bounds. Beyond the paper, for
  // corners placed by hand: the point nearest (least squares) to the planes of the surfaces
  // meeting there (weight 100 per pixel²) and to its image position (weight 1) — and, for a
  // corner whose mirror image is seen, to the mirror images of that corner's planes and image
  // position; on the symmetry plane when it is its own mirror image. Where three surfaces meet
  // it is their intersection, which averages the error of every edge they were fitted to
  // instead of keeping the error of one click. Its mirror is its exact mirror image.
  std::vector<P3> cornerPosition(static_cast<std::size_t>(corners));
  std::vector<bool> cornerKnown(static_cast<std::size_t>(corners), false);
  {
    const Eigen::Vector3d nn(N[0], N[1], N[2]);
    const Eigen::Matrix3d H = Eigen::Matrix3d::Identity() - 2 * nn * nn.transpose();
    const double e = plane.CosA * plane.D;
    const double W = 100;
    const auto accumulate = [&](int c, bool mirrored, Eigen::Matrix3d& AtA, Eigen::Vector3d& Atb)
    {
      // a row g·Y = h on Y = X, or on Y = M(X) = H X + 2 e n: (H g)·X = h − 2 e (g·n)
      const auto add = [&](Eigen::Vector3d g, double h, double w)
      {
        if (mirrored)
        {
          h -= 2 * e * g.dot(nn);
          g = H * g;
        }
        AtA += w * g * g.transpose();
        Atb += w * h * g;
      };
      const P2& x = cornerImage[std::size_t(c)];
      add(Eigen::Vector3d(1, 0, 0), x[0], 1);
      add(Eigen::Vector3d(0, 1, 0), x[1], 1);
      int planes = 0;
      for (std::size_t f = 0; f < surfaces.size(); ++f)
      {
        if (fitted[f] && surfaceCorners[f].count(c))
        {
          const P3 g = fits[f].Normal(x[0], x[1]);
          const double z = fits[f].Depth(x[0], x[1]);
          add(Eigen::Vector3d(g[0], g[1], g[2]), g[0] * x[0] + g[1] * x[1] + g[2] * z, W);
          ++planes;
        }
      }
      return planes;
    };
    std::vector<bool> done(static_cast<std::size_t>(corners), false);
    for (int c = 0; c < corners; ++c)
    {
      if (done[std::size_t(c)])
      {
        continue;
      }
      const int m = mirrorCorner[std::size_t(c)];
      Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
      Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
      int planes = accumulate(c, false, AtA, Atb);
      if (m >= 0 && m != c)
      {
        planes += accumulate(m, true, AtA, Atb);
      }
      else if (m == c)
      {
        AtA += W * nn * nn.transpose();
        Atb += W * e * nn;
      }
      P3 x{ cornerImage[std::size_t(c)][0], cornerImage[std::size_t(c)][1], std::nan("") };
      if (planes > 0)
      {
        const Eigen::Vector3d X = AtA.ldlt().solve(Atb);
        if (X.allFinite())
        {
          x = { X[0], X[1], X[2] };
        }
      }
      if (std::isnan(x[2]))
      {
        // on no surface: the mean depth of its curves' ends
        double sum = 0;
        int count = 0;
        for (int i : cornerCurves[std::size_t(c)])
        {
          const std::size_t k =
            cornerOf[std::size_t(i)][0] == c ? 0 : depth[std::size_t(i)].size() - 1;
          if (source[std::size_t(i)][k] >= 0)
          {
            sum += depth[std::size_t(i)][k];
            ++count;
          }
        }
        x[2] = count ? sum / count : std::nan("");
      }
      if (m == c && !std::isnan(x[2]))
      {
        const double h = N[0] * x[0] + N[1] * x[1] + N[2] * x[2] - e;
        x = { x[0] - h * N[0], x[1] - h * N[1], x[2] - h * N[2] };
      }
      cornerPosition[std::size_t(c)] = x;
      cornerKnown[std::size_t(c)] = !std::isnan(x[2]);
      done[std::size_t(c)] = true;
      if (m >= 0 && m != c)
      {
        cornerPosition[std::size_t(m)] = plane.Mirror(x);
        cornerKnown[std::size_t(m)] = cornerKnown[std::size_t(c)];
        done[std::size_t(m)] = true;
      }
    }
    // two seen corners whose image joins missed the line along s but that are mirror images in
    // 3-D (within three times the tolerance) are one mirror pair, met halfway
    for (int c = 0; c < corners; ++c)
    {
      if (mirrorCorner[std::size_t(c)] >= 0 || !cornerKnown[std::size_t(c)])
      {
        continue;
      }
      const P3 image = plane.Mirror(cornerPosition[std::size_t(c)]);
      int best = -1;
      double bestDistance = 3 * parameters.CornerTolerance;
      for (int d = 0; d < corners; ++d)
      {
        if (d != c && mirrorCorner[std::size_t(d)] < 0 && cornerKnown[std::size_t(d)])
        {
          const P3& x = cornerPosition[std::size_t(d)];
          const double distance = std::sqrt((x[0] - image[0]) * (x[0] - image[0]) +
            (x[1] - image[1]) * (x[1] - image[1]) + (x[2] - image[2]) * (x[2] - image[2]));
          if (distance < bestDistance)
          {
            bestDistance = distance;
            best = d;
          }
        }
      }
      if (best >= 0)
      {
        const P3 a = cornerPosition[std::size_t(best)];
        cornerPosition[std::size_t(best)] = { 0.5 * (a[0] + image[0]), 0.5 * (a[1] + image[1]),
          0.5 * (a[2] + image[2]) };
        cornerPosition[std::size_t(c)] = plane.Mirror(cornerPosition[std::size_t(best)]);
        mirrorCorner[std::size_t(c)] = best;
        mirrorCorner[std::size_t(best)] = c;
      }
    }
  }
  // the edges, with the occluded mirrors of the partner's unpaired points
  for (int i = 0; i < n; ++i)
  {
    SymmetricEdge edge;
    edge.Curve = i;
    for (std::size_t k = 0; k < samples[std::size_t(i)].Points.size(); ++k)
    {
      if (source[std::size_t(i)][k] >= 0)
      {
        const P2& p = point(i, k);
        edge.Points.push_back(
          { { p[0], p[1], depth[std::size_t(i)][k] }, p, source[std::size_t(i)][k] });
      }
    }
    if (edge.Points.empty())
    {
      throw SymmetryError("curve " + std::to_string(i) +
        " has no depth: no point has a visible partner and it bounds no surface");
    }
    const int j = partnerOf(i);
    if (paired(i))
    {
      for (std::size_t k = 0; k < samples[std::size_t(j)].Points.size(); ++k)
      {
        if (source[std::size_t(j)][k] == SymmetricPoint::Surface)
        {
          const P2& p = point(j, k);
          edge.Points.push_back({ plane.Mirror({ p[0], p[1], depth[std::size_t(j)][k] }), p,
            SymmetricPoint::Occluded });
        }
      }
    }
    result.Edges.push_back(std::move(edge));
  }

  // the model's vertices: one per corner, kept curve sample and grid vertex, and their mirrors
  std::map<VertexKey, int> modelIndex;
  std::map<VertexKey, P3> gridPosition;
  const auto mirrorKey = [&](const VertexKey& key)
  {
    VertexKey m = key;
    if (key.Kind == CornerKey && !key.Mirrored && mirrorCorner[std::size_t(key.A)] >= 0)
    {
      m.A = mirrorCorner[std::size_t(key.A)];
    }
    else if (!(key.Kind == SampleKey && onPlane(key.A)))
    {
      m.Mirrored = 1 - key.Mirrored;
    }
    return m;
  };
  const auto positionOf = [&](const VertexKey& key)
  {
    P3 x{};
    switch (key.Kind)
    {
      case CornerKey:
        x = cornerPosition[std::size_t(key.A)];
        break;
      case SampleKey:
      {
        const P2& p = point(key.A, std::size_t(key.B));
        x = { p[0], p[1], depth[std::size_t(key.A)][std::size_t(key.B)] };
        break;
      }
      default:
        x = gridPosition[VertexKey{ key.Kind, key.A, key.B, 0 }];
    }
    return key.Mirrored ? plane.Mirror(x) : x;
  };
  const auto imageOf = [&](const VertexKey& key)
  {
    if (key.Kind == CornerKey)
    {
      return cornerImage[std::size_t(key.A)];
    }
    if (key.Kind == SampleKey)
    {
      return point(key.A, std::size_t(key.B));
    }
    const P3& x = gridPosition[VertexKey{ key.Kind, key.A, key.B, 0 }];
    return P2{ x[0], x[1] };
  };
  const auto modelVertex = [&](const VertexKey& key)
  {
    auto it = modelIndex.find(key);
    if (it != modelIndex.end())
    {
      return it->second;
    }
    const int index = int(result.ModelPoints.size());
    result.ModelPoints.push_back(positionOf(key));
    modelIndex[key] = index;
    return index;
  };
  std::vector<std::vector<int>> kept(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    kept[std::size_t(i)] =
      KeptSamples(samples[std::size_t(i)], curves[std::size_t(i)].Curve.IsClosed());
  }
  std::vector<VertexKey> keyOfModel;
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    const auto enclosesNothing = [&]()
    {
      return SymmetryError(
        "surface " + std::to_string(surfaces[f].Id) + "'s curves do not enclose a region");
    };
    std::vector<std::vector<std::pair<VertexKey, P2>>> pieces;
    for (int c : surfaces[f].Curves)
    {
      std::vector<std::pair<VertexKey, P2>> piece;
      const auto& keep = kept[std::size_t(c)];
      for (std::size_t t = 0; t < keep.size(); ++t)
      {
        const int k = keep[t];
        const bool first = k == 0, last = k + 1 == int(samples[std::size_t(c)].Points.size());
        const int corner = first ? cornerOf[std::size_t(c)][0]
          : last                 ? cornerOf[std::size_t(c)][1]
                                 : -1;
        if (corner >= 0 && cornerKnown[std::size_t(corner)])
        {
          piece.push_back(
            { VertexKey{ CornerKey, corner, 0, 0 }, cornerImage[std::size_t(corner)] });
        }
        else if (source[std::size_t(c)][std::size_t(k)] >= 0)
        {
          piece.push_back({ VertexKey{ SampleKey, c, k, 0 }, point(c, std::size_t(k)) });
        }
      }
      pieces.push_back(piece);
    }
    const auto polygon = ChainPolygon(pieces);
    double area = 0; // shoelace: a polygon of (nearly) collinear corners encloses nothing
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const P2& a = polygon[k].second;
      const P2& b = polygon[(k + 1) % polygon.size()].second;
      area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }
    if (polygon.size() < 3 || !(std::fabs(area) >= 0.25))
    {
      throw enclosesNothing();
    }
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles;
    std::map<const void*, VertexKey> keyOfVertex;
    for (const auto& v : polygon)
    {
      handles.push_back(cdt.insert(CDT::Point(v.second[0], v.second[1])));
      keyOfVertex.insert({ &*handles.back(), v.first });
    }
    for (std::size_t k = 0; k < handles.size(); ++k)
    {
      const auto& h0 = handles[k];
      const auto& h1 = handles[(k + 1) % handles.size()];
      if (h0 != h1)
      {
        cdt.insert_constraint(h0, h1);
      }
    }
    if (cdt.dimension() < 2)
    {
      // all corners on one line (possible for a side parallel to the plane, which needs no
      // spread of known depths): no face to flood
      throw enclosesNothing();
    }
    MarkNesting(cdt);
    if (surfaces[f].Quadric)
    {
      // a curved surface needs inner vertices: a grid of about 16 × 16 over the polygon
      std::vector<cv::Point2f> outline;
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (const auto& v : polygon)
      {
        outline.emplace_back(float(v.second[0]), float(v.second[1]));
        for (int k = 0; k < 2; ++k)
        {
          lo[k] = std::min(lo[k], v.second[std::size_t(k)]);
          hi[k] = std::max(hi[k], v.second[std::size_t(k)]);
        }
      }
      const double step = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 16;
      int grid = 0;
      for (double y = lo[1] + step / 2; step > 0 && y < hi[1]; y += step)
      {
        for (double x = lo[0] + step / 2; x < hi[0]; x += step)
        {
          if (cv::pointPolygonTest(outline, cv::Point2f(float(x), float(y)), true) > 0.25 * step)
          {
            const auto h = cdt.insert(CDT::Point(x, y));
            if (keyOfVertex.insert({ &*h, VertexKey{ GridKey, int(f), grid, 0 } }).second)
            {
              gridPosition[VertexKey{ GridKey, int(f), grid, 0 }] = { x, y, fits[f].Depth(x, y) };
              ++grid;
            }
          }
        }
      }
      MarkNesting(cdt);
    }
    SymmetricSurfaceMesh mesh;
    mesh.Id = surfaces[f].Id;
    mesh.Model = fits[f].C;
    mesh.Quadric = surfaces[f].Quadric;
    mesh.Plane = { fits[f].C[3], fits[f].C[4], fits[f].C[5] };
    std::vector<VertexKey> keys;
    int index = 0;
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    {
      v->info() = index++;
      const double x = v->point().x(), y = v->point().y();
      auto it = keyOfVertex.find(&*v);
      VertexKey key{ GridKey, int(f), -1 - index, 0 }; // a vertex CGAL added: on the surface
      if (it != keyOfVertex.end())
      {
        key = it->second;
      }
      else
      {
        gridPosition[key] = { x, y, fits[f].Depth(x, y) };
      }
      keys.push_back(key);
      mesh.Vertices.push_back({ positionOf(key), imageOf(key), SymmetricPoint::Surface });
      mesh.Normals.push_back(fits[f].Normal(x, y));
      mesh.ModelVertices.push_back(modelVertex(key));
    }
    for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
    {
      if (face->info().Inside())
      {
        mesh.Triangles.push_back(
          { face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info() });
      }
    }
    if (mesh.Triangles.empty())
    {
      throw enclosesNothing();
    }
    // a (planar) surface across the symmetry plane (its normal ⟂ n) is its own mirror image
    const P3 sn = fits[f].Normal(polygon[0].second[0], polygon[0].second[1]);
    const bool selfSymmetric = across[f] ||
      (!surfaces[f].Quadric &&
        std::fabs(sn[0] * N[0] + sn[1] * N[1] + sn[2] * N[2]) < std::sin(1.0 * Degree));
    const bool mirror = surfaces[f].Mirror && !selfSymmetric;
    result.Surfaces.push_back(mesh);
    if (mirror)
    {
      SymmetricSurfaceMesh image = mesh;
      image.Mirrored = true;
      for (std::size_t k = 0; k < image.Vertices.size(); ++k)
      {
        const VertexKey key = mirrorKey(keys[k]);
        image.Vertices[k].Position = positionOf(key);
        image.Vertices[k].Source = SymmetricPoint::Occluded;
        image.ModelVertices[k] = modelVertex(key);
      }
      for (auto& m : image.Normals)
      {
        // a direction reflects through the plane's normal N
        const double d = m[0] * N[0] + m[1] * N[1] + m[2] * N[2];
        m = { m[0] - 2 * d * N[0], m[1] - 2 * d * N[1], m[2] - 2 * d * N[2] };
      }
      for (auto& t : image.Triangles)
      {
        std::swap(t[1], t[2]); // a reflection turns the winding over
      }
      result.Surfaces.push_back(std::move(image));
    }
  }
  keyOfModel.resize(modelIndex.size());
  for (const auto& entry : modelIndex)
  {
    keyOfModel[std::size_t(entry.second)] = entry.first;
  }
  if (parameters.Closed)
  {
    // beyond the paper (§4.2 builds what the photo shows and its mirror): the holes left are
    // the hidden faces that are their own mirror image (a house's back gable and floor, a car's
    // rear and floor). Each is a boundary loop that the mirror maps onto itself; it is closed
    // by the ladder of segments and their mirror images (the quadrilaterals a prism's faces
    // across the plane are made of), from one fixed point of the loop (a vertex on the plane or
    // an edge across it) to the other. A loop whose mirror is another loop is triangulated
    // (CGAL, in its least-squares plane) and its mirror gets the mirror image.
    const auto mu = [&](int id)
    {
      auto it = modelIndex.find(mirrorKey(keyOfModel[std::size_t(id)]));
      return it == modelIndex.end() ? -1 : it->second;
    };
    std::map<std::pair<int, int>, int> directed;
    const auto countEdges = [&]()
    {
      directed.clear();
      for (const auto& mesh : result.Surfaces)
      {
        for (const auto& t : mesh.Triangles)
        {
          for (int e = 0; e < 3; ++e)
          {
            const int a = mesh.ModelVertices[std::size_t(t[std::size_t(e)])];
            const int b = mesh.ModelVertices[std::size_t(t[std::size_t((e + 1) % 3)])];
            if (a != b)
            {
              ++directed[{ a, b }];
            }
          }
        }
      }
    };
    const auto cannotClose = [](const std::string& why)
    {
      return SymmetryError("the model cannot be closed: " + why +
        " (every surface must meet its neighbours along whole curves, through shared corners)");
    };
    countEdges();
    std::map<int, int> next;
    for (const auto& e : directed)
    {
      if (e.second > 1)
      {
        throw cannotClose("an edge is shared by more than two faces, or two surfaces overlap");
      }
      if (!directed.count({ e.first.second, e.first.first }))
      {
        if (next.count(e.first.second))
        {
          throw cannotClose("two holes touch at one vertex");
        }
        next[e.first.second] = e.first.first; // the hole runs against its rim's half-edges
      }
    }
    std::vector<std::vector<int>> loops;
    while (!next.empty())
    {
      std::vector<int> loop{ next.begin()->first };
      for (;;)
      {
        auto it = next.find(loop.back());
        if (it == next.end())
        {
          throw cannotClose("a hole's rim is not a closed loop");
        }
        const int v = it->second;
        next.erase(it);
        if (v == loop.front())
        {
          break;
        }
        loop.push_back(v);
      }
      loops.push_back(loop);
    }
    std::vector<bool> filled(loops.size(), false);
    std::map<int, std::size_t> loopOf;
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      for (int v : loops[l])
      {
        loopOf[v] = l;
      }
    }
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      if (filled[l])
      {
        continue;
      }
      const auto& L = loops[l];
      const int m = int(L.size());
      std::vector<std::array<int, 3>> triangles;
      int reflection = -1; // σ(i) = (k − i) mod m
      for (int k = 0; k < m && reflection < 0; ++k)
      {
        bool all = true;
        for (int i = 0; i < m && all; ++i)
        {
          all = mu(L[std::size_t(i)]) == L[std::size_t(((k - i) % m + m) % m)];
        }
        reflection = all ? k : -1;
      }
      const auto addQuad = [&](int a, int b, int c, int d)
      {
        for (const auto& t : { std::array<int, 3>{ a, b, c }, std::array<int, 3>{ a, c, d } })
        {
          if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
          {
            triangles.push_back(t);
          }
        }
      };
      if (reflection >= 0)
      {
        const auto sigma = [&](int i) { return ((reflection - i) % m + m) % m; };
        const auto at = [&](int i) { return L[std::size_t(((i % m) + m) % m)]; };
        int start = -1;
        for (int i = 0; i < m && start < 0; ++i)
        {
          if (sigma(i) == i || sigma(i) == (i - 1 + m) % m)
          {
            start = i; // a vertex on the plane, or the far end of an edge across it
          }
        }
        for (int i = start, steps = 0; start >= 0 && steps < m; ++i, ++steps)
        {
          if (sigma(i % m) == (i + 1) % m)
          {
            break; // reached the edge across the plane
          }
          addQuad(at(i), at(i + 1), at(sigma((i + 1) % m)), at(sigma(i % m)));
          if (sigma((i + 1) % m) == (i + 1) % m)
          {
            break; // reached the vertex on the plane
          }
        }
        filled[l] = true;
      }
      else
      {
        // a hole and its mirror image: triangulate it in its least-squares plane
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int v : L)
        {
          const P3& x = result.ModelPoints[std::size_t(v)];
          centre += Eigen::Vector3d(x[0], x[1], x[2]) / double(m);
        }
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (int v : L)
        {
          const P3& x = result.ModelPoints[std::size_t(v)];
          const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - centre;
          scatter += d * d.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
        const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
        CDT cdt;
        std::vector<CDT::Vertex_handle> handles;
        std::map<const void*, int> idOf;
        double area = 0;
        std::vector<P2> flat;
        for (int v : L)
        {
          const P3& x = result.ModelPoints[std::size_t(v)];
          const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - centre;
          flat.push_back({ d.dot(e1), d.dot(e2) });
          handles.push_back(cdt.insert(CDT::Point(flat.back()[0], flat.back()[1])));
          idOf.insert({ &*handles.back(), v });
        }
        for (int k = 0; k < m; ++k)
        {
          const P2& a = flat[std::size_t(k)];
          const P2& b = flat[std::size_t((k + 1) % m)];
          area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
          if (handles[std::size_t(k)] != handles[std::size_t((k + 1) % m)])
          {
            cdt.insert_constraint(handles[std::size_t(k)], handles[std::size_t((k + 1) % m)]);
          }
        }
        if (cdt.dimension() < 2 || int(idOf.size()) != m ||
          cdt.number_of_vertices() != std::size_t(m))
        {
          throw cannotClose("a hole's rim is degenerate");
        }
        MarkNesting(cdt);
        for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
        {
          if (face->info().Inside())
          {
            std::array<int, 3> t{ idOf[&*face->vertex(0)], idOf[&*face->vertex(1)],
              idOf[&*face->vertex(2)] };
            if (area < 0)
            {
              std::swap(t[1], t[2]); // the rim runs clockwise in that plane
            }
            triangles.push_back(t);
          }
        }
        filled[l] = true;
        const int image = mu(L[0]);
        auto it = image >= 0 ? loopOf.find(image) : loopOf.end();
        if (it != loopOf.end() && it->second != l && !filled[it->second] &&
          std::all_of(L.begin(), L.end(), [&](int v) { return mu(v) >= 0; }))
        {
          filled[it->second] = true;
          const std::size_t own = triangles.size();
          for (std::size_t t = 0; t < own; ++t)
          {
            triangles.push_back({ mu(triangles[t][0]), mu(triangles[t][2]), mu(triangles[t][1]) });
          }
        }
      }
      // one flat-shaded mesh per hole: hidden, textured from the photo where its vertices show
      SymmetricSurfaceMesh hole;
      hole.Id = -1;
      hole.Closing = true;
      for (const auto& t : triangles)
      {
        const P3& a = result.ModelPoints[std::size_t(t[0])];
        const P3& b = result.ModelPoints[std::size_t(t[1])];
        const P3& c = result.ModelPoints[std::size_t(t[2])];
        const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
        const Eigen::Vector3d v(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
        Eigen::Vector3d normal = u.cross(v);
        normal =
          normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d(0, 0, 1);
        const int first = int(hole.Vertices.size());
        for (int id : t)
        {
          hole.Vertices.push_back({ result.ModelPoints[std::size_t(id)],
            imageOf(keyOfModel[std::size_t(id)]), SymmetricPoint::Occluded });
          hole.Normals.push_back({ normal[0], normal[1], normal[2] });
          hole.ModelVertices.push_back(id);
        }
        hole.Triangles.push_back({ first, first + 1, first + 2 });
      }
      if (!hole.Triangles.empty())
      {
        result.Surfaces.push_back(std::move(hole));
      }
    }
    countEdges();
    for (const auto& e : directed)
    {
      if (e.second != 1 || !directed.count({ e.first.second, e.first.first }))
      {
        throw cannotClose("a hole could not be filled consistently");
      }
    }
    result.Closed = true;
  }
  return result;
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
