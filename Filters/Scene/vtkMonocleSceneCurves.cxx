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
#include <string>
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

// The traced curves (§2.2–2.3): each seed's edge (field data SeedEdgeIds of the tracer's output),
// one curve per CurveId. A curve of several clicks whose other clicks traced survives a refused
// one (a warning names it); a curve none of whose clicks traced is an error.
struct ClickedCurves
{
  vtkPolyData* Edges;
  vtkPolyData* Seeds;
  vtkDataArray* SeedEdges;
  vtkDataArray* RefusedIds;
  vtkStringArray* RefusedReasons;
  std::map<vtkIdType, int> CurveOfEdge;
  // which clicks of each curve traced, how many it has, and the index of the next
  std::map<int, int> TracedClicks, ClickCount, ClickIndex;

  ClickedCurves(vtkPolyData* edges, vtkPolyData* seeds, vtkDataArray* seedEdges)
    : Edges(edges)
    , Seeds(seeds)
    , SeedEdges(seedEdges)
    , RefusedIds(
        vtkDataArray::SafeDownCast(edges->GetFieldData()->GetAbstractArray("RefusedSeedIds")))
    , RefusedReasons(
        vtkStringArray::SafeDownCast(edges->GetFieldData()->GetAbstractArray("RefusedSeedReasons")))
  {
  }

  bool Traced(vtkIdType edge) const { return edge >= 0 && edge < this->Edges->GetNumberOfCells(); }

  void CountClicks()
  {
    for (vtkIdType s = 0; s < this->Seeds->GetNumberOfPoints(); ++s)
    {
      Curve c;
      if (ReadValues(this->Seeds->GetPointData(), s, c.Values))
      {
        const vtkIdType edge = static_cast<vtkIdType>(this->SeedEdges->GetComponent(s, 0));
        this->TracedClicks[c.Values[0]] += this->Traced(edge) ? 1 : 0;
        ++this->ClickCount[c.Values[0]];
      }
    }
  }

  // why the tracer refused seed s (its RefusedSeedReasons), or that nothing was traced
  std::string RefusalReason(vtkIdType s) const
  {
    std::string reason = "no edge was traced";
    for (vtkIdType r = 0;
         this->RefusedIds && this->RefusedReasons && r < this->RefusedIds->GetNumberOfTuples(); ++r)
    {
      if (vtkIdType(this->RefusedIds->GetComponent(r, 0)) == s)
      {
        reason = this->RefusedReasons->GetValue(r);
      }
    }
    return reason;
  }

  // seed s's contribution to `curves`; false (reported on `self`) on an error
  bool AddClick(vtkObject* self, vtkIdType s, std::map<int, Curve>& curves)
  {
    Curve c;
    if (!ReadValues(this->Seeds->GetPointData(), s, c.Values))
    {
      vtkErrorWithObjectMacro(self, "The seeds (input 1) need point data 'CurveId' and 'Label'.");
      return false;
    }
    const int click = this->ClickIndex[c.Values[0]]++;
    const vtkIdType edge = static_cast<vtkIdType>(this->SeedEdges->GetComponent(s, 0));
    double x[3];
    this->Seeds->GetPoint(s, x);
    if (!this->Traced(edge) && this->TracedClicks[c.Values[0]] > 0)
    {
      vtkWarningWithObjectMacro(self,
        "Curve " << c.Values[0] << ": its click " << click + 1 << " at (" << x[0] << ", " << x[1]
                 << ") is left out: " << this->RefusalReason(s));
      return true;
    }
    if (!this->Traced(edge))
    {
      const std::string reason = this->RefusalReason(s);
      if (this->ClickCount[c.Values[0]] > 1)
      {
        vtkErrorWithObjectMacro(self,
          "Curve " << c.Values[0] << ": none of its clicks traced an edge; click " << click + 1
                   << " at (" << x[0] << ", " << x[1] << "): " << reason);
      }
      else
      {
        vtkErrorWithObjectMacro(self,
          "Curve " << c.Values[0] << ": its click at (" << x[0] << ", " << x[1]
                   << ") traced no edge: " << reason);
      }
      return false;
    }
    // One curve of several clicks: its later clicks give its edge again.
    const auto shared = this->CurveOfEdge.find(edge);
    if (shared != this->CurveOfEdge.end() && shared->second == c.Values[0])
    {
      return true;
    }
    if (shared != this->CurveOfEdge.end())
    {
      vtkErrorWithObjectMacro(self,
        "Curves " << shared->second << " and " << c.Values[0] << " were clicked on the same edge "
                  << "(the click at (" << x[0] << ", " << x[1] << ") traced edge " << edge
                  << " again): remove one, or move it onto the edge meant.");
      return false;
    }
    this->CurveOfEdge[edge] = c.Values[0];
    c.Source = this->Edges;
    c.Cell = edge;
    if (vtkDataArray* closed = this->Edges->GetCellData()->GetArray("Closed"))
    {
      c.Closed = closed->GetComponent(edge, 0) != 0;
    }
    curves[c.Values[0]] = c;
    return true;
  }
};

// the drawn curves (input 2), each its own CurveId; false (reported) on an error
bool AddDrawnCurves(vtkObject* self, vtkPolyData* drawn, std::map<int, Curve>& curves)
{
  for (vtkIdType d = 0; drawn && d < drawn->GetNumberOfCells(); ++d)
  {
    Curve c;
    if (!ReadValues(drawn->GetCellData(), d, c.Values))
    {
      vtkErrorWithObjectMacro(
        self, "The drawn curves (input 2) need cell data 'CurveId' and 'Label'.");
      return false;
    }
    if (curves.count(c.Values[0]))
    {
      vtkErrorWithObjectMacro(self, "Curve id " << c.Values[0] << " is both traced and drawn.");
      return false;
    }
    c.Source = drawn;
    c.Cell = d;
    if (vtkDataArray* closed = drawn->GetCellData()->GetArray("Closed"))
    {
      c.Closed = closed->GetComponent(d, 0) != 0;
    }
    curves[c.Values[0]] = c;
  }
  return true;
}

// the output: one polyline per curve in CurveId order, with its labels and Closed
void WriteCurves(vtkPolyData* output, const std::map<int, Curve>& curves)
{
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
  ClickedCurves clicked(edges, seeds, seedEdges);
  clicked.CountClicks();
  for (vtkIdType s = 0; s < seedCount; ++s)
  {
    if (!clicked.AddClick(this, s, curves))
    {
      return 0;
    }
  }
  if (!AddDrawnCurves(this, drawn, curves))
  {
    return 0;
  }
  WriteCurves(output, curves);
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
