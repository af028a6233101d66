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

// the labelling contract (Labels.h): which curves make up which part; false (with the error
// reported on `self`) when a curve's label or part is not one of the contract's
bool GroupCurvesIntoParts(
  vtkObject* self, vtkPolyData* input, std::size_t curveCount, std::map<int, PartCurves>& parts)
{
  vtkDataArray* labels = input->GetCellData()->GetArray(monocle::LabelArrayName);
  vtkDataArray* partIds = input->GetCellData()->GetArray(monocle::PartIdArrayName);
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(curveCount); ++c)
  {
    const int label = ValueOf(labels, c, monocle::Unlabelled);
    const int part = ValueOf(partIds, c, 0);
    if (label < 0 || label >= monocle::CurveLabelCount || part < 0)
    {
      vtkErrorWithObjectMacro(self,
        "Curve " << c << " has Label " << label << " and PartId " << part
                 << ": not a label of Filters/Core/Labels.h or a negative part.");
      return false;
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
    vtkErrorWithObjectMacro(self, "No curve is labelled as a limb edge or a cross-section.");
    return false;
  }
  return true;
}

// the per-part choices the widget stores in the field data (Labels.h): flipped depth signs and
// depth offsets, which override the filter's own FlipDepth and DepthOffset for their part
struct PartChoices
{
  std::set<int> Flipped;
  std::map<int, double> DepthOffsets;
};

bool ReadPartChoices(vtkObject* self, vtkPolyData* input, PartChoices& choices)
{
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::FlipDepthPartIdsArrayName))
  {
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      choices.Flipped.insert(int(field->GetComponent(t, 0)));
    }
  }
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::PartDepthOffsetsArrayName))
  {
    if (field->GetNumberOfComponents() != 2)
    {
      vtkErrorWithObjectMacro(self,
        "Field data '" << monocle::PartDepthOffsetsArrayName
                       << "' must have 2 components (PartId, depth offset).");
      return false;
    }
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      choices.DepthOffsets[int(field->GetComponent(t, 0))] = field->GetComponent(t, 1);
    }
  }
  return true;
}

// §4.1.2 for each part, in PartId order: its two limbs and its cross-sections to a cylinder
struct ReconstructedParts
{
  std::vector<monocle::GeneralizedCylinderPart> Parts;
  std::vector<int> Ids;     // PartId of each reconstructed part
  std::map<int, int> Index; // PartId → index into Parts
};

// one part: the curves' checks, then the orthographic or the perspective reconstruction
bool ReconstructPart(vtkObject* self, int id, const PartCurves& part,
  const std::vector<monocle::NurbsCurve>& curves, const monocle::Camera& camera,
  const monocle::GeneralizedCylinderParameters& partParameters, ReconstructedParts& out)
{
  if (part.Limbs.size() != 2 || part.CrossSections.empty() || part.CrossSections.size() > 2)
  {
    vtkErrorWithObjectMacro(self,
      "Part " << id << " has " << part.Limbs.size() << " limb edges and "
              << part.CrossSections.size()
              << " cross-sections; a generalized cylinder needs 2 and 1 (or 2).");
    return false;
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
      out.Parts.push_back(monocle::ReconstructPerspectiveGeneralizedCylinder(
        curves[part.Limbs[0]], curves[part.Limbs[1]], sections, camera, partParameters)
                            .Part);
    }
    else
    {
      out.Parts.push_back(monocle::ReconstructGeneralizedCylinder(
        curves[part.Limbs[0]], curves[part.Limbs[1]], sections, partParameters));
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "Part " << id << ": " << e.what());
    return false;
  }
  if (out.Parts.back().Depth == monocle::GeneralizedCylinderDepth::UpperSectionFaces)
  {
    // the sign was the default, not evidence (issue 17): say so, and how to turn it over
    vtkWarningWithObjectMacro(self,
      "Part " << id << ": both cross-sections are seen equally whole (or "
              << "equally in part), so the depth sign was not evident; the one "
                 "higher in the image (on the right for level ends) was taken "
                 "as facing the viewer"
              << (partParameters.FlipDepth ? ", then turned over by FlipDepth"
                                           : "; set FlipDepth for the other")
              << ".");
  }
  out.Index[id] = int(out.Ids.size());
  out.Ids.push_back(id);
  return true;
}

