// SPDX-License-Identifier: BSD-3-Clause
// The private state of vtkMonocleTraceRepresentation, shared by its sources (not installed):
//   vtkMonocleTraceRepresentation.cxx         the scene, its file and its edits
//   vtkMonocleTraceRepresentationTracing.cxx  §2.2–3: the preview and the curves' geometry
//   vtkMonocleTraceRepresentationDrawing.cxx  the props drawn over the photo, the status, help
//   vtkMonocleTraceRepresentationHistory.cxx  undo / redo and curves drawn point by point
#ifndef vtkMonocleTraceRepresentationInternals_h
#define vtkMonocleTraceRepresentationInternals_h

#include "vtkMonocleTraceRepresentation.h"

#include "MonocleFilterParameters.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"

#include "EdgeTracer.h"
#include "NurbsCurve.h"
#include "Scene.h"
#include "SceneEditor.h"

#include "vtkActor2D.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace monocle
{
namespace widget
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

/// Runs `edit` (a SceneEditor call): 1 with `done` as the status, 0 with the reason.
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
} // namespace widget
} // namespace monocle

using monocle::widget::CurveGeometry;
using monocle::widget::Point2;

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
  void ShowStatus();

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
  void ApplySceneParameters(const monocle::Scene& s);

  // the holders' values into a copy of the scene: kept as written when equal, absent when the
  // default, written otherwise — what the reconstruction must trace and fit with
  monocle::Scene SceneWithParameters() const;

  // ---------------------------------------------------------------- tracing
  /// §2.2–2.3 from the world point (x, y): the traced edge and its junctions, or the reason.
  bool Trace(double x, double y, monocle::TracedEdge* edge, std::vector<Point2>* junctions,
    std::string* reason) const;

  /// A curve of several clicks (world points, in order): one edge (EdgeTracer.h's "Curves of
  /// several clicks"), as the pipeline traces a scene's `seeds`.
  bool Trace(const std::vector<Point2>& clicks, monocle::TracedEdge* edge,
    std::vector<Point2>* junctions, std::string* reason) const;

  std::vector<Point2> EdgeWorldPoints(const monocle::TracedEdge& edge) const;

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
  void Fit(CurveGeometry& g) const;

  /// Brings the drawn geometry up to date with the scene (only changed curves are traced again).
  void UpdateGeometry();

  // ---------------------------------------------------------------- drawing
  void Polylines(const std::vector<const std::vector<Point2>*>& lines,
    const std::vector<bool>& closed, vtkPolyData* data) const;

  void Rebuild();

  /// Only the preview (what a mouse move changes): the curves stay as they are.
  void RebuildPreview();

  static double SegmentDistance(const Point2& p, const Point2& a, const Point2& b);

  /// The curve nearest to world (x, y) within `tolerance` pixels, or −1.
  int CurveAt(double x, double y, double tolerance) const;
};

#endif
