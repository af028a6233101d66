// SPDX-License-Identifier: BSD-3-Clause
// §2.3 — an edge from one crest pixel: grown both ways (EdgeTracerGrowth.cxx), then put in a
// canonical form so that every crest pixel of an edge traces the same edge; and the edge a click
// traces (TraceClick). The contract is in EdgeTracer.h.
#include "EdgeTracer.h"

#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace monocle
{
using namespace tracing;

namespace
{
// Rounds of the canonical start (Trace's step 3).
constexpr int CanonicalRounds = 3;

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

// Growth from just beyond the chain's back end that comes back onto it: a connection that growth
// accepts in one direction is accepted in both. Crossings and bends are judged on the course so
// far, so growth can pass from B onto A where growth from A stops before B (measured on BSDS500:
// the trace from an edge's most salient pixel often stopped at a bend that the trace from the
// click had passed the other way). The crest pixels ahead of the end (ExtensionRadius pixels at
// most, within 60° of the chain's course; nearest first) are grown towards the end for at most
// ExtensionSteps steps; the first whose growth enters the chain within three pixels of its end
// and runs on along it for two more pixels joins it: the chain is cut where it entered, and goes
// on with that growth's pixels reversed and the growth from the candidate away from the chain.
// False when none comes back. (Candidates up to BridgeLength away were tried: more edges in two
// clicks, fewer traced points on a boundary; RESULTS.md.)
constexpr double ExtensionRadius = 3.0;
constexpr int ExtensionSteps = 24;
constexpr int ExtensionRounds = 3; // joins per end, and rounds of regrowth and joins
bool ExtendBack(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  std::vector<Pixel>& chain)
{
  if (chain.size() < 4 || p.BridgeLength <= 0)
  {
    return false;
  }
  const Pixel end = chain.back();
  double dx, dy;
  Inwards(chain, view, false, &dx, &dy);
  const double length = std::hypot(dx, dy);
  if (!(length > 0))
  {
    return false;
  }
  dx = -dx / length; // outwards
  dy = -dy / length;
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t k = 0; k < chain.size(); ++k)
  {
    index.emplace(Key(chain[k].first, chain[k].second), k);
  }
  struct Candidate
  {
    double R;
    int X, Y;
  };
  std::vector<Candidate> candidates;
  const int reach = int(std::ceil(ExtensionRadius));
  const double cosine = std::cos(60.0 * M_PI / 180.0);
  for (int oy = -reach; oy <= reach; ++oy)
  {
    for (int ox = -reach; ox <= reach; ++ox)
    {
      const double r = std::hypot(double(ox), double(oy));
      const int x = end.first + ox, y = end.second + oy;
      if (r < 1.5 || r > ExtensionRadius || (ox * dx + oy * dy) / r < cosine ||
        !tracer.IsCrest(x, y) || index.count(Key(x, y)))
      {
        continue;
      }
      candidates.push_back({ r, x, y });
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b) { return a.R < b.R; });
  const std::size_t already = std::size_t(std::max(1, p.MaximumLength - ExtensionSteps));
  for (const Candidate& c : candidates)
  {
    std::unordered_set<std::int64_t> seen{ Key(c.X, c.Y) };
    const Growth back = GrowChain(
      tracer, view, p, c.X, c.Y, end.first - c.X, end.second - c.Y, seen, -1, -1, already);
    std::size_t k = 0;
    while (k < back.Pixels.size() && !index.count(Key(back.Pixels[k].first, back.Pixels[k].second)))
    {
      ++k;
    }
    if (k + 2 >= back.Pixels.size())
    {
      continue;
    }
    const std::size_t hit = index[Key(back.Pixels[k].first, back.Pixels[k].second)];
    const auto at = [&](std::size_t i)
    {
      const auto f = index.find(Key(back.Pixels[i].first, back.Pixels[i].second));
      return f == index.end() ? std::size_t(-1) : f->second;
    };
    if (hit + 3 < chain.size() || at(k + 1) + 1 != hit || at(k + 2) + 2 != hit)
    {
      continue; // not onto the end, or not along the chain
    }
    if (hit + k + 2 > std::size_t(p.MaximumLength))
    {
      continue; // the joined chain would be longer than MaximumLength (found by fuzzing)
    }
    chain.resize(hit + 1);
    for (std::size_t i = k; i-- > 0;)
    {
      chain.push_back(back.Pixels[i]);
    }
    chain.emplace_back(c.X, c.Y);
    std::unordered_set<std::int64_t> visited;
    for (const Pixel& q : chain)
    {
      visited.insert(Key(q.first, q.second));
    }
    const Pixel& before = chain[chain.size() - std::min<std::size_t>(chain.size(), 7)];
    const Growth on = GrowChain(tracer, view, p, c.X, c.Y, c.X - before.first, c.Y - before.second,
      visited, -1, -1, chain.size());
    chain.insert(chain.end(), on.Pixels.begin(), on.Pixels.end());
    return true;
  }
  return false;
}

// Growth again from each end in turn, towards the other, while that lengthens the chain.
void Regrow(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  std::vector<Pixel>& chain, bool& closed)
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
}

