// SPDX-License-Identifier: BSD-3-Clause
#include "SceneEditor.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

namespace monocle
{
SceneEditor::SceneEditor(Scene scene)
{
  this->Reset(std::move(scene));
}

void SceneEditor::Reset(Scene scene)
{
  ParseScene(WriteScene(scene)); // throws on an invalid scene
  this->Current = std::move(scene);
  this->UndoStack.clear();
  this->RedoStack.clear();
  this->CurrentPart = this->Current.Curves.empty() ? 0 : this->Current.Curves.back().Part;
}

void SceneEditor::Commit(Scene next)
{
  ParseScene(WriteScene(next)); // every rule of Scene.h, before anything changes
  this->UndoStack.push_back(std::move(this->Current));
  if (this->UndoStack.size() > HistoryLimit)
  {
    this->UndoStack.erase(this->UndoStack.begin());
  }
  this->RedoStack.clear();
  this->Current = std::move(next);
}

bool SceneEditor::Undo()
{
  if (this->UndoStack.empty())
  {
    return false;
  }
  this->RedoStack.push_back(std::move(this->Current));
  this->Current = std::move(this->UndoStack.back());
  this->UndoStack.pop_back();
  return true;
}

bool SceneEditor::Redo()
{
  if (this->RedoStack.empty())
  {
    return false;
  }
  this->UndoStack.push_back(std::move(this->Current));
  this->Current = std::move(this->RedoStack.back());
  this->RedoStack.pop_back();
  return true;
}

const SceneCurve* SceneEditor::FindCurve(int id) const
{
  for (const auto& c : this->Current.Curves)
  {
    if (c.Id == id)
    {
      return &c;
    }
  }
  return nullptr;
}

SceneCurve& SceneEditor::Curve(Scene& scene, int id)
{
  for (auto& c : scene.Curves)
  {
    if (c.Id == id)
    {
      return c;
    }
  }
  throw SceneError("curve " + std::to_string(id) + " does not exist");
}

void SceneEditor::Unpair(Scene& scene, int id)
{
  SceneCurve& c = Curve(scene, id);
  if (c.Partner)
  {
    for (auto& other : scene.Curves)
    {
      if (other.Id == *c.Partner)
      {
        other.Partner.reset();
      }
    }
    c.Partner.reset();
  }
}

std::vector<ScenePart>& SceneEditor::Parts(Scene& scene)
{
  if (!scene.Parts)
  {
    std::set<int> used;
    for (const auto& c : scene.Curves)
    {
      used.insert(c.Part);
    }
    scene.Parts.emplace();
    for (int id : used)
    {
      ScenePart part;
      part.Id = id;
      scene.Parts->push_back(part);
    }
  }
  return *scene.Parts;
}

int SceneEditor::AddCurve(SceneCurve c)
{
  Scene next = this->Current;
  c.Id = 0;
  for (const auto& other : next.Curves)
  {
    c.Id = std::max(c.Id, other.Id + 1);
  }
  c.Part = this->CurrentPart;
  next.Curves.push_back(c);
  if (next.Parts &&
    std::none_of(
      next.Parts->begin(), next.Parts->end(), [&](const ScenePart& p) { return p.Id == c.Part; }))
  {
    ScenePart part; // a listed scene lists the current part too
    part.Id = c.Part;
    next.Parts->push_back(part);
  }
  this->Commit(std::move(next));
  return c.Id;
}

int SceneEditor::AddTracedCurve(const std::array<double, 2>& seed)
{
  SceneCurve c;
  c.Seed = seed;
  return this->AddCurve(std::move(c));
}

int SceneEditor::AddClick(int id, const std::array<double, 2>& click)
{
  Scene next = this->Current;
  SceneCurve& c = Curve(next, id);
  if (!c.Seed)
  {
    throw SceneError("curve " + std::to_string(id) + " is drawn: only a traced curve has clicks");
  }
  c.MoreSeeds.push_back(click);
  const int clicks = int(1 + c.MoreSeeds.size());
  this->Commit(std::move(next));
  return clicks;
}

int SceneEditor::AddDrawnCurve(const std::vector<std::array<double, 2>>& points, bool closed)
{
  SceneCurve c;
  c.Points = points;
  if (closed)
  {
    c.Closed = true;
  }
  return this->AddCurve(std::move(c));
}

void SceneEditor::DeleteCurves(const std::vector<int>& ids)
{
  Scene next = this->Current;
  for (int id : ids)
  {
    Unpair(next, id);
  }
  const auto doomed = [&](int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  next.Curves.erase(std::remove_if(next.Curves.begin(), next.Curves.end(),
                      [&](const SceneCurve& c) { return doomed(c.Id); }),
    next.Curves.end());
  if (next.Surfaces)
  {
    for (auto& s : *next.Surfaces)
    {
      s.Curves.erase(std::remove_if(s.Curves.begin(), s.Curves.end(), doomed), s.Curves.end());
    }
    next.Surfaces->erase(std::remove_if(next.Surfaces->begin(), next.Surfaces->end(),
                           [](const SceneSurface& s) { return s.Curves.empty(); }),
      next.Surfaces->end());
  }
  this->Commit(std::move(next));
}

void SceneEditor::SetLabel(const std::vector<int>& ids, CurveLabel label)
{
  if (int(label) < 0 || int(label) >= CurveLabelCount)
  {
    throw SceneError("label " + std::to_string(int(label)) + " is not a curve label");
  }
  Scene next = this->Current;
  for (int id : ids)
  {
    if (label != SymmetricPair)
    {
      Unpair(next, id);
    }
    Curve(next, id).Label = label;
  }
  this->Commit(std::move(next));
}

void SceneEditor::MakeSymmetricPair(int a, int b)
{
  if (a == b)
  {
    throw SceneError("a symmetric pair needs two different curves");
  }
  Scene next = this->Current;
  Unpair(next, a);
  Unpair(next, b);
  SceneCurve& ca = Curve(next, a);
  ca.Label = SymmetricPair;
  ca.Partner = b;
  SceneCurve& cb = Curve(next, b);
  cb.Label = SymmetricPair;
  cb.Partner = a;
  this->Commit(std::move(next));
}

int SceneEditor::AddSurface(const std::vector<int>& ids, SurfaceModel model)
{
  if (ids.empty())
  {
    throw SceneError("a surface needs at least one curve");
  }
  Scene next = this->Current;
  if (!next.Surfaces)
  {
    next.Surfaces.emplace();
  }
  SceneSurface surface;
  for (const auto& s : *next.Surfaces)
  {
    surface.Id = std::max(surface.Id, s.Id + 1);
  }
  surface.Curves = ids;
  if (model == SurfaceModel::Quadric)
  {
    surface.Quadric = true;
  }
  else if (model == SurfaceModel::Parallel)
  {
    surface.Parallel = true;
  }
  for (int id : ids)
  {
    SceneCurve& c = Curve(next, id);
    if (c.Label != SymmetricPair)
    {
      c.Label = Surface;
    }
  }
  next.Surfaces->push_back(surface);
  this->Commit(std::move(next));
  return surface.Id;
}

int SceneEditor::NewPart()
{
  int id = this->CurrentPart + 1;
  for (const auto& c : this->Current.Curves)
  {
    id = std::max(id, c.Part + 1);
  }
  if (this->Current.Parts)
  {
    for (const auto& p : *this->Current.Parts)
    {
      id = std::max(id, p.Id + 1);
    }
    Scene next = this->Current;
    ScenePart part;
    part.Id = id;
    next.Parts->push_back(part);
    this->Commit(std::move(next));
  }
  this->CurrentPart = id;
  return id;
}

void SceneEditor::AttachPart(int child, std::optional<int> parent)
{
  Scene next = this->Current;
  auto& parts = Parts(next);
  for (int id : { child, parent.value_or(child) })
  {
    if (std::none_of(parts.begin(), parts.end(), [&](const ScenePart& p) { return p.Id == id; }))
    {
      ScenePart part;
      part.Id = id;
      parts.push_back(part);
    }
  }
  for (auto& p : parts)
  {
    if (p.Id == child)
    {
      p.Parent = parent;
    }
  }
  this->Commit(std::move(next));
}

void SceneEditor::FlipPartDepth(const std::vector<int>& ids)
{
  Scene next = this->Current;
  auto& parts = Parts(next);
  for (int part : ids)
  {
    auto it =
      std::find_if(parts.begin(), parts.end(), [&](const ScenePart& p) { return p.Id == part; });
    if (it == parts.end())
    {
      ScenePart p;
      p.Id = part;
      parts.push_back(p);
      it = parts.end() - 1;
    }
    if (it->FlipDepth.value_or(false))
    {
      it->FlipDepth.reset();
    }
    else
    {
      it->FlipDepth = true;
    }
  }
  this->Commit(std::move(next));
}

void SceneEditor::SetSymmetryDirection(std::optional<std::array<double, 2>> direction)
{
  Scene next = this->Current;
  next.Symmetry.Direction = direction;
  this->Commit(std::move(next));
}

void SceneEditor::SetPlaneAngle(std::optional<double> degrees)
{
  Scene next = this->Current;
  next.Symmetry.PlaneAngle = degrees;
  this->Commit(std::move(next));
}
} // namespace monocle
