// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_PARTITIONING_ERRORS_H
#define CGAL_SURFACE_PARTITIONING_ERRORS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_partitioning {

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief is thrown by every function of the package when its input is invalid: an empty
 * mesh, a non-finite coordinate, a parameter outside its range, unsorted markers, ...
 * `what()` says what is wrong. The package never validates with assertions only.
 */
class Invalid_input : public std::invalid_argument
{
public:
  /// `what` says what is wrong, naming the file or parameter
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_ERRORS_H
