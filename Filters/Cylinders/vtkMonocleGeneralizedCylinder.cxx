// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleGeneralizedCylinder.h"

#include "MonocleCylinderMesh.h"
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

// A perspective camera (issue 18) in the photo's world frame, pixels scaled by the spacing; it
// fixes the depth, so the orthographic freedoms must be off. False (reported) otherwise.
bool PerspectiveCamera(vtkObject* self, vtkImageData* photo, bool flipDepth, double depthOffset,
  double focalLength, const double principalPoint[2], monocle::Camera& camera)
{
  if (flipDepth || depthOffset != 0)
  {
    vtkErrorWithObjectMacro(self,
      "FlipDepth and DepthOffset are orthographic freedoms: a perspective camera "
      "fixes the depth (leave them off and 0).");
    return false;
  }
  double spacing[3], origin[3];
  const std::string error =
    monocle::PerspectiveCameraInWorld(photo, focalLength, principalPoint, &camera, spacing, origin);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << error);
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
  if (this->Camera == PERSPECTIVE &&
    !PerspectiveCamera(this, photo, this->FlipDepth, this->DepthOffset, this->FocalLength,
      this->PrincipalPoint, camera))
  {
    return 0;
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

  monocle_vtk::CylinderMesh mesh(this->RingResolution, this->Capping, this->MirrorBackTexture,
    camera, textureOrigin, textureSize);
  mesh.Allocate(reconstructed.Parts);
  monocle_vtk::AxisArrays axes;
  for (size_t k = 0; k < reconstructed.Ids.size(); ++k)
  {
    mesh.AddPart(reconstructed.Parts[k], reconstructed.Ids[k]);
    axes.AddPart(reconstructed.Parts[k], reconstructed.Ids[k]);
  }

  mesh.AddTo(output, photo != nullptr);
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
