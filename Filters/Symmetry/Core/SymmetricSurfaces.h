// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SymmetricSurfaces.h
 * @brief §4.2 of François & Medioni: bilaterally symmetric objects from one orthographic view —
 *        pairs of symmetric edges lifted to 3-D, grouped into planar surfaces, the occluded half
 *        completed by mirroring.
 *
 * Frame: Monocle's image frame (x right, y up, pixels; z towards the viewer), orthographic
 * projection along z. The symmetry plane has unit normal n = (sin α · s, cos α), where s is the
 * symmetry direction in the image (unit; the projection of n) and α ∈ (0°, 90°) the plane's angle
 * to the image plane, and passes through (0, 0, DepthOffset): n·X = cos α · DepthOffset.
 *
 * 1. Symmetry direction (§4.2): SymmetricParameters::Direction, or estimated from the symmetric
 *    pairs: each pair gives the unit vectors joining its corresponding end points (the pairing of
 *    ends that makes them most parallel; closed curves: their centroids). A partly hidden edge
 *    joins one end to a point that is not its mirror, so the axis is the join most others agree
 *    with (within 2°), refined as the principal eigenvector of Σ v vᵀ over those (Eigen); the
 *    result reports the RMS angle between them and s (DirectionResidual, degrees). The sign of s
 *    chooses between the two depth interpretations (a Necker reversal): a pair's point p (partner
 *    q) lies at (p − q)·s / (2 sin α) in front of the plane, so s points from the hidden half to
 *    the visible half. Estimated, s is signed so that the paired points of the surfaces whose
 *    mirror image is hidden (Mirror, not holding both curves of a pair: a car's near side, a
 *    house's near wall and roof) are in front — their triangles face the viewer and their mirrors
 *    away — whatever the curves' order; without such a surface, s along +x (+y if vertical). A
 *    given Direction keeps its sign. FlipDepth takes −s. A curve whose Partner is itself lies on
 *    the symmetry plane: every point's depth is the plane's there.
 * 2. Correspondences (§4.2.2): every curve of a pair is sampled at Samples parameters; for each
 *    sample p the line through p along s meets the partner at the zero crossings of s × l
 *    (NurbsCurve::IntersectLine); of several, the one continuing the previous match (smoothness)
 *    is kept, or for the first match the one whose tangent is the most parallel. A sample whose
 *    line misses the partner has no visible partner (its depth comes from its surface).
 * 3. Depth of a pair (§4.2.1): for p and its partner q, with t = (q − p)·s and m = (p + q)/2,
 *      z_p = DepthOffset − tan α (s·m) − (t/2) cot α,   z_q = DepthOffset − tan α (s·m) + (t/2) cot
 * α, the only 3-D points on their projection lines that are mirror images through the plane. At α =
 * 45° this is the paper's construct. In the plane's own frame (u along the symmetry axis a ⟂ s, v
 * in the plane across the axis, h along n) a point is (a·p, (s·m)/cos α, (t/2)/sin α): changing α
 * keeps lengths along the axis, scales lengths in the plane across the axis by 1/cos α and lengths
 * across the plane by 1/sin α — the one free aspect ratio of the model. PlaneAngleFromLengthRatio
 * fixes α from one known ratio of two lengths, PlaneAngleFromCameraPolarAngle from the camera's
 * tilt over level ground.
 * 4. Surfaces (§4.2.3): a surface is a group of curves; a plane z = a x + b y + c is fitted (least
 *    squares, Eigen) to the samples of its curves whose depth is known, and the samples without a
 *    partner are put onto it; then the plane is refitted with the occluded points the mirrors add
 *    to its curves (step 5's points) and those samples are put onto the refitted plane. Beyond the
 *    paper: known are also the points of its curves that bound a surface already fitted, and its
 *    corners that such a surface (or a paired curve) reaches — depth propagates from surface to
 *    surface in rounds, each round from what the previous knew (order-free); a surface holding
 *    both curves of a pair is its own mirror image and its plane is fitted containing n (two
 *    unknowns); paired points weigh sin² θ (θ between the edge and s: the match along s moves by
 *    1/sin θ per pixel across the edge) and Tukey's biweight (scale 1.4826 × the median residual,
 *    five reweightings) stops a few bad points pulling the plane (RobustFit). Curve ends within
 *    CornerTolerance are one corner: one vertex of the model, shared by every surface it bounds,
 *    at the least-squares point of those surfaces' planes (weight 100) and of its image position
 *    (weight 1) — with the mirrored planes and image of its mirror corner when that is seen, on
 *    the plane when it is its own — its mirror at its exact mirror image. A curve's kept samples
 *    are chosen once (cv::approxPolyDP per curve), so surfaces sharing it share its vertices.
 *    Beyond the
 *    paper, SymmetrySurface::Quadric fits z = M0 x² + M1 xy + M2 y² + M3 x + M4 y + M5 instead (a
 *    curved panel; at least six points of known depth), and SymmetrySurface::Parallel a plane
 *    parallel to the symmetry plane, n·X = mean of n·X over the known points (a car's side, a
 *    house's long wall: the faces whose mirrors are hidden, with no visible partners but the
 *    corner they share with a face across the plane; one point of known depth). The surface is
 *    triangulated inside the
 *    polygon its curves form when chained end to end, reduced to its corners (cv::approxPolyDP,
 *    0.05 px): CGAL's constrained Delaunay triangulation of the image-plane polygon (plus a grid
 *    of about 16 × 16 inner vertices for a quadric) lifted onto the surface, normals per vertex. A
 * surface with Mirror set also yields its mirror image through the symmetry plane — the occluded
 * half — whose vertices keep the image positions of the visible vertices they mirror (their
 * texture). Every curve's points without a visible partner are mirrored too and reported as the
 * partner's occluded points (Edge::Occluded).
 * 5. Closed (beyond the paper): the boundary loops left are the hidden faces; a loop the mirror
 *    maps onto itself (a house's back gable and floor, a car's rear, floor, boot and bumper) is
 *    closed by the ladder of its segments and their mirror images, from one fixed point (a vertex
 *    on the plane or an edge across it) to the other — planar quadrilaterals across the plane; a
 *    loop whose mirror is another loop is triangulated in its least-squares plane (CGAL) and its
 *    mirror gets the mirror image. The result is checked: every directed edge once, its reverse
 *    once (SymmetryError "the model cannot be closed: …" otherwise).
 *
 * Errors (SymmetryError, SmoothLocalSymmetry.h): fewer than one pair when the direction is to be
 * estimated; a partner index out of range or not naming the curve back; a symmetric pair with no
 * correspondence; a symmetry direction within ParallelTolerance of a pair's mean edge direction
 * (the lines along s would run along the edges); a surface with fewer than three points of known
 * depth or with them on one image line (none a pixel, or 2 % of their extent, off it) after
 * propagation; a parallel surface without any; a surface whose curves enclose less than a quarter
 * of a pixel (all on one line); a surface curve that has no depth at all; α outside (0°, 90°).
 */
