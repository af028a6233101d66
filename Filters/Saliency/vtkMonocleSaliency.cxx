// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSaliency.h"

#include "LargeBuffer.h"
#include "Saliency.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerRequestKey.h" // UPDATE_SPLIT_MODE
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkMonocleSaliency);

namespace
{
monocle::SaliencyParameters Parameters(const vtkMonocleSaliency* self)
{
  auto* s = const_cast<vtkMonocleSaliency*>(self);
  monocle::SaliencyParameters p;
  p.Scale = s->GetScale();
  p.LowThreshold = s->GetLowThreshold();
  p.HighThreshold = s->GetHighThreshold();
  p.ContrastReference = s->GetContrastReference();
  p.DerivativeScale = s->GetDerivativeScale();
  p.TokenTangentWeight = s->GetTokenTangentWeight();
  p.AngularExponent = s->GetAngularExponent();
  p.Method = static_cast<monocle::VotingMethod>(s->GetVotingMethod());
  p.NumberOfThreads = s->GetNumberOfThreads();
  return p;
}

// `previous` when only the filter still holds it (held == 1: the output has let it go, nobody
// took it) and it has the size, else a new array.
vtkSmartPointer<vtkFloatArray> NewMap(
  const char* name, vtkIdType count, const vtkSmartPointer<vtkFloatArray>& previous)
{
  if (previous && previous->GetReferenceCount() == 1 && previous->GetNumberOfValues() == count &&
    previous->GetNumberOfComponents() == 1)
  {
    previous->SetName(name);
    return previous;
  }
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(1);
  if (!a->SetNumberOfValues(count))
  {
    return nullptr;
  }
  // The maps are written once, in full: huge pages spare most page faults (LargeBuffer.h).
  monocle::AdviseHugePages(a->GetPointer(0), std::size_t(count) * sizeof(float));
  return a;
}

// The extent RequestData will be asked for. Under a piece request (UpdatePiece(p, n, ghost), how
// ParaView and pvserver ask) the executive splits UPDATE_EXTENT into piece p, grown by the ghost
// levels, only just before RequestData (vtkStreamingDemandDrivenPipeline::ExecuteDataStart):
// the same split here, so the input asked for covers that piece and its margin.
void PieceExtent(vtkInformation* outInfo, int ext[6])
{
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (pieces <= 1)
  {
    return;
  }
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int ghost = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  int splitMode = vtkExtentTranslator::BLOCK_MODE;
  if (outInfo->Has(vtkExtentTranslator::UPDATE_SPLIT_MODE()))
  {
    splitMode = outInfo->Get(vtkExtentTranslator::UPDATE_SPLIT_MODE());
  }
  int all[6];
  std::copy(ext, ext + 6, all);
  vtkNew<vtkExtentTranslator> translator;
  translator->PieceToExtentThreadSafe(piece, pieces, ghost, all, ext, splitMode, 0);
}

// a photo is one XY image: a non-empty extent, one slice
bool IsOneImage(vtkObject* self, const int inExt[6])
{
  if (inExt[0] > inExt[1] || inExt[2] > inExt[3] || inExt[4] > inExt[5])
  {
    vtkErrorWithObjectMacro(self, "The input image is empty.");
    return false;
  }
  if (inExt[5] != inExt[4])
  {
    vtkErrorWithObjectMacro(self,
      "The input is a 3-D volume (" << (inExt[5] - inExt[4] + 1)
                                    << " slices): the saliency of a photo needs "
                                       "a single XY image.");
    return false;
  }
  return true;
}

// The array whose saliency is computed: the one selected (PhotoArray), or with none named (e.g.
// a ParaView script that did not set PhotoArray) the active point, else cell, scalars.
// `association` says which; null when there is none (reported).
vtkDataArray* PhotoScalars(vtkObject* self, vtkImageData* input, vtkDataArray* scalars,
  vtkInformation* selection, int& association)
{
  const char* name =
    selection->Has(vtkDataObject::FIELD_NAME()) ? selection->Get(vtkDataObject::FIELD_NAME()) : "";
  if (!scalars && (!name || !*name))
  {
    scalars = input->GetPointData()->GetScalars();
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    if (!scalars)
    {
      scalars = input->GetCellData()->GetScalars();
      association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    }
  }
  if (!scalars)
  {
    if (name && *name)
    {
      vtkErrorWithObjectMacro(self, "The input image has no array named '" << name << "'.");
    }
    else
    {
      vtkErrorWithObjectMacro(
        self, "The input image has no point or cell scalars to compute the saliency of.");
    }
  }
  return scalars;
}

// The photo's pixel grid: the points' or the cells' grid of the input (a photo is usually point
// data, VTK's readers; ParaView's GDAL reader gives one cell per pixel), and the piece of it to
// produce.
struct PhotoGrid
{
  bool Cells = false; // one pixel per cell
  int Shrink = 0;     // 1 for cells: one pixel fewer than points along each axis
  int Width = 0, Height = 0;
  vtkIdType Pixels = 0;
  int OutExt[6] = { 0, 0, 0, 0, 0, 0 }; // the piece to produce, clipped to what the input has
};

enum class GridCheck
{
  Ok,
  EmptyPiece, // more pieces than pixels to split: this piece is empty, as it should be
  Failed      // reported on `self`
};

GridCheck SizeTheGrid(vtkObject* self, const int inExt[6], vtkDataArray* scalars,
  vtkIdType maximumPixels, vtkInformation* outInfo, PhotoGrid& grid)
{
  grid.Shrink = grid.Cells ? 1 : 0;
  grid.Width = inExt[1] - inExt[0] + 1 - grid.Shrink;
  grid.Height = inExt[3] - inExt[2] + 1 - grid.Shrink;
  if (grid.Width <= 0 || grid.Height <= 0)
  {
    vtkErrorWithObjectMacro(self, "The input image is empty.");
    return GridCheck::Failed;
  }
  grid.Pixels = vtkIdType(grid.Width) * grid.Height;
  if (grid.Pixels > maximumPixels)
  {
    vtkErrorWithObjectMacro(self,
      "The image has " << grid.Pixels << " pixels, more than MaximumNumberOfPixels ("
                       << maximumPixels << ").");
    return GridCheck::Failed;
  }
  if (scalars->GetNumberOfTuples() != grid.Pixels)
  {
    vtkErrorWithObjectMacro(self,
      "The array " << (scalars->GetName() ? scalars->GetName() : "(unnamed)") << " has "
                   << scalars->GetNumberOfTuples() << " values for " << grid.Pixels << " pixels.");
    return GridCheck::Failed;
  }
  int* outExt = grid.OutExt;
  for (int axis = 0; axis < 2; ++axis)
  {
    outExt[2 * axis] = std::max(outExt[2 * axis], inExt[2 * axis]);
    outExt[2 * axis + 1] = std::min(outExt[2 * axis + 1], inExt[2 * axis + 1]);
  }
  outExt[4] = outExt[5] = inExt[4];
  if (outExt[1] - outExt[0] + 1 - grid.Shrink <= 0 || outExt[3] - outExt[2] + 1 - grid.Shrink <= 0)
  {
    if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      return GridCheck::EmptyPiece;
    }
    vtkErrorWithObjectMacro(self, "The requested extent has no pixel of the input image.");
    return GridCheck::Failed;
  }
  return GridCheck::Ok;
}

