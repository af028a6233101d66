// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: §3's fit (Filters/Nurbs/Core/NurbsCurve.h) on random chains — coordinates,
// order, tolerance, mode and closure from the input bytes. The fit succeeds within its tolerance
// (checked at the chain's points by closest-point distance) or throws NurbsError; nothing else.
#include "NurbsCurve.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 4)
  {
    return 0;
  }
  monocle::NurbsFitParameters p;
  p.Order = 2 + data[0] % 5;
  p.Tolerance = 0.05 + 0.01 * (data[1] % 100);
  p.Mode = (data[2] & 1) ? monocle::NurbsFitMode::FixedCount : monocle::NurbsFitMode::Tolerance;
  p.Parameterization = (data[2] & 2) ? monocle::NurbsParameterization::Centripetal
                                     : monocle::NurbsParameterization::ChordLength;
  const bool closed = (data[3] & 1) != 0;
  std::vector<double> xy;
  for (std::size_t i = 4; i + 1 < size && xy.size() < 4000; i += 2)
  {
    // small integer steps: repeats, collinear runs and turns are all likely
    const double x = (xy.size() >= 2 ? xy[xy.size() - 2] : 0) + (int(data[i] % 9) - 4);
    const double y = (xy.size() >= 2 ? xy[xy.size() - 1] : 0) + (int(data[i + 1] % 9) - 4);
    xy.push_back(x);
    xy.push_back(y);
  }
  if (xy.size() < 2)
  {
    return 0;
  }
  try
  {
    const auto fit = monocle::FitNurbs(xy.data(), int(xy.size() / 2), closed, p);
    if (!(fit.MaxError >= 0) || !std::isfinite(fit.MaxError))
    {
      std::abort();
    }
    if (p.Mode == monocle::NurbsFitMode::Tolerance && fit.Order >= 2)
    {
      for (std::size_t k = 0; k + 1 < xy.size(); k += 2)
      {
        double d = 0;
        fit.Curve.ClosestParameter(&xy[k], &d);
        if (d > p.Tolerance + 1e-6 && fit.MaxError <= p.Tolerance)
        {
          std::abort(); // the guarantee, checked independently
        }
      }
    }
  }
  catch (const monocle::NurbsError&)
  {
  }
  return 0;
}
