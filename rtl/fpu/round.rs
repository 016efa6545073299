//! `Round` — the one rounding and packing stage shared by add, sub, mul, div.
//!
//! Combinational (pipeline stage S2). Input: sign, exponent `exp_i`
//! (10-bit two's complement) and a 28-bit significand `sig_i` whose value is
//! `sig_i · 2^(exp_i − 127 − 26)` (bit 27 may hold a carry; bit 0 is sticky),
//! or a special-case result (`sp_i`) that passes through untouched.
//!
//! Two paths, chosen by the three top bits of `sig_i` (near/far split, as in
//! fast FPU adders), so the leading-zero count is never in series with the
//! rounding:
//!
//! *Far* (one of `sig_i[27:25]` set: every mul and div, and add/sub with at
//! most one bit of cancellation — which may be inexact):
//! 1. Normalise by at most two bits: `y = (sig_i << 4)`, `<< 5` or `<< 6`, so
//!    `y[31]` is the integer bit, with `e = exp_i + 1`, `exp_i` or `exp_i − 1`
//!    its biased exponent.
//! 2. Tiny results (`e ≤ 0`) are shifted right by `1 − e` (≤ 31), jamming
//!    every bit shifted out into the sticky bit; their exponent field is 0.
//! 3. Round to nearest even on `y[31:8]` with guard `y[7]` and sticky `y[6:0]`;
//!    the word `{exponent field, fraction}` is incremented once, so the carry
//!    from the fraction into the exponent field turns a subnormal into the
//!    smallest normal, or an all-ones significand into the next binade.
//! 4. Overflow (`e ≥ 255`, or rounding up into 255) gives ±∞ with OF|NX.
//!
//! *Near* (`sig_i[27:25]` clear: add/sub with a cancellation of two bits or
//! more, possible only when the operands' exponents differ by at most one,
//! so nothing was shifted out and the result fits 24 bits — it is exact):
//! `y = (sig_i << 4) << lz` (the leading-zero count), `e = exp_i + 1 − lz`.
//! A result below 2^−126 is exactly representable as a subnormal, whose
//! fraction is `(sig_i << 4) << exp_i` (or `>> −exp_i`): the normalising and
//! the denormalising shift combined. No rounding, no flag.
//!
//! Flags `{NV, DZ, OF, UF, NX}`: NX when a guard or sticky bit was lost (or on
//! overflow); UF when the result is tiny *after rounding* — it would be below
//! 2^−126 even with an unbounded exponent — and inexact (the SoftFloat and
//! x86 convention).
use super::normalize::Normalize32;
use super::{code, flag};
use super::parts::{self, Opt};
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct Round {
    pub sign_i: Signal<In, Bit>,
    pub exp_i: Signal<In, Bits<10>>,
    pub sig_i: Signal<In, Bits<28>>,
    pub sp_i: Signal<In, Bit>,
    pub sp_bits_i: Signal<In, Bits<32>>,
    pub sp_flags_i: Signal<In, Bits<5>>,
    /// `RoundPrep` words for the far path's `e = exp_i + 1 − k`, k = 0, 1, 2.
    pub c0_i: Signal<In, Bits<16>>,
    pub c1_i: Signal<In, Bits<16>>,
    pub c2_i: Signal<In, Bits<16>>,
    pub result_o: Signal<Out, Bits<32>>,
    pub flags_o: Signal<Out, Bits<5>>,
    norm: Normalize32,
    x: Signal<Local, Bits<32>>,
    near: Signal<Local, Bit>,
    exp_p1: Signal<Local, Bits<8>>,
    neg_exp: Signal<Local, Bits<5>>,
    // Far path
    y: Signal<Local, Bits<32>>,
    c: Signal<Local, Bits<16>>,
    e_le0: Signal<Local, Bit>,
    e_ge255: Signal<Local, Bit>,
    sh: Signal<Local, Bits<5>>,
    mask: Signal<Local, Bits<32>>,
    yd: Signal<Local, Bits<32>>,
    guard: Signal<Local, Bit>,
    sticky: Signal<Local, Bit>,
    ebase: Signal<Local, Bits<32>>,
    inc: Signal<Local, Bits<32>>,
    pack: Signal<Local, Bits<32>>,
    nx: Signal<Local, Bit>,
    tiny: Signal<Local, Bit>,
    of: Signal<Local, Bit>,
    // Near path
    e_n: Signal<Local, Bits<8>>,
    near_sub: Signal<Local, Bit>,
    sub_sh: Signal<Local, Bits<5>>,
    y_sub: Signal<Local, Bits<32>>,
    pack_n: Signal<Local, Bits<32>>,
    sign_word: Signal<Local, Bits<32>>,
    pos_inf: Param<{ code::INF }, 32>,
    of_flag: Param<{ flag::OF }, 5>,
    uf_flag: Param<{ flag::UF }, 5>,
    nx_flag: Param<{ flag::NX }, 5>,
    // Split in two stages (the 5-stage FPU): what the first half found,
    // registered at the end of S2 (`r_*`), and read back in S2b (`b_*`):
    // sign, special case, non-zero, near path and its word, the far path's
    // word before the increment, the increment, its overflow and flags.
    pub clk: Opt<Signal<In, Clock>>,
    r_sign: Opt<DFF<Bit>>,
    r_sp: Opt<DFF<Bit>>,
    r_sp_bits: Opt<DFF<Bits<32>>>,
    r_sp_flags: Opt<DFF<Bits<5>>>,
    r_nz: Opt<DFF<Bits<1>>>,
    r_near: Opt<DFF<Bit>>,
    r_pack_n: Opt<DFF<Bits<32>>>,
    r_pack: Opt<DFF<Bits<32>>>,
    r_inc: Opt<DFF<Bits<32>>>,
    r_ge255: Opt<DFF<Bit>>,
    r_nx: Opt<DFF<Bit>>,
    r_tiny: Opt<DFF<Bit>>,
    b_sign: Opt<Signal<Local, Bit>>,
    b_sp: Opt<Signal<Local, Bit>>,
    b_sp_bits: Opt<Signal<Local, Bits<32>>>,
    b_sp_flags: Opt<Signal<Local, Bits<5>>>,
    b_nz: Opt<Signal<Local, Bits<1>>>,
    b_near: Opt<Signal<Local, Bit>>,
    b_pack_n: Opt<Signal<Local, Bits<32>>>,
    b_pack: Opt<Signal<Local, Bits<32>>>,
    b_nx: Opt<Signal<Local, Bit>>,
    b_tiny: Opt<Signal<Local, Bit>>,
}

