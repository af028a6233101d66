// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleEdgeTracer
 * @brief   a coarse click becomes an edge traced along the saliency crest to its junctions
 *          (§2.2–2.3 of François & Medioni).
 *
 * Input 0: the saliency image of vtkMonocleSaliency (point or cell arrays CurveSaliency,
 * Lambda1, Orientation, JunctionSaliency). Input 1 (optional): seed points, any vtkPointSet, in
 * the image's world coordinates (x = origin + i·spacing; only x and y are used). Seeds can also
 * be given as a list (AddSeedPoint / SetSeedPoints, the ParaView "Seed Points" property, x y
 * pairs) and as seed clicks (SetNumberOfSeedClicks / SetSeedClick, x y z: the ParaView "Seed
 * Clicks" property, the handles of the render view's poly-line widget, which need three
 * components; z is ignored). The points of input 1 come first, then the list, then the seed
 * clicks. A seed's id is its index in that order.
 *
 * Curves of several clicks: when input 1 has a point-data array `CurveId` (one component,
 * integers), its seeds with the same CurveId value (≥ 0) form one curve, from its clicks in
 * point order — the first traced to its stops, each further one joined to the nearer end by the
 * minimal path along the saliency crest and grown on past it (Filters/Tracing/Core/EdgeTracer.h); a
 * further click with no salient edge within SearchRadius is a waypoint the curve is joined to,
 * not a refused seed; seeds
 * with a negative CurveId, and the seed list, are one-click curves. The seed clicks have their
 * own CurveIds (SetSeedClickCurveId, ParaView's "Seed Click Curve Ids"; a click beyond that list
 * has −1, a one-click curve); a CurveId names one curve whichever seeds carry it. Without any
 * CurveId every seed is a one-click curve (seeds on the same crest share one edge).
 *
 * Output 0 (vtkPolyData, "Edges"): one polyline cell per distinct traced edge (seeds on the same
 * crest share one; a closed edge repeats its first point at the end), points at the sub-pixel
 * crest positions in world coordinates, canonically ordered (see
 * Filters/Tracing/Core/EdgeTracer.h). point data  `Tangent` (unit, 3 components, along the chain),
 * `Saliency` (CurveSaliency), `PixelIndex` (2 ints: the integer pixel chain i, j) cell data
 * `SeedId` (the first seed giving the edge), `CurveId` (its seeds' CurveId, −1 for one-click
 * curves), `Closed` (0/1), `MeanSaliency`, `StartJunction`, `EndJunction` (ids of output 1's
 * junctions, −1 for a free end) field data  `SeedEdgeIds` (per seed: its edge's cell id, or −1 if
 * refused), `RefusedSeedIds` and `RefusedSeedReasons` (why each refused seed was refused) Output 1
 * (vtkPolyData, "Junctions"): one vertex per junction where traced edges stop, at the local maximum
 * of JunctionSaliency; point data `NumberOfEdges`, `EdgeIds` (the edges ending there, as many
 * components as the busiest junction needs, padded with −1) and `JunctionSaliency`. Edges that stop
 * at the same junction share it, so the two outputs form a graph.
 *
 * Refused seeds (outside the image, no salient edge within SearchRadius) are reported in field
 * data and with one warning; they never stop the others. Errors (vtkErrorMacro, empty outputs):
 * no or a 3-D saliency image, missing arrays, invalid parameters.
 */
#ifndef vtkMonocleEdgeTracer_h
#define vtkMonocleEdgeTracer_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for the seed list

