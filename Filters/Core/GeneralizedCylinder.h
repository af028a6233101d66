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
 * 2. The cross-section is fitted with cv::fitEllipseDirect (Fitzgibbon's direct least squares).
 *    Its minor/major ratio is |cos γ|, γ the angle between the 3-D axis and the viewing direction.
 *    With two cross-sections the slope cot γ is solved from both (their estimates averaged,
 *    weighted by their major half-axes), and the one whose curve covers more of its ellipse is
 *    the main one (shape, nearer end).
 * 3. The axis is planar and its plane slopes along the projected axis chord d (first centre to
 *    last): axis point i gets z_i = DepthOffset + s · ((c_i − c_0)·d) · cot γ, s = ±1. The sign —
 *    whether the axis runs towards the viewer or away — is the one under which the cross-section
 *    end is the nearer end (the end whose rim is seen whole on a cup seen from above), flipped
 *    by FlipDepth.
 * 4. The cross-section shape: the cross-section curve's samples in the ellipse's frame, the minor
 *    direction divided by the ratio (un-foreshortened), normalised to unit half-width along the
 *    major direction (the limbs touch the section where it is widest across the axis, so a
 *    square-ish section is as wide as its silhouette); it is swept along the 3-D axis,
 *    orthogonal to it, scaled by each radius, its major direction kept perpendicular to the axis
 *    in the image.
 * Result: the 3-D axis points, radii, the tilt γ, and a quad mesh (Rings rings of
 * RingResolution vertices, vertex i·RingResolution + j) with per-vertex image positions for
 * texture coordinates and unit outward normals.
 *
 * Errors: GeneralizedCylinderError for limbs with no symmetry lines, a cross-section too small or
 * degenerate for an ellipse (fewer than 5 distinct points, a major half-axis under 0.5 px, a ratio
 * that is not finite), or one so nearly circular (γ < 5.7°, sin γ < 0.1) that the axis points at
 * the viewer and cot γ would turn the fit's noise into depth.
 */
#ifndef monocle_GeneralizedCylinder_h
#define monocle_GeneralizedCylinder_h

#include "NurbsCurve.h"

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

struct GeneralizedCylinderPart
{
  std::vector<std::array<double, 3>> Axis; ///< 3-D axis points, one per symmetry line
  std::vector<double> Radii;               ///< sweep function: radius at each axis point
  double Tilt = 0;                         ///< γ, radians between the axis and the view direction
  double EllipseCentre[2] = { 0, 0 };      ///< of the fitted cross-section
  double EllipseMajor = 0, EllipseMinor = 0;         ///< half-axes
  double EllipseAngle = 0;                           ///< of the major axis, radians from +x
  std::vector<std::array<double, 3>> Vertices;       ///< rings of RingResolution vertices
  std::vector<std::array<double, 2>> ImagePositions; ///< the vertices' x, y (texture lookup)
  std::vector<std::array<double, 3>> Normals;        ///< unit, outward, one per vertex
  int Rings = 0;
};

/// §4.1.2 for one part. Throws GeneralizedCylinderError.
GeneralizedCylinderPart ReconstructGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const NurbsCurve& crossSection,
  const GeneralizedCylinderParameters& parameters = {});
/// The same with one or two cross-sections (e.g. a cup's rim and the visible half of its base):
/// the axis plane's slope cot γ is the mean of both ellipses' estimates weighted by their major
/// half-axes; the cross-section whose curve covers more of its ellipse gives the shape and the
/// nearer end.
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
