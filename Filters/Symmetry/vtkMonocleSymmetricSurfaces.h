// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSymmetricSurfaces
 * @brief   §4.2 of the paper: pairs of bilaterally symmetric edges become textured 3-D surfaces,
 *          the occluded half included.
 *
 * Input 0: NURBS curves (output 0 of vtkMonocleNurbsFit or vtkMonocleNurbsReader) labelled by the
 * contract of Filters/Core/Labels.h: cell data `Label` (3 = symmetric, 4 = surface boundary),
 * `Partner` (the partner's `CurveId`), `CurveId` (optional: else the cell index), and field data
 * `Surfaces` ((SurfaceId, CurveId) tuples) and optionally `UnmirroredSurfaceIds` and
 * `QuadricSurfaceIds` (curved panels, fitted as quadrics instead of planes) and
 * `ParallelSurfaceIds` (planes parallel to the symmetry plane) — or the same
 * relations given on the filter (AddSurfaceCurve, AddSymmetricPair). Input 1
 * (optional): the photo, for texture coordinates.
 *
 * Output 0 ("Surfaces"): every surface triangulated inside its curves, in the image frame (x, y
 * the photo's world coordinates, z towards the viewer), and the mirror image of each (unless
 * unmirrored or across the symmetry plane): point data `Normals` (unit, facing the viewer on the
 * visible surfaces, outward on their mirrors) and, with a photo, `TextureCoordinates` — a mirrored
 * (occluded) vertex takes the texture of the visible vertex it mirrors; cell data `SurfaceId` and
 * `Mirrored` (0/1), `Quadric` (0/1); field data `SymmetryDirection` (2 components, unit),
 * `DirectionEstimated`, `DirectionResidual` (degrees), `PlaneAngle` (degrees) and
 * `Correspondences`; point data `ModelVertexId`: the vertex of the model each point is — a
 * corner shared by several surfaces (and their mirrors) is one model vertex, at one position, in
 * every surface it bounds (the points stay per surface for their normals and texture); with
 * Closed, cell data `Closing` (1: a hidden face built to close the model, SurfaceId −1) and field
 * data `Closed` (1). Output 1 ("Edges"): every curve lifted to 3-D, a polyline of its points with
 * depth, and — when its partner has points without a visible counterpart — a second polyline of
 * their mirror images (its occluded part); cell data `CurveId`, `Occluded` (0/1), point data
 * `Source` (0 paired, 1 put on its surface, 2 occluded).
 *
 * Properties: SymmetryDirection with EstimateSymmetryDirection (default on: estimated from the
 * pairs), PlaneAngle α (default 45°, the paper's: the model's aspect ratio along/across the
 * symmetry plane), DepthOffset, FlipDepth (the other, Necker-reversed, interpretation), Samples per
 * curve, Closed (beyond the paper: also build the hidden faces that are their own mirror image —
 * a house's back gable and floor, a car's rear and floor — so that the model is closed and
 * consistently oriented, every edge of two triangles; an error when it cannot be). A curve whose
 * `Partner` is its own CurveId lies on the symmetry plane (a gable roof's ridge). With
 * EstimateSymmetryDirection, the direction's sign is the one that puts the surfaces whose mirror
 * image is hidden on the viewer's side (their triangles face the viewer, their mirrors away);
 * a given SymmetryDirection points from the hidden half to the visible half: the curve of a pair
 * it points to is in front of the symmetry plane, its partner behind (FlipDepth reverses it).
 * The numeric contract is in Filters/Symmetry/Core/SymmetricSurfaces.h.
 *
 * Errors (vtkErrorMacro, failed request, empty outputs): no Label array, no surfaces, a partner or
 * surface naming a curve that does not exist, a partner not labelled symmetric, and the errors of
 * the reconstruction (a pair with no correspondence, a surface with fewer than three points of
 * known depth, a symmetry direction along a pair's edges, …).
 *
 * Camera (issue 18, Filters/Camera/Core/Camera.h): orthographic by default (all of the above). With
 * SetCameraToPerspective, a FocalLength in pixels and a PrincipalPoint in the photo's pixel
 * indices (default the photo's centre), §4.2 runs under perspective
 * (Filters/Symmetry/Core/PerspectiveSymmetry.h: the symmetry plane's normal is the ray through the
 * vanishing point of the lines joining symmetric ends — VanishingPoint in the photo's pixel
 * indices, default (NaN, NaN): found from the pairs — so PlaneAngle and SymmetryDirection are
 * not used; the model in the camera's frame, camera centre at the origin looking down −z, the
 * vertices' mean depth −f). Field data then also holds `VanishingPoint` (2 components, the
 * photo's world frame), `SymmetryPlaneNormal` (3) and `PlaneAngle` is the one v gives. Errors: a
 * perspective camera without a FocalLength > 0, without a photo or a PrincipalPoint, with
 * non-square pixels, with FlipDepth, a DepthOffset ≠ 0 or a given SymmetryDirection
 * (EstimateSymmetryDirection off), which perspective does not leave free.
 */
#ifndef vtkMonocleSymmetricSurfaces_h
#define vtkMonocleSymmetricSurfaces_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>
#include <cmath>  // for NAN
#include <vector> // for the relations

class MONOCLEFILTERS_EXPORT vtkMonocleSymmetricSurfaces : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleSymmetricSurfaces* New();
  vtkTypeMacro(vtkMonocleSymmetricSurfaces, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetPhotoConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPhotoData(vtkDataObject* photo) { this->SetInputData(1, photo); }

  ///@{
  /// The symmetry direction in the image (any length, not zero), used when
  /// EstimateSymmetryDirection is off (default on).
  vtkSetVector2Macro(SymmetryDirection, double);
  vtkGetVector2Macro(SymmetryDirection, double);
  vtkSetMacro(EstimateSymmetryDirection, bool);
  vtkGetMacro(EstimateSymmetryDirection, bool);
  vtkBooleanMacro(EstimateSymmetryDirection, bool);
  ///@}

  ///@{
  /// α, the symmetry plane's angle to the image plane in degrees (default 45).
  vtkSetClampMacro(PlaneAngle, double, 1.0, 89.0);
  vtkGetMacro(PlaneAngle, double);
  ///@}

  ///@{
  /// α from a metric (Filters/Symmetry/Core/SymmetricSurfaces.h has the formulas): from the
  /// camera's tilt over level ground — the symmetry plane vertical (a car, a house), `polarAngle`
  /// the viewing direction's angle to the vertical in degrees (0 straight down, 90 level), (sx, sy)
  /// the image symmetry direction (SymmetryDirection, or the output's field data
  /// `SymmetryDirection`) — or from one known ratio of lengths: the image positions of two mirror
  /// points (`across0`, `across1`), of two points on the symmetry plane (`inPlane0`, `inPlane1`),
  /// and their known 3-D length ratio across / in-plane. Both return −1 with a warning when no α in
  /// [0.5°, 89.5°] fits (an accidental view, an unreachable ratio).
  static double PlaneAngleFromCameraPolarAngle(double sx, double sy, double polarAngle);
  static double PlaneAngleFromLengthRatio(const double s[2], const double across0[2],
    const double across1[2], const double inPlane0[2], const double inPlane1[2], double ratio);
  ///@}

  ///@{
  vtkSetMacro(DepthOffset, double);
  vtkGetMacro(DepthOffset, double);
  vtkSetMacro(FlipDepth, bool);
  vtkGetMacro(FlipDepth, bool);
  vtkBooleanMacro(FlipDepth, bool);
  ///@}

  ///@{
  /// Beyond the paper: also build the hidden faces that are their own mirror image, so that the
  /// model is a closed, consistently oriented surface (default off; the scene's
  /// `symmetry.closed`).
  vtkSetMacro(Closed, bool);
  vtkGetMacro(Closed, bool);
  vtkBooleanMacro(Closed, bool);
  ///@}

  ///@{
  /// Relations given on the filter (ParaView's panel), added to the input's: AddSurfaceCurve puts
  /// the curve with that CurveId into that surface (field data `Surfaces`); AddSymmetricPair makes
  /// two curves partners (as cell data `Partner` does, whatever their Label).
  void AddSurfaceCurve(int surfaceId, int curveId);
  void RemoveAllSurfaceCurves();
  void AddSymmetricPair(int curveId, int partnerCurveId);
  void RemoveAllSymmetricPairs();
  /// Beyond the paper: fit that surface as a quadric (a curved panel) instead of a plane, as
  /// field data `QuadricSurfaceIds` does.
  void AddQuadricSurface(int surfaceId);
  void RemoveAllQuadricSurfaces();
  /// Beyond the paper: fit that surface as a plane parallel to the symmetry plane (a car's side,
  /// a house's long wall: one point of known depth is enough), as field data
  /// `ParallelSurfaceIds` does.
  void AddParallelSurface(int surfaceId);
  void RemoveAllParallelSurfaces();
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
  /// Perspective only: the focal length in pixels (default 0, which a perspective camera
  /// refuses).
  vtkSetMacro(FocalLength, double);
  vtkGetMacro(FocalLength, double);
  ///@}

  ///@{
  /// Perspective only: the principal point in the photo's pixel indices (i, j); default
  /// (NaN, NaN): the photo's centre ((width − 1)/2, (height − 1)/2).
  vtkSetVector2Macro(PrincipalPoint, double);
  vtkGetVector2Macro(PrincipalPoint, double);
  ///@}

  ///@{
  /// Perspective only: the vanishing point of the symmetry lines in the photo's pixel indices;
  /// default (NaN, NaN): found from the pairs (PerspectiveSymmetry.h, contract 1). Give it when
  /// the pairs are few and drawn by hand (CalibrateFromVanishingPoints, or the person).
  vtkSetVector2Macro(VanishingPoint, double);
  vtkGetVector2Macro(VanishingPoint, double);
  ///@}

  ///@{
  /// Points sampled on each curve (default 200).
  vtkSetClampMacro(Samples, int, 8, 100000);
  vtkGetMacro(Samples, int);
  ///@}

protected:
  vtkMonocleSymmetricSurfaces();
  ~vtkMonocleSymmetricSurfaces() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SymmetryDirection[2] = { 1, 0 };
  bool EstimateSymmetryDirection = true;
  double PlaneAngle = 45.0;
  double DepthOffset = 0.0;
  bool FlipDepth = false;
  bool Closed = false;
  int Samples = 200;
  int Camera = ORTHOGRAPHIC;
  double FocalLength = 0.0;
  double PrincipalPoint[2] = { NAN, NAN };
  double VanishingPoint[2] = { NAN, NAN };
  std::vector<std::array<int, 2>> SurfaceCurves;
  std::vector<std::array<int, 2>> SymmetricPairs;
  std::vector<int> QuadricSurfaces;
  std::vector<int> ParallelSurfaces;

private:
  vtkMonocleSymmetricSurfaces(const vtkMonocleSymmetricSurfaces&) = delete;
  void operator=(const vtkMonocleSymmetricSurfaces&) = delete;
};

#endif
