// SPDX-License-Identifier: BSD-3-Clause
// The scene file's canonical text (docs/scene-format.md): every field in a fixed order, the
// parameter groups in Parameters.h's order, so that equal scenes have equal texts.
#include "SceneInternal.h"

#include "FileIO.h"
#include "Parameters.h"

#include <nlohmann/json.hpp>

namespace monocle
{
namespace
{
using ordered = nlohmann::ordered_json;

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
/// The parameter groups in the table's order (Parameters.h); the table's accessors take a
/// mutable scene, and only read here.
void WriteParameterGroups(const Scene& scene, ordered& root)
{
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
}

void WriteCamera(const SceneCamera& camera, ordered& root)
{
  if (camera.Perspective)
  {
    ordered g = ordered::object();
    g["model"] = *camera.Perspective ? "perspective" : "orthographic";
    Put(g, "focalLength", camera.FocalLength);
    Put(g, "focalLength35mm", camera.FocalLength35mm);
    if (camera.PrincipalPoint)
    {
      g["principalPoint"] = Point(*camera.PrincipalPoint);
    }
    root["camera"] = g;
  }
}

/// a traced curve's clicks ("seed" or "seeds") or a drawn curve's "points"
ordered CurveObject(const SceneCurve& c)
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
  return o;
}

/// §4.1's part graph and §4.2.3's surfaces, each only when the scene has the list
void WritePartsAndSurfaces(const Scene& scene, ordered& root)
{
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
}
} // namespace

bool operator==(const Scene& a, const Scene& b)
{
  // the canonical text holds every field, so equal texts are equal scenes
  return WriteScene(a) == WriteScene(b);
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
  WriteParameterGroups(scene, root);
  WriteCamera(scene.Camera, root);
  ordered curves = ordered::array();
  for (const SceneCurve& c : scene.Curves)
  {
    curves.push_back(CurveObject(c));
  }
  root["curves"] = curves;
  WritePartsAndSurfaces(scene, root);
  return root.dump(2) + "\n";
}

void WriteSceneFile(const Scene& scene, const std::string& fileName)
{
  WriteFileAtomically(fileName, WriteScene(scene));
}
} // namespace monocle
