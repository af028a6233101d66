// SPDX-License-Identifier: BSD-3-Clause
// The scene file's cross-references (docs/scene-format.md), checked once the whole file is read:
// each reference names the curve, part or surface it needs, and the error names the path of the
// value at fault.
#include "SceneInternal.h"

#include <map>
#include <set>

namespace monocle
{
namespace detail
{
namespace
{
using Index = std::map<int, std::size_t>;

/// the curves' ids are unique: id → index
Index CurveIndex(const Scene& scene)
{
  Index curveIndex;
  for (std::size_t i = 0; i < scene.Curves.size(); ++i)
  {
    if (!curveIndex.emplace(scene.Curves[i].Id, i).second)
    {
      Fail("curves[" + std::to_string(i) + "].id",
        "curve " + std::to_string(scene.Curves[i].Id) + " is defined twice");
    }
  }
  return curveIndex;
}

/// the parts' ids are unique: id → index (empty without "parts")
Index PartIndex(const Scene& scene)
{
  Index partIndex;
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
  return partIndex;
}

/// each curve's part is listed (when "parts" is), and a partner (§4.2) is a symmetric curve
/// naming it back
void CheckCurveReferences(const Scene& scene, const Index& curveIndex, const Index& partIndex)
{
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
}

/// the surfaces (§4.2.3): unique ids, each naming existing curves, each once
void CheckSurfaces(const Scene& scene, const Index& curveIndex)
{
  if (!scene.Surfaces)
  {
    return;
  }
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

/// the part graph (§4.1): each parent exists and is not the part itself, and no chain of
/// parents comes back to where it started
void CheckPartGraph(const Scene& scene, Index& partIndex)
{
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
} // namespace

void CheckRelations(const Scene& scene)
{
  const Index curveIndex = CurveIndex(scene);
  Index partIndex = PartIndex(scene);
  CheckCurveReferences(scene, curveIndex, partIndex);
  CheckSurfaces(scene, curveIndex);
  CheckPartGraph(scene, partIndex);
}
} // namespace detail
} // namespace monocle
