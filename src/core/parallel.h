// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PROMINENT_SRC_CORE_PARALLEL_H
#define PROMINENT_SRC_CORE_PARALLEL_H

// Per-element loops run in blocks: each block is spread over TBB's threads (when CGAL is linked with
// TBB), and the caller's progress callback runs on the calling thread between blocks. Each element's
// result depends only on its index, so results are identical for any thread count.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <memory>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace prominent::internal {

/// elements per progress block: small enough for a lively indicator, large enough to amortise.
constexpr std::size_t progress_block_size = 1 << 15;
/// elements per TBB task.
constexpr std::size_t task_grain_size = 256;

/// Scratch storage of type T, one per thread.
template <typename T>
class Thread_local {
 public:
  explicit Thread_local(std::function<T()> make)
      : make_(std::move(make))
#ifdef CGAL_LINKED_WITH_TBB
        ,
        storage_([this] { return make_(); })
#endif
  {
  }
  /// returns the calling thread's copy.
  T& local() {
#ifdef CGAL_LINKED_WITH_TBB
    return storage_.local();
#else
    if (!single_) single_.reset(new T(make_()));
    return *single_;
#endif
  }
  /// calls `f` on every thread's copy made so far, on the calling thread.
  template <typename F>
  void for_each(F&& f) {
#ifdef CGAL_LINKED_WITH_TBB
    for (T& copy : storage_) f(copy);
#else
    if (single_) f(*single_);
#endif
  }

 private:
  std::function<T()> make_;
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<T> storage_;
#else
  std::unique_ptr<T> single_;
#endif
};

/// calls `body(i)` for every `i` in [0, n), with at most `threads` threads (0: TBB's default, 1:
/// sequential), reporting the fraction done to `progress` (may be empty) between blocks.
template <typename Body>
void parallel_for_each_index(std::size_t n, int threads, const std::function<void(double)>& progress,
                             Body&& body) {
  auto run_block = [&](std::size_t begin, std::size_t end) {
#ifdef CGAL_LINKED_WITH_TBB
    if (threads != 1) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, task_grain_size),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                        });
      return;
    }
#endif
    for (std::size_t i = begin; i != end; ++i) body(i);
  };
  auto run_all = [&] {
    for (std::size_t begin = 0; begin < n; begin += progress_block_size) {
      run_block(begin, std::min(n, begin + progress_block_size));
      if (progress) progress(double(std::min(n, begin + progress_block_size)) / double(n));
    }
  };
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 1) {
    tbb::task_arena arena(threads);
    arena.execute(run_all);
    return;
  }
#endif
  run_all();
}

}  // namespace prominent::internal

#endif  // PROMINENT_SRC_CORE_PARALLEL_H
