// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Perspective.h
 * @brief §4 under a perspective camera (issue 18): calibration from vanishing points, a circle's
 *        pose from its ellipse, and §4.1.2's generalized cylinder seen from a point.
 *
 * Frame: Camera.h's (perspective: centre at the origin, looking down −z; image frame x right,
 * y up, in pixels).
 *
 * Numeric contract
 * ----------------
 * 1. Vanishing points (the classical method, as fSpy's): each direction is given by two image
 *    lines (two points each) that are parallel in the scene; their vanishing point is the lines'
 *    homogeneous intersection. Two orthogonal directions with the principal point p assumed
 *    give f² = −(v₁ − p)·(v₂ − p); three mutually orthogonal ones give p as the orthocentre of
 *    the triangle v₁v₂v₃ and f from the first two. The focal length's uncertainty is the linear
 *    propagation of an independent, isotropic error of EndpointSigma pixels on every line end
 *    (central differences of f over each of the 16 or 24 coordinates, 10⁻³ px steps).
 *    Errors (PerspectiveError): lines of one direction parallel in the image (the vanishing
 *    point at infinity fixes no focal length: that direction is parallel to the image plane), a
 *    line whose two points coincide, f² ≤ 0 (the directions cannot be orthogonal with that
 *    principal point: a wrong pairing or the wrong principal point), or a degenerate triangle.
 * 2. A circle's pose from its ellipse: the ellipse's conic C is back-projected to the cone
 *    Q = Kᵀ C K of the rays d (m ∝ K d, m the image point); with Q's eigenvalues ordered so that
 *    λ₁ ≥ λ₂ > 0 > λ₃ (Q's sign flipped when needed), the planes that cut the cone in circles
 *    have the normals n ∝ √(λ₁ − λ₂) e₁ ± √(λ₂ − λ₃) e₃ — the classical two solutions (one when
 *    λ₁ = λ₂: the circle faces the camera). Each circle's centre lies on the ray Q⁻¹ n (the pole
 *    of the plane's vanishing line); the distance follows from the radius. Normals are returned
 *    facing the camera (n·centre < 0). Under orthography the two solutions are today's two-fold
 *    ellipse ambiguity; under perspective they differ, and the limbs choose (3.).
 * 3. The generalized cylinder (§4.1.2 with the paper's constraints, the axis straight): the
 *    pose of the cross-section facing the camera (the one covering more of its ellipse) gives
 *    the axis direction n. Its two solutions project the axis to the same image line, and the
 *    plane through that line and the camera centre mirrors one limb's lines of sight onto the
 *    other's for either axis: the limbs' symmetry cannot choose. A second, coaxial section
 *    does: the kept pose is the one whose normal is nearer one of the second ellipse's two
 *    (exact for coaxial circles). With one section, the one whose sweep is nearer constant
 *    (the smaller relative taper |dR/ds|·range/mean R of the limbs' radii: the wrong axis of a
 *    cylinder reads as a cone) — an assumption, as the paper's constant cross-section is.
 *    PoseAmbiguity: the rejected pose's misfit over the kept one's (near 1: no clear choice). The
 *    axis runs from that circle's centre away from the camera's side (towards the limbs). Each
 *    limb point's line of sight is tangent to the surface; its common perpendicular with the
 *    axis line gives the axis station and the radius (exact for a cylinder: the radius vector at
 *    a contour point is orthogonal both to the axis and to the line of sight). A second,
 *    coaxial cross-section (a cup's base) fixes the far end exactly: its centre is where the ray
 *    Q_b⁻¹ n meets the axis (the closest point). Scale: the facing section's centre is put at
 *    distance f from the camera, where one model unit is one pixel (about the orthographic
 *    scale). Tilt is the angle between the axis and the optical axis (−z).
 *    The mesh: rings of RingResolution vertices, circles orthogonal to the axis at each
 *    symmetry line's station with its radius, ImagePositions the vertices projected (texture),
 *    Normals radial (exact for a cylinder; a tapered part's lean along the axis is left out).
 *    Errors: GeneralizedCylinderError (its messages, as the orthographic path) and
 *    PerspectiveError for an orthographic camera, an ellipse that is not one under the camera
 *    (the cone's eigenvalues not of signature (2, 1)), or an axis seen end on.
 * 4. Two coaxial circles fix the focal length (issue 18's "from the object itself"): for the
 *    true f the two ellipses' poses share a normal; FocalLengthFromCoaxialCircles minimises the
 *    angle between the best-matching pair of normals over f (golden section on log f in
 *    [0.1, 20]·the ellipses' extent) and reports the residual angle.
 */
#ifndef monocle_Perspective_h
#define monocle_Perspective_h

#include "Camera.h"
#include "GeneralizedCylinder.h"

#include <array>
#include <stdexcept>
#include <vector>

namespace monocle
{
class PerspectiveError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// An image line through two points (image frame).
struct ImageLine
{
  std::array<double, 2> A{}, B{};
};

/// Two image lines that are parallel in the scene: one direction.
struct ImageLinePair
{
  ImageLine First, Second;
};

struct VanishingPointCalibration
{
  double FocalLength = 0;            ///< pixels
  double FocalLengthUncertainty = 0; ///< one standard deviation, pixels (contract 1)
  std::array<double, 2> PrincipalPoint{};
  std::vector<std::array<double, 2>> VanishingPoints;
};

/// The scene-parallel lines' meeting point. Throws PerspectiveError when they are parallel in the
/// image (within 10⁻⁹ of the lines' scale) or a line's two points coincide.
std::array<double, 2> VanishingPoint(const ImageLinePair& pair);

/// Contract 1, the principal point assumed (the photo's centre, when not cropped).
VanishingPointCalibration CalibrateFromVanishingPoints(const ImageLinePair& direction1,
  const ImageLinePair& direction2, const std::array<double, 2>& principalPoint,
  double endpointSigma = 1.0);
/// Contract 1 with a third orthogonal direction: the principal point is found too.
VanishingPointCalibration CalibrateFromThreeVanishingPoints(const ImageLinePair& direction1,
  const ImageLinePair& direction2, const ImageLinePair& direction3, double endpointSigma = 1.0);

/// An image ellipse: centre, half-axes, the major axis' angle from +x (radians).
struct ImageEllipse
{
  std::array<double, 2> Centre{};
  double Major = 0, Minor = 0, Angle = 0;
};

/// Fitzgibbon's direct least-squares ellipse in double precision (Halir and Flusser's stable
/// form, on centred and scaled points). Throws PerspectiveError for fewer than 5 points or no
/// ellipse.
ImageEllipse FitImageEllipse(const std::vector<std::array<double, 2>>& points);

struct CirclePose
{
  std::array<double, 3> Centre{};
  std::array<double, 3> Normal{}; ///< unit, facing the camera
  double Radius = 0;
};

/// Contract 2: the two poses of a circle of `radius` whose image is `ellipse` (equal when the
/// circle faces the camera). Throws PerspectiveError.
std::array<CirclePose, 2> CirclePosesFromEllipse(
  const ImageEllipse& ellipse, const Camera& camera, double radius);

struct PerspectiveGeneralizedCylinder
{
  GeneralizedCylinderPart Part;      ///< Axis, Radii, Tilt, EndTangents, mesh (contract 3)
  CirclePose Section;                ///< the facing cross-section's pose (model units)
  double PoseAmbiguity = 0;          ///< rejected pose's misfit / kept pose's (contract 3)
  bool FarEndFromSection = false;    ///< the far end fixed by a second, coaxial section
  std::array<double, 3> AxisStart{}; ///< the facing section's centre
  std::array<double, 3> AxisEnd{};   ///< the far end's axis point
  std::array<double, 3> Direction{}; ///< unit, from AxisStart to AxisEnd
};

/// Contract 3. Throws GeneralizedCylinderError or PerspectiveError.
PerspectiveGeneralizedCylinder ReconstructPerspectiveGeneralizedCylinder(const NurbsCurve& limb1,
  const NurbsCurve& limb2, const std::vector<NurbsCurve>& crossSections, const Camera& camera,
  const GeneralizedCylinderParameters& parameters = {});

struct CoaxialCalibration
{
  double FocalLength = 0;   ///< pixels
  double ResidualAngle = 0; ///< radians between the two circles' normals at that focal length
};

/// Contract 4. Throws PerspectiveError.
CoaxialCalibration FocalLengthFromCoaxialCircles(const ImageEllipse& first,
  const ImageEllipse& second, const std::array<double, 2>& principalPoint);
} // namespace monocle

#endif
