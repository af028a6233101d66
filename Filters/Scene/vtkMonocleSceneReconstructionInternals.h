// SPDX-License-Identifier: BSD-3-Clause
// Private to vtkMonocleSceneReconstruction*.cxx (not installed): the chain's state between its
// stages, which the whole reconstruction (vtkMonocleSceneReconstruction.cxx) and the partial
// model's groups (vtkMonocleSceneReconstructionPartial.cxx) share.
#ifndef vtkMonocleSceneReconstructionInternals_h
#define vtkMonocleSceneReconstructionInternals_h

#include "vtkMonocleSceneReconstruction.h"

#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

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

  /// What the saliency was computed from: the photo file (its name, size and time) and every
  /// saliency parameter; an editing session re-runs the chain after each edit, and the saliency
  /// is by far its longest stage.
  static std::string SaliencyKeyOf(vtkMonocleSceneReader* reader, vtkMonocleSaliency* saliency)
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
    return k.str();
  }

  /// §2.1 and §2.2–2.3 for the scene's clicks: the saliency computed only when a click needs
  /// tracing, and again only when the photo file or the saliency parameters changed; the drawn
  /// curves go straight on. False on error (reported).
  bool TraceClicks(vtkMonocleSceneReader* reader, vtkMonocleSaliency* saliency,
    vtkMonocleEdgeTracer* tracer, vtkMonocleSceneCurves* curves)
  {
    if (reader->GetNumberOfTracedCurves() == 0)
    {
      vtkNew<vtkPolyData> none; // no clicks: the drawn curves go straight on
      curves->SetInputData(0, none);
      this->ProgressBase += 0.75;
      return true;
    }
    curves->SetInputConnection(0, tracer->GetOutputPort(0));
    const std::string key = SaliencyKeyOf(reader, saliency);
    if (this->SaliencyCache && key == this->SaliencyKey)
    {
      tracer->SetInputData(this->SaliencyCache);
      this->Stages.emplace_back("saliency (cached)", 0.0);
      this->ProgressBase += 0.7;
    }
    else
    {
      this->SaliencyCache = nullptr;
      if (!this->Run("saliency", saliency, 0.7))
      {
        return false;
      }
      this->SaliencyCache = vtkSmartPointer<vtkImageData>::New();
      this->SaliencyCache->ShallowCopy(saliency->GetOutput());
      this->SaliencyKey = key;
      tracer->SetInputData(this->SaliencyCache);
    }
    return this->Run("tracing", tracer, 0.05);
  }

  /// One of §4's reconstructions (§4.1's cylinders, kind "part"; §4.2's surfaces, kind
  /// "surface") from the fitted curves, added to `append`: the whole filter, or with
  /// KeepPartialModel group by group (BuildGroups), omitting the groups that fail. `configure`
  /// applies the scene's parameters to a filter of that kind. False when the request must fail
  /// (reported).
  template <typename Filter, typename Configure>
  bool Reconstruct(const char* stage, const char* kind, double span, Filter* whole,
    vtkMonocleSceneReader* reader, vtkMonocleNurbsFit* fit, const Configure& configure,
    vtkAppendPolyData* append)
  {
    const auto make = [&](vtkPolyData* input)
    {
      auto f = vtkSmartPointer<Filter>::New();
      this->Watch(f);
      f->SetInputData(input);
      f->SetPhotoConnection(reader->GetOutputPort(0));
      configure(f);
      return f;
    };
    whole->SetInputConnection(fit->GetOutputPort(0));
    whole->SetPhotoConnection(reader->GetOutputPort(0));
    configure(whole);
    vtkSmartPointer<vtkPolyData> built;
    if (!this->Self->KeepPartialModel)
    {
      if (!this->Run(stage, whole, span))
      {
        return false;
      }
      built = whole->GetOutput();
    }
    else
    {
      built = this->Self->BuildGroups(kind, fit->GetOutput(), make, span);
    }
    if (built)
    {
      append->AddInputData(built);
    }
    else if (this->Self->KeepPartialModel &&
      std::none_of(this->Omissions.begin(), this->Omissions.end(),
        [kind](const Omission& o) { return o.Kind == kind; }))
    {
      return false; // failed before any group of this kind could be tried (reported)
    }
    return true;
  }

  /// Whether §4's reconstructions gave anything to append; else the error says why: every group
  /// omitted (KeepPartialModel), or nothing labelled for §4.1 or §4.2.
  bool SomethingToAppend(vtkAppendPolyData* append) const
  {
    if (this->Self->KeepPartialModel && append->GetNumberOfInputConnections(0) == 0 &&
      !this->Omissions.empty())
    {
      std::string all;
      for (const auto& o : this->Omissions)
      {
        all += (all.empty() ? "" : "; ") + o.Message;
      }
      vtkErrorWithObjectMacro(this->Self, << "nothing could be built: " << all);
      return false;
    }
    if (append->GetNumberOfInputConnections(0) == 0)
    {
      vtkErrorWithObjectMacro(
        this->Self, << this->Self->FileName
                    << ": nothing to reconstruct: no curve is labelled limb or cross-section "
                       "(§4.1) and the scene has no surfaces (§4.2)");
      return false;
    }
    return true;
  }

  /// vtkAppendPolyData drops field data: keep each reconstruction's (Axis, Radii, Tilt, …;
  /// SymmetryDirection, PlaneAngle, …; their names do not clash), and name the curves of the
  /// groups KeepPartialModel omitted (OmittedCurveIds).
  vtkSmartPointer<vtkFieldData> ModelFields(vtkAppendPolyData* append) const
  {
    auto fields = vtkSmartPointer<vtkFieldData>::New();
    for (int i = 0; i < append->GetNumberOfInputConnections(0); ++i)
    {
      vtkFieldData* fd = append->GetInput(i)->GetFieldData();
      for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
      {
        fields->AddArray(fd->GetAbstractArray(a));
      }
    }
    if (!this->Omissions.empty())
    {
      vtkNew<vtkIntArray> omitted;
      omitted->SetName("OmittedCurveIds");
      for (const auto& o : this->Omissions)
      {
        for (int c : o.Curves)
        {
          omitted->InsertNextValue(c);
        }
      }
      fields->AddArray(omitted);
    }
    return fields;
  }
};

#endif
