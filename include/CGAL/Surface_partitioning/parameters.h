// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package. They live in one pack with CGAL's own
// (vertex_point_map, geom_traits, face_index_map, ...):
//
//   SP::g1_partition(mesh, patch_id,
//     SP::parameters::dihedral_angle_threshold(40.).vertex_point_map(vpm));
//
// Our pack class derives from CGAL::Named_function_parameters and only adds chaining
// members for the package's parameters, so every CGAL helper (get_parameter,
// choose_parameter, GetVertexPointMap, ...) and every CGAL function accepts it.
// CGAL's parameters chain after ours; combine() appends ours after CGAL's.

#ifndef CGAL_SURFACE_PARTITIONING_PARAMETERS_H
#define CGAL_SURFACE_PARTITIONING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <CGAL/Surface_partitioning/internal/parameters_interface.h>

namespace CGAL {
namespace Surface_partitioning {

namespace internal_np {
// CGAL's tags stay reachable as internal_np::vertex_point etc. from our namespace.
using namespace CGAL::internal_np;

#define CGAL_SURFACE_PARTITIONING_ADD_TAG(X, Y, Z) enum X { Y };
CGAL_SURFACE_PARTITIONING_NAMED_PARAMETERS(CGAL_SURFACE_PARTITIONING_ADD_TAG)
#undef CGAL_SURFACE_PARTITIONING_ADD_TAG
} // namespace internal_np

/*!
 * \ingroup PkgSurfacePartitioningRef
 * \brief parameter pack of the package; it is a `CGAL::Named_function_parameters`.
 */
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> CGAL_parameters;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters(const T& v) : CGAL_parameters(v) {}
  Named_function_parameters(const T& v, const Base& b) : CGAL_parameters(v, b) {}
  /// \endcond

#define CGAL_SURFACE_PARTITIONING_ADD_MEMBER(X, Y, Z)                                        \
  template <typename K>                                                                      \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const                     \
  {                                                                                          \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);                     \
  }
  CGAL_SURFACE_PARTITIONING_NAMED_PARAMETERS(CGAL_SURFACE_PARTITIONING_ADD_MEMBER)
#undef CGAL_SURFACE_PARTITIONING_ADD_MEMBER

  /// appends whole packs (CGAL's or ours) on top of this one; the last occurrence of a tag wins.
  template <typename... NPs>
  auto combine(const NPs&... nps) const;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Empty_pack {};

template <typename NP>
const typename NP::base& top_node(const NP& np) { return np; }

// Re-creates the chain of `n`, deepest parameter first, on top of `acc`.
template <typename T, typename Tag>
Named_function_parameters<T, Tag>
push_nodes(const Empty_pack&,
           const CGAL::internal_np::Named_params_impl<T, Tag, CGAL::internal_np::No_property>& n)
{
  return Named_function_parameters<T, Tag>(n.v);
}

template <typename Acc, typename T, typename Tag>
Named_function_parameters<T, Tag, Acc>
push_nodes(const Acc& acc,
           const CGAL::internal_np::Named_params_impl<T, Tag, CGAL::internal_np::No_property>& n)
{
  return Named_function_parameters<T, Tag, Acc>(n.v, acc);
}

template <typename Acc, typename T, typename Tag, typename Base>
auto push_nodes(const Acc& acc, const CGAL::internal_np::Named_params_impl<T, Tag, Base>& n)
{
  auto below = push_nodes(acc, static_cast<const typename Base::base&>(n));
  return Named_function_parameters<T, Tag, decltype(below)>(n.v, below);
}

template <typename Acc>
const Acc& combine_onto(const Acc& acc) { return acc; }

template <typename Acc, typename NP, typename... NPs>
auto combine_onto(const Acc& acc, const NP& np, const NPs&... nps)
{
  return combine_onto(push_nodes(acc, top_node(np)), nps...);
}

} // namespace internal
/// \endcond

namespace parameters {

using namespace CGAL::parameters;

#define CGAL_SURFACE_PARTITIONING_ADD_FREE_FUNCTION(X, Y, Z)                                 \
  template <typename K>                                                                      \
  Named_function_parameters<K, internal_np::X> Z(const K& k)                                 \
  {                                                                                          \
    return Named_function_parameters<K, internal_np::X>(k);                                  \
  }
CGAL_SURFACE_PARTITIONING_NAMED_PARAMETERS(CGAL_SURFACE_PARTITIONING_ADD_FREE_FUNCTION)
#undef CGAL_SURFACE_PARTITIONING_ADD_FREE_FUNCTION

/// one pack holding the parameters of all packs, in order; on a repeated tag the last one wins.
template <typename NP, typename... NPs>
auto combine(const NP& np, const NPs&... nps)
{
  return internal::combine_onto(internal::Empty_pack(), np, nps...);
}

/// the same pack seen as a `CGAL::Named_function_parameters` (no copy). Package code
/// forwards `as_cgal(np)` to CGAL, because some CGAL overload sets (`PMP::area`)
/// recognise packs by their exact type.
template <typename T, typename Tag, typename Base>
const CGAL::Named_function_parameters<T, Tag, Base>&
as_cgal(const Named_function_parameters<T, Tag, Base>& np) { return np; }

template <typename NP>
const NP& as_cgal(const NP& np) { return np; }

} // namespace parameters

/// \cond SKIP_IN_MANUAL
template <typename T, typename Tag, typename Base>
template <typename... NPs>
auto Named_function_parameters<T, Tag, Base>::combine(const NPs&... nps) const
{
  return parameters::combine(*this, nps...);
}
/// \endcond

} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_PARAMETERS_H
