// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneReconstruction.h"

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleGeneralizedCylinder.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSymmetricSurfaces.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "Labels.h"

#include <algorithm>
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
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMonocleSceneReconstruction);

struct vtkMonocleSceneReconstruction::Internals
{
  vtkNew<vtkMonocleSceneReader> Reader;
  std::vector<std::pair<std::string, double>> Stages;
  // the last saliency and what it was computed from (photo file, its size and time, parameters)
  vtkSmartPointer<vtkImageData> SaliencyCache;
  std::string SaliencyKey;
  std::string Errors;      // of the stage running
  std::string LastWarning; // of any stage
  double ProgressBase = 0, ProgressSpan = 0;
  struct Omission
  {
    std::string Kind; // "surface" or "part"
    int Id = 0;
    std::vector<int> Curves;
    std::string Message;
  };
  std::vector<Omission> Omissions;
  vtkMonocleSceneReconstruction* Self = nullptr;

  static std::string Message(void* data)
  {
    return vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data));
  }

  static void OnEvent(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto* impl = static_cast<Internals*>(client);
    if (event == vtkCommand::ErrorEvent)
    {
      impl->Errors += (impl->Errors.empty() ? "" : "\n") + Message(data);
    }
    else if (event == vtkCommand::WarningEvent)
    {
      impl->LastWarning = Message(data);
      vtkWarningWithObjectMacro(impl->Self, << impl->LastWarning);
    }
    else if (event == vtkCommand::ProgressEvent)
    {
      impl->Self->UpdateProgress(
        impl->ProgressBase + impl->ProgressSpan * *static_cast<double*>(data));
    }
  }

  void Watch(vtkAlgorithm* algorithm)
  {
    vtkNew<vtkCallbackCommand> callback;
    callback->SetCallback(&Internals::OnEvent);
    callback->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ErrorEvent, callback);
    algorithm->AddObserver(vtkCommand::WarningEvent, callback);
    algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
    // the executive repeats a failed request as its own error: the filter's message says it all
    vtkNew<vtkCallbackCommand> ignore;
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  }

  /// Updates `algorithm` quietly: false, with its errors in `errors`, on error.
  bool Attempt(vtkAlgorithm* algorithm, std::string* errors)
  {
    this->Errors.clear();
    const double base = this->ProgressBase, span = this->ProgressSpan;
    this->ProgressSpan = 0; // the attempts of a stage share its progress
    const bool ok = algorithm->GetExecutive()->Update() == 1 && this->Errors.empty();
    this->ProgressBase = base;
    this->ProgressSpan = span;
    *errors = this->Errors;
    this->Errors.clear();
    return ok;
  }

  /// Updates `algorithm` as stage `name` (its share of the progress: `span`); false on error.
  bool Run(const char* name, vtkAlgorithm* algorithm, double span)
  {
    this->Errors.clear();
    this->ProgressSpan = span;
    const auto start = std::chrono::steady_clock::now();
    const bool ok = algorithm->GetExecutive()->Update() == 1 && this->Errors.empty();
    this->Stages.emplace_back(
      name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    this->ProgressBase += span;
    if (!ok)
    {
      vtkErrorWithObjectMacro(this->Self,
        << name << " failed: " << (this->Errors.empty() ? "(no message)" : this->Errors));
    }
    return ok;
  }
};

