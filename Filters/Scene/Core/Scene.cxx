// SPDX-License-Identifier: BSD-3-Clause
// Reading the scene file (docs/scene-format.md): every value checked where it is read, the error
// naming its JSON path; the cross-references are checked in SceneRelations.cxx, the canonical
// text written in SceneWriter.cxx.
#include "SceneInternal.h"

#include "Parameters.h"

#include "FileIO.h"

#include <climits>
#include <cmath>

namespace monocle
{
using namespace detail;

namespace
{
const char* const LabelNames[CurveLabelCount] = { "unlabelled", "limb", "cross-section",
  "symmetric", "surface" };

void CheckInside(const std::array<double, 2>& p, const ScenePhoto& photo, const std::string& path)
{
  if (!photo.Width || !photo.Height)
  {
    return;
  }
  // pixel centres are at integers, so the photo covers [−0.5, size − 0.5]
  if (p[0] < -0.5 || p[1] < -0.5 || p[0] > *photo.Width - 0.5 || p[1] > *photo.Height - 0.5)
  {
    Fail(path,
      "(" + ObjectReader::Format(p[0]) + ", " + ObjectReader::Format(p[1]) + ") is outside the " +
        std::to_string(*photo.Width) + " × " + std::to_string(*photo.Height) + " photo");
  }
}

ScenePhoto ReadPhoto(const json& j)
{
  ObjectReader r(j, "photo");
  ScenePhoto photo;
  const json& path = r.Require("path");
  if (!path.is_string() || path.get<std::string>().empty())
  {
    Fail("photo.path", "expected a non-empty string, found " + path.dump());
  }
  photo.Path = path.get<std::string>();
  r.Integer("width", photo.Width, 1, 1 << 20);
  r.Integer("height", photo.Height, 1, 1 << 20);
  if (const json* hash = r.Find("sha256"))
  {
    const std::string h = hash->is_string() ? hash->get<std::string>() : std::string();
    if (h.size() != 64 || h.find_first_not_of("0123456789abcdef") != std::string::npos)
    {
      Fail("photo.sha256", "expected 64 lower-case hex digits, found " + hash->dump());
    }
    photo.Sha256 = h;
  }
  r.Finish();
  return photo;
}

SceneCurve ReadCurve(const json& j, const std::string& path, const ScenePhoto& photo)
{
  ObjectReader r(j, path);
  SceneCurve curve;
  curve.Id = ObjectReader::ReadInteger(r.Require("id"), r.Child("id"), 0, INT_MAX);
  if (const json* label = r.Find("label"))
  {
    if (!label->is_string())
    {
      Fail(r.Child("label"), "expected a label name, found " + TypeName(*label));
    }
    try
    {
      curve.Label = SceneLabelFromName(label->get<std::string>());
    }
    catch (const SceneError& e)
    {
      Fail(r.Child("label"), e.what());
    }
  }
  std::optional<int> part;
  r.Integer("part", part, 0, INT_MAX);
  curve.Part = part.value_or(0);
  if (const json* seed = r.Find("seed"))
  {
    curve.Seed = ObjectReader::ReadPoint(*seed, r.Child("seed"));
    CheckInside(*curve.Seed, photo, r.Child("seed"));
  }
  if (const json* seeds = r.Find("seeds"))
  {
    if (curve.Seed)
    {
      Fail(
        path, "a traced curve has either \"seed\" (one click) or \"seeds\" (its clicks), not both");
    }
    if (!seeds->is_array())
    {
      Fail(r.Child("seeds"), "expected an array of clicks [x, y], found " + TypeName(*seeds));
    }
    if (seeds->empty() || seeds->size() > SceneMaximumPointsPerCurve)
    {
      Fail(r.Child("seeds"),
        "a traced curve needs 1 to " + std::to_string(SceneMaximumPointsPerCurve) +
          " clicks, not " + std::to_string(seeds->size()));
    }
    curve.SeedList = true;
    curve.MoreSeeds.reserve(seeds->size() - 1);
    for (std::size_t i = 0; i < seeds->size(); ++i)
    {
      const std::string p = r.Child("seeds") + "[" + std::to_string(i) + "]";
      const auto click = ObjectReader::ReadPoint((*seeds)[i], p);
      CheckInside(click, photo, p);
      if (i == 0)
      {
        curve.Seed = click;
      }
      else
      {
        curve.MoreSeeds.push_back(click);
      }
    }
  }
  if (const json* points = r.Find("points"))
  {
    if (!points->is_array())
    {
      Fail(r.Child("points"), "expected an array of [x, y], found " + TypeName(*points));
    }
    if (points->size() < 2 || points->size() > SceneMaximumPointsPerCurve)
    {
      Fail(r.Child("points"),
        "a drawn curve needs 2 to " + std::to_string(SceneMaximumPointsPerCurve) + " points, not " +
          std::to_string(points->size()));
    }
    curve.Points.reserve(points->size());
    for (std::size_t i = 0; i < points->size(); ++i)
    {
      const std::string p = r.Child("points") + "[" + std::to_string(i) + "]";
      curve.Points.push_back(ObjectReader::ReadPoint((*points)[i], p));
      CheckInside(curve.Points.back(), photo, p);
    }
  }
  if (curve.Seed.has_value() == !curve.Points.empty())
  {
    Fail(path, "a curve has either a \"seed\" or \"seeds\" (traced) or \"points\" (drawn)");
  }
  r.Boolean("closed", curve.Closed);
  if (curve.Closed && curve.Seed)
  {
    Fail(r.Child("closed"),
      "only a drawn curve says whether it is closed (a traced one is closed when its edge is)");
  }
  r.Integer("partner", curve.Partner, 0, INT_MAX);
  r.Finish();
  return curve;
}

/// "format" and "version": this reader's, exactly
void ReadFormat(ObjectReader& r)
{
  const json& format = r.Require("format");
  if (format != "monocle-scene")
  {
    Fail("format", "expected \"monocle-scene\", found " + format.dump());
  }
  const json& version = r.Require("version");
  if (!version.is_number_integer() || version.get<long long>() != SceneFormatVersion)
  {
    Fail("version",
      "this Monocle reads scene version " + std::to_string(SceneFormatVersion) + ", not " +
        version.dump());
  }
}

/// Every group's parameters, their keys and ranges from the one table (Parameters.h).
void ReadParameterGroups(ObjectReader& r, Scene& scene)
{
  for (const std::string& group : ParameterGroups())
  {
    const json* j = r.Find(group);
    if (!j)
    {
      continue;
    }
    ObjectReader g(*j, group);
    if (group == "symmetry")
    {
      if (const json* d = g.Find("direction"))
      {
        const auto v = ObjectReader::ReadPoint(*d, "symmetry.direction");
        if (std::hypot(v[0], v[1]) < 1e-12)
        {
          Fail("symmetry.direction", "must not be the zero vector");
        }
        scene.Symmetry.Direction = v;
      }
    }
    for (const ParameterSpec& p : ParameterTable())
    {
      if (group != p.Group || !*p.Key)
      {
        continue;
      }
      if (p.RealField)
      {
        g.Number(p.Key, *p.RealField(scene), p.Minimum, p.Maximum);
      }
      else if (p.IntegerField)
      {
        g.Integer(p.Key, *p.IntegerField(scene), int(p.Minimum), int(p.Maximum));
      }
      else
      {
        g.Boolean(p.Key, *p.BooleanField(scene));
      }
    }
    g.Finish();
  }
}

/// the camera (beyond the paper, Camera.h): orthographic, or perspective with exactly one focal
/// length
void ReadCamera(const json& j, SceneCamera& camera)
{
  ObjectReader g(j, "camera");
  const json& model = g.Require("model");
  if (model != "orthographic" && model != "perspective")
  {
    Fail("camera.model", "expected \"orthographic\" or \"perspective\", found " + model.dump());
  }
  camera.Perspective = model == "perspective";
  g.Number("focalLength", camera.FocalLength, 1e-3, 1e9);
  g.Number("focalLength35mm", camera.FocalLength35mm, 1e-3, 1e6);
  if (const json* p = g.Find("principalPoint"))
  {
    camera.PrincipalPoint = ObjectReader::ReadPoint(*p, "camera.principalPoint");
  }
  g.Finish();
  if (!*camera.Perspective)
  {
    for (const char* key : { "focalLength", "focalLength35mm", "principalPoint" })
    {
      if (j.contains(key))
      {
        Fail(std::string("camera.") + key, "only with \"model\": \"perspective\"");
      }
    }
  }
  else if (camera.FocalLength.has_value() == camera.FocalLength35mm.has_value())
  {
    Fail("camera",
      "a perspective camera needs exactly one of focalLength (pixels) and "
      "focalLength35mm (mm)");
  }
}

void ReadCurves(const json& curves, Scene& scene)
{
  if (!curves.is_array())
  {
    Fail("curves", "expected an array of curves, found " + TypeName(curves));
  }
  if (curves.size() > SceneMaximumCurves)
  {
    Fail("curves",
      std::to_string(curves.size()) + " curves is more than the " +
        std::to_string(SceneMaximumCurves) + " a scene may hold");
  }
  for (std::size_t i = 0; i < curves.size(); ++i)
  {
    scene.Curves.push_back(ReadCurve(curves[i], "curves[" + std::to_string(i) + "]", scene.Photo));
  }
}

/// §4.1's parts: their ids, parents and per-part depth choices
void ReadParts(const json& parts, Scene& scene)
{
  if (!parts.is_array())
  {
    Fail("parts", "expected an array of parts, found " + TypeName(parts));
  }
  scene.Parts.emplace();
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    ObjectReader p(parts[i], "parts[" + std::to_string(i) + "]");
    ScenePart part;
    part.Id = ObjectReader::ReadInteger(p.Require("id"), p.Child("id"), 0, INT_MAX);
    p.Integer("parent", part.Parent, 0, INT_MAX);
    p.Boolean("flipDepth", part.FlipDepth);
    p.Number("depthOffset", part.DepthOffset, -1e9, 1e9);
    p.Finish();
    scene.Parts->push_back(part);
  }
}

/// §4.2.3's surfaces: their curves, whether they are mirrored, and their model
SceneSurface ReadSurface(const json& j, const std::string& path)
{
  ObjectReader p(j, path);
  SceneSurface surface;
  surface.Id = ObjectReader::ReadInteger(p.Require("id"), p.Child("id"), 0, INT_MAX);
  const json& ids = p.Require("curves");
  if (!ids.is_array() || ids.empty())
  {
    Fail(p.Child("curves"), "expected a non-empty array of curve ids, found " + ids.dump());
  }
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    surface.Curves.push_back(ObjectReader::ReadInteger(
      ids[k], p.Child("curves") + "[" + std::to_string(k) + "]", 0, INT_MAX));
  }
  p.Boolean("mirror", surface.Mirror);
  if (const json* model = p.Find("model"))
  {
    if (*model == "parallel")
    {
      surface.Parallel = true;
    }
    else if (*model == "planar" || *model == "quadric")
    {
      surface.Quadric = *model == "quadric";
    }
    else
    {
      Fail(p.Child("model"),
        "expected \"planar\", \"quadric\" or \"parallel\", found " + model->dump());
    }
  }
  p.Finish();
  return surface;
}

