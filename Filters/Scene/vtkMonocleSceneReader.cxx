// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleSceneReader.h"
#include "vtkMonocleSceneReaderInternals.h"

#include "FileIO.h"

#include "Labels.h"
#include "Scene.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <string>

vtkStandardNewMacro(vtkMonocleSceneReader);

//------------------------------------------------------------------------------
vtkMonocleSceneReader::vtkMonocleSceneReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
vtkMonocleSceneReader::~vtkMonocleSceneReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkImageData* vtkMonocleSceneReader::GetPhotoOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkMonocleSceneReader::GetSeedsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkMonocleSceneReader::GetDrawnCurvesOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

//------------------------------------------------------------------------------
vtkTypeBool vtkMonocleSceneReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(outInfo);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(outInfo);
  }
  return this->Superclass::ProcessRequest(request, inInfo, outInfo);
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReader::RequestInformation(vtkInformationVector* outputVector)
{
  Internals& impl = *this->Impl;
  impl = Internals();
  for (int port = 0; port < 3; ++port)
  {
    if (vtkDataObject* output =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize(); // a failed read leaves nothing stale behind
    }
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    return 0;
  }
  try
  {
    impl.Scene = monocle::ReadSceneFile(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  impl.Text = monocle::WriteScene(impl.Scene);
  impl.PhotoPath = monocle::ResolveScenePhotoPath(impl.Scene, this->FileName);
  const std::string problem = vtkMonocleSceneReader::CheckPhotoFile(impl.PhotoPath);
  if (!problem.empty())
  {
    vtkErrorMacro(<< this->FileName << ": photo.path: '" << impl.PhotoPath << "': " << problem);
    return 0;
  }
  vtkNew<vtkImageReader2Factory> factory;
  impl.PhotoReader.TakeReference(factory->CreateImageReader2(impl.PhotoPath.c_str()));
  if (!impl.PhotoReader)
  {
    vtkErrorMacro(<< this->FileName << ": photo.path: VTK cannot read '" << impl.PhotoPath
                  << "' as an image.");
    return 0;
  }
  impl.PhotoReader->SetFileName(impl.PhotoPath.c_str());
  impl.PhotoReader->UpdateInformation();
  vtkInformation* photoInfo = impl.PhotoReader->GetOutputInformation(0);
  int extent[6];
  photoInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const int width = extent[1] - extent[0] + 1, height = extent[3] - extent[2] + 1;
  const auto& photo = impl.Scene.Photo;
  if ((photo.Width && *photo.Width != width) || (photo.Height && *photo.Height != height))
  {
    vtkErrorMacro(<< this->FileName << ": photo.width, photo.height: the scene was made on a "
                  << photo.Width.value_or(width) << " × " << photo.Height.value_or(height)
                  << " photo, '" << impl.PhotoPath << "' is " << width << " × " << height << ".");
    return 0;
  }
  if (width < 1 || height < 1 || extent[5] != extent[4])
  {
    vtkErrorMacro(<< this->FileName << ": photo.path: '" << impl.PhotoPath
                  << "' is not a 2-D image.");
    return 0;
  }
  // the scene's points must be inside the photo even when the scene does not give its size
  for (std::size_t i = 0; i < impl.Scene.Curves.size(); ++i)
  {
    const auto& c = impl.Scene.Curves[i];
    const bool traced = c.Seed.has_value();
    const std::vector<std::array<double, 2>> points = traced ? c.Seeds() : c.Points;
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      const auto& p = points[k];
      if (p[0] < -0.5 || p[1] < -0.5 || p[0] > width - 0.5 || p[1] > height - 0.5)
      {
        // the field's path, as ParseScene names it when the scene gives the photo's size
        const std::string field = !traced      ? ".points[" + std::to_string(k) + "]"
          : c.SeedList || !c.MoreSeeds.empty() ? ".seeds[" + std::to_string(k) + "]"
                                               : ".seed";
        vtkErrorMacro(<< this->FileName << ": curves[" << i << "]" << field << ": (" << p[0] << ", "
                      << p[1] << ") is outside the " << width << " × " << height << " photo.");
        return 0;
      }
    }
  }
  vtkInformation* out = outputVector->GetInformationObject(0);
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  out->Set(vtkDataObject::SPACING(), 1.0, 1.0, 1.0);
  out->Set(vtkDataObject::ORIGIN(), 0.0, 0.0, 0.0);
  if (vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
        photoInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    vtkDataObject::SetPointDataActiveScalarInfo(out,
      scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()),
      scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()));
  }
  impl.Valid = true;
  return 1;
}

