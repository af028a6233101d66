// SPDX-License-Identifier: BSD-3-Clause
// §2.2 — snapping to the crest: the crest, junction and blocking tests on the saliency field, the
// crest pixel a click names (FindEdge, CrestCandidates) and the sub-pixel points of a traced
// chain. The contract is in EdgeTracer.h; following the crest (§2.3) is in EdgeTracerGrowth.cxx
// and EdgeTracerTrace.cxx, seeds and junctions in EdgeTracerJunctions.cxx, the live wire between
// clicks in EdgeTracerLiveWire.cxx.
#include "EdgeTracer.h"

#include "EdgeTracerInternal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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
using namespace tracing;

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

} // namespace monocle
