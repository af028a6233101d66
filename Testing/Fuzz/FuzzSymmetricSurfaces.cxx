// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: §4.2's reconstruction (Filters/Symmetry/Core/SymmetricSurfaces.h) on random
// labelled curves — straight or bent segments, random partners, surfaces, direction and angle from
// the input bytes. It returns a finite model or throws SymmetryError; nothing else.
#include "SymmetricSurfaces.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::size_t at = 0;
  const auto next = [&]() -> int { return at < size ? data[at++] : 0; };
  const int curves = 1 + next() % 8;
  std::vector<monocle::SymmetricCurve> input;
  for (int c = 0; c < curves; ++c)
  {
    const double x0 = next(), y0 = next(), x1 = next(), y1 = next(), bend = next() - 128;
    const double mx = 0.5 * (x0 + x1) + 0.1 * bend, my = 0.5 * (y0 + y1) - 0.1 * bend;
    try
    {
      input.push_back(
        { monocle::NurbsCurve(3, 2, { 0, 0, 0, 1, 1, 1 }, { x0, y0, mx, my, x1, y1 }), -1 });
    }
    catch (const monocle::NurbsError&)
    {
      return 0;
    }
  }
  // partners: pairs (2k, 2k + 1) when the byte says so
  for (int c = 0; c + 1 < curves; c += 2)
  {
    if (next() & 1)
    {
      input[std::size_t(c)].Partner = c + 1;
      input[std::size_t(c + 1)].Partner = c;
    }
  }
  std::vector<monocle::SymmetrySurface> surfaces;
  const int count = next() % 3;
  for (int f = 0; f < count; ++f)
  {
    monocle::SymmetrySurface s;
    s.Id = f;
    const int members = 1 + next() % curves;
    for (int m = 0; m < members; ++m)
    {
      s.Curves.push_back(next() % curves);
    }
    s.Mirror = next() & 1;
    s.Quadric = next() & 1;
    s.Parallel = (next() & 3) == 0;
    surfaces.push_back(s);
  }
  monocle::SymmetricParameters p;
  if (next() & 1)
  {
    p.Direction = std::array<double, 2>{ double(next() - 128), double(next() - 128) };
  }
  p.PlaneAngle = 1 + next() % 89;
  p.Samples = 8 + next() % 64;
  p.FlipDepth = next() & 1;
  try
  {
    const auto result = monocle::ReconstructSymmetricSurfaces(input, surfaces, p);
    for (const auto& mesh : result.Surfaces)
    {
      for (const auto& v : mesh.Vertices)
      {
        if (!std::isfinite(v.Position[0]) || !std::isfinite(v.Position[1]) ||
          !std::isfinite(v.Position[2]))
        {
          std::abort();
        }
      }
      for (const auto& t : mesh.Triangles)
      {
        for (int k : t)
        {
          if (k < 0 || k >= int(mesh.Vertices.size()))
          {
            std::abort();
          }
        }
      }
    }
  }
  catch (const monocle::SymmetryError&)
  {
  }
  return 0;
}
