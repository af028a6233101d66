// SPDX-License-Identifier: BSD-3-Clause
// Labelled image curves as the §4.1 filters take them: polylines with the `Label` and `PartId`
// cell arrays (Filters/Core/Labels.h), built point list by point list in the tests.
#ifndef MonocleTestingLabelledCurves_h
#define MonocleTestingLabelledCurves_h

#include "Labels.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

namespace monocle
{
namespace testing
{
struct LabelledCurves
{
  vtkNew<vtkPolyData> Curves;
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  vtkNew<vtkIntArray> Labels;
  vtkNew<vtkIntArray> Parts;

  LabelledCurves()
  {
    this->Labels->SetName(monocle::LabelArrayName);
    this->Parts->SetName(monocle::PartIdArrayName);
    this->Curves->SetPoints(this->Points);
    this->Curves->SetLines(this->Lines);
    this->Curves->GetCellData()->AddArray(this->Labels);
    this->Curves->GetCellData()->AddArray(this->Parts);
  }

  // one polyline of x y pairs; closed ones repeat their first point
  void AddCurve(const std::vector<double>& xy, bool closed, int label, int part)
  {
    const vtkIdType n = vtkIdType(xy.size() / 2);
    this->Lines->InsertNextCell(closed ? n + 1 : n);
    for (vtkIdType i = 0; i < (closed ? n + 1 : n); ++i)
    {
      this->Lines->InsertCellPoint(
        this->Points->InsertNextPoint(xy[2 * (i % n)], xy[2 * (i % n) + 1], 0));
    }
    this->Labels->InsertNextValue(label);
    this->Parts->InsertNextValue(part);
  }
};
}
}

#endif
