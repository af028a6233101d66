// SPDX-License-Identifier: BSD-3-Clause
// monocle-modeler SCENE.json --export MODEL.gltf|.obj|.ply|.vtp [--export …]
//                 [--screenshot VIEW.png] [--view original|orbit] [--look textured|clay]
//                 [--size WxH] [--threads N] [--quiet] [--verbose]
// monocle-modeler PHOTO_OR_SCENE [--size WxH] [--threads N]
//                 [--play LOG] [--record LOG] [--window-screenshot WINDOW.png]
//
// Without --export and --screenshot: the Modeler window (ModelerWindow.cxx) — the photo with
// the tracing widget beside the model, rebuilt after every edit, autosaved. --play replays an
// event log (vtkInteractorEventRecorder) after loading, --record writes one of the session,
// --window-screenshot saves the window (offscreen) and exits: for tests and documentation.
// --keys prints the window's key table (every key it acts on), --keys-help the help it shows.
//
// The main job, headless: the scene file (docs/scene-format.md) drives the whole pipeline —
// saliency (§2.1) → tracing of the clicks (§2.2–2.3) → NURBS curves (§3) → generalized
// cylinders (§4.1) and/or bilaterally symmetric surfaces (§4.2) — and the textured model is
// written in every format asked for:
//   .gltf  one self-contained glTF 2.0 file, texture embedded, linear filtering
//   .obj   OBJ + MTL + PNG (the texture, MODEL-texture.png)
//   .ply   binary PLY with texture coordinates, the texture MODEL-texture.png named in a header
//   comment
//          ("comment TextureFile MODEL-texture.png", the convention MeshLab reads)
//   .vtp   VTK XML polydata (all arrays), the texture MODEL-texture.png beside it
// --screenshot renders the model (original: from the photo's viewpoint, over the dimmed photo;
// orbit: turned 35° about the vertical and 20° about the horizontal axis) at the photo's size or
// --size; --look clay draws the bare shape instead (lit, untextured, no photo behind it: the
// geometry alone, also for photos whose pixels may not be published); it needs an X display (on
// a server: xvfb-run). A progress bar is drawn on a terminal,
// --verbose adds per-stage timings, --quiet prints only errors. Exit status 0 on success, 1 with
// a message naming the stage on any error, 2 for a wrong command line. The same scene gives
// byte-identical model files.
#include "ModelerWindow.h"

#include "vtkMonocleModelWriter.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleTraceRepresentation.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageProperty.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkWindowToImageFilter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
int Usage(const std::string& why)
{
  std::cerr << "monocle-modeler: " << why << "\n"
            << "usage: monocle-modeler SCENE.json --export MODEL.gltf|.obj|.ply|.vtp [--export …]\n"
               "       [--screenshot VIEW.png] [--view original|orbit] [--look textured|clay]\n"
               "       [--size WxH] [--threads N] [--quiet] [--verbose]\n"
               "   or: monocle-modeler PHOTO_OR_SCENE [--size WxH] [--threads N]\n"
               "       [--play LOG] [--record LOG] [--window-screenshot WINDOW.png]\n"
               "       (the Modeler window: press h in it for the keys)\n"
               "   or: monocle-modeler --keys | --keys-help   (the window's key table, its help)\n";
  return 2;
}

std::string BaseName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Collects a filter's errors (instead of VTK's output window) and draws the progress bar.
struct Monitor
{
  bool Bar = false;
  bool Quiet = false;
  std::string Stage;
  std::string Errors;
  std::vector<std::string> Warnings;
  // the photo's height once the scene is read (0 before): messages give points y down, as the
  // scene file does (the tracer's are y up)
  std::function<int()> PhotoHeight;

  std::string Person(const std::string& text) const
  {
    const int height = this->PhotoHeight ? this->PhotoHeight() : 0;
    return height > 0 ? vtkMonocleTraceRepresentation::SceneFrameText(text, height) : text;
  }

