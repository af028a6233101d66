// SPDX-License-Identifier: BSD-3-Clause
// The scene file (Filters/Scene/Core/Scene.h) and FileIO.h on bad input: the malformed
// scene matrix (each case asserts the field its message names), the photo check, a writer killed
// mid-save that must leave the previous scene intact, and the parameter table's contract.
#include "FileIO.h"
#include "Parameters.h"
#include "Scene.h"
#include "SceneErrors.h"
#include "TestSceneHelpers.h"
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
// One malformed scene: what it is, its text, a substring of the message it must give.
struct MalformedCase
{
  const char* Name;
  std::string Text;
  const char* Expected;
};

// The minimal scene's one curve (Minimal), as CurveCases and RelationCases edit it.
const std::string curve = R"({"id": 0, "label": "limb", "seed": [10, 20]})";

// The file, its format and its photo.
std::vector<MalformedCase> FileCases()
{
  return {
    { "not JSON", "{\"format\": ", "(file): not JSON" },
    { "empty file", "", "(file): not JSON" },
    { "truncated", std::string(Minimal).substr(0, 80), "(file): not JSON" },
    { "top level not an object", "[1, 2]", ": expected an object" },
    { "number too large (FuzzScene)", Edited(R"("width": 100)", R"("width": 1e71792)"),
      "(file): not JSON: number overflow" },
    { "wrong format", Edited("monocle-scene", "monocle-nurbs"), "format: expected" },
    { "missing format", Edited(R"("format": "monocle-scene", )", ""), "format: missing" },
    { "unknown version", Edited(R"("version": 1)", R"("version": 2)"), "version: this Monocle" },
    { "version as string", Edited(R"("version": 1)", R"("version": "1")"), "version:" },
    { "missing photo", Edited(R"("photo": {"path": "p.png", "width": 100, "height": 50},)", ""),
      "photo: missing" },
    { "empty photo path", Edited(R"("path": "p.png")", R"("path": "")"), "photo.path:" },
    { "negative width", Edited(R"("width": 100)", R"("width": -3)"), "photo.width: must be" },
    { "bad hash", Edited(R"("height": 50})", R"("height": 50, "sha256": "xyz"})"),
      "photo.sha256:" },
    { "unknown top-level key", Edited(R"("version": 1,)", R"("version": 1, "lables": [],)"),
      "lables: unknown key" },
    { "misspelt curve key", Edited(R"("label": "limb")", R"("lable": "limb")"),
      "curves[0].lable: unknown key" },
    { "unknown label", Edited(R"("label": "limb")", R"("label": "handle")"),
      "curves[0].label: unknown label \"handle\"" },
    { "label of wrong type", Edited(R"("label": "limb")", R"("label": 1)"), "curves[0].label:" },
  };
}

// The curves: ids, seeds, clicks and drawn points.
std::vector<MalformedCase> CurveCases()
{
  return {
    { "missing curves",
      Edited(R"(,
  "curves": [{"id": 0, "label": "limb", "seed": [10, 20]}])",
        ""),
      "curves: missing" },
    { "curves not an array", Edited(R"([{"id": 0, "label": "limb", "seed": [10, 20]}])", "{}"),
      "curves: expected an array" },
    { "missing curve id", Edited(R"("id": 0, )", ""), "curves[0].id: missing" },
    { "fractional id", Edited(R"("id": 0)", R"("id": 0.5)"), "curves[0].id: expected an integer" },
    { "duplicate curve id", Edited(curve, curve + ", " + curve),
      "curves[1].id: curve 0 is defined twice" },
    { "seed and points",
      Edited(R"("seed": [10, 20])", R"("seed": [10, 20], "points": [[1, 1], [2, 2]])"),
      "curves[0]: a curve has either" },
    { "neither seed nor points", Edited(R"(, "seed": [10, 20])", ""),
      "curves[0]: a curve has either" },
    { "one point", Edited(R"("seed": [10, 20])", R"("points": [[1, 1]])"),
      "curves[0].points: a drawn curve needs 2" },
    { "seed of three numbers", Edited("[10, 20]", "[10, 20, 30]"),
      "curves[0].seed: expected [x, y]" },
    { "seed outside the photo", Edited("[10, 20]", "[10, 60]"),
      "curves[0].seed: (10.0, 60.0) is outside" },
    { "point not a number", Edited(R"("seed": [10, 20])", R"("points": [[1, 1], [2, "a"]])"),
      "curves[0].points[1][1]: expected a number" },
    { "closed traced curve", Edited(R"("seed": [10, 20])", R"("seed": [10, 20], "closed": true)"),
      "curves[0].closed:" },
    { "seed and seeds",
      Edited(R"("seed": [10, 20])", R"("seed": [10, 20], "seeds": [[10, 20], [30, 20]])"),
      "curves[0]: a traced curve has either \"seed\" (one click) or \"seeds\"" },
    { "seeds and points",
      Edited(R"("seed": [10, 20])", R"("seeds": [[10, 20]], "points": [[1, 1], [2, 2]])"),
      "curves[0]: a curve has either" },
    { "seeds not an array", Edited(R"("seed": [10, 20])", R"("seeds": {"x": 10})"),
      "curves[0].seeds: expected an array of clicks" },
    { "empty seeds", Edited(R"("seed": [10, 20])", R"("seeds": [])"),
      "curves[0].seeds: a traced curve needs 1 to 1000000 clicks, not 0" },
    { "a click of three numbers", Edited(R"("seed": [10, 20])", R"("seeds": [[1, 1], [2, 2, 2]])"),
      "curves[0].seeds[1]: expected [x, y]" },
    { "a click not a number", Edited(R"("seed": [10, 20])", R"("seeds": [[1, 1], [2, "a"]])"),
      "curves[0].seeds[1][1]: expected a number" },
    { "a click outside the photo",
      Edited(R"("seed": [10, 20])", R"("seeds": [[10, 20], [30, 20], [10, 60]])"),
      "curves[0].seeds[2]: (10.0, 60.0) is outside the 100 × 50 photo" },
    { "closed curve of clicks",
      Edited(R"("seed": [10, 20])", R"("seeds": [[10, 20], [30, 20]], "closed": true)"),
      "curves[0].closed: only a drawn curve" },
  };
}

