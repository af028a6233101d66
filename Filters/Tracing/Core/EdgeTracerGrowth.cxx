// SPDX-License-Identifier: BSD-3-Clause
// §2.3 — following the crest: growth of a chain from a crest pixel, one step at a time to the
// neighbour ahead that keeps the course, stopped at junctions and corners; beyond the paper, the
// crossings (BridgeLength) and corners (FollowCorners) where a curve goes on. The contract is in
// EdgeTracer.h.
#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>

namespace monocle
{
namespace tracing
{
namespace
{
// The chain's own direction over its last few pixels (the Orientation map of a textured edge
// wobbles by tens of degrees from pixel to pixel; the chain's course does not).
bool ChainDirection(
  const std::vector<Pixel>& pixels, int startX, int startY, double* dx, double* dy)
{
  constexpr std::size_t Span = 6;
  if (pixels.empty())
  {
    return false;
  }
  const Pixel& last = pixels.back();
  const Pixel first =
    pixels.size() > Span ? pixels[pixels.size() - 1 - Span] : Pixel(startX, startY);
  const double ux = last.first - first.first, uy = last.second - first.second;
  const double length = std::hypot(ux, uy);
  if (length < 2.5)
  {
    return false;
  }
  *dx = ux / length;
  *dy = uy / length;
  return true;
}

// §2.3 beyond the paper: where growth would stop (a junction, a corner or a crest that fades),
// the crest pixel that continues the curve smoothly, within BridgeLength pixels ahead: nearest
// first, within BridgeAngle of the course both in position and in Orientation, at most
// 1 + r·tan(BridgeAngle)/2 pixels aside. None where curves really meet (an L, the stem of a T,
// the end of an edge).
bool FindContinuation(const EdgeTracer& tracer, const SaliencyView& view,
  const EdgeTracerParameters& p, int cx, int cy, double dx, double dy,
  const std::unordered_set<std::int64_t>& visited, int* qx, int* qy)
{
  const int reach = int(std::ceil(p.BridgeLength));
  const double cosine = std::cos(p.BridgeAngle * M_PI / 180.0);
  const double slope = 0.5 * std::tan(p.BridgeAngle * M_PI / 180.0);
  double best = 1e30;
  for (int oy = -reach; oy <= reach; ++oy)
  {
    for (int ox = -reach; ox <= reach; ++ox)
    {
      const double r = std::hypot(double(ox), double(oy));
      if (r < 1.5 || r > p.BridgeLength)
      {
        continue;
      }
      const double along = (ox * dx + oy * dy) / r;
      const double aside = std::fabs(ox * dy - oy * dx);
      if (along < cosine || aside > 1.0 + slope * r)
      {
        continue;
      }
      const int x = cx + ox, y = cy + oy;
      if (x < 0 || y < 0 || x >= view.Width || y >= view.Height || visited.count(Key(x, y)) ||
        !tracer.IsCrest(x, y))
      {
        continue;
      }
      const double theta = view.Orientation[std::size_t(y) * view.Width + x];
      if (std::fabs(std::cos(theta) * dx + std::sin(theta) * dy) < cosine)
      {
        continue;
      }
      const double score = r + 2.0 * aside;
      if (score < best)
      {
        best = score;
        *qx = x;
        *qy = y;
      }
    }
  }
  return best < 1e30;
}

// Beyond the paper, with FollowCorners: where no smooth continuation exists, the crest pixels
// on the ring of CornerRing pixels around the stop, outside the chain and more than 60° away from
// the way back, fall into angular clusters (runs of ring pixels); exactly one cluster is a corner
// or a bend of one boundary (the curve goes on), two or more are curves that really meet (a T's
// stem, a Y) and stop it. The cluster's most salient pixel is the continuation.
bool FindSingleBranch(const EdgeTracer& tracer, const SaliencyView& view, int cx, int cy, double dx,
  double dy, const std::unordered_set<std::int64_t>& visited, int* qx, int* qy)
{
  struct RingPixel
  {
    double Angle;
    int X, Y;
    bool Crest;
  };
  std::vector<RingPixel> ring;
  for (int oy = -CornerRing; oy <= CornerRing; ++oy)
  {
    for (int ox = -CornerRing; ox <= CornerRing; ++ox)
    {
      const double r = std::hypot(double(ox), double(oy));
      if (std::fabs(r - CornerRing) > 0.5)
      {
        continue;
      }
      const int x = cx + ox, y = cy + oy;
      const bool inside = x >= 0 && y >= 0 && x < view.Width && y < view.Height;
      // the way back (within 60° of −course) is never a branch
      const bool back = -(ox * dx + oy * dy) / r > 0.5;
      ring.push_back({ std::atan2(double(oy), double(ox)), x, y,
        inside && !back && !visited.count(Key(x, y)) && tracer.IsCrest(x, y) });
    }
  }
  std::sort(ring.begin(), ring.end(),
    [](const RingPixel& a, const RingPixel& b) { return a.Angle < b.Angle; });
  // clusters of consecutive crest pixels, circularly
  const std::size_t n = ring.size();
  std::size_t first = n;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!ring[k].Crest)
    {
      first = k;
      break;
    }
  }
  if (first == n)
  {
    return false; // crest all round: a blob, not a boundary
  }
  int clusters = 0;
  float best = -1;
  for (std::size_t i = 1; i <= n; ++i)
  {
    const RingPixel& q = ring[(first + i) % n];
    const RingPixel& before = ring[(first + i - 1) % n];
    if (q.Crest && !before.Crest)
    {
      ++clusters;
    }
    if (q.Crest && clusters == 1)
    {
      const float cs = view.CurveSaliency[std::size_t(q.Y) * view.Width + q.X];
      if (cs > best)
      {
        best = cs;
        *qx = q.X;
        *qy = q.Y;
      }
    }
  }
  return clusters == 1;
}

/// One growth in progress (GrowChain): the current pixel, the one before it and the course.
struct Grower
{
  Grower(const EdgeTracer& tracer_, const SaliencyView& view_, const EdgeTracerParameters& p_,
    int x_, int y_, double tx_, double ty_, std::unordered_set<std::int64_t>& visited_, int startX_,
    int startY_, std::size_t already_)
    : tracer(tracer_)
    , view(view_)
    , p(p_)
    , x(x_)
    , y(y_)
    , tx(tx_)
    , ty(ty_)
    , visited(visited_)
    , startX(startX_)
    , startY(startY_)
    , already(already_)
    , cx(x_)
    , cy(y_)
    , bx(x_)
    , by(y_)
  {
  }

