// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the scene-file parser (Filters/Scene/Core/Scene.h). Any input either parses —
// and then writes and re-parses to the same scene — or is refused with a SceneError; nothing else
// (no crash, no other exception, no hang).
#include "Scene.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    const monocle::Scene scene = monocle::ParseScene(text);
    const std::string written = monocle::WriteScene(scene);
    if (monocle::WriteScene(monocle::ParseScene(written)) != written)
    {
      std::abort(); // a round trip must be exact
    }
  }
  catch (const monocle::SceneError&)
  {
  }
  return 0;
}
