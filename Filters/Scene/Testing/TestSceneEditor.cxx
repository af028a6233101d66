// SPDX-License-Identifier: BSD-3-Clause
// The widget's edits on a scene (Filters/Scene/Core/SceneEditor.h): every edit keeps the scene
// valid, a refused edit changes nothing, undo/redo restore scenes exactly, and relations (pairs,
// surfaces, parts) stay consistent when curves are relabelled or deleted.
#include "SceneEditor.h"

#include <gtest/gtest.h>

using namespace monocle;

namespace
{
Scene Photo()
{
  Scene s;
  s.Photo.Path = "photo.png";
  s.Photo.Width = 100;
  s.Photo.Height = 80;
  return s;
}
} // namespace

TEST(SceneEditor, AGeneralizedCylinderWithUndoAndRedo)
{
  SceneEditor e(Photo());
  const int a = e.AddTracedCurve({ 10, 20 });
  const int b = e.AddTracedCurve({ 60, 20 });
  const int c = e.AddDrawnCurve({ { 10, 5 }, { 35, 10 }, { 60, 5 } }, true);
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(c, 2);
  e.SetLabel({ a, b }, LimbEdge);
  e.SetLabel({ c }, CrossSection);
  const Scene labelled = e.GetScene();
  ASSERT_EQ(labelled.Curves.size(), 3u);
  EXPECT_EQ(labelled.Curves[0].Label, LimbEdge);
  EXPECT_EQ(labelled.Curves[2].Label, CrossSection);
  EXPECT_TRUE(labelled.Curves[2].Closed.value_or(false));
  // the scene is what a file would hold
  EXPECT_EQ(ParseScene(WriteScene(labelled)), labelled);

  EXPECT_TRUE(e.Undo()); // the cross-section's label
  EXPECT_EQ(e.GetScene().Curves[2].Label, Unlabelled);
  EXPECT_TRUE(e.Undo()); // the limbs' labels
  EXPECT_TRUE(e.Undo()); // the drawn curve
  EXPECT_EQ(e.GetScene().Curves.size(), 2u);
  EXPECT_TRUE(e.Redo());
  EXPECT_TRUE(e.Redo());
  EXPECT_TRUE(e.Redo());
  EXPECT_FALSE(e.Redo());
  EXPECT_EQ(e.GetScene(), labelled);
  // a new edit after an undo drops the redo history
  e.Undo();
  e.DeleteCurves({ a });
  EXPECT_FALSE(e.CanRedo());
  EXPECT_EQ(e.GetScene().Curves.size(), 2u);
  while (e.Undo())
  {
  }
  EXPECT_EQ(e.GetScene(), Photo());
}

TEST(SceneEditor, RefusedEditsChangeNothing)
{
  SceneEditor e(Photo());
  const int a = e.AddTracedCurve({ 10, 20 });
  e.Undo();
  e.Redo();
  const Scene before = e.GetScene();
  // outside the photo (Scene.h: a seed inside the photo when its size is given)
  EXPECT_THROW(e.AddTracedCurve({ 500, 20 }), SceneError);
  EXPECT_THROW(e.AddDrawnCurve({ { 1, 1 } }, false), SceneError); // one point
  EXPECT_THROW(e.MakeSymmetricPair(a, a), SceneError);
  EXPECT_THROW(e.SetLabel({ 42 }, LimbEdge), SceneError);
  EXPECT_THROW(e.SetLabel({ a }, CurveLabel(9)), SceneError);
  EXPECT_THROW(e.AddSurface({}, false), SceneError);
  EXPECT_THROW(e.AttachPart(0, 0), SceneError); // a part cannot be its own parent
  EXPECT_EQ(e.GetScene(), before);
  EXPECT_TRUE(e.CanRedo() == false && e.CanUndo());
  try
  {
    e.AddTracedCurve({ 500, 20 });
  }
  catch (const SceneError& error)
  {
    EXPECT_NE(std::string(error.what()).find("curves[1].seed"), std::string::npos) << error.what();
  }
}

