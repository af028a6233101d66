// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleTraceRepresentation.h"

#include "MonocleFilterParameters.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleTraceWidget.h"

#include "EdgeTracer.h"
#include "FileIO.h"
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
// GCC 12 at -O1 with the sanitizers (the test command's ASan + UBSan build) reports std::regex's
// own std::function members as maybe uninitialized, a false positive inside libstdc++ (GCC bug
// 105562); warnings are errors there, so it is off for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMonocleTraceRepresentation);

namespace
{
using Point2 = std::array<double, 2>;

// what was drawn for one curve of the scene (world frame)
struct CurveGeometry
{
  std::vector<Point2> Seeds;  // the scene's clicks (a traced curve) or
  std::vector<Point2> Drawn;  // drawn points this geometry was made from (scene frame)
  std::vector<Point2> Chain;  // traced edge or drawn points, world frame
  std::vector<Point2> Fitted; // its NURBS fit (§3), sampled, world frame
  std::optional<monocle::NurbsCurve> Curve; // that fit (none: the chain could not be fitted)
  bool Closed = false;
  bool Traced = false; // false: the seed traced nothing (Reason says why)
  std::string Reason;
  std::array<int, 3> Edge = { -1, -1, 0 }; // first pixel and length: equal edges, equal keys
};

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

struct vtkMonocleTraceRepresentation::Internals
{
  vtkSmartPointer<vtkImageData> Saliency;
  vtkSmartPointer<vtkFloatArray> Maps[4];
  monocle::SaliencyView View;
  double Origin[3] = { 0, 0, 0 }, Spacing[3] = { 1, 1, 1 };
  vtkNew<vtkMonocleEdgeTracer> TracerParameters;
  vtkNew<vtkMonocleNurbsFit> FitParameters;
  vtkMTimeType GeometryTime = 0; // parameters' time the geometry was made with

  monocle::SceneEditor Editor;
  std::map<int, CurveGeometry> Geometry;
  std::vector<int> Selected;

  monocle::TracedEdge PreviewEdge;
  std::vector<Point2> PreviewJunctions;
  bool HasPreview = false;
  bool Extending = false; // the Ctrl key: preview a further click of the selected curve
  Point2 PreviewClick = { 0, 0 };
  // a curve being drawn point by point (the fallback where an edge is too weak to trace)
  bool Drawing = false;
  std::vector<Point2> Drawn; // world frame
  Point2 Pointer = { 0, 0 }; // the last previewed position (the drawing's rubber band)
  std::string Status;
  std::string HelpText;
  vtkRenderer* HelpRenderer = nullptr; // not owned: the application's
  int StatusWidth = 0;                 // the view width the status text was wrapped for
  std::set<int> Failed;                // curves marked as left out of the model

  vtkNew<vtkPolyData> CurvesData, SelectionData, PreviewData, JunctionData, FailedData;
  vtkSmartPointer<vtkActor2D> CurvesActor, SelectionActor, PreviewActor, JunctionActor;
  // dark outlines under the curves and the preview (a white curve on a white rim reads), and the
  // wide red band under failed curves
  vtkSmartPointer<vtkActor2D> CurvesOutline, PreviewOutline, FailedActor;
  vtkNew<vtkTextActor> StatusActor, HelpActor, CursorActor;

  /// Everything drawn, in drawing order (the selection under the curves, text on top).
  std::array<vtkProp*, 10> Props()
  {
    return { this->FailedActor, this->SelectionActor, this->CurvesOutline, this->CurvesActor,
      this->PreviewOutline, this->PreviewActor, this->JunctionActor, this->StatusActor,
      this->HelpActor, this->CursorActor };
  }

  /// The status into its actor, wrapped at words to the view's width (14 px Arial: about 7.5 px
  /// a character).
  void ShowStatus()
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

  // ---------------------------------------------------------------- frames
  int Height() const { return this->View.Height; }
  Point2 PixelToWorld(double i, double j) const
  {
    return { this->Origin[0] + i * this->Spacing[0], this->Origin[1] + j * this->Spacing[1] };
  }
  Point2 WorldToPixel(double x, double y) const
  {
    return { (x - this->Origin[0]) / this->Spacing[0], (y - this->Origin[1]) / this->Spacing[1] };
  }
  Point2 SceneToWorld(const Point2& p) const
  {
    const Point2 ij = monocle::SceneToImageFrame(p, this->Height());
    return this->PixelToWorld(ij[0], ij[1]);
  }
  Point2 WorldToScene(double x, double y) const
  {
    return monocle::ImageFrameToScene(this->WorldToPixel(x, y), this->Height());
  }

