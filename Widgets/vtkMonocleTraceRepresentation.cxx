// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleTraceRepresentationInternals.h"

#include "EdgeTracer.h"
#include "FileIO.h"
#include "MonocleFilterParameters.h"
#include "NurbsCurve.h"
#include "Scene.h"
#include "SceneEditor.h"
#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCoordinate.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleTraceWidget.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkPropCollection.h"
#include "vtkProperty2D.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkViewport.h"
#include "vtkWindow.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

// GCC 12 at -O1 with the sanitizers (the test command's ASan + UBSan build) reports std::regex's
// own std::function members as maybe uninitialized, a false positive inside libstdc++ (GCC bug
// 105562); warnings are errors there, so it is off for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>

vtkStandardNewMacro(vtkMonocleTraceRepresentation);

using monocle::widget::Apply;

// a loaded scene replaces the settings: what it leaves out is back at its default
void vtkMonocleTraceRepresentation::Internals::ApplySceneParameters(const monocle::Scene& s)
{
  monocle::ApplyScene(s.Tracing, this->TracerParameters, true);
  monocle::ApplyScene(s.Fitting, this->FitParameters, true);
}

monocle::Scene vtkMonocleTraceRepresentation::Internals::SceneWithParameters() const
{
  monocle::Scene s = this->Editor.GetScene();
  monocle::RecordScene(this->TracerParameters, s.Tracing);
  monocle::RecordScene(this->FitParameters, s.Fitting);
  return s;
}

std::string vtkMonocleTraceRepresentation::SceneFrameText(const std::string& text, int height)
{
  static const std::regex point(
    R"(\b(click|at|of) \((-?[0-9]+(?:\.[0-9]*)?(?:e[-+]?[0-9]+)?), (-?[0-9]+(?:\.[0-9]*)?(?:e[-+]?[0-9]+)?)\))");
  std::string out;
  auto begin = text.cbegin();
  std::smatch m;
  while (std::regex_search(begin, text.cend(), m, point))
  {
    const Point2 p =
      monocle::ImageFrameToScene({ std::stod(m[2].str()), std::stod(m[3].str()) }, height);
    char xy[96];
    std::snprintf(xy, sizeof(xy), "%s (%.1f, %.1f)", m[1].str().c_str(), p[0], p[1]);
    out.append(begin, m[0].first).append(xy);
    begin = m[0].second;
  }
  return out.append(begin, text.cend());
}

int vtkMonocleTraceRepresentation::NewScene(const char* photoFileName, const char* sceneFileName)
{
  if (!photoFileName || !sceneFileName)
  {
    this->SetStatusText("NewScene needs a photo and a scene file name.");
    return 0;
  }
  monocle::Scene scene;
  try
  {
    // Scene.h: the photo's path is relative to the scene file's folder
    namespace fs = std::filesystem;
    const fs::path photo = fs::absolute(photoFileName);
    const fs::path folder = fs::absolute(sceneFileName).parent_path();
    scene.Photo.Path = photo.lexically_relative(folder).generic_string();
    scene.Photo.Sha256 = monocle::Sha256Hex(monocle::ReadFile(photo.string()));
    if (this->Impl->Saliency)
    {
      scene.Photo.Width = this->Impl->View.Width;
      scene.Photo.Height = this->Impl->View.Height;
    }
    this->Impl->Editor.Reset(scene);
  }
  catch (const std::exception& e)
  {
    this->SetStatusText(std::string("New scene refused: ") + e.what());
    return 0;
  }
  this->Impl->Selected.clear();
  this->Impl->Rebuild();
  this->SetStatusText("New scene for " + scene.Photo.Path + ".");
  return 1;
}

int vtkMonocleTraceRepresentation::LoadScene(const char* sceneFileName)
{
  try
  {
    const monocle::Scene scene = monocle::ReadSceneFile(sceneFileName ? sceneFileName : "");
    this->Impl->Editor.Reset(scene);
    this->Impl->ApplySceneParameters(scene);
  }
  catch (const std::exception& e)
  {
    this->SetStatusText(std::string("Cannot open the scene: ") + e.what());
    return 0;
  }
  this->Impl->Selected.clear();
  this->Impl->Rebuild();
  this->SetStatusText(std::string("Opened ") + sceneFileName + ".");
  return 1;
}

