// SPDX-License-Identifier: BSD-3-Clause
// §3 — NURBS curves and their fitting. The contract is in NurbsCurve.h.
#include "NurbsCurve.h"

#include "Roots.h"

#include <Eigen/Sparse>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle
{
namespace
{
constexpr int MaximumOrder = 10;

// Nonzero basis functions N_{i−p..i, p}(u) of degree p at span i (The NURBS Book, A2.2).
// P > 0: the degree known at compile time, so that the loops unroll (the fit's trials spend most
// of their time here); P == 0: p at run time. The same operations in the same order either way,
// so the values are bit-identical.
template <int P>
inline void BasisFunctionsT(const std::vector<double>& U, int i, double u, int pRun, double* N)
{
  const int p = P > 0 ? P : pRun;
  double left[MaximumOrder + 1], right[MaximumOrder + 1];
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j)
  {
    left[j] = u - U[i + 1 - j];
    right[j] = U[i + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r)
    {
      const double denominator = right[r + 1] + left[j - r];
      const double temp = denominator != 0.0 ? N[r] / denominator : 0.0;
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
}

// Basis functions and their derivatives up to n at span i (A2.3): ders[k][j].
template <int P, int Nd>
inline void BasisDerivativesT(const std::vector<double>& U, int i, double u, int pRun, int nRun,
  double ders[3][MaximumOrder + 1])
{
  const int p = P > 0 ? P : pRun;
  const int n = Nd > 0 ? Nd : nRun;
  double ndu[MaximumOrder + 1][MaximumOrder + 1], a[2][MaximumOrder + 1] = {};
  double left[MaximumOrder + 1], right[MaximumOrder + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j)
  {
    left[j] = u - U[i + 1 - j];
    right[j] = U[i + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r)
    {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[j][r] != 0.0 ? ndu[r][j - 1] / ndu[j][r] : 0.0;
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j)
  {
    ders[0][j] = ndu[j][p];
  }
  for (int r = 0; r <= p; ++r)
  {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k)
    {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k)
      {
        a[s2][0] = ndu[pk + 1][rk] != 0.0 ? a[s1][0] / ndu[pk + 1][rk] : 0.0;
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j)
      {
        a[s2][j] =
          ndu[pk + 1][rk + j] != 0.0 ? (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j] : 0.0;
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk)
      {
        a[s2][k] = ndu[pk + 1][r] != 0.0 ? -a[s1][k - 1] / ndu[pk + 1][r] : 0.0;
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n; ++k)
  {
    for (int j = 0; j <= p; ++j)
    {
      ders[k][j] *= factor;
    }
    factor *= (p - k);
  }
}

void BasisFunctions(const std::vector<double>& U, int i, double u, int p, double* N)
{
  switch (p)
  {
    case 1:
      BasisFunctionsT<1>(U, i, u, p, N);
      break;
    case 2:
      BasisFunctionsT<2>(U, i, u, p, N);
      break;
    case 3:
      BasisFunctionsT<3>(U, i, u, p, N);
      break;
    default:
      BasisFunctionsT<0>(U, i, u, p, N);
  }
}

void BasisDerivatives(
  const std::vector<double>& U, int i, double u, int p, int n, double ders[3][MaximumOrder + 1])
{
  if (n == 1 && p == 2)
  {
    BasisDerivativesT<2, 1>(U, i, u, p, n, ders);
  }
  else if (n == 1 && p == 3)
  {
    BasisDerivativesT<3, 1>(U, i, u, p, n, ders);
  }
  else
  {
    BasisDerivativesT<0, 0>(U, i, u, p, n, ders);
  }
}

int Span(const std::vector<double>& U, int p, int lastControl, double u)
{
  if (u >= U[lastControl + 1])
  {
    // the last non-empty span
    int i = lastControl;
    while (i > p && U[i] == U[i + 1])
    {
      --i;
    }
    return i;
  }
  if (u <= U[p])
  {
    int i = p;
    while (i < lastControl && U[i] == U[i + 1])
    {
      ++i;
    }
    return i;
  }
  int low = p, high = lastControl + 1;
  int mid = (low + high) / 2;
  while (u < U[mid] || u >= U[mid + 1])
  {
    if (u < U[mid])
    {
      high = mid;
    }
    else
    {
      low = mid;
    }
    mid = (low + high) / 2;
  }
  return mid;
}

// Span() started from `hint` (the span of a nearby parameter: the fit visits its parameters in
// order): inside the domain the span is the unique non-empty one holding u, which this walk
// finds as the bisection does; at or beyond the domain's ends the bisection's rules apply.
inline int SpanNear(const std::vector<double>& U, int p, int lastControl, double u, int hint)
{
  if (!(u > U[std::size_t(p)] && u < U[std::size_t(lastControl) + 1]))
  {
    return Span(U, p, lastControl, u);
  }
  int i = std::min(std::max(hint, p), lastControl);
  if (U[std::size_t(i)] <= u)
  {
    while (u >= U[std::size_t(i) + 1])
    {
      ++i;
    }
  }
  else
  {
    while (u < U[std::size_t(i)])
    {
      --i;
    }
  }
  return i;
}
} // namespace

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

double NurbsCurve::ClosestParameter(const double* point, double* distance) const
{
  const double a = this->GetFirstParameter(), b = this->GetLastParameter();
  const int dim = this->Dimension;
  double d[9];
  const auto squared = [&](double u)
  {
    this->Evaluate(u, 0, d);
    double d2 = 0;
    for (int c = 0; c < dim; ++c)
    {
      d2 += (d[c] - point[c]) * (d[c] - point[c]);
    }
    return d2;
  };
  // Newton on f(u) = C'(u)·(C(u) − P) inside [lo, hi]; returns the squared distance reached.
  const auto newton = [&](double lo, double hi, double* u)
  {
    *u = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 12; ++iteration)
    {
      this->Evaluate(*u, 2, d);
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
      const bool converged = std::fabs(next - *u) < 1e-14 * (b - a);
      *u = next;
      if (converged)
      {
        break;
      }
    }
    return squared(*u);
  };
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
    double polygon = 0;
    for (int j = s; j < s + this->Order - 1; ++j)
    {
      double e2 = 0;
      for (int c = 0; c < dim; ++c)
      {
        const double diff = this->ControlPoints[std::size_t(dim * (j + 1) + c)] -
          this->ControlPoints[std::size_t(dim * j + c)];
        e2 += diff * diff;
      }
      polygon += std::sqrt(e2);
    }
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

namespace
{
struct Chain
{
  std::vector<double> X, Y;
  int Size() const { return int(X.size()); }
};

// Chord-length (or centripetal) parameters mapped onto [first, first + span] (§3.1.2; the
// normaliser is the total length, see the header).
std::vector<double> Parameters(
  const Chain& c, bool closed, NurbsParameterization kind, double first, double span)
{
  const int n = c.Size();
  std::vector<double> s(n, 0.0);
  for (int i = 1; i < n; ++i)
  {
    const double dx = c.X[i] - c.X[i - 1], dy = c.Y[i] - c.Y[i - 1];
    double d = std::sqrt(dx * dx + dy * dy);
    if (kind == NurbsParameterization::Centripetal)
    {
      d = std::sqrt(d);
    }
    s[i] = s[i - 1] + d;
  }
  double total = s[n - 1];
  if (closed)
  {
    double d = std::hypot(c.X[0] - c.X[n - 1], c.Y[0] - c.Y[n - 1]);
    total += kind == NurbsParameterization::Centripetal ? std::sqrt(d) : d;
  }
  for (double& v : s)
  {
    v = first + span * v / total;
  }
  return s;
}

// Banded Cholesky solve of the normal equations of an open curve (half-bandwidth p): the matrix
// is assembled as rows of p + 1 entries, L[i][m] = A(i, i − p + m). Returns false if not
// positive definite.
template <int P>
bool SolveBanded(
  std::vector<double>& band, int size, int pRun, std::vector<double>& bx, std::vector<double>& by)
{
  const int p = P > 0 ? P : pRun; // P > 0: known at compile time (see BasisFunctionsT)
  const int w = p + 1;
  for (int i = 0; i < size; ++i)
  {
    for (int m = 0; m <= p; ++m)
    {
      const int j = i - p + m; // column
      if (j < 0)
      {
        continue;
      }
      double sum = band[i * w + m];
      for (int k = std::max(0, i - p); k < j; ++k)
      {
        sum -= band[i * w + (k - i + p)] * band[j * w + (k - j + p)];
      }
      if (j == i)
      {
        if (!(sum > 0))
        {
          return false;
        }
        band[i * w + p] = std::sqrt(sum);
      }
      else
      {
        band[i * w + m] = sum / band[j * w + p];
      }
    }
  }
  for (std::vector<double>* b : { &bx, &by })
  {
    std::vector<double>& v = *b;
    for (int i = 0; i < size; ++i) // L y = b
    {
      double sum = v[i];
      for (int k = std::max(0, i - p); k < i; ++k)
      {
        sum -= band[i * w + (k - i + p)] * v[k];
      }
      v[i] = sum / band[i * w + p];
    }
    for (int i = size - 1; i >= 0; --i) // Lᵀ x = y
    {
      double sum = v[i];
      for (int k = i + 1; k <= std::min(size - 1, i + p); ++k)
      {
        sum -= band[k * w + (i - k + p)] * v[k];
      }
      v[i] = sum / band[i * w + p];
    }
  }
  return true;
}

// Least-squares control points for given knots (§3.1.3). Open curves keep their end points
// fixed on the chain's ends and are solved through their banded normal matrix; closed curves
// (N distinct control points, wrapped, so the matrix has corner blocks) through Eigen's sparse
// LDLᵀ. When `deviations` is given it receives |P(s_i) − c_i| for every chain point, from the
// same basis values.
// P > 0: the degree order − 1 known at compile time (see BasisFunctionsT); the same values.
template <int P>
NurbsCurve SolveT(const Chain& c, const std::vector<double>& s, const std::vector<double>& knots,
  int order, int distinct, bool closed, std::vector<double>* deviations)
{
  const int p = P > 0 ? P : order - 1;
  order = p + 1; // a constant too when P > 0
  const int n = c.Size();
  const int total = closed ? distinct + p : distinct; // control points of the stored curve
  const int lastControl = total - 1;
  std::vector<double> control(2 * total, 0.0);
  // unknown index of stored control point j (−1: fixed end point)
  const auto unknown = [&](int j)
  {
    if (closed)
    {
      return j % distinct;
    }
    return (j == 0 || j == distinct - 1) ? -1 : j - 1;
  };
  const int unknowns = closed ? distinct : std::max(0, distinct - 2);
  if (!closed)
  {
    control[0] = c.X[0];
    control[1] = c.Y[0];
    control[2 * (distinct - 1)] = c.X[n - 1];
    control[2 * (distinct - 1) + 1] = c.Y[n - 1];
  }
  // the basis of every chain point, kept for the deviations
  // (scratch kept per thread: a fit solves a dozen times, every value is written before it is read)
  thread_local std::vector<double> basis;
  thread_local std::vector<int> spans;
  basis.resize(std::size_t(n) * order);
  spans.resize(std::size_t(n));
  for (int i = 0; i < n; ++i)
  {
    spans[i] = SpanNear(knots, p, lastControl, s[i], i ? spans[i - 1] : p);
    BasisFunctionsT<P>(knots, spans[i], s[i], p, &basis[std::size_t(i) * order]);
  }
  if (unknowns > 0)
  {
    std::vector<double> bx(unknowns, 0.0), by(unknowns, 0.0);
    // A vanishing ridge keeps spans without chain points well posed; it is 1e-9 of the data
    // term's scale and changes no fit measurably.
    const double ridge = 1e-9 * double(n) / unknowns;
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> band;
    // A closed curve with at least 2p + 1 distinct control points: its matrix entries summed
    // here, per row over the 2p + 1 cyclic columns about the diagonal, in the order Eigen's
    // setFromTriplets sums duplicates (insertion order), and handed over once each — the same
    // matrix and sparsity, without a triplet per point and pair.
    const bool cyclicBand = closed && distinct >= 2 * p + 1;
    const int cw = 2 * p + 1;
    thread_local std::vector<double> cyclicSum;
    thread_local std::vector<char> cyclicUsed;
    if (cyclicBand)
    {
      cyclicSum.assign(std::size_t(unknowns) * cw, 0.0);
      cyclicUsed.assign(std::size_t(unknowns) * cw, 0);
      triplets.reserve(std::size_t(unknowns) * (cw + 1));
    }
    else if (closed)
    {
      triplets.reserve(std::size_t(n) * order * order + unknowns);
    }
    else
    {
      band.assign(std::size_t(unknowns) * order, 0.0);
    }
    for (int i = 0; i < n; ++i)
    {
      const double* N = &basis[std::size_t(i) * order];
      const int span = spans[i];
      double rx = c.X[i], ry = c.Y[i];
      if (!closed && span - p >= 1 && span <= distinct - 2)
      {
        // every control point of the span unknown (index cp − 1): what the general loop below
        // does, in the same order, without its index tests
        const int u0 = span - p - 1;
        double* row = &band[std::size_t(u0) * order];
        for (int j = 0; j <= p; ++j)
        {
          bx[std::size_t(u0 + j)] += N[j] * rx;
          by[std::size_t(u0 + j)] += N[j] * ry;
          for (int k = 0; k <= j; ++k)
          {
            row[std::size_t(j) * order + (k - j + p)] += N[j] * N[k];
          }
        }
        continue;
      }
      int index[MaximumOrder + 1];
      for (int j = 0; j <= p; ++j)
      {
        const int cp = span - p + j;
        index[j] = unknown(cp);
        if (index[j] < 0)
        {
          rx -= N[j] * control[2 * cp];
          ry -= N[j] * control[2 * cp + 1];
        }
      }
      for (int j = 0; j <= p; ++j)
      {
        if (index[j] < 0)
        {
          continue;
        }
        bx[index[j]] += N[j] * rx;
        by[index[j]] += N[j] * ry;
        for (int k = 0; k <= p; ++k)
        {
          if (index[k] < 0)
          {
            continue;
          }
          if (cyclicBand)
          {
            int offset = index[k] - index[j];
            offset += offset > p ? -distinct : offset < -p ? distinct : 0;
            const std::size_t slot = std::size_t(index[j]) * cw + std::size_t(offset + p);
            cyclicSum[slot] += N[j] * N[k];
            cyclicUsed[slot] = 1;
          }
          else if (closed)
          {
            triplets.emplace_back(index[j], index[k], N[j] * N[k]);
          }
          else if (index[k] <= index[j]) // lower band: row index[j], column index[k]
          {
            band[std::size_t(index[j]) * order + (index[k] - index[j] + p)] += N[j] * N[k];
          }
        }
      }
    }
    bool solved;
    if (closed)
    {
      for (int r = 0; cyclicBand && r < unknowns; ++r)
      {
        for (int o = 0; o < cw; ++o)
        {
          const std::size_t slot = std::size_t(r) * cw + std::size_t(o);
          if (cyclicUsed[slot])
          {
            triplets.emplace_back(r, (r + o - p + distinct) % distinct, cyclicSum[slot]);
          }
        }
      }
      for (int j = 0; j < unknowns; ++j)
      {
        triplets.emplace_back(j, j, ridge);
      }
      Eigen::SparseMatrix<double> normal(unknowns, unknowns);
      normal.setFromTriplets(triplets.begin(), triplets.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
      solved = solver.info() == Eigen::Success;
      if (solved)
      {
        const Eigen::VectorXd px = solver.solve(Eigen::Map<Eigen::VectorXd>(bx.data(), unknowns));
        const Eigen::VectorXd py = solver.solve(Eigen::Map<Eigen::VectorXd>(by.data(), unknowns));
        solved = solver.info() == Eigen::Success;
        std::copy(px.data(), px.data() + unknowns, bx.begin());
        std::copy(py.data(), py.data() + unknowns, by.begin());
      }
    }
    else
    {
      for (int j = 0; j < unknowns; ++j)
      {
        band[std::size_t(j) * order + p] += ridge;
      }
      solved = SolveBanded<P>(band, unknowns, p, bx, by);
    }
    if (!solved)
    {
      throw NurbsError("the least-squares system of the NURBS fit is singular");
    }
    for (int j = 0; j < total; ++j)
    {
      const int u = unknown(j);
      if (u >= 0)
      {
        if (!std::isfinite(bx[u]) || !std::isfinite(by[u]))
        {
          throw NurbsError("the least-squares system of the NURBS fit could not be solved");
        }
        control[2 * j] = bx[u];
        control[2 * j + 1] = by[u];
      }
    }
  }
  if (deviations)
  {
    deviations->resize(n);
    for (int i = 0; i < n; ++i)
    {
      const double* N = &basis[std::size_t(i) * order];
      double x = 0, y = 0;
      for (int j = 0; j <= p; ++j)
      {
        const int cp = spans[i] - p + j;
        x += N[j] * control[2 * cp];
        y += N[j] * control[2 * cp + 1];
      }
      const double dx = x - c.X[i], dy = y - c.Y[i];
      (*deviations)[i] = std::sqrt(dx * dx + dy * dy); // not std::hypot: a third of a fit
    }
  }
  return NurbsCurve(order, 2, knots, control, {}, closed);
}

NurbsCurve Solve(const Chain& c, const std::vector<double>& s, const std::vector<double>& knots,
  int order, int distinct, bool closed, std::vector<double>* deviations = nullptr)
{
  switch (order)
  {
    case 2:
      return SolveT<1>(c, s, knots, order, distinct, closed, deviations);
    case 3:
      return SolveT<2>(c, s, knots, order, distinct, closed, deviations);
    case 4:
      return SolveT<3>(c, s, knots, order, distinct, closed, deviations);
    default:
      return SolveT<0>(c, s, knots, order, distinct, closed, deviations);
  }
}

std::vector<double> UniformKnots(int order, int distinct, bool closed)
{
  const int p = order - 1;
  std::vector<double> knots;
  if (closed)
  {
    for (int k = 0; k < distinct + 2 * p + 1; ++k)
    {
      knots.push_back(k);
    }
  }
  else
  {
    for (int k = 0; k < distinct + order; ++k)
    {
      knots.push_back(k < order ? 0.0
          : k < distinct        ? double(k - order + 1)
                                : double(distinct - order + 1));
    }
  }
  return knots;
}
} // namespace

NurbsCurve FitNurbsToParameters(
  const double* xy, const double* u, int count, const std::vector<double>& knots, int order)
{
  if (order < 2 || order > MaximumOrder || int(knots.size()) < 2 * order || count < 2 || !xy || !u)
  {
    throw NurbsError("FitNurbsToParameters needs an order in [2, 10], at least 2 order knots and "
                     "two points");
  }
  Chain c;
  c.X.resize(count);
  c.Y.resize(count);
  std::vector<double> s(u, u + count);
  for (int i = 0; i < count; ++i)
  {
    c.X[i] = xy[2 * i];
    c.Y[i] = xy[2 * i + 1];
  }
  return Solve(c, s, knots, order, int(knots.size()) - order, false);
}

namespace
{
/// The chain as a polyline: consecutive points more than 1.5 px apart (a drawn curve's clicks) are
/// joined by points at most 1 px apart along the segment between them. Least squares only sees
/// the chain's points, so between sparse points the curve was free: a span left without points
/// (the Schoenberg–Whitney condition broken by a knot inserted there) swung tens of pixels off a
/// drawn curve whose every point it met. Pixel chains (steps ≤ √2) are unchanged; a gap gets at
/// most 32 points (longer gaps coarser steps: the fit's cost stays that of the chain). `fine`:
/// every side gets points at most ½ px apart (at least its middle).
Chain Densify(const Chain& c, bool closed, std::vector<int>* where, bool fine)
{
  const int n = c.Size();
  const int segments = closed ? n : n - 1;
  Chain out;
  where->assign(n, 0);
  for (int i = 0; i < n; ++i)
  {
    (*where)[i] = out.Size();
    out.X.push_back(c.X[i]);
    out.Y.push_back(c.Y[i]);
    if (i == segments)
    {
      break;
    }
    const int j = (i + 1) % n;
    const double d = std::hypot(c.X[j] - c.X[i], c.Y[j] - c.Y[i]);
    const int pieces = fine ? std::min(32, std::max(2, int(std::ceil(2 * d))))
      : d > 1.5             ? std::min(32, int(std::ceil(d)))
                            : 1;
    for (int k = 1; k < pieces; ++k)
    {
      const double t = double(k) / pieces;
      out.X.push_back(c.X[i] + t * (c.X[j] - c.X[i]));
      out.Y.push_back(c.Y[i] + t * (c.Y[j] - c.Y[i]));
    }
  }
  return out;
}
} // namespace

namespace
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
  const std::vector<double>& e, double limit, bool stop, std::vector<double>* failing = nullptr)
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
  double deviation, double limit, double end, double giveUp = 0, int steps = 6)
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
} // namespace

NurbsFitResult FitNurbs(
  const double* xy, int count, bool closed, const NurbsFitParameters& parameters)
{
  if (parameters.Order < 2 || parameters.Order > MaximumOrder)
  {
    throw NurbsError("the order must be in [2, " + std::to_string(MaximumOrder) + "]");
  }
  if (!(parameters.Tolerance > 0) || !std::isfinite(parameters.Tolerance))
  {
    throw NurbsError("the tolerance must be positive");
  }
  if (!xy || count <= 0)
  {
    throw NurbsError("the chain is empty");
  }
  // consecutive repeats carry no shape
  Chain input;
  for (int i = 0; i < count; ++i)
  {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      throw NurbsError("chain point " + std::to_string(i) + " is not finite");
    }
    if (input.Size() && x == input.X.back() && y == input.Y.back())
    {
      continue;
    }
    input.X.push_back(x);
    input.Y.push_back(y);
  }
  if (closed && input.Size() > 1 && input.X.front() == input.X.back() &&
    input.Y.front() == input.Y.back())
  {
    input.X.pop_back();
    input.Y.pop_back();
  }
  if (input.Size() < 2)
  {
    throw NurbsError("a chain needs two distinct points to fit a curve (" + std::to_string(count) +
      " given, all equal)");
  }
  if (closed && input.Size() < 3)
  {
    throw NurbsError("a closed chain needs three distinct points");
  }
  std::vector<int> where(input.Size());
  for (int i = 0; i < input.Size(); ++i)
  {
    where[i] = i;
  }
  // Below 0.1 px the polyline's own sides matter as much as its points (a pixel step of a
  // 40 px radius already bows 0.005 px from its chord): every side gets points at most ½ px
  // apart, so the least squares follow the polyline, not only its vertices.
  const Chain c = input.Size() > 2
    ? Densify(input, closed, &where,
        parameters.Mode == NurbsFitMode::Tolerance && parameters.Tolerance < 0.1)
    : input;
  NurbsFitResult result;
  const int order = std::min(parameters.Order, c.Size());
  result.Order = order;
  const double tolerance = parameters.Tolerance;
  // The input's own noise: the RMS distance of each input point from the chord of its two
  // neighbours, / √1.5 (for independent noise of deviation σ that distance has variance 1.5 σ²).
  {
    const int n = input.Size();
    double sum = 0;
    int terms = 0;
    for (int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
    {
      const int a = (i + n - 1) % n, b = (i + 1) % n;
      const double dx = input.X[b] - input.X[a], dy = input.Y[b] - input.Y[a];
      const double l = std::hypot(dx, dy);
      if (l > 0)
      {
        const double cross = (input.X[i] - input.X[a]) * dy - (input.Y[i] - input.Y[a]) * dx;
        sum += cross * cross / (l * l);
        ++terms;
      }
    }
    result.NoiseLevel = terms ? std::sqrt(sum / terms / 1.5) : 0.0;
    result.ToleranceBelowNoise = tolerance < result.NoiseLevel;
  }

  // §3.1.1: the control-point count from a polygonal approximation at the tolerance.
  std::vector<cv::Point2f> polyline(c.Size());
  for (int i = 0; i < c.Size(); ++i)
  {
    polyline[i] = cv::Point2f(float(c.X[i]), float(c.Y[i]));
  }
  std::vector<cv::Point2f> polygon;
  cv::approxPolyDP(polyline, polygon, tolerance, closed);
  result.PolygonControlPoints = int(polygon.size());
  const int p = order - 1;
  // the chain's normalised chord (or centripetal) parameters in [0, 1), computed once
  const std::vector<double> unit = Parameters(c, closed, parameters.Parameterization, 0.0, 1.0);
  std::vector<double> e;

  if (parameters.Mode == NurbsFitMode::FixedCount)
  {
    // the paper (§3.1): the polygon's count, uniform knots, errors reported
    const int limit = std::min(parameters.MaximumControlPoints, c.Size());
    const int distinct = std::min(std::max(int(polygon.size()), order), std::max(limit, order));
    const std::vector<double> knots = UniformKnots(order, distinct, closed);
    const double first = closed ? double(p) : knots[order - 1];
    const double span = closed ? double(distinct) : knots[distinct] - knots[order - 1];
    std::vector<double> s(unit.size());
    for (std::size_t i = 0; i < unit.size(); ++i)
    {
      s[i] = first + span * unit[i];
    }
    if (!closed)
    {
      s.back() = knots[distinct];
    }
    result.Curve = Solve(c, s, knots, order, distinct, closed, &e);
    const double end = closed ? first + span : knots[distinct];
    result.CurveToPolylineError = CurveToPolyline(
      c, closed, s, knots, result.Curve.GetControlPoints(), order, end, e, 0.0, false);
    SharpenLargest(result.Curve, c, s, end, &e);
  }
  else
  {
    // Tolerance mode: knots that follow the curve (a density from the dominant points) and the
    // fewest control points whose curve is within the tolerance both ways, found by bisection on
    // the count; never more control points than input points.
    double polygonError = 0;
    std::vector<int> dominant = DouglasPeucker(input, closed, tolerance, &polygonError);
    std::vector<double> q;
    for (int k : dominant)
    {
      q.push_back(unit[std::size_t(where[std::size_t(k)])]);
    }
    const int cap = std::max(order, std::min(parameters.MaximumControlPoints, input.Size() - 1));
    std::vector<double> s = unit;
    if (!closed)
    {
      s.back() = 1.0;
    }
    struct Candidate
    {
      NurbsCurve Curve;
      std::vector<double> Errors;
      int Count = 0;
      std::vector<double> Params;
    };
    // a fit with the knots of breakpoints `tau`; true when within the tolerance both ways. With
    // `failing`, every parameter where it is not (points and curve samples) is collected.
    const auto fit = [&](
                       const std::vector<double>& tau, Candidate* out, std::vector<double>* failing)
    {
      const int N = closed ? int(tau.size()) : int(tau.size()) + order;
      const std::vector<double> knots = KnotsFromBreakpoints(tau, order, closed);
      std::vector<double> deviations;
      NurbsCurve curve = Solve(c, s, knots, order, N, closed); // its deviations are not needed
      // one parameter correction (Hoschek): every inner point's parameter moves to its
      // projection on the curve (two Gauss–Newton steps), and the control points are refitted;
      // the chord-length parameters tie points to places along the curve that a curve within
      // the tolerance need not keep, and costs control points (about 6 % on the analytic chains)
      std::vector<double> sc = s;
      {
        CorrectParameters(c, knots, curve.GetControlPoints(), order, closed, &sc);
        curve = Solve(c, sc, knots, order, N, closed, &deviations);
      }
      bool within = true;
      for (int i = 0; i < c.Size() && (within || failing); ++i)
      {
        if (deviations[i] > tolerance && // (PointDistance returns it when it is not)
          PointDistance(curve, c, sc, i, deviations[i], tolerance, 1.0,
            failing ? 3 * tolerance : 0) > tolerance)
        {
          within = false;
          if (failing)
          {
            failing->push_back(sc[i]);
          }
        }
      }
      // the curve → polyline distance (an upper bound)
      if (within || failing)
      {
        within = CurveToPolyline(c, closed, sc, knots, curve.GetControlPoints(), order, 1.0,
                   deviations, tolerance, !failing, failing) <= tolerance &&
          within;
      }
      if (within && out)
      {
        out->Curve = std::move(curve);
        out->Errors = std::move(deviations);
        out->Count = N;
        out->Params = std::move(sc);
      }
      return within;
    };
    // the knot density: the dominant points' at order 2, a pilot fit's (uniform knots, half the
    // dominant points) at higher orders
    std::vector<double> sides = q, weights;
    if (order == 2 || order == c.Size())
    {
      weights = DominantDensity(&sides, order, closed);
    }
    else
    {
      const int pilotCount = std::min(cap, std::max(order + 1, int(dominant.size()) / 2));
      const int pilotSpans = closed ? pilotCount : pilotCount - p;
      std::vector<double> uniform;
      for (int k = closed ? 0 : 1; k < pilotSpans; ++k)
      {
        uniform.push_back(double(k) / pilotSpans);
      }
      const NurbsCurve pilot =
        Solve(c, s, KnotsFromBreakpoints(uniform, order, closed), order, pilotCount, closed);
      weights = PilotDensity(pilot, closed, &sides);
    }
    const auto density = [&](int N)
    { return Equidistribute(sides, weights, closed, closed ? N : N - p); };
    Candidate best;
    bool found = false;
    int hi = -1; // holds
    if (order == c.Size())
    {
      found = fit(density(order), &best, nullptr);
      hi = order;
    }
    else
    {
      // 1. error-driven knots (the refinement of Piegl and Tiller's error-bounded approximation):
      // from a fifth of the dominant points on the density's knots, a knot in every span where
      // the curve is beyond the tolerance (at the mean of the places where it is, kept a quarter
      // span from the span's ends), refitted until it holds or reaches the cap
      const int start = std::min(cap, std::max(order, int(dominant.size()) / 5));
      int lo = order - 1; // the density's count below which nothing was found to hold
      std::vector<double> tau = density(start);
      for (int round = 0; round < 200; ++round)
      {
        const int N = closed ? int(tau.size()) : int(tau.size()) + order;
        if (N > cap)
        {
          break;
        }
        std::vector<double> failing;
        Candidate candidate;
        if (fit(tau, &candidate, &failing))
        {
          best = std::move(candidate);
          found = true;
          break;
        }
        if (round == 0)
        {
          lo = N;
        }
        // the span of each failing parameter: breakpoints [0, τ…, 1] (closed: τ_0 = 0)
        std::vector<double> edges;
        if (!closed)
        {
          edges.push_back(0.0);
        }
        edges.insert(edges.end(), tau.begin(), tau.end());
        edges.push_back(1.0);
        std::vector<double> added;
        std::sort(failing.begin(), failing.end());
        std::size_t f = 0;
        for (std::size_t k = 0; k + 1 < edges.size(); ++k)
        {
          const double a = edges[k], b = edges[k + 1];
          double sum = 0;
          int terms = 0;
          while (f < failing.size() && failing[f] < b)
          {
            if (failing[f] >= a)
            {
              sum += failing[f];
              ++terms;
            }
            ++f;
          }
          if (terms && N + int(added.size()) < cap)
          {
            const double w = b - a;
            added.push_back(std::min(b - 0.25 * w, std::max(a + 0.25 * w, sum / terms)));
          }
        }
        if (added.empty())
        {
          break;
        }
        tau.insert(tau.end(), added.begin(), added.end());
        std::sort(tau.begin(), tau.end());
      }
      if (!found)
      {
        // the cap itself, on the density's knots
        Candidate candidate;
        if (fit(density(cap), &candidate, nullptr))
        {
          best = std::move(candidate);
          found = true;
        }
      }
      // 2. the density's knots alone may hold with fewer (a smooth curve, far above the noise):
      // bisection between the first count that failed and the count found
      int high = found ? best.Count : lo;
      while (found && high - lo > 1)
      {
        const int mid = (lo + high) / 2;
        Candidate candidate;
        if (fit(density(mid), &candidate, nullptr))
        {
          high = mid;
          best = std::move(candidate);
        }
        else
        {
          lo = mid;
        }
      }
      // 3. knot removal (after Tiller): each interior knot of the result in turn is taken out
      // and the curve refitted, and kept out when the fit still holds — the insertion rounds put
      // knots in every failing span at once, some of which the others made unneeded. At most
      // eight trials (the cost of a few fits).
      if (found)
      {
        const std::vector<double>& U = best.Curve.GetKnots();
        std::vector<double> tau;
        if (closed)
        {
          tau.assign(U.begin() + p, U.begin() + p + best.Count);
        }
        else
        {
          tau.assign(U.begin() + order, U.begin() + best.Count);
        }
        const std::size_t first = closed ? 1 : 0; // a closed curve keeps τ_0 = 0
        int trials = 0;
        for (std::size_t k = first; k < tau.size() && trials < 8 && best.Count > order; ++trials)
        {
          std::vector<double> fewer = tau;
          fewer.erase(fewer.begin() + std::ptrdiff_t(k));
          Candidate candidate;
          if (fit(fewer, &candidate, nullptr))
          {
            tau.swap(fewer);
            best = std::move(candidate);
          }
          else
          {
            ++k;
          }
        }
      }
      hi = found ? best.Count : -1;
    }
    const bool polygonIsFewer = order == 2 && found && int(dominant.size()) < hi;
    if (!found || polygonIsFewer)
    {
      // No curve of the order within the cap (a chain noisier than the tolerance), or, at order 2,
      // the dominant points themselves are fewer: the order-2 curve through the dominant points
      // of Douglas–Peucker at the tolerance, within it both ways (see DouglasPeucker), knots at
      // their own chord-length parameters. Reported: Result::Fallback.
      Chain kept;
      for (int k : dominant)
      {
        kept.X.push_back(input.X[std::size_t(k)]);
        kept.Y.push_back(input.Y[std::size_t(k)]);
      }
      if (closed && kept.Size() < 3)
      {
        // a closed chain along a line and back: a third vertex, between the two
        const int k = dominant[1] / 2 > 0 ? dominant[1] / 2 : (dominant[1] + input.Size()) / 2;
        dominant.insert(dominant.begin() + (k < dominant[1] ? 1 : 2), k);
        kept = Chain();
        for (int j : dominant)
        {
          kept.X.push_back(input.X[std::size_t(j)]);
          kept.Y.push_back(input.Y[std::size_t(j)]);
        }
      }
      const int m = kept.Size();
      const std::vector<double> t = Parameters(kept, closed, parameters.Parameterization, 0.0, 1.0);
      std::vector<double> control, U;
      for (int i = 0; i < m; ++i)
      {
        control.push_back(kept.X[i]);
        control.push_back(kept.Y[i]);
      }
      if (closed)
      {
        control.push_back(kept.X[0]); // the wrapped control point
        control.push_back(kept.Y[0]);
        U.push_back(t[m - 1] - 1.0);
        U.insert(U.end(), t.begin(), t.end());
        U.push_back(1.0);
        U.push_back(1.0 + t[1]);
      }
      else
      {
        U.push_back(t[0]);
        U.insert(U.end(), t.begin(), t.end());
        U.push_back(t[m - 1]);
      }
      result.Curve = NurbsCurve(2, 2, U, control, {}, closed);
      result.Order = 2;
      result.Fallback = !found;
      // every chain point's distance to the polygon: from Douglas–Peucker's chords
      e.assign(std::size_t(input.Size()), 0.0);
      for (std::size_t k = 0; k + 1 < dominant.size() + (closed ? 1 : 0); ++k)
      {
        const int a = dominant[k];
        const int b = k + 1 < dominant.size() ? dominant[k + 1] : input.Size();
        const int bb = b == input.Size() ? 0 : b;
        const double ax = input.X[a], ay = input.Y[a];
        const double dx = input.X[bb] - ax, dy = input.Y[bb] - ay;
        const double l2 = dx * dx + dy * dy;
        for (int i = a + 1; i < b; ++i)
        {
          const double tt = l2 > 0
            ? std::min(1.0, std::max(0.0, ((input.X[i] - ax) * dx + (input.Y[i] - ay) * dy) / l2))
            : 0;
          e[std::size_t(i)] = std::hypot(input.X[i] - ax - tt * dx, input.Y[i] - ay - tt * dy);
        }
      }
      // the chords are within the dropped points' largest distance of the polyline (see
      // DouglasPeucker): that bound is the curve → polyline error
      result.CurveToPolylineError = polygonError;
    }
    else
    {
      result.Curve = std::move(best.Curve);
      e = std::move(best.Errors);
      s = std::move(best.Params);
      // (the bound of CurveToPolyline takes the deviations at the chain's parameters)
      result.CurveToPolylineError = CurveToPolyline(c, closed, s, result.Curve.GetKnots(),
        result.Curve.GetControlPoints(), order, 1.0, e, 0.0, false);
      SharpenLargest(result.Curve, c, s, 1.0, &e);
    }
  }
  double sum = 0;
  result.MaxError = 0;
  for (double v : e)
  {
    result.MaxError = std::max(result.MaxError, v);
    sum += v * v;
  }
  result.RmsError = std::sqrt(sum / double(e.size()));
  result.HausdorffError = std::max(result.MaxError, result.CurveToPolylineError);
  result.WithinTolerance = result.HausdorffError <= tolerance;
  return result;
}

} // namespace monocle
