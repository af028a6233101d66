// SPDX-License-Identifier: BSD-3-Clause
// Rendering test: the CurveSaliency map of the bundled coffee photo, colour-mapped and shown
// with a vtkImageActor in an orthographic view (also the README's picture).
// --change renders a deliberately different scene (another voting scale) that must not match.
#include "MonocleImageComparison.h"
#include "vtkMonocleSaliency.h"

#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapToColors.h"
#include "vtkImageMapper3D.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const bool change = monocle::testing::HasFlag(argc, argv, "--change");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.png");
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputConnection(reader->GetOutputPort());
  saliency->SetScale(change ? 2.5 : 4.0);
  saliency->Update();
  if (saliency->GetErrorCode() != 0 || !saliency->GetOutput()->GetPointData())
  {
    std::cerr << "saliency failed\n";
    return EXIT_FAILURE;
  }

  // A perceptual dark-to-bright ramp (black, purple, orange, yellow) over [0, 1.2].
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(256);
  lut->SetRange(0.0, 1.2);
  for (int i = 0; i < 256; ++i)
  {
    const double t = i / 255.0;
    lut->SetTableValue(i, std::min(1.0, 1.6 * t), std::pow(t, 1.8), 0.5 * std::sin(M_PI * t), 1.0);
  }
  lut->Build();
  vtkNew<vtkImageMapToColors> colors;
  colors->SetInputConnection(saliency->GetOutputPort());
  colors->SetLookupTable(lut);
  colors->SetOutputFormatToRGB();
  colors->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "CurveSaliency");

  vtkNew<vtkImageActor> actor;
  actor->GetMapper()->SetInputConnection(colors->GetOutputPort());
  actor->InterpolateOff();
  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(actor);
  vtkNew<vtkRenderWindow> window;
  monocle::testing::FramePhoto(window, renderer, 600, 400);
  return monocle::testing::CompareWithBaseline(window, argc, argv);
}
