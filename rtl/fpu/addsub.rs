//! `AddCore` — significand addition/subtraction for add and sub.
//!
//! Combinational (pipeline stage S1). Inputs are two unpacked, finite,
//! non-zero operands (see `unpack.rs`); `b` carries its effective sign
//! (flipped for sub); `swap_i` says whether |a| < |b| (compared a stage
//! earlier on the raw words). The operand of larger magnitude is kept, the other is
//! aligned to it with a right shift that ORs every bit shifted out into bit 0
//! ("jamming"), and the two are added or subtracted in 32-bit words laid out
//! as the rounder expects:
//!
//! `sig_o[27]` carry, `sig_o[26]` integer bit, `sig_o[25:3]` fraction,
//! `sig_o[2:1]` guard bits, `sig_o[0]` sticky; value = `sig_o` · 2^(exp_o − 127 − 26).
//!
//! Two exact guard bits plus the sticky bit are enough for correct rounding:
//! a cancellation of more than one bit can only happen for shifts ≤ 1, where
//! nothing has been shifted out. An exact zero sum gets the sign +0 (round to
//! nearest even).
//!
//! In the FPUs of depth 4 and 5 ([`AddCore::aligner`]) the core stops after
//! the alignment: it outputs the two words to add (`greater_o`,
//! `aligned_o`) and whether to subtract (`sub_o`), which the FPU registers;
//! [`AddSum`] adds them a stage later (S1b). The default core is the
//! statements it always was (`parts.rs`).
use super::parts::{self, Opt};
use crate::prelude::*;

#[derive(LogicBlock, Default)]
pub struct AddCore {
    pub a_sign_i: Signal<In, Bit>,
    pub a_exp_i: Signal<In, Bits<10>>,
    pub a_sig_i: Signal<In, Bits<24>>,
    pub b_sign_i: Signal<In, Bit>,
    pub b_exp_i: Signal<In, Bits<10>>,
    pub b_sig_i: Signal<In, Bits<24>>,
    /// |a| < |b| (from S0: `a[30:0] < b[30:0]` of the raw operands).
    pub swap_i: Signal<In, Bit>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    /// The whole core only.
    pub sig_o: Opt<Signal<Out, Bits<28>>, true>,
    /// The aligner only: the operand of larger magnitude, the other one
    /// aligned to it (sticky in bit 0), both in `sig_o`'s layout; subtract.
    pub greater_o: Opt<Signal<Out, Bits<32>>>,
    pub aligned_o: Opt<Signal<Out, Bits<32>>>,
    pub sub_o: Opt<Signal<Out, Bit>>,
    d: Signal<Local, Bits<10>>,
    nd: Signal<Local, Bits<10>>,
    swap: Signal<Local, Bit>,
    shift: Signal<Local, Bits<10>>,
    sh: Signal<Local, Bits<5>>,
    greater: Signal<Local, Bits<32>>,
    lesser: Signal<Local, Bits<32>>,
    aligned: Signal<Local, Bits<32>>,
    mask: Signal<Local, Bits<32>>,
    sum: Opt<Signal<Local, Bits<32>>, true>,
}

impl AddCore {
    /// The core that stops after the alignment (depth 4 and 5).
    pub fn aligner() -> AddCore {
        AddCore {
            sig_o: Opt::none(),
            greater_o: Opt::when(true),
            aligned_o: Opt::when(true),
            sub_o: Opt::when(true),
            sum: Opt::none(),
            ..AddCore::default()
        }
    }

    /// The pieces of the logic in order (see `parts.rs`).
    fn pieces(&self) -> [usize; 2] {
        [ALIGN, if self.sum.is_some() { SUM } else { WORDS_TO_ADD }]
    }
}

/// The pieces (`parts.rs`): the alignment; then the sum (the whole core)
/// or the words to add (the aligner).
const ALIGN: usize = 0;
const SUM: usize = 1;
const WORDS_TO_ADD: usize = 2;

