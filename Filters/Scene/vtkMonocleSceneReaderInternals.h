// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMonocleSceneReaderInternals.h
 * @brief Private to Monocle::Filters: the scene reader's state, shared by
 *        vtkMonocleSceneReader.cxx (reading the scene and its photo) and
 *        vtkMonocleSceneReaderConfigure.cxx (the Configure* methods that hand the scene's
 *        parameters to the filters of the chain).
 */
#ifndef vtkMonocleSceneReaderInternals_h
#define vtkMonocleSceneReaderInternals_h

#include "vtkMonocleSceneReader.h"

#include "Scene.h"

#include "vtkImageReader2.h"
#include "vtkSmartPointer.h"

#include <string>

struct vtkMonocleSceneReader::Internals
{
  bool Valid = false;
  monocle::Scene Scene;
  std::string Text; // canonical
  std::string PhotoPath;
  vtkSmartPointer<vtkImageReader2> PhotoReader;
};

#endif