// Partners, parts, parameters, surfaces.
std::vector<MalformedCase> RelationCases()
{
  return {
    { "partner that does not exist",
      Edited(R"("label": "limb")", R"("label": "symmetric", "partner": 9)"),
      "curves[0].partner: curve 9 does not exist" },
    { "partner on a limb", Edited(R"("label": "limb")", R"("label": "limb", "partner": 0)"),
      "curves[0].partner: only a curve labelled" },
    { "one-sided partner",
      Edited(curve, R"({"id": 0, "label": "symmetric", "partner": 1, "seed": [1, 1]},
        {"id": 1, "label": "symmetric", "seed": [2, 2]})"),
      "curves[0].partner: curve 1 does not name curve 0" },
    { "curve in an unlisted part", Edited(R"(}]})", R"(, "part": 3}], "parts": [{"id": 0}]})"),
      "curves[0].part: part 3 is not in" },
    { "part attached to itself", Edited(R"(}]})", R"(}], "parts": [{"id": 0, "parent": 0}]})"),
      "parts[0].parent: a part cannot be attached to itself" },
    { "cyclic part graph",
      Edited(R"(}]})", R"(}], "parts": [{"id": 0, "parent": 2}, {"id": 1, "parent": 0},
        {"id": 2, "parent": 1}]})"),
      "parts[0].parent: the part graph has a cycle" },
    { "parent that does not exist", Edited(R"(}]})", R"(}], "parts": [{"id": 0, "parent": 5}]})"),
      "parts[0].parent: part 5 does not exist" },
    { "duplicate part", Edited(R"(}]})", R"(}], "parts": [{"id": 0}, {"id": 0}]})"),
      "parts[1].id: part 0 is defined twice" },
  };
}

