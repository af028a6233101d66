// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleGLTFWriter.h"

#include "MonocleFilterCamera.h"
#include "MonocleNurbsPolyData.h"

#include "FileIO.h"
#include "Gltf.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkMonocleGLTFWriter);

//------------------------------------------------------------------------------
vtkMonocleGLTFWriter::vtkMonocleGLTFWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkMonocleGLTFWriter::~vtkMonocleGLTFWriter()
{
  this->SetFileName(nullptr);
  this->SetTextureFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleGLTFWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  return monocle::FillPolyDataAndOptionalImagePorts(port, info);
}

namespace
{
/// The model as glTF wants it (Gltf.h's TexturedMesh): triangles (vtkTriangleFilter splits the
/// quads and drops verts and lines), float positions, Normals and TextureCoordinates when given.
monocle::TexturedMesh TrianglesOf(vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();

  monocle::TexturedMesh out;
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  if (!normals)
  {
    normals = mesh->GetPointData()->GetArray("Normals");
  }
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  out.Positions.reserve(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    out.Positions.insert(out.Positions.end(), { float(x[0]), float(x[1]), float(x[2]) });
    if (normals && normals->GetNumberOfComponents() == 3)
    {
      const double* v = normals->GetTuple3(i);
      out.Normals.insert(out.Normals.end(), { float(v[0]), float(v[1]), float(v[2]) });
    }
    if (tcoords && tcoords->GetNumberOfComponents() >= 2)
    {
      out.TextureCoordinates.push_back(float(tcoords->GetComponent(i, 0)));
      out.TextureCoordinates.push_back(float(tcoords->GetComponent(i, 1)));
    }
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() == 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        out.Triangles.push_back(static_cast<std::uint32_t>(ids->GetId(k)));
      }
    }
  }
  return out;
}

/// The texture image encoded as PNG (fast: a photo compresses little more at level 9, five times
/// slower); false (reported) when it has no 8-bit point scalars or cannot be encoded.
bool EncodePNG(vtkObject* self, vtkImageData* texture, std::string& png)
{
  vtkDataArray* scalars = texture->GetPointData()->GetScalars();
  if (!scalars || scalars->GetDataType() != VTK_UNSIGNED_CHAR)
  {
    vtkErrorWithObjectMacro(self, "The texture (input 1) needs 8-bit point scalars.");
    return false;
  }
  vtkNew<vtkPNGWriter> encoder;
  encoder->SetInputData(texture);
  encoder->SetCompressionLevel(1); // a photo compresses little more at 9, five times slower
  encoder->WriteToMemoryOn();
  encoder->Write();
  vtkUnsignedCharArray* bytes = encoder->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
  {
    vtkErrorWithObjectMacro(self, "Cannot encode the texture as PNG.");
    return false;
  }
  png.assign(reinterpret_cast<const char*>(bytes->GetPointer(0)), bytes->GetNumberOfValues());
  return true;
}
} // namespace

//------------------------------------------------------------------------------
void vtkMonocleGLTFWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput(0));
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (!input || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The model has no polygons to write to '" << this->FileName << "'.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  // the photo's camera (Gltf.h), from the §4 filters' PhotoCamera field array
  monocle::GltfCamera camera;
  vtkDataArray* photoCamera =
    this->WriteCamera ? input->GetFieldData()->GetArray(monocle::PhotoCameraArrayName) : nullptr;
  if (photoCamera)
  {
    const std::string error = monocle::PhotoCameraFromArray(photoCamera, &camera);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      this->SetErrorCode(vtkErrorCode::UserError);
      return;
    }
  }
  const monocle::TexturedMesh out = TrianglesOf(input);

  std::string png;
  if (this->TextureFileName && *this->TextureFileName)
  {
    try
    {
      png = monocle::ReadFile(this->TextureFileName);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      this->SetErrorCode(vtkErrorCode::UserError);
      return;
    }
  }
  else if (vtkImageData* texture = vtkImageData::SafeDownCast(this->GetInput(1)))
  {
    if (!EncodePNG(this, texture, png))
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      return;
    }
  }
  try
  {
    // a model can be remade from its scene: atomic, but without the fsync a scene gets
    monocle::WriteFileAtomically(this->FileName,
      monocle::WriteGltf(out, png, "monocle-model", photoCamera ? &camera : nullptr),
      /*durable=*/false);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::UserError);
  }
}

//------------------------------------------------------------------------------
void vtkMonocleGLTFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WriteCamera: " << this->WriteCamera << "\n";
  os << indent << "TextureFileName: " << (this->TextureFileName ? this->TextureFileName : "(none)")
     << "\n";
}
