// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleSceneReconstruction's KeepPartialModel: when a reconstruction fails, the groups (the
// parts of §4.1, the surfaces of §4.2) tried one by one, those that fail left out and reported in
// plain words (the omissions); the whole chain is in vtkMonocleSceneReconstruction.cxx.
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleSceneReconstructionInternals.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "Labels.h"

#include <chrono>
#include <functional>
#include <map>
// GCC 12 at -O1 with the sanitizers (the test command's ASan + UBSan build) reports std::regex's
// own std::function members as maybe uninitialized, a false positive inside libstdc++ (GCC bug
// 105562); warnings are errors there, so it is off for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#include <set>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
namespace
{
/// `input` (the fitted curves) restricted to some groups: kind "surface" keeps the `Surfaces`
/// tuples of those surfaces (all curves stay: the symmetry direction is estimated from every
/// pair); kind "part" unlabels the limbs and cross-sections of the other parts and drops the
/// attachments naming them.
vtkSmartPointer<vtkPolyData> Restricted(
  vtkPolyData* input, const std::string& kind, const std::set<int>& keep)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(input);
  vtkNew<vtkFieldData> fields;
  vtkFieldData* in = input->GetFieldData();
  const char* restricted =
    kind == "surface" ? monocle::SurfacesArrayName : monocle::AttachmentsArrayName;
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = in->GetAbstractArray(a);
    vtkDataArray* data = vtkDataArray::SafeDownCast(array);
    if (!data || !array->GetName() || std::string(array->GetName()) != restricted ||
      data->GetNumberOfComponents() != 2)
    {
      fields->AddArray(array);
      continue;
    }
    vtkNew<vtkIntArray> kept;
    kept->SetName(restricted);
    kept->SetNumberOfComponents(2);
    for (vtkIdType t = 0; t < data->GetNumberOfTuples(); ++t)
    {
      const int first = int(data->GetComponent(t, 0)), second = int(data->GetComponent(t, 1));
      const bool ok =
        kind == "surface" ? keep.count(first) > 0 : keep.count(first) > 0 && keep.count(second) > 0;
      if (ok)
      {
        const int tuple[2] = { first, second };
        kept->InsertNextTypedTuple(tuple);
      }
    }
    fields->AddArray(kept);
  }
  copy->SetFieldData(fields);
  if (kind == "part")
  {
    vtkDataArray* labels = input->GetCellData()->GetArray(monocle::LabelArrayName);
    vtkDataArray* parts = input->GetCellData()->GetArray(monocle::PartIdArrayName);
    if (labels && parts)
    {
      vtkNew<vtkIntArray> relabelled;
      relabelled->SetName(monocle::LabelArrayName);
      relabelled->SetNumberOfValues(labels->GetNumberOfTuples());
      for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
      {
        const int label = int(labels->GetComponent(c, 0));
        const bool cylinder = label == monocle::LimbEdge || label == monocle::CrossSection;
        const bool kept = keep.count(int(parts->GetComponent(c, 0))) > 0;
        relabelled->SetValue(c, cylinder && !kept ? int(monocle::Unlabelled) : label);
      }
      copy->GetCellData()->AddArray(relabelled);
    }
  }
  return copy;
}

/// The groups of `input` (SurfaceIds of `Surfaces`, or the PartIds of limbs and
/// cross-sections) and the CurveIds of each.
std::map<int, std::vector<int>> Groups(vtkPolyData* input, const std::string& kind)
{
  std::map<int, std::vector<int>> groups;
  if (kind == "surface")
  {
    vtkDataArray* surfaces = input->GetFieldData()->GetArray(monocle::SurfacesArrayName);
    for (vtkIdType t = 0;
         surfaces && surfaces->GetNumberOfComponents() == 2 && t < surfaces->GetNumberOfTuples();
         ++t)
    {
      groups[int(surfaces->GetComponent(t, 0))].push_back(int(surfaces->GetComponent(t, 1)));
    }
    return groups;
  }
  vtkDataArray* labels = input->GetCellData()->GetArray(monocle::LabelArrayName);
  vtkDataArray* parts = input->GetCellData()->GetArray(monocle::PartIdArrayName);
  vtkDataArray* ids = input->GetCellData()->GetArray(monocle::CurveIdArrayName);
  for (vtkIdType c = 0; labels && parts && c < labels->GetNumberOfTuples(); ++c)
  {
    const int label = int(labels->GetComponent(c, 0));
    if (label == monocle::LimbEdge || label == monocle::CrossSection)
    {
      groups[int(parts->GetComponent(c, 0))].push_back(ids ? int(ids->GetComponent(c, 0)) : int(c));
    }
  }
  return groups;
}
} // namespace

