//! `Fpu` — the shared IEEE-754 binary32 floating-point unit (Verilog module `fpu`).
//!
//! Ports (SPEC §4): `clk`, `rst` (synchronous, active high), `start_i`,
//! `op_i[2:0]`, `a_i[31:0]`, `b_i[31:0]` in; `result_o[31:0]`,
//! `flags_o[4:0]` = `{NV, DZ, OF, UF, NX}`, `ready_o` out.
//!
//! | `op_i` | operation | latency L | accepts a new operation |
//! |--------|-----------|-----------|-------------------------|
//! | 0      | a + b     | 3         | every cycle (pipelined) |
//! | 1      | a − b     | 3         | every cycle (pipelined) |
//! | 2      | a × b     | 3         | every cycle (pipelined) |
//! | 3      | a / b     | 16        | iterative: the next div ≥ 14 cycles after this one; other ops meanwhile |
//! | 4      | compare   | 1         | every cycle |
//! | 5‥7    | reserved  | 1         | result qNaN, flags NV |
//!
//! Latency L: with `start_i` high in cycle c (operands sampled at the end of
//! c), `ready_o` is high in cycle c + L, and `result_o`/`flags_o` hold that
//! result until the next result is produced. Compare returns
//! `{28'b0, unordered, gt, eq, lt}`.
//!
//! Handshake. The simple rule of SPEC §4 always works: start an operation in
//! the cycle `ready_o` is high or later. A host may also overlap operations,
//! provided (1) no two results fall due in the same cycle (cycle c + L of
//! each), and (2) a div starts ≥ 14 cycles after the previous div. Breaking
//! (1) loses one of the results (priority: add/sub/mul, then div, then
//! compare); testbenches check both rules every cycle.
//!
//! Pipeline (one stage a cycle):
//!
//! ```text
//!  S0  a_i,b_i ─ Unpack×2 ─ Special ──────────────┐    Compare ── out regs (L=1)
//!  S1  s1 regs ─ AddCore / MulCore ───────────────┤
//!              └ Divider (14 cycles, 2 bits/cycle)┤
//!  S2  s2 regs ─ Round (shared; exponent facts from RoundPrep in S1) ─ out regs (L=3; div 16)
//! ```
//!
//! All control state (`s1_valid`, `s2_valid`, the divider's `busy`, `ready`)
//! is reset by `rst`; so are `result_o` and `flags_o` (to 0).
use super::addsub::AddCore;
use super::compare::Compare;
use super::divide::{Divider, DIV_CYCLES};
use super::mul::MulCore;
use super::round::Round;
use super::round_prep::RoundPrep;
use super::special::Special;
use super::unpack::Unpack;
use crate::prelude::*;

/// Operation codes of `op_i` (SPEC §4; defined in `raytri_spec::fpu`).
pub use raytri_spec::fpu::op;

/// Special result words (SPEC §4, from `raytri_spec::fpu`), as the `u64`
/// values of `Param` fields.
pub mod code {
    /// The canonical quiet NaN, every NaN result.
    pub const QNAN: u64 = raytri_spec::fpu::CANONICAL_NAN as u64;
    /// +∞ (OR the sign bit in for −∞).
    pub const INF: u64 = raytri_spec::fpu::INF as u64;
}

/// Bits of `flags_o` = `{NV, DZ, OF, UF, NX}` (SPEC §4, from
/// `raytri_spec::fpu::flag`), as the `u64` values of `Param` fields.
pub mod flag {
    use raytri_spec::fpu::flag;
    /// Invalid operation.
    pub const NV: u64 = flag::NV as u64;
    /// Division by zero.
    pub const DZ: u64 = flag::DZ as u64;
    /// Overflow.
    pub const OF: u64 = flag::OF as u64;
    /// Underflow (tiny after rounding and inexact).
    pub const UF: u64 = flag::UF as u64;
    /// Inexact.
    pub const NX: u64 = flag::NX as u64;
}

/// Latency in cycles per operation code (see the table above): S0, S1, S2
/// and the output register for add/sub/mul; S0, the divider's
/// `DIV_CYCLES` (its last one stands in for S1), S2 and the output
/// register for div.
pub const LATENCY: [u32; 8] = [3, 3, 3, DIV_CYCLES + 2, 1, 1, 1, 1];
/// Minimum distance between the starts of two divisions: the divider takes
/// a new one in the cycle after its last.
pub const DIV_INTERVAL: u32 = DIV_CYCLES;