// The canonical form with crossings (BridgeLength > 0) of an open chain: made maximal by growing
// it again from each end in turn, towards the other, while that lengthens it (a crossing is
// judged on the course so far, so growth from an end can reach past where the growth that found
// the end stopped), and by the joins of growth from just beyond its ends (ExtendBack), in turn;
// then it runs from its smallest end, and what stops each end is found.
void MakeMaximal(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  std::vector<Pixel>& chain, bool& closed, Stop& startStop, Stop& endStop)
{
  for (int round = 0; round < ExtensionRounds && !closed; ++round)
  {
    Regrow(tracer, view, p, chain, closed);
    bool extended = false;
    for (int end = 0; end < 2 && !closed; ++end)
    {
      for (int k = 0; k < ExtensionRounds && ExtendBack(tracer, view, p, chain); ++k)
      {
        extended = true;
      }
      std::reverse(chain.begin(), chain.end());
    }
    if (!extended)
    {
      break;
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

// The chain grown from crest pixel (x, y) in its canonical form for that start (steps 1 and 2
// of Trace).
void GrowFrom(const EdgeTracer& tracer, const SaliencyView& view, const EdgeTracerParameters& p,
  int x, int y, std::vector<Pixel>& chain, bool& closed, Stop& startStop, Stop& endStop)
{
  // 1. Grow both ways from the seed.
  std::unordered_set<std::int64_t> visited{ Key(x, y) };
  double tx, ty;
  TangentAt(view, x, y, &tx, &ty);
  Growth forward = GrowChain(tracer, view, p, x, y, tx, ty, visited, x, y, 1);
  chain.clear();
  closed = forward.Closed;
  if (closed)
  {
    chain.emplace_back(x, y);
    chain.insert(chain.end(), forward.Pixels.begin(), forward.Pixels.end());
  }
  else
  {
    Growth backward =
      GrowChain(tracer, view, p, x, y, -tx, -ty, visited, x, y, 1 + forward.Pixels.size());
    chain.assign(backward.Pixels.rbegin(), backward.Pixels.rend());
    chain.emplace_back(x, y);
    chain.insert(chain.end(), forward.Pixels.begin(), forward.Pixels.end());
    closed = backward.Closed;
  }

  // 2. Canonical form for this start: made maximal (crossings) or re-traced from its end.
  startStop = endStop = Stop();
  if (p.BridgeLength > 0 && !closed)
  {
    MakeMaximal(tracer, view, p, chain, closed, startStop, endStop);
  }
  else
  {
    Retrace(tracer, view, p, chain, closed, startStop, endStop);
  }
}

// The canonical pixel of a chain: its most salient crest pixel a trace may start from (not at a
// junction without crossings), the smallest in (y, x) on ties; false when it has none.
bool CanonicalPixel(const EdgeTracer& tracer, const SaliencyView& view,
  const EdgeTracerParameters& p, const std::vector<Pixel>& chain, Pixel* canonical)
{
  float best = -1.f;
  for (const Pixel& q : chain)
  {
    const float cs = view.CurveSaliency[std::size_t(q.second) * view.Width + q.first];
    if (cs < best || (cs == best && !Smaller(q, *canonical)) ||
      !tracer.IsCrest(q.first, q.second) ||
      (p.BridgeLength <= 0 && tracer.IsBlocked(q.first, q.second)))
    {
      continue;
    }
    best = cs;
    *canonical = q;
  }
  return best >= 0.f;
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
  std::vector<Pixel> chain;
  bool closed = false;
  Stop startStop, endStop;
  GrowFrom(*this, this->View, p, x, y, chain, closed, startStop, endStop);
  // 3. Canonical start (with crossings): the chain grown again from its most salient crest pixel
  // while that is not where it was grown from (at most CanonicalRounds times), so that clicks
  // whose crest pixels lie on one chain give one chain, bit for bit, and not one that depends on
  // where on the edge they landed (growth judges crossings on the course so far). A re-trace that
  // no longer passes within a pixel of the click's crest pixel (it went another way at a crossing)
  // is not taken: the click's edge is the one through the click.
  Pixel start(x, y);
  for (int round = 0; p.BridgeLength > 0 && round < CanonicalRounds; ++round)
  {
    Pixel canonical = start;
    if (!CanonicalPixel(*this, this->View, p, chain, &canonical) || canonical == start)
    {
      break;
    }
    std::vector<Pixel> again;
    bool closedAgain = false;
    Stop startAgain, endAgain;
    GrowFrom(*this, this->View, p, canonical.first, canonical.second, again, closedAgain,
      startAgain, endAgain);
    if (std::none_of(again.begin(), again.end(),
          [&](const Pixel& q)
          { return std::abs(q.first - x) <= 1 && std::abs(q.second - y) <= 1; }))
    {
      break;
    }
    start = canonical;
    chain.swap(again);
    closed = closedAgain;
    startStop = startAgain;
    endStop = endAgain;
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
