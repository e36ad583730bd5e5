// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every writer of the package writes through write_atomically(): the user's file is either
// the complete new one or untouched. Kept apart so that writers need no reader.

#ifndef CGAL_SURFACE_PARTITIONING_IO_WRITE_ATOMICALLY_H
#define CGAL_SURFACE_PARTITIONING_IO_WRITE_ATOMICALLY_H

#include <CGAL/Surface_partitioning/errors.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::vector<std::string>& pending_temporary_files()
{
  static std::vector<std::string> files;
  return files;
}

// Guards pending_temporary_files() for files written from several threads (the tool's
// `partition --out-dir -j N`).
inline std::mutex& pending_temporary_files_mutex()
{
  static std::mutex m;
  return m;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes a file atomically: `write(stream)` fills a temporary file next to `path`,
 * which is renamed to `path` only if everything succeeded. On failure the temporary file
 * is removed, any existing `path` is left untouched, and `Invalid_input` is thrown.
 * Temporary files still open are listed in `pending_temporary_files()` so that a signal
 * handler can remove them.
 */
inline void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                             bool binary = false)
{
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::lock_guard<std::mutex> lock(internal::pending_temporary_files_mutex());
    internal::pending_temporary_files().push_back(tmp);
  }
  auto forget = [&]() {
    std::lock_guard<std::mutex> lock(internal::pending_temporary_files_mutex());
    auto& v = internal::pending_temporary_files();
    v.erase(std::remove(v.begin(), v.end(), tmp), v.end());
  };
  {
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if(!out) { forget(); throw Invalid_input(path + ": cannot be written"); }
    try { write(out); }
    catch(...) { out.close(); std::remove(tmp.c_str()); forget(); throw; }
    out.flush();
    if(!out) { out.close(); std::remove(tmp.c_str()); forget(); throw Invalid_input(path + ": write failed"); }
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    forget();
    throw Invalid_input(path + ": cannot be renamed into place");
  }
  forget();
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_WRITE_ATOMICALLY_H
