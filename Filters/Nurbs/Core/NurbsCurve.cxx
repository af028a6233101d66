// SPDX-License-Identifier: BSD-3-Clause
// §3 — the NURBS curve: construction, evaluation, arc length, closest point, line intersection.
// The fit is in NurbsFit.cxx (and NurbsSolve, NurbsTwoSided, NurbsKnots). The contract is in
// NurbsCurve.h.
#include "NurbsCurve.h"

#include "NurbsBasis.h"
#include "Roots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle
{
using namespace nurbs_detail;

NurbsCurve::NurbsCurve(int order, int dimension, std::vector<double> knots,
  std::vector<double> controlPoints, std::vector<double> weights, bool closed)
  : Order(order)
  , Dimension(dimension)
  , Closed(closed)
  , Knots(std::move(knots))
  , ControlPoints(std::move(controlPoints))
  , Weights(std::move(weights))
{
  if (dimension != 2 && dimension != 3)
  {
    throw NurbsError("a NURBS curve has 2 or 3 coordinates, not " + std::to_string(dimension));
  }
  if (this->ControlPoints.size() % dimension)
  {
    throw NurbsError("the control points are not whole points");
  }
  const int n = int(this->ControlPoints.size() / dimension);
  if (this->Weights.empty())
  {
    this->Weights.assign(n, 1.0);
  }
  if (order < 2 || order > MaximumOrder || n < order)
  {
    throw NurbsError("the order must be in [2, " + std::to_string(MaximumOrder) +
      "] and at most the number of control points (order " + std::to_string(order) + ", " +
      std::to_string(n) + " control points)");
  }
  if (int(this->Weights.size()) != n || int(this->Knots.size()) != n + order)
  {
    throw NurbsError("a NURBS curve with N control points and order d needs N weights and N + d "
                     "knots");
  }
  for (std::size_t i = 0; i < this->Knots.size(); ++i)
  {
    if (!std::isfinite(this->Knots[i]) || (i && this->Knots[i] < this->Knots[i - 1]))
    {
      throw NurbsError("the knots must be finite and non-decreasing");
    }
  }
  for (double w : this->Weights)
  {
    if (!(w > 0) || !std::isfinite(w))
    {
      throw NurbsError("the weights must be positive");
    }
  }
  for (double c : this->ControlPoints)
  {
    if (!std::isfinite(c))
    {
      throw NurbsError("a control point is not finite");
    }
  }
  if (!(this->GetLastParameter() > this->GetFirstParameter()))
  {
    throw NurbsError("the knots leave an empty domain [u_{d-1}, u_N]");
  }
}

double NurbsCurve::Wrap(double u) const
{
  const double a = this->GetFirstParameter(), b = this->GetLastParameter();
  if (!this->Closed)
  {
    return std::min(std::max(u, a), b);
  }
  double t = std::fmod(u - a, b - a);
  if (t < 0)
  {
    t += b - a;
  }
  return a + t;
}

int NurbsCurve::FindSpan(double u) const
{
  return Span(this->Knots, this->Order - 1, this->GetNumberOfControlPoints() - 1, u);
}

void NurbsCurve::Evaluate(double u, int derivatives, double* out) const
{
  derivatives = std::min(std::max(derivatives, 0), 2);
  u = this->Wrap(u);
  const int p = this->Order - 1;
  const int span = this->FindSpan(u);
  double ders[3][MaximumOrder + 1];
  BasisDerivatives(this->Knots, span, u, p, derivatives, ders);
  // weighted sums A^(k) (Dimension values) and w^(k)
  double A[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }, w[3] = { 0, 0, 0 };
  const int dim = this->Dimension;
  for (int k = 0; k <= derivatives; ++k)
  {
    for (int j = 0; j <= p; ++j)
    {
      const int c = span - p + j;
      const double bw = ders[k][j] * this->Weights[c];
      w[k] += bw;
      for (int d = 0; d < dim; ++d)
      {
        A[k][d] += bw * this->ControlPoints[c * dim + d];
      }
    }
  }
  // quotient rule: C = A/w, C' = (A' − w'C)/w, C'' = (A'' − 2w'C' − w''C)/w
  for (int d = 0; d < dim; ++d)
  {
    const double c0 = A[0][d] / w[0];
    out[d] = c0;
    if (derivatives >= 1)
    {
      const double c1 = (A[1][d] - w[1] * c0) / w[0];
      out[dim + d] = c1;
      if (derivatives >= 2)
      {
        out[2 * dim + d] = (A[2][d] - 2 * w[1] * c1 - w[2] * c0) / w[0];
      }
    }
  }
}

std::vector<double> NurbsCurve::Point(double u) const
{
  std::vector<double> p(this->Dimension);
  this->Evaluate(u, 0, p.data());
  return p;
}

double NurbsCurve::ArcLength(double u0, double u1) const
{
  static const double x[8] = { -0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
    -0.1834346424956498, 0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
    0.9602898564975363 };
  static const double wt[8] = { 0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
    0.3626837833783620, 0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
    0.1012285362903763 };
  if (u1 < u0)
  {
    std::swap(u0, u1);
  }
  const double a = this->GetFirstParameter(), b = this->GetLastParameter();
  if (!this->Closed)
  {
    u0 = std::min(std::max(u0, a), b);
    u1 = std::min(std::max(u1, a), b);
  }
  double length = 0;
  double d[6];
  double lo = u0;
  while (lo < u1)
  {
    // the next knot after lo (the curve is smooth between knots)
    const double wrapped = this->Wrap(lo);
    double next = b;
    for (double k : this->Knots)
    {
      if (k > wrapped + 1e-15)
      {
        next = std::min(next, k);
        break;
      }
    }
    const double hi = std::min(u1, lo + (next - wrapped));
    const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    for (int i = 0; i < 8; ++i)
    {
      this->Evaluate(mid + half * x[i], 1, d);
      double speed = 0;
      for (int c = 0; c < this->Dimension; ++c)
      {
        speed += d[this->Dimension + c] * d[this->Dimension + c];
      }
      length += wt[i] * half * std::sqrt(speed);
    }
    if (hi <= lo)
    {
      break;
    }
    lo = hi;
  }
  return length;
}

namespace
{
// |C(u) − P|², the quantity ClosestParameter minimises.
double SquaredDistance(const NurbsCurve& curve, const double* point, double u)
{
  double d[9];
  curve.Evaluate(u, 0, d);
  double d2 = 0;
  for (int c = 0; c < curve.GetDimension(); ++c)
  {
    d2 += (d[c] - point[c]) * (d[c] - point[c]);
  }
  return d2;
}

// Newton on f(u) = C'(u)·(C(u) − P) inside [lo, hi], from its middle, until a step is below
// tolerance (12 steps at most); returns the squared distance reached at *u.
double NewtonOnSpan(
  const NurbsCurve& curve, const double* point, double lo, double hi, double tolerance, double* u)
{
  const int dim = curve.GetDimension();
  double d[9];
  *u = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 12; ++iteration)
  {
    curve.Evaluate(*u, 2, d);
    double f = 0, df = 0;
    for (int c = 0; c < dim; ++c)
    {
      const double r = d[c] - point[c];
      f += d[dim + c] * r;
      df += d[2 * dim + c] * r + d[dim + c] * d[dim + c];
    }
    if (!(std::fabs(df) > 1e-300))
    {
      break;
    }
    const double next = std::min(std::max(*u - f / df, lo), hi); // stay in this bracket
    const bool converged = std::fabs(next - *u) < tolerance;
    *u = next;
    if (converged)
    {
      break;
    }
  }
  return SquaredDistance(curve, point, *u);
}

// The length of the control polygon from control point first to control point last.
double PolygonLength(const std::vector<double>& controlPoints, int dim, int first, int last)
{
  double polygon = 0;
  for (int j = first; j < last; ++j)
  {
    double e2 = 0;
    for (int c = 0; c < dim; ++c)
    {
      const double diff =
        controlPoints[std::size_t(dim * (j + 1) + c)] - controlPoints[std::size_t(dim * j + c)];
      e2 += diff * diff;
    }
    polygon += std::sqrt(e2);
  }
  return polygon;
}
} // namespace

