// SPDX-License-Identifier: BSD-3-Clause
#include "NurbsIO.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace monocle
{
namespace
{
std::ostream& Exact(std::ostream& os)
{
  return os << std::setprecision(std::numeric_limits<double>::max_digits10);
}
} // namespace

std::string WriteNurbsOBJ(const std::vector<NurbsCurve>& curves)
{
  std::ostringstream os;
  Exact(os);
  os << "# NURBS curves written by Monocle (free-form OBJ)\n";
  int vertices = 0;
  for (const NurbsCurve& c : curves)
  {
    const int n = c.GetNumberOfControlPoints(), dim = c.GetDimension();
    bool rational = false;
    for (double w : c.GetWeights())
    {
      rational = rational || w != 1.0;
    }
    for (int i = 0; i < n; ++i)
    {
      const double* p = &c.GetControlPoints()[std::size_t(i) * dim];
      os << "v " << p[0] << " " << p[1] << " " << (dim == 3 ? p[2] : 0.0);
      if (rational)
      {
        os << " " << c.GetWeights()[i];
      }
      os << "\n";
    }
    if (dim == 2)
    {
      os << "# monocle dimension 2\n";
    }
    if (c.IsClosed())
    {
      os << "# monocle closed\n";
    }
    os << "cstype " << (rational ? "rat " : "") << "bspline\n";
    os << "deg " << c.GetOrder() - 1 << "\n";
    os << "curv " << c.GetFirstParameter() << " " << c.GetLastParameter();
    for (int i = 0; i < n; ++i)
    {
      os << " " << vertices + i + 1;
    }
    os << "\nparm u";
    for (double k : c.GetKnots())
    {
      os << " " << k;
    }
    os << "\nend\n";
    vertices += n;
  }
  return os.str();
}

std::vector<NurbsCurve> ReadNurbsOBJ(const std::string& text)
{
  std::vector<std::vector<double>> vertices; // x y z w
  std::vector<NurbsCurve> curves;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  int degree = -1, dimension = 3;
  bool rational = false, closed = false, inCurve = false;
  std::vector<int> indices;
  std::vector<double> knots;
  const auto fail = [&](const std::string& why)
  { throw NurbsError("OBJ line " + std::to_string(number) + ": " + why); };
  while (std::getline(in, line))
  {
    ++number;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key))
    {
      continue;
    }
    if (key == "#")
    {
      std::string tag, what;
      if (words >> tag >> what && tag == "monocle")
      {
        if (what == "dimension")
        {
          int d = 0;
          words >> d;
          dimension = d;
        }
        else if (what == "closed")
        {
          closed = true;
        }
      }
      continue;
    }
    if (key == "v")
    {
      std::vector<double> v;
      double x;
      while (words >> x)
      {
        v.push_back(x);
      }
      if (v.size() < 3 || v.size() > 4)
      {
        fail("a vertex needs x y z and an optional weight");
      }
      if (v.size() == 3)
      {
        v.push_back(1.0);
      }
      vertices.push_back(v);
    }
    else if (key == "cstype")
    {
      std::string a, b;
      words >> a;
      rational = a == "rat";
      if (rational)
      {
        words >> b;
        a = b;
      }
      if (a != "bspline")
      {
        fail("only B-spline curves (cstype [rat] bspline) are read, not '" + a + "'");
      }
      inCurve = true;
    }
    else if (key == "deg")
    {
      if (!(words >> degree) || degree < 1)
      {
        fail("deg needs a positive degree");
      }
    }
    else if (key == "curv")
    {
      double u0, u1;
      if (!(words >> u0 >> u1))
      {
        fail("curv needs its parameter range");
      }
      int i;
      while (words >> i)
      {
        const int index = i > 0 ? i - 1 : int(vertices.size()) + i;
        if (index < 0 || index >= int(vertices.size()))
        {
          fail("vertex " + std::to_string(i) + " does not exist");
        }
        indices.push_back(index);
      }
    }
    else if (key == "parm")
    {
      std::string u;
      words >> u;
      if (u != "u")
      {
        fail("a curve's parm must be 'u'");
      }
      double k;
      while (words >> k)
      {
        knots.push_back(k);
      }
    }
    else if (key == "end")
    {
      if (!inCurve || degree < 1 || indices.empty())
      {
        fail("'end' without a complete curve (cstype, deg, curv, parm)");
      }
      if (dimension != 2 && dimension != 3)
      {
        fail("dimension must be 2 or 3");
      }
      std::vector<double> control, weights;
      for (int index : indices)
      {
        const std::vector<double>& v = vertices[index];
        control.insert(control.end(), v.begin(), v.begin() + dimension);
        weights.push_back(rational ? v[3] : 1.0);
      }
      try
      {
        curves.emplace_back(degree + 1, dimension, knots, control, weights, closed);
      }
      catch (const NurbsError& e)
      {
        fail(e.what());
      }
      degree = -1;
      dimension = 3;
      rational = closed = inCurve = false;
      indices.clear();
      knots.clear();
    }
  }
  if (inCurve)
  {
    throw NurbsError("OBJ: the last curve has no 'end'");
  }
  return curves;
}

