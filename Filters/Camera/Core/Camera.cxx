// SPDX-License-Identifier: BSD-3-Clause
#include "Camera.h"

#include "FileIO.h"
#include "Scene.h"

#include <cmath>
#include <cstdint>

namespace monocle
{

Camera Camera::Perspective(double focalLength, double principalX, double principalY)
{
  if (!(std::isfinite(focalLength) && focalLength > 0))
  {
    throw CameraError(
      "a perspective camera needs a finite focal length > 0, not " + std::to_string(focalLength));
  }
  if (!std::isfinite(principalX) || !std::isfinite(principalY))
  {
    throw CameraError("a perspective camera needs a finite principal point");
  }
  Camera c;
  c.Model = CameraModel::Perspective;
  c.FocalLength = focalLength;
  c.PrincipalPoint = { principalX, principalY };
  return c;
}

std::array<double, 2> Camera::Project(const std::array<double, 3>& point) const
{
  if (!this->IsPerspective())
  {
    return { point[0], point[1] };
  }
  if (!(point[2] < 0))
  {
    throw CameraError("a point at z = " + std::to_string(point[2]) +
      " is not in front of the perspective camera (which looks down −z from the origin)");
  }
  const double s = this->FocalLength / -point[2];
  return { this->PrincipalPoint[0] + s * point[0], this->PrincipalPoint[1] + s * point[1] };
}

CameraRay Camera::BackProject(const std::array<double, 2>& image) const
{
  CameraRay ray;
  if (!this->IsPerspective())
  {
    ray.Origin = { image[0], image[1], 0 };
    ray.Direction = { 0, 0, -1 };
    return ray;
  }
  const double dx = (image[0] - this->PrincipalPoint[0]) / this->FocalLength;
  const double dy = (image[1] - this->PrincipalPoint[1]) / this->FocalLength;
  const double n = std::sqrt(dx * dx + dy * dy + 1);
  ray.Direction = { dx / n, dy / n, -1 / n };
  return ray;
}

namespace
{
void CheckSize(double width, double height)
{
  if (!(std::isfinite(width) && std::isfinite(height) && width > 0 && height > 0))
  {
    throw CameraError("the photo's size must be positive, not " + std::to_string(width) + " × " +
      std::to_string(height));
  }
}
} // namespace

double FocalLengthFrom35mm(double focalLength35mm, double width, double height)
{
  CheckSize(width, height);
  if (!(std::isfinite(focalLength35mm) && focalLength35mm > 0))
  {
    throw CameraError("a 35 mm-equivalent focal length must be finite and > 0, not " +
      std::to_string(focalLength35mm));
  }
  return focalLength35mm * std::hypot(width, height) / FullFrameDiagonalMillimetres;
}

double FocalLength35mmFrom(double focalLength, double width, double height)
{
  CheckSize(width, height);
  if (!(std::isfinite(focalLength) && focalLength > 0))
  {
    throw CameraError("a focal length must be finite and > 0, not " + std::to_string(focalLength));
  }
  return focalLength * FullFrameDiagonalMillimetres / std::hypot(width, height);
}

namespace
{
/// Bounds-checked reads of a TIFF structure (EXIF's container) in either byte order.
struct TiffReader
{
  const unsigned char* Data;
  std::size_t Size;
  bool Little;