  // The straight, 8-connected pixels from the current one to (qx, qy) (included when `last`):
  // false when one of them is on the chain already or they would make it longer than
  // MaximumLength.
  bool line(int qx, int qy, bool last, std::vector<Pixel>* out) const
  {
    const int steps = std::max(std::abs(qx - cx), std::abs(qy - cy));
    for (int k = 1; k <= (last ? steps : steps - 1); ++k)
    {
      const int px = cx + int(std::lround(double(k) * (qx - cx) / steps));
      const int py = cy + int(std::lround(double(k) * (qy - cy) / steps));
      if (visited.count(Key(px, py)))
      {
        return false;
      }
      out->emplace_back(px, py);
    }
    return already + g.Pixels.size() + out->size() <= std::size_t(p.MaximumLength);
  }

  // Crosses to a continuation found past a stop: the straight pixels up to it join the chain.
  bool bridge(Stop* stop)
  {
    double dx, dy;
    if (p.BridgeLength <= 0 || !ChainDirection(g.Pixels, x, y, &dx, &dy))
    {
      return false;
    }
    int qx = cx, qy = cy;
    if (!FindContinuation(tracer, view, p, cx, cy, dx, dy, visited, &qx, &qy))
    {
      if (!p.FollowCorners)
      {
        return false;
      }
      // Round the last corner back to the start: the outline closes.
      std::vector<Pixel> back;
      if (startX >= 0 && already + g.Pixels.size() >= 2 * MinimumLoop &&
        std::hypot(double(cx - startX), double(cy - startY)) <= CornerRing + 1.0 &&
        line(startX, startY, false, &back))
      {
        for (const Pixel& q : back)
        {
          g.Pixels.push_back(q);
          visited.insert(Key(q.first, q.second));
        }
        g.Closed = true;
        *stop = Stop();
        return false;
      }
      if (!FindSingleBranch(tracer, view, cx, cy, dx, dy, visited, &qx, &qy))
      {
        return false;
      }
      const double length = std::hypot(double(qx - cx), double(qy - cy));
      dx = (qx - cx) / length; // the new course: round the corner
      dy = (qy - cy) / length;
    }
    std::vector<Pixel> across;
    if (!line(qx, qy, true, &across))
    {
      return false; // the straight pixels would cross the chain, or make it too long
    }
    for (const Pixel& q : across)
    {
      g.Pixels.push_back(q);
      visited.insert(Key(q.first, q.second));
    }
    bx = g.Pixels.size() >= 2 ? g.Pixels[g.Pixels.size() - 2].first : cx;
    by = g.Pixels.size() >= 2 ? g.Pixels[g.Pixels.size() - 2].second : cy;
    cx = qx;
    cy = qy;
    tx = dx;
    ty = dy;
    *stop = Stop();
    return true;
  }

