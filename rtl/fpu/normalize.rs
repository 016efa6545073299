//! `Normalize32` — leading-zero count fused with the normalising left shift.
//!
//! Combinational. `y_o = x_i << lz_o`, where `lz_o` is the number of leading
//! zeros of `x_i` (0‥31); `zero_o` is high when `x_i == 0` (then `lz_o` and
//! `y_o` are don't-care). Five stages, each testing the top 16/8/4/2/1 bits of
//! the partially shifted word, so the depth is logarithmic in the width.
//!
//! Used by the unpacker (normalising subnormal significands) and by the
//! rounder (normalising after cancellation in add/sub).
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct Normalize32 {
    /// Word to normalise.
    pub x_i: Signal<In, Bits<32>>,
    /// `x_i` shifted left until bit 31 is set.
    pub y_o: Signal<Out, Bits<32>>,
    /// Leading zeros of `x_i`.
    pub lz_o: Signal<Out, Bits<5>>,
    /// `x_i` is zero.
    pub zero_o: Signal<Out, Bit>,
    t16: Signal<Local, Bits<32>>,
    t8: Signal<Local, Bits<32>>,
    t4: Signal<Local, Bits<32>>,
    t2: Signal<Local, Bits<32>>,
    t1: Signal<Local, Bits<32>>,
    z16: Signal<Local, Bit>,
    z8: Signal<Local, Bit>,
    z4: Signal<Local, Bit>,
    z2: Signal<Local, Bit>,
    z1: Signal<Local, Bit>,
}

impl Logic for Normalize32 {
    #[hdl_gen]
    fn update(&mut self) {
        self.zero_o.next = !self.x_i.val().any();
        // Stage 16
        self.z16.next = !self.x_i.val().get_bits::<16>(16).any();
        self.t16.next = self.x_i.val();
        if self.z16.val() {
            self.t16.next = self.x_i.val() << 16;
        }
        // Stage 8
        self.z8.next = !self.t16.val().get_bits::<8>(24).any();
        self.t8.next = self.t16.val();
        if self.z8.val() {
            self.t8.next = self.t16.val() << 8;
        }
        // Stage 4
        self.z4.next = !self.t8.val().get_bits::<4>(28).any();
        self.t4.next = self.t8.val();
        if self.z4.val() {
            self.t4.next = self.t8.val() << 4;
        }
        // Stage 2
        self.z2.next = !self.t4.val().get_bits::<2>(30).any();
        self.t2.next = self.t4.val();
        if self.z2.val() {
            self.t2.next = self.t4.val() << 2;
        }
        // Stage 1
        self.z1.next = !self.t2.val().get_bit(31);
        self.t1.next = self.t2.val();
        if self.z1.val() {
            self.t1.next = self.t2.val() << 1;
        }
        self.y_o.next = self.t1.val();
        self.lz_o.next = 0.into();
        if self.z16.val() {
            self.lz_o.next = self.lz_o.val() | 16;
        }
        if self.z8.val() {
            self.lz_o.next = self.lz_o.val() | 8;
        }
        if self.z4.val() {
            self.lz_o.next = self.lz_o.val() | 4;
        }
        if self.z2.val() {
            self.lz_o.next = self.lz_o.val() | 2;
        }
        if self.z1.val() {
            self.lz_o.next = self.lz_o.val() | 1;
        }
    }
}
