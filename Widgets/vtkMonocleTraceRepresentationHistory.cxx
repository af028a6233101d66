// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleTraceRepresentationInternals.h"

#include "EdgeTracer.h"
#include "FileIO.h"
#include "MonocleFilterParameters.h"
#include "NurbsCurve.h"
#include "Scene.h"
#include "SceneEditor.h"
#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCoordinate.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleTraceWidget.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkPropCollection.h"
#include "vtkProperty2D.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkViewport.h"
#include "vtkWindow.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

using monocle::widget::Apply;

namespace
{
/// The curves that differ between scenes `a` and `b`, by what changed.
struct CurveChanges
{
  std::vector<int> Added, Removed, Labelled, Paired, Clicked, Drawn, Moved;
};

CurveChanges CompareCurves(const monocle::Scene& a, const monocle::Scene& b)
{
  std::map<int, const monocle::SceneCurve*> ca, cb;
  for (const auto& c : a.Curves)
  {
    ca[c.Id] = &c;
  }
  for (const auto& c : b.Curves)
  {
    cb[c.Id] = &c;
  }
  CurveChanges changes;
  for (const auto& e : cb)
  {
    if (!ca.count(e.first))
    {
      changes.Added.push_back(e.first);
    }
  }
  for (const auto& e : ca)
  {
    const auto other = cb.find(e.first);
    if (other == cb.end())
    {
      changes.Removed.push_back(e.first);
      continue;
    }
    const monocle::SceneCurve &x = *e.second, &y = *other->second;
    if (x.Partner != y.Partner)
    {
      changes.Paired.push_back(e.first);
    }
    else if (x.Label != y.Label)
    {
      changes.Labelled.push_back(e.first);
    }
    if (x.Seeds() != y.Seeds())
    {
      changes.Clicked.push_back(e.first);
    }
    if (x.Points != y.Points || x.Closed != y.Closed)
    {
      changes.Drawn.push_back(e.first);
    }
    if (x.Part != y.Part)
    {
      changes.Moved.push_back(e.first);
    }
  }
  return changes;
}

/// The curve changes in words, in the order a person reads them.
std::vector<std::string> DescribeCurveChanges(const CurveChanges& c)
{
  const auto list = [](const std::vector<int>& ids)
  {
    std::string text = ids.size() == 1 ? "curve " : "curves ";
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      text += (i ? ", " : "") + std::to_string(ids[i]);
    }
    return text;
  };
  const std::pair<const std::vector<int>*, std::string> kinds[] = { { &c.Added, " added" },
    { &c.Removed, " deleted" } };
  std::vector<std::string> what;
  for (const auto& k : kinds)
  {
    if (!k.first->empty())
    {
      what.push_back(list(*k.first) + k.second);
    }
  }
  const std::pair<const std::vector<int>*, std::string> ofs[] = {
    { &c.Paired, "the symmetric pair of " }, { &c.Labelled, "the label of " },
    { &c.Clicked, "a click of " }, { &c.Drawn, "the points of " }
  };
  for (const auto& k : ofs)
  {
    if (!k.first->empty())
    {
      what.push_back(k.second + list(*k.first));
    }
  }
  if (!c.Moved.empty() && c.Added.empty())
  {
    what.push_back("the part of " + list(c.Moved));
  }
  return what;
}

/// The surfaces, parts and symmetry that differ between `a` and `b`, appended to `what`.
void DescribeOtherChanges(const monocle::Scene& a, const monocle::Scene& b,
  const CurveChanges& curves, std::vector<std::string>& what)
{
  const auto surfaces = [](const monocle::Scene& s)
  {
    std::vector<std::pair<int, std::vector<int>>> out;
    for (const auto& f : s.Surfaces.value_or(std::vector<monocle::SceneSurface>{}))
    {
      out.emplace_back(f.Id, f.Curves);
    }
    return out;
  };
  const auto parts = [](const monocle::Scene& s)
  {
    std::vector<std::string> out;
    for (const auto& p : s.Parts.value_or(std::vector<monocle::ScenePart>{}))
    {
      out.push_back(std::to_string(p.Id) + "/" + std::to_string(p.Parent.value_or(-1)) + "/" +
        std::to_string(p.FlipDepth.value_or(false)) + "/" +
        std::to_string(p.DepthOffset.value_or(0)));
    }
    return out;
  };
  if (surfaces(a) != surfaces(b) && curves.Added.empty() && curves.Removed.empty())
  {
    what.push_back("a surface");
  }
  if (parts(a) != parts(b) && what.empty())
  {
    what.push_back("a part (new, attached or depth flipped)");
  }
  if (a.Symmetry.PlaneAngle != b.Symmetry.PlaneAngle)
  {
    char angle[64];
    std::snprintf(angle, sizeof(angle), "the plane angle (now %.1f degrees)",
      b.Symmetry.PlaneAngle.value_or(45.0));
    what.push_back(angle);
  }
  if (a.Symmetry.Direction != b.Symmetry.Direction)
  {
    what.push_back("the symmetry direction");
  }
}