  // The neighbour ahead (within 70° of the oriented tangent u) that keeps the course best, or −1;
  // `closes` when the start pixel is a neighbour ahead and the chain is long enough to close.
  int BestStep(double ux, double uy, bool* closes) const
  {
    int bestK = -1;
    double bestScore = 1e30;
    for (int k = 0; k < 8; ++k)
    {
      const int qx = cx + NeighbourX[k], qy = cy + NeighbourY[k];
      const double len = (k % 2) ? M_SQRT2 : 1.0;
      const double along = (NeighbourX[k] * ux + NeighbourY[k] * uy) / len;
      if (along < AheadCosine)
      {
        continue;
      }
      if (qx < 0 || qy < 0 || qx >= view.Width || qy >= view.Height)
      {
        continue;
      }
      if (visited.count(Key(qx, qy)))
      {
        if (qx == startX && qy == startY && already + g.Pixels.size() + 1 >= MinimumLoop)
        {
          *closes = true;
        }
        continue;
      }
      if (!tracer.IsCrest(qx, qy))
      {
        continue;
      }
      const double thetaQ = view.Orientation[std::size_t(qy) * view.Width + qx];
      const double turn = 1.0 - std::fabs(std::cos(thetaQ) * ux + std::sin(thetaQ) * uy);
      const double score = (1.0 - along) + turn;
      if (score < bestScore)
      {
        bestScore = score;
        bestK = k;
      }
    }
    return bestK;
  }

  // Where curves meet, λ2 grows and CurveSaliency falls: the crest often fades just before the
  // junction. A junction pixel within two steps ahead still stops the edge there.
  void JunctionAhead(double ux, double uy)
  {
    for (int d = 1; d <= 2 && !g.End.AtJunction; ++d)
    {
      for (int k = 0; k < 8; ++k)
      {
        const double len = (k % 2) ? M_SQRT2 : 1.0;
        if ((NeighbourX[k] * ux + NeighbourY[k] * uy) / len < AheadCosine)
        {
          continue;
        }
        const int qx = cx + d * NeighbourX[k], qy = cy + d * NeighbourY[k];
        if (qx >= 0 && qy >= 0 && qx < view.Width && qy < view.Height && tracer.IsJunction(qx, qy))
        {
          g.End.AtJunction = true;
          g.End.X = qx;
          g.End.Y = qy;
          break;
        }
      }
    }
  }

