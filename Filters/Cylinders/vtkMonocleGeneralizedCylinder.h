// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleGeneralizedCylinder
 * @brief   §4.1 of the paper: labelled limb edges and cross-sections become 3-D generalized
 *          cylinders (one surface per part), textured from the photo.
 *
 * Input 0: NURBS curves, as output 0 of vtkMonocleNurbsFit or vtkMonocleNurbsReader, labelled by
 * the contract of Filters/Core/Labels.h: cell data `Label` (1 = limb edge, 2 = cross-section;
 * others ignored here) and `PartId`. Every part must have exactly two limb edges and one
 * cross-section, or two (e.g. a cup's rim and the visible half of its base: the axis plane is
 * then solved from both). Input 1 (optional): the photo (vtkImageData), for texture coordinates.
 *
 * Output: vtkPolyData of every part's surface in the image frame (x, y in the photo's world
 * coordinates, z towards the viewer; orthographic, each part's depth free up to DepthOffset):
 * RingResolution quads around each of the part's rings, and with Capping a triangle fan closing
 * each end. Point data `Normals` (unit, outward) and, with a photo, `TextureCoordinates` (the
 * vertex's image position in the photo's [0, 1]² texture space, pixels as points or as cells;
 * back-facing vertices see the pixel in front of them, as an orthographic projection of the
 * photo does, or with MirrorBackTexture their mirrored front counterpart's). Cell data
 * `PartId`. Field data: `Axis` (3 components, the 3-D axis points of all parts in order),
 * `Radii` (the sweep function, one per axis point), `AxisPartId` (the part of each axis point),
 * `Tilt` (per part, in order of PartId: degrees between the axis' chord and the viewing
 * direction), `DepthEvidence` (per part: how its depth sign was chosen, the values of
 * monocle::GeneralizedCylinderDepth — 0 one cross-section, its end nearer; 1 the cross-section
 * seen more whole faces the viewer; 2 a tie, the one higher in the image faces the viewer, with
 * a warning naming FlipDepth; 3 both seen in part, both caps face away) and `AxisPlaneAssumed`
 * (per part, 1 when the axis plane's slope
 * across the chord was assumed zero: one cross-section, or two whose ends are parallel in the
 * image; see GeneralizedCylinder.h).
 *
 * Each part is reconstructed on its own at DepthOffset; then the part graph (AddAttachment and
 * the input's field data `Attachments`: (child, parent) PartIds) shifts every attached part in
 * depth so that its joint lies on its parent (monocle::AttachParts), all parts in one frame. The
 * input's field data `FlipDepthPartIds` and `PartDepthOffsets` (Labels.h) override FlipDepth and
 * DepthOffset per part. The numeric contract is in Filters/Cylinders/Core/GeneralizedCylinder.h.
 * Errors (vtkErrorMacro, failed request, empty output): a part without two limbs and one
 * cross-section, an unknown label, limbs without symmetry lines, a degenerate or nearly circular
 * cross-section, an attachment naming a missing part, a part with two parents, a cyclic part graph.
 *
 * Camera (issue 18, Filters/Camera/Core/Camera.h): orthographic by default (all of the above). With
 * SetCameraToPerspective, a FocalLength in pixels and a PrincipalPoint in the photo's pixel
 * indices (i, j; default the photo's centre), each part is reconstructed under perspective
 * (Filters/Camera/Core/Perspective.h, contract 3: camera centre at the origin looking down −z, a
 * straight axis, circular sections, the facing section's centre at distance f) and the
 * TextureCoordinates are the vertices projected through the camera. The camera is converted to
 * the photo's world frame by its origin and (isotropic) spacing. Errors: a perspective camera
 * without a FocalLength > 0, without a photo or a PrincipalPoint, with attachments (AttachParts'
 * depth shift is orthographic), or FlipDepth / DepthOffset, which perspective does not leave
 * free.
 */
#ifndef vtkMonocleGeneralizedCylinder_h
#define vtkMonocleGeneralizedCylinder_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>  // for Attachments
#include <cmath>  // for NAN
#include <vector> // for Attachments

class MONOCLEFILTERS_EXPORT vtkMonocleGeneralizedCylinder : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleGeneralizedCylinder* New();
  vtkTypeMacro(vtkMonocleGeneralizedCylinder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The optional photo (input 1), for TextureCoordinates.
  void SetPhotoConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// Vertices per ring (default 36).
  vtkSetClampMacro(RingResolution, int, 3, 4096);
  vtkGetMacro(RingResolution, int);
  ///@}

  ///@{
  /// Samples of the symmetry computation and of the cross-section (default 200).
  vtkSetClampMacro(Samples, int, 10, 100000);
  vtkGetMacro(Samples, int);
  ///@}

  ///@{
  /// Turns the depth sign over: the axis runs away from the viewer instead (default off).
  vtkSetMacro(FlipDepth, bool);
  vtkGetMacro(FlipDepth, bool);
  vtkBooleanMacro(FlipDepth, bool);
  ///@}

  ///@{
  /// z of each part's first axis point (default 0).
  vtkSetMacro(DepthOffset, double);
  vtkGetMacro(DepthOffset, double);
  ///@}

  ///@{
  /// Closes both ends of each part with a triangle fan (default on).
  vtkSetMacro(Capping, bool);
  vtkGetMacro(Capping, bool);
  vtkBooleanMacro(Capping, bool);
  ///@}

  ///@{
  /// Back-facing side vertices (normal z < 0) take the texture coordinates of their mirror image
  /// through the plane of the axis and the limbs, when it faces the viewer, instead of the photo's
  /// pixel in front of them (default off). The photo never saw the back; the mirror assumes the
  /// part looks the same on both sides of its silhouette.
  vtkSetMacro(MirrorBackTexture, bool);
  vtkGetMacro(MirrorBackTexture, bool);
  vtkBooleanMacro(MirrorBackTexture, bool);
  ///@}

  ///@{
  /// The camera model (issue 18): 0 orthographic (default), 1 perspective.
  enum CameraModels
  {
    ORTHOGRAPHIC = 0,
    PERSPECTIVE = 1
  };
  vtkSetClampMacro(Camera, int, ORTHOGRAPHIC, PERSPECTIVE);
  vtkGetMacro(Camera, int);
  void SetCameraToOrthographic() { this->SetCamera(ORTHOGRAPHIC); }
  void SetCameraToPerspective() { this->SetCamera(PERSPECTIVE); }
  ///@}

  ///@{
  /// Perspective only: the focal length in pixels (monocle::FocalLengthFrom35mm converts a 35
  /// mm-equivalent one; default 0, which a perspective camera refuses).
  vtkSetMacro(FocalLength, double);
  vtkGetMacro(FocalLength, double);
  ///@}

  ///@{
  /// Perspective only: the principal point in the photo's pixel indices (i, j, VTK's rows from
  /// the bottom); default (NaN, NaN): the photo's centre ((width − 1)/2, (height − 1)/2).
  vtkSetVector2Macro(PrincipalPoint, double);
  vtkGetVector2Macro(PrincipalPoint, double);
  ///@}

  ///@{
  /// The part graph: part childPartId (e.g. a mug's handle) is attached to parentPartId (its
  /// body), which fixes the child's depth (see monocle::AttachParts). Added to the relations of
  /// the input's field data `Attachments` (Filters/Core/Labels.h).
  void AddAttachment(int childPartId, int parentPartId);
  void RemoveAllAttachments();
  int GetNumberOfAttachments();
  ///@}

protected:
  vtkMonocleGeneralizedCylinder();
  ~vtkMonocleGeneralizedCylinder() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int RingResolution = 36;
  int Samples = 200;
  bool FlipDepth = false;
  double DepthOffset = 0.0;
  bool Capping = true;
  bool MirrorBackTexture = false;
  int Camera = ORTHOGRAPHIC;
  double FocalLength = 0.0;
  double PrincipalPoint[2] = { NAN, NAN };
  std::vector<std::array<int, 2>> Attachments;

private:
  vtkMonocleGeneralizedCylinder(const vtkMonocleGeneralizedCylinder&) = delete;
  void operator=(const vtkMonocleGeneralizedCylinder&) = delete;
};

#endif
