// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FileIO.h
 * @brief Whole-file reads, crash-safe whole-file writes and content hashes, for the files a
 *        person's work lives in (scenes, curves, models).
 *
 * WriteFileAtomically(path, bytes): the bytes go to a new temporary file in the same directory
 * (`.<name>.<pid>.<counter>.tmp`), are flushed to disk (fsync), and the temporary file is then
 * renamed over `path` (atomic on POSIX file systems) and the directory is synced. A writer killed
 * at any moment therefore leaves either the previous file or the new one, never a mix; a failed
 * write removes its temporary file and throws FileError, leaving `path` untouched.
 *
 * ReadFile(path, maximumBytes): the whole file, or FileError if it cannot be opened, read, or is
 * larger than maximumBytes (a cap against accidentally opening a huge file as a scene).
 *
 * Sha256Hex(bytes): the SHA-256 digest (FIPS 180-4) as 64 lower-case hex digits; it identifies
 * a photo's content in a scene file.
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

void WriteFileAtomically(const std::string& path, const std::string& bytes);
std::string ReadFile(const std::string& path, std::size_t maximumBytes = std::size_t(1) << 30);
std::string Sha256Hex(const std::string& bytes);
} // namespace monocle

#endif
