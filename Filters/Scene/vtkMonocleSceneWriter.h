// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSceneWriter
 * @brief   saves labelled clicks and drawn curves as a Monocle scene file
 * (Filters/Scene/Core/Scene.h, docs/scene-format.md) — the inverse of vtkMonocleSceneReader.
 *
 * Input 0: the seeds, one point per click with point data `CurveId`, `Label` and
 * optionally `PartId`, `Partner` (output 1 of vtkMonocleSceneReader, or what a
 * widget collects). Seeds sharing a CurveId are one curve's clicks in point order (written as
 * `seeds`; a lone seed as `seed`, unless the base scene wrote that curve as `seeds`); they must
 * agree on Label, PartId and Partner (an error otherwise). Input 1 (optional): drawn curves, one
 * polyline per curve with the same arrays as cell data and `Closed` (output 2 of the reader);
 * without input 1 the base scene's drawn curves are kept (those whose CurveId no seed has), as
 * ParaView's Save Data of vtkMonocleSceneClicks needs.
 * Points are in the photo's image frame (origin 0, spacing 1, y up, as the reader gives them).
 *
 * Everything else — the photo, the parameters, the parts, the surfaces — comes from the base scene:
 * the field data `SceneJSON` of input 0 (or 1), which the reader attaches, or else PhotoFileName
 * (the photo is read for its size and hashed). The field data `Attachments` (Labels.h), when
 * present, replaces the parts' parents; a PartId used by a curve but missing from the parts is
 * added. Curves are written in the order of their CurveId. The file is written atomically (an
 * interrupted save leaves the previous scene), and what is written is validated first: an
 * inconsistent scene (e.g. a partner that does not exist, a cyclic part graph) is an error, not a
 * file. Reading the written file gives the same curves; coordinates survive the y flip exactly
 * for integer and half-pixel positions and within 1e-12 px otherwise.
 */
#ifndef vtkMonocleSceneWriter_h
#define vtkMonocleSceneWriter_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkWriter.h"

class MONOCLEFILTERS_EXPORT vtkMonocleSceneWriter : public vtkWriter
{
public:
  static vtkMonocleSceneWriter* New();
  vtkTypeMacro(vtkMonocleSceneWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The photo, when there is no base scene (or to point an existing scene at another file):
  /// written relative to the scene file's folder when it is inside it.
  vtkSetStringMacro(PhotoFileName);
  vtkGetStringMacro(PhotoFileName);
  ///@}

  void SetDrawnCurvesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkMonocleSceneWriter();
  ~vtkMonocleSceneWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* PhotoFileName = nullptr;

private:
  vtkMonocleSceneWriter(const vtkMonocleSceneWriter&) = delete;
  void operator=(const vtkMonocleSceneWriter&) = delete;
};

#endif
