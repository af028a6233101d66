// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SmoothLocalSymmetry.h
 * @brief §4.1.1 of the paper: the smooth local symmetry between two limb edges, whose centres
 *        are the projection of a generalized cylinder's axis.
 *
 * Numeric contract
 * ----------------
 * Two 2-D NURBS curves c1(s1), c2(s2) (NurbsCurve.h). A pair of points is symmetric (Brady's
 * smooth local symmetry) when the segment r = c2(s2) − c1(s1) makes equal angles with the two
 * tangents, i.e. r·(t2 − t1) = 0 with t2 oriented against t1 (the paper's form); implemented as
 * r·(t1 + t2) = 0 with both unit tangents oriented the same way along the axis (c2 is taken
 * reversed when the curves run in opposite directions, decided by their end points).
 * Pairs whose segment is nearly along a tangent (|r̂·t| > cos 10°) are not symmetry lines.
 *
 * 1. For each of Samples parameters on each curve, the partners on the other curve are all the
 *    zero crossings of that function, bracketed on Samples steps and refined by bisection to
 *    1e-10 of the parameter range.
 * 2. Of these local symmetries, the longest, smoothest consistent chain is kept, by dynamic
 *    programming over the pairs sorted by s1: a chain is monotone in both parameters, its links
 *    join pairs at most MaximumGap (a fraction of each parameter range) apart, and it scores the
 *    parameter range it covers minus Smoothness × the length changes between consecutive lines
 *    beyond the step between their centres (relative to the mean length) and plus 0.1 × the
 *    turn between consecutive lines (radians): an axis may widen or narrow, as a vase does, but not
 *    jump, and stray local symmetries (which cover no more) stay out of the chain.
 * 3. The result: the chain's symmetry lines (the two points, their parameters, the centre — a
 *    point of the projected axis — and the length), ordered along c1.
 *
 * Errors: SymmetryError when the curves are not 2-D or no symmetry line exists (the limbs do not
 * overlap along any common axis), and when there are more than 64 local symmetries per sample
 * on average (a safety net against a dynamic programme of minutes: FuzzGeneralizedCylinder found
 * two point-like limbs, where the function vanishes everywhere and every sample paired with every
 * other, ~10⁵ pairs; a run of exact zeros now gives no pair at all). Smooth limbs give one or two
 * per sample, wiggly ones traced from pixels up to ~24 (measured on ETH-80 cups).
 */
#ifndef monocle_SmoothLocalSymmetry_h
#define monocle_SmoothLocalSymmetry_h

#include "NurbsCurve.h"

#include <stdexcept>
#include <vector>

namespace monocle
{

class SymmetryError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct SymmetryParameters
{
  int Samples = 200;        ///< parameters sampled on each curve (at least 8)
  double MaximumGap = 0.05; ///< largest step between consecutive lines, fraction of a range
  double Smoothness = 1.0;  ///< weight of the length changes along the chain
};

struct SymmetryLine
{
  double S1 = 0, S2 = 0;       ///< parameters on c1 and c2 (c2's own parameterization)
  double P1[2] = { 0, 0 };     ///< c1(S1)
  double P2[2] = { 0, 0 };     ///< c2(S2)
  double Centre[2] = { 0, 0 }; ///< (P1 + P2) / 2: a point of the projected axis
  double Length = 0;           ///< |P2 − P1|
};

struct SymmetryAxis
{
  std::vector<SymmetryLine> Lines; ///< ordered along c1
  bool Reversed = false;           ///< c2 runs against c1
  int LocalSymmetries = 0;         ///< pairs found before the chain was chosen
};

/// §4.1.1. Throws SymmetryError.
SymmetryAxis ComputeSmoothLocalSymmetry(
  const NurbsCurve& c1, const NurbsCurve& c2, const SymmetryParameters& parameters = {});

} // namespace monocle

#endif