// ParaView's GDAL raster reader: the photo's top row first (y down; see the header). Its rows
// can be flipped into the image frame only when it is whole (false, reported, otherwise).
bool IsWholeIfYDown(vtkObject* self, vtkImageData* input, vtkInformationVector** inputVector,
  const int inExt[6], const PhotoGrid& grid, bool& yDown)
{
  yDown = grid.Cells && input->GetFieldData() &&
    input->GetFieldData()->GetAbstractArray("MAP_PROJECTION") != nullptr;
  if (yDown)
  {
    int whole[6];
    inputVector[0]->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    if (inExt[2] != whole[2] || inExt[3] != whole[3])
    {
      vtkErrorWithObjectMacro(self,
        "The input is a y-down raster (ParaView's GDAL reader) and not whole: its rows "
        "cannot be flipped into the image frame.");
      return false;
    }
  }
  return true;
}

// §2.1's input: the photo as grey floats (Saliency.h's ConvertToGrey), whatever its scalar type
bool GreyOf(vtkObject* self, vtkDataArray* scalars, std::vector<float>& grey)
{
  const int components = scalars->GetNumberOfComponents();
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(
        monocle::ConvertToGrey(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), components,
          grey.size(), grey.data()));
      default:
        vtkErrorWithObjectMacro(
          self, "Unsupported scalar type " << scalars->GetDataTypeAsString() << ".");
        return false;
    }
  }
  catch (const monocle::SaliencyError& e)
  {
    vtkErrorWithObjectMacro(self, << e.what());
    return false;
  }
  return true;
}

