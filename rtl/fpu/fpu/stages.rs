//! The FPU's logic (`fpu.rs`), piece by piece in pipeline order (see
//! `parts.rs`): what S0 works on, S0 and the S1 registers, the operands of
//! the S1 cores and the divider, the moves S1 → S2 (or S1 → S1b → S2), the
//! rounder's exponent words and inputs, the output registers. Each piece is
//! named for what it does (its number: `piece.rs`); `Fpu::pieces` chooses
//! a configuration's pieces and their order.
use super::piece::*;
use super::Fpu;
use crate::fpu::parts;
use crate::prelude::*;

// What S0 works on (`input.rs`): the ports, through the block `s0`
// (`PORTS_INTO_S0`), registered there with the input stage
// (`INPUT_STAGE_CLOCK`: its clock and reset).
impl parts::Part<INPUT_STAGE_CLOCK> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.s0.clk.next = self.clk.val();
        self.s0.rst.next = self.rst.val();
    }
}

impl parts::Part<PORTS_INTO_S0> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.s0.start_i.next = self.start_i.val();
        self.s0.op_i.next = self.op_i.val();
        self.s0.a_i.next = self.a_i.val();
        self.s0.b_i.next = self.b_i.val();
    }
}

// S0 (unpack, special cases, compare) and the S1 registers; the add core's
// operands.
impl parts::Part<S0_TO_S1> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.div.clk.next = self.clk.val();
        self.div.rst.next = self.rst.val();

        // ---- S0: unpack, special cases, compare --------------------------
        // b with its effective sign: flipped for sub.
        self.b_eff.next = self.s0.b_o.val();
        if self.s0.op_o.val() == 1 {
            self.b_eff.next = self.s0.b_o.val() ^ 0x8000_0000_u64;
        }
        self.ua.x_i.next = self.s0.a_o.val();
        self.ub.x_i.next = self.b_eff.val();
        self.cmp.a_i.next = self.s0.a_o.val();
        self.cmp.b_i.next = self.s0.b_o.val();
        self.special.op_i.next = self.s0.op_o.val();
        self.special.a_i.next = self.s0.a_o.val();
        self.special.b_i.next = self.b_eff.val();
        self.special.a_zero_i.next = self.ua.zero_o.val();
        self.special.a_inf_i.next = self.ua.inf_o.val();
        self.special.a_nan_i.next = self.ua.nan_o.val();
        self.special.a_snan_i.next = self.ua.snan_o.val();
        self.special.b_zero_i.next = self.ub.zero_o.val();
        self.special.b_inf_i.next = self.ub.inf_o.val();
        self.special.b_nan_i.next = self.ub.nan_o.val();
        self.special.b_snan_i.next = self.ub.snan_o.val();

        self.s1_valid.d.next = self.s0.start_o.val() & (self.s0.op_o.val() < 4);
        if self.s0.start_o.val() {
            self.s1_op.d.next = self.s0.op_o.val().get_bits::<2>(0);
            self.s1_a_sign.d.next = self.ua.sign_o.val();
            self.s1_a_exp.d.next = self.ua.exp_o.val();
            self.s1_a_sig.d.next = self.ua.sig_o.val();
            self.s1_b_sign.d.next = self.ub.sign_o.val();
            self.s1_b_exp.d.next = self.ub.exp_o.val();
            self.s1_b_sig.d.next = self.ub.sig_o.val();
            self.s1_sp.d.next = self.special.sp_o.val();
            self.s1_sp_bits.d.next = self.special.bits_o.val();
            self.s1_sp_flags.d.next = self.special.flags_o.val();
            self.s1_swap.d.next = self.s0.a_o.val().get_bits::<31>(0) < self.s0.b_o.val().get_bits::<31>(0);
        }

        // ---- S1: add/sub or mul core; the divider -------------------------
        self.add.a_sign_i.next = self.s1_a_sign.q.val();
        self.add.a_exp_i.next = self.s1_a_exp.q.val();
        self.add.a_sig_i.next = self.s1_a_sig.q.val();
        self.add.b_sign_i.next = self.s1_b_sign.q.val();
        self.add.b_exp_i.next = self.s1_b_exp.q.val();
        self.add.b_sig_i.next = self.s1_b_sig.q.val();
        self.add.swap_i.next = self.s1_swap.q.val();
    }
}

