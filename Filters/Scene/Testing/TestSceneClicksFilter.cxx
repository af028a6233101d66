// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleSceneClicks (the clicks ParaView's poly-line widget places, grouped and labelled):
// its output arrays, its errors, and clicks → vtkMonocleSceneWriter → vtkMonocleSceneReader
// giving the same curves, labels and positions.
#include "FailedUpdate.h"
#include "FileIO.h"
#include "Labels.h"
#include "vtkMonocleSceneClicks.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneWriter.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{
std::vector<int> Values(vtkPolyData* data, const char* name)
{
  std::vector<int> values;
  vtkDataArray* a = data->GetPointData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    values.push_back(static_cast<int>(a->GetComponent(i, 0)));
  }
  return values;
}

// four clicks: two of curve 5 (a limb), one of curve 7 (its partner), one ungrouped (curve 3)
void FourClicks(vtkMonocleSceneClicks* clicks)
{
  clicks->SetNumberOfPoints(4);
  clicks->SetPoint(0, 191.0, 200.0, 0.0);
  clicks->SetPoint(1, 183.5, 246.25, 2.0); // z is dropped
  clicks->SetPoint(2, 395.0, 218.0, 0.0);
  clicks->SetPoint(3, 300.0, 16.0, 0.0);
  clicks->SetNumberOfClickCurveIds(3);
  clicks->SetClickCurveId(0, 5);
  clicks->SetClickCurveId(1, 5);
  clicks->SetClickCurveId(2, 7);
  clicks->AddCurve(5, monocle::SymmetricPair, 1, 7);
  clicks->AddCurve(7, monocle::SymmetricPair, 1, 5);
  clicks->AddAttachment(0, 1);
}
} // namespace

