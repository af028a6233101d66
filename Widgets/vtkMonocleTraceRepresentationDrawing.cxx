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

namespace
{
vtkSmartPointer<vtkActor2D> OverlayActor(
  vtkPolyData* data, const double rgb[3], double width, bool scalars = true)
{
  vtkNew<vtkCoordinate> world;
  world->SetCoordinateSystemToWorld();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(data);
  mapper->SetTransformCoordinate(world);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarVisibility(scalars ? 1 : 0);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(float(width));
  actor->GetProperty()->SetPointSize(float(2 * width + 3));
  return actor;
}

const unsigned char LabelColours[monocle::CurveLabelCount][3] = {
  { 255, 255, 255 }, // unlabelled
  { 60, 220, 60 },   // limb
  { 40, 220, 255 },  // cross-section
  { 255, 60, 255 },  // symmetric
  { 255, 150, 30 },  // surface
};
} // namespace

void vtkMonocleTraceRepresentation::Internals::ShowStatus()
{
  const std::size_t columns =
    this->StatusWidth > 0 ? std::size_t(std::max(20, int((this->StatusWidth - 16) / 7.5))) : 200;
  std::string out, line;
  std::size_t at = 0;
  const std::string& text = this->Status;
  while (at <= text.size())
  {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    std::string word;
    for (std::size_t k = at; k <= eol; ++k)
    {
      if (k == eol || text[k] == ' ')
      {
        if (!line.empty() && line.size() + 1 + word.size() > columns)
        {
          out += line + "\n";
          line.clear();
        }
        while (word.size() > columns) // a long path: cut where it must
        {
          out += (line.empty() ? "" : line + "\n") + word.substr(0, columns) + "\n";
          line.clear();
          word.erase(0, columns);
        }
        if (!word.empty())
        {
          line += (line.empty() ? "" : " ") + word;
        }
        word.clear();
      }
      else
      {
        word += text[k];
      }
    }
    out += line + (eol < text.size() ? "\n" : "");
    line.clear();
    at = eol + 1;
  }
  this->StatusActor->SetInput(out.c_str());
}

void vtkMonocleTraceRepresentation::Internals::Polylines(
  const std::vector<const std::vector<Point2>*>& lines, const std::vector<bool>& closed,
  vtkPolyData* data) const
{
  vtkNew<vtkPoints> points;
  if (data == this->PreviewData.Get())
  {
    points->SetDataTypeToDouble(); // GetPreviewPolyData: exactly the edge the scene traces
  }
  vtkNew<vtkCellArray> cells;
  const double z = this->Origin[2];
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    const auto& line = *lines[k];
    if (line.empty())
    {
      continue;
    }
    const vtkIdType first = points->GetNumberOfPoints();
    cells->InsertNextCell(vtkIdType(line.size() + (closed[k] ? 1 : 0)));
    for (const auto& p : line)
    {
      cells->InsertCellPoint(points->InsertNextPoint(p[0], p[1], z));
    }
    if (closed[k])
    {
      cells->InsertCellPoint(first);
    }
  }
  data->Initialize();
  data->SetPoints(points);
  data->SetLines(cells);
}

void vtkMonocleTraceRepresentation::Internals::Rebuild()
{
  this->UpdateGeometry();
  std::vector<const std::vector<Point2>*> lines, selected, failed;
  std::vector<bool> closed, selectedClosed, failedClosed;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (const monocle::SceneCurve& c : this->Editor.GetScene().Curves)
  {
    const CurveGeometry& g = this->Geometry[c.Id];
    if (g.Fitted.empty())
    {
      continue;
    }
    lines.push_back(&g.Fitted);
    closed.push_back(false); // the samples of a closed fit already come back to the start
    colours->InsertNextTypedTuple(LabelColours[int(c.Label) % monocle::CurveLabelCount]);
    if (std::find(this->Selected.begin(), this->Selected.end(), c.Id) != this->Selected.end())
    {
      selected.push_back(&g.Fitted);
      selectedClosed.push_back(false);
    }
    if (this->Failed.count(c.Id))
    {
      failed.push_back(&g.Fitted);
      failedClosed.push_back(false);
    }
  }
  this->Polylines(selected, selectedClosed, this->SelectionData);
  this->Polylines(failed, failedClosed, this->FailedData);
  this->Polylines(lines, closed, this->CurvesData);
  this->CurvesData->GetCellData()->SetScalars(colours);
  this->RebuildPreview();
}

void vtkMonocleTraceRepresentation::Internals::RebuildPreview()
{
  std::vector<Point2> preview =
    this->HasPreview ? this->EdgeWorldPoints(this->PreviewEdge) : std::vector<Point2>{};
  if (this->Drawing)
  {
    preview = this->Drawn; // the points so far and the rubber band to the pointer
    preview.push_back(this->Pointer);
  }
  this->Polylines(
    { &preview }, { this->HasPreview && this->PreviewEdge.Closed }, this->PreviewData);
  vtkNew<vtkPoints> junctions;
  vtkNew<vtkCellArray> verts;
  for (const auto& j : this->Drawing ? this->Drawn : this->PreviewJunctions)
  {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(junctions->InsertNextPoint(j[0], j[1], this->Origin[2]));
  }
  this->JunctionData->Initialize();
  this->JunctionData->SetPoints(junctions);
  this->JunctionData->SetVerts(verts);
}