int vtkMonocleTraceRepresentation::SaveScene(const char* sceneFileName)
{
  try
  {
    monocle::WriteSceneFile(this->Impl->SceneWithParameters(), sceneFileName ? sceneFileName : "");
  }
  catch (const std::exception& e)
  {
    this->SetStatusText(std::string("Cannot save the scene: ") + e.what());
    return 0;
  }
  return 1;
}

std::string vtkMonocleTraceRepresentation::GetSceneJSON()
{
  return monocle::WriteScene(this->Impl->SceneWithParameters());
}

int vtkMonocleTraceRepresentation::SetSceneJSON(const std::string& json)
{
  try
  {
    const monocle::Scene scene = monocle::ParseScene(json);
    this->Impl->Editor.Reset(scene);
    this->Impl->ApplySceneParameters(scene);
  }
  catch (const std::exception& e)
  {
    this->SetStatusText(std::string("Scene refused: ") + e.what());
    return 0;
  }
  this->Impl->Selected.clear();
  this->Impl->Rebuild();
  return 1;
}

int vtkMonocleTraceRepresentation::AcceptPreview()
{
  Internals& impl = *this->Impl;
  if (!impl.HasPreview || impl.PreviewEdge.Points.empty())
  {
    this->SetStatusText("No edge here to add" + (impl.Status.empty() ? "" : ": " + impl.Status));
    return 0;
  }
  const auto key = Internals::EdgeKey(impl.PreviewEdge);
  for (const auto& entry : impl.Geometry)
  {
    if (!entry.second.Seeds.empty() && entry.second.Edge == key)
    {
      // the reconstruction refuses two clicks on one edge: select the curve instead
      impl.Selected = { entry.first };
      impl.Rebuild();
      this->SetStatusText(
        "That edge is curve " + std::to_string(entry.first) + " already: selected it.");
      return 0;
    }
  }
  // the scene keeps the click itself, what the person did (the pipeline snaps it again)
  const Point2 seed = impl.WorldToScene(impl.PreviewClick[0], impl.PreviewClick[1]);
  int id = -1;
  const int ok = Apply(this, "", [&] { id = impl.Editor.AddTracedCurve(seed); });
  if (ok)
  {
    impl.Selected = { id };
    impl.HasPreview = false;
    impl.PreviewJunctions.clear();
    impl.Rebuild();
    const auto& g = impl.Geometry[id];
    if (!g.Traced || g.Edge != key)
    {
      // cannot happen when the tracer is deterministic (EdgeTracer.h); refuse rather than guess
      impl.Editor.Undo();
      impl.Rebuild();
      this->SetStatusText("Refused: the edge did not trace again from its own pixel.");
      return 0;
    }
    this->SetStatusText("Added curve " + std::to_string(id) + " (part " +
      std::to_string(impl.Editor.GetCurrentPart()) + "); label it: l, c, p, s, v.");
  }
  return ok;
}

int vtkMonocleTraceRepresentation::AddClickToSelection(double x, double y)
{
  Internals& impl = *this->Impl;
  const monocle::SceneCurve* c =
    impl.Selected.size() == 1 ? impl.Editor.FindCurve(impl.Selected[0]) : nullptr;
  if (!c || !c->Seed)
  {
    this->SetStatusText("A further click needs one traced curve selected (click it first).");
    return 0;
  }
  const int id = c->Id;
  const Point2 click = impl.WorldToScene(x, y);
  int clicks = 0;
  const int ok = Apply(this, "", [&] { clicks = impl.Editor.AddClick(id, click); });
  if (ok)
  {
    impl.HasPreview = false;
    impl.PreviewJunctions.clear();
    impl.Rebuild();
    const auto& g = impl.Geometry[id];
    this->SetStatusText("Curve " + std::to_string(id) + ": " + std::to_string(clicks) + " clicks" +
      (g.Traced ? "." : ", traces nothing: " + SceneFrameText(g.Reason, impl.Height())));
  }
  return ok;
}

