// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneWriter.h"

#include "FileIO.h"
#include "Labels.h"
#include "Scene.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <vtksys/SystemTools.hxx>

#include <map>
#include <set>

vtkStandardNewMacro(vtkMonocleSceneWriter);

//------------------------------------------------------------------------------
vtkMonocleSceneWriter::vtkMonocleSceneWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkMonocleSceneWriter::~vtkMonocleSceneWriter()
{
  this->SetFileName(nullptr);
  this->SetPhotoFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleSceneWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
int Value(vtkDataSetAttributes* data, const char* name, vtkIdType t, int absent)
{
  vtkDataArray* a = data->GetArray(name);
  return a ? static_cast<int>(a->GetComponent(t, 0)) : absent;
}

std::string SceneText(vtkPolyData* data)
{
  auto* text = data
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("SceneJSON"))
    : nullptr;
  return text && text->GetNumberOfValues() > 0 ? text->GetValue(0) : std::string();
}

// the labels a curve carries (Labels.h): CurveId, Label, PartId, Partner; false when they are
// not valid
bool ReadCurveLabels(vtkDataSetAttributes* data, vtkIdType t, monocle::SceneCurve& c)
{
  c.Id = Value(data, monocle::CurveIdArrayName, t, -1);
  const int label = Value(data, monocle::LabelArrayName, t, 0);
  c.Label = static_cast<monocle::CurveLabel>(label);
  c.Part = Value(data, monocle::PartIdArrayName, t, 0);
  const int partner = Value(data, monocle::PartnerArrayName, t, -1);
  if (partner >= 0)
  {
    c.Partner = partner;
  }
  return c.Id >= 0 && label >= 0 && label < monocle::CurveLabelCount && c.Part >= 0;
}

// The photo the scene is made on: its path relative to the scene's folder when the photo is
// inside it (both names made absolute first: a photo named relative to the working directory
// would otherwise be written as if relative to the scene's folder), its hash and its size.
// Throws on a file it cannot read; false (reported) when VTK cannot read the image.
bool SetScenePhoto(
  vtkObject* self, const char* photoFileName, const std::string& fileName, monocle::Scene& scene)
{
  std::string photo = vtksys::SystemTools::CollapseFullPath(photoFileName);
  const std::string scenePath = vtksys::SystemTools::CollapseFullPath(fileName);
  const auto slash = scenePath.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : scenePath.substr(0, slash + 1);
  if (!folder.empty() && photo.rfind(folder, 0) == 0)
  {
    photo = photo.substr(folder.size());
  }
  scene.Photo.Path = photo;
  scene.Photo.Sha256 = monocle::Sha256Hex(monocle::ReadFile(photoFileName));
  vtkNew<vtkImageReader2Factory> factory;
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(factory->CreateImageReader2(photoFileName));
  if (!reader)
  {
    vtkErrorWithObjectMacro(self, "VTK cannot read the photo '" << photoFileName << "'.");
    return false;
  }
  reader->SetFileName(photoFileName);
  reader->UpdateInformation();
  int extent[6];
  reader->GetDataExtent(extent);
  scene.Photo.Width = extent[1] - extent[0] + 1;
  scene.Photo.Height = extent[3] - extent[2] + 1;
  return true;
}

// The scene the inputs were read from (field data 'SceneJSON', kept by vtkMonocleSceneReader),
// which keeps its parameters and parts; with PhotoFileName, that photo. False (reported) when
// there is neither, or either cannot be read.
bool BaseScene(vtkObject* self, vtkPolyData* seeds, vtkPolyData* drawn, const char* photoFileName,
  const std::string& fileName, monocle::Scene& scene)
{
  try
  {
    std::string base = SceneText(seeds);
    if (base.empty())
    {
      base = SceneText(drawn);
    }
    if (!base.empty())
    {
      scene = monocle::ParseScene(base);
    }
    else if (!photoFileName || !*photoFileName)
    {
      vtkErrorWithObjectMacro(self,
        "No base scene (field data 'SceneJSON') and no PhotoFileName: the scene "
        "needs its photo.");
      return false;
    }
    if (photoFileName && *photoFileName && !SetScenePhoto(self, photoFileName, fileName, scene))
    {
      return false;
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, << e.what());
    return false;
  }
  return true;
}

// The traced curves: one per CurveId, its clicks in order (scene frame: y down), a curve of one
// click given as "seeds" in the base scene staying so. False (reported) on a click without valid
// labels or whose labels differ from its curve's first click.
bool CurvesFromClicks(vtkObject* self, vtkPolyData* seeds, int height, const monocle::Scene& scene,
  std::map<int, monocle::SceneCurve>& curves)
{
  std::set<int> seedLists;
  for (const auto& c : scene.Curves)
  {
    if (c.SeedList)
    {
      seedLists.insert(c.Id);
    }
  }
  for (vtkIdType s = 0; seeds && s < seeds->GetNumberOfPoints(); ++s)
  {
    monocle::SceneCurve c;
    if (!ReadCurveLabels(seeds->GetPointData(), s, c))
    {
      vtkErrorWithObjectMacro(self,
        "Seed " << s
                << ": needs a non-negative CurveId, a known Label and a "
                   "non-negative PartId.");
      return false;
    }
    double x[3];
    seeds->GetPoint(s, x);
    const auto click = monocle::ImageFrameToScene({ x[0], x[1] }, height);
    const auto known = curves.find(c.Id);
    if (known == curves.end())
    {
      c.Seed = click;
      c.SeedList = seedLists.count(c.Id) > 0;
      curves[c.Id] = c;
      continue;
    }
    // a further click of that curve: the same curve, so the same labels
    monocle::SceneCurve& first = known->second;
    if (first.Label != c.Label || first.Part != c.Part || first.Partner != c.Partner)
    {
      vtkErrorWithObjectMacro(self,
        "Seed " << s << ": a further click of curve " << c.Id << " with Label " << int(c.Label)
                << ", PartId " << c.Part << ", Partner " << c.Partner.value_or(-1)
                << ", but its first click has Label " << int(first.Label) << ", PartId "
                << first.Part << ", Partner " << first.Partner.value_or(-1)
                << ": the clicks of one curve share its labels.");
      return false;
    }
    first.MoreSeeds.push_back(click);
  }
  return true;
}

