// SPDX-License-Identifier: BSD-3-Clause
// The bad-input matrix (docs/RELIABILITY.md): named cases across the pipeline — photo files,
// clicks, curves, labels, part graphs, scene files, caps — each run through the public VTK API
// (vtkMonocleSceneReconstruction, the whole pipeline, unless the case is about one filter) and
// checked for its specific, clear error and for empty outputs (never stale or partial). The
// test prints the matrix with the messages as Markdown (the table in docs/RELIABILITY.md).
#include "FileIO.h"

#include "vtkMonocleGeneralizedCylinder.h"
#include "vtkMonocleNurbsFit.h"
#include "vtkMonocleSaliency.h"
#include "vtkMonocleSceneReconstruction.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkJPEGWriter.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
std::string Folder()
{
  char pattern[] = "/tmp/monocle-bad-input-XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  return dir ? dir : "/tmp";
}

struct Outcome
{
  bool Ok = false;
  std::string Errors, Warnings;
  vtkIdType ModelPoints = -1, PhotoPoints = -1;
};

// errors of `algorithm` collected (not printed); the executive's repeat of them ignored
struct Errors
{
  std::string Text, Warnings;
  explicit Errors(vtkAlgorithm* algorithm)
  {
    vtkNew<vtkCallbackCommand> collect; // errors to Text, warnings to Warnings, one per line
    collect->SetClientData(this);
    collect->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* data)
      {
        auto* e = static_cast<Errors*>(self);
        std::string& text = event == vtkCommand::ErrorEvent ? e->Text : e->Warnings;
        text += (text.empty() ? "" : "\n") +
          vtkMonocleSceneReconstruction::ReadableMessage(static_cast<const char*>(data));
      });
    algorithm->AddObserver(vtkCommand::ErrorEvent, collect);
    algorithm->AddObserver(vtkCommand::WarningEvent, collect);
    vtkNew<vtkCallbackCommand> ignore;
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  }
};

// the whole pipeline on a scene file, twice in one object: a good scene first, so that an
// output left over from it would show as stale
Outcome Reconstruct(const std::string& good, const std::string& bad)
{
  vtkNew<vtkMonocleSceneReconstruction> r;
  Errors errors(r);
  if (!good.empty())
  {
    r->SetFileName(good.c_str());
    r->Update();
    EXPECT_TRUE(errors.Text.empty()) << errors.Text;
    EXPECT_GT(r->GetModelOutput()->GetNumberOfPoints(), 0);
    errors.Text.clear();
  }
  r->SetFileName(bad.c_str());
  r->Modified();
  Outcome o;
  o.Ok = r->GetExecutive()->Update() == 1 && errors.Text.empty();
  o.Errors = errors.Text;
  o.Warnings = errors.Warnings;
  o.ModelPoints = r->GetModelOutput()->GetNumberOfPoints();
  o.PhotoPoints = r->GetPhotoOutput()->GetNumberOfPoints();
  return o;
}

vtkSmartPointer<vtkImageData> Image(int w, int h, int components, int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(type, components);
  // a bright disc on a dark ground: an edge to trace
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double r = std::hypot(x - 0.5 * w, y - 0.5 * h);
      for (int c = 0; c < components; ++c)
      {
        image->SetScalarComponentFromDouble(
          x, y, 0, c, r < 0.3 * std::min(w, h) ? (type == VTK_UNSIGNED_SHORT ? 60000 : 230) : 20);
      }
    }
  }
  return image;
}

void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(image);
  w->Write();
}

