//! `MulProducts`, `MulSum` — the 24 × 24-bit significand product of the
//! 4-stage FPU, split over two pipeline stages.
//!
//! The same arithmetic as `MulCore` (`mul.rs`), cut at its registers: with
//! `m = h·2^16 + l` (h: 8 bits, l: 16 bits) for each significand,
//!
//! ```text
//! S1   MulProducts: ll = al·bl, lh = al·bh, hl = ah·bl, hh = ah·bh   (registered)
//! S1b  MulSum:      P[47:16] = hh·2^16 + hl + lh + ll[31:16],  P[15:0] = ll[15:0]
//! ```
//!
//! so S1 holds only the multipliers and S1b only the adders. The output is in
//! the rounder's layout (`addsub.rs`): `sig_o = P[47:20]` with every lower
//! bit ORed into `sig_o[0]`; `exp_o = ea + eb − 127` (from S1).
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct MulProducts {
    pub a_sign_i: Signal<In, Bit>,
    pub a_exp_i: Signal<In, Bits<10>>,
    pub a_sig_i: Signal<In, Bits<24>>,
    pub b_sign_i: Signal<In, Bit>,
    pub b_exp_i: Signal<In, Bits<10>>,
    pub b_sig_i: Signal<In, Bits<24>>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    /// The four partial products (`lh`, `hl` < 2^24, `hh` < 2^16).
    pub ll_o: Signal<Out, Bits<32>>,
    pub lh_o: Signal<Out, Bits<32>>,
    pub hl_o: Signal<Out, Bits<32>>,
    pub hh_o: Signal<Out, Bits<32>>,
    ah: Signal<Local, Bits<16>>,
    bh: Signal<Local, Bits<16>>,
}

impl Logic for MulProducts {
    #[hdl_gen]
    fn update(&mut self) {
        self.sign_o.next = self.a_sign_i.val() ^ self.b_sign_i.val();
        self.exp_o.next = self.a_exp_i.val() + self.b_exp_i.val() - 127;
        self.ah.next = bit_cast::<16, 8>(self.a_sig_i.val().get_bits::<8>(16));
        self.bh.next = bit_cast::<16, 8>(self.b_sig_i.val().get_bits::<8>(16));
        self.ll_o.next = self.a_sig_i.val().get_bits::<16>(0) * self.b_sig_i.val().get_bits::<16>(0);
        self.lh_o.next = self.a_sig_i.val().get_bits::<16>(0) * self.bh.val();
        self.hl_o.next = self.ah.val() * self.b_sig_i.val().get_bits::<16>(0);
        self.hh_o.next = self.ah.val() * self.bh.val();
    }
}

#[derive(LogicBlock, Default)]
pub struct MulSum {
    pub ll_i: Signal<In, Bits<32>>,
    pub lh_i: Signal<In, Bits<32>>,
    pub hl_i: Signal<In, Bits<32>>,
    pub hh_i: Signal<In, Bits<32>>,
    pub sig_o: Signal<Out, Bits<28>>,
    upper: Signal<Local, Bits<32>>,
}

impl Logic for MulSum {
    #[hdl_gen]
    fn update(&mut self) {
        self.upper.next =
            (self.hh_i.val() << 16) + self.hl_i.val() + self.lh_i.val() + (self.ll_i.val() >> 16);
        self.sig_o.next = self.upper.val().get_bits::<28>(4);
        if self.upper.val().get_bits::<4>(0).any() | self.ll_i.val().get_bits::<16>(0).any() {
            self.sig_o.next = self.upper.val().get_bits::<28>(4) | 1;
        }
    }
}
