// SPDX-License-Identifier: BSD-3-Clause
#include "MonocleNurbsPolyData.h"

#include "FileIO.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace monocle
{

namespace
{
/// The curve sampled for display: samplesPerSpan points per knot span (the last one too for an
/// open curve), each with its Parameter and unit Tangent; 2-D curves at `height`. Returns the
/// points' ids.
std::vector<vtkIdType> SampleCurve(const NurbsCurve& curve, double height, int samplesPerSpan,
  vtkPoints* points, vtkDoubleArray* parameter, vtkDoubleArray* tangent)
{
  const int dim = curve.GetDimension();
  // distinct knot values of the domain: the spans
  std::vector<double> breaks;
  for (double k : curve.GetKnots())
  {
    if (k >= curve.GetFirstParameter() && k <= curve.GetLastParameter() &&
      (breaks.empty() || k > breaks.back()))
    {
      breaks.push_back(k);
    }
  }
  std::vector<vtkIdType> ids;
  double d[9];
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b)
  {
    const bool last = b + 2 == breaks.size();
    for (int k = 0; k < samplesPerSpan + (last && !curve.IsClosed() ? 1 : 0); ++k)
    {
      const double u = breaks[b] + (breaks[b + 1] - breaks[b]) * k / samplesPerSpan;
      curve.Evaluate(u, 1, d);
      ids.push_back(points->InsertNextPoint(d[0], d[1], dim == 3 ? d[2] : height));
      parameter->InsertNextValue(u);
      double t[3] = { d[dim], d[dim + 1], dim == 3 ? d[dim + 2] : 0.0 };
      const double norm = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
      if (norm > 0)
      {
        tangent->InsertNextTuple3(t[0] / norm, t[1] / norm, t[2] / norm);
      }
      else
      {
        tangent->InsertNextTuple3(1, 0, 0);
      }
    }
  }
  return ids;
}
} // namespace

