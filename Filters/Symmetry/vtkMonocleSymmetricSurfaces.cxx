// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSymmetricSurfaces.h"

#include "MonocleFilterCamera.h"
#include "MonocleSymmetricOutputs.h"

#include "MonocleSerialPieces.h"

#include "Labels.h"
#include "MonocleNurbsPolyData.h"
#include "PerspectiveSymmetry.h"
#include "SymmetricSurfaces.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkMonocleSymmetricSurfaces);

//------------------------------------------------------------------------------
vtkMonocleSymmetricSurfaces::vtkMonocleSymmetricSurfaces()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMonocleSymmetricSurfaces::~vtkMonocleSymmetricSurfaces() = default;

//------------------------------------------------------------------------------
double vtkMonocleSymmetricSurfaces::PlaneAngleFromCameraPolarAngle(
  double sx, double sy, double polarAngle)
{
  try
  {
    return monocle::PlaneAngleFromCameraPolarAngle({ sx, sy }, polarAngle);
  }
  catch (const std::exception& e)
  {
    vtkGenericWarningMacro(
      "vtkMonocleSymmetricSurfaces::PlaneAngleFromCameraPolarAngle: " << e.what());
    return -1.0;
  }
}

double vtkMonocleSymmetricSurfaces::PlaneAngleFromLengthRatio(const double s[2],
  const double across0[2], const double across1[2], const double inPlane0[2],
  const double inPlane1[2], double ratio)
{
  try
  {
    return monocle::PlaneAngleFromLengthRatio({ s[0], s[1] },
      { { { across0[0], across0[1] }, { across1[0], across1[1] } } },
      { { { inPlane0[0], inPlane0[1] }, { inPlane1[0], inPlane1[1] } } }, ratio);
  }
  catch (const std::exception& e)
  {
    vtkGenericWarningMacro("vtkMonocleSymmetricSurfaces::PlaneAngleFromLengthRatio: " << e.what());
    return -1.0;
  }
}

void vtkMonocleSymmetricSurfaces::AddSurfaceCurve(int surfaceId, int curveId)
{
  this->SurfaceCurves.push_back({ surfaceId, curveId });
  this->Modified();
}

void vtkMonocleSymmetricSurfaces::RemoveAllSurfaceCurves()
{
  if (!this->SurfaceCurves.empty())
  {
    this->SurfaceCurves.clear();
    this->Modified();
  }
}

void vtkMonocleSymmetricSurfaces::AddQuadricSurface(int surfaceId)
{
  this->QuadricSurfaces.push_back(surfaceId);
  this->Modified();
}

void vtkMonocleSymmetricSurfaces::AddParallelSurface(int surfaceId)
{
  this->ParallelSurfaces.push_back(surfaceId);
  this->Modified();
}

void vtkMonocleSymmetricSurfaces::RemoveAllParallelSurfaces()
{
  if (!this->ParallelSurfaces.empty())
  {
    this->ParallelSurfaces.clear();
    this->Modified();
  }
}

void vtkMonocleSymmetricSurfaces::RemoveAllQuadricSurfaces()
{
  if (!this->QuadricSurfaces.empty())
  {
    this->QuadricSurfaces.clear();
    this->Modified();
  }
}

void vtkMonocleSymmetricSurfaces::AddSymmetricPair(int curveId, int partnerCurveId)
{
  this->SymmetricPairs.push_back({ curveId, partnerCurveId });
  this->Modified();
}

