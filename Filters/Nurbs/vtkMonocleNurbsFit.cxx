// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleNurbsFit.h"

#include "MonocleSerialPieces.h"

#include "Labels.h"
#include "MonocleFilterParameters.h"
#include "MonocleNurbsPolyData.h"
#include "NurbsCurve.h"
#include "NurbsIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMonocleNurbsFit);

struct vtkMonocleNurbsFit::Internals
{
  std::vector<monocle::NurbsCurve> Curves;
};

//------------------------------------------------------------------------------
vtkMonocleNurbsFit::vtkMonocleNurbsFit()
  : Impl(new Internals)
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMonocleNurbsFit::~vtkMonocleNurbsFit()
{
  delete this->Impl;
}

//------------------------------------------------------------------------------
int vtkMonocleNurbsFit::GetNumberOfCurves() const
{
  return static_cast<int>(this->Impl->Curves.size());
}

//------------------------------------------------------------------------------
bool vtkMonocleNurbsFit::WriteOBJ(const char* fileName)
{
  return monocle::WriteTextFile(this, fileName, monocle::WriteNurbsOBJ(this->Impl->Curves));
}

bool vtkMonocleNurbsFit::WriteJSON(const char* fileName)
{
  return monocle::WriteTextFile(this, fileName, monocle::WriteNurbsJSON(this->Impl->Curves));
}

