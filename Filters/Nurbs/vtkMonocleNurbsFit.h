// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleNurbsFit
 * @brief   every polyline becomes a compact NURBS curve within tolerance (§3 of François &
 *          Medioni).
 *
 * Input: vtkPolyData polylines, e.g. the edges of vtkMonocleEdgeTracer, in the XY plane (the fit
 * uses x and y; the curve keeps the first point's z). A polyline whose first and last point ids
 * are the same, or whose cell data `Closed` is 1, is fitted as a closed, periodic curve.
 *
 * Output 0 ("Curves"): each fitted curve sampled as a polyline (SamplesPerSpan points per knot
 * span), with the input cell's data passed through and
 *   cell data   `Order`, `NumberOfControlPoints`, `PolygonControlPoints` (the paper's count,
 *               §3.1.1), `MaxError` and `RmsError` (points → curve: the input points' distances
 *               to the curve), `CurveToPolylineError` (curve → polyline: the largest distance of
 *               a curve point to the input polyline), `HausdorffError` (the larger of the two:
 *               the two-sided distance the tolerance bounds), `NoiseLevel` (the input's own
 *               noise estimate), all in world units (pixels for a photo of spacing 1);
 *               `Fallback` (1: no curve of the order held the tolerance both ways with fewer
 *               control points than input points, and the curve is the order-2 polygon of the
 *               input's dominant points — a warning names such cells), `ToleranceBelowNoise`
 *               (1: Tolerance < NoiseLevel), `Closed`, `KnotOffset`, `ControlPointOffset`
 *   field data  `Knots`, `Weights` (1 component) and `ControlPoints` (3) of all curves one after
 *               the other: curve c's knots are Knots[KnotOffset(c) …] (NumberOfControlPoints +
 *               Order of them), its control points ControlPoints[ControlPointOffset(c) …];
 *               and the input's field data (the relations of Labels.h) passed on
 *   point data  `Parameter` (u of the sample) and `Tangent` (unit)
 * Output 1 ("ControlPolygons"): each curve's control polygon as a polyline.
 * Cells that cannot be fitted (fewer than two distinct points) are left out, with a warning and
 * field data `FailedCellIds` / `FailedCellReasons`.
 *
 * The curves can be saved as free-form OBJ (`cstype bspline` / `curv`) or JSON with WriteOBJ /
 * WriteJSON after an update, and read back with vtkMonocleNurbsReader. The numeric contract is
 * in Filters/Nurbs/Core/NurbsCurve.h.
 */
#ifndef vtkMonocleNurbsFit_h
#define vtkMonocleNurbsFit_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MONOCLEFILTERS_EXPORT vtkMonocleNurbsFit : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleNurbsFit* New();
  vtkTypeMacro(vtkMonocleNurbsFit, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FitModes
  {
    TOLERANCE = 0,  ///< HausdorffError ≤ Tolerance with as few control points as found
    FIXED_COUNT = 1 ///< the paper's control-point count (§3.1.1), errors (both ways) reported
  };
  enum Parameterizations
  {
    CHORD_LENGTH = 0,
    CENTRIPETAL = 1
  };

  ///@{
  /// Order d of the curves, 2..10 (default 3, as in the paper: quadratic pieces).
  vtkSetClampMacro(Order, int, 2, 10);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /// Largest two-sided distance between a curve and its input polyline (input points → curve and
  /// curve → polyline), in world units (default 0.5).
  vtkSetClampMacro(Tolerance, double, 1e-6, 1e6);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  vtkSetClampMacro(FitMode, int, TOLERANCE, FIXED_COUNT);
  vtkGetMacro(FitMode, int);
  vtkSetClampMacro(Parameterization, int, CHORD_LENGTH, CENTRIPETAL);
  vtkGetMacro(Parameterization, int);
  ///@}

  ///@{
  /// Samples per knot span of output 0 (default 10).
  vtkSetClampMacro(SamplesPerSpan, int, 1, 1000);
  vtkGetMacro(SamplesPerSpan, int);
  ///@}

  ///@{
  /// Write the curves of the last update as free-form OBJ or JSON; false (and an error) if the
  /// file cannot be written.
  bool WriteOBJ(const char* fileName);
  bool WriteJSON(const char* fileName);
  ///@}

  /// Curves fitted by the last update.
  int GetNumberOfCurves() const;

protected:
  vtkMonocleNurbsFit();
  ~vtkMonocleNurbsFit() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 3;
  double Tolerance = 0.5;
  int FitMode = TOLERANCE;
  int Parameterization = CHORD_LENGTH;
  int SamplesPerSpan = 10;

private:
  struct Internals;
  Internals* Impl;
  vtkMonocleNurbsFit(const vtkMonocleNurbsFit&) = delete;
  void operator=(const vtkMonocleNurbsFit&) = delete;
};

#endif
