// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parameters.h
 * @brief The one table of Monocle's free parameters: for each, its scene-file key, its VTK and
 *        ParaView property, its kind, default, valid range, unit and a one-line description.
 *
 * Why one table: a parameter used to be typed in four places (the Core struct, the VTK filter,
 * the plug-in XML, the README) and its range in three (the scene reader, the VTK clamp, the
 * XML domain), and they drifted. Now:
 * - the **default** is the Core parameter struct's member initialiser (`SaliencyParameters`,
 *   `EdgeTracerParameters`, `NurbsFitParameters`, `GeneralizedCylinderParameters`,
 *   `SymmetricParameters`); the table reads it from a default-constructed struct. A parameter
 *   that only the VTK layer has (e.g. `Capping`) has its default here;
 * - the **range** is written here once; the scene file reads and writes through this table
 *   (Scene.cxx), so a scene value outside it is refused with the key's name;
 * - the VTK filters' defaults and clamps, the plug-in XML's `default_values` and range domains
 *   (which must lie inside the range: a slider's span is the XML's choice) and
 *   `docs/PARAMETERS.md` are checked against this table by the test `Python.ParametersAgree`
 *   (Testing/Python/TestParameters.py), which also regenerates the document.
 * The VTK class `vtkMonocleParameters` exposes the table to C++, Python and ParaView users.
 *
 * Contract: keys are unique within a group; properties are unique within a VTK class;
 * Minimum ≤ Default ≤ Maximum; an Integer's bounds are integers; a Boolean's are 0 and 1.
 */
#ifndef MonocleParameters_h
#define MonocleParameters_h

#include <optional>
#include <string>
#include <vector>

namespace monocle
{
struct Scene;

enum class ParameterKind
{
  Real = 0,    ///< a double
  Integer = 1, ///< an int (enumerations too: their Core and VTK values are the same integers)
  Boolean = 2  ///< a bool (0 or 1 in VTK and the XML)
};

struct ParameterSpec
{
  const char* Group;    ///< the paper's stage and scene group: saliency, tracing, fitting, ...
  const char* Key;      ///< scene-file key in that group; empty when the scene does not store it
  const char* VtkClass; ///< the VTK filter that has the property
  const char* Property; ///< VTK property (Set/Get + Property) and ParaView property name
  ParameterKind Kind;
  double Default;
  double Minimum; ///< valid range, inclusive (the scene refuses values outside it; VTK clamps)
  double Maximum;
  const char* Unit;        ///< "px", "degrees", "" ...
  const char* Description; ///< one line, the paper's words

  /// The scene's optional value for this parameter (exactly one is non-null when Key is set).
  std::optional<double>* (*RealField)(Scene&) = nullptr;
  std::optional<int>* (*IntegerField)(Scene&) = nullptr;
  std::optional<bool>* (*BooleanField)(Scene&) = nullptr;
};

/// Every parameter, grouped by the paper's order of stages (§2.1, §2.2–2.3, §3, §4.1, §4.2).
const std::vector<ParameterSpec>& ParameterTable();

/// The groups of the scene file, in the file's order ("saliency", "tracing", "fitting",
/// "cylinders", "symmetry").
const std::vector<std::string>& ParameterGroups();

/// The entry of a group's key or of a class's property; throws std::out_of_range when absent.
const ParameterSpec& FindParameterByKey(const std::string& group, const std::string& key);
const ParameterSpec& FindParameterByProperty(
  const std::string& vtkClass, const std::string& property);
}

#endif