namespace
{
vtkSmartPointer<vtkIntArray> IntArray(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

// the relations of the scene's parts as the field data of Labels.h, and the scene's text
void AddSceneFieldData(const monocle::Scene& scene, const std::string& text, vtkFieldData* fd)
{
  auto attachments = IntArray(monocle::AttachmentsArrayName);
  attachments->SetNumberOfComponents(2);
  auto flipped = IntArray(monocle::FlipDepthPartIdsArrayName);
  vtkNew<vtkDoubleArray> offsets;
  offsets->SetName(monocle::PartDepthOffsetsArrayName);
  offsets->SetNumberOfComponents(2);
  if (scene.Parts)
  {
    for (const monocle::ScenePart& p : *scene.Parts)
    {
      if (p.Parent)
      {
        const int tuple[2] = { p.Id, *p.Parent };
        attachments->InsertNextTypedTuple(tuple);
      }
      if (p.FlipDepth.value_or(false))
      {
        flipped->InsertNextValue(p.Id);
      }
      if (p.DepthOffset)
      {
        const double tuple[2] = { double(p.Id), *p.DepthOffset };
        offsets->InsertNextTuple(tuple);
      }
    }
  }
  vtkNew<vtkStringArray> json;
  json->SetName("SceneJSON");
  json->InsertNextValue(text);
  auto surfaces = IntArray(monocle::SurfacesArrayName);
  surfaces->SetNumberOfComponents(2);
  auto unmirrored = IntArray(monocle::UnmirroredSurfaceIdsArrayName);
  auto quadrics = IntArray(monocle::QuadricSurfaceIdsArrayName);
  auto parallels = IntArray(monocle::ParallelSurfaceIdsArrayName);
  if (scene.Surfaces)
  {
    for (const monocle::SceneSurface& f : *scene.Surfaces)
    {
      for (int c : f.Curves)
      {
        const int tuple[2] = { f.Id, c };
        surfaces->InsertNextTypedTuple(tuple);
      }
      if (!f.Mirror.value_or(true))
      {
        unmirrored->InsertNextValue(f.Id);
      }
      if (f.Quadric.value_or(false))
      {
        quadrics->InsertNextValue(f.Id);
      }
      if (f.Parallel.value_or(false))
      {
        parallels->InsertNextValue(f.Id);
      }
    }
  }
  fd->AddArray(surfaces);
  fd->AddArray(unmirrored);
  fd->AddArray(quadrics);
  fd->AddArray(parallels);
  fd->AddArray(attachments);
  fd->AddArray(flipped);
  fd->AddArray(offsets);
  fd->AddArray(json);
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkMonocleSceneReader::CheckPhotoFile(const std::string& fileName)
{
  try
  {
    return monocle::ImageFileProblem(monocle::ReadFile(fileName));
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
}

//------------------------------------------------------------------------------
bool vtkMonocleSceneReader::AddSceneFieldData(
  const std::string& sceneJSON, vtkFieldData* fieldData, std::string* error)
{
  try
  {
    const monocle::Scene scene = monocle::ParseScene(sceneJSON);
    if (fieldData)
    {
      ::AddSceneFieldData(scene, sceneJSON, fieldData);
    }
    return true;
  }
  catch (const monocle::SceneError& e)
  {
    if (error)
    {
      *error = e.what();
    }
    return false;
  }
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReader::RequestData(vtkInformationVector* outputVector)
{
  vtkImageData* photo = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* seeds = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* drawn = vtkPolyData::GetData(outputVector, 2);
  photo->Initialize();
  seeds->Initialize();
  drawn->Initialize();
  Internals& impl = *this->Impl;
  if (!impl.Valid)
  {
    return 0;
  }
  impl.PhotoReader->Update();
  vtkImageData* read = impl.PhotoReader->GetOutput();
  if (!read || !read->GetPointData()->GetScalars() || read->GetNumberOfPoints() < 1)
  {
    vtkErrorMacro(<< this->FileName << ": photo.path: cannot read '" << impl.PhotoPath << "'.");
    return 0;
  }
  photo->ShallowCopy(read);
  photo->SetOrigin(0, 0, 0);
  photo->SetSpacing(1, 1, 1);
  const int height = read->GetDimensions()[1];

  const auto frame = [height](const std::array<double, 2>& p)
  { return monocle::SceneToImageFrame(p, height); };
  vtkNew<vtkPoints> seedPoints; // doubles: a scene saved back keeps its coordinates
  seedPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> seedVerts;
  vtkNew<vtkPoints> drawnPoints;
  drawnPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> drawnLines;
  const char* names[] = { monocle::CurveIdArrayName, monocle::LabelArrayName,
    monocle::PartIdArrayName, monocle::PartnerArrayName };
  vtkSmartPointer<vtkIntArray> seedArrays[4], drawnArrays[4];
  for (int k = 0; k < 4; ++k)
  {
    seedArrays[k] = IntArray(names[k]);
    drawnArrays[k] = IntArray(names[k]);
    seeds->GetPointData()->AddArray(seedArrays[k]);
    drawn->GetCellData()->AddArray(drawnArrays[k]);
  }
  auto closed = IntArray("Closed");
  drawn->GetCellData()->AddArray(closed);
  for (const monocle::SceneCurve& c : impl.Scene.Curves)
  {
    const int values[4] = { c.Id, int(c.Label), c.Part, c.Partner.value_or(-1) };
    if (c.Seed)
    {
      // every click of the curve, in order, with the curve's arrays: vtkMonocleEdgeTracer makes
      // the seeds of one CurveId one curve
      for (const auto& click : c.Seeds())
      {
        const auto p = frame(click);
        seedVerts->InsertNextCell(1);
        seedVerts->InsertCellPoint(seedPoints->InsertNextPoint(p[0], p[1], 0));
        for (int k = 0; k < 4; ++k)
        {
          seedArrays[k]->InsertNextValue(values[k]);
        }
      }
      continue;
    }
    const bool isClosed = c.Closed.value_or(false);
    const vtkIdType n = vtkIdType(c.Points.size());
    drawnLines->InsertNextCell(isClosed ? n + 1 : n);
    const vtkIdType first = drawnPoints->GetNumberOfPoints();
    for (const auto& point : c.Points)
    {
      const auto p = frame(point);
      drawnLines->InsertCellPoint(drawnPoints->InsertNextPoint(p[0], p[1], 0));
    }
    if (isClosed)
    {
      drawnLines->InsertCellPoint(first);
    }
    for (int k = 0; k < 4; ++k)
    {
      drawnArrays[k]->InsertNextValue(values[k]);
    }
    closed->InsertNextValue(isClosed ? 1 : 0);
  }
  seeds->SetPoints(seedPoints);
  seeds->SetVerts(seedVerts);
  drawn->SetPoints(drawnPoints);
  drawn->SetLines(drawnLines);
  ::AddSceneFieldData(impl.Scene, impl.Text, seeds->GetFieldData());
  ::AddSceneFieldData(impl.Scene, impl.Text, drawn->GetFieldData());
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkMonocleSceneReader::GetPhotoFileName()
{
  this->UpdateInformation();
  return this->Impl->PhotoPath.c_str();
}

int vtkMonocleSceneReader::GetNumberOfCurves()
{
  this->UpdateInformation();
  return this->Impl->Valid ? int(this->Impl->Scene.Curves.size()) : 0;
}

int vtkMonocleSceneReader::GetNumberOfTracedCurves()
{
  this->UpdateInformation();
  int n = 0;
  for (const auto& c : this->Impl->Scene.Curves)
  {
    n += c.Seed ? 1 : 0;
  }
  return this->Impl->Valid ? n : 0;
}

int vtkMonocleSceneReader::GetNumberOfSymmetryCurves()
{
  this->UpdateInformation();
  int n = 0;
  for (const auto& c : this->Impl->Scene.Curves)
  {
    n += (c.Label == monocle::SymmetricPair || c.Label == monocle::Surface) ? 1 : 0;
  }
  return this->Impl->Valid ? n : 0;
}

//------------------------------------------------------------------------------
int vtkMonocleSceneReader::GetNumberOfCylinderCurves()
{
  this->UpdateInformation();
  int n = 0;
  for (const auto& c : this->Impl->Scene.Curves)
  {
    n += (c.Label == monocle::LimbEdge || c.Label == monocle::CrossSection) ? 1 : 0;
  }
  return this->Impl->Valid ? n : 0;
}

int vtkMonocleSceneReader::GetNumberOfSurfaces()
{
  this->UpdateInformation();
  const auto& surfaces = this->Impl->Scene.Surfaces;
  return this->Impl->Valid && surfaces ? int(surfaces->size()) : 0;
}

//------------------------------------------------------------------------------
void vtkMonocleSceneReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
