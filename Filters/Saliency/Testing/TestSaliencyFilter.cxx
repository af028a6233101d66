// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkMonocleSaliency as a VTK filter: arrays and geometry of the output, pixel types,
// cell-data photos, streaming pieces with a ghost margin, threads, progress/abort, bad input.
#include "vtkMonocleSaliency.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageCast.h"
#include "vtkImageChangeInformation.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkImageLuminance.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestErrorObserver.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace
{
const std::string Coffee = std::string(MONOCLE_DATA_DIR) + "/coffee.png";

// How often `object` invokes `event` while this lives.
struct EventCount
{
  int Count = 0;
  vtkObject* Object;
  unsigned long Tag;
  EventCount(vtkObject* object, unsigned long event)
    : Object(object)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(&this->Count);
    command->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
    this->Tag = object->AddObserver(event, command);
  }
  ~EventCount() { this->Object->RemoveObserver(this->Tag); }
};
const char* const Maps[] = { "Lambda1", "Lambda2", "Orientation", "CurveSaliency",
  "JunctionSaliency" };

vtkSmartPointer<vtkImageData> ReadCoffee()
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(Coffee.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

vtkFloatArray* Map(vtkImageData* image, const char* name, bool cells = false)
{
  vtkDataSetAttributes* a =
    cells ? static_cast<vtkDataSetAttributes*>(image->GetCellData()) : image->GetPointData();
  return vtkFloatArray::SafeDownCast(a->GetArray(name));
}

// max |a - b| over a named map, relative to the max of a.
double RelativeDifference(vtkImageData* a, vtkImageData* b, const char* name)
{
  vtkFloatArray* x = Map(a, name);
  vtkFloatArray* y = Map(b, name);
  EXPECT_TRUE(x && y);
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples())
    return std::numeric_limits<double>::infinity();
  double top = 0, worst = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    top = std::max(top, double(std::fabs(x->GetValue(i))));
    worst = std::max(worst, double(std::fabs(x->GetValue(i) - y->GetValue(i))));
  }
  return top > 0 ? worst / top : worst;
}

vtkSmartPointer<vtkImageData> Saliency(
  vtkImageData* photo, double sigma = 4.0, int method = 0, int threads = 0)
{
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputData(photo);
  s->SetScale(sigma);
  s->SetVotingMethod(method);
  s->SetNumberOfThreads(threads);
  s->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(s->GetOutput());
  return out;
}

// Runs the filter on `input`, expecting an error whose message contains `message`.
void ExpectError(vtkImageData* input, const std::string& message, vtkIdType maxPixels = 0)
{
  vtkNew<vtkMonocleSaliency> s;
  vtkNew<vtkTest::ErrorObserver> errors;
  s->AddObserver(vtkCommand::ErrorEvent, errors);
  s->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  if (maxPixels)
    s->SetMaximumNumberOfPixels(maxPixels);
  s->SetInputData(input);
  s->Update();
  EXPECT_TRUE(errors->GetError()) << message;
  EXPECT_NE(errors->GetErrorMessage().find(message), std::string::npos)
    << "got: " << errors->GetErrorMessage();
  EXPECT_EQ(s->GetOutput()->GetNumberOfPoints(), 0) << message;
  EXPECT_EQ(s->GetOutput()->GetPointData()->GetNumberOfArrays(), 0) << message;
}
} // namespace