// a limb pair and an elliptic cross-section of a cylinder in a 200 × 160 photo (scene frame)
std::string CylinderCurves()
{
  std::ostringstream s;
  s << R"({"id": 0, "label": "limb", "points": [[60, 40], [60, 140]]},
    {"id": 1, "label": "limb", "points": [[140, 40], [140, 140]]},
    {"id": 2, "label": "cross-section", "closed": true, "points": [)";
  for (int i = 0; i < 36; ++i)
  {
    const double t = 2 * 3.14159265358979 * i / 36;
    s << (i ? ", " : "") << "[" << 100 + 40 * std::cos(t) << ", " << 40 + 12 * std::sin(t) << "]";
  }
  s << "]}";
  return s.str();
}

std::string SceneText(const std::string& photo, const std::string& curves,
  const std::string& extra = "", const std::string& size = R"(, "width": 200, "height": 160)")
{
  return R"({"format": "monocle-scene", "version": 1, "photo": {"path": ")" + photo + "\"" + size +
    "}, \"curves\": [" + curves + "]" + extra + "}";
}

struct Case
{
  const char* Name;
  // a part of the error that says what is wrong; "" for a case the pipeline accepts, and
  // "warning:TEXT" for one it accepts with a warning saying TEXT
  const char* Expected;
  std::function<Outcome(const std::string& folder, const std::string& good)> Run;
};

std::string Write(const std::string& folder, const std::string& name, const std::string& text)
{
  const std::string path = folder + "/" + name;
  monocle::WriteFileAtomically(path, text, false);
  return path;
}

// a scene on photo.png (the disc photo) with these curves
std::function<Outcome(const std::string&, const std::string&)> SceneCase(const std::string& curves,
  const std::string& extra = "", const std::string& photo = "photo.png",
  const std::string& size = R"(, "width": 200, "height": 160)")
{
  return [=](const std::string& folder, const std::string& good)
  {
    return Reconstruct(
      good, Write(folder, "case.monocle.json", SceneText(photo, curves, extra, size)));
  };
}

std::function<Outcome(const std::string&, const std::string&)> FileCase(const std::string& text)
{
  return [=](const std::string& folder, const std::string& good)
  { return Reconstruct(good, Write(folder, "case.monocle.json", text)); };
}

// a filter on its own: errors and whether its output 0 is empty
Outcome Filter(vtkAlgorithm* filter)
{
  Errors errors(filter);
  Outcome o;
  o.Ok = filter->GetExecutive()->Update() == 1 && errors.Text.empty();
  o.Errors = errors.Text;
  o.Warnings = errors.Warnings;
  vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  o.ModelPoints = out ? out->GetNumberOfPoints() : -1;
  o.PhotoPoints = 0;
  return o;
}

vtkSmartPointer<vtkPolyData> Polyline(const std::vector<std::array<double, 2>>& points)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(vtkIdType(points.size()));
  for (const auto& q : points)
  {
    lines->InsertCellPoint(p->InsertNextPoint(q[0], q[1], 0));
  }
  data->SetPoints(p);
  data->SetLines(lines);
  return data;
}

