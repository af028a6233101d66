// SPDX-License-Identifier: BSD-3-Clause
// The camera (Filters/Camera/Core/Camera.h, issue 18): projection and back-projection in the one
// frame, the 35 mm equivalence, EXIF's FocalLengthIn35mmFilm from hand-built JPEG bytes, and the
// scene file's `camera` key (round trip, defaults, refusals).
#include "Camera.h"
#include "Scene.h"
#include "SceneErrors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
using monocle::testing::SceneErrorOf;

const char* Minimal = R"({"format": "monocle-scene", "version": 1,
  "photo": {"path": "p.png", "width": 600, "height": 400},
  "curves": [{"id": 0, "label": "limb", "seed": [10, 20]}]})";

std::string WithCamera(const std::string& camera)
{
  std::string s = Minimal;
  return s.insert(s.find(R"("curves")"), R"("camera": )" + camera + ", ");
}

/// A JPEG's first bytes with one APP1 Exif segment holding FocalLengthIn35mmFilm = mm.
std::string ExifJpeg(unsigned mm, bool little, unsigned type = 3)
{
  std::string tiff;
  const auto u16 = [&](unsigned v)
  {
    if (little)
    {
      tiff += char(v & 0xFF);
      tiff += char(v >> 8);
    }
    else
    {
      tiff += char(v >> 8);
      tiff += char(v & 0xFF);
    }
  };
  const auto u32 = [&](unsigned v)
  {
    if (little)
    {
      u16(v & 0xFFFF);
      u16(v >> 16);
    }
    else
    {
      u16(v >> 16);
      u16(v & 0xFFFF);
    }
  };
  tiff += little ? "II" : "MM";
  u16(42);
  u32(8); // IFD0 right after the header
  u16(1); // one entry: the Exif IFD pointer
  u16(0x8769);
  u16(4);
  u32(1);
  u32(26); // 8 + 2 + 12 + 4
  u32(0);  // no next IFD
  u16(2);  // Exif IFD: an unrelated tag, then FocalLengthIn35mmFilm
  u16(0x829A);
  u16(5);
  u32(1);
  u32(0);
  u16(0xA405);
  u16(type);
  u32(1);
  if (type == 3)
  {
    u16(mm);
    u16(0);
  }
  else
  {
    u32(mm);
  }
  u32(0);
  std::string app1 = std::string("Exif\0\0", 6) + tiff;
  const std::size_t length = app1.size() + 2;
  std::string jpeg = "\xFF\xD8";
  jpeg += "\xFF\xE0";
  jpeg += std::string("\x00\x04\x00\x00", 4); // an empty APP0 first, to be skipped
  jpeg += "\xFF\xE1";
  jpeg += char(length >> 8);
  jpeg += char(length & 0xFF);
  return jpeg + app1 + "\xFF\xDA";
}
} // namespace

TEST(Camera, OrthographicIsTodaysFrame)
{
  const monocle::Camera c;
  EXPECT_FALSE(c.IsPerspective());
  const auto p = c.Project({ 12.5, -3, 40 });
  EXPECT_EQ(p[0], 12.5);
  EXPECT_EQ(p[1], -3);
  const monocle::CameraRay r = c.BackProject({ 7, 8 });
  EXPECT_EQ(r.Origin[0], 7);
  EXPECT_EQ(r.Origin[1], 8);
  EXPECT_EQ(r.Direction[2], -1);
}

TEST(Camera, PerspectiveProjectsAndBackProjects)
{
  const monocle::Camera c = monocle::Camera::Perspective(1000, 320, 240);
  // the principal point is the image of the optical axis
  const auto centre = c.Project({ 0, 0, -5 });
  EXPECT_DOUBLE_EQ(centre[0], 320);
  EXPECT_DOUBLE_EQ(centre[1], 240);
  const std::array<double, 3> X{ 0.7, -1.3, -4 };
  const auto x = c.Project(X);
  EXPECT_DOUBLE_EQ(x[0], 320 + 1000 * 0.7 / 4);
  EXPECT_DOUBLE_EQ(x[1], 240 - 1000 * 1.3 / 4);
  // the ray through the image of X passes through X
  const monocle::CameraRay r = c.BackProject(x);
  const double t = std::sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2]);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(r.Origin[k] + t * r.Direction[k], X[k], 1e-12);
  }
  EXPECT_THROW(c.Project({ 0, 0, 1 }), monocle::CameraError);
  EXPECT_THROW(c.Project({ 0, 0, 0 }), monocle::CameraError);
  EXPECT_THROW(monocle::Camera::Perspective(0, 0, 0), monocle::CameraError);
  EXPECT_THROW(monocle::Camera::Perspective(NAN, 0, 0), monocle::CameraError);
  EXPECT_THROW(monocle::Camera::Perspective(100, INFINITY, 0), monocle::CameraError);
}

TEST(Camera, ThirtyFiveMillimetreEquivalent)
{
  // a 3 : 2 photo 3600 px wide is 100 px per film mm: a 50 mm lens is 5000 px
  EXPECT_NEAR(monocle::FocalLengthFrom35mm(50, 3600, 2400), 5000, 1e-9);
  EXPECT_NEAR(monocle::FocalLengthFrom35mm(50, 2400, 3600), 5000, 1e-9); // portrait
  EXPECT_NEAR(
    monocle::FocalLength35mmFrom(monocle::FocalLengthFrom35mm(24, 640, 480), 640, 480), 24, 1e-12);
  EXPECT_THROW(monocle::FocalLengthFrom35mm(0, 640, 480), monocle::CameraError);
  EXPECT_THROW(monocle::FocalLengthFrom35mm(50, 0, 480), monocle::CameraError);
}