vtkMonocleTraceRepresentation::vtkMonocleTraceRepresentation()
  : Impl(new Internals)
{
  Internals& impl = *this->Impl;
  const double white[3] = { 1, 1, 1 }, yellow[3] = { 1, 0.9, 0.1 }, red[3] = { 1, 0.15, 0.1 };
  const double dark[3] = { 0.05, 0.05, 0.08 };
  impl.FailedActor = OverlayActor(impl.FailedData, red, 11, false);
  impl.FailedActor->GetProperty()->SetOpacity(0.9);
  impl.SelectionActor = OverlayActor(impl.SelectionData, yellow, 9);
  impl.CurvesOutline = OverlayActor(impl.CurvesData, dark, 4.5, false);
  impl.CurvesOutline->GetProperty()->SetOpacity(0.8);
  impl.CurvesActor = OverlayActor(impl.CurvesData, white, 2.5);
  impl.PreviewOutline = OverlayActor(impl.PreviewData, dark, 4.5, false);
  impl.PreviewOutline->GetProperty()->SetOpacity(0.8);
  impl.PreviewActor = OverlayActor(impl.PreviewData, yellow, 2.5);
  impl.JunctionActor = OverlayActor(impl.JunctionData, red, 3);
  for (vtkTextActor* text : { impl.StatusActor.Get(), impl.HelpActor.Get() })
  {
    text->GetTextProperty()->SetFontSize(14);
    text->GetTextProperty()->SetColor(1, 1, 1);
    text->GetTextProperty()->SetBackgroundColor(0, 0, 0);
    text->GetTextProperty()->SetBackgroundOpacity(0.6);
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  }
  impl.StatusActor->SetPosition(0.01, 0.01);
  impl.HelpActor->SetPosition(0.01, 0.99);
  impl.HelpActor->GetTextProperty()->SetVerticalJustificationToTop();
  impl.HelpActor->GetTextProperty()->SetFontFamilyToCourier();
  impl.HelpActor->GetTextProperty()->SetFontSize(12);
  impl.HelpActor->GetTextProperty()->SetBackgroundOpacity(0.85);
  impl.HelpText = GetHelpText();
  impl.HelpActor->SetInput(impl.HelpText.c_str());
  impl.HelpActor->VisibilityOff();
  // beside the pointer: why a click here would add nothing
  impl.CursorActor->GetTextProperty()->SetFontSize(13);
  impl.CursorActor->GetTextProperty()->SetColor(1, 0.85, 0.3);
  impl.CursorActor->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  impl.CursorActor->GetTextProperty()->SetBackgroundOpacity(0.6);
  impl.CursorActor->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  impl.CursorActor->SetInput("no edge here");
  impl.CursorActor->VisibilityOff();
  this->SetStatusText("Point at an edge; press h for help.");
  this->Impl->Rebuild();
}

vtkMonocleTraceRepresentation::~vtkMonocleTraceRepresentation() = default;

const char* vtkMonocleTraceRepresentation::GetHelpText()
{
  static const std::string text = vtkMonocleTraceWidget::GetKeyTableHelp();
  return text.c_str();
}

void vtkMonocleTraceRepresentation::SetShownHelpText(const std::string& text)
{
  this->Impl->HelpText = text;
  this->Impl->HelpActor->SetInput(text.c_str());
  this->Modified();
}

const char* vtkMonocleTraceRepresentation::GetShownHelpText()
{
  return this->Impl->HelpText.c_str();
}

void vtkMonocleTraceRepresentation::SetHelpRenderer(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  if (impl.HelpRenderer)
  {
    impl.HelpRenderer->RemoveViewProp(impl.HelpActor);
  }
  impl.HelpRenderer = renderer;
  if (renderer)
  {
    renderer->AddViewProp(impl.HelpActor);
  }
  this->Modified();
}

void vtkMonocleTraceRepresentation::SetHelpVisibility(vtkTypeBool visible)
{
  this->HelpVisibility = visible ? 1 : 0;
  this->Impl->HelpActor->SetVisibility(this->HelpVisibility);
  this->Modified();
}

void vtkMonocleTraceRepresentation::SetFailedCurveIds(vtkIdList* curveIds)
{
  std::set<int> failed;
  for (vtkIdType i = 0; curveIds && i < curveIds->GetNumberOfIds(); ++i)
  {
    failed.insert(int(curveIds->GetId(i)));
  }
  if (failed != this->Impl->Failed)
  {
    this->Impl->Failed.swap(failed);
    this->Impl->Rebuild();
    this->Modified();
  }
}

int vtkMonocleTraceRepresentation::GetNumberOfFailedCurves()
{
  return int(this->Impl->Failed.size());
}

