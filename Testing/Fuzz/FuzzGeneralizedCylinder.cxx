// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: §4.1 (Filters/Cylinders/Core/GeneralizedCylinder.h) on random labelled curves —
// two limb polylines (straight, bent, crossing, touching, degenerate) and one or two cross-section
// polylines (ellipse arcs with noise, lines, points), parameters from the input bytes, then
// AttachParts on random part graphs. It returns a finite mesh of Rings × RingResolution vertices
// with unit normals, or throws GeneralizedCylinderError; nothing else.
#include "GeneralizedCylinder.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
// an order-2 NURBS curve through the points (clamped knots)
monocle::NurbsCurve Polyline(const std::vector<double>& xy)
{
  const int n = int(xy.size() / 2);
  std::vector<double> knots = { 0, 0 };
  for (int i = 1; i < n - 1; ++i)
  {
    knots.push_back(i);
  }
  knots.push_back(n - 1);
  knots.push_back(n - 1);
  return monocle::NurbsCurve(2, 2, knots, xy);
}

bool Finite(const std::array<double, 3>& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// The input bytes, read one at a time (0 past the end).
struct Bytes
{
  const std::uint8_t* Data;
  std::size_t Size, At = 0;
  int operator()() { return this->At < this->Size ? this->Data[this->At++] : 0; }
};

/// A limb: a few points of a bent segment.
std::vector<double> MakeLimb(Bytes& next)
{
  std::vector<double> limb;
  const int points = 2 + next() % 6;
  const double x0 = next(), y0 = next(), dx = next() - 128, dy = next() - 128;
  const double bend = (next() - 128) / 8.0;
  for (int i = 0; i < points; ++i)
  {
    const double t = double(i) / (points - 1);
    limb.push_back(x0 + t * dx - bend * std::sin(3.14159 * t) * dy / 128);
    limb.push_back(y0 + t * dy + bend * std::sin(3.14159 * t) * dx / 128);
  }
  return limb;
}

/// A cross-section: a noisy elliptic arc (a NurbsError when degenerate).
monocle::NurbsCurve MakeSection(Bytes& next)
{
  const int points = 2 + next() % 40;
  const double cx = next(), cy = next(), a = next() / 2.0, b = next() / 4.0;
  const double angle = next() / 40.0, arc = 0.5 + next() / 40.0, noise = next() / 64.0;
  std::vector<double> xy;
  for (int i = 0; i < points; ++i)
  {
    const double t = arc * i / points;
    const double ex = a * std::cos(t), ey = b * std::sin(t);
    xy.push_back(cx + ex * std::cos(angle) - ey * std::sin(angle) + noise * ((i * 7) % 5 - 2));
    xy.push_back(cy + ex * std::sin(angle) + ey * std::cos(angle) + noise * ((i * 3) % 5 - 2));
  }
  return Polyline(xy);
}

/// Every vertex and normal finite, the normals and end tangents unit, the arrays consistent;
/// else abort.
void CheckPart(
  const monocle::GeneralizedCylinderPart& result, const monocle::GeneralizedCylinderParameters& p)
{
  if (result.Vertices.size() != std::size_t(result.Rings) * std::size_t(p.RingResolution) ||
    result.Normals.size() != result.Vertices.size() ||
    result.ImagePositions.size() != result.Vertices.size() ||
    result.Axis.size() != result.Radii.size() || !std::isfinite(result.Tilt) ||
    !std::isfinite(result.AxisPlaneGradient[0]) || !std::isfinite(result.AxisPlaneGradient[1]))
  {
    std::abort();
  }
  for (const auto& t : result.EndTangents) // issue 17: unit 3-D end directions
  {
    if (!Finite(t) || std::fabs(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]) - 1) > 1e-6)
    {
      std::abort();
    }
  }
  for (std::size_t i = 0; i < result.Vertices.size(); ++i)
  {
    const auto& n = result.Normals[i];
    if (!Finite(result.Vertices[i]) || !Finite(n) ||
      std::fabs(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1) > 1e-6)
    {
      std::fprintf(stderr, "vertex %zu of %zu: (%g, %g, %g), normal (%g, %g, %g)\n", i,
        result.Vertices.size(), result.Vertices[i][0], result.Vertices[i][1], result.Vertices[i][2],
        n[0], n[1], n[2]);
      std::abort();
    }
  }
}

/// AttachParts moves the parts along z only; else abort.
void CheckAttachments(std::vector<monocle::GeneralizedCylinderPart>& parts,
  const std::vector<monocle::PartAttachment>& attachments)
{
  try
  {
    std::vector<std::vector<std::array<double, 3>>> before;
    for (const auto& part : parts)
    {
      before.push_back(part.Vertices);
    }
    monocle::AttachParts(parts, attachments);
    for (std::size_t k = 0; k < parts.size(); ++k)
    {
      for (std::size_t i = 0; i < parts[k].Vertices.size(); ++i)
      {
        const auto& v = parts[k].Vertices[i];
        if (!Finite(v) || v[0] != before[k][i][0] || v[1] != before[k][i][1])
        {
          std::abort(); // only z moves
        }
      }
    }
  }
  catch (const monocle::GeneralizedCylinderError&)
  {
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes next{ data, size };
  std::vector<monocle::GeneralizedCylinderPart> parts;
  const int partCount = 1 + next() % 3;
  for (int part = 0; part < partCount; ++part)
  {
    std::vector<double> limbs[2];
    for (auto& limb : limbs)
    {
      limb = MakeLimb(next);
    }
    std::vector<monocle::NurbsCurve> sections;
    const int sectionCount = 1 + next() % 2;
    for (int s = 0; s < sectionCount; ++s)
    {
      try
      {
        sections.push_back(MakeSection(next));
      }
      catch (const monocle::NurbsError&)
      {
        return 0;
      }
    }
    monocle::GeneralizedCylinderParameters p;
    p.DepthOffset = next() - 128;
    p.FlipDepth = next() & 1;
    p.RingResolution = 3 + next() % 62;
    p.Samples = 2 + next() % 300;
    try
    {
      const auto result = monocle::ReconstructGeneralizedCylinder(
        Polyline(limbs[0]), Polyline(limbs[1]), sections, p);
      CheckPart(result, p);
      parts.push_back(result);
    }
    catch (const monocle::GeneralizedCylinderError&)
    {
    }
    catch (const monocle::NurbsError&)
    {
      return 0; // a degenerate limb polyline (coincident points) is refused by NurbsCurve
    }
  }
  std::vector<monocle::PartAttachment> attachments;
  const int count = next() % 4;
  for (int k = 0; k < count; ++k)
  {
    attachments.push_back({ next() % 4, next() % 4 });
  }
  CheckAttachments(parts, attachments);
  return 0;
}
