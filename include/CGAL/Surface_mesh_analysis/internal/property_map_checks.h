// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PROPERTY_MAP_CHECKS_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PROPERTY_MAP_CHECKS_H

// Compile-time traits for the static_asserts at the public entries, so that a property map of
// the wrong value type (a UV map of std::array<double, 2>, a field of int) fails with one
// sentence naming the type the map needs before the long template errors.

#include <boost/property_map/property_map.hpp>

#include <type_traits>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {

// True when T is the Point_2 of a CGAL kernel (T::R is the kernel).
template <class T, class = void>
struct is_kernel_point_2 : std::false_type
{};
template <class T>
struct is_kernel_point_2<T, std::void_t<typename T::R::Point_2>> : std::is_same<T, typename T::R::Point_2>
{};

// True when T is the Point_3 of a CGAL kernel.
template <class T, class = void>
struct is_kernel_point_3 : std::false_type
{};
template <class T>
struct is_kernel_point_3<T, std::void_t<typename T::R::Point_3>> : std::is_same<T, typename T::R::Point_3>
{};

// The value type of a property map.
template <class Map>
using map_value_t = typename boost::property_traits<Map>::value_type;

// True when a readable map gives values convertible to double.
template <class Map>
constexpr bool reads_double = std::is_convertible<map_value_t<Map>, double>::value;

// True when a writable map takes double values.
template <class Map>
constexpr bool writes_double = std::is_convertible<double, map_value_t<Map>>::value;

} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_PROPERTY_MAP_CHECKS_H