bool ReconstructParts(vtkObject* self, const std::map<int, PartCurves>& parts,
  const std::vector<monocle::NurbsCurve>& curves, const monocle::Camera& camera,
  const monocle::GeneralizedCylinderParameters& parameters, const PartChoices& choices,
  ReconstructedParts& out)
{
  for (const auto& entry : parts)
  {
    const int id = entry.first;
    monocle::GeneralizedCylinderParameters partParameters = parameters;
    partParameters.FlipDepth = parameters.FlipDepth != (choices.Flipped.count(id) > 0);
    const auto offset = choices.DepthOffsets.find(id);
    if (offset != choices.DepthOffsets.end())
    {
      partParameters.DepthOffset = offset->second;
    }
    if (!ReconstructPart(self, id, entry.second, curves, camera, partParameters, out))
    {
      return false;
    }
  }
  return true;
}

// the part graph (§4.1): attachments from the input's field data and from AddAttachment; each
// attached part is shifted in depth to meet its parent (Core's AttachParts)
bool AttachReconstructedParts(vtkObject* self, vtkPolyData* input,
  std::vector<std::array<int, 2>> relations, const monocle::Camera& camera,
  ReconstructedParts& reconstructed)
{
  if (vtkDataArray* field = input->GetFieldData()->GetArray(monocle::AttachmentsArrayName))
  {
    if (field->GetNumberOfComponents() != 2)
    {
      vtkErrorWithObjectMacro(self,
        "Field data '" << monocle::AttachmentsArrayName
                       << "' must have 2 components (child PartId, parent PartId).");
      return false;
    }
    for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
    {
      relations.push_back({ int(field->GetComponent(t, 0)), int(field->GetComponent(t, 1)) });
    }
  }
  if (camera.IsPerspective() && !relations.empty())
  {
    vtkErrorWithObjectMacro(self,
      "Attachments under a perspective camera are not supported yet (the part "
      "graph's depth shift is orthographic).");
    return false;
  }
  std::vector<monocle::PartAttachment> attachments;
  for (const auto& relation : relations)
  {
    for (const int part : relation)
    {
      if (!reconstructed.Index.count(part))
      {
        vtkErrorWithObjectMacro(self,
          "An attachment (" << relation[0] << " to " << relation[1] << ") names part " << part
                            << ", which has no curves.");
        return false;
      }
    }
    attachments.push_back({ reconstructed.Index[relation[0]], reconstructed.Index[relation[1]] });
  }
  try
  {
    monocle::AttachParts(reconstructed.Parts, attachments);
  }
  catch (const std::exception& e)
  {
    // Core speaks of indices; name the PartIds
    std::ostringstream names;
    for (size_t i = 0; i < reconstructed.Ids.size(); ++i)
    {
      names << (i ? ", " : "") << i << " = PartId " << reconstructed.Ids[i];
    }
    vtkErrorWithObjectMacro(self, << e.what() << " (parts " << names.str() << ")");
    return false;
  }
  return true;
}

// The mesh of the surfaces of revolution, written straight into preallocated arrays (issue 17:
// inserting point by point, reading each cell's points back through vtkPoints to orient it, cost
// as much as the reconstruction itself). One instance holds the arrays and the write positions.
struct CylinderMesh
{
  int R;        // RingResolution: vertices per ring
  bool Capping; // a triangle fan closes each end
  bool MirrorBackTexture;
  const monocle::Camera& Camera;
  const double* TextureOrigin;
  const double* TextureSize;

  vtkNew<vtkDoubleArray> Coordinates;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> TCoords;
  vtkNew<vtkIntArray> CellPartId;
  vtkNew<vtkIdTypeArray> Offsets, Connectivity;
  double* Xyz = nullptr;
  float* Nxyz = nullptr;
  float* Uv = nullptr;
  vtkIdType* Offset = nullptr;
  vtkIdType* Cell = nullptr;
  int* CellPart = nullptr;
  vtkIdType Point = 0, CellIndex = 0, Written = 0;

  CylinderMesh(int ringResolution, bool capping, bool mirrorBackTexture,
    const monocle::Camera& camera, const double* textureOrigin, const double* textureSize)
    : R(ringResolution)
    , Capping(capping)
    , MirrorBackTexture(mirrorBackTexture)
    , Camera(camera)
    , TextureOrigin(textureOrigin)
    , TextureSize(textureSize)
  {
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
    this->TCoords->SetName("TextureCoordinates");
    this->TCoords->SetNumberOfComponents(2);
    this->CellPartId->SetName(monocle::PartIdArrayName);
  }

