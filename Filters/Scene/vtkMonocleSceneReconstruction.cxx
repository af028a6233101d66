// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleSceneReconstructionInternals.h"

#include "vtkMonocleGeneralizedCylinder.h"
#include "vtkMonocleSymmetricSurfaces.h"

#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>

vtkStandardNewMacro(vtkMonocleSceneReconstruction);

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
  if (!impl.TraceClicks(reader, saliency, tracer, curves))
  {
    return 0;
  }
  // §3: every curve fitted, or the model would silently miss one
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
  // §4.1 and §4.2, each when the scene has curves for it
  vtkNew<vtkAppendPolyData> append;
  if (reader->GetNumberOfCylinderCurves() > 0 &&
    !impl.Reconstruct(
      "cylinders", "part", 0.1, cylinder.Get(), reader, fit,
      [reader](vtkMonocleGeneralizedCylinder* c) { reader->ConfigureGeneralizedCylinder(c); },
      append))
  {
    return 0;
  }
  if (reader->GetNumberOfSurfaces() > 0 &&
    !impl.Reconstruct(
      "symmetry", "surface", 0.05, symmetric.Get(), reader, fit,
      [reader](vtkMonocleSymmetricSurfaces* f) { reader->ConfigureSymmetricSurfaces(f); }, append))
  {
    return 0;
  }
  if (!impl.SomethingToAppend(append))
  {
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
  model->SetFieldData(impl.ModelFields(append));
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
  os << indent << "KeepPartialModel: " << this->KeepPartialModel << "\n";
}
