#include "vtkMonocleSaliency.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
    return EXIT_FAILURE;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkMonocleSaliency> saliency;
  saliency->SetInputConnection(reader->GetOutputPort());
  saliency->Update();
  vtkDataArray* cs = saliency->GetOutput()->GetPointData()->GetArray("CurveSaliency");
  if (!cs || cs->GetRange()[1] <= 0.5)
  {
    std::cerr << "no saliency\n";
    return EXIT_FAILURE;
  }
  std::cout << "consumer: CurveSaliency max " << cs->GetRange()[1] << "\n";
  return EXIT_SUCCESS;
}