// a y-down raster's rows turned into the image frame (y up)
void FlipRows(std::vector<float>& grey, int width, int height)
{
  for (int row = 0; row < height / 2; ++row)
  {
    std::swap_ranges(grey.begin() + std::ptrdiff_t(row) * width,
      grey.begin() + std::ptrdiff_t(row + 1) * width,
      grey.begin() + std::ptrdiff_t(height - 1 - row) * width);
  }
}

// The five output maps (Saliency.h's SaliencyMaps), in the order of the previous execution's
// arrays that may be reused.
const char* const MapNames[5] = { "Lambda1", "Lambda2", "Orientation", "CurveSaliency",
  "JunctionSaliency" };

// The executive has emptied the output (PrepareForNewData): a previous array still held by
// someone else (a shallow copy downstream, a Python variable) is left to them. False when out of
// memory (reported), `previous` then unchanged.
bool NewMaps(vtkObject* self, vtkIdType count, vtkSmartPointer<vtkFloatArray> (&previous)[5],
  monocle::SaliencyMaps& maps)
{
  vtkSmartPointer<vtkFloatArray> arrays[5];
  for (int m = 0; m < 5; ++m)
  {
    arrays[m] = NewMap(MapNames[m], count, previous[m]);
  }
  if (!arrays[0] || !arrays[1] || !arrays[2] || !arrays[3] || !arrays[4])
  {
    vtkErrorWithObjectMacro(self, "Out of memory for the output of " << count << " pixels.");
    return false;
  }
  for (int m = 0; m < 5; ++m)
  {
    previous[m] = arrays[m];
  }
  maps.Lambda1 = arrays[0]->GetPointer(0);
  maps.Lambda2 = arrays[1]->GetPointer(0);
  maps.Orientation = arrays[2]->GetPointer(0);
  maps.CurveSaliency = arrays[3]->GetPointer(0);
  maps.JunctionSaliency = arrays[4]->GetPointer(0);
  return true;
}

// §2.1: ComputeSaliency in two steps, so that the grey copy is freed before voting, the stage
// that needs the most memory; the progress is the voting's, and an abort leaves `finished` false.
// False on error (reported).
bool ComputeMaps(vtkMonocleSaliency* self, std::vector<float>& grey, const PhotoGrid& grid,
  const monocle::PixelRegion& region, const monocle::SaliencyMaps& maps,
  monocle::SaliencyWorkspace* workspace, monocle::SaliencyStatistics& stats, bool& finished)
{
  try
  {
    const monocle::SaliencyParameters parameters = Parameters(self);
    monocle::ValidateParameters(parameters);
    stats.NonFinitePixels = monocle::ReplaceNonFinite(grey.data(), grey.size());
    const auto tokens = monocle::ExtractTokens(
      grey.data(), grid.Width, grid.Height, parameters, &stats.ThresholdScale);
    std::vector<float>().swap(grey);
    self->UpdateProgress(0.05);
    if (!self->GetAbortExecute())
    {
      finished = monocle::VoteTokens(
        tokens, region, parameters, maps, &stats,
        [self](double fraction)
        {
          self->UpdateProgress(0.05 + 0.95 * fraction);
          return !self->GetAbortExecute();
        },
        workspace);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "Saliency failed: " << e.what());
    return false;
  }
  return true;
}

