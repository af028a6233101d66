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
// (§4.1.2's ellipse sign); `q` quits (the autosave keeps the work; with unsaved edits the
// first `q` says where they are kept, the second quits), `r` frames the model again.
//
// Keys: only Monocle's act — the widget's key table (vtkMonocleTraceWidget) and the window's
// (WindowKeys below), both listed by the help (`h`, drawn over the model view so that the photo
// stays visible); VTK's interactor-style keys (3 stereo, e exit, w/s wireframe, p pick, f fly,
// r reset, …) are switched off; any other key says "h shows the keys".
//
// Frames: a frame draws the model view only when something in it changed (its camera, the
// model, its texts, the slider); a hover over the photo redraws the photo view alone (VTK 9.1
// keeps the other view's pixels in its render framebuffer).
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
#include "vtkIdList.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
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
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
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

/// Trackball camera without VTK's keys (3 stereo, e exit, w wireframe, r reset, …): the window
/// acts only on Monocle's keys.
class MonocleStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static MonocleStyle* New();
  vtkTypeMacro(MonocleStyle, vtkInteractorStyleTrackballCamera);
  void OnChar() override {}
  void OnKeyPress() override {}
  void OnKeyRelease() override {}
};
vtkStandardNewMacro(MonocleStyle);

/// The window's own keys (the widget's are vtkMonocleTraceWidget's table); mouse rows have no
/// key symbols and are listed in the help only.
enum class WindowAct
{
  Save,
  Export,
  Frame,
  Quit,
  None
};
struct WindowKey
{
  WindowAct Action;
  const char* Syms;
  bool Control;
  const char* Name;
  const char* Help;
};
const WindowKey WindowKeys[] = {
  { WindowAct::Save, "s S", true, "Ctrl+S", "save the scene" },
  { WindowAct::Export, "e E", true, "Ctrl+E", "export .gltf .obj .ply" },
  { WindowAct::Frame, "r", false, "r", "frame the model again" },
  { WindowAct::Quit, "q", false, "q", "quit (edits are autosaved)" },
  { WindowAct::None, "", false, "drag", "turn model (Shift: pan)" },
  { WindowAct::None, "", false, "wheel", "zoom the view under it" },
  { WindowAct::None, "", false, "middle", "drag: pan the view" },
  { WindowAct::None, "", false, "slider", "plane angle (4.2)" },
};

bool HasSym(const char* syms, const std::string& key)
{
  return (std::string(" ") + syms + " ").find(" " + key + " ") != std::string::npos;
}

std::string WindowHelp()
{
  std::string text = vtkMonocleTraceRepresentation::GetHelpText();
  text += "\nWindow:\n";
  std::vector<std::string> cells;
  for (const WindowKey& k : WindowKeys)
  {
    std::string cell = k.Name;
    cell.resize(std::max<std::size_t>(cell.size() + 1, 10), ' ');
    cells.push_back(cell + k.Help);
  }
  for (std::size_t i = 0; i < cells.size(); i += 2)
  {
    std::string line = "  " + cells[i];
    if (i + 1 < cells.size())
    {
      line.resize(std::max<std::size_t>(line.size() + 1, 38), ' ');
      line += cells[i + 1];
    }
    text += line + (i + 2 < cells.size() ? "\n" : "");
  }
  return text;
}

std::string BaseName(const std::string& path)
{
  return path.substr(path.find_last_of('/') + 1);
}

/// A message on one line (a scene's reader may give several), without VTK class names.
std::string OneLine(const std::string& text)
{
  std::string out = vtkMonocleSceneReconstruction::PlainMessage(text);
  for (char& c : out)
  {
    c = c == '\n' ? ';' : c;
  }
  return out;
}
} // namespace

class ModelerWindow
{
public:
  explicit ModelerWindow(const ModelerWindowOptions& options)
    : Options(options)
  {
  }