void vtkMonocleSymmetricSurfaces::RemoveAllSymmetricPairs()
{
  if (!this->SymmetricPairs.empty())
  {
    this->SymmetricPairs.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMonocleSymmetricSurfaces::FillInputPortInformation(int port, vtkInformation* info)
{
  return monocle::FillPolyDataAndOptionalImagePorts(port, info);
}

namespace
{

// the ids read from several field-data arrays and the filter's own list, as one set
std::set<int> SurfaceIdSet(vtkPolyData* input, const char* arrayName, const std::vector<int>& own)
{
  std::set<int> set(own.begin(), own.end());
  if (vtkDataArray* field = input->GetFieldData()->GetArray(arrayName))
  {
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      set.insert(int(field->GetComponent(t, 0)));
    }
  }
  return set;
}

// §4.2's input in Core's terms, gathered from the labelled curves (Labels.h): which cells take
// part, their partners, the surfaces they make up, and the way back from Core's curve indices to
// the CurveIds the user gave (for the error messages and the edges' CurveId)
struct SymmetryInput
{
  vtkDataArray* Ids = nullptr; // CurveId per cell; the cell index without it
  std::map<int, vtkIdType> CellOfId;
  std::set<vtkIdType> Used; // the cells taking part, in cell order
  std::map<int, monocle::SymmetrySurface> Surfaces;
  std::map<vtkIdType, int> PartnerOf; // cell → its partner's CurveId

  std::vector<monocle::SymmetricCurve> Curves; // Core's curves: the used cells, in cell order
  std::vector<vtkIdType> CellOf;               // Core's curve index → cell
  std::vector<monocle::SymmetrySurface> Groups;

  int IdOf(vtkIdType c) const { return this->Ids ? int(this->Ids->GetComponent(c, 0)) : int(c); }

  /// the CurveId of each of Core's curves
  std::vector<int> CurveIds() const
  {
    std::vector<int> ids;
    for (const vtkIdType cell : this->CellOf)
    {
      ids.push_back(this->IdOf(cell));
    }
    return ids;
  }

  void IndexCells(vtkPolyData* input, vtkIdType cells)
  {
    this->Ids = input->GetCellData()->GetArray(monocle::CurveIdArrayName);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      this->CellOfId[this->IdOf(c)] = c;
    }
  }
};

// §4.2.3 the surfaces (field data and AddSurfaceCurve) and the curves taking part in them, with
// each surface's kind: quadric, parallel to the symmetry plane, mirrored or not
bool GatherSurfaces(vtkObject* self, vtkPolyData* input,
  std::vector<std::array<int, 2>> memberships, const std::vector<int>& quadricSurfaces,
  const std::vector<int>& parallelSurfaces, SymmetryInput& state)
{
  vtkDataArray* surfaceField = input->GetFieldData()->GetArray(monocle::SurfacesArrayName);
  if (surfaceField && surfaceField->GetNumberOfComponents() == 2)
  {
    for (vtkIdType t = 0; t < surfaceField->GetNumberOfTuples(); ++t)
    {
      memberships.push_back(
        { int(surfaceField->GetComponent(t, 0)), int(surfaceField->GetComponent(t, 1)) });
    }
  }
  if (memberships.empty())
  {
    vtkErrorWithObjectMacro(self,
      "No surfaces: field data '"
        << monocle::SurfacesArrayName
        << "' ((SurfaceId, CurveId) tuples) or AddSurfaceCurve must group the curves into "
           "surfaces (§4.2.3).");
    return false;
  }
  for (const auto& membership : memberships)
  {
    const int surface = membership[0];
    const int curve = membership[1];
    if (!state.CellOfId.count(curve))
    {
      vtkErrorWithObjectMacro(
        self, "Surface " << surface << " names curve " << curve << ", which does not exist.");
      return false;
    }
    state.Surfaces[surface].Id = surface;
    state.Surfaces[surface].Curves.push_back(int(state.CellOfId[curve]));
    state.Used.insert(state.CellOfId[curve]);
  }
  const std::set<int> quadrics =
    SurfaceIdSet(input, monocle::QuadricSurfaceIdsArrayName, quadricSurfaces);
  const std::set<int> parallels =
    SurfaceIdSet(input, monocle::ParallelSurfaceIdsArrayName, parallelSurfaces);
  for (auto& entry : state.Surfaces)
  {
    entry.second.Quadric = quadrics.count(entry.first) > 0;
    entry.second.Parallel = parallels.count(entry.first) > 0;
  }
  if (vtkDataArray* unmirrored =
        input->GetFieldData()->GetArray(monocle::UnmirroredSurfaceIdsArrayName))
  {
    for (vtkIdType t = 0; t < unmirrored->GetNumberOfTuples(); ++t)
    {
      auto it = state.Surfaces.find(int(unmirrored->GetComponent(t, 0)));
      if (it != state.Surfaces.end())
      {
        it->second.Mirror = false;
      }
    }
  }
  return true;
}

// §4.2.2 the symmetric pairs: partners from the cell data, then the filter's pairs (which label
// their curves symmetric)
bool GatherPartners(vtkObject* self, vtkPolyData* input, vtkDataArray* labels, vtkIdType cells,
  const std::vector<std::array<int, 2>>& symmetricPairs, SymmetryInput& state)
{
  vtkDataArray* partners = input->GetCellData()->GetArray(monocle::PartnerArrayName);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (int(labels->GetComponent(c, 0)) == monocle::SymmetricPair)
    {
      state.Used.insert(c);
      const int partner = partners ? int(partners->GetComponent(c, 0)) : -1;
      if (partner >= 0)
      {
        state.PartnerOf[c] = partner;
      }
    }
  }
  for (const auto& pair : symmetricPairs)
  {
    for (int k = 0; k < 2; ++k)
    {
      auto it = state.CellOfId.find(pair[std::size_t(k)]);
      if (it == state.CellOfId.end())
      {
        vtkErrorWithObjectMacro(self,
          "The symmetric pair (" << pair[0] << ", " << pair[1] << ") names curve "
                                 << pair[std::size_t(k)] << ", which does not exist.");
        return false;
      }
      state.Used.insert(it->second);
      state.PartnerOf[it->second] = pair[std::size_t(1 - k)];
    }
  }
  return true;
}