// The matrix's rows on photo files and the saliency filter (the good photo's bytes `png`, a
// click on the disc's rim `clickOnDisc`)
std::vector<Case> PhotoCases(const std::string& png, const std::string& clickOnDisc)
{
  return {
    // ---------------------------------------------------------------- photo files
    { "photo: empty file (0 bytes)", "photo.path",
      [&](const std::string& f, const std::string& g)
      {
        Write(f, "empty.png", "");
        return SceneCase(CylinderCurves(), "", "empty.png")(f, g);
      } },
    { "photo: truncated PNG", "photo.path",
      [&](const std::string& f, const std::string& g)
      {
        Write(f, "truncated.png", png.substr(0, png.size() / 2));
        return SceneCase(CylinderCurves(), "", "truncated.png")(f, g);
      } },
    { "photo: truncated JPEG", "photo.path",
      [&](const std::string& f, const std::string& g)
      {
        vtkNew<vtkJPEGWriter> w;
        w->SetFileName((f + "/whole.jpg").c_str());
        w->SetInputData(Image(200, 160, 3, VTK_UNSIGNED_CHAR));
        w->Write();
        const std::string jpeg = monocle::ReadFile(f + "/whole.jpg");
        Write(f, "truncated.jpg", jpeg.substr(0, jpeg.size() / 3));
        return SceneCase(CylinderCurves(), "", "truncated.jpg")(f, g);
      } },
    { "photo: not an image (text named .png)", "photo.path",
      [&](const std::string& f, const std::string& g)
      {
        Write(f, "text.png", "this is not a PNG file\n");
        return SceneCase(CylinderCurves(), "", "text.png")(f, g);
      } },
    { "photo: missing file", "photo.path", SceneCase(CylinderCurves(), "", "absent.png") },
    { "photo: changed since the scene (SHA-256)", "photo.sha256",
      SceneCase(CylinderCurves(), "", "photo.png",
        R"(, "sha256": "0000000000000000000000000000000000000000000000000000000000000000")") },
    { "photo: other size than the scene says", "photo.width, photo.height",
      SceneCase(CylinderCurves(), "", "photo.png", R"(, "width": 640, "height": 480)") },
    { "photo: 1 x 1 pixel, a click to trace", "is outside the 1 × 1 photo",
      [&](const std::string& f, const std::string& g)
      {
        WritePNG(Image(1, 1, 1, VTK_UNSIGNED_CHAR), f + "/one.png");
        return SceneCase(clickOnDisc, "", "one.png", R"(, "width": 1, "height": 1)")(f, g);
      } },
    { "photo: over the pixel cap (8200 x 8200 > 2^26)", "MaximumNumberOfPixels",
      [&](const std::string& f, const std::string& g)
      {
        WritePNG(Image(8200, 8200, 1, VTK_UNSIGNED_CHAR), f + "/huge.png");
        return SceneCase(R"({"id": 0, "seed": [4100, 1500]})", "", "huge.png",
          R"(, "width": 8200, "height": 8200)")(f, g);
      } },
    { "photo: 16-bit grey PNG", "",
      [&](const std::string& f, const std::string& g)
      {
        WritePNG(Image(200, 160, 1, VTK_UNSIGNED_SHORT), f + "/deep.png");
        return SceneCase(CylinderCurves() + R"(, {"id": 3, "seed": [100, 32]})", "", "deep.png")(
          f, g);
      } },
    { "photo: RGBA PNG (alpha ignored)", "",
      [&](const std::string& f, const std::string& g)
      {
        WritePNG(Image(200, 160, 4, VTK_UNSIGNED_CHAR), f + "/rgba.png");
        return SceneCase(CylinderCurves() + R"(, {"id": 3, "seed": [100, 32]})", "", "rgba.png")(
          f, g);
      } },
    { "saliency: NaN and Inf pixels (float image)", "warning:2 NaN/Inf pixels were replaced by 0",
      [&](const std::string&, const std::string&)
      {
        auto image = Image(64, 64, 1, VTK_FLOAT);
        image->SetScalarComponentFromDouble(3, 3, 0, 0, std::numeric_limits<double>::quiet_NaN());
        image->SetScalarComponentFromDouble(9, 3, 0, 0, std::numeric_limits<double>::infinity());
        vtkNew<vtkMonocleSaliency> s;
        s->SetInputData(image);
        return Filter(s);
      } },
    { "saliency: empty image (0 pixels)", "empty",
      [&](const std::string&, const std::string&)
      {
        vtkNew<vtkImageData> image;
        vtkNew<vtkMonocleSaliency> s;
        s->SetInputData(image);
        return Filter(s);
      } },
  };
}

