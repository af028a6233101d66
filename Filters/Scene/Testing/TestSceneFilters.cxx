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

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
std::string Folder()
{
  char pattern[] = "/tmp/monocle-scene-filters-XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  return dir ? dir : "/tmp";
}

// a scene on the bundled coffee photo, written next to a copy of it
std::string WriteCoffeeScene(
  const std::string& folder, const std::string& curves, const std::string& extra = "")
{
  const std::string photo = monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.png");
  monocle::WriteFileAtomically(folder + "/coffee.png", photo);
  const std::string path = folder + "/scene.monocle.json";
  monocle::WriteFileAtomically(path,
    R"({"format": "monocle-scene", "version": 1, "photo": {"path": "coffee.png", "width": 600,
    "height": 400, "sha256": ")" +
      monocle::Sha256Hex(photo) + R"("}, "curves": [)" + curves + "]" + extra + "}");
  return path;
}
} // namespace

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

// An editing session reconstructs after every edit: the saliency is voted once per photo and
// parameters, reused while they are unchanged, and voted again when the photo file changes.
TEST(SceneReconstruction, SaliencyIsReusedUntilThePhotoChanges)
{
  const std::string folder = Folder();
  monocle::WriteFileAtomically(
    folder + "/blox.jpg", monocle::ReadFile(MONOCLE_DATA_DIR "/blox.jpg"));
  const std::string scene = folder + "/blox.monocle.json";
  monocle::WriteFileAtomically(scene, monocle::ReadFile(MONOCLE_DATA_DIR "/blox.monocle.json"));
  vtkNew<vtkMonocleSceneReconstruction> r;
  r->SetFileName(scene.c_str());
  const auto stages = [&]()
  {
    std::string names;
    for (int i = 0; i < r->GetNumberOfStages(); ++i)
    {
      names += std::string(r->GetStageName(i)) + ";";
    }
    return names;
  };
  r->Update();
  ASSERT_GT(r->GetModelOutput()->GetNumberOfPolys(), 0);
  EXPECT_NE(stages().find("saliency;"), std::string::npos) << stages();
  vtkNew<vtkPolyData> first;
  first->DeepCopy(r->GetModelOutput());
  r->Modified();
  r->Update();
  EXPECT_NE(stages().find("saliency (cached);"), std::string::npos) << stages();
  ASSERT_EQ(r->GetModelOutput()->GetNumberOfPoints(), first->GetNumberOfPoints());
  for (vtkIdType i = 0; i < first->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    first->GetPoint(i, a);
    r->GetModelOutput()->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << i;
  }
  // the same bytes written again: a new modification time, voted again
  ::usleep(20000);
  monocle::WriteFileAtomically(
    folder + "/blox.jpg", monocle::ReadFile(MONOCLE_DATA_DIR "/blox.jpg"));
  r->Modified();
  r->Update();
  EXPECT_NE(stages().find("saliency;"), std::string::npos) << stages();
  EXPECT_EQ(r->GetModelOutput()->GetNumberOfPoints(), first->GetNumberOfPoints());
}

// Determinism (docs/RELIABILITY.md): the whole pipeline — saliency, tracing, fit, both
// reconstructions — gives bit-identical models with 1 and 2 threads, on both bundled scenes.
TEST(SceneReconstruction, ThreadCountDoesNotChangeTheModel)
{
  for (const char* scene :
    { MONOCLE_DATA_DIR "/blox.monocle.json", MONOCLE_DATA_DIR "/coffee.monocle.json" })
  {
    SCOPED_TRACE(scene);
    vtkSmartPointer<vtkPolyData> models[2];
    for (int threads = 1; threads <= 2; ++threads)
    {
      vtkNew<vtkMonocleSceneReconstruction> r;
      r->SetFileName(scene);
      r->SetNumberOfThreads(threads);
      r->Update();
      models[threads - 1] = vtkSmartPointer<vtkPolyData>::New();
      models[threads - 1]->DeepCopy(r->GetModelOutput());
    }
    ASSERT_GT(models[0]->GetNumberOfPoints(), 0);
    ASSERT_EQ(models[0]->GetNumberOfPoints(), models[1]->GetNumberOfPoints());
    ASSERT_EQ(models[0]->GetNumberOfPolys(), models[1]->GetNumberOfPolys());
    for (const char* name : { "Normals", "TextureCoordinates" })
    {
      vtkDataArray* a = models[0]->GetPointData()->GetArray(name);
      vtkDataArray* b = models[1]->GetPointData()->GetArray(name);
      ASSERT_TRUE(a && b) << name;
      for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      {
        ASSERT_EQ(
          a->GetComponent(i / a->GetNumberOfComponents(), int(i % a->GetNumberOfComponents())),
          b->GetComponent(i / b->GetNumberOfComponents(), int(i % b->GetNumberOfComponents())))
          << name << " value " << i;
      }
    }
    for (vtkIdType i = 0; i < models[0]->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      models[0]->GetPoint(i, p);
      models[1]->GetPoint(i, q);
      ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
    }
  }
}

