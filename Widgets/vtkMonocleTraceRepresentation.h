// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleTraceRepresentation
 * @brief   the state and the drawing of vtkMonocleTraceWidget: the scene being edited, the live
 *          preview of the edge a click would give (§2.2–2.3), the accepted curves coloured by
 *          label, the selection, a status line and the key help.
 *
 * Inputs: the saliency of the photo (SetSaliency: the output of vtkMonocleSaliency, point data
 * `CurveSaliency`, `Lambda1`, `Orientation`, `JunctionSaliency`), shown under the widget by the
 * application's vtkImageActor of the photo (same origin and spacing). The tracing and fitting
 * parameters are those of GetEdgeTracer() and GetNurbsFit() (the filters' defaults, replaced by
 * a loaded scene's `tracing` and `fitting`), so a preview is exactly the edge that
 * vtkMonocleSceneReconstruction traces from the saved scene.
 *
 * Coordinates: methods taking (x, y) use the image's world frame (VTK: y up, the frame of the
 * image actor); the scene file stores them y down (Scene.h), converted on the way.
 *
 * Edits (each one undoable, through monocle::SceneEditor; a refused edit returns 0 and leaves
 * GetStatusText() saying why): AcceptPreview (a new traced curve in the current part),
 * AddClickToSelection (a further click of the selected traced curve), a drawn
 * curve (BeginDrawing … EndDrawing),
 * SelectCurveAt, LabelSelection, PairSelection, SurfaceFromSelection, SideSurfaceFromSelection,
 * NewPart, AttachSelection,
 * FlipSelectedParts, SetSymmetryDirection, DeleteSelection, Undo, Redo.
 *
 * Output: GetCurves fills a vtkPolyData in the labelling contract (Labels.h) — one polyline per
 * curve (the traced edge, or the drawn points), cell data `CurveId`, `Label`, `PartId`,
 * `Partner`, `Closed`, field data of vtkMonocleSceneReader::AddSceneFieldData — the output of
 * vtkMonocleSceneCurves for the same scene, the input of vtkMonocleNurbsFit.
 *
 * Drawing (overlay, over the photo): the preview edge (yellow) and its junctions (red), curves
 * coloured by label (unlabelled white, limb green, cross-section cyan, symmetric magenta, surface
 * orange) as their NURBS fits (§3), each over a dark outline so that it reads on light and dark
 * photos alike, the selection wider in yellow, the curves of SetFailedCurveIds under a wide red
 * band (what the reconstruction had to leave out), the status line at the bottom (wrapped to
 * the view's width), "no edge here" beside the pointer where a click would add nothing
 * (ComputeInteractionState), and the help (toggled by SetHelpVisibility, `h` in the widget) at
 * the top left of the photo's renderer or of SetHelpRenderer's.
 *
 * Messages a person reads give points in the scene's frame (y down, one decimal, as the scene
 * file and image editors do): SceneFrameText converts the tracer's (y up) ones.
 */
#ifndef vtkMonocleTraceRepresentation_h
#define vtkMonocleTraceRepresentation_h

#include "MonocleWidgetsModule.h" // for export macro
#include "vtkWidgetRepresentation.h"

#include <memory> // for std::unique_ptr
#include <string> // for the scene's text

class vtkDoubleArray;
class vtkIdList;
class vtkImageData;
class vtkRenderer;
class vtkMonocleEdgeTracer;
class vtkMonocleNurbsFit;
class vtkPoints;
class vtkPolyData;

