// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LargeBuffer.h
 * @brief Asks the OS to back a large, freshly allocated buffer with huge pages.
 *
 * Why: a saliency run writes ~20 bytes per pixel of new output and ~10 of transient images. With
 * 4 KiB pages that is a page fault every 4 KiB, and on virtual machines a fault costs several
 * microseconds: measured here, faults were a third of a 1-megapixel run. With transparent huge
 * pages (Linux, `madvise` mode) the same memory takes a fault per 2 MiB.
 *
 * Contract: a hint only. Does nothing for buffers under 4 MiB, off Linux, or when the kernel
 * refuses; never changes the buffer's contents or validity.
 */
#ifndef monocle_LargeBuffer_h
#define monocle_LargeBuffer_h

#include <cstddef>

namespace monocle
{
/// Hint that [data, data + bytes) will be written soon and should use huge pages.
void AdviseHugePages(void* data, std::size_t bytes);

} // namespace monocle

#endif