class MONOCLEFILTERS_EXPORT vtkMonocleEdgeTracer : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleEdgeTracer* New();
  vtkTypeMacro(vtkMonocleEdgeTracer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The seed points (input 1), optional.
  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSeedData(vtkDataObject* seeds) { this->SetInputData(1, seeds); }

  ///@{
  /// The seed list, in world coordinates (x, y), after the points of input 1.
  void AddSeedPoint(double x, double y);
  void RemoveAllSeedPoints();
  int GetNumberOfSeedPoints() const { return static_cast<int>(this->SeedPoints.size() / 2); }
  void GetSeedPoint(int i, double xy[2]) const;
  /// Replaces the list by `count` x y pairs.
  void SetSeedPoints(const double* xy, int count);
  ///@}

  ///@{
  /// The seed clicks, x y z in world coordinates (z is ignored), after the seed list: the handles
  /// of ParaView's poly-line widget (the "Seed Clicks" property). SetNumberOfSeedClicks keeps the
  /// clicks already set (ParaView sets the count, then each click); SetSeedClick beyond the count
  /// extends it.
  void SetNumberOfSeedClicks(int n);
  int GetNumberOfSeedClicks() const { return static_cast<int>(this->SeedClicks.size() / 3); }
  void SetSeedClick(int i, double x, double y, double z);
  void GetSeedClick(int i, double xyz[3]) const;
  ///@}

  ///@{
  /// The CurveId of each seed click (ParaView's "Seed Click Curve Ids"): seed clicks sharing a
  /// CurveId ≥ 0 are one curve's clicks, in click order (see EndsAtClicks); a click beyond the
  /// list, or with a negative CurveId, is a one-click curve.
  void SetNumberOfSeedClickCurveIds(int n);
  int GetNumberOfSeedClickCurveIds() const
  {
    return static_cast<int>(this->SeedClickCurveIds.size());
  }
  void SetSeedClickCurveId(int i, int curveId);
  int GetSeedClickCurveId(int i) const;
  ///@}

  ///@{
  /// Largest distance from a click to its edge, in pixels (default 8).
  vtkSetClampMacro(SearchRadius, double, 0.5, 1000.0);
  vtkGetMacro(SearchRadius, double);
  ///@}

  ///@{
  /// CurveSaliency an edge pixel needs (default 0.3; a clear straight edge scores about 1).
  vtkSetClampMacro(MinimumSaliency, double, 1e-6, 1e6);
  vtkGetMacro(MinimumSaliency, double);
  ///@}

  ///@{
  /// A junction pixel has JunctionSaliency ≥ JunctionThreshold (default 0.2, at most 0.25) and
  /// λ2 ≥ JunctionMinimumLambda2 (default 0.15).
  vtkSetClampMacro(JunctionThreshold, double, 1e-6, 0.25);
  vtkGetMacro(JunctionThreshold, double);
  vtkSetClampMacro(JunctionMinimumLambda2, double, 0.0, 1e6);
  vtkGetMacro(JunctionMinimumLambda2, double);
  ///@}

  ///@{
  /// Pixels within which junctions are refined and merged (default 3).
  vtkSetClampMacro(JunctionRadius, double, 0.5, 100.0);
  vtkGetMacro(JunctionRadius, double);
  ///@}

  ///@{
  /// Pixels a stop may be crossed to a smooth continuation (default 8, the photo settings: a
  /// curve goes on through junctions where it continues smoothly, within BridgeAngle degrees of
  /// its course, default 20; 0: every junction stops the curve, the paper's §2.3). See
  /// Filters/Tracing/Core/EdgeTracer.h.
  vtkSetClampMacro(BridgeLength, double, 0.0, 100.0);
  vtkGetMacro(BridgeLength, double);
  vtkSetClampMacro(BridgeAngle, double, 1.0, 60.0);
  vtkGetMacro(BridgeAngle, double);
  ///@}
  ///@{
  /// Points a one-click edge should have (default 2): when the nearest crest pixel traces fewer
  /// (a texture crest beside the edge), the next nearest crest pixels within SearchRadius are
  /// tried and the first long enough, else the longest, is the click's edge.
  vtkSetClampMacro(MinimumEdgeLength, int, 2, 1000);
  vtkGetMacro(MinimumEdgeLength, int);
  ///@}
  ///@{
  /// With BridgeLength > 0, curves also go on round corners and bends where exactly one crest
  /// branch leaves the stop (a region's outline between its real junctions); default off (the
  /// paper's L junctions stop curves).
  vtkSetMacro(FollowCorners, bool);
  vtkGetMacro(FollowCorners, bool);
  vtkBooleanMacro(FollowCorners, bool);
  ///@}
  ///@{
  /// A curve of several clicks (CurveId) ends at its first and last clicks: the minimal paths
  /// between consecutive clicks, nothing grown past them (the live wire); closed when the last
  /// click comes back to the first. Default off: the curve grows on to its stops.
  vtkSetMacro(EndsAtClicks, bool);
  vtkGetMacro(EndsAtClicks, bool);
  vtkBooleanMacro(EndsAtClicks, bool);
  ///@}
  ///@{
  /// Points of one edge, at most (default 200,000).
  vtkSetClampMacro(MaximumLength, int, 2, VTK_INT_MAX);
  vtkGetMacro(MaximumLength, int);
  ///@}

  /// Seeds refused by the last execution.
  vtkGetMacro(NumberOfRefusedSeeds, int);

protected:
  vtkMonocleEdgeTracer();
  ~vtkMonocleEdgeTracer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SearchRadius = 8.0;
  double MinimumSaliency = 0.3;
  double JunctionThreshold = 0.2;
  double JunctionMinimumLambda2 = 0.15;
  double JunctionRadius = 3.0;
  int MaximumLength = 200000;
  double BridgeLength = 8.0;
  double BridgeAngle = 20.0;
  int MinimumEdgeLength = 2;
  bool FollowCorners = false;
  bool EndsAtClicks = false;
  int NumberOfRefusedSeeds = 0;
  std::vector<double> SeedPoints;
  std::vector<double> SeedClicks; // x y z per click
  std::vector<int> SeedClickCurveIds;

private:
  vtkMonocleEdgeTracer(const vtkMonocleEdgeTracer&) = delete;
  void operator=(const vtkMonocleEdgeTracer&) = delete;
};

#endif
