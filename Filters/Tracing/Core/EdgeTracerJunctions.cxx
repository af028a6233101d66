// SPDX-License-Identifier: BSD-3-Clause
// §2.3 — seeds, curves and junctions: each click snapped (§2.2) and traced, equal edges shared,
// the clicks of one curve joined into one edge (beyond the paper: grown past each click, or with
// EndsAtClicks the live wire between them), and the junctions where edges stop. The contract is
// in EdgeTracer.h.
#include "EdgeTracer.h"

#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace monocle
{
using namespace tracing;

namespace
{
// Seeds are x y pairs, with one curve id each or none.
void CheckSeeds(const std::vector<double>& xy, const std::vector<int>& curveIds)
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
}

// The junction a stop at (sx, sy) names: the JunctionSaliency maximum on salient pixels within
// JunctionRadius, one of those found already when it lies within JunctionRadius of it.
int JunctionAt(
  const SaliencyView& view, const EdgeTracerParameters& p, TraceResult& result, int sx, int sy)
{
  const double r = p.JunctionRadius;
  // Refine: the JunctionSaliency maximum on salient pixels within JunctionRadius.
  int bx = sx, by = sy;
  float best = -1;
  const int ri = int(std::ceil(r));
  for (int y = sy - ri; y <= sy + ri; ++y)
  {
    for (int x = sx - ri; x <= sx + ri; ++x)
    {
      if (x < 0 || y < 0 || x >= view.Width || y >= view.Height || std::hypot(x - sx, y - sy) > r ||
        view.Lambda1[std::size_t(y) * view.Width + x] < p.MinimumSaliency)
      {
        continue;
      }
      const float v = view.JunctionSaliency[std::size_t(y) * view.Width + x];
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
}

// The edge already traced that equals `edge` (same length, closure and ends), or −1.
int SameEdge(const std::vector<TracedEdge>& edges, const TracedEdge& edge)
{
  int same = -1;
  for (std::size_t e = 0; e < edges.size() && same < 0; ++e)
  {
    const TracedEdge& other = edges[e];
    if (other.Points.size() == edge.Points.size() && other.Closed == edge.Closed &&
      other.Points.front().X == edge.Points.front().X &&
      other.Points.front().Y == edge.Points.front().Y &&
      other.Points.back().X == edge.Points.back().X &&
      other.Points.back().Y == edge.Points.back().Y)
    {
      same = int(e);
    }
  }
  return same;
}

// The seeds of each curve id, in order.
std::map<int, std::vector<std::size_t>> CurveSeeds(const std::vector<int>& curveIds)
{
  std::map<int, std::vector<std::size_t>> curves;
  for (std::size_t s = 0; s < curveIds.size(); ++s)
  {
    const int id = curveIds[s];
    if (id >= 0)
    {
      curves[id].push_back(s);
    }
  }
  return curves;
}

// The live wire's chain: the minimal paths between consecutive clicks, joined and loop-erased,
// at most `maximumLength` pixels; `loop` when the last click snapped within two pixels of the
// first (it is then the first).
std::vector<Pixel> JoinClicks(
  const EdgeTracer& tracer, std::vector<Pixel> clicks, std::size_t maximumLength, bool* loop)
{
  std::vector<Pixel> chain;
  *loop = clicks.size() >= 3 && std::abs(clicks.back().first - clicks.front().first) <= 2 &&
    std::abs(clicks.back().second - clicks.front().second) <= 2;
  if (*loop)
  {
    clicks.back() = clicks.front();
  }
  for (std::size_t k = 0; k + 1 < clicks.size(); ++k)
  {
    const std::vector<Pixel> path = tracer.MinimalPath(
      clicks[k].first, clicks[k].second, clicks[k + 1].first, clicks[k + 1].second);
    for (std::size_t i = (k == 0 ? 0 : 1); i < path.size(); ++i)
    {
      if (*loop && k + 2 == clicks.size() && i + 1 == path.size())
      {
        break; // the first pixel again
      }
      chain.push_back(path[i]);
    }
  }
  LoopErase(chain);
  if (chain.size() > maximumLength)
  {
    chain.resize(maximumLength);
  }
  return chain;
}

// Whether (cx, cy) is on the chain already (within two pixels).
bool OnChain(const std::vector<Pixel>& chain, int cx, int cy)
{
  for (const Pixel& q : chain)
  {
    if (std::abs(q.first - cx) <= 2 && std::abs(q.second - cy) <= 2)
    {
      return true;
    }
  }
  return false;
}

// The chain the other way round, its end stops swapped.
void Reverse(std::vector<Pixel>& chain, int stops[4])
{
  std::reverse(chain.begin(), chain.end());
  std::swap(stops[0], stops[2]);
  std::swap(stops[1], stops[3]);
}

// The minimal path from the chain's back to a click (cx, cy) joined to it, then the chain grown
// on past the click along its course over the last six pixels; the end stop is the growth's.
void GrowPastClick(const EdgeTracer& tracer, const SaliencyView& view,
  const EdgeTracerParameters& p, const std::vector<Pixel>& path, int cx, int cy,
  std::vector<Pixel>& chain, int stops[4])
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
  const Growth on = GrowChain(tracer, view, p, cx, cy, dx, dy, visited, -1, -1, chain.size());
  chain.insert(chain.end(), on.Pixels.begin(), on.Pixels.end());
  stops[2] = on.End.AtJunction ? on.End.X : -1;
  stops[3] = on.End.AtJunction ? on.End.Y : -1;
}

// A later click of a curve that found no crest (NoEdgeNearby) as a waypoint: the click's own
// pixel, the seed then counted as traced there. False for a click outside the image (or one
// refused for another reason), which stays refused.
bool AsWaypoint(SeedResult& seed, double x, double y, int width, int height, int* cx, int* cy)
{
  if (seed.Status != SeedStatus::NoEdgeNearby || !std::isfinite(x) || !std::isfinite(y))
  {
    return false;
  }
  *cx = std::clamp(int(std::lround(x)), 0, width - 1);
  *cy = std::clamp(int(std::lround(y)), 0, height - 1);
  seed.Status = SeedStatus::Traced;
  seed.Reason.clear();
  seed.CrestX = *cx;
  seed.CrestY = *cy;
  return true;
}

// Distance from (x, y) to the nearest chain pixel centre.
double DistanceToChain(const std::vector<Pixel>& chain, double x, double y)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Pixel& q : chain)
  {
    best = std::min(best, std::hypot(q.first - x, q.second - y));
  }
  return best;
}