const char* vtkMonocleTraceRepresentation::GetStatusText()
{
  return this->Impl->Status.c_str();
}

void vtkMonocleTraceRepresentation::SetStatusText(const std::string& text)
{
  Internals& impl = *this->Impl;
  impl.Status = text;
  impl.ShowStatus();
  this->Modified();
}

bool vtkMonocleTraceRepresentation::DisplayToImage(double X, double Y, double xy[2])
{
  vtkRenderer* renderer = this->Renderer;
  if (!renderer)
  {
    return false;
  }
  double near[4], far[4];
  renderer->SetDisplayPoint(X, Y, 0.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(near);
  renderer->SetDisplayPoint(X, Y, 1.0);
  renderer->DisplayToWorld();
  renderer->GetWorldPoint(far);
  if (near[3] == 0 || far[3] == 0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    near[k] /= near[3];
    far[k] /= far[3];
  }
  const double z = this->Impl->Origin[2];
  const double dz = far[2] - near[2];
  const double t = std::fabs(dz) > 1e-12 ? (z - near[2]) / dz : 0.0;
  xy[0] = near[0] + t * (far[0] - near[0]);
  xy[1] = near[1] + t * (far[1] - near[1]);
  return std::isfinite(xy[0]) && std::isfinite(xy[1]);
}

int vtkMonocleTraceRepresentation::ComputeInteractionState(int X, int Y, int)
{
  double xy[2];
  if (!this->DisplayToImage(X, Y, xy))
  {
    this->InteractionState = Outside;
    return this->InteractionState;
  }
  if (this->Impl->Drawing)
  {
    this->Preview(xy[0], xy[1]); // the rubber band follows the pointer
    this->Impl->CursorActor->VisibilityOff();
    this->InteractionState = Outside;
    return this->InteractionState;
  }
  const int curve = this->Impl->Extending && this->Impl->Selected.size() == 1
    ? -1 // Ctrl held: the preview of a further click, wherever the pointer is
    : this->Impl->CurveAt(xy[0], xy[1], this->SelectionTolerance);
  if (curve >= 0)
  {
    this->ClearPreview();
    const monocle::SceneCurve* c = this->Impl->Editor.FindCurve(curve);
    this->SetStatusText("Curve " + std::to_string(curve) + " (" +
      monocle::SceneLabelName(c ? c->Label : monocle::Unlabelled) + "): click to select it.");
    this->InteractionState = OverCurve;
  }
  else
  {
    this->InteractionState = this->Preview(xy[0], xy[1]) ? OverEdge : Outside;
  }
  // the cursor says so where no edge is near
  this->Impl->CursorActor->SetVisibility(this->InteractionState == Outside ? 1 : 0);
  this->Impl->CursorActor->SetPosition(X + 14, Y - 20);
  return this->InteractionState;
}

void vtkMonocleTraceRepresentation::BuildRepresentation()
{
  Internals& impl = *this->Impl;
  impl.HelpActor->SetVisibility(this->HelpVisibility);
  // the status wrapped to the view's width (a long message is not cut at the view's edge)
  const int width = this->Renderer ? this->Renderer->GetSize()[0] : 0;
  if (width > 0 && width != impl.StatusWidth)
  {
    impl.StatusWidth = width;
    this->SetStatusText(std::string(impl.Status));
  }
  this->BuildTime.Modified();
}

void vtkMonocleTraceRepresentation::GetActors2D(vtkPropCollection* props)
{
  for (vtkProp* p : this->Impl->Props())
  {
    props->AddItem(p);
  }
}

void vtkMonocleTraceRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  for (vtkProp* p : this->Impl->Props())
  {
    p->ReleaseGraphicsResources(window);
  }
}

int vtkMonocleTraceRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  // vtkTextActor makes its texture here (and 2-D actors draw nothing in this pass)
  this->BuildRepresentation();
  int count = 0;
  for (vtkProp* p : this->Impl->Props())
  {
    const bool elsewhere = p == this->Impl->HelpActor && this->Impl->HelpRenderer;
    count += p->GetVisibility() && !elsewhere ? p->RenderOpaqueGeometry(viewport) : 0;
  }
  return count;
}

int vtkMonocleTraceRepresentation::RenderOverlay(vtkViewport* viewport)
{
  this->BuildRepresentation();
  int count = 0;
  for (vtkProp* p : this->Impl->Props())
  {
    const bool elsewhere = p == this->Impl->HelpActor && this->Impl->HelpRenderer;
    count += p->GetVisibility() && !elsewhere ? p->RenderOverlay(viewport) : 0;
  }
  return count;
}

void vtkMonocleTraceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Curves: " << this->Impl->Editor.GetScene().Curves.size() << "\n";
  os << indent << "Selected: " << this->Impl->Selected.size() << "\n";
  os << indent << "SelectionTolerance: " << this->SelectionTolerance << "\n";
  os << indent << "HelpVisibility: " << this->HelpVisibility << "\n";
  os << indent << "Status: " << this->Impl->Status << "\n";
}
