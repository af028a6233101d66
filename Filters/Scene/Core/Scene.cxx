// SPDX-License-Identifier: BSD-3-Clause
#include "Scene.h"

#include "Parameters.h"

#include "FileIO.h"

#include <nlohmann/json.hpp>

#include <climits>
#include <cmath>
#include <map>
#include <set>

namespace monocle
{
namespace
{
using json = nlohmann::json;
using ordered = nlohmann::ordered_json;

const char* const LabelNames[CurveLabelCount] = { "unlabelled", "limb", "cross-section",
  "symmetric", "surface" };

[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw SceneError(path + ": " + what);
}

std::string TypeName(const json& j)
{
  return j.type_name();
}

/// One JSON object being read: refuses keys it was not asked for, names the path in errors.
class ObjectReader
{
public:
  ObjectReader(const json& object, std::string path)
    : Object(object)
    , Path(std::move(path))
  {
    if (!this->Object.is_object())
    {
      Fail(this->Path, "expected an object, found " + TypeName(this->Object));
    }
  }

  std::string Child(const std::string& key) const
  {
    return this->Path.empty() ? key : this->Path + "." + key;
  }

  const json* Find(const std::string& key)
  {
    this->Known.insert(key);
    auto it = this->Object.find(key);
    return it == this->Object.end() ? nullptr : &*it;
  }

  const json& Require(const std::string& key)
  {
    const json* j = this->Find(key);
    if (!j)
    {
      Fail(this->Child(key), "missing");
    }
    return *j;
  }

  void Number(const std::string& key, std::optional<double>& value, double lo, double hi)
  {
    if (const json* j = this->Find(key))
    {
      value = ReadNumber(*j, this->Child(key), lo, hi);
    }
  }

  void Integer(const std::string& key, std::optional<int>& value, int lo, int hi)
  {
    if (const json* j = this->Find(key))
    {
      value = ReadInteger(*j, this->Child(key), lo, hi);
    }
  }

  void Boolean(const std::string& key, std::optional<bool>& value)
  {
    if (const json* j = this->Find(key))
    {
      if (!j->is_boolean())
      {
        Fail(this->Child(key), "expected true or false, found " + TypeName(*j));
      }
      value = j->get<bool>();
    }
  }

  /// every key of the object must have been asked for
  void Finish() const
  {
    for (auto it = this->Object.begin(); it != this->Object.end(); ++it)
    {
      if (!this->Known.count(it.key()))
      {
        Fail(this->Child(it.key()), "unknown key");
      }
    }
  }

  static double ReadNumber(const json& j, const std::string& path, double lo, double hi)
  {
    if (!j.is_number())
    {
      Fail(path, "expected a number, found " + TypeName(j));
    }
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
    {
      Fail(path, "must be a number in [" + Format(lo) + ", " + Format(hi) + "], not " + j.dump());
    }
    return v;
  }

  static int ReadInteger(const json& j, const std::string& path, int lo, int hi)
  {
    if (!j.is_number_integer())
    {
      Fail(path, "expected an integer, found " + (j.is_number() ? j.dump() : TypeName(j)));
    }
    const auto v = j.get<long long>();
    if (v < lo || v > hi)
    {
      Fail(path,
        "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " +
          j.dump());
    }
    return static_cast<int>(v);
  }

  static std::array<double, 2> ReadPoint(const json& j, const std::string& path)
  {
    if (!j.is_array() || j.size() != 2)
    {
      Fail(path, "expected [x, y], found " + (j.is_array() ? j.dump() : TypeName(j)));
    }
    return { ReadNumber(j[0], path + "[0]", -1e9, 1e9), ReadNumber(j[1], path + "[1]", -1e9, 1e9) };
  }

