// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleSceneReconstruction, the headless chain from a scene file: saliency reused until
// the photo changes, the thread count, partial models that leave out a failing surface or part,
// and plain messages.
#include "FileIO.h"
#include "PaperSettings.h"
#include "Scene.h"
#include "TestSceneFiltersHelpers.h"
#include "vtkCallbackCommand.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMonocleEdgeTracer.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneCurves.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReconstruction.h"
#include "vtkMonocleSceneWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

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
