//! The paper arm's and the UR5's H∞ controller (`hinf_torque`) and forward dynamics on a
//! Cortex-M4F, in f64 (software floating point) and f32 (the FPU), under QEMU's mps2-an386.
//!
//! At each reference state CasADi evaluated (design/ir/<arm>.reference.json) it compares both
//! precisions against CasADi, as ‖Δ‖∞ / (1 + ‖CasADi‖∞): f64 within [`F64_TOL`], f32 within the
//! bound derived for the function (`make f32-error`). Then it counts the instructions of one
//! controller update and of one forward-dynamics call (SysTick under `-icount shift=0`, where
//! the virtual clock advances one tick per instruction, calibrated against a loop of known
//! length) and the stack each uses (painted before the call, scanned after), and the
//! instructions of one sin/cos pair by `math::single::sincos` and by libm's `sincosf`. It
//! prints one line per figure and exits with status 0 when every error is within its bound.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use hinfgen_generated_base::flat;

mod references {
    include!(concat!(env!("OUT_DIR"), "/references.rs"));
}

/// The f64 code runs the same operations in the same order as on the build machine (IEEE
/// software floating point, no fused multiply–add), so it agrees with CasADi as the host's does.
const F64_TOL: f64 = 1e-10;

/// Calls timed per figure; the figure is their mean.
const REPS: u32 = 16;

/// Bytes of stack painted below the caller's stack pointer.
const PAINT: usize = 32 * 1024;
const PATTERN: u32 = 0xA5C3_5A3C;

/// ‖got − want‖∞ / (1 + ‖want‖∞).
fn rel(got: &[f64], want: &[f64]) -> f64 {
    let (mut d, mut m) = (0.0_f64, 0.0_f64);
    for (g, w) in got.iter().zip(want) {
        let e = (g - w).abs();
        // NaN is the worst error
        d = if e.is_nan() || e > d {
            if e.is_nan() {
                f64::INFINITY
            } else {
                e
            }
        } else {
            d
        };
        m = m.max(w.abs());
    }
    d / (1.0 + m)
}

fn widen<const N: usize>(y: [f32; N]) -> [f64; N] {
    y.map(f64::from)
}

/// SysTick as a free-running 24-bit down-counter on the core clock.
struct Clock {
    syst: SYST,
    /// Instructions per SysTick tick, measured by [`Clock::calibrate`].
    per_tick: f64,
}

impl Clock {
    fn new(mut syst: SYST) -> Self {
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(0x00FF_FFFF);
        syst.clear_current();
        syst.enable_counter();
        let mut clock = Clock { syst, per_tick: 1.0 };
        clock.calibrate();
        clock
    }

    fn ticks(&mut self, mut f: impl FnMut()) -> u32 {
        self.syst.clear_current();
        let start = SYST::get_current();
        f();
        let end = SYST::get_current();
        start.wrapping_sub(end) & 0x00FF_FFFF
    }

    /// A loop of two instructions per turn (`subs`, `bne`), 2·10⁶ instructions in all.
    fn calibrate(&mut self) {
        let turns: u32 = 1_000_000;
        let t = self.ticks(|| unsafe {
            core::arch::asm!("1:", "subs {0}, {0}, #1", "bne 1b", inout(reg) turns => _, options(nomem, nostack));
        });
        self.per_tick = 2.0 * f64::from(turns) / f64::from(t.max(1));
    }

    /// Mean instructions of one call of `f`.
    fn instructions(&mut self, mut f: impl FnMut()) -> f64 {
        let t = self.ticks(|| {
            for _ in 0..REPS {
                f();
            }
        });
        f64::from(t) * self.per_tick / f64::from(REPS)
    }
}

