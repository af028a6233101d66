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

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkMonocleSceneClicks);

namespace
{
using monocle::CurveLabelNames;

std::string Trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t");
  const auto last = text.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

bool ParseInteger(const std::string& text, int& value)
{
  const std::string t = Trimmed(text);
  if (t.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < INT_MIN || v > INT_MAX)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// a CurveLabel name of Labels.h or the scene file's name of it (Scene.h)
bool LabelFromName(const std::string& text, int& label)
{
  const std::string name = Trimmed(text);
  for (int i = 0; i < monocle::CurveLabelCount; ++i)
  {
    if (name == CurveLabelNames[i])
    {
      label = i;
      return true;
    }
  }
  try
  {
    label = static_cast<int>(monocle::SceneLabelFromName(name));
    return true;
  }
  catch (const std::exception&)
  {
    return false;
  }
}

std::string KnownLabelNames()
{
  std::string known;
  for (int i = 0; i < monocle::CurveLabelCount; ++i)
  {
    known += std::string(i ? ", " : "") + CurveLabelNames[i] + " or " +
      monocle::SceneLabelName(static_cast<monocle::CurveLabel>(i));
  }
  return known;
}
} // namespace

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

void vtkMonocleSceneClicks::AddCurveLabel(
  const char* curveId, const char* label, const char* partId, const char* partner)
{
  const auto text = [](const char* t) { return std::string(t ? t : ""); };
  this->CurveLabels.push_back({ text(curveId), text(label), text(partId), text(partner) });
  this->Modified();
}

void vtkMonocleSceneClicks::RemoveAllCurveLabels()
{
  if (!this->CurveLabels.empty())
  {
    this->CurveLabels.clear();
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

  // the base scene: its drawn curves (polylines, not clicks) stay in the saved scene unless
  // clicks take their CurveId
  vtkAbstractArray* sceneArray =
    base ? base->GetFieldData()->GetAbstractArray("SceneJSON") : nullptr;
  monocle::Scene scene;
  std::map<int, monocle::SceneCurve*> drawn; // kept drawn curves by CurveId
  std::string replaced;
  if (sceneArray)
  {
    auto* text = vtkStringArray::SafeDownCast(sceneArray);
    try
    {
      scene = monocle::ParseScene(text && text->GetNumberOfValues() > 0 ? text->GetValue(0) : "");
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("The base scene (field data 'SceneJSON') is not a scene: " << e.what());
      output->Initialize();
      return 0;
    }
    for (auto& c : scene.Curves)
    {
      if (c.Seed)
      {
        continue; // a curve of clicks: the clicks here are the scene's clicks now
      }
      if (clicks.count(c.Id))
      {
        replaced += (replaced.empty() ? "" : ", ") + std::to_string(c.Id);
      }
      else
      {
        drawn[c.Id] = &c;
      }
    }
  }

  // the labels of each curve (Labels.h): the numeric rows, then the named ones
  std::vector<std::pair<std::array<int, 4>, std::string>> given; // row, where it was given
  for (size_t r = 0; r < this->Curves.size(); ++r)
  {
    given.emplace_back(this->Curves[r], "Curves row " + std::to_string(r));
  }
  for (size_t r = 0; r < this->CurveLabels.size(); ++r)
  {
    const auto& text = this->CurveLabels[r];
    const std::string where = "Curve Labels row " + std::to_string(r);
    std::array<int, 4> row{};
    const char* what[4] = { "CurveId", "Label", "PartId", "Partner" };
    for (int k : { 0, 2, 3 })
    {
      if (!ParseInteger(text[k], row[k]))
      {
        vtkErrorMacro(<< where << ": the " << what[k] << " '" << text[k] << "' is not an integer.");
        return 0;
      }
    }
    if (!LabelFromName(text[1], row[1]))
    {
      vtkErrorMacro(<< where << ": unknown Label '" << text[1]
                    << "' (the names of Labels.h: " << KnownLabelNames() << ").");
      return 0;
    }
    given.emplace_back(row, where);
  }
  std::map<int, std::array<int, 4>> rows;
  for (const auto& entry : given)
  {
    const auto& row = entry.first;
    const int id = row[0];
    if (!clicks.count(id) && !drawn.count(id))
    {
      vtkErrorMacro(
        "Curve " << id << " is labelled (" << entry.second << ") but no click has that CurveId"
                 << (sceneArray ? " and the base scene has no drawn curve of it." : "."));
      return 0;
    }
    if (rows.count(id))
    {
      vtkErrorMacro("Curve " << id << " is labelled twice (again in " << entry.second << ").");
      return 0;
    }
    if (row[1] < 0 || row[1] >= monocle::CurveLabelCount)
    {
      vtkErrorMacro("Curve " << id << ": unknown Label " << row[1] << " (" << entry.second
                             << "; 0 Unlabelled, 1 LimbEdge, 2 CrossSection, 3 SymmetricPair, "
                             << "4 Surface).");
      return 0;
    }
    if (row[2] < 0)
    {
      vtkErrorMacro(
        "Curve " << id << ": negative PartId " << row[2] << " (" << entry.second << ").");
      return 0;
    }
    rows[id] = row;
  }
  // every curve's partner, clicked or drawn: partners name each other (§4.2)
  std::map<int, int> partners;
  for (const auto& entry : clicks)
  {
    const auto row = rows.find(entry.first);
    partners[entry.first] = row != rows.end() ? row->second[3] : -1;
  }
  for (const auto& entry : drawn)
  {
    const auto row = rows.find(entry.first);
    partners[entry.first] = row != rows.end() ? row->second[3] : entry.second->Partner.value_or(-1);
  }
  for (const auto& entry : partners)
  {
    const int partner = entry.second;
    if (partner < 0)
    {
      continue;
    }
    const auto other = partners.find(partner);
    if (other == partners.end() || other->second != entry.first)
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
  vtkIntArray* partnerIds = array(monocle::PartnerArrayName);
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
    partnerIds->SetValue(i, row != rows.end() ? row->second[3] : -1);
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
  if (!sceneArray)
  {
    return 1;
  }
  if (!replaced.empty())
  {
    vtkWarningMacro("Clicks have the CurveId of the base scene's drawn curves "
      << replaced << ": the saved scene has the clicked curves instead of those drawn ones.");
  }
  // the drawn curves relabelled here: the base scene with their new labels
  bool relabelled = false;
  for (auto& entry : drawn)
  {
    const auto row = rows.find(entry.first);
    if (row == rows.end())
    {
      continue;
    }
    monocle::SceneCurve& c = *entry.second;
    c.Label = static_cast<monocle::CurveLabel>(row->second[1]);
    c.Part = row->second[2];
    c.Partner.reset();
    if (row->second[3] >= 0)
    {
      c.Partner = row->second[3];
    }
    relabelled = true;
  }
  if (!relabelled)
  {
    output->GetFieldData()->AddArray(sceneArray);
    return 1;
  }
  vtkNew<vtkStringArray> edited;
  edited->SetName("SceneJSON");
  edited->InsertNextValue(monocle::WriteScene(scene));
  output->GetFieldData()->AddArray(edited);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSceneClicks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPoints: " << this->Points.size() << "\n";
  os << indent << "ClickCurveIds: " << this->ClickCurveIds.size() << "\n";
  os << indent << "Curves: " << this->Curves.size() << "\n";
  os << indent << "CurveLabels: " << this->CurveLabels.size() << "\n";
  os << indent << "Attachments: " << this->Attachments.size() << "\n";
}