  // ---------------------------------------------------------------- parameters
  // the one copy of the holders' values into Core's structs, the filters' own (the preview is
  // what the reconstruction of the saved scene traces and fits)
  monocle::EdgeTracerParameters TracingParameters() const
  {
    return monocle::TracingParameters(this->TracerParameters.Get());
  }

  // the scene's tracing and fitting onto the holders (absent: the filters' defaults)
  void ApplySceneParameters(const monocle::Scene& s)
  {
    vtkNew<vtkMonocleEdgeTracer> d;
    vtkNew<vtkMonocleNurbsFit> f;
    vtkMonocleEdgeTracer* t = this->TracerParameters;
    t->SetSearchRadius(s.Tracing.SearchRadius.value_or(d->GetSearchRadius()));
    t->SetMinimumSaliency(s.Tracing.MinimumSaliency.value_or(d->GetMinimumSaliency()));
    t->SetJunctionThreshold(s.Tracing.JunctionThreshold.value_or(d->GetJunctionThreshold()));
    t->SetJunctionMinimumLambda2(
      s.Tracing.JunctionMinimumLambda2.value_or(d->GetJunctionMinimumLambda2()));
    t->SetJunctionRadius(s.Tracing.JunctionRadius.value_or(d->GetJunctionRadius()));
    t->SetMaximumLength(s.Tracing.MaximumLength.value_or(d->GetMaximumLength()));
    t->SetBridgeLength(s.Tracing.BridgeLength.value_or(d->GetBridgeLength()));
    t->SetBridgeAngle(s.Tracing.BridgeAngle.value_or(d->GetBridgeAngle()));
    t->SetMinimumEdgeLength(s.Tracing.MinimumEdgeLength.value_or(d->GetMinimumEdgeLength()));
    t->SetFollowCorners(s.Tracing.FollowCorners.value_or(d->GetFollowCorners()));
    t->SetEndsAtClicks(s.Tracing.EndsAtClicks.value_or(d->GetEndsAtClicks()));
    this->FitParameters->SetOrder(s.Fitting.Order.value_or(f->GetOrder()));
    this->FitParameters->SetTolerance(s.Fitting.Tolerance.value_or(f->GetTolerance()));
  }

  // the holders' values into a copy of the scene: kept as written when equal, absent when the
  // default, written otherwise — what the reconstruction must trace and fit with
  template <typename T>
  static void Record(std::optional<T>& field, T value, T defaultValue)
  {
    if (field && *field == value)
    {
      return;
    }
    if (value == defaultValue)
    {
      field.reset();
    }
    else
    {
      field = value;
    }
  }
  monocle::Scene SceneWithParameters() const
  {
    monocle::Scene s = this->Editor.GetScene();
    vtkNew<vtkMonocleEdgeTracer> d;
    vtkNew<vtkMonocleNurbsFit> f;
    vtkMonocleEdgeTracer* t = this->TracerParameters;
    Record(s.Tracing.SearchRadius, t->GetSearchRadius(), d->GetSearchRadius());
    Record(s.Tracing.MinimumSaliency, t->GetMinimumSaliency(), d->GetMinimumSaliency());
    Record(s.Tracing.JunctionThreshold, t->GetJunctionThreshold(), d->GetJunctionThreshold());
    Record(s.Tracing.JunctionMinimumLambda2, t->GetJunctionMinimumLambda2(),
      d->GetJunctionMinimumLambda2());
    Record(s.Tracing.JunctionRadius, t->GetJunctionRadius(), d->GetJunctionRadius());
    Record(s.Tracing.MaximumLength, t->GetMaximumLength(), d->GetMaximumLength());
    Record(s.Tracing.BridgeLength, t->GetBridgeLength(), d->GetBridgeLength());
    Record(s.Tracing.BridgeAngle, t->GetBridgeAngle(), d->GetBridgeAngle());
    Record(s.Tracing.MinimumEdgeLength, t->GetMinimumEdgeLength(), d->GetMinimumEdgeLength());
    Record(s.Tracing.FollowCorners, t->GetFollowCorners(), d->GetFollowCorners());
    Record(s.Tracing.EndsAtClicks, t->GetEndsAtClicks(), d->GetEndsAtClicks());
    Record(s.Fitting.Order, this->FitParameters->GetOrder(), f->GetOrder());
    Record(s.Fitting.Tolerance, this->FitParameters->GetTolerance(), f->GetTolerance());
    return s;
  }