#[derive(LogicBlock, Default)]
pub struct Fpu {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// Start an operation; `op_i`, `a_i`, `b_i` are sampled this cycle.
    pub start_i: Signal<In, Bit>,
    pub op_i: Signal<In, Bits<3>>,
    pub a_i: Signal<In, Bits<32>>,
    pub b_i: Signal<In, Bits<32>>,
    /// Result bits (compare: `{28'b0, unordered, gt, eq, lt}`).
    pub result_o: Signal<Out, Bits<32>>,
    /// `{NV, DZ, OF, UF, NX}`.
    pub flags_o: Signal<Out, Bits<5>>,
    /// One-cycle pulse: `result_o`/`flags_o` hold a new result.
    pub ready_o: Signal<Out, Bit>,
    ua: Unpack,
    ub: Unpack,
    cmp: Compare,
    special: Special,
    add: AddCore,
    mul: MulCore,
    div: Divider,
    round: Round,
    prep0: RoundPrep,
    prep1: RoundPrep,
    prep2: RoundPrep,
    // S0 → S1. Invariant: s1_valid is high in the cycle after an add, sub,
    // mul or div started (never after a reset cycle); the other s1 registers
    // then hold that operation, and are don't-care while it is low.
    s1_valid: DFF<Bit>,
    /// `op_i[1:0]`: 0 add, 1 sub, 2 mul, 3 div.
    s1_op: DFF<Bits<2>>,
    /// Unpacked a and b (`unpack.rs`); b with its effective sign (flipped
    /// for sub). Meaningful only when `s1_sp` is low: both finite, non-zero.
    s1_a_sign: DFF<Bit>,
    s1_a_exp: DFF<Bits<10>>,
    /// Bit 23 set (normalised) whenever `s1_sp` is low.
    s1_a_sig: DFF<Bits<24>>,
    s1_b_sign: DFF<Bit>,
    s1_b_exp: DFF<Bits<10>>,
    s1_b_sig: DFF<Bits<24>>,
    /// A special case applies: the result is `s1_sp_bits` with `s1_sp_flags`
    /// and the arithmetic below is discarded (`special.rs`).
    s1_sp: DFF<Bit>,
    s1_sp_bits: DFF<Bits<32>>,
    s1_sp_flags: DFF<Bits<5>>,
    /// |a| < |b|, for the add core (raw magnitudes order like the values).
    s1_swap: DFF<Bit>,
    // S1 → S2. Invariant: s2_valid is high exactly in the cycle after an
    // add/sub/mul was in S1 or the divider raised `done_o` (they never
    // coincide: the overlap rule (1) of the header); then the s2 registers
    // hold one value in the rounder's layout (`addsub.rs`):
    // `s2_sig · 2^(s2_exp − 127 − 26)`, bit 0 sticky, or a special case.
    s2_valid: DFF<Bit>,
    s2_sign: DFF<Bit>,
    s2_exp: DFF<Bits<10>>,
    /// Zero only for an exact zero sum. One of bits 27‥25 is set for every
    /// mul and div and for add/sub with at most one bit of cancellation;
    /// otherwise the value is exact and fits 24 bits (`round.rs`, near path).
    s2_sig: DFF<Bits<28>>,
    s2_sp: DFF<Bit>,
    s2_sp_bits: DFF<Bits<32>>,
    s2_sp_flags: DFF<Bits<5>>,
    /// `RoundPrep` words of `s2_exp + 1`, `s2_exp`, `s2_exp − 1` (always
    /// those of the value in `s2_exp`).
    s2_c0: DFF<Bits<16>>,
    s2_c1: DFF<Bits<16>>,
    s2_c2: DFF<Bits<16>>,
    // Output registers. Invariant: `ready` is high for one cycle per result;
    // `result`/`flags` change only together with it (or on reset, to 0).
    result: DFF<Bits<32>>,
    flags: DFF<Bits<5>>,
    ready: DFF<Bit>,
    qnan: Param<{ code::QNAN }, 32>,
    nv_flag: Param<{ flag::NV }, 5>,
    b_eff: Signal<Local, Bits<32>>,
    s2_exp_in: Signal<Local, Bits<10>>,
}