TEST(vtkMonocleSaliency, OutputArraysAndGeometry)
{
  auto photo = ReadCoffee();
  vtkNew<vtkImageChangeInformation> moved;
  moved->SetInputData(photo);
  moved->SetOutputOrigin(-3.5, 10.0, 2.0);
  moved->SetOutputSpacing(0.5, 0.5, 1.0);
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputConnection(moved->GetOutputPort());
  s->Update();
  vtkImageData* out = s->GetOutput();
  int ext[6];
  out->GetExtent(ext);
  EXPECT_EQ(ext[1], 599);
  EXPECT_EQ(ext[3], 399);
  EXPECT_EQ(ext[4], 0);
  EXPECT_EQ(ext[5], 0);
  EXPECT_DOUBLE_EQ(out->GetOrigin()[0], -3.5);
  EXPECT_DOUBLE_EQ(out->GetOrigin()[1], 10.0);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[0], 0.5);
  for (const char* name : Maps)
  {
    vtkFloatArray* a = Map(out, name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), 600 * 400) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), 1) << name;
  }
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "CurveSaliency");
  double range[2];
  Map(out, "Orientation")->GetRange(range);
  EXPECT_GE(range[0], 0.0);
  EXPECT_LT(range[1], M_PI);
  Map(out, "JunctionSaliency")->GetRange(range);
  EXPECT_LE(range[1], 0.25 + 1e-6);
  Map(out, "CurveSaliency")->GetRange(range);
  EXPECT_GT(range[1], 0.8);
  EXPECT_GT(s->GetNumberOfTokens(), 10000);
  // the output's array info announced in RequestInformation
  vtkInformation* info = s->GetOutputInformation(0);
  EXPECT_EQ(vtkImageData::GetScalarType(info), VTK_FLOAT);
}

// The same photo as RGB uint8, grey uint8, uint16, float and double gives the same field.
TEST(vtkMonocleSaliency, PixelTypes)
{
  auto photo = ReadCoffee();
  const auto reference = Saliency(photo);
  vtkNew<vtkImageLuminance> luminance; // uint8 grey (rounded): compare with its own float copy
  luminance->SetInputData(photo);
  luminance->Update();
  const auto grey8 = Saliency(luminance->GetOutput());

  for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT, VTK_DOUBLE })
  {
    vtkNew<vtkImageCast> cast;
    cast->SetInputData(luminance->GetOutput());
    cast->SetOutputScalarType(type);
    cast->Update();
    vtkImageData* img = cast->GetOutput();
    vtkDataArray* a = img->GetPointData()->GetScalars();
    const double scale = type == VTK_UNSIGNED_SHORT ? 257.0 : 1.0 / 255.0;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      a->SetTuple1(i, a->GetTuple1(i) * scale);
    const auto field = Saliency(img);
    EXPECT_LE(RelativeDifference(grey8, field, "CurveSaliency"), 1e-5) << type;
  }
  // RGB and its own luminance agree up to the rounding of the luminance to 8 bits.
  EXPECT_GT(RelativeDifference(reference, grey8, "CurveSaliency"), 0.0);
  vtkNew<vtkImageCast> rgba;
  vtkNew<vtkImageData> withAlpha;
  withAlpha->SetExtent(photo->GetExtent());
  withAlpha->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* src = vtkUnsignedCharArray::SafeDownCast(photo->GetPointData()->GetScalars());
  auto* dst = vtkUnsignedCharArray::SafeDownCast(withAlpha->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < src->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
      dst->SetComponent(i, c, src->GetComponent(i, c));
    dst->SetComponent(i, 3, (i * 7) % 256); // alpha is ignored
  }
  EXPECT_EQ(RelativeDifference(reference, Saliency(withAlpha), "CurveSaliency"), 0.0);
}

// A photo given as cell data (ParaView's GDAL reader) gives the same maps, as cell data.
TEST(vtkMonocleSaliency, CellDataPhoto)
{
  auto photo = ReadCoffee();
  const auto reference = Saliency(photo);
  vtkNew<vtkImageData> cells;
  cells->SetExtent(0, 600, 0, 400, 0, 0);
  cells->GetCellData()->SetScalars(photo->GetPointData()->GetScalars());
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputData(cells);
  s->SetScale(4.0);
  s->Update();
  vtkImageData* out = s->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 601 * 401);
  for (const char* name : Maps)
  {
    vtkFloatArray* a = Map(out, name, true);
    vtkFloatArray* b = Map(reference, name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); i += 101)
      ASSERT_EQ(a->GetValue(i), b->GetValue(i)) << name << " " << i;
  }
}