  // the sizes of every array, counted before anything is written
  void Allocate(const std::vector<monocle::GeneralizedCylinderPart>& parts)
  {
    vtkIdType pointCount = 0, cellCount = 0, connectivityCount = 0;
    for (const monocle::GeneralizedCylinderPart& gc : parts)
    {
      const bool caps = this->Capping && gc.Rings >= 2;
      pointCount += vtkIdType(gc.Rings) * R + (caps ? 2 * (R + 1) : 0);
      cellCount += vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 2 * R : 0);
      connectivityCount += 4 * vtkIdType(std::max(0, gc.Rings - 1)) * R + (caps ? 6 * R : 0);
    }
    this->Coordinates->SetNumberOfComponents(3);
    this->Coordinates->SetNumberOfTuples(pointCount);
    this->Normals->SetNumberOfTuples(pointCount);
    this->TCoords->SetNumberOfTuples(pointCount);
    this->CellPartId->SetNumberOfValues(cellCount);
    this->Offsets->SetNumberOfValues(cellCount + 1);
    this->Connectivity->SetNumberOfValues(connectivityCount);
    this->Xyz = this->Coordinates->GetPointer(0);
    this->Nxyz = this->Normals->GetPointer(0);
    this->Uv = this->TCoords->GetPointer(0);
    this->Offset = this->Offsets->GetPointer(0);
    this->Cell = this->Connectivity->GetPointer(0);
    this->CellPart = this->CellPartId->GetPointer(0);
    this->Offset[0] = 0;
  }

  // texture: the image position of `seen` (the vertex itself, or its mirrored counterpart)
  void AddVertex(const std::array<double, 3>& p, const std::array<double, 3>& n,
    const std::array<double, 3>& seen)
  {
    std::copy(p.begin(), p.end(), this->Xyz + 3 * this->Point);
    for (int c = 0; c < 3; ++c)
    {
      this->Nxyz[3 * this->Point + c] = float(n[c]);
    }
    // the photo's pixel that saw it: its projection through the camera (orthographic: x, y)
    const std::array<double, 2> image = this->Camera.Project(seen);
    this->Uv[2 * this->Point] = float((image[0] - this->TextureOrigin[0]) / this->TextureSize[0]);
    this->Uv[2 * this->Point + 1] =
      float((image[1] - this->TextureOrigin[1]) / this->TextureSize[1]);
    ++this->Point;
  }

  // cells wound counter-clockwise seen from their vertices' normals, so that renderers'
  // two-sided lighting and back-face culling agree with Normals
  void InsertOriented(vtkIdType count, vtkIdType* ids, int partId)
  {
    double geometric[3] = { 0, 0, 0 }, shading[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < count; ++k)
    {
      const double* a = this->Xyz + 3 * ids[k];
      const double* b = this->Xyz + 3 * ids[k + 1 == count ? 0 : k + 1];
      geometric[0] += (a[1] - b[1]) * (a[2] + b[2]); // Newell's normal
      geometric[1] += (a[2] - b[2]) * (a[0] + b[0]);
      geometric[2] += (a[0] - b[0]) * (a[1] + b[1]);
      for (int c = 0; c < 3; ++c)
      {
        shading[c] += this->Nxyz[3 * ids[k] + c];
      }
    }
    if (geometric[0] * shading[0] + geometric[1] * shading[1] + geometric[2] * shading[2] < 0)
    {
      std::reverse(ids, ids + count);
    }
    std::copy(ids, ids + count, this->Cell + this->Written);
    this->Written += count;
    this->Offset[++this->CellIndex] = this->Written;
    this->CellPart[this->CellIndex - 1] = partId;
  }

  // the rings' vertices, then the quads between consecutive rings
  void AddSurface(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
    const vtkIdType first = this->Point;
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
        this->AddVertex(gc.Vertices[v], gc.Normals[v], gc.Vertices[mirrored ? mirror : v]);
      }
    }
    for (int i = 0; i + 1 < gc.Rings; ++i)
    {
      for (int j = 0; j < R; ++j)
      {
        vtkIdType quad[4] = { first + i * R + j, first + i * R + (j + 1) % R,
          first + (i + 1) * R + (j + 1) % R, first + (i + 1) * R + j };
        this->InsertOriented(4, quad, partId);
      }
    }
  }

  // each end: a fan around its axis point, its normal along the axis, outward
  void AddCaps(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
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
      const vtkIdType rim = this->Point;
      for (int j = 0; j < R; ++j)
      {
        this->AddVertex(gc.Vertices[size_t(end) * R + j], n, gc.Vertices[size_t(end) * R + j]);
      }
      const vtkIdType hub = this->Point;
      this->AddVertex(centre, n, centre);
      for (int j = 0; j < R; ++j)
      {
        vtkIdType triangle[3] = { hub, rim + j, rim + (j + 1) % R };
        this->InsertOriented(3, triangle, partId);
      }
    }
  }

  void AddPart(const monocle::GeneralizedCylinderPart& gc, int partId)
  {
    this->AddSurface(gc, partId);
    if (this->Capping && gc.Rings >= 2)
    {
      this->AddCaps(gc, partId);
    }
  }
};