  int Run()
  {
    if (!this->Setup())
    {
      return 1;
    }
    const bool offscreen = !this->Options.Screenshot.empty();
    if (!this->Options.Record.empty())
    {
      this->Recorder->SetInteractor(this->Interactor);
      this->Recorder->SetFileName(this->Options.Record.c_str());
      this->Recorder->On();
      this->Recorder->Record();
    }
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
      std::string status = this->Trace->GetStatusText();
      std::replace(status.begin(), status.end(), '\n', ' ');
      std::cerr << "monocle-modeler: " << this->Trace->GetNumberOfCurves() << " curves, model "
                << this->Model->GetNumberOfPolys() << " polygons; " << status << "\n"
                << "monocle-modeler: model " << (this->ModelInView() ? "in view" : "not in view")
                << ", stereo " << (this->Window->GetStereoRender() ? "on" : "off") << ", style "
                << this->Interactor->GetInteractorStyle()->GetClassName() << ", "
                << this->Trace->GetNumberOfFailedCurves() << " curves marked failed, help "
                << (this->Trace->GetHelpVisibility() ? "shown" : "hidden") << ", " << this->Frames
                << " frames, the model view drawn in " << this->ModelFrames << ", camera distance "
                << std::fixed << std::setprecision(3)
                << this->ModelView->GetActiveCamera()->GetDistance() << "\n"
                << "monocle-modeler: model info: " << this->ModelInfo->GetInput() << "\n";
      return png->GetErrorCode() == 0 ? 0 : 1;
    }
    this->Interactor->Start();
    if (!this->Options.Record.empty())
    {
      this->Recorder->Stop();
    }
    if (this->Dirty)
    {
      std::cerr << "monocle-modeler: the unsaved edits are kept in " << this->Autosave
                << "; opening " << this->SceneFile
                << " again restores them (Ctrl+S there saves them into the scene)\n";
    }
    return 0;
  }

  vtkRenderWindowInteractor* GetInteractor() { return this->Interactor; }
  int GetModelFrames() const { return this->ModelFrames; }
  const std::string& GetError() const { return this->OpenError; }

  /// Everything but the event loop: false (and the error printed) when the input cannot open.
  bool Setup()
  {
    this->Window->SetSize(this->Options.Width, this->Options.Height);
    this->Window->SetWindowName("Monocle Modeler");
    this->Window->SetMultiSamples(0);
    const bool offscreen = !this->Options.Screenshot.empty() || this->Options.Offscreen;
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
      text->GetTextProperty()->SetBackgroundColor(0, 0, 0);
      text->GetTextProperty()->SetBackgroundOpacity(0.45);
      text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      this->ModelView->AddViewProp(text);
    }
    this->Title->SetPosition(0.02, 0.97);
    this->Title->GetTextProperty()->SetVerticalJustificationToTop();
    this->ModelInfo->SetPosition(0.02, 0.16);
    // the help over the model view, not over the photo being traced
    this->Trace->SetShownHelpText(WindowHelp());
    this->Trace->SetHelpRenderer(this->ModelView);

    this->Widget->SetInteractor(this->Interactor);
    this->Widget->SetDefaultRenderer(this->PhotoView);
    this->Widget->SetRepresentation(this->Trace);
    this->Observe(this->Widget, vtkCommand::EndInteractionEvent, &ModelerWindow::OnEdit);
    // after the widgets (0.5): a key the trace widget used does not come here
    this->Observe(this->Interactor, vtkCommand::CharEvent, &ModelerWindow::OnChar, 0.25f);
    this->Observe(this->Window, vtkCommand::StartEvent, &ModelerWindow::OnRenderStart);
    this->Observe(this->Window, vtkCommand::EndEvent, &ModelerWindow::OnRenderEnd);
    this->Reconstruction->KeepPartialModelOn();
    this->Observe(this->Interactor, vtkCommand::DropFilesEvent, &ModelerWindow::OnDrop);
    this->Observe(this->Reconstruction, vtkCommand::ErrorEvent, &ModelerWindow::OnError);
    vtkNew<vtkCallbackCommand> ignore; // the executive repeats the filter's message
    this->Reconstruction->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
    // warnings (what is left out, a click the tracer refused) are said in the window
    this->Observe(this->Reconstruction, vtkCommand::WarningEvent, &ModelerWindow::OnWarning);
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
      this->OpenError = OneLine(this->Trace->GetStatusText());
      std::cerr << "monocle-modeler: " << this->OpenError << "\n";
      return false;
    }
    this->Widget->On();
    this->Slider->SetCurrentRenderer(this->ModelView);
    this->Slider->On();
    this->Window->Render();
    return true;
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
      this->Trace->SetStatusText("Cannot open " + scene +
        ": no such scene file. Open a photo (PNG, JPEG) to start a new scene beside it.");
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
        const std::string why = OneLine(this->Errors);
        this->Trace->SetStatusText("Cannot open " + load + ": " + why +
          (why.find("photo.path") != std::string::npos
              ? ". Put the photo there, or fix photo.path in the scene file."
              : ". Fix the scene file (docs/scene-format.md), or open its photo to start again."));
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
        this->Trace->SetStatusText(
          "Cannot open " + photo + ": " + problem + ". Give a PNG or JPEG photo, or a scene.");
        return false;
      }
      vtkNew<vtkImageReader2Factory> factory;
      vtkSmartPointer<vtkImageReader2> png;
      png.TakeReference(factory->CreateImageReader2(photo.c_str()));
      if (!png)
      {
        this->Trace->SetStatusText("Cannot open " + input +
          ": not a scene (.json) nor a photo VTK can read. Give a PNG or JPEG photo, or a scene.");
        return false;
      }
      png->SetFileName(photo.c_str());
      png->Update();
      image = png->GetOutput();
      if (image->GetNumberOfPoints() == 0)
      {
        this->Trace->SetStatusText(
          "Cannot read the photo " + photo + ". Give a PNG or JPEG photo, or a scene.");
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
      this->Trace->SetStatusText(
        std::string(this->Trace->GetStatusText()) + ". Fix the scene file, or open its photo.");
      return false;
    }
    this->Dirty = this->Restored;
    this->QuitAsked = false;
    this->Loaded = load;
    this->FirstModel = true;
    this->Reconstruct();
    this->Trace->SetStatusText(this->Restored
        ? "Restored the unsaved edits of the last session from " +
          autosave.substr(autosave.find_last_of('/') + 1) +
          " (Ctrl+S saves them). Press h for help."
        : "Opened " + BaseName(load.empty() ? photo : load) + ". Press h for help.");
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
      "\ndrag: turn, wheel: zoom, r: frame; h: all keys")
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
    this->Warnings.clear();
    this->Reconstruction->SetFileName(file.c_str());
    this->Reconstruction->Modified();
    const auto start = std::chrono::steady_clock::now();
    const bool ok = this->Reconstruction->GetExecutive()->Update() == 1 && this->Errors.empty();
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const int height = this->PhotoImage ? this->PhotoImage->GetDimensions()[1] : 0;
    vtkNew<vtkIdList> failed;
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
      std::string text = info;
      // what could not be built stays out of the model, its curves red on the photo
      for (int i = 0; i < this->Reconstruction->GetNumberOfOmissions(); ++i)
      {
        vtkNew<vtkIdList> ids;
        this->Reconstruction->GetOmissionCurveIds(i, ids);
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          failed->InsertUniqueId(ids->GetId(k));
        }
        std::string message = vtkMonocleTraceRepresentation::SceneFrameText(
          this->Reconstruction->GetOmissionMessage(i), height);
        message[0] = char(std::toupper(message[0]));
        text += "\n" + Wrap("Left out (red on the photo): " + message, 70);
      }
      for (const std::string& w : this->Warnings)
      {
        if (w.find("left out of the model") == std::string::npos)
        {
          text += "\n" +
            Wrap("Note: " +
                vtkMonocleTraceRepresentation::SceneFrameText(
                  vtkMonocleSceneReconstruction::PlainMessage(w), height),
              70);
        }
      }
      this->ModelInfo->SetInput(text.c_str());
      this->ModelActor->SetVisibility(1); // before framing: ResetCamera frames visible props
      double bounds[6];
      this->Model->GetBounds(bounds);
      if (this->FirstModel)
      {
        this->ModelView->ResetCamera(bounds);
        this->ModelView->GetActiveCamera()->Azimuth(30);
        this->ModelView->GetActiveCamera()->Elevation(15);
        this->ModelView->GetActiveCamera()->OrthogonalizeViewUp();
        this->ModelView->ResetCamera(bounds);
        this->FirstModel = false;
      }
      else if (Elsewhere(bounds, this->ModelBounds) ||
        (this->CameraAsFramed() ? !this->ModelInView() : !this->ModelInView(true)))
      {
        // the model left the view or changed size by far (a first model of a few polygons, then
        // the real one; a new plane angle): frame it again, keeping the person's view direction.
        // A view the person zoomed or panned is left alone while some of the model is in it.
        this->ModelView->ResetCamera(bounds);
      }
      this->RememberFraming();
      std::copy(bounds, bounds + 6, this->ModelBounds);
    }
    else
    {
      this->Model->Initialize();
      const std::string message = vtkMonocleTraceRepresentation::SceneFrameText(
        vtkMonocleSceneReconstruction::PlainMessage(this->Errors), height);
      this->ModelInfo->SetInput(("No model yet:\n" + Wrap(message, 70)).c_str());
    }
    this->Trace->SetFailedCurveIds(failed);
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

  void OnWarning(void* data)
  {
    this->Warnings.push_back(
      vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data)));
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

  void Save()
  {
    if (this->Trace->SaveScene(this->SceneFile.c_str()))
    {
      ::unlink(this->Autosave.c_str());
      this->Dirty = false;
      this->Loaded = this->SceneFile;
      this->Trace->SetStatusText("Saved " + this->SceneFile + ".");
    }
  }

  /// A key the trace widget did not use: the window's (WindowKeys), or "h shows the keys".
  void OnChar(void*)
  {
    const char* sym = this->Interactor->GetKeySym();
    const std::string key = sym ? sym : "";
    const bool control = this->Interactor->GetControlKey() != 0;
    for (const char* modifier : { "Shift", "Control", "Alt", "Meta", "Super", "Caps_Lock",
           "Num_Lock", "ISO_", "Hyper", "Mode_switch" })
    {
      if (key.empty() || key.rfind(modifier, 0) == 0)
      {
        return; // a modifier alone is no key
      }
    }
    this->Current->SetAbortFlag(1);
    WindowAct act = WindowAct::None;
    for (const WindowKey& k : WindowKeys)
    {
      if (*k.Syms && k.Control == control && HasSym(k.Syms, key))
      {
        act = k.Action;
      }
    }
    if (act != WindowAct::Quit)
    {
      this->QuitAsked = false;
    }
    switch (act)
    {
      case WindowAct::Save:
        this->Save();
        break;
      case WindowAct::Export:
        this->Export();
        break;
      case WindowAct::Frame:
        if (this->ModelActor->GetVisibility())
        {
          this->ModelView->ResetCamera(this->ModelBounds);
          this->RememberFraming();
          this->Trace->SetStatusText("The model is framed again.");
        }
        else
        {
          this->Trace->SetStatusText("No model to frame yet.");
        }
        break;
      case WindowAct::Quit:
        if (this->Dirty && !this->QuitAsked)
        {
          this->QuitAsked = true;
          this->Trace->SetStatusText("Unsaved edits: they are kept in " + this->Autosave +
            " and come back when the scene is opened again. Press q again to quit, Ctrl+S to "
            "save first.");
          break;
        }
        this->Interactor->TerminateApp();
        return;
      case WindowAct::None:
      {
        const std::string shown = (control ? "Ctrl+" : "") + key;
        this->Trace->SetStatusText("The key " + shown + " does nothing here: h shows the keys.");
        break;
      }
    }
    this->UpdateTitle();
    this->Window->Render();
  }

  /// The latest modification time of what the model view shows.
  vtkMTimeType ModelViewTime()
  {
    vtkMTimeType t = this->ModelView->GetMTime();
    for (vtkObject* o : std::initializer_list<vtkObject*>{ this->ModelView->GetActiveCamera(),
           this->ModelActor, this->ModelActor->GetProperty(), this->Model, this->Texture,
           this->ModelInfo, this->Title, this->SliderRep })
    {
      t = std::max(t, o->GetMTime());
    }
    return t;
  }

  /// Draws the model view only when something in it changed (see the top of this file).
  void OnRenderStart(void*)
  {
    ++this->Frames;
    const int* size = this->Window->GetSize();
    const int help = this->Trace->GetHelpVisibility() ? 1 : 0;
    const bool draw = this->ModelFrames == 0 || this->ModelViewTime() != this->ModelDrawn ||
      size[0] != this->DrawnSize[0] || size[1] != this->DrawnSize[1] || help != this->DrawnHelp;
    this->ModelView->SetDraw(draw ? 1 : 0);
    if (!draw)
    {
      this->ModelDrawn = this->ModelViewTime(); // SetDraw itself modified the renderer
    }
    else
    {
      this->DrawnSize[0] = size[0];
      this->DrawnSize[1] = size[1];
      this->DrawnHelp = help;
      ++this->ModelFrames;
    }
  }

  /// After a frame that drew the model view: what it showed, with what the render itself
  /// modified (the camera's clipping range, the renderer's aspect).
  void OnRenderEnd(void*)
  {
    if (this->ModelView->GetDraw())
    {
      this->ModelDrawn = this->ModelViewTime();
    }
  }

  /// The camera as the window last framed it (position, focal point, view up, angle).
  std::array<double, 10> CameraState()
  {
    vtkCamera* c = this->ModelView->GetActiveCamera();
    std::array<double, 10> s;
    c->GetPosition(s.data());
    c->GetFocalPoint(s.data() + 3);
    c->GetViewUp(s.data() + 6);
    s[9] = c->GetViewAngle();
    return s;
  }
  void RememberFraming() { this->Framed = this->CameraState(); }
  /// false once the person turned, zoomed or panned the model view since the window framed it
  bool CameraAsFramed() { return this->CameraState() == this->Framed; }

  /// Every corner of the model's box inside the model view (`any`: some of the box's centre
  /// and corners).
  bool ModelInView(bool any = false)
  {
    if (!this->ModelActor->GetVisibility() || this->Model->GetNumberOfPoints() == 0)
    {
      return false;
    }
    double b[6];
    this->Model->GetBounds(b);
    int inside = 0;
    for (int corner = 0; corner < 9; ++corner)
    {
      const bool centre = corner == 8;
      this->ModelView->SetWorldPoint(centre ? 0.5 * (b[0] + b[1]) : b[corner & 1 ? 1 : 0],
        centre ? 0.5 * (b[2] + b[3]) : b[corner & 2 ? 3 : 2],
        centre ? 0.5 * (b[4] + b[5]) : b[corner & 4 ? 5 : 4], 1.0);
      this->ModelView->WorldToView();
      double v[3];
      this->ModelView->GetViewPoint(v);
      inside += std::fabs(v[0]) <= 1.0 && std::fabs(v[1]) <= 1.0 ? 1 : 0;
    }
    return any ? inside > 0 : inside == 9;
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
  bool Dirty = false, Restored = false, FirstModel = true, QuitAsked = false;
  std::string OpenError;
  std::vector<std::string> Warnings;
  int ModelFrames = 0, DrawnHelp = 0, Frames = 0;
  int DrawnSize[2] = { 0, 0 };
  vtkMTimeType ModelDrawn = 0;
  std::array<double, 10> Framed{};                 // the model view's camera as last framed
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
  vtkNew<MonocleStyle> Style;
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

int RunModelerWindow(const ModelerWindowOptions& options)
{
  ModelerWindow window(options);
  return window.Run();
}

ModelerWindow* OpenModelerWindow(const ModelerWindowOptions& options, std::string* error)
{
  auto* window = new ModelerWindow(options);
  if (!window->Setup())
  {
    if (error)
    {
      *error = window->GetError();
    }
    delete window;
    return nullptr;
  }
  return window;
}

void CloseModelerWindow(ModelerWindow* window)
{
  delete window;
}

vtkRenderWindowInteractor* GetModelerWindowInteractor(ModelerWindow* window)
{
  return window ? window->GetInteractor() : nullptr;
}

int GetModelerWindowModelFrames(ModelerWindow* window)
{
  return window ? window->GetModelFrames() : 0;
}

std::string GetModelerWindowHelp()
{
  return WindowHelp();
}

std::string GetModelerWindowKeyTable()
{
  std::string table;
  for (int i = 0; i < vtkMonocleTraceWidget::GetNumberOfKeys(); ++i)
  {
    table += std::string(vtkMonocleTraceWidget::GetKeySyms(i)) + "\t" +
      (vtkMonocleTraceWidget::GetKeyControl(i) ? "ctrl" : "-") + "\t" +
      vtkMonocleTraceWidget::GetKeyName(i) + "\n";
  }
  for (const WindowKey& k : WindowKeys)
  {
    if (*k.Syms)
    {
      table += std::string(k.Syms) + "\t" + (k.Control ? "ctrl" : "-") + "\t" + k.Name + "\n";
    }
  }
  return table;
}
