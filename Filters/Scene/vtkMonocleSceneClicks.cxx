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
/// The base scene (input 0's field data 'SceneJSON'), when there is one, and its drawn curves
/// (polylines, not clicks) that stay in the saved scene unless clicks take their CurveId.
struct BaseScene
{
  vtkAbstractArray* SceneArray = nullptr;
  monocle::Scene Scene;
  std::map<int, monocle::SceneCurve*> Drawn; // kept drawn curves by CurveId, into Scene
  std::string Replaced;                      // the CurveIds of drawn curves clicks took
};

using LabelRow = std::array<int, 4>;               // CurveId, Label, PartId, Partner
using GivenRow = std::pair<LabelRow, std::string>; // a row, where it was given

/// The curve each click belongs to (one curve per click unless grouped by ClickCurveIds) and
/// the number of clicks of each CurveId.
bool CurvesOfClicks(vtkObject* self, const std::vector<int>& clickCurveIds, vtkIdType n,
  std::vector<int>& curveOf, std::map<int, int>& clicks)
{
  curveOf.assign(static_cast<size_t>(n), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const size_t k = static_cast<size_t>(i);
    const int id = k < clickCurveIds.size() ? clickCurveIds[k] : static_cast<int>(i);
    if (id < 0)
    {
      vtkErrorWithObjectMacro(self,
        "Click " << i << " has the negative CurveId " << id
                 << ": a CurveId names a curve of the scene (≥ 0).");
      return false;
    }
    curveOf[k] = id;
    ++clicks[id];
  }

  return true;
}

bool ReadBaseScene(
  vtkObject* self, vtkDataObject* base, const std::map<int, int>& clicks, BaseScene& b)
{
  // the base scene: its drawn curves (polylines, not clicks) stay in the saved scene unless
  // clicks take their CurveId
  b.SceneArray = base ? base->GetFieldData()->GetAbstractArray("SceneJSON") : nullptr;
  if (b.SceneArray)
  {
    auto* text = vtkStringArray::SafeDownCast(b.SceneArray);
    try
    {
      b.Scene = monocle::ParseScene(text && text->GetNumberOfValues() > 0 ? text->GetValue(0) : "");
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(
        self, "The base scene (field data 'SceneJSON') is not a scene: " << e.what());
      return false;
    }
    for (auto& c : b.Scene.Curves)
    {
      if (c.Seed)
      {
        continue; // a curve of clicks: the clicks here are the scene's clicks now
      }
      if (clicks.count(c.Id))
      {
        b.Replaced += (b.Replaced.empty() ? "" : ", ") + std::to_string(c.Id);
      }
      else
      {
        b.Drawn[c.Id] = &c;
      }
    }
  }

  return true;
}

/// The labels of each curve (Labels.h): the numeric rows, then the named ones.
bool GivenRows(vtkObject* self, const std::vector<LabelRow>& curves,
  const std::vector<std::array<std::string, 4>>& curveLabels, std::vector<GivenRow>& given)
{
  for (size_t r = 0; r < curves.size(); ++r)
  {
    given.emplace_back(curves[r], "Curves row " + std::to_string(r));
  }
  for (size_t r = 0; r < curveLabels.size(); ++r)
  {
    const auto& text = curveLabels[r];
    const std::string where = "Curve Labels row " + std::to_string(r);
    std::array<int, 4> row{};
    const char* what[4] = { "CurveId", "Label", "PartId", "Partner" };
    for (int k : { 0, 2, 3 })
    {
      if (!ParseInteger(text[k], row[k]))
      {
        vtkErrorWithObjectMacro(
          self, << where << ": the " << what[k] << " '" << text[k] << "' is not an integer.");
        return false;
      }
    }
    if (!LabelFromName(text[1], row[1]))
    {
      vtkErrorWithObjectMacro(self, << where << ": unknown Label '" << text[1]
                                    << "' (the names of Labels.h: " << KnownLabelNames() << ").");
      return false;
    }
    given.emplace_back(row, where);
  }
  return true;
}

