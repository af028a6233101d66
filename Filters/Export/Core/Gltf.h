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
 *
 * The photo's camera (issue 18, optional): a second node of the scene, named "photo camera",
 * whose camera sees the model as the photo does, so that a viewer opening the file can show the
 * photo's view (Camera.h's frame; glTF cameras look down their node's −Z with +Y up, as both of
 * Monocle's do, so the node is only translated):
 *  - perspective: at the origin; yfov = 2·atan(Height / (2·FocalLength)), aspectRatio =
 *    Width / Height, znear = half the model's nearest distance −max Z (1e-3 of its farthest when
 *    the model reaches z ≥ 0), zfar = twice its farthest −min Z. glTF has no principal point:
 *    the view is the photo's when the principal point is the photo's centre (Camera.h's
 *    default), else the photo shifted by the difference;
 *  - orthographic: at (CentreX, CentreY, max Z + D), D = max(Width, Height); xmag = Width / 2,
 *    ymag = Height / 2, znear = D / 2, zfar = 2·D + (max Z − min Z).
 * Throws std::invalid_argument for arrays of inconsistent sizes, indices out of range, an image
 * that is neither PNG nor JPEG (the two formats glTF 2.0 allows), or a camera whose size or focal
 * length is not finite and positive.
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

/// The photo's camera in a glTF file (see the contract above), in the model's units.
struct GltfCamera
{
  bool Perspective = false;
  double FocalLength = 0;          ///< perspective: the focal length
  double Width = 0, Height = 0;    ///< the photo's size
  double CentreX = 0, CentreY = 0; ///< orthographic: the photo's centre in the model frame
};

/// `image` is the texture file's bytes, PNG or JPEG (told apart by their signatures; empty: no
/// texture); `name` names the mesh and node; `camera`, when given, adds the photo's camera.
/// Throws std::invalid_argument for other images and invalid cameras.
std::string WriteGltf(const TexturedMesh& mesh, const std::string& image, const std::string& name,
  const GltfCamera* camera = nullptr);

std::string Base64(const std::string& bytes);
} // namespace monocle

#endif