/// Piece `$k`: the operands of the S1 product block `$mul` (`MulCore` at
/// depth 3, `MulProducts` at depth 4 and 5).
macro_rules! mul_operands {
    ($k:ident, $mul:ident) => {
        impl parts::Part<$k> for Fpu {
            #[hdl_gen]
            fn update(&mut self) {
                self.$mul.a_sign_i.next = self.s1_a_sign.q.val();
                self.$mul.a_exp_i.next = self.s1_a_exp.q.val();
                self.$mul.a_sig_i.next = self.s1_a_sig.q.val();
                self.$mul.b_sign_i.next = self.s1_b_sign.q.val();
                self.$mul.b_exp_i.next = self.s1_b_exp.q.val();
                self.$mul.b_sig_i.next = self.s1_b_sig.q.val();
            }
        }
    };
}
mul_operands!(MUL_OPERANDS, mul);
mul_operands!(SPLIT_MUL_OPERANDS, mulp);

// The iterative product (depth 3): its clock, reset, start and operands.
// The operands stay in the S1 registers while it runs: no operation starts
// meanwhile (`FpuConfig::mul_busy`, rule (3) of the header).
impl parts::Part<ITERATIVE_MUL> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.muli.clk.next = self.clk.val();
        self.muli.rst.next = self.rst.val();
        self.muli.start_i.next = self.s1_valid.q.val() & (self.s1_op.q.val() == 2);
        self.muli.a_sign_i.next = self.s1_a_sign.q.val();
        self.muli.a_exp_i.next = self.s1_a_exp.q.val();
        self.muli.a_sig_i.next = self.s1_a_sig.q.val();
        self.muli.b_sign_i.next = self.s1_b_sign.q.val();
        self.muli.b_exp_i.next = self.s1_b_exp.q.val();
        self.muli.b_sig_i.next = self.s1_b_sig.q.val();
    }
}

// The divider's start, its significands (depth 3; at depth 4 and 5 they
// come a cycle earlier, `S1_TO_S1B_TO_S2`) and its other fields.
impl parts::Part<DIV_START> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.div.start_i.next = self.s1_valid.q.val() & (self.s1_op.q.val() == 3);
    }
}

impl parts::Part<DIV_SIGNIFICANDS> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.div.a_sig_i.next = self.s1_a_sig.q.val();
        self.div.b_sig_i.next = self.s1_b_sig.q.val();
    }
}

impl parts::Part<DIV_FIELDS> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.div.sign_i.next = self.s1_a_sign.q.val() ^ self.s1_b_sign.q.val();
        self.div.exp_i.next = self.s1_a_exp.q.val() - self.s1_b_exp.q.val() + 126;
        self.div.sp_i.next = self.s1_sp.q.val();
        self.div.sp_bits_i.next = self.s1_sp_bits.q.val();
        self.div.sp_flags_i.next = self.s1_sp_flags.q.val();
    }
}

