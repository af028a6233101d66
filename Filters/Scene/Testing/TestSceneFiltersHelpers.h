// SPDX-License-Identifier: BSD-3-Clause
// What the scene file's VTK tests (TestSceneFilters.cxx, TestSceneReconstructionFilter.cxx)
// share: a temporary folder, and a scene on the bundled coffee photo written beside a copy of it.
#ifndef monocle_TestSceneFiltersHelpers_h
#define monocle_TestSceneFiltersHelpers_h

#include "FileIO.h"
#include "PaperSettings.h"
#include "Scene.h"
#include "vtkCallbackCommand.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleSceneWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace
{
inline std::string Folder()
{
  char pattern[] = "/tmp/monocle-scene-filters-XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  return dir ? dir : "/tmp";
}

// a scene on the bundled coffee photo, written next to a copy of it
inline std::string WriteCoffeeScene(
  const std::string& folder, const std::string& curves, const std::string& extra = "")
{
  const std::string photo = monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.png");
  monocle::WriteFileAtomically(folder + "/coffee.png", photo);
  const std::string path = folder + "/scene.monocle.json";
  monocle::WriteFileAtomically(path,
    R"({"format": "monocle-scene", "version": 1, "photo": {"path": "coffee.png", "width": 600,
    "height": 400, "sha256": ")" +
      monocle::Sha256Hex(photo) + R"("}, "curves": [)" + curves + "]" + extra + "}");
  return path;
}
} // namespace

#endif