// the output: the piece's grid in the input's frame, the maps as point (or cell) data with
// CurveSaliency the active scalars
void WriteMaps(vtkImageData* output, vtkImageData* input, const PhotoGrid& grid,
  const vtkSmartPointer<vtkFloatArray> (&arrays)[5])
{
  int extent[6];
  std::copy(grid.OutExt, grid.OutExt + 6, extent);
  output->SetExtent(extent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  vtkDataSetAttributes* pd =
    grid.Cells ? static_cast<vtkDataSetAttributes*>(output->GetCellData()) : output->GetPointData();
  pd->AddArray(arrays[0]); // Lambda1, in NewMaps' order
  pd->AddArray(arrays[1]);
  pd->AddArray(arrays[2]);
  pd->AddArray(arrays[4]);
  pd->SetScalars(arrays[3]); // CurveSaliency
}
} // namespace

struct vtkMonocleSaliency::OutputArrays
{
  vtkSmartPointer<vtkFloatArray> Maps[5];
};

//------------------------------------------------------------------------------
vtkMonocleSaliency::vtkMonocleSaliency()
  : Workspace(new monocle::SaliencyWorkspace)
  , Previous(new OutputArrays)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkMonocleSaliency::~vtkMonocleSaliency()
{
  delete this->Workspace;
  delete this->Previous;
}

//------------------------------------------------------------------------------
void vtkMonocleSaliency::ReleaseWorkspace()
{
  this->Workspace->Release();
  *this->Previous = OutputArrays();
}

//------------------------------------------------------------------------------
const char* vtkMonocleSaliency::GetFourierInstructionSet()
{
  return monocle::FourierInstructionSet();
}

//------------------------------------------------------------------------------
vtkIdType vtkMonocleSaliency::GetWorkspaceSize()
{
  return static_cast<vtkIdType>(this->Workspace->GetBytes());
}

//------------------------------------------------------------------------------
int vtkMonocleSaliency::GetInputMargin()
{
  return monocle::InputMargin(Parameters(this));
}

