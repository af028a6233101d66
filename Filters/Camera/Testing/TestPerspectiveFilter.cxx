// SPDX-License-Identifier: BSD-3-Clause
// vtkMonocleGeneralizedCylinder under a perspective camera (issue 18): the cup of the perspective
// truth harness (Filters/Camera/Testing/PerspectiveTruth.h) through vtkMonocleNurbsFit and the
// filter with Camera = perspective comes back with the true tilt, texture coordinates projected
// through the camera; the orthographic default is unchanged; bad camera settings fail clearly; the
// glTF export carries the photo's camera.
#include "vtkMonocleGeneralizedCylinder.h"

#include "FailedUpdate.h"
#include "LabelledCurves.h"
#include "vtkMonocleGLTFWriter.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSymmetricSurfaces.h"

#include "FileIO.h"

#include "Labels.h"
#include "PerspectiveTruth.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using namespace monocle::testing;

struct CupPipeline : LabelledCurves
{
  vtkNew<vtkMonocleNurbsFit> Fit;
  vtkNew<vtkMonocleGeneralizedCylinder> Cylinder;
  vtkNew<vtkImageData> Photo;
  monocle::Camera Camera;
  Truth Cup;

  explicit CupPipeline(double mm)
    : Camera(LensCamera(mm))
    , Cup(TruthScene(true, LensCamera(mm).FocalLength))
  {
    const RevolutionImage image = ProjectRevolution(this->Camera, this->Cup.Start,
      this->Cup.Direction, this->Cup.Radius, this->Cup.Slope, this->Cup.Length);
    this->Add(image.Limb1, false, monocle::LimbEdge);
    this->Add(image.Limb2, false, monocle::LimbEdge);
    this->Add(image.Rim, true, monocle::CrossSection);
    this->Add(image.Base, false, monocle::CrossSection);
    this->Fit->SetInputData(this->Curves);
    this->Fit->SetTolerance(0.01);
    this->Photo->SetDimensions(Width, Height, 1);
    this->Photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    this->Cylinder->SetInputConnection(this->Fit->GetOutputPort(0));
    this->Cylinder->SetInputData(1, this->Photo);
  }

  void Add(const std::vector<double>& xy, bool closed, int label)
  {
    this->AddCurve(xy, closed, label, 0);
  }
};

std::string ErrorOf(vtkMonocleGeneralizedCylinder* cylinder)
{
  return monocle::testing::FailedUpdateError(cylinder);
}
} // namespace

TEST(PerspectiveFilter, CupThroughAPerspectiveCamera)
{
  for (double mm : { 24.0, 50.0 })
  {
    CupPipeline p(mm);
    p.Cylinder->SetCameraToPerspective();
    p.Cylinder->SetFocalLength(p.Camera.FocalLength); // principal point: the photo's centre
    p.Cylinder->Update();
    vtkPolyData* out = p.Cylinder->GetOutput();
    ASSERT_GT(out->GetNumberOfPoints(), 0);
    const double trueTilt = std::acos(std::fabs(p.Cup.Direction[2])) * 180 / M_PI;
    const double tilt = out->GetFieldData()->GetArray("Tilt")->GetComponent(0, 0);
    EXPECT_NEAR(tilt, trueTilt, 1.0) << mm;
    // texture coordinates: every vertex's projection through the camera, in the photo's
    // [0, 1]² (pixel centres at (i + 0.5) / n)
    vtkDataArray* uv = out->GetPointData()->GetTCoords();
    ASSERT_NE(uv, nullptr);
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      const auto image = p.Camera.Project({ x[0], x[1], x[2] });
      worst = std::max(worst,
        std::hypot(uv->GetComponent(i, 0) * Width - 0.5 - image[0],
          uv->GetComponent(i, 1) * Height - 0.5 - image[1]));
    }
    EXPECT_LT(worst, 1e-3) << "pixels";
    // and not the orthographic lookup: the model lies at depth about −f, far from z = 0
    double x[3];
    out->GetPoint(0, x);
    EXPECT_LT(x[2], -0.5 * p.Camera.FocalLength);
  }
}

