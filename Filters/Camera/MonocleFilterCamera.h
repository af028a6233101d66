// SPDX-License-Identifier: BSD-3-Clause
// The one copy of the §4 filters' Camera / FocalLength / PrincipalPoint properties into a Core
// monocle::Camera (issue 18), in the photo's world frame: vtkMonocleGeneralizedCylinder and
// vtkMonocleSymmetricSurfaces call it in RequestData. (Private to the build.)
#ifndef MonocleFilterCamera_h
#define MonocleFilterCamera_h

#include "Camera.h"
#include "Gltf.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkDataArray;
class vtkDoubleArray;
class vtkFieldData;
class vtkImageData;

namespace monocle
{
/// The perspective camera of focal length `focalLength` (pixels) and principal point
/// `principalPoint` (the photo's pixel indices; NaN: the photo's centre ((width − 1)/2,
/// (height − 1)/2)) in the world frame of `photo` (pixels scaled by its spacing, from its
/// origin). `spacing` and `origin` receive the photo's (1, 1, 1) and (0, 0, 0) without one. An
/// empty string on success, else the error a filter reports: no photo and no principal point,
/// pixels that are not square, a focal length the camera refuses.
std::string PerspectiveCameraInWorld(vtkImageData* photo, double focalLength,
  const double principalPoint[2], Camera* camera, double spacing[3], double origin[3]);

/// Field data the §4 filters give their model: the photo's camera, so that a writer can carry it
/// (vtkMonocleGLTFWriter's glTF camera). One tuple of 6 doubles in the photo's world frame:
/// perspective (1) or orthographic (0); the focal length (0 orthographic); the view's centre
/// (orthographic: the photo's centre; perspective: the principal point); the photo's width and
/// height (its dimensions × spacing).
constexpr const char* PhotoCameraArrayName = "PhotoCamera";

/// The PhotoCamera array of `camera` seen through `photo`; null without a photo (its size is
/// unknown).
vtkSmartPointer<vtkDoubleArray> PhotoCameraArray(vtkImageData* photo, const Camera& camera);

/// The glTF camera a PhotoCamera array describes; an empty string on success, else the error a
/// writer reports (not one tuple of 6 components).
std::string PhotoCameraFromArray(vtkDataArray* array, GltfCamera* camera);
} // namespace monocle

#endif