// The matrix's rows on clicks, curves and the labels of §4.1 and §4.2
std::vector<Case> CurveAndLabelCases()
{
  return {
    // ---------------------------------------------------------------- clicks
    { "click: outside the photo", "curves[0].seed", SceneCase(R"({"id": 0, "seed": [500, 20]})") },
    { "click: far from any edge", "no salient edge within",
      SceneCase(R"({"id": 0, "seed": [8, 8]})") },
    { "click: two clicks on one edge", "were clicked on the same edge",
      SceneCase(R"({"id": 0, "seed": [100, 32]}, {"id": 1, "seed": [100, 128]})") },
    // ---------------------------------------------------------------- curves
    { "curve: one point", "curves[0].points",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[1, 1]]})") },
    { "curve: all points identical", "two distinct points",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[50, 50], [50, 50], [50, 50]]},
        {"id": 1, "label": "limb", "points": [[140, 40], [140, 140]]},
        {"id": 2, "label": "cross-section", "points": [[60, 40], [100, 30], [140, 40], [100, 52], [61, 41]]})") },
    { "curve: fewer points than the order (fit only)", "",
      [&](const std::string&, const std::string&)
      {
        vtkNew<vtkMonocleNurbsFit> fit; // order 3 on two points: the order is lowered to 2
        fit->SetInputData(Polyline({ { 0, 0 }, { 10, 5 } }));
        return Filter(fit);
      } },
    { "curve: NaN coordinate (fit, the curve dropped)", "warning:chain point 1 is not finite",
      [&](const std::string&, const std::string&)
      {
        vtkNew<vtkMonocleNurbsFit> fit;
        fit->SetInputData(
          Polyline({ { 0, 0 }, { std::numeric_limits<double>::quiet_NaN(), 5 }, { 9, 9 } }));
        return Filter(fit);
      } },
    { "curve: over the points cap (10^6 + 1 points)", "curves[0].points",
      [&](const std::string& f, const std::string& g)
      {
        std::string points;
        points.reserve(9000000);
        for (int i = 0; i <= 1000000; ++i)
        {
          points += i ? ",[1,2]" : "[1,2]";
        }
        return SceneCase(R"({"id": 0, "points": [)" + points + "]}")(f, g);
      } },
    // ---------------------------------------------------------------- §4.1 labels
    { "cylinder: collinear cross-section", "ellipse",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[60, 40], [60, 140]]},
        {"id": 1, "label": "limb", "points": [[140, 40], [140, 140]]},
        {"id": 2, "label": "cross-section", "points": [[60, 40], [80, 40], [100, 40], [120, 40], [140, 40], [150, 40]]})") },
    { "cylinder: self-intersecting cross-section (figure eight)", "",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[60, 40], [60, 140]]},
        {"id": 1, "label": "limb", "points": [[140, 40], [140, 140]]},
        {"id": 2, "label": "cross-section", "closed": true, "points": [[60, 40], [80, 30], [120, 50], [140, 40], [120, 30], [80, 50]]})") },
    { "cylinder: limb edges that never overlap", "symmetry",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[20, 10], [40, 10]]},
        {"id": 1, "label": "limb", "points": [[150, 150], [190, 150]]},
        {"id": 2, "label": "cross-section", "closed": true, "points": [[60, 40], [100, 28], [140, 40], [100, 52]]})") },
    { "cylinder: a part with one limb edge", "limb",
      SceneCase(R"({"id": 0, "label": "limb", "points": [[60, 40], [60, 140]]},
        {"id": 2, "label": "cross-section", "closed": true, "points": [[60, 40], [100, 28], [140, 40], [100, 52]]})") },
    { "cylinder: three limb edges in a part", "limb",
      SceneCase(
        CylinderCurves() + R"(, {"id": 3, "label": "limb", "points": [[100, 40], [100, 140]]})") },
    { "cylinder: cyclic part graph", "cycle",
      SceneCase(
        CylinderCurves(), R"(, "parts": [{"id": 0, "parent": 1}, {"id": 1, "parent": 0}])") },
    // ---------------------------------------------------------------- §4.2 labels
    { "symmetry: a pair with no correspondences (parallel to the direction)",
      "do not cross its partner",
      SceneCase(R"({"id": 0, "label": "symmetric", "partner": 1, "points": [[20, 20], [60, 20]]},
        {"id": 1, "label": "symmetric", "partner": 0, "points": [[120, 100], [160, 100]]})",
        R"(, "symmetry": {"direction": [1, 0]}, "surfaces": [{"id": 0, "curves": [0, 1]}])") },
    { "symmetry: a surface with < 3 points of known depth", "depth",
      SceneCase(R"({"id": 0, "label": "symmetric", "partner": 1, "points": [[20, 20], [20, 60]]},
        {"id": 1, "label": "symmetric", "partner": 0, "points": [[120, 20], [120, 60]]},
        {"id": 2, "label": "surface", "points": [[40, 100], [60, 140], [80, 100]]})",
        R"(, "symmetry": {"direction": [1, 0]}, "surfaces": [{"id": 0, "curves": [2]}])") },
    { "symmetry: partner not labelled symmetric", "partner",
      SceneCase(R"({"id": 0, "label": "symmetric", "partner": 1, "points": [[20, 20], [20, 60]]},
        {"id": 1, "label": "limb", "points": [[120, 20], [120, 60]]})") },
  };
}

