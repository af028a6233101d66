// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PerspectiveSymmetry.h
 * @brief §4.2's bilateral symmetry under a perspective camera (issue 18): the symmetry direction
 *        becomes the vanishing point of the lines joining symmetric points, the depths follow the
 *        back-projected rays.
 *
 * Frame: Camera.h's (perspective: centre at the origin, looking down −z; image frame x right,
 * y up, pixels). The model is known up to one scale; as for Perspective.h's cylinders, it is put
 * where one model unit is one pixel: the mean depth of its vertices is −f.
 *
 * Numeric contract
 * ----------------
 * 1. The vanishing point v (unless given): every symmetric pair of open curves (not a curve on
 *    the plane, not closed) gives the two lines joining its corresponding ends (the pairing of
 *    ends whose joins are nearer parallel, as SymmetricSurfaces.h's step 1; for the moderate
 *    perspective of a photo the other pairing crosses; an end shared by both curves — two rakes
 *    meeting at the ridge — is its own mirror image and chooses its pairing). Partly hidden
 *    edges join one end to a
 *    point that is not its mirror, so v is the meeting point most joins agree with: the
 *    candidate of every two joins, the one with the most joins passing within 2° of it (ties:
 *    the smaller sum of angles), refined over those joins as the smallest eigenvector of
 *    Σ l lᵀ (lines in centred, scaled homogeneous coordinates), then refitted without the joins
 *    more than 5 × the median angle (and 0.02°) off it (a hidden end's join that passed within
 *    2°), at most three times. With PlaneAngle α known, v is the point of the circle
 *    |v − p| = f tan α (contract 2's α) whose azimuth minimises the squared angles of those joins
 *    (a scan of 3600 azimuths, then golden section): the orthographic harness's "true α",
 *    under perspective. VanishingResidual: their RMS
 *    angle to v, degrees.
 * 2. The symmetry plane's normal is the direction of the ray through v, turned to face the
 *    camera: n ∝ (pₓ − vₓ, p_y − v_y, f) (p the principal point). Under perspective it is fixed
 *    by v — there is no Necker reversal and no free plane angle (SymmetricParameters' PlaneAngle
 *    and Direction are replaced by it: α = acos n_z, s = (n_x, n_y)/|(n_x, n_y)|, so s points
 *    from v towards p; FlipDepth is refused).
 * 3. Depths: the image is taken, by a fixed-point iteration, to the scaled-orthographic image in
 *    which §4.2 is exact: each curve's control points x go to u = p + (x − p)(f − z)/f, z the
 *    depth (relative to the model's mean, towards the camera) that the previous reconstruction
 *    gives the curve's point at the control point's Greville abscissa, and
 *    ReconstructSymmetricSurfaces runs on the u-curves with (s, α) of 2. The first round's
 *    depths are those of the homography that fixes p and sends v to infinity (u − p =
 *    (x − p)/(1 + k·(x − p)), k = −(v − p)/|v − p|²): its joins are parallel to s, as §4.2's
 *    correspondences need (depth 0 would leave them converging). At the fixed point every
 *    3-D point (u − p, z − f) projects through the camera onto the photo's curve: the joins are
 *    the rays' mirror pairs and the surfaces' points lie on their rays. Exact for straight edges
 *    (order-2 curves: a 3-D segment's image is a segment); for curved edges the control points'
 *    warp approximates the curve's (the error shrinks with the control polygon). Up to
 *    MaxIterations (default 100) rounds, until no control point moves more than 10⁻⁸ of the
 *    curves' extent. Once a round moves them more than 0.9 × the round before (a two-cycle: the
 *    nearest curve point, whose depth is read, can alternate between two samples of a corner
 *    when the corners are drawn with error), each depth moves halfway to the new one. A stall
 *    below StallTolerance (default 0.05 px, below any hand's error) is accepted at MaxIterations
 *    or once ten damped rounds have not halved the change;
 *    Iterations and the last round's largest move (Change, pixels) are reported. The last round
 *    alone builds the closing faces and checks ParallelTolerance (the rounds before use 0.01°:
 *    an edge may pass near s in a round's image and not in the fixed point's).
 * 4. The result: SymmetricReconstruction in Camera.h's frame (a translation of the u-frame: the
 *    normals, triangles and model vertices are the orthographic run's), the surfaces' Model and
 *    Plane rewritten for it, every point's Image its projection through the camera (a mirrored
 *    or occluded point: its 3-D mirror's projection, the photo's pixel that textures it).
 *    ReprojectionError: the largest distance, pixels, between a visible curve point's projection
 *    and its curve. With an orthographic camera the result is ReconstructSymmetricSurfaces's,
 *    bit for bit (no vanishing point: Perspective false).
 *
 * Errors (PerspectiveError): fewer than two joins (or none agreeing) when v is to be found; v at
 * infinity or at the principal point (the plane seen edge-on or face-on: α not in (0°, 90°));
 * FlipDepth under perspective; no convergence within MaxIterations (the last change above
 * StallTolerance); a point behind the camera; plus SymmetricSurfaces.h's SymmetryError.
 */
#ifndef monocle_PerspectiveSymmetry_h
#define monocle_PerspectiveSymmetry_h

#include "Camera.h"
#include "Perspective.h"
#include "SymmetricSurfaces.h"

#include <array>
#include <optional>
#include <vector>

namespace monocle
{
struct PerspectiveSymmetricParameters
{
  SymmetricParameters Symmetry; ///< PlaneAngle, Direction ignored under perspective (contract 2)
  /// the symmetry lines' vanishing point (image frame); absent: found from the pairs (1.)
  std::optional<std::array<double, 2>> VanishingPoint;
  /// the symmetry plane's angle to the image plane when known (degrees, in (0, 90): e.g.
  /// PlaneAngleFromCameraPolarAngle's): v is then found on the circle |v − p| = f tan α (1.)
  std::optional<double> PlaneAngle;
  int MaxIterations = 100;      ///< of contract 3's fixed point, at least 1
  double StallTolerance = 0.05; ///< pixels: a stalled iteration's change accepted (contract 3)
};

struct PerspectiveSymmetricReconstruction
{
  SymmetricReconstruction Model; ///< Camera.h's frame (contract 4)
  bool Perspective = false;      ///< false: the orthographic path (nothing below is set)
  std::array<double, 2> VanishingPoint{};
  bool VanishingPointEstimated = false;
  double VanishingResidual = 0;   ///< degrees, RMS over the joins kept (0 when given)
  int Joins = 0;                  ///< joins kept for v
  std::array<double, 3> Normal{}; ///< unit, facing the camera (contract 2)
  double PlaneAngle = 0;          ///< degrees, α = acos n_z
  int Iterations = 0;
  double Change = 0;            ///< pixels, the last round's largest control-point move
  double ReprojectionError = 0; ///< pixels (contract 4)
};

/// Contracts 1–4. Throws PerspectiveError or SymmetryError.
PerspectiveSymmetricReconstruction ReconstructPerspectiveSymmetricSurfaces(
  const std::vector<SymmetricCurve>& curves, const std::vector<SymmetrySurface>& surfaces,
  const Camera& camera, const PerspectiveSymmetricParameters& parameters = {});
} // namespace monocle

#endif