/// The label rows by CurveId, each checked: of a curve clicked or drawn, given once, a known
/// Label and a PartId ≥ 0.
bool LabelRows(vtkObject* self, const std::vector<GivenRow>& given,
  const std::map<int, int>& clicks, const BaseScene& b, std::map<int, LabelRow>& rows)
{
  for (const auto& entry : given)
  {
    const auto& row = entry.first;
    const int id = row[0];
    if (!clicks.count(id) && !b.Drawn.count(id))
    {
      vtkErrorWithObjectMacro(self,
        "Curve " << id << " is labelled (" << entry.second << ") but no click has that CurveId"
                 << (b.SceneArray ? " and the base scene has no drawn curve of it." : "."));
      return false;
    }
    if (rows.count(id))
    {
      vtkErrorWithObjectMacro(
        self, "Curve " << id << " is labelled twice (again in " << entry.second << ").");
      return false;
    }
    if (row[1] < 0 || row[1] >= monocle::CurveLabelCount)
    {
      vtkErrorWithObjectMacro(self,
        "Curve " << id << ": unknown Label " << row[1] << " (" << entry.second
                 << "; 0 Unlabelled, 1 LimbEdge, 2 CrossSection, 3 SymmetricPair, "
                 << "4 Surface).");
      return false;
    }
    if (row[2] < 0)
    {
      vtkErrorWithObjectMacro(
        self, "Curve " << id << ": negative PartId " << row[2] << " (" << entry.second << ").");
      return false;
    }
    rows[id] = row;
  }
  return true;
}

/// Every curve's partner, clicked or drawn: partners name each other (§4.2).
bool PartnersNameEachOther(vtkObject* self, const std::map<int, int>& clicks, const BaseScene& b,
  const std::map<int, LabelRow>& rows)
{
  std::map<int, int> partners;
  for (const auto& entry : clicks)
  {
    const auto row = rows.find(entry.first);
    partners[entry.first] = row != rows.end() ? row->second[3] : -1;
  }
  for (const auto& entry : b.Drawn)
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
      vtkErrorWithObjectMacro(self,
        "Curve " << entry.first << " has partner " << partner
                 << ", which does not name it back: symmetric partners (§4.2) "
                    "name each other.");
      return false;
    }
  }

  return true;
}

/// The output: one vertex per click in the photo's plane with its curve's CurveId, Label,
/// PartId and Partner, and the Attachments as field data.
void WriteClicks(vtkPolyData* output, const std::vector<std::array<double, 3>>& clickPoints,
  const std::vector<int>& curveOf, const std::map<int, LabelRow>& rows,
  const std::vector<std::array<int, 2>>& attachmentPairs)
{
  const vtkIdType n = static_cast<vtkIdType>(curveOf.size());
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
    const auto& x = clickPoints[static_cast<size_t>(i)];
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
  if (!attachmentPairs.empty())
  {
    vtkNew<vtkIntArray> attachments;
    attachments->SetName(monocle::AttachmentsArrayName);
    attachments->SetNumberOfComponents(2);
    for (const auto& a : attachmentPairs)
    {
      const int pair[2] = { a[0], a[1] };
      attachments->InsertNextTypedTuple(pair);
    }
    output->GetFieldData()->AddArray(attachments);
  }
}

/// The base scene passed on: with the drawn curves relabelled here, an edited copy.
void PassBaseScene(
  vtkObject* self, BaseScene& b, const std::map<int, LabelRow>& rows, vtkPolyData* output)
{
  if (!b.Replaced.empty())
  {
    vtkWarningWithObjectMacro(self,
      "Clicks have the CurveId of the base scene's drawn curves "
        << b.Replaced << ": the saved scene has the clicked curves instead of those drawn ones.");
  }
  // the drawn curves relabelled here: the base scene with their new labels
  bool relabelled = false;
  for (auto& entry : b.Drawn)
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
    output->GetFieldData()->AddArray(b.SceneArray);
    return;
  }
  vtkNew<vtkStringArray> edited;
  edited->SetName("SceneJSON");
  edited->InsertNextValue(monocle::WriteScene(b.Scene));
  output->GetFieldData()->AddArray(edited);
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
  std::vector<int> curveOf;
  std::map<int, int> clicks; // CurveId -> number of clicks
  if (!CurvesOfClicks(this, this->ClickCurveIds, n, curveOf, clicks))
  {
    return 0;
  }
  BaseScene b;
  if (!ReadBaseScene(this, base, clicks, b))
  {
    output->Initialize();
    return 0;
  }
  std::vector<GivenRow> given;
  std::map<int, LabelRow> rows;
  if (!GivenRows(this, this->Curves, this->CurveLabels, given) ||
    !LabelRows(this, given, clicks, b, rows) || !PartnersNameEachOther(this, clicks, b, rows))
  {
    return 0;
  }
  WriteClicks(output, this->Points, curveOf, rows, this->Attachments);
  if (b.SceneArray)
  {
    PassBaseScene(this, b, rows, output);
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
  os << indent << "CurveLabels: " << this->CurveLabels.size() << "\n";
  os << indent << "Attachments: " << this->Attachments.size() << "\n";
}
