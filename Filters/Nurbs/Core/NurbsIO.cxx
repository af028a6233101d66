// SPDX-License-Identifier: BSD-3-Clause
#include "NurbsIO.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

namespace
{
/// Reading OBJ's free-form curves one line at a time: the vertices so far, and the curve being
/// read between its cstype and its end (with Monocle's comments for its dimension and closure).
class ObjCurveReader
{
public:
  std::vector<NurbsCurve> Curves;

  /// one line (numbered from 1); NurbsError naming the line on a fault
  void Line(const std::string& line, int number)
  {
    this->Number = number;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key))
    {
      return;
    }
    if (key == "#")
    {
      this->Comment(words);
    }
    else if (key == "v")
    {
      this->Vertex(words);
    }
    else if (key == "cstype")
    {
      this->CurveType(words);
    }
    else if (key == "deg")
    {
      if (!(words >> this->Degree) || this->Degree < 1)
      {
        this->Fail("deg needs a positive degree");
      }
    }
    else if (key == "curv")
    {
      this->Curv(words);
    }
    else if (key == "parm")
    {
      this->Parm(words);
    }
    else if (key == "end")
    {
      this->End();
    }
  }

  void Finish() const
  {
    if (this->InCurve)
    {
      throw NurbsError("OBJ: the last curve has no 'end'");
    }
  }

private:
  std::vector<std::vector<double>> Vertices; // x y z w
  int Number = 0;
  int Degree = -1, Dimension = 3;
  bool Rational = false, Closed = false, InCurve = false;
  std::vector<int> Indices;
  std::vector<double> Knots;

  [[noreturn]] void Fail(const std::string& why) const
  {
    throw NurbsError("OBJ line " + std::to_string(this->Number) + ": " + why);
  }

  /// "# monocle dimension 2", "# monocle closed": what OBJ cannot say
  void Comment(std::istringstream& words)
  {
    std::string tag, what;
    if (words >> tag >> what && tag == "monocle")
    {
      if (what == "dimension")
      {
        int d = 0;
        words >> d;
        this->Dimension = d;
      }
      else if (what == "closed")
      {
        this->Closed = true;
      }
    }
  }

  void Vertex(std::istringstream& words)
  {
    std::vector<double> v;
    double x;
    while (words >> x)
    {
      v.push_back(x);
    }
    if (v.size() < 3 || v.size() > 4)
    {
      this->Fail("a vertex needs x y z and an optional weight");
    }
    if (v.size() == 3)
    {
      v.push_back(1.0);
    }
    this->Vertices.push_back(v);
  }

  void CurveType(std::istringstream& words)
  {
    std::string a, b;
    words >> a;
    this->Rational = a == "rat";
    if (this->Rational)
    {
      words >> b;
      a = b;
    }
    if (a != "bspline")
    {
      this->Fail("only B-spline curves (cstype [rat] bspline) are read, not '" + a + "'");
    }
    this->InCurve = true;
  }

  /// the parameter range and the control points (1-based, or negative: from the last vertex)
  void Curv(std::istringstream& words)
  {
    double u0, u1;
    if (!(words >> u0 >> u1))
    {
      this->Fail("curv needs its parameter range");
    }
    int i;
    while (words >> i)
    {
      const int index = i > 0 ? i - 1 : int(this->Vertices.size()) + i;
      if (index < 0 || index >= int(this->Vertices.size()))
      {
        this->Fail("vertex " + std::to_string(i) + " does not exist");
      }
      this->Indices.push_back(index);
    }
  }

  void Parm(std::istringstream& words)
  {
    std::string u;
    words >> u;
    if (u != "u")
    {
      this->Fail("a curve's parm must be 'u'");
    }
    double k;
    while (words >> k)
    {
      this->Knots.push_back(k);
    }
  }

  /// the curve complete: built (NurbsCurve checks its knots and weights), the state reset
  void End()
  {
    if (!this->InCurve || this->Degree < 1 || this->Indices.empty())
    {
      this->Fail("'end' without a complete curve (cstype, deg, curv, parm)");
    }
    if (this->Dimension != 2 && this->Dimension != 3)
    {
      this->Fail("dimension must be 2 or 3");
    }
    std::vector<double> control, weights;
    for (int index : this->Indices)
    {
      const std::vector<double>& v = this->Vertices[index];
      control.insert(control.end(), v.begin(), v.begin() + this->Dimension);
      weights.push_back(this->Rational ? v[3] : 1.0);
    }
    try
    {
      this->Curves.emplace_back(
        this->Degree + 1, this->Dimension, this->Knots, control, weights, this->Closed);
    }
    catch (const NurbsError& e)
    {
      this->Fail(e.what());
    }
    this->Degree = -1;
    this->Dimension = 3;
    this->Rational = this->Closed = this->InCurve = false;
    this->Indices.clear();
    this->Knots.clear();
  }
};
} // namespace

std::vector<NurbsCurve> ReadNurbsOBJ(const std::string& text)
{
  ObjCurveReader reader;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    reader.Line(line, ++number);
  }
  reader.Finish();
  return std::move(reader.Curves);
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