class MONOCLEWIDGETS_EXPORT vtkMonocleTraceRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkMonocleTraceRepresentation* New();
  vtkTypeMacro(vtkMonocleTraceRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Interaction states (ComputeInteractionState): over nothing, over the preview, over a curve.
  enum InteractionStateType
  {
    Outside = 0,
    OverEdge,
    OverCurve
  };

  ///@{
  /// The photo's saliency (vtkMonocleSaliency's output), computed once.
  void SetSaliency(vtkImageData* saliency);
  vtkImageData* GetSaliency();
  ///@}

  /// Holders of the tracing (§2.2–2.3) and fitting (§3) parameters, copied into Core by the
  /// filters' own function (Filters/MonocleFilterParameters.h). The scene file records the
  /// tracer's parameters and the fit's Order, Tolerance, FitMode and Parameterization
  /// (SaveScene, `fitting.*`), so the reconstruction fits as the preview does.
  vtkMonocleEdgeTracer* GetEdgeTracer();
  vtkMonocleNurbsFit* GetNurbsFit();

  ///@{
  /// The scene. NewScene starts one for a photo file (its path written relative to the scene
  /// file's folder, its size and SHA-256 recorded); LoadScene / SaveScene read and write a
  /// scene file (atomically; the photo is checked against its SHA-256 on load);
  /// Get/SetSceneJSON the scene as text. Each returns 1 on success, 0 with GetStatusText()
  /// saying why (and the scene unchanged).
  int NewScene(const char* photoFileName, const char* sceneFileName);
  int LoadScene(const char* sceneFileName);
  int SaveScene(const char* sceneFileName);
  std::string GetSceneJSON();
  int SetSceneJSON(const std::string& json);
  ///@}

  ///@{
  /// Live preview (§2.2–2.3): snap and trace from (x, y); 1 when an edge is previewed. The
  /// preview's points and junctions (world frame) and why there is none.
  int Preview(double x, double y);
  void ClearPreview();
  /// While on (the widget sets it from the Ctrl key), with one traced curve selected, the preview
  /// is that curve traced from all its clicks and one more at the pointer: what a Ctrl+click adds
  /// (AddClickToSelection).
  void SetExtendingPreview(bool extending);
  bool GetExtendingPreview();
  vtkPolyData* GetPreviewPolyData();
  int GetNumberOfPreviewJunctions();
  ///@}

  ///@{
  /// Edits; 1 when done.
  int AcceptPreview();
  /// A further click at (x, y) on the one selected traced curve (a curve of several clicks,
  /// Scene.h's `seeds`: its edge joined to the click along the crest and grown on past it); the
  /// curve is traced again from all its clicks. Refused without exactly one traced curve
  /// selected. Undo takes the click off again.
  int AddClickToSelection(double x, double y);
  /// Selects the curve within SelectionTolerance pixels of (x, y); `extend` toggles it in the
  /// selection instead of replacing the selection. 0 when no curve is there.
  int SelectCurveAt(double x, double y, bool extend = false);
  void ClearSelection();
  int GetNumberOfSelectedCurves();
  int GetSelectedCurveId(int i);
  int SelectCurve(int curveId, bool extend = false);
  int LabelSelection(int label); ///< a monocle::CurveLabel value (Labels.h)
  int PairSelection();           ///< two selected curves become a symmetric pair (§4.2)
  int SurfaceFromSelection(bool quadric);
  /// The selection bounds a plane parallel to the symmetry plane (a car's side: §4.2, beyond
  /// the paper).
  int SideSurfaceFromSelection();
  int NewPart();
  int GetCurrentPart();
  /// The part of the last selected curve is attached to the part of the first (§4.1).
  int AttachSelection();
  int FlipSelectedParts();
  /// §4.2: the symmetry direction from (x0, y0) to (x1, y1); ClearSymmetryDirection: estimated.
  int SetSymmetryDirection(double x0, double y0, double x1, double y1);
  int ClearSymmetryDirection();
  int SetPlaneAngle(double degrees);
  double GetPlaneAngle(); ///< the scene's, or 0 when it has none (the filter's default)
  int DeleteSelection();
  int Undo();
  int Redo();
  int CanUndo();
  int CanRedo();
  ///@}

  ///@{
  /// Drawing a curve point by point, the fallback where an edge is too weak to trace (the
  /// scene's drawn curves): BeginDrawing, AddDrawnPoint(x, y) per click (the preview shows the
  /// points and a rubber band to the pointer), RemoveLastDrawnPoint, EndDrawing(closed) adds
  /// the curve (one undoable edit; refused with fewer than two points or outside the photo, and
  /// the drawing goes on), CancelDrawing.
  int BeginDrawing();
  int AddDrawnPoint(double x, double y);
  int RemoveLastDrawnPoint();
  int EndDrawing(bool closed);
  void CancelDrawing();
  int GetDrawing();
  int GetNumberOfDrawnPoints();
  ///@}

  /// The labelled curves (see above).
  void GetCurves(vtkPolyData* curves);
  int GetNumberOfCurves();

  /// The NURBS fit (§3) drawn for curve `curveId`: the curve the reconstruction of the saved
  /// scene fits (the same tracing and fitting code, vtkMonocleEdgeTracer's and
  /// vtkMonocleNurbsFit's, with GetEdgeTracer()'s and GetNurbsFit()'s parameters, world frame).
  /// Its control points (z the photo's plane), knots and weights — vtkMonocleNurbsFit's
  /// `ControlPoints`, `Knots`, `Weights` of that curve; any of them may be nullptr. Returns its
  /// order, or 0 (outputs emptied) when there is no such curve or it could not be fitted.
  int GetCurveNurbs(
    int curveId, vtkPoints* controlPoints, vtkDoubleArray* knots, vtkDoubleArray* weights);

  ///@{
  /// Pixels between a click and a curve that selects it.
  vtkSetClampMacro(SelectionTolerance, double, 0.5, 100.0);
  vtkGetMacro(SelectionTolerance, double);
  ///@}

  ///@{
  vtkGetMacro(HelpVisibility, vtkTypeBool);
  vtkBooleanMacro(HelpVisibility, vtkTypeBool);
  ///@}
  /// The widget's key table as help (vtkMonocleTraceWidget::GetKeyTableHelp).
  static const char* GetHelpText();
  ///@{
  /// The help shown (GetHelpText until set: an application appends its own keys).
  void SetShownHelpText(const std::string& text);
  const char* GetShownHelpText();
  ///@}
  /// Shows the help in that renderer instead of over the photo (nullptr: over the photo).
  void SetHelpRenderer(vtkRenderer* renderer);
  void SetHelpVisibility(vtkTypeBool visible);

  ///@{
  /// Curves drawn marked as failed (CurveIds; the Modeler marks what the reconstruction left
  /// out). Empty: none.
  void SetFailedCurveIds(vtkIdList* curveIds);
  int GetNumberOfFailedCurves();
  ///@}

  /// `text` with every point written "(x, y)" after "click", "at" or "of" — the tracer's
  /// messages, image frame, y up — in the scene's frame (y down, photo `height` pixels high),
  /// one decimal: "the click (264.964, 142.282)" → "the click (265.0, 257.3)" for height 400.
  static std::string SceneFrameText(const std::string& text, int height);

  /// The last message: what an edit did or why it was refused, or why nothing is previewed.
  const char* GetStatusText();
  void SetStatusText(const std::string& text);

  /// World (x, y) on the image plane under display position (X, Y); false when off the plane.
  bool DisplayToImage(double X, double Y, double xy[2]);

  ///@{
  /// vtkWidgetRepresentation
  void BuildRepresentation() override;
  int ComputeInteractionState(int X, int Y, int modify = 0) override;
  void GetActors2D(vtkPropCollection* props) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderOverlay(vtkViewport* viewport) override;
  ///@}

protected:
  vtkMonocleTraceRepresentation();
  ~vtkMonocleTraceRepresentation() override;

  double SelectionTolerance = 5.0;
  vtkTypeBool HelpVisibility = 0;

private:
  vtkMonocleTraceRepresentation(const vtkMonocleTraceRepresentation&) = delete;
  void operator=(const vtkMonocleTraceRepresentation&) = delete;

  int AddSurfaceFromSelection(int model); ///< 0 planar, 1 quadric, 2 parallel

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
