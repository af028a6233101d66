// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleNurbsReader
 * @brief   reads NURBS curves from free-form OBJ (`cstype bspline` / `curv`) or Monocle's JSON.
 *
 * The file's extension picks the format (`.json`, else OBJ). The outputs are those of
 * vtkMonocleNurbsFit: 0, the curves sampled as polylines with their arrays (Order,
 * NumberOfControlPoints, Closed, KnotOffset, ControlPointOffset; field data Knots, Weights,
 * ControlPoints; point data Parameter, Tangent); 1, their control polygons. A missing or
 * malformed file gives an error naming the line or field, and empty outputs.
 */
#ifndef vtkMonocleNurbsReader_h
#define vtkMonocleNurbsReader_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MONOCLEFILTERS_EXPORT vtkMonocleNurbsReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMonocleNurbsReader* New();
  vtkTypeMacro(vtkMonocleNurbsReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Samples per knot span of output 0 (default 10).
  vtkSetClampMacro(SamplesPerSpan, int, 1, 1000);
  vtkGetMacro(SamplesPerSpan, int);
  ///@}

protected:
  vtkMonocleNurbsReader();
  ~vtkMonocleNurbsReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int SamplesPerSpan = 10;

private:
  vtkMonocleNurbsReader(const vtkMonocleNurbsReader&) = delete;
  void operator=(const vtkMonocleNurbsReader&) = delete;
};

#endif