double NurbsCurve::ClosestParameter(const double* point, double* distance) const
{
  const double a = this->GetFirstParameter(), b = this->GetLastParameter();
  const int dim = this->Dimension;
  const auto squared = [&](double u) { return SquaredDistance(*this, point, u); };
  const auto newton = [&](double lo, double hi, double* u)
  { return NewtonOnSpan(*this, point, lo, hi, 1e-14 * (b - a), u); };
  // Span by span: the distance is smooth inside a knot span but may have a corner at a knot (an
  // order-2 curve's vertex), where its minimum can lie between the last sample of one span and
  // the knot, with the samples still falling across the knot (FuzzNurbsFit found that case, as
  // it did a span sweeping far between 16 samples). So each span is sampled on its own, both
  // ends included — 16 samples and one more per unit of the span's control-polygon length, at
  // most 4096 — and every local minimum of a span's samples, an end included, starts Newton on
  // either side of it.
  double best = a, bestD2 = std::numeric_limits<double>::max();
  const int spans = this->GetNumberOfControlPoints() - this->Order + 1;
  const auto& knots = this->Knots;
  std::vector<double> grid, distances;
  for (int s = 0; s < spans; ++s)
  {
    const double u0 = knots[std::size_t(this->Order - 1 + s)];
    const double u1 = knots[std::size_t(this->Order + s)];
    if (!(u1 > u0))
    {
      continue;
    }
    const double polygon = PolygonLength(this->ControlPoints, dim, s, s + this->Order - 1);
    const int k = int(std::min(4096.0, 16.0 + std::ceil(polygon)));
    grid.resize(std::size_t(k) + 1);
    distances.resize(grid.size());
    for (int i = 0; i <= k; ++i)
    {
      grid[i] = i == k ? u1 : u0 + (u1 - u0) * i / k;
      distances[i] = squared(grid[i]);
    }
    for (int i = 0; i <= k; ++i)
    {
      const bool minimum = (i == 0 || distances[i] <= distances[i - 1]) &&
        (i == k || distances[i] <= distances[i + 1]);
      if (!minimum)
      {
        continue;
      }
      if (distances[i] < bestD2)
      {
        bestD2 = distances[i];
        best = grid[i];
      }
      // each side of the sample on its own: the derivative may differ either side of a knot
      for (const int side : { -1, 1 })
      {
        const int j = i + side;
        if (j < 0 || j > k)
        {
          continue;
        }
        double u = 0;
        const double d2 = newton(std::min(grid[i], grid[j]), std::max(grid[i], grid[j]), &u);
        if (d2 < bestD2)
        {
          bestD2 = d2;
          best = u;
        }
      }
    }
  }
  if (distance)
  {
    *distance = std::sqrt(bestD2);
  }
  return this->Wrap(best);
}