vtkSmartPointer<vtkPolyData> vtkMonocleSceneReconstruction::BuildGroups(const std::string& kind,
  vtkPolyData* fitted, const std::function<vtkSmartPointer<vtkAlgorithm>(vtkPolyData*)>& make,
  double span)
{
  Internals& impl = *this->Impl;
  const char* stage = kind == "surface" ? "symmetry" : "cylinders";
  const auto start = std::chrono::steady_clock::now();
  impl.ProgressSpan = span;
  const auto finish = [&]()
  {
    impl.Stages.emplace_back(
      stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    impl.ProgressBase += span;
  };
  std::string errors;
  auto all = make(fitted);
  if (impl.Attempt(all, &errors))
  {
    finish();
    return vtkPolyData::SafeDownCast(all->GetOutputDataObject(0));
  }
  // one group at a time: which build alone
  const std::map<int, std::vector<int>> groups = Groups(fitted, kind);
  std::set<int> good;
  std::map<int, vtkSmartPointer<vtkPolyData>> alone;
  for (const auto& g : groups)
  {
    std::string why;
    auto one = make(Restricted(fitted, kind, { g.first }));
    if (impl.Attempt(one, &why))
    {
      good.insert(g.first);
      alone[g.first] = vtkPolyData::SafeDownCast(one->GetOutputDataObject(0));
    }
    else
    {
      Internals::Omission o;
      o.Kind = kind;
      o.Id = g.first;
      o.Curves = g.second;
      o.Message = PlainMessage(why);
      if (o.Message.find(kind) == std::string::npos)
      {
        o.Message = kind + " " + std::to_string(g.first) + ": " + o.Message;
      }
      impl.Omissions.push_back(o);
      vtkWarningMacro(<< "left out of the model: " << o.Message);
    }
  }
  vtkSmartPointer<vtkPolyData> built;
  if (groups.empty())
  {
    vtkErrorMacro(<< stage << " failed: " << errors); // not a group's fault: as without the option
  }
  else if (!good.empty())
  {
    auto together = make(Restricted(fitted, kind, good));
    std::string why;
    if (good.size() < groups.size() && impl.Attempt(together, &why))
    {
      built = vtkPolyData::SafeDownCast(together->GetOutputDataObject(0));
    }
    else
    {
      // those that build alone, each on its own (attachments between them, or the direction
      // they share, lost): more of the model than none
      vtkNew<vtkAppendPolyData> append;
      for (const auto& a : alone)
      {
        append->AddInputData(a.second);
      }
      append->Update();
      built = append->GetOutput();
    }
  }
  finish();
  return built;
}

std::string vtkMonocleSceneReconstruction::PlainMessage(const std::string& message)
{
  std::string text = message;
  // no class names, no "stage failed:" chains, no curve-index lists
  text = std::regex_replace(text, std::regex(R"(\bvtk[A-Za-z0-9]+: )"), "");
  text =
    std::regex_replace(text, std::regex(R"(\b(cylinders|symmetry|tracing|curves) failed: )"), "");
  text = std::regex_replace(
    text, std::regex(R"( \((curves|parts) [0-9]+ = (CurveId|PartId)[^)]*\))"), "");
  struct Rule
  {
    const char* Pattern;
    const char* Plain;
  };
  static const Rule rules[] = {
    { R"(surface ([0-9]+) has 0 points of known depth, not three off one line[^\n]*)",
      "surface $1 needs a symmetric pair: none of its curves has a visible mirror image (select "
      "two mirror-image curves on its edge and press p)" },
    { R"(surface ([0-9]+) has ([0-9]+) points of known depth, not three off one line[^\n]*)",
      "surface $1 needs one more symmetric pair: its known points lie on one line (select two "
      "mirror-image curves on its edge and press p)" },
    { R"(surface ([0-9]+) has [0-9]+ points of known depth, not six spread out[^\n]*)",
      "curved surface $1 needs more symmetric pairs spread over it (select two mirror-image "
      "curves and press p)" },
    { R"(surface ([0-9]+) \(parallel to the symmetry plane\) has no point of known depth[^\n]*)",
      "side surface $1 needs a symmetric pair on its edge (select two mirror-image curves and "
      "press p)" },
    { R"(surface ([0-9]+)'s curves do not enclose a region)",
      "surface $1's curves do not go round a region (select the curves bounding it)" },
    { R"([Pp]art ([0-9]+) has ([0-9]+) limb edges and ([0-9]+) cross-sections[^\n]*)",
      "part $1 needs two limb edges (l) and one cross-section (c); it has $2 and $3" },
    { R"(^[Pp]art ([0-9]+): )", "part $1: " },
    { R"([^\n]*: nothing to reconstruct: [^\n]*)",
      "nothing to build yet: label two limb edges (l) and a cross-section (c) of a part, or pair "
      "mirror-image curves (p) and make a surface of them (s)" },
  };
  for (const Rule& rule : rules)
  {
    text = std::regex_replace(text, std::regex(rule.Pattern), rule.Plain);
  }
  return text;
}

int vtkMonocleSceneReconstruction::GetNumberOfOmissions()
{
  return int(this->Impl->Omissions.size());
}

const char* vtkMonocleSceneReconstruction::GetOmissionKind(int omission)
{
  return omission >= 0 && omission < this->GetNumberOfOmissions()
    ? this->Impl->Omissions[std::size_t(omission)].Kind.c_str()
    : nullptr;
}

int vtkMonocleSceneReconstruction::GetOmissionId(int omission)
{
  return omission >= 0 && omission < this->GetNumberOfOmissions()
    ? this->Impl->Omissions[std::size_t(omission)].Id
    : -1;
}

void vtkMonocleSceneReconstruction::GetOmissionCurveIds(int omission, vtkIdList* curveIds)
{
  if (!curveIds)
  {
    return;
  }
  curveIds->Reset();
  if (omission >= 0 && omission < this->GetNumberOfOmissions())
  {
    for (int c : this->Impl->Omissions[std::size_t(omission)].Curves)
    {
      curveIds->InsertNextId(c);
    }
  }
}

const char* vtkMonocleSceneReconstruction::GetOmissionMessage(int omission)
{
  return omission >= 0 && omission < this->GetNumberOfOmissions()
    ? this->Impl->Omissions[std::size_t(omission)].Message.c_str()
    : nullptr;
}
