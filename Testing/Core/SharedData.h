// SPDX-License-Identifier: BSD-3-Clause
// Where the tests find photos beyond Examples/Data: the open-licence ones bundled in
// Testing/Data/Photos, and the optional shared folder (../shared/data) with more of them and the
// research sets (BSDS500, ETH-80), which may not be redistributed. A plain clone has no shared
// folder: a test that needs it skips (GTEST_SKIP() << ResearchSetAbsent(...)), never fails.
// No OpenCV or VTK here: used by the Core and the filter tests.
#ifndef monocle_SharedData_h
#define monocle_SharedData_h

#include <sys/stat.h>

#include <cstdlib>
#include <string>

namespace monocle
{
namespace testing
{
inline bool IsFile(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

inline bool IsDirectory(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

/// The shared data folder: the environment variable MONOCLE_SHARED_DATA_DIR when set and not
/// empty (read at run time, so one build runs with and without it), else the folder configured
/// in CMake (cache variable MONOCLE_SHARED_DATA_DIR, default ../shared/data). It may be absent.
inline std::string SharedDataDir()
{
  const char* fromEnvironment = std::getenv("MONOCLE_SHARED_DATA_DIR");
  return fromEnvironment && *fromEnvironment ? std::string(fromEnvironment)
                                             : std::string(MONOCLE_SHARED_DATA_DIR);
}

/// An open-licence photo by its name in the shared folder's photos/ (opencv_box.png, ...): the
/// copy bundled in Testing/Data/Photos when there is one, else the shared one; the empty string
/// when neither exists.
inline std::string OpenPhoto(const std::string& name)
{
  const std::string bundled = std::string(MONOCLE_TEST_PHOTOS_DIR) + "/" + name;
  if (IsFile(bundled))
  {
    return bundled;
  }
  const std::string shared = SharedDataDir() + "/photos/" + name;
  return IsFile(shared) ? shared : std::string();
}

/// The reason a test skips when the research photo set `set` ("BSDS500", "ETH-80") or a file of
/// it is absent from `where`. Utilities/run-tests.sh counts the skips by this wording.
inline std::string ResearchSetAbsent(const std::string& set, const std::string& where)
{
  return "the research photo set " + set + " is absent (" + where +
    "; it is read from MONOCLE_SHARED_DATA_DIR, default ../shared/data, never committed)";
}
} // namespace testing
} // namespace monocle

#endif
