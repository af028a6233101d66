// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleTraceWidget
 * @brief   the human part of the paper (§2.2–2.3, §4): point at an edge of the photo and see it
 *          snap and trace live, click to add it as a curve, label it with a key, undo and redo.
 *
 * A VTK widget (vtkAbstractWidget + vtkMonocleTraceRepresentation, like vtkSeedWidget) over a
 * vtkImageActor showing the photo, in the renderer given by SetDefaultRenderer (or the one under
 * the pointer when enabled). Give the representation the photo's saliency (SetSaliency, computed
 * once — e.g. while the photo is already shown) and a scene (NewScene or LoadScene).
 *
 * Interaction (events inside the widget's renderer only; the ones it handles are not passed on
 * to the interactor style):
 * - mouse move: the edge a click here would give is previewed (with its junctions); where none is
 *   near, the status line says why; over a curve, the preview is hidden;
 * - left click: on a curve (within SelectionTolerance px), select it (shift: toggle it in the
 *   selection); elsewhere, add the previewed edge as a new curve (fitted to NURBS, §3);
 * - Ctrl+left click with one traced curve selected: a further click of that curve (the curve is
 *   traced again from all its clicks, one edge: the scene's `seeds`);
 * - `w`: draw a curve point by point instead (each click a point; Return ends it, Shift+Return
 *   or `k` closes it, BackSpace removes the last point, Esc or `w` cancels);
 * - keys: the key table (GetNumberOfKeys, GetKeySyms, GetKeyControl, GetKeyWhileDrawing,
 *   GetKeyName, GetKeyHelp) — one table that both ProcessKey dispatches on and GetHelpText
 *   lists, so the help names every key the widget acts on: l limb, c cross-section, p symmetric
 *   pair, s surface, v curved surface, b side surface (parallel to the symmetry plane), u
 *   unlabel, n new part, a attach, f flip depth, d direction (two presses), D estimated
 *   direction, [ ] plane angle, x / Delete / BackSpace delete, z / Ctrl+Z undo, y / Ctrl+Y / Z
 *   redo, Esc clear selection, h help. Other keys and keys with Ctrl (but Ctrl+Z, Ctrl+Y) go on
 *   to the application.
 *
 * Events: InteractionEvent on every change (preview, selection, edit); EndInteractionEvent after
 * every edit of the scene (added, labelled, deleted, undone, …) — the moment to save or
 * reconstruct. The representation gives the scene (GetSceneJSON, SaveScene) and the labelled
 * curves (GetCurves, the labelling contract of Labels.h).
 */
#ifndef vtkMonocleTraceWidget_h
#define vtkMonocleTraceWidget_h

#include "MonocleWidgetsModule.h" // for export macro
#include "vtkAbstractWidget.h"

#include <string> // for GetKeyTableHelp

class vtkMonocleTraceRepresentation;

class MONOCLEWIDGETS_EXPORT vtkMonocleTraceWidget : public vtkAbstractWidget
{
public:
  static vtkMonocleTraceWidget* New();
  vtkTypeMacro(vtkMonocleTraceWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkMonocleTraceRepresentation* representation);
  vtkMonocleTraceRepresentation* GetTraceRepresentation();
  void CreateDefaultRepresentation() override;

  /// Runs a key as if typed (the key symbol, e.g. "l", "Delete"): 1 when the widget used it.
  int ProcessKey(const char* keySym, bool control = false);

  ///@{
  /// The key table: row i acts on the key symbols GetKeySyms(i) (space-separated X key symbols,
  /// e.g. "x Delete BackSpace"), with Ctrl held when GetKeyControl(i); GetKeyWhileDrawing(i) is
  /// 0 when the row acts while no curve is being drawn point by point (`w`), 1 only while one
  /// is, 2 both. GetKeyName is how the help writes the keys ("x, Delete"), GetKeyHelp what they
  /// do.
  static int GetNumberOfKeys();
  static const char* GetKeySyms(int row);
  static bool GetKeyControl(int row);
  static int GetKeyWhileDrawing(int row);
  static const char* GetKeyName(int row);
  static const char* GetKeyHelp(int row);
  /// The key table as help text, two columns: what vtkMonocleTraceRepresentation::GetHelpText
  /// shows (an application appends its own keys: SetHelpText).
  static std::string GetKeyTableHelp();
  ///@}

protected:
  vtkMonocleTraceWidget();
  ~vtkMonocleTraceWidget() override = default;

  static void MoveAction(vtkAbstractWidget* widget);
  static void SelectAction(vtkAbstractWidget* widget);
  static void KeyAction(vtkAbstractWidget* widget);

  bool InWidgetRenderer(int X, int Y);
  void Changed(bool edited);

  bool DirectionPending = false;
  bool PointerInside = false;
  double DirectionStart[2] = { 0, 0 };
  double LastPointer[2] = { 0, 0 };

private:
  vtkMonocleTraceWidget(const vtkMonocleTraceWidget&) = delete;
  void operator=(const vtkMonocleTraceWidget&) = delete;
};

#endif
