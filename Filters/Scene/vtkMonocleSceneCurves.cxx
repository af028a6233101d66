// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneCurves.h"

#include "Labels.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <map>
#include <vector>

vtkStandardNewMacro(vtkMonocleSceneCurves);

namespace
{
const char* const ArrayNames[] = { monocle::CurveIdArrayName, monocle::LabelArrayName,
  monocle::PartIdArrayName, monocle::PartnerArrayName };
constexpr int ArrayCount = 4;

struct Curve
{
  vtkPolyData* Source = nullptr;
  vtkIdType Cell = -1;
  int Values[ArrayCount] = { 0, 0, 0, -1 };
  bool Closed = false;
};

// value k of tuple t of `data`'s array ArrayNames[k] (its default if absent; required ones fail)
bool ReadValues(vtkDataSetAttributes* data, vtkIdType t, int values[ArrayCount])
{
  for (int k = 0; k < ArrayCount; ++k)
  {
    vtkDataArray* a = data->GetArray(ArrayNames[k]);
    if (!a)
    {
      if (k < 2) // CurveId and Label are required
      {
        return false;
      }
      continue;
    }
    values[k] = static_cast<int>(a->GetComponent(t, 0));
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkMonocleSceneCurves::vtkMonocleSceneCurves()
{
  this->SetNumberOfInputPorts(3);
}

//------------------------------------------------------------------------------
int vtkMonocleSceneCurves::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleSceneCurves::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* edges = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* seeds = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* drawn = vtkPolyData::GetData(inputVector[2], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!edges || !seeds)
  {
    vtkErrorMacro("Needs the traced edges (input 0) and their seeds (input 1).");
    return 0;
  }

  std::map<int, Curve> curves; // by CurveId
  const vtkIdType seedCount = seeds->GetNumberOfPoints();
  vtkDataArray* seedEdges = edges->GetFieldData()->GetArray("SeedEdgeIds");
  if (seedCount > 0 && (!seedEdges || seedEdges->GetNumberOfTuples() != seedCount))
  {
    vtkErrorMacro("Input 0 has no field data 'SeedEdgeIds' for the "
      << seedCount
      << " seeds of input 1: "
         "is it vtkMonocleEdgeTracer's "
         "output for those seeds?");
    return 0;
  }
  auto* refusedIds =
    vtkDataArray::SafeDownCast(edges->GetFieldData()->GetAbstractArray("RefusedSeedIds"));
  auto* refusedReasons =
    vtkStringArray::SafeDownCast(edges->GetFieldData()->GetAbstractArray("RefusedSeedReasons"));
  std::map<vtkIdType, int> curveOfEdge;
  // A curve of several clicks whose other clicks traced survives a refused one (a warning names
  // it); a curve none of whose clicks traced is an error. Which clicks of each curve traced:
  std::map<int, int> tracedClicks, clickCount, clickIndex;
  for (vtkIdType s = 0; s < seedCount; ++s)
  {
    Curve c;
    if (ReadValues(seeds->GetPointData(), s, c.Values))
    {
      const vtkIdType edge = static_cast<vtkIdType>(seedEdges->GetComponent(s, 0));
      tracedClicks[c.Values[0]] += edge >= 0 && edge < edges->GetNumberOfCells() ? 1 : 0;
      ++clickCount[c.Values[0]];
    }
  }
  for (vtkIdType s = 0; s < seedCount; ++s)
  {
    Curve c;
    if (!ReadValues(seeds->GetPointData(), s, c.Values))
    {
      vtkErrorMacro("The seeds (input 1) need point data 'CurveId' and 'Label'.");
      return 0;
    }
    const int click = clickIndex[c.Values[0]]++;
    const vtkIdType edge = static_cast<vtkIdType>(seedEdges->GetComponent(s, 0));
    double x[3];
    seeds->GetPoint(s, x);
    if ((edge < 0 || edge >= edges->GetNumberOfCells()) && tracedClicks[c.Values[0]] > 0)
    {
      std::string reason = "no edge was traced";
      for (vtkIdType r = 0; refusedIds && refusedReasons && r < refusedIds->GetNumberOfTuples();
           ++r)
      {
        if (vtkIdType(refusedIds->GetComponent(r, 0)) == s)
        {
          reason = refusedReasons->GetValue(r);
        }
      }
      vtkWarningMacro("Curve " << c.Values[0] << ": its click " << click + 1 << " at (" << x[0]
                               << ", " << x[1] << ") is left out: " << reason);
      continue;
    }
    if (edge < 0 || edge >= edges->GetNumberOfCells())
    {
      std::string reason = "no edge was traced";
      for (vtkIdType r = 0; refusedIds && refusedReasons && r < refusedIds->GetNumberOfTuples();
           ++r)
      {
        if (vtkIdType(refusedIds->GetComponent(r, 0)) == s)
        {
          reason = refusedReasons->GetValue(r);
        }
      }
      if (clickCount[c.Values[0]] > 1)
      {
        vtkErrorMacro("Curve " << c.Values[0] << ": none of its clicks traced an edge; click "
                               << click + 1 << " at (" << x[0] << ", " << x[1] << "): " << reason);
      }
      else
      {
        vtkErrorMacro("Curve " << c.Values[0] << ": its click at (" << x[0] << ", " << x[1]
                               << ") traced no edge: " << reason);
      }
      return 0;
    }
    // One curve of several clicks: its later clicks give its edge again.
    const auto own = curveOfEdge.find(edge);
    if (own != curveOfEdge.end() && own->second == c.Values[0])
    {
      continue;
    }
    const auto shared = curveOfEdge.find(edge);
    if (shared != curveOfEdge.end())
    {
      vtkErrorMacro("Curves " << shared->second << " and " << c.Values[0]
                              << " were clicked on the same edge (the click at (" << x[0] << ", "
                              << x[1] << ") traced edge " << edge
                              << " again): remove one, or move it onto the edge meant.");
      return 0;
    }
    curveOfEdge[edge] = c.Values[0];
    c.Source = edges;
    c.Cell = edge;
    if (vtkDataArray* closed = edges->GetCellData()->GetArray("Closed"))
    {
      c.Closed = closed->GetComponent(edge, 0) != 0;
    }
    curves[c.Values[0]] = c;
  }
  for (vtkIdType d = 0; drawn && d < drawn->GetNumberOfCells(); ++d)
  {
    Curve c;
    if (!ReadValues(drawn->GetCellData(), d, c.Values))
    {
      vtkErrorMacro("The drawn curves (input 2) need cell data 'CurveId' and 'Label'.");
      return 0;
    }
    if (curves.count(c.Values[0]))
    {
      vtkErrorMacro("Curve id " << c.Values[0] << " is both traced and drawn.");
      return 0;
    }
    c.Source = drawn;
    c.Cell = d;
    if (vtkDataArray* closed = drawn->GetCellData()->GetArray("Closed"))
    {
      c.Closed = closed->GetComponent(d, 0) != 0;
    }
    curves[c.Values[0]] = c;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkSmartPointer<vtkIntArray> arrays[ArrayCount];
  for (int k = 0; k < ArrayCount; ++k)
  {
    arrays[k] = vtkSmartPointer<vtkIntArray>::New();
    arrays[k]->SetName(ArrayNames[k]);
  }
  vtkNew<vtkIntArray> closed;
  closed->SetName("Closed");
  vtkNew<vtkIdList> ids;
  for (const auto& entry : curves)
  {
    const Curve& c = entry.second;
    c.Source->GetCellPoints(c.Cell, ids);
    lines->InsertNextCell(ids->GetNumberOfIds());
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(c.Source->GetPoint(ids->GetId(i))));
    }
    for (int k = 0; k < ArrayCount; ++k)
    {
      arrays[k]->InsertNextValue(c.Values[k]);
    }
    closed->InsertNextValue(c.Closed ? 1 : 0);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (auto& a : arrays)
  {
    output->GetCellData()->AddArray(a);
  }
  output->GetCellData()->AddArray(closed);
  // the scene's relations: from the seeds, or from the drawn curves when there are no seeds
  vtkFieldData* relations = (seeds->GetFieldData()->GetNumberOfArrays() || !drawn)
    ? seeds->GetFieldData()
    : drawn->GetFieldData();
  output->GetFieldData()->PassData(relations);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSceneCurves::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