// A later click whose crest pixel is the curve already. A person clicks again beside a curve
// because the curve misses the edge there (it took a parallel crest, cut a corner, or the edge
// has no crest of its own there): the curve is to pass the click, a waypoint at the click's own
// pixel when the click lies more than BesideClick pixels from the curve (on BSDS500's human edges
// this takes the edges not traced after six clicks from 21 % to 12 %; a crest pixel off the curve
// near the click instead changed nothing). False when the click is on the curve: nothing to add.
constexpr double BesideClick = 3.0;
bool BesideChain(
  const std::vector<Pixel>& chain, double x, double y, int width, int height, int* cx, int* cy)
{
  if (DistanceToChain(chain, x, y) <= BesideClick)
  {
    return false;
  }
  *cx = std::clamp(int(std::lround(x)), 0, width - 1);
  *cy = std::clamp(int(std::lround(y)), 0, height - 1);
  return true;
}

// A curve's chain of several clicks cut to MaximumLength (the joins can go past it), closed when
// its ends meet; a closed curve has no end stops.
void FinishCurve(std::vector<Pixel>& chain, std::size_t maximumLength, bool& closed, int stops[4])
{
  if (chain.size() > maximumLength)
  {
    chain.resize(maximumLength); // joins can go past it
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
}
// Adds an edge with its end stops (junction pixels or −1) to the result, each stop's junction
// naming it; returns its index.
int AddEdge(const SaliencyView& view, const EdgeTracerParameters& p, TraceResult& result,
  TracedEdge edge, const int stops[4])
{
  const int id = int(result.Edges.size());
  if (stops[0] >= 0)
  {
    edge.StartJunction = JunctionAt(view, p, result, stops[0], stops[1]);
    result.Junctions[edge.StartJunction].Edges.push_back(id);
  }
  if (stops[2] >= 0)
  {
    edge.EndJunction = JunctionAt(view, p, result, stops[2], stops[3]);
    result.Junctions[edge.EndJunction].Edges.push_back(id);
  }
  result.Edges.push_back(std::move(edge));
  return id;
}

// A seed whose crest (cx, cy) is a single pixel between junctions.
void MarkTooShort(SeedResult& seed, int cx, int cy)
{
  seed.Status = SeedStatus::TooShort;
  seed.Reason = "the crest at (" + std::to_string(cx) + ", " + std::to_string(cy) +
    ") is a single pixel between junctions: no edge to trace there";
}

// The seeds of a curve traced as one edge (−1: none): each snapped seed names it, or is too short
// when there is none.
void SetCurveEdge(TraceResult& result, const std::vector<std::size_t>& members, int edge)
{
  for (std::size_t m : members)
  {
    SeedResult& seed = result.Seeds[m];
    if (seed.Status == SeedStatus::Traced && edge < 0)
    {
      MarkTooShort(seed, seed.CrestX, seed.CrestY);
    }
    else if (seed.Status == SeedStatus::Traced)
    {
      seed.Edge = edge;
    }
  }
}
} // namespace

