// SPDX-License-Identifier: BSD-3-Clause
// Private to Scene*.cxx (not installed): what the scene file's reading (Scene.cxx), its
// cross-reference checks (SceneRelations.cxx) and its writing (SceneWriter.cxx) share.
#ifndef MonocleSceneInternal_h
#define MonocleSceneInternal_h

#include "Scene.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <set>
#include <string>

namespace monocle
{
namespace detail
{
using json = nlohmann::json;

/// Every fault in a scene file is a SceneError naming the JSON path of the value at fault.
[[noreturn]] inline void Fail(const std::string& path, const std::string& what)
{
  throw SceneError(path + ": " + what);
}

inline std::string TypeName(const json& j)
{
  return j.type_name();
}

/// One JSON object being read: refuses keys it was not asked for, names the path in errors.
class ObjectReader
{
public:
  ObjectReader(const json& object, std::string path)
    : Object(object)
    , Path(std::move(path))
  {
    if (!this->Object.is_object())
    {
      Fail(this->Path, "expected an object, found " + TypeName(this->Object));
    }
  }

  std::string Child(const std::string& key) const
  {
    return this->Path.empty() ? key : this->Path + "." + key;
  }

  const json* Find(const std::string& key)
  {
    this->Known.insert(key);
    auto it = this->Object.find(key);
    return it == this->Object.end() ? nullptr : &*it;
  }

  const json& Require(const std::string& key)
  {
    const json* j = this->Find(key);
    if (!j)
    {
      Fail(this->Child(key), "missing");
    }
    return *j;
  }

  void Number(const std::string& key, std::optional<double>& value, double lo, double hi)
  {
    if (const json* j = this->Find(key))
    {
      value = ReadNumber(*j, this->Child(key), lo, hi);
    }
  }

  void Integer(const std::string& key, std::optional<int>& value, int lo, int hi)
  {
    if (const json* j = this->Find(key))
    {
      value = ReadInteger(*j, this->Child(key), lo, hi);
    }
  }

  void Boolean(const std::string& key, std::optional<bool>& value)
  {
    if (const json* j = this->Find(key))
    {
      if (!j->is_boolean())
      {
        Fail(this->Child(key), "expected true or false, found " + TypeName(*j));
      }
      value = j->get<bool>();
    }
  }

  /// every key of the object must have been asked for
  void Finish() const
  {
    for (auto it = this->Object.begin(); it != this->Object.end(); ++it)
    {
      if (!this->Known.count(it.key()))
      {
        Fail(this->Child(it.key()), "unknown key");
      }
    }
  }

  static double ReadNumber(const json& j, const std::string& path, double lo, double hi)
  {
    if (!j.is_number())
    {
      Fail(path, "expected a number, found " + TypeName(j));
    }
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
    {
      Fail(path, "must be a number in [" + Format(lo) + ", " + Format(hi) + "], not " + j.dump());
    }
    return v;
  }

  static int ReadInteger(const json& j, const std::string& path, int lo, int hi)
  {
    if (!j.is_number_integer())
    {
      Fail(path, "expected an integer, found " + (j.is_number() ? j.dump() : TypeName(j)));
    }
    const auto v = j.get<long long>();
    if (v < lo || v > hi)
    {
      Fail(path,
        "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " +
          j.dump());
    }
    return static_cast<int>(v);
  }

  static std::array<double, 2> ReadPoint(const json& j, const std::string& path)
  {
    if (!j.is_array() || j.size() != 2)
    {
      Fail(path, "expected [x, y], found " + (j.is_array() ? j.dump() : TypeName(j)));
    }
    return { ReadNumber(j[0], path + "[0]", -1e9, 1e9), ReadNumber(j[1], path + "[1]", -1e9, 1e9) };
  }

  static std::string Format(double v) { return json(v).dump(); }

private:
  const json& Object;
  std::string Path;
  std::set<std::string> Known;
};

/// The references between a parsed scene's curves, parts and surfaces: unique ids, partners
/// naming each other (§4.2), surfaces naming existing curves once, an acyclic part graph (§4.1).
/// Throws SceneError naming the path of the first fault.
void CheckRelations(const Scene& scene);
} // namespace detail
} // namespace monocle

#endif