/// A piece `impl parts::Part<K> for Fpu` that loads the S2 registers: its
/// `#[hdl_gen] fn update` starts with S2's defaults (nothing valid, the
/// exponent kept), and its body may load them with two short forms, written
/// out here as statements: `load_s2!(special from SRC);` (`s2_valid` and the
/// special case: from the S1 registers, `s1`, or the divider, `div`) and
/// `load_s2!(value from CORE);` (sign, exponent and significand from the
/// core block `CORE`). The two S1 → S2 pieces of depth 3 load S2 from
/// different sources in if/else chains of their own; this keeps each
/// chain's shape (so the Verilog's) and writes the loads once.
///
/// A macro around the whole item, not a macro in the body: `#[hdl_gen]`
/// reads the body's tokens before any macro in it is expanded (it refuses
/// macros of ours), so this one walks the body a token at a time (a
/// tt-muncher, into every `{ … }` block) and hands `#[hdl_gen]` the
/// statements themselves. Hygiene: the attribute (`$hash $attr`), the
/// header's `self` and the body all come from the call, and the forms'
/// statements use that same `self`, so every `self` is the function's.
macro_rules! loads_s2 {
    (impl parts::Part<$k:ident> for Fpu { $hash:tt $attr:tt fn update(&mut $s:ident) { $($body:tt)* } }) => {
        loads_s2!(@walk [$k $hash $attr] $s [] [] $($body)*);
    };
    // The two forms; the special case's registers are named by its source.
    (@walk $item:tt $s:ident $acc:tt $stack:tt load_s2!(special from s1); $($rest:tt)*) => {
        loads_s2!(@walk $item $s $acc $stack @special(s1_sp.q, s1_sp_bits.q, s1_sp_flags.q); $($rest)*);
    };
    (@walk $item:tt $s:ident $acc:tt $stack:tt load_s2!(special from div); $($rest:tt)*) => {
        loads_s2!(@walk $item $s $acc $stack @special(div.sp_o, div.sp_bits_o, div.sp_flags_o); $($rest)*);
    };
    (@walk $item:tt $s:ident [$($acc:tt)*] $stack:tt
        @special($($sp:ident).+, $($bits:ident).+, $($flags:ident).+); $($rest:tt)*) => {
        loads_s2!(@walk $item $s [$($acc)*
            $s.s2_valid.d.next = true;
            $s.s2_sp.d.next = $s.$($sp).+.val();
            $s.s2_sp_bits.d.next = $s.$($bits).+.val();
            $s.s2_sp_flags.d.next = $s.$($flags).+.val();
        ] $stack $($rest)*);
    };
    (@walk $item:tt $s:ident [$($acc:tt)*] $stack:tt load_s2!(value from $core:ident); $($rest:tt)*) => {
        loads_s2!(@walk $item $s [$($acc)*
            $s.s2_sign.d.next = $s.$core.sign_o.val();
            $s.s2_exp_in.next = $s.$core.exp_o.val();
            $s.s2_sig.d.next = $s.$core.sig_o.val();
        ] $stack $($rest)*);
    };
    // Into a block: what is done so far and what follows it wait on the stack.
    (@walk $item:tt $s:ident [$($acc:tt)*] [$($stack:tt)*] { $($inner:tt)* } $($rest:tt)*) => {
        loads_s2!(@walk $item $s [] [[[$($acc)*] [$($rest)*]] $($stack)*] $($inner)*);
    };
    // Out of a block, at its end.
    (@walk $item:tt $s:ident [$($acc:tt)*] [[[$($up:tt)*] [$($rest:tt)*]] $($stack:tt)*]) => {
        loads_s2!(@walk $item $s [$($up)* { $($acc)* }] [$($stack)*] $($rest)*);
    };
    // The body's end: the item.
    (@walk [$k:ident $hash:tt $attr:tt] $s:ident [$($acc:tt)*] []) => {
        impl parts::Part<$k> for Fpu {
            $hash $attr
            fn update(&mut $s) {
                $s.s2_valid.d.next = false;
                $s.s2_exp_in.next = $s.s2_exp.q.val();
                $($acc)*
            }
        }
    };
    // Any other token, as it is.
    (@walk $item:tt $s:ident [$($acc:tt)*] $stack:tt $t:tt $($rest:tt)*) => {
        loads_s2!(@walk $item $s [$($acc)* $t] $stack $($rest)*);
    };
}

// S1 → S2 (depth 3), from the add or mul core or the divider.
loads_s2! {
    impl parts::Part<S1_TO_S2> for Fpu {
        #[hdl_gen]
        fn update(&mut self) {
            if self.s1_valid.q.val() & (self.s1_op.q.val() != 3) {
                load_s2!(special from s1);
                if self.s1_op.q.val() == 2 {
                    load_s2!(value from mul);
                } else {
                    load_s2!(value from add);
                }
            } else if self.div.done_o.val() {
                load_s2!(special from div);
                load_s2!(value from div);
            }
        }
    }
}

// S1 → S2 (depth 3, the iterative product), from the add core in
// the cycle after an add/sub started, or the product or the divider in
// their last cycle. A mul's special case is still in the S1 registers then.
loads_s2! {
    impl parts::Part<S1_TO_S2_ITERATIVE> for Fpu {
        #[hdl_gen]
        fn update(&mut self) {
            if self.s1_valid.q.val() & (self.s1_op.q.val() < 2) {
                load_s2!(special from s1);
                load_s2!(value from add);
            } else if self.muli.done_o.val() {
                load_s2!(special from s1);
                load_s2!(value from muli);
            } else if self.div.done_o.val() {
                load_s2!(special from div);
                load_s2!(value from div);
            }
        }
    }
}

