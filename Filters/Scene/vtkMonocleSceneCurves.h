// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSceneCurves
 * @brief   joins the edges traced from a scene's clicks and the scene's drawn curves into one set
 *          of labelled polylines, the input of vtkMonocleNurbsFit and the reconstructions.
 *
 * Input 0: output 0 of vtkMonocleEdgeTracer (its field data `SeedEdgeIds` and
 * `RefusedSeedReasons` say which edge each seed gave). Input 1: the seeds it traced from, with
 * point data `CurveId`, `Label`, `PartId` (and optionally `Partner`): output 1 of
 * vtkMonocleSceneReader. Input 2 (optional): drawn curves with the same arrays as cell data
 * (output 2 of the reader).
 *
 * Output: one polyline per curve, ordered by CurveId: each seed's traced edge, then — in that
 * order — the drawn curves; cell data `CurveId`, `Label`, `PartId`, `Partner`, `Closed`; the
 * field data of inputs 1 and 2 (Attachments, FlipDepthPartIds, PartDepthOffsets, Surfaces,
 * UnmirroredSurfaceIds, SceneJSON) passed on.
 *
 * Errors (vtkErrorMacro, failed request, empty output): a seed the tracer refused (the message
 * names its curve, its position and the tracer's reason) — a model silently missing a curve is
 * worse than no model; two curves whose seeds traced the same edge (the person clicked one edge
 * twice); missing arrays.
 */
#ifndef vtkMonocleSceneCurves_h
#define vtkMonocleSceneCurves_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MONOCLEFILTERS_EXPORT vtkMonocleSceneCurves : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleSceneCurves* New();
  vtkTypeMacro(vtkMonocleSceneCurves, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetDrawnCurvesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkMonocleSceneCurves();
  ~vtkMonocleSceneCurves() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMonocleSceneCurves(const vtkMonocleSceneCurves&) = delete;
  void operator=(const vtkMonocleSceneCurves&) = delete;
};

#endif
