// SPDX-License-Identifier: BSD-3-Clause
// §2.2–2.3 — edge finding and extraction. The contract is in EdgeTracer.h.
#include "EdgeTracer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace
{
// a coordinate as a person reads it: 469.5, not 469.500000
std::string Short(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}
} // namespace

namespace monocle
{
namespace
{
// The 8 neighbours in a fixed order (ties between equally smooth candidates go to the first).
constexpr int NeighbourX[8] = { 1, 1, 0, -1, -1, -1, 0, 1 };
constexpr int NeighbourY[8] = { 0, 1, 1, 1, 0, -1, -1, -1 };
// A candidate must lie ahead: its step within 70° of the oriented tangent.
const double AheadCosine = std::cos(70.0 * M_PI / 180.0);
// A step keeps the chain's course when it is within 50° of it.
const double SmoothStepCosine = std::cos(50.0 * M_PI / 180.0);
// A closed curve: the chain returns next to its first pixel after at least this many pixels.
constexpr std::size_t MinimumLoop = 8;

using Pixel = std::pair<int, int>;

inline std::int64_t Key(int x, int y)
{
  return (std::int64_t(y) << 32) | std::uint32_t(x);
}

inline bool Smaller(const Pixel& a, const Pixel& b) // (y, x) order
{
  return a.second != b.second ? a.second < b.second : a.first < b.first;
}

// How a growth ended.
struct Stop
{
  bool AtJunction = false;
  int X = -1, Y = -1; // the junction pixel the growth did not enter
};
} // namespace

EdgeTracer::EdgeTracer(const SaliencyView& view, const EdgeTracerParameters& parameters)
  : View(view)
  , Parameters(parameters)
{
  if (view.Width <= 0 || view.Height <= 0)
  {
    throw EdgeTracerError("the saliency field is empty");
  }
  if (!view.CurveSaliency || !view.Lambda1 || !view.Orientation || !view.JunctionSaliency)
  {
    throw EdgeTracerError(
      "the saliency field lacks CurveSaliency, Lambda1, Orientation or JunctionSaliency");
  }
  const EdgeTracerParameters& p = parameters;
  if (!(p.SearchRadius >= 0.5 && p.SearchRadius <= 1000))
  {
    throw EdgeTracerError("SearchRadius must be in [0.5, 1000] pixels");
  }
  if (!(p.MinimumSaliency > 0 && std::isfinite(p.MinimumSaliency)))
  {
    throw EdgeTracerError("MinimumSaliency must be positive");
  }
  if (!(p.JunctionThreshold > 0 && p.JunctionThreshold <= 0.25))
  {
    throw EdgeTracerError("JunctionThreshold must be in (0, 0.25]");
  }
  if (!(p.JunctionRadius >= 0.5 && p.JunctionRadius <= 100))
  {
    throw EdgeTracerError("JunctionRadius must be in [0.5, 100] pixels");
  }
  if (!(p.MaximumTurn > 0 && p.MaximumTurn <= 90))
  {
    throw EdgeTracerError("MaximumTurn must be in (0, 90] degrees");
  }
  if (!(p.BridgeLength >= 0 && p.BridgeLength <= 100))
  {
    throw EdgeTracerError("BridgeLength must be in [0, 100] pixels");
  }
  if (!(p.BridgeAngle > 0 && p.BridgeAngle <= 60))
  {
    throw EdgeTracerError("BridgeAngle must be in (0, 60] degrees");
  }
  if (p.MinimumEdgeLength < 2 || p.MinimumEdgeLength > 1000)
  {
    throw EdgeTracerError("MinimumEdgeLength must be in [2, 1000] points");
  }
  if (p.MaximumLength < 2)
  {
    throw EdgeTracerError("MaximumLength must be at least 2");
  }
}

float EdgeTracer::Sample(const float* map, double x, double y) const
{
  if (!std::isfinite(x) || !std::isfinite(y))
  {
    return std::numeric_limits<float>::quiet_NaN(); // compares false: never a crest
  }
  x = std::min(std::max(x, 0.0), double(this->View.Width - 1));
  y = std::min(std::max(y, 0.0), double(this->View.Height - 1));
  const int x0 = std::min(int(x), this->View.Width - 2 < 0 ? 0 : this->View.Width - 2);
  const int y0 = std::min(int(y), this->View.Height - 2 < 0 ? 0 : this->View.Height - 2);
  const int x1 = std::min(x0 + 1, this->View.Width - 1);
  const int y1 = std::min(y0 + 1, this->View.Height - 1);
  const double ax = x - x0, ay = y - y0;
  return static_cast<float>((1 - ax) * (1 - ay) * this->At(map, x0, y0) +
    ax * (1 - ay) * this->At(map, x1, y0) + (1 - ax) * ay * this->At(map, x0, y1) +
    ax * ay * this->At(map, x1, y1));
}

void EdgeTracer::Normal(int x, int y, double* nx, double* ny) const
{
  const double theta = this->At(this->View.Orientation, x, y);
  *nx = -std::sin(theta);
  *ny = std::cos(theta);
}

bool EdgeTracer::IsCrest(int x, int y) const
{
  if (x < 0 || y < 0 || x >= this->View.Width || y >= this->View.Height)
  {
    return false;
  }
  const float cs = this->At(this->View.CurveSaliency, x, y);
  if (!(cs >= this->Parameters.MinimumSaliency))
  {
    return false;
  }
  double nx, ny;
  this->Normal(x, y, &nx, &ny);
  return cs > this->Sample(this->View.CurveSaliency, x + nx, y + ny) &&
    cs >= this->Sample(this->View.CurveSaliency, x - nx, y - ny);
}

bool EdgeTracer::IsJunction(int x, int y) const
{
  // λ2 = λ1 − CurveSaliency: the junction map is a ratio, also high a pixel off a curve where both
  // eigenvalues are small; a junction also needs a second orientation of real strength.
  const std::size_t k = std::size_t(y) * this->View.Width + x;
  return this->View.JunctionSaliency[k] >= this->Parameters.JunctionThreshold &&
    this->View.Lambda1[k] - this->View.CurveSaliency[k] >= this->Parameters.JunctionMinimumLambda2;
}

bool EdgeTracer::IsBlocked(int x, int y) const
{
  if (this->IsJunction(x, y))
  {
    return true;
  }
  // Beside the crest, a junction must show a stronger second orientation: a pixel next to a
  // curved crest reaches λ2 ≈ 0.2 with no junction there (see the header).
  const double strong = 1.6 * this->Parameters.JunctionMinimumLambda2;
  for (int k = 0; k < 8; ++k)
  {
    const int qx = x + NeighbourX[k], qy = y + NeighbourY[k];
    if (qx < 0 || qy < 0 || qx >= this->View.Width || qy >= this->View.Height)
    {
      continue;
    }
    const std::size_t i = std::size_t(qy) * this->View.Width + qx;
    if (this->View.JunctionSaliency[i] >= this->Parameters.JunctionThreshold &&
      this->View.Lambda1[i] - this->View.CurveSaliency[i] >= strong)
    {
      return true;
    }
  }
  return false;
}

bool EdgeTracer::FindEdge(double x, double y, int* crestX, int* crestY, std::string* reason) const
{
  const auto refuse = [reason](const std::string& why)
  {
    if (reason)
    {
      *reason = why;
    }
    return false;
  };
  if (!std::isfinite(x) || !std::isfinite(y) || x < -0.5 || y < -0.5 ||
    x >= this->View.Width - 0.5 || y >= this->View.Height - 0.5)
  {
    return refuse("the click (" + Short(x) + ", " + Short(y) + ") is outside the image");
  }
  // §2.2: the crest pixel nearest to the click within SearchRadius (the most salient on ties).
  // The paper's steepest ascent on λ1 was tried first: on photos it can climb past a near edge
  // to a stronger structure (measured: a click 5 px from an edge snapped 7.4 px away), so the
  // nearest crest is searched for directly — the same "closest edge point", found exactly.
  const double radius = this->Parameters.SearchRadius;
  const auto nearest = this->CrestCandidates(x, y, 1);
  const int cx = nearest.empty() ? -1 : nearest[0].first;
  const int cy = nearest.empty() ? -1 : nearest[0].second;
  if (cx < 0)
  {
    return refuse("no salient edge within " + Short(radius) + " px of the click (" + Short(x) +
      ", " + Short(y) + ")");
  }
  *crestX = cx;
  *crestY = cy;
  if (reason)
  {
    reason->clear();
  }
  return true;
}

namespace
{
// One-directional growth of a chain (§2.3). Kept outside the class to share the visited set.
struct Growth
{
  std::vector<Pixel> Pixels; // not including the start pixel
  bool Closed = false;
  Stop End;
};
} // namespace

// Loop erasure: where a pixel comes again, the loop between its two visits is cut out, so the
// chain stays 8-connected and its pixels distinct.
static void LoopErase(std::vector<Pixel>& chain)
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

// The chain's own direction over its last few pixels (the Orientation map of a textured edge
// wobbles by tens of degrees from pixel to pixel; the chain's course does not).
static bool ChainDirection(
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
static bool FindContinuation(const EdgeTracer& tracer, const SaliencyView& view,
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
constexpr int CornerRing = 4;
static bool FindSingleBranch(const EdgeTracer& tracer, const SaliencyView& view, int cx, int cy,
  double dx, double dy, const std::unordered_set<std::int64_t>& visited, int* qx, int* qy)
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

// Grows from (x, y) in the direction (tx, ty); pixels in `visited` are never entered (the start
// pixel is there: returning next to it closes the curve).
static Growth GrowChain(const EdgeTracer& tracer, const SaliencyView& view,
  const EdgeTracerParameters& p, int x, int y, double tx, double ty,
  std::unordered_set<std::int64_t>& visited, int startX, int startY, std::size_t already)
{
  Growth g;
  const double maximumTurn = p.MaximumTurn * M_PI / 180.0;
  int cx = x, cy = y;
  int bx = x, by = y; // the pixel before the current one (the start pixel at first)
  // The straight, 8-connected pixels from the current one to (qx, qy) (included when `last`):
  // false when one of them is on the chain already or they would make it longer than
  // MaximumLength.
  const auto line = [&](int qx, int qy, bool last, std::vector<Pixel>* out) -> bool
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
  };
  // Crosses to a continuation found past a stop: the straight pixels up to it join the chain.
  const auto bridge = [&](Stop* stop) -> bool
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
  };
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
    int bestK = -1;
    double bestScore = 1e30;
    bool closes = false;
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
          closes = true;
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
    if (bestK < 0)
    {
      g.Closed = closes;
      if (!closes)
      {
        // Where curves meet, λ2 grows and CurveSaliency falls: the crest often fades just before
        // the junction. A junction pixel within two steps ahead still stops the edge there.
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
            if (qx >= 0 && qy >= 0 && qx < view.Width && qy < view.Height &&
              tracer.IsJunction(qx, qy))
            {
              g.End.AtJunction = true;
              g.End.X = qx;
              g.End.Y = qy;
              break;
            }
          }
        }
        if (bridge(&g.End))
        {
          continue;
        }
      }
      break;
    }
    const int nx = cx + NeighbourX[bestK], ny = cy + NeighbourY[bestK];
    // A junction at the next pixel, or a corner: the tangent turns by more than MaximumTurn from
    // one crest pixel to the next (the crest of an L cuts diagonally past the corner's own pixel,
    // where CurveSaliency is low, so the junction map alone misses it). Both tests are about the
    // pair of pixels, whichever way it is walked, so growth from either side stops at the same
    // place.
    // The turn is measured from the pixel before the current one (two steps): a rounded corner
    // turns 90° over two or three pixels.
    const double thetaN = view.Orientation[std::size_t(ny) * view.Width + nx];
    const double thetaB = view.Orientation[std::size_t(by) * view.Width + bx];
    const double turn = std::acos(std::min(
      1.0, std::fabs(std::cos(thetaN) * std::cos(thetaB) + std::sin(thetaN) * std::sin(thetaB))));
    bool junction = tracer.IsBlocked(nx, ny) || turn > maximumTurn;
    const int jx = nx, jy = ny;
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
    if (junction)
    {
      if (closes)
      {
        g.Closed = true;
        break;
      }
      g.End.AtJunction = true;
      g.End.X = jx;
      g.End.Y = jy;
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

void EdgeTracer::Refine(EdgePoint& q) const
{
  double nx, ny;
  this->Normal(q.X, q.Y, &nx, &ny);
  const double a = this->Sample(this->View.CurveSaliency, q.X - nx, q.Y - ny);
  const double b = this->At(this->View.CurveSaliency, q.X, q.Y);
  const double c = this->Sample(this->View.CurveSaliency, q.X + nx, q.Y + ny);
  const double curvature = a - 2 * b + c;
  double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
  offset = std::min(0.5, std::max(-0.5, offset));
  if (!std::isfinite(offset) || !std::isfinite(nx) || !std::isfinite(ny))
  {
    // a pixel crossed to a continuation need not be a crest pixel of a sane field
    offset = 0;
    nx = ny = 0;
  }
  q.SubX = q.X + offset * nx;
  q.SubY = q.Y + offset * ny;
  q.Saliency = static_cast<float>(b);
}

TracedEdge EdgeTracer::FromChain(const std::vector<std::pair<int, int>>& chain, bool closed) const
{
  TracedEdge e;
  e.Closed = closed;
  e.Points.resize(chain.size());
  double sum = 0;
  for (std::size_t i = 0; i < chain.size(); ++i)
  {
    EdgePoint& q = e.Points[i];
    q.X = chain[i].first;
    q.Y = chain[i].second;
    this->Refine(q);
    sum += q.Saliency;
  }
  // Tangents from the Orientation map, oriented along the chain.
  for (std::size_t i = 0; i < chain.size(); ++i)
  {
    EdgePoint& q = e.Points[i];
    const double theta = this->At(this->View.Orientation, q.X, q.Y);
    double tx = std::cos(theta), ty = std::sin(theta);
    std::size_t prev = i > 0 ? i - 1 : (closed ? chain.size() - 1 : i);
    std::size_t next = i + 1 < chain.size() ? i + 1 : (closed ? 0 : i);
    const double dx = chain[next].first - chain[prev].first;
    const double dy = chain[next].second - chain[prev].second;
    if (!std::isfinite(tx) || !std::isfinite(ty))
    {
      // a non-finite orientation (a field not made by Saliency.h): the chain's own direction
      const double length = std::hypot(dx, dy);
      tx = length > 0 ? dx / length : 1.0;
      ty = length > 0 ? dy / length : 0.0;
    }
    if (tx * dx + ty * dy < 0)
    {
      tx = -tx;
      ty = -ty;
    }
    q.TangentX = tx;
    q.TangentY = ty;
  }
  e.MeanSaliency = chain.empty() ? 0.0 : sum / chain.size();
  return e;
}

TracedEdge EdgeTracer::Trace(int x, int y, int stops[4]) const
{
  if (!this->IsCrest(x, y))
  {
    throw EdgeTracerError("Trace needs a crest pixel; (" + std::to_string(x) + ", " +
      std::to_string(y) + ") is not one (use FindEdge)");
  }
  const EdgeTracerParameters& p = this->Parameters;
  const auto tangentAt = [this](int px, int py, double* tx, double* ty)
  {
    const double theta = this->At(this->View.Orientation, px, py);
    *tx = std::cos(theta);
    *ty = std::sin(theta);
  };

  if (p.BridgeLength <= 0 && this->IsBlocked(x, y))
  {
    throw EdgeTracerError("(" + std::to_string(x) + ", " + std::to_string(y) +
      ") is at a junction: an edge starts from one of its own pixels");
  }
  // 1. Grow both ways from the seed.
  std::unordered_set<std::int64_t> visited{ Key(x, y) };
  double tx, ty;
  tangentAt(x, y, &tx, &ty);
  Growth forward = GrowChain(*this, this->View, p, x, y, tx, ty, visited, x, y, 1);
  std::vector<Pixel> chain;
  bool closed = forward.Closed;
  if (closed)
  {
    chain.emplace_back(x, y);
    chain.insert(chain.end(), forward.Pixels.begin(), forward.Pixels.end());
  }
  else
  {
    Growth backward =
      GrowChain(*this, this->View, p, x, y, -tx, -ty, visited, x, y, 1 + forward.Pixels.size());
    chain.assign(backward.Pixels.rbegin(), backward.Pixels.rend());
    chain.emplace_back(x, y);
    chain.insert(chain.end(), forward.Pixels.begin(), forward.Pixels.end());
    closed = backward.Closed;
  }

  // 2. Canonical form. With crossings (BridgeLength > 0) an open chain is first made maximal:
  //    it is grown again from each end in turn, towards the other, while that lengthens it (a
  //    crossing is judged on the course so far, so growth from an end can reach past where the
  //    growth that found the end stopped); then it runs from its smallest end. Otherwise (and for
  //    a closed chain): re-trace from the smallest end (open) or pixel (closed) until stable.
  Stop startStop, endStop;
  const bool crossing = p.BridgeLength > 0 && !closed;
  // The course of the chain from its end `front` (or back) inwards, over six pixels.
  const auto inwards = [&](bool front, double* dx, double* dy)
  {
    const Pixel& start = front ? chain.front() : chain.back();
    const std::size_t ahead = std::min<std::size_t>(6, chain.size() - 1);
    const Pixel& towards = front ? chain[ahead] : chain[chain.size() - 1 - ahead];
    *dx = towards.first - start.first;
    *dy = towards.second - start.second;
    if (*dx == 0 && *dy == 0)
    {
      tangentAt(start.first, start.second, dx, dy);
    }
  };
  if (crossing)
  {
    bool fromFront = !Smaller(chain.back(), chain.front());
    for (int iteration = 0, quiet = 0; iteration < 8 && quiet < 2; ++iteration)
    {
      const Pixel start = fromFront ? chain.front() : chain.back();
      double dx, dy;
      inwards(fromFront, &dx, &dy);
      std::unordered_set<std::int64_t> seen{ Key(start.first, start.second) };
      Growth again = GrowChain(*this, this->View, p, start.first, start.second, dx, dy, seen,
        start.first, start.second, 1);
      if (again.Pixels.size() + 1 > chain.size() || again.Closed)
      {
        chain.assign(1, start);
        chain.insert(chain.end(), again.Pixels.begin(), again.Pixels.end());
        if (again.Closed)
        {
          closed = true;
          break;
        }
        quiet = 0;
        fromFront = false; // the new chain starts at `start`: grow again from its far end
      }
      else
      {
        ++quiet;
        fromFront = !fromFront;
      }
    }
    if (!closed)
    {
      if (Smaller(chain.back(), chain.front()))
      {
        std::reverse(chain.begin(), chain.end());
      }
      // What stops each end: growth beyond it, away from the chain, for a few steps.
      std::unordered_set<std::int64_t> all;
      for (const Pixel& q : chain)
      {
        all.insert(Key(q.first, q.second));
      }
      for (int end = 0; end < 2; ++end)
      {
        const Pixel start = end == 0 ? chain.front() : chain.back();
        double dx, dy;
        inwards(end == 0, &dx, &dy);
        std::unordered_set<std::int64_t> behind(all);
        const Growth beyond = GrowChain(*this, this->View, p, start.first, start.second, -dx, -dy,
          behind, start.first, start.second, std::size_t(std::max(0, p.MaximumLength - 3)));
        (end == 0 ? startStop : endStop) = beyond.End.AtJunction ? beyond.End : Stop();
      }
    }
  }
  // 2. Canonical form: re-trace from the smallest end (open) or pixel (closed) until stable.
  for (int iteration = 0; iteration < 4 && !crossing; ++iteration)
  {
    Pixel start;
    double dx, dy;
    if (closed)
    {
      const auto m = std::min_element(chain.begin(), chain.end(), Smaller) - chain.begin();
      const Pixel& a = chain[(m + 1) % chain.size()];
      const Pixel& b = chain[(m + chain.size() - 1) % chain.size()];
      const Pixel& towards = Smaller(a, b) ? a : b;
      start = chain[m];
      dx = towards.first - start.first;
      dy = towards.second - start.second;
    }
    else
    {
      const bool front = !Smaller(chain.back(), chain.front());
      start = front ? chain.front() : chain.back();
      const Pixel& towards =
        chain.size() > 1 ? (front ? chain[1] : chain[chain.size() - 2]) : start;
      dx = towards.first - start.first;
      dy = towards.second - start.second;
      if (dx == 0 && dy == 0)
      {
        tangentAt(start.first, start.second, &dx, &dy);
      }
    }
    std::unordered_set<std::int64_t> seen{ Key(start.first, start.second) };
    Growth again = GrowChain(
      *this, this->View, p, start.first, start.second, dx, dy, seen, start.first, start.second, 1);
    std::vector<Pixel> retraced{ start };
    retraced.insert(retraced.end(), again.Pixels.begin(), again.Pixels.end());
    endStop = again.End;
    const bool stable = retraced == chain && again.Closed == closed;
    chain.swap(retraced);
    closed = again.Closed;
    if (closed)
    {
      if (stable)
      {
        break;
      }
      continue;
    }
    // The start end: what lies beyond it, away from the chain?
    std::unordered_set<std::int64_t> behind(seen);
    // A few steps only (MaximumLength − 3): the turn test looks two steps back.
    Growth beyond = GrowChain(*this, this->View, p, start.first, start.second, -dx, -dy, behind,
      start.first, start.second, std::size_t(std::max(0, p.MaximumLength - 3)));
    startStop = Stop();
    if (beyond.End.AtJunction)
    {
      startStop = beyond.End;
    }
    if (stable || !Smaller(chain.back(), chain.front()))
    {
      break;
    }
  }
  TracedEdge edge = this->FromChain(chain, closed);
  if (stops)
  {
    stops[0] = closed || !startStop.AtJunction ? -1 : startStop.X;
    stops[1] = closed || !startStop.AtJunction ? -1 : startStop.Y;
    stops[2] = closed || !endStop.AtJunction ? -1 : endStop.X;
    stops[3] = closed || !endStop.AtJunction ? -1 : endStop.Y;
  }
  return edge;
}

std::vector<std::pair<int, int>> EdgeTracer::CrestCandidates(
  double x, double y, std::size_t maximum) const
{
  std::vector<std::pair<int, int>> result;
  if (!std::isfinite(x) || !std::isfinite(y) || x < -0.5 || y < -0.5 ||
    x >= this->View.Width - 0.5 || y >= this->View.Height - 0.5)
  {
    return result;
  }
  // the ranking of FindEdge (§2.2): distance (+1 px on a junction pixel, which is skipped when
  // BridgeLength is 0), then the higher saliency, then (y, x)
  struct Candidate
  {
    double Distance;
    float Saliency;
    int X, Y;
  };
  std::vector<Candidate> found;
  const double radius = this->Parameters.SearchRadius;
  const int r = int(std::floor(radius));
  for (int qy = std::max(0, int(std::floor(y - r)));
       qy <= std::min(this->View.Height - 1, int(std::ceil(y + r))); ++qy)
  {
    for (int qx = std::max(0, int(std::floor(x - r)));
         qx <= std::min(this->View.Width - 1, int(std::ceil(x + r))); ++qx)
    {
      double d = std::hypot(qx - x, qy - y);
      if (d > radius + 1e-12 || !this->IsCrest(qx, qy))
      {
        continue;
      }
      if (this->IsBlocked(qx, qy))
      {
        if (this->Parameters.BridgeLength <= 0)
        {
          continue;
        }
        d += 1.0;
      }
      found.push_back({ d, this->At(this->View.CurveSaliency, qx, qy), qx, qy });
    }
  }
  const auto before = [](const Candidate& a, const Candidate& b)
  {
    if (std::fabs(a.Distance - b.Distance) > 1e-12)
    {
      return a.Distance < b.Distance;
    }
    if (a.Saliency != b.Saliency)
    {
      return a.Saliency > b.Saliency;
    }
    return a.Y != b.Y ? a.Y < b.Y : a.X < b.X;
  };
  if (maximum == 1 && !found.empty())
  {
    // FindEdge's case (every hover of the widget): the first one, no sort
    const Candidate& c = *std::min_element(found.begin(), found.end(), before);
    result.emplace_back(c.X, c.Y);
    return result;
  }
  std::sort(found.begin(), found.end(), before);
  for (std::size_t k = 0; k < found.size() && result.size() < maximum; ++k)
  {
    result.emplace_back(found[k].X, found[k].Y);
  }
  return result;
}

TracedEdge EdgeTracer::TraceClick(double x, double y, int* crestX, int* crestY, int stops[4]) const
{
  TracedEdge edge = this->Trace(*crestX, *crestY, stops);
  const std::size_t wanted = std::size_t(std::max(2, this->Parameters.MinimumEdgeLength));
  if (edge.Points.size() >= wanted || wanted <= 2)
  {
    return edge;
  }
  // The nearest crest pixel traces a fragment (a texture crest beside the edge, a pixel between
  // junctions): the next nearest ones that are not on a fragment already tried, up to 24; the
  // first that traces MinimumEdgeLength points, else the longest.
  std::unordered_set<std::int64_t> tried;
  for (const EdgePoint& q : edge.Points)
  {
    tried.insert(Key(q.X, q.Y));
  }
  int best[4];
  std::copy(stops, stops + 4, best);
  for (const auto& c : this->CrestCandidates(x, y, 24))
  {
    if (tried.count(Key(c.first, c.second)))
    {
      continue;
    }
    int other[4];
    TracedEdge candidate = this->Trace(c.first, c.second, other);
    for (const EdgePoint& q : candidate.Points)
    {
      tried.insert(Key(q.X, q.Y));
    }
    if (candidate.Points.size() > edge.Points.size())
    {
      edge = std::move(candidate);
      std::copy(other, other + 4, best);
      *crestX = c.first;
      *crestY = c.second;
      if (edge.Points.size() >= wanted)
      {
        break;
      }
    }
  }
  std::copy(best, best + 4, stops);
  return edge;
}

TraceResult EdgeTracer::TraceSeeds(const std::vector<double>& xy) const
{
  return this->TraceSeeds(xy, {});
}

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
  const int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1;
  const std::size_t cells = std::size_t(bw) * bh;
  // Per-pixel cost and crest flag, once.
  std::vector<float> base(cells), salient(cells), tangentX(cells), tangentY(cells);
  std::vector<unsigned char> blocked(cells, 0);
  for (int y = by0; y <= by1; ++y)
  {
    for (int x = bx0; x <= bx1; ++x)
    {
      float cs = this->At(this->View.CurveSaliency, x, y);
      cs = std::isfinite(cs) ? std::min(1.f, std::max(0.f, cs)) : 0.f;
      const std::size_t k = std::size_t(y - by0) * bw + (x - bx0);
      base[k] = 0.02f + (1.f - cs) * (1.f - cs) + (this->IsCrest(x, y) ? 0.f : 0.5f);
      salient[k] = 0.5f * cs;
      const float theta = this->At(this->View.Orientation, x, y);
      tangentX[k] = std::isfinite(theta) ? std::cos(theta) : 0.f;
      tangentY[k] = std::isfinite(theta) ? std::sin(theta) : 0.f;
      blocked[k] = avoided && avoided->count(Key(x, y)) ? 1 : 0;
    }
  }
  // Dijkstra over states (pixel, direction of the step into it), so that a turn can cost: a
  // path that zigzags through texture turns by 90° and more at every few pixels, a boundary
  // (straight, or curved over more than a pixel) by at most 45° per step.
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

TraceResult EdgeTracer::TraceSeeds(
  const std::vector<double>& xy, const std::vector<int>& curveIds) const
{
  if (xy.size() % 2)
  {
    throw EdgeTracerError("seeds must be x y pairs (an odd number of values was given)");
  }
  if (!curveIds.empty() && curveIds.size() != xy.size() / 2)
  {
    throw EdgeTracerError("one curve id per seed is needed: " + std::to_string(xy.size() / 2) +
      " seeds, " + std::to_string(curveIds.size()) + " curve ids");
  }
  TraceResult result;
  result.Seeds.resize(xy.size() / 2);
  std::unordered_map<std::int64_t, int> owner; // crest pixel -> one-click edge
  const double r = this->Parameters.JunctionRadius;
  const auto junctionAt = [&](int sx, int sy)
  {
    // Refine: the JunctionSaliency maximum on salient pixels within JunctionRadius.
    int bx = sx, by = sy;
    float best = -1;
    const int ri = int(std::ceil(r));
    for (int y = sy - ri; y <= sy + ri; ++y)
    {
      for (int x = sx - ri; x <= sx + ri; ++x)
      {
        if (x < 0 || y < 0 || x >= this->View.Width || y >= this->View.Height ||
          std::hypot(x - sx, y - sy) > r ||
          this->At(this->View.Lambda1, x, y) < this->Parameters.MinimumSaliency)
        {
          continue;
        }
        const float v = this->At(this->View.JunctionSaliency, x, y);
        if (v > best)
        {
          best = v;
          bx = x;
          by = y;
        }
      }
    }
    for (std::size_t j = 0; j < result.Junctions.size(); ++j)
    {
      if (std::hypot(result.Junctions[j].X - bx, result.Junctions[j].Y - by) <= r)
      {
        return int(j);
      }
    }
    Junction junction;
    junction.X = bx;
    junction.Y = by;
    junction.Saliency = best;
    result.Junctions.push_back(junction);
    return int(result.Junctions.size() - 1);
  };
  // Adds an edge with its end stops (junction pixels or −1); returns its index.
  const auto addEdge = [&](TracedEdge edge, const int stops[4])
  {
    const int id = int(result.Edges.size());
    if (stops[0] >= 0)
    {
      edge.StartJunction = junctionAt(stops[0], stops[1]);
      result.Junctions[edge.StartJunction].Edges.push_back(id);
    }
    if (stops[2] >= 0)
    {
      edge.EndJunction = junctionAt(stops[2], stops[3]);
      result.Junctions[edge.EndJunction].Edges.push_back(id);
    }
    result.Edges.push_back(std::move(edge));
    return id;
  };
  // Snaps seed s; false (and the seed refused) when the click is refused.
  const auto snap = [&](std::size_t s, int* cx, int* cy)
  {
    SeedResult& seed = result.Seeds[s];
    const double x = xy[2 * s], y = xy[2 * s + 1];
    if (!this->FindEdge(x, y, cx, cy, &seed.Reason))
    {
      const bool outside = !std::isfinite(x) || !std::isfinite(y) || x < -0.5 || y < -0.5 ||
        x >= this->View.Width - 0.5 || y >= this->View.Height - 0.5;
      seed.Status = outside ? SeedStatus::OutsideImage : SeedStatus::NoEdgeNearby;
      return false;
    }
    seed.Status = SeedStatus::Traced;
    seed.CrestX = *cx;
    seed.CrestY = *cy;
    return true;
  };
  const auto tooShort = [&](std::size_t s, int cx, int cy)
  {
    SeedResult& seed = result.Seeds[s];
    seed.Status = SeedStatus::TooShort;
    seed.Reason = "the crest at (" + std::to_string(cx) + ", " + std::to_string(cy) +
      ") is a single pixel between junctions: no edge to trace there";
  };

  // The seeds of each curve id, in order (a curve is traced at its first seed, below).
  std::map<int, std::vector<std::size_t>> curves;
  for (std::size_t s = 0; s < result.Seeds.size(); ++s)
  {
    const int id = curveIds.empty() ? -1 : curveIds[s];
    if (id >= 0)
    {
      curves[id].push_back(s);
    }
  }
  std::vector<bool> done(result.Seeds.size(), false);
  for (std::size_t s = 0; s < result.Seeds.size(); ++s)
  {
    if (done[s])
    {
      continue;
    }
    const int id = curveIds.empty() ? -1 : curveIds[s];
    // A curve of one click is traced as a lone seed: it shares its edge with equal one-click edges
    // (so that two curves clicked on one edge are seen as such downstream).
    if (id >= 0 && curves[id].size() > 1)
    {
      // The whole curve now (at its first seed), so that edges keep the order of first seeds.
      const std::vector<std::size_t>& members = curves[id];
      for (std::size_t m : members)
      {
        done[m] = true;
      }
      const int edge = this->TraceCurve(members, xy, result, snap, tooShort, addEdge);
      for (std::size_t m : members)
      {
        SeedResult& seed = result.Seeds[m];
        if (seed.Status == SeedStatus::Traced && edge < 0)
        {
          tooShort(m, seed.CrestX, seed.CrestY);
        }
        else if (seed.Status == SeedStatus::Traced)
        {
          seed.Edge = edge;
        }
      }
      continue;
    }
    done[s] = true;
    int cx, cy;
    if (!snap(s, &cx, &cy))
    {
      continue;
    }
    SeedResult& seed = result.Seeds[s];
    const auto known = owner.find(Key(cx, cy));
    if (known != owner.end())
    {
      seed.Edge = known->second;
      continue;
    }
    int stops[4];
    TracedEdge edge = this->TraceClick(xy[2 * s], xy[2 * s + 1], &cx, &cy, stops);
    if (edge.Points.size() < 2)
    {
      tooShort(s, cx, cy);
      continue;
    }
    seed.CrestX = cx;
    seed.CrestY = cy;
    int same = -1;
    for (std::size_t e = 0; e < result.Edges.size() && same < 0; ++e)
    {
      const TracedEdge& other = result.Edges[e];
      if (other.Points.size() == edge.Points.size() && other.Closed == edge.Closed &&
        other.Points.front().X == edge.Points.front().X &&
        other.Points.front().Y == edge.Points.front().Y &&
        other.Points.back().X == edge.Points.back().X &&
        other.Points.back().Y == edge.Points.back().Y)
      {
        same = int(e);
      }
    }
    if (same < 0)
    {
      for (const EdgePoint& q : edge.Points)
      {
        owner.emplace(Key(q.X, q.Y), int(result.Edges.size()));
      }
      same = addEdge(std::move(edge), stops);
    }
    seed.Edge = same;
  }
  return result;
}

template <typename Snap, typename TooShort, typename AddEdge>
int EdgeTracer::TraceCurve(const std::vector<std::size_t>& members, const std::vector<double>& xy,
  TraceResult& result, Snap& snap, TooShort& tooShort, AddEdge& addEdge) const
{
  std::vector<Pixel> chain;
  bool closed = false;
  int stops[4] = { -1, -1, -1, -1 };
  if (this->Parameters.EndsAtClicks)
  {
    // The live wire: the curve runs from its first click to its last along the minimal paths
    // between consecutive clicks, nothing grown past them; it is closed when the last click
    // snaps within two pixels of the first.
    std::vector<Pixel> clicks;
    std::size_t s = members[0]; // the first seed that snapped
    for (std::size_t m : members)
    {
      int cx, cy;
      if (snap(m, &cx, &cy))
      {
        s = clicks.empty() ? m : s;
        clicks.emplace_back(cx, cy);
      }
    }
    if (clicks.size() == 1)
    {
      int first[4];
      int cx = clicks[0].first, cy = clicks[0].second;
      const TracedEdge edge = this->TraceClick(xy[2 * s], xy[2 * s + 1], &cx, &cy, first);
      if (edge.Points.size() < 2)
      {
        tooShort(s, cx, cy);
        return -1;
      }
      return addEdge(edge, first);
    }
    if (clicks.empty())
    {
      return -1;
    }
    const bool loop = clicks.size() >= 3 &&
      std::abs(clicks.back().first - clicks.front().first) <= 2 &&
      std::abs(clicks.back().second - clicks.front().second) <= 2;
    if (loop)
    {
      clicks.back() = clicks.front();
    }
    for (std::size_t k = 0; k + 1 < clicks.size(); ++k)
    {
      const std::vector<Pixel> path = this->MinimalPath(
        clicks[k].first, clicks[k].second, clicks[k + 1].first, clicks[k + 1].second);
      for (std::size_t i = (k == 0 ? 0 : 1); i < path.size(); ++i)
      {
        if (loop && k + 2 == clicks.size() && i + 1 == path.size())
        {
          break; // the first pixel again
        }
        chain.push_back(path[i]);
      }
    }
    LoopErase(chain);
    if (chain.size() > std::size_t(this->Parameters.MaximumLength))
    {
      chain.resize(std::size_t(this->Parameters.MaximumLength));
    }
    if (chain.size() < 2)
    {
      return -1;
    }
    const bool round = loop && chain.size() >= MinimumLoop &&
      std::abs(chain.back().first - chain.front().first) <= 1 &&
      std::abs(chain.back().second - chain.front().second) <= 1;
    return addEdge(this->FromChain(chain, round), stops);
  }
  for (std::size_t s : members)
  {
    int cx, cy;
    if (!snap(s, &cx, &cy))
    {
      continue;
    }
    if (chain.empty())
    {
      int first[4];
      const TracedEdge edge = this->TraceClick(xy[2 * s], xy[2 * s + 1], &cx, &cy, first);
      result.Seeds[s].CrestX = cx;
      result.Seeds[s].CrestY = cy;
      if (edge.Points.size() < 2)
      {
        tooShort(s, cx, cy);
        continue;
      }
      for (const EdgePoint& q : edge.Points)
      {
        chain.emplace_back(q.X, q.Y);
      }
      closed = edge.Closed;
      std::copy(first, first + 4, stops);
      continue;
    }
    // On the chain already (within two pixels): nothing to add.
    bool on = false;
    for (const Pixel& q : chain)
    {
      if (std::abs(q.first - cx) <= 2 && std::abs(q.second - cy) <= 2)
      {
        on = true;
        break;
      }
    }
    if (on)
    {
      continue;
    }
    // Joined to the nearer end by the minimal path, then grown on past the click.
    const bool atBack =
      std::hypot(double(chain.back().first - cx), double(chain.back().second - cy)) <=
      std::hypot(double(chain.front().first - cx), double(chain.front().second - cy));
    if (!atBack)
    {
      std::reverse(chain.begin(), chain.end());
      std::swap(stops[0], stops[2]);
      std::swap(stops[1], stops[3]);
    }
    // the path may not run over the chain (it would double back over it)
    std::unordered_set<std::int64_t> avoided;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
    {
      avoided.insert(Key(chain[k].first, chain[k].second));
    }
    const std::vector<Pixel> path =
      this->MinimalPathAvoiding(chain.back().first, chain.back().second, cx, cy, &avoided);
    if (path.size() >= 2)
    {
      chain.insert(chain.end(), path.begin() + 1, path.end());
      const std::size_t back = std::min<std::size_t>(6, chain.size() - 1);
      const Pixel& before = chain[chain.size() - 1 - back];
      double dx = cx - before.first, dy = cy - before.second;
      const double length = std::hypot(dx, dy);
      dx = length > 0 ? dx / length : 1.0;
      dy = length > 0 ? dy / length : 0.0;
      std::unordered_set<std::int64_t> visited;
      for (const Pixel& q : chain)
      {
        visited.insert(Key(q.first, q.second));
      }
      const Growth on = GrowChain(
        *this, this->View, this->Parameters, cx, cy, dx, dy, visited, -1, -1, chain.size());
      chain.insert(chain.end(), on.Pixels.begin(), on.Pixels.end());
      stops[2] = on.End.AtJunction ? on.End.X : -1;
      stops[3] = on.End.AtJunction ? on.End.Y : -1;
    }
    if (!atBack)
    {
      std::reverse(chain.begin(), chain.end());
      std::swap(stops[0], stops[2]);
      std::swap(stops[1], stops[3]);
    }
    closed = false;
  }
  if (chain.size() < 2)
  {
    return -1;
  }
  if (chain.size() > std::size_t(this->Parameters.MaximumLength))
  {
    chain.resize(std::size_t(this->Parameters.MaximumLength)); // joins can go past it
    closed = false;
    stops[2] = stops[3] = -1;
  }
  if (!closed && chain.size() >= MinimumLoop &&
    std::abs(chain.front().first - chain.back().first) <= 1 &&
    std::abs(chain.front().second - chain.back().second) <= 1)
  {
    closed = true;
  }
  if (closed)
  {
    std::fill(stops, stops + 4, -1);
  }
  return addEdge(this->FromChain(chain, closed), stops);
}

} // namespace monocle
