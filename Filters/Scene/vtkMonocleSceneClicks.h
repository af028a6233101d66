// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSceneClicks
 * @brief   the clicks of a scene as a person places them on the photo, grouped into curves and
 *          labelled (§2.2 coarse clicks, §4 labels): the seeds of vtkMonocleEdgeTracer and the
 *          input of vtkMonocleSceneWriter.
 *
 * It is the source behind ParaView's "Monocle Clicks": its click positions are a repeatable
 * 3-component point list (SetNumberOfPoints / SetPoint, as vtkPolyLineSource has), so
 * ParaView's interactive poly-line widget places, moves and removes them in the render view;
 * which clicks form one curve and what each curve is are two more lists.
 *
 * - Points: click positions in the photo's image frame (origin 0, spacing 1, y up: the frame of
 *   vtkMonocleSceneReader, the Monocle photo readers and vtkMonocleSaliency); z is dropped (the
 *   photo is the plane z = 0).
 * - ClickCurveIds (SetClickCurveId / SetNumberOfClickCurveIds): the CurveId of click i; a click
 *   beyond the list is a curve of its own with CurveId i. Clicks sharing a CurveId are one
 *   curve's clicks in point order (the Edge Tracer joins them, vtkMonocleEdgeTracer.h).
 * - Curves (AddCurve / RemoveAllCurves): (CurveId, Label, PartId, Partner) per curve, the
 *   labelling contract of Labels.h (Label a CurveLabel, PartId ≥ 0, Partner a CurveId or −1;
 *   partners name each other). A curve not listed is Unlabelled, in part 0, without partner.
 * - CurveLabels (AddCurveLabel / RemoveAllCurveLabels): the same rows with the Label by name,
 *   four strings (CurveId, Label, PartId, Partner) — what ParaView's panel offers, so that a user
 *   types "LimbEdge", not 1. A Label is a name of Labels.h's CurveLabel (`Unlabelled`,
 *   `LimbEdge`, `CrossSection`, `SymmetricPair`, `Surface`) or the scene file's name of it
 *   (`unlabelled`, `limb`, `cross-section`, `symmetric`, `surface`); an unknown name, or a
 *   CurveId, PartId or Partner that is not an integer, is an error naming the row. A curve may
 *   be labelled in Curves or in CurveLabels, not in both.
 * - Attachments (AddAttachment / RemoveAllAttachments): (child PartId, parent PartId) pairs,
 *   written as the field array `Attachments` (§4.1: a handle attached to its body).
 *
 * Output (vtkPolyData): one vertex per click, point data `CurveId`, `Label`, `PartId`, `Partner`
 * (int), field data `Attachments` when given, and the field data `SceneJSON` of the optional
 * input ("BaseScene", e.g. the Seeds output of vtkMonocleSceneReader), so that
 * vtkMonocleSceneWriter keeps that scene's photo, parameters, parts, surfaces and drawn curves
 * (polylines, not clicks). A Curves or CurveLabels row may name a drawn curve of the base scene:
 * it relabels that curve (the output's `SceneJSON` is then the base scene with the new labels);
 * a drawn curve not named keeps its own labels. Clicks with a drawn curve's CurveId replace that
 * drawn curve (a warning names it). A `SceneJSON` that is not a scene is an error.
 *
 * Errors (vtkErrorMacro, failed request, empty output): a click with a negative CurveId, a
 * row with an unknown Label, a negative PartId or a CurveId labelled twice or that is neither a
 * click's nor a drawn curve's, a partner that does not exist or does not name the curve back.
 */
#ifndef vtkMonocleSceneClicks_h
#define vtkMonocleSceneClicks_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>  // for the curve rows
#include <string> // for the named rows
#include <vector> // for the lists

class MONOCLEFILTERS_EXPORT vtkMonocleSceneClicks : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleSceneClicks* New();
  vtkTypeMacro(vtkMonocleSceneClicks, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The click positions (ParaView's "Points", the InteractivePolyLine widget's handles).
  void SetNumberOfPoints(vtkIdType n);
  vtkIdType GetNumberOfPoints() const;
  void SetPoint(vtkIdType i, double x, double y, double z);
  ///@}

  ///@{
  /// The CurveId of each click (ParaView's "ClickCurveIds"); clicks beyond the list: CurveId i.
  void SetNumberOfClickCurveIds(int n);
  void SetClickCurveId(int i, int curveId);
  ///@}

  ///@{
  /// The labels of a curve (ParaView's "Curves"): Label is a monocle::CurveLabel, Partner −1
  /// for none.
  void AddCurve(int curveId, int label, int partId, int partner);
  void RemoveAllCurves();
  ///@}

  ///@{
  /// The labels of a curve by name (ParaView's "CurveLabels"): CurveId, Label (a CurveLabel
  /// name, e.g. "LimbEdge", or the scene file's, e.g. "limb"), PartId, Partner (a CurveId, −1
  /// for none), as text; checked when the output is made.
  void AddCurveLabel(
    const char* curveId, const char* label, const char* partId, const char* partner);
  void RemoveAllCurveLabels();
  ///@}

  ///@{
  /// A part attached to its parent part (ParaView's "Attachments").
  void AddAttachment(int childPartId, int parentPartId);
  void RemoveAllAttachments();
  ///@}

  /// The optional base scene (input 0): any data object with field data `SceneJSON`.
  void SetBaseSceneConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }

protected:
  vtkMonocleSceneClicks();
  ~vtkMonocleSceneClicks() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::array<double, 3>> Points;
  std::vector<int> ClickCurveIds;
  std::vector<std::array<int, 4>> Curves;
  std::vector<std::array<std::string, 4>> CurveLabels;
  std::vector<std::array<int, 2>> Attachments;

private:
  vtkMonocleSceneClicks(const vtkMonocleSceneClicks&) = delete;
  void operator=(const vtkMonocleSceneClicks&) = delete;
};

#endif
