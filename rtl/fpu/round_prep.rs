//! `RoundPrep` — the exponent arithmetic of the rounder's far path, done a
//! stage early.
//!
//! Combinational (pipeline stage S1, on the exponent entering S2). The far
//! path of `Round` normalises by k = 0, 1 or 2 bits, giving the biased
//! exponent `e = exp + 1 − k`; the FPU has one `RoundPrep` per k, each given
//! its `e_i`, and registers their words, so no adder stands between the S2
//! register and the rounder's shifter. Output word:
//!
//! | bits  | field    | meaning |
//! |-------|----------|---------|
//! | 7:0   | `efield` | `e[7:0]`, the exponent field of a normal result |
//! | 8     | `le0`    | `e ≤ 0`: tiny, denormalise |
//! | 9     | `ge255`  | `e ≥ 255`: overflow |
//! | 10    | `ez`     | `e = 0` |
//! | 15:11 | `sh`     | denormalising shift `min(1 − e, 31)` when `le0`, else 0 |
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct RoundPrep {
    /// Biased exponent, 10-bit two's complement.
    pub e_i: Signal<In, Bits<10>>,
    pub w_o: Signal<Out, Bits<16>>,
    d: Signal<Local, Bits<10>>,
}

impl Logic for RoundPrep {
    #[hdl_gen]
    fn update(&mut self) {
        self.d.next = 1 - self.e_i.val();
        self.w_o.next = bit_cast::<16, 8>(self.e_i.val().get_bits::<8>(0));
        if self.e_i.val().get_bit(9) | !self.e_i.val().any() {
            self.w_o.next = self.w_o.val() | 0x0100;
            self.w_o.next = self.w_o.val() | (bit_cast::<16, 5>(self.d.val().get_bits::<5>(0)) << 11);
            if self.d.val().get_bits::<5>(5).any() {
                self.w_o.next = self.w_o.val() | 0xF800;
            }
        }
        if !self.e_i.val().get_bit(9) & (self.e_i.val() >= 255) {
            self.w_o.next = self.w_o.val() | 0x0200;
        }
        if !self.e_i.val().any() {
            self.w_o.next = self.w_o.val() | 0x0400;
        }
    }
}
