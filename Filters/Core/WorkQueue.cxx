// SPDX-License-Identifier: BSD-3-Clause
#include "WorkQueue.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace monocle
{

int WorkQueue::ThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

WorkQueue::WorkQueue(int threads, int items)
  : Threads(std::max(1, std::min(ThreadCount(threads), items)))
  , Items(items)
{
}

bool WorkQueue::Run(
  const std::function<void(int)>& work, const std::function<bool(double)>& progress)
{
  std::atomic<int> next{ 0 };
  std::atomic<int> done{ 0 };
  std::atomic<bool> stop{ false };
  std::atomic<bool> aborted{ false };
  std::exception_ptr failure;
  std::mutex failureMutex;

  const auto loop = [&](bool reporter)
  {
    while (!stop.load())
    {
      const int item = next.fetch_add(1);
      if (item >= this->Items)
      {
        break;
      }
      try
      {
        work(item);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        stop = true;
        break;
      }
      const int finished = done.fetch_add(1) + 1;
      if (reporter && progress && !progress(double(finished) / this->Items))
      {
        aborted = true;
        stop = true;
      }
    }
  };

  std::vector<std::thread> helpers;
  for (int i = 1; i < this->Threads; ++i)
  {
    helpers.emplace_back(loop, false);
  }
  loop(true);
  for (auto& t : helpers)
  {
    t.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  if (aborted.load() || done.load() < this->Items)
  {
    return false;
  }
  // The calling thread may have finished its last item before the others: report the end.
  return !progress || done.load() == 0 || progress(1.0);
}

} // namespace monocle
