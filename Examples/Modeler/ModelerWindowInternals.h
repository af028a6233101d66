// SPDX-License-Identifier: BSD-3-Clause
// The Modeler window's class, shared by its sources (private to Examples/Modeler):
//   ModelerWindow.cxx       opening, the event loop, saving and exporting, the public functions
//   ModelerWindowModel.cxx  the model view: reconstruction, framing, which frames draw it
//   ModelerWindowKeys.cxx   the window's keys and its help
//   ModelerWindowFrame.cxx  the render window copying views in part, the cached photo
#ifndef ModelerWindowInternals_h
#define ModelerWindowInternals_h

#include "ModelerWindow.h"
#include "ModelerWindowFrame.h"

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
#include "vtkUnsignedCharArray.h"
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

namespace modeler
{
inline bool Exists(const std::string& path, double* mtime = nullptr)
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

inline std::string Text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// SCENE.monocle.json → SCENE (the stem of the autosave and of the exports)
inline std::string SceneStem(const std::string& scene)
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
inline const WindowKey WindowKeys[] = {
  { WindowAct::Save, "s S", true, "Ctrl+S", "save the scene" },
  { WindowAct::Export, "e E", true, "Ctrl+E", "export .gltf .obj .ply" },
  { WindowAct::Frame, "r", false, "r", "frame the model again" },
  { WindowAct::Quit, "q", false, "q", "quit (edits are autosaved)" },
  { WindowAct::None, "", false, "drag", "turn model (Shift: pan)" },
  { WindowAct::None, "", false, "wheel", "zoom the view under it" },
  { WindowAct::None, "", false, "middle", "drag: pan the view" },
  { WindowAct::None, "", false, "slider", "plane angle (4.2)" },
};

inline bool HasSym(const char* syms, const std::string& key)
{
  return (std::string(" ") + syms + " ").find(" " + key + " ") != std::string::npos;
}

inline std::string WindowHelp()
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

inline std::string BaseName(const std::string& path)
{
  return path.substr(path.find_last_of('/') + 1);
}

/// A message on one line (a scene's reader may give several), without VTK class names.
inline std::string OneLine(const std::string& text)
{
  std::string out = vtkMonocleSceneReconstruction::PlainMessage(text);
  for (char& c : out)
  {
    c = c == '\n' ? ';' : c;
  }
  return out;
}
} // namespace modeler

class ModelerWindow
{
public:
  explicit ModelerWindow(const ModelerWindowOptions& options)
    : Options(options)
  {
  }

  int Run();

  vtkRenderWindowInteractor* GetInteractor() { return this->Interactor; }
  int GetModelFrames() const { return this->ModelFrames; }
  int GetPartialFrames() const { return modeler::GetPartialFrames(this->Window); }
  void SetCopyInPart(bool on) { modeler::SetCopyInPart(this->Window, on); }
  int GetPhotoCopies() const { return modeler::GetCachedPhotoCopies(this->CachedPhoto); }
  const std::string& GetError() const { return this->OpenError; }

  /// Everything but the event loop: false (and the error printed) when the input cannot open.
  bool Setup();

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
  bool Open(const std::string& input);
  /// The photo file `photo` (given as `input`) read; nullptr with the status saying why.
  vtkSmartPointer<vtkImageData> ReadPhoto(const std::string& input, const std::string& photo);

  void FramePhoto();

  void UpdateTitle();

  /// The scene as edited → autosave (once edited) → the model.
  void Reconstruct();

  static std::string Wrap(const std::string& text, std::size_t width);

  void OnEdit(void*);

  void OnWarning(void* data);

  void OnError(void* data);

  void OnSlider(void*);

  void Export();

  void Save();

  /// A key the trace widget did not use: the window's (WindowKeys), or "h shows the keys".
  void OnChar(void*);

  /// The latest modification time of what the model view shows.
  vtkMTimeType ModelViewTime();

  /// An Expose: the next frame copies the whole window to the screen (ModelerWindowFrame.h).
  void OnExpose(void*) { modeler::CopyWholeNextFrame(this->Window); }

  /// Draws the model view only when something in it changed (see the top of this file).
  void OnRenderStart(void*);

  /// After a frame that drew the model view: what it showed, with what the render itself
  /// modified (the camera's clipping range, the renderer's aspect).
  void OnRenderEnd(void*);

  /// The camera as the window last framed it (position, focal point, view up, angle).
  std::array<double, 10> CameraState();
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

  void OnDrop(void* data);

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
  static bool Elsewhere(const double a[6], const double b[6]);
  vtkSmartPointer<vtkImageData> PhotoImage;
  vtkSmartPointer<vtkRenderWindow> Window =
    vtkSmartPointer<vtkRenderWindow>::Take(modeler::NewModelerRenderWindow());
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<modeler::MonocleStyle> Style;
  vtkNew<vtkRenderer> PhotoView, ModelView;
  vtkNew<vtkImageActor> Photo;
  vtkSmartPointer<vtkProp> CachedPhoto =
    vtkSmartPointer<vtkProp>::Take(modeler::NewCachedPhoto(this->Photo));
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

#endif
