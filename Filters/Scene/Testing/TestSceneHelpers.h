// SPDX-License-Identifier: BSD-3-Clause
// What the scene file's Core tests (TestScene*.cxx) share: a temporary directory, a scene using
// every field, the minimal scene and its one-field edits.
#ifndef monocle_TestSceneHelpers_h
#define monocle_TestSceneHelpers_h

#include "FileIO.h"
#include "Parameters.h"
#include "Scene.h"
#include "SceneErrors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <utility>

namespace
{
using monocle::testing::SceneErrorOf;

inline std::string TemporaryDirectory()
{
  char pattern[] = "/tmp/monocle-scene-XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  return dir ? dir : "/tmp";
}

inline monocle::Scene FullScene()
{
  monocle::Scene s;
  s.Photo.Path = "photo.png";
  s.Photo.Width = 600;
  s.Photo.Height = 400;
  s.Photo.Sha256 = std::string(64, 'a');
  s.Saliency.Scale = 5;
  s.Saliency.LowThreshold = 20.5;
  s.Saliency.AngularExponent = 4;
  s.Tracing.SearchRadius = 8;
  s.Tracing.MaximumLength = 5000;
  s.Tracing.BridgeLength = 8;
  s.Tracing.MinimumEdgeLength = 15;
  s.Tracing.EndsAtClicks = true;
  s.Fitting.Order = 3;
  s.Fitting.Tolerance = 0.1 + 0.2; // not exactly representable: tests round-trip precision
  s.Cylinders.RingResolution = 48;
  s.Cylinders.FlipDepth = true;
  s.Cylinders.DepthOffset = -3.25;
  s.Symmetry.Direction = { { 1.0 / 3, -2.0 / 7 } };
  s.Symmetry.PlaneAngle = 45;
  monocle::SceneCurve limb;
  limb.Id = 0;
  limb.Label = monocle::LimbEdge;
  limb.Seed = { { 190.25, 185 } };
  s.Curves.push_back(limb);
  monocle::SceneCurve rim;
  rim.Id = 7;
  rim.Label = monocle::CrossSection;
  rim.Part = 1;
  rim.Points = { { 1, 2 }, { 3.5, 4 }, { 5, 6.125 } };
  rim.Closed = true;
  s.Curves.push_back(rim);
  monocle::SceneCurve a, b;
  a.Id = 3;
  a.Label = b.Label = monocle::SymmetricPair;
  b.Id = 4;
  a.Partner = 4;
  b.Partner = 3;
  a.Seed = { { 10, 10 } };
  b.Seed = { { 20, 10 } };
  s.Curves.push_back(a);
  s.Curves.push_back(b);
  s.Parts.emplace();
  monocle::ScenePart p0, p1;
  p0.Id = 0;
  p1.Id = 1;
  p1.Parent = 0;
  p1.FlipDepth = false;
  p1.DepthOffset = 2;
  s.Parts->push_back(p0);
  s.Parts->push_back(p1);
  s.Symmetry.FlipDepth = true;
  s.Surfaces.emplace();
  monocle::SceneSurface f;
  f.Id = 2;
  f.Curves = { 3, 0, 7 };
  f.Mirror = false;
  f.Quadric = true;
  s.Surfaces->push_back(f);
  monocle::SceneSurface side;
  side.Id = 3;
  side.Curves = { 0 };
  side.Parallel = true;
  s.Surfaces->push_back(side);
  return s;
}

const char* Minimal = R"({"format": "monocle-scene", "version": 1,
  "photo": {"path": "p.png", "width": 100, "height": 50},
  "curves": [{"id": 0, "label": "limb", "seed": [10, 20]}]})";

// the minimal scene with `from` replaced by `to`
inline std::string Edited(const std::string& from, const std::string& to)
{
  std::string s = Minimal;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

} // namespace

#endif
