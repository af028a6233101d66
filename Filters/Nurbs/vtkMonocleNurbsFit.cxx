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
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMonocleNurbsFit);

namespace
{
/// One input polyline (§3's data: the points of a traced or drawn edge): its xy points, whether
/// it is closed (its first point repeated, or the input's cell data Closed) and the height of
/// its first point (kept for the output).
struct Polyline
{
  std::vector<double> Xy;
  bool Closed = false;
  double Height = 0;
};

Polyline PolylineOf(vtkPolyData* input, vtkIdList* ids, vtkIdType cellId, vtkDataArray* closedIn)
{
  Polyline line;
  line.Closed = ids->GetNumberOfIds() > 2 && ids->GetId(0) == ids->GetId(ids->GetNumberOfIds() - 1);
  if (closedIn && closedIn->GetTuple1(cellId) != 0)
  {
    line.Closed = true;
  }
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    double p[3];
    input->GetPoint(ids->GetId(k), p);
    line.Xy.push_back(p[0]);
    line.Xy.push_back(p[1]);
  }
  double first[3] = { 0, 0, 0 };
  if (ids->GetNumberOfIds())
  {
    input->GetPoint(ids->GetId(0), first);
  }
  line.Height = first[2];
  return line;
}

/// What the fit says of each curve (cell data: its errors, noise level, fallback) and of the
/// polylines it could not fit (field data FailedCellIds, FailedCellReasons); the first five of
/// each kind are named in the warnings.
struct FitReport
{
  vtkNew<vtkDoubleArray> MaxError, RmsError, CurveError, Hausdorff, Noise;
  vtkNew<vtkUnsignedCharArray> Fallback, BelowNoise;
  vtkNew<vtkIntArray> PolygonCount;
  vtkNew<vtkIdTypeArray> FailedIds;
  vtkNew<vtkStringArray> FailedReasons;
  std::ostringstream Fallbacks, Failures;
  int FallbackCount = 0;

  FitReport()
  {
    this->MaxError->SetName("MaxError");
    this->RmsError->SetName("RmsError");
    this->CurveError->SetName("CurveToPolylineError");
    this->Hausdorff->SetName("HausdorffError");
    this->Noise->SetName("NoiseLevel");
    this->Fallback->SetName("Fallback");
    this->BelowNoise->SetName("ToleranceBelowNoise");
    this->PolygonCount->SetName("PolygonControlPoints");
    this->FailedIds->SetName("FailedCellIds");
    this->FailedReasons->SetName("FailedCellReasons");
  }

  void AddFit(const monocle::NurbsFitResult& r, vtkIdType cellId, std::size_t points)
  {
    this->MaxError->InsertNextValue(r.MaxError);
    this->RmsError->InsertNextValue(r.RmsError);
    this->CurveError->InsertNextValue(r.CurveToPolylineError);
    this->Hausdorff->InsertNextValue(r.HausdorffError);
    this->Noise->InsertNextValue(r.NoiseLevel);
    this->Fallback->InsertNextValue(r.Fallback ? 1 : 0);
    this->BelowNoise->InsertNextValue(r.ToleranceBelowNoise ? 1 : 0);
    this->PolygonCount->InsertNextValue(r.PolygonControlPoints);
    if (r.Fallback && ++this->FallbackCount <= 5)
    {
      this->Fallbacks << "\n  cell " << cellId << ": " << points << " points, noise level "
                      << r.NoiseLevel << (r.ToleranceBelowNoise ? " (above the tolerance)" : "")
                      << ", polygon of " << r.Curve.GetNumberOfControlPoints() << " points";
    }
  }

  void AddFailure(vtkIdType cellId, const char* what)
  {
    this->FailedIds->InsertNextValue(cellId);
    this->FailedReasons->InsertNextValue(what);
    if (this->FailedIds->GetNumberOfTuples() <= 5)
    {
      this->Failures << "\n  cell " << cellId << ": " << what;
    }
  }

  void AddTo(vtkCellData* outCD)
  {
    outCD->AddArray(this->MaxError);
    outCD->AddArray(this->RmsError);
    outCD->AddArray(this->CurveError);
    outCD->AddArray(this->Hausdorff);
    outCD->AddArray(this->Noise);
    outCD->AddArray(this->Fallback);
    outCD->AddArray(this->BelowNoise);
    outCD->AddArray(this->PolygonCount);
  }
};

/// the input cells' data, passed through to the curves fitted from them (the fit's own arrays
/// win)
void PassCellData(
  vtkPolyData* input, const std::vector<vtkIdType>& sourceCells, vtkPolyData* curvesOut)
{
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
}

/// The relations of the labelling contract (Labels.h: parts, surfaces, per-part choices) and
/// whatever else the input carries travel with the curves to the reconstructions; the fit's own
/// arrays (Knots, Weights, ControlPoints, Failed…) are not overwritten.
void PassFieldData(vtkPolyData* input, vtkPolyData* curvesOut)
{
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
}
} // namespace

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

  // §3 for each polyline: a curve fitted, or the polyline reported as failed
  vtkDataArray* closedIn = input->GetCellData()->GetArray("Closed");
  vtkCellArray* lines = input->GetLines();
  std::vector<double> heights;
  std::vector<vtkIdType> sourceCells;
  FitReport report;
  // cell ids of the lines within the input's cells (verts come first)
  const vtkIdType firstLine = input->GetNumberOfVerts();
  vtkNew<vtkIdList> ids;
  const vtkIdType count = lines ? lines->GetNumberOfCells() : 0;
  for (vtkIdType cell = 0; cell < count; ++cell)
  {
    lines->GetCellAtId(cell, ids);
    const vtkIdType cellId = firstLine + cell;
    const Polyline line = PolylineOf(input, ids, cellId, closedIn);
    try
    {
      monocle::NurbsFitResult r =
        monocle::FitNurbs(line.Xy.data(), int(line.Xy.size() / 2), line.Closed, parameters);
      this->Impl->Curves.push_back(r.Curve);
      heights.push_back(line.Height);
      sourceCells.push_back(cellId);
      report.AddFit(r, cellId, line.Xy.size() / 2);
    }
    catch (const std::exception& e)
    {
      report.AddFailure(cellId, e.what());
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
  PassCellData(input, sourceCells, curvesOut);
  report.AddTo(curvesOut->GetCellData());
  PassFieldData(input, curvesOut);
  curvesOut->GetFieldData()->AddArray(report.FailedIds);
  curvesOut->GetFieldData()->AddArray(report.FailedReasons);
  if (report.FallbackCount)
  {
    vtkWarningMacro(<< report.FallbackCount << " of " << count
                    << " polylines have no curve of order " << this->Order << " within the "
                    << "tolerance " << this->Tolerance
                    << " both ways with fewer control points than points: fitted as the order-2 "
                       "polygon of their dominant points instead (cell data Fallback = 1; "
                       "a tolerance below the input's noise needs that):"
                    << report.Fallbacks.str());
  }
  if (report.FailedIds->GetNumberOfTuples())
  {
    vtkWarningMacro(<< report.FailedIds->GetNumberOfTuples() << " of " << count
                    << " polylines could not be fitted:" << report.Failures.str());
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