// The parameter groups and the surfaces.
std::vector<MalformedCase> ParameterCases()
{
  return {
    { "scale out of range", Edited(R"("curves")", R"("saliency": {"scale": 0}, "curves")"),
      "saliency.scale: must be a number in [0.5, 200.0]" },
    { "threshold not a number",
      Edited(R"("curves")", R"("saliency": {"lowThreshold": "high"}, "curves")"),
      "saliency.lowThreshold: expected a number" },
    { "bridge length out of range",
      Edited(R"("curves")", R"("tracing": {"bridgeLength": 101}, "curves")"),
      "tracing.bridgeLength" },
    { "endsAtClicks not a boolean",
      Edited(R"("curves")", R"("tracing": {"endsAtClicks": 1}, "curves")"),
      "tracing.endsAtClicks" },
    { "unknown parameter", Edited(R"("curves")", R"("tracing": {"radius": 3}, "curves")"),
      "tracing.radius: unknown key" },
    { "flip not a boolean", Edited(R"("curves")", R"("cylinders": {"flipDepth": 1}, "curves")"),
      "cylinders.flipDepth: expected true or false" },
    { "zero symmetry direction",
      Edited(R"("curves")", R"("symmetry": {"direction": [0, 0]}, "curves")"),
      "symmetry.direction: must not be the zero vector" },
    { "surface naming a missing curve",
      Edited(R"(}]})", R"(}], "surfaces": [{"id": 0, "curves": [0, 4]}]})"),
      "surfaces[0].curves[1]: curve 4 does not exist" },
    { "surface without curves", Edited(R"(}]})", R"(}], "surfaces": [{"id": 0, "curves": []}]})"),
      "surfaces[0].curves: expected a non-empty array" },
    { "curve twice in a surface",
      Edited(R"(}]})", R"(}], "surfaces": [{"id": 0, "curves": [0, 0]}]})"),
      "surfaces[0].curves[1]: curve 0 is listed twice" },
    { "duplicate surface",
      Edited(R"(}]})", R"(}], "surfaces": [{"id": 1, "curves": [0]}, {"id": 1, "curves": [0]}]})"),
      "surfaces[1].id: surface 1 is defined twice" },
    { "unknown surface model",
      Edited(R"(}]})", R"(}], "surfaces": [{"id": 1, "curves": [0], "model": "spline"}]})"),
      "surfaces[0].model: expected \"planar\", \"quadric\" or \"parallel\"" },
    { "plane angle of 90°", Edited(R"("curves")", R"("symmetry": {"planeAngle": 90}, "curves")"),
      "symmetry.planeAngle: must be a number in [1.0, 89.0]" },
  };
}

} // namespace

TEST(Scene, MalformedScenesNameTheirField)
{
  std::vector<MalformedCase> cases;
  for (const auto& group : { FileCases(), CurveCases(), RelationCases(), ParameterCases() })
  {
    cases.insert(cases.end(), group.begin(), group.end());
  }
  EXPECT_GE(cases.size(), 58u); // docs/RELIABILITY.md counts 58
  for (const MalformedCase& c : cases)
  {
    const std::string message = SceneErrorOf(c.Text);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << c.Name << ": expected \"" << c.Expected << "\", got \"" << message << "\"";
  }
}