int vtkMonocleTraceRepresentation::SelectCurveAt(double x, double y, bool extend)
{
  const int id = this->Impl->CurveAt(x, y, this->SelectionTolerance);
  if (id < 0)
  {
    return 0;
  }
  return this->SelectCurve(id, extend);
}

int vtkMonocleTraceRepresentation::SelectCurve(int curveId, bool extend)
{
  Internals& impl = *this->Impl;
  const monocle::SceneCurve* c = impl.Editor.FindCurve(curveId);
  if (!c)
  {
    return 0;
  }
  auto& s = impl.Selected;
  const auto at = std::find(s.begin(), s.end(), curveId);
  if (!extend)
  {
    s = { curveId };
  }
  else if (at != s.end())
  {
    s.erase(at);
  }
  else
  {
    s.push_back(curveId);
  }
  impl.Editor.SetCurrentPart(c->Part);
  impl.Rebuild();
  const char* label = monocle::SceneLabelName(c->Label);
  this->SetStatusText("Curve " + std::to_string(curveId) + ": " + label + ", part " +
    std::to_string(c->Part) + " (" + std::to_string(s.size()) + " selected).");
  return 1;
}

void vtkMonocleTraceRepresentation::ClearSelection()
{
  this->Impl->Selected.clear();
  this->Impl->Rebuild();
  this->Modified();
}

int vtkMonocleTraceRepresentation::GetNumberOfSelectedCurves()
{
  return int(this->Impl->Selected.size());
}

int vtkMonocleTraceRepresentation::GetSelectedCurveId(int i)
{
  return i >= 0 && i < this->GetNumberOfSelectedCurves() ? this->Impl->Selected[std::size_t(i)]
                                                         : -1;
}

namespace
{
std::string List(const std::vector<int>& ids)
{
  std::string text;
  for (int id : ids)
  {
    text += (text.empty() ? "" : ", ") + std::to_string(id);
  }
  return text;
}
} // namespace

int vtkMonocleTraceRepresentation::LabelSelection(int label)
{
  Internals& impl = *this->Impl;
  if (impl.Selected.empty())
  {
    this->SetStatusText("Select a curve first (click it).");
    return 0;
  }
  if (label < 0 || label >= monocle::CurveLabelCount)
  {
    this->SetStatusText("Refused: " + std::to_string(label) + " is not a curve label.");
    return 0;
  }
  const int ok = Apply(this,
    "Curve(s) " + List(impl.Selected) + " labelled " +
      monocle::SceneLabelName(monocle::CurveLabel(label)) + ".",
    [&] { impl.Editor.SetLabel(impl.Selected, monocle::CurveLabel(label)); });
  impl.Rebuild();
  return ok;
}

int vtkMonocleTraceRepresentation::PairSelection()
{
  Internals& impl = *this->Impl;
  if (impl.Selected.size() != 2)
  {
    this->SetStatusText("A symmetric pair needs exactly two selected curves (shift-click).");
    return 0;
  }
  const int ok = Apply(this, "Curves " + List(impl.Selected) + " are a symmetric pair.",
    [&] { impl.Editor.MakeSymmetricPair(impl.Selected[0], impl.Selected[1]); });
  impl.Rebuild();
  return ok;
}

int vtkMonocleTraceRepresentation::SurfaceFromSelection(bool quadric)
{
  return this->AddSurfaceFromSelection(quadric ? 1 : 0);
}

int vtkMonocleTraceRepresentation::SideSurfaceFromSelection()
{
  return this->AddSurfaceFromSelection(2);
}

int vtkMonocleTraceRepresentation::AddSurfaceFromSelection(int model)
{
  Internals& impl = *this->Impl;
  if (impl.Selected.empty())
  {
    this->SetStatusText("Select the curves bounding the surface first.");
    return 0;
  }
  int id = -1;
  using Model = monocle::SceneEditor::SurfaceModel;
  const Model kind = model == 1 ? Model::Quadric : model == 2 ? Model::Parallel : Model::Planar;
  const int ok = Apply(this, "", [&] { id = impl.Editor.AddSurface(impl.Selected, kind); });
  if (ok)
  {
    this->SetStatusText(std::string(model == 1 ? "Curved surface "
                            : model == 2       ? "Side "
                                               : "Surface ") +
      std::to_string(id) + " from curve(s) " + List(impl.Selected) + ".");
  }
  impl.Rebuild();
  return ok;
}

