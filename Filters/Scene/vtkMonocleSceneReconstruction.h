// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSceneReconstruction
 * @brief   a scene file in, the textured model out: the whole pipeline of the paper as one
 *          algorithm (what monocle-modeler runs, for VTK applications, Python and ParaView).
 *
 * Internally: vtkMonocleSceneReader → vtkMonocleSaliency (§2.1, only when a click needs tracing)
 * → vtkMonocleEdgeTracer (§2.2–2.3) → vtkMonocleSceneCurves → vtkMonocleNurbsFit (§3) →
 * vtkMonocleGeneralizedCylinder (§4.1, when curves are labelled limb or cross-section) and
 * vtkMonocleSymmetricSurfaces (§4.2, when the scene has surfaces), appended; every parameter
 * from the scene (the filters' defaults where it is silent).
 *
 * Output 0 ("Model", vtkPolyData): the model — point data `Normals`, `TextureCoordinates` (into
 * output 1), and the field data of both reconstructions (§4.1's `Axis`, `Radii`, `AxisPartId`,
 * `Tilt`; §4.2's `SymmetryDirection`, `DirectionEstimated`, `DirectionResidual`, `PlaneAngle`,
 * `Correspondences`). Output 1 ("Photo", vtkImageData): the photo, the model's texture. After an
 * update, GetNumberOfStages / GetStageName / GetStageSeconds give the time of each stage that ran
 * ("scene", "saliency", "tracing", "curves", "NURBS fit", "cylinders", "symmetry", "model").
 * Progress is reported over the stages (the saliency dominates).
 *
 * The saliency is kept between updates: an update whose photo file (path, size, modification
 * time) and saliency parameters are those of the last one reuses it (stage "saliency (cached)",
 * 0 s) — an editing session reconstructs after every edit without voting again.
 *
 * Errors (vtkErrorMacro naming the stage and repeating the stage's own message, failed request,
 * empty outputs): any error of the stages (a malformed scene, a changed photo, a click that traces
 * nothing, an inconsistent labelling, …), a curve the NURBS fit cannot fit (the fit alone skips it
 * with a warning; a model missing a curve is worse than no model), and a scene with nothing to
 * reconstruct.
 *
 * KeepPartialModel (default off): what builds is kept — a surface (§4.2) or a part (§4.1) that
 * cannot be reconstructed is left out of the model instead of failing the whole request, as an
 * editor needs while a person is still labelling. When the stage of the cylinders or of the
 * symmetric surfaces fails, each of its parts (surfaces) is tried alone (the other parts'
 * curves unlabelled, the attachments to them dropped; the other surfaces' curves kept for the
 * symmetry direction), and the stage runs again with those that built. Each one left out is an
 * omission: GetNumberOfOmissions, GetOmissionKind ("surface" or "part"), GetOmissionId (its
 * SurfaceId or PartId), GetOmissionCurveIds (its curves), GetOmissionMessage (in a person's
 * words: "surface 1 needs one more symmetric pair ..."), each also a warning; the model's field
 * data `OmittedCurveIds` lists their curves. The request fails as before when nothing builds.
 */
#ifndef vtkMonocleSceneReconstruction_h
#define vtkMonocleSceneReconstruction_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include "vtkSmartPointer.h" // for BuildGroups

#include <functional> // for BuildGroups
#include <memory>     // for std::unique_ptr
#include <string>     // for ReadableMessage

class vtkIdList;
class vtkImageData;
class vtkMonocleSceneReader;

class MONOCLEFILTERS_EXPORT vtkMonocleSceneReconstruction : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleSceneReconstruction* New();
  vtkTypeMacro(vtkMonocleSceneReconstruction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Threads of the saliency (0, the default: all cores).
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Keep the surfaces and parts that build when others fail (see above).
  vtkSetMacro(KeepPartialModel, vtkTypeBool);
  vtkGetMacro(KeepPartialModel, vtkTypeBool);
  vtkBooleanMacro(KeepPartialModel, vtkTypeBool);
  ///@}

  ///@{
  /// What the last update left out with KeepPartialModel on (see above).
  int GetNumberOfOmissions();
  const char* GetOmissionKind(int omission);
  int GetOmissionId(int omission);
  void GetOmissionCurveIds(int omission, vtkIdList* curveIds);
  const char* GetOmissionMessage(int omission);
  ///@}

  /// A stage's message (ReadableMessage's) in a person's words, without class names or
  /// curve-index lists: "surface 1 has 49 points of known depth, not three off one line: ..."
  /// → "surface 1 needs one more symmetric pair: ...". Unknown messages keep their text, without
  /// the "vtkClass: " prefixes.
  static std::string PlainMessage(const std::string& message);

  vtkPolyData* GetModelOutput() { return this->GetOutput(0); }
  vtkImageData* GetPhotoOutput();

  /// The scene's reader (its counts and photo file name; valid after an update).
  vtkMonocleSceneReader* GetSceneReader();

  /// A VTK error or warning text ("ERROR: In file, line N\nvtkClass (0x…): message") as one
  /// readable line "vtkClass: message" (what monocle-modeler and Python's monocle print).
  static std::string ReadableMessage(const char* vtkMessage);

  ///@{
  /// The stages of the last update, in order, and their wall-clock times.
  int GetNumberOfStages();
  const char* GetStageName(int stage);
  double GetStageSeconds(int stage);
  ///@}

protected:
  vtkMonocleSceneReconstruction();
  ~vtkMonocleSceneReconstruction() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int NumberOfThreads = 0;
  vtkTypeBool KeepPartialModel = 0;

private:
  vtkMonocleSceneReconstruction(const vtkMonocleSceneReconstruction&) = delete;
  void operator=(const vtkMonocleSceneReconstruction&) = delete;

  /// KeepPartialModel's stage: the groups (kind "surface" or "part") of `fitted` that build,
  /// each filter made by `make`; nullptr when none does (omissions recorded).
  vtkSmartPointer<vtkPolyData> BuildGroups(const std::string& kind, vtkPolyData* fitted,
    const std::function<vtkSmartPointer<vtkAlgorithm>(vtkPolyData*)>& make, double span);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
