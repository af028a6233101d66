// SPDX-License-Identifier: BSD-3-Clause
// The Modeler window: two views side by side — the photo with vtkMonocleTraceWidget (point,
// click, label with keys; Monocle::Widgets) and the textured model, reconstructed from the scene
// after every edit by vtkMonocleSceneReconstruction (the saliency is voted once).
//
// Files: editing SCENE.monocle.json autosaves every edit to SCENE.autosave.monocle.json (atomic
// writes), so a crash or a kill loses at most the edit being made; opening a scene whose
// autosave is newer restores the unsaved edits. Ctrl+S saves the scene (and removes the
// autosave), Ctrl+E exports SCENE.gltf, SCENE.obj and SCENE.ply beside it, a file dropped on the
// window is opened. Opening a photo edits PHOTO_STEM.monocle.json beside it (opened if it exists).
// The slider sets §4.2's plane angle α; `f` flips the depth of the selected curves' parts
// (§4.1.2's ellipse sign); `q` quits (the autosave keeps the work).
#include "ModelerWindow.h"

#include "vtkMonocleModelWriter.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleTraceRepresentation.h"
#include "vtkMonocleTraceWidget.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
bool Exists(const std::string& path, double* mtime = nullptr)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    return false;
  }
  if (mtime)
  {
    *mtime = double(info.st_mtim.tv_sec) + 1e-9 * double(info.st_mtim.tv_nsec);
  }
  return true;
}

std::string Text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// SCENE.monocle.json → SCENE (the stem of the autosave and of the exports)
std::string SceneStem(const std::string& scene)
{
  for (const char* tail : { ".monocle.json", ".json" })
  {
    if (EndsWith(scene, tail))
    {
      return scene.substr(0, scene.size() - std::string(tail).size());
    }
  }
  return scene;
}

class ModelerWindow
{
public:
  explicit ModelerWindow(const ModelerWindowOptions& options)
    : Options(options)
  {
  }