  static void OnEvent(vtkObject*, unsigned long event, void* self, void* data)
  {
    auto* m = static_cast<Monitor*>(self);
    if (event == vtkCommand::ErrorEvent)
    {
      m->Errors += (m->Errors.empty() ? "" : "\n") + Message(data);
    }
    else if (event == vtkCommand::WarningEvent)
    {
      m->Warnings.push_back(Message(data));
    }
    else if (event == vtkCommand::ProgressEvent && m->Bar)
    {
      m->Draw(*static_cast<double*>(data));
    }
  }

  static std::string Message(void* data)
  {
    return vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data));
  }

  void Draw(double fraction)
  {
    const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%-14s [%s%s] %3d%%", this->Stage.c_str(),
      std::string(static_cast<std::size_t>(filled), '#').c_str(),
      std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
      static_cast<int>(100 * fraction + 0.5));
  }

  void Watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> callback;
    callback->SetCallback(&Monitor::OnEvent);
    callback->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    object->AddObserver(vtkCommand::WarningEvent, callback);
    object->AddObserver(vtkCommand::ProgressEvent, callback);
    // the executive repeats a failed request as its own error: the filter's message says it all
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
    {
      vtkNew<vtkCallbackCommand> ignore;
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
    }
  }
};

// `update` runs one stage; false (and the message) if it failed.
template <typename F>
bool RunStage(Monitor& monitor, bool verbose, const char* name, F update)
{
  monitor.Stage = name;
  monitor.Errors.clear();
  monitor.Warnings.clear();
  if (monitor.Bar)
  {
    monitor.Draw(0);
  }
  const auto start = std::chrono::steady_clock::now();
  const bool ok = update() && monitor.Errors.empty();
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (monitor.Bar)
  {
    monitor.Draw(1);
    std::fprintf(stderr, "\n");
  }
  if (!monitor.Quiet)
  {
    for (const auto& w : monitor.Warnings)
    {
      std::cerr << "monocle-modeler: " << name << ": warning: " << monitor.Person(w) << "\n";
    }
  }
  if (!ok)
  {
    std::cerr << "monocle-modeler: " << name << " failed: "
              << (monitor.Errors.empty() ? "(no message)" : monitor.Person(monitor.Errors)) << "\n";
    return false;
  }
  if (verbose)
  {
    std::fprintf(stderr, "  %-14s %9.1f ms\n", name, ms);
  }
  return true;
}

bool WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

bool Screenshot(vtkPolyData* model, vtkImageData* photo, const std::string& view, bool clay,
  int width, int height, const std::string& path)
{
  vtkNew<vtkTexture> texture;
  texture->SetInputData(photo);
  texture->InterpolateOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(model);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (clay)
  {
    actor->GetProperty()->SetColor(0.85, 0.82, 0.76);
    actor->GetProperty()->SetAmbient(0.25);
    actor->GetProperty()->SetDiffuse(0.75);
  }
  else
  {
    actor->SetTexture(texture);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.12, 0.12, 0.15);
  double bounds[6];
  model->GetBounds(bounds);
  int dims[3];
  photo->GetDimensions(dims);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  if (view == "original")
  {
    // the photo's own viewpoint (orthographic, §4), the photo dimmed to 40 % behind the model
    if (!clay)
    {
      vtkNew<vtkImageActor> background;
      background->GetMapper()->SetInputData(photo);
      background->GetProperty()->SetColorWindow(255 / 0.4);
      background->GetProperty()->SetColorLevel(255 / 0.8);
      background->SetPosition(0, 0, bounds[4] - 10);
      renderer->AddViewProp(background);
      actor->GetProperty()->LightingOff(); // the photo's own shading, as the camera saw it
    }
    const double cx = 0.5 * (dims[0] - 1), cy = 0.5 * (dims[1] - 1);
    camera->SetFocalPoint(cx, cy, 0);
    camera->SetPosition(cx, cy, bounds[5] + 1000);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(0.5 * dims[1]);
    renderer->ResetCameraClippingRange();
  }
  else
  {
    if (!clay)
    {
      actor->GetProperty()->SetAmbient(0.35); // the texture carries the shading; light it softly
      actor->GetProperty()->SetDiffuse(0.75);
    }
    renderer->ResetCamera(bounds);
    camera->Azimuth(35);
    camera->Elevation(20);
    camera->OrthogonalizeViewUp();
    renderer->ResetCamera(bounds);
    camera->Zoom(1.2);
    renderer->ResetCameraClippingRange();
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  return WritePNG(grab->GetOutput(), path);
}
} // namespace

