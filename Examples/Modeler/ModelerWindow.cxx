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
// keeps the other view's pixels in its render framebuffer), and only the photo view's rectangle
// is copied to the screen (ModelerWindowFrame.h).
#include "ModelerWindowInternals.h"

using namespace modeler;

int ModelerWindow::Run()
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
    // the display framebuffer (what a person sees) against the frame rendered: a frame copied
    // in part (ModelerWindowFrame.h) must leave them equal
    const int* size = this->Window->GetSize();
    vtkNew<vtkUnsignedCharArray> shown, rendered;
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 1, shown);
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rendered);
    vtkIdType unlike = 0;
    for (vtkIdType i = 0; i < shown->GetNumberOfTuples(); ++i)
    {
      unlike += shown->GetValue(3 * i) != rendered->GetValue(3 * i) ||
          shown->GetValue(3 * i + 1) != rendered->GetValue(3 * i + 1) ||
          shown->GetValue(3 * i + 2) != rendered->GetValue(3 * i + 2)
        ? 1
        : 0;
    }
    std::string status = this->Trace->GetStatusText();
    std::replace(status.begin(), status.end(), '\n', ' ');
    std::cerr << "monocle-modeler: " << this->Trace->GetNumberOfCurves() << " curves, model "
              << this->Model->GetNumberOfPolys() << " polygons; " << status << "\n"
              << "monocle-modeler: model " << (this->ModelInView() ? "in view" : "not in view")
              << ", stereo " << (this->Window->GetStereoRender() ? "on" : "off") << ", style "
              << this->Interactor->GetInteractorStyle()->GetClassName() << ", "
              << this->Trace->GetNumberOfFailedCurves() << " curves marked failed, help "
              << (this->Trace->GetHelpVisibility() ? "shown" : "hidden") << ", " << this->Frames
              << " frames, the model view drawn in " << this->ModelFrames
              << ", the photo view alone copied to the display in " << this->GetPartialFrames()
              << ", " << unlike
              << " display pixels unlike the frame, the photo copied (not drawn) in "
              << this->GetPhotoCopies() << ", camera distance " << std::fixed
              << std::setprecision(3) << this->ModelView->GetActiveCamera()->GetDistance() << "\n"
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
    std::cerr << "monocle-modeler: the unsaved edits are kept in " << this->Autosave << "; opening "
              << this->SceneFile
              << " again restores them (Ctrl+S there saves them into the scene)\n";
  }
  return 0;
}

bool ModelerWindow::Setup()
{
  this->Window->SetSize(this->Options.Width, this->Options.Height);
  this->Window->SetWindowName("Monocle Modeler");
  this->Window->SetMultiSamples(0);
  // MONOCLE_MODELER_COPY_WHOLE=1: every frame copies the whole window to the display, as VTK
  // does (the reference of Utilities/x-hover-latency.sh, ModelerWindowFrame.h)
  const char* whole = std::getenv("MONOCLE_MODELER_COPY_WHOLE");
  this->SetCopyInPart(!(whole && std::string(whole) == "1"));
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
  this->PhotoView->AddViewProp(this->CachedPhoto); // the photo, drawn once and then copied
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
  // the X server lost the window's pixels: the frame the interactor draws next copies it whole
  this->Observe(this->Interactor, vtkCommand::ExposeEvent, &ModelerWindow::OnExpose);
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

bool ModelerWindow::Open(const std::string& input)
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
  else if (!(image = this->ReadPhoto(input, photo)))
  {
    return false;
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
        autosave.substr(autosave.find_last_of('/') + 1) + " (Ctrl+S saves them). Press h for help."
      : "Opened " + BaseName(load.empty() ? photo : load) + ". Press h for help.");
  this->UpdateTitle();
  return true;
}

vtkSmartPointer<vtkImageData> ModelerWindow::ReadPhoto(
  const std::string& input, const std::string& photo)
{
  const std::string problem = vtkMonocleSceneReader::CheckPhotoFile(photo);
  if (!problem.empty()) // VTK's readers crash on a PNG cut short
  {
    this->Trace->SetStatusText(
      "Cannot open " + photo + ": " + problem + ". Give a PNG or JPEG photo, or a scene.");
    return nullptr;
  }
  vtkNew<vtkImageReader2Factory> factory;
  vtkSmartPointer<vtkImageReader2> png;
  png.TakeReference(factory->CreateImageReader2(photo.c_str()));
  if (!png)
  {
    this->Trace->SetStatusText("Cannot open " + input +
      ": not a scene (.json) nor a photo VTK can read. Give a PNG or JPEG photo, or a scene.");
    return nullptr;
  }
  png->SetFileName(photo.c_str());
  png->Update();
  vtkSmartPointer<vtkImageData> image = png->GetOutput();
  if (image->GetNumberOfPoints() == 0)
  {
    this->Trace->SetStatusText(
      "Cannot read the photo " + photo + ". Give a PNG or JPEG photo, or a scene.");
    return nullptr;
  }
  return image;
}

void ModelerWindow::Export()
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

void ModelerWindow::Save()
{
  if (this->Trace->SaveScene(this->SceneFile.c_str()))
  {
    ::unlink(this->Autosave.c_str());
    this->Dirty = false;
    this->Loaded = this->SceneFile;
    this->Trace->SetStatusText("Saved " + this->SceneFile + ".");
  }
}

void ModelerWindow::OnDrop(void* data)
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

int GetModelerWindowPartialFrames(ModelerWindow* window)
{
  return window ? window->GetPartialFrames() : 0;
}

void SetModelerWindowCopyInPart(ModelerWindow* window, bool on)
{
  if (window)
  {
    window->SetCopyInPart(on);
  }
}

int GetModelerWindowPhotoCopies(ModelerWindow* window)
{
  return window ? window->GetPhotoCopies() : 0;
}
