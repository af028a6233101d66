// SPDX-License-Identifier: BSD-3-Clause
// The corners of §4.2's model and its seams (beyond the paper, for curves placed by hand): curve
// ends within CornerTolerance are one corner, its mirror corner is found along s, and each corner
// gets one 3-D position shared by every surface it bounds.
#include "SymmetricSurfacesInternal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

namespace monocle
{
namespace symmetry
{
void Reconstruction::FindCorners()
{
  // corners: curve ends within CornerTolerance of each other are one corner of the model
  cornerOf.assign(static_cast<std::size_t>(n), { -1, -1 });
  cornerImage.clear();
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
  corners = int(cornerImage.size());
}

void Reconstruction::MatchMirrorCorners()
{
  // a corner's mirror image: the partner's end on the line along s through it (within twice the
  // tolerance: both placed by hand; the 3-D test below catches the rest), the corner itself on
  // the plane, −1 when hidden
  mirrorCorner.assign(static_cast<std::size_t>(corners), -1);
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
}

void Reconstruction::IndexCorners()
{
  cornerCurves.assign(static_cast<std::size_t>(corners), {}); // curves ending there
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
  surfaceCorners.assign(surfaces.size(), {});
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
}

void Reconstruction::PlaceCorners()
{
  // Seams: one 3-D position per corner, shared by every surface it bounds. Beyond the paper, for
  // corners placed by hand: the point nearest (least squares) to the planes of the surfaces
  // meeting there (weight 100 per pixel²) and to its image position (weight 1) — and, for a
  // corner whose mirror image is seen, to the mirror images of that corner's planes and image
  // position; on the symmetry plane when it is its own mirror image. Where three surfaces meet
  // it is their intersection, which averages the error of every edge they were fitted to
  // instead of keeping the error of one click. Its mirror is its exact mirror image.
  cornerPosition.assign(static_cast<std::size_t>(corners), {});
  cornerKnown.assign(static_cast<std::size_t>(corners), false);
  std::vector<bool> done(static_cast<std::size_t>(corners), false);
  for (int c = 0; c < corners; ++c)
  {
    if (done[std::size_t(c)])
    {
      continue;
    }
    const int m = mirrorCorner[std::size_t(c)];
    const P3 x = SolveCorner(c);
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
  PairCornersIn3D();
}

/// The least-squares position of corner c (and, through it, of its mirror corner): see
/// PlaceCorners.
P3 Reconstruction::SolveCorner(int c) const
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
      const std::size_t k = cornerOf[std::size_t(i)][0] == c ? 0 : depth[std::size_t(i)].size() - 1;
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
  return x;
}

void Reconstruction::PairCornersIn3D()
{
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
} // namespace symmetry
} // namespace monocle

namespace monocle
{
namespace symmetry
{
namespace
{
/// A planar surface's unknowns in the joint fit: its depth is z = A (x − cx) + B (y − cy) + C,
/// with (A, B, C) = θ for a plane, (cot α s + θ0 s⊥, θ1) for one containing n, and
/// (−n_x / n_z, −n_y / n_z, θ0) for one parallel to the symmetry plane.
struct PlaneUnknowns
{
  SurfaceModel Model = SurfaceModel::Plane;
  double Cx = 0, Cy = 0;
  int First = 0, Count = 0; ///< its θ among all unknowns
  bool Free = false;
};
} // namespace

void Reconstruction::RefineCorners()
{
  // Beyond the paper, for corners placed by hand (issue 17 item 9): the maximum-likelihood model
  // of the drawn corners. The corners (one unknown point per mirror pair: X and its mirror M X)
  // and the planes of the planar surfaces are fitted jointly: every seen corner's drawn position
  // is one observation (its own, or its mirror's through M), every corner lies on the planes of
  // the surfaces it bounds (a stiff penalty, weight 10⁴ per pixel²; a quadric stays as fitted), a
  // corner that is its own mirror on the symmetry plane, and a corner whose mirror is hidden
  // behind a straight partner that runs into the occlusion projects its mirror onto that
  // partner's line. A symmetric pair's two drawn corners are so triangulated together (their
  // hand errors average) and every plane takes all of its corners' evidence, instead of the
  // depths its edges' samples gave (the mid-edge samples carry no evidence the corners lack when
  // the curves run straight between them). Gauss–Newton from PlaceCorners' solution (central
  // differences: the residuals are bilinear in the points and planes), at most eight iterations.
  // A plane whose corners do not fix it keeps its §4.2.3 fit. The symmetry direction stays as
  // estimated (refined here too, the house's worst draw was worse: measured, RESULTS.md §4.2).
  const double W = 1e4;
  // the unknown points: one per corner, or per mirror pair of corners
  std::vector<int> block(static_cast<std::size_t>(corners), -1);
  std::vector<bool> mirrored(static_cast<std::size_t>(corners), false);
  std::vector<int> representative;
  for (int c = 0; c < corners; ++c)
  {
    const int m = mirrorCorner[std::size_t(c)];
    if (!cornerKnown[std::size_t(c)] || block[std::size_t(c)] >= 0)
    {
      continue;
    }
    block[std::size_t(c)] = int(representative.size());
    if (m >= 0 && m != c && cornerKnown[std::size_t(m)])
    {
      block[std::size_t(m)] = int(representative.size());
      mirrored[std::size_t(m)] = true;
    }
    representative.push_back(c);
  }
  if (representative.empty())
  {
    return;
  }
  int unknowns = 3 * int(representative.size());
  std::vector<PlaneUnknowns> planes(surfaces.size());
  std::vector<double> start;
  for (int b : representative)
  {
    const P3& p = cornerPosition[std::size_t(b)];
    start.insert(start.end(), { p[0], p[1], p[2] });
  }
  const P2 across{ -s[1], s[0] };
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    PlaneUnknowns& u = planes[f];
    u.Model = modelOf(f);
    if (!fitted[f] || u.Model == SurfaceModel::Quadric)
    {
      continue;
    }
    std::vector<P2> at;
    for (int c : surfaceCorners[f])
    {
      if (block[std::size_t(c)] >= 0)
      {
        at.push_back(cornerImage[std::size_t(c)]);
      }
    }
    for (const P2& x : at)
    {
      u.Cx += x[0] / double(at.size());
      u.Cy += x[1] / double(at.size());
    }
    const double A = fits[f].C[3], B = fits[f].C[4];
    const double C = fits[f].C[5] + A * u.Cx + B * u.Cy;
    std::vector<double> theta = u.Model == SurfaceModel::Plane ? std::vector<double>{ A, B, C }
      : u.Model == SurfaceModel::AcrossPlane
      ? std::vector<double>{ A * across[0] + B * across[1], C }
      : std::vector<double>{ C };
    // free when its corners fix it: as many as its unknowns, a plane's off one image line
    bool fixes = at.size() >= theta.size();
    if (fixes && u.Model == SurfaceModel::Plane)
    {
      double off = 0;
      for (std::size_t a = 0; a < at.size(); ++a)
      {
        for (std::size_t b = a + 1; b < at.size(); ++b)
        {
          const P2 d = Sub(at[b], at[a]);
          const double l = std::hypot(d[0], d[1]);
          for (const P2& x : at)
          {
            off = l > 0
              ? std::max(off, std::fabs(d[0] * (x[1] - at[a][1]) - d[1] * (x[0] - at[a][0])) / l)
              : off;
          }
        }
      }
      fixes = off >= 1.0;
    }
    if (fixes)
    {
      u.Free = true;
      u.First = unknowns;
      u.Count = int(theta.size());
      unknowns += u.Count;
      start.insert(start.end(), theta.begin(), theta.end());
    }
  }
  const auto coefficients = [&](std::size_t f, const Eigen::VectorXd& x)
  {
    const PlaneUnknowns& u = planes[f];
    const double* t = x.data() + u.First;
    if (u.Model == SurfaceModel::Plane)
    {
      return std::array<double, 3>{ t[0], t[1], t[2] };
    }
    if (u.Model == SurfaceModel::AcrossPlane)
    {
      const double cot = plane.CosA / plane.SinA;
      return std::array<double, 3>{ cot * s[0] - t[0] * s[1], cot * s[1] + t[0] * s[0], t[1] };
    }
    return std::array<double, 3>{ -N[0] / N[2], -N[1] / N[2], t[0] };
  };
  // a corner whose mirror is hidden, on a straight curve whose straight partner runs into the
  // occlusion: the partner's visible part lies on the image of the edge from the hidden mirror
  // corner, so that corner's projection is on the partner's line (one more observation)
  struct Line
  {
    int Corner;
    P2 At, Along;
  };
  std::vector<Line> lines;
  const auto straight = [&](int i)
  {
    const auto& pts = samples[std::size_t(i)].Points;
    const P2 d = Sub(pts.back(), pts.front());
    const double l = std::hypot(d[0], d[1]);
    double off = 0;
    for (const P2& q : pts)
    {
      off =
        std::max(off, std::fabs(d[0] * (q[1] - pts.front()[1]) - d[1] * (q[0] - pts.front()[0])));
    }
    return l > 0 && off <= 0.05 * l; // within 0.05 px of its chord
  };
  for (int i = 0; i < n; ++i)
  {
    const int j = partnerOf(i);
    if (!paired(i) || curves[std::size_t(i)].Curve.IsClosed() ||
      curves[std::size_t(j)].Curve.IsClosed() || !straight(i) || !straight(j))
    {
      continue;
    }
    for (int end = 0; end < 2; ++end)
    {
      const int c = cornerOf[std::size_t(i)][std::size_t(end)];
      const int other = cornerOf[std::size_t(i)][std::size_t(1 - end)];
      if (block[std::size_t(c)] < 0 || mirrorCorner[std::size_t(c)] >= 0)
      {
        continue;
      }
      // the partner's end that corresponds to this one: the other end of the one at the mirror
      // of i's other corner
      const int mo = mirrorCorner[std::size_t(other)];
      int f = -1;
      for (int g = 0; g < 2; ++g)
      {
        if (mo >= 0 && cornerOf[std::size_t(j)][std::size_t(g)] == mo)
        {
          f = 1 - g;
        }
      }
      if (f < 0 || cornerCurves[std::size_t(cornerOf[std::size_t(j)][std::size_t(f)])].size() != 1)
      {
        continue; // not a free end running into the occlusion
      }
      const auto& pts = samples[std::size_t(j)].Points;
      const P2 d = Sub(pts.back(), pts.front());
      const double l = std::hypot(d[0], d[1]);
      lines.push_back({ c, f ? pts.back() : pts.front(), { d[0] / l, d[1] / l } });
    }
  }
  // the weighted residuals: drawn positions, planes, the symmetry plane
  const auto residuals = [&](const Eigen::VectorXd& x)
  {
    const double e = plane.CosA * plane.D;
    std::vector<double> r;
    for (int c = 0; c < corners; ++c)
    {
      if (block[std::size_t(c)] < 0)
      {
        continue;
      }
      const long b = 3 * long(block[std::size_t(c)]);
      P3 Y{ x[b], x[b + 1], x[b + 2] };
      if (mirrored[std::size_t(c)])
      {
        Y = plane.Mirror(Y);
      }
      const P2& q = cornerImage[std::size_t(c)];
      r.push_back(Y[0] - q[0]);
      r.push_back(Y[1] - q[1]);
      if (mirrorCorner[std::size_t(c)] == c)
      {
        r.push_back(std::sqrt(W) * (N[0] * Y[0] + N[1] * Y[1] + N[2] * Y[2] - e));
      }
      for (std::size_t f = 0; f < surfaces.size(); ++f)
      {
        if (!fitted[f] || !surfaceCorners[f].count(c))
        {
          continue;
        }
        if (planes[f].Free)
        {
          const auto abc = coefficients(f, x);
          r.push_back(std::sqrt(W / (1 + abc[0] * abc[0] + abc[1] * abc[1])) *
            (abc[0] * (Y[0] - planes[f].Cx) + abc[1] * (Y[1] - planes[f].Cy) + abc[2] - Y[2]));
        }
        else
        {
          // a quadric, or a plane its corners do not fix: as fitted
          r.push_back(
            std::sqrt(W) * fits[f].Normal(Y[0], Y[1])[2] * (fits[f].Depth(Y[0], Y[1]) - Y[2]));
        }
      }
    }
    for (const Line& line : lines)
    {
      const long b = 3 * long(block[std::size_t(line.Corner)]);
      P3 Y{ x[b], x[b + 1], x[b + 2] };
      Y = plane.Mirror(Y); // the hidden mirror corner
      r.push_back(line.Along[0] * (Y[1] - line.At[1]) - line.Along[1] * (Y[0] - line.At[0]));
    }
    return Eigen::Map<const Eigen::VectorXd>(r.data(), long(r.size())).eval();
  };
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(start.data(), long(start.size()));
  Eigen::VectorXd r = residuals(x);
  for (int iteration = 0; iteration < 8; ++iteration)
  {
    Eigen::MatrixXd J(r.size(), unknowns);
    for (int k = 0; k < unknowns; ++k)
    {
      const double h = 1e-4 * (1 + std::fabs(x[k]));
      Eigen::VectorXd a = x, b = x;
      a[k] += h;
      b[k] -= h;
      J.col(k) = (residuals(a) - residuals(b)) / (2 * h);
    }
    Eigen::MatrixXd JtJ = J.transpose() * J;
    // a faint pull to the start keeps what nothing else fixes where it was
    JtJ.diagonal().array() += 1e-9;
    const Eigen::VectorXd step = JtJ.ldlt().solve(J.transpose() * r);
    if (!step.allFinite())
    {
      return; // keep PlaceCorners' solution
    }
    x -= step;
    r = residuals(x);
    if (step.lpNorm<Eigen::Infinity>() < 1e-12 * (1 + x.lpNorm<Eigen::Infinity>()))
    {
      break;
    }
  }
  for (std::size_t b = 0; b < representative.size(); ++b)
  {
    const int c = representative[b];
    cornerPosition[std::size_t(c)] = { x[3 * long(b)], x[3 * long(b) + 1], x[3 * long(b) + 2] };
    const int m = mirrorCorner[std::size_t(c)];
    if (m >= 0 && m != c && block[std::size_t(m)] == int(b))
    {
      cornerPosition[std::size_t(m)] = plane.Mirror(cornerPosition[std::size_t(c)]);
    }
  }
  for (std::size_t f = 0; f < surfaces.size(); ++f)
  {
    if (planes[f].Free)
    {
      const auto abc = coefficients(f, x);
      fits[f].C = { 0, 0, 0, abc[0], abc[1],
        abc[2] - abc[0] * planes[f].Cx - abc[1] * planes[f].Cy };
    }
  }
}
} // namespace symmetry
} // namespace monocle