impl Round {
    /// The rounder of an FPU of depth `depth`: combinational (S2) up to
    /// depth 4; at depth 5 split over S2 and S2b by registers (`clk` is
    /// then its clock): the normalising and denormalising shifts, the
    /// round-up decision and the near path in S2, the increment, overflow
    /// and the choice of the result in S2b.
    pub fn new(depth: u32) -> Round {
        if depth < 5 {
            return Round::default();
        }
        Round {
            clk: Opt::when(true),
            r_sign: Opt::when(true),
            r_sp: Opt::when(true),
            r_sp_bits: Opt::when(true),
            r_sp_flags: Opt::when(true),
            r_nz: Opt::when(true),
            r_near: Opt::when(true),
            r_pack_n: Opt::when(true),
            r_pack: Opt::when(true),
            r_inc: Opt::when(true),
            r_ge255: Opt::when(true),
            r_nx: Opt::when(true),
            r_tiny: Opt::when(true),
            b_sign: Opt::when(true),
            b_sp: Opt::when(true),
            b_sp_bits: Opt::when(true),
            b_sp_flags: Opt::when(true),
            b_nz: Opt::when(true),
            b_near: Opt::when(true),
            b_pack_n: Opt::when(true),
            b_pack: Opt::when(true),
            b_nx: Opt::when(true),
            b_tiny: Opt::when(true),
            ..Round::default()
        }
    }

    /// Split over two stages (see [`Round::new`]).
    pub fn split(&self) -> bool {
        self.clk.is_some()
    }

    /// The pieces of the logic in order (see `parts.rs`).
    fn pieces(&self) -> &'static [usize] {
        if self.split() {
            &[FAR_PATH, TININESS, NEAR_PATH, S2B, RESULT_IN_S2B]
        } else {
            &[FAR_PATH, INCREMENT, TININESS, NEAR_PATH, RESULT]
        }
    }
}

// The registers of the split rounder, listed once (`parts::registers!`).
parts::registers!(Round {
    |r: &Round| r.split() => [r_sign, r_sp, r_sp_bits, r_sp_flags, r_nz, r_near, r_pack_n, r_pack, r_inc, r_ge255, r_nx, r_tiny],
});

/// The pieces (`parts.rs`): the far path up to the increment, the
/// increment (one stage), tininess, the near path, the result; split in
/// two stages, the S2 → S2b registers with the increment in S2b, and the
/// result from them.
const FAR_PATH: usize = 0;
const INCREMENT: usize = 1;
const TININESS: usize = 2;
const NEAR_PATH: usize = 3;
const RESULT: usize = 4;
const S2B: usize = 5;
const RESULT_IN_S2B: usize = 14;

