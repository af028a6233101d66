// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Camera.h
 * @brief The camera a photo was taken with (issue 18): orthographic — the paper's model (§4:
 *        "we assume orthographic projection"), still the default — or perspective, a pinhole with
 *        a focal length and a principal point. Ways to get it: given, from a 35 mm-equivalent
 *        focal length, from a JPEG's EXIF, or from vanishing points (Perspective.h).
 *
 * Frame (one for both models)
 * ---------------------------
 * Image positions are the photo's VTK image frame (ARCHITECTURE.md: x right, y up, pixel (i, j)
 * at x = i, y = j when origin 0 and spacing 1); model coordinates are in the same units, z
 * towards the viewer. Both cameras look down −z.
 * - Orthographic: (X, Y, Z) projects to (X, Y); the ray through image (x, y) is
 *   (x, y, 0) + t·(0, 0, −1). The model's depth is free up to an offset (today's frame).
 * - Perspective: the camera centre is the origin, the image plane is z = −f, and (X, Y, Z) with
 *   Z < 0 projects to p + f·(X, Y)/(−Z), p the principal point (image frame; default the photo's
 *   centre ((width − 1)/2, (height − 1)/2), as pixel centres are at integers). The ray through
 *   (x, y) starts at the origin with direction ((x − pₓ)/f, (y − p_y)/f, −1), normalised. A
 *   reconstruction is known up to one scale; Monocle's convention
 * (Perspective.h, contract 3) puts the model at depth about −f, where one model unit is one
 * pixel, as under orthography. Focal lengths are in the image frame's units: pixels for spacing 1
 * (a VTK filter multiplies by the spacing).
 *
 * Errors: CameraError for a perspective camera with a focal length that is not finite and
 * positive, a principal point that is not finite, a point projected from behind the camera
 * (Z ≥ 0), a photo size that is not positive.
 */
#ifndef monocle_Camera_h
#define monocle_Camera_h

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

namespace monocle
{
struct SceneCamera;

class CameraError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

enum class CameraModel
{
  Orthographic, ///< the paper's (§4), the default
  Perspective,  ///< pinhole at the origin looking down −z
};

/// A line of sight: Origin + t·Direction, t ≥ 0, Direction a unit vector.
struct CameraRay
{
  std::array<double, 3> Origin{};
  std::array<double, 3> Direction{};
};

struct Camera
{
  CameraModel Model = CameraModel::Orthographic;
  double FocalLength = 0;                       ///< image-frame units (pixels); perspective only
  std::array<double, 2> PrincipalPoint{ 0, 0 }; ///< image frame; perspective only

  static Camera Orthographic() { return {}; }
  /// Throws CameraError unless focalLength is finite and > 0 and the principal point finite.
  static Camera Perspective(double focalLength, double principalX, double principalY);
  bool IsPerspective() const { return this->Model == CameraModel::Perspective; }

  /// Image position of a model point. Throws CameraError (perspective) for Z ≥ 0.
  std::array<double, 2> Project(const std::array<double, 3>& point) const;
  /// The line of sight through an image position (see the frame above).
  CameraRay BackProject(const std::array<double, 2>& image) const;
};

/// 36 × 24 mm film's diagonal, 43.27 mm: the reference of a 35 mm-equivalent focal length.
constexpr double FullFrameDiagonalMillimetres = 43.266615305567875;
/// f in pixels = f35 · (photo's diagonal in pixels) / 43.27 mm: the equivalence by the diagonal
/// (CIPA DC-008's for FocalLengthIn35mmFilm), exact for 3 : 2 photos at any orientation.
/// Throws CameraError for a focal length or size that is not finite and positive.
double FocalLengthFrom35mm(double focalLength35mm, double width, double height);
double FocalLength35mmFrom(double focalLength, double width, double height); ///< the inverse

/// EXIF's FocalLengthIn35mmFilm (tag 0xA405 of the Exif IFD) from a JPEG's bytes: the APP1
/// "Exif" segment's TIFF structure, either byte order. nullopt when the file is no JPEG, has no
/// EXIF, no such tag, or the tag is 0 (unknown, by the standard); never reads past the bytes.
std::optional<double> ReadExifFocalLength35mm(const std::string& jpegBytes);
/// The same from a file (nullopt when it cannot be read).
std::optional<double> ReadExifFocalLength35mmFile(const std::string& fileName);

/// The scene file's `camera` (Scene.h) for a photo of width × height pixels: orthographic when
/// absent; the principal point converted from the scene's y-down frame (SceneToImageFrame),
/// the photo's centre by default. Throws CameraError for a size that is not positive.
Camera CameraFromScene(const SceneCamera& camera, int width, int height);
} // namespace monocle

#endif
