// SPDX-License-Identifier: BSD-3-Clause
// The glTF writer's photo camera (issue 18, Gltf.h): a viewer that renders the file through its
// camera sees every vertex where the photo shows it — the camera's view of a vertex, computed from
// the glTF numbers alone (the camera node's translation, yfov/aspectRatio or xmag/ymag, as a
// viewer does), equals Camera::Project's image position, mapped to the photo's pixels.
#include "Camera.h"
#include "Gltf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

namespace
{
using json = nlohmann::json;

// A tetrahedron-like mesh whose vertices are the given points.
monocle::TexturedMesh Mesh(const std::vector<std::array<double, 3>>& points)
{
  monocle::TexturedMesh mesh;
  for (const auto& p : points)
  {
    mesh.Positions.insert(mesh.Positions.end(), { float(p[0]), float(p[1]), float(p[2]) });
  }
  mesh.Triangles = { 0, 1, 2, 0, 2, 3 };
  return mesh;
}

// Where a glTF viewer shows a vertex, as the photo's pixel: the camera node's translation, its
// −Z view direction and +Y up, then the projection's normalised device coordinates in [−1, 1],
// mapped onto a photo of width × height pixels whose centre is the view's centre.
std::array<double, 2> Viewed(
  const json& file, const std::array<double, 3>& vertex, double width, double height)
{
  const json& node = file["nodes"][1];
  const json& camera = file["cameras"][node["camera"].get<int>()];
  double t[3] = { 0, 0, 0 };
  if (node.contains("translation"))
  {
    for (int k = 0; k < 3; ++k)
    {
      t[k] = node["translation"][k].get<double>();
    }
  }
  const double x = vertex[0] - t[0], y = vertex[1] - t[1], z = vertex[2] - t[2];
  double ndcX, ndcY;
  if (camera["type"] == "perspective")
  {
    const double yfov = camera["perspective"]["yfov"].get<double>();
    const double aspect = camera["perspective"]["aspectRatio"].get<double>();
    ndcY = y / (-z * std::tan(0.5 * yfov));
    ndcX = x / (-z * std::tan(0.5 * yfov) * aspect);
  }
  else
  {
    ndcX = x / camera["orthographic"]["xmag"].get<double>();
    ndcY = y / camera["orthographic"]["ymag"].get<double>();
  }
  // the view's centre is the photo's centre, (width − 1) / 2 in pixel indices
  return { 0.5 * (width - 1) + 0.5 * width * ndcX, 0.5 * (height - 1) + 0.5 * height * ndcY };
}
} // namespace

TEST(Gltf, PerspectiveCameraShowsThePhotosView)
{
  const double width = 640, height = 480, f = 700;
  const monocle::Camera camera =
    monocle::Camera::Perspective(f, 0.5 * (width - 1), 0.5 * (height - 1));
  const std::vector<std::array<double, 3>> points = { { -120, 80, -690 }, { 150, -60, -720 },
    { 30, 140, -650 }, { -40, -130, -760 } };
  monocle::GltfCamera photo;
  photo.Perspective = true;
  photo.FocalLength = f;
  photo.Width = width;
  photo.Height = height;
  const json file = json::parse(monocle::WriteGltf(Mesh(points), "", "m", &photo));
  ASSERT_EQ(file["scenes"][0]["nodes"].size(), 2u);
  EXPECT_EQ(file["nodes"][1]["name"], "photo camera");
  EXPECT_FALSE(file["nodes"][1].contains("translation")); // the camera centre is the origin
  const json& p = file["cameras"][0]["perspective"];
  EXPECT_GT(p["znear"].get<double>(), 0);
  EXPECT_LT(p["znear"].get<double>(), 650); // nearer than the nearest vertex
  EXPECT_GT(p["zfar"].get<double>(), 760);  // farther than the farthest
  for (const auto& v : points)
  {
    const auto expected = camera.Project(v);
    const auto seen = Viewed(file, v, width, height);
    EXPECT_NEAR(seen[0], expected[0], 1e-3) << v[0];
    EXPECT_NEAR(seen[1], expected[1], 1e-3) << v[1];
  }
}

TEST(Gltf, OrthographicCameraShowsThePhotosView)
{
  const double width = 600, height = 400;
  const std::vector<std::array<double, 3>> points = { { 100, 50, 30 }, { 500, 120, -40 },
    { 320, 380, 10 }, { 20, 300, 0 } };
  monocle::GltfCamera photo;
  photo.Width = width;
  photo.Height = height;
  photo.CentreX = 0.5 * (width - 1);
  photo.CentreY = 0.5 * (height - 1);
  const json file = json::parse(monocle::WriteGltf(Mesh(points), "", "m", &photo));
  ASSERT_EQ(file["cameras"][0]["type"], "orthographic");
  const double cameraZ = file["nodes"][1]["translation"][2].get<double>();
  const json& o = file["cameras"][0]["orthographic"];
  // every vertex lies between the near and far planes
  EXPECT_LT(o["znear"].get<double>(), cameraZ - 30);
  EXPECT_GT(o["zfar"].get<double>(), cameraZ + 40);
  for (const auto& v : points)
  {
    const auto expected = monocle::Camera::Orthographic().Project(v);
    const auto seen = Viewed(file, v, width, height);
    EXPECT_NEAR(seen[0], expected[0], 1e-3);
    EXPECT_NEAR(seen[1], expected[1], 1e-3);
  }
}

TEST(Gltf, NoCameraUnlessGivenAndBadCamerasRefused)
{
  const monocle::TexturedMesh mesh =
    Mesh({ { 0, 0, -5 }, { 1, 0, -5 }, { 0, 1, -5 }, { 1, 1, -6 } });
  const json plain = json::parse(monocle::WriteGltf(mesh, "", "m"));
  EXPECT_FALSE(plain.contains("cameras"));
  EXPECT_EQ(plain["nodes"].size(), 1u);
  monocle::GltfCamera bad;
  bad.Perspective = true;
  bad.Width = 100;
  bad.Height = 100; // no focal length
  EXPECT_THROW(monocle::WriteGltf(mesh, "", "m", &bad), std::invalid_argument);
  bad.FocalLength = 50;
  bad.Height = std::nan("");
  EXPECT_THROW(monocle::WriteGltf(mesh, "", "m", &bad), std::invalid_argument);
  bad.Height = 100;
  EXPECT_NO_THROW(monocle::WriteGltf(mesh, "", "m", &bad));
}