// The drawn curves: their points (scene frame), closed ones without the repeated first point.
// False (reported) on a curve without valid labels or whose CurveId is taken.
bool CurvesFromDrawn(
  vtkObject* self, vtkPolyData* drawn, int height, std::map<int, monocle::SceneCurve>& curves)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType d = 0; drawn && d < drawn->GetNumberOfCells(); ++d)
  {
    monocle::SceneCurve c;
    if (!ReadCurveLabels(drawn->GetCellData(), d, c) || curves.count(c.Id))
    {
      vtkErrorWithObjectMacro(self,
        "Drawn curve " << d
                       << ": needs a new, non-negative CurveId, a known Label "
                          "and a non-negative PartId.");
      return false;
    }
    drawn->GetCellPoints(d, ids);
    vtkIdType n = ids->GetNumberOfIds();
    const bool closed = Value(drawn->GetCellData(), "Closed", d, 0) != 0 ||
      (n > 2 && ids->GetId(0) == ids->GetId(n - 1));
    if (closed && n > 2 && ids->GetId(0) == ids->GetId(n - 1))
    {
      --n; // the reader repeats a closed curve's first point
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      drawn->GetPoint(ids->GetId(i), x);
      c.Points.push_back(monocle::ImageFrameToScene({ x[0], x[1] }, height));
    }
    if (closed)
    {
      c.Closed = true;
    }
    curves[c.Id] = c;
  }
  return true;
}

// §4.1's parts: the base scene's, the ones the curves use, parents from the Attachments
void UpdateParts(vtkPolyData* seeds, const std::set<int>& usedParts, monocle::Scene& scene)
{
  vtkDataArray* attachments =
    seeds ? seeds->GetFieldData()->GetArray(monocle::AttachmentsArrayName) : nullptr;
  if (!scene.Parts && !(attachments && attachments->GetNumberOfTuples() > 0))
  {
    return;
  }
  if (!scene.Parts)
  {
    scene.Parts.emplace();
  }
  std::set<int> known;
  for (const auto& p : *scene.Parts)
  {
    known.insert(p.Id);
  }
  for (int id : usedParts)
  {
    if (!known.count(id))
    {
      monocle::ScenePart part;
      part.Id = id;
      scene.Parts->push_back(part);
    }
  }
  if (attachments && attachments->GetNumberOfComponents() == 2)
  {
    for (auto& p : *scene.Parts)
    {
      p.Parent.reset();
      for (vtkIdType t = 0; t < attachments->GetNumberOfTuples(); ++t)
      {
        if (int(attachments->GetComponent(t, 0)) == p.Id)
        {
          p.Parent = int(attachments->GetComponent(t, 1));
        }
      }
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void vtkMonocleSceneWriter::WriteData()
{
  vtkPolyData* seeds = vtkPolyData::SafeDownCast(this->GetInput(0));
  vtkPolyData* drawn = vtkPolyData::SafeDownCast(this->GetInput(1));
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName;
  monocle::Scene scene;
  if (!BaseScene(this, seeds, drawn, this->PhotoFileName, fileName, scene))
  {
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (!scene.Photo.Height)
  {
    vtkErrorMacro("The base scene does not give the photo's height, which the y flip needs.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  const int height = *scene.Photo.Height;
  std::map<int, monocle::SceneCurve> curves; // by CurveId
  if (!CurvesFromClicks(this, seeds, height, scene, curves) ||
    !CurvesFromDrawn(this, drawn, height, curves))
  {
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (!drawn)
  {
    // no drawn curves given: the base scene's stay, unless clicks took their CurveId
    for (const auto& c : scene.Curves)
    {
      if (!c.Seed && !curves.count(c.Id))
      {
        curves[c.Id] = c;
      }
    }
  }
  scene.Curves.clear();
  std::set<int> usedParts;
  for (const auto& entry : curves)
  {
    scene.Curves.push_back(entry.second);
    usedParts.insert(entry.second.Part);
  }
  UpdateParts(seeds, usedParts, scene);
  try
  {
    const std::string text = monocle::WriteScene(scene);
    monocle::ParseScene(text); // never save a scene that cannot be read back
    monocle::WriteFileAtomically(fileName, text);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Not saving '" << fileName << "': " << e.what());
    this->SetErrorCode(vtkErrorCode::UserError);
  }
}

//------------------------------------------------------------------------------
void vtkMonocleSceneWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "PhotoFileName: " << (this->PhotoFileName ? this->PhotoFileName : "(none)")
     << "\n";
}