namespace
{
// `path`'s text with `insert` put right after the first `after`
std::string WithInserted(
  const std::string& path, const std::string& after, const std::string& insert)
{
  std::string text = monocle::ReadFile(path);
  const auto at = text.find(after);
  EXPECT_NE(at, std::string::npos) << after;
  return at == std::string::npos ? text : text.insert(at + after.size(), insert);
}

// the whole pipeline on `scene`: the model's polygon count, -1 when the request failed
vtkIdType Polygons(vtkMonocleSceneReconstruction* r, const std::string& scene, int* errors)
{
  *errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  const unsigned long tag = r->AddObserver(vtkCommand::ErrorEvent, count);
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long warnings = r->AddObserver(vtkCommand::WarningEvent, quiet);
  r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  r->SetFileName(scene.c_str());
  r->Modified();
  const bool ok = r->GetExecutive()->Update() == 1;
  r->RemoveObserver(tag);
  r->RemoveObserver(warnings);
  return ok && *errors == 0 ? r->GetModelOutput()->GetNumberOfPolys() : -1;
}
} // namespace

// Issue 21: one failing surface must not empty the model. KeepPartialModel keeps the surfaces
// that build; the failing one is an omission named in a person's words, with its curves.
TEST(SceneReconstruction, KeepPartialModelLeavesOutAFailingSurface)
{
  const std::string folder = Folder();
  monocle::WriteFileAtomically(
    folder + "/blox.jpg", monocle::ReadFile(MONOCLE_DATA_DIR "/blox.jpg"));
  const std::string good = folder + "/blox.monocle.json";
  monocle::WriteFileAtomically(good, monocle::ReadFile(MONOCLE_DATA_DIR "/blox.monocle.json"));
  // surface 3 of one surface-labelled curve that shares nothing with the other surfaces (a
  // scribble in the photo's corner): no point of its plane has a known depth. (Surfaces that share
  // curves or corners with built ones take their depths: SymmetricSurfaces.h.)
  const std::string bad = folder + "/bad.monocle.json";
  const std::string scribble =
    R"({"id": 9, "label": "surface", "points": [[12, 12], [40, 14], [38, 40], [14, 36]]}, )";
  monocle::WriteFileAtomically(bad + ".1", WithInserted(good, "\"curves\": [", scribble));
  monocle::WriteFileAtomically(
    bad, WithInserted(bad + ".1", "\"surfaces\": [", R"({"id": 3, "curves": [9]}, )"));
  vtkNew<vtkMonocleSceneReconstruction> r;
  int errors = 0;
  const vtkIdType whole = Polygons(r, good, &errors);
  ASSERT_GT(whole, 0);
  EXPECT_EQ(r->GetNumberOfOmissions(), 0);
  EXPECT_EQ(Polygons(r, bad, &errors), -1) << "without the option, the whole request fails";
  EXPECT_GT(errors, 0);
  r->KeepPartialModelOn();
  EXPECT_EQ(Polygons(r, bad, &errors), whole) << "the three surfaces that build stay whole";
  EXPECT_EQ(errors, 0);
  ASSERT_EQ(r->GetNumberOfOmissions(), 1);
  EXPECT_STREQ(r->GetOmissionKind(0), "surface");
  EXPECT_EQ(r->GetOmissionId(0), 3);
  vtkNew<vtkIdList> ids;
  r->GetOmissionCurveIds(0, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 1);
  EXPECT_EQ(ids->GetId(0), 9);
  const std::string message = r->GetOmissionMessage(0);
  EXPECT_EQ(message.rfind("surface 3 needs a symmetric pair", 0), 0u) << message;
  EXPECT_EQ(message.find("vtk"), std::string::npos) << message;
  EXPECT_EQ(message.find("CurveId"), std::string::npos) << message;
  vtkDataArray* omitted = r->GetModelOutput()->GetFieldData()->GetArray("OmittedCurveIds");
  ASSERT_NE(omitted, nullptr);
  EXPECT_EQ(omitted->GetNumberOfTuples(), 1);
  // the good scene again: no omission left from the last update
  EXPECT_EQ(Polygons(r, good, &errors), whole);
  EXPECT_EQ(r->GetNumberOfOmissions(), 0);
}

