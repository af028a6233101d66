// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSymmetricSurfaces.h"

#include "MonocleFilterCamera.h"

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
vtkSmartPointer<vtkIntArray> NamedIntArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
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
  vtkDataArray* ids = input->GetCellData()->GetArray(monocle::CurveIdArrayName);
  vtkDataArray* partners = input->GetCellData()->GetArray(monocle::PartnerArrayName);
  const vtkIdType cells = vtkIdType(nurbs.size());
  std::map<int, vtkIdType> cellOfId;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    cellOfId[ids ? int(ids->GetComponent(c, 0)) : int(c)] = c;
  }
  const auto idOf = [&](vtkIdType c) { return ids ? int(ids->GetComponent(c, 0)) : int(c); };

  // the surfaces (field data) and the curves taking part
  std::map<int, monocle::SymmetrySurface> surfaces;
  std::set<vtkIdType> used;
  std::vector<std::array<int, 2>> memberships = this->SurfaceCurves;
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
    vtkErrorMacro("No surfaces: field data '"
      << monocle::SurfacesArrayName
      << "' ((SurfaceId, CurveId) tuples) or AddSurfaceCurve must group the curves into "
         "surfaces (§4.2.3).");
    return 0;
  }
  for (const auto& membership : memberships)
  {
    const int surface = membership[0];
    const int curve = membership[1];
    if (!cellOfId.count(curve))
    {
      vtkErrorMacro("Surface " << surface << " names curve " << curve << ", which does not exist.");
      return 0;
    }
    surfaces[surface].Id = surface;
    surfaces[surface].Curves.push_back(int(cellOfId[curve]));
    used.insert(cellOfId[curve]);
  }
  std::set<int> quadrics(this->QuadricSurfaces.begin(), this->QuadricSurfaces.end());
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::QuadricSurfaceIdsArrayName))
  {
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      quadrics.insert(int(field->GetComponent(t, 0)));
    }
  }
  std::set<int> parallels(this->ParallelSurfaces.begin(), this->ParallelSurfaces.end());
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::ParallelSurfaceIdsArrayName))
  {
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      parallels.insert(int(field->GetComponent(t, 0)));
    }
  }
  for (auto& entry : surfaces)
  {
    entry.second.Quadric = quadrics.count(entry.first) > 0;
    entry.second.Parallel = parallels.count(entry.first) > 0;
  }
  if (vtkDataArray* unmirrored =
        input->GetFieldData()->GetArray(monocle::UnmirroredSurfaceIdsArrayName))
  {
    for (vtkIdType t = 0; t < unmirrored->GetNumberOfTuples(); ++t)
    {
      auto it = surfaces.find(int(unmirrored->GetComponent(t, 0)));
      if (it != surfaces.end())
      {
        it->second.Mirror = false;
      }
    }
  }
  // partners: cell data, then the filter's pairs (which label their curves symmetric)
  std::map<vtkIdType, int> partnerOf;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (int(labels->GetComponent(c, 0)) == monocle::SymmetricPair)
    {
      used.insert(c);
      const int partner = partners ? int(partners->GetComponent(c, 0)) : -1;
      if (partner >= 0)
      {
        partnerOf[c] = partner;
      }
    }
  }
  for (const auto& pair : this->SymmetricPairs)
  {
    for (int k = 0; k < 2; ++k)
    {
      auto it = cellOfId.find(pair[std::size_t(k)]);
      if (it == cellOfId.end())
      {
        vtkErrorMacro("The symmetric pair (" << pair[0] << ", " << pair[1] << ") names curve "
                                             << pair[std::size_t(k)] << ", which does not exist.");
        return 0;
      }
      used.insert(it->second);
      partnerOf[it->second] = pair[std::size_t(1 - k)];
    }
  }
  // Core's curves: the used cells, in cell order
  std::vector<monocle::SymmetricCurve> curves;
  std::map<vtkIdType, int> index;
  std::vector<vtkIdType> cellOf;
  for (vtkIdType c : used)
  {
    index[c] = int(curves.size());
    cellOf.push_back(c);
    curves.push_back({ nurbs[std::size_t(c)], -1 });
  }
  for (const auto& entry : partnerOf)
  {
    auto it = cellOfId.find(entry.second);
    if (it == cellOfId.end() || !used.count(it->second))
    {
      vtkErrorMacro("Curve " << idOf(entry.first) << " names partner " << entry.second
                             << ", which does not exist or is not labelled symmetric ("
                             << monocle::SymmetricPair << ").");
      return 0;
    }
    curves[std::size_t(index[entry.first])].Partner = index[it->second];
  }
  std::vector<monocle::SymmetrySurface> groups;
  for (auto& entry : surfaces)
  {
    for (int& c : entry.second.Curves)
    {
      c = index[c];
    }
    groups.push_back(entry.second);
  }

  monocle::SymmetricParameters parameters;
  if (!this->EstimateSymmetryDirection)
  {
    parameters.Direction =
      std::array<double, 2>{ this->SymmetryDirection[0], this->SymmetryDirection[1] };
  }
  parameters.PlaneAngle = this->PlaneAngle;
  parameters.DepthOffset = this->DepthOffset;
  parameters.FlipDepth = this->FlipDepth;
  parameters.Closed = this->Closed;
  parameters.Samples = this->Samples;
  // the camera (issue 18), in the photo's world frame: pixels scaled by the spacing
  monocle::Camera camera;
  monocle::PerspectiveSymmetricParameters perspective;
  perspective.Symmetry = parameters;
  if (this->Camera == PERSPECTIVE)
  {
    if (this->FlipDepth || this->DepthOffset != 0 || !this->EstimateSymmetryDirection)
    {
      vtkErrorMacro("FlipDepth, DepthOffset and a given SymmetryDirection are orthographic "
                    "freedoms: under a perspective camera the vanishing point of the symmetry "
                    "lines fixes the plane (leave them off, 0 and estimated; give VanishingPoint "
                    "instead).");
      return 0;
    }
    double spacing[3], origin[3];
    const std::string error = monocle::PerspectiveCameraInWorld(
      photo, this->FocalLength, this->PrincipalPoint, &camera, spacing, origin);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    if (!std::isnan(this->VanishingPoint[0]) && !std::isnan(this->VanishingPoint[1]))
    {
      perspective.VanishingPoint =
        std::array<double, 2>{ origin[0] + this->VanishingPoint[0] * spacing[0],
          origin[1] + this->VanishingPoint[1] * spacing[1] };
    }
  }
  monocle::SymmetricReconstruction result;
  monocle::PerspectiveSymmetricReconstruction seen;
  try
  {
    if (camera.IsPerspective())
    {
      seen = monocle::ReconstructPerspectiveSymmetricSurfaces(curves, groups, camera, perspective);
      result = std::move(seen.Model);
    }
    else
    {
      result = monocle::ReconstructSymmetricSurfaces(curves, groups, parameters);
    }
  }
  catch (const std::exception& e)
  {
    // Core speaks of curve indices: name the CurveIds
    std::string message = e.what();
    std::ostringstream names;
    for (std::size_t i = 0; i < cellOf.size(); ++i)
    {
      names << (i ? ", " : "") << i << " = CurveId " << idOf(cellOf[i]);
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

  // output 0: the surfaces
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TextureCoordinates");
  tcoords->SetNumberOfComponents(2);
  auto surfaceIds = NamedIntArray("SurfaceId");
  auto mirrored = NamedIntArray("Mirrored");
  auto quadric = NamedIntArray("Quadric");
  auto closing = NamedIntArray("Closing");
  auto modelVertex = NamedIntArray("ModelVertexId");
  for (const auto& mesh : result.Surfaces)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (std::size_t i = 0; i < mesh.Vertices.size(); ++i)
    {
      const auto& v = mesh.Vertices[i];
      points->InsertNextPoint(v.Position.data());
      modelVertex->InsertNextValue(mesh.ModelVertices[i]);
      normals->InsertNextTuple(mesh.Normals[i].data());
      if (photo)
      {
        tcoords->InsertNextTuple2((v.Image[0] - textureOrigin[0]) / textureSize[0],
          (v.Image[1] - textureOrigin[1]) / textureSize[1]);
      }
    }
    for (const auto& t : mesh.Triangles)
    {
      const vtkIdType tri[3] = { first + t[0], first + t[1], first + t[2] };
      triangles->InsertNextCell(3, tri);
      surfaceIds->InsertNextValue(mesh.Id);
      mirrored->InsertNextValue(mesh.Mirrored ? 1 : 0);
      quadric->InsertNextValue(mesh.Quadric ? 1 : 0);
      closing->InsertNextValue(mesh.Closing ? 1 : 0);
    }
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->SetNormals(normals);
  if (photo)
  {
    output->GetPointData()->SetTCoords(tcoords);
  }
  output->GetCellData()->AddArray(surfaceIds);
  output->GetCellData()->AddArray(mirrored);
  output->GetCellData()->AddArray(quadric);
  output->GetPointData()->AddArray(modelVertex);
  if (this->Closed)
  {
    output->GetCellData()->AddArray(closing);
    auto closed = NamedIntArray("Closed");
    closed->InsertNextValue(result.Closed ? 1 : 0);
    output->GetFieldData()->AddArray(closed);
  }
  vtkNew<vtkDoubleArray> direction;
  direction->SetName("SymmetryDirection");
  direction->SetNumberOfComponents(2);
  direction->InsertNextTuple2(result.Direction[0], result.Direction[1]);
  vtkNew<vtkDoubleArray> residual;
  residual->SetName("DirectionResidual");
  residual->InsertNextValue(result.DirectionResidual);
  auto estimated = NamedIntArray("DirectionEstimated");
  estimated->InsertNextValue(result.DirectionEstimated ? 1 : 0);
  vtkNew<vtkDoubleArray> angle;
  angle->SetName("PlaneAngle");
  angle->InsertNextValue(seen.Perspective ? seen.PlaneAngle : this->PlaneAngle);
  if (seen.Perspective)
  {
    vtkNew<vtkDoubleArray> vanishing;
    vanishing->SetName("VanishingPoint");
    vanishing->SetNumberOfComponents(2);
    vanishing->InsertNextTuple2(seen.VanishingPoint[0], seen.VanishingPoint[1]);
    vtkNew<vtkDoubleArray> normal;
    normal->SetName("SymmetryPlaneNormal");
    normal->SetNumberOfComponents(3);
    normal->InsertNextTuple3(seen.Normal[0], seen.Normal[1], seen.Normal[2]);
    output->GetFieldData()->AddArray(vanishing);
    output->GetFieldData()->AddArray(normal);
  }
  auto correspondences = NamedIntArray("Correspondences");
  correspondences->InsertNextValue(result.Correspondences);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         direction, residual, estimated, angle, correspondences })
  {
    output->GetFieldData()->AddArray(a);
  }
  if (auto photoCamera = monocle::PhotoCameraArray(photo, camera))
  {
    output->GetFieldData()->AddArray(photoCamera); // for the writers (vtkMonocleGLTFWriter)
  }

  // output 1: the 3-D edges, visible and occluded parts as separate polylines
  vtkNew<vtkPoints> edgePoints;
  edgePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto curveIds = NamedIntArray(monocle::CurveIdArrayName);
  auto occluded = NamedIntArray("Occluded");
  auto sources = NamedIntArray("Source");
  for (const auto& edge : result.Edges)
  {
    for (const bool hidden : { false, true })
    {
      std::vector<vtkIdType> line;
      for (const auto& p : edge.Points)
      {
        if ((p.Source == monocle::SymmetricPoint::Occluded) == hidden)
        {
          line.push_back(edgePoints->InsertNextPoint(p.Position.data()));
          sources->InsertNextValue(p.Source);
        }
      }
      if (line.size() >= 2)
      {
        lines->InsertNextCell(vtkIdType(line.size()), line.data());
        curveIds->InsertNextValue(idOf(cellOf[std::size_t(edge.Curve)]));
        occluded->InsertNextValue(hidden ? 1 : 0);
      }
      else if (line.size() == 1)
      {
        // a lone point makes no polyline: drop it and its Source
        edgePoints->GetData()->SetNumberOfTuples(edgePoints->GetNumberOfPoints() - 1);
        sources->SetNumberOfTuples(sources->GetNumberOfTuples() - 1);
      }
    }
  }
  edgesOut->SetPoints(edgePoints);
  edgesOut->SetLines(lines);
  edgesOut->GetCellData()->AddArray(curveIds);
  edgesOut->GetCellData()->AddArray(occluded);
  edgesOut->GetPointData()->AddArray(sources);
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