  int Run()
  {
    this->Window->SetSize(this->Options.Width, this->Options.Height);
    this->Window->SetWindowName("Monocle Modeler");
    this->Window->SetMultiSamples(0);
    const bool offscreen = !this->Options.Screenshot.empty();
    this->Window->SetOffScreenRendering(offscreen ? 1 : 0);
    this->PhotoView->SetViewport(0, 0, 0.5, 1);
    this->ModelView->SetViewport(0.5, 0, 1, 1);
    this->PhotoView->SetBackground(0.1, 0.1, 0.12);
    this->ModelView->SetBackground(0.22, 0.23, 0.26);
    this->Window->AddRenderer(this->PhotoView);
    this->Window->AddRenderer(this->ModelView);
    this->Interactor->SetRenderWindow(this->Window);
    this->Interactor->SetInteractorStyle(this->Style);
    this->PhotoView->AddViewProp(this->Photo);
    this->PhotoView->GetActiveCamera()->ParallelProjectionOn();

    this->ModelMapper->SetInputData(this->Model);
    this->ModelMapper->ScalarVisibilityOff();
    this->ModelActor->SetMapper(this->ModelMapper);
    this->ModelActor->SetTexture(this->Texture);
    this->ModelActor->GetProperty()->SetAmbient(0.35);
    this->ModelActor->GetProperty()->SetDiffuse(0.75);
    this->Texture->InterpolateOn();
    this->ModelView->AddActor(this->ModelActor);
    for (vtkTextActor* text : { this->ModelInfo.Get(), this->Title.Get() })
    {
      text->GetTextProperty()->SetFontSize(14);
      text->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
      text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      this->ModelView->AddViewProp(text);
    }
    this->Title->SetPosition(0.02, 0.97);
    this->Title->GetTextProperty()->SetVerticalJustificationToTop();
    this->ModelInfo->SetPosition(0.02, 0.16);

    this->Widget->SetInteractor(this->Interactor);
    this->Widget->SetDefaultRenderer(this->PhotoView);
    this->Widget->SetRepresentation(this->Trace);
    this->Observe(this->Widget, vtkCommand::EndInteractionEvent, &ModelerWindow::OnEdit);
    this->Observe(this->Interactor, vtkCommand::KeyPressEvent, &ModelerWindow::OnKey, 1.0f);
    this->Observe(this->Interactor, vtkCommand::CharEvent, &ModelerWindow::OnChar, 1.0f);
    this->Observe(this->Interactor, vtkCommand::DropFilesEvent, &ModelerWindow::OnDrop);
    this->Observe(this->Reconstruction, vtkCommand::ErrorEvent, &ModelerWindow::OnError);
    vtkNew<vtkCallbackCommand> ignore; // the executive repeats the filter's message
    this->Reconstruction->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
    this->Reconstruction->SetNumberOfThreads(this->Options.Threads);

    // §4.2's plane angle α
    this->SliderRep->SetMinimumValue(1);
    this->SliderRep->SetMaximumValue(89);
    this->SliderRep->SetValue(45);
    this->SliderRep->SetTitleText("plane angle (4.2)");
    // normalized display coordinates, but from the model view's origin (VTK 9.1's slider in a
    // renderer that does not start at the window's corner): 0.06–0.44 is 0.56–0.94 of the window
    this->SliderRep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    this->SliderRep->GetPoint1Coordinate()->SetValue(0.06, 0.07);
    this->SliderRep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    this->SliderRep->GetPoint2Coordinate()->SetValue(0.44, 0.07);
    this->SliderRep->SetSliderLength(0.02);
    this->SliderRep->SetTubeWidth(0.005);
    this->SliderRep->SetLabelHeight(0.03);
    this->SliderRep->SetTitleHeight(0.03);
    this->Slider->SetInteractor(this->Interactor);
    this->Slider->SetRepresentation(this->SliderRep);
    this->Slider->SetAnimationModeToJump();
    this->Observe(this->Slider, vtkCommand::EndInteractionEvent, &ModelerWindow::OnSlider);

    this->Interactor->Initialize();
    if (!this->Open(this->Options.Input))
    {
      std::cerr << "monocle-modeler: " << this->Trace->GetStatusText() << "\n";
      return 1;
    }
    this->Widget->On();
    this->Slider->SetCurrentRenderer(this->ModelView);
    this->Slider->On();
    if (!this->Options.Record.empty())
    {
      this->Recorder->SetInteractor(this->Interactor);
      this->Recorder->SetFileName(this->Options.Record.c_str());
      this->Recorder->On();
      this->Recorder->Record();
    }
    this->Window->Render();
    if (!this->Options.Play.empty())
    {
      if (!Exists(this->Options.Play))
      {
        std::cerr << "monocle-modeler: no event log " << this->Options.Play << "\n";
        return 1;
      }
      vtkNew<vtkInteractorEventRecorder> player;
      player->SetInteractor(this->Interactor);
      player->SetFileName(this->Options.Play.c_str());
      player->Play();
      player->Off();
    }
    if (offscreen)
    {
      this->Window->Render();
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(this->Window);
      grab->ReadFrontBufferOff();
      grab->Update();
      vtkNew<vtkPNGWriter> png;
      png->SetFileName(this->Options.Screenshot.c_str());
      png->SetInputConnection(grab->GetOutputPort());
      png->Write();
      std::cerr << "monocle-modeler: " << this->Trace->GetNumberOfCurves() << " curves, model "
                << this->Model->GetNumberOfPolys() << " polygons; " << this->Trace->GetStatusText()
                << "\n";
      return png->GetErrorCode() == 0 ? 0 : 1;
    }
    this->Interactor->Start();
    if (!this->Options.Record.empty())
    {
      this->Recorder->Stop();
    }
    return 0;
  }

private:
  void Observe(vtkObject* object, unsigned long event, void (ModelerWindow::*method)(void*),
    float priority = 0.0f)
  {
    struct Call
    {
      ModelerWindow* Self;
      void (ModelerWindow::*Method)(void*);
      vtkCallbackCommand* Command;
    };
    vtkNew<vtkCallbackCommand> command;
    auto* call = new Call{ this, method, command };
    command->SetClientData(call);
    command->SetClientDataDeleteCallback([](void* c) { delete static_cast<Call*>(c); });
    command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* data)
      {
        auto* c = static_cast<Call*>(client);
        c->Self->Current = c->Command; // the command to abort, for the key handlers
        (c->Self->*(c->Method))(data);
      });
    object->AddObserver(event, command, priority);
    this->Commands.push_back(command);
  }

  /// Opens a photo or a scene (restoring a newer autosave); false with the status saying why.
  bool Open(const std::string& input)
  {
    std::string scene = input, photo;
    this->Restored = false;
    if (!EndsWith(input, ".json"))
    {
      photo = input;
      const auto dot = input.find_last_of('.');
      scene = (dot == std::string::npos ? input : input.substr(0, dot)) + ".monocle.json";
    }
    const std::string autosave = SceneStem(scene) + ".autosave.monocle.json";
    double sceneTime = 0, autosaveTime = 0;
    const bool hasScene = Exists(scene, &sceneTime);
    std::string load = hasScene ? scene : "";
    if (Exists(autosave, &autosaveTime) && (!hasScene || autosaveTime >= sceneTime) &&
      (!hasScene || Text(autosave) != Text(scene)))
    {
      load = autosave; // the last session's unsaved edits
      this->Restored = true;
    }
    if (load.empty() && photo.empty())
    {
      this->Trace->SetStatusText("Cannot open " + scene + ": no such scene file");
      return false;
    }
    // the photo, and the saliency parameters of the scene (its reader checks the photo)
    vtkSmartPointer<vtkImageData> image;
    vtkNew<vtkMonocleSaliency> saliency;
    vtkNew<vtkMonocleSceneReader> reader;
    if (!load.empty())
    {
      this->Errors.clear();
      this->Observe(reader, vtkCommand::ErrorEvent, &ModelerWindow::OnError);
      vtkNew<vtkCallbackCommand> ignore;
      reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
      reader->SetFileName(load.c_str());
      reader->Update();
      if (!this->Errors.empty())
      {
        this->Trace->SetStatusText("Cannot open " + load + ": " + this->Errors);
        return false;
      }
      image = reader->GetPhotoOutput();
      reader->ConfigureSaliency(saliency);
    }
    else
    {
      const std::string problem = vtkMonocleSceneReader::CheckPhotoFile(photo);
      if (!problem.empty()) // VTK's readers crash on a PNG cut short
      {
        this->Trace->SetStatusText("Cannot open " + photo + ": " + problem);
        return false;
      }
      vtkNew<vtkImageReader2Factory> factory;
      vtkSmartPointer<vtkImageReader2> png;
      png.TakeReference(factory->CreateImageReader2(photo.c_str()));
      if (!png)
      {
        this->Trace->SetStatusText(
          "Cannot open " + input + ": not a scene (.json) nor a photo VTK can read");
        return false;
      }
      png->SetFileName(photo.c_str());
      png->Update();
      image = png->GetOutput();
      if (image->GetNumberOfPoints() == 0)
      {
        this->Trace->SetStatusText("Cannot read the photo " + photo + ".");
        return false;
      }
    }
    this->SceneFile = scene;
    this->Autosave = autosave;
    this->PhotoImage = image;
    this->Photo->GetMapper()->SetInputData(image);
    this->Texture->SetInputData(image);
    this->FramePhoto();
    this->Trace->SetStatusText("Computing the saliency of the photo (2.1)...");
    this->Window->Render();
    // §2.1, computed once (the reconstruction keeps its own copy between edits)
    saliency->SetInputData(image);
    saliency->SetNumberOfThreads(this->Options.Threads);
    saliency->Update();
    this->Trace->SetSaliency(saliency->GetOutput());
    const bool ok = load.empty() ? this->Trace->NewScene(photo.c_str(), scene.c_str()) != 0
                                 : this->Trace->LoadScene(load.c_str()) != 0;
    if (!ok)
    {
      return false;
    }
    this->Dirty = this->Restored;
    this->Loaded = load;
    this->FirstModel = true;
    this->Reconstruct();
    this->Trace->SetStatusText(this->Restored
        ? "Restored the unsaved edits of the last session from " + autosave +
          " (Ctrl+S saves them). Press h for help."
        : "Opened " + (load.empty() ? photo : load) + ". Press h for help.");
    this->UpdateTitle();
    return true;
  }

  void FramePhoto()
  {
    int dims[3];
    this->PhotoImage->GetDimensions(dims);
    const int* size = this->Window->GetSize();
    const double viewAspect = (0.5 * size[0]) / std::max(1, size[1]);
    const double photoAspect = double(dims[0]) / std::max(1, dims[1]);
    vtkCamera* camera = this->PhotoView->GetActiveCamera();
    const double cx = 0.5 * (dims[0] - 1), cy = 0.5 * (dims[1] - 1);
    camera->SetFocalPoint(cx, cy, 0);
    camera->SetPosition(cx, cy, 1000);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(photoAspect > viewAspect ? 0.5 * dims[0] / viewAspect : 0.5 * dims[1]);
    this->PhotoView->ResetCameraClippingRange();
  }

  void UpdateTitle()
  {
    const std::string name = this->SceneFile.substr(this->SceneFile.find_last_of('/') + 1);
    this->Window->SetWindowName(("Monocle Modeler - " + name + (this->Dirty ? " *" : "")).c_str());
    this->Title->SetInput(("3-D model  " + name + (this->Dirty ? " (unsaved)" : "") +
      "\ndrag: turn, wheel: zoom; Ctrl+S save, Ctrl+E export")
                            .c_str());
  }

  /// The scene as edited → autosave (once edited) → the model.
  void Reconstruct()
  {
    if (this->Dirty && !this->Trace->SaveScene(this->Autosave.c_str()))
    {
      this->ModelInfo->SetInput(this->Trace->GetStatusText());
      return;
    }
    const std::string file = this->Dirty ? this->Autosave : this->Loaded;
    if (file.empty())
    {
      this->Model->Initialize();
      this->ModelActor->SetVisibility(0);
      this->ModelInfo->SetInput("No model yet: click edges on the photo and label them\n"
                                "(h shows the keys).");
      return;
    }
    this->Errors.clear();
    this->Reconstruction->SetFileName(file.c_str());
    this->Reconstruction->Modified();
    const auto start = std::chrono::steady_clock::now();
    const bool ok = this->Reconstruction->GetExecutive()->Update() == 1 && this->Errors.empty();
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (ok)
    {
      this->Model->ShallowCopy(this->Reconstruction->GetModelOutput());
      char info[160];
      std::snprintf(info, sizeof(info), "%lld polygons from %d curves",
        static_cast<long long>(this->Model->GetNumberOfPolys()), this->Trace->GetNumberOfCurves());
      if (this->Options.Screenshot.empty()) // a screenshot stays the same from run to run
      {
        std::snprintf(info + std::strlen(info), sizeof(info) - std::strlen(info), ", %.0f ms", ms);
      }
      this->ModelInfo->SetInput(info);
      double bounds[6];
      this->Model->GetBounds(bounds);
      if (this->FirstModel)
      {
        this->ModelView->ResetCamera();
        this->ModelView->GetActiveCamera()->Azimuth(30);
        this->ModelView->GetActiveCamera()->Elevation(15);
        this->ModelView->GetActiveCamera()->OrthogonalizeViewUp();
        this->ModelView->ResetCamera();
        this->FirstModel = false;
      }
      else if (Elsewhere(bounds, this->ModelBounds))
      {
        // the model moved out of the view or changed size by far (a first model of a few
        // polygons, then the real one): frame it again, keeping the person's view direction
        this->ModelView->ResetCamera();
      }
      std::copy(bounds, bounds + 6, this->ModelBounds);
    }
    else
    {
      this->Model->Initialize();
      std::string message = this->Errors;
      const auto colon = message.find(": ");
      if (message.rfind("vtkMonocleSceneReconstruction", 0) == 0 && colon != std::string::npos)
      {
        message = message.substr(colon + 2);
      }
      this->ModelInfo->SetInput(("No model yet:\n" + Wrap(message, 70)).c_str());
    }
    this->ModelActor->SetVisibility(ok ? 1 : 0);
    this->SliderRep->SetValue(this->Trace->GetPlaneAngle() > 0 ? this->Trace->GetPlaneAngle() : 45);
  }

  static std::string Wrap(const std::string& text, std::size_t width)
  {
    std::string out, line;
    std::istringstream words(text);
    std::string word;
    while (words >> word)
    {
      if (!line.empty() && line.size() + 1 + word.size() > width)
      {
        out += line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    return out + line;
  }

  void OnEdit(void*)
  {
    this->Dirty = true;
    this->Reconstruct();
    this->UpdateTitle();
    this->Window->Render();
  }

  void OnError(void* data)
  {
    this->Errors += (this->Errors.empty() ? "" : "\n") +
      vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data));
  }

  void OnSlider(void*)
  {
    const double value = std::round(this->SliderRep->GetValue() * 10) / 10;
    if (this->Trace->SetPlaneAngle(value))
    {
      this->OnEdit(nullptr);
    }
  }

  void OnKey(void*)
  {
    if (!this->Interactor->GetControlKey() || !this->Interactor->GetKeySym())
    {
      return;
    }
    const std::string key = this->Interactor->GetKeySym();
    if (key == "s" || key == "S")
    {
      if (this->Trace->SaveScene(this->SceneFile.c_str()))
      {
        ::unlink(this->Autosave.c_str());
        this->Dirty = false;
        this->Loaded = this->SceneFile;
        this->Trace->SetStatusText("Saved " + this->SceneFile + ".");
      }
    }
    else if (key == "e" || key == "E")
    {
      this->Export();
    }
    else
    {
      return;
    }
    this->UpdateTitle();
    this->Window->Render();
    this->Current->SetAbortFlag(1);
  }

  void Export()
  {
    if (this->Model->GetNumberOfPolys() == 0)
    {
      this->Trace->SetStatusText("Nothing to export: no model yet.");
      return;
    }
    std::string written;
    for (const char* extension : { ".gltf", ".obj", ".ply" })
    {
      const std::string path = SceneStem(this->SceneFile) + extension;
      vtkNew<vtkMonocleModelWriter> writer;
      writer->SetFileName(path.c_str());
      writer->SetInputData(this->Model);
      writer->SetTextureData(this->PhotoImage);
      writer->SetTextureFileName(this->Reconstruction->GetSceneReader()->GetPhotoFileName());
      writer->SetComment("made by Monocle");
      if (writer->Write() != 1)
      {
        this->Trace->SetStatusText("Export to " + path + " failed.");
        return;
      }
      written += (written.empty() ? "" : ", ") + path.substr(path.find_last_of('/') + 1);
    }
    this->Trace->SetStatusText("Exported " + written + ".");
  }

  void OnChar(void*)
  {
    // VTK's styles quit on `e` too: only `q` quits here (the autosave keeps the work)
    const char code = this->Interactor->GetKeyCode();
    if (code == 'e' || code == 'E')
    {
      this->Current->SetAbortFlag(1);
    }
  }

  void OnDrop(void* data)
  {
    auto* files = static_cast<vtkStringArray*>(data);
    if (files && files->GetNumberOfValues() > 0)
    {
      if (!this->Open(files->GetValue(0)))
      {
        this->Window->Render();
      }
      this->Window->Render();
    }
  }

  ModelerWindowOptions Options;
  std::string SceneFile, Autosave, Loaded, Errors;
  bool Dirty = false, Restored = false, FirstModel = true;
  double ModelBounds[6] = { 0, -1, 0, -1, 0, -1 }; // the last model's, to see when it moved away
  // true when box a is disjoint from box b or its diagonal is over 3 times larger or smaller
  static bool Elsewhere(const double a[6], const double b[6])
  {
    double da = 0, db = 0;
    bool apart = false;
    for (int k = 0; k < 3; ++k)
    {
      da += (a[2 * k + 1] - a[2 * k]) * (a[2 * k + 1] - a[2 * k]);
      db += (b[2 * k + 1] - b[2 * k]) * (b[2 * k + 1] - b[2 * k]);
      apart = apart || a[2 * k] > b[2 * k + 1] || b[2 * k] > a[2 * k + 1];
    }
    return apart || da > 9 * db || db > 9 * da;
  }
  vtkSmartPointer<vtkImageData> PhotoImage;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkRenderer> PhotoView, ModelView;
  vtkNew<vtkImageActor> Photo;
  vtkNew<vtkMonocleTraceWidget> Widget;
  vtkNew<vtkMonocleTraceRepresentation> Trace;
  vtkNew<vtkMonocleSceneReconstruction> Reconstruction;
  vtkNew<vtkPolyData> Model;
  vtkNew<vtkPolyDataMapper> ModelMapper;
  vtkNew<vtkActor> ModelActor;
  vtkNew<vtkTexture> Texture;
  vtkNew<vtkTextActor> ModelInfo, Title;
  vtkNew<vtkSliderWidget> Slider;
  vtkNew<vtkSliderRepresentation2D> SliderRep;
  vtkNew<vtkInteractorEventRecorder> Recorder;
  std::vector<vtkSmartPointer<vtkCallbackCommand>> Commands;
  vtkCallbackCommand* Current = nullptr;
};
} // namespace

int RunModelerWindow(const ModelerWindowOptions& options)
{
  ModelerWindow window(options);
  return window.Run();
}
