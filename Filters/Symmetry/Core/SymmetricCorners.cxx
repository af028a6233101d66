// SPDX-License-Identifier: BSD-3-Clause
// The corners of §4.2's model and its seams (beyond the paper, for curves placed by hand): curve
// ends within CornerTolerance are one corner, its mirror corner is found along s, and each corner
// gets one 3-D position shared by every surface it bounds.
#include "SymmetricSurfacesInternal.h"

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <map>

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
    // the two ends of a curve are the mirrors of the partner's two different ends: the
    // assignment (ends in order, or crossed) whose offsets across s sum the least. Each end
    // choosing the nearest alone let the free end of a partly hidden partner (the car's far
    // sill, running into the occlusion) take a corner whose mirror is the partner's other end
    // when the estimated s is a degree off: a hole's rim then was not its own mirror image.
    int best[2] = { -1, -1 };
    double offset[2] = { 1e300, 1e300 };
    if (j != i)
    {
      double off[2][2];
      for (int e = 0; e < 2; ++e)
      {
        const int c = cornerOf[std::size_t(i)][std::size_t(e)];
        for (int f = 0; f < 2; ++f)
        {
          const int d = cornerOf[std::size_t(j)][std::size_t(f)];
          const P2 v = Sub(cornerImage[std::size_t(d)], cornerImage[std::size_t(c)]);
          // d == c: the pair meets there, on the plane (a gable's apex)
          off[e][f] = d == c ? 0.0 : std::fabs(v[0] * s[1] - v[1] * s[0]);
        }
      }
      const int crossed = off[0][1] + off[1][0] < off[0][0] + off[1][1] ? 1 : 0;
      for (int e = 0; e < 2; ++e)
      {
        const int f = e ^ crossed;
        best[e] = cornerOf[std::size_t(j)][std::size_t(f)];
        offset[e] = off[e][f];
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
