// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Roots.h
 * @brief The bisection every zero-crossing search of Core shares (line crossings of NURBS curves,
 *        §4.2's correspondences): a root of g bracketed in [lo, hi], g(lo) = glo and g(hi) of the
 *        other sign, halved until the bracket is under `width` or after 60 halvings; returns the
 *        bracket's middle.
 */
#ifndef monocle_Roots_h
#define monocle_Roots_h

namespace monocle
{
template <class Function>
double BisectRoot(const Function& g, double lo, double hi, double glo, double width)
{
  for (int k = 0; k < 60 && hi - lo > width; ++k)
  {
    const double mid = 0.5 * (lo + hi), gm = g(mid);
    if ((gm < 0) == (glo < 0))
    {
      lo = mid;
      glo = gm;
    }
    else
    {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}
} // namespace monocle

#endif
