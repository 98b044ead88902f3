/*
{% for line in banner %} * {{ line }}
{% endfor %} *
 * A header-only C++17 wrapper of hinfgen.h: one class per arm in namespace hinfgen, with
 * noexcept static functions on std::array and a Controller that owns the C controller struct.
 * Nothing here allocates or throws. A vector is std::array<double, n>, a matrix
 * std::array<double, n * n>, row-major (element (i, j) at [i * n + j]); Eigen users can view
 * one as Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>>(m.data()).
 */
#ifndef HINFGEN_HPP
#define HINFGEN_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hinfgen.h"

namespace hinfgen {

/** The status codes of every call (hinfgen.h). */
enum class Status : std::int32_t {
{% for (name, value, doc) in common.statuses %}    /** {{ doc }} */
    {{ name.trim_start_matches("HINFGEN_").to_lowercase() }} = {{ name }},
{% endfor %}};

/** The laws a controller runs. */
enum class Law : std::int32_t {
{% for (name, value, doc) in common.laws %}    /** {{ doc }} */
    {{ name.trim_start_matches("HINFGEN_LAW_").to_lowercase() }} = {{ name }},
{% endfor %}};

{% for b in blocks %}{{ b }}
{% endfor %}
}  // namespace hinfgen

/** Expands X(Class, arm) once per arm (hinfgen::Class, module arm), for code generic over arms. */
#define HINFGEN_FOR_EACH_CLASS(X){% for a in arms %} X({{ a.type_name }}, {{ a.module }}){% endfor %}

#endif  // HINFGEN_HPP
