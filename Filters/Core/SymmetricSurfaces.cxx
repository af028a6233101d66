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
#include <list>
#include <map>
#include <sstream>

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

/// Least squares (Eigen) through `known`, in centred and scaled coordinates for a well
/// conditioned system; refuses too few points, or points that do not fix the model: within half
/// a pixel (or 1 % of their extent) of one image line, or a rank-deficient system.
SurfaceFit FitSurface(const std::vector<P3>& known, bool quadric, int id)
{
  const int unknowns = quadric ? 6 : 3;
  double cx = 0, cy = 0, scale = 1;
  for (const P3& p : known)
  {
    cx += p[0] / double(known.size());
    cy += p[1] / double(known.size());
  }
  for (const P3& p : known)
  {
    scale = std::max(scale, std::max(std::fabs(p[0] - cx), std::fabs(p[1] - cy)));
  }
  Eigen::MatrixXd A(long(known.size()), unknowns);
  Eigen::VectorXd z(long(known.size()));
  for (std::size_t k = 0; k < known.size(); ++k)
  {
    const double x = (known[k][0] - cx) / scale, y = (known[k][1] - cy) / scale;
    if (quadric)
    {
      A.row(long(k)) << x * x, x * y, y * y, x, y, 1.0;
    }
    else
    {
      A.row(long(k)) << x, y, 1.0;
    }
    z[long(k)] = known[k][2];
  }
  bool ok = int(known.size()) >= unknowns;
  // points on (or within half a pixel of) one image line leave the plane's tilt about that line to
  // noise: a fitted curve's wiggles would pass the rank test and give a silently wrong surface
  double sxx = 0, sxy = 0, syy = 0;
  for (const P3& p : known)
  {
    sxx += (p[0] - cx) * (p[0] - cx) / double(known.size());
    sxy += (p[0] - cx) * (p[1] - cy) / double(known.size());
    syy += (p[1] - cy) * (p[1] - cy) / double(known.size());
  }
  const double mean = 0.5 * (sxx + syy);
  const double spread = std::sqrt(std::max(0.0, mean * mean - sxx * syy + sxy * sxy));
  const double minor = std::sqrt(std::max(0.0, mean - spread));
  const double major = std::sqrt(mean + spread);
  ok = ok && minor >= std::max(0.5, 0.01 * major);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  if (ok)
  {
    qr.setThreshold(1e-9);
    qr.compute(A);
    ok = qr.rank() == unknowns;
  }
  if (!ok)
  {
    throw SymmetryError("surface " + std::to_string(id) + " has " + std::to_string(known.size()) +
      " points of known depth, not " + (quadric ? "six spread out" : "three off one line") +
      ": it needs symmetric curves whose partners are visible");
  }
  const Eigen::VectorXd c = qr.solve(z);
  // back to image coordinates, x' = (x − cx) / scale
  SurfaceFit fit;
  if (quadric)
  {
    const double a = c[0] / (scale * scale), b = c[1] / (scale * scale);
    const double d = c[2] / (scale * scale), e = c[3] / scale, g = c[4] / scale;
    fit.C = { a, b, d, e - 2 * a * cx - b * cy, g - 2 * d * cy - b * cx,
      c[5] - e * cx - g * cy + a * cx * cx + b * cx * cy + d * cy * cy };
  }
  else
  {
    const double e = c[0] / scale, g = c[1] / scale;
    fit.C = { 0, 0, 0, e, g, c[2] - e * cx - g * cy };
  }
  return fit;
}