/// The command line.
struct Arguments
{
  std::string Scene, Screenshot, View = "original", Look = "textured";
  ModelerWindowOptions Window;
  std::vector<std::string> Exports;
  bool Quiet = false, Verbose = false;
  int Width = 0, Height = 0, Threads = 0;
};

/// The command line into `args`: −1 to go on, or the exit code (a usage error, --help, --keys).
int ParseArguments(int argc, char* argv[], Arguments& args)
{
  std::string &scene = args.Scene, &view = args.View, &look = args.Look;
  std::string& screenshot = args.Screenshot;
  ModelerWindowOptions& window = args.Window;
  std::vector<std::string>& exports = args.Exports;
  bool &quiet = args.Quiet, &verbose = args.Verbose;
  int &width = args.Width, &height = args.Height, &threads = args.Threads;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--export" && hasValue)
    {
      exports.emplace_back(argv[++i]);
    }
    else if (a == "--play" && hasValue)
    {
      window.Play = argv[++i];
    }
    else if (a == "--record" && hasValue)
    {
      window.Record = argv[++i];
    }
    else if (a == "--window-screenshot" && hasValue)
    {
      window.Screenshot = argv[++i];
    }
    else if (a == "--screenshot" && hasValue)
    {
      screenshot = argv[++i];
    }
    else if (a == "--view" && hasValue)
    {
      view = argv[++i];
      if (view != "original" && view != "orbit")
      {
        return Usage("--view is original or orbit, not '" + view + "'");
      }
    }
    else if (a == "--look" && hasValue)
    {
      look = argv[++i];
      if (look != "textured" && look != "clay")
      {
        return Usage("--look is textured or clay, not '" + look + "'");
      }
    }
    else if (a == "--size" && hasValue)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 16 || height < 16 ||
        width > 8192 || height > 8192)
      {
        return Usage("--size is WxH, 16 to 8192 pixels each");
      }
    }
    else if (a == "--threads" && hasValue)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (a == "--quiet")
    {
      quiet = true;
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a == "--keys" || a == "--keys-help")
    {
      // the Modeler window's key table, or the help it shows with h (the tests compare them)
      std::cout << (a == "--keys" ? GetModelerWindowKeyTable() : GetModelerWindowHelp() + "\n");
      return 0;
    }
    else if (a == "--help" || a == "-h")
    {
      Usage("builds a textured 3-D model from a scene file");
      return 0;
    }
    else if (!a.empty() && a[0] != '-' && scene.empty())
    {
      scene = a;
    }
    else
    {
      return Usage("unexpected argument '" + a + "'");
    }
  }
  return -1;
}