//------------------------------------------------------------------------------
int vtkMonocleNurbsFit::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // serial: all the curves (and the whole photo) on piece 0, nothing on the others
  monocle_vtk::RequestEverythingOnPieceZero(
    inputVector, this->GetNumberOfInputPorts(), outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleNurbsFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curvesOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* polygonsOut = vtkPolyData::GetData(outputVector, 1);
  this->Impl->Curves.clear();
  curvesOut->Initialize();
  polygonsOut->Initialize();
  if (monocle_vtk::RequestedPiece(outputVector) > 0)
  {
    return 1; // serial: the curves are fitted on piece 0 (MonocleSerialPieces.h)
  }
  if (!input)
  {
    vtkErrorMacro("No input polylines.");
    return 0;
  }
  const monocle::NurbsFitParameters parameters = monocle::FittingParameters(this);

  vtkDataArray* closedIn = input->GetCellData()->GetArray("Closed");
  vtkCellArray* lines = input->GetLines();
  std::vector<double> heights;
  std::vector<vtkIdType> sourceCells;
  vtkNew<vtkDoubleArray> maxError, rmsError, curveError, hausdorff, noise;
  maxError->SetName("MaxError");
  rmsError->SetName("RmsError");
  curveError->SetName("CurveToPolylineError");
  hausdorff->SetName("HausdorffError");
  noise->SetName("NoiseLevel");
  vtkNew<vtkUnsignedCharArray> fallback, belowNoise;
  fallback->SetName("Fallback");
  belowNoise->SetName("ToleranceBelowNoise");
  std::ostringstream fallbacks;
  int fallbackCount = 0;
  vtkNew<vtkIntArray> polygonCount;
  polygonCount->SetName("PolygonControlPoints");
  vtkNew<vtkIdTypeArray> failedIds;
  failedIds->SetName("FailedCellIds");
  vtkNew<vtkStringArray> failedReasons;
  failedReasons->SetName("FailedCellReasons");
  // cell ids of the lines within the input's cells (verts come first)
  const vtkIdType firstLine = input->GetNumberOfVerts();
  vtkNew<vtkIdList> ids;
  vtkIdType index = 0;
  std::ostringstream failures;
  const vtkIdType count = lines ? lines->GetNumberOfCells() : 0;
  for (vtkIdType cell = 0; cell < count; ++cell, ++index)
  {
    lines->GetCellAtId(cell, ids);
    const vtkIdType cellId = firstLine + cell;
    bool closed =
      ids->GetNumberOfIds() > 2 && ids->GetId(0) == ids->GetId(ids->GetNumberOfIds() - 1);
    if (closedIn && closedIn->GetTuple1(cellId) != 0)
    {
      closed = true;
    }
    std::vector<double> xy;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      xy.push_back(p[0]);
      xy.push_back(p[1]);
    }
    double first[3] = { 0, 0, 0 };
    if (ids->GetNumberOfIds())
    {
      input->GetPoint(ids->GetId(0), first);
    }
    try
    {
      monocle::NurbsFitResult r =
        monocle::FitNurbs(xy.data(), int(xy.size() / 2), closed, parameters);
      this->Impl->Curves.push_back(r.Curve);
      heights.push_back(first[2]);
      sourceCells.push_back(cellId);
      maxError->InsertNextValue(r.MaxError);
      rmsError->InsertNextValue(r.RmsError);
      curveError->InsertNextValue(r.CurveToPolylineError);
      hausdorff->InsertNextValue(r.HausdorffError);
      noise->InsertNextValue(r.NoiseLevel);
      fallback->InsertNextValue(r.Fallback ? 1 : 0);
      belowNoise->InsertNextValue(r.ToleranceBelowNoise ? 1 : 0);
      polygonCount->InsertNextValue(r.PolygonControlPoints);
      if (r.Fallback && ++fallbackCount <= 5)
      {
        fallbacks << "\n  cell " << cellId << ": " << xy.size() / 2 << " points, noise level "
                  << r.NoiseLevel << (r.ToleranceBelowNoise ? " (above the tolerance)" : "")
                  << ", polygon of " << r.Curve.GetNumberOfControlPoints() << " points";
      }
    }
    catch (const std::exception& e)
    {
      failedIds->InsertNextValue(cellId);
      failedReasons->InsertNextValue(e.what());
      if (failedIds->GetNumberOfTuples() <= 5)
      {
        failures << "\n  cell " << cellId << ": " << e.what();
      }
    }
    if (count > 10 && cell % 16 == 0)
    {
      this->UpdateProgress(double(cell) / count);
      if (this->GetAbortExecute())
      {
        this->Impl->Curves.clear();
        return 1;
      }
    }
  }
  monocle::NurbsToPolyData(
    this->Impl->Curves, heights, this->SamplesPerSpan, curvesOut, polygonsOut);
  // the input cells' data, passed through
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = curvesOut->GetCellData();
  vtkNew<vtkCellData> passed;
  passed->CopyAllocate(inCD, vtkIdType(sourceCells.size()));
  for (std::size_t c = 0; c < sourceCells.size(); ++c)
  {
    passed->CopyData(inCD, sourceCells[c], vtkIdType(c));
  }
  for (int a = 0; a < passed->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = passed->GetAbstractArray(a);
    if (array->GetName() && !outCD->HasArray(array->GetName()))
    {
      outCD->AddArray(array);
    }
  }
  outCD->AddArray(maxError);
  outCD->AddArray(rmsError);
  outCD->AddArray(curveError);
  outCD->AddArray(hausdorff);
  outCD->AddArray(noise);
  outCD->AddArray(fallback);
  outCD->AddArray(belowNoise);
  outCD->AddArray(polygonCount);
  // the relations of the labelling contract (Labels.h: parts, surfaces, per-part choices) and
  // whatever else the input carries travel with the curves to the reconstructions; the fit's own
  // arrays (Knots, Weights, ControlPoints, Failed…) are not overwritten
  vtkFieldData* inFD = input->GetFieldData();
  for (int a = 0; a < inFD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = inFD->GetAbstractArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (name && !curvesOut->GetFieldData()->GetAbstractArray(name) &&
      std::string(name) != "FailedCellIds" && std::string(name) != "FailedCellReasons")
    {
      curvesOut->GetFieldData()->AddArray(array);
    }
  }
  curvesOut->GetFieldData()->AddArray(failedIds);
  curvesOut->GetFieldData()->AddArray(failedReasons);
  if (fallbackCount)
  {
    vtkWarningMacro(<< fallbackCount << " of " << count << " polylines have no curve of order "
                    << this->Order << " within the tolerance " << this->Tolerance
                    << " both ways with fewer control points than points: fitted as the order-2 "
                       "polygon of their dominant points instead (cell data Fallback = 1; "
                       "a tolerance below the input's noise needs that):"
                    << fallbacks.str());
  }
  if (failedIds->GetNumberOfTuples())
  {
    vtkWarningMacro(<< failedIds->GetNumberOfTuples() << " of " << count
                    << " polylines could not be fitted:" << failures.str());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleNurbsFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "FitMode: " << (this->FitMode == TOLERANCE ? "Tolerance" : "FixedCount") << "\n";
  os << indent << "Parameterization: "
     << (this->Parameterization == CHORD_LENGTH ? "ChordLength" : "Centripetal") << "\n";
  os << indent << "SamplesPerSpan: " << this->SamplesPerSpan << "\n";
  os << indent << "NumberOfCurves: " << this->GetNumberOfCurves() << "\n";
}