TEST(Camera, ExifFocalLengthIn35mmFilm)
{
  EXPECT_EQ(monocle::ReadExifFocalLength35mm(ExifJpeg(28, true)), 28.0);
  EXPECT_EQ(monocle::ReadExifFocalLength35mm(ExifJpeg(85, false)), 85.0);
  EXPECT_EQ(monocle::ReadExifFocalLength35mm(ExifJpeg(50, true, 4)), 50.0);
  EXPECT_FALSE(monocle::ReadExifFocalLength35mm(ExifJpeg(0, true))); // 0: unknown
  EXPECT_FALSE(monocle::ReadExifFocalLength35mm("not a jpeg"));
  EXPECT_FALSE(monocle::ReadExifFocalLength35mm(""));
  // every truncation of a valid file is refused without reading past its end (ASan checks)
  const std::string whole = ExifJpeg(35, false);
  for (std::size_t n = 0; n + 1 < whole.size(); ++n)
  {
    const auto f = monocle::ReadExifFocalLength35mm(whole.substr(0, n));
    EXPECT_TRUE(!f || *f == 35.0) << n;
  }
  EXPECT_FALSE(monocle::ReadExifFocalLength35mmFile("/nonexistent/photo.jpg"));
}

TEST(Camera, SceneKeyRoundTripsAndResolves)
{
  // absent: orthographic, and nothing is written (every existing scene is unchanged)
  const monocle::Scene plain = monocle::ParseScene(Minimal);
  EXPECT_FALSE(plain.Camera.Perspective);
  EXPECT_EQ(monocle::WriteScene(plain).find("camera"), std::string::npos);
  EXPECT_FALSE(monocle::CameraFromScene(plain.Camera, 600, 400).IsPerspective());

  const monocle::Scene s = monocle::ParseScene(
    WithCamera(R"({"model": "perspective", "focalLength35mm": 35, "principalPoint": [310, 190]})"));
  ASSERT_TRUE(s.Camera.Perspective && *s.Camera.Perspective);
  EXPECT_EQ(*s.Camera.FocalLength35mm, 35);
  const std::string text = monocle::WriteScene(s);
  EXPECT_NE(text.find(R"("focalLength35mm": 35)"), std::string::npos) << text;
  EXPECT_EQ(monocle::WriteScene(monocle::ParseScene(text)), text);
  EXPECT_TRUE(monocle::ParseScene(text) == s);

  const monocle::Camera c = monocle::CameraFromScene(s.Camera, 600, 400);
  ASSERT_TRUE(c.IsPerspective());
  EXPECT_NEAR(
    c.FocalLength, 35 * std::hypot(600, 400) / monocle::FullFrameDiagonalMillimetres, 1e-9);
  EXPECT_EQ(c.PrincipalPoint[0], 310);
  EXPECT_EQ(c.PrincipalPoint[1], 399 - 190); // y down in the scene, up in the image frame

  const monocle::Scene px =
    monocle::ParseScene(WithCamera(R"({"model": "perspective", "focalLength": 812.5})"));
  const monocle::Camera d = monocle::CameraFromScene(px.Camera, 600, 400);
  EXPECT_EQ(d.FocalLength, 812.5);
  EXPECT_EQ(d.PrincipalPoint[0], 299.5); // the photo's centre
  EXPECT_EQ(d.PrincipalPoint[1], 199.5);
  const monocle::Scene ortho = monocle::ParseScene(WithCamera(R"({"model": "orthographic"})"));
  EXPECT_TRUE(ortho.Camera.Perspective && !*ortho.Camera.Perspective);
  EXPECT_NE(monocle::WriteScene(ortho).find(R"("model": "orthographic")"), std::string::npos);
  EXPECT_THROW(monocle::CameraFromScene(px.Camera, 0, 400), monocle::CameraError);
}

TEST(Camera, SceneKeyRefusesBadValues)
{
  const struct
  {
    const char* Camera;
    const char* Message;
  } cases[] = {
    { R"("perspective")", "camera: expected an object" },
    { R"({})", "camera.model: missing" },
    { R"({"model": "fisheye"})", "camera.model: expected \"orthographic\" or \"perspective\"" },
    { R"({"model": "perspective"})", "camera: a perspective camera needs exactly one" },
    { R"({"model": "perspective", "focalLength": 800, "focalLength35mm": 50})",
      "camera: a perspective camera needs exactly one" },
    { R"({"model": "perspective", "focalLength": -5})", "camera.focalLength: must be a number" },
    { R"({"model": "perspective", "focalLength": 0})", "camera.focalLength: must be a number" },
    { R"({"model": "perspective", "focalLength35mm": "50"})",
      "camera.focalLength35mm: expected a number" },
    { R"({"model": "perspective", "focalLength": 800, "principalPoint": [1]})",
      "camera.principalPoint: expected [x, y]" },
    { R"({"model": "orthographic", "focalLength": 800})",
      "camera.focalLength: only with \"model\": \"perspective\"" },
    { R"({"model": "perspective", "focal": 800})", "camera.focal: unknown key" },
  };
  for (const auto& c : cases)
  {
    const std::string message = SceneErrorOf(WithCamera(c.Camera));
    EXPECT_EQ(message.rfind(c.Message, 0), 0u) << c.Camera << " gave: " << message;
  }
}