// The matrix's rows on scene files
std::vector<Case> SceneFileCases()
{
  return {
    // ---------------------------------------------------------------- scene files
    { "scene: not JSON", "not JSON", FileCase("{ this is not json") },
    { "scene: truncated", "not JSON",
      [&](const std::string& f, const std::string& g)
      {
        const std::string text = SceneText("photo.png", CylinderCurves());
        return Reconstruct(g, Write(f, "case.monocle.json", text.substr(0, text.size() / 2)));
      } },
    { "scene: empty file", "not JSON", FileCase("") },
    { "scene: wrong version", "version",
      FileCase(
        R"({"format": "monocle-scene", "version": 2, "photo": {"path": "photo.png"}, "curves": []})") },
    { "scene: wrong format", "format",
      FileCase(
        R"({"format": "other", "version": 1, "photo": {"path": "photo.png"}, "curves": []})") },
    { "scene: unknown key (a typo)", "curvse",
      FileCase(
        R"({"format": "monocle-scene", "version": 1, "photo": {"path": "photo.png"}, "curves": [], "curvse": []})") },
    { "scene: number too large for a double", "number",
      SceneCase(R"({"id": 0, "seed": [1e999, 5]})") },
    { "scene: over 64 MiB", "is larger than 67108864 bytes",
      [&](const std::string& f, const std::string& g)
      {
        std::string text = SceneText("photo.png", CylinderCurves());
        text.insert(text.size() - 1, std::string(std::size_t(65) << 20, ' '));
        return Reconstruct(g, Write(f, "case.monocle.json", text));
      } },
    { "scene: over the curves cap (10 001 curves)", "curves",
      [&](const std::string& f, const std::string& g)
      {
        std::string curves;
        for (int i = 0; i <= 10000; ++i)
        {
          curves += (i ? "," : "") + std::string(R"({"id": )") + std::to_string(i) +
            R"(, "points": [[1, 1], [2, 2]]})";
        }
        return SceneCase(curves)(f, g);
      } },
    { "scene: missing file", "Cannot open",
      [&](const std::string& f, const std::string& g)
      { return Reconstruct(g, f + "/absent.monocle.json"); } },
    { "scene: nothing to reconstruct (no labels)", "nothing to reconstruct",
      SceneCase(R"({"id": 0, "points": [[60, 40], [60, 140]]})") },
  };
}

// One row of the Markdown table: the case, its outcome and its first error (the temporary
// `folder` left out)
std::string TableRow(int number, const Case& c, const Outcome& o, const std::string& folder)
{
  std::ostringstream table;
  std::string first = o.Errors;
  for (std::size_t at; (at = first.find('\n')) != std::string::npos;)
  {
    first.replace(at, 1, " ");
  }
  // the temporary folder is not part of the message's meaning
  for (std::size_t at; (at = first.find(folder)) != std::string::npos;)
  {
    first.replace(at, folder.size(), "…");
  }
  std::string warning = o.Warnings.substr(0, o.Warnings.find('\n'));
  if (o.Warnings.find('\n') != std::string::npos)
  {
    warning += " " + o.Warnings.substr(o.Warnings.find('\n') + 1);
  }
  table << "| " << number << " | " << c.Name << " | "
        << (o.Ok ? (warning.empty() ? "accepted" : "accepted, warning: `" + warning + "`")
                 : "error: `" + first + "`")
        << " |\n";
  return table.str();
}

