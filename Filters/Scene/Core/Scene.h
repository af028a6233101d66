// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Scene.h
 * @brief The scene file: the persisted form of what a person did on one photo — the photo, the
 *        clicks and drawn curves with their labels, the relations between them and every free
 *        parameter — so that a model can be stored, shared and rebuilt bit for bit.
 *
 * Format (JSON, UTF-8; `docs/scene-format.md` is the full schema with an example):
 * @code{.json}
 * { "format": "monocle-scene", "version": 1,
 *   "photo": { "path": "coffee.png", "width": 600, "height": 400, "sha256": "…64 hex…" },
 *   "saliency":  { "scale": 5, "lowThreshold": 20, "highThreshold": 60, "angularExponent": 4 },
 *   "tracing":   { "searchRadius": 8, "minimumSaliency": 0.05, "junctionThreshold": 0.05,
 *                  "junctionMinimumLambda2": 0, "junctionRadius": 3, "maximumLength": 100000,
 *                  "bridgeLength": 8, "bridgeAngle": 20, "minimumEdgeLength": 15,
 *                  "followCorners": false, "endsAtClicks": true },
 *   "fitting":   { "order": 3, "tolerance": 0.5 },
 *   "cylinders": { "ringResolution": 48, "samples": 100, "flipDepth": false, "depthOffset": 0,
 *                  "capping": false, "mirrorBackTexture": false },
 *   "symmetry":  { "direction": [1, 0], "planeAngle": 45, "depthOffset": 0 },
 *   "camera":    { "model": "perspective", "focalLength35mm": 50, "principalPoint": [300, 200] },
 *   "curves": [ { "id": 0, "label": "limb", "part": 0, "seed": [190, 185] },
 *               { "id": 2, "label": "cross-section", "part": 0, "closed": true,
 *                 "points": [[176, 110], [201, 260], …] },
 *               { "id": 5, "label": "symmetric", "partner": 6, "seed": [..] },
 *               { "id": 7, "label": "limb", "part": 1, "seeds": [[40, 12], [60, 90]] } ],
 *   "parts": [ { "id": 0 }, { "id": 1, "parent": 0, "flipDepth": true } ],
 *   "surfaces": [ { "id": 0, "curves": [5, 6, 7], "mirror": true } ] }
 * @endcode
 * Coordinates are the photo's pixels as an image editor shows them: x to the right from the
 * left edge's pixel centre 0, y *down* from the top row's centre 0. (VTK's image frame has y up;
 * SceneToImageFrame converts.) A curve is either traced from one click (`seed`, §2.2: the
 * pipeline snaps it to the nearest edge and traces it to its junctions), traced from several
 * clicks in order (`seeds`, at least one: the first traced so, each further one joined to the
 * nearer end along the saliency crest and grown on, EdgeTracer.h's "Curves of several clicks";
 * one curve, one edge), or drawn (`points`, at least two, `closed` optional): the fallback where
 * a photo's edge is too weak to trace. `"seeds": [[x, y]]` is one click, as `"seed": [x, y]`,
 * and is written back as it was given.
 * Labels (Labels.h): "unlabelled", "limb", "cross-section", "symmetric", "surface".
 *
 * The camera (Camera.h; issue 18): absent, or `"model": "orthographic"`, is today's orthographic
 * projection. `"model": "perspective"` needs exactly one of `focalLength` (pixels, > 0) and
 * `focalLength35mm` (the 35 mm-equivalent focal length in mm, by the diagonal: resolved against
 * the photo's size, FocalLengthFrom35mm); `principalPoint` is optional (default the photo's
 * centre) and in the scene's pixel frame (y down) like every other point. A focal length or a
 * principal point with the orthographic model is refused, not ignored.
 *
 * Every parameter group and every parameter in it is optional: absent means the filter's
 * default. Writing keeps exactly what was given, so ParseScene(WriteScene(s)) == s and
 * WriteScene(ParseScene(WriteScene(s))) == WriteScene(s) byte for byte (numbers are written in
 * their shortest round-trip form).
 *
 * Validation (ParseScene throws SceneError, whose message starts with the offending field's
 * path, e.g. `curves[3].partner: curve 9 does not exist`): not JSON; wrong "format"; a version
 * other than 1; an unknown key anywhere (a misspelt key is refused, not ignored); a wrong type;
 * a number out of its range or not finite; a missing photo path or curves array; duplicate
 * curve or part ids; an unknown label; a curve with not exactly one of seed, seeds and points,
 * an empty seeds, fewer than two points, or `closed` on a traced curve; a click or point
 * outside the photo (when its size is given; the path names it, `curves[2].seeds[1]`); a curve in
 * a part that `parts` does not list (when `parts` is given); a partner that does not exist, is
 * not labelled symmetric or does not name this curve back (a curve naming itself lies on the
 * symmetry plane); a parent that does not
 * exist, is the part itself, or closes a cycle; a surface id defined twice, a surface without
 * curves, naming a curve that does not exist or one curve twice. ParseScene never reads the photo;
 * ReadSceneFile also checks that it exists and that its content matches `sha256`
 * (VerifyScenePhoto).
 *
 * Limits: a scene file of at most 64 MiB, at most 10 000 curves and 10⁶ points (or clicks) per
 * curve.
 */