// S1 → S1b → S2 (depth 4 and 5).
impl parts::Part<S1_TO_S1B_TO_S2> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        // S0: the divider's significands, a cycle ahead of its start.
        self.div.load_i.next = self.s0.start_o.val() & (self.s0.op_o.val() == 3);
        self.div.a_load_i.next = self.ua.sig_o.val();
        self.div.b_load_i.next = self.ub.sig_o.val();

        // S1 → S1b: the aligned words of an add/sub, the mul's partial
        // products, or the divider's result.
        self.s1b_valid.d.next = false;
        if self.s1_valid.q.val() & (self.s1_op.q.val() != 3) {
            self.s1b_valid.d.next = true;
            self.s1b_mul.d.next = self.s1_op.q.val() == 2;
            self.s1b_add.d.next = self.s1_op.q.val() != 2;
            self.s1b_sp.d.next = self.s1_sp.q.val();
            self.s1b_sp_bits.d.next = self.s1_sp_bits.q.val();
            self.s1b_sp_flags.d.next = self.s1_sp_flags.q.val();
            if self.s1_op.q.val() == 2 {
                self.s1b_sign.d.next = self.mulp.sign_o.val();
                self.s1b_exp.d.next = self.mulp.exp_o.val();
            } else {
                self.s1b_sign.d.next = self.add.sign_o.val();
                self.s1b_exp.d.next = self.add.exp_o.val();
            }
        } else if self.div.done_o.val() {
            self.s1b_valid.d.next = true;
            self.s1b_mul.d.next = false;
            self.s1b_add.d.next = false;
            self.s1b_sp.d.next = self.div.sp_o.val();
            self.s1b_sp_bits.d.next = self.div.sp_bits_o.val();
            self.s1b_sp_flags.d.next = self.div.sp_flags_o.val();
            self.s1b_sign.d.next = self.div.sign_o.val();
            self.s1b_exp.d.next = self.div.exp_o.val();
            self.s1b_sig.d.next = self.div.sig_o.val();
        }
        self.s1b_ll.d.next = self.mulp.ll_o.val();
        self.s1b_lh.d.next = self.mulp.lh_o.val();
        self.s1b_hl.d.next = self.mulp.hl_o.val();
        self.s1b_hh.d.next = self.mulp.hh_o.val();
        self.s1b_greater.d.next = self.add.greater_o.val();
        self.s1b_aligned.d.next = self.add.aligned_o.val();
        self.s1b_sub.d.next = self.add.sub_o.val();
        if self.rst.val() {
            self.s1b_valid.d.next = false;
        }

        // ---- S1b: the product's sum, the add's sum; S1b → S2 --------------
        self.adds.greater_i.next = self.s1b_greater.q.val();
        self.adds.aligned_i.next = self.s1b_aligned.q.val();
        self.adds.sub_i.next = self.s1b_sub.q.val();
        self.adds.sign_i.next = self.s1b_sign.q.val();
        self.muls.ll_i.next = self.s1b_ll.q.val();
        self.muls.lh_i.next = self.s1b_lh.q.val();
        self.muls.hl_i.next = self.s1b_hl.q.val();
        self.muls.hh_i.next = self.s1b_hh.q.val();
        self.s2_valid.d.next = false;
        self.s2_exp_in.next = self.s2_exp.q.val();
        if self.s1b_valid.q.val() {
            self.s2_valid.d.next = true;
            self.s2_sp.d.next = self.s1b_sp.q.val();
            self.s2_sp_bits.d.next = self.s1b_sp_bits.q.val();
            self.s2_sp_flags.d.next = self.s1b_sp_flags.q.val();
            self.s2_sign.d.next = self.s1b_sign.q.val();
            self.s2_exp_in.next = self.s1b_exp.q.val();
            self.s2_sig.d.next = self.s1b_sig.q.val();
            if self.s1b_mul.q.val() {
                self.s2_sig.d.next = self.muls.sig_o.val();
            }
            if self.s1b_add.q.val() {
                self.s2_sign.d.next = self.adds.sign_o.val();
                self.s2_sig.d.next = self.adds.sig_o.val();
            }
        }
    }
}