void ReadSurfaces(const json& surfaces, Scene& scene)
{
  if (!surfaces.is_array())
  {
    Fail("surfaces", "expected an array of surfaces, found " + TypeName(surfaces));
  }
  scene.Surfaces.emplace();
  for (std::size_t i = 0; i < surfaces.size(); ++i)
  {
    scene.Surfaces->push_back(ReadSurface(surfaces[i], "surfaces[" + std::to_string(i) + "]"));
  }
}
} // namespace

const char* SceneLabelName(CurveLabel label)
{
  const int i = static_cast<int>(label);
  return i >= 0 && i < CurveLabelCount ? LabelNames[i] : "invalid";
}

CurveLabel SceneLabelFromName(const std::string& name)
{
  for (int i = 0; i < CurveLabelCount; ++i)
  {
    if (name == LabelNames[i])
    {
      return static_cast<CurveLabel>(i);
    }
  }
  std::string known;
  for (const char* n : LabelNames)
  {
    known += std::string(known.empty() ? "" : ", ") + "\"" + n + "\"";
  }
  throw SceneError("unknown label \"" + name + "\" (known: " + known + ")");
}

Scene ParseScene(const std::string& text)
{
  json root;
  try
  {
    root = json::parse(text);
  }
  catch (const json::exception& e)
  {
    // "[json.exception.parse_error.101] parse error at line 3, column 5: …", or an out_of_range
    // for a number too large for a double (found by FuzzScene)
    const std::string what = e.what();
    const auto at = what.find("] ");
    Fail("(file)", "not JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
  }
  // the keys in the order the file format lists them (docs/scene-format.md); the first fault
  // met is the one reported
  ObjectReader r(root, "");
  ReadFormat(r);
  Scene scene;
  scene.Photo = ReadPhoto(r.Require("photo"));
  ReadParameterGroups(r, scene);
  if (const json* j = r.Find("camera"))
  {
    ReadCamera(*j, scene.Camera);
  }
  ReadCurves(r.Require("curves"), scene);
  if (const json* parts = r.Find("parts"))
  {
    ReadParts(*parts, scene);
  }
  if (const json* surfaces = r.Find("surfaces"))
  {
    ReadSurfaces(*surfaces, scene);
  }
  r.Finish();
  CheckRelations(scene);
  return scene;
}

std::string ResolveScenePhotoPath(const Scene& scene, const std::string& sceneFileName)
{
  if (!scene.Photo.Path.empty() && scene.Photo.Path[0] == '/')
  {
    return scene.Photo.Path;
  }
  const auto slash = sceneFileName.find_last_of('/');
  return slash == std::string::npos ? scene.Photo.Path
                                    : sceneFileName.substr(0, slash + 1) + scene.Photo.Path;
}

void VerifyScenePhoto(const Scene& scene, const std::string& sceneFileName)
{
  const std::string path = ResolveScenePhotoPath(scene, sceneFileName);
  std::string bytes;
  try
  {
    bytes = ReadFile(path);
  }
  catch (const FileError& e)
  {
    Fail("photo.path", e.what());
  }
  if (scene.Photo.Sha256 && Sha256Hex(bytes) != *scene.Photo.Sha256)
  {
    Fail("photo.sha256",
      "'" + path + "' is not the photo this scene was made on (its content changed)");
  }
}

Scene ReadSceneFile(const std::string& fileName)
{
  try
  {
    Scene scene = ParseScene(ReadFile(fileName, SceneMaximumFileBytes));
    VerifyScenePhoto(scene, fileName);
    return scene;
  }
  catch (const std::runtime_error& e)
  {
    throw SceneError(fileName + ": " + e.what());
  }
}

} // namespace monocle
