// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: §2.2–2.3 (Filters/Tracing/Core/EdgeTracer.h) on random saliency fields and
// clicks — maps of 1–48 × 1–48 pixels from the input bytes (with zeros, plateaus, NaN and ±∞ among
// the values), parameters in and out of range, clicks inside and outside the image. The tracer
// throws EdgeTracerError for bad parameters; otherwise every seed has a status, every traced
// edge is a chain of distinct 8-connected pixels inside the image within MaximumLength, and
// every edge and junction index is valid — also with crossings, corners, candidate crests and
// curves of several clicks (CurveIds). Nothing else.
#include "EdgeTracer.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace
{
float Value(std::uint8_t b)
{
  switch (b)
  {
    case 251:
      return std::numeric_limits<float>::quiet_NaN();
    case 252:
      return std::numeric_limits<float>::infinity();
    case 253:
      return -std::numeric_limits<float>::infinity();
    case 254:
      return -1.0f;
    default:
      return float(b) / 100.0f; // 0 … 2.5: below and above the thresholds
  }
}

/// The input bytes, read one at a time (0 past the end: an older, shorter input keeps its meaning).
struct Bytes
{
  const std::uint8_t* Data;
  std::size_t Size, At = 0;
  std::uint8_t operator()() { return this->At < this->Size ? this->Data[this->At++] : 0; }
};

/// The field: smooth blobs from a few bytes (crests are likely) or raw bytes per pixel.
void MakeField(Bytes& next, monocle::SaliencyView& view, std::vector<float> (&maps)[4])
{
  view.Width = 1 + next() % 48;
  view.Height = 1 + next() % 48;
  const std::size_t n = std::size_t(view.Width) * std::size_t(view.Height);
  const bool raw = next() & 1;
  for (auto& m : maps)
  {
    m.resize(n);
  }
  if (raw)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      for (auto& m : maps)
      {
        m[i] = Value(next());
      }
    }
  }
  else
  {
    // a few lines a·x + b·y = c with a ridge across them
    const int lines = 1 + next() % 4;
    for (int l = 0; l < lines; ++l)
    {
      const double angle = next() * 3.14159265 / 128, offset = next() % 48,
                   width = 0.5 + next() % 4;
      const double ca = std::cos(angle), sa = std::sin(angle);
      for (int y = 0; y < view.Height; ++y)
      {
        for (int x = 0; x < view.Width; ++x)
        {
          const double d = x * ca + y * sa - offset;
          const float s = float(std::exp(-d * d / (2 * width * width)));
          const std::size_t i = std::size_t(y) * view.Width + x;
          maps[0][i] += s;
          maps[1][i] += s + 0.05f * l;
          maps[2][i] = float(std::fmod(angle + 1.5707963, 3.14159265));
          maps[3][i] += 0.1f * s * float(l);
        }
      }
    }
  }
}

/// The parameters (in and out of range) and the clicks (inside and outside the image).
monocle::EdgeTracerParameters MakeParameters(
  Bytes& next, std::vector<double>& clicks, std::vector<int>& curveIds, int& count)
{
  monocle::EdgeTracerParameters p;
  p.SearchRadius = 0.25 + next() % 20;
  p.MinimumSaliency = (next() % 100) / 100.0;
  p.JunctionThreshold = 0.01 + (next() % 30) / 100.0;
  p.JunctionMinimumLambda2 = (next() % 50) / 100.0;
  p.MaximumTurn = 10 + next() % 90;
  p.JunctionRadius = 0.25 + next() % 8;
  p.MaximumLength = 2 + next() % 3000;
  count = 1 + next() % 6;
  for (int c = 0; c < count; ++c)
  {
    clicks.push_back(double(int(next()) - 40) / 2.0 + 0.25 * (next() % 4));
    clicks.push_back(double(int(next()) - 40) / 2.0 + 0.25 * (next() % 4));
  }
  // beyond the paper (bytes after the clicks; an older, shorter input leaves them at 0, the
  // paper's behaviour): crossings, corners, candidate crests, curves of several clicks
  const std::uint8_t mode = next();
  p.BridgeLength = (mode & 1) ? 1 + next() % 12 : 0;
  p.BridgeAngle = 5 + next() % 50;
  p.FollowCorners = mode & 2;
  p.EndsAtClicks = mode & 4;
  p.MinimumEdgeLength = (mode & 8) ? 2 + next() % 40 : 2;
  if (mode & 16)
  {
    for (int c = 0; c < count; ++c)
    {
      curveIds.push_back(int(next() % 4) - 1); // −1 (alone), 0, 1, 2
    }
  }
  return p;
}

/// Every seed has a status, every edge is a chain of distinct 8-connected pixels inside the image
/// within MaximumLength, every edge and junction index is valid; else abort.
void CheckResult(const monocle::TraceResult& r, const monocle::SaliencyView& view,
  const monocle::EdgeTracerParameters& p, int count)
{
  if (r.Seeds.size() != std::size_t(count))
  {
    std::abort();
  }
  for (const auto& s : r.Seeds)
  {
    const bool traced = s.Status == monocle::SeedStatus::Traced;
    if (traced != (s.Edge >= 0) || (traced && s.Edge >= int(r.Edges.size())) ||
      (!traced && s.Reason.empty()))
    {
      std::abort();
    }
  }
  for (const auto& e : r.Edges)
  {
    if (e.Points.empty() || int(e.Points.size()) > p.MaximumLength ||
      e.StartJunction >= int(r.Junctions.size()) || e.EndJunction >= int(r.Junctions.size()))
    {
      std::abort();
    }
    std::set<std::pair<int, int>> seen;
    for (std::size_t i = 0; i < e.Points.size(); ++i)
    {
      const auto& q = e.Points[i];
      if (q.X < 0 || q.Y < 0 || q.X >= view.Width || q.Y >= view.Height ||
        !seen.insert({ q.X, q.Y }).second || !std::isfinite(q.SubX) || !std::isfinite(q.SubY))
      {
        std::abort();
      }
      if (i > 0 && (std::abs(q.X - e.Points[i - 1].X) > 1 || std::abs(q.Y - e.Points[i - 1].Y) > 1))
      {
        std::abort();
      }
    }
  }
  for (const auto& j : r.Junctions)
  {
    for (int e : j.Edges)
    {
      if (e < 0 || e >= int(r.Edges.size()))
      {
        std::abort();
      }
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes next{ data, size };
  monocle::SaliencyView view;
  std::vector<float> maps[4];
  MakeField(next, view, maps);
  view.CurveSaliency = maps[0].data();
  view.Lambda1 = maps[1].data();
  view.Orientation = maps[2].data();
  view.JunctionSaliency = maps[3].data();
  std::vector<double> clicks;
  std::vector<int> curveIds;
  int count = 0;
  const monocle::EdgeTracerParameters p = MakeParameters(next, clicks, curveIds, count);
  monocle::TraceResult r;
  try
  {
    const monocle::EdgeTracer tracer(view, p);
    r = tracer.TraceSeeds(clicks, curveIds);
  }
  catch (const monocle::EdgeTracerError&)
  {
    return 0;
  }
  CheckResult(r, view, p, count);
  return 0;
}