/// --export and --screenshot: the reconstruction, its exports and its screenshot; the exit code.
int RunHeadless(const Arguments& args)
{
  const std::string &scene = args.Scene, &screenshot = args.Screenshot, &view = args.View;
  const std::string& look = args.Look;
  const ModelerWindowOptions& window = args.Window;
  const std::vector<std::string>& exports = args.Exports;
  const bool quiet = args.Quiet, verbose = args.Verbose;
  const int width = args.Width, height = args.Height, threads = args.Threads;
  if (!window.Play.empty() || !window.Record.empty() || !window.Screenshot.empty())
  {
    return Usage("--play, --record and --window-screenshot are for the Modeler window, not "
                 "with --export or --screenshot");
  }
  for (const auto& e : exports)
  {
    if (!vtkMonocleModelWriter::CanWriteFile(e.c_str()))
    {
      return Usage("cannot export '" + e + "': the formats are .gltf, .obj, .ply and .vtp");
    }
  }
  if (!screenshot.empty() && !std::getenv("DISPLAY"))
  {
    std::cerr << "monocle-modeler: --screenshot renders with OpenGL and needs an X display; "
                 "on a server run it under xvfb-run\n";
    return 1;
  }

  Monitor monitor;
  monitor.Quiet = quiet;
  monitor.Bar = !quiet && ::isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();

  // the whole pipeline (Filters/Scene/vtkMonocleSceneReconstruction.h), its stages timed
  vtkNew<vtkMonocleSceneReconstruction> reconstruction;
  reconstruction->SetFileName(scene.c_str());
  reconstruction->SetNumberOfThreads(threads);
  monitor.Watch(reconstruction);
  monitor.PhotoHeight = [&]() -> int
  {
    vtkImageData* read = reconstruction->GetSceneReader()->GetPhotoOutput();
    return read && read->GetNumberOfPoints() > 0 ? read->GetDimensions()[1] : 0;
  };
  if (!RunStage(monitor, false, "reconstruction",
        [&] { return reconstruction->GetExecutive()->Update() == 1; }))
  {
    return 1;
  }
  if (verbose)
  {
    for (int i = 0; i < reconstruction->GetNumberOfStages(); ++i)
    {
      std::fprintf(stderr, "  %-14s %9.1f ms\n", reconstruction->GetStageName(i),
        1e3 * reconstruction->GetStageSeconds(i));
    }
  }
  vtkPolyData* model = reconstruction->GetModelOutput();
  vtkImageData* photo = reconstruction->GetPhotoOutput();
  vtkMonocleSceneReader* reader = reconstruction->GetSceneReader();

  for (const std::string& path : exports)
  {
    const std::string ext = vtkMonocleModelWriter::GetFileFormat(path);
    const auto write = [&]() -> bool
    {
      vtkNew<vtkMonocleModelWriter> writer; // Filters/Export/vtkMonocleModelWriter.h: the formats
      monitor.Watch(writer);
      writer->SetFileName(path.c_str());
      writer->SetInputData(model);
      writer->SetTextureData(photo);
      writer->SetTextureFileName(reader->GetPhotoFileName()); // a glTF embeds the photo's bytes
      writer->SetComment(("made by Monocle from " + BaseName(scene)).c_str());
      return writer->Write() == 1;
    };
    if (!RunStage(monitor, verbose, ("export ." + ext).c_str(), write))
    {
      return 1;
    }
  }
  if (!screenshot.empty())
  {
    int dims[3];
    photo->GetDimensions(dims);
    const bool ok = RunStage(monitor, verbose, "screenshot",
      [&]
      {
        return Screenshot(model, photo, view, look == "clay", width ? width : dims[0],
          height ? height : dims[1], screenshot);
      });
    if (!ok)
    {
      return 1;
    }
  }
  if (!quiet)
  {
    const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "monocle-modeler: " << model->GetNumberOfPolys() << " polygons from "
              << reader->GetNumberOfCurves() << " curves in " << s << " s\n";
  }
  return 0;
}

int main(int argc, char* argv[])
{
  Arguments args;
  const int parsed = ParseArguments(argc, argv, args);
  if (parsed >= 0)
  {
    return parsed;
  }
  const std::string& scene = args.Scene;
  ModelerWindowOptions& window = args.Window;
  const int width = args.Width, height = args.Height, threads = args.Threads;
  if (scene.empty())
  {
    return Usage("no scene file or photo");
  }
  if (args.Exports.empty() && args.Screenshot.empty())
  {
    // the Modeler window
    if (!std::getenv("DISPLAY"))
    {
      std::cerr << "monocle-modeler: the Modeler window needs an X display (on a server: "
                   "xvfb-run); without one, give --export\n";
      return 1;
    }
    window.Input = scene;
    window.Threads = threads;
    if (width)
    {
      window.Width = width;
      window.Height = height;
    }
    return RunModelerWindow(window);
  }
  return RunHeadless(args);
}
