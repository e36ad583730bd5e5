// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polygons of a soup in two flat arrays (the corners, and where each polygon starts), with
// 32-bit vertex indices. A `std::vector<std::vector<std::size_t>>` costs one allocation per
// face and about 56 bytes per triangle; this costs 16. With it and the mapped file, the read of
// the 199k torus fell from 0.068 s to 0.034 s (`bench_pipeline --quick`).

#ifndef CGAL_SURFACE_PARTITIONING_IO_POLYGON_LIST_H
#define CGAL_SURFACE_PARTITIONING_IO_POLYGON_LIST_H

#include <CGAL/Surface_partitioning/errors.h>

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the polygons of a soup, stored flat: polygon `i` is the vertex indices
 * `corners()[starts()[i] .. starts()[i + 1])`. Reads like a `std::vector` of polygons:
 * `size()`, `operator[]`, iteration; each polygon reads like a `std::vector<std::size_t>`.
 * Vertex indices and the total number of corners must be below 2^32 - 1.
 */
class Polygon_list
{
public:
  typedef std::uint32_t Index; ///< a vertex index, or an offset into the corners
  static constexpr Index MAX_INDEX = std::numeric_limits<Index>::max() - 1; ///< the largest vertex index and number of corners

  /// one polygon: a view into the list, valid while the list is not changed
  class Polygon
  {
  public:
    typedef const Index* const_iterator; ///< iterates the vertex indices
    /// the corners [begin, end)
    Polygon(const Index* begin, const Index* end) : m_begin(begin), m_end(end) {}
    std::size_t size() const { return std::size_t(m_end - m_begin); } ///< the number of corners
    bool empty() const { return m_begin == m_end; } ///< no corner
    std::size_t operator[](std::size_t j) const { return m_begin[j]; } ///< the vertex of corner j
    std::size_t front() const { return *m_begin; } ///< the vertex of the first corner
    std::size_t back() const { return m_end[-1]; } ///< the vertex of the last corner
    const_iterator begin() const { return m_begin; } ///< the first corner
    const_iterator end() const { return m_end; } ///< past the last corner
    /// a copy as a `std::vector`
    std::vector<std::size_t> to_vector() const { return std::vector<std::size_t>(m_begin, m_end); }
    /// the same vertices in the same order
    friend bool operator==(const Polygon& a, const Polygon& b)
    {
      if(a.size() != b.size()) return false;
      for(std::size_t j = 0; j < a.size(); ++j) if(a.m_begin[j] != b.m_begin[j]) return false;
      return true;
    }
    /// not `==`
    friend bool operator!=(const Polygon& a, const Polygon& b) { return !(a == b); }

  private:
    const Index* m_begin;
    const Index* m_end;
  };

  /// iterates the polygons
  class const_iterator
  {
  public:
    typedef std::forward_iterator_tag iterator_category; ///< a forward iterator
    typedef Polygon value_type;                          ///< a polygon view
    typedef std::ptrdiff_t difference_type;              ///< a distance
    typedef const Polygon* pointer;                      ///< unused
    typedef Polygon reference;                           ///< polygons are returned by value
    /// polygon `i` of `list`
    const_iterator(const Polygon_list* list, std::size_t i) : m_list(list), m_i(i) {}
    Polygon operator*() const { return (*m_list)[m_i]; } ///< the polygon
    const_iterator& operator++() { ++m_i; return *this; } ///< the next polygon
    const_iterator operator++(int) { const_iterator t = *this; ++m_i; return t; } ///< the next polygon
    /// the number of polygons between the two
    difference_type operator-(const const_iterator& o) const { return difference_type(m_i) - difference_type(o.m_i); }
    bool operator==(const const_iterator& o) const { return m_i == o.m_i; } ///< the same polygon
    bool operator!=(const const_iterator& o) const { return m_i != o.m_i; } ///< not the same polygon

  private:
    const Polygon_list* m_list;
    std::size_t m_i;
  };