  // ---------------------------------------------------------------- tracing
  /// §2.2–2.3 from the world point (x, y): the traced edge and its junctions, or the reason.
  bool Trace(double x, double y, monocle::TracedEdge* edge, std::vector<Point2>* junctions,
    std::string* reason) const
  {
    return this->Trace(std::vector<Point2>{ { x, y } }, edge, junctions, reason);
  }

  /// A curve of several clicks (world points, in order): one edge (EdgeTracer.h's "Curves of
  /// several clicks"), as the pipeline traces a scene's `seeds`.
  bool Trace(const std::vector<Point2>& clicks, monocle::TracedEdge* edge,
    std::vector<Point2>* junctions, std::string* reason) const
  {
    if (!this->Saliency)
    {
      *reason = "no saliency yet: set the photo's saliency (SetSaliency)";
      return false;
    }
    std::vector<double> xy;
    for (const Point2& click : clicks)
    {
      const Point2 ij = this->WorldToPixel(click[0], click[1]);
      xy.push_back(ij[0]);
      xy.push_back(ij[1]);
    }
    try
    {
      const monocle::EdgeTracer tracer(this->View, this->TracingParameters());
      // one click: a lone seed, exactly as before; several: one curve id
      const monocle::TraceResult r = clicks.size() == 1
        ? tracer.TraceSeeds(xy)
        : tracer.TraceSeeds(xy, std::vector<int>(clicks.size(), 0));
      const monocle::SeedResult& seed = r.Seeds.at(0);
      if (seed.Status != monocle::SeedStatus::Traced)
      {
        *reason = seed.Reason;
        return false;
      }
      *edge = r.Edges.at(std::size_t(seed.Edge));
      if (junctions)
      {
        junctions->clear();
        for (int end : { edge->StartJunction, edge->EndJunction })
        {
          if (end >= 0)
          {
            const auto& j = r.Junctions.at(std::size_t(end));
            junctions->push_back(this->PixelToWorld(j.X, j.Y));
          }
        }
      }
      return true;
    }
    catch (const std::exception& e)
    {
      *reason = e.what();
      return false;
    }
  }

  std::vector<Point2> EdgeWorldPoints(const monocle::TracedEdge& edge) const
  {
    std::vector<Point2> points;
    for (const auto& q : edge.Points)
    {
      points.push_back(this->PixelToWorld(q.SubX, q.SubY));
    }
    return points;
  }

  static std::array<int, 3> EdgeKey(const monocle::TracedEdge& edge)
  {
    if (edge.Points.empty())
    {
      return { -1, -1, 0 };
    }
    return { edge.Points.front().X, edge.Points.front().Y, int(edge.Points.size()) };
  }

  /// §3: the NURBS fit of a chain as vtkMonocleNurbsFit fits the reconstruction's curves (world
  /// frame, GetNurbsFit()'s parameters, the same Core call), into g.Curve and sampled into
  /// g.Fitted (the chain itself when it cannot be fitted).
  void Fit(CurveGeometry& g) const
  {
    g.Fitted = g.Chain;
    g.Curve.reset();
    if (g.Chain.size() < 2)
    {
      return;
    }
    std::vector<double> xy;
    for (const auto& p : g.Chain)
    {
      xy.push_back(p[0]);
      xy.push_back(p[1]);
    }
    try
    {
      const auto fit = monocle::FitNurbs(xy.data(), int(g.Chain.size()), g.Closed,
        monocle::FittingParameters(this->FitParameters.Get()));
      const double a = fit.Curve.GetFirstParameter(), b = fit.Curve.GetLastParameter();
      const int samples = int(std::min<std::size_t>(2000, 2 * g.Chain.size() + 8));
      g.Fitted.clear();
      for (int i = 0; i <= samples; ++i)
      {
        const auto q = fit.Curve.Point(a + (b - a) * i / samples);
        g.Fitted.push_back({ q[0], q[1] });
      }
      g.Curve = fit.Curve;
    }
    catch (const std::exception&)
    {
    }
  }