// The live wire: the curve runs from its first click to its last along the minimal paths
// between consecutive clicks, nothing grown past them; it is closed when the last click
// snaps within two pixels of the first.
template <typename Snap, typename TooShort, typename AddEdge>
int EdgeTracer::TraceLiveWire(const std::vector<std::size_t>& members,
  const std::vector<double>& xy, TraceResult& result, Snap& snap, TooShort& tooShort,
  AddEdge& addEdge) const
{
  const int stops[4] = { -1, -1, -1, -1 };
  std::vector<Pixel> clicks;
  // refused clicks (and why), waypoints once one click of the curve has snapped
  std::vector<std::pair<std::size_t, std::string>> waypoints;
  std::size_t s = members[0]; // the first seed that snapped
  bool snapped = false;
  for (std::size_t m : members)
  {
    int cx, cy;
    if (snap(m, &cx, &cy))
    {
      s = snapped ? s : m;
      snapped = true;
      clicks.emplace_back(cx, cy);
    }
    else
    {
      std::string why = result.Seeds[m].Reason;
      if (AsWaypoint(result.Seeds[m], xy[2 * m], xy[2 * m + 1], this->View.Width, this->View.Height,
            &cx, &cy))
      {
        waypoints.emplace_back(m, std::move(why));
        clicks.emplace_back(cx, cy);
      }
    }
  }
  if (!snapped)
  {
    for (auto& [m, why] : waypoints) // no crest near any click: the curve is refused
    {
      result.Seeds[m].Status = SeedStatus::NoEdgeNearby;
      result.Seeds[m].Reason = std::move(why);
      result.Seeds[m].CrestX = result.Seeds[m].CrestY = -1;
    }
    return -1;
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
  bool loop = false;
  const std::vector<Pixel> chain =
    JoinClicks(*this, clicks, std::size_t(this->Parameters.MaximumLength), &loop);
  if (chain.size() < 2)
  {
    return -1;
  }
  const bool round = loop && chain.size() >= MinimumLoop &&
    std::abs(chain.back().first - chain.front().first) <= 1 &&
    std::abs(chain.back().second - chain.front().second) <= 1;
  return addEdge(this->FromChain(chain, round), stops);
}

// Joined to the nearer end by the minimal path, then grown on past the click (the chain keeps
// its direction and its stops).
void EdgeTracer::JoinClickToChain(std::vector<Pixel>& chain, int stops[4], int cx, int cy) const
{
  const bool atBack =
    std::hypot(double(chain.back().first - cx), double(chain.back().second - cy)) <=
    std::hypot(double(chain.front().first - cx), double(chain.front().second - cy));
  if (!atBack)
  {
    Reverse(chain, stops);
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
    GrowPastClick(*this, this->View, this->Parameters, path, cx, cy, chain, stops);
  }
  if (!atBack)
  {
    Reverse(chain, stops);
  }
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
    return this->TraceLiveWire(members, xy, result, snap, tooShort, addEdge);
  }
  for (std::size_t s : members)
  {
    int cx, cy;
    if (!snap(s, &cx, &cy) &&
      (chain.empty() ||
        !AsWaypoint(result.Seeds[s], xy[2 * s], xy[2 * s + 1], this->View.Width, this->View.Height,
          &cx, &cy)))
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
    // A crest pixel on the chain already (within two pixels): the click is beside the curve or
    // on it.
    if (OnChain(chain, cx, cy))
    {
      if (!BesideChain(
            chain, xy[2 * s], xy[2 * s + 1], this->View.Width, this->View.Height, &cx, &cy))
      {
        continue;
      }
      result.Seeds[s].CrestX = cx;
      result.Seeds[s].CrestY = cy;
    }
    this->JoinClickToChain(chain, stops, cx, cy);
    closed = false;
  }
  if (chain.size() < 2)
  {
    return -1;
  }
  FinishCurve(chain, std::size_t(this->Parameters.MaximumLength), closed, stops);
  return addEdge(this->FromChain(chain, closed), stops);
}

TraceResult EdgeTracer::TraceSeeds(const std::vector<double>& xy) const
{
  return this->TraceSeeds(xy, {});
}

TraceResult EdgeTracer::TraceSeeds(
  const std::vector<double>& xy, const std::vector<int>& curveIds) const
{
  CheckSeeds(xy, curveIds);
  TraceResult result;
  result.Seeds.resize(xy.size() / 2);
  std::unordered_map<std::int64_t, int> owner; // crest pixel -> one-click edge
  const auto addEdge = [&](TracedEdge edge, const int stops[4])
  { return AddEdge(this->View, this->Parameters, result, std::move(edge), stops); };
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
  { MarkTooShort(result.Seeds[s], cx, cy); };

  // The seeds of each curve id, in order (a curve is traced at its first seed, below).
  std::map<int, std::vector<std::size_t>> curves = CurveSeeds(curveIds);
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
      SetCurveEdge(result, members, edge);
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
    int same = SameEdge(result.Edges, edge);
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

} // namespace monocle
