// A 1 kHz control loop in C++ against hinfgen's C ABI: the UR5's H-infinity controller
// (hinfgen::Ur5::Controller, saturating at the arm's effort limits) tracks a smooth reference,
// and the plant is the generated forward dynamics of the same arm, integrated by RK4 over each
// 1 ms period with the torque held (zero-order hold).
//
// The loop sleeps with clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) until an absolute
// deadline that advances by exactly one period per cycle, so the rate does not drift with the
// work done. It times the controller update alone (clock_gettime around it), and counts a
// deadline miss when a cycle's work ends after the next cycle's deadline.
//
//   cpp_loop [CYCLES] [--fifo]
//
// --fifo asks for SCHED_FIFO and locked memory (needs privileges; the run says whether it got
// them). Prints the measurements as `key: value` lines; exits 1 if an update failed or the
// tracking error grew beyond 0.1 rad.
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hinfgen.hpp"

using Arm = hinfgen::Ur5;
using V = Arm::Vector;

static constexpr long PERIOD_NS = 1000000;  // 1 kHz
static constexpr double DT = 1e-3;          // [s]

static std::int64_t now_ns() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

// The reference: a sinusoid of 0.3 rad about the UR5 study's start, period 4 s per joint
// (staggered), with its exact velocity and acceleration.
static void reference(double t, V& q, V& qd, V& qdd) {
    static const V q0{0.0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966, -1.5707963267948966, 0.0};
    for (std::size_t i = 0; i < Arm::n; i++) {
        const double w = 2.0 * M_PI / (4.0 + 0.5 * double(i));
        q[i] = q0[i] + 0.3 * std::sin(w * t);
        qd[i] = 0.3 * w * std::cos(w * t);
        qdd[i] = -0.3 * w * w * std::sin(w * t);
    }
}

// One RK4 step of the plant x = (q, qd) over DT with the torque held.
static void plant_step(V& q, V& qd, const V& tau) {
    auto f = [&](const V& x, const V& v, V& dx, V& dv) {
        dx = v;
        dv = Arm::forward_dynamics(x, v, tau);
    };
    V k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v, xq, xv;
    f(q, qd, k1q, k1v);
    for (std::size_t i = 0; i < Arm::n; i++) xq[i] = q[i] + 0.5 * DT * k1q[i], xv[i] = qd[i] + 0.5 * DT * k1v[i];
    f(xq, xv, k2q, k2v);
    for (std::size_t i = 0; i < Arm::n; i++) xq[i] = q[i] + 0.5 * DT * k2q[i], xv[i] = qd[i] + 0.5 * DT * k2v[i];
    f(xq, xv, k3q, k3v);
    for (std::size_t i = 0; i < Arm::n; i++) xq[i] = q[i] + DT * k3q[i], xv[i] = qd[i] + DT * k3v[i];
    f(xq, xv, k4q, k4v);
    for (std::size_t i = 0; i < Arm::n; i++) {
        q[i] += DT / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
        qd[i] += DT / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
    }
}

static double percentile(std::vector<std::int64_t>& sorted, double p) {
    const std::size_t k = std::min(sorted.size() - 1, std::size_t(p / 100.0 * double(sorted.size())));
    return double(sorted[k]);
}

int main(int argc, char** argv) {
    long cycles = 100000;
    bool fifo = false;
    for (int a = 1; a < argc; a++) {
        if (std::strcmp(argv[a], "--fifo") == 0) {
            fifo = true;
        } else {
            cycles = std::strtol(argv[a], nullptr, 10);
            if (cycles <= 0) {
                std::fprintf(stderr, "usage: cpp_loop [CYCLES] [--fifo]\n");
                return 2;
            }
        }
    }
    const char* sched = "SCHED_OTHER (default)";
    if (fifo) {
        sched_param sp{};
        sp.sched_priority = 80;
        const bool got = sched_setscheduler(0, SCHED_FIFO, &sp) == 0 && mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
        sched = got ? "SCHED_FIFO 80, mlockall" : "SCHED_OTHER (SCHED_FIFO refused)";
    }
    // Set-up: every buffer is allocated here, before the loop.
    std::vector<std::int64_t> compute(std::size_t(cycles), 0), wake(std::size_t(cycles), 0);
    Arm::Controller ctrl;  // the arm file's design, the UR5's effort limits, the H-infinity law
    V q{}, qd{}, q_ref{}, qd_ref{}, qdd_ref{}, tau{};
    reference(0.0, q, qd, qdd_ref);  // start on the reference
    long misses = 0, failures = 0;
    double max_err = 0.0, max_tau_ratio = 0.0;
    timespec deadline{};
    clock_gettime(CLOCK_MONOTONIC, &deadline);
    for (long k = 0; k < cycles; k++) {
        deadline.tv_nsec += PERIOD_NS;
        if (deadline.tv_nsec >= 1000000000) deadline.tv_nsec -= 1000000000, deadline.tv_sec += 1;
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) != 0) {
        }
        const std::int64_t due = std::int64_t(deadline.tv_sec) * 1000000000 + deadline.tv_nsec;
        const std::int64_t t0 = now_ns();
        reference(double(k) * DT, q_ref, qd_ref, qdd_ref);
        const std::int64_t t1 = now_ns();
        if (ctrl.update(q, qd, q_ref, qd_ref, qdd_ref, tau) != hinfgen::Status::ok) failures++;
        const std::int64_t t2 = now_ns();
        compute[std::size_t(k)] = t2 - t1;
        wake[std::size_t(k)] = t0 - due;
        for (std::size_t i = 0; i < Arm::n; i++) {
            max_err = std::max(max_err, std::fabs(q_ref[i] - q[i]));
            max_tau_ratio = std::max(max_tau_ratio, std::fabs(tau[i]) / ctrl.raw().effort[i]);
        }
        plant_step(q, qd, tau);  // the simulated arm moves for one period
        if (now_ns() > due + PERIOD_NS) misses++;
    }
    std::sort(compute.begin(), compute.end());
    std::sort(wake.begin(), wake.end());
    std::printf("arm: ur5\nlaw: hinf_torque\ncycles: %ld\nperiod_us: %ld\nscheduler: %s\n", cycles, PERIOD_NS / 1000,
                sched);
    std::printf("update_ns_p50: %.0f\nupdate_ns_p99: %.0f\nupdate_ns_p999: %.0f\nupdate_ns_max: %.0f\n",
                percentile(compute, 50), percentile(compute, 99), percentile(compute, 99.9), double(compute.back()));
    std::printf("wake_latency_us_p50: %.1f\nwake_latency_us_p99: %.1f\nwake_latency_us_max: %.1f\n",
                percentile(wake, 50) / 1e3, percentile(wake, 99) / 1e3, double(wake.back()) / 1e3);
    std::printf("deadline_misses: %ld\nfailed_updates: %ld\nmax_tracking_error_rad: %.3e\nmax_torque_over_effort: %.3f\n",
                misses, failures, max_err, max_tau_ratio);
    return (failures == 0 && max_err < 0.1) ? 0 : 1;
}
