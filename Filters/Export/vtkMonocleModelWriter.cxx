// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleModelWriter.h"

#include "MonocleNurbsPolyData.h"
#include "vtkMonocleGLTFWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkObjectFactory.h"
#include "vtkPLYWriter.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <string>

vtkStandardNewMacro(vtkMonocleModelWriter);

namespace
{
std::string BaseName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
} // namespace

//------------------------------------------------------------------------------
vtkMonocleModelWriter::vtkMonocleModelWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkMonocleModelWriter::~vtkMonocleModelWriter()
{
  this->SetFileName(nullptr);
  this->SetTextureFileName(nullptr);
  this->SetComment(nullptr);
}

int vtkMonocleModelWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  return monocle::FillPolyDataAndOptionalImagePorts(port, info);
}

std::string vtkMonocleModelWriter::GetFileFormat(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

bool vtkMonocleModelWriter::CanWriteFile(const char* fileName)
{
  const std::string e = GetFileFormat(fileName ? fileName : "");
  return e == "gltf" || e == "obj" || e == "ply" || e == "vtp";
}

namespace
{
/// The writer of the format `ext` ("gltf", "obj", "ply" or "vtp"), set up to write `path` with
/// its texture `texture` (glTF embeds the photo instead). A vtkAlgorithm: vtkXMLWriter is no
/// vtkWriter, so every one is run as an algorithm.
vtkSmartPointer<vtkAlgorithm> FormatWriter(const std::string& ext, const std::string& path,
  const std::string& texture, vtkImageData* photo, const char* textureFileName, const char* comment)
{
  if (ext == "gltf")
  {
    vtkNew<vtkMonocleGLTFWriter> gltf;
    gltf->SetTextureData(photo);
    gltf->SetTextureFileName(textureFileName);
    gltf->SetFileName(path.c_str());
    return gltf.Get();
  }
  if (ext == "obj")
  {
    vtkNew<vtkOBJWriter> obj;
    obj->SetTextureFileName(BaseName(texture).c_str());
    obj->SetFileName(path.c_str());
    return obj.Get();
  }
  if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> ply;
    ply->SetFileTypeToBinary();
    ply->AddComment("TextureFile " + BaseName(texture));
    if (comment && *comment)
    {
      ply->AddComment(comment);
    }
    ply->SetFileName(path.c_str());
    return ply.Get();
  }
  vtkNew<vtkXMLPolyDataWriter> vtp;
  vtp->SetFileName(path.c_str());
  return vtp.Get();
}
} // namespace

//------------------------------------------------------------------------------
void vtkMonocleModelWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkPolyData* model = vtkPolyData::SafeDownCast(this->GetInput(0));
  vtkImageData* photo = vtkImageData::SafeDownCast(this->GetInput(1));
  const std::string path = this->FileName ? this->FileName : "";
  const auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
  };
  if (path.empty() || !model)
  {
    fail("No FileName or no model.");
    return;
  }
  if (!CanWriteFile(path.c_str()))
  {
    fail("cannot export '" + path + "': the formats are .gltf, .obj, .ply and .vtp");
    return;
  }
  if (!photo)
  {
    fail("No texture (input 1) for '" + path + "'.");
    return;
  }
  // the inner writers' errors become this writer's
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback(
    [](vtkObject*, unsigned long, void* self, void* data)
    {
      auto* writer = static_cast<vtkMonocleModelWriter*>(self);
      vtkErrorWithObjectMacro(writer, << static_cast<const char*>(data));
      writer->SetErrorCode(vtkErrorCode::UserError);
    });
  const std::string ext = GetFileFormat(path);
  const std::string dot = path.substr(0, path.find_last_of('.'));
  const std::string texture = dot + "-texture.png"; // never the photo itself
  if (ext != "gltf")
  {
    vtkNew<vtkPNGWriter> png;
    png->SetFileName(texture.c_str());
    png->SetInputData(photo);
    png->Write();
    if (png->GetErrorCode() != 0)
    {
      fail("cannot write the texture '" + texture + "'");
      return;
    }
  }
  vtkSmartPointer<vtkAlgorithm> writer =
    FormatWriter(ext, path, texture, photo, this->TextureFileName, this->Comment);
  vtkNew<vtkPolyData> named; // .vtp names its texture; the others ignore field data
  named->ShallowCopy(model);
  if (ext == "vtp")
  {
    vtkNew<vtkStringArray> name;
    name->SetName("TextureFileName");
    name->InsertNextValue(BaseName(texture));
    named->GetFieldData()->AddArray(name);
  }
  writer->SetInputDataObject(0, named);
  writer->AddObserver(vtkCommand::ErrorEvent, forward);
  writer->Modified();
  writer->UpdateWholeExtent(); // what each writer's Write() does
  if (writer->GetErrorCode() != vtkErrorCode::NoError &&
    this->GetErrorCode() == vtkErrorCode::NoError)
  {
    fail("cannot write '" + path + "'");
  }
}

//------------------------------------------------------------------------------
void vtkMonocleModelWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "TextureFileName: " << (this->TextureFileName ? this->TextureFileName : "(none)")
     << "\n";
  os << indent << "Comment: " << (this->Comment ? this->Comment : "(none)") << "\n";
}
