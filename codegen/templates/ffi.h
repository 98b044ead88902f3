/*
{% for line in banner %} * {{ line }}
{% endfor %} *
 * The C ABI of hinfgen's generated arms (library: libhinfgen_ffi.a or libhinfgen_ffi.so).
 *
 * Conventions, for every function:
 * - arrays are passed by pointer, flat and row-major: an n-vector is n doubles, an n x n matrix
 *   n * n doubles with element (i, j) at [i * n + j], a parameter of k values per joint n * k
 *   doubles with joint i's values at [i * k]; the sizes are in each declaration;
 * - scalars are passed by value; outputs come last;
 * - the return value is a status: HINFGEN_OK (0), or the first problem found, in which case
 *   nothing was written; outputs are written after every input is read, so they may alias inputs;
 * - no call allocates, blocks, or unwinds; units are SI (rad, rad/s, N m, kg, m).
 */
#ifndef HINFGEN_H
#define HINFGEN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

{% for (name, value, doc) in common.statuses %}/** {{ doc }} */
#define {{ name }} {{ value }}
{% endfor %}
{% for (name, value, doc) in common.laws %}/** Controller law: {{ doc }} */
#define {{ name }} {{ value }}
{% endfor %}
/** Expands X(arm) once per arm (its module name: hinfgen_##arm##_...), for code generic over arms. */
#define HINFGEN_FOR_EACH_ARM(X){% for a in arms %} X({{ a.module }}){% endfor %}

{% for b in blocks %}{{ b }}
{% endfor %}
#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* HINFGEN_H */
