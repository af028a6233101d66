// SPDX-License-Identifier: BSD-3-Clause
// monocle-saliency PHOTO [--out DIR] [--scale SIGMA] [--method automatic|direct|fourier]
//                  [--threads N]
// Computes the §2.1 saliency of a photo with vtkMonocleSaliency and writes
// DIR/CurveSaliency.png and DIR/JunctionSaliency.png (8-bit), then prints one line of timing.
#include "vtkMonocleSaliency.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int Usage()
{
  std::cerr << "usage: monocle-saliency PHOTO [--out DIR] [--scale SIGMA] "
               "[--method automatic|direct|fourier] [--threads N]\n";
  return EXIT_FAILURE;
}

// Writes `name` of `image` as an 8-bit PNG, mapping [0, top] to [0, 255].
bool WriteMap(vtkImageData* image, const char* name, double top, const std::string& path)
{
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray(name));
  if (!values)
  {
    return false;
  }
  vtkNew<vtkImageData> png;
  png->SetExtent(image->GetExtent());
  vtkNew<vtkUnsignedCharArray> bytes;
  bytes->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    const double v = top > 0 ? 255.0 * values->GetValue(i) / top : 0.0;
    bytes->SetValue(i, static_cast<unsigned char>(std::min(255.0, std::max(0.0, v + 0.5))));
  }
  png->GetPointData()->SetScalars(bytes);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(png);
  writer->Write();
  return writer->GetErrorCode() == 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return Usage();
  }
  std::string photo, out = ".";
  vtkNew<vtkMonocleSaliency> saliency;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--scale" && i + 1 < argc)
      saliency->SetScale(std::atof(argv[++i]));
    else if (a == "--threads" && i + 1 < argc)
      saliency->SetNumberOfThreads(std::atoi(argv[++i]));
    else if (a == "--method" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      if (m == "direct")
        saliency->SetVotingMethodToDirect();
      else if (m == "fourier")
        saliency->SetVotingMethodToFourier();
      else if (m == "automatic")
        saliency->SetVotingMethodToAutomatic();
      else
        return Usage();
    }
    else if (a.rfind("--", 0) == 0 || !photo.empty())
      return Usage();
    else
      photo = a;
  }
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(photo.c_str()));
  if (!reader)
  {
    std::cerr << "monocle-saliency: cannot read '" << photo << "' (not a known image format)\n";
    return EXIT_FAILURE;
  }
  reader->SetFileName(photo.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput()->GetPointData()->GetScalars())
  {
    std::cerr << "monocle-saliency: failed to read '" << photo << "'\n";
    return EXIT_FAILURE;
  }
  saliency->SetInputConnection(reader->GetOutputPort());
  const auto start = std::chrono::steady_clock::now();
  saliency->Update();
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  vtkImageData* field = saliency->GetOutput();
  if (saliency->GetErrorCode() != 0 || !field->GetPointData()->GetArray("CurveSaliency"))
  {
    std::cerr << "monocle-saliency: the saliency computation failed\n";
    return EXIT_FAILURE;
  }
  vtksys::SystemTools::MakeDirectory(out);
  const double* range = field->GetPointData()->GetArray("CurveSaliency")->GetRange();
  const std::string curvePath = out + "/CurveSaliency.png";
  const std::string junctionPath = out + "/JunctionSaliency.png";
  if (!WriteMap(field, "CurveSaliency", range[1], curvePath) ||
    !WriteMap(field, "JunctionSaliency", 0.25, junctionPath))
  {
    std::cerr << "monocle-saliency: cannot write the maps into '" << out << "'\n";
    return EXIT_FAILURE;
  }
  int dims[3];
  field->GetDimensions(dims);
  std::cout << "saliency of " << photo << " (" << dims[0] << "x" << dims[1] << ", sigma "
            << saliency->GetScale() << " px): " << ms << " ms, " << saliency->GetNumberOfTokens()
            << " tokens, "
            << (saliency->GetVotingMethodUsed() == vtkMonocleSaliency::FOURIER ? "Fourier"
                                                                               : "Direct")
            << " voting; wrote " << curvePath << " and " << junctionPath << "\n";
  return EXIT_SUCCESS;
}
