// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleParameters.h"

#include "Parameters.h"

#include "vtkObjectFactory.h"

#include <string>

vtkStandardNewMacro(vtkMonocleParameters);

namespace
{
const monocle::ParameterSpec* At(int i)
{
  const auto& table = monocle::ParameterTable();
  if (i < 0 || i >= int(table.size()))
  {
    vtkGenericWarningMacro(
      "vtkMonocleParameters: no parameter " << i << " (there are " << table.size() << ")");
    return nullptr;
  }
  return &table[size_t(i)];
}
}

int vtkMonocleParameters::GetNumberOfParameters()
{
  return int(monocle::ParameterTable().size());
}

int vtkMonocleParameters::FindParameter(const char* vtkClass, const char* property)
{
  const auto& table = monocle::ParameterTable();
  for (size_t i = 0; vtkClass && property && i < table.size(); ++i)
  {
    if (std::string(vtkClass) == table[i].VtkClass && std::string(property) == table[i].Property)
    {
      return int(i);
    }
  }
  return -1;
}

int vtkMonocleParameters::FindSceneParameter(const char* group, const char* key)
{
  const auto& table = monocle::ParameterTable();
  for (size_t i = 0; group && key && *key && i < table.size(); ++i)
  {
    if (std::string(group) == table[i].Group && std::string(key) == table[i].Key)
    {
      return int(i);
    }
  }
  return -1;
}

const char* vtkMonocleParameters::GetGroup(int i)
{
  const auto* p = At(i);
  return p ? p->Group : nullptr;
}

const char* vtkMonocleParameters::GetSceneKey(int i)
{
  const auto* p = At(i);
  return p ? p->Key : nullptr;
}

const char* vtkMonocleParameters::GetVTKClass(int i)
{
  const auto* p = At(i);
  return p ? p->VtkClass : nullptr;
}

const char* vtkMonocleParameters::GetProperty(int i)
{
  const auto* p = At(i);
  return p ? p->Property : nullptr;
}

int vtkMonocleParameters::GetKind(int i)
{
  const auto* p = At(i);
  return p ? int(p->Kind) : -1;
}

double vtkMonocleParameters::GetDefault(int i)
{
  const auto* p = At(i);
  return p ? p->Default : 0;
}

double vtkMonocleParameters::GetMinimum(int i)
{
  const auto* p = At(i);
  return p ? p->Minimum : 0;
}

double vtkMonocleParameters::GetMaximum(int i)
{
  const auto* p = At(i);
  return p ? p->Maximum : 0;
}

const char* vtkMonocleParameters::GetUnit(int i)
{
  const auto* p = At(i);
  return p ? p->Unit : nullptr;
}

const char* vtkMonocleParameters::GetDescription(int i)
{
  const auto* p = At(i);
  return p ? p->Description : nullptr;
}

void vtkMonocleParameters::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfParameters: " << GetNumberOfParameters() << "\n";
}
