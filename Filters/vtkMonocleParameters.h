// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMonocleParameters
 * @brief Monocle's table of free parameters, for C++, Python and ParaView users: for each, the
 *        scene-file group and key, the VTK class and property, the kind, default and valid range,
 *        unit and a one-line description.
 *
 * This is the table of Filters/Core/Parameters.h (the single place ranges are written; defaults
 * are the Core parameter structs'), read only. The filters' defaults and clamps, the plug-in
 * XML's defaults and domains, the scene file's keys and `docs/PARAMETERS.md` agree with it, which
 * the test `Python.ParametersAgree` checks. Indices run from 0 to GetNumberOfParameters() − 1 in
 * the paper's order of stages; an index outside warns and gives nullptr / 0.
 *
 * @code{.py}
 * from monocle import vtkMonocleParameters as P
 * i = P.FindParameter("vtkMonocleEdgeTracer", "SearchRadius")
 * P.GetDefault(i), P.GetMinimum(i), P.GetMaximum(i), P.GetSceneKey(i)  # 8.0 0.5 1000.0
 * 'searchRadius'
 * @endcode
 */
#ifndef vtkMonocleParameters_h
#define vtkMonocleParameters_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkObject.h"

class MONOCLEFILTERS_EXPORT vtkMonocleParameters : public vtkObject
{
public:
  static vtkMonocleParameters* New();
  vtkTypeMacro(vtkMonocleParameters, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Kinds
  {
    REAL = 0,
    INTEGER = 1,
    BOOLEAN = 2
  };

  static int GetNumberOfParameters();
  /// the index of a VTK class's property, or −1
  static int FindParameter(const char* vtkClass, const char* property);
  /// the index of a scene group's key ("tracing", "searchRadius"), or −1
  static int FindSceneParameter(const char* group, const char* key);

  static const char* GetGroup(int i);    ///< "saliency", "tracing", "fitting", ...
  static const char* GetSceneKey(int i); ///< "" when the scene file does not store it
  static const char* GetVTKClass(int i); ///< "vtkMonocleEdgeTracer", ...
  static const char* GetProperty(int i); ///< "SearchRadius": Set/Get + this, and the XML name
  static int GetKind(int i);             ///< REAL, INTEGER or BOOLEAN; −1 outside
  static double GetDefault(int i);
  static double GetMinimum(int i);
  static double GetMaximum(int i);
  static const char* GetUnit(int i);
  static const char* GetDescription(int i);

protected:
  vtkMonocleParameters() = default;
  ~vtkMonocleParameters() override = default;

private:
  vtkMonocleParameters(const vtkMonocleParameters&) = delete;
  void operator=(const vtkMonocleParameters&) = delete;
};

#endif
