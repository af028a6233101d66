// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleNurbsReader.h"

#include "MonocleNurbsPolyData.h"
#include "NurbsIO.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkMonocleNurbsReader);

//------------------------------------------------------------------------------
vtkMonocleNurbsReader::vtkMonocleNurbsReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMonocleNurbsReader::~vtkMonocleNurbsReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMonocleNurbsReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* curves = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* polygons = vtkPolyData::GetData(outputVector, 1);
  curves->Initialize();
  polygons->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    return 0;
  }
  std::ifstream in(this->FileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro("Cannot open '" << this->FileName << "'.");
    return 0;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string name = this->FileName;
  const bool json = monocle::IsJSONFileName(name);
  try
  {
    const std::vector<monocle::NurbsCurve> read =
      json ? monocle::ReadNurbsJSON(text.str()) : monocle::ReadNurbsOBJ(text.str());
    monocle::NurbsToPolyData(read, {}, this->SamplesPerSpan, curves, polygons);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("'" << this->FileName << "': " << e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleNurbsReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SamplesPerSpan: " << this->SamplesPerSpan << "\n";
}