  static std::string Format(double v) { return json(v).dump(); }

private:
  const json& Object;
  std::string Path;
  std::set<std::string> Known;
};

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

void CheckRelations(const Scene& scene)
{
  std::map<int, std::size_t> curveIndex;
  for (std::size_t i = 0; i < scene.Curves.size(); ++i)
  {
    if (!curveIndex.emplace(scene.Curves[i].Id, i).second)
    {
      Fail("curves[" + std::to_string(i) + "].id",
        "curve " + std::to_string(scene.Curves[i].Id) + " is defined twice");
    }
  }
  std::map<int, std::size_t> partIndex;
  if (scene.Parts)
  {
    for (std::size_t i = 0; i < scene.Parts->size(); ++i)
    {
      if (!partIndex.emplace((*scene.Parts)[i].Id, i).second)
      {
        Fail("parts[" + std::to_string(i) + "].id",
          "part " + std::to_string((*scene.Parts)[i].Id) + " is defined twice");
      }
    }
  }
  for (std::size_t i = 0; i < scene.Curves.size(); ++i)
  {
    const SceneCurve& c = scene.Curves[i];
    const std::string path = "curves[" + std::to_string(i) + "]";
    if (scene.Parts && !partIndex.count(c.Part))
    {
      Fail(path + ".part", "part " + std::to_string(c.Part) + " is not in \"parts\"");
    }
    if (c.Partner)
    {
      const std::string p = path + ".partner";
      if (c.Label != SymmetricPair)
      {
        Fail(p, "only a curve labelled \"symmetric\" has a partner");
      }
      auto it = curveIndex.find(*c.Partner);
      if (it == curveIndex.end())
      {
        Fail(p, "curve " + std::to_string(*c.Partner) + " does not exist");
      }
      // its own partner: a curve on the symmetry plane (§4.2, SymmetricSurfaces.h)
      const SceneCurve& other = scene.Curves[it->second];
      if (other.Label != SymmetricPair || other.Partner != c.Id)
      {
        Fail(p,
          "curve " + std::to_string(other.Id) + " does not name curve " + std::to_string(c.Id) +
            " as its partner");
      }
    }
  }
  if (scene.Surfaces)
  {
    std::set<int> surfaceIds;
    for (std::size_t i = 0; i < scene.Surfaces->size(); ++i)
    {
      const SceneSurface& f = (*scene.Surfaces)[i];
      const std::string path = "surfaces[" + std::to_string(i) + "]";
      if (!surfaceIds.insert(f.Id).second)
      {
        Fail(path + ".id", "surface " + std::to_string(f.Id) + " is defined twice");
      }
      std::set<int> seen;
      for (std::size_t k = 0; k < f.Curves.size(); ++k)
      {
        const std::string p = path + ".curves[" + std::to_string(k) + "]";
        if (!curveIndex.count(f.Curves[k]))
        {
          Fail(p, "curve " + std::to_string(f.Curves[k]) + " does not exist");
        }
        if (!seen.insert(f.Curves[k]).second)
        {
          Fail(p, "curve " + std::to_string(f.Curves[k]) + " is listed twice");
        }
      }
    }
  }
  if (!scene.Parts)
  {
    return;
  }
  const auto& parts = *scene.Parts;
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    if (!parts[i].Parent)
    {
      continue;
    }
    const std::string p = "parts[" + std::to_string(i) + "].parent";
    if (*parts[i].Parent == parts[i].Id)
    {
      Fail(p, "a part cannot be attached to itself");
    }
    if (!partIndex.count(*parts[i].Parent))
    {
      Fail(p, "part " + std::to_string(*parts[i].Parent) + " does not exist");
    }
    // follow the parents: a chain longer than the number of parts is a cycle
    int id = parts[i].Id;
    for (std::size_t steps = 0; steps <= parts.size(); ++steps)
    {
      const auto& parent = parts[partIndex[id]].Parent;
      if (!parent)
      {
        break;
      }
      id = *parent;
      if (id == parts[i].Id)
      {
        Fail(p, "the part graph has a cycle through part " + std::to_string(parts[i].Id));
      }
    }
  }
}

template <typename T>
void Put(ordered& o, const char* key, const std::optional<T>& value)
{
  if (value)
  {
    o[key] = *value;
  }
}

ordered Point(const std::array<double, 2>& p)
{
  return ordered::array({ p[0], p[1] });
}

void PutGroup(ordered& root, const char* key, const ordered& group)
{
  if (!group.empty())
  {
    root[key] = group;
  }
}
} // namespace

bool operator==(const Scene& a, const Scene& b)
{
  // the canonical text holds every field, so equal texts are equal scenes
  return WriteScene(a) == WriteScene(b);
}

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
  ObjectReader r(root, "");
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
  Scene scene;
  scene.Photo = ReadPhoto(r.Require("photo"));
  // Every group's parameters, their keys and ranges from the one table (Parameters.h).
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
  if (const json* j = r.Find("camera"))
  {
    ObjectReader g(*j, "camera");
    const json& model = g.Require("model");
    if (model != "orthographic" && model != "perspective")
    {
      Fail("camera.model", "expected \"orthographic\" or \"perspective\", found " + model.dump());
    }
    scene.Camera.Perspective = model == "perspective";
    g.Number("focalLength", scene.Camera.FocalLength, 1e-3, 1e9);
    g.Number("focalLength35mm", scene.Camera.FocalLength35mm, 1e-3, 1e6);
    if (const json* p = g.Find("principalPoint"))
    {
      scene.Camera.PrincipalPoint = ObjectReader::ReadPoint(*p, "camera.principalPoint");
    }
    g.Finish();
    if (!*scene.Camera.Perspective)
    {
      for (const char* key : { "focalLength", "focalLength35mm", "principalPoint" })
      {
        if (j->contains(key))
        {
          Fail(std::string("camera.") + key, "only with \"model\": \"perspective\"");
        }
      }
    }
    else if (scene.Camera.FocalLength.has_value() == scene.Camera.FocalLength35mm.has_value())
    {
      Fail("camera",
        "a perspective camera needs exactly one of focalLength (pixels) and "
        "focalLength35mm (mm)");
    }
  }
  const json& curves = r.Require("curves");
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
  if (const json* parts = r.Find("parts"))
  {
    if (!parts->is_array())
    {
      Fail("parts", "expected an array of parts, found " + TypeName(*parts));
    }
    scene.Parts.emplace();
    for (std::size_t i = 0; i < parts->size(); ++i)
    {
      ObjectReader p((*parts)[i], "parts[" + std::to_string(i) + "]");
      ScenePart part;
      part.Id = ObjectReader::ReadInteger(p.Require("id"), p.Child("id"), 0, INT_MAX);
      p.Integer("parent", part.Parent, 0, INT_MAX);
      p.Boolean("flipDepth", part.FlipDepth);
      p.Number("depthOffset", part.DepthOffset, -1e9, 1e9);
      p.Finish();
      scene.Parts->push_back(part);
    }
  }
  if (const json* surfaces = r.Find("surfaces"))
  {
    if (!surfaces->is_array())
    {
      Fail("surfaces", "expected an array of surfaces, found " + TypeName(*surfaces));
    }
    scene.Surfaces.emplace();
    for (std::size_t i = 0; i < surfaces->size(); ++i)
    {
      ObjectReader p((*surfaces)[i], "surfaces[" + std::to_string(i) + "]");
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
      scene.Surfaces->push_back(surface);
    }
  }
  r.Finish();
  CheckRelations(scene);
  return scene;
}