/// Runs, connects or emits piece `k` of the block (see `parts.rs`).
macro_rules! round_piece {
    ($self:ident, $k:expr, $f:ident) => {
        parts::piece!(Round, [FAR_PATH, INCREMENT, TININESS, NEAR_PATH, RESULT, S2B, RESULT_IN_S2B], $self, $k, $f)
    };
}

impl Logic for Round {
    fn update(&mut self) {
        self.setup_dffs();
        for &k in self.pieces() {
            round_piece!(self, k, update);
        }
    }

    fn connect(&mut self) {
        self.connect_dffs();
        for &k in self.pieces() {
            round_piece!(self, k, connect);
        }
    }

    fn hdl(&self) -> Verilog {
        let mut v = vec![];
        if self.split() {
            v.push(parts::dff_setup_hdl("clk", &self.dff_names()));
        }
        v.extend(self.pieces().iter().map(|&k| round_piece!(self, k, hdl)));
        parts::hdl(v)
    }
}

// The far path up to its word before the increment.
impl parts::Part<FAR_PATH> for Round {
    #[hdl_gen]
    fn update(&mut self) {
        self.x.next = bit_cast::<32, 28>(self.sig_i.val()) << 4;
        self.near.next = !self.sig_i.val().get_bits::<3>(25).any();
        self.exp_p1.next = self.exp_i.val().get_bits::<8>(0) + 1;
        self.neg_exp.next = 0 - self.exp_i.val().get_bits::<5>(0);

        // ---- Far path: normalise by at most two bits; the exponent facts
        // for each case come precomputed (round_prep.rs).
        self.y.next = self.x.val();
        self.c.next = self.c0_i.val();
        if !self.sig_i.val().get_bit(27) {
            if self.sig_i.val().get_bit(26) {
                self.y.next = self.x.val() << 1;
                self.c.next = self.c1_i.val();
            } else {
                self.y.next = self.x.val() << 2;
                self.c.next = self.c2_i.val();
            }
        }
        self.e_le0.next = self.c.val().get_bit(8);
        self.e_ge255.next = self.c.val().get_bit(9);
        self.sh.next = self.c.val().get_bits::<5>(11);
        // Bits shifted out: a thermometer mask decoded from sh (no adder).
        self.mask.next = !(bits::<32>(0xFFFF_FFFF_u64) << self.sh.val());
        self.yd.next = self.y.val() >> self.sh.val();
        // Round to nearest, ties to even.
        self.guard.next = self.yd.val().get_bit(7);
        self.sticky.next =
            self.yd.val().get_bits::<7>(0).any() | (self.y.val() & self.mask.val()).any();
        self.nx.next = self.guard.val() | self.sticky.val();
        self.inc.next = 0.into();
        if self.guard.val() & (self.sticky.val() | self.yd.val().get_bit(8)) {
            self.inc.next = 1.into();
        }
        // Exponent field and fraction side by side: a normal result has its
        // integer bit at yd[31] (dropped), a tiny one has exponent field 0.
        // The single increment carries into the exponent where needed.
        self.ebase.next = 0.into();
        if !self.e_le0.val() {
            self.ebase.next = bit_cast::<32, 8>(self.c.val().get_bits::<8>(0)) << 23;
        }
        self.pack.next = self.ebase.val() | bit_cast::<32, 23>(self.yd.val().get_bits::<23>(8));
    }
}

// One stage: the increment and its overflow.
impl parts::Part<INCREMENT> for Round {
    #[hdl_gen]
    fn update(&mut self) {
        self.pack.next = self.pack.val() + self.inc.val();
        // Overflow, tininess after rounding.
        self.of.next = self.e_ge255.val() | self.pack.val().get_bits::<8>(23).all();
    }
}

// Tininess after rounding.
impl parts::Part<TININESS> for Round {
    #[hdl_gen]
    fn update(&mut self) {
        self.tiny.next = self.e_le0.val()
            & !(self.c.val().get_bit(10) & self.y.val().get_bits::<24>(8).all() & self.y.val().get_bit(7));
    }
}

