// SPDX-License-Identifier: BSD-3-Clause
// Private to GeneralizedCylinder*.cxx (not installed): the steps of §4.1.2's reconstruction that
// live in GeneralizedCylinderSweep.cxx.
#ifndef MonocleGeneralizedCylinderInternal_h
#define MonocleGeneralizedCylinderInternal_h

#include "GeneralizedCylinder.h"

#include <opencv2/core/types.hpp>

#include <vector>

namespace monocle
{
namespace detail
{
/// The main cross-section's shape, un-foreshortened (its samples in the image, its fitted
/// ellipse in `part`, `ratio` = minor / major), as a radius per angle: R bins, unit half-width.
std::vector<double> SectionShape(const std::vector<cv::Point2f>& samples, double ratio, int R,
  const GeneralizedCylinderPart& part);

/// The sweep: rings of R vertices orthogonal to `part.Axis`, scaled by `part.Radii`, the
/// shape's major direction across the axis; fills Vertices, ImagePositions and Rings.
void SweepRings(const std::vector<double>& shape, int R, GeneralizedCylinderPart& part);

/// The mesh's outward normals (fills Normals).
void OutwardNormals(int R, GeneralizedCylinderPart& part);
} // namespace detail
} // namespace monocle

#endif
