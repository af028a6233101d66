// SPDX-License-Identifier: BSD-3-Clause
// Rendering test (§4.1, like the paper's Fig. 7): the coffee cup as a generalized cylinder. Left:
// the photo with the labelled curves (limb edges red, the rim — the cross-section — yellow) and
// eight of the reconstructed cross-section rings drawn over it (cyan). Right: the part textured
// from the photo, floating above the image plane, seen obliquely. The curves are the ones a
// person would draw along the cup's sides and rim (straight limbs, an elliptical rim), labelled
// by the contract of Filters/Core/Labels.h. --change flips the depth: a scene that must not
// match the baseline.
#include "MonocleImageComparison.h"
#include "vtkMonocleGeneralizedCylinder.h"
#include "vtkMonocleNurbsFit.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkImageActor.h"
#include "vtkImageMapper3D.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
vtkSmartPointer<vtkActor> LinesActor(vtkPolyData* lines, double r, double g, double b, double z)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(3);
  actor->SetPosition(0, 0, z);
  return actor;
}
} // namespace

// The labelled curves, in the photo's frame (VTK's: y up): the cup's two limbs, its rim.
vtkSmartPointer<vtkPolyData> LabelledCurves()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  const double limbs[2][4] = { { 176, 290, 201, 140 }, { 407, 290, 383, 145 } };
  for (const auto& limb : limbs)
  {
    lines->InsertNextCell(101);
    for (int i = 0; i <= 100; ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(
        limb[0] + (limb[2] - limb[0]) * i / 100.0, limb[1] + (limb[3] - limb[1]) * i / 100.0, 0));
    }
    label->InsertNextValue(1);
  }
  lines->InsertNextCell(181);
  for (int k = 0; k <= 180; ++k)
  {
    const double phi = 2 * M_PI * (k % 180) / 180;
    lines->InsertCellPoint(
      points->InsertNextPoint(291.5 + 115.5 * std::cos(phi), 295 + 90 * std::sin(phi), 0));
  }
  label->InsertNextValue(2);
  auto curves = vtkSmartPointer<vtkPolyData>::New();
  curves->SetPoints(points);
  curves->SetLines(lines);
  curves->GetCellData()->AddArray(label);

  return curves;
}

// Eight rings of the part as closed polylines, projected onto the photo (z dropped).
vtkSmartPointer<vtkPolyData> ProjectedRings(vtkPolyData* part)
{
  const int R = 48;
  const vtkIdType rings = part->GetFieldData()->GetArray("Axis")->GetNumberOfTuples();
  vtkNew<vtkCellArray> sectionLines;
  for (vtkIdType i = 0; i < rings; i += std::max<vtkIdType>(1, rings / 7))
  {
    sectionLines->InsertNextCell(R + 1);
    for (int j = 0; j <= R; ++j)
    {
      sectionLines->InsertCellPoint(i * R + j % R);
    }
  }
  auto flat = vtkSmartPointer<vtkPolyData>::New(); // the rings projected: drop z
  {
    vtkNew<vtkPoints> projected;
    for (vtkIdType p = 0; p < part->GetNumberOfPoints(); ++p)
    {
      double x[3];
      part->GetPoint(p, x);
      projected->InsertNextPoint(x[0], x[1], 0);
    }
    flat->SetPoints(projected);
    flat->SetLines(sectionLines);
  }

  return flat;
}

// The right view: the textured part above a second copy of the photo.
vtkSmartPointer<vtkRenderer> TexturedPartView(vtkPNGReader* reader, vtkPolyData* part)
{
  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(reader->GetOutputPort());
  texture->InterpolateOn();
  vtkNew<vtkPolyDataMapper> partMapper;
  partMapper->SetInputData(part);
  partMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> partActor;
  partActor->SetMapper(partMapper);
  partActor->SetTexture(texture);
  double bounds[6];
  part->GetBounds(bounds);
  partActor->SetPosition(0, 0, 40 - bounds[4]); // floating 40 px above the photo
  vtkNew<vtkImageActor> photo2;
  photo2->GetMapper()->SetInputConnection(reader->GetOutputPort());
  auto right = vtkSmartPointer<vtkRenderer>::New();
  right->SetViewport(0.5, 0, 1, 1);
  right->AddViewProp(photo2);
  right->AddActor(partActor);
  right->SetBackground(0.15, 0.15, 0.2);

  return right;
}

int main(int argc, char* argv[])
{
  const bool change = monocle::testing::HasFlag(argc, argv, "--change");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.png");
  reader->Update();

  const vtkSmartPointer<vtkPolyData> curves = LabelledCurves();

  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputData(curves);
  fit->SetTolerance(0.2);
  vtkNew<vtkMonocleGeneralizedCylinder> cylinder;
  cylinder->SetInputConnection(fit->GetOutputPort(0));
  cylinder->SetPhotoConnection(reader->GetOutputPort());
  cylinder->SetRingResolution(48);
  cylinder->SetFlipDepth(change);
  cylinder->Update();
  vtkPolyData* part = cylinder->GetOutput();
  auto* tilt = part->GetFieldData()->GetArray("Tilt");
  if (part->GetNumberOfCells() < 100 || !tilt)
  {
    std::cerr << "no generalized cylinder\n";
    return EXIT_FAILURE;
  }
  // the rim's minor/major ratio is cos γ
  std::cout << "tilt " << tilt->GetComponent(0, 0) << " degrees (expected "
            << std::acos(90 / 115.5) * 180 / M_PI << ")\n";
  if (std::fabs(tilt->GetComponent(0, 0) - std::acos(90 / 115.5) * 180 / M_PI) > 1.0)
  {
    std::cerr << "wrong tilt\n";
    return EXIT_FAILURE;
  }

  const vtkSmartPointer<vtkPolyData> flat = ProjectedRings(part);

  vtkNew<vtkImageActor> photo;
  photo->GetMapper()->SetInputConnection(reader->GetOutputPort());
  photo->InterpolateOff();
  vtkNew<vtkRenderer> left;
  left->SetBackground(0.1, 0.1, 0.12);
  left->SetViewport(0, 0, 0.5, 1);
  left->AddViewProp(photo);
  left->AddActor(LinesActor(curves, 1, 0.2, 0.2, 2));
  left->AddActor(LinesActor(flat, 0.2, 1, 1, 3));

  const vtkSmartPointer<vtkRenderer> right = TexturedPartView(reader, part);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(900, 300);
  window->AddRenderer(left);
  window->AddRenderer(right);
  for (vtkRenderer* r : { left.Get(), right.Get() })
  {
    r->GetActiveCamera()->ParallelProjectionOn();
    r->ResetCamera();
  }
  left->GetActiveCamera()->SetParallelScale(200);
  right->GetActiveCamera()->Elevation(-60);
  right->GetActiveCamera()->Azimuth(25);
  right->GetActiveCamera()->OrthogonalizeViewUp();
  right->ResetCamera();
  right->GetActiveCamera()->Zoom(1.5);
  right->ResetCameraClippingRange();
  window->Render();
  return monocle::testing::CompareWithBaseline(window, argc, argv);
}