  Polygon_list() : m_start(1, 0) {} ///< no polygon
  /// the polygons of a `std::vector` of polygons
  /// \throws Invalid_input if an index or the number of corners does not fit
  template <typename PolygonRange>
  static Polygon_list from(const PolygonRange& polygons)
  {
    Polygon_list list;
    std::size_t corners = 0;
    for(const auto& p : polygons) corners += p.size();
    list.reserve(polygons.size(), corners);
    for(const auto& p : polygons) list.push_back(p);
    return list;
  }

  /// the polygons of the two arrays (moved in): `starts` from 0, never decreasing, and ending
  /// with the number of `corners`
  /// \throws Invalid_input if `starts` is not such a sequence
  static Polygon_list from_arrays(std::vector<Index> starts, std::vector<Index> corners)
  {
    bool ok = !starts.empty() && starts.front() == 0 && starts.back() == corners.size();
    for(std::size_t i = 0; ok && i + 1 < starts.size(); ++i) ok = starts[i] <= starts[i + 1];
    if(!ok) throw Invalid_input("polygon starts that do not fit their corners");
    Polygon_list list;
    list.m_start = std::move(starts);
    list.m_corners = std::move(corners);
    return list;
  }

  std::size_t size() const { return m_start.size() - 1; } ///< the number of polygons
  bool empty() const { return size() == 0; }             ///< no polygon
  /// polygon `i`
  Polygon operator[](std::size_t i) const { return Polygon(m_corners.data() + m_start[i], m_corners.data() + m_start[i + 1]); }
  Polygon front() const { return (*this)[0]; }                         ///< the first polygon
  Polygon back() const { return (*this)[size() - 1]; }                 ///< the last polygon
  const_iterator begin() const { return const_iterator(this, 0); }     ///< the first polygon
  const_iterator end() const { return const_iterator(this, size()); }  ///< past the last polygon
  std::size_t number_of_corners() const { return m_corners.size(); }   ///< the corners of all polygons

  void clear() { m_start.assign(1, 0); m_corners.clear(); } ///< removes every polygon
  /// room for `polygons` polygons of `corners` corners in all
  void reserve(std::size_t polygons, std::size_t corners)
  {
    m_start.reserve(polygons + 1);
    m_corners.reserve(corners);
  }
  /// appends a corner to the polygon being built (closed by `end_polygon()`)
  void push_corner(Index v) { m_corners.push_back(v); }
  /// closes the polygon whose corners were pushed since the last one
  void end_polygon()
  {
    if(m_corners.size() > MAX_INDEX) throw Invalid_input("the mesh has more than 4 billion corners");
    m_start.push_back(Index(m_corners.size()));
  }
  /// appends a polygon (any range of vertex indices)
  /// \throws Invalid_input if an index does not fit in 32 bits
  template <typename Range>
  void push_back(const Range& polygon)
  {
    for(auto v : polygon)
    {
      if(std::size_t(v) > MAX_INDEX) throw Invalid_input("vertex index " + std::to_string(v) + " does not fit in 32 bits");
      m_corners.push_back(Index(v));
    }
    end_polygon();
  }

  /// the corners of all polygons, one after the other
  const std::vector<Index>& corners() const { return m_corners; }
  /// where each polygon starts in `corners()`, then the number of corners
  const std::vector<Index>& starts() const { return m_start; }

  /// moves `starts()` and `corners()` out, without a copy; the list is left empty
  void release(std::vector<Index>& starts, std::vector<Index>& corners)
  {
    starts = std::move(m_start);
    corners = std::move(m_corners);
    clear();
  }

  /// a copy as a `std::vector` of polygons
  std::vector<std::vector<std::size_t>> to_vectors() const
  {
    std::vector<std::vector<std::size_t>> out;
    out.reserve(size());
    for(std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i].to_vector());
    return out;
  }

  /// the same polygons in the same order
  friend bool operator==(const Polygon_list& a, const Polygon_list& b) { return a.m_start == b.m_start && a.m_corners == b.m_corners; }
  /// not `==`
  friend bool operator!=(const Polygon_list& a, const Polygon_list& b) { return !(a == b); }

private:
  std::vector<Index> m_start;
  std::vector<Index> m_corners;
};

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_POLYGON_LIST_H
