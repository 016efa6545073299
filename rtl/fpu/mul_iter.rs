//! `MulIter` — the iterative significand product for mul, k = 4 or 2
//! multiplier bits a cycle ([`raytri_spec::config::FpuConfig::mul_bits`]),
//! in place of the one-cycle 24 × 24-bit `MulCore` (`mul.rs`) in an FPU of
//! depth 3.
//!
//! Radix-2^k shift-add, least significant digit first. Started by `start_i`
//! (the cycle the mul sits in pipeline stage S1), it runs
//! [`FpuConfig::mul_cycles`] = 24 / k = 6 or 12 cycles — the first with `start_i` high,
//! then the others with `busy` high — and in the last one raises `done_o`
//! for one cycle with the product on its outputs, which the FPU passes to
//! the shared rounder as it does `MulCore`'s. The operands are read from
//! the FPU's S1 registers every cycle: no operation may start while the
//! product runs ([`FpuConfig::mul_busy`]), so they hold.
//!
//! With `P_i = a · b[4i+3:0]`, cycle i (0‥5) adds digit `d_i = b[4i+3:4i]`:
//!
//! ```text
//! sum_i = acc_{i−1} + a·d_i        (acc_{−1} = 0; sum_i = P_i >> 4i < 2^28)
//! acc_i = sum_i >> 4               (= P_i >> 4(i+1), 24 bits)
//! sticky_i = sticky_{i−1} | (sum_i[3:0] ≠ 0)   (= any of P_i[4i+3:0])
//! ```
//!
//! so in the last cycle `sum_5 = P >> 20 = P[47:20]` exactly and
//! `sticky_4` is the OR of `P[19:0]`: `sig_o = sum_5` with `sticky_4` ORed
//! into bit 0, exactly `MulCore`'s output (the rounder's layout of
//! `addsub.rs`), and `exp_o = ea + eb − 127`, `sign_o = sa ^ sb` like it.
//! (4 bits a cycle is the width for which the last sum is exactly the 28
//! bits the rounder takes: 24 − 4 = 20 low bits, all before the last cycle.)
//! `a·d_i` is the sum of the four shifted copies of `a` the digit's bits
//! select, so a cycle is one five-operand 28-bit addition.
//!
//! At 2 bits a cycle (12 digits) the same with 26-bit sums (`sum2`, one
//! three-operand addition a cycle); the last sum is `P >> 22`, so the two
//! bits below it, `P[21:20]`, shifted out the cycle before, wait in `low`,
//! and `sticky` takes each cycle's `low` as it is replaced:
//!
//! ```text
//! sum2_i = acc_{i−1} + a·d_i        (= P_i >> 2i < 2^26)
//! acc_i = sum2_i >> 2,  low_i = sum2_i[1:0],  sticky_i = sticky_{i−1} | (low_{i−1} ≠ 0)
//! sig_o = {sum2_11, low_10} | sticky_10     (= P[47:20], sticky P[19:0])
//! ```
//!
//! Structure per width (`parts.rs`): the piece `CONTROL` (the operands of
//! this cycle, the control) and `DIGIT4` or `DIGIT2` (the digit's sum).
//!
//! A reset stops the product (`done_o` stays low).
use super::parts::{self, Opt};
use raytri_spec::config::FpuConfig;
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct MulIter {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// Start a product: the first cycle.
    pub start_i: Signal<In, Bit>,
    /// The operands (held for the whole product).
    pub a_sign_i: Signal<In, Bit>,
    pub a_exp_i: Signal<In, Bits<10>>,
    pub a_sig_i: Signal<In, Bits<24>>,
    pub b_sign_i: Signal<In, Bit>,
    pub b_exp_i: Signal<In, Bits<10>>,
    pub b_sig_i: Signal<In, Bits<24>>,
    /// Last cycle: `sig_o` is the product this cycle.
    pub done_o: Signal<Out, Bit>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    pub sig_o: Signal<Out, Bits<28>>,
    // Invariants: `busy` is high from the cycle after a start until the last
    // cycle (cnt = last), low after a reset; in cycle i ≥ 1 of a product
    // `cnt` = i, `acc` = P_{i−1} >> ki and `sticky` the OR of P_{i−1}'s
    // bits below ki (2 bits a cycle: below k(i−1), the two above in `low`;
    // see the module comment).
    busy: DFF<Bit>,
    cnt: DFF<Bits<4>>,
    acc: DFF<Bits<24>>,
    sticky: DFF<Bit>,
    last: Constant<Bits<4>>,
    /// This cycle's digit number, accumulator and sticky bit.
    cnt_in: Signal<Local, Bits<4>>,
    acc_in: Signal<Local, Bits<24>>,
    sticky_in: Signal<Local, Bit>,
    a_ext: Signal<Local, Bits<28>>,
    pp0: Signal<Local, Bits<28>>,
    pp1: Signal<Local, Bits<28>>,
    // 4 bits a cycle.
    digit: Opt<Signal<Local, Bits<4>>>,
    pp2: Opt<Signal<Local, Bits<28>>>,
    pp3: Opt<Signal<Local, Bits<28>>>,
    sum: Opt<Signal<Local, Bits<28>>>,
    // 2 bits a cycle.
    digit2: Opt<Signal<Local, Bits<2>>>,
    sum2: Opt<Signal<Local, Bits<26>>>,
    low: Opt<DFF<Bits<2>>>,
    low_in: Opt<Signal<Local, Bits<2>>>,
    _bits: u32,
}

