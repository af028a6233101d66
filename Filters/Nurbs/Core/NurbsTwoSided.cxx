// SPDX-License-Identifier: BSD-3-Clause
// §3 (beyond the paper) — the two halves of the fit's two-sided (Hausdorff) error: curve →
// polyline (CurveToPolyline) and points → curve (PointDistance, SharpenLargest), and the
// parameter correction that projects the points on a first fit. The contract is in NurbsCurve.h.
#include "NurbsBasis.h"
#include "NurbsCurve.h"
#include "NurbsFitDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle
{
namespace nurbs_detail
{
// Squared distance from (x, y) to segment i of the chain's polyline (point i to point i + 1, the
// last one back to the first when the chain is closed).
inline double SegmentDistance2(const Chain& c, int i, double x, double y)
{
  const int j = i + 1 == c.Size() ? 0 : i + 1;
  const double ax = c.X[i], ay = c.Y[i];
  const double dx = c.X[j] - ax, dy = c.Y[j] - ay;
  const double l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::min(1.0, std::max(0.0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
  const double ex = x - ax - t * dx, ey = y - ay - t * dy;
  return ex * ex + ey * ey;
}

// Position of a non-rational 2-D spline (stored control points, unit weights) at u in its domain.
inline void SplinePoint(const std::vector<double>& knots, const std::vector<double>& control,
  int order, double u, double* x, double* y)
{
  const int p = order - 1;
  const int last = int(control.size() / 2) - 1;
  const int span = Span(knots, p, last, u);
  double N[MaximumOrder + 1];
  BasisFunctions(knots, span, u, p, N);
  double px = 0, py = 0;
  for (int j = 0; j <= p; ++j)
  {
    px += N[j] * control[2 * (span - p + j)];
    py += N[j] * control[2 * (span - p + j) + 1];
  }
  *x = px;
  *y = py;
}

/// Bounds of |C''| on every knot span of a non-rational spline of order ≥ 3: the largest norm of
/// the second-derivative curve's control points there (its convex hull holds C''); infinite on a
/// span next to a repeated knot.
std::vector<double> SecondDerivativeBounds(
  const std::vector<double>& U, const std::vector<double>& P, int order)
{
  const int p = order - 1;
  const int total = int(P.size() / 2);
  std::vector<double> bounds(U.size(), std::numeric_limits<double>::infinity());
  if (p < 2)
  {
    return bounds;
  }
  // first-derivative control points D_k = p (P_{k+1} − P_k) / (u_{k+p+1} − u_{k+1}), second
  // Q_k = (p − 1) (D_{k+1} − D_k) / (u_{k+p+1} − u_{k+2})
  std::vector<double> D(2 * std::size_t(total - 1));
  std::vector<char> finite(std::size_t(total - 1), 1);
  for (int k = 0; k + 1 < total; ++k)
  {
    const double h = U[k + p + 1] - U[k + 1];
    finite[k] = h > 0;
    D[2 * k] = h > 0 ? p * (P[2 * k + 2] - P[2 * k]) / h : 0;
    D[2 * k + 1] = h > 0 ? p * (P[2 * k + 3] - P[2 * k + 1]) / h : 0;
  }
  std::vector<double> Q(
    std::size_t(std::max(0, total - 2)), std::numeric_limits<double>::infinity());
  for (int k = 0; k + 2 < total; ++k)
  {
    const double h = U[k + p + 1] - U[k + 2];
    if (h > 0 && finite[k] && finite[k + 1])
    {
      Q[k] = (p - 1) * std::hypot(D[2 * k + 2] - D[2 * k], D[2 * k + 3] - D[2 * k + 1]) / h;
    }
  }
  // span j (U[j] ≤ u < U[j+1], p ≤ j < total) uses Q_{j−p} … Q_{j−2}
  for (int j = p; j < total; ++j)
  {
    double m = 0;
    for (int k = j - p; k <= j - 2; ++k)
    {
      m = std::max(m, Q[std::size_t(k)]);
    }
    bounds[std::size_t(j)] = m;
  }
  return bounds;
}

/// The curve → polyline half of the Hausdorff distance, interval by interval [s_i, s_{i+1}]
/// between consecutive chain points, as an upper bound. First: P(s_i) and P(s_{i+1}) are within
/// e_i and e_{i+1} (the deviations |P(s) − c|) of segment i, so is their chord (the distance to a
/// segment is convex), and the curve is within (s_{i+1} − s_i)² max|C''| / 8 of that chord
/// (orders ≥ 3: C' is continuous). Where that bound is beyond `limit` the interval is sampled
/// instead: m = max(2, ⌈2 |c_{i+1} − c_i|⌉) pieces (at most 0.5 px of polyline each; at order 2
/// the knots inside are samples too, the curve being straight between them), and each piece is
/// bounded the same way against whichever of the segments i − 2 … i + 2 gives the least (the
/// larger distance of its two ends to that segment, plus its own chord term). The interval's value
/// is the smaller of its two bounds. Returns the largest; with `stop`, as soon as one is beyond
/// `limit`; `failing` (if given) receives the parameters of the pieces beyond it.
double CurveToPolyline(const Chain& c, bool closed, const std::vector<double>& s,
  const std::vector<double>& knots, const std::vector<double>& control, int order, double end,
  const std::vector<double>& e, double limit, bool stop, std::vector<double>* failing)
{
  const int n = c.Size();
  const int intervals = closed ? n : n - 1;
  const int p = order - 1;
  const int last = int(control.size() / 2) - 1;
  const std::vector<double> curvature = SecondDerivativeBounds(knots, control, order);
  double worst = 0;
  int span = p;
  std::vector<double> u;
  std::vector<int> segments;
  std::vector<double> distances; // per sample, per segment of the window
  for (int i = 0; i < intervals; ++i)
  {
    const int j = i + 1 == n ? 0 : i + 1;
    const double a = s[i], b = i + 1 < n ? s[i + 1] : end;
    while (span < last && knots[std::size_t(span) + 1] <= a)
    {
      ++span;
    }
    double second = 0; // max |C''| over the interval's spans (orders ≥ 3)
    if (p >= 2)
    {
      for (int k = span; k <= last && knots[std::size_t(k)] < b; ++k)
      {
        second = std::max(second, curvature[std::size_t(k)]);
      }
    }
    const double bound = p >= 2
      ? std::max(e[std::size_t(i)], e[std::size_t(j)]) + (b - a) * (b - a) * second / 8
      : std::numeric_limits<double>::infinity();
    if (bound <= limit || (!stop && !failing && bound <= worst))
    {
      worst = std::max(worst, bound);
      continue;
    }
    const double length = std::hypot(c.X[j] - c.X[i], c.Y[j] - c.Y[i]);
    const int m = std::max(2, int(std::ceil(2 * length)));
    u.clear();
    for (int k = 0; k <= m; ++k)
    {
      u.push_back(k == m ? b : a + (b - a) * k / m);
    }
    if (p < 2)
    {
      for (int k = span; k <= last && knots[std::size_t(k)] < b; ++k)
      {
        if (knots[std::size_t(k)] > a)
        {
          u.push_back(knots[std::size_t(k)]);
        }
      }
      std::sort(u.begin(), u.end());
    }
    segments.clear();
    for (int o = -2; o <= 2; ++o)
    {
      int seg = i + o;
      if (closed)
      {
        seg = (seg % n + n) % n;
      }
      else if (seg < 0 || seg > n - 2)
      {
        continue;
      }
      segments.push_back(seg);
    }
    const std::size_t w = segments.size();
    distances.resize(u.size() * w);
    for (std::size_t k = 0; k < u.size(); ++k)
    {
      double x, y;
      SplinePoint(knots, control, order, u[k], &x, &y);
      for (std::size_t g = 0; g < w; ++g)
      {
        distances[k * w + g] = std::sqrt(SegmentDistance2(c, segments[g], x, y));
      }
    }
    double sampled = 0;
    for (std::size_t k = 0; k + 1 < u.size(); ++k)
    {
      const double h = u[k + 1] - u[k];
      double piece = std::numeric_limits<double>::infinity();
      for (std::size_t g = 0; g < w; ++g)
      {
        piece = std::min(piece, std::max(distances[k * w + g], distances[(k + 1) * w + g]));
      }
      piece += h * h * second / 8;
      if (failing && piece > limit)
      {
        failing->push_back(0.5 * (u[k] + u[k + 1]));
      }
      sampled = std::max(sampled, piece);
    }
    worst = std::max(worst, std::min(bound, sampled));
    if (stop && worst > limit)
    {
      return worst;
    }
  }
  return worst;
}

/// Position and first derivative of a non-rational 2-D spline at u in its domain.
/// `hint` (if given): a nearby parameter's span on entry, u's on return. P > 0: the degree
/// order − 1 known at compile time (see BasisFunctionsT).
template <int P = 0>
inline void SplineDerivative(const std::vector<double>& knots, const std::vector<double>& control,
  int order, double u, double* out, int* hint = nullptr)
{
  const int p = P > 0 ? P : order - 1;
  const int last = int(control.size() / 2) - 1;
  const int span = hint ? SpanNear(knots, p, last, u, *hint) : Span(knots, p, last, u);
  if (hint)
  {
    *hint = span;
  }
  double ders[3][MaximumOrder + 1];
  if (P > 0)
  {
    BasisDerivativesT<P, 1>(knots, span, u, p, 1, ders);
  }
  else
  {
    BasisDerivatives(knots, span, u, p, 1, ders);
  }
  out[0] = out[1] = out[2] = out[3] = 0;
  for (int j = 0; j <= p; ++j)
  {
    const double cx = control[2 * (span - p + j)], cy = control[2 * (span - p + j) + 1];
    out[0] += ders[0][j] * cx;
    out[1] += ders[0][j] * cy;
    out[2] += ders[1][j] * cx;
    out[3] += ders[1][j] * cy;
  }
}

/// One parameter correction (see FitNurbs): every inner point's parameter in *sc moved to its
/// projection on the spline (two Gauss–Newton steps), clamped to the domain [0, 1] (closed: below
/// 1) and kept non-decreasing.
template <int P>
void CorrectParametersT(const Chain& c, const std::vector<double>& knots,
  const std::vector<double>& control, int order, bool closed, std::vector<double>* parameters)
{
  std::vector<double>& sc = *parameters;
  const int n = c.Size();
  const double top = closed ? std::nextafter(1.0, 0.0) : 1.0;
  int hint = P > 0 ? P : order - 1;
  for (int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
  {
    double u = sc[std::size_t(i)], d[4];
    for (int k = 0; k < 2; ++k)
    {
      SplineDerivative<P>(knots, control, order, u, d, &hint);
      const double speed2 = d[2] * d[2] + d[3] * d[3];
      if (!(speed2 > 1e-300))
      {
        break;
      }
      u -= (d[2] * (d[0] - c.X[i]) + d[3] * (d[1] - c.Y[i])) / speed2;
      u = std::min(std::max(u, 0.0), top);
    }
    sc[std::size_t(i)] = std::max(u, i ? sc[std::size_t(i - 1)] : 0.0);
  }
}

void CorrectParameters(const Chain& c, const std::vector<double>& knots,
  const std::vector<double>& control, int order, bool closed, std::vector<double>* parameters)
{
  switch (order)
  {
    case 3:
      CorrectParametersT<2>(c, knots, control, order, closed, parameters);
      break;
    case 4:
      CorrectParametersT<3>(c, knots, control, order, closed, parameters);
      break;
    default:
      CorrectParametersT<0>(c, knots, control, order, closed, parameters);
  }
}

/// The distance of chain point i to the curve, sharpened where |P(s_i) − c_i| is beyond `limit`
/// (and, when `giveUp` > 0, not beyond that: a point so far off is taken as beyond): Gauss–
/// Newton steps u ← u − (P(u) − c_i)·P'(u) / |P'(u)|² from s_i, kept within [s_{i−3}, s_{i+3}]
/// (the chord-length parameter is an estimate: a point's nearest curve point may lie a little
/// along the curve). The result is the distance to a curve point, so never less than the true
/// distance.
double PointDistance(const NurbsCurve& curve, const Chain& c, const std::vector<double>& s, int i,
  double deviation, double limit, double end, double giveUp, int steps)
{
  if (deviation <= limit || (giveUp > 0 && deviation > giveUp))
  {
    return deviation;
  }
  const int n = c.Size();
  const double lo = s[std::size_t(std::max(0, i - 3))];
  const double hi = i + 3 < n ? s[std::size_t(i + 3)] : end;
  const std::vector<double>& U = curve.GetKnots();
  const std::vector<double>& P = curve.GetControlPoints();
  const int order = curve.GetOrder();
  double u = s[std::size_t(i)], d[4];
  double best = deviation;
  for (int step = 0; step < steps; ++step)
  {
    SplineDerivative(U, P, order, u, d);
    const double rx = d[0] - c.X[i], ry = d[1] - c.Y[i];
    best = std::min(best, std::sqrt(rx * rx + ry * ry));
    const double speed2 = d[2] * d[2] + d[3] * d[3];
    if (best <= limit || !(speed2 > 1e-300))
    {
      break;
    }
    const double next = std::min(std::max(u - (d[2] * rx + d[3] * ry) / speed2, lo), hi);
    if (std::fabs(next - u) < 1e-13)
    {
      break;
    }
    u = next;
  }
  return best;
}

/// The reported point errors: |P(s_i) − c_i| sharpened by PointDistance for the largest ones,
/// in decreasing order until the next is no more than the largest sharpened one (so the maximum
/// is that of the sharpened distances), at a fraction of the cost of sharpening them all.
void SharpenLargest(const NurbsCurve& curve, const Chain& c, const std::vector<double>& s,
  double end, std::vector<double>* e)
{
  std::vector<double>& v = *e;
  const double largest = *std::max_element(v.begin(), v.end());
  double threshold = 0.5 * largest, sharpened = 0;
  std::vector<char> done(v.size(), 0);
  while (true)
  {
    std::vector<int> order;
    for (int i = 0; i < int(v.size()); ++i)
    {
      if (!done[std::size_t(i)] && v[std::size_t(i)] > threshold)
      {
        order.push_back(i);
      }
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return v[a] > v[b]; });
    for (int i : order)
    {
      if (v[std::size_t(i)] <= sharpened)
      {
        return;
      }
      v[std::size_t(i)] = PointDistance(curve, c, s, i, v[std::size_t(i)], 0.0, end, 0, 12);
      done[std::size_t(i)] = 1;
      sharpened = std::max(sharpened, v[std::size_t(i)]);
    }
    if (sharpened >= threshold || threshold <= 0)
    {
      return;
    }
    threshold = sharpened; // every unsharpened value is ≤ the old threshold: go on down to here
  }
}
} // namespace nurbs_detail
} // namespace monocle