//------------------------------------------------------------------------------
std::string vtkMonocleSceneReconstruction::ReadableMessage(const char* vtkMessage)
{
  std::string text = vtkMessage ? vtkMessage : "";
  if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0)
  {
    const auto eol = text.find('\n');
    text = eol == std::string::npos ? text : text.substr(eol + 1);
  }
  const auto at = text.find("): ");
  if (text.rfind("vtk", 0) == 0 && at != std::string::npos && text.find(" (0x") < at)
  {
    text = text.substr(0, text.find(" (0x")) + ": " + text.substr(at + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

//------------------------------------------------------------------------------
vtkMonocleSceneReconstruction::vtkMonocleSceneReconstruction()
  : Impl(new Internals)
{
  this->Impl->Self = this;
  this->Impl->Watch(this->Impl->Reader);
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkMonocleSceneReconstruction::~vtkMonocleSceneReconstruction()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReconstruction::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

vtkImageData* vtkMonocleSceneReconstruction::GetPhotoOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkMonocleSceneReader* vtkMonocleSceneReconstruction::GetSceneReader()
{
  return this->Impl->Reader;
}

int vtkMonocleSceneReconstruction::GetNumberOfStages()
{
  return static_cast<int>(this->Impl->Stages.size());
}

const char* vtkMonocleSceneReconstruction::GetStageName(int stage)
{
  return stage >= 0 && stage < this->GetNumberOfStages()
    ? this->Impl->Stages[std::size_t(stage)].first.c_str()
    : nullptr;
}

double vtkMonocleSceneReconstruction::GetStageSeconds(int stage)
{
  return stage >= 0 && stage < this->GetNumberOfStages()
    ? this->Impl->Stages[std::size_t(stage)].second
    : 0.0;
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReconstruction::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // the photo's extent is known once the scene is read; before that, nothing to promise
  this->Impl->Reader->SetFileName(this->FileName);
  this->Impl->Errors.clear();
  if (this->Impl->Reader->GetExecutive()->UpdateInformation() != 1 || !this->Impl->Errors.empty())
  {
    return 1; // reported, with empty outputs, by RequestData
  }
  vtkInformation* photo = this->Impl->Reader->GetOutputInformation(0);
  int extent[6];
  photo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  outputVector->GetInformationObject(1)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkMonocleSceneReconstruction::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* model = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* photo = vtkImageData::GetData(outputVector, 1);
  model->Initialize();
  photo->Initialize();
  Internals& impl = *this->Impl;
  impl.Stages.clear();
  impl.Omissions.clear();
  impl.ProgressBase = 0;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    return 0;
  }
  vtkMonocleSceneReader* reader = impl.Reader;
  reader->SetFileName(this->FileName);
  reader->Modified(); // read again: a failed read must report here, and the file may have changed
  if (!impl.Run("scene", reader, 0.05))
  {
    return 0;
  }
  vtkNew<vtkMonocleSaliency> saliency;
  vtkNew<vtkMonocleEdgeTracer> tracer;
  vtkNew<vtkMonocleSceneCurves> curves;
  vtkNew<vtkMonocleNurbsFit> fit;
  vtkNew<vtkMonocleGeneralizedCylinder> cylinder;
  vtkNew<vtkMonocleSymmetricSurfaces> symmetric;
  for (vtkAlgorithm* a :
    std::initializer_list<vtkAlgorithm*>{ saliency, tracer, curves, fit, cylinder, symmetric })
  {
    impl.Watch(a);
  }
  saliency->SetInputConnection(reader->GetOutputPort(0));
  saliency->SetNumberOfThreads(this->NumberOfThreads);
  reader->ConfigureSaliency(saliency);
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSeedConnection(reader->GetOutputPort(1));
  reader->ConfigureEdgeTracer(tracer);
  curves->SetSeedConnection(reader->GetOutputPort(1));
  curves->SetDrawnCurvesConnection(reader->GetOutputPort(2));
  if (reader->GetNumberOfTracedCurves() > 0)
  {
    // the saliency is computed only when a click needs tracing, and again only when the photo
    // file or the saliency parameters changed (an editing session re-runs this after each edit)
    curves->SetInputConnection(0, tracer->GetOutputPort(0));
    std::string key;
    {
      struct stat info;
      const char* photoFile = reader->GetPhotoFileName();
      std::ostringstream k;
      k.precision(17);
      k << (photoFile ? photoFile : "") << '\n';
      if (photoFile && ::stat(photoFile, &info) == 0)
      {
        k << info.st_size << ' ' << info.st_mtim.tv_sec << '.' << info.st_mtim.tv_nsec;
      }
      k << ' ' << saliency->GetScale() << ' ' << saliency->GetLowThreshold() << ' '
        << saliency->GetHighThreshold() << ' ' << saliency->GetContrastReference() << ' '
        << saliency->GetDerivativeScale() << ' ' << saliency->GetTokenTangentWeight() << ' '
        << saliency->GetAngularExponent() << ' ' << saliency->GetVotingMethod() << ' '
        << saliency->GetMaximumNumberOfPixels();
      key = k.str();
    }
    if (impl.SaliencyCache && key == impl.SaliencyKey)
    {
      tracer->SetInputData(impl.SaliencyCache);
      impl.Stages.emplace_back("saliency (cached)", 0.0);
      impl.ProgressBase += 0.7;
    }
    else
    {
      impl.SaliencyCache = nullptr;
      if (!impl.Run("saliency", saliency, 0.7))
      {
        return 0;
      }
      impl.SaliencyCache = vtkSmartPointer<vtkImageData>::New();
      impl.SaliencyCache->ShallowCopy(saliency->GetOutput());
      impl.SaliencyKey = key;
      tracer->SetInputData(impl.SaliencyCache);
    }
    if (!impl.Run("tracing", tracer, 0.05))
    {
      return 0;
    }
  }
  else
  {
    vtkNew<vtkPolyData> none; // no clicks: the drawn curves go straight on
    curves->SetInputData(0, none);
    impl.ProgressBase += 0.75;
  }
  fit->SetInputConnection(curves->GetOutputPort());
  reader->ConfigureNurbsFit(fit);
  if (!impl.Run("curves", curves, 0.02) || !impl.Run("NURBS fit", fit, 0.03))
  {
    return 0;
  }
  if (fit->GetOutput()->GetNumberOfCells() < curves->GetOutput()->GetNumberOfCells())
  {
    // the fit skips (with a warning) a curve it cannot fit: the model would silently miss it
    vtkErrorMacro(<< "NURBS fit failed: "
                  << (impl.LastWarning.empty() ? std::string("a curve could not be fitted")
                                               : impl.LastWarning));
    return 0;
  }
  vtkNew<vtkAppendPolyData> append;
  vtkPolyData* fitted = fit->GetOutput();
  if (reader->GetNumberOfCylinderCurves() > 0)
  {
    const auto make = [&](vtkPolyData* input)
    {
      auto c = vtkSmartPointer<vtkMonocleGeneralizedCylinder>::New();
      impl.Watch(c);
      c->SetInputData(input);
      c->SetPhotoConnection(reader->GetOutputPort(0));
      reader->ConfigureGeneralizedCylinder(c);
      return c;
    };
    cylinder->SetInputConnection(fit->GetOutputPort(0));
    cylinder->SetPhotoConnection(reader->GetOutputPort(0));
    reader->ConfigureGeneralizedCylinder(cylinder);
    vtkSmartPointer<vtkPolyData> built;
    if (!this->KeepPartialModel)
    {
      if (!impl.Run("cylinders", cylinder, 0.1))
      {
        return 0;
      }
      built = cylinder->GetOutput();
    }
    else
    {
      built = this->BuildGroups("part", fitted, make, 0.1);
    }
    if (built)
    {
      append->AddInputData(built);
    }
    else if (this->KeepPartialModel && impl.Omissions.empty())
    {
      return 0; // failed before any part could be tried (reported)
    }
  }
  if (reader->GetNumberOfSurfaces() > 0)
  {
    const auto make = [&](vtkPolyData* input)
    {
      auto f = vtkSmartPointer<vtkMonocleSymmetricSurfaces>::New();
      impl.Watch(f);
      f->SetInputData(input);
      f->SetPhotoConnection(reader->GetOutputPort(0));
      reader->ConfigureSymmetricSurfaces(f);
      return f;
    };
    symmetric->SetInputConnection(fit->GetOutputPort(0));
    symmetric->SetPhotoConnection(reader->GetOutputPort(0));
    reader->ConfigureSymmetricSurfaces(symmetric);
    vtkSmartPointer<vtkPolyData> built;
    if (!this->KeepPartialModel)
    {
      if (!impl.Run("symmetry", symmetric, 0.05))
      {
        return 0;
      }
      built = symmetric->GetOutput();
    }
    else
    {
      built = this->BuildGroups("surface", fitted, make, 0.05);
    }
    if (built)
    {
      append->AddInputData(built);
    }
    else if (this->KeepPartialModel &&
      std::none_of(impl.Omissions.begin(), impl.Omissions.end(),
        [](const Internals::Omission& o) { return o.Kind == "surface"; }))
    {
      return 0; // failed before any surface could be tried (reported)
    }
  }
  if (this->KeepPartialModel && append->GetNumberOfInputConnections(0) == 0 &&
    !impl.Omissions.empty())
  {
    std::string all;
    for (const auto& o : impl.Omissions)
    {
      all += (all.empty() ? "" : "; ") + o.Message;
    }
    vtkErrorMacro(<< "nothing could be built: " << all);
    return 0;
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    vtkErrorMacro(<< this->FileName
                  << ": nothing to reconstruct: no curve is labelled limb or cross-section "
                     "(§4.1) and the scene has no surfaces (§4.2)");
    return 0;
  }
  if (!impl.Run("model", append, 0.0))
  {
    return 0;
  }
  if (append->GetOutput()->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< this->FileName << ": the reconstruction is empty");
    return 0;
  }
  model->ShallowCopy(append->GetOutput());
  // vtkAppendPolyData drops field data: keep each reconstruction's (Axis, Radii, Tilt, …;
  // SymmetryDirection, PlaneAngle, …; their names do not clash)
  vtkNew<vtkFieldData> fields;
  for (int i = 0; i < append->GetNumberOfInputConnections(0); ++i)
  {
    vtkFieldData* fd = append->GetInput(i)->GetFieldData();
    for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    {
      fields->AddArray(fd->GetAbstractArray(a));
    }
  }
  if (!impl.Omissions.empty())
  {
    vtkNew<vtkIntArray> omitted;
    omitted->SetName("OmittedCurveIds");
    for (const auto& o : impl.Omissions)
    {
      for (int c : o.Curves)
      {
        omitted->InsertNextValue(c);
      }
    }
    fields->AddArray(omitted);
  }
  model->SetFieldData(fields);
  photo->ShallowCopy(reader->GetPhotoOutput());
  this->UpdateProgress(1.0);
  return 1;
}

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

//------------------------------------------------------------------------------
void vtkMonocleSceneReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "KeepPartialModel: " << this->KeepPartialModel << "\n";
}
