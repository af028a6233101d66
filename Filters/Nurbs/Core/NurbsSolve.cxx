// SPDX-License-Identifier: BSD-3-Clause
// §3.1.2–3.1.3 — the fit's parameters and least-squares control points (banded normal equations),
// and the chain as a polyline (Densify). The contract is in NurbsCurve.h.
#include "NurbsBasis.h"
#include "NurbsCurve.h"
#include "NurbsFitDetail.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>

namespace monocle
{
namespace nurbs_detail
{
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

// The normal equations of one least-squares solve (see SolveT), in one of three layouts: an
// open curve's lower band (rows of p + 1 entries), a closed curve's cyclic band sums, or its
// triplets. P > 0: the degree known at compile time (see BasisFunctionsT).
template <int P>
struct NormalEquations
{
  int p, order, distinct, unknowns;
  bool closed;
  // A closed curve with at least 2p + 1 distinct control points: its matrix entries summed
  // here, per row over the 2p + 1 cyclic columns about the diagonal, in the order Eigen's
  // setFromTriplets sums duplicates (insertion order), and handed over once each — the same
  // matrix and sparsity, without a triplet per point and pair.
  bool cyclicBand;
  int cw;
  std::vector<double> bx, by, band;
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double>& cyclicSum;
  std::vector<char>& cyclicUsed;

  NormalEquations(int degree, int distinctPoints, bool isClosed, int points,
    std::vector<double>& sums, std::vector<char>& used)
    : p(degree)
    , order(degree + 1)
    , distinct(distinctPoints)
    , unknowns(isClosed ? distinctPoints : std::max(0, distinctPoints - 2))
    , closed(isClosed)
    , cyclicBand(isClosed && distinctPoints >= 2 * degree + 1)
    , cw(2 * degree + 1)
    , bx(std::size_t(unknowns), 0.0)
    , by(std::size_t(unknowns), 0.0)
    , cyclicSum(sums)
    , cyclicUsed(used)
  {
    if (cyclicBand)
    {
      cyclicSum.assign(std::size_t(unknowns) * cw, 0.0);
      cyclicUsed.assign(std::size_t(unknowns) * cw, 0);
      triplets.reserve(std::size_t(unknowns) * (cw + 1));
    }
    else if (closed)
    {
      triplets.reserve(std::size_t(points) * order * order + unknowns);
    }
    else
    {
      band.assign(std::size_t(unknowns) * order, 0.0);
    }
  }

  // unknown index of stored control point j (−1: fixed end point)
  int Unknown(int j) const
  {
    if (closed)
    {
      return j % distinct;
    }
    return (j == 0 || j == distinct - 1) ? -1 : j - 1;
  }

  // One chain point (rx, ry) with basis N at `span`; `control` holds the fixed end points.
  void Add(const double* N, int span, double rx, double ry, const std::vector<double>& control)
  {
    const int p = P > 0 ? P : this->p; // (a constant when P > 0: the loops unroll)
    const int order = p + 1;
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
      return;
    }
    int index[MaximumOrder + 1];
    for (int j = 0; j <= p; ++j)
    {
      const int cp = span - p + j;
      index[j] = this->Unknown(cp);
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
        if (index[k] >= 0)
        {
          this->AddEntry(index[j], index[k], N[j] * N[k]);
        }
      }
    }
  }

  void AddEntry(int row, int column, double value)
  {
    const int p = P > 0 ? P : this->p;
    const int order = p + 1;
    if (cyclicBand)
    {
      int offset = column - row;
      offset += offset > p ? -distinct : offset < -p ? distinct : 0;
      const std::size_t slot = std::size_t(row) * cw + std::size_t(offset + p);
      cyclicSum[slot] += value;
      cyclicUsed[slot] = 1;
    }
    else if (closed)
    {
      triplets.emplace_back(row, column, value);
    }
    else if (column <= row) // lower band: row index[j], column index[k]
    {
      band[std::size_t(row) * order + (column - row + p)] += value;
    }
  }