//------------------------------------------------------------------------------
int vtkMonocleSaliency::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  // Any piece can be produced (with a ghost margin of input), so streamers and ParaView's
  // parallel pieces may split the image.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleSaliency::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6], ext[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  PieceExtent(outInfo, ext);
  const monocle::SaliencyParameters p = Parameters(this);
  if (!monocle::IsLocalDetector(p) || ext[0] > ext[1] || ext[2] > ext[3])
  {
    // Canny's hysteresis links edges across the whole image: its tokens need all of it.
    std::copy(whole, whole + 6, ext);
  }
  else
  {
    const int margin = monocle::InputMargin(p);
    for (int axis = 0; axis < 2; ++axis)
    {
      ext[2 * axis] = std::max(whole[2 * axis], ext[2 * axis] - margin);
      ext[2 * axis + 1] = std::min(whole[2 * axis + 1], ext[2 * axis + 1] + margin);
    }
    ext[4] = whole[4];
    ext[5] = whole[5];
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext, 6);
  // The input is asked by extent alone. The executive copies our piece request upstream, and a
  // reader that splits its image would then give only its own piece of that extent (no voting
  // margin, not the whole photo for the hysteresis); a reader that cannot split (ParaView's GDAL
  // reader) would give nothing on pieces > 0.
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleSaliency::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->NumberOfTokens = 0;
  this->NumberOfNonFinitePixels = 0;
  this->FlippedRows = 0;
  output->Initialize();
  if (!input)
  {
    vtkErrorMacro("No input image.");
    return 0;
  }
  PhotoGrid grid;
  int inExt[6];
  input->GetExtent(inExt);
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), grid.OutExt);
  if (!IsOneImage(this, inExt))
  {
    return 0;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  vtkInformation* selection = this->GetInputArrayInformation(0);
  vtkDataArray* scalars = PhotoScalars(this, input, selected, selection, association);
  if (!scalars)
  {
    return 0;
  }
  grid.Cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  switch (SizeTheGrid(this, inExt, scalars, this->MaximumNumberOfPixels, outInfo, grid))
  {
    case GridCheck::Ok:
      break;
    case GridCheck::EmptyPiece:
      return 1;
    case GridCheck::Failed:
      return 0;
  }

  bool yDown = false;
  if (!IsWholeIfYDown(this, input, inputVector, inExt, grid, yDown))
  {
    return 0;
  }

  std::vector<float> grey(static_cast<std::size_t>(grid.Pixels));
  monocle::AdviseHugePages(grey.data(), grey.size() * sizeof(float));
  if (!GreyOf(this, scalars, grey))
  {
    return 0;
  }
  if (yDown)
  {
    FlipRows(grey, grid.Width, grid.Height);
    this->FlippedRows = 1;
  }

  const int* outExt = grid.OutExt;
  monocle::PixelRegion region;
  region.X0 = outExt[0] - inExt[0];
  region.Y0 = outExt[2] - inExt[2];
  region.Width = outExt[1] - outExt[0] + 1 - grid.Shrink;
  region.Height = outExt[3] - outExt[2] + 1 - grid.Shrink;
  monocle::SaliencyMaps maps;
  if (!NewMaps(this, vtkIdType(region.Width) * region.Height, this->Previous->Maps, maps))
  {
    return 0;
  }

  monocle::SaliencyStatistics stats;
  bool finished = false;
  if (!ComputeMaps(this, grey, grid, region, maps, this->Workspace, stats, finished))
  {
    return 0;
  }
  this->NumberOfNonFinitePixels = static_cast<vtkIdType>(stats.NonFinitePixels);
  if (stats.NonFinitePixels)
  {
    vtkWarningMacro(<< stats.NonFinitePixels << " NaN/Inf pixels were replaced by 0.");
  }
  if (!finished)
  {
    return 1; // aborted: leave the output empty
  }
  this->NumberOfTokens = static_cast<vtkIdType>(stats.Tokens);
  this->ThresholdScale = stats.ThresholdScale;
  this->VotingMethodUsed = static_cast<int>(stats.MethodUsed);

  WriteMaps(output, input, grid, this->Previous->Maps);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSaliency::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "LowThreshold: " << this->LowThreshold << "\n";
  os << indent << "HighThreshold: " << this->HighThreshold << "\n";
  os << indent << "ContrastReference: " << this->ContrastReference << "\n";
  os << indent << "DerivativeScale: " << this->DerivativeScale << "\n";
  os << indent << "TokenTangentWeight: " << this->TokenTangentWeight << "\n";
  os << indent << "AngularExponent: " << this->AngularExponent << "\n";
  os << indent << "VotingMethod: "
     << monocle::VotingMethodName(static_cast<monocle::VotingMethod>(this->VotingMethod)) << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MaximumNumberOfPixels: " << this->MaximumNumberOfPixels << "\n";
  os << indent << "NumberOfTokens: " << this->NumberOfTokens << "\n";
  os << indent << "VotingMethodUsed: "
     << monocle::VotingMethodName(static_cast<monocle::VotingMethod>(this->VotingMethodUsed))
     << "\n";
  os << indent << "NumberOfNonFinitePixels: " << this->NumberOfNonFinitePixels << "\n";
  os << indent << "ThresholdScale: " << this->ThresholdScale << "\n";
  os << indent << "FlippedRows: " << this->FlippedRows << "\n";
  os << indent << "WorkspaceSize: " << this->Workspace->GetBytes() << "\n";
}
