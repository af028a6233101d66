// SPDX-License-Identifier: BSD-3-Clause
// Private to Monocle::Filters: NURBS curves (Core) to the vtkPolyData layout documented in
// vtkMonocleNurbsFit.h and back, and the curve files' atomic write, shared by the fit, the
// reader and the writer.
#ifndef MonocleNurbsPolyData_h
#define MonocleNurbsPolyData_h

#include "NurbsCurve.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkInformation;
class vtkObject;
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
/// Writes `text` to `fileName` atomically (Core's WriteFileAtomically), so that a failed write
/// never leaves half a file; on failure (no name, unwritable, rename refused) reports an error on
/// `self` and returns false.
bool WriteTextFile(vtkObject* self, const char* fileName, const std::string& text);
/// The curve files' format by name: true for `.json` (Monocle's JSON), false for OBJ.
bool IsJSONFileName(const std::string& fileName);
/// Input ports 0, a vtkPolyData (the curves of a reconstruction, the model of a writer), and 1, an
/// optional vtkImageData (the photo, the texture): for FillInputPortInformation.
int FillPolyDataAndOptionalImagePorts(int port, vtkInformation* info);
/// The photo's texture space in world coordinates: a world point (x, y) has texture coordinates
/// ((x − origin[0]) / size[0], (y − origin[1]) / size[1]). Pixels as points (VTK's readers): the
/// texture spans half a pixel beyond the first and last point; pixels as cells (ParaView's GDAL
/// reader): it spans the bounds. False for an empty photo.
bool PhotoTextureFrame(vtkImageData* photo, double origin[2], double size[2]);
} // namespace monocle

#endif
