/*
 * The harness of the reference tests of the C ABI, valid C11 and C++17: every case is one
 * function of one arm with CasADi's values at seeded states (written by tools/ffi_tests.py from
 * design/ir), compared by the rule of check/src/cross_check.rs:
 *
 *   |got - want|_inf / |want|_inf (absolute where want is 0) <= max(1e-12, 100 * sensitivity),
 *
 * where the sensitivity is the largest relative change of the output over two copies of the
 * inputs perturbed by +-4 ulps (alternating signs), which only matters where the function is
 * ill-conditioned (forward dynamics near a singular M).
 */
#ifndef HINFGEN_REFERENCE_CHECK_H
#define HINFGEN_REFERENCE_CHECK_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#define RTOL 1e-12
#define SENSITIVITY_FACTOR 100.0
#define PERTURB_ULPS 4.0
#define MAX_INPUTS 16
#define MAX_VALUES 64

#define CHECK(cond)                                                                   \
    do {                                                                              \
        if (!(cond)) {                                                                \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);  \
            failures++;                                                               \
        }                                                                             \
    } while (0)

typedef int (*reference_call)(const double *const *in, double *out);

struct reference_case {
    const char *arm;
    const char *function;
    size_t n_inputs;
    const size_t *input_lens;    /* values per sample of each input */
    const double *const *inputs; /* per input: samples x input_lens[i], row-major ports */
    size_t output_len;
    const double *output;        /* samples x output_len */
    size_t samples;
    reference_call call;
};

static double rel_err(const double *got, const double *want, size_t n) {
    double scale = 0.0, diff = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (fabs(want[i]) > scale) scale = fabs(want[i]);
        /* a NaN difference must fail */
        if (!(fabs(got[i] - want[i]) <= diff)) diff = fabs(got[i] - want[i]);
    }
    return scale == 0.0 ? diff : diff / scale;
}

/* Returns the number of failed evaluations and prints one line per failure and a summary. */
static int check_cases(const struct reference_case *cases, size_t n_cases, const char *who) {
    static double in[MAX_INPUTS][MAX_VALUES], perturbed[MAX_INPUTS][MAX_VALUES];
    static double got[MAX_VALUES], moved[MAX_VALUES];
    const double *ptrs[MAX_INPUTS], *pptrs[MAX_INPUTS];
    int failures = 0;
    size_t checked = 0;
    double worst = 0.0;
    for (size_t c = 0; c < n_cases; c++) {
        const struct reference_case *k = &cases[c];
        if (k->n_inputs > MAX_INPUTS || k->output_len > MAX_VALUES) {
            fprintf(stderr, "%s::%s: too large for the harness\n", k->arm, k->function);
            failures++;
            continue;
        }
        for (size_t s = 0; s < k->samples; s++) {
            for (size_t i = 0; i < k->n_inputs; i++) {
                if (k->input_lens[i] > MAX_VALUES) {
                    fprintf(stderr, "%s::%s: input %zu too large for the harness\n", k->arm, k->function, i);
                    return failures + 1;
                }
                for (size_t j = 0; j < k->input_lens[i]; j++) in[i][j] = k->inputs[i][s * k->input_lens[i] + j];
                ptrs[i] = in[i];
                pptrs[i] = perturbed[i];
            }
            const double *want = k->output + s * k->output_len;
            if (k->call(ptrs, got) != 0) {
                fprintf(stderr, "%s::%s sample %zu: nonzero status\n", k->arm, k->function, s);
                failures++;
                continue;
            }
            double sensitivity = 0.0;
            for (int trial = 0; trial < 2; trial++) {
                for (size_t i = 0; i < k->n_inputs; i++)
                    for (size_t j = 0; j < k->input_lens[i]; j++) {
                        const double sign = ((i + j + (size_t)trial) % 2 == 0) ? 1.0 : -1.0;
                        perturbed[i][j] = in[i][j] * (1.0 + sign * PERTURB_ULPS * DBL_EPSILON);
                    }
                (void)k->call(pptrs, moved);
                const double r = rel_err(moved, got, k->output_len);
                if (r > sensitivity) sensitivity = r;
            }
            const double err = rel_err(got, want, k->output_len);
            const double tol = RTOL > SENSITIVITY_FACTOR * sensitivity ? RTOL : SENSITIVITY_FACTOR * sensitivity;
            if (!(err <= tol)) {
                fprintf(stderr, "%s::%s sample %zu: relative error %.3e > %.3e\n", k->arm, k->function, s, err, tol);
                failures++;
            }
            if (err > worst) worst = err;
            checked++;
        }
    }
    printf("%s: %zu evaluations of %zu functions against CasADi, worst relative error %.2e, %d failed\n", who,
           checked, n_cases, worst, failures);
    return checked == 0 ? failures + 1 : failures;
}

#endif
