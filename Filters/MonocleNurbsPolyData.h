// SPDX-License-Identifier: BSD-3-Clause
// Private to Monocle::Filters: NURBS curves (Core) to the vtkPolyData layout documented in
// vtkMonocleNurbsFit.h, shared by the fit and the reader.
#ifndef MonocleNurbsPolyData_h
#define MonocleNurbsPolyData_h

#include "NurbsCurve.h"

#include <vector>

class vtkPolyData;

namespace monocle
{
/// Samples `curves` (samplesPerSpan per knot span; 2-D curves at height z[i]) into `curves0`
/// (polylines, point data Parameter and Tangent, cell data Order, NumberOfControlPoints, Closed,
/// KnotOffset, ControlPointOffset, field data Knots, Weights, ControlPoints) and their control
/// polygons into `polygons`. Both are reset first.
void NurbsToPolyData(const std::vector<NurbsCurve>& curves, const std::vector<double>& z,
  int samplesPerSpan, vtkPolyData* curves0, vtkPolyData* polygons);
} // namespace monocle

#endif
