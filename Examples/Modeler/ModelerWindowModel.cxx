// SPDX-License-Identifier: BSD-3-Clause
#include "ModelerWindowInternals.h"

using namespace modeler;

void ModelerWindow::FramePhoto()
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

void ModelerWindow::UpdateTitle()
{
  const std::string name = this->SceneFile.substr(this->SceneFile.find_last_of('/') + 1);
  this->Window->SetWindowName(("Monocle Modeler - " + name + (this->Dirty ? " *" : "")).c_str());
  this->Title->SetInput(("3-D model  " + name + (this->Dirty ? " (unsaved)" : "") +
    "\ndrag: turn, wheel: zoom, r: frame; h: all keys")
                          .c_str());
}

void ModelerWindow::Reconstruct()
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

std::string ModelerWindow::Wrap(const std::string& text, std::size_t width)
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

void ModelerWindow::OnEdit(void*)
{
  this->Dirty = true;
  this->Reconstruct();
  this->UpdateTitle();
  this->Window->Render();
}

void ModelerWindow::OnWarning(void* data)
{
  this->Warnings.push_back(
    vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data)));
}

void ModelerWindow::OnError(void* data)
{
  this->Errors += (this->Errors.empty() ? "" : "\n") +
    vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data));
}

void ModelerWindow::OnSlider(void*)
{
  const double value = std::round(this->SliderRep->GetValue() * 10) / 10;
  if (this->Trace->SetPlaneAngle(value))
  {
    this->OnEdit(nullptr);
  }
}

vtkMTimeType ModelerWindow::ModelViewTime()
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

void ModelerWindow::OnRenderStart(void*)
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

void ModelerWindow::OnRenderEnd(void*)
{
  if (this->ModelView->GetDraw())
  {
    this->ModelDrawn = this->ModelViewTime();
  }
}

std::array<double, 10> ModelerWindow::CameraState()
{
  vtkCamera* c = this->ModelView->GetActiveCamera();
  std::array<double, 10> s;
  c->GetPosition(s.data());
  c->GetFocalPoint(s.data() + 3);
  c->GetViewUp(s.data() + 6);
  s[9] = c->GetViewAngle();
  return s;
}

bool ModelerWindow::Elsewhere(const double a[6], const double b[6])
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