  // Solves in place (bx, by become the unknown control points); false if singular.
  bool Solve(double ridge)
  {
    if (!closed)
    {
      for (int j = 0; j < unknowns; ++j)
      {
        band[std::size_t(j) * order + p] += ridge;
      }
      return SolveBanded<P>(band, unknowns, p, bx, by);
    }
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
    bool solved = solver.info() == Eigen::Success;
    if (solved)
    {
      const Eigen::VectorXd px = solver.solve(Eigen::Map<Eigen::VectorXd>(bx.data(), unknowns));
      const Eigen::VectorXd py = solver.solve(Eigen::Map<Eigen::VectorXd>(by.data(), unknowns));
      solved = solver.info() == Eigen::Success;
      std::copy(px.data(), px.data() + unknowns, bx.begin());
      std::copy(py.data(), py.data() + unknowns, by.begin());
    }
    return solved;
  }
};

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
  thread_local std::vector<double> cyclicSum;
  thread_local std::vector<char> cyclicUsed;
  basis.resize(std::size_t(n) * order);
  spans.resize(std::size_t(n));
  for (int i = 0; i < n; ++i)
  {
    spans[i] = SpanNear(knots, p, lastControl, s[i], i ? spans[i - 1] : p);
    BasisFunctionsT<P>(knots, spans[i], s[i], p, &basis[std::size_t(i) * order]);
  }
  NormalEquations<P> normal(p, distinct, closed, n, cyclicSum, cyclicUsed);
  const int unknowns = normal.unknowns;
  if (unknowns > 0)
  {
    for (int i = 0; i < n; ++i)
    {
      normal.Add(&basis[std::size_t(i) * order], spans[i], c.X[i], c.Y[i], control);
    }
    // A vanishing ridge keeps spans without chain points well posed; it is 1e-9 of the data
    // term's scale and changes no fit measurably.
    if (!normal.Solve(1e-9 * double(n) / unknowns))
    {
      throw NurbsError("the least-squares system of the NURBS fit is singular");
    }
    for (int j = 0; j < total; ++j)
    {
      const int u = normal.Unknown(j);
      if (u >= 0)
      {
        if (!std::isfinite(normal.bx[u]) || !std::isfinite(normal.by[u]))
        {
          throw NurbsError("the least-squares system of the NURBS fit could not be solved");
        }
        control[2 * j] = normal.bx[u];
        control[2 * j + 1] = normal.by[u];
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
  int order, int distinct, bool closed, std::vector<double>* deviations)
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

/// The chain as a polyline: consecutive points more than 1.5 px apart (a drawn curve's clicks)
/// are joined by points at most 1 px apart along the segment between them. Least squares only
/// sees the chain's points, so between sparse points the curve was free: a span left without
/// points (the Schoenberg–Whitney condition broken by a knot inserted there) swung tens of pixels
/// off a drawn curve whose every point it met. Pixel chains (steps ≤ √2) are unchanged; a gap
/// gets at most 32 points (longer gaps coarser steps: the fit's cost stays that of the chain).
/// `fine`: every side gets points at most ½ px apart (at least its middle).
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
} // namespace nurbs_detail

NurbsCurve FitNurbsToParameters(
  const double* xy, const double* u, int count, const std::vector<double>& knots, int order)
{
  if (order < 2 || order > nurbs_detail::MaximumOrder || int(knots.size()) < 2 * order ||
    count < 2 || !xy || !u)
  {
    throw NurbsError("FitNurbsToParameters needs an order in [2, 10], at least 2 order knots and "
                     "two points");
  }
  nurbs_detail::Chain c;
  c.X.resize(count);
  c.Y.resize(count);
  std::vector<double> s(u, u + count);
  for (int i = 0; i < count; ++i)
  {
    c.X[i] = xy[2 * i];
    c.Y[i] = xy[2 * i + 1];
  }
  return nurbs_detail::Solve(c, s, knots, order, int(knots.size()) - order, false);
}

} // namespace monocle
