// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleEdgeTracer.h"

#include "MonocleSerialPieces.h"

#include "EdgeTracer.h"
#include "MonocleFilterParameters.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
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
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkMonocleEdgeTracer);

namespace
{
// A float view of a named array of the saliency image (a float copy when it is another type).
vtkSmartPointer<vtkFloatArray> FloatMap(vtkDataSetAttributes* attributes, const char* name)
{
  vtkDataArray* a = attributes ? attributes->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfComponents() != 1)
  {
    return nullptr;
  }
  if (auto* f = vtkFloatArray::SafeDownCast(a))
  {
    return f;
  }
  auto copy = vtkSmartPointer<vtkFloatArray>::New();
  copy->DeepCopy(a);
  return copy;
}

/// The saliency image's pixel grid (the points' grid, or the cells' when the maps are cell data)
/// as §2.2's tracer reads it, and the world frame of its pixels.
struct SaliencyGrid
{
  monocle::SaliencyView View;
  vtkSmartPointer<vtkFloatArray> Maps[4]; // what View points into
  int Extent[6] = { 0, 0, 0, 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Ox = 0, Oy = 0, Oz = 0; // world (x, y, z) of pixel (0, 0)
};

/// The saliency image read as a SaliencyGrid; false (an error reported) when it is not one.
bool ReadSaliencyGrid(vtkObject* self, vtkImageData* image, SaliencyGrid& grid)
{
  int* ext = grid.Extent;
  image->GetExtent(ext);
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    vtkErrorWithObjectMacro(self, "The saliency image is empty.");
    return false;
  }
  if (ext[4] != ext[5])
  {
    vtkErrorWithObjectMacro(self, "The saliency image is 3-D; edges are traced on one XY image.");
    return false;
  }
  // The pixel grid: the points' grid, or the cells' when the maps are cell data.
  const char* names[] = { "CurveSaliency", "Lambda1", "Orientation", "JunctionSaliency" };
  bool cells = false;
  vtkSmartPointer<vtkFloatArray>* maps = grid.Maps;
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkDataSetAttributes* attributes = pass == 0
      ? static_cast<vtkDataSetAttributes*>(image->GetPointData())
      : static_cast<vtkDataSetAttributes*>(image->GetCellData());
    bool all = true;
    for (int i = 0; i < 4; ++i)
    {
      maps[i] = FloatMap(attributes, names[i]);
      all = all && maps[i];
    }
    if (all)
    {
      cells = pass == 1;
      break;
    }
    if (pass == 1)
    {
      vtkErrorWithObjectMacro(self,
        "The input has no CurveSaliency, Lambda1, Orientation and JunctionSaliency "
        "arrays (point or cell data): connect the output of vtkMonocleSaliency.");
      return false;
    }
  }
  const int shrink = cells ? 1 : 0;
  monocle::SaliencyView& view = grid.View;
  view.Width = ext[1] - ext[0] + 1 - shrink;
  view.Height = ext[3] - ext[2] + 1 - shrink;
  if (view.Width <= 0 || view.Height <= 0 ||
    maps[0]->GetNumberOfTuples() != vtkIdType(view.Width) * view.Height)
  {
    vtkErrorWithObjectMacro(self,
      "The saliency arrays do not match the image's " << view.Width << " x " << view.Height
                                                      << " pixels.");
    return false;
  }
  view.CurveSaliency = maps[0]->GetPointer(0);
  view.Lambda1 = maps[1]->GetPointer(0);
  view.Orientation = maps[2]->GetPointer(0);
  view.JunctionSaliency = maps[3]->GetPointer(0);

  // World (x, y) <-> pixel (i, j) of the grid above.
  double origin[3];
  image->GetOrigin(origin);
  image->GetSpacing(grid.Spacing);
  const double half = cells ? 0.5 : 0.0;
  grid.Ox = origin[0] + (ext[0] + half) * grid.Spacing[0];
  grid.Oy = origin[1] + (ext[2] + half) * grid.Spacing[1];
  grid.Oz = origin[2] + ext[4] * grid.Spacing[2];
  return true;
}