#ifndef monocle_Scene_h
#define monocle_Scene_h

#include "Labels.h"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace monocle
{
class SceneError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

constexpr int SceneFormatVersion = 1;
constexpr std::size_t SceneMaximumFileBytes = std::size_t(64) << 20;
constexpr std::size_t SceneMaximumCurves = 10000;
constexpr std::size_t SceneMaximumPointsPerCurve = 1000000;

struct ScenePhoto
{
  std::string Path;         ///< relative to the scene file's directory, or absolute
  std::optional<int> Width; ///< pixels
  std::optional<int> Height;
  std::optional<std::string> Sha256; ///< of the photo file's bytes, lower-case hex
};

/// §2.1, vtkMonocleSaliency's properties of the same names
struct SceneSaliency
{
  std::optional<double> Scale, LowThreshold, HighThreshold, ContrastReference, DerivativeScale,
    TokenTangentWeight;
  std::optional<int> AngularExponent;
};

/// §2.2–2.3, vtkMonocleEdgeTracer's properties of the same names
struct SceneTracing
{
  std::optional<double> SearchRadius, MinimumSaliency, JunctionThreshold, JunctionMinimumLambda2,
    JunctionRadius;
  std::optional<int> MaximumLength;
  std::optional<double> BridgeLength, BridgeAngle; ///< crossing junctions (EdgeTracer.h)
  std::optional<int> MinimumEdgeLength;
  std::optional<bool> FollowCorners, EndsAtClicks;
};

/// §3, vtkMonocleNurbsFit's properties of the same names
struct SceneFitting
{
  std::optional<int> Order;
  std::optional<double> Tolerance;
  std::optional<int> Mode;             ///< "mode": 0 tolerance, 1 the paper's fixed count
  std::optional<int> Parameterization; ///< 0 chord length, 1 centripetal
};

/// §4.1, vtkMonocleGeneralizedCylinder's properties of the same names
struct SceneCylinders
{
  std::optional<int> RingResolution, Samples;
  std::optional<bool> FlipDepth, Capping, MirrorBackTexture;
  std::optional<double> DepthOffset;
};

/// §4.2: the symmetry direction in the image (absent: estimated from the symmetric pairs),
/// the symmetry plane's angle α to the image plane in degrees, and the depth offset
struct SceneSymmetry
{
  std::optional<std::array<double, 2>> Direction;
  std::optional<double> PlaneAngle, DepthOffset;
  std::optional<bool> FlipDepth; ///< take −direction: the other depth interpretation
  /// "closed": also build the hidden faces that are their own mirror image (a closed model)
  std::optional<bool> Closed;
};

/// The camera (Camera.h, issue 18): absent (every field unset) or "orthographic" is today's
/// model; "perspective" with one of FocalLength (pixels) or FocalLength35mm (mm).
struct SceneCamera
{
  std::optional<bool> Perspective; ///< "model": true "perspective", false "orthographic"
  std::optional<double> FocalLength, FocalLength35mm;
  std::optional<std::array<double, 2>> PrincipalPoint; ///< scene frame (y down)
};

struct SceneCurve
{
  int Id = 0;
  CurveLabel Label = Unlabelled;
  int Part = 0;
  /// A traced curve's clicks (§2.2), in order: Seed is the first (set exactly when the curve is
  /// traced, so `if (c.Seed)` still tells traced from drawn), MoreSeeds the further ones, which
  /// make one curve with it (EdgeTracer.h's "Curves of several clicks"; only with Seed).
  std::optional<std::array<double, 2>> Seed;
  std::vector<std::array<double, 2>> MoreSeeds;
  /// Written as "seeds" even with one click (the file said so); WriteScene writes "seeds"
  /// whenever MoreSeeds is not empty, whatever this says, and "seed" otherwise.
  bool SeedList = false;
  std::vector<std::array<double, 2>> Points; ///< or a drawn polyline
  std::optional<bool> Closed;                ///< drawn curves only
  /// the other curve of a symmetric pair (§4.2); its own id: a curve on the symmetry plane
  std::optional<int> Partner;

  /// Every click in order: Seed then MoreSeeds (empty for a drawn curve).
  std::vector<std::array<double, 2>> Seeds() const
  {
    std::vector<std::array<double, 2>> all;
    if (this->Seed)
    {
      all.push_back(*this->Seed);
    }
    all.insert(all.end(), this->MoreSeeds.begin(), this->MoreSeeds.end());
    return all;
  }
};

/// §4.2.3: a group of curves bounding one (planar) surface of a symmetric object.
struct SceneSurface
{
  int Id = 0;
  std::vector<int> Curves;     ///< curve ids, each at most once
  std::optional<bool> Mirror;  ///< also build its mirror image (default true)
  std::optional<bool> Quadric; ///< "model": "quadric" (a curved panel) or "planar" (default)
  /// "model": "parallel": a plane parallel to the symmetry plane (then Quadric is unset)
  std::optional<bool> Parallel;
};

struct ScenePart
{
  int Id = 0;
  std::optional<int> Parent;     ///< attached to that part (§4.1, Labels.h's Attachments)
  std::optional<bool> FlipDepth; ///< flips this part's depth sign relative to cylinders.flipDepth
  std::optional<double> DepthOffset;
};

struct Scene
{
  ScenePhoto Photo;
  SceneSaliency Saliency;
  SceneTracing Tracing;
  SceneFitting Fitting;
  SceneCylinders Cylinders;
  SceneSymmetry Symmetry;
  SceneCamera Camera;
  std::vector<SceneCurve> Curves;
  std::optional<std::vector<ScenePart>> Parts;
  std::optional<std::vector<SceneSurface>> Surfaces;
};

bool operator==(const Scene& a, const Scene& b);
inline bool operator!=(const Scene& a, const Scene& b)
{
  return !(a == b);
}

/// The label's name in the scene file ("limb", …) and back (SceneError for an unknown name).
const char* SceneLabelName(CurveLabel label);
CurveLabel SceneLabelFromName(const std::string& name);

Scene ParseScene(const std::string& text);
std::string WriteScene(const Scene& scene); ///< canonical: two-space indent, fixed key order

/// The photo's path resolved against the scene file's directory.
std::string ResolveScenePhotoPath(const Scene& scene, const std::string& sceneFileName);
/// Throws SceneError ("photo.path: …", "photo.sha256: …") when the photo is missing or changed.
void VerifyScenePhoto(const Scene& scene, const std::string& sceneFileName);
/// ReadFile (≤ SceneMaximumFileBytes) + ParseScene + VerifyScenePhoto; errors name the file.
Scene ReadSceneFile(const std::string& fileName);
/// WriteScene + WriteFileAtomically (FileIO.h): an interrupted save keeps the previous file.
void WriteSceneFile(const Scene& scene, const std::string& fileName);

/// (x, y down) of the scene ↔ VTK's image frame (y up) of a photo `height` pixels high.
inline std::array<double, 2> SceneToImageFrame(const std::array<double, 2>& p, int height)
{
  return { p[0], (height - 1) - p[1] };
}
inline std::array<double, 2> ImageFrameToScene(const std::array<double, 2>& p, int height)
{
  return { p[0], (height - 1) - p[1] };
}
} // namespace monocle

#endif