std::string WriteNurbsJSON(const std::vector<NurbsCurve>& curves)
{
  nlohmann::json all = nlohmann::json::array();
  for (const NurbsCurve& c : curves)
  {
    nlohmann::json points = nlohmann::json::array();
    const int dim = c.GetDimension();
    for (int i = 0; i < c.GetNumberOfControlPoints(); ++i)
    {
      const double* p = &c.GetControlPoints()[std::size_t(i) * dim];
      points.push_back(std::vector<double>(p, p + dim));
    }
    all.push_back({ { "order", c.GetOrder() }, { "dimension", dim }, { "closed", c.IsClosed() },
      { "knots", c.GetKnots() }, { "controlPoints", points }, { "weights", c.GetWeights() } });
  }
  const nlohmann::json document = { { "format", "monocle-nurbs" }, { "version", 1 },
    { "curves", all } };
  return document.dump(2) + "\n";
}

std::vector<NurbsCurve> ReadNurbsJSON(const std::string& text)
{
  nlohmann::json document;
  try
  {
    document = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw NurbsError(std::string("JSON: not valid JSON: ") + e.what());
  }
  const auto require = [](bool ok, const std::string& field)
  {
    if (!ok)
    {
      throw NurbsError("JSON: field '" + field + "' is missing or of the wrong type");
    }
  };
  require(document.is_object() && document.value("format", "") == "monocle-nurbs", "format");
  require(document.contains("version") && document["version"].is_number_integer(), "version");
  if (document["version"].get<int>() != 1)
  {
    throw NurbsError("JSON: version " + document["version"].dump() + " is not supported (1 is)");
  }
  require(document.contains("curves") && document["curves"].is_array(), "curves");
  std::vector<NurbsCurve> curves;
  int index = 0;
  for (const nlohmann::json& c : document["curves"])
  {
    const std::string at = "curves[" + std::to_string(index++) + "].";
    require(c.is_object(), at.substr(0, at.size() - 1));
    require(c.contains("order") && c["order"].is_number_integer(), at + "order");
    require(c.contains("dimension") && c["dimension"].is_number_integer(), at + "dimension");
    require(c.contains("knots") && c["knots"].is_array(), at + "knots");
    require(c.contains("controlPoints") && c["controlPoints"].is_array(), at + "controlPoints");
    const int dim = c["dimension"].get<int>();
    std::vector<double> knots, control, weights;
    for (const auto& k : c["knots"])
    {
      require(k.is_number(), at + "knots");
      knots.push_back(k.get<double>());
    }
    for (const auto& p : c["controlPoints"])
    {
      require(p.is_array() && int(p.size()) == dim, at + "controlPoints");
      for (const auto& x : p)
      {
        require(x.is_number(), at + "controlPoints");
        control.push_back(x.get<double>());
      }
    }
    if (c.contains("weights"))
    {
      require(c["weights"].is_array(), at + "weights");
      for (const auto& w : c["weights"])
      {
        require(w.is_number(), at + "weights");
        weights.push_back(w.get<double>());
      }
    }
    const bool closed = c.contains("closed") && c["closed"].is_boolean() && c["closed"].get<bool>();
    try
    {
      curves.emplace_back(c["order"].get<int>(), dim, knots, control, weights, closed);
    }
    catch (const NurbsError& e)
    {
      throw NurbsError("JSON: " + at.substr(0, at.size() - 1) + ": " + e.what());
    }
  }
  return curves;
}

} // namespace monocle