/// The seeds of input 1 (world x y pairs) and their CurveIds when it has that array; false (an
/// error reported) when a CurveId is not an integer.
bool InputSeeds(
  vtkObject* self, vtkPointSet* seedSet, std::vector<double>& seeds, std::vector<int>& curveIds)
{
  if (!seedSet || !seedSet->GetPoints())
  {
    return true;
  }
  vtkDataArray* ids = seedSet->GetPointData()->GetArray("CurveId");
  if (ids && ids->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self,
      "The seeds' CurveId array must have one component, not " << ids->GetNumberOfComponents()
                                                               << ".");
    return false;
  }
  for (vtkIdType i = 0; i < seedSet->GetNumberOfPoints(); ++i)
  {
    double p[3];
    seedSet->GetPoint(i, p);
    seeds.push_back(p[0]);
    seeds.push_back(p[1]);
    if (ids)
    {
      const double id = ids->GetTuple1(i);
      if (!std::isfinite(id) || id > VTK_INT_MAX || id < VTK_INT_MIN)
      {
        vtkErrorWithObjectMacro(
          self, "Seed " << i << " has the CurveId " << id << ", not an integer.");
        return false;
      }
      curveIds.push_back(static_cast<int>(std::floor(id)));
    }
  }
  return true;
}

/// Output 0: the traced edges (§2.2-2.3) as polylines in the image's world frame, each with the
/// first seed that traced it and that seed's CurveId.
void WriteEdges(const monocle::TraceResult& result, const std::vector<int>& curveIds,
  const SaliencyGrid& g, vtkPolyData* edges)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("Tangent");
  tangents->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> saliency;
  saliency->SetName("Saliency");
  vtkNew<vtkIntArray> pixelIndex;
  pixelIndex->SetName("PixelIndex");
  pixelIndex->SetNumberOfComponents(2);
  vtkNew<vtkIdTypeArray> seedIds;
  seedIds->SetName("SeedId");
  vtkNew<vtkUnsignedCharArray> closed;
  closed->SetName("Closed");
  vtkNew<vtkFloatArray> meanSaliency;
  meanSaliency->SetName("MeanSaliency");
  vtkNew<vtkIntArray> curveIdArray;
  curveIdArray->SetName("CurveId");
  vtkNew<vtkIdTypeArray> startJunction, endJunction;
  startJunction->SetName("StartJunction");
  endJunction->SetName("EndJunction");
  std::vector<vtkIdType> firstSeed(result.Edges.size(), -1);
  for (std::size_t s = 0; s < result.Seeds.size(); ++s)
  {
    const int e = result.Seeds[s].Edge;
    if (e >= 0 && firstSeed[e] < 0)
    {
      firstSeed[e] = static_cast<vtkIdType>(s);
    }
  }
  for (std::size_t e = 0; e < result.Edges.size(); ++e)
  {
    const monocle::TracedEdge& edge = result.Edges[e];
    const vtkIdType first = points->GetNumberOfPoints();
    std::vector<vtkIdType> ids;
    for (const monocle::EdgePoint& q : edge.Points)
    {
      ids.push_back(
        points->InsertNextPoint(g.Ox + q.SubX * g.Spacing[0], g.Oy + q.SubY * g.Spacing[1], g.Oz));
      double t[3] = { q.TangentX * g.Spacing[0], q.TangentY * g.Spacing[1], 0.0 };
      const double norm = std::hypot(t[0], t[1]);
      if (norm > 0)
      {
        tangents->InsertNextTuple3(t[0] / norm, t[1] / norm, 0.0);
      }
      else
      {
        tangents->InsertNextTuple3(1.0, 0.0, 0.0);
      }
      saliency->InsertNextValue(q.Saliency);
      const int ij[2] = { q.X + g.Extent[0], q.Y + g.Extent[2] };
      pixelIndex->InsertNextTypedTuple(ij);
    }
    if (edge.Closed)
    {
      ids.push_back(first);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    seedIds->InsertNextValue(firstSeed[e]);
    curveIdArray->InsertNextValue(
      curveIds.empty() || firstSeed[e] < 0 ? -1 : curveIds[static_cast<std::size_t>(firstSeed[e])]);
    closed->InsertNextValue(edge.Closed ? 1 : 0);
    meanSaliency->InsertNextValue(static_cast<float>(edge.MeanSaliency));
    startJunction->InsertNextValue(edge.StartJunction);
    endJunction->InsertNextValue(edge.EndJunction);
  }
  edges->SetPoints(points);
  edges->SetLines(lines);
  edges->GetPointData()->AddArray(tangents);
  edges->GetPointData()->AddArray(saliency);
  edges->GetPointData()->AddArray(pixelIndex);
  edges->GetPointData()->SetActiveScalars("Saliency");
  edges->GetCellData()->AddArray(seedIds);
  edges->GetCellData()->AddArray(curveIdArray);
  edges->GetCellData()->AddArray(closed);
  edges->GetCellData()->AddArray(meanSaliency);
  edges->GetCellData()->AddArray(startJunction);
  edges->GetCellData()->AddArray(endJunction);
}