  /// Brings the drawn geometry up to date with the scene (only changed curves are traced again).
  void UpdateGeometry()
  {
    const vtkMTimeType parameters =
      std::max(this->TracerParameters->GetMTime(), this->FitParameters->GetMTime());
    if (parameters != this->GeometryTime)
    {
      this->Geometry.clear();
      this->GeometryTime = parameters;
    }
    std::map<int, CurveGeometry> next;
    for (const monocle::SceneCurve& c : this->Editor.GetScene().Curves)
    {
      const auto old = this->Geometry.find(c.Id);
      const bool closed = c.Closed.value_or(false);
      const std::vector<Point2> seeds = c.Seeds();
      if (old != this->Geometry.end() && old->second.Seeds == seeds &&
        old->second.Drawn == c.Points && (c.Seed || old->second.Closed == closed))
      {
        next[c.Id] = old->second;
        continue;
      }
      CurveGeometry g;
      g.Seeds = seeds;
      g.Drawn = c.Points;
      if (c.Seed)
      {
        std::vector<Point2> world;
        for (const Point2& p : seeds)
        {
          world.push_back(this->SceneToWorld(p));
        }
        monocle::TracedEdge edge;
        g.Traced = this->Trace(world, &edge, nullptr, &g.Reason);
        if (g.Traced)
        {
          g.Chain = this->EdgeWorldPoints(edge);
          g.Closed = edge.Closed;
          g.Edge = EdgeKey(edge);
        }
      }
      else
      {
        g.Traced = true;
        g.Closed = closed;
        for (const auto& p : c.Points)
        {
          g.Chain.push_back(this->SceneToWorld(p));
        }
      }
      this->Fit(g);
      next[c.Id] = g;
    }
    this->Geometry.swap(next);
    // a selection of deleted curves (after an undo, say) is dropped
    this->Selected.erase(std::remove_if(this->Selected.begin(), this->Selected.end(),
                           [&](int id) { return !this->Geometry.count(id); }),
      this->Selected.end());
  }

  // ---------------------------------------------------------------- drawing
  void Polylines(const std::vector<const std::vector<Point2>*>& lines,
    const std::vector<bool>& closed, vtkPolyData* data) const
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble(); // the preview is exactly the edge the scene traces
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

  void Rebuild()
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

  /// Only the preview (what a mouse move changes): the curves stay as they are.
  void RebuildPreview()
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

  static double SegmentDistance(const Point2& p, const Point2& a, const Point2& b)
  {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
  }

  /// The curve nearest to world (x, y) within `tolerance` pixels, or −1.
  int CurveAt(double x, double y, double tolerance) const
  {
    int best = -1;
    double bestDistance = tolerance * std::min(this->Spacing[0], this->Spacing[1]);
    for (const auto& entry : this->Geometry)
    {
      const auto& line = entry.second.Fitted;
      for (std::size_t i = 0; i + 1 < line.size() || (line.size() == 1 && i == 0); ++i)
      {
        const double d =
          SegmentDistance({ x, y }, line[i], line.size() == 1 ? line[i] : line[i + 1]);
        if (d <= bestDistance)
        {
          bestDistance = d;
          best = entry.first;
        }
      }
    }
    return best;
  }
};

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
void vtkMonocleTraceRepresentation::SetSaliency(vtkImageData* saliency)
{
  Internals& impl = *this->Impl;
  impl.Saliency = nullptr;
  impl.View = monocle::SaliencyView();
  impl.Geometry.clear();
  if (saliency)
  {
    const char* names[] = { "CurveSaliency", "Lambda1", "Orientation", "JunctionSaliency" };
    int dims[3];
    saliency->GetDimensions(dims);
    for (int i = 0; i < 4; ++i)
    {
      vtkDataArray* a = saliency->GetPointData()->GetArray(names[i]);
      if (!a || a->GetNumberOfComponents() != 1 ||
        a->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1])
      {
        vtkErrorMacro("The saliency has no point data '"
          << names[i] << "' of one value per pixel: give the output of vtkMonocleSaliency.");
        this->SetStatusText(std::string("No saliency: its array ") + names[i] + " is missing.");
        this->Impl->Rebuild();
        this->Modified();
        return;
      }
      impl.Maps[i] = vtkFloatArray::SafeDownCast(a);
      if (!impl.Maps[i])
      {
        impl.Maps[i] = vtkSmartPointer<vtkFloatArray>::New();
        impl.Maps[i]->DeepCopy(a);
      }
    }
    impl.Saliency = saliency;
    impl.View.Width = dims[0];
    impl.View.Height = dims[1];
    impl.View.CurveSaliency = impl.Maps[0]->GetPointer(0);
    impl.View.Lambda1 = impl.Maps[1]->GetPointer(0);
    impl.View.Orientation = impl.Maps[2]->GetPointer(0);
    impl.View.JunctionSaliency = impl.Maps[3]->GetPointer(0);
    int extent[6];
    saliency->GetExtent(extent);
    saliency->GetSpacing(impl.Spacing);
    saliency->GetOrigin(impl.Origin);
    for (int k = 0; k < 3; ++k)
    {
      impl.Origin[k] += extent[2 * k] * impl.Spacing[k];
    }
  }
  impl.Rebuild();
  this->Modified();
}

