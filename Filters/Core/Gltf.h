// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Gltf.h
 * @brief A textured triangle mesh as one self-contained glTF 2.0 file (.gltf, JSON with the
 *        binary buffer and the PNG or JPEG texture embedded as base64 data URIs).
 *
 * Contract: one scene, one node, one mesh, one primitive (mode TRIANGLES) with attributes
 * POSITION (VEC3 float, with min/max), NORMAL (if given), TEXCOORD_0 (if given) and unsigned-int
 * indices; one material (metallic 0, roughness 1, double-sided, baseColorTexture when a texture is
 * given) whose sampler filters LINEARly (magFilter 9729, minFilter 9987 — mip-mapped linear) and
 * clamps to the edge (33071), because a photo's texture magnified by a viewer must not turn into
 * blocks. Texture coordinates are given in VTK's convention (t = 0 at the image's bottom row) and
 * written in glTF's (v = 0 at the top): v = 1 − t. Positions are written as given (Monocle's
 * image frame: pixels, y up, z towards the viewer, which glTF's +Y up, +Z forward convention
 * matches). The output depends only on the input: the same mesh gives the same bytes.
 * Throws std::invalid_argument for arrays of inconsistent sizes, indices out of range, or an image
 * that is neither PNG nor JPEG (the two formats glTF 2.0 allows).
 */
#ifndef monocle_Gltf_h
#define monocle_Gltf_h

#include <cstdint>
#include <string>
#include <vector>

namespace monocle
{
struct TexturedMesh
{
  std::vector<float> Positions;          ///< 3 per vertex
  std::vector<float> Normals;            ///< 3 per vertex, or empty
  std::vector<float> TextureCoordinates; ///< 2 per vertex (VTK's s, t), or empty
  std::vector<std::uint32_t> Triangles;  ///< 3 vertex indices per triangle
};

/// `image` is the texture file's bytes, PNG or JPEG (told apart by their signatures; empty: no
/// texture); `name` names the mesh and node. Throws std::invalid_argument for other images.
std::string WriteGltf(const TexturedMesh& mesh, const std::string& image, const std::string& name);

std::string Base64(const std::string& bytes);
} // namespace monocle

#endif
