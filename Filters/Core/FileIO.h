// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FileIO.h
 * @brief Whole-file reads, crash-safe whole-file writes and content hashes, for the files a
 *        person's work lives in (scenes, curves, models).
 *
 * WriteFileAtomically(path, bytes, durable): the bytes go to a new temporary file in the same
 * directory (`.<name>.<pid>.<counter>.tmp`), which is then renamed over `path` (atomic on POSIX
 * file systems). A writer killed at any moment therefore leaves either the previous file or the
 * new one, never a mix; a failed write removes its temporary file and throws FileError, leaving
 * `path` untouched. With `durable` (the default, for a person's work: scenes) the data is also
 * flushed to disk (fsync) before the rename and the directory synced after it, so that a power cut
 * cannot leave an empty file either; exports that can be remade pass false and skip the syncs
 * (100 ms for a few megabytes here).
 *
 * ReadFile(path, maximumBytes): the whole file, or FileError if it cannot be opened, read, or is
 * larger than maximumBytes (a cap against accidentally opening a huge file as a scene).
 *
 * Sha256Hex(bytes): the SHA-256 digest (FIPS 180-4) as 64 lower-case hex digits; it identifies
 * a photo's content in a scene file.
 *
 * ImageFileProblem(bytes): why a photo file cannot be decoded safely, or "" when nothing is known
 * to be wrong. The decoders of Debian's VTK 9.1 crash (SIGSEGV in vtkPNGReader, found by the
 * bad-input matrix) on a PNG cut short, so a photo is checked first: an empty file; a PNG whose
 * chunks (length, type, data, CRC) do not reach an IEND chunk inside the file, or that has no
 * IHDR first; a JPEG without an end-of-image marker (FF D9) in its last 64 bytes. Other formats
 * are left to their readers. The check walks chunk headers only (no decoding, no CRC).
 */
#ifndef monocle_FileIO_h
#define monocle_FileIO_h

#include <cstddef>
#include <stdexcept>
#include <string>

namespace monocle
{
class FileError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

void WriteFileAtomically(const std::string& path, const std::string& bytes, bool durable = true);
std::string ReadFile(const std::string& path, std::size_t maximumBytes = std::size_t(1) << 30);
std::string Sha256Hex(const std::string& bytes);
std::string ImageFileProblem(const std::string& bytes);
} // namespace monocle

#endif
