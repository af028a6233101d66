// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSceneReader
 * @brief   reads a Monocle scene file (Filters/Scene/Core/Scene.h, docs/scene-format.md): the photo
 * and the person's labelled clicks and drawn curves, ready for the pipeline.
 *
 * Outputs:
 * 0 ("Photo", vtkImageData): the photo, read by VTK's image readers (PNG, JPEG, TIFF, …), point
 *   scalars, origin 0, spacing 1 (VTK's image frame: y up).
 * 1 ("Seeds", vtkPolyData): one vertex per click of each traced curve, in the photo's frame, in
 *   the scene's order (a curve of several clicks, `seeds`, gives its clicks in order, all with
 *   the curve's CurveId, so vtkMonocleEdgeTracer traces them as one curve) — the seed input of
 *   vtkMonocleEdgeTracer.
 * 2 ("DrawnCurves", vtkPolyData): one polyline per drawn curve (a closed one repeats its first
 *   point), in the photo's frame.
 * Outputs 1 and 2 carry the labels (Filters/Core/Labels.h): point data (1) or cell data (2)
 * `CurveId`, `Label`, `PartId` and `Partner` (−1 when none), cell data (2) `Closed`; and field
 * data `Attachments`, `FlipDepthPartIds`, `PartDepthOffsets` (from the scene's parts), `Surfaces`
 * and `UnmirroredSurfaceIds` (from its surfaces)
 * and `SceneJSON` (one string: the scene as read, in canonical form, for vtkMonocleSceneWriter).
 * vtkMonocleSceneCurves joins the traced edges and the drawn curves into one labelled set.
 *
 * The parameters the scene gives are applied to the pipeline's filters by ConfigureSaliency,
 * ConfigureEdgeTracer, ConfigureNurbsFit, ConfigureGeneralizedCylinder and
 * ConfigureSymmetricSurfaces (only what the scene sets; the rest keep their values; a symmetry
 * direction in the scene turns the direction's estimation off).
 *
 * Errors (vtkErrorMacro, failed request, all outputs empty): no file name, a malformed scene
 * (the message names the field, see Scene.h), a missing or changed photo, a photo VTK cannot read,
 * a photo whose size differs from the scene's.
 */
#ifndef vtkMonocleSceneReader_h
#define vtkMonocleSceneReader_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for AddSceneFieldData

class vtkImageData;
class vtkMonocleEdgeTracer;
class vtkMonocleGeneralizedCylinder;
class vtkMonocleNurbsFit;
class vtkMonocleSaliency;
class vtkMonocleSymmetricSurfaces;
class vtkPolyData;
class vtkFieldData;

class MONOCLEFILTERS_EXPORT vtkMonocleSceneReader : public vtkAlgorithm
{
public:
  static vtkMonocleSceneReader* New();
  vtkTypeMacro(vtkMonocleSceneReader, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The relations of a scene (its JSON text) as the field data of the labelling contract
  /// (Labels.h: Attachments, FlipDepthPartIds, PartDepthOffsets, Surfaces,
  /// UnmirroredSurfaceIds, QuadricSurfaceIds) plus `SceneJSON`, the text: what outputs 1 and 2
  /// carry. False (and nothing added) when the text is not a valid scene; *error says why.
  static bool AddSceneFieldData(
    const std::string& sceneJSON, vtkFieldData* fieldData, std::string* error = nullptr);

  /// Why a photo file cannot be read safely ("" when it looks whole): it cannot be read, is
  /// empty, or is a PNG or JPEG cut short (VTK 9.1's readers crash on those). The reader checks
  /// its photo with it; applications loading photos with VTK's readers can too.
  static std::string CheckPhotoFile(const std::string& fileName);

  vtkImageData* GetPhotoOutput();
  vtkPolyData* GetSeedsOutput();
  vtkPolyData* GetDrawnCurvesOutput();

  ///@{
  /// After UpdateInformation (these call it): the photo's resolved path, the numbers of
  /// curves; empty / 0 when the scene could not be read.
  const char* GetPhotoFileName();
  int GetNumberOfCurves();
  int GetNumberOfTracedCurves();
  /// Curves labelled symmetric or surface (§4.2), which vtkMonocleGeneralizedCylinder ignores.
  int GetNumberOfSymmetryCurves();
  /// Curves labelled limb or cross-section (§4.1).
  int GetNumberOfCylinderCurves();
  ///@}

  ///@{
  /// Set on a filter the parameters the scene gives; false if the scene could not be read. A
  /// perspective `camera` (issue 18) reaches the cylinders and the symmetric surfaces alike
  /// (Camera, FocalLength, PrincipalPoint).
  bool ConfigureSaliency(vtkMonocleSaliency* saliency);
  bool ConfigureEdgeTracer(vtkMonocleEdgeTracer* tracer);
  bool ConfigureNurbsFit(vtkMonocleNurbsFit* fit);
  bool ConfigureGeneralizedCylinder(vtkMonocleGeneralizedCylinder* cylinder);
  bool ConfigureSymmetricSurfaces(vtkMonocleSymmetricSurfaces* symmetric);
  ///@}

  /// The number of the scene's surfaces (§4.2.3); 0 when there are none or no scene.
  int GetNumberOfSurfaces();

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkMonocleSceneReader();
  ~vtkMonocleSceneReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformationVector* outputVector);
  int RequestData(vtkInformationVector* outputVector);

  char* FileName = nullptr;

private:
  vtkMonocleSceneReader(const vtkMonocleSceneReader&) = delete;
  void operator=(const vtkMonocleSceneReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
