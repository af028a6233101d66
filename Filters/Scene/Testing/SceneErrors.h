// SPDX-License-Identifier: BSD-3-Clause
// The message ParseScene refuses a scene text with, for the scene tests' tables of bad input.
#ifndef MonocleTestingSceneErrors_h
#define MonocleTestingSceneErrors_h

#include "Scene.h"

#include <string>

namespace monocle
{
namespace testing
{
/// SceneError's message for `text`, or "(accepted)" when ParseScene takes it.
inline std::string SceneErrorOf(const std::string& text)
{
  try
  {
    monocle::ParseScene(text);
  }
  catch (const monocle::SceneError& e)
  {
    return e.what();
  }
  return "(accepted)";
}
}
}

#endif