std::string WriteScene(const Scene& scene)
{
  ordered root;
  root["format"] = "monocle-scene";
  root["version"] = SceneFormatVersion;
  ordered photo;
  photo["path"] = scene.Photo.Path;
  Put(photo, "width", scene.Photo.Width);
  Put(photo, "height", scene.Photo.Height);
  Put(photo, "sha256", scene.Photo.Sha256);
  root["photo"] = photo;

  // The parameter groups in the table's order (Parameters.h); the table's accessors take a
  // mutable scene, and only read here.
  Scene& fields = const_cast<Scene&>(scene);
  for (const std::string& group : ParameterGroups())
  {
    ordered g = ordered::object();
    if (group == "symmetry" && scene.Symmetry.Direction)
    {
      g["direction"] = Point(*scene.Symmetry.Direction);
    }
    for (const ParameterSpec& p : ParameterTable())
    {
      if (group != p.Group || !*p.Key)
      {
        continue;
      }
      if (p.RealField)
      {
        Put(g, p.Key, *p.RealField(fields));
      }
      else if (p.IntegerField)
      {
        Put(g, p.Key, *p.IntegerField(fields));
      }
      else
      {
        Put(g, p.Key, *p.BooleanField(fields));
      }
    }
    PutGroup(root, group.c_str(), g);
  }
  if (scene.Camera.Perspective)
  {
    ordered g = ordered::object();
    g["model"] = *scene.Camera.Perspective ? "perspective" : "orthographic";
    Put(g, "focalLength", scene.Camera.FocalLength);
    Put(g, "focalLength35mm", scene.Camera.FocalLength35mm);
    if (scene.Camera.PrincipalPoint)
    {
      g["principalPoint"] = Point(*scene.Camera.PrincipalPoint);
    }
    root["camera"] = g;
  }

  ordered curves = ordered::array();
  for (const SceneCurve& c : scene.Curves)
  {
    ordered o;
    o["id"] = c.Id;
    o["label"] = SceneLabelName(c.Label);
    o["part"] = c.Part;
    if ((c.SeedList && c.Seed) || !c.MoreSeeds.empty())
    {
      // further clicks without a first are not a curve: a null that ParseScene refuses
      ordered seeds = ordered::array({ c.Seed ? Point(*c.Seed) : ordered() });
      for (const auto& p : c.MoreSeeds)
      {
        seeds.push_back(Point(p));
      }
      o["seeds"] = seeds;
    }
    else if (c.Seed)
    {
      o["seed"] = Point(*c.Seed);
    }
    if (!c.Points.empty())
    {
      ordered points = ordered::array();
      for (const auto& p : c.Points)
      {
        points.push_back(Point(p));
      }
      o["points"] = points;
    }
    Put(o, "closed", c.Closed);
    Put(o, "partner", c.Partner);
    curves.push_back(o);
  }
  root["curves"] = curves;
  if (scene.Parts)
  {
    ordered parts = ordered::array();
    for (const ScenePart& p : *scene.Parts)
    {
      ordered o;
      o["id"] = p.Id;
      Put(o, "parent", p.Parent);
      Put(o, "flipDepth", p.FlipDepth);
      Put(o, "depthOffset", p.DepthOffset);
      parts.push_back(o);
    }
    root["parts"] = parts;
  }
  if (scene.Surfaces)
  {
    ordered surfaces = ordered::array();
    for (const SceneSurface& f : *scene.Surfaces)
    {
      ordered o;
      o["id"] = f.Id;
      o["curves"] = f.Curves;
      Put(o, "mirror", f.Mirror);
      if (f.Parallel.value_or(false))
      {
        o["model"] = "parallel";
      }
      else if (f.Quadric)
      {
        o["model"] = *f.Quadric ? "quadric" : "planar";
      }
      surfaces.push_back(o);
    }
    root["surfaces"] = surfaces;
  }
  return root.dump(2) + "\n";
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

void WriteSceneFile(const Scene& scene, const std::string& fileName)
{
  WriteFileAtomically(fileName, WriteScene(scene));
}
} // namespace monocle