vtkImageData* vtkMonocleTraceRepresentation::GetSaliency()
{
  return this->Impl->Saliency;
}

vtkMonocleEdgeTracer* vtkMonocleTraceRepresentation::GetEdgeTracer()
{
  return this->Impl->TracerParameters;
}

vtkMonocleNurbsFit* vtkMonocleTraceRepresentation::GetNurbsFit()
{
  return this->Impl->FitParameters;
}

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
int vtkMonocleTraceRepresentation::Preview(double x, double y)
{
  Internals& impl = *this->Impl;
  impl.Pointer = { x, y };
  if (impl.Drawing)
  {
    impl.HasPreview = false;
    impl.RebuildPreview();
    this->Modified();
    return 0;
  }
  std::string reason;
  const monocle::SceneCurve* extended =
    impl.Extending && impl.Selected.size() == 1 ? impl.Editor.FindCurve(impl.Selected[0]) : nullptr;
  if (extended && extended->Seed)
  {
    // what a Ctrl+click here would make of the selected curve
    std::vector<Point2> clicks;
    for (const auto& c : extended->Seeds())
    {
      clicks.push_back(impl.SceneToWorld(c));
    }
    clicks.push_back({ x, y });
    impl.HasPreview = impl.Trace(clicks, &impl.PreviewEdge, &impl.PreviewJunctions, &reason);
    reason = SceneFrameText(reason, impl.Height());
    impl.PreviewClick = { x, y };
    impl.Status = impl.HasPreview ? "Ctrl+click: curve " + std::to_string(extended->Id) + " with " +
        std::to_string(clicks.size()) + " clicks, " +
        std::to_string(impl.PreviewEdge.Points.size()) + " points."
                                  : reason;
    if (!impl.HasPreview)
    {
      impl.PreviewJunctions.clear();
    }
    impl.ShowStatus();
    impl.RebuildPreview();
    this->Modified();
    return impl.HasPreview ? 1 : 0;
  }
  impl.HasPreview = impl.Trace(x, y, &impl.PreviewEdge, &impl.PreviewJunctions, &reason);
  reason = SceneFrameText(reason, impl.Height());
  impl.PreviewClick = { x, y };
  if (!impl.HasPreview)
  {
    impl.PreviewJunctions.clear();
    impl.Status = reason;
  }
  else
  {
    impl.Status = std::to_string(impl.PreviewEdge.Points.size()) + "-point edge" +
      (impl.PreviewEdge.Closed ? " (closed)" : "") + ", " +
      std::to_string(impl.PreviewJunctions.size()) + " junction(s): click to add it.";
  }
  impl.ShowStatus();
  impl.RebuildPreview();
  this->Modified();
  return impl.HasPreview ? 1 : 0;
}

void vtkMonocleTraceRepresentation::SetExtendingPreview(bool extending)
{
  this->Impl->Extending = extending;
}

bool vtkMonocleTraceRepresentation::GetExtendingPreview()
{
  return this->Impl->Extending;
}

void vtkMonocleTraceRepresentation::ClearPreview()
{
  this->Impl->HasPreview = false;
  this->Impl->PreviewJunctions.clear();
  this->Impl->CursorActor->VisibilityOff();
  this->Impl->RebuildPreview();
  this->Modified();
}

