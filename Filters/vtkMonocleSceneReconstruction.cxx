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
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <chrono>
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
        << saliency->GetDerivativeScale() << ' ' << saliency->GetAngularExponent() << ' '
        << saliency->GetVotingMethod() << ' ' << saliency->GetMaximumNumberOfPixels();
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
  if (reader->GetNumberOfCylinderCurves() > 0)
  {
    cylinder->SetInputConnection(fit->GetOutputPort(0));
    cylinder->SetPhotoConnection(reader->GetOutputPort(0));
    reader->ConfigureGeneralizedCylinder(cylinder);
    if (!impl.Run("cylinders", cylinder, 0.1))
    {
      return 0;
    }
    append->AddInputData(cylinder->GetOutput());
  }
  if (reader->GetNumberOfSurfaces() > 0)
  {
    symmetric->SetInputConnection(fit->GetOutputPort(0));
    symmetric->SetPhotoConnection(reader->GetOutputPort(0));
    reader->ConfigureSymmetricSurfaces(symmetric);
    if (!impl.Run("symmetry", symmetric, 0.05))
    {
      return 0;
    }
    append->AddInputData(symmetric->GetOutput());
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
  model->SetFieldData(fields);
  photo->ShallowCopy(reader->GetPhotoOutput());
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleSceneReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
