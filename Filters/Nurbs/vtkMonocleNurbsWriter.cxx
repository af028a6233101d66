// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleNurbsWriter.h"

#include "MonocleNurbsPolyData.h"
#include "NurbsIO.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <string>

vtkStandardNewMacro(vtkMonocleNurbsWriter);

//------------------------------------------------------------------------------
vtkMonocleNurbsWriter::~vtkMonocleNurbsWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleNurbsWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleNurbsWriter::WriteData()
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (!input)
  {
    vtkErrorMacro("No input curves.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  std::string text;
  const std::string name = this->FileName;
  try
  {
    const auto curves = monocle::PolyDataToNurbs(input);
    const bool json = monocle::IsJSONFileName(name);
    text = json ? monocle::WriteNurbsJSON(curves) : monocle::WriteNurbsOBJ(curves);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (!monocle::WriteTextFile(this, name.c_str(), text))
  {
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkMonocleNurbsWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