vtkPolyData* vtkMonocleTraceRepresentation::GetPreviewPolyData()
{
  return this->Impl->PreviewData;
}

int vtkMonocleTraceRepresentation::GetNumberOfPreviewJunctions()
{
  return int(this->Impl->PreviewJunctions.size());
}

//------------------------------------------------------------------------------
namespace
{
template <typename Edit>
int Apply(vtkMonocleTraceRepresentation* self, const std::string& done, Edit&& edit)
{
  try
  {
    edit();
  }
  catch (const std::exception& e)
  {
    self->SetStatusText(std::string("Refused: ") + e.what());
    return 0;
  }
  self->SetStatusText(done);
  return 1;
}
} // namespace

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

namespace
{
/// What turned scene `a` into scene `b`, in a person's words ("curve 3 added", "the label of
/// curve 2"): what an undo or a redo says it did.
std::string DescribeEdit(const monocle::Scene& a, const monocle::Scene& b)
{
  std::map<int, const monocle::SceneCurve*> ca, cb;
  for (const auto& c : a.Curves)
  {
    ca[c.Id] = &c;
  }
  for (const auto& c : b.Curves)
  {
    cb[c.Id] = &c;
  }
  std::vector<int> added, removed, labelled, paired, clicked, drawn, moved;
  for (const auto& e : cb)
  {
    if (!ca.count(e.first))
    {
      added.push_back(e.first);
    }
  }
  for (const auto& e : ca)
  {
    const auto other = cb.find(e.first);
    if (other == cb.end())
    {
      removed.push_back(e.first);
      continue;
    }
    const monocle::SceneCurve &x = *e.second, &y = *other->second;
    if (x.Partner != y.Partner)
    {
      paired.push_back(e.first);
    }
    else if (x.Label != y.Label)
    {
      labelled.push_back(e.first);
    }
    if (x.Seeds() != y.Seeds())
    {
      clicked.push_back(e.first);
    }
    if (x.Points != y.Points || x.Closed != y.Closed)
    {
      drawn.push_back(e.first);
    }
    if (x.Part != y.Part)
    {
      moved.push_back(e.first);
    }
  }
  const auto list = [](const std::vector<int>& ids)
  {
    std::string text = ids.size() == 1 ? "curve " : "curves ";
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      text += (i ? ", " : "") + std::to_string(ids[i]);
    }
    return text;
  };
  std::vector<std::string> what;
  if (!added.empty())
  {
    what.push_back(list(added) + " added");
  }
  if (!removed.empty())
  {
    what.push_back(list(removed) + " deleted");
  }
  if (!paired.empty())
  {
    what.push_back("the symmetric pair of " + list(paired));
  }
  if (!labelled.empty())
  {
    what.push_back("the label of " + list(labelled));
  }
  if (!clicked.empty())
  {
    what.push_back("a click of " + list(clicked));
  }
  if (!drawn.empty())
  {
    what.push_back("the points of " + list(drawn));
  }
  if (!moved.empty() && added.empty())
  {
    what.push_back("the part of " + list(moved));
  }
  const auto surfaces = [](const monocle::Scene& s)
  {
    std::vector<std::pair<int, std::vector<int>>> out;
    for (const auto& f : s.Surfaces.value_or(std::vector<monocle::SceneSurface>{}))
    {
      out.emplace_back(f.Id, f.Curves);
    }
    return out;
  };
  const auto parts = [](const monocle::Scene& s)
  {
    std::vector<std::string> out;
    for (const auto& p : s.Parts.value_or(std::vector<monocle::ScenePart>{}))
    {
      out.push_back(std::to_string(p.Id) + "/" + std::to_string(p.Parent.value_or(-1)) + "/" +
        std::to_string(p.FlipDepth.value_or(false)) + "/" +
        std::to_string(p.DepthOffset.value_or(0)));
    }
    return out;
  };
  if (surfaces(a) != surfaces(b) && added.empty() && removed.empty())
  {
    what.push_back("a surface");
  }
  if (parts(a) != parts(b) && what.empty())
  {
    what.push_back("a part (new, attached or depth flipped)");
  }
  if (a.Symmetry.PlaneAngle != b.Symmetry.PlaneAngle)
  {
    char angle[64];
    std::snprintf(angle, sizeof(angle), "the plane angle (now %.1f degrees)",
      b.Symmetry.PlaneAngle.value_or(45.0));
    what.push_back(angle);
  }
  if (a.Symmetry.Direction != b.Symmetry.Direction)
  {
    what.push_back("the symmetry direction");
  }
  std::string text;
  for (std::size_t i = 0; i < what.size(); ++i)
  {
    text += (i == 0 ? "" : i + 1 == what.size() ? " and " : ", ") + what[i];
  }
  return text.empty() ? "the last edit" : text;
}
} // namespace