// Streaming: pieces asked by vtkImageDataStreamer give the whole-image field, with the
// hysteresis detector (whole input per piece) and with the local one (ghost margin only).
TEST(vtkMonocleSaliency, StreamedPiecesEqualTheWholeImage)
{
  for (bool local : { false, true })
  {
    for (int method : { vtkMonocleSaliency::DIRECT, vtkMonocleSaliency::FOURIER })
    {
      vtkNew<vtkPNGReader> reader;
      reader->SetFileName(Coffee.c_str());
      vtkNew<vtkMonocleSaliency> s;
      s->SetInputConnection(reader->GetOutputPort());
      s->SetScale(5.0);
      s->SetVotingMethod(method);
      if (local)
        s->SetLowThreshold(s->GetHighThreshold());
      s->Update();
      vtkNew<vtkImageData> whole;
      whole->DeepCopy(s->GetOutput());

      // vtkImageDataStreamer assembles the active scalars (CurveSaliency) of its pieces. The
      // filter is modified first: else the whole image computed above covers every piece, VTK
      // does not re-execute, and the streamed image is the whole one compared with itself.
      vtkNew<vtkImageDataStreamer> streamer;
      streamer->SetInputConnection(s->GetOutputPort());
      streamer->SetNumberOfStreamDivisions(6);
      {
        const EventCount executions(s, vtkCommand::EndEvent);
        s->Modified();
        streamer->Update();
        ASSERT_GE(executions.Count, 6) << "the streamer's pieces were not computed piece by piece";
      }
      vtkImageData* streamed = streamer->GetOutput();
      ASSERT_EQ(streamed->GetNumberOfPoints(), whole->GetNumberOfPoints());
      vtkDataArray* assembled = streamed->GetPointData()->GetScalars();
      vtkFloatArray* reference = Map(whole, "CurveSaliency");
      ASSERT_NE(assembled, nullptr);
      ASSERT_EQ(assembled->GetNumberOfTuples(), reference->GetNumberOfTuples());
      double worst = 0;
      for (vtkIdType k = 0; k < assembled->GetNumberOfTuples(); ++k)
        worst = std::max(worst, std::fabs(assembled->GetTuple1(k) - reference->GetValue(k)));
      EXPECT_LE(worst, 1e-5 * reference->GetRange()[1])
        << (local ? " local" : " hysteresis") << " method " << method;

      // All five maps, piece by piece (a 3 × 2 grid of uneven pieces, as ParaView asks them).
      const int xs[] = { 0, 137, 401, 600 }, ys[] = { 0, 230, 400 };
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
        {
          const int piece[6] = { xs[i], xs[i + 1] - 1, ys[j], ys[j + 1] - 1, 0, 0 };
          s->Modified(); // else the whole image computed above already covers the piece
          s->UpdateExtent(piece);
          vtkImageData* out = s->GetOutput();
          int ext[6];
          out->GetExtent(ext);
          for (int k = 0; k < 4; ++k)
            ASSERT_EQ(ext[k], piece[k]);
          double worst = 0, worstAngle = 0;
          const double top = Map(whole, "Lambda1")->GetRange()[1];
          for (int y = piece[2]; y <= piece[3]; ++y)
            for (int x = piece[0]; x <= piece[1]; ++x)
            {
              const vtkIdType a = (y - piece[2]) * (piece[1] - piece[0] + 1) + (x - piece[0]);
              const vtkIdType b = y * 600 + x;
              for (const char* name : { "Lambda1", "Lambda2", "CurveSaliency" })
                worst = std::max(worst,
                  double(std::fabs(Map(out, name)->GetValue(a) - Map(whole, name)->GetValue(b))));
              if (Map(whole, "CurveSaliency")->GetValue(b) > 0.05 * top)
              {
                double d = std::fabs(
                  Map(out, "Orientation")->GetValue(a) - Map(whole, "Orientation")->GetValue(b));
                worstAngle = std::max(worstAngle, std::min(d, M_PI - d));
              }
            }
          EXPECT_LE(worst, 1e-5 * top) << "piece " << i << "," << j;
          EXPECT_LE(worstAngle, 1e-4) << "piece " << i << "," << j;
        }
    }
  }
}