// The case's outcome against what it expects: accepted with a result, accepted with the warning,
// or refused with the error and empty outputs
void CheckOutcome(const Case& c, const Outcome& o)
{
  const std::string expected = c.Expected;
  if (expected.empty())
  {
    // a case the pipeline accepts (documented as such): it must then give a result
    EXPECT_TRUE(o.Ok) << o.Errors;
    EXPECT_GT(o.ModelPoints, 0);
    return;
  }
  if (expected.rfind("warning:", 0) == 0)
  {
    EXPECT_TRUE(o.Ok) << o.Errors;
    EXPECT_NE(o.Warnings.find(expected.substr(8)), std::string::npos)
      << "expected the warning '" << expected.substr(8) << "' in: " << o.Warnings;
    return;
  }
  EXPECT_FALSE(o.Ok) << "accepted: " << c.Name;
  EXPECT_NE(o.Errors.find(c.Expected), std::string::npos)
    << "expected '" << c.Expected << "' in: " << o.Errors;
  EXPECT_EQ(o.ModelPoints, 0) << "a model left in the output";
  EXPECT_EQ(o.PhotoPoints, 0) << "a photo left in the output";
}

// docs/RELIABILITY.md's table against the `measured` one
void CheckDocumentedTable(const std::string& measured)
{
  // docs/RELIABILITY.md's table is this one, case by case and message by message: so each
  // case's whole message is asserted, and the document cannot drift from the code.
  // MONOCLE_WRITE_DOCS=1 in the environment rewrites the document's table (review the diff).
  const std::string doc = MONOCLE_SOURCE_DIR "/docs/RELIABILITY.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::stringstream whole;
  whole << in.rdbuf();
  std::string text = whole.str();
  const std::string head = "| # | case | outcome and message |\n";
  const auto begin = text.find(head);
  ASSERT_NE(begin, std::string::npos) << doc << " has no bad-input table";
  auto end = text.find("\n\n", begin);
  end = end == std::string::npos ? text.size() : end + 1;
  const std::string documented = text.substr(begin, end - begin);
  if (const char* w = std::getenv("MONOCLE_WRITE_DOCS"); w && std::string(w) == "1")
  {
    text.replace(begin, end - begin, measured);
    std::ofstream(doc) << text;
    std::cout << "wrote the table into " << doc << "\n";
    return;
  }
  std::istringstream want(documented), got(measured);
  for (int row = 1;; ++row)
  {
    std::string a, b;
    const bool moreDocumented = bool(std::getline(want, a));
    const bool moreMeasured = bool(std::getline(got, b));
    if (!moreDocumented && !moreMeasured)
    {
      break;
    }
    EXPECT_EQ(b, a) << doc << ", line " << row
                    << " of its table (MONOCLE_WRITE_DOCS=1 rewrites it)";
  }
}
} // namespace

TEST(BadInputMatrix, EveryCaseFailsClearlyWithEmptyOutputs)
{
  const std::string folder = Folder();
  WritePNG(Image(200, 160, 1, VTK_UNSIGNED_CHAR), folder + "/photo.png");
  const std::string good =
    Write(folder, "good.monocle.json", SceneText("photo.png", CylinderCurves()));
  const std::string png = monocle::ReadFile(folder + "/photo.png");
  const std::string clickOnDisc = R"({"id": 0, "seed": [100, 32]})"; // on the disc's rim

  std::vector<Case> cases = PhotoCases(png, clickOnDisc);
  const std::vector<Case> curves = CurveAndLabelCases(), files = SceneFileCases();
  cases.insert(cases.end(), curves.begin(), curves.end());
  cases.insert(cases.end(), files.begin(), files.end());

  std::ostringstream table;
  table << "| # | case | outcome and message |\n|---|---|---|\n";
  int number = 0;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const Outcome o = c.Run(folder, good);
    table << TableRow(++number, c, o, folder);
    CheckOutcome(c, o);
  }
  EXPECT_GE(number, 30);
  std::cout << table.str();
  std::ofstream(MONOCLE_TEST_OUTPUT_DIR "/bad-input-matrix.md") << table.str();

  CheckDocumentedTable(table.str());
}