int vtkMonocleTraceRepresentation::Undo()
{
  const monocle::Scene before = this->Impl->Editor.GetScene();
  const bool ok = this->Impl->Editor.Undo();
  this->Impl->Rebuild();
  // said as the edit that is taken back: what the redo would do again
  this->SetStatusText(ok
      ? "Undone: " + DescribeEdit(this->Impl->Editor.GetScene(), before) + " (y redoes it)."
      : "Nothing to undo.");
  return ok ? 1 : 0;
}

int vtkMonocleTraceRepresentation::Redo()
{
  const monocle::Scene before = this->Impl->Editor.GetScene();
  const bool ok = this->Impl->Editor.Redo();
  this->Impl->Rebuild();
  this->SetStatusText(ok ? "Redone: " + DescribeEdit(before, this->Impl->Editor.GetScene()) + "."
                         : "Nothing to redo.");
  return ok ? 1 : 0;
}

int vtkMonocleTraceRepresentation::CanUndo()
{
  return this->Impl->Editor.CanUndo() ? 1 : 0;
}

int vtkMonocleTraceRepresentation::CanRedo()
{
  return this->Impl->Editor.CanRedo() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkMonocleTraceRepresentation::BeginDrawing()
{
  Internals& impl = *this->Impl;
  impl.Drawing = true;
  impl.Drawn.clear();
  impl.HasPreview = false;
  impl.PreviewJunctions.clear();
  impl.RebuildPreview();
  this->SetStatusText("Drawing a curve: click its points; Return ends it, Shift+Return (or k) "
                      "closes it, BackSpace removes the last point, Esc cancels.");
  return 1;
}

int vtkMonocleTraceRepresentation::AddDrawnPoint(double x, double y)
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing || !std::isfinite(x) || !std::isfinite(y))
  {
    return 0;
  }
  impl.Drawn.push_back({ x, y });
  impl.Pointer = { x, y };
  impl.RebuildPreview();
  this->SetStatusText(std::to_string(impl.Drawn.size()) +
    " point(s) drawn; Return ends the curve, Shift+Return closes it.");
  return 1;
}

int vtkMonocleTraceRepresentation::RemoveLastDrawnPoint()
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing || impl.Drawn.empty())
  {
    return 0;
  }
  impl.Drawn.pop_back();
  impl.RebuildPreview();
  this->Modified();
  return 1;
}

int vtkMonocleTraceRepresentation::EndDrawing(bool closed)
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing)
  {
    return 0;
  }
  std::vector<Point2> points;
  for (const auto& p : impl.Drawn)
  {
    points.push_back(impl.WorldToScene(p[0], p[1]));
  }
  int id = -1;
  const int ok = Apply(this, "", [&] { id = impl.Editor.AddDrawnCurve(points, closed); });
  if (ok) // a refused curve (fewer than two points, outside the photo) stays being drawn
  {
    impl.Drawing = false;
    impl.Drawn.clear();
    impl.Selected = { id };
    this->SetStatusText("Added drawn curve " + std::to_string(id) + (closed ? " (closed)" : "") +
      "; label it: l, c, p, s, v.");
  }
  impl.Rebuild();
  return ok;
}

void vtkMonocleTraceRepresentation::CancelDrawing()
{
  this->Impl->Drawing = false;
  this->Impl->Drawn.clear();
  this->Impl->RebuildPreview();
  this->SetStatusText("Drawing cancelled.");
}

int vtkMonocleTraceRepresentation::GetDrawing()
{
  return this->Impl->Drawing ? 1 : 0;
}

int vtkMonocleTraceRepresentation::GetNumberOfDrawnPoints()
{
  return int(this->Impl->Drawn.size());
}

//------------------------------------------------------------------------------
int vtkMonocleTraceRepresentation::GetNumberOfCurves()
{
  return int(this->Impl->Editor.GetScene().Curves.size());
}