TEST(Scene, PhotoMustExistAndBeUnchanged)
{
  const std::string dir = TemporaryDirectory();
  monocle::WriteFileAtomically(dir + "/p.png", "pretend photo");
  monocle::Scene s = monocle::ParseScene(Minimal);
  s.Photo.Sha256 = monocle::Sha256Hex("pretend photo");
  monocle::WriteSceneFile(s, dir + "/scene.json");
  EXPECT_TRUE(monocle::ReadSceneFile(dir + "/scene.json") == s);
  EXPECT_EQ(monocle::ResolveScenePhotoPath(s, dir + "/scene.json"), dir + "/p.png");

  monocle::WriteFileAtomically(dir + "/p.png", "another photo");
  try
  {
    monocle::ReadSceneFile(dir + "/scene.json");
    FAIL() << "a changed photo was accepted";
  }
  catch (const monocle::SceneError& e)
  {
    EXPECT_NE(std::string(e.what()).find("photo.sha256: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir + "/scene.json: "), std::string::npos) << e.what();
  }
  std::remove((dir + "/p.png").c_str());
  try
  {
    monocle::ReadSceneFile(dir + "/scene.json");
    FAIL() << "a missing photo was accepted";
  }
  catch (const monocle::SceneError& e)
  {
    EXPECT_NE(std::string(e.what()).find("photo.path: Cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(monocle::ReadSceneFile(dir + "/none.json"), monocle::SceneError);
}

// A writer process is killed (SIGKILL) while it saves a large scene over a small one, at several
// moments. Each time the file on disk must be one of the two complete scenes, never a mix.
TEST(Scene, InterruptedSaveKeepsThePreviousScene)
{
  const std::string dir = TemporaryDirectory();
  const std::string path = dir + "/scene.json";
  const monocle::Scene previous = monocle::ParseScene(Minimal);
  monocle::Scene large = previous;
  large.Photo.Width = large.Photo.Height = 100000;
  large.Curves[0].Seed.reset();
  for (int i = 0; i < 400000; ++i)
  {
    large.Curves[0].Points.push_back({ { i * 0.25, i * 0.125 } });
  }
  const std::string previousText = monocle::WriteScene(previous);
  const std::string largeText = monocle::WriteScene(large);

  int interruptedMidWrite = 0;
  for (int delayMs : { 0, 1, 2, 5, 10, 20 })
  {
    monocle::WriteSceneFile(previous, path);
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      ::close(ready[0]);
      (void)!::write(ready[1], "r", 1);
      for (;;)
      {
        monocle::WriteFileAtomically(path, largeText); // until killed
      }
    }
    ::close(ready[1]);
    char byte;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));

    const std::string onDisk = monocle::ReadFile(path);
    EXPECT_TRUE(onDisk == previousText || onDisk == largeText)
      << "after a kill at " << delayMs << " ms the scene is " << onDisk.size() << " bytes";
    EXPECT_NO_THROW(monocle::ParseScene(onDisk));
    // a temporary file left behind shows the kill came in the middle of a write
    if (DIR* d = ::opendir(dir.c_str()))
    {
      while (dirent* e = ::readdir(d))
      {
        const std::string name = e->d_name;
        if (name.rfind(".scene.json.", 0) == 0)
        {
          ++interruptedMidWrite;
          std::remove((dir + "/" + name).c_str());
        }
      }
      ::closedir(d);
    }
  }
  EXPECT_GT(interruptedMidWrite, 0) << "no kill landed during a write: the test proved nothing";
}

// Found by the bad-input matrix: Debian's VTK 9.1 crashes (SIGSEGV) reading a PNG cut short, so
// photos are checked before VTK decodes them (FileIO.h, ImageFileProblem).
TEST(FileIO, ImageFileProblemFindsTruncatedPhotos)
{
  const std::string png = monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.png");
  const std::string jpeg = monocle::ReadFile(MONOCLE_DATA_DIR "/blox.jpg");
  EXPECT_EQ(monocle::ImageFileProblem(png), "");
  EXPECT_EQ(monocle::ImageFileProblem(jpeg), "");
  EXPECT_EQ(monocle::ImageFileProblem(""), "the file is empty");
  for (std::size_t cut : { std::size_t(9), std::size_t(33), png.size() / 2, png.size() - 1 })
  {
    EXPECT_NE(monocle::ImageFileProblem(png.substr(0, cut)).find("PNG file"), std::string::npos)
      << cut;
  }
  EXPECT_NE(
    monocle::ImageFileProblem(jpeg.substr(0, jpeg.size() / 2)).find("JPEG file is truncated"),
    std::string::npos);
  std::string noHeader = png;
  noHeader[12] = 'X'; // the first chunk is not IHDR
  EXPECT_NE(monocle::ImageFileProblem(noHeader).find("IHDR"), std::string::npos);
  EXPECT_EQ(monocle::ImageFileProblem("GIF89a..."), ""); // other formats: their readers decide
}

// Issue 17: a curve on the symmetry plane (a gable roof's ridge) names itself as its partner,
// and "symmetry.closed" asks for a closed model; both read and write back as given.
TEST(Scene, CurveOnTheSymmetryPlaneAndClosedModel)
{
  const std::string text = Edited(R"("label": "limb")", R"("label": "symmetric", "partner": 0)");
  const auto scene = monocle::ParseScene(text);
  ASSERT_TRUE(scene.Curves[0].Partner.has_value());
  EXPECT_EQ(*scene.Curves[0].Partner, scene.Curves[0].Id);
  EXPECT_EQ(monocle::ParseScene(monocle::WriteScene(scene)), scene);
  const std::string closed = Edited(R"("curves")", R"("symmetry": {"closed": true}, "curves")");
  const auto withClosed = monocle::ParseScene(closed);
  ASSERT_TRUE(withClosed.Symmetry.Closed.has_value());
  EXPECT_TRUE(*withClosed.Symmetry.Closed);
  EXPECT_NE(monocle::WriteScene(withClosed).find("\"closed\": true"), std::string::npos);
  EXPECT_EQ(monocle::ParseScene(monocle::WriteScene(withClosed)), withClosed);
  EXPECT_NE(SceneErrorOf(Edited(R"("curves")", R"("symmetry": {"closed": 1}, "curves")"))
              .find("symmetry.closed"),
    std::string::npos);
}

// The one parameter table (Parameters.h): its contract, and the scene file reading and writing
// every stored parameter through it — each key's range refused outside, kept inside, by name.
TEST(Parameters, TableKeepsItsContract)
{
  std::set<std::string> keys, properties;
  for (const monocle::ParameterSpec& p : monocle::ParameterTable())
  {
    const std::string where = std::string(p.VtkClass) + "::" + p.Property;
    EXPECT_LE(p.Minimum, p.Default) << where;
    EXPECT_LE(p.Default, p.Maximum) << where;
    EXPECT_TRUE(properties.insert(where).second) << where << " twice";
    EXPECT_NE(std::string(p.Description), "") << where;
    if (p.Kind != monocle::ParameterKind::Real)
    {
      EXPECT_EQ(p.Minimum, std::floor(p.Minimum)) << where;
      EXPECT_EQ(p.Maximum, std::floor(p.Maximum)) << where;
      EXPECT_EQ(p.Default, std::floor(p.Default)) << where;
    }
    if (p.Kind == monocle::ParameterKind::Boolean)
    {
      EXPECT_EQ(p.Minimum, 0) << where;
      EXPECT_EQ(p.Maximum, 1) << where;
    }
    const int fields =
      int(p.RealField != nullptr) + int(p.IntegerField != nullptr) + int(p.BooleanField != nullptr);
    if (*p.Key)
    {
      EXPECT_TRUE(keys.insert(std::string(p.Group) + "." + p.Key).second) << p.Key << " twice";
      EXPECT_EQ(fields, 1) << where;
      EXPECT_EQ(&monocle::FindParameterByKey(p.Group, p.Key), &p);
      EXPECT_EQ(p.RealField != nullptr, p.Kind == monocle::ParameterKind::Real) << where;
      EXPECT_EQ(p.IntegerField != nullptr, p.Kind == monocle::ParameterKind::Integer) << where;
    }
    else
    {
      EXPECT_EQ(fields, 0) << where;
    }
    EXPECT_EQ(&monocle::FindParameterByProperty(p.VtkClass, p.Property), &p);
    EXPECT_NE(
      std::find(monocle::ParameterGroups().begin(), monocle::ParameterGroups().end(), p.Group),
      monocle::ParameterGroups().end())
      << p.Group;
  }
  EXPECT_GE(keys.size(), 29u); // every key the scene format had before the table
  EXPECT_THROW(monocle::FindParameterByKey("tracing", "noSuchKey"), std::out_of_range);
  EXPECT_THROW(monocle::FindParameterByKey("saliency", ""), std::out_of_range);
}

TEST(Parameters, SceneReadsAndWritesEveryKeyByTheTable)
{
  for (const monocle::ParameterSpec& p : monocle::ParameterTable())
  {
    if (!*p.Key)
    {
      continue;
    }
    const std::string name = std::string(p.Group) + "." + p.Key;
    const auto withValue = [&](const std::string& value)
    {
      return Edited(R"("curves")",
        "\"" + std::string(p.Group) + "\": {\"" + p.Key + "\": " + value + "}, \"curves\"");
    };
    // inside the range: read into the scene's field, written back under the same key
    std::string inside;
    if (p.Kind == monocle::ParameterKind::Boolean)
    {
      inside = p.Default != 0 ? "false" : "true";
    }
    else
    {
      const double v = p.Kind == monocle::ParameterKind::Integer
        ? std::floor(0.5 * (p.Minimum + std::min(p.Maximum, p.Minimum + 100)))
        : p.Minimum + 0.25 * (std::min(p.Maximum, p.Minimum + 100) - p.Minimum);
      std::ostringstream o;
      o.precision(17);
      o << v;
      inside = o.str();
    }
    const monocle::Scene s = monocle::ParseScene(withValue(inside));
    monocle::Scene& m = const_cast<monocle::Scene&>(s);
    if (p.RealField)
    {
      ASSERT_TRUE(p.RealField(m)->has_value()) << name;
      EXPECT_EQ(**p.RealField(m), std::stod(inside)) << name;
    }
    else if (p.IntegerField)
    {
      ASSERT_TRUE(p.IntegerField(m)->has_value()) << name;
      EXPECT_EQ(**p.IntegerField(m), std::stoi(inside)) << name;
    }
    else
    {
      ASSERT_TRUE(p.BooleanField(m)->has_value()) << name;
      EXPECT_EQ(**p.BooleanField(m), inside == "true") << name;
    }
    const std::string written = monocle::WriteScene(s);
    EXPECT_NE(written.find("\"" + std::string(p.Key) + "\": "), std::string::npos) << name;
    EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(written)), written) << name;
    // outside: refused, the message names the key
    if (p.Kind != monocle::ParameterKind::Boolean)
    {
      std::ostringstream below, above;
      below.precision(17);
      above.precision(17);
      below << p.Minimum - (p.Kind == monocle::ParameterKind::Integer ? 1 : 1e-3);
      above << (p.Maximum >= 2147483647 ? 1e12 : p.Maximum + 1);
      for (const std::string& bad : { below.str(), above.str() })
      {
        EXPECT_EQ(SceneErrorOf(withValue(bad)).rfind(name + ": ", 0), 0u)
          << name << " = " << bad << ": " << SceneErrorOf(withValue(bad));
      }
    }
    else
    {
      EXPECT_EQ(SceneErrorOf(withValue("1")).rfind(name + ": expected true or false", 0), 0u)
        << name;
    }
  }
}
