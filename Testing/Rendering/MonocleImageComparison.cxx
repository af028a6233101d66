// SPDX-License-Identifier: BSD-3-Clause
#include "MonocleImageComparison.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkImageDifference.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace monocle
{
namespace testing
{

bool HasFlag(int argc, char* argv[], const char* flag)
{
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], flag))
    {
      return true;
    }
  }
  return false;
}

namespace
{
const char* Value(int argc, char* argv[], const char* flag)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], flag))
    {
      return argv[i + 1];
    }
  }
  return nullptr;
}
} // namespace

vtkSmartPointer<vtkActor> ColourPerCell(vtkPolyData* lines, double width, double z)
{
  vtkNew<vtkPolyData> colored;
  colored->ShallowCopy(lines);
  vtkNew<vtkIntArray> index;
  index->SetName("CellIndex");
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    index->InsertNextValue(static_cast<int>(c));
  }
  colored->GetCellData()->SetScalars(index);
  vtkNew<vtkLookupTable> hues;
  hues->SetNumberOfTableValues(8);
  hues->SetHueRange(0.0, 0.85);
  hues->SetSaturationRange(1.0, 1.0);
  hues->SetValueRange(1.0, 1.0);
  hues->SetRange(0, 7);
  hues->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(colored);
  mapper->SetLookupTable(hues);
  mapper->SetScalarModeToUseCellData();
  mapper->SetScalarRange(0, 7);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(width);
  actor->SetPosition(0, 0, z);
  return actor;
}

void FramePhoto(vtkRenderWindow* window, vtkRenderer* renderer, int width, int height)
{
  renderer->SetBackground(0.1, 0.1, 0.12);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double cx = 0.5 * (width - 1), cy = 0.5 * (height - 1);
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, 1000.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.5 * height);
  renderer->ResetCameraClippingRange();
}

int CompareWithBaseline(vtkRenderWindow* window, int argc, char* argv[])
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  return CompareImageWithBaseline(grab, argc, argv);
}

int CompareImageWithBaseline(vtkAlgorithm* image, int argc, char* argv[])
{
  if (const char* out = Value(argc, argv, "--generate-baseline"))
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(out);
    writer->SetInputConnection(image->GetOutputPort());
    writer->Write();
    std::cout << "baseline written to " << out << "\n";
    return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  const bool expectMismatch = HasFlag(argc, argv, "--expect-mismatch");
  const char* maxErrorText = Value(argc, argv, "--max-error");
  const double maxError = maxErrorText ? std::atof(maxErrorText) : 10.0;

  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  const std::string baseline = testing->GetValidImageFileName();
  if (baseline.empty() || !vtksys::SystemTools::FileExists(baseline))
  {
    std::cerr << "baseline missing: '" << baseline << "' (this always fails)\n";
    return EXIT_FAILURE;
  }
  // Keep the rendering for a person to look at.
  const std::string name = vtksys::SystemTools::GetFilenameWithoutLastExtension(baseline);
  const std::string rendered = std::string(testing->GetTempDirectory()) + "/" + name +
    (expectMismatch ? "-changed.png" : ".png");
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(rendered.c_str());
    writer->SetInputConnection(image->GetOutputPort());
    writer->Write();
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  vtkNew<vtkImageDifference> strict;
  strict->SetInputConnection(image->GetOutputPort());
  strict->SetImageConnection(reader->GetOutputPort());
  strict->SetThreshold(0);
  strict->AllowShiftOff();
  strict->AveragingOff();
  strict->Update();
  const double strictError = strict->GetThresholdedError();
  const bool stockPassed = testing->RegressionTest(image, 10.0) == vtkTesting::PASSED;
  const bool passed = stockPassed && strictError <= maxError;
  std::cout << "rendering " << rendered << " vs " << baseline << ": strict error " << strictError
            << " (max " << maxError << "), vtkTesting " << (stockPassed ? "passed" : "failed")
            << "\n";
  if (expectMismatch)
  {
    std::cout << (passed ? "ERROR: the changed scene matched the baseline\n"
                         : "OK: the changed scene was detected\n");
    return passed ? EXIT_FAILURE : EXIT_SUCCESS;
  }
  return passed ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace testing
} // namespace monocle