/// The stack `f` uses below the current stack pointer, in bytes.
#[inline(never)]
fn stack_used(f: impl FnOnce()) -> usize {
    let sp = cortex_m::register::msp::read() as usize;
    let bottom = sp - PAINT;
    // The painted region lies below every live frame; nothing else uses it meanwhile.
    for a in (bottom..sp).step_by(4) {
        unsafe { (a as *mut u32).write_volatile(PATTERN) };
    }
    f();
    let mut a = bottom;
    while a < sp && unsafe { (a as *const u32).read_volatile() } == PATTERN {
        a += 4;
    }
    sp - a
}

/// One arm: its accuracy at the reference states, and the controller's and forward dynamics'
/// instructions and stack at the first of them with the arm's own design.
macro_rules! arm {
    ($clock:ident, $name:literal, $krate:ident, $n:literal, $hinf:ident, $hinf_bound:ident, $fd:ident, $fd_bound:ident) => {{
        use $krate as arm;
        type V64 = [f64; $n];
        type M64 = [[f64; $n]; $n];
        type V32 = [f32; $n];
        type M32 = [[f32; $n]; $n];
        fn check(ok: &mut bool, function: &str, precision: &str, worst: f64, bound: f64) {
            let pass = worst <= bound;
            *ok &= pass;
            hprintln!(
                "RESULT arm={} function={} precision={} worst={:e} bound={:e} ok={}",
                $name,
                function,
                precision,
                worst,
                bound,
                u8::from(pass)
            );
        }
        let mut ok = true; // within bounds
        let (mut h64, mut h32, mut f64w, mut f32w) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
        for (x, want) in references::$hinf {
            let (kp, kv, p21, p22) = (flat::matrix(x[5]), flat::matrix(x[6]), flat::matrix(x[7]), flat::matrix(x[8]));
            let y = arm::hinf_torque(
                flat::vector(x[0]),
                flat::vector(x[1]),
                flat::vector(x[2]),
                flat::vector(x[3]),
                flat::vector(x[4]),
                &kp,
                &kv,
                &p21,
                &p22,
                x[9][0],
            );
            h64 = h64.max(rel(&y, want));
            let (kp, kv, p21, p22) =
                (flat::matrix_f32(x[5]), flat::matrix_f32(x[6]), flat::matrix_f32(x[7]), flat::matrix_f32(x[8]));
            let y = arm::single::hinf_torque(
                &flat::vector_f32(x[0]),
                &flat::vector_f32(x[1]),
                &flat::vector_f32(x[2]),
                &flat::vector_f32(x[3]),
                &flat::vector_f32(x[4]),
                &kp,
                &kv,
                &p21,
                &p22,
                x[9][0] as f32,
            );
            h32 = h32.max(rel(&widen(y), want));
        }
        for (x, want) in references::$fd {
            let y = arm::forward_dynamics(flat::vector(x[0]), flat::vector(x[1]), flat::vector(x[2]));
            f64w = f64w.max(rel(&y, want));
            let y = arm::single::forward_dynamics(
                &flat::vector_f32(x[0]),
                &flat::vector_f32(x[1]),
                &flat::vector_f32(x[2]),
            );
            f32w = f32w.max(rel(&widen(y), want));
        }
        check(&mut ok, "hinf_torque", "f64", h64, F64_TOL);
        check(&mut ok, "hinf_torque", "f32", h32, references::$hinf_bound);
        check(&mut ok, "forward_dynamics", "f64", f64w, F64_TOL);
        check(&mut ok, "forward_dynamics", "f32", f32w, references::$fd_bound);

        // The update with the arm's design, through function pointers so that each is one call.
        let (x, _) = references::$hinf[0];
        let d = arm::DESIGN;
        let hinf64: fn(&V64, &V64, &V64, &V64, &V64, &M64, &M64, &M64, &M64, f64) -> V64 = arm::hinf_torque;
        let hinf32: fn(&V32, &V32, &V32, &V32, &V32, &M32, &M32, &M32, &M32, f32) -> V32 = arm::single::hinf_torque;
        let fd64: fn(&V64, &V64, &V64) -> V64 = arm::forward_dynamics;
        let fd32: fn(&V32, &V32, &V32) -> V32 = arm::single::forward_dynamics;
        let v64 = |k: usize| -> V64 { *flat::vector(x[k]) };
        let v32 = |k: usize| -> V32 { flat::vector_f32(x[k]) };
        let m32 = |m: &M64| -> M32 { m.map(|row| row.map(|v| v as f32)) };
        let (q, qd, qr, qdr, qddr) = (v64(0), v64(1), v64(2), v64(3), v64(4));
        let (q32, qd32, qr32, qdr32, qddr32) = (v32(0), v32(1), v32(2), v32(3), v32(4));
        let (kp32, kv32, p2132, p2232) = (m32(&d.kp), m32(&d.kv), m32(&d.p21), m32(&d.p22));
        let tau = [1.0_f64; $n];
        let tau32 = [1.0_f32; $n];
        let timing = |clock: &mut Clock, function: &str, precision: &str, call: &mut dyn FnMut()| {
            let instructions = clock.instructions(&mut *call);
            let stack = stack_used(|| call());
            hprintln!(
                "TIMING arm={} function={} precision={} instructions={:.0} stack={}",
                $name,
                function,
                precision,
                instructions,
                stack
            );
        };
        let clock: &mut Clock = &mut $clock;
        timing(clock, "hinf_torque", "f64", &mut || {
            black_box((black_box(hinf64))(&q, &qd, &qr, &qdr, &qddr, &d.kp, &d.kv, &d.p21, &d.p22, d.r));
        });
        timing(clock, "hinf_torque", "f32", &mut || {
            black_box((black_box(hinf32))(
                &q32, &qd32, &qr32, &qdr32, &qddr32, &kp32, &kv32, &p2132, &p2232, d.r as f32,
            ));
        });
        timing(clock, "forward_dynamics", "f64", &mut || {
            black_box((black_box(fd64))(&q, &qd, &tau));
        });
        timing(clock, "forward_dynamics", "f32", &mut || {
            black_box((black_box(fd32))(&q32, &qd32, &tau32));
        });
        ok
    }};
}

