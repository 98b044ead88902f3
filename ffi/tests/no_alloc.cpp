// The control update allocates nothing: every allocation of the process is counted, through a
// replaced global operator new (every form) and through malloc, calloc, realloc and the aligned
// allocators, interposed over glibc's (which they forward to), so a call from the library, from
// libstdc++ or from libc itself is seen. The counters are armed after set-up; 10^6 updates of
// every arm's controller, both laws, must leave them at zero. A self-test first checks that an
// armed counter does see an allocation, so a broken hook cannot pass.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "hinfgen.hpp"

extern "C" {
void *__libc_malloc(std::size_t);
void *__libc_calloc(std::size_t, std::size_t);
void *__libc_realloc(void *, std::size_t);
void *__libc_memalign(std::size_t, std::size_t);
void __libc_free(void *);
}

namespace {
volatile bool armed = false;
volatile unsigned long allocations = 0;
volatile unsigned long news = 0;

void count() {
    if (armed) allocations = allocations + 1;
}
}  // namespace

extern "C" {
void *malloc(std::size_t n) {
    count();
    return __libc_malloc(n);
}
void *calloc(std::size_t k, std::size_t n) {
    count();
    return __libc_calloc(k, n);
}
void *realloc(void *p, std::size_t n) {
    count();
    return __libc_realloc(p, n);
}
void free(void *p) { __libc_free(p); }
void *memalign(std::size_t a, std::size_t n) {
    count();
    return __libc_memalign(a, n);
}
void *aligned_alloc(std::size_t a, std::size_t n) {
    count();
    return __libc_memalign(a, n);
}
int posix_memalign(void **p, std::size_t a, std::size_t n) {
    count();
    *p = __libc_memalign(a, n);
    return *p ? 0 : 12;
}
}

static void *counted_new(std::size_t n) {
    if (armed) news = news + 1;
    void *p = __libc_malloc(n ? n : 1);
    if (!p) std::abort();
    return p;
}
void *operator new(std::size_t n) { return counted_new(n); }
void *operator new[](std::size_t n) { return counted_new(n); }
void *operator new(std::size_t n, const std::nothrow_t &) noexcept { return counted_new(n); }
void *operator new[](std::size_t n, const std::nothrow_t &) noexcept { return counted_new(n); }
void *operator new(std::size_t n, std::align_val_t a) {
    if (armed) news = news + 1;
    return __libc_memalign(static_cast<std::size_t>(a), n ? n : 1);
}
void *operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void *p) noexcept { __libc_free(p); }
void operator delete[](void *p) noexcept { __libc_free(p); }
void operator delete(void *p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void *p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

static const long UPDATES = 1000000;
static const int STATES = 1024;

template <class A>
static int run(const char *name) {
    using V = typename A::Vector;
    // Set-up, unarmed: the states (spread over +-3 rad, some beyond the fast sine path) and the
    // controller.
    static V q[STATES], qd[STATES];
    for (int k = 0; k < STATES; k++)
        for (std::size_t i = 0; i < A::n; i++) {
            const double u = double((k * 7919 + int(i) * 104729) % 2001) / 1000.0 - 1.0;
            q[k][i] = (k % 64 == 0) ? 1.0e6 * u : 3.0 * u;
            qd[k][i] = 2.0 * u;
        }
    typename A::Controller c;
    V q_ref{}, qd_ref{}, qdd_ref{}, tau{};
    double sink = 0.0;
    int bad = 0;
    allocations = 0;
    news = 0;
    armed = true;
    for (long u = 0; u < UPDATES; u++) {
        const int k = int(u % STATES);
        if (u == UPDATES / 2) c.set_law(hinfgen::Law::computed_torque);
        if (c.update(q[k], qd[k], q_ref, qd_ref, qdd_ref, tau) != hinfgen::Status::ok) bad++;
        sink += tau[0];
    }
    armed = false;
    std::printf("%-12s %ld updates: %lu mallocs, %lu operator news, %d failed updates (checksum %g)\n", name, UPDATES,
                allocations, news, bad, sink);
    return (allocations == 0 && news == 0 && bad == 0) ? 0 : 1;
}

int main() {
    // The hooks see what they are meant to: an armed malloc and an armed new are counted.
    armed = true;
    void *volatile p = std::malloc(16);
    int *volatile i = new int(3);
    armed = false;
    std::free(p);
    delete i;
    if (allocations != 1 || news != 1) {
        std::printf("self-test failed: the hooks counted %lu mallocs and %lu news, not 1 and 1\n", allocations, news);
        return 1;
    }
    int failures = 0;
#define HINFGEN_RUN(Class, arm) failures += run<hinfgen::Class>(#arm);
    HINFGEN_FOR_EACH_CLASS(HINFGEN_RUN)
#undef HINFGEN_RUN
    return failures == 0 ? 0 : 1;
}
