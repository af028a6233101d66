// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PerspectiveSymmetryInternal.h
 * @brief Private to Monocle::Core: what PerspectiveSymmetry.cxx (contracts 2-4) and
 *        PerspectiveVanishingPoint.cxx (contract 1) share. The contract is PerspectiveSymmetry.h.
 */
#ifndef MonoclePerspectiveSymmetryInternal_h
#define MonoclePerspectiveSymmetryInternal_h

#include "PerspectiveSymmetry.h"

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <vector>

namespace monocle
{
namespace perspective_detail
{
using Vector3 = Eigen::Vector3d;
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

inline P2 At(const NurbsCurve& curve, double u)
{
  double out[2];
  curve.Evaluate(u, 0, out);
  return { out[0], out[1] };
}

/// Contract 1 on the photo's curves: v in the image frame; throws when at infinity. The joins are
/// centred on centre and scaled by scale; kept and residualDegrees are the consensus's; with
/// radius (f tan α, the plane angle given) v is on the circle of that radius about principal.
P2 FindVanishingPoint(const std::vector<SymmetricCurve>& curves, const P2& centre, double scale,
  int& kept, double& residualDegrees, const P2& principal, std::optional<double> radius);
} // namespace perspective_detail
} // namespace monocle

#endif