TEST(SceneClicks, ClicksAreGroupedAndLabelled)
{
  vtkNew<vtkMonocleSceneClicks> clicks;
  FourClicks(clicks);
  ASSERT_EQ(clicks->GetExecutive()->Update(), 1);
  vtkPolyData* out = clicks->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  EXPECT_EQ(out->GetNumberOfVerts(), 4);
  EXPECT_EQ(Values(out, "CurveId"), (std::vector<int>{ 5, 5, 7, 3 }));
  EXPECT_EQ(Values(out, "Label"), (std::vector<int>{ 3, 3, 3, 0 }));
  EXPECT_EQ(Values(out, "PartId"), (std::vector<int>{ 1, 1, 1, 0 }));
  EXPECT_EQ(Values(out, "Partner"), (std::vector<int>{ 7, 7, 5, -1 }));
  double x[3];
  out->GetPoint(1, x);
  EXPECT_EQ(x[0], 183.5);
  EXPECT_EQ(x[1], 246.25);
  EXPECT_EQ(x[2], 0.0);
  vtkDataArray* attachments = out->GetFieldData()->GetArray("Attachments");
  ASSERT_NE(attachments, nullptr);
  ASSERT_EQ(attachments->GetNumberOfTuples(), 1);
  EXPECT_EQ(attachments->GetComponent(0, 0), 0.0);
  EXPECT_EQ(attachments->GetComponent(0, 1), 1.0);

  // ParaView sets the count, then every point: the clicks already placed stay
  clicks->SetNumberOfPoints(5);
  clicks->SetPoint(4, 10.0, 20.0, 0.0);
  ASSERT_EQ(clicks->GetExecutive()->Update(), 1);
  ASSERT_EQ(out->GetNumberOfPoints(), 5);
  out->GetPoint(3, x);
  EXPECT_EQ(x[0], 300.0);
  EXPECT_EQ(Values(out, "CurveId").back(), 4);
  clicks->SetNumberOfPoints(0);
  clicks->RemoveAllCurves(); // (labels of curves without clicks are an error)
  ASSERT_EQ(clicks->GetExecutive()->Update(), 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
}

TEST(SceneClicks, BadGroupsAndLabelsAreErrors)
{
  struct Case
  {
    const char* Expected;
    void (*Spoil)(vtkMonocleSceneClicks*);
  };
  const Case cases[] = {
    { "negative CurveId", [](vtkMonocleSceneClicks* c) { c->SetClickCurveId(3, -2); } },
    { "unknown Label",
      [](vtkMonocleSceneClicks* c)
      {
        c->RemoveAllCurves();
        c->AddCurve(5, monocle::CurveLabelCount, 0, -1);
      } },
    { "negative PartId",
      [](vtkMonocleSceneClicks* c)
      {
        c->RemoveAllCurves();
        c->AddCurve(5, monocle::LimbEdge, -1, -1);
      } },
    { "labelled twice",
      [](vtkMonocleSceneClicks* c) { c->AddCurve(5, monocle::LimbEdge, 1, -1); } },
    { "no click has that CurveId",
      [](vtkMonocleSceneClicks* c) { c->AddCurve(9, monocle::LimbEdge, 1, -1); } },
    { "does not name it back",
      [](vtkMonocleSceneClicks* c)
      {
        c->RemoveAllCurves();
        c->AddCurve(5, monocle::SymmetricPair, 1, 7);
        c->AddCurve(7, monocle::SymmetricPair, 1, -1);
      } },
  };
  for (const auto& test : cases)
  {
    vtkNew<vtkMonocleSceneClicks> clicks;
    FourClicks(clicks);
    ASSERT_EQ(clicks->GetExecutive()->Update(), 1);
    test.Spoil(clicks);
    const std::string error = monocle::testing::FailedUpdateError(clicks);
    EXPECT_NE(error.find(test.Expected), std::string::npos) << test.Expected << ": " << error;
  }
}

TEST(SceneClicks, SavedSceneReadsBackWithTheLabels)
{
  char pattern[] = "/tmp/monocle-scene-clicks-XXXXXX";
  const char* made = ::mkdtemp(pattern);
  ASSERT_NE(made, nullptr);
  const std::string scene = std::string(made) + "/clicks.monocle.json";
  vtkNew<vtkMonocleSceneClicks> clicks;
  FourClicks(clicks);
  vtkNew<vtkMonocleSceneWriter> writer;
  writer->SetInputConnection(clicks->GetOutputPort());
  writer->SetFileName(scene.c_str());
  // the photo named relative to the working directory, as a user types it: the scene (in
  // another folder) must still find it
  char cwd[4096];
  ASSERT_NE(::getcwd(cwd, sizeof(cwd)), nullptr);
  ASSERT_EQ(::chdir(MONOCLE_DATA_DIR), 0);
  writer->SetPhotoFileName("coffee.png");
  const int written = writer->Write();
  ASSERT_EQ(::chdir(cwd), 0);
  ASSERT_EQ(written, 1);

  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(scene.c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  vtkPolyData* seeds = reader->GetSeedsOutput();
  ASSERT_EQ(seeds->GetNumberOfPoints(), 4);
  // the reader gives the curves in CurveId order, each curve's clicks in click order
  EXPECT_EQ(Values(seeds, "CurveId"), (std::vector<int>{ 3, 5, 5, 7 }));
  EXPECT_EQ(Values(seeds, "Label"), (std::vector<int>{ 0, 3, 3, 3 }));
  EXPECT_EQ(Values(seeds, "PartId"), (std::vector<int>{ 0, 1, 1, 1 }));
  EXPECT_EQ(Values(seeds, "Partner"), (std::vector<int>{ -1, 7, 7, 5 }));
  const double expected[4][2] = { { 300.0, 16.0 }, { 191.0, 200.0 }, { 183.5, 246.25 },
    { 395.0, 218.0 } };
  for (vtkIdType i = 0; i < 4; ++i)
  {
    double x[3];
    seeds->GetPoint(i, x);
    EXPECT_EQ(x[0], expected[i][0]) << i; // integer and half-pixel positions survive exactly
    EXPECT_EQ(x[1], expected[i][1]) << i;
  }
  vtkDataArray* attachments = seeds->GetFieldData()->GetArray("Attachments");
  ASSERT_NE(attachments, nullptr);
  ASSERT_EQ(attachments->GetNumberOfTuples(), 1);
  EXPECT_EQ(attachments->GetComponent(0, 0), 0.0);
  EXPECT_EQ(attachments->GetComponent(0, 1), 1.0);

  // edited on the base scene (the reader's Seeds as BaseScene): the photo comes from it
  vtkNew<vtkMonocleSceneClicks> edited;
  edited->SetBaseSceneConnection(reader->GetOutputPort(1));
  edited->SetNumberOfPoints(1);
  edited->SetPoint(0, 300.0, 16.0, 0.0);
  edited->AddCurve(0, monocle::CrossSection, 0, -1);
  const std::string again = std::string(made) + "/edited.monocle.json";
  vtkNew<vtkMonocleSceneWriter> rewriter;
  rewriter->SetInputConnection(edited->GetOutputPort());
  rewriter->SetFileName(again.c_str());
  ASSERT_EQ(rewriter->Write(), 1);
  reader->SetFileName(again.c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(Values(reader->GetSeedsOutput(), "Label"), (std::vector<int>{ 2 }));
  EXPECT_GT(reader->GetPhotoOutput()->GetNumberOfPoints(), 0);
  // a base scene with drawn curves: the click with the CurveId 0 of one replaces it (a warning
  // names it)
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.monocle.json");
  vtkNew<vtkTest::ErrorObserver> warnings;
  edited->AddObserver(vtkCommand::WarningEvent, warnings);
  ASSERT_EQ(edited->GetExecutive()->Update(), 1);
  ASSERT_TRUE(warnings->GetWarning());
  EXPECT_NE(warnings->GetWarningMessage().find("drawn curves 0:"), std::string::npos)
    << warnings->GetWarningMessage();
  // and field data SceneJSON that is not a scene is an error
  vtkNew<vtkPolyData> notAScene;
  vtkNew<vtkStringArray> text;
  text->SetName("SceneJSON");
  text->InsertNextValue("{\"format\": \"something else\"}");
  notAScene->GetFieldData()->AddArray(text);
  edited->SetInputData(0, notAScene);
  EXPECT_NE(monocle::testing::FailedUpdateError(edited).find("is not a scene"), std::string::npos);
}

namespace
{
std::vector<int> CellValues(vtkPolyData* data, const char* name)
{
  std::vector<int> values;
  vtkDataArray* a = data->GetCellData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    values.push_back(static_cast<int>(a->GetComponent(i, 0)));
  }
  return values;
}
} // namespace

// The panel's Curve Labels: the Label by its name in Labels.h or in the scene file; bad names and
// bad numbers are errors that name them.
TEST(SceneClicks, LabelsByName)
{
  vtkNew<vtkMonocleSceneClicks> clicks;
  FourClicks(clicks);
  clicks->RemoveAllCurves();
  clicks->AddCurveLabel("5", "SymmetricPair", "1", "7");
  clicks->AddCurveLabel(" 7", "symmetric", "1", "5"); // the scene file's name; blanks around
  clicks->AddCurveLabel("3", "LimbEdge", "2", "-1");
  ASSERT_EQ(clicks->GetExecutive()->Update(), 1);
  vtkPolyData* out = clicks->GetOutput();
  EXPECT_EQ(Values(out, "CurveId"), (std::vector<int>{ 5, 5, 7, 3 }));
  EXPECT_EQ(Values(out, "Label"), (std::vector<int>{ 3, 3, 3, 1 }));
  EXPECT_EQ(Values(out, "PartId"), (std::vector<int>{ 1, 1, 1, 2 }));
  EXPECT_EQ(Values(out, "Partner"), (std::vector<int>{ 7, 7, 5, -1 }));
  // every name of both sets
  const std::pair<const char*, int> names[] = { { "Unlabelled", 0 }, { "unlabelled", 0 },
    { "LimbEdge", 1 }, { "limb", 1 }, { "CrossSection", 2 }, { "cross-section", 2 },
    { "SymmetricPair", 3 }, { "symmetric", 3 }, { "Surface", 4 }, { "surface", 4 } };
  for (const auto& name : names)
  {
    clicks->RemoveAllCurveLabels();
    clicks->AddCurveLabel("3", name.first, "0", "-1");
    ASSERT_EQ(clicks->GetExecutive()->Update(), 1) << name.first;
    EXPECT_EQ(Values(out, "Label").back(), name.second) << name.first;
  }

  struct Case
  {
    const char* Expected;
    std::array<const char*, 4> Row;
  };
  const Case cases[] = {
    { "unknown Label 'Limb' (the names of Labels.h: Unlabelled or unlabelled, LimbEdge or limb",
      { "3", "Limb", "0", "-1" } },
    { "unknown Label '1'", { "3", "1", "0", "-1" } }, // numbers go to Curves
    { "the PartId 'x' is not an integer", { "3", "LimbEdge", "x", "-1" } },
    { "the CurveId '3.5' is not an integer", { "3.5", "LimbEdge", "0", "-1" } },
    { "the Partner '' is not an integer", { "3", "LimbEdge", "0", "" } },
    { "negative PartId -1 (Curve Labels row 0)", { "3", "LimbEdge", "-1", "-1" } },
    { "Curve 9 is labelled (Curve Labels row 0) but no click has that CurveId",
      { "9", "LimbEdge", "0", "-1" } },
    { "Curve 5 is labelled twice (again in Curve Labels row 0)", { "5", "Surface", "1", "-1" } },
  };
  for (const auto& test : cases)
  {
    vtkNew<vtkMonocleSceneClicks> bad;
    FourClicks(bad); // Curves labels 5 and 7
    bad->AddCurveLabel(test.Row[0], test.Row[1], test.Row[2], test.Row[3]);
    const std::string error = monocle::testing::FailedUpdateError(bad);
    EXPECT_NE(error.find(test.Expected), std::string::npos) << test.Expected << ": " << error;
  }
}

// A base scene's drawn curves stay in the scene saved from the clicks (ParaView's Save Data has
// only the clicks): with their own labels, or relabelled and paired by rows naming them.
TEST(SceneClicks, BaseSceneDrawnCurvesAreKept)
{
  char pattern[] = "/tmp/monocle-scene-drawn-XXXXXX";
  const char* made = ::mkdtemp(pattern);
  ASSERT_NE(made, nullptr);
  const std::string saved = std::string(made) + "/drawn.monocle.json";
  vtkNew<vtkMonocleSceneReader> base; // drawn curves 0, 1 (limbs) and 2 (a closed cross-section)
  base->SetFileName(MONOCLE_DATA_DIR "/coffee.monocle.json");
  ASSERT_EQ(base->GetExecutive()->Update(), 1);
  ASSERT_EQ(base->GetDrawnCurvesOutput()->GetNumberOfCells(), 3);
  vtkNew<vtkMonocleSceneClicks> clicks;
  clicks->SetBaseSceneConnection(base->GetOutputPort(1));
  clicks->SetNumberOfPoints(1);
  clicks->SetPoint(0, 300.0, 16.0, 0.0);
  clicks->SetClickCurveId(0, 5);
  clicks->AddCurveLabel("5", "CrossSection", "1", "-1");
  vtkNew<vtkTest::ErrorObserver> warnings;
  clicks->AddObserver(vtkCommand::WarningEvent, warnings);
  vtkNew<vtkMonocleSceneWriter> writer;
  writer->SetInputConnection(clicks->GetOutputPort());
  writer->SetFileName(saved.c_str());
  writer->SetPhotoFileName(MONOCLE_DATA_DIR "/coffee.png"); // the base scene's, from elsewhere
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_FALSE(warnings->GetWarning()) << warnings->GetWarningMessage(); // nothing dropped

  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(saved.c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(Values(reader->GetSeedsOutput(), "CurveId"), (std::vector<int>{ 5 }));
  EXPECT_EQ(Values(reader->GetSeedsOutput(), "Label"), (std::vector<int>{ 2 }));
  vtkPolyData* drawn = reader->GetDrawnCurvesOutput();
  vtkPolyData* original = base->GetDrawnCurvesOutput();
  ASSERT_EQ(drawn->GetNumberOfCells(), 3);
  EXPECT_EQ(CellValues(drawn, "CurveId"), (std::vector<int>{ 0, 1, 2 }));
  EXPECT_EQ(CellValues(drawn, "Label"), CellValues(original, "Label"));
  EXPECT_EQ(CellValues(drawn, "Closed"), CellValues(original, "Closed"));
  ASSERT_EQ(drawn->GetNumberOfPoints(), original->GetNumberOfPoints());
  for (vtkIdType i = 0; i < drawn->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    drawn->GetPoint(i, a);
    original->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]) << i;
    EXPECT_EQ(a[1], b[1]) << i;
  }

  // rows naming drawn curves relabel and pair them (§4.2); the scene keeps the new labels
  clicks->AddCurveLabel("0", "symmetric", "0", "1");
  clicks->AddCurveLabel("1", "SymmetricPair", "0", "0");
  ASSERT_EQ(writer->Write(), 1);
  reader->Modified();
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(CellValues(drawn, "Label"), (std::vector<int>{ 3, 3, 2 }));
  EXPECT_EQ(CellValues(drawn, "Partner"), (std::vector<int>{ 1, 0, -1 }));
  EXPECT_EQ(drawn->GetNumberOfPoints(), original->GetNumberOfPoints());
  // a drawn partner that does not name the curve back is an error
  clicks->RemoveAllCurveLabels();
  clicks->AddCurveLabel("5", "SymmetricPair", "1", "2");
  const std::string error = monocle::testing::FailedUpdateError(clicks);
  EXPECT_NE(error.find("Curve 5 has partner 2, which does not name it back"), std::string::npos)
    << error;
  // a row for a curve that is neither clicked nor drawn
  clicks->RemoveAllCurveLabels();
  clicks->AddCurveLabel("8", "LimbEdge", "0", "-1");
  EXPECT_NE(monocle::testing::FailedUpdateError(clicks).find(
              "no click has that CurveId and the base scene has no drawn curve of it"),
    std::string::npos);
  // a click with a drawn curve's CurveId replaces that curve, with a warning naming it
  clicks->RemoveAllCurveLabels();
  clicks->SetClickCurveId(0, 1);
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_TRUE(warnings->GetWarning());
  EXPECT_NE(warnings->GetWarningMessage().find("drawn curves 1:"), std::string::npos)
    << warnings->GetWarningMessage();
  reader->Modified();
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(CellValues(drawn, "CurveId"), (std::vector<int>{ 0, 2 }));
  EXPECT_EQ(Values(reader->GetSeedsOutput(), "CurveId"), (std::vector<int>{ 1 }));
}
