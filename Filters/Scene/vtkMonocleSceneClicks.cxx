// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneClicks.h"

#include "Labels.h"
#include "Scene.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <exception>
#include <map>
#include <string>

vtkStandardNewMacro(vtkMonocleSceneClicks);

//------------------------------------------------------------------------------
vtkMonocleSceneClicks::vtkMonocleSceneClicks()
{
  this->SetNumberOfInputPorts(1);
}

vtkMonocleSceneClicks::~vtkMonocleSceneClicks() = default;

//------------------------------------------------------------------------------
void vtkMonocleSceneClicks::SetNumberOfPoints(vtkIdType n)
{
  // the clicks already placed stay (ParaView sets the count, then each point)
  if (n >= 0 && static_cast<size_t>(n) != this->Points.size())
  {
    this->Points.resize(static_cast<size_t>(n), { 0.0, 0.0, 0.0 });
    this->Modified();
  }
}

vtkIdType vtkMonocleSceneClicks::GetNumberOfPoints() const
{
  return static_cast<vtkIdType>(this->Points.size());
}

void vtkMonocleSceneClicks::SetPoint(vtkIdType i, double x, double y, double z)
{
  if (i < 0)
  {
    vtkErrorMacro("SetPoint: negative index " << i << ".");
    return;
  }
  if (static_cast<size_t>(i) >= this->Points.size())
  {
    this->Points.resize(static_cast<size_t>(i) + 1, { 0.0, 0.0, 0.0 });
  }
  this->Points[static_cast<size_t>(i)] = { x, y, z };
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleSceneClicks::SetNumberOfClickCurveIds(int n)
{
  if (n >= 0 && static_cast<size_t>(n) != this->ClickCurveIds.size())
  {
    this->ClickCurveIds.resize(static_cast<size_t>(n), -1);
    this->Modified();
  }
}

void vtkMonocleSceneClicks::SetClickCurveId(int i, int curveId)
{
  if (i < 0)
  {
    vtkErrorMacro("SetClickCurveId: negative index " << i << ".");
    return;
  }
  if (static_cast<size_t>(i) >= this->ClickCurveIds.size())
  {
    this->ClickCurveIds.resize(static_cast<size_t>(i) + 1, -1);
  }
  this->ClickCurveIds[static_cast<size_t>(i)] = curveId;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMonocleSceneClicks::AddCurve(int curveId, int label, int partId, int partner)
{
  this->Curves.push_back({ curveId, label, partId, partner });
  this->Modified();
}

void vtkMonocleSceneClicks::RemoveAllCurves()
{
  if (!this->Curves.empty())
  {
    this->Curves.clear();
    this->Modified();
  }
}

void vtkMonocleSceneClicks::AddAttachment(int childPartId, int parentPartId)
{
  this->Attachments.push_back({ childPartId, parentPartId });
  this->Modified();
}

void vtkMonocleSceneClicks::RemoveAllAttachments()
{
  if (!this->Attachments.empty())
  {
    this->Attachments.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMonocleSceneClicks::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMonocleSceneClicks::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkDataObject* base = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  const vtkIdType n = this->GetNumberOfPoints();

  // the curves each click belongs to (one curve per click unless grouped)
  std::vector<int> curveOf(static_cast<size_t>(n));
  std::map<int, int> clicks; // CurveId -> number of clicks
  for (vtkIdType i = 0; i < n; ++i)
  {
    const size_t k = static_cast<size_t>(i);
    const int id = k < this->ClickCurveIds.size() ? this->ClickCurveIds[k] : static_cast<int>(i);
    if (id < 0)
    {
      vtkErrorMacro("Click " << i << " has the negative CurveId " << id
                             << ": a CurveId names a curve of the scene (≥ 0).");
      return 0;
    }
    curveOf[k] = id;
    ++clicks[id];
  }
  // the labels of each curve (Labels.h); unlisted curves: Unlabelled, part 0, no partner
  std::map<int, std::array<int, 4>> rows;
  for (const auto& row : this->Curves)
  {
    const int id = row[0];
    if (!clicks.count(id))
    {
      vtkErrorMacro("Curve " << id << " is labelled but no click has that CurveId.");
      return 0;
    }
    if (rows.count(id))
    {
      vtkErrorMacro("Curve " << id << " is labelled twice.");
      return 0;
    }
    if (row[1] < 0 || row[1] >= monocle::CurveLabelCount)
    {
      vtkErrorMacro("Curve " << id << ": unknown Label " << row[1] << " (0 Unlabelled, "
                             << "1 LimbEdge, 2 CrossSection, 3 SymmetricPair, 4 Surface).");
      return 0;
    }
    if (row[2] < 0)
    {
      vtkErrorMacro("Curve " << id << ": negative PartId " << row[2] << ".");
      return 0;
    }
    rows[id] = row;
  }
  for (const auto& entry : rows)
  {
    const int partner = entry.second[3];
    if (partner < 0)
    {
      continue;
    }
    const auto other = rows.find(partner);
    if (!clicks.count(partner) || other == rows.end() || other->second[3] != entry.first)
    {
      vtkErrorMacro("Curve " << entry.first << " has partner " << partner
                             << ", which does not name it back: symmetric partners (§4.2) "
                                "name each other.");
      return 0;
    }
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  const auto array = [&](const char* name)
  {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(n);
    output->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  vtkIntArray* curveIds = array(monocle::CurveIdArrayName);
  vtkIntArray* labels = array(monocle::LabelArrayName);
  vtkIntArray* parts = array(monocle::PartIdArrayName);
  vtkIntArray* partners = array(monocle::PartnerArrayName);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& x = this->Points[static_cast<size_t>(i)];
    points->SetPoint(i, x[0], x[1], 0.0); // the photo's plane
    verts->InsertNextCell(1, &i);
    const int id = curveOf[static_cast<size_t>(i)];
    const auto row = rows.find(id);
    curveIds->SetValue(i, id);
    labels->SetValue(i, row != rows.end() ? row->second[1] : monocle::Unlabelled);
    parts->SetValue(i, row != rows.end() ? row->second[2] : 0);
    partners->SetValue(i, row != rows.end() ? row->second[3] : -1);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  if (!this->Attachments.empty())
  {
    vtkNew<vtkIntArray> attachments;
    attachments->SetName(monocle::AttachmentsArrayName);
    attachments->SetNumberOfComponents(2);
    for (const auto& a : this->Attachments)
    {
      const int pair[2] = { a[0], a[1] };
      attachments->InsertNextTypedTuple(pair);
    }
    output->GetFieldData()->AddArray(attachments);
  }
  if (vtkAbstractArray* scene =
        base ? base->GetFieldData()->GetAbstractArray("SceneJSON") : nullptr)
  {
    // the base scene's drawn curves are not clicks: a scene saved from this output alone
    // leaves them out, which the user should hear of before saving
    auto* text = vtkStringArray::SafeDownCast(scene);
    std::string drawn;
    try
    {
      const monocle::Scene parsed =
        monocle::ParseScene(text && text->GetNumberOfValues() > 0 ? text->GetValue(0) : "");
      for (const auto& c : parsed.Curves)
      {
        if (!c.Seed && !clicks.count(c.Id))
        {
          drawn += (drawn.empty() ? "" : ", ") + std::to_string(c.Id);
        }
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("The base scene (field data 'SceneJSON') is not a scene: " << e.what());
      output->Initialize();
      return 0;
    }
    if (!drawn.empty())
    {
      vtkWarningMacro("The base scene's drawn curves "
        << drawn
        << " are not clicks: a scene saved from these clicks leaves them out (the scene "
           "writer's input 1 keeps them).");
    }
    output->GetFieldData()->AddArray(scene);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSceneClicks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << this->Points.size() << "\n";
  os << indent << "ClickCurveIds: " << this->ClickCurveIds.size() << "\n";
  os << indent << "Curves: " << this->Curves.size() << "\n";
  os << indent << "Attachments: " << this->Attachments.size() << "\n";
}