#[inline(never)]
fn sincos_single(x: f32) -> (f32, f32) {
    hinfgen_generated_base::math::single::sincos(x)
}

#[inline(never)]
fn sincos_libm(x: f32) -> (f32, f32) {
    libm::sincosf(x)
}

#[entry]
fn main() -> ! {
    let peripherals = cortex_m::Peripherals::take().expect("the core peripherals, once");
    let mut clock = Clock::new(peripherals.SYST);
    hprintln!("CALIBRATION instructions_per_tick={:.3}", clock.per_tick);
    let mut ok = arm!(
        clock,
        "paper_2link",
        hinfgen_generated_paper_2link,
        2,
        PAPER_2LINK_HINF_TORQUE,
        PAPER_2LINK_HINF_TORQUE_BOUND,
        PAPER_2LINK_FORWARD_DYNAMICS,
        PAPER_2LINK_FORWARD_DYNAMICS_BOUND
    );
    ok &= arm!(
        clock,
        "ur5",
        hinfgen_generated_ur5,
        6,
        UR5_HINF_TORQUE,
        UR5_HINF_TORQUE_BOUND,
        UR5_FORWARD_DYNAMICS,
        UR5_FORWARD_DYNAMICS_BOUND
    );
    for (name, f) in [("single", sincos_single as fn(f32) -> (f32, f32)), ("libm", sincos_libm)] {
        let n = clock.instructions(|| {
            black_box(f(black_box(0.7)));
        });
        hprintln!("SINCOS impl={} instructions={:.0}", name, n);
    }
    hprintln!("DONE ok={}", u8::from(ok));
    debug::exit(if ok { debug::EXIT_SUCCESS } else { debug::EXIT_FAILURE });
    loop {}
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("PANIC {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}
