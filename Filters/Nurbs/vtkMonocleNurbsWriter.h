// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleNurbsWriter
 * @brief   writes the NURBS curves of vtkMonocleNurbsFit (or vtkMonocleNurbsReader) as free-form
 *          OBJ or Monocle's JSON.
 *
 * The input is output 0 of vtkMonocleNurbsFit: the curves are rebuilt from its arrays (Order,
 * NumberOfControlPoints, Closed, KnotOffset, ControlPointOffset; field data Knots, Weights,
 * ControlPoints; see vtkMonocleNurbsFit.h), so the file holds the exact curves, not their
 * samples. The file name's extension picks the format: `.json`, else OBJ (see
 * Filters/Nurbs/Core/NurbsIO.h). The file is written to a temporary name first and renamed, so a
 * failed write never leaves half a file. Errors: an input without the arrays, an unwritable file.
 */
#ifndef vtkMonocleNurbsWriter_h
#define vtkMonocleNurbsWriter_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkWriter.h"

class MONOCLEFILTERS_EXPORT vtkMonocleNurbsWriter : public vtkWriter
{
public:
  static vtkMonocleNurbsWriter* New();
  vtkTypeMacro(vtkMonocleNurbsWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkMonocleNurbsWriter() = default;
  ~vtkMonocleNurbsWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;

private:
  vtkMonocleNurbsWriter(const vtkMonocleNurbsWriter&) = delete;
  void operator=(const vtkMonocleNurbsWriter&) = delete;
};

#endif
