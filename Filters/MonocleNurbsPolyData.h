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
/// The inverse: the curves described by the arrays of `curves0` (as NurbsToPolyData writes them;
/// z of 2-D curves dropped). Throws NurbsError naming what is missing or inconsistent.
std::vector<NurbsCurve> PolyDataToNurbs(vtkPolyData* curves0);
} // namespace monocle

#endif