void NurbsToPolyData(const std::vector<NurbsCurve>& curves, const std::vector<double>& z,
  int samplesPerSpan, vtkPolyData* out, vtkPolyData* polygons)
{
  out->Initialize();
  polygons->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> parameter;
  parameter->SetName("Parameter");
  vtkNew<vtkDoubleArray> tangent;
  tangent->SetName("Tangent");
  tangent->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> order, count;
  order->SetName("Order");
  count->SetName("NumberOfControlPoints");
  vtkNew<vtkUnsignedCharArray> closed;
  closed->SetName("Closed");
  vtkNew<vtkIdTypeArray> knotOffset, controlOffset;
  knotOffset->SetName("KnotOffset");
  controlOffset->SetName("ControlPointOffset");
  vtkNew<vtkDoubleArray> knots, weights, control;
  knots->SetName("Knots");
  weights->SetName("Weights");
  control->SetName("ControlPoints");
  control->SetNumberOfComponents(3);
  vtkNew<vtkPoints> polygonPoints;
  polygonPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polygonLines;

  for (std::size_t c = 0; c < curves.size(); ++c)
  {
    const NurbsCurve& curve = curves[c];
    const int dim = curve.GetDimension();
    const double height = c < z.size() ? z[c] : 0.0;
    std::vector<vtkIdType> ids =
      SampleCurve(curve, height, samplesPerSpan, points, parameter, tangent);
    if (curve.IsClosed() && !ids.empty())
    {
      ids.push_back(ids.front());
    }
    lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
    order->InsertNextValue(curve.GetOrder());
    count->InsertNextValue(curve.GetNumberOfControlPoints());
    closed->InsertNextValue(curve.IsClosed() ? 1 : 0);
    knotOffset->InsertNextValue(knots->GetNumberOfTuples());
    controlOffset->InsertNextValue(control->GetNumberOfTuples());
    for (double k : curve.GetKnots())
    {
      knots->InsertNextValue(k);
    }
    std::vector<vtkIdType> polygon;
    for (int i = 0; i < curve.GetNumberOfControlPoints(); ++i)
    {
      const double* p = &curve.GetControlPoints()[std::size_t(i) * dim];
      const double q[3] = { p[0], p[1], dim == 3 ? p[2] : height };
      control->InsertNextTuple(q);
      weights->InsertNextValue(curve.GetWeights()[i]);
      polygon.push_back(polygonPoints->InsertNextPoint(q));
    }
    polygonLines->InsertNextCell(vtkIdType(polygon.size()), polygon.data());
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetPointData()->AddArray(parameter);
  out->GetPointData()->AddArray(tangent);
  for (vtkDataArray* a :
    std::initializer_list<vtkDataArray*>{ order, count, closed, knotOffset, controlOffset })
  {
    out->GetCellData()->AddArray(a);
  }
  out->GetFieldData()->AddArray(knots);
  out->GetFieldData()->AddArray(weights);
  out->GetFieldData()->AddArray(control);
  polygons->SetPoints(polygonPoints);
  polygons->SetLines(polygonLines);
}

std::vector<NurbsCurve> PolyDataToNurbs(vtkPolyData* in)
{
  vtkDataArray* order = in->GetCellData()->GetArray("Order");
  vtkDataArray* count = in->GetCellData()->GetArray("NumberOfControlPoints");
  vtkDataArray* closed = in->GetCellData()->GetArray("Closed");
  vtkDataArray* knotOffset = in->GetCellData()->GetArray("KnotOffset");
  vtkDataArray* controlOffset = in->GetCellData()->GetArray("ControlPointOffset");
  vtkDataArray* knots = in->GetFieldData()->GetArray("Knots");
  vtkDataArray* control = in->GetFieldData()->GetArray("ControlPoints");
  vtkDataArray* weights = in->GetFieldData()->GetArray("Weights");
  if (!order || !count || !knotOffset || !controlOffset || !knots || !control ||
    control->GetNumberOfComponents() != 3)
  {
    throw NurbsError("the input has no NURBS arrays (Order, NumberOfControlPoints, KnotOffset, "
                     "ControlPointOffset, Knots, ControlPoints): connect NURBS Fit or the reader");
  }
  std::vector<NurbsCurve> curves;
  for (vtkIdType c = 0; c < order->GetNumberOfTuples(); ++c)
  {
    const int d = int(order->GetTuple1(c)), n = int(count->GetTuple1(c));
    const vtkIdType k0 = vtkIdType(knotOffset->GetTuple1(c));
    const vtkIdType p0 = vtkIdType(controlOffset->GetTuple1(c));
    if (d < 2 || n < d || k0 < 0 || p0 < 0 || k0 + n + d > knots->GetNumberOfTuples() ||
      p0 + n > control->GetNumberOfTuples())
    {
      throw NurbsError("curve " + std::to_string(c) + ": its offsets or counts are out of range");
    }
    std::vector<double> k, p, w;
    for (int i = 0; i < n + d; ++i)
    {
      k.push_back(knots->GetTuple1(k0 + i));
    }
    for (int i = 0; i < n; ++i)
    {
      p.push_back(control->GetComponent(p0 + i, 0));
      p.push_back(control->GetComponent(p0 + i, 1));
      w.push_back(weights ? weights->GetTuple1(p0 + i) : 1.0);
    }
    curves.emplace_back(d, 2, k, p, w, closed && closed->GetTuple1(c) != 0);
  }
  return curves;
}

//------------------------------------------------------------------------------
bool IsJSONFileName(const std::string& fileName)
{
  return fileName.size() >= 5 && fileName.compare(fileName.size() - 5, 5, ".json") == 0;
}

//------------------------------------------------------------------------------
int FillPolyDataAndOptionalImagePorts(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool PhotoTextureFrame(vtkImageData* photo, double textureOrigin[2], double textureSize[2])
{
  int dims[3];
  photo->GetDimensions(dims);
  double origin[3], spacing[3];
  photo->GetOrigin(origin);
  photo->GetSpacing(spacing);
  int extent[6];
  photo->GetExtent(extent);
  const bool cellPixels =
    !photo->GetPointData()->GetScalars() && photo->GetCellData()->GetScalars();
  for (int k = 0; k < 2; ++k)
  {
    textureOrigin[k] = origin[k] + (extent[2 * k] - (cellPixels ? 0.0 : 0.5)) * spacing[k];
    textureSize[k] = (cellPixels ? dims[k] - 1 : dims[k]) * spacing[k];
  }
  return textureSize[0] != 0 && textureSize[1] != 0;
}

bool WriteTextFile(vtkObject* self, const char* fileName, const std::string& text)
{
  if (!fileName || !*fileName)
  {
    vtkErrorWithObjectMacro(self, "No file name to write the curves to.");
    return false;
  }
  try
  {
    WriteFileAtomically(fileName, text);
  }
  catch (const FileError& e)
  {
    vtkErrorWithObjectMacro(self, << e.what());
    return false;
  }
  return true;
}

} // namespace monocle