impl MulIter {
    /// The product of `cfg`: `cfg.mul_bits` = 4 or 2 bits a cycle.
    pub fn new(cfg: FpuConfig) -> MulIter {
        let k = cfg.mul_bits;
        assert!(matches!(k, 2 | 4), "the iterative multiplier retires 2 or 4 bits a cycle, not {k}");
        let last = cfg.mul_cycles() as u64 - 1;
        assert!(last < 16, "cnt is 4 bits wide");
        MulIter {
            clk: Default::default(),
            rst: Default::default(),
            start_i: Default::default(),
            a_sign_i: Default::default(),
            a_exp_i: Default::default(),
            a_sig_i: Default::default(),
            b_sign_i: Default::default(),
            b_exp_i: Default::default(),
            b_sig_i: Default::default(),
            done_o: Default::default(),
            sign_o: Default::default(),
            exp_o: Default::default(),
            sig_o: Default::default(),
            busy: Default::default(),
            cnt: Default::default(),
            acc: Default::default(),
            sticky: Default::default(),
            last: Constant::new(last.into()),
            cnt_in: Default::default(),
            acc_in: Default::default(),
            sticky_in: Default::default(),
            a_ext: Default::default(),
            pp0: Default::default(),
            pp1: Default::default(),
            digit: Opt::when(k == 4),
            pp2: Opt::when(k == 4),
            pp3: Opt::when(k == 4),
            sum: Opt::when(k == 4),
            digit2: Opt::when(k == 2),
            sum2: Opt::when(k == 2),
            low: Opt::when(k == 2),
            low_in: Opt::when(k == 2),
            _bits: k,
        }
    }


    /// The pieces of the logic in order (see `parts.rs`).
    fn pieces(&self) -> Vec<usize> {
        vec![CONTROL, if self._bits == 4 { DIGIT4 } else { DIGIT2 }]
    }
}

// The registers, listed once (`parts::registers!`).
parts::registers!(MulIter {
    |_: &MulIter| true => [busy, cnt, acc, sticky],
    |m: &MulIter| m._bits == 2 => [low],
});

/// The pieces (`parts.rs`): the operands and the control, then the sum of
/// a 4-bit or of a 2-bit digit.
const CONTROL: usize = 0;
const DIGIT2: usize = 2;
const DIGIT4: usize = 4;

parts::pieces_logic!(MulIter, [CONTROL, DIGIT2, DIGIT4], registers);

// Sign and exponent, what came before this cycle's digit, the control.
impl parts::Part<CONTROL> for MulIter {
    #[hdl_gen]
    fn update(&mut self) {
        self.sign_o.next = self.a_sign_i.val() ^ self.b_sign_i.val();
        self.exp_o.next = self.a_exp_i.val() + self.b_exp_i.val() - 127;
        self.cnt_in.next = self.cnt.q.val();
        self.acc_in.next = self.acc.q.val();
        self.sticky_in.next = self.sticky.q.val();
        if self.start_i.val() {
            self.cnt_in.next = 0.into();
            self.acc_in.next = 0.into();
            self.sticky_in.next = false;
        }
        self.a_ext.next = bit_cast::<28, 24>(self.a_sig_i.val());

        self.done_o.next = self.busy.q.val() & (self.cnt.q.val() == self.last.val()) & !self.start_i.val();
        if self.start_i.val() {
            self.busy.d.next = true;
            self.cnt.d.next = 1.into();
        } else if self.busy.q.val() {
            self.cnt.d.next = self.cnt.q.val() + 1;
            if self.cnt.q.val() == self.last.val() {
                self.busy.d.next = false;
            }
        }
        if self.rst.val() {
            self.busy.d.next = false;
            self.cnt.d.next = 0.into();
        }
    }
}

