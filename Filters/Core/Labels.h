// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Labels.h
 * @brief The labelling contract: how a person says what a traced curve is. One definition for
 *        every reconstruction stage (§4.1, §4.2), the widget and the scene file.
 *
 * On a vtkPolyData of NURBS curves (output 0 of vtkMonocleNurbsFit or vtkMonocleNurbsReader,
 * one cell per curve) the labels are cell data:
 * - `Label` (integer array, one component): a CurveLabel value; a missing array means every
 *   curve is Unlabelled.
 * - `PartId` (integer array, one component, ≥ 0): the part of the object the curve belongs to;
 *   a missing array means every curve is in part 0.
 * Relations between parts are field data:
 * - `Attachments` (integer array, two components per tuple): (child PartId, parent PartId) — the
 *   child (e.g. a mug's handle) is attached to the parent (its body), which fixes the child's
 *   free depth offset (§4.1). Each part has at most one parent and the relation has no cycle.
 * - `FlipDepthPartIds` (integer array, one component): the PartIds whose depth sign (the §4.1.2
 *   ellipse ambiguity) is flipped relative to the filter's FlipDepth.
 * - `PartDepthOffsets` (two components per tuple): (PartId, depth offset) replacing the filter's
 *   DepthOffset for that part (an attached part's depth comes from its parent instead).
 * Bilateral symmetry (§4.2):
 * - `Partner` (integer cell data): the `CurveId` of the curve's symmetric partner, −1 for none;
 *   partners name each other.
 * - `Surfaces` (integer field data, two components per tuple): (SurfaceId, CurveId) — the curve
 *   bounds that surface (a curve may bound several); `UnmirroredSurfaceIds` (one component): the
 *   surfaces whose mirror image is not to be built; `QuadricSurfaceIds` (one component): the
 *   surfaces fitted as quadrics (curved panels) instead of planes; `ParallelSurfaceIds` (one
 *   component): the surfaces fitted as planes parallel to the symmetry plane (a car's side).
 * - `CurveId` (integer cell data): the curve's id in the scene; without it a curve's id is its
 *   cell index.
 * A generalized-cylinder part (§4.1) is two LimbEdge curves and one CrossSection curve with the
 * same PartId; Unlabelled curves are ignored. Values outside the enumeration are an error.
 */
#ifndef monocle_Labels_h
#define monocle_Labels_h

namespace monocle
{
enum CurveLabel : int
{
  Unlabelled = 0,
  LimbEdge = 1,      ///< an occluding contour of a part's side (§4.1.1)
  CrossSection = 2,  ///< a part's cross-section seen end-on, usually an ellipse (§4.1.2)
  SymmetricPair = 3, ///< one of two bilaterally symmetric curves (§4.2)
  Surface = 4,       ///< a boundary of a surface patch (§4.2)
};
constexpr int CurveLabelCount = 5;
/// The CurveLabel values by their C++ names (the names ParaView's Clicks panel takes, beside the
/// scene file's own: SceneLabelName in Scene.h).
inline constexpr const char* CurveLabelNames[CurveLabelCount] = { "Unlabelled", "LimbEdge",
  "CrossSection", "SymmetricPair", "Surface" };

constexpr const char* LabelArrayName = "Label";
constexpr const char* PartIdArrayName = "PartId";
constexpr const char* AttachmentsArrayName = "Attachments";
constexpr const char* FlipDepthPartIdsArrayName = "FlipDepthPartIds";
constexpr const char* PartDepthOffsetsArrayName = "PartDepthOffsets";
constexpr const char* CurveIdArrayName = "CurveId"; ///< a curve's id in the scene file (Scene.h)
constexpr const char* PartnerArrayName = "Partner";
constexpr const char* SurfacesArrayName = "Surfaces";
constexpr const char* UnmirroredSurfaceIdsArrayName = "UnmirroredSurfaceIds";
constexpr const char* QuadricSurfaceIdsArrayName = "QuadricSurfaceIds";
constexpr const char* ParallelSurfaceIdsArrayName = "ParallelSurfaceIds";
} // namespace monocle

#endif