TEST(SceneReconstruction, KeepPartialModelLeavesOutAFailingPart)
{
  const std::string folder = Folder();
  monocle::WriteFileAtomically(
    folder + "/coffee.png", monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.png"));
  const std::string good = folder + "/coffee.monocle.json";
  monocle::WriteFileAtomically(good, monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.monocle.json"));
  // a part of one limb (the handle, begun): no generalized cylinder yet
  const std::string bad = folder + "/bad.monocle.json";
  monocle::WriteFileAtomically(bad,
    WithInserted(good, "\"curves\": [",
      R"({"id": 9, "label": "limb", "part": 1, "points": [[190, 300], [205, 330], [215, 360]]}, )"));
  monocle::WriteFileAtomically(bad, WithInserted(bad, "\"parts\": [", R"({"id": 1}, )"));
  vtkNew<vtkMonocleSceneReconstruction> r;
  r->KeepPartialModelOn();
  int errors = 0;
  const vtkIdType whole = Polygons(r, good, &errors);
  ASSERT_GT(whole, 0);
  EXPECT_EQ(Polygons(r, bad, &errors), whole) << "the cup stays";
  ASSERT_EQ(r->GetNumberOfOmissions(), 1);
  EXPECT_STREQ(r->GetOmissionKind(0), "part");
  EXPECT_EQ(r->GetOmissionId(0), 1);
  EXPECT_EQ(std::string(r->GetOmissionMessage(0)),
    "part 1 needs two limb edges (l) and one cross-section (c); it has 1 and 0");
  // nothing builds: the request fails, saying what each part needs
  const std::string none = folder + "/none.monocle.json";
  std::string text = monocle::ReadFile(bad);
  for (const char* from : { "\"cross-section\"" })
  {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from))
    {
      text.replace(at, std::string(from).size(), "\"unlabelled\"");
    }
  }
  monocle::WriteFileAtomically(none, text);
  EXPECT_EQ(Polygons(r, none, &errors), -1);
  EXPECT_GT(errors, 0);
  EXPECT_EQ(r->GetNumberOfOmissions(), 2);
}

TEST(SceneReconstruction, PlainMessagesNameNoClassesNorIndexLists)
{
  EXPECT_EQ(vtkMonocleSceneReconstruction::PlainMessage(
              "vtkMonocleSceneReconstruction: symmetry failed: vtkMonocleSymmetricSurfaces: "
              "surface 1 has 49 points of known depth, not three off one line: it needs "
              "symmetric curves whose partners are visible (curves 0 = CurveId 0, 1 = CurveId 1)"),
    "surface 1 needs one more symmetric pair: its known points lie on one line (select two "
    "mirror-image curves on its edge and press p)");
  EXPECT_EQ(
    vtkMonocleSceneReconstruction::PlainMessage("vtkMonocleX: something else"), "something else");
  EXPECT_EQ(vtkMonocleSceneReconstruction::PlainMessage(
              "vtkMonocleSceneReconstruction: /tmp/cup.autosave.monocle.json: nothing to "
              "reconstruct: no curve is labelled limb or cross-section (§4.1) and the scene has "
              "no surfaces (§4.2)"),
    "nothing to build yet: label two limb edges (l) and a cross-section (c) of a part, or pair "
    "mirror-image curves (p) and make a surface of them (s)");
}
