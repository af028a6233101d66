// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file WorkQueue.h
 * @brief Runs independent work items on a few std::threads (the same in both VTK builds:
 * ParaView 5.11's VTK has only the sequential vtkSMPTools back-end).
 *
 * Contract: `Run(work, progress)` calls `work(i)` exactly once for every i in [0, items) unless
 * aborted, on min(threads, items) threads including the calling one. Only the calling thread
 * calls `progress(fraction)`; when it returns false no new item is started and Run returns
 * false. The first exception thrown by an item is rethrown by Run after all threads joined.
 * Which thread runs which item is unspecified, so items must write disjoint outputs.
 */
#ifndef monocle_WorkQueue_h
#define monocle_WorkQueue_h

#include <functional>

namespace monocle
{

class WorkQueue
{
public:
  /// 0 means std::thread::hardware_concurrency() (at least 1).
  static int ThreadCount(int requested);

  WorkQueue(int threads, int items);

  bool Run(const std::function<void(int)>& work, const std::function<bool(double)>& progress);

private:
  int Threads;
  int Items;
};

} // namespace monocle

#endif
