// SPDX-License-Identifier: BSD-3-Clause
#include "Gltf.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace monocle
{
std::string Base64(const std::string& bytes)
{
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3)
  {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
      (unsigned char)bytes[i + 2];
    out += alphabet[v >> 18];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i < bytes.size())
  {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (unsigned char)bytes[i] << 16 | (two ? (unsigned char)bytes[i + 1] << 8 : 0);
    out += alphabet[v >> 18];
    out += alphabet[(v >> 12) & 63];
    out += two ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace
{
using json = nlohmann::ordered_json;

constexpr int ArrayBuffer = 34962, ElementArrayBuffer = 34963, Float = 5126, UInt = 5125;

/// Gltf.h's contract on the inputs: a PNG or JPEG texture (or none), consistent mesh arrays,
/// a camera with a finite positive photo size and focal length or a finite centre.
void CheckGltfInput(const TexturedMesh& mesh, const std::string& png, bool isPNG, bool isJPEG,
  const GltfCamera* camera)
{
  if (!png.empty() && !isPNG && !isJPEG)
  {
    throw std::invalid_argument("WriteGltf: the texture is neither PNG nor JPEG");
  }
  const std::size_t n = mesh.Positions.size() / 3;
  if (mesh.Positions.size() % 3 || n == 0 ||
    (!mesh.Normals.empty() && mesh.Normals.size() != 3 * n) ||
    (!mesh.TextureCoordinates.empty() && mesh.TextureCoordinates.size() != 2 * n) ||
    mesh.Triangles.empty() || mesh.Triangles.size() % 3)
  {
    throw std::invalid_argument("WriteGltf: inconsistent or empty mesh arrays");
  }
  if (*std::max_element(mesh.Triangles.begin(), mesh.Triangles.end()) >= n)
  {
    throw std::invalid_argument("WriteGltf: a triangle index is out of range");
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (camera &&
    (!positive(camera->Width) || !positive(camera->Height) ||
      (camera->Perspective && !positive(camera->FocalLength)) ||
      (!camera->Perspective &&
        (!std::isfinite(camera->CentreX) || !std::isfinite(camera->CentreY)))))
  {
    throw std::invalid_argument("WriteGltf: the camera needs a finite positive photo size and "
                                "focal length (perspective) or a finite centre (orthographic)");
  }
}

/// The one binary buffer, its views and their accessors, filled in the order of the glTF file.
struct GltfBuffers
{
  std::string Buffer;
  json Views = json::array(), Accessors = json::array(), Attributes;

  // each view starts on a 4-byte boundary (all components here are 4 bytes)
  std::size_t AddView(const void* data, std::size_t bytes, int target)
  {
    json view;
    view["buffer"] = 0;
    view["byteOffset"] = this->Buffer.size();
    view["byteLength"] = bytes;
    view["target"] = target;
    this->Buffer.append(static_cast<const char*>(data), bytes);
    this->Views.push_back(view);
    return this->Views.size() - 1;
  }

  std::size_t AddAccessor(std::size_t view, int componentType, std::size_t count, const char* type)
  {
    json accessor;
    accessor["bufferView"] = view;
    accessor["componentType"] = componentType;
    accessor["count"] = count;
    accessor["type"] = type;
    this->Accessors.push_back(accessor);
    return this->Accessors.size() - 1;
  }
};

/// the positions' bounding box (glTF requires POSITION's min and max)
void BoundingBox(const TexturedMesh& mesh, float lo[3], float hi[3])
{
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::numeric_limits<float>::max();
    hi[k] = std::numeric_limits<float>::lowest();
  }
  for (std::size_t i = 0; i < mesh.Positions.size() / 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], mesh.Positions[3 * i + k]);
      hi[k] = std::max(hi[k], mesh.Positions[3 * i + k]);
    }
  }
}

/// The photo's view (Gltf.h): glTF cameras look down their node's −Z with +Y up, like the
/// photo's, so the node is only translated; near and far from the model's depth range.
void AddPhotoCamera(json& root, const GltfCamera& camera, const float lo[3], const float hi[3])
{
  const double nearest = -double(hi[2]), farthest = -double(lo[2]);
  json node = { { "name", "photo camera" }, { "camera", 0 } };
  json description;
  if (camera.Perspective)
  {
    const double znear = nearest > 0 ? 0.5 * nearest : 1e-3 * std::max(farthest, 1.0);
    description = { { "type", "perspective" },
      { "perspective",
        { { "yfov", 2 * std::atan(camera.Height / (2 * camera.FocalLength)) },
          { "aspectRatio", camera.Width / camera.Height }, { "znear", znear },
          { "zfar", std::max(2 * farthest, 4 * znear) } } } };
  }
  else
  {
    const double d = std::max(camera.Width, camera.Height);
    node["translation"] = { camera.CentreX, camera.CentreY, double(hi[2]) + d };
    description = { { "type", "orthographic" },
      { "orthographic",
        { { "xmag", 0.5 * camera.Width }, { "ymag", 0.5 * camera.Height }, { "znear", 0.5 * d },
          { "zfar", 2 * d + double(hi[2] - lo[2]) } } } };
  }
  root["nodes"].push_back(node);
  root["cameras"] = json::array({ description });
}