TEST(PerspectiveFilter, OrthographicIsTheDefaultAndUnchanged)
{
  CupPipeline a(35), b(35);
  EXPECT_EQ(a.Cylinder->GetCamera(), vtkMonocleGeneralizedCylinder::ORTHOGRAPHIC);
  b.Cylinder->SetCameraToPerspective();
  b.Cylinder->SetFocalLength(1234); // ignored once orthographic again
  b.Cylinder->SetCameraToOrthographic();
  a.Cylinder->Update();
  b.Cylinder->Update();
  vtkPolyData* pa = a.Cylinder->GetOutput();
  vtkPolyData* pb = b.Cylinder->GetOutput();
  ASSERT_GT(pa->GetNumberOfPoints(), 0);
  ASSERT_EQ(pa->GetNumberOfPoints(), pb->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pa->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    pa->GetPoint(i, x);
    pb->GetPoint(i, y);
    ASSERT_EQ(x[0], y[0]);
    ASSERT_EQ(x[1], y[1]);
    ASSERT_EQ(x[2], y[2]);
    // orthographic texture: the vertex's own x, y
    EXPECT_NEAR(pa->GetPointData()->GetTCoords()->GetComponent(i, 0) * Width - 0.5, x[0], 1e-3);
  }
}

TEST(PerspectiveFilter, BadCamerasFailClearly)
{
  {
    CupPipeline p(35);
    p.Cylinder->SetCameraToPerspective(); // no focal length
    EXPECT_NE(ErrorOf(p.Cylinder).find("focal length"), std::string::npos);
  }
  {
    CupPipeline p(35);
    p.Cylinder->SetCameraToPerspective();
    p.Cylinder->SetFocalLength(800);
    p.Cylinder->SetInputData(1, nullptr);
    p.Cylinder->RemoveAllInputConnections(1);
    EXPECT_NE(ErrorOf(p.Cylinder).find("PrincipalPoint"), std::string::npos);
  }
  {
    CupPipeline p(35);
    p.Cylinder->SetCameraToPerspective();
    p.Cylinder->SetFocalLength(800);
    p.Cylinder->SetFlipDepth(true);
    EXPECT_NE(ErrorOf(p.Cylinder).find("FlipDepth"), std::string::npos);
  }
  {
    CupPipeline p(35);
    p.Cylinder->SetCameraToPerspective();
    p.Cylinder->SetFocalLength(800);
    p.Cylinder->AddAttachment(0, 0);
    EXPECT_NE(
      ErrorOf(p.Cylinder).find("Attachments under a perspective camera"), std::string::npos);
  }
}

TEST(PerspectiveFilter, SceneReaderPassesTheCameraOn)
{
  char pattern[] = "/tmp/monocle-perspective-XXXXXX";
  const char* made = ::mkdtemp(pattern);
  ASSERT_NE(made, nullptr);
  const std::string folder = made;
  const std::string photo = monocle::ReadFile(MONOCLE_DATA_DIR "/coffee.png");
  monocle::WriteFileAtomically(folder + "/coffee.png", photo);
  const auto configure = [&](const std::string& camera, vtkMonocleGeneralizedCylinder* cylinder)
  {
    const std::string path = folder + "/scene.monocle.json";
    monocle::WriteFileAtomically(path,
      R"({"format": "monocle-scene", "version": 1, "photo": {"path": "coffee.png"}, )" + camera +
        R"("curves": [{"id": 0, "label": "limb", "points": [[10, 10], [50, 60]]}]})");
    vtkNew<vtkMonocleSceneReader> reader;
    reader->SetFileName(path.c_str());
    return reader->ConfigureGeneralizedCylinder(cylinder);
  };
  vtkNew<vtkMonocleGeneralizedCylinder> plain, perspective;
  ASSERT_TRUE(configure("", plain));
  EXPECT_EQ(plain->GetCamera(), vtkMonocleGeneralizedCylinder::ORTHOGRAPHIC);
  ASSERT_TRUE(configure(
    R"("camera": {"model": "perspective", "focalLength": 700, "principalPoint": [310, 190]}, )",
    perspective));
  EXPECT_EQ(perspective->GetCamera(), vtkMonocleGeneralizedCylinder::PERSPECTIVE);
  EXPECT_EQ(perspective->GetFocalLength(), 700);
  EXPECT_EQ(perspective->GetPrincipalPoint()[0], 310);
  EXPECT_EQ(perspective->GetPrincipalPoint()[1], 399 - 190); // the coffee photo is 400 high

  // the symmetric surfaces take the same camera (§4.2 under perspective)
  const std::string path = folder + "/scene.monocle.json";
  vtkNew<vtkMonocleSceneReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMonocleSymmetricSurfaces> symmetric;
  ASSERT_TRUE(reader->ConfigureSymmetricSurfaces(symmetric));
  EXPECT_EQ(symmetric->GetCamera(), vtkMonocleSymmetricSurfaces::PERSPECTIVE);
  EXPECT_EQ(symmetric->GetFocalLength(), 700);
  EXPECT_EQ(symmetric->GetPrincipalPoint()[0], 310);
  EXPECT_EQ(symmetric->GetPrincipalPoint()[1], 399 - 190);
  vtkNew<vtkMonocleSymmetricSurfaces> orthographic;
  ASSERT_TRUE(configure("", plain));
  vtkNew<vtkMonocleSceneReader> plainReader;
  plainReader->SetFileName(path.c_str());
  ASSERT_TRUE(plainReader->ConfigureSymmetricSurfaces(orthographic));
  EXPECT_EQ(orthographic->GetCamera(), vtkMonocleSymmetricSurfaces::ORTHOGRAPHIC);
}