// The near path.
impl parts::Part<NEAR_PATH> for Round {
    #[hdl_gen]
    fn update(&mut self) {
        // ---- Near path: exact; full normalisation, or straight to subnormal.
        self.norm.x_i.next = self.x.val();
        self.e_n.next = self.exp_p1.val() - bit_cast::<8, 5>(self.norm.lz_o.val());
        // exp < lz  ⇔  e_n ≤ 0: the result is subnormal.
        self.near_sub.next =
            self.exp_i.val().get_bit(9) | (self.exp_i.val() < bit_cast::<10, 5>(self.norm.lz_o.val()));
        // Only used when subnormal, where −22 ≤ exp ≤ 26.
        self.sub_sh.next = self.exp_i.val().get_bits::<5>(0);
        self.y_sub.next = self.x.val() << self.sub_sh.val();
        if self.exp_i.val().get_bit(9) {
            self.sub_sh.next = self.neg_exp.val();
            self.y_sub.next = self.x.val() >> self.sub_sh.val();
        }
        self.pack_n.next = (bit_cast::<32, 8>(self.e_n.val()) << 23)
            | bit_cast::<32, 23>(self.norm.y_o.val().get_bits::<23>(8));
        if self.near_sub.val() {
            self.pack_n.next = bit_cast::<32, 23>(self.y_sub.val().get_bits::<23>(8));
        }
    }
}

/// Piece `$k`: the result and flags, from the signals named (the
/// rounder's inputs and locals in one stage, their registered copies in S2b).
macro_rules! result_select {
    ($k:ident, $sign:ident, $sp:ident, $sp_bits:ident, $sp_flags:ident, $sig:ident, $near:ident, $pack_n:ident, $of:ident, $pack:ident, $nx:ident, $tiny:ident) => {
        impl parts::Part<$k> for Round {
            #[hdl_gen]
            fn update(&mut self) {
                // ---- Result.
                self.sign_word.next = 0.into();
                if self.$sign.val() {
                    self.sign_word.next = 0x8000_0000_u64.into();
                }
                if self.$sp.val() {
                    self.result_o.next = self.$sp_bits.val();
                    self.flags_o.next = self.$sp_flags.val();
                } else if !self.$sig.val().any() {
                    self.result_o.next = self.sign_word.val();
                    self.flags_o.next = 0.into();
                } else if self.$near.val() {
                    self.result_o.next = self.sign_word.val() | self.$pack_n.val();
                    self.flags_o.next = 0.into();
                } else if self.$of.val() {
                    self.result_o.next = self.sign_word.val() | self.pos_inf.val();
                    self.flags_o.next = self.of_flag.val() | self.nx_flag.val();
                } else {
                    self.result_o.next = self.sign_word.val() | self.$pack.val();
                    self.flags_o.next = 0.into();
                    if self.$nx.val() {
                        self.flags_o.next = self.nx_flag.val();
                        if self.$tiny.val() {
                            self.flags_o.next = self.uf_flag.val() | self.nx_flag.val();
                        }
                    }
                }
            }
        }
    };
}
result_select!(RESULT, sign_i, sp_i, sp_bits_i, sp_flags_i, sig_i, near, pack_n, of, pack, nx, tiny);
result_select!(RESULT_IN_S2B, b_sign, b_sp, b_sp_bits, b_sp_flags, b_nz, b_near, b_pack_n, of, b_pack, b_nx, b_tiny);

// Two stages: the S2 → S2b registers; in S2b, the increment and its
// overflow.
impl parts::Part<S2B> for Round {
    #[hdl_gen]
    fn update(&mut self) {
        self.r_sign.d.next = self.sign_i.val();
        self.r_sp.d.next = self.sp_i.val();
        self.r_sp_bits.d.next = self.sp_bits_i.val();
        self.r_sp_flags.d.next = self.sp_flags_i.val();
        self.r_nz.d.next = 0.into();
        if self.sig_i.val().any() {
            self.r_nz.d.next = 1.into();
        }
        self.r_near.d.next = self.near.val();
        self.r_pack_n.d.next = self.pack_n.val();
        self.r_pack.d.next = self.pack.val();
        self.r_inc.d.next = self.inc.val();
        self.r_ge255.d.next = self.e_ge255.val();
        self.r_nx.d.next = self.nx.val();
        self.r_tiny.d.next = self.tiny.val();
        self.b_sign.next = self.r_sign.q.val();
        self.b_sp.next = self.r_sp.q.val();
        self.b_sp_bits.next = self.r_sp_bits.q.val();
        self.b_sp_flags.next = self.r_sp_flags.q.val();
        self.b_nz.next = self.r_nz.q.val();
        self.b_near.next = self.r_near.q.val();
        self.b_pack_n.next = self.r_pack_n.q.val();
        self.b_nx.next = self.r_nx.q.val();
        self.b_tiny.next = self.r_tiny.q.val();
        self.b_pack.next = self.r_pack.q.val() + self.r_inc.q.val();
        self.of.next = self.r_ge255.q.val() | self.b_pack.val().get_bits::<8>(23).all();
    }
}
