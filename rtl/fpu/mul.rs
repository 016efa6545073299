//! `MulCore` — 24 × 24-bit significand product for mul.
//!
//! Combinational (pipeline stage S1). Rust-HDL only multiplies 16 × 16 → 32
//! bits, so each significand is split as `m = h·2^16 + l` (h: 8 bits, l: 16
//! bits) and the 48-bit product is assembled from four partial products:
//!
//! ```text
//! P = hh·2^32 + (hl + lh)·2^16 + ll
//! P[47:16] = hh·2^16 + hl + lh + ll[31:16]   (exact, < 2^32)
//! P[15:0]  = ll[15:0]
//! ```
//!
//! With both significands normalised (bit 23 set), P ∈ [2^46, 2^48). The
//! output uses the rounder's layout (`addsub.rs`): `sig_o = P[47:20]` with
//! every lower bit ORed into `sig_o[0]`; `exp_o = ea + eb − 127`.
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct MulCore {
    pub a_sign_i: Signal<In, Bit>,
    pub a_exp_i: Signal<In, Bits<10>>,
    pub a_sig_i: Signal<In, Bits<24>>,
    pub b_sign_i: Signal<In, Bit>,
    pub b_exp_i: Signal<In, Bits<10>>,
    pub b_sig_i: Signal<In, Bits<24>>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    pub sig_o: Signal<Out, Bits<28>>,
    ah: Signal<Local, Bits<16>>,
    al: Signal<Local, Bits<16>>,
    bh: Signal<Local, Bits<16>>,
    bl: Signal<Local, Bits<16>>,
    ll: Signal<Local, Bits<32>>,
    lh: Signal<Local, Bits<32>>,
    hl: Signal<Local, Bits<32>>,
    hh: Signal<Local, Bits<32>>,
    upper: Signal<Local, Bits<32>>,
}

impl Logic for MulCore {
    #[hdl_gen]
    fn update(&mut self) {
        self.sign_o.next = self.a_sign_i.val() ^ self.b_sign_i.val();
        self.exp_o.next = self.a_exp_i.val() + self.b_exp_i.val() - 127;
        self.ah.next = bit_cast::<16, 8>(self.a_sig_i.val().get_bits::<8>(16));
        self.al.next = self.a_sig_i.val().get_bits::<16>(0);
        self.bh.next = bit_cast::<16, 8>(self.b_sig_i.val().get_bits::<8>(16));
        self.bl.next = self.b_sig_i.val().get_bits::<16>(0);
        self.ll.next = self.al.val() * self.bl.val();
        self.lh.next = self.al.val() * self.bh.val();
        self.hl.next = self.ah.val() * self.bl.val();
        self.hh.next = self.ah.val() * self.bh.val();
        self.upper.next = (self.hh.val() << 16) + self.hl.val() + self.lh.val()
            + (self.ll.val() >> 16);
        self.sig_o.next = self.upper.val().get_bits::<28>(4);
        if self.upper.val().get_bits::<4>(0).any() | self.ll.val().get_bits::<16>(0).any() {
            self.sig_o.next = self.upper.val().get_bits::<28>(4) | 1;
        }
    }
}