/// The field data of output 0: what became of every seed (its edge, or why it was refused); the
/// refusals counted in numberRefused and the first five warned of.
void WriteSeedFates(vtkObject* self, const monocle::TraceResult& result,
  const std::vector<double>& seeds, vtkPolyData* edges, int& numberRefused)
{
  vtkNew<vtkIdTypeArray> seedEdges;
  seedEdges->SetName("SeedEdgeIds");
  vtkNew<vtkIdTypeArray> refusedIds;
  refusedIds->SetName("RefusedSeedIds");
  vtkNew<vtkStringArray> refusedReasons;
  refusedReasons->SetName("RefusedSeedReasons");
  std::ostringstream refused;
  for (std::size_t s = 0; s < result.Seeds.size(); ++s)
  {
    const monocle::SeedResult& seed = result.Seeds[s];
    seedEdges->InsertNextValue(seed.Edge);
    if (seed.Status != monocle::SeedStatus::Traced)
    {
      refusedIds->InsertNextValue(static_cast<vtkIdType>(s));
      refusedReasons->InsertNextValue(seed.Reason);
      if (numberRefused < 5)
      {
        refused << "\n  seed " << s << " at (" << seeds[2 * s] << ", " << seeds[2 * s + 1]
                << "): " << seed.Reason;
      }
      ++numberRefused;
    }
  }
  edges->GetFieldData()->AddArray(seedEdges);
  edges->GetFieldData()->AddArray(refusedIds);
  edges->GetFieldData()->AddArray(refusedReasons);
  if (numberRefused)
  {
    vtkWarningWithObjectMacro(self, << numberRefused << " of " << result.Seeds.size()
                                    << " seeds were refused:" << refused.str()
                                    << (numberRefused > 5 ? "\n  ..." : ""));
  }
}

/// Output 1: the junctions (§2.3), each with the edges that stop at it.
void WriteJunctions(
  const monocle::TraceResult& result, const SaliencyGrid& g, vtkPolyData* junctions)
{
  vtkNew<vtkPoints> junctionPoints;
  junctionPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  std::size_t busiest = 1;
  for (const monocle::Junction& j : result.Junctions)
  {
    busiest = std::max(busiest, j.Edges.size());
  }
  vtkNew<vtkIdTypeArray> edgeIds;
  edgeIds->SetName("EdgeIds");
  edgeIds->SetNumberOfComponents(static_cast<int>(busiest));
  vtkNew<vtkIntArray> edgeCounts;
  edgeCounts->SetName("NumberOfEdges");
  vtkNew<vtkFloatArray> junctionSaliency;
  junctionSaliency->SetName("JunctionSaliency");
  for (const monocle::Junction& j : result.Junctions)
  {
    const vtkIdType id =
      junctionPoints->InsertNextPoint(g.Ox + j.X * g.Spacing[0], g.Oy + j.Y * g.Spacing[1], g.Oz);
    verts->InsertNextCell(1, &id);
    std::vector<vtkIdType> tuple(busiest, -1);
    std::copy(j.Edges.begin(), j.Edges.end(), tuple.begin());
    edgeIds->InsertNextTypedTuple(tuple.data());
    edgeCounts->InsertNextValue(static_cast<int>(j.Edges.size()));
    junctionSaliency->InsertNextValue(j.Saliency);
  }
  junctions->SetPoints(junctionPoints);
  junctions->SetVerts(verts);
  junctions->GetPointData()->AddArray(edgeIds);
  junctions->GetPointData()->AddArray(edgeCounts);
  junctions->GetPointData()->AddArray(junctionSaliency);
}
} // namespace

