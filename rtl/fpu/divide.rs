//! `Divider` — iterative significand division for div, 2 quotient bits a cycle.
//!
//! Restoring radix-2 division, two steps per clock. Started by `start_i`
//! (the cycle the operation sits in pipeline stage S1), it runs
//! [`DIV_CYCLES`] = 14 cycles — the first with `start_i` high, then 13 with
//! `busy_o` high — and in the last one raises `done_o` for one cycle with the
//! result on its outputs, which the FPU forwards to the shared rounder. The
//! FPU's division latency and interval (`fpu.rs`) and the counter's last
//! value below are derived from `DIV_CYCLES`.
//!
//! With normalised significands `a, b ∈ [2^23, 2^24)` and partial remainder
//! `r₀ = a`, each step takes `q = (r ≥ b)`, `r ← 2·(r − q·b)`; the
//! invariant `r < 2b < 2^25` keeps `r` in 26 bits. After 28 steps
//! `q ≈ a/b · 2^27`, in the rounder's layout (`addsub.rs`) with integer bit at
//! 27 (a ≥ b) or 26; the remainder's non-zero test is ORed into bit 0
//! (sticky). The caller passes `exp_i = ea − eb + 126`.
//!
//! Special-case results ride along unchanged (`sp_*`), so every division has
//! the same latency. A `start_i` while busy restarts the unit.
use crate::prelude::*;

/// Quotient bits produced: 24 of the significand, 2 guard bits, and bit 27
/// for a ≥ b (`sig_o` layout above).
pub const QUOTIENT_BITS: u32 = 28;
/// Quotient bits per cycle (restoring steps per clock).
pub const BITS_PER_CYCLE: u32 = 2;
/// Cycles of one division, the first one included.
pub const DIV_CYCLES: u32 = QUOTIENT_BITS / BITS_PER_CYCLE;
/// Value of `cnt` in the last cycle.
const LAST_COUNT: u64 = DIV_CYCLES as u64 - 1;
const _: () = assert!(LAST_COUNT < 16, "cnt is 4 bits wide");
const _: () = assert!(QUOTIENT_BITS % BITS_PER_CYCLE == 0 && BITS_PER_CYCLE == 2, "the update below does 2 steps");

#[derive(LogicBlock, Default)]
pub struct Divider {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// Load the operands and run the first iteration.
    pub start_i: Signal<In, Bit>,
    pub a_sig_i: Signal<In, Bits<24>>,
    pub b_sig_i: Signal<In, Bits<24>>,
    pub sign_i: Signal<In, Bit>,
    pub exp_i: Signal<In, Bits<10>>,
    pub sp_i: Signal<In, Bit>,
    pub sp_bits_i: Signal<In, Bits<32>>,
    pub sp_flags_i: Signal<In, Bits<5>>,
    /// Iterations 2‥14 in progress.
    pub busy_o: Signal<Out, Bit>,
    /// Last iteration: the outputs below are valid this cycle.
    pub done_o: Signal<Out, Bit>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    pub sig_o: Signal<Out, Bits<28>>,
    pub sp_o: Signal<Out, Bit>,
    pub sp_bits_o: Signal<Out, Bits<32>>,
    pub sp_flags_o: Signal<Out, Bits<5>>,
    // Invariants: `busy` is high from the cycle after a start until the last
    // cycle (cnt = LAST_COUNT), and low after a reset; `cnt` counts the
    // cycles of the division, 1 in the cycle after the start. While busy,
    // `rem` is the partial remainder r < 2·dvs (26 bits suffice), `dvs` the
    // divisor b ∈ [2^23, 2^24), `quo` the quotient bits so far, two per
    // cycle; `sign`…`sp_flags` hold the operation's other fields unchanged.
    busy: DFF<Bit>,
    cnt: DFF<Bits<4>>,
    rem: DFF<Bits<26>>,
    dvs: DFF<Bits<26>>,
    quo: DFF<Bits<28>>,
    sign: DFF<Bit>,
    exp: DFF<Bits<10>>,
    sp: DFF<Bit>,
    sp_bits: DFF<Bits<32>>,
    sp_flags: DFF<Bits<5>>,
    r_in: Signal<Local, Bits<26>>,
    d_in: Signal<Local, Bits<26>>,
    q_in: Signal<Local, Bits<28>>,
    q1: Signal<Local, Bit>,
    q2: Signal<Local, Bit>,
    r1: Signal<Local, Bits<26>>,
    r2: Signal<Local, Bits<26>>,
    q_next: Signal<Local, Bits<28>>,
    last_count: Param<LAST_COUNT, 4>,
}

impl Logic for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, busy, cnt, rem, dvs, quo, sign, exp, sp, sp_bits, sp_flags);
        self.r_in.next = self.rem.q.val();
        self.d_in.next = self.dvs.q.val();
        self.q_in.next = self.quo.q.val();
        if self.start_i.val() {
            self.r_in.next = bit_cast::<26, 24>(self.a_sig_i.val());
            self.d_in.next = bit_cast::<26, 24>(self.b_sig_i.val());
            self.q_in.next = 0.into();
        }
        // Step 1
        self.q1.next = !(self.r_in.val() < self.d_in.val());
        self.r1.next = self.r_in.val() << 1;
        if self.q1.val() {
            self.r1.next = (self.r_in.val() - self.d_in.val()) << 1;
        }
        // Step 2
        self.q2.next = !(self.r1.val() < self.d_in.val());
        self.r2.next = self.r1.val() << 1;
        if self.q2.val() {
            self.r2.next = (self.r1.val() - self.d_in.val()) << 1;
        }
        self.q_next.next = self.q_in.val() << 2;
        if self.q1.val() {
            self.q_next.next = self.q_next.val() | 2;
        }
        if self.q2.val() {
            self.q_next.next = self.q_next.val() | 1;
        }
        self.rem.d.next = self.r2.val();
        self.quo.d.next = self.q_next.val();
        self.dvs.d.next = self.d_in.val();
        // Control
        self.done_o.next = self.busy.q.val() & (self.cnt.q.val() == self.last_count.val()) & !self.start_i.val();
        if self.start_i.val() {
            self.busy.d.next = true;
            self.cnt.d.next = 1.into();
            self.sign.d.next = self.sign_i.val();
            self.exp.d.next = self.exp_i.val();
            self.sp.d.next = self.sp_i.val();
            self.sp_bits.d.next = self.sp_bits_i.val();
            self.sp_flags.d.next = self.sp_flags_i.val();
        } else if self.busy.q.val() {
            self.cnt.d.next = self.cnt.q.val() + 1;
            if self.cnt.q.val() == self.last_count.val() {
                self.busy.d.next = false;
            }
        }
        if self.rst.val() {
            self.busy.d.next = false;
            self.cnt.d.next = 0.into();
        }
        self.busy_o.next = self.busy.q.val();
        self.sign_o.next = self.sign.q.val();
        self.exp_o.next = self.exp.q.val();
        self.sp_o.next = self.sp.q.val();
        self.sp_bits_o.next = self.sp_bits.q.val();
        self.sp_flags_o.next = self.sp_flags.q.val();
        self.sig_o.next = self.q_next.val();
        if self.r2.val().any() {
            self.sig_o.next = self.q_next.val() | 1;
        }
    }
}
