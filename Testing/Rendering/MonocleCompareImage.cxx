// SPDX-License-Identifier: BSD-3-Clause
// MonocleCompareImage IMAGE.png -V BASELINE.png -T TMPDIR [--expect-mismatch] [--max-error E]
// [--generate-baseline OUT.png]: the rendering tests' baseline comparison
// (MonocleImageComparison.h) for a screenshot written by another program (monocle-modeler).
#include "MonocleImageComparison.h"

#include "vtkNew.h"
#include "vtkPNGReader.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkPNGReader> reader;
  if (argc < 2 || !reader->CanReadFile(argv[1]))
  {
    std::cerr << "MonocleCompareImage: cannot read the image '" << (argc > 1 ? argv[1] : "")
              << "'\n";
    return EXIT_FAILURE;
  }
  reader->SetFileName(argv[1]);
  reader->Update();
  return monocle::testing::CompareImageWithBaseline(reader, argc, argv);
}
