// SPDX-License-Identifier: BSD-3-Clause
// The scene file's VTK side: vtkMonocleSceneReader (outputs, labels, errors leave empty outputs),
// vtkMonocleSceneWriter (reader → writer gives the same scene), vtkMonocleSceneCurves (a click
// that traces nothing, two clicks on one edge, one curve of two clicks).
#include "FileIO.h"
#include "PaperSettings.h"
#include "Scene.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleSceneWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include "TestSceneFiltersHelpers.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unistd.h>

TEST(SceneReader, BundledSceneGivesPhotoAndLabelledCurves)
{
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.monocle.json");
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  int dims[3];
  reader->GetPhotoOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 600);
  EXPECT_EQ(dims[1], 400);
  vtkPolyData* drawn = reader->GetDrawnCurvesOutput();
  ASSERT_EQ(drawn->GetNumberOfCells(), 3);
  EXPECT_EQ(reader->GetSeedsOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(drawn->GetCellData()->GetArray("Label")->GetComponent(2, 0), 2);
  EXPECT_EQ(drawn->GetCellData()->GetArray("Closed")->GetComponent(2, 0), 1);
  // the first limb's first point: (176, 109) in the scene (y down) is (176, 290) in VTK's frame
  double x[3];
  drawn->GetPoint(0, x);
  EXPECT_EQ(x[0], 176);
  EXPECT_EQ(x[1], 290);
  EXPECT_TRUE(drawn->GetFieldData()->GetAbstractArray("SceneJSON"));
}