std::vector<double> NurbsCurve::IntersectLine(
  const double point[2], const double direction[2]) const
{
  if (this->Dimension != 2)
  {
    throw NurbsError("line intersection is defined for 2-D curves");
  }
  const double norm = std::hypot(direction[0], direction[1]);
  if (!(norm > 0))
  {
    throw NurbsError("the line's direction is zero");
  }
  const double dx = direction[0] / norm, dy = direction[1] / norm;
  const auto g = [&](double u)
  {
    double c[2];
    this->Evaluate(u, 0, c);
    return (c[0] - point[0]) * dy - (c[1] - point[1]) * dx;
  };
  std::vector<double> roots;
  const double a = this->GetFirstParameter(), b = this->GetLastParameter();
  const int samples = 16 * this->GetNumberOfControlPoints();
  double u0 = a, g0 = g(a);
  if (g0 == 0)
  {
    roots.push_back(a);
  }
  for (int i = 1; i <= samples; ++i)
  {
    const double u1 = a + (b - a) * i / samples;
    const double g1 = g(u1);
    if (g1 == 0)
    {
      if (!(this->Closed && i == samples))
      {
        roots.push_back(u1);
      }
    }
    else if (g0 != 0 && (g0 < 0) != (g1 < 0))
    {
      roots.push_back(BisectRoot(g, u0, u1, g0, 1e-12 * (b - a)));
    }
    u0 = u1;
    g0 = g1;
  }
  return roots;
}

} // namespace monocle