// The input extent asked for a piece is the piece grown by GetInputMargin() (local detector),
// or the whole image (hysteresis).
TEST(vtkMonocleSaliency, UpdateExtentHasAGhostMargin)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(Coffee.c_str());
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputConnection(reader->GetOutputPort());
  s->SetScale(3.0);
  s->SetLowThreshold(0.5);
  s->SetHighThreshold(0.5);
  const int piece[6] = { 200, 299, 100, 199, 0, 0 };
  s->UpdateExtent(piece);
  const int m = s->GetInputMargin();
  EXPECT_EQ(m, 9 + 5 + 6); // the votes' reach 3σ, the tokens' windows, the blur's ceil(3σ_d)
  int ext[6];
  reader->GetOutput()->GetExtent(ext);
  EXPECT_EQ(ext[0], 200 - m);
  EXPECT_EQ(ext[1], 299 + m);
  EXPECT_EQ(ext[2], 100 - m);
  EXPECT_EQ(ext[3], 199 + m);
  s->GetOutput()->GetExtent(ext);
  EXPECT_EQ(ext[0], 200);
  EXPECT_EQ(ext[1], 299);
  EXPECT_EQ(Map(s->GetOutput(), "CurveSaliency")->GetNumberOfTuples(), 100 * 100);
  // at the image corner the margin is clipped
  const int corner[6] = { 0, 49, 0, 49, 0, 0 };
  s->UpdateExtent(corner);
  reader->GetOutput()->GetExtent(ext);
  EXPECT_EQ(ext[0], 0);
  EXPECT_EQ(ext[1], 49 + m);
  s->SetLowThreshold(0.2);
  s->UpdateExtent(piece);
  reader->GetOutput()->GetExtent(ext);
  EXPECT_EQ(ext[0], 0);
  EXPECT_EQ(ext[1], 599);
  EXPECT_EQ(ext[3], 399);
}

TEST(vtkMonocleSaliency, ThreadsAndMethods)
{
  auto photo = ReadCoffee();
  for (int method : { vtkMonocleSaliency::DIRECT, vtkMonocleSaliency::FOURIER })
  {
    const auto one = Saliency(photo, 6.0, method, 1);
    const auto two = Saliency(photo, 6.0, method, 2);
    for (const char* name : Maps)
      EXPECT_EQ(RelativeDifference(one, two, name), 0.0) << name;
  }
  const std::string isa = vtkMonocleSaliency::GetFourierInstructionSet();
  EXPECT_TRUE(isa == "AVX2" || isa == "baseline") << isa;
  const auto direct = Saliency(photo, 6.0, vtkMonocleSaliency::DIRECT);
  const auto fourier = Saliency(photo, 6.0, vtkMonocleSaliency::FOURIER);
  EXPECT_LE(RelativeDifference(direct, fourier, "CurveSaliency"), 1e-3);
  EXPECT_LE(RelativeDifference(direct, fourier, "Lambda1"), 1e-3);
}

// A re-execution writes into the previous output arrays only when nothing else holds them: an
// array somebody kept (a shallow copy, a variable) keeps the values it had.
TEST(vtkMonocleSaliency, ReexecutionLeavesHeldArraysAlone)
{
  auto photo = ReadCoffee();
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputData(photo);
  s->SetScale(3.0);
  s->Update();
  const float* first = Map(s->GetOutput(), "CurveSaliency")->GetPointer(0);
  s->SetScale(4.0);
  s->Update();
  vtkFloatArray* reused = Map(s->GetOutput(), "CurveSaliency");
  EXPECT_EQ(reused->GetPointer(0), first) << "nobody held it: written again in place";

  vtkSmartPointer<vtkFloatArray> held = reused; // as a user's variable would
  const auto kept = Saliency(photo, 4.0);       // the values at σ = 4, computed apart
  s->SetScale(6.0);
  s->Update();
  vtkFloatArray* fresh = Map(s->GetOutput(), "CurveSaliency");
  EXPECT_NE(fresh, held.GetPointer());
  double worst = 0, changed = 0;
  vtkFloatArray* expected = Map(kept, "CurveSaliency");
  for (vtkIdType i = 0; i < held->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, double(std::fabs(held->GetValue(i) - expected->GetValue(i))));
    changed = std::max(changed, double(std::fabs(fresh->GetValue(i) - held->GetValue(i))));
  }
  EXPECT_EQ(worst, 0.0) << "the held array was overwritten";
  EXPECT_GT(changed, 0.01) << "σ = 6 must give another field";
  s->ReleaseWorkspace();
  EXPECT_EQ(s->GetWorkspaceSize(), 0);
}