TEST(SceneReader, ErrorsLeaveEmptyOutputs)
{
  const std::string folder = Folder();
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(MONOCLE_DATA_DIR "/coffee.monocle.json");
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  ASSERT_GT(reader->GetDrawnCurvesOutput()->GetNumberOfCells(), 0);
  // now a bad scene: nothing of the previous one may remain
  monocle::WriteFileAtomically(folder + "/bad.json", R"({"format": "monocle-scene"})");
  reader->SetFileName((folder + "/bad.json").c_str());
  reader->GetExecutive()->SetGlobalWarningDisplay(0);
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  reader->GetExecutive()->SetGlobalWarningDisplay(1);
  EXPECT_EQ(reader->GetDrawnCurvesOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(reader->GetPhotoOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetNumberOfCurves(), 0);

  // a size that does not match the photo
  const std::string scene = WriteCoffeeScene(folder, R"({"id": 0, "seed": [10, 10]})");
  std::string text = monocle::ReadFile(scene);
  text.replace(text.find("\"width\": 600"), 12, "\"width\": 640");
  monocle::WriteFileAtomically(scene, text);
  reader->SetFileName(scene.c_str());
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
}

TEST(SceneWriter, ReaderToWriterGivesTheSameScene)
{
  const std::string folder = Folder();
  const std::string scene = WriteCoffeeScene(folder,
    R"({"id": 4, "label": "symmetric", "partner": 5, "seed": [200.5, 100]},
       {"id": 5, "label": "symmetric", "partner": 4, "seed": [300, 100.25]},
       {"id": 1, "label": "limb", "part": 2, "points": [[1, 2], [3, 4], [5.5, 6]]},
       {"id": 2, "label": "cross-section", "part": 2, "closed": true,
        "points": [[10, 10], [20, 10], [15, 20]]})",
    R"(, "surfaces": [{"id": 1, "curves": [4, 5, 1], "mirror": false}])");
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(scene.c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  vtkNew<vtkMonocleSceneWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort(1));
  writer->SetDrawnCurvesConnection(reader->GetOutputPort(2));
  writer->SetFileName((folder + "/saved.monocle.json").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const monocle::Scene original = monocle::ReadSceneFile(scene);
  const monocle::Scene saved = monocle::ReadSceneFile(folder + "/saved.monocle.json");
  // the writer orders curves by id
  monocle::Scene expected = original;
  std::sort(expected.Curves.begin(), expected.Curves.end(),
    [](const monocle::SceneCurve& a, const monocle::SceneCurve& b) { return a.Id < b.Id; });
  EXPECT_EQ(monocle::WriteScene(saved), monocle::WriteScene(expected));

  // without a base scene the writer needs the photo, and takes its size and hash from it
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(reader->GetSeedsOutput());
  bare->GetFieldData()->Initialize();
  vtkNew<vtkMonocleSceneWriter> fresh;
  fresh->SetInputData(bare);
  fresh->SetFileName((folder + "/fresh.monocle.json").c_str());
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(fresh->Write(), 0);
  vtkObject::GlobalWarningDisplayOn();
  fresh->SetPhotoFileName((folder + "/coffee.png").c_str());
  ASSERT_EQ(fresh->Write(), 1);
  const monocle::Scene made = monocle::ReadSceneFile(folder + "/fresh.monocle.json");
  EXPECT_EQ(made.Photo.Path, "coffee.png");
  EXPECT_EQ(made.Photo.Height.value(), 400);
  ASSERT_EQ(made.Curves.size(), 2u);
  EXPECT_EQ(made.Curves[0].Seed.value()[0], 200.5);
  EXPECT_EQ(made.Curves[1].Seed.value()[1], 100.25);

  // an inconsistent scene is not saved: the partner of curve 4 removed
  bare->GetPointData()->GetArray("Partner")->SetComponent(1, 0, -1);
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(fresh->Write(), 0);
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_TRUE(monocle::ReadSceneFile(folder + "/fresh.monocle.json") == made); // kept
}

TEST(SceneCurves, RefusedAndSharedClicksAreErrors)
{
  const std::string folder = Folder();
  const auto run = [&](const std::string& curves)
  {
    vtkNew<vtkMonocleSceneReader> reader;
    reader->SetFileName(WriteCoffeeScene(folder, curves).c_str());
    vtkNew<vtkMonocleSaliency> saliency;
    saliency->SetInputConnection(reader->GetOutputPort(0));
    vtkNew<vtkMonocleEdgeTracer> tracer;
    tracer->SetInputConnection(saliency->GetOutputPort());
    tracer->SetSeedConnection(reader->GetOutputPort(1));
    vtkNew<vtkMonocleSceneCurves> joined;
    joined->SetInputConnection(0, tracer->GetOutputPort(0));
    joined->SetSeedConnection(reader->GetOutputPort(1));
    joined->SetDrawnCurvesConnection(reader->GetOutputPort(2));
    vtkObject::GlobalWarningDisplayOff();
    const int ok = joined->GetExecutive()->Update();
    vtkObject::GlobalWarningDisplayOn();
    return std::make_pair(ok, joined->GetOutput()->GetNumberOfCells());
  };
  // the saucer's rim (y down: 399 − 16) traced, plus a drawn curve: two labelled curves
  auto result = run(R"({"id": 3, "label": "limb", "seed": [300, 383]},
    {"id": 1, "label": "limb", "points": [[1, 2], [3, 4]]})");
  EXPECT_EQ(result.first, 1);
  EXPECT_EQ(result.second, 2);
  // a click in the dark corner traces nothing
  result = run(R"({"id": 0, "label": "limb", "seed": [3, 3]})");
  EXPECT_EQ(result.first, 0);
  EXPECT_EQ(result.second, 0);
  // two clicks on the same edge
  result = run(R"({"id": 0, "label": "limb", "seed": [300, 383]},
    {"id": 1, "label": "limb", "seed": [300.5, 383]})");
  EXPECT_EQ(result.first, 0);
}

// A curve of several clicks ("seeds"): the reader gives each click as a seed of the curve's
// CurveId, in order; the tracer makes them one edge; vtkMonocleSceneCurves gives ONE labelled
// curve for it, passing by both clicks.
// A curve of several clicks survives a refused click (a warning names it, by its place in the
// curve); a click far from any edge is a waypoint, not refused; a curve none of whose clicks
// traced is an error naming one of them.
TEST(SceneCurves, ARefusedClickOfACurveIsLeftOutWithAWarning)
{
  const std::string folder = Folder();
  const auto run = [&](const std::string& seeds, std::string* warnings, std::string* errors)
  {
    vtkNew<vtkMonocleSceneReader> reader;
    reader->SetFileName(
      WriteCoffeeScene(folder, R"({"id": 3, "label": "limb", "seeds": )" + seeds + R"(},
      {"id": 1, "label": "cross-section", "points": [[1, 2], [3, 4]]})")
        .c_str());
    vtkNew<vtkMonocleSaliency> saliency;
    saliency->SetInputConnection(reader->GetOutputPort(0));
    vtkNew<vtkMonocleEdgeTracer> tracer;
    tracer->SetInputConnection(saliency->GetOutputPort());
    tracer->SetSeedConnection(reader->GetOutputPort(1));
    vtkNew<vtkMonocleSceneCurves> joined;
    joined->SetInputConnection(0, tracer->GetOutputPort(0));
    joined->SetSeedConnection(reader->GetOutputPort(1));
    joined->SetDrawnCurvesConnection(reader->GetOutputPort(2));
    vtkNew<vtkCallbackCommand> warned, failed;
    warned->SetClientData(warnings);
    failed->SetClientData(errors);
    for (vtkCallbackCommand* c : { warned.GetPointer(), failed.GetPointer() })
    {
      c->SetCallback([](vtkObject*, unsigned long, void* text, void* data)
        { *static_cast<std::string*>(text) += static_cast<const char*>(data); });
    }
    joined->AddObserver(vtkCommand::WarningEvent, warned);
    joined->AddObserver(vtkCommand::ErrorEvent, failed);
    tracer->AddObserver(vtkCommand::WarningEvent, warned); // its own note of refused seeds
    const int ok = joined->GetExecutive()->Update();
    return std::make_pair(ok, joined->GetOutput()->GetNumberOfCells());
  };
  std::string warnings, errors;
  // a click in the dark corner, then the saucer's rim: the first click, before any click of the
  // curve traced, is left out
  auto result = run("[[3, 3], [300, 383]]", &warnings, &errors);
  EXPECT_EQ(result.first, 1) << errors;
  EXPECT_EQ(result.second, 2);
  EXPECT_NE(warnings.find("Curve 3: its click 1 at (3, 396) is left out"), std::string::npos)
    << warnings;
  warnings.clear();
  // the saucer's rim, then a click in the dark corner, far from any edge: a waypoint the curve
  // runs to (EdgeTracer.h, "Curves of several clicks"), no click left out
  result = run("[[300, 383], [3, 3]]", &warnings, &errors);
  EXPECT_EQ(result.first, 1) << errors;
  EXPECT_EQ(result.second, 2);
  EXPECT_EQ(warnings.find("is left out"), std::string::npos) << warnings;
  warnings.clear();
  errors.clear();
  result = run("[[3, 3], [4, 5]]", &warnings, &errors);
  EXPECT_EQ(result.first, 0);
  EXPECT_NE(errors.find("Curve 3: none of its clicks traced an edge"), std::string::npos) << errors;
}

TEST(SceneCurves, ACurveOfSeveralClicksIsOneLabelledEdge)
{
  const std::string folder = Folder();
  // two clicks on the saucer's rim (y down), the paper's settings (every junction stops an edge):
  // the second one, alone, snaps to a short edge of its own (30 pixels) beside the first one's
  // (247 pixels); together, one longer edge. (With the defaults one click traces the whole rim.)
  const double clicks[2][2] = { { 300, 383 }, { 250, 381 } };
  const std::string seeds = "[[" + std::to_string(clicks[0][0]) + ", " +
    std::to_string(clicks[0][1]) + "], [" + std::to_string(clicks[1][0]) + ", " +
    std::to_string(clicks[1][1]) + "]]";
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(
    WriteCoffeeScene(folder, R"({"id": 3, "label": "limb", "part": 1, "seeds": )" + seeds + R"(},
    {"id": 1, "label": "cross-section", "points": [[1, 2], [3, 4]]})")
      .c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(reader->GetNumberOfCurves(), 2);
  EXPECT_EQ(reader->GetNumberOfTracedCurves(), 1);
  vtkPolyData* seedPoints = reader->GetSeedsOutput();
  ASSERT_EQ(seedPoints->GetNumberOfPoints(), 2);
  ASSERT_EQ(seedPoints->GetNumberOfVerts(), 2);
  for (vtkIdType k = 0; k < 2; ++k)
  {
    double x[3];
    seedPoints->GetPoint(k, x);
    EXPECT_EQ(x[0], clicks[k][0]) << k; // in order
    EXPECT_EQ(x[1], 399 - clicks[k][1]) << k;
    EXPECT_EQ(seedPoints->GetPointData()->GetArray("CurveId")->GetComponent(k, 0), 3);
    EXPECT_EQ(seedPoints->GetPointData()->GetArray("Label")->GetComponent(k, 0), 1);
    EXPECT_EQ(seedPoints->GetPointData()->GetArray("PartId")->GetComponent(k, 0), 1);
    EXPECT_EQ(seedPoints->GetPointData()->GetArray("Partner")->GetComponent(k, 0), -1);
  }

  vtkNew<vtkMonocleSaliency> saliency;
  monocle::testing::UsePaperSettings(saliency);
  saliency->SetInputConnection(reader->GetOutputPort(0));
  vtkNew<vtkMonocleEdgeTracer> tracer;
  monocle::testing::UsePaperSettings(tracer);
  tracer->SetInputConnection(saliency->GetOutputPort());
  tracer->SetSeedConnection(reader->GetOutputPort(1));
  vtkNew<vtkMonocleSceneCurves> joined;
  joined->SetInputConnection(0, tracer->GetOutputPort(0));
  joined->SetSeedConnection(reader->GetOutputPort(1));
  joined->SetDrawnCurvesConnection(reader->GetOutputPort(2));
  ASSERT_EQ(joined->GetExecutive()->Update(), 1);
  vtkPolyData* edges = tracer->GetOutput();
  ASSERT_EQ(edges->GetNumberOfCells(), 1); // both clicks, one edge
  EXPECT_EQ(edges->GetCellData()->GetArray("CurveId")->GetComponent(0, 0), 3);
  vtkDataArray* seedEdges = edges->GetFieldData()->GetArray("SeedEdgeIds");
  ASSERT_TRUE(seedEdges && seedEdges->GetNumberOfTuples() == 2);
  EXPECT_EQ(seedEdges->GetComponent(0, 0), 0);
  EXPECT_EQ(seedEdges->GetComponent(1, 0), 0);
  // longer than the edge of either click alone
  vtkIdType alone = 0;
  for (const auto& click : clicks)
  {
    vtkNew<vtkPolyData> one;
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(click[0], 399 - click[1], 0);
    one->SetPoints(p);
    vtkNew<vtkMonocleEdgeTracer> single;
    monocle::testing::UsePaperSettings(single);
    single->SetInputConnection(saliency->GetOutputPort());
    single->SetInputData(1, one);
    single->Update();
    ASSERT_EQ(single->GetOutput()->GetNumberOfCells(), 1);
    alone = std::max(alone, single->GetOutput()->GetCell(0)->GetNumberOfPoints());
  }
  EXPECT_GT(edges->GetCell(0)->GetNumberOfPoints(), alone + 10);
  vtkPolyData* curves = joined->GetOutput();
  ASSERT_EQ(curves->GetNumberOfCells(), 2); // the traced curve once, and the drawn one
  vtkIdType traced = -1;
  for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
  {
    if (curves->GetCellData()->GetArray("CurveId")->GetComponent(c, 0) == 3)
    {
      EXPECT_EQ(traced, -1) << "curve 3 twice";
      traced = c;
    }
  }
  ASSERT_GE(traced, 0);
  EXPECT_EQ(curves->GetCellData()->GetArray("Label")->GetComponent(traced, 0), 1); // limb
  EXPECT_EQ(curves->GetCellData()->GetArray("PartId")->GetComponent(traced, 0), 1);
  // the edge passes by both clicks
  vtkNew<vtkIdList> ids;
  curves->GetCellPoints(traced, ids);
  for (const auto& click : clicks)
  {
    double nearest = 1e9;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      curves->GetPoint(ids->GetId(i), x);
      nearest = std::min(nearest, std::hypot(x[0] - click[0], x[1] - (399 - click[1])));
    }
    EXPECT_LT(nearest, 4) << "click (" << click[0] << ", " << click[1] << ")";
  }
}

// The writer: seeds sharing a CurveId are one curve's clicks, in point order ("seeds"), and
// reader → writer keeps each curve as it was written ("seed", "seeds" of one click or more);
// clicks of one curve with different labels are an error that says so.
TEST(SceneWriter, ClicksOfOneCurveStayOneCurve)
{
  const std::string folder = Folder();
  const std::string scene = WriteCoffeeScene(folder,
    R"({"id": 6, "label": "limb", "part": 1, "seeds": [[200.5, 100], [300, 100.25], [350, 90]]},
       {"id": 2, "seeds": [[10, 10]]},
       {"id": 4, "label": "symmetric", "partner": 5, "seeds": [[20, 20], [40, 30]]},
       {"id": 5, "label": "symmetric", "partner": 4, "seed": [60, 30]},
       {"id": 1, "label": "limb", "points": [[1, 2], [3, 4], [5.5, 6]]})");
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(scene.c_str());
  ASSERT_EQ(reader->GetExecutive()->Update(), 1);
  EXPECT_EQ(reader->GetSeedsOutput()->GetNumberOfPoints(), 7);
  EXPECT_EQ(reader->GetNumberOfTracedCurves(), 4);
  vtkNew<vtkMonocleSceneWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort(1));
  writer->SetDrawnCurvesConnection(reader->GetOutputPort(2));
  writer->SetFileName((folder + "/saved.monocle.json").c_str());
  ASSERT_EQ(writer->Write(), 1);
  monocle::Scene expected = monocle::ReadSceneFile(scene);
  std::sort(expected.Curves.begin(), expected.Curves.end(),
    [](const monocle::SceneCurve& a, const monocle::SceneCurve& b) { return a.Id < b.Id; });
  const std::string saved = monocle::ReadFile(folder + "/saved.monocle.json");
  EXPECT_EQ(saved, monocle::WriteScene(expected)); // byte for byte
  const monocle::Scene back = monocle::ParseScene(saved);
  ASSERT_EQ(back.Curves.size(), 5u);
  EXPECT_EQ(back.Curves[1].Id, 2);
  EXPECT_TRUE(back.Curves[1].SeedList); // one click, "seeds" as given
  EXPECT_EQ(back.Curves[4].Id, 6);
  ASSERT_EQ(back.Curves[4].MoreSeeds.size(), 2u);
  EXPECT_EQ(back.Curves[4].MoreSeeds[0][1], 100.25); // through the y flip exactly
  EXPECT_EQ(back.Curves[4].MoreSeeds[1][0], 350);

  // without a base scene: several seeds of one CurveId are "seeds", a lone one "seed"
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(reader->GetSeedsOutput());
  bare->GetFieldData()->Initialize();
  vtkNew<vtkMonocleSceneWriter> fresh;
  fresh->SetInputData(bare);
  fresh->SetPhotoFileName((folder + "/coffee.png").c_str());
  fresh->SetFileName((folder + "/fresh.monocle.json").c_str());
  ASSERT_EQ(fresh->Write(), 1);
  const monocle::Scene made = monocle::ReadSceneFile(folder + "/fresh.monocle.json");
  ASSERT_EQ(made.Curves.size(), 4u);
  EXPECT_FALSE(made.Curves[0].SeedList);        // curve 2: one click, no base to say "seeds"
  EXPECT_EQ(made.Curves[1].Seeds().size(), 2u); // curve 4
  EXPECT_EQ(made.Curves[3].Seeds().size(), 3u); // curve 6
  EXPECT_EQ(made.Curves[3].Seeds()[2][0], 350.0);
  EXPECT_EQ(made.Curves[3].Label, monocle::LimbEdge);

  // a further click of curve 6 labelled otherwise: an error naming the curve, nothing saved
  std::string message;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&message);
  collect->SetCallback([](vtkObject*, unsigned long, void* text, void* data)
    { *static_cast<std::string*>(text) += static_cast<const char*>(data); });
  fresh->AddObserver(vtkCommand::ErrorEvent, collect);
  vtkIdType further = -1;
  for (vtkIdType k = bare->GetNumberOfPoints() - 1; k >= 0 && further < 0; --k)
  {
    further = bare->GetPointData()->GetArray("CurveId")->GetComponent(k, 0) == 6 ? k : -1;
  }
  ASSERT_GE(further, 0);
  bare->GetPointData()->GetArray("Label")->SetComponent(further, 0, 2);
  bare->Modified();
  EXPECT_EQ(fresh->Write(), 0);
  EXPECT_NE(message.find("a further click of curve 6 with Label 2"), std::string::npos) << message;
  EXPECT_NE(message.find("the clicks of one curve share its labels"), std::string::npos) << message;
  EXPECT_TRUE(monocle::ReadSceneFile(folder + "/fresh.monocle.json") == made); // kept
}