// the field data that describe each part's axis (§4.1.2): its points, radii, tilt and how the
// depth sign was decided
struct AxisArrays
{
  vtkNew<vtkDoubleArray> Axis;
  vtkNew<vtkDoubleArray> Radii;
  vtkNew<vtkIntArray> AxisPartId;
  vtkNew<vtkDoubleArray> Tilt;
  vtkNew<vtkIntArray> DepthEvidence;
  vtkNew<vtkIntArray> AxisPlaneAssumed;

  AxisArrays()
  {
    this->Axis->SetName("Axis");
    this->Axis->SetNumberOfComponents(3);
    this->Radii->SetName("Radii");
    this->AxisPartId->SetName("AxisPartId");
    this->Tilt->SetName("Tilt");
    this->DepthEvidence->SetName("DepthEvidence");
    this->AxisPlaneAssumed->SetName("AxisPlaneAssumed");
  }

  void AddPart(const monocle::GeneralizedCylinderPart& gc, int id)
  {
    for (size_t i = 0; i < gc.Axis.size(); ++i)
    {
      this->Axis->InsertNextTuple(gc.Axis[i].data());
      this->Radii->InsertNextValue(gc.Radii[i]);
      this->AxisPartId->InsertNextValue(id);
    }
    this->Tilt->InsertNextValue(gc.Tilt * 180.0 / M_PI);
    this->DepthEvidence->InsertNextValue(int(gc.Depth));
    this->AxisPlaneAssumed->InsertNextValue(gc.AxisPlaneAssumed ? 1 : 0);
  }

  void AddTo(vtkFieldData* field)
  {
    field->AddArray(this->Axis);
    field->AddArray(this->Radii);
    field->AddArray(this->AxisPartId);
    field->AddArray(this->Tilt);
    field->AddArray(this->DepthEvidence);
    field->AddArray(this->AxisPlaneAssumed);
  }
};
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
  if (!input->GetCellData()->GetArray(monocle::LabelArrayName))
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
  if (!GroupCurvesIntoParts(this, input, curves.size(), parts))
  {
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

  PartChoices choices;
  ReconstructedParts reconstructed;
  if (!ReadPartChoices(this, input, choices) ||
    !ReconstructParts(this, parts, curves, camera, parameters, choices, reconstructed) ||
    !AttachReconstructedParts(this, input, this->Attachments, camera, reconstructed))
  {
    return 0;
  }

  CylinderMesh mesh(this->RingResolution, this->Capping, this->MirrorBackTexture, camera,
    textureOrigin, textureSize);
  mesh.Allocate(reconstructed.Parts);
  AxisArrays axes;
  for (size_t k = 0; k < reconstructed.Ids.size(); ++k)
  {
    mesh.AddPart(reconstructed.Parts[k], reconstructed.Ids[k]);
    axes.AddPart(reconstructed.Parts[k], reconstructed.Ids[k]);
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetData(mesh.Coordinates);
  vtkNew<vtkCellArray> polys;
  polys->SetData(mesh.Offsets, mesh.Connectivity);
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(mesh.Normals);
  if (photo)
  {
    output->GetPointData()->SetTCoords(mesh.TCoords);
  }
  output->GetCellData()->AddArray(mesh.CellPartId);
  axes.AddTo(output->GetFieldData());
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