/// What turned scene `a` into scene `b`, in a person's words ("curve 3 added", "the label of
/// curve 2"): what an undo or a redo says it did.
std::string DescribeEdit(const monocle::Scene& a, const monocle::Scene& b)
{
  const CurveChanges curves = CompareCurves(a, b);
  std::vector<std::string> what = DescribeCurveChanges(curves);
  DescribeOtherChanges(a, b, curves, what);
  std::string text;
  for (std::size_t i = 0; i < what.size(); ++i)
  {
    text += (i == 0 ? "" : i + 1 == what.size() ? " and " : ", ") + what[i];
  }
  return text.empty() ? "the last edit" : text;
}
} // namespace

int vtkMonocleTraceRepresentation::Undo()
{
  const monocle::Scene before = this->Impl->Editor.GetScene();
  const bool ok = this->Impl->Editor.Undo();
  this->Impl->Rebuild();
  // said as the edit that is taken back: what the redo would do again
  this->SetStatusText(ok
      ? "Undone: " + DescribeEdit(this->Impl->Editor.GetScene(), before) + " (y redoes it)."
      : "Nothing to undo.");
  return ok ? 1 : 0;
}

int vtkMonocleTraceRepresentation::Redo()
{
  const monocle::Scene before = this->Impl->Editor.GetScene();
  const bool ok = this->Impl->Editor.Redo();
  this->Impl->Rebuild();
  this->SetStatusText(ok ? "Redone: " + DescribeEdit(before, this->Impl->Editor.GetScene()) + "."
                         : "Nothing to redo.");
  return ok ? 1 : 0;
}

int vtkMonocleTraceRepresentation::CanUndo()
{
  return this->Impl->Editor.CanUndo() ? 1 : 0;
}

int vtkMonocleTraceRepresentation::CanRedo()
{
  return this->Impl->Editor.CanRedo() ? 1 : 0;
}

int vtkMonocleTraceRepresentation::BeginDrawing()
{
  Internals& impl = *this->Impl;
  impl.Drawing = true;
  impl.Drawn.clear();
  impl.HasPreview = false;
  impl.PreviewJunctions.clear();
  impl.RebuildPreview();
  this->SetStatusText("Drawing a curve: click its points; Return ends it, Shift+Return (or k) "
                      "closes it, BackSpace removes the last point, Esc cancels.");
  return 1;
}

int vtkMonocleTraceRepresentation::AddDrawnPoint(double x, double y)
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing || !std::isfinite(x) || !std::isfinite(y))
  {
    return 0;
  }
  impl.Drawn.push_back({ x, y });
  impl.Pointer = { x, y };
  impl.RebuildPreview();
  this->SetStatusText(std::to_string(impl.Drawn.size()) +
    " point(s) drawn; Return ends the curve, Shift+Return closes it.");
  return 1;
}

int vtkMonocleTraceRepresentation::RemoveLastDrawnPoint()
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing || impl.Drawn.empty())
  {
    return 0;
  }
  impl.Drawn.pop_back();
  impl.RebuildPreview();
  this->Modified();
  return 1;
}

int vtkMonocleTraceRepresentation::EndDrawing(bool closed)
{
  Internals& impl = *this->Impl;
  if (!impl.Drawing)
  {
    return 0;
  }
  std::vector<Point2> points;
  for (const auto& p : impl.Drawn)
  {
    points.push_back(impl.WorldToScene(p[0], p[1]));
  }
  int id = -1;
  const int ok = Apply(this, "", [&] { id = impl.Editor.AddDrawnCurve(points, closed); });
  if (ok) // a refused curve (fewer than two points, outside the photo) stays being drawn
  {
    impl.Drawing = false;
    impl.Drawn.clear();
    impl.Selected = { id };
    this->SetStatusText("Added drawn curve " + std::to_string(id) + (closed ? " (closed)" : "") +
      "; label it: l, c, p, s, v.");
  }
  impl.Rebuild();
  return ok;
}

void vtkMonocleTraceRepresentation::CancelDrawing()
{
  this->Impl->Drawing = false;
  this->Impl->Drawn.clear();
  this->Impl->RebuildPreview();
  this->SetStatusText("Drawing cancelled.");
}

int vtkMonocleTraceRepresentation::GetDrawing()
{
  return this->Impl->Drawing ? 1 : 0;
}

int vtkMonocleTraceRepresentation::GetNumberOfDrawnPoints()
{
  return int(this->Impl->Drawn.size());
}
