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
void BasisFunctions(const std::vector<double>& U, int i, double u, int p, double* N)
{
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
void BasisDerivatives(
  const std::vector<double>& U, int i, double u, int p, int n, double ders[3][MaximumOrder + 1])
{
  double ndu[MaximumOrder + 1][MaximumOrder + 1], a[2][MaximumOrder + 1];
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
bool SolveBanded(
  std::vector<double>& band, int size, int p, std::vector<double>& bx, std::vector<double>& by)
{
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
NurbsCurve Solve(const Chain& c, const std::vector<double>& s, const std::vector<double>& knots,
  int order, int distinct, bool closed, std::vector<double>* deviations = nullptr)
{
  const int p = order - 1;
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
  std::vector<double> basis(std::size_t(n) * order);
  std::vector<int> spans(n);
  for (int i = 0; i < n; ++i)
  {
    spans[i] = Span(knots, p, lastControl, s[i]);
    BasisFunctions(knots, spans[i], s[i], p, &basis[std::size_t(i) * order]);
  }
  if (unknowns > 0)
  {
    std::vector<double> bx(unknowns, 0.0), by(unknowns, 0.0);
    // A vanishing ridge keeps spans without chain points well posed; it is 1e-9 of the data
    // term's scale and changes no fit measurably.
    const double ridge = 1e-9 * double(n) / unknowns;
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> band;
    if (closed)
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
          if (closed)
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
      solved = SolveBanded(band, unknowns, p, bx, by);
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
/// most 32 points (longer gaps coarser steps: the fit's cost stays that of the chain).
Chain Densify(const Chain& c, bool closed)
{
  const int n = c.Size();
  const int segments = closed ? n : n - 1;
  Chain out;
  for (int i = 0; i < n; ++i)
  {
    out.X.push_back(c.X[i]);
    out.Y.push_back(c.Y[i]);
    if (i == segments)
    {
      break;
    }
    const int j = (i + 1) % n;
    const double d = std::hypot(c.X[j] - c.X[i], c.Y[j] - c.Y[i]);
    const int pieces = d > 1.5 ? std::min(32, int(std::ceil(d))) : 1;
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
  Chain c;
  for (int i = 0; i < count; ++i)
  {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      throw NurbsError("chain point " + std::to_string(i) + " is not finite");
    }
    if (c.Size() && x == c.X.back() && y == c.Y.back())
    {
      continue;
    }
    c.X.push_back(x);
    c.Y.push_back(y);
  }
  if (closed && c.Size() > 1 && c.X.front() == c.X.back() && c.Y.front() == c.Y.back())
  {
    c.X.pop_back();
    c.Y.pop_back();
  }
  if (c.Size() < 2)
  {
    throw NurbsError("a chain needs two distinct points to fit a curve (" + std::to_string(count) +
      " given, all equal)");
  }
  if (closed && c.Size() < 3)
  {
    throw NurbsError("a closed chain needs three distinct points");
  }
  if (c.Size() > 2)
  {
    c = Densify(c, closed);
  }
  NurbsFitResult result;
  const int order = std::min(parameters.Order, c.Size());
  result.Order = order;

  // §3.1.1: the control-point count from a polygonal approximation at the tolerance.
  std::vector<cv::Point2f> polyline(c.Size());
  for (int i = 0; i < c.Size(); ++i)
  {
    polyline[i] = cv::Point2f(float(c.X[i]), float(c.Y[i]));
  }
  std::vector<cv::Point2f> polygon;
  cv::approxPolyDP(polyline, polygon, parameters.Tolerance, closed);
  result.PolygonControlPoints = int(polygon.size());
  const int limit = std::min(parameters.MaximumControlPoints, c.Size());
  int distinct = std::min(std::max(int(polygon.size()), order), std::max(limit, order));

  std::vector<double> knots = UniformKnots(order, distinct, closed);
  const int p = order - 1;
  // the chain's normalised chord (or centripetal) parameters in [0, 1), computed once
  const std::vector<double> unit = Parameters(c, closed, parameters.Parameterization, 0.0, 1.0);
  const auto parameterize = [&](const std::vector<double>& U, int N)
  {
    const double first = closed ? double(p) : U[order - 1];
    const double span = closed ? double(N) : U[N] - U[order - 1];
    std::vector<double> mapped(unit.size());
    for (std::size_t i = 0; i < unit.size(); ++i)
    {
      mapped[i] = first + span * unit[i];
    }
    if (!closed)
    {
      mapped.back() = U[N]; // exactly the end of the domain
    }
    return mapped;
  };
  std::vector<double> s = parameterize(knots, distinct);
  std::vector<double> e;
  NurbsCurve curve = Solve(c, s, knots, order, distinct, closed, &e);

  if (parameters.Mode == NurbsFitMode::Tolerance && !closed && distinct > order)
  {
    // Open curves start from half the paper's count and refine where the bound fails: knot
    // insertion places control points where the curve needs them, in a few rounds (each a fit).
    const int start = std::max(order, (distinct + 1) / 2);
    std::vector<double> U = UniformKnots(order, start, false);
    std::vector<double> sm = parameterize(U, start);
    std::vector<double> ce;
    NurbsCurve candidate = Solve(c, sm, U, order, start, false, &ce);
    distinct = start;
    knots.swap(U);
    s.swap(sm);
    curve = candidate;
    e.swap(ce);
  }
  if (parameters.Mode == NurbsFitMode::Tolerance)
  {
    const auto worst = [&]() { return int(std::max_element(e.begin(), e.end()) - e.begin()); };
    while (e[worst()] > parameters.Tolerance && distinct < limit)
    {
      if (closed)
      {
        // periodic knots stay uniform: one more control point per round (10 % at least)
        distinct = std::min(limit, distinct + std::max(1, distinct / 10));
        knots = UniformKnots(order, distinct, true);
        s = parameterize(knots, distinct);
      }
      else
      {
        // a knot in the middle of every span holding a point beyond the tolerance (parameters
        // unchanged): the worst spans first, all of them in one round
        std::vector<int> spans;
        for (int i = 0; i < c.Size(); ++i)
        {
          if (e[i] > parameters.Tolerance)
          {
            const int span = Span(knots, p, distinct - 1, s[i]);
            if (spans.empty() || spans.back() != span)
            {
              spans.push_back(span);
            }
          }
        }
        std::sort(spans.begin(), spans.end());
        spans.erase(std::unique(spans.begin(), spans.end()), spans.end());
        std::vector<double> added;
        for (int span : spans)
        {
          if (distinct + int(added.size()) >= limit)
          {
            break;
          }
          added.push_back(0.5 * (knots[span] + knots[span + 1]));
        }
        for (double knot : added)
        {
          knots.insert(std::upper_bound(knots.begin() + order, knots.end() - order, knot), knot);
        }
        distinct += int(added.size());
      }
      curve = Solve(c, s, knots, order, distinct, closed, &e);
    }
    // Closed curves, whose knots stay uniform: fewer control points than the paper's count if
    // the bound allows, the smallest uniform count that still holds it (bisection; the error
    // falls as control points are added).
    if (closed && distinct > order)
    {
      // The approximation error of a smooth curve falls about as N^−order: start from the count
      // that predicts (with a 10 % margin), then bisect between what fails and what holds.
      const double worstNow = *std::max_element(e.begin(), e.end());
      int lo = order, hi = distinct; // hi holds the bound
      const auto attempt = [&](int mid)
      {
        const std::vector<double> U = UniformKnots(order, mid, closed);
        const std::vector<double> sm = parameterize(U, mid);
        std::vector<double> ce;
        NurbsCurve candidate = Solve(c, sm, U, order, mid, closed, &ce);
        if (*std::max_element(ce.begin(), ce.end()) > parameters.Tolerance)
        {
          return false;
        }
        distinct = mid;
        knots = U;
        s = sm;
        curve = candidate;
        e.swap(ce);
        return true;
      };
      if (worstNow > 0)
      {
        const double ratio = std::pow(worstNow / parameters.Tolerance, 1.0 / order);
        const int guess = std::max(order, std::min(hi - 1, int(std::ceil(1.1 * distinct * ratio))));
        if (guess < hi)
        {
          if (attempt(guess))
          {
            hi = guess;
          }
          else
          {
            lo = guess + 1;
          }
        }
      }
      while (lo < hi)
      {
        const int mid = (lo + hi) / 2;
        if (attempt(mid))
        {
          hi = mid;
        }
        else
        {
          lo = mid + 1;
        }
      }
    }
  }
  if (parameters.Mode == NurbsFitMode::Tolerance &&
    *std::max_element(e.begin(), e.end()) > parameters.Tolerance)
  {
    // No curve of this order within the control-point limit meets the bound (a chain noisier
    // than the tolerance): the guarantee is kept with the order-2 curve through every chain
    // point, knots at the chain's own parameters.
    const int m = c.Size();
    std::vector<double> t = Parameters(c, closed, parameters.Parameterization, 0.0, 1.0);
    std::vector<double> control;
    std::vector<double> U;
    for (int i = 0; i < m; ++i)
    {
      control.push_back(c.X[i]);
      control.push_back(c.Y[i]);
    }
    if (closed)
    {
      control.push_back(c.X[0]); // the wrapped control point
      control.push_back(c.Y[0]);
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
    curve = NurbsCurve(2, 2, U, control, {}, closed);
    result.Order = 2;
    std::fill(e.begin(), e.end(), 0.0);
  }
  result.Curve = curve;
  double sum = 0;
  for (double v : e)
  {
    result.MaxError = std::max(result.MaxError, v);
    sum += v * v;
  }
  result.RmsError = std::sqrt(sum / e.size());
  return result;
}

} // namespace monocle
