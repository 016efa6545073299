//! `Special` — IEEE-754 special-case results of add, sub, mul and div.
//!
//! Combinational, from the unpacked class bits. When `sp_o` is set, the
//! operation's result is `bits_o` with exception flags `flags_o`, and the
//! arithmetic path's result is discarded by the rounder. Cases, in order of
//! precedence (first match wins; `b` already carries the effective sign, i.e.
//! flipped for sub):
//!
//! | op      | case                         | result            | flags |
//! |---------|------------------------------|-------------------|-------|
//! | all     | a or b NaN                   | qNaN `0x7FC00000` | NV if a or b signaling |
//! | add/sub | ∞ + (−∞)                     | qNaN              | NV |
//! | add/sub | a = ±∞ / b = ±∞              | that ∞            | – |
//! | add/sub | a = ±0 and b = ±0            | ±0, − only if both − | – |
//! | add/sub | a = ±0 / b = ±0              | the other operand | – |
//! | mul     | ∞ × 0 or 0 × ∞               | qNaN              | NV |
//! | mul     | a or b = ±∞                  | ±∞ (sign xor)     | – |
//! | mul     | a or b = ±0                  | ±0 (sign xor)     | – |
//! | div     | ∞ / ∞ or 0 / 0               | qNaN              | NV |
//! | div     | ∞ / x                        | ±∞                | – |
//! | div     | x / ∞                        | ±0                | – |
//! | div     | x / 0 (x finite, non-zero)   | ±∞                | DZ |
//! | div     | 0 / x                        | ±0                | – |
use super::{code, flag};
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct Special {
    /// Operation (0 add, 1 sub, 2 mul, 3 div).
    pub op_i: Signal<In, Bits<3>>,
    pub a_i: Signal<In, Bits<32>>,
    /// Second operand with its effective sign (bit 31 flipped for sub).
    pub b_i: Signal<In, Bits<32>>,
    pub a_zero_i: Signal<In, Bit>,
    pub a_inf_i: Signal<In, Bit>,
    pub a_nan_i: Signal<In, Bit>,
    pub a_snan_i: Signal<In, Bit>,
    pub b_zero_i: Signal<In, Bit>,
    pub b_inf_i: Signal<In, Bit>,
    pub b_nan_i: Signal<In, Bit>,
    pub b_snan_i: Signal<In, Bit>,
    /// A special case applies.
    pub sp_o: Signal<Out, Bit>,
    pub bits_o: Signal<Out, Bits<32>>,
    pub flags_o: Signal<Out, Bits<5>>,
    sa: Signal<Local, Bit>,
    sb: Signal<Local, Bit>,
    sx: Signal<Local, Bits<32>>,
    qnan: Param<{ code::QNAN }, 32>,
    pos_inf: Param<{ code::INF }, 32>,
    nv_flag: Param<{ flag::NV }, 5>,
    dz_flag: Param<{ flag::DZ }, 5>,
}

impl Logic for Special {
    #[hdl_gen]
    fn update(&mut self) {
        self.sa.next = self.a_i.val().get_bit(31);
        self.sb.next = self.b_i.val().get_bit(31);
        // Sign of a product or quotient, in place.
        self.sx.next = 0.into();
        if self.sa.val() ^ self.sb.val() {
            self.sx.next = 0x8000_0000_u64.into();
        }
        self.sp_o.next = false;
        self.bits_o.next = 0.into();
        self.flags_o.next = 0.into();
        if self.a_nan_i.val() | self.b_nan_i.val() {
            self.sp_o.next = true;
            self.bits_o.next = self.qnan.val();
            if self.a_snan_i.val() | self.b_snan_i.val() {
                self.flags_o.next = self.nv_flag.val();
            }
        } else if self.op_i.val() < 2 {
            // add / sub
            if self.a_inf_i.val() & self.b_inf_i.val() & (self.sa.val() ^ self.sb.val()) {
                self.sp_o.next = true;
                self.bits_o.next = self.qnan.val();
                self.flags_o.next = self.nv_flag.val();
            } else if self.a_inf_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.a_i.val();
            } else if self.b_inf_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.b_i.val();
            } else if self.a_zero_i.val() & self.b_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.a_i.val() & self.b_i.val();
            } else if self.a_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.b_i.val();
            } else if self.b_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.a_i.val();
            }
        } else if self.op_i.val() == 2 {
            // mul
            if (self.a_inf_i.val() & self.b_zero_i.val()) | (self.a_zero_i.val() & self.b_inf_i.val()) {
                self.sp_o.next = true;
                self.bits_o.next = self.qnan.val();
                self.flags_o.next = self.nv_flag.val();
            } else if self.a_inf_i.val() | self.b_inf_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val() | self.pos_inf.val();
            } else if self.a_zero_i.val() | self.b_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val();
            }
        } else {
            // div
            if (self.a_inf_i.val() & self.b_inf_i.val()) | (self.a_zero_i.val() & self.b_zero_i.val()) {
                self.sp_o.next = true;
                self.bits_o.next = self.qnan.val();
                self.flags_o.next = self.nv_flag.val();
            } else if self.a_inf_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val() | self.pos_inf.val();
            } else if self.b_inf_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val();
            } else if self.b_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val() | self.pos_inf.val();
                self.flags_o.next = self.dz_flag.val();
            } else if self.a_zero_i.val() {
                self.sp_o.next = true;
                self.bits_o.next = self.sx.val();
            }
        }
    }
}