parts::pieces_logic!(AddCore, [ALIGN, SUM, WORDS_TO_ADD]);

// Swap, alignment shift with sticky bit.
impl parts::Part<ALIGN> for AddCore {
    #[hdl_gen]
    fn update(&mut self) {
        self.d.next = self.a_exp_i.val() - self.b_exp_i.val();
        self.nd.next = self.b_exp_i.val() - self.a_exp_i.val();
        // Swap when |a| < |b|: decided a stage early (swap_i), from the raw
        // operands, whose 31-bit magnitudes order like the values.
        self.swap.next = self.swap_i.val();
        self.greater.next = bit_cast::<32, 24>(self.a_sig_i.val()) << 3;
        self.lesser.next = bit_cast::<32, 24>(self.b_sig_i.val()) << 3;
        self.shift.next = self.d.val();
        self.sign_o.next = self.a_sign_i.val();
        self.exp_o.next = self.a_exp_i.val();
        if self.swap.val() {
            self.greater.next = bit_cast::<32, 24>(self.b_sig_i.val()) << 3;
            self.lesser.next = bit_cast::<32, 24>(self.a_sig_i.val()) << 3;
            self.shift.next = self.nd.val();
            self.sign_o.next = self.b_sign_i.val();
            self.exp_o.next = self.b_exp_i.val();
        }
        // Shifts of 31 or more leave only the sticky bit.
        self.sh.next = self.shift.val().get_bits::<5>(0);
        if self.shift.val().get_bits::<5>(5).any() {
            self.sh.next = 31.into();
        }
        // Bits shifted out: a thermometer mask decoded from sh (no adder).
        self.mask.next = !(bits::<32>(0xFFFF_FFFF_u64) << self.sh.val());
        self.aligned.next = self.lesser.val() >> self.sh.val();
        if (self.lesser.val() & self.mask.val()).any() {
            self.aligned.next = self.aligned.val() | 1;
        }
    }
}

// The whole core: the sum, and +0 for an exact zero.
impl parts::Part<SUM> for AddCore {
    #[hdl_gen]
    fn update(&mut self) {
        if self.a_sign_i.val() == self.b_sign_i.val() {
            self.sum.next = self.greater.val() + self.aligned.val();
        } else {
            self.sum.next = self.greater.val() - self.aligned.val();
        }
        self.sig_o.next = self.sum.val().get_bits::<28>(0);
        if !self.sum.val().any() {
            self.sign_o.next = false;
        }
    }
}

// The aligner: the words to add, and whether to subtract.
impl parts::Part<WORDS_TO_ADD> for AddCore {
    #[hdl_gen]
    fn update(&mut self) {
        self.greater_o.next = self.greater.val();
        self.aligned_o.next = self.aligned.val();
        self.sub_o.next = self.a_sign_i.val() != self.b_sign_i.val();
    }
}

/// `AddSum` — the second half of the split add core (S1b): `greater_i ±
/// aligned_i` in the rounder's layout (`sig_o` above), and the sign, +0 for
/// an exact zero sum.
#[derive(LogicBlock, Default)]
pub struct AddSum {
    pub greater_i: Signal<In, Bits<32>>,
    pub aligned_i: Signal<In, Bits<32>>,
    pub sub_i: Signal<In, Bit>,
    pub sign_i: Signal<In, Bit>,
    pub sign_o: Signal<Out, Bit>,
    pub sig_o: Signal<Out, Bits<28>>,
    total: Signal<Local, Bits<32>>,
}

impl Logic for AddSum {
    #[hdl_gen]
    fn update(&mut self) {
        self.total.next = self.greater_i.val() + self.aligned_i.val();
        if self.sub_i.val() {
            self.total.next = self.greater_i.val() - self.aligned_i.val();
        }
        self.sig_o.next = self.total.val().get_bits::<28>(0);
        self.sign_o.next = self.sign_i.val() & self.total.val().any();
    }
}