int vtkMonocleTraceRepresentation::NewPart()
{
  Internals& impl = *this->Impl;
  int id = -1;
  const int ok = Apply(this, "", [&] { id = impl.Editor.NewPart(); });
  if (ok)
  {
    impl.Selected.clear();
    impl.Rebuild();
    this->SetStatusText("New part " + std::to_string(id) + ": the next curves go into it.");
  }
  return ok;
}

int vtkMonocleTraceRepresentation::GetCurrentPart()
{
  return this->Impl->Editor.GetCurrentPart();
}

int vtkMonocleTraceRepresentation::AttachSelection()
{
  Internals& impl = *this->Impl;
  if (impl.Selected.size() < 2)
  {
    this->SetStatusText("Attach: select a curve of the parent part, then shift-click one of the "
                        "part to attach.");
    return 0;
  }
  const int parent = impl.Editor.FindCurve(impl.Selected.front())->Part;
  const int child = impl.Editor.FindCurve(impl.Selected.back())->Part;
  if (parent == child)
  {
    this->SetStatusText("Refused: both curves are in part " + std::to_string(parent) + ".");
    return 0;
  }
  const int ok = Apply(this,
    "Part " + std::to_string(child) + " is attached to part " + std::to_string(parent) + ".",
    [&] { impl.Editor.AttachPart(child, parent); });
  impl.Rebuild();
  return ok;
}

int vtkMonocleTraceRepresentation::FlipSelectedParts()
{
  Internals& impl = *this->Impl;
  std::vector<int> parts;
  for (int id : impl.Selected)
  {
    const int part = impl.Editor.FindCurve(id)->Part;
    if (std::find(parts.begin(), parts.end(), part) == parts.end())
    {
      parts.push_back(part);
    }
  }
  if (parts.empty())
  {
    parts.push_back(impl.Editor.GetCurrentPart());
  }
  const int ok =
    Apply(this, "Depth flipped (the other ellipse sign, §4.1.2) for part(s) " + List(parts) + ".",
      [&] { impl.Editor.FlipPartDepth(parts); });
  impl.Rebuild();
  return ok;
}

int vtkMonocleTraceRepresentation::SetSymmetryDirection(double x0, double y0, double x1, double y1)
{
  Internals& impl = *this->Impl;
  const Point2 a = impl.WorldToScene(x0, y0), b = impl.WorldToScene(x1, y1);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double norm = std::hypot(dx, dy);
  if (!(norm > 1e-9))
  {
    this->SetStatusText("Refused: the two points of the symmetry direction coincide.");
    return 0;
  }
  const int ok = Apply(this, "Symmetry direction set.",
    [&] {
      impl.Editor.SetSymmetryDirection(Point2{ dx / norm, dy / norm });
    });
  return ok;
}

int vtkMonocleTraceRepresentation::ClearSymmetryDirection()
{
  return Apply(this, "Symmetry direction: estimated from the symmetric pairs.",
    [&] { this->Impl->Editor.SetSymmetryDirection(std::nullopt); });
}

int vtkMonocleTraceRepresentation::SetPlaneAngle(double degrees)
{
  char text[64];
  std::snprintf(text, sizeof(text), "Plane angle %.1f degrees.", degrees);
  return Apply(this, text, [&] { this->Impl->Editor.SetPlaneAngle(degrees); });
}

double vtkMonocleTraceRepresentation::GetPlaneAngle()
{
  return this->Impl->Editor.GetScene().Symmetry.PlaneAngle.value_or(0.0);
}

int vtkMonocleTraceRepresentation::DeleteSelection()
{
  Internals& impl = *this->Impl;
  if (impl.Selected.empty())
  {
    this->SetStatusText("Select the curves to delete first.");
    return 0;
  }
  const int ok = Apply(this, "Deleted curve(s) " + List(impl.Selected) + ".",
    [&] { impl.Editor.DeleteCurves(impl.Selected); });
  impl.Rebuild();
  return ok;
}