  // Whether the step to neighbour bestK, (nx, ny), stops the edge: a junction at the next pixel,
  // or a corner: the tangent turns by more than MaximumTurn from one crest pixel to the next (the
  // crest of an L cuts diagonally past the corner's own pixel, where CurveSaliency is low, so the
  // junction map alone misses it). Both tests are about the pair of pixels, whichever way it is
  // walked, so growth from either side stops at the same place. The turn is measured from the
  // pixel before the current one (two steps): a rounded corner turns 90° over two or three pixels.
  bool StopsAt(int bestK, int nx, int ny, bool closes) const
  {
    const double maximumTurn = p.MaximumTurn * M_PI / 180.0;
    const double thetaN = view.Orientation[std::size_t(ny) * view.Width + nx];
    const double thetaB = view.Orientation[std::size_t(by) * view.Width + bx];
    const double turn = std::acos(std::min(
      1.0, std::fabs(std::cos(thetaN) * std::cos(thetaB) + std::sin(thetaN) * std::sin(thetaB))));
    bool junction = tracer.IsBlocked(nx, ny) || turn > maximumTurn;
    if (junction && !closes && p.BridgeLength > 0)
    {
      // Through a junction where this curve continues smoothly (the bar of a T, an X, a kink of
      // the Orientation map on a textured edge): the next pixel keeps the chain's course, in
      // position and in Orientation. Curves that really meet (an L, a Y, the stem of a T) do not.
      double dx = tx, dy = ty;
      ChainDirection(g.Pixels, x, y, &dx, &dy);
      const double step =
        (NeighbourX[bestK] * dx + NeighbourY[bestK] * dy) / ((bestK % 2) ? M_SQRT2 : 1.0);
      junction = !(step >= SmoothStepCosine &&
        std::fabs(std::cos(thetaN) * dx + std::sin(thetaN) * dy) >=
          std::cos(p.BridgeAngle * M_PI / 180.0));
    }
    return junction;
  }

  Growth Run()
  {
    for (;;)
    {
      if (int(already + g.Pixels.size()) >= p.MaximumLength)
      {
        break;
      }
      const double theta = view.Orientation[std::size_t(cy) * view.Width + cx];
      double ux = std::cos(theta), uy = std::sin(theta);
      if (ux * tx + uy * ty < 0)
      {
        ux = -ux;
        uy = -uy;
      }
      bool closes = false;
      const int bestK = BestStep(ux, uy, &closes);
      if (bestK < 0)
      {
        g.Closed = closes;
        if (!closes)
        {
          JunctionAhead(ux, uy);
          if (bridge(&g.End))
          {
            continue;
          }
        }
        break;
      }
      const int nx = cx + NeighbourX[bestK], ny = cy + NeighbourY[bestK];
      if (StopsAt(bestK, nx, ny, closes))
      {
        if (closes)
        {
          g.Closed = true;
          break;
        }
        g.End.AtJunction = true;
        g.End.X = nx;
        g.End.Y = ny;
        if (bridge(&g.End))
        {
          continue;
        }
        break;
      }
      g.Pixels.emplace_back(nx, ny);
      visited.insert(Key(nx, ny));
      tx = ux;
      ty = uy;
      bx = cx;
      by = cy;
      cx = nx;
      cy = ny;
    }
    return g;
  }

  const EdgeTracer& tracer;
  const SaliencyView& view;
  const EdgeTracerParameters& p;
  const int x, y; // the start of the growth
  double tx, ty;  // its course
  std::unordered_set<std::int64_t>& visited;
  const int startX, startY;
  const std::size_t already;
  Growth g;
  int cx, cy;
  int bx, by; // the pixel before the current one (the start pixel at first)
};
} // namespace

Growth GrowChain(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  int x, int y, double tx, double ty, std::unordered_set<std::int64_t>& visited, int startX,
  int startY, std::size_t already)
{
  Grower grower(tracer, view, p, x, y, tx, ty, visited, startX, startY, already);
  return grower.Run();
}
} // namespace tracing
} // namespace monocle
