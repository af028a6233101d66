// SPDX-License-Identifier: BSD-3-Clause
#include "AllocationCounter.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <malloc.h>

extern "C"
{
  void* __libc_malloc(size_t);
  void* __libc_calloc(size_t, size_t);
  void* __libc_realloc(void*, size_t);
  void* __libc_memalign(size_t, size_t);
  void __libc_free(void*);
}

namespace
{
std::atomic<std::size_t> Live{ 0 };
std::atomic<std::size_t> Peak{ 0 };
std::atomic<std::size_t> Base{ 0 };

void* Count(void* p)
{
  if (p)
  {
    const std::size_t now = Live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
    std::size_t peak = Peak.load();
    while (now > peak && !Peak.compare_exchange_weak(peak, now))
    {
    }
  }
  return p;
}

void Uncount(void* p)
{
  if (p)
  {
    Live.fetch_sub(malloc_usable_size(p));
  }
}
} // namespace

extern "C"
{
  void* malloc(size_t n)
  {
    return Count(__libc_malloc(n));
  }
  void* calloc(size_t n, size_t s)
  {
    return Count(__libc_calloc(n, s));
  }
  void free(void* p)
  {
    Uncount(p);
    __libc_free(p);
  }
  void* realloc(void* p, size_t n)
  {
    Uncount(p);
    return Count(__libc_realloc(p, n));
  }
  void* memalign(size_t a, size_t n)
  {
    return Count(__libc_memalign(a, n));
  }
  void* aligned_alloc(size_t a, size_t n)
  {
    return Count(__libc_memalign(a, n));
  }
  int posix_memalign(void** out, size_t a, size_t n)
  {
    void* p = Count(__libc_memalign(a, n));
    if (!p && n)
    {
      return ENOMEM;
    }
    *out = p;
    return 0;
  }
}

namespace monocle
{
namespace benchmarking
{
void ResetPeak()
{
  Base = Live.load();
  Peak = Base.load();
}

std::size_t PeakSinceReset()
{
  return Peak.load() - Base.load();
}
} // namespace benchmarking
} // namespace monocle