TEST(vtkMonocleSaliency, ProgressAndAbort)
{
  auto photo = ReadCoffee();
  vtkNew<vtkMonocleSaliency> s;
  s->SetInputData(photo);
  s->SetVotingMethodToFourier();
  s->SetNumberOfThreads(1);
  const EventCount events(s, vtkCommand::ProgressEvent);
  s->Update();
  EXPECT_GT(events.Count, 2);
  EXPECT_GT(s->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  s->AddObserver(vtkCommand::ProgressEvent, abort);
  s->SetScale(4.5);
  s->Update();
  EXPECT_EQ(s->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(Map(s->GetOutput(), "CurveSaliency"), nullptr);
}

TEST(vtkMonocleSaliency, NonFinitePixels)
{
  vtkNew<vtkImageData> img;
  img->SetExtent(0, 63, 0, 63, 0, 0);
  img->AllocateScalars(VTK_FLOAT, 1);
  auto* a = vtkFloatArray::SafeDownCast(img->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    a->SetValue(i, (i % 64) > 32 ? 1.f : 0.f);
  a->SetValue(100, std::numeric_limits<float>::quiet_NaN());
  a->SetValue(2000, std::numeric_limits<float>::infinity());
  vtkNew<vtkMonocleSaliency> s;
  vtkNew<vtkTest::ErrorObserver> warnings;
  s->AddObserver(vtkCommand::WarningEvent, warnings);
  s->SetInputData(img);
  s->Update();
  EXPECT_TRUE(warnings->GetWarning());
  EXPECT_NE(warnings->GetWarningMessage().find("2 NaN/Inf pixels"), std::string::npos);
  EXPECT_EQ(s->GetNumberOfNonFinitePixels(), 2);
  for (const char* name : Maps)
  {
    vtkFloatArray* m = Map(s->GetOutput(), name);
    ASSERT_NE(m, nullptr);
    for (vtkIdType i = 0; i < m->GetNumberOfTuples(); ++i)
      ASSERT_TRUE(std::isfinite(m->GetValue(i))) << name;
  }
}

TEST(vtkMonocleSaliency, BadInput)
{
  vtkNew<vtkImageData> empty;
  ExpectError(empty, "empty");

  vtkNew<vtkImageData> volume;
  volume->SetExtent(0, 9, 0, 9, 0, 3);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  ExpectError(volume, "3-D volume");

  vtkNew<vtkImageData> big;
  big->SetExtent(0, 99, 0, 99, 0, 0);
  big->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  ExpectError(big, "more than MaximumNumberOfPixels", 5000);

  vtkNew<vtkImageData> noScalars;
  noScalars->SetExtent(0, 9, 0, 9, 0, 0);
  ExpectError(noScalars, "no point or cell scalars");

  vtkNew<vtkImageData> five;
  five->SetExtent(0, 9, 0, 9, 0, 0);
  five->AllocateScalars(VTK_UNSIGNED_CHAR, 5);
  ExpectError(five, "1 to 4 components");

  vtkNew<vtkMonocleSaliency> named;
  vtkNew<vtkTest::ErrorObserver> errors;
  named->AddObserver(vtkCommand::ErrorEvent, errors);
  named->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  named->SetInputData(big);
  named->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Missing");
  named->Update();
  EXPECT_NE(errors->GetErrorMessage().find("no array named 'Missing'"), std::string::npos);

  // A valid run after a failed one gives a full output again (nothing stale).
  named->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  named->Update();
  EXPECT_EQ(named->GetOutput()->GetNumberOfPoints(), 100 * 100);
}

TEST(vtkMonocleSaliency, PrintSelf)
{
  vtkNew<vtkMonocleSaliency> s;
  std::ostringstream os;
  s->Print(os);
  for (const char* key : { "Scale: 2.5", "LowThreshold", "HighThreshold", "AngularExponent: 4",
         "VotingMethod: Automatic", "NumberOfThreads: 0", "MaximumNumberOfPixels: 67108864" })
    EXPECT_NE(os.str().find(key), std::string::npos) << key;
}
