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

bool vtkMonocleTraceRepresentation::Internals::Trace(double x, double y, monocle::TracedEdge* edge,
  std::vector<Point2>* junctions, std::string* reason) const
{
  return this->Trace(std::vector<Point2>{ { x, y } }, edge, junctions, reason);
}

bool vtkMonocleTraceRepresentation::Internals::Trace(const std::vector<Point2>& clicks,
  monocle::TracedEdge* edge, std::vector<Point2>* junctions, std::string* reason) const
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

std::vector<Point2> vtkMonocleTraceRepresentation::Internals::EdgeWorldPoints(
  const monocle::TracedEdge& edge) const
{
  std::vector<Point2> points;
  for (const auto& q : edge.Points)
  {
    points.push_back(this->PixelToWorld(q.SubX, q.SubY));
  }
  return points;
}

void vtkMonocleTraceRepresentation::Internals::Fit(CurveGeometry& g) const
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

void vtkMonocleTraceRepresentation::Internals::UpdateGeometry()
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

double vtkMonocleTraceRepresentation::Internals::SegmentDistance(
  const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

int vtkMonocleTraceRepresentation::Internals::CurveAt(double x, double y, double tolerance) const
{
  int best = -1;
  double bestDistance = tolerance * std::min(this->Spacing[0], this->Spacing[1]);
  for (const auto& entry : this->Geometry)
  {
    const auto& line = entry.second.Fitted;
    for (std::size_t i = 0; i + 1 < line.size() || (line.size() == 1 && i == 0); ++i)
    {
      const double d = SegmentDistance({ x, y }, line[i], line.size() == 1 ? line[i] : line[i + 1]);
      if (d <= bestDistance)
      {
        bestDistance = d;
        best = entry.first;
      }
    }
  }
  return best;
}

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
