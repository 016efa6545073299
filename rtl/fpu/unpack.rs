//! `Unpack` — binary32 word → the FPU's internal operand form.
//!
//! Combinational. The internal form shared by every operation is
//!
//! | field     | width | meaning |
//! |-----------|-------|---------|
//! | `sign_o`  | 1     | sign bit |
//! | `exp_o`   | 10    | biased exponent of the *normalised* significand, two's complement: a subnormal with `k` leading zeros in its 24-bit significand gets `1 - k` (down to −22) |
//! | `sig_o`   | 24    | significand with the hidden bit explicit, normalised so bit 23 is set for every finite non-zero value |
//! | `zero_o`  | 1     | ±0 |
//! | `inf_o`   | 1     | ±∞ |
//! | `nan_o`   | 1     | any NaN |
//! | `snan_o`  | 1     | signaling NaN (quiet bit 22 clear) |
//!
//! Precedence of the class bits: `nan_o` overrides all other fields; then
//! `inf_o`; then `zero_o`; `sign_o`/`exp_o`/`sig_o` are meaningful only when
//! none of them is set (`sign_o` is also meaningful for ±∞ and ±0).
use super::normalize::Normalize32;
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct Unpack {
    /// Operand, binary32 bits.
    pub x_i: Signal<In, Bits<32>>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    pub sig_o: Signal<Out, Bits<24>>,
    pub zero_o: Signal<Out, Bit>,
    pub inf_o: Signal<Out, Bit>,
    pub nan_o: Signal<Out, Bit>,
    pub snan_o: Signal<Out, Bit>,
    norm: Normalize32,
    efield: Signal<Local, Bits<8>>,
    frac: Signal<Local, Bits<23>>,
    raw: Signal<Local, Bits<24>>,
    e10: Signal<Local, Bits<10>>,
    emax: Signal<Local, Bit>,
}

impl Logic for Unpack {
    #[hdl_gen]
    fn update(&mut self) {
        self.efield.next = self.x_i.val().get_bits::<8>(23);
        self.frac.next = self.x_i.val().get_bits::<23>(0);
        self.sign_o.next = self.x_i.val().get_bit(31);
        self.emax.next = self.efield.val().all();
        // Significand with the hidden bit made explicit (0 for subnormals).
        self.raw.next = bit_cast::<24, 23>(self.frac.val());
        self.e10.next = 1.into();
        if self.efield.val().any() {
            self.raw.next = bit_cast::<24, 23>(self.frac.val()) | 0x80_0000;
            self.e10.next = bit_cast::<10, 8>(self.efield.val());
        }
        self.norm.x_i.next = bit_cast::<32, 24>(self.raw.val()) << 8;
        self.sig_o.next = self.norm.y_o.val().get_bits::<24>(8);
        self.exp_o.next = self.e10.val() - bit_cast::<10, 5>(self.norm.lz_o.val());
        self.zero_o.next = !self.efield.val().any() & !self.frac.val().any();
        self.inf_o.next = self.emax.val() & !self.frac.val().any();
        self.nan_o.next = self.emax.val() & self.frac.val().any();
        self.snan_o.next = self.emax.val() & self.frac.val().any() & !self.frac.val().get_bit(22);
    }
}