#ifndef monocle_SymmetricSurfaces_h
#define monocle_SymmetricSurfaces_h

#include "NurbsCurve.h"
#include "SmoothLocalSymmetry.h" // for SymmetryError

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace monocle
{
struct SymmetricCurve
{
  NurbsCurve Curve; ///< 2-D, the image frame
  /// index of the symmetric curve, −1 for a curve that only bounds surfaces, its own index for
  /// a curve on the symmetry plane (its own mirror image: a gable roof's ridge)
  int Partner = -1;
};

struct SymmetrySurface
{
  int Id = 0;
  std::vector<int> Curves; ///< indices into the curves
  bool Mirror = true;      ///< also build its mirror image (the occluded half)
  bool Quadric = false;    ///< beyond the paper: a curved (quadric) surface instead of a plane
  /// beyond the paper: a plane parallel to the symmetry plane (only its offset is fitted: one
  /// point of known depth is enough); Quadric is then ignored
  bool Parallel = false;
};

struct SymmetricParameters
{
  std::optional<std::array<double, 2>> Direction; ///< s; absent: estimated from the pairs
  double PlaneAngle = 45.0;                       ///< α, degrees, in (0, 90)
  double DepthOffset = 0.0;
  bool FlipDepth = false;         ///< use −s: the other (Necker-reversed) depth interpretation
  int Samples = 200;              ///< per curve, at least 8
  double ParallelTolerance = 5.0; ///< degrees
  /// pixels, in [0, 100]: curve ends closer than this are one corner of the model (one vertex
  /// of every surface it bounds); an end of a pair's curve is the mirror image of its partner's
  /// end within twice this of the line along s through it (the two ends of a curve the mirrors
  /// of the partner's two different ends: the assignment whose offsets across s sum the least),
  /// or two corners that are mirror images in 3-D within three times this
  double CornerTolerance = 1.5;
  /// beyond the paper: Tukey's biweight in the surface fits (off: plain weighted least squares)
  bool RobustFit = true;
  /// beyond the paper: also build the hidden faces that are their own mirror image, so that the
  /// model is a closed, consistently oriented surface (every edge of two triangles)
  bool Closed = false;
};

/// One 3-D point of a curve: its position, its image position (for its texture) and how its depth
/// was found.
struct SymmetricPoint
{
  std::array<double, 3> Position{};
  std::array<double, 2> Image{}; ///< where the photo shows it (its mirror's, for occluded points)
  enum Sources : int
  {
    Paired = 0,  ///< from a visible partner (§4.2.1)
    Surface = 1, ///< put onto its surface's plane (§4.2.3)
    Occluded = 2 ///< the mirror of a point without a visible partner
  };
  int Source = Paired;
};

struct SymmetricEdge
{
  int Curve = 0;                      ///< the curve index
  std::vector<SymmetricPoint> Points; ///< in the curve's parameter order; occluded ones last
};

struct SymmetricSurfaceMesh
{
  int Id = 0;
  bool Mirrored = false; ///< the mirror image of surface Id
  bool Quadric = false;  ///< fitted as a quadric
  /// the visible surface z = M0 x² + M1 xy + M2 y² + M3 x + M4 y + M5 (a plane: M0..M2 = 0)
  std::array<double, 6> Model{};
  std::array<double, 3> Plane{}; ///< M3, M4, M5: the plane (or the quadric's linear part)
  /// per vertex, unit: towards the viewer on the visible surface, reflected on its mirror
  std::vector<std::array<double, 3>> Normals;
  std::vector<SymmetricPoint> Vertices;
  std::vector<std::array<int, 3>> Triangles; ///< counter-clockwise seen from the viewer
  /// per vertex, its index in SymmetricReconstruction::ModelPoints: a corner or curve point
  /// shared by several surfaces (and their mirrors) is one vertex of the model, at one position
  std::vector<int> ModelVertices;
  /// beyond the paper (SymmetricParameters::Closed): a hidden face built to close the model;
  /// Id −1, flat normals (outward), counter-clockwise seen from outside, Source Occluded
  bool Closing = false;
};

struct SymmetricReconstruction
{
  std::array<double, 2> Direction{}; ///< s, unit
  bool DirectionEstimated = false;
  double DirectionResidual = 0.0; ///< degrees, RMS (0 when given)
  int Correspondences = 0;        ///< matched samples over all pairs
  std::vector<SymmetricEdge> Edges;
  std::vector<SymmetricSurfaceMesh> Surfaces;
  /// the model's vertices: every mesh vertex is ModelPoints[ModelVertices[k]], bit for bit
  std::vector<std::array<double, 3>> ModelPoints;
  bool Closed = false; ///< Closed was asked for and every edge is shared by exactly two triangles
};

SymmetricReconstruction ReconstructSymmetricSurfaces(const std::vector<SymmetricCurve>& curves,
  const std::vector<SymmetrySurface>& surfaces, const SymmetricParameters& parameters = {});

/// The 3-D mirror image of X through the symmetry plane of (s, α, DepthOffset).
std::array<double, 3> MirrorPoint(const std::array<double, 3>& x, const std::array<double, 2>& s,
  double planeAngleDegrees, double depthOffset);

/// α from one known ratio of lengths (§4.2's aspect ratio fixed from a metric): `acrossPair` are
/// the image positions of two mirror points (e.g. the ends of a car's width: in 3-D the length
/// |t|/sin α across the plane, t = (q − p)·s), `inPlaneSegment` those of two points on the
/// symmetry plane (e.g. the midpoints of two pairs: in 3-D the length
/// √((a·Δm)² + (s·Δm)²/cos²α)), and `ratio` the known across / in-plane ratio. The ratio falls
/// monotonically with α; the root on [0.5°, 89.5°] is found by bisection (1e-10°). Throws
/// SymmetryError when the ratio cannot be reached in that range.
double PlaneAngleFromLengthRatio(const std::array<double, 2>& s,
  const std::array<std::array<double, 2>, 2>& acrossPair,
  const std::array<std::array<double, 2>, 2>& inPlaneSegment, double ratio);

/// α from the camera's tilt, for an object standing on level ground whose symmetry plane is
/// vertical (a car, a house, a chair), photographed by a camera without roll whose viewing
/// direction makes `polarAngleDegrees` θ with the vertical (0: looking straight down, 90: level;
/// e.g. ETH-80's θ). Under orthography a level direction at azimuth ψ from the image's x axis
/// projects to (cos ψ, sin ψ cos θ), so the image symmetry direction s gives the plane normal's
/// azimuth, tan ψ = |s_y| / (|s_x| cos θ), and the normal's component along the viewing
/// direction, cos α = sin θ |sin ψ|. Either orientation of s, and either image y convention,
/// give the same α. Throws SymmetryError when s is zero, θ is outside (0°, 90°], or the view is
/// accidental (α outside [0.5°, 89.5°]: the plane seen edge-on or face-on).
double PlaneAngleFromCameraPolarAngle(const std::array<double, 2>& s, double polarAngleDegrees);
} // namespace monocle

#endif
