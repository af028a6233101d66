// SPDX-License-Identifier: BSD-3-Clause
#include "FileIO.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace monocle
{
namespace
{
std::string SystemError(const std::string& what, const std::string& path)
{
  return what + " '" + path + "': " + std::strerror(errno);
}

void SplitPath(const std::string& path, std::string& directory, std::string& name)
{
  const auto slash = path.find_last_of('/');
  directory = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  name = slash == std::string::npos ? path : path.substr(slash + 1);
}
} // namespace

void WriteFileAtomically(const std::string& path, const std::string& bytes, bool durable)
{
  if (path.empty())
  {
    throw FileError("No file name to write to.");
  }
  std::string directory, name;
  SplitPath(path, directory, name);
  if (name.empty())
  {
    throw FileError("'" + path + "' names a directory, not a file.");
  }
  static std::atomic<unsigned> counter{ 0 };
  const std::string temporary = (directory == "/" ? "" : directory) + "/." + name + "." +
    std::to_string(::getpid()) + "." + std::to_string(counter++) + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
  {
    throw FileError(SystemError("Cannot create", temporary));
  }
  std::size_t written = 0;
  while (written < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      const std::string message = SystemError("Cannot write", temporary);
      ::close(fd);
      ::unlink(temporary.c_str());
      throw FileError(message);
    }
    written += static_cast<std::size_t>(n);
  }
  // the data must be on disk before the rename makes it the file: otherwise a power cut could
  // leave the new name pointing at an empty file
  if ((durable && ::fsync(fd) != 0) || ::close(fd) != 0)
  {
    const std::string message = SystemError("Cannot flush", temporary);
    ::unlink(temporary.c_str());
    throw FileError(message);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string message = SystemError("Cannot rename '" + temporary + "' to", path);
    ::unlink(temporary.c_str());
    throw FileError(message);
  }
  const int dir = durable ? ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
  if (dir >= 0)
  {
    ::fsync(dir); // best effort: some file systems refuse to sync a directory
    ::close(dir);
  }
}

std::string ReadFile(const std::string& path, std::size_t maximumBytes)
{
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
  {
    throw FileError(SystemError("Cannot open", path));
  }
  std::string bytes;
  std::array<char, 65536> chunk;
  std::size_t n;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), file)) > 0)
  {
    if (bytes.size() + n > maximumBytes)
    {
      std::fclose(file);
      throw FileError("'" + path + "' is larger than " + std::to_string(maximumBytes) + " bytes.");
    }
    bytes.append(chunk.data(), n);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed)
  {
    throw FileError(SystemError("Cannot read", path));
  }
  return bytes;
}

std::string Sha256Hex(const std::string& bytes)
{
  // FIPS 180-4, §6.2
  static const std::uint32_t k[64] = { 0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b,
    0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74,
    0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
    0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3,
    0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354,
    0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819,
    0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3,
    0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa,
    0xa4506ceb, 0xbef9a3f7, 0xc67178f2 };
  std::uint32_t h[8] = { 0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c,
    0x1f83d9ab, 0x5be0cd19 };
  auto rotr = [](std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  std::string message = bytes;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  message.push_back(static_cast<char>(0x80));
  while (message.size() % 64 != 56)
  {
    message.push_back('\0');
  }
  for (int i = 7; i >= 0; --i)
  {
    message.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
  }
  for (std::size_t block = 0; block < message.size(); block += 64)
  {
    std::uint32_t w[64];
    for (int t = 0; t < 16; ++t)
    {
      const auto* b = reinterpret_cast<const unsigned char*>(message.data() + block + 4 * t);
      w[t] = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
        (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
    }
    for (int t = 16; t < 64; ++t)
    {
      const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
      const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
      w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int t = 0; t < 64; ++t)
    {
      const std::uint32_t t1 =
        hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[t] + w[t];
      const std::uint32_t t2 =
        (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += hh;
  }
  static const char* digits = "0123456789abcdef";
  std::string hex;
  hex.reserve(64);
  for (std::uint32_t word : h)
  {
    for (int i = 28; i >= 0; i -= 4)
    {
      hex.push_back(digits[(word >> i) & 0xf]);
    }
  }
  return hex;
}
std::string ImageFileProblem(const std::string& bytes)
{
  if (bytes.empty())
  {
    return "the file is empty";
  }
  static const char pngSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() >= 8 && bytes.compare(0, 8, pngSignature, 8) == 0)
  {
    std::size_t at = 8;
    bool first = true;
    while (at + 8 <= bytes.size())
    {
      const auto byte = [&](std::size_t k) { return std::uint32_t(std::uint8_t(bytes[at + k])); };
      const std::uint32_t length = (byte(0) << 24) | (byte(1) << 16) | (byte(2) << 8) | byte(3);
      const std::string type = bytes.substr(at + 4, 4);
      if (first && type != "IHDR")
      {
        return "the PNG file does not start with its header chunk (IHDR)";
      }
      first = false;
      if (length > 0x7fffffffu || at + 12 + std::size_t(length) > bytes.size())
      {
        return "the PNG file is truncated (its " + type + " chunk runs past the end of the file)";
      }
      if (type == "IEND")
      {
        return "";
      }
      at += 12 + std::size_t(length);
    }
    return "the PNG file is truncated (no IEND chunk)";
  }
  if (bytes.size() >= 3 && std::uint8_t(bytes[0]) == 0xFF && std::uint8_t(bytes[1]) == 0xD8 &&
    std::uint8_t(bytes[2]) == 0xFF)
  {
    const std::size_t from = bytes.size() > 64 ? bytes.size() - 64 : 2;
    for (std::size_t k = bytes.size() - 1; k > from; --k)
    {
      if (std::uint8_t(bytes[k - 1]) == 0xFF && std::uint8_t(bytes[k]) == 0xD9)
      {
        return "";
      }
    }
    return "the JPEG file is truncated (no end-of-image marker)";
  }
  return "";
}
} // namespace monocle
