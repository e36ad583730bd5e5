// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel loops of the read (OFF records, soup checks, local order), with the size below
// which they run sequentially.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_READ_LOOPS_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_READ_LOOPS_H

#include <CGAL/Surface_partitioning/internal/face_graph_arrays.h>

#include <cstddef>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The read's loops run in parallel (with TBB) on soups of at least this many items; below, a
// parallel loop's start costs more than the loop gains (the 20k torus's read: 2.2 -> 2.0 ms,
// the minimum of six alternated runs of 200 reads).
// Results never depend on it; the tests set it to 0, to run every loop in parallel.
inline std::size_t& read_in_parallel_from()
{
  static std::size_t items = std::size_t(1) << 17;
  return items;
}

// f(begin, end) over [0, n), in parallel blocks for large n
template <typename Function>
void read_loop(std::size_t n, const Function& f)
{
  if(n < read_in_parallel_from()) f(std::size_t(0), n);
  else CGAL::Surface_partitioning::internal::for_each_index<CGAL::Parallel_if_available_tag>(n, f);
}

// f(i) for each of `tasks` independent tasks over `items` items in all, in parallel for many items
template <typename Function>
void read_tasks(std::size_t tasks, std::size_t items, const Function& f)
{
  if(items < read_in_parallel_from())
    for(std::size_t i = 0; i < tasks; ++i) f(i);
  else CGAL::Surface_partitioning::internal::for_each_task<CGAL::Parallel_if_available_tag>(tasks, f);
}

} // namespace internal
/// \endcond

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_READ_LOOPS_H
