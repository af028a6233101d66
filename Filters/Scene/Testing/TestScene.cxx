// SPDX-License-Identifier: BSD-3-Clause
// The scene file (Filters/Scene/Core/Scene.h) and its file I/O (FileIO.h): known hashes, round
// trips, clicks of a curve, defaults. Bad input (the malformed scene matrix, the photo check, a
// writer killed mid-save, the parameter table) is in TestSceneMalformed.cxx.
#include "FileIO.h"
#include "Parameters.h"
#include "Scene.h"
#include "SceneErrors.h"

#include <gtest/gtest.h>

#include "TestSceneHelpers.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <utility>

TEST(FileIO, Sha256KnownAnswers)
{
  // FIPS 180-4 examples and the empty message
  EXPECT_EQ(
    monocle::Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(
    monocle::Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(monocle::Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
    "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(monocle::Sha256Hex(std::string(1000000, 'a')),
    "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(FileIO, ReadRefusesMissingAndOversizedFiles)
{
  EXPECT_THROW(monocle::ReadFile("/nonexistent/monocle"), monocle::FileError);
  const std::string dir = TemporaryDirectory();
  monocle::WriteFileAtomically(dir + "/f", std::string(1000, 'x'));
  EXPECT_EQ(monocle::ReadFile(dir + "/f").size(), 1000u);
  EXPECT_THROW(monocle::ReadFile(dir + "/f", 999), monocle::FileError);
  // a failed write leaves the previous file as it was
  EXPECT_THROW(monocle::WriteFileAtomically(dir + "/no/such/dir/f", "y"), monocle::FileError);
  EXPECT_THROW(monocle::WriteFileAtomically(dir + "/", "y"), monocle::FileError);
  EXPECT_EQ(monocle::ReadFile(dir + "/f"), std::string(1000, 'x'));
}

TEST(Scene, RoundTripIsIdentical)
{
  const monocle::Scene s = FullScene();
  const std::string text = monocle::WriteScene(s);
  const monocle::Scene back = monocle::ParseScene(text);
  EXPECT_TRUE(back == s);
  EXPECT_EQ(monocle::WriteScene(back), text);
  EXPECT_EQ(back.Fitting.Tolerance.value(), 0.1 + 0.2); // bit for bit
  EXPECT_EQ(back.Symmetry.Direction.value()[1], -2.0 / 7);
  ASSERT_EQ(back.Curves.size(), 4u);
  EXPECT_EQ(back.Curves[1].Label, monocle::CrossSection);
  EXPECT_EQ(back.Curves[1].Points[2][1], 6.125);
  EXPECT_EQ(back.Parts->at(1).Parent.value(), 0);
  EXPECT_EQ(back.Tracing.BridgeLength.value(), 8);
  EXPECT_EQ(back.Tracing.MinimumEdgeLength.value(), 15);
  EXPECT_TRUE(back.Tracing.EndsAtClicks.value());
  EXPECT_NE(text.find("\"endsAtClicks\": true"), std::string::npos) << text;
  // absent parameters stay absent
  EXPECT_FALSE(back.Saliency.HighThreshold.has_value());
  EXPECT_FALSE(back.Tracing.FollowCorners.has_value());
  EXPECT_FALSE(back.Curves[0].Closed.has_value());

  monocle::Scene changed = s;
  changed.Curves[0].Seed = { { 190.25, 185.5 } };
  EXPECT_FALSE(changed == s);
}

// A curve of several clicks ("seeds"): Seed is the first click, MoreSeeds the others, and the
// file says "seeds" back, even for one click; "seed" stays "seed".
TEST(Scene, CurveOfSeveralClicks)
{
  const std::string text = Edited(R"("seed": [10, 20])",
    R"("seeds": [[10, 20], [30.5, 20.25], [60, 10]]}, {"id": 1, "seeds": [[5, 5]]},
    {"id": 2, "seed": [7, 7])");
  const monocle::Scene s = monocle::ParseScene(text);
  ASSERT_EQ(s.Curves.size(), 3u);
  const monocle::SceneCurve& c = s.Curves[0];
  ASSERT_TRUE(c.Seed.has_value());
  EXPECT_EQ((*c.Seed)[0], 10);
  ASSERT_EQ(c.MoreSeeds.size(), 2u);
  EXPECT_EQ(c.MoreSeeds[0][0], 30.5);
  EXPECT_EQ(c.MoreSeeds[0][1], 20.25);
  EXPECT_EQ(c.MoreSeeds[1][0], 60);
  EXPECT_TRUE(c.SeedList);
  EXPECT_EQ(c.Seeds().size(), 3u);
  EXPECT_EQ(c.Seeds()[2][1], 10);
  EXPECT_TRUE(c.Points.empty());
  // one click given as "seeds" is one click, written back as "seeds"
  EXPECT_TRUE(s.Curves[1].SeedList);
  EXPECT_TRUE(s.Curves[1].MoreSeeds.empty());
  EXPECT_EQ(s.Curves[1].Seeds().size(), 1u);
  EXPECT_FALSE(s.Curves[2].SeedList);

  const std::string canonical = monocle::WriteScene(s);
  EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(canonical)), canonical); // byte for byte
  EXPECT_TRUE(monocle::ParseScene(canonical) == s);
  EXPECT_NE(canonical.find("\"seeds\": [\n        [\n          10.0,\n          20.0\n"
                           "        ],\n        [\n          30.5,\n          20.25\n"),
    std::string::npos)
    << canonical;
  // curve 1 is written as "seeds", curve 2 as "seed"
  const auto one = canonical.find("\"id\": 1,"), two = canonical.find("\"id\": 2,");
  ASSERT_NE(one, std::string::npos);
  ASSERT_NE(two, std::string::npos);
  EXPECT_NE(canonical.substr(one, two - one).find("\"seeds\""), std::string::npos);
  EXPECT_NE(canonical.substr(two).find("\"seed\": ["), std::string::npos);
  EXPECT_EQ(canonical.substr(two).find("\"seeds\""), std::string::npos);

  // built in code: further clicks make "seeds" whatever SeedList says; one click is "seed"
  monocle::Scene built = monocle::ParseScene(Minimal);
  EXPECT_EQ(monocle::WriteScene(built).find("\"seeds\""), std::string::npos);
  built.Curves[0].MoreSeeds.push_back({ { 40, 30 } });
  const std::string twoClicks = monocle::WriteScene(built);
  EXPECT_NE(twoClicks.find("\"seeds\""), std::string::npos);
  EXPECT_EQ(twoClicks.find("\"seed\""), std::string::npos);
  const monocle::Scene back = monocle::ParseScene(twoClicks);
  EXPECT_TRUE(back == built);
  EXPECT_EQ(back.Curves[0].MoreSeeds.at(0)[1], 30);
  // the order of the clicks is the curve's: another order is another scene
  monocle::Scene swapped = built;
  std::swap(*swapped.Curves[0].Seed, swapped.Curves[0].MoreSeeds[0]);
  EXPECT_FALSE(swapped == built);
  // further clicks without a first one are not a curve: the text does not parse
  monocle::Scene headless = built;
  headless.Curves[0].Seed.reset();
  EXPECT_NE(SceneErrorOf(monocle::WriteScene(headless)).find("curves[0].seeds[0]: expected [x, y]"),
    std::string::npos);
}

// Every scene file written before "seeds" existed reads and writes back byte for byte: the
// canonical text of a one-click curve is still "seed", exactly as before.
TEST(Scene, ExistingScenesRoundTripByteForByte)
{
  const std::string minimal = R"({
  "format": "monocle-scene",
  "version": 1,
  "photo": {
    "path": "p.png",
    "width": 100,
    "height": 50
  },
  "curves": [
    {
      "id": 0,
      "label": "limb",
      "part": 0,
      "seed": [
        10.0,
        20.0
      ]
    }
  ]
}
)";
  EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(Minimal)), minimal);
  EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(minimal)), minimal);
  for (const char* name :
    { "coffee.monocle.json", "blox.monocle.json", "coffee-clicks.monocle.json" })
  {
    // the bundled files are hand-edited (key order): their canonical text round-trips exactly
    const monocle::Scene s =
      monocle::ParseScene(monocle::ReadFile(std::string(MONOCLE_DATA_DIR "/") + name));
    const std::string canonical = monocle::WriteScene(s);
    EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(canonical)), canonical) << name;
    // the cup of coffee-clicks is given by clicks only (each curve "seeds": several clicks); the
    // other two are drawn or of single clicks
    const bool cup = std::string(name) == "coffee-clicks.monocle.json";
    EXPECT_EQ(canonical.find("\"seeds\"") != std::string::npos, cup) << name;
    for (const auto& c : s.Curves)
    {
      EXPECT_EQ(c.SeedList, cup) << name;
      EXPECT_EQ(c.MoreSeeds.empty(), !cup) << name;
      if (cup)
      {
        EXPECT_TRUE(c.Points.empty()) << name << ": a drawn curve in the cup";
      }
    }
  }
  const monocle::Scene full = monocle::ParseScene(monocle::WriteScene(FullScene()));
  EXPECT_EQ(monocle::WriteScene(full), monocle::WriteScene(FullScene()));
  EXPECT_EQ(monocle::WriteScene(full).find("\"seeds\""), std::string::npos);
}

TEST(Scene, MinimalSceneHasDefaults)
{
  const monocle::Scene s = monocle::ParseScene(Minimal);
  EXPECT_EQ(s.Photo.Path, "p.png");
  ASSERT_EQ(s.Curves.size(), 1u);
  EXPECT_EQ(s.Curves[0].Part, 0);
  EXPECT_FALSE(s.Parts.has_value());
  EXPECT_FALSE(s.Saliency.Scale.has_value());
  // y down in the scene, up in VTK's image frame
  const auto p = monocle::SceneToImageFrame(*s.Curves[0].Seed, 50);
  EXPECT_EQ(p[1], 29);
  EXPECT_EQ(monocle::ImageFrameToScene(p, 50)[1], 20);
}
