// SPDX-License-Identifier: BSD-3-Clause
// §2.3 — an edge from one crest pixel: grown both ways (EdgeTracerGrowth.cxx), then put in a
// canonical form so that every crest pixel of an edge traces the same edge; and the edge a click
// traces (TraceClick). The contract is in EdgeTracer.h.
#include "EdgeTracer.h"

#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>

namespace monocle
{
using namespace tracing;

namespace
{
// The Orientation map's tangent at a pixel.
void TangentAt(const SaliencyView& view, int px, int py, double* tx, double* ty)
{
  const double theta = view.Orientation[std::size_t(py) * view.Width + px];
  *tx = std::cos(theta);
  *ty = std::sin(theta);
}

// The course of the chain from its end `front` (or back) inwards, over six pixels.
void Inwards(
  const std::vector<Pixel>& chain, const SaliencyView& view, bool front, double* dx, double* dy)
{
  const Pixel& start = front ? chain.front() : chain.back();
  const std::size_t ahead = std::min<std::size_t>(6, chain.size() - 1);
  const Pixel& towards = front ? chain[ahead] : chain[chain.size() - 1 - ahead];
  *dx = towards.first - start.first;
  *dy = towards.second - start.second;
  if (*dx == 0 && *dy == 0)
  {
    TangentAt(view, start.first, start.second, dx, dy);
  }
}

// The canonical form with crossings (BridgeLength > 0) of an open chain: made maximal by growing
// it again from each end in turn, towards the other, while that lengthens it (a crossing is
// judged on the course so far, so growth from an end can reach past where the growth that found
// the end stopped); then it runs from its smallest end, and what stops each end is found.
void MakeMaximal(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  std::vector<Pixel>& chain, bool& closed, Stop& startStop, Stop& endStop)
{
  bool fromFront = !Smaller(chain.back(), chain.front());
  for (int iteration = 0, quiet = 0; iteration < 8 && quiet < 2; ++iteration)
  {
    const Pixel start = fromFront ? chain.front() : chain.back();
    double dx, dy;
    Inwards(chain, view, fromFront, &dx, &dy);
    std::unordered_set<std::int64_t> seen{ Key(start.first, start.second) };
    Growth again = GrowChain(
      tracer, view, p, start.first, start.second, dx, dy, seen, start.first, start.second, 1);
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
      Inwards(chain, view, end == 0, &dx, &dy);
      std::unordered_set<std::int64_t> behind(all);
      const Growth beyond = GrowChain(tracer, view, p, start.first, start.second, -dx, -dy, behind,
        start.first, start.second, std::size_t(std::max(0, p.MaximumLength - 3)));
      (end == 0 ? startStop : endStop) = beyond.End.AtJunction ? beyond.End : Stop();
    }
  }
}

// The canonical form without crossings (and of a closed chain): re-traced from the smallest end
// (open) or pixel (closed) until stable.
void Retrace(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  std::vector<Pixel>& chain, bool& closed, Stop& startStop, Stop& endStop)
{
  for (int iteration = 0; iteration < 4; ++iteration)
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
        TangentAt(view, start.first, start.second, &dx, &dy);
      }
    }
    std::unordered_set<std::int64_t> seen{ Key(start.first, start.second) };
    Growth again = GrowChain(
      tracer, view, p, start.first, start.second, dx, dy, seen, start.first, start.second, 1);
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
    Growth beyond = GrowChain(tracer, view, p, start.first, start.second, -dx, -dy, behind,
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
}
} // namespace

TracedEdge EdgeTracer::Trace(int x, int y, int stops[4]) const
{
  if (!this->IsCrest(x, y))
  {
    throw EdgeTracerError("Trace needs a crest pixel; (" + std::to_string(x) + ", " +
      std::to_string(y) + ") is not one (use FindEdge)");
  }
  const EdgeTracerParameters& p = this->Parameters;

  if (p.BridgeLength <= 0 && this->IsBlocked(x, y))
  {
    throw EdgeTracerError("(" + std::to_string(x) + ", " + std::to_string(y) +
      ") is at a junction: an edge starts from one of its own pixels");
  }
  // 1. Grow both ways from the seed.
  std::unordered_set<std::int64_t> visited{ Key(x, y) };
  double tx, ty;
  TangentAt(this->View, x, y, &tx, &ty);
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

  // 2. Canonical form: every crest pixel of the edge traces the same chain.
  Stop startStop, endStop;
  if (p.BridgeLength > 0 && !closed)
  {
    MakeMaximal(*this, this->View, p, chain, closed, startStop, endStop);
  }
  else
  {
    Retrace(*this, this->View, p, chain, closed, startStop, endStop);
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

} // namespace monocle