TEST(SceneEditor, PairsSurfacesAndPartsStayConsistent)
{
  SceneEditor e(Photo());
  const int a = e.AddTracedCurve({ 10, 20 });
  const int b = e.AddTracedCurve({ 60, 20 });
  const int c = e.AddTracedCurve({ 30, 40 });
  e.MakeSymmetricPair(a, b);
  EXPECT_EQ(e.FindCurve(a)->Partner, b);
  EXPECT_EQ(e.FindCurve(b)->Partner, a);
  // pairing a with c dissolves a–b
  e.MakeSymmetricPair(a, c);
  EXPECT_FALSE(e.FindCurve(b)->Partner.has_value());
  EXPECT_EQ(e.FindCurve(b)->Label, SymmetricPair);
  EXPECT_EQ(e.FindCurve(c)->Partner, a);
  // relabelling c dissolves a–c
  e.SetLabel({ c }, LimbEdge);
  EXPECT_FALSE(e.FindCurve(a)->Partner.has_value());
  e.MakeSymmetricPair(a, b);
  const int s = e.AddSurface({ a, b, c }, true);
  EXPECT_EQ(e.FindCurve(c)->Label, Surface);
  EXPECT_EQ(e.FindCurve(a)->Label, SymmetricPair); // a pair stays a pair on a surface
  ASSERT_TRUE(e.GetScene().Surfaces.has_value());
  EXPECT_TRUE(e.GetScene().Surfaces->at(0).Quadric.value_or(false));
  EXPECT_EQ(s, 0);
  EXPECT_EQ(e.AddSurface({ b }, monocle::SceneEditor::SurfaceModel::Parallel), 1);
  EXPECT_TRUE(e.GetScene().Surfaces->at(1).Parallel.value_or(false));
  EXPECT_FALSE(e.GetScene().Surfaces->at(1).Quadric.has_value());
  e.Undo();
  EXPECT_EQ(e.GetScene().Surfaces->size(), 1u);
  // deleting a dissolves the pair and takes it off the surface
  e.DeleteCurves({ a });
  EXPECT_FALSE(e.FindCurve(b)->Partner.has_value());
  EXPECT_EQ(e.GetScene().Surfaces->at(0).Curves, (std::vector<int>{ b, c }));
  e.DeleteCurves({ b, c }); // the surface left empty goes too
  EXPECT_TRUE(e.GetScene().Surfaces->empty());

  // parts: a new part gets the next id, curves go to it, attach and flip list the parts
  SceneEditor p(Photo());
  p.AddTracedCurve({ 10, 10 });
  EXPECT_EQ(p.NewPart(), 1);
  const int handle = p.AddTracedCurve({ 50, 50 });
  EXPECT_EQ(p.FindCurve(handle)->Part, 1);
  p.AttachPart(1, 0);
  p.FlipPartDepth({ 1 });
  ASSERT_TRUE(p.GetScene().Parts.has_value());
  ASSERT_EQ(p.GetScene().Parts->size(), 2u);
  EXPECT_EQ(p.GetScene().Parts->at(1).Parent, 0);
  EXPECT_TRUE(p.GetScene().Parts->at(1).FlipDepth.value_or(false));
  p.FlipPartDepth({ 1 });
  EXPECT_FALSE(p.GetScene().Parts->at(1).FlipDepth.has_value());
  EXPECT_EQ(p.NewPart(), 2); // listed now: the new part is listed too
  EXPECT_EQ(p.GetScene().Parts->size(), 3u);
  p.AttachPart(2, 1);
  EXPECT_THROW(p.AttachPart(0, 2), SceneError); // closes a cycle 0 → 2 → 1 → 0
  EXPECT_FALSE(p.GetScene().Parts->at(0).Parent.has_value());
  p.SetSymmetryDirection(std::array<double, 2>{ 1, 0 });
  p.SetPlaneAngle(40);
  EXPECT_EQ(p.GetScene().Symmetry.PlaneAngle, 40);
  p.SetPlaneAngle(std::nullopt);
  EXPECT_FALSE(p.GetScene().Symmetry.PlaneAngle.has_value());
  // an invalid scene is refused on Reset
  Scene bad = Photo();
  bad.Curves.resize(1); // neither seed nor points
  EXPECT_THROW(p.Reset(bad), SceneError);
}