// The photo's camera reaches the glTF file (issue 18: "the exports carry the camera"): the
// cylinder gives its model a PhotoCamera field array, and vtkMonocleGLTFWriter turns it into the
// file's "photo camera" (whose view is the photo's: Core.Gltf checks the projection) — the
// perspective yfov from the focal length, the orthographic one over the photo's centre; with
// WriteCamera off the file has none.
TEST(PerspectiveFilter, GltfCarriesThePhotoCamera)
{
  char pattern[] = "/tmp/monocle-gltf-camera-XXXXXX";
  const char* made = ::mkdtemp(pattern);
  ASSERT_NE(made, nullptr);
  const std::string file = std::string(made) + "/cup.gltf";
  const auto number = [](const std::string& text, const std::string& key)
  {
    const auto at = text.find("\"" + key + "\":");
    return at == std::string::npos ? std::nan("") : std::atof(text.c_str() + at + key.size() + 3);
  };
  for (const bool perspective : { true, false })
  {
    CupPipeline p(35);
    if (perspective)
    {
      p.Cylinder->SetCameraToPerspective();
      p.Cylinder->SetFocalLength(p.Camera.FocalLength);
    }
    p.Cylinder->Update();
    vtkDataArray* photoCamera = p.Cylinder->GetOutput()->GetFieldData()->GetArray("PhotoCamera");
    ASSERT_NE(photoCamera, nullptr);
    ASSERT_EQ(photoCamera->GetNumberOfComponents(), 6);
    EXPECT_EQ(photoCamera->GetComponent(0, 0), perspective ? 1 : 0);
    EXPECT_EQ(photoCamera->GetComponent(0, 4), Width);
    EXPECT_EQ(photoCamera->GetComponent(0, 5), Height);
    vtkNew<vtkMonocleGLTFWriter> writer;
    writer->SetInputConnection(p.Cylinder->GetOutputPort());
    writer->SetFileName(file.c_str());
    ASSERT_EQ(writer->Write(), 1);
    const std::string text = monocle::ReadFile(file);
    EXPECT_NE(text.find("\"photo camera\""), std::string::npos);
    if (perspective)
    {
      EXPECT_NEAR(number(text, "yfov"), 2 * std::atan(Height / (2 * p.Camera.FocalLength)), 1e-9);
      EXPECT_NEAR(number(text, "aspectRatio"), double(Width) / Height, 1e-12);
      EXPECT_EQ(text.find("\"translation\""), std::string::npos);
    }
    else
    {
      EXPECT_NEAR(number(text, "xmag"), 0.5 * Width, 1e-12);
      EXPECT_NEAR(number(text, "ymag"), 0.5 * Height, 1e-12);
      const auto at = text.find("\"translation\":");
      ASSERT_NE(at, std::string::npos);
      EXPECT_NEAR(std::atof(text.c_str() + text.find('[', at) + 1), 0.5 * (Width - 1), 1e-9);
    }
    writer->WriteCameraOff();
    ASSERT_EQ(writer->Write(), 1);
    EXPECT_EQ(monocle::ReadFile(file).find("\"cameras\""), std::string::npos);
  }
}