/// Beyond the paper: a plane parallel to the symmetry plane (normal `n`), through the mean offset
/// n·X of `known` — one point of known depth is enough (a car's side, a house's long wall: the
/// faces whose mirror images are the hidden ones, whose own edges rarely have visible partners).
SurfaceFit FitParallelSurface(const std::vector<P3>& known, const P3& n, int id)
{
  if (known.empty())
  {
    throw SymmetryError("surface " + std::to_string(id) +
      " (parallel to the symmetry plane) has no point of known depth: it needs a symmetric curve "
      "whose partner is visible");
  }
  double d = 0;
  for (const P3& p : known)
  {
    d += (n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) / double(known.size());
  }
  SurfaceFit fit; // n·X = d, solved for z (n[2] = cos α > 0)
  fit.C = { 0, 0, 0, -n[0] / n[2], -n[1] / n[2], d / n[2] };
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

/// The curves' polylines chained end to end into one polygon (nearest free end first).
std::vector<P2> ChainPolygon(std::vector<std::vector<P2>> pieces)
{
  std::vector<P2> polygon;
  if (pieces.empty())
  {
    return polygon;
  }
  polygon = pieces[0];
  pieces.erase(pieces.begin());
  while (!pieces.empty())
  {
    const P2 end = polygon.back();
    std::size_t best = 0;
    bool reverse = false;
    double bestDistance = 1e300;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
      const double d0 = std::hypot(pieces[k].front()[0] - end[0], pieces[k].front()[1] - end[1]);
      const double d1 = std::hypot(pieces[k].back()[0] - end[0], pieces[k].back()[1] - end[1]);
      if (std::min(d0, d1) < bestDistance)
      {
        bestDistance = std::min(d0, d1);
        best = k;
        reverse = d1 < d0;
      }
    }
    std::vector<P2> piece = pieces[best];
    if (reverse)
    {
      std::reverse(piece.begin(), piece.end());
    }
    polygon.insert(polygon.end(), piece.begin(), piece.end());
    pieces.erase(pieces.begin() + long(best));
  }
  // drop repeated points (shared junctions) and the closing repeat
  std::vector<P2> clean;
  for (const P2& p : polygon)
  {
    if (clean.empty() || std::hypot(p[0] - clean.back()[0], p[1] - clean.back()[1]) > 1e-6)
    {
      clean.push_back(p);
    }
  }
  while (clean.size() > 1 &&
    std::hypot(clean.front()[0] - clean.back()[0], clean.front()[1] - clean.back()[1]) <= 1e-6)
  {
    clean.pop_back();
  }
  return clean;
}
/// The polygon with the points that lie within 0.05 px of its simplified outline dropped
/// (cv::approxPolyDP): planar surfaces need only their corners, and the texture mapping is
/// affine on each triangle whatever their number.
std::vector<P2> Simplify(const std::vector<P2>& polygon)
{
  if (polygon.size() < 4)
  {
    return polygon;
  }
  // approxPolyDP takes floats: it picks the corners, the doubles are kept
  std::vector<cv::Point2f> in, out;
  for (const P2& p : polygon)
  {
    in.emplace_back(float(p[0]), float(p[1]));
  }
  cv::approxPolyDP(in, out, 0.05, true);
  std::vector<P2> simplified;
  std::size_t next = 0;
  for (const auto& p : out)
  {
    for (std::size_t k = 0; k < in.size(); ++k)
    {
      const std::size_t i = (next + k) % in.size();
      if (in[i] == p)
      {
        simplified.push_back(polygon[i]);
        next = i + 1;
        break;
      }
    }
  }
  return simplified.size() >= 3 ? simplified : polygon;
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
  const int n = int(curves.size());
  for (int i = 0; i < n; ++i)
  {
    const int j = curves[std::size_t(i)].Partner;
    if (curves[std::size_t(i)].Curve.GetDimension() != 2)
    {
      throw SymmetryError("curve " + std::to_string(i) + " is not a 2-D curve");
    }
    if (j >= n || j == i || (j >= 0 && curves[std::size_t(j)].Partner != i))
    {
      throw SymmetryError("curve " + std::to_string(i) + "'s partner " + std::to_string(j) +
        " is out of range, itself, or does not name it back");
    }
  }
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
  if (parameters.FlipDepth)
  {
    result.Direction = { -result.Direction[0], -result.Direction[1] };
  }
  const P2 s = result.Direction;
  const Plane plane(s, parameters.PlaneAngle, parameters.DepthOffset);

  // §4.2.2 correspondences and §4.2.1 depths
  std::vector<Sampled> samples;
  for (const auto& c : curves)
  {
    samples.push_back(Sample(c.Curve, parameters.Samples));
  }
  std::vector<std::vector<double>> depth(static_cast<std::size_t>(n));
  std::vector<std::vector<int>> source(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    depth[std::size_t(i)].assign(samples[std::size_t(i)].Points.size(), std::nan(""));
    source[std::size_t(i)].assign(samples[std::size_t(i)].Points.size(), -1);
  }
  for (int i = 0; i < n; ++i)
  {
    const int j = curves[std::size_t(i)].Partner;
    if (j < 0)
    {
      continue;
    }
    const NurbsCurve& a = curves[std::size_t(i)].Curve;
    if (!a.IsClosed())
    {
      const P2 e = EndDirection(a);
      if (std::fabs(Dot(e, s)) > std::cos(parameters.ParallelTolerance * Degree))
      {
        std::ostringstream m;
        m << "curve " << i << " runs along the symmetry direction (within "
          << parameters.ParallelTolerance
          << "°): the lines through its points along s do not cross its partner";
        throw SymmetryError(m.str());
      }
    }
    const std::vector<double> partner =
      Correspond(samples[std::size_t(i)], curves[std::size_t(j)].Curve, samples[std::size_t(j)], s);
    int matched = 0;
    for (std::size_t k = 0; k < partner.size(); ++k)
    {
      if (std::isnan(partner[k]))
      {
        continue;
      }
      const auto q = curves[std::size_t(j)].Curve.Point(partner[k]);
      double zp, zq;
      plane.Lift(samples[std::size_t(i)].Points[k], { q[0], q[1] }, zp, zq);
      depth[std::size_t(i)][k] = zp;
      source[std::size_t(i)][k] = SymmetricPoint::Paired;
      ++matched;
    }
    if (matched == 0 && i < j)
    {
      // the other direction may still match (one curve entirely beyond the other's ends)
      const std::vector<double> back = Correspond(
        samples[std::size_t(j)], curves[std::size_t(i)].Curve, samples[std::size_t(i)], s);
      if (std::all_of(back.begin(), back.end(), [](double v) { return std::isnan(v); }))
      {
        throw SymmetryError("curves " + std::to_string(i) + " and " + std::to_string(j) +
          " are labelled symmetric but no line along the symmetry direction meets both: no "
          "correspondence");
      }
    }
    result.Correspondences += matched;
  }

  // §4.2.3 surfaces: a plane (or quadric) through the known depths, the rest of their curves
  // onto it; then, with the occluded points the mirrors add to the partners' edges, refitted
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    for (int c : surfaces[f].Curves)
    {
      if (c < 0 || c >= n)
      {
        throw SymmetryError("surface " + std::to_string(surfaces[f].Id) + " names curve " +
          std::to_string(c) + ", which does not exist");
      }
    }
  }
  std::vector<SurfaceFit> fits(surfaces.size());
  const auto fitSurfaces = [&](bool withOccluded)
  {
    for (std::size_t f = 0; f < surfaces.size(); ++f)
    {
      std::vector<P3> known;
      for (int c : surfaces[f].Curves)
      {
        for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
        {
          if (source[std::size_t(c)][k] == SymmetricPoint::Paired)
          {
            known.push_back({ samples[std::size_t(c)].Points[k][0],
              samples[std::size_t(c)].Points[k][1], depth[std::size_t(c)][k] });
          }
        }
        const int j = curves[std::size_t(c)].Partner;
        for (std::size_t k = 0; withOccluded && j >= 0 && k < samples[std::size_t(j)].Points.size();
             ++k)
        {
          if (source[std::size_t(j)][k] == SymmetricPoint::Surface)
          {
            const P2& q = samples[std::size_t(j)].Points[k];
            known.push_back(plane.Mirror({ q[0], q[1], depth[std::size_t(j)][k] }));
          }
        }
      }
      fits[f] = surfaces[f].Parallel ? FitParallelSurface(known, plane.Normal(), surfaces[f].Id)
                                     : FitSurface(known, surfaces[f].Quadric, surfaces[f].Id);
      for (int c : surfaces[f].Curves)
      {
        for (std::size_t k = 0; k < samples[std::size_t(c)].Points.size(); ++k)
        {
          if (source[std::size_t(c)][k] != SymmetricPoint::Paired)
          {
            const P2& p = samples[std::size_t(c)].Points[k];
            depth[std::size_t(c)][k] = fits[f].Depth(p[0], p[1]);
            source[std::size_t(c)][k] = SymmetricPoint::Surface;
          }
        }
      }
    }
  };
  fitSurfaces(false);
  fitSurfaces(true);

  // the edges, with the occluded mirrors of the partner's unpaired points
  for (int i = 0; i < n; ++i)
  {
    SymmetricEdge edge;
    edge.Curve = i;
    for (std::size_t k = 0; k < samples[std::size_t(i)].Points.size(); ++k)
    {
      if (source[std::size_t(i)][k] >= 0)
      {
        const P2& p = samples[std::size_t(i)].Points[k];
        edge.Points.push_back(
          { { p[0], p[1], depth[std::size_t(i)][k] }, p, source[std::size_t(i)][k] });
      }
    }
    if (edge.Points.empty())
    {
      throw SymmetryError("curve " + std::to_string(i) +
        " has no depth: no point has a visible partner and it bounds no surface");
    }
    const int j = curves[std::size_t(i)].Partner;
    if (j >= 0)
    {
      for (std::size_t k = 0; k < samples[std::size_t(j)].Points.size(); ++k)
      {
        if (source[std::size_t(j)][k] == SymmetricPoint::Surface)
        {
          const P2& p = samples[std::size_t(j)].Points[k];
          edge.Points.push_back({ plane.Mirror({ p[0], p[1], depth[std::size_t(j)][k] }), p,
            SymmetricPoint::Occluded });
        }
      }
    }
    result.Edges.push_back(std::move(edge));
  }

  // the surfaces' meshes and their mirror images
  const P3 N = plane.Normal();
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    const auto enclosesNothing = [&]()
    {
      return SymmetryError(
        "surface " + std::to_string(surfaces[f].Id) + "'s curves do not enclose a region");
    };
    std::vector<std::vector<P2>> pieces;
    for (int c : surfaces[f].Curves)
    {
      pieces.push_back(samples[std::size_t(c)].Points);
    }
    const std::vector<P2> polygon = Simplify(ChainPolygon(pieces));
    double area = 0; // shoelace: a polygon of (nearly) collinear corners encloses nothing
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const P2& a = polygon[k];
      const P2& b = polygon[(k + 1) % polygon.size()];
      area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }
    if (polygon.size() < 3 || !(std::fabs(area) >= 0.25))
    {
      throw enclosesNothing();
    }
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles;
    for (const P2& p : polygon)
    {
      handles.push_back(cdt.insert(CDT::Point(p[0], p[1])));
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
      for (const P2& p : polygon)
      {
        outline.emplace_back(float(p[0]), float(p[1]));
        for (int k = 0; k < 2; ++k)
        {
          lo[k] = std::min(lo[k], p[std::size_t(k)]);
          hi[k] = std::max(hi[k], p[std::size_t(k)]);
        }
      }
      const double step = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 16;
      for (double y = lo[1] + step / 2; step > 0 && y < hi[1]; y += step)
      {
        for (double x = lo[0] + step / 2; x < hi[0]; x += step)
        {
          if (cv::pointPolygonTest(outline, cv::Point2f(float(x), float(y)), true) > 0.25 * step)
          {
            cdt.insert(CDT::Point(x, y));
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
    int index = 0;
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    {
      v->info() = index++;
      const double x = v->point().x(), y = v->point().y();
      mesh.Vertices.push_back({ { x, y, fits[f].Depth(x, y) }, { x, y }, SymmetricPoint::Surface });
      mesh.Normals.push_back(fits[f].Normal(x, y));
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
    const P3 sn = fits[f].Normal(polygon[0][0], polygon[0][1]);
    const bool selfSymmetric = !surfaces[f].Quadric &&
      std::fabs(sn[0] * N[0] + sn[1] * N[1] + sn[2] * N[2]) < std::sin(1.0 * Degree);
    const bool mirror = surfaces[f].Mirror && !selfSymmetric;
    result.Surfaces.push_back(mesh);
    if (mirror)
    {
      SymmetricSurfaceMesh image = mesh;
      image.Mirrored = true;
      for (auto& v : image.Vertices)
      {
        v.Position = plane.Mirror(v.Position);
        v.Source = SymmetricPoint::Occluded;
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
