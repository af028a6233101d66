// SPDX-License-Identifier: BSD-3-Clause
// §3.1.1–3.1.2 and beyond — the fit's knots: dominant points (Douglas–Peucker), knot densities
// (dominant points, a pilot fit), their equidistribution, and open (clamped) or closed
// (periodic) knot vectors from breakpoints. The contract is in NurbsCurve.h.
#include "NurbsCurve.h"
#include "NurbsFitDetail.h"

#include <algorithm>
#include <cmath>

namespace monocle
{
namespace nurbs_detail
{

/// Douglas–Peucker in double precision with the distance to the segment (not its line), so the
/// kept points' polyline is within `tolerance` of every dropped point and, by the continuity of
/// the projection onto each chord, every chord point is within it of the chain's own polyline
/// too: a two-sided bound. Closed chains are split at point 0 and the point farthest from it.
/// Returns the kept indices (ascending) and, in *error, the largest distance of a dropped point.
std::vector<int> DouglasPeucker(const Chain& c, bool closed, double tolerance, double* error)
{
  const int n = c.Size();
  std::vector<char> keep(n, 0);
  *error = 0;
  const auto segment2 = [&](int a, int b, int k)
  {
    const double ax = c.X[a], ay = c.Y[a];
    const double dx = c.X[b] - ax, dy = c.Y[b] - ay;
    const double l2 = dx * dx + dy * dy;
    const double t =
      l2 > 0 ? std::min(1.0, std::max(0.0, ((c.X[k] - ax) * dx + (c.Y[k] - ay) * dy) / l2)) : 0;
    const double ex = c.X[k] - ax - t * dx, ey = c.Y[k] - ay - t * dy;
    return ex * ex + ey * ey;
  };
  std::vector<std::pair<int, int>> stack; // index ranges [a, b]; b may be n (point 0 again)
  const auto at = [&](int k) { return k == n ? 0 : k; };
  keep[0] = 1;
  if (closed)
  {
    int far = 1;
    double farthest = -1;
    for (int k = 1; k < n; ++k)
    {
      const double d2 =
        (c.X[k] - c.X[0]) * (c.X[k] - c.X[0]) + (c.Y[k] - c.Y[0]) * (c.Y[k] - c.Y[0]);
      if (d2 > farthest)
      {
        farthest = d2;
        far = k;
      }
    }
    keep[far] = 1;
    stack.emplace_back(0, far);
    stack.emplace_back(far, n);
  }
  else
  {
    keep[n - 1] = 1;
    stack.emplace_back(0, n - 1);
  }
  const double tolerance2 = tolerance * tolerance;
  while (!stack.empty())
  {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    int split = -1;
    for (int k = a + 1; k < b; ++k)
    {
      const double d2 = segment2(a, at(b), k);
      if (d2 > worst)
      {
        worst = d2;
        split = k;
      }
    }
    if (split < 0)
    {
      continue;
    }
    if (worst > tolerance2)
    {
      keep[split] = 1;
      stack.emplace_back(a, split);
      stack.emplace_back(split, b);
    }
    else
    {
      *error = std::max(*error, std::sqrt(worst));
    }
  }
  std::vector<int> kept;
  for (int k = 0; k < n; ++k)
  {
    if (keep[k])
    {
      kept.push_back(k);
    }
  }
  return kept;
}

/// Breakpoints of `spans` knot spans on [0, 1] (open: the interior ones, spans − 1 of them;
/// closed: spans of them, the first at 0) equidistributing a piecewise-constant knot density
/// (density[k] on [q_k, q_{k+1}], q ascending from 0 to 1).
std::vector<double> Equidistribute(
  const std::vector<double>& q, const std::vector<double>& density, bool closed, int spans)
{
  const int sides = int(density.size());
  std::vector<double> G(sides + 1, 0.0);
  for (int k = 0; k < sides; ++k)
  {
    G[k + 1] = G[k] + density[k] * (q[k + 1] - q[k]);
  }
  std::vector<double> breakpoints;
  int side = 0;
  for (int m = closed ? 0 : 1; m < spans; ++m)
  {
    const double target = G[sides] * m / spans;
    while (side + 1 < sides && G[side + 1] < target)
    {
      ++side;
    }
    const double width = G[side + 1] - G[side];
    const double t = width > 0 ? std::min(1.0, std::max(0.0, (target - G[side]) / width)) : 0;
    breakpoints.push_back(q[side] + t * (q[side + 1] - q[side]));
  }
  return breakpoints;
}

/// Smooths a density over neighbouring sides (a log average, ¼ ½ ¼), so that spans change
/// length gradually, and floors it at 2 % of its mean (a straight run still gets spans).
void SmoothDensity(std::vector<double>* density, bool closed)
{
  std::vector<double>& d = *density;
  const int sides = int(d.size());
  double mean = 0;
  for (double v : d)
  {
    mean += v / sides;
  }
  std::vector<double> logs(sides);
  for (int k = 0; k < sides; ++k)
  {
    logs[k] = std::log(std::max(d[k], 0.02 * mean + 1e-300));
  }
  for (int k = 0; k < sides; ++k)
  {
    const int before = k > 0 ? k - 1 : (closed ? sides - 1 : k);
    const int after = k + 1 < sides ? k + 1 : (closed ? 0 : k);
    d[k] = std::exp(0.25 * logs[before] + 0.5 * logs[k] + 0.25 * logs[after]);
  }
}

/// The knot density of the dominant points (the kept points of Douglas–Peucker at the
/// tolerance, at parameters q, ascending in [0, 1), 0 and 1 added): a polygon at tolerance t has
/// sides L ∝ κ^{−1/2}, and an order-d spline span within t is about κ^{−(d−1)/d} long on an arc,
/// so the density on a side of length L is L^{−2(d−1)/d} (order 2: one span per side, the
/// polygon itself).
std::vector<double> DominantDensity(std::vector<double>* q, int order, bool closed)
{
  if (q->empty() || q->front() > 0)
  {
    q->insert(q->begin(), 0.0);
  }
  if (q->back() < 1)
  {
    q->push_back(1.0);
  }
  const int sides = int(q->size()) - 1;
  const double beta = 2.0 * (order - 1) / order;
  std::vector<double> density(sides);
  for (int k = 0; k < sides; ++k)
  {
    density[k] = std::pow(std::max((*q)[k + 1] - (*q)[k], 1e-9), -beta);
  }
  SmoothDensity(&density, closed);
  return density;
}

/// The knot density of a pilot fit of order ≥ 3 (Piegl and Tiller's error-bounded approximation
/// puts knots where the curve's higher derivatives are large: an order-d span of length h is
/// within about h^d |C^(d)| of a smooth curve): |C'''| per span from the jumps of C'' at its
/// knots over the spans' length, density |C'''|^(1/3), on the pilot's own spans.
std::vector<double> PilotDensity(const NurbsCurve& pilot, bool closed, std::vector<double>* q)
{
  const std::vector<double>& U = pilot.GetKnots();
  const int p = pilot.GetOrder() - 1;
  const int spans =
    closed ? pilot.GetNumberOfControlPoints() - p : pilot.GetNumberOfControlPoints() - p;
  q->clear();
  std::vector<double> second(2 * std::size_t(spans));
  for (int j = 0; j < spans; ++j)
  {
    const double a = U[std::size_t(p + j)], b = U[std::size_t(p + j + 1)];
    q->push_back(a);
    double d[6];
    pilot.Evaluate(0.5 * (a + b), 2, d);
    second[2 * j] = d[4];
    second[2 * j + 1] = d[5];
  }
  q->push_back(U[std::size_t(p + spans)]);
  // the jump at the knot between spans j − 1 and j, over the mean of their lengths
  std::vector<double> jump(std::size_t(spans) + 1, 0.0);
  for (int j = 0; j <= spans; ++j)
  {
    int before = j - 1, after = j;
    if (closed)
    {
      before = (before + spans) % spans;
      after %= spans;
    }
    else if (before < 0 || after >= spans)
    {
      continue;
    }
    const double h = 0.5 * ((*q)[before + 1] - (*q)[before] + (*q)[after + 1] - (*q)[after]);
    jump[j] = std::hypot(second[2 * after] - second[2 * before],
                second[2 * after + 1] - second[2 * before + 1]) /
      std::max(h, 1e-12);
  }
  if (!closed && spans > 1)
  {
    jump[0] = jump[1];
    jump[spans] = jump[spans - 1];
  }
  std::vector<double> density(spans);
  for (int j = 0; j < spans; ++j)
  {
    density[j] = std::cbrt(0.5 * (jump[j] + jump[j + 1]));
  }
  SmoothDensity(&density, closed);
  return density;
}

/// The knot vector of N distinct control points from breakpoints (see DensityBreakpoints):
/// open: clamped, d zeros, the interior breakpoints, d ones; closed: periodic,
/// u_k = τ_{(k−p) mod N} + ⌊(k−p)/N⌋ for k = 0 … N + 2p, so u_{k+N} = u_k + 1 and the curve has
/// no seam at u_p = τ_0 = 0.
std::vector<double> KnotsFromBreakpoints(const std::vector<double>& tau, int order, bool closed)
{
  const int p = order - 1;
  std::vector<double> knots;
  if (closed)
  {
    const int N = int(tau.size());
    for (int k = 0; k <= N + 2 * p; ++k)
    {
      const int i = k - p;
      const int wrap = i >= 0 ? i / N : -((-i + N - 1) / N);
      knots.push_back(tau[std::size_t(i - wrap * N)] + wrap);
    }
  }
  else
  {
    knots.assign(order, 0.0);
    knots.insert(knots.end(), tau.begin(), tau.end());
    knots.insert(knots.end(), order, 1.0);
  }
  return knots;
}
} // namespace nurbs_detail
} // namespace monocle
