// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GeneralizedCylinder.h
 * @brief §4.1.2 of the paper: one generalized-cylinder part from its two limb edges and a
 *        cross-section, under orthographic projection (the first Core piece of issue 5).
 *
 * Numeric contract
 * ----------------
 * Image frame x, y (VTK's, y up), z towards the viewer; the depth of a part is free up to an
 * offset: the first axis point gets z = DepthOffset.
 * 1. The symmetry lines of the limbs (SmoothLocalSymmetry.h): their centres are the projected
 *    axis, their half-lengths the radius at each axis point (the sweep function).
 * 2. Each cross-section is fitted with cv::fitEllipseDirect (Fitzgibbon's direct least squares)
 *    and belongs to the axis end nearest its centre (two sections at one end are refused). Its
 *    minor/major ratio is |cos γ|, γ the angle between the axis' tangent at that end and the
 *    viewing direction; its minor direction is the tangent's image direction m (a circle
 *    orthogonal to the axis projects so, however the axis bends before it; for a near-circle,
 *    ratio > 0.95, the direction of the symmetry lines' centres over the last 3 % of the axis).
 * 3. The axis is planar (the paper's): z_i = DepthOffset + g·(c_i − c_0), g the image gradient
 *    of its plane. Each section gives one equation g·m = ±cot γ.
 *    - Two sections whose ends' directions differ by 10° or more in the image fix g exactly,
 *      given the relative sign of their equations, which the ellipses leave two-fold (each
 *      circle's ellipse is): the axis' depth is taken as monotonic between the ends (towards
 *      the viewer at both or away at both: one cap faces the viewer, the other away, as on a
 *      straight part), except when both sections are seen in part (each covering under 3/4 of
 *      its ellipse, within 1/4 of each other): then both caps face away and the axis turns
 *      back in depth between them (BothSeenInPart). An axis whose both caps face the viewer (a
 *      U seen from above, both ends traced whole) is read as monotonic: not inferred.
 *    - One section, or two whose ends are parallel in the image (a straight part, a symmetric
 *      S-bend), measure the slope along m only: the plane's steepest slope is then ASSUMED
 *      along the projected chord d (first centre to last), g = λd, λ from the section(s)
 *      (weighted by their major half-axes); AxisPlaneAssumed is set. Refused when the end's
 *      direction is more than 60° from the chord (d·m < 0.5: so bent an axis cannot be fixed by
 *      that assumption; draw the other end's cross-section).
 *    The sign (towards the viewer or away), reported in Depth: with one section its end faces
 *    the viewer (the nearer end, a cup's rim seen from above); with two, the one whose curve
 *    covers at least 0.25 more of its ellipse faces the viewer (a whole rim, a base's visible
 *    half; Coverage); both seen in part with ends not parallel, as above; otherwise a tie (both
 *    given whole, or both halves of a straight part — orthographic images of it are then the
 *    same both ways, a Necker reversal) and the one higher in the
 *    image faces the viewer (a part standing on a table seen from above; ends level within
 *    1 : 4, the one on the right; UpperSectionFaces). FlipDepth turns any of them over
 *    (DepthFlipped). Tilt is the 3-D chord's angle with the view; EndTangents the axis'
 *    direction at each end.
 * 4. The cross-section shape: the cross-section curve's samples in the ellipse's frame, the minor
 *    direction divided by the ratio (un-foreshortened), normalised to unit half-width along the
 *    major direction (the limbs touch the section where it is widest across the axis, so a
 *    square-ish section is as wide as its silhouette); it is swept along the 3-D axis,
 *    orthogonal to it, scaled by each radius, its major direction kept perpendicular to the axis
 *    in the image.
 * Result: the 3-D axis points, radii, the tilt, the end directions, the depth sign's evidence
 * (Depth, DepthFlipped, AxisPlaneAssumed), and a quad mesh (Rings rings of
 * RingResolution vertices, vertex i·RingResolution + j) with per-vertex image positions for
 * texture coordinates and unit outward normals.
 *
 * Errors: GeneralizedCylinderError for limbs with no symmetry lines, a cross-section too small or
 * degenerate for an ellipse (fewer than 5 distinct points, a major half-axis under 0.5 px, a ratio
 * that is not finite), a near-line one (minor/major ratio under 0.02: a shallow arc fits an
 * ellipse of no width, which would read as an axis exactly in the image plane with a shape
 * divided by that ratio) or one covering under 15 % of its ellipse (a short arc does not fix
 * one), one so nearly circular (γ < 5.7°, sin γ < 0.1) that the axis points at the viewer and
 * cot γ would turn the fit's noise into depth, two sections at one end, and an axis plane that
 * cannot be fixed (above).
 */
#ifndef monocle_GeneralizedCylinder_h
#define monocle_GeneralizedCylinder_h

#include "NurbsCurve.h"
#include "SmoothLocalSymmetry.h"

#include <array>
#include <stdexcept>
#include <vector>

namespace monocle
{

class GeneralizedCylinderError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct GeneralizedCylinderParameters
{
  double DepthOffset = 0.0;
  bool FlipDepth = false;
  int RingResolution = 36; ///< vertices per cross-section ring
  int Samples = 200;       ///< samples of the symmetry computation and of the cross-section
};

/// How the depth sign of a part was chosen (ReconstructGeneralizedCylinder's step 3).
enum class GeneralizedCylinderDepth
{
  OneSection,        ///< one cross-section: its end faces the viewer
  Coverage,          ///< two: the one covering more of its ellipse faces the viewer
  UpperSectionFaces, ///< two that tie on coverage: the one higher in the image faces the viewer
  BothSeenInPart,    ///< two seen in part, ends not parallel: both caps face away (see step 3)
};

struct GeneralizedCylinderPart
{
  std::vector<std::array<double, 3>> Axis; ///< 3-D axis points, one per symmetry line
  std::vector<double> Radii;               ///< sweep function: radius at each axis point
  double Tilt = 0; ///< radians between the 3-D chord (first axis point to last) and the view
  /// the axis' unit 3-D direction at its first and last point (first to last)
  std::array<std::array<double, 3>, 2> EndTangents{};
  double AxisPlaneGradient[2] = { 0, 0 }; ///< g: dz per image x and y along the axis plane
  bool AxisPlaneAssumed = false; ///< g's component across the chord assumed (one section...)
  GeneralizedCylinderDepth Depth = GeneralizedCylinderDepth::OneSection; ///< the sign's evidence
  bool DepthFlipped = false;                         ///< FlipDepth turned the chosen sign over
  double EllipseCentre[2] = { 0, 0 };                ///< of the fitted cross-section
  double EllipseMajor = 0, EllipseMinor = 0;         ///< half-axes
  double EllipseAngle = 0;                           ///< of the major axis, radians from +x
  std::vector<std::array<double, 3>> Vertices;       ///< rings of RingResolution vertices
  std::vector<std::array<double, 2>> ImagePositions; ///< the vertices' x, y (texture lookup)
  std::vector<std::array<double, 3>> Normals;        ///< unit, outward, one per vertex
  int Rings = 0;
};

/// §4.1.1's first step, the same under every camera: checks the parameters (RingResolution ≥ 3,
/// Samples ≥ 8) and the number of cross-sections (one or two), and gives the limbs' smooth local
/// symmetry (at least two symmetry lines). Throws GeneralizedCylinderError saying what is missing.
SymmetryAxis LimbSymmetryAxis(const NurbsCurve& limb1, const NurbsCurve& limb2,
  std::size_t crossSections, const GeneralizedCylinderParameters& parameters);

/// §4.1.2 for one part. Throws GeneralizedCylinderError.
GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const NurbsCurve& crossSection,
  const GeneralizedCylinderParameters& parameters = {});
/// The same with one or two cross-sections (e.g. a cup's rim and the visible half of its base,
/// or a bent tube's two ends): the axis plane from both (step 3); the one facing the viewer
/// gives the shape and the reported ellipse (on a tie, the one covering more of its ellipse).
GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections,
  const GeneralizedCylinderParameters& parameters = {});

/// One relation of a part graph (a mug's handle attached to its body): indices into the parts.
struct PartAttachment
{
  int Child = 0;
  int Parent = 0;
};

/// Multi-part objects (§4.1): each part's depth is free under orthography; an attachment fixes
/// the child's. The joint is the child's axis end nearest, in the image, to the parent's
/// projected axis; it gets the parent's axis depth at the nearest point of that axis (the limbs
/// of a part lie at its axis depth, so a handle joining the body at its silhouette joins it
/// there). Children are shifted after their parents, so chains (a lid's knob on the lid on the
/// pot) come out in one frame; only z changes (Axis, Vertices). Throws GeneralizedCylinderError
/// for an index out of range, a part attached to itself or to two parents, or a cycle.
void AttachParts(
  std::vector<GeneralizedCylinderPart>& parts, const std::vector<PartAttachment>& attachments);

} // namespace monocle

#endif