// Core's curves (the used cells, in cell order), their partners as Core's indices, and the
// surfaces' curves renumbered the same way
bool BuildCoreCurves(
  vtkObject* self, const std::vector<monocle::NurbsCurve>& nurbs, SymmetryInput& state)
{
  std::map<vtkIdType, int> index;
  for (vtkIdType c : state.Used)
  {
    index[c] = int(state.Curves.size());
    state.CellOf.push_back(c);
    state.Curves.push_back({ nurbs[std::size_t(c)], -1 });
  }
  for (const auto& entry : state.PartnerOf)
  {
    auto it = state.CellOfId.find(entry.second);
    if (it == state.CellOfId.end() || !state.Used.count(it->second))
    {
      vtkErrorWithObjectMacro(self,
        "Curve " << state.IdOf(entry.first) << " names partner " << entry.second
                 << ", which does not exist or is not labelled symmetric ("
                 << monocle::SymmetricPair << ").");
      return false;
    }
    state.Curves[std::size_t(index[entry.first])].Partner = index[it->second];
  }
  for (auto& entry : state.Surfaces)
  {
    for (int& c : entry.second.Curves)
    {
      c = index[c];
    }
    state.Groups.push_back(entry.second);
  }
  return true;
}

// §4.2's parameters from the filter's, and the camera (issue 18) in the photo's world frame
// (pixels scaled by the spacing): under perspective the vanishing point of the symmetry lines
// fixes the plane, so the orthographic freedoms must be off. False (reported) otherwise.
bool SymmetrySetup(vtkMonocleSymmetricSurfaces* self, vtkImageData* photo,
  monocle::SymmetricParameters& parameters, monocle::Camera& camera,
  monocle::PerspectiveSymmetricParameters& perspective)
{
  if (!self->GetEstimateSymmetryDirection())
  {
    const double* direction = self->GetSymmetryDirection();
    parameters.Direction = std::array<double, 2>{ direction[0], direction[1] };
  }
  parameters.PlaneAngle = self->GetPlaneAngle();
  parameters.DepthOffset = self->GetDepthOffset();
  parameters.FlipDepth = self->GetFlipDepth();
  parameters.Closed = self->GetClosed();
  parameters.Samples = self->GetSamples();
  perspective.Symmetry = parameters;
  if (self->GetCamera() != vtkMonocleSymmetricSurfaces::PERSPECTIVE)
  {
    return true;
  }
  if (self->GetFlipDepth() || self->GetDepthOffset() != 0 || !self->GetEstimateSymmetryDirection())
  {
    vtkErrorWithObjectMacro(self,
      "FlipDepth, DepthOffset and a given SymmetryDirection are orthographic "
      "freedoms: under a perspective camera the vanishing point of the symmetry "
      "lines fixes the plane (leave them off, 0 and estimated; give VanishingPoint "
      "instead).");
    return false;
  }
  double spacing[3], origin[3];
  const std::string error = monocle::PerspectiveCameraInWorld(
    photo, self->GetFocalLength(), self->GetPrincipalPoint(), &camera, spacing, origin);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  const double* vanishing = self->GetVanishingPoint();
  if (!std::isnan(vanishing[0]) && !std::isnan(vanishing[1]))
  {
    perspective.VanishingPoint = std::array<double, 2>{ origin[0] + vanishing[0] * spacing[0],
      origin[1] + vanishing[1] * spacing[1] };
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
int vtkMonocleSymmetricSurfaces::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // serial: all the curves (and the whole photo) on piece 0, nothing on the others
  monocle_vtk::RequestEverythingOnPieceZero(
    inputVector, this->GetNumberOfInputPorts(), outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleSymmetricSurfaces::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* photo = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* edgesOut = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  edgesOut->Initialize();
  if (monocle_vtk::RequestedPiece(outputVector) > 0)
  {
    return 1; // serial: the surfaces are built on piece 0 (MonocleSerialPieces.h)
  }
  if (!input)
  {
    vtkErrorMacro("No input curves.");
    return 0;
  }
  vtkDataArray* labels = input->GetCellData()->GetArray(monocle::LabelArrayName);
  if (!labels)
  {
    vtkErrorMacro("The curves have no cell data '"
      << monocle::LabelArrayName << "': label the symmetric pairs (" << monocle::SymmetricPair
      << ").");
    return 0;
  }
  std::vector<monocle::NurbsCurve> nurbs;
  try
  {
    nurbs = monocle::PolyDataToNurbs(input);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Input 0 is not NURBS curves: " << e.what());
    return 0;
  }
  const vtkIdType cells = vtkIdType(nurbs.size());
  SymmetryInput state;
  state.IndexCells(input, cells);
  if (!GatherSurfaces(
        this, input, this->SurfaceCurves, this->QuadricSurfaces, this->ParallelSurfaces, state) ||
    !GatherPartners(this, input, labels, cells, this->SymmetricPairs, state) ||
    !BuildCoreCurves(this, nurbs, state))
  {
    return 0;
  }

  monocle::SymmetricParameters parameters;
  monocle::Camera camera;
  monocle::PerspectiveSymmetricParameters perspective;
  if (!SymmetrySetup(this, photo, parameters, camera, perspective))
  {
    return 0;
  }
  monocle::SymmetricReconstruction result;
  monocle::PerspectiveSymmetricReconstruction seen;
  try
  {
    if (camera.IsPerspective())
    {
      seen = monocle::ReconstructPerspectiveSymmetricSurfaces(
        state.Curves, state.Groups, camera, perspective);
      result = std::move(seen.Model);
    }
    else
    {
      result = monocle::ReconstructSymmetricSurfaces(state.Curves, state.Groups, parameters);
    }
  }
  catch (const std::exception& e)
  {
    // Core speaks of curve indices: name the CurveIds
    std::string message = e.what();
    std::ostringstream names;
    for (std::size_t i = 0; i < state.CellOf.size(); ++i)
    {
      names << (i ? ", " : "") << i << " = CurveId " << state.IdOf(state.CellOf[i]);
    }
    vtkErrorMacro(<< message << " (curves " << names.str() << ")");
    return 0;
  }

  double textureOrigin[2] = { 0, 0 }, textureSize[2] = { 1, 1 };
  if (photo && !monocle::PhotoTextureFrame(photo, textureOrigin, textureSize))
  {
    vtkErrorMacro("The photo (input 1) is empty.");
    return 0;
  }

  monocle_vtk::WriteSurfaces(output, result, photo, textureOrigin, textureSize, this->Closed);
  monocle_vtk::WriteSymmetryFields(output, result, seen, this->PlaneAngle);
  if (auto photoCamera = monocle::PhotoCameraArray(photo, camera))
  {
    output->GetFieldData()->AddArray(photoCamera); // for the writers (vtkMonocleGLTFWriter)
  }
  monocle_vtk::WriteEdges(edgesOut, result, state.CurveIds());
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSymmetricSurfaces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SymmetryDirection: (" << this->SymmetryDirection[0] << ", "
     << this->SymmetryDirection[1] << ")\n";
  os << indent << "EstimateSymmetryDirection: " << this->EstimateSymmetryDirection << "\n";
  os << indent << "PlaneAngle: " << this->PlaneAngle << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << "\n";
  os << indent << "FlipDepth: " << this->FlipDepth << "\n";
  os << indent << "Closed: " << this->Closed << "\n";
  os << indent << "Samples: " << this->Samples << "\n";
  os << indent << "Camera: " << (this->Camera == PERSPECTIVE ? "perspective" : "orthographic")
     << "\n";
  os << indent << "FocalLength: " << this->FocalLength << "\n";
  os << indent << "PrincipalPoint: " << this->PrincipalPoint[0] << ", " << this->PrincipalPoint[1]
     << "\n";
  os << indent << "VanishingPoint: " << this->VanishingPoint[0] << ", " << this->VanishingPoint[1]
     << "\n";
  os << indent << "SurfaceCurves: " << this->SurfaceCurves.size() << "\n";
  os << indent << "SymmetricPairs: " << this->SymmetricPairs.size() << "\n";
  os << indent << "QuadricSurfaces: " << this->QuadricSurfaces.size() << "\n";
  os << indent << "ParallelSurfaces: " << this->ParallelSurfaces.size() << "\n";
}