TEST(SceneEditor, HistoryIsBounded)
{
  SceneEditor e(Photo());
  for (std::size_t i = 0; i < SceneEditor::HistoryLimit + 10; ++i)
  {
    e.SetPlaneAngle(1.0 + double(i % 80));
  }
  std::size_t undone = 0;
  while (e.Undo())
  {
    ++undone;
  }
  EXPECT_EQ(undone, SceneEditor::HistoryLimit);
}

// A curve of several clicks: AddClick appends to a traced curve ("seeds" in the file), one undo
// step per click; a drawn curve, an unknown curve or a click outside the photo is refused; the
// curve keeps its labels and relations and is deleted whole.
TEST(SceneEditor, FurtherClicksOfATracedCurve)
{
  SceneEditor e(Photo());
  const int a = e.AddTracedCurve({ 10, 20 });
  const int b = e.AddTracedCurve({ 60, 20 });
  const int d = e.AddDrawnCurve({ { 10, 5 }, { 35, 10 } }, false);
  e.MakeSymmetricPair(a, b);
  const Scene oneClick = e.GetScene();
  EXPECT_EQ(WriteScene(oneClick).find("\"seeds\""), std::string::npos);

  EXPECT_EQ(e.AddClick(a, { 30, 25 }), 2);
  EXPECT_EQ(e.AddClick(a, { 50.5, 30 }), 3);
  const Scene threeClicks = e.GetScene();
  const SceneCurve* c = e.FindCurve(a);
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->Seed.has_value());
  EXPECT_EQ((*c->Seed)[0], 10);
  ASSERT_EQ(c->MoreSeeds.size(), 2u);
  EXPECT_EQ(c->MoreSeeds[1][0], 50.5);
  EXPECT_EQ(c->Label, SymmetricPair); // the curve's labels and pair stay
  EXPECT_EQ(c->Partner.value_or(-1), b);
  EXPECT_EQ(e.FindCurve(b)->MoreSeeds.size(), 0u);
  // the file holds the clicks in order and reads back the same
  const std::string text = WriteScene(threeClicks);
  EXPECT_NE(text.find("\"seeds\""), std::string::npos);
  EXPECT_EQ(ParseScene(text), threeClicks);

  // refused: a drawn curve, an unknown curve, a click outside the photo
  EXPECT_THROW(e.AddClick(d, { 20, 20 }), SceneError);
  EXPECT_THROW(e.AddClick(42, { 20, 20 }), SceneError);
  EXPECT_THROW(e.AddClick(a, { 500, 20 }), SceneError);
  EXPECT_EQ(e.GetScene(), threeClicks);

  // one undo step per click, and redo puts them back
  EXPECT_TRUE(e.Undo());
  EXPECT_EQ(e.FindCurve(a)->MoreSeeds.size(), 1u);
  EXPECT_TRUE(e.Undo());
  EXPECT_EQ(e.GetScene(), oneClick);
  EXPECT_TRUE(e.Redo());
  EXPECT_TRUE(e.Redo());
  EXPECT_EQ(e.GetScene(), threeClicks);

  // deleting the curve deletes all its clicks (and dissolves its pair)
  e.DeleteCurves({ a });
  EXPECT_EQ(e.FindCurve(a), nullptr);
  EXPECT_FALSE(e.FindCurve(b)->Partner.has_value());
  e.Undo();
  EXPECT_EQ(e.GetScene(), threeClicks);
}
