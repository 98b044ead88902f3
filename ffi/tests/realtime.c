/*
 * The real-time measurements of `make realtime` (tools/realtime.py runs this program):
 *
 *   realtime states ARM LAW K   one control update per state of K seeded states, each between
 *                               callgrind client requests (collection toggled on around the call,
 *                               then a dump), after one empty dump that measures the requests'
 *                               own cost. Run under valgrind --tool=callgrind --collect-atstart=no.
 *   realtime stack ARM LAW K    the same updates on a thread whose stack was painted with a
 *                               pattern; prints the deepest byte the updates overwrote, below the
 *                               thread function's first local (so the figure includes the update's
 *                               call frame and everything it calls).
 *
 * The states: each joint uniform over its position range (over [-pi, pi] where it has none),
 * velocities uniform over +-its velocity limit (+-3 rad/s where it has none), the reference a
 * small offset of the state; every 8th state has its angles beyond the fast sine path of the
 * generated code (|q| in [8e5, 8e6] rad, where math::sincos falls back to libm).
 */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <valgrind/callgrind.h>

#include "hinfgen.h"

#define MAX_N 32
#define STACK_BYTES (1u << 20)
#define PAINT 0xA5u

struct arm {
    const char *name;
    size_t n;
    const double *q_min, *q_max, *qd_max;
    void *ctrl;
    int32_t *law;
    int32_t (*update)(const void *, const double *, const double *, const double *, const double *, const double *,
                      double *);
};

/* One wrapper per arm, so that the table below has one type (the ABI's controller types differ). */
#define HINFGEN_DEFINE(arm)                                                                                      \
    static hinfgen_##arm##_controller ctrl_##arm;                                                                \
    static int32_t update_##arm(const void *c, const double *q, const double *qd, const double *q_ref,           \
                                const double *qd_ref, const double *qdd_ref, double *tau) {                      \
        return hinfgen_##arm##_controller_update((const hinfgen_##arm##_controller *)c, q, qd, q_ref, qd_ref,    \
                                                 qdd_ref, tau);                                                  \
    }
HINFGEN_FOR_EACH_ARM(HINFGEN_DEFINE)
#undef HINFGEN_DEFINE

/* HINFGEN_<ARM>_N is upper case; the table needs it from the lower-case name, so the sizes are
 * taken from sizeof of the controller's effort array instead. */
#define HINFGEN_ARM_N(arm) (sizeof ctrl_##arm.effort / sizeof ctrl_##arm.effort[0])
#define HINFGEN_ENTRY(arm)                                                                                       \
    {#arm, HINFGEN_ARM_N(arm), hinfgen_##arm##_q_min, hinfgen_##arm##_q_max, hinfgen_##arm##_qd_max,            \
     &ctrl_##arm, &ctrl_##arm.law, update_##arm},
static struct arm ARMS[] = {HINFGEN_FOR_EACH_ARM(HINFGEN_ENTRY)};
#undef HINFGEN_ENTRY

static void init_all(void) {
#define HINFGEN_INIT(arm) (void)hinfgen_##arm##_controller_init(&ctrl_##arm);
    HINFGEN_FOR_EACH_ARM(HINFGEN_INIT)
#undef HINFGEN_INIT
}

static uint64_t seed = 0x9E3779B97F4A7C15u;
static double uniform(double lo, double hi) {
    seed = seed * 6364136223846793005u + 1442695040888963407u;
    return lo + (hi - lo) * ((double)(seed >> 11) / 9007199254740992.0);
}

static double (*states)[5][MAX_N];
static size_t n_states;

static void make_states(const struct arm *a, size_t k) {
    states = calloc(k, sizeof *states);
    if (!states) exit(3);
    n_states = k;
    for (size_t s = 0; s < k; s++)
        for (size_t i = 0; i < a->n; i++) {
            const int unbounded = !(a->q_min[i] > -1e300 && a->q_max[i] < 1e300);
            const double lo = unbounded ? -3.141592653589793 : a->q_min[i];
            const double hi = unbounded ? 3.141592653589793 : a->q_max[i];
            const double vmax = a->qd_max[i] < 1e300 ? a->qd_max[i] : 3.0;
            double q = uniform(lo, hi);
            if (s % 8 == 7) q = (uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0) * uniform(8.0e5, 8.0e6);
            states[s][0][i] = q;
            states[s][1][i] = uniform(-vmax, vmax);
            states[s][2][i] = q + uniform(-0.1, 0.1);
            states[s][3][i] = uniform(-0.5, 0.5);
            states[s][4][i] = uniform(-1.0, 1.0);
        }
}

static const struct arm *the_arm;
static double sink;

static void run_all(void) {
    double tau[MAX_N];
    for (size_t s = 0; s < n_states; s++) {
        double (*x)[MAX_N] = states[s];
        if (the_arm->update(the_arm->ctrl, x[0], x[1], x[2], x[3], x[4], tau) != HINFGEN_OK) exit(4);
        sink += tau[0];
    }
}

static unsigned char *stack_base;
static size_t deepest;

static void *stack_thread(void *arg) {
    volatile unsigned char top = 0;
    (void)arg;
    run_all();
    const unsigned char *p = stack_base;
    while (p < (const unsigned char *)&top && *p == PAINT) p++;
    deepest = (size_t)((const unsigned char *)&top - p);
    return NULL;
}

int main(int argc, char **argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: realtime states|stack ARM LAW K\n");
        return 2;
    }
    init_all();
    the_arm = NULL;
    for (size_t k = 0; k < sizeof ARMS / sizeof ARMS[0]; k++)
        if (strcmp(ARMS[k].name, argv[2]) == 0) the_arm = &ARMS[k];
    if (!the_arm) {
        fprintf(stderr, "realtime: no arm %s\n", argv[2]);
        return 2;
    }
    *the_arm->law = (int32_t)atoi(argv[3]);
    const size_t k = (size_t)strtoul(argv[4], NULL, 10);
    make_states(the_arm, k);
    if (strcmp(argv[1], "states") == 0) {
        double tau[MAX_N];
        CALLGRIND_TOGGLE_COLLECT;
        CALLGRIND_TOGGLE_COLLECT;
        CALLGRIND_DUMP_STATS_AT("baseline");
        for (size_t s = 0; s < n_states; s++) {
            double (*x)[MAX_N] = states[s];
            CALLGRIND_TOGGLE_COLLECT;
            const int32_t status = the_arm->update(the_arm->ctrl, x[0], x[1], x[2], x[3], x[4], tau);
            CALLGRIND_TOGGLE_COLLECT;
            CALLGRIND_DUMP_STATS_AT(s % 8 == 7 ? "beyond" : "inrange");
            if (status != HINFGEN_OK) return 4;
            sink += tau[0];
        }
        printf("states: %zu\n", n_states);
    } else if (strcmp(argv[1], "stack") == 0) {
        stack_base = aligned_alloc(4096, STACK_BYTES);
        if (!stack_base) return 3;
        memset(stack_base, PAINT, STACK_BYTES);
        pthread_attr_t attr;
        pthread_t t;
        pthread_attr_init(&attr);
        pthread_attr_setstack(&attr, stack_base, STACK_BYTES);
        if (pthread_create(&t, &attr, stack_thread, NULL) != 0) return 5;
        pthread_join(t, NULL);
        printf("stack_bytes: %zu\n", deepest);
    } else {
        fprintf(stderr, "realtime: unknown mode %s\n", argv[1]);
        return 2;
    }
    return sink == 12345.678 ? 6 : 0;
}
