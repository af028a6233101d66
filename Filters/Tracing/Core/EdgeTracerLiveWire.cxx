// SPDX-License-Identifier: BSD-3-Clause
// §2.3 beyond the paper — the live wire between clicks: the minimal path on the saliency field
// from one click's crest pixel to the next (Dijkstra over pixel and step direction, so that a
// turn can cost), and loop erasure of the joined paths. The contract is in EdgeTracer.h.
#include "EdgeTracer.h"

#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

namespace monocle
{
namespace tracing
{
// Loop erasure: where a pixel comes again, the loop between its two visits is cut out, so the
// chain stays 8-connected and its pixels distinct.
void LoopErase(std::vector<Pixel>& chain)
{
  std::unordered_map<std::int64_t, std::size_t> at;
  std::vector<Pixel> out;
  out.reserve(chain.size());
  for (const Pixel& q : chain)
  {
    const auto seen = at.find(Key(q.first, q.second));
    if (seen != at.end())
    {
      for (std::size_t k = seen->second + 1; k < out.size(); ++k)
      {
        at.erase(Key(out[k].first, out[k].second));
      }
      out.resize(seen->second + 1);
      continue;
    }
    at.emplace(Key(q.first, q.second), out.size());
    out.push_back(q);
  }
  chain.swap(out);
}

} // namespace tracing

using namespace tracing;

namespace
{
// The live wire's box around the two clicks, with each pixel's step cost (low on salient crest
// pixels), its saliency, its tangent and whether it is to be avoided.
struct LiveWireGrid
{
  LiveWireGrid(int x0, int y0, int width, int height)
    : X0(x0)
    , Y0(y0)
    , Width(width)
    , Height(height)
    , base(std::size_t(width) * height)
    , salient(std::size_t(width) * height)
    , tangentX(std::size_t(width) * height)
    , tangentY(std::size_t(width) * height)
    , blocked(std::size_t(width) * height, 0)
  {
  }
  int X0, Y0, Width, Height;
  std::vector<float> base, salient, tangentX, tangentY;
  std::vector<unsigned char> blocked;
};

// Dijkstra over states (pixel, direction of the step into it) on the live wire's grid, from
// (x0, y0) to (x1, y1): the path, empty when the goal is unreachable without crossing what is
// avoided.
std::vector<Pixel> ShortestPath(const LiveWireGrid& grid, int x0, int y0, int x1, int y1)
{
  const int bx0 = grid.X0, by0 = grid.Y0, bw = grid.Width, bh = grid.Height;
  const std::size_t cells = std::size_t(bw) * bh;
  const std::vector<float>&base = grid.base, &salient = grid.salient, &tangentX = grid.tangentX,
        &tangentY = grid.tangentY;
  const std::vector<unsigned char>& blocked = grid.blocked;
  // A turn can cost: a path that zigzags through texture turns by 90° and more at every few
  // pixels, a boundary (straight, or curved over more than a pixel) by at most 45° per step.
  const std::size_t states = cells * 8;
  std::vector<float> cost(states, std::numeric_limits<float>::infinity());
  std::vector<int> from(states, -1);
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const int start = (y0 - by0) * bw + (x0 - bx0), goal = (y1 - by0) * bw + (x1 - bx0);
  double stepAngle[8][2];
  for (int k = 0; k < 8; ++k)
  {
    const double len = (k % 2) ? M_SQRT2 : 1.0;
    stepAngle[k][0] = NeighbourX[k] / len;
    stepAngle[k][1] = NeighbourY[k] / len;
  }
  // the cost of a turn of `units` × 45° between two steps
  constexpr float TurnCost[5] = { 0.f, 0.f, 0.4f, 1.2f, 2.f };
  const auto relax = [&](int k, int kd, float c)
  {
    const int x = k % bw, y = k / bw;
    for (int n = 0; n < 8; ++n)
    {
      const int qx = x + NeighbourX[n], qy = y + NeighbourY[n];
      if (qx < 0 || qy < 0 || qx >= bw || qy >= bh)
      {
        continue;
      }
      const int q = qy * bw + qx;
      if (blocked[q])
      {
        continue;
      }
      const double agreement =
        std::fabs(tangentX[q] * stepAngle[n][0] + tangentY[q] * stepAngle[n][1]);
      const int units = kd < 0 ? 0 : std::min(std::abs(n - kd), 8 - std::abs(n - kd));
      const float step =
        float(((n % 2) ? M_SQRT2 : 1.0) * (base[q] + salient[q] * (1.0 - agreement))) +
        TurnCost[units];
      const int state = q * 8 + n;
      if (c + step < cost[state])
      {
        cost[state] = c + step;
        from[state] = kd < 0 ? -2 - k : k * 8 + kd; // −2 − pixel: stepped from the start
        queue.emplace(cost[state], state);
      }
    }
  };
  relax(start, -1, 0.f);
  int reached = -1;
  while (!queue.empty())
  {
    const auto [c, state] = queue.top();
    queue.pop();
    if (c > cost[state])
    {
      continue;
    }
    const int k = state / 8, kd = state % 8;
    if (k == goal)
    {
      reached = state;
      break;
    }
    relax(k, kd, c);
  }
  std::vector<std::pair<int, int>> path;
  if (goal == start)
  {
    path.emplace_back(x0, y0);
    return path;
  }
  if (reached < 0)
  {
    return path; // unreachable without crossing what is avoided
  }
  for (int state = reached;;)
  {
    const int k = state / 8;
    path.emplace_back(k % bw + bx0, k / bw + by0);
    const int previous = from[state];
    if (previous <= -2)
    {
      path.emplace_back(x0, y0);
      break;
    }
    state = previous;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace

std::vector<std::pair<int, int>> EdgeTracer::MinimalPath(int x0, int y0, int x1, int y1) const
{
  return this->MinimalPathAvoiding(x0, y0, x1, y1, nullptr);
}

std::vector<std::pair<int, int>> EdgeTracer::MinimalPathAvoiding(
  int x0, int y0, int x1, int y1, const std::unordered_set<std::int64_t>* avoided) const
{
  const int w = this->View.Width, h = this->View.Height;
  if (x0 < 0 || y0 < 0 || x1 < 0 || y1 < 0 || x0 >= w || x1 >= w || y0 >= h || y1 >= h)
  {
    throw EdgeTracerError("MinimalPath: a pixel is outside the saliency field");
  }
  const double distance = std::hypot(double(x1 - x0), double(y1 - y0));
  const int margin = int(std::ceil(std::max(10.0, 0.5 * distance)));
  const int bx0 = std::max(0, std::min(x0, x1) - margin),
            bx1 = std::min(w - 1, std::max(x0, x1) + margin);
  const int by0 = std::max(0, std::min(y0, y1) - margin),
            by1 = std::min(h - 1, std::max(y0, y1) + margin);
  LiveWireGrid grid(bx0, by0, bx1 - bx0 + 1, by1 - by0 + 1);
  const int bw = grid.Width;
  // Per-pixel cost and crest flag, once.
  for (int y = by0; y <= by1; ++y)
  {
    for (int x = bx0; x <= bx1; ++x)
    {
      float cs = this->At(this->View.CurveSaliency, x, y);
      cs = std::isfinite(cs) ? std::min(1.f, std::max(0.f, cs)) : 0.f;
      const std::size_t k = std::size_t(y - by0) * bw + (x - bx0);
      grid.base[k] = 0.02f + (1.f - cs) * (1.f - cs) + (this->IsCrest(x, y) ? 0.f : 0.5f);
      grid.salient[k] = 0.5f * cs;
      const float theta = this->At(this->View.Orientation, x, y);
      grid.tangentX[k] = std::isfinite(theta) ? std::cos(theta) : 0.f;
      grid.tangentY[k] = std::isfinite(theta) ? std::sin(theta) : 0.f;
      grid.blocked[k] = avoided && avoided->count(Key(x, y)) ? 1 : 0;
    }
  }
  return ShortestPath(grid, x0, y0, x1, y1);
}
} // namespace monocle
