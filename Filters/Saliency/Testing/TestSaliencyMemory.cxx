// SPDX-License-Identifier: BSD-3-Clause
// Resource limits (docs/RELIABILITY.md): vtkMonocleSaliency on the largest image it accepts —
// MaximumNumberOfPixels = 2^26, an 8192 × 8192 grey photo — with its default parameters, and the
// process's peak resident memory, which must stay within the bound documented in
// docs/RELIABILITY.md: 32 bytes per pixel of the image on top of the input (2.1 GB here; 22 were
// measured: the five float maps of the output are 20 of them). One
// more pixel is refused.
//
//   TestSaliencyMemory [SIDE]     (SIDE = 8192 by default; a smaller side for a quick look)
#include "vtkMonocleSaliency.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/resource.h>

namespace
{
double PeakResidentBytes()
{
  struct rusage usage;
  ::getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * double(usage.ru_maxrss);
}

bool Refused = false;
void OnError(vtkObject*, unsigned long, void*, void* data)
{
  Refused =
    std::string(static_cast<const char*>(data)).find("MaximumNumberOfPixels") != std::string::npos;
}
} // namespace

int main(int argc, char* argv[])
{
  const int side = argc > 1 ? std::atoi(argv[1]) : 8192;
  const double pixels = double(side) * side;
  vtkNew<vtkImageData> image;
  image->SetDimensions(side, side, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  // discs and stripes: edges everywhere, as in a busy photo
  for (int y = 0; y < side; ++y)
  {
    for (int x = 0; x < side; ++x)
    {
      const int cx = (x / 256) * 256 + 128, cy = (y / 256) * 256 + 128;
      const bool disc = std::hypot(x - cx, y - cy) < 90;
      p[std::size_t(y) * side + x] = disc ? 220 : ((x / 64 + y / 64) % 2 ? 90 : 30);
    }
  }
  const double before = PeakResidentBytes();
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputData(image);
  const auto start = std::chrono::steady_clock::now();
  saliency->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double peak = PeakResidentBytes();
  const double perPixel = (peak - before) / pixels;
  std::cout << side << " x " << side << " (" << pixels / 1e6 << " MP): " << seconds << " s, peak "
            << peak / 1e9 << " GB, " << perPixel << " bytes per pixel above the input ("
            << before / 1e9 << " GB before), output "
            << saliency->GetOutput()->GetActualMemorySize() / 1024.0 << " MB, "
            << saliency->GetNumberOfTokens() << " tokens\n";
  int failures = 0;
  if (saliency->GetOutput()->GetNumberOfPoints() != vtkIdType(side) * side)
  {
    std::cerr << "no saliency computed\n";
    ++failures;
  }
  if (!(perPixel <= 32))
  {
    std::cerr << "peak memory above the documented 32 bytes per pixel\n";
    ++failures;
  }
  if (side == 8192)
  {
    // one pixel over the cap is refused, with the cap in the message
    vtkNew<vtkImageData> over;
    over->SetDimensions(8192 * 8192 + 1, 1, 1);
    over->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<vtkMonocleSaliency> refused;
    vtkNew<vtkCallbackCommand> error;
    error->SetCallback(OnError);
    refused->AddObserver(vtkCommand::ErrorEvent, error);
    vtkNew<vtkCallbackCommand> ignore;
    refused->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
    refused->SetInputData(over);
    refused->Update();
    if (!Refused || refused->GetOutput()->GetNumberOfPoints() != 0)
    {
      std::cerr << "an image over MaximumNumberOfPixels was not refused\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