void vtkMonocleTraceRepresentation::GetCurves(vtkPolyData* curves)
{
  if (!curves)
  {
    return;
  }
  Internals& impl = *this->Impl;
  impl.UpdateGeometry();
  curves->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const char* names[] = { monocle::CurveIdArrayName, monocle::LabelArrayName,
    monocle::PartIdArrayName, monocle::PartnerArrayName, "Closed" };
  vtkSmartPointer<vtkIntArray> arrays[5];
  for (int k = 0; k < 5; ++k)
  {
    arrays[k] = vtkSmartPointer<vtkIntArray>::New();
    arrays[k]->SetName(names[k]);
  }
  std::vector<const monocle::SceneCurve*> ordered;
  for (const auto& c : impl.Editor.GetScene().Curves)
  {
    ordered.push_back(&c);
  }
  std::sort(ordered.begin(), ordered.end(),
    [](const monocle::SceneCurve* a, const monocle::SceneCurve* b) { return a->Id < b->Id; });
  for (const monocle::SceneCurve* c : ordered)
  {
    const CurveGeometry& g = impl.Geometry[c->Id];
    if (!g.Traced || g.Chain.empty())
    {
      continue; // a seed that traces nothing has no curve (GetStatusText after a load says so)
    }
    const vtkIdType first = points->GetNumberOfPoints();
    lines->InsertNextCell(vtkIdType(g.Chain.size() + (g.Closed ? 1 : 0)));
    for (const auto& p : g.Chain)
    {
      lines->InsertCellPoint(points->InsertNextPoint(p[0], p[1], impl.Origin[2]));
    }
    if (g.Closed)
    {
      lines->InsertCellPoint(first);
    }
    const int values[5] = { c->Id, int(c->Label), c->Part, c->Partner.value_or(-1),
      g.Closed ? 1 : 0 };
    for (int k = 0; k < 5; ++k)
    {
      arrays[k]->InsertNextValue(values[k]);
    }
  }
  curves->SetPoints(points);
  curves->SetLines(lines);
  for (auto& a : arrays)
  {
    curves->GetCellData()->AddArray(a);
  }
  vtkMonocleSceneReader::AddSceneFieldData(this->GetSceneJSON(), curves->GetFieldData());
}

int vtkMonocleTraceRepresentation::GetCurveNurbs(
  int curveId, vtkPoints* controlPoints, vtkDoubleArray* knots, vtkDoubleArray* weights)
{
  Internals& impl = *this->Impl;
  impl.UpdateGeometry();
  const auto g = impl.Geometry.find(curveId);
  const monocle::NurbsCurve* curve =
    g != impl.Geometry.end() && g->second.Curve ? &*g->second.Curve : nullptr;
  if (controlPoints)
  {
    controlPoints->SetDataTypeToDouble();
    controlPoints->SetNumberOfPoints(0);
  }
  for (vtkDoubleArray* a : { knots, weights })
  {
    if (a)
    {
      a->SetNumberOfComponents(1);
      a->SetNumberOfTuples(0);
    }
  }
  if (!curve)
  {
    return 0;
  }
  // as vtkMonocleNurbsFit writes them (MonocleNurbsPolyData): 2-D points at the photo's height
  const std::vector<double>& c = curve->GetControlPoints();
  const int dimension = curve->GetDimension();
  for (int k = 0; controlPoints && k < curve->GetNumberOfControlPoints(); ++k)
  {
    controlPoints->InsertNextPoint(c[std::size_t(k * dimension)], c[std::size_t(k * dimension + 1)],
      dimension > 2 ? c[std::size_t(k * dimension + 2)] : impl.Origin[2]);
  }
  for (double u : curve->GetKnots())
  {
    if (knots)
    {
      knots->InsertNextValue(u);
    }
  }
  for (double w : curve->GetWeights())
  {
    if (weights)
    {
      weights->InsertNextValue(w);
    }
  }
  return curve->GetOrder();
}

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
void vtkMonocleTraceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Curves: " << this->Impl->Editor.GetScene().Curves.size() << "\n";
  os << indent << "Selected: " << this->Impl->Selected.size() << "\n";
  os << indent << "SelectionTolerance: " << this->SelectionTolerance << "\n";
  os << indent << "HelpVisibility: " << this->HelpVisibility << "\n";
  os << indent << "Status: " << this->Impl->Status << "\n";
}
