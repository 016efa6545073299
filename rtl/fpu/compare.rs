//! `Compare` — quiet IEEE-754 comparison of two binary32 words.
//!
//! Combinational, works on the raw operand bits (no unpacking needed).
//! `result_o = {28'b0, unordered, gt, eq, lt}`: exactly one of the four bits
//! is set. Any NaN operand gives `unordered`; −0 equals +0. `nv_o` (invalid)
//! is raised only for a signaling-NaN operand (quiet predicate).
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct Compare {
    pub a_i: Signal<In, Bits<32>>,
    pub b_i: Signal<In, Bits<32>>,
    pub result_o: Signal<Out, Bits<32>>,
    pub nv_o: Signal<Out, Bit>,
    a_nan: Signal<Local, Bit>,
    b_nan: Signal<Local, Bit>,
    a_snan: Signal<Local, Bit>,
    b_snan: Signal<Local, Bit>,
    a_mag: Signal<Local, Bits<31>>,
    b_mag: Signal<Local, Bits<31>>,
    both_zero: Signal<Local, Bit>,
    mag_lt: Signal<Local, Bit>,
    mag_gt: Signal<Local, Bit>,
    lt: Signal<Local, Bit>,
    eq: Signal<Local, Bit>,
}

impl Logic for Compare {
    #[hdl_gen]
    fn update(&mut self) {
        self.a_mag.next = self.a_i.val().get_bits::<31>(0);
        self.b_mag.next = self.b_i.val().get_bits::<31>(0);
        self.a_nan.next =
            self.a_i.val().get_bits::<8>(23).all() & self.a_i.val().get_bits::<23>(0).any();
        self.b_nan.next =
            self.b_i.val().get_bits::<8>(23).all() & self.b_i.val().get_bits::<23>(0).any();
        self.a_snan.next = self.a_nan.val() & !self.a_i.val().get_bit(22);
        self.b_snan.next = self.b_nan.val() & !self.b_i.val().get_bit(22);
        self.both_zero.next = !self.a_mag.val().any() & !self.b_mag.val().any();
        self.mag_lt.next = self.a_mag.val() < self.b_mag.val();
        self.mag_gt.next = self.b_mag.val() < self.a_mag.val();
        // Ordered, non-NaN comparison on sign-magnitude values.
        self.eq.next = self.both_zero.val() | (self.a_i.val() == self.b_i.val());
        self.lt.next = false;
        if !self.both_zero.val() {
            if self.a_i.val().get_bit(31) != self.b_i.val().get_bit(31) {
                self.lt.next = self.a_i.val().get_bit(31);
            } else if self.a_i.val().get_bit(31) {
                self.lt.next = self.mag_gt.val();
            } else {
                self.lt.next = self.mag_lt.val();
            }
        }
        self.result_o.next = 0.into();
        if self.a_nan.val() | self.b_nan.val() {
            self.result_o.next = 8.into();
        } else if self.eq.val() {
            self.result_o.next = 2.into();
        } else if self.lt.val() {
            self.result_o.next = 1.into();
        } else {
            self.result_o.next = 4.into();
        }
        self.nv_o.next = self.a_snan.val() | self.b_snan.val();
    }
}
