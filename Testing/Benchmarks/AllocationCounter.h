// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AllocationCounter.h
 * @brief Peak heap use of a stretch of code, for the memory figures of the benchmarks.
 *
 * The benchmark executables replace malloc & co. (AllocationCounter.cxx, glibc only) by thin
 * wrappers over glibc's own allocator that count the live bytes (malloc_usable_size). OpenCV's
 * cv::fastMalloc and operator new both end there, so every allocation is seen.
 */
#ifndef monocle_AllocationCounter_h
#define monocle_AllocationCounter_h

#include <cstddef>

namespace monocle
{
namespace benchmarking
{
/// Starts a measurement: the peak is reset to the bytes live now.
void ResetPeak();
/// Bytes allocated at the peak since ResetPeak(), above what was live then.
std::size_t PeakSinceReset();
} // namespace benchmarking
} // namespace monocle

#endif
