// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NurbsBasis.h
 * @brief Internal to Monocle::Core (not installed): the B-spline basis (Cox–de Boor, The NURBS
 * Book's A2.2 and A2.3) and span search shared by NurbsCurve.cxx and the fit's files. The
 * contract is in NurbsCurve.h.
 */
#ifndef monocle_NurbsBasis_h
#define monocle_NurbsBasis_h

#include <algorithm>
#include <cstddef>
#include <vector>

namespace monocle
{
namespace nurbs_detail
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

inline void BasisFunctions(const std::vector<double>& U, int i, double u, int p, double* N)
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

inline void BasisDerivatives(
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

inline int Span(const std::vector<double>& U, int p, int lastControl, double u)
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
} // namespace nurbs_detail
} // namespace monocle

#endif
