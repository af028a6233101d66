// SPDX-License-Identifier: BSD-3-Clause
// Rendering test (§3): traced edges of the coffee photo (thin white), their fitted NURBS curves
// (thick, one colour per curve) and control polygons (black lines with points). --change fits
// with order 2 (polylines): a scene that must not match the baseline.
#include "MonocleImageComparison.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkImageActor.h"
#include "vtkImageMapper3D.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  const bool change = monocle::testing::HasFlag(argc, argv, "--change");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.png");
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMonocleEdgeTracer> tracer;
  tracer->SetInputConnection(saliency->GetOutputPort());
  const auto& clicks = monocle::testing::CoffeeClicks;
  for (const auto& c : clicks)
  {
    tracer->AddSeedPoint(c[0], c[1]);
  }
  vtkNew<vtkMonocleNurbsFit> fit;
  fit->SetInputConnection(tracer->GetOutputPort());
  fit->SetOrder(change ? 2 : 3);
  fit->SetTolerance(change ? 3.0 : 0.5);
  fit->Update();
  vtkPolyData* curves = fit->GetOutput(0);
  std::cout << curves->GetNumberOfCells() << " curves from "
            << tracer->GetOutput()->GetNumberOfCells() << " edges\n";
  if (curves->GetNumberOfCells() != tracer->GetOutput()->GetNumberOfCells() ||
    curves->GetNumberOfCells() < 6)
  {
    std::cerr << "unexpected fit result\n";
    return EXIT_FAILURE;
  }
  const vtkSmartPointer<vtkActor> curveActor = monocle::testing::ColourPerCell(curves, 4, 1);

  vtkNew<vtkPolyDataMapper> edgeMapper;
  edgeMapper->SetInputConnection(tracer->GetOutputPort(0));
  edgeMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> edgeActor;
  edgeActor->SetMapper(edgeMapper);
  edgeActor->GetProperty()->SetColor(1, 1, 1);
  edgeActor->SetPosition(0, 0, 2);

  vtkNew<vtkPolyDataMapper> polygonMapper;
  polygonMapper->SetInputConnection(fit->GetOutputPort(1));
  polygonMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> polygonActor;
  polygonActor->SetMapper(polygonMapper);
  polygonActor->GetProperty()->SetColor(0, 0, 0);
  polygonActor->GetProperty()->SetPointSize(5);
  polygonActor->GetProperty()->SetVertexVisibility(true);
  polygonActor->GetProperty()->SetVertexColor(0, 0, 0);
  polygonActor->SetPosition(0, 0, 3);

  vtkNew<vtkImageActor> photo;
  photo->GetMapper()->SetInputConnection(reader->GetOutputPort());
  photo->InterpolateOff();
  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(photo);
  renderer->AddActor(curveActor);
  renderer->AddActor(edgeActor);
  renderer->AddActor(polygonActor);
  vtkNew<vtkRenderWindow> window;
  monocle::testing::FramePhoto(window, renderer, 600, 400);
  return monocle::testing::CompareWithBaseline(window, argc, argv);
}