  bool U16(std::size_t at, unsigned& v) const
  {
    if (at + 2 > this->Size || at + 2 < at)
    {
      return false;
    }
    v = this->Little ? unsigned(this->Data[at]) | unsigned(this->Data[at + 1]) << 8
                     : unsigned(this->Data[at]) << 8 | unsigned(this->Data[at + 1]);
    return true;
  }
  bool U32(std::size_t at, std::uint32_t& v) const
  {
    unsigned a, b;
    if (!this->U16(at, a) || !this->U16(at + 2, b))
    {
      return false;
    }
    v = this->Little ? std::uint32_t(a) | std::uint32_t(b) << 16
                     : std::uint32_t(a) << 16 | std::uint32_t(b);
    return true;
  }
  /// The entry `tag` of the IFD at `ifd`: its type and the offset of its 4-byte value field.
  bool Find(std::size_t ifd, unsigned tag, unsigned& type, std::size_t& value) const
  {
    unsigned count;
    if (!this->U16(ifd, count))
    {
      return false;
    }
    for (unsigned k = 0; k < count; ++k)
    {
      const std::size_t entry = ifd + 2 + 12 * std::size_t(k);
      unsigned t;
      if (!this->U16(entry, t) || !this->U16(entry + 2, type))
      {
        return false;
      }
      if (t == tag)
      {
        value = entry + 8;
        return value + 4 <= this->Size;
      }
    }
    return false;
  }
};

std::optional<double> FromTiff(const unsigned char* data, std::size_t size)
{
  if (size < 8 || !((data[0] == 'I' && data[1] == 'I') || (data[0] == 'M' && data[1] == 'M')))
  {
    return std::nullopt;
  }
  const TiffReader tiff{ data, size, data[0] == 'I' };
  unsigned magic, type;
  std::uint32_t ifd0, exif;
  std::size_t value;
  if (!tiff.U16(2, magic) || magic != 42 || !tiff.U32(4, ifd0) ||
    !tiff.Find(ifd0, 0x8769, type, value) || !tiff.U32(value, exif) ||
    !tiff.Find(exif, 0xA405, type, value))
  {
    return std::nullopt;
  }
  unsigned mm = 0;
  if (type == 3) // SHORT, as the standard says
  {
    if (!tiff.U16(value, mm))
    {
      return std::nullopt;
    }
  }
  else if (type == 4) // LONG, seen in some writers
  {
    std::uint32_t v;
    if (!tiff.U32(value, v))
    {
      return std::nullopt;
    }
    mm = v > 100000 ? 0 : unsigned(v);
  }
  if (mm == 0)
  {
    return std::nullopt; // 0: unknown
  }
  return double(mm);
}
} // namespace

std::optional<double> ReadExifFocalLength35mm(const std::string& jpegBytes)
{
  const auto* d = reinterpret_cast<const unsigned char*>(jpegBytes.data());
  const std::size_t n = jpegBytes.size();
  if (n < 4 || d[0] != 0xFF || d[1] != 0xD8)
  {
    return std::nullopt;
  }
  std::size_t at = 2;
  while (at + 4 <= n && d[at] == 0xFF)
  {
    const unsigned marker = d[at + 1];
    if (marker == 0xDA || marker == 0xD9) // start of scan, end of image: no more metadata
    {
      break;
    }
    const std::size_t length = std::size_t(d[at + 2]) << 8 | d[at + 3];
    if (length < 2 || at + 2 + length > n)
    {
      break;
    }
    const unsigned char* body = d + at + 4;
    const std::size_t bodySize = length - 2;
    if (marker == 0xE1 && bodySize >= 6 && std::equal(body, body + 6, "Exif\0\0"))
    {
      if (auto f = FromTiff(body + 6, bodySize - 6))
      {
        return f;
      }
    }
    at += 2 + length;
  }
  return std::nullopt;
}

std::optional<double> ReadExifFocalLength35mmFile(const std::string& fileName)
{
  try
  {
    // the metadata sits in the first segments; 64 MiB bounds a hostile file
    return ReadExifFocalLength35mm(ReadFile(fileName, std::size_t(64) << 20));
  }
  catch (const std::exception&)
  {
    return std::nullopt;
  }
}

Camera CameraFromScene(const SceneCamera& camera, int width, int height)
{
  CheckSize(width, height);
  if (!camera.Perspective || !*camera.Perspective)
  {
    return Camera::Orthographic();
  }
  std::array<double, 2> p{ 0.5 * (width - 1), 0.5 * (height - 1) };
  if (camera.PrincipalPoint)
  {
    p = SceneToImageFrame(*camera.PrincipalPoint, height);
  }
  const double f = camera.FocalLength
    ? *camera.FocalLength
    : FocalLengthFrom35mm(camera.FocalLength35mm.value_or(0), width, height);
  return Camera::Perspective(f, p[0], p[1]);
}

} // namespace monocle