//------------------------------------------------------------------------------
vtkMonocleEdgeTracer::vtkMonocleEdgeTracer()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::AddSeedPoint(double x, double y)
{
  this->SeedPoints.push_back(x);
  this->SeedPoints.push_back(y);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::RemoveAllSeedPoints()
{
  if (!this->SeedPoints.empty())
  {
    this->SeedPoints.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::GetSeedPoint(int i, double xy[2]) const
{
  if (i < 0 || i >= this->GetNumberOfSeedPoints())
  {
    vtkErrorMacro("Seed point " << i << " does not exist.");
    xy[0] = xy[1] = 0.0;
    return;
  }
  xy[0] = this->SeedPoints[2 * i];
  xy[1] = this->SeedPoints[2 * i + 1];
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::SetSeedPoints(const double* xy, int count)
{
  this->SeedPoints.assign(xy, xy + 2 * std::max(count, 0));
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::SetNumberOfSeedClicks(int n)
{
  // the clicks already placed stay (ParaView sets the count, then each click)
  if (n >= 0 && n != this->GetNumberOfSeedClicks())
  {
    this->SeedClicks.resize(3 * static_cast<std::size_t>(n), 0.0);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::SetSeedClick(int i, double x, double y, double z)
{
  if (i < 0)
  {
    vtkErrorMacro("SetSeedClick: negative index " << i << ".");
    return;
  }
  if (i >= this->GetNumberOfSeedClicks())
  {
    this->SeedClicks.resize(3 * (static_cast<std::size_t>(i) + 1), 0.0);
  }
  double* xyz = this->SeedClicks.data() + 3 * static_cast<std::size_t>(i);
  xyz[0] = x;
  xyz[1] = y;
  xyz[2] = z;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::GetSeedClick(int i, double xyz[3]) const
{
  if (i < 0 || i >= this->GetNumberOfSeedClicks())
  {
    vtkErrorMacro("Seed click " << i << " does not exist.");
    xyz[0] = xyz[1] = xyz[2] = 0.0;
    return;
  }
  std::copy_n(this->SeedClicks.data() + 3 * static_cast<std::size_t>(i), 3, xyz);
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::SetNumberOfSeedClickCurveIds(int n)
{
  if (n >= 0 && n != this->GetNumberOfSeedClickCurveIds())
  {
    this->SeedClickCurveIds.resize(static_cast<std::size_t>(n), -1);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::SetSeedClickCurveId(int i, int curveId)
{
  if (i < 0)
  {
    vtkErrorMacro("SetSeedClickCurveId: negative index " << i << ".");
    return;
  }
  if (i >= this->GetNumberOfSeedClickCurveIds())
  {
    this->SeedClickCurveIds.resize(static_cast<std::size_t>(i) + 1, -1);
  }
  this->SeedClickCurveIds[static_cast<std::size_t>(i)] = curveId;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkMonocleEdgeTracer::GetSeedClickCurveId(int i) const
{
  return i >= 0 && i < this->GetNumberOfSeedClickCurveIds()
    ? this->SeedClickCurveIds[static_cast<std::size_t>(i)]
    : -1;
}

//------------------------------------------------------------------------------
int vtkMonocleEdgeTracer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleEdgeTracer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // An edge may run anywhere in the photo: the whole saliency image, in one piece. Under a piece
  // request the tracing runs on piece 0 only (MonocleSerialPieces.h), which asks for all of it;
  // the other pieces ask for their own piece of the whole extent (what the view shows anyway).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (monocle_vtk::RequestedPiece(outputVector) == 0)
  {
    monocle_vtk::RequestEverything(inInfo);
  }
  else if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  }
  vtkInformation* seedInfo = inputVector[1]->GetInformationObject(0);
  if (seedInfo)
  {
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleEdgeTracer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkPointSet* seedSet = vtkPointSet::GetData(inputVector[1]);
  vtkPolyData* edges = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* junctions = vtkPolyData::GetData(outputVector, 1);
  edges->Initialize();
  junctions->Initialize();
  this->NumberOfRefusedSeeds = 0;
  if (monocle_vtk::RequestedPiece(outputVector) > 0)
  {
    return 1; // serial: the edges are traced on piece 0 (MonocleSerialPieces.h)
  }
  if (!image)
  {
    vtkErrorMacro("No saliency image on input 0.");
    return 0;
  }
  SaliencyGrid grid;
  if (!ReadSaliencyGrid(this, image, grid))
  {
    return 0;
  }
  std::vector<double> seeds;
  std::vector<int> curveIds; // one per seed, −1: a curve of its own (empty: no CurveId at all)
  if (!InputSeeds(this, seedSet, seeds, curveIds))
  {
    return 0;
  }
  // then the seed list (one-click curves), then the seed clicks with their own CurveIds
  const std::size_t listed = seeds.size() / 2;
  seeds.insert(seeds.end(), this->SeedPoints.begin(), this->SeedPoints.end());
  const int clicks = this->GetNumberOfSeedClicks();
  bool clickCurves = false;
  for (int c = 0; c < clicks; ++c)
  {
    seeds.push_back(this->SeedClicks[3 * static_cast<std::size_t>(c)]);
    seeds.push_back(this->SeedClicks[3 * static_cast<std::size_t>(c) + 1]); // z: the photo's plane
    clickCurves = clickCurves || this->GetSeedClickCurveId(c) >= 0;
  }
  if (!curveIds.empty() || clickCurves)
  {
    curveIds.resize(listed, -1); // input 1 without a CurveId array: one-click curves
    curveIds.resize(seeds.size() / 2 - static_cast<std::size_t>(clicks), -1);
    for (int c = 0; c < clicks; ++c)
    {
      curveIds.push_back(std::max(this->GetSeedClickCurveId(c), -1));
    }
  }
  std::vector<double> pixels(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); i += 2)
  {
    pixels[i] = (seeds[i] - grid.Ox) / grid.Spacing[0];
    pixels[i + 1] = (seeds[i + 1] - grid.Oy) / grid.Spacing[1];
  }

  const monocle::EdgeTracerParameters parameters = monocle::TracingParameters(this);
  monocle::TraceResult result;
  try
  {
    const monocle::EdgeTracer tracer(grid.View, parameters);
    result = tracer.TraceSeeds(pixels, curveIds);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Edge tracing failed: " << e.what());
    return 0;
  }

  WriteEdges(result, curveIds, grid, edges);
  WriteSeedFates(this, result, seeds, edges, this->NumberOfRefusedSeeds);
  WriteJunctions(result, grid, junctions);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleEdgeTracer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SearchRadius: " << this->SearchRadius << "\n";
  os << indent << "MinimumSaliency: " << this->MinimumSaliency << "\n";
  os << indent << "JunctionThreshold: " << this->JunctionThreshold << "\n";
  os << indent << "JunctionMinimumLambda2: " << this->JunctionMinimumLambda2 << "\n";
  os << indent << "JunctionRadius: " << this->JunctionRadius << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "BridgeLength: " << this->BridgeLength << "\n";
  os << indent << "BridgeAngle: " << this->BridgeAngle << "\n";
  os << indent << "MinimumEdgeLength: " << this->MinimumEdgeLength << "\n";
  os << indent << "FollowCorners: " << (this->FollowCorners ? "on" : "off") << "\n";
  os << indent << "EndsAtClicks: " << (this->EndsAtClicks ? "on" : "off") << "\n";
  os << indent << "NumberOfSeedPoints: " << this->GetNumberOfSeedPoints() << "\n";
  os << indent << "NumberOfSeedClicks: " << this->GetNumberOfSeedClicks() << "\n";
  os << indent << "NumberOfSeedClickCurveIds: " << this->GetNumberOfSeedClickCurveIds() << "\n";
  os << indent << "NumberOfRefusedSeeds: " << this->NumberOfRefusedSeeds << "\n";
}
