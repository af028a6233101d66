// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SceneEditor.h
 * @brief The edits a person makes on a scene (Scene.h) while modelling — add a clicked or drawn
 *        curve or a further click of a traced one, label curves, pair them, group them into
 * surfaces, start and attach parts, flip a part's depth, set the symmetry direction and plane
 * angle, delete — with undo and redo of every edit. What vtkMonocleTraceWidget does to the scene,
 * free of VTK.
 *
 * Contract
 * --------
 * - The scene is valid after every edit: an edit builds the next scene, checks it with
 *   ParseScene(WriteScene(next)) (every rule of Scene.h) and only then keeps it. A refused edit
 *   throws SceneError with the reason and changes nothing (not even the redo history).
 * - Each kept edit is one undo step; Undo/Redo restore the scene exactly (operator==). A new
 *   edit after an undo drops the redo history. The history holds at most HistoryLimit steps
 *   (the oldest are forgotten).
 * - Ids: a new curve gets 1 + the largest curve id (0 for the first); a new part 1 + the largest
 *   part id in use (or CurrentPart). New curves go to CurrentPart (set by the caller, or the one
 *   NewPart started). A scene without `parts` gets the list when an edit needs it (AttachPart,
 *   FlipPartDepth), holding every part in use; a listed scene lists its new parts too.
 * - Relabelling a curve of a symmetric pair as anything else dissolves the pair (both partners
 *   lose `partner`; the other keeps its label); deleting a curve dissolves its pair and removes
 *   it from every surface (a surface left without curves is removed).
 * - Curves of several clicks: AddTracedCurve makes a curve of one click (`seed`), AddClick
 *   appends a further click to it (`seeds`), each one undo step (Undo takes the last click off
 *   again). A curve is deleted whole, with all its clicks, and its labels, pair and surfaces are
 *   the curve's, whatever its number of clicks; there is no edit moving or removing one click
 *   of a curve (delete the curve and click it again).
 * - Labels: SetLabel accepts every CurveLabel; MakeSymmetricPair labels two distinct curves
 *   SymmetricPair and names each as the other's partner (their previous pairs dissolved).
 */
#ifndef monocle_SceneEditor_h
#define monocle_SceneEditor_h

#include "Scene.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace monocle
{
class SceneEditor
{
public:
  static constexpr std::size_t HistoryLimit = 1000;

  /// No scene yet (no photo): every edit is refused until Reset.
  SceneEditor() = default;
  /// Edits `scene` (validated: SceneError if invalid).
  explicit SceneEditor(Scene scene);

  const Scene& GetScene() const { return this->Current; }
  /// Replaces the scene (opening a file): validated; clears the history.
  void Reset(Scene scene);

  ///@{
  /// Curves. The point lists are in the scene's frame (x right, y down). Each returns the new id.
  int AddTracedCurve(const std::array<double, 2>& seed);
  /// Appends a click to the traced curve `id` (its clicks stay one curve, in order: Scene.h's
  /// `seeds`); refused for a drawn curve or an unknown id. Returns the curve's click count.
  int AddClick(int id, const std::array<double, 2>& click);
  int AddDrawnCurve(const std::vector<std::array<double, 2>>& points, bool closed);
  void DeleteCurves(const std::vector<int>& ids);
  ///@}

  ///@{
  /// Labels and relations (§4.1, §4.2).
  void SetLabel(const std::vector<int>& ids, CurveLabel label);
  void MakeSymmetricPair(int a, int b);
  /// A new surface bounded by `ids` (labelled Surface unless already SymmetricPair); its id.
  /// Its model: a plane, a quadric (a curved panel) or a plane parallel to the symmetry plane
  /// (SymmetricSurfaces.h).
  enum class SurfaceModel
  {
    Planar,
    Quadric,
    Parallel
  };
  int AddSurface(const std::vector<int>& ids, SurfaceModel model);
  int AddSurface(const std::vector<int>& ids, bool quadric)
  {
    return this->AddSurface(ids, quadric ? SurfaceModel::Quadric : SurfaceModel::Planar);
  }
  ///@}

  ///@{
  /// Parts (§4.1): NewPart starts a part and makes it current; AttachPart gives `child` the
  /// parent `parent` (std::nullopt detaches); FlipPartDepth toggles the parts' flipDepth (one
  /// undo step for all).
  int NewPart();
  int GetCurrentPart() const { return this->CurrentPart; }
  void SetCurrentPart(int part) { this->CurrentPart = part; }
  void AttachPart(int child, std::optional<int> parent);
  void FlipPartDepth(const std::vector<int>& parts);
  ///@}

  ///@{
  /// §4.2's symmetry direction (scene frame; std::nullopt: estimated) and plane angle α.
  void SetSymmetryDirection(std::optional<std::array<double, 2>> direction);
  void SetPlaneAngle(std::optional<double> degrees);
  ///@}

  ///@{
  bool CanUndo() const { return !this->UndoStack.empty(); }
  bool CanRedo() const { return !this->RedoStack.empty(); }
  bool Undo();
  bool Redo();
  ///@}

  /// The curve of that id, or nullptr.
  const SceneCurve* FindCurve(int id) const;

private:
  void Commit(Scene next);
  int AddCurve(SceneCurve curve);
  static SceneCurve& Curve(Scene& scene, int id);
  static void Unpair(Scene& scene, int id);
  static std::vector<ScenePart>& Parts(Scene& scene);

  Scene Current;
  std::vector<Scene> UndoStack, RedoStack;
  int CurrentPart = 0;
};
} // namespace monocle

#endif