/// the one material: matte, double-sided (the surfaces are open), textured with the photo
void AddMaterial(json& root, const std::string& name, bool textured)
{
  json pbr;
  pbr["metallicFactor"] = 0.0;
  pbr["roughnessFactor"] = 1.0;
  if (textured)
  {
    pbr["baseColorTexture"] = { { "index", 0 } };
  }
  json material;
  material["name"] = name;
  material["pbrMetallicRoughness"] = pbr;
  material["doubleSided"] = true;
  root["materials"] = json::array({ material });
  if (textured)
  {
    root["samplers"] = json::array(
      { { { "magFilter", 9729 }, { "minFilter", 9987 }, { "wrapS", 33071 }, { "wrapT", 33071 } } });
    root["images"] = json::array({ { { "uri", "@MONOCLE_IMAGE@" }, { "name", name } } });
    root["textures"] = json::array({ { { "sampler", 0 }, { "source", 0 } } });
  }
}

void Splice(std::string& text, const std::string& placeholder, const std::string& value)
{
  const auto at = text.find(placeholder);
  if (at != std::string::npos)
  {
    text.replace(at, placeholder.size(), value);
  }
}
} // namespace

std::string WriteGltf(const TexturedMesh& mesh, const std::string& png, const std::string& name,
  const GltfCamera* camera)
{
  const bool isPNG = png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  const bool isJPEG = png.size() > 3 && png.compare(0, 3, "\xff\xd8\xff") == 0;
  CheckGltfInput(mesh, png, isPNG, isJPEG, camera);
  const std::size_t n = mesh.Positions.size() / 3;

  // the buffer: positions (with their bounds), normals, texture coordinates, triangles
  GltfBuffers buffers;
  float lo[3], hi[3];
  BoundingBox(mesh, lo, hi);
  std::size_t a = buffers.AddAccessor(
    buffers.AddView(mesh.Positions.data(), 4 * mesh.Positions.size(), ArrayBuffer), Float, n,
    "VEC3");
  buffers.Accessors[a]["min"] = { lo[0], lo[1], lo[2] };
  buffers.Accessors[a]["max"] = { hi[0], hi[1], hi[2] };
  buffers.Attributes["POSITION"] = a;
  if (!mesh.Normals.empty())
  {
    buffers.Attributes["NORMAL"] = buffers.AddAccessor(
      buffers.AddView(mesh.Normals.data(), 4 * mesh.Normals.size(), ArrayBuffer), Float, n, "VEC3");
  }
  const bool textured = !mesh.TextureCoordinates.empty() && !png.empty();
  if (textured)
  {
    std::vector<float> uv(mesh.TextureCoordinates);
    for (std::size_t i = 1; i < uv.size(); i += 2)
    {
      uv[i] = 1.0f - uv[i]; // VTK's t = 0 is the image's bottom row, glTF's v = 0 its top
    }
    buffers.Attributes["TEXCOORD_0"] =
      buffers.AddAccessor(buffers.AddView(uv.data(), 4 * uv.size(), ArrayBuffer), Float, n, "VEC2");
  }
  const std::size_t indices = buffers.AddAccessor(
    buffers.AddView(mesh.Triangles.data(), 4 * mesh.Triangles.size(), ElementArrayBuffer), UInt,
    mesh.Triangles.size(), "SCALAR");

  // the scene: the mesh's node, and the photo's camera when given
  json root;
  root["asset"] = { { "version", "2.0" }, { "generator", "Monocle" } };
  root["scene"] = 0;
  root["scenes"] = json::array({ { { "nodes", camera ? json{ 0, 1 } : json{ 0 } } } });
  root["nodes"] = json::array({ { { "mesh", 0 }, { "name", name } } });
  if (camera)
  {
    AddPhotoCamera(root, *camera, lo, hi);
  }
  json primitive;
  primitive["attributes"] = buffers.Attributes;
  primitive["indices"] = indices;
  primitive["material"] = 0;
  primitive["mode"] = 4;
  root["meshes"] = json::array({ { { "name", name }, { "primitives", { primitive } } } });
  AddMaterial(root, name, textured);
  root["accessors"] = buffers.Accessors;
  root["bufferViews"] = buffers.Views;
  root["buffers"] =
    json::array({ { { "byteLength", buffers.Buffer.size() }, { "uri", "@MONOCLE_BUFFER@" } } });
  // the data URIs are spliced in after dump(): base64 needs no escaping, and running megabytes
  // through the JSON string escaper took longer than everything else here
  std::string text = root.dump(1) + "\n";
  if (textured)
  {
    Splice(text, "@MONOCLE_IMAGE@",
      std::string(isPNG ? "data:image/png" : "data:image/jpeg") + ";base64," + Base64(png));
  }
  Splice(
    text, "@MONOCLE_BUFFER@", "data:application/octet-stream;base64," + Base64(buffers.Buffer));
  return text;
}
} // namespace monocle
