// SPDX-License-Identifier: BSD-3-Clause
// Rendering test (§2.2–2.3): edges traced from coarse clicks on the bundled coffee photo, one
// colour per edge, with their junctions (white points) and the clicks (small black points), over
// the photo. --change drops two clicks: a scene that must not match the baseline.
#include "MonocleImageComparison.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkImageActor.h"
#include "vtkImageMapper3D.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPoints.h"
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
  // coarse clicks (VTK frame, y up): saucer rim, cup rim, coffee surface, spoon, handle, cup side
  const auto& clicks = monocle::testing::CoffeeClicks;
  vtkNew<vtkPoints> clickPoints;
  vtkNew<vtkCellArray> clickVerts;
  for (int i = 0; i < 8; ++i)
  {
    if (change && (i == 2 || i == 5))
    {
      continue;
    }
    tracer->AddSeedPoint(clicks[i][0], clicks[i][1]);
    const vtkIdType id = clickPoints->InsertNextPoint(clicks[i][0], clicks[i][1], 2.0);
    clickVerts->InsertNextCell(1, &id);
  }
  tracer->Update();
  vtkPolyData* edges = tracer->GetOutput(0);
  std::cout << edges->GetNumberOfCells() << " edges, " << edges->GetNumberOfPoints() << " points, "
            << tracer->GetOutput(1)->GetNumberOfPoints() << " junctions, "
            << tracer->GetNumberOfRefusedSeeds() << " refused\n";
  if (edges->GetNumberOfCells() < (change ? 4 : 6) || tracer->GetNumberOfRefusedSeeds() != 0)
  {
    std::cerr << "unexpected tracing result\n";
    return EXIT_FAILURE;
  }

  // one colour per edge
  const vtkSmartPointer<vtkActor> edgeActor = monocle::testing::ColourPerCell(edges, 3, 1);

  vtkNew<vtkPolyDataMapper> junctionMapper;
  junctionMapper->SetInputConnection(tracer->GetOutputPort(1));
  junctionMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> junctionActor;
  junctionActor->SetMapper(junctionMapper);
  junctionActor->GetProperty()->SetColor(1, 1, 1);
  junctionActor->GetProperty()->SetPointSize(9);
  junctionActor->SetPosition(0, 0, 3);

  vtkNew<vtkPolyData> clickData;
  clickData->SetPoints(clickPoints);
  clickData->SetVerts(clickVerts);
  vtkNew<vtkPolyDataMapper> clickMapper;
  clickMapper->SetInputData(clickData);
  vtkNew<vtkActor> clickActor;
  clickActor->SetMapper(clickMapper);
  clickActor->GetProperty()->SetColor(0, 0, 0);
  clickActor->GetProperty()->SetPointSize(5);

  vtkNew<vtkImageActor> photo;
  photo->GetMapper()->SetInputConnection(reader->GetOutputPort());
  photo->InterpolateOff();
  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(photo);
  renderer->AddActor(edgeActor);
  renderer->AddActor(junctionActor);
  renderer->AddActor(clickActor);
  vtkNew<vtkRenderWindow> window;
  monocle::testing::FramePhoto(window, renderer, 600, 400);
  return monocle::testing::CompareWithBaseline(window, argc, argv);
}