// The rounder's exponent words for the value entering S2 (from S1 or S1b),
// registered (`ROUND_WORDS_IN_S1`); S2: the shared rounder's inputs
// (`ROUND_INPUTS`) and its exponent words from those registers
// (`ROUND_WORDS_FROM_S2_REGS`).
impl parts::Part<ROUND_WORDS_IN_S1> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        // The rounder's exponent arithmetic for the value entering S2.
        self.s2_exp.d.next = self.s2_exp_in.val();
        self.prep0.e_i.next = self.s2_exp_in.val() + 1;
        self.prep1.e_i.next = self.s2_exp_in.val();
        self.prep2.e_i.next = self.s2_exp_in.val() - 1;
        self.s2_c0.d.next = self.prep0.w_o.val();
        self.s2_c1.d.next = self.prep1.w_o.val();
        self.s2_c2.d.next = self.prep2.w_o.val();
    }
}

impl parts::Part<ROUND_INPUTS> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        // ---- S2: the shared rounder; output registers ---------------------
        self.round.sign_i.next = self.s2_sign.q.val();
        self.round.exp_i.next = self.s2_exp.q.val();
        self.round.sig_i.next = self.s2_sig.q.val();
        self.round.sp_i.next = self.s2_sp.q.val();
        self.round.sp_bits_i.next = self.s2_sp_bits.q.val();
        self.round.sp_flags_i.next = self.s2_sp_flags.q.val();
    }
}

impl parts::Part<ROUND_WORDS_FROM_S2_REGS> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.round.c0_i.next = self.s2_c0.q.val();
        self.round.c1_i.next = self.s2_c1.q.val();
        self.round.c2_i.next = self.s2_c2.q.val();
    }
}

// With `FpuConfig::prep_in_s2` (depth 3): the rounder's exponent words
// computed in S2 from `s2_exp` (`ROUND_WORDS_IN_S2`: the words
// `ROUND_WORDS_IN_S1` would register, those of the value in `s2_exp`),
// straight into the rounder (`ROUND_WORDS_FROM_PREP`).
impl parts::Part<ROUND_WORDS_IN_S2> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.s2_exp.d.next = self.s2_exp_in.val();
        self.prep0.e_i.next = self.s2_exp.q.val() + 1;
        self.prep1.e_i.next = self.s2_exp.q.val();
        self.prep2.e_i.next = self.s2_exp.q.val() - 1;
    }
}

impl parts::Part<ROUND_WORDS_FROM_PREP> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.round.c0_i.next = self.prep0.w_o.val();
        self.round.c1_i.next = self.prep1.w_o.val();
        self.round.c2_i.next = self.prep2.w_o.val();
    }
}

/// Piece `$k`: the output registers, loaded from the rounder when `$valid`
/// (the register of the stage the rounder ends in) is high.
macro_rules! outputs {
    ($k:ident, $valid:ident) => {
        impl parts::Part<$k> for Fpu {
            #[hdl_gen]
            fn update(&mut self) {
                self.ready.d.next = false;
                if self.$valid.q.val() {
                    self.ready.d.next = true;
                    self.result.d.next = self.round.result_o.val();
                    self.flags.d.next = self.round.flags_o.val();
                } else if self.s0.start_o.val() & (self.s0.op_o.val() >= 4) {
                    self.ready.d.next = true;
                    self.result.d.next = self.qnan.val();
                    self.flags.d.next = self.nv_flag.val();
                    if self.s0.op_o.val() == 4 {
                        self.result.d.next = self.cmp.result_o.val();
                        self.flags.d.next = 0.into();
                        if self.cmp.nv_o.val() {
                            self.flags.d.next = self.nv_flag.val();
                        }
                    }
                }

                if self.rst.val() {
                    self.s1_valid.d.next = false;
                    self.s2_valid.d.next = false;
                    self.ready.d.next = false;
                    self.result.d.next = 0.into();
                    self.flags.d.next = 0.into();
                }
                self.result_o.next = self.result.q.val();
                self.flags_o.next = self.flags.q.val();
                self.ready_o.next = self.ready.q.val();
            }
        }
    };
}
outputs!(OUTPUTS_AFTER_S2, s2_valid);
outputs!(OUTPUTS_AFTER_S2B, s2b_valid);

// The rounder's second stage S2b (depth 5).
impl parts::Part<ROUND_SECOND_STAGE> for Fpu {
    #[hdl_gen]
    fn update(&mut self) {
        self.round.clk.next = self.clk.val();
        self.s2b_valid.d.next = self.s2_valid.q.val() & !self.rst.val();
    }
}