// 4 bits a cycle, sum = acc + a·digit from four shifted copies of a.
impl parts::Part<DIGIT4> for MulIter {
    #[hdl_gen]
    fn update(&mut self) {
        self.digit.next = self.b_sig_i.val().get_bits::<4>(20);
        if self.cnt_in.val() == 0 {
            self.digit.next = self.b_sig_i.val().get_bits::<4>(0);
        }
        if self.cnt_in.val() == 1 {
            self.digit.next = self.b_sig_i.val().get_bits::<4>(4);
        }
        if self.cnt_in.val() == 2 {
            self.digit.next = self.b_sig_i.val().get_bits::<4>(8);
        }
        if self.cnt_in.val() == 3 {
            self.digit.next = self.b_sig_i.val().get_bits::<4>(12);
        }
        if self.cnt_in.val() == 4 {
            self.digit.next = self.b_sig_i.val().get_bits::<4>(16);
        }
        self.pp0.next = 0.into();
        self.pp1.next = 0.into();
        self.pp2.next = 0.into();
        self.pp3.next = 0.into();
        if self.digit.val().get_bit(0) {
            self.pp0.next = self.a_ext.val();
        }
        if self.digit.val().get_bit(1) {
            self.pp1.next = self.a_ext.val() << 1;
        }
        if self.digit.val().get_bit(2) {
            self.pp2.next = self.a_ext.val() << 2;
        }
        if self.digit.val().get_bit(3) {
            self.pp3.next = self.a_ext.val() << 3;
        }
        self.sum.next = bit_cast::<28, 24>(self.acc_in.val()) + self.pp0.val() + self.pp1.val() + self.pp2.val()
            + self.pp3.val();
        self.acc.d.next = self.sum.val().get_bits::<24>(4);
        self.sticky.d.next = self.sticky_in.val() | self.sum.val().get_bits::<4>(0).any();
        self.sig_o.next = self.sum.val();
        if self.sticky_in.val() {
            self.sig_o.next = self.sum.val() | 1;
        }
    }
}

// 2 bits a cycle, sum2 = acc + a·digit2; the two bits below the
// last sum wait in `low` (see the module comment).
impl parts::Part<DIGIT2> for MulIter {
    #[hdl_gen]
    fn update(&mut self) {
        self.digit2.next = self.b_sig_i.val().get_bits::<2>(22);
        if self.cnt_in.val() == 0 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(0);
        }
        if self.cnt_in.val() == 1 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(2);
        }
        if self.cnt_in.val() == 2 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(4);
        }
        if self.cnt_in.val() == 3 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(6);
        }
        if self.cnt_in.val() == 4 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(8);
        }
        if self.cnt_in.val() == 5 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(10);
        }
        if self.cnt_in.val() == 6 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(12);
        }
        if self.cnt_in.val() == 7 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(14);
        }
        if self.cnt_in.val() == 8 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(16);
        }
        if self.cnt_in.val() == 9 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(18);
        }
        if self.cnt_in.val() == 10 {
            self.digit2.next = self.b_sig_i.val().get_bits::<2>(20);
        }
        self.low_in.next = self.low.q.val();
        if self.start_i.val() {
            self.low_in.next = 0.into();
        }
        self.pp0.next = 0.into();
        self.pp1.next = 0.into();
        if self.digit2.val().get_bit(0) {
            self.pp0.next = self.a_ext.val();
        }
        if self.digit2.val().get_bit(1) {
            self.pp1.next = self.a_ext.val() << 1;
        }
        self.sum2.next = bit_cast::<26, 24>(self.acc_in.val())
            + self.pp0.val().get_bits::<26>(0)
            + self.pp1.val().get_bits::<26>(0);
        self.acc.d.next = self.sum2.val().get_bits::<24>(2);
        self.low.d.next = self.sum2.val().get_bits::<2>(0);
        self.sticky.d.next = self.sticky_in.val() | self.low_in.val().any();
        self.sig_o.next = (bit_cast::<28, 26>(self.sum2.val()) << 2) | bit_cast::<28, 2>(self.low_in.val());
        if self.sticky_in.val() {
            self.sig_o.next = (bit_cast::<28, 26>(self.sum2.val()) << 2) | bit_cast::<28, 2>(self.low_in.val()) | 1;
        }
    }
}
