// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleGeneralizedCylinder.h"

#include "MonocleFilterCamera.h"

#include "Camera.h"
#include "GeneralizedCylinder.h"
#include "Labels.h"
#include "MonocleNurbsPolyData.h"
#include "MonocleSerialPieces.h"
#include "Perspective.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMonocleGeneralizedCylinder);

//------------------------------------------------------------------------------
vtkMonocleGeneralizedCylinder::vtkMonocleGeneralizedCylinder()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMonocleGeneralizedCylinder::FillInputPortInformation(int port, vtkInformation* info)
{
  return monocle::FillPolyDataAndOptionalImagePorts(port, info);
}

namespace
{
struct PartCurves
{
  std::vector<vtkIdType> Limbs, CrossSections;
};

int ValueOf(vtkDataArray* array, vtkIdType cell, int fallback)
{
  return array ? static_cast<int>(array->GetComponent(cell, 0)) : fallback;
}
} // namespace

//------------------------------------------------------------------------------
int vtkMonocleGeneralizedCylinder::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // serial: all the curves (and the whole photo) on piece 0, nothing on the others
  monocle_vtk::RequestEverythingOnPieceZero(
    inputVector, this->GetNumberOfInputPorts(), outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleGeneralizedCylinder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* photo = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (output && monocle_vtk::RequestedPiece(outputVector) > 0)
  {
    output->Initialize();
    return 1; // serial: the cylinders are built on piece 0 (MonocleSerialPieces.h)
  }
  if (!input || !output)
  {
    vtkErrorMacro("No input curves.");
    return 0;
  }

  // the labelling contract (Labels.h): which curves make up which part
  vtkDataArray* labels = input->GetCellData()->GetArray(monocle::LabelArrayName);
  vtkDataArray* partIds = input->GetCellData()->GetArray(monocle::PartIdArrayName);
  if (!labels)
  {
    vtkErrorMacro("The curves have no cell data '"
      << monocle::LabelArrayName << "': label two limb edges (" << monocle::LimbEdge
      << ") and a cross-section (" << monocle::CrossSection << ") per part.");
    return 0;
  }
  std::vector<monocle::NurbsCurve> curves;
  try
  {
    curves = monocle::PolyDataToNurbs(input);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Input 0 is not NURBS curves: " << e.what());
    return 0;
  }
  std::map<int, PartCurves> parts;
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(curves.size()); ++c)
  {
    const int label = ValueOf(labels, c, monocle::Unlabelled);
    const int part = ValueOf(partIds, c, 0);
    if (label < 0 || label >= monocle::CurveLabelCount || part < 0)
    {
      vtkErrorMacro("Curve " << c << " has Label " << label << " and PartId " << part
                             << ": not a label of Filters/Core/Labels.h or a negative part.");
      return 0;
    }
    if (label == monocle::LimbEdge)
    {
      parts[part].Limbs.push_back(c);
    }
    else if (label == monocle::CrossSection)
    {
      parts[part].CrossSections.push_back(c);
    }
  }
  if (parts.empty())
  {
    vtkErrorMacro("No curve is labelled as a limb edge or a cross-section.");
    return 0;
  }

  // the photo's texture space: pixel centres at (i + 0.5) / n
  double textureOrigin[2] = { 0, 0 }, textureSize[2] = { 1, 1 };
  if (photo && !monocle::PhotoTextureFrame(photo, textureOrigin, textureSize))
  {
    vtkErrorMacro("The photo (input 1) is empty.");
    return 0;
  }

  // the camera (issue 18), in the photo's world frame: pixels scaled by the spacing
  monocle::Camera camera;
  if (this->Camera == PERSPECTIVE)
  {
    if (this->FlipDepth || this->DepthOffset != 0)
    {
      vtkErrorMacro("FlipDepth and DepthOffset are orthographic freedoms: a perspective camera "
                    "fixes the depth (leave them off and 0).");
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
  }

  monocle::GeneralizedCylinderParameters parameters;
  parameters.DepthOffset = this->DepthOffset;
  parameters.FlipDepth = this->FlipDepth;
  parameters.RingResolution = this->RingResolution;
  parameters.Samples = this->Samples;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TextureCoordinates");
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkIntArray> cellPartId;
  cellPartId->SetName(monocle::PartIdArrayName);
  vtkNew<vtkDoubleArray> axis;
  axis->SetName("Axis");
  axis->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("Radii");
  vtkNew<vtkIntArray> axisPartId;
  axisPartId->SetName("AxisPartId");
  vtkNew<vtkDoubleArray> tilt;
  tilt->SetName("Tilt");
  vtkNew<vtkIntArray> depthEvidence;
  depthEvidence->SetName("DepthEvidence");
  vtkNew<vtkIntArray> axisPlaneAssumed;
  axisPlaneAssumed->SetName("AxisPlaneAssumed");

  // per-part choices (Labels.h): flipped depth signs and depth offsets
  std::set<int> flipped;
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::FlipDepthPartIdsArrayName))
  {
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      flipped.insert(int(field->GetComponent(t, 0)));
    }
  }
  std::map<int, double> depthOffsets;
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::PartDepthOffsetsArrayName))
  {
    if (field->GetNumberOfComponents() != 2)
    {
      vtkErrorMacro("Field data '" << monocle::PartDepthOffsetsArrayName
                                   << "' must have 2 components (PartId, depth offset).");
      return 0;
    }
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      depthOffsets[int(field->GetComponent(t, 0))] = field->GetComponent(t, 1);
    }
  }

  const int R = this->RingResolution;
  std::vector<monocle::GeneralizedCylinderPart> reconstructed;
  std::vector<int> ids;     // PartId of each reconstructed part
  std::map<int, int> index; // PartId → index into reconstructed
  for (const auto& entry : parts)
  {
    const int id = entry.first;
    const PartCurves& part = entry.second;
    if (part.Limbs.size() != 2 || part.CrossSections.empty() || part.CrossSections.size() > 2)
    {
      vtkErrorMacro("Part " << id << " has " << part.Limbs.size() << " limb edges and "
                            << part.CrossSections.size()
                            << " cross-sections; a generalized cylinder needs 2 and 1 (or 2).");
      return 0;
    }
    monocle::GeneralizedCylinderParameters partParameters = parameters;
    partParameters.FlipDepth = parameters.FlipDepth != (flipped.count(id) > 0);
    if (depthOffsets.count(id))
    {
      partParameters.DepthOffset = depthOffsets[id];
    }
    try
    {
      std::vector<monocle::NurbsCurve> sections;
      for (const vtkIdType c : part.CrossSections)
      {
        sections.push_back(curves[std::size_t(c)]);
      }
      if (camera.IsPerspective())
      {
        if (partParameters.FlipDepth || partParameters.DepthOffset != 0)
        {
          throw monocle::PerspectiveError(
            "a per-part FlipDepth or depth offset is orthographic; a perspective camera fixes "
            "the depth");
        }
        reconstructed.push_back(monocle::ReconstructPerspectiveGeneralizedCylinder(
          curves[part.Limbs[0]], curves[part.Limbs[1]], sections, camera, partParameters)
                                  .Part);
      }
      else
      {
        reconstructed.push_back(monocle::ReconstructGeneralizedCylinder(
          curves[part.Limbs[0]], curves[part.Limbs[1]], sections, partParameters));
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Part " << id << ": " << e.what());
      return 0;
    }
    if (reconstructed.back().Depth == monocle::GeneralizedCylinderDepth::UpperSectionFaces)
    {
      // the sign was the default, not evidence (issue 17): say so, and how to turn it over
      vtkWarningMacro("Part " << id << ": both cross-sections are seen equally whole (or "
                              << "equally in part), so the depth sign was not evident; the one "
                                 "higher in the image (on the right for level ends) was taken "
                                 "as facing the viewer"
                              << (partParameters.FlipDepth ? ", then turned over by FlipDepth"
                                                           : "; set FlipDepth for the other")
                              << ".");
    }
    index[id] = int(ids.size());
    ids.push_back(id);
  }

  // the part graph (§4.1): attachments from the input's field data and from AddAttachment
  std::vector<std::array<int, 2>> relations = this->Attachments;
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::AttachmentsArrayName))
  {
    if (field->GetNumberOfComponents() != 2)
    {
      vtkErrorMacro("Field data '" << monocle::AttachmentsArrayName
                                   << "' must have 2 components (child PartId, parent PartId).");
      return 0;
    }
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      relations.push_back({ int(field->GetComponent(t, 0)), int(field->GetComponent(t, 1)) });
    }
  }
  if (camera.IsPerspective() && !relations.empty())
  {
    vtkErrorMacro("Attachments under a perspective camera are not supported yet (the part "
                  "graph's depth shift is orthographic).");
    return 0;
  }
  std::vector<monocle::PartAttachment> attachments;
  for (const auto& relation : relations)
  {
    for (const int part : relation)
    {
      if (!index.count(part))
      {
        vtkErrorMacro("An attachment (" << relation[0] << " to " << relation[1] << ") names part "
                                        << part << ", which has no curves.");
        return 0;
      }
    }
    attachments.push_back({ index[relation[0]], index[relation[1]] });
  }
  try
  {
    monocle::AttachParts(reconstructed, attachments);
  }
  catch (const std::exception& e)
  {
    // Core speaks of indices; name the PartIds
    std::ostringstream names;
    for (size_t i = 0; i < ids.size(); ++i)
    {
      names << (i ? ", " : "") << i << " = PartId " << ids[i];
    }
    vtkErrorMacro(<< e.what() << " (parts " << names.str() << ")");
    return 0;
  }

  // the mesh, written straight into preallocated arrays (issue 17: inserting point by point,
  // reading each cell's points back through vtkPoints to orient it, cost as much as the
  // reconstruction itself)
  vtkIdType pointCount = 0, cellCount = 0, connectivityCount = 0;
  for (const monocle::GeneralizedCylinderPart& gc : reconstructed)
  {
    const bool caps = this->Capping && gc.Rings >= 2;
    pointCount += vtkIdType(gc.Rings) * R + (caps ? 2 * (R + 1) : 0);
    cellCount += vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 2 * R : 0);
    connectivityCount += 4 * vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 6 * R : 0);
  }
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(pointCount);
  points->SetData(coordinates);
  normals->SetNumberOfTuples(pointCount);
  tcoords->SetNumberOfTuples(pointCount);
  cellPartId->SetNumberOfValues(cellCount);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(cellCount + 1);
  connectivity->SetNumberOfValues(connectivityCount);
  double* xyz = coordinates->GetPointer(0);
  float* nxyz = normals->GetPointer(0);
  float* uv = tcoords->GetPointer(0);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* cell = connectivity->GetPointer(0);
  int* cellPart = cellPartId->GetPointer(0);
  vtkIdType point = 0, cellIndex = 0, written = 0;
  offset[0] = 0;
  for (size_t k = 0; k < ids.size(); ++k)
  {
    const int id = ids[k];
    const monocle::GeneralizedCylinderPart& gc = reconstructed[k];
    const vtkIdType first = point;
    // texture: the image position of `seen` (the vertex itself, or its mirrored counterpart)
    const auto addVertex = [&](const std::array<double, 3>& p, const std::array<double, 3>& n,
                             const std::array<double, 3>& seen)
    {
      std::copy(p.begin(), p.end(), xyz + 3 * point);
      for (int c = 0; c < 3; ++c)
      {
        nxyz[3 * point + c] = float(n[c]);
      }
      // the photo's pixel that saw it: its projection through the camera (orthographic: x, y)
      const std::array<double, 2> image = camera.Project(seen);
      uv[2 * point] = float((image[0] - textureOrigin[0]) / textureSize[0]);
      uv[2 * point + 1] = float((image[1] - textureOrigin[1]) / textureSize[1]);
      ++point;
    };
    // cells wound counter-clockwise seen from their vertices' normals, so that renderers'
    // two-sided lighting and back-face culling agree with Normals
    const auto insertOriented = [&](vtkIdType count, vtkIdType* ids)
    {
      double geometric[3] = { 0, 0, 0 }, shading[3] = { 0, 0, 0 };
      for (vtkIdType k = 0; k < count; ++k)
      {
        const double* a = xyz + 3 * ids[k];
        const double* b = xyz + 3 * ids[k + 1 == count ? 0 : k + 1];
        geometric[0] += (a[1] - b[1]) * (a[2] + b[2]); // Newell's normal
        geometric[1] += (a[2] - b[2]) * (a[0] + b[0]);
        geometric[2] += (a[0] - b[0]) * (a[1] + b[1]);
        for (int c = 0; c < 3; ++c)
        {
          shading[c] += nxyz[3 * ids[k] + c];
        }
      }
      if (geometric[0] * shading[0] + geometric[1] * shading[1] + geometric[2] * shading[2] < 0)
      {
        std::reverse(ids, ids + count);
      }
      std::copy(ids, ids + count, cell + written);
      written += count;
      offset[++cellIndex] = written;
      cellPart[cellIndex - 1] = id;
    };
    for (int i = 0; i < gc.Rings; ++i)
    {
      for (int j = 0; j < R; ++j)
      {
        // the photo never saw a back-facing vertex (normal away from the viewer, +z): with
        // MirrorBackTexture it takes the texture of its mirror image through the plane of the
        // axis and the limbs — ring vertex R − 1 − j — when that one faces the viewer
        const size_t v = size_t(i) * R + j, mirror = size_t(i) * R + (R - 1 - j);
        const bool mirrored =
          this->MirrorBackTexture && gc.Normals[v][2] < 0 && gc.Normals[mirror][2] > 0;
        addVertex(gc.Vertices[v], gc.Normals[v], gc.Vertices[mirrored ? mirror : v]);
      }
    }
    for (int i = 0; i + 1 < gc.Rings; ++i)
    {
      for (int j = 0; j < R; ++j)
      {
        vtkIdType quad[4] = { first + i * R + j, first + i * R + (j + 1) % R,
          first + (i + 1) * R + (j + 1) % R, first + (i + 1) * R + j };
        insertOriented(4, quad);
      }
    }
    if (this->Capping && gc.Rings >= 2)
    {
      // each end: a fan around its axis point, its normal along the axis, outward
      for (const int end : { 0, gc.Rings - 1 })
      {
        const auto& centre = gc.Axis[end];
        const auto& other = gc.Axis[end == 0 ? 1 : end - 1];
        std::array<double, 3> n = { centre[0] - other[0], centre[1] - other[1],
          centre[2] - other[2] };
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (double& c : n)
        {
          c = length > 0 ? c / length : 0;
        }
        // the rim again, with the cap's normal (a sharp edge, as vtkPolyDataNormals splits it)
        const vtkIdType rim = point;
        for (int j = 0; j < R; ++j)
        {
          addVertex(gc.Vertices[size_t(end) * R + j], n, gc.Vertices[size_t(end) * R + j]);
        }
        const vtkIdType hub = point;
        addVertex(centre, n, centre);
        for (int j = 0; j < R; ++j)
        {
          vtkIdType triangle[3] = { hub, rim + j, rim + (j + 1) % R };
          insertOriented(3, triangle);
        }
      }
    }
    for (size_t i = 0; i < gc.Axis.size(); ++i)
    {
      axis->InsertNextTuple(gc.Axis[i].data());
      radii->InsertNextValue(gc.Radii[i]);
      axisPartId->InsertNextValue(id);
    }
    tilt->InsertNextValue(gc.Tilt * 180.0 / M_PI);
    depthEvidence->InsertNextValue(int(gc.Depth));
    axisPlaneAssumed->InsertNextValue(gc.AxisPlaneAssumed ? 1 : 0);
  }

  polys->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
  if (photo)
  {
    output->GetPointData()->SetTCoords(tcoords);
  }
  output->GetCellData()->AddArray(cellPartId);
  output->GetFieldData()->AddArray(axis);
  output->GetFieldData()->AddArray(radii);
  output->GetFieldData()->AddArray(axisPartId);
  output->GetFieldData()->AddArray(tilt);
  output->GetFieldData()->AddArray(depthEvidence);
  output->GetFieldData()->AddArray(axisPlaneAssumed);
  if (auto photoCamera = monocle::PhotoCameraArray(photo, camera))
  {
    output->GetFieldData()->AddArray(photoCamera); // for the writers (vtkMonocleGLTFWriter)
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleGeneralizedCylinder::AddAttachment(int childPartId, int parentPartId)
{
  this->Attachments.push_back({ childPartId, parentPartId });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleGeneralizedCylinder::RemoveAllAttachments()
{
  if (!this->Attachments.empty())
  {
    this->Attachments.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMonocleGeneralizedCylinder::GetNumberOfAttachments()
{
  return static_cast<int>(this->Attachments.size());
}

//------------------------------------------------------------------------------
void vtkMonocleGeneralizedCylinder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RingResolution: " << this->RingResolution << "\n";
  os << indent << "Samples: " << this->Samples << "\n";
  os << indent << "FlipDepth: " << this->FlipDepth << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << "\n";
  os << indent << "Capping: " << this->Capping << "\n";
  os << indent << "MirrorBackTexture: " << this->MirrorBackTexture << "\n";
  os << indent << "Camera: " << (this->Camera == PERSPECTIVE ? "perspective" : "orthographic")
     << "\n";
  os << indent << "FocalLength: " << this->FocalLength << "\n";
  os << indent << "PrincipalPoint: " << this->PrincipalPoint[0] << ", " << this->PrincipalPoint[1]
     << "\n";
  os << indent << "Attachments:";
  for (const auto& a : this->Attachments)
  {
    os << " (" << a[0] << " to " << a[1] << ")";
  }
  os << "\n";
}