impl Fpu {
    /// The FPU of configuration `cfg` (see [`raytri_spec::config::FpuConfig`]).
    /// Only the default FPU (depth 3, 2 quotient bits a cycle) is built so
    /// far; any other is refused.
    pub fn new(cfg: raytri_spec::config::FpuConfig) -> Fpu {
        assert_eq!(cfg, raytri_spec::config::DEFAULT.fpu, "only the default FPU is built so far: {cfg:?}");
        Fpu::default()
    }
}

impl Logic for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clk, s1_valid, s1_op, s1_a_sign, s1_a_exp, s1_a_sig, s1_b_sign, s1_b_exp,
            s1_b_sig, s1_sp, s1_sp_bits, s1_sp_flags, s1_swap, s2_valid, s2_sign, s2_exp, s2_sig, s2_sp,
            s2_sp_bits, s2_sp_flags, s2_c0, s2_c1, s2_c2, result, flags, ready
        );
        self.div.clk.next = self.clk.val();
        self.div.rst.next = self.rst.val();

        // ---- S0: unpack, special cases, compare --------------------------
        // b with its effective sign: flipped for sub.
        self.b_eff.next = self.b_i.val();
        if self.op_i.val() == 1 {
            self.b_eff.next = self.b_i.val() ^ 0x8000_0000_u64;
        }
        self.ua.x_i.next = self.a_i.val();
        self.ub.x_i.next = self.b_eff.val();
        self.cmp.a_i.next = self.a_i.val();
        self.cmp.b_i.next = self.b_i.val();
        self.special.op_i.next = self.op_i.val();
        self.special.a_i.next = self.a_i.val();
        self.special.b_i.next = self.b_eff.val();
        self.special.a_zero_i.next = self.ua.zero_o.val();
        self.special.a_inf_i.next = self.ua.inf_o.val();
        self.special.a_nan_i.next = self.ua.nan_o.val();
        self.special.a_snan_i.next = self.ua.snan_o.val();
        self.special.b_zero_i.next = self.ub.zero_o.val();
        self.special.b_inf_i.next = self.ub.inf_o.val();
        self.special.b_nan_i.next = self.ub.nan_o.val();
        self.special.b_snan_i.next = self.ub.snan_o.val();

        self.s1_valid.d.next = self.start_i.val() & (self.op_i.val() < 4);
        if self.start_i.val() {
            self.s1_op.d.next = self.op_i.val().get_bits::<2>(0);
            self.s1_a_sign.d.next = self.ua.sign_o.val();
            self.s1_a_exp.d.next = self.ua.exp_o.val();
            self.s1_a_sig.d.next = self.ua.sig_o.val();
            self.s1_b_sign.d.next = self.ub.sign_o.val();
            self.s1_b_exp.d.next = self.ub.exp_o.val();
            self.s1_b_sig.d.next = self.ub.sig_o.val();
            self.s1_sp.d.next = self.special.sp_o.val();
            self.s1_sp_bits.d.next = self.special.bits_o.val();
            self.s1_sp_flags.d.next = self.special.flags_o.val();
            self.s1_swap.d.next = self.a_i.val().get_bits::<31>(0) < self.b_i.val().get_bits::<31>(0);
        }

        // ---- S1: add/sub or mul core; the divider -------------------------
        self.add.a_sign_i.next = self.s1_a_sign.q.val();
        self.add.a_exp_i.next = self.s1_a_exp.q.val();
        self.add.a_sig_i.next = self.s1_a_sig.q.val();
        self.add.b_sign_i.next = self.s1_b_sign.q.val();
        self.add.b_exp_i.next = self.s1_b_exp.q.val();
        self.add.b_sig_i.next = self.s1_b_sig.q.val();
        self.add.swap_i.next = self.s1_swap.q.val();
        self.mul.a_sign_i.next = self.s1_a_sign.q.val();
        self.mul.a_exp_i.next = self.s1_a_exp.q.val();
        self.mul.a_sig_i.next = self.s1_a_sig.q.val();
        self.mul.b_sign_i.next = self.s1_b_sign.q.val();
        self.mul.b_exp_i.next = self.s1_b_exp.q.val();
        self.mul.b_sig_i.next = self.s1_b_sig.q.val();
        self.div.start_i.next = self.s1_valid.q.val() & (self.s1_op.q.val() == 3);
        self.div.a_sig_i.next = self.s1_a_sig.q.val();
        self.div.b_sig_i.next = self.s1_b_sig.q.val();
        self.div.sign_i.next = self.s1_a_sign.q.val() ^ self.s1_b_sign.q.val();
        self.div.exp_i.next = self.s1_a_exp.q.val() - self.s1_b_exp.q.val() + 126;
        self.div.sp_i.next = self.s1_sp.q.val();
        self.div.sp_bits_i.next = self.s1_sp_bits.q.val();
        self.div.sp_flags_i.next = self.s1_sp_flags.q.val();

        self.s2_valid.d.next = false;
        self.s2_exp_in.next = self.s2_exp.q.val();
        if self.s1_valid.q.val() & (self.s1_op.q.val() != 3) {
            self.s2_valid.d.next = true;
            self.s2_sp.d.next = self.s1_sp.q.val();
            self.s2_sp_bits.d.next = self.s1_sp_bits.q.val();
            self.s2_sp_flags.d.next = self.s1_sp_flags.q.val();
            if self.s1_op.q.val() == 2 {
                self.s2_sign.d.next = self.mul.sign_o.val();
                self.s2_exp_in.next = self.mul.exp_o.val();
                self.s2_sig.d.next = self.mul.sig_o.val();
            } else {
                self.s2_sign.d.next = self.add.sign_o.val();
                self.s2_exp_in.next = self.add.exp_o.val();
                self.s2_sig.d.next = self.add.sig_o.val();
            }
        } else if self.div.done_o.val() {
            self.s2_valid.d.next = true;
            self.s2_sp.d.next = self.div.sp_o.val();
            self.s2_sp_bits.d.next = self.div.sp_bits_o.val();
            self.s2_sp_flags.d.next = self.div.sp_flags_o.val();
            self.s2_sign.d.next = self.div.sign_o.val();
            self.s2_exp_in.next = self.div.exp_o.val();
            self.s2_sig.d.next = self.div.sig_o.val();
        }

        // The rounder's exponent arithmetic for the value entering S2.
        self.s2_exp.d.next = self.s2_exp_in.val();
        self.prep0.e_i.next = self.s2_exp_in.val() + 1;
        self.prep1.e_i.next = self.s2_exp_in.val();
        self.prep2.e_i.next = self.s2_exp_in.val() - 1;
        self.s2_c0.d.next = self.prep0.w_o.val();
        self.s2_c1.d.next = self.prep1.w_o.val();
        self.s2_c2.d.next = self.prep2.w_o.val();

        // ---- S2: the shared rounder; output registers ---------------------
        self.round.sign_i.next = self.s2_sign.q.val();
        self.round.exp_i.next = self.s2_exp.q.val();
        self.round.sig_i.next = self.s2_sig.q.val();
        self.round.sp_i.next = self.s2_sp.q.val();
        self.round.sp_bits_i.next = self.s2_sp_bits.q.val();
        self.round.sp_flags_i.next = self.s2_sp_flags.q.val();
        self.round.c0_i.next = self.s2_c0.q.val();
        self.round.c1_i.next = self.s2_c1.q.val();
        self.round.c2_i.next = self.s2_c2.q.val();

        self.ready.d.next = false;
        if self.s2_valid.q.val() {
            self.ready.d.next = true;
            self.result.d.next = self.round.result_o.val();
            self.flags.d.next = self.round.flags_o.val();
        } else if self.start_i.val() & (self.op_i.val() >= 4) {
            self.ready.d.next = true;
            self.result.d.next = self.qnan.val();
            self.flags.d.next = self.nv_flag.val();
            if self.op_i.val() == 4 {
                self.result.d.next = self.cmp.result_o.val();
                self.flags.d.next = 0.into();
                if self.cmp.nv_o.val() {
                    self.flags.d.next = self.nv_flag.val();
                }
            }
        }

        if self.rst.val() {
            self.s1_valid.d.next = false;
            self.s2_valid.d.next = false;
            self.ready.d.next = false;
            self.result.d.next = 0.into();
            self.flags.d.next = 0.into();
        }
        self.result_o.next = self.result.q.val();
        self.flags_o.next = self.flags.q.val();
        self.ready_o.next = self.ready.q.val();
    }
}
