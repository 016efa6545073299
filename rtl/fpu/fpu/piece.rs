//! The numbers of the FPU's pieces of logic (the `K` of `parts::Part<K>`):
//! `stages.rs` implements each piece, `Fpu::pieces` lists a
//! configuration's pieces in order.
pub(super) const PORTS_INTO_S0: usize = 30;
pub(super) const INPUT_STAGE_CLOCK: usize = 31;
pub(super) const S0_TO_S1: usize = 0;
pub(super) const MUL_OPERANDS: usize = 1;
pub(super) const SPLIT_MUL_OPERANDS: usize = 11;
pub(super) const ITERATIVE_MUL: usize = 6;
pub(super) const DIV_START: usize = 2;
pub(super) const DIV_SIGNIFICANDS: usize = 20;
pub(super) const DIV_FIELDS: usize = 21;
pub(super) const S1_TO_S2: usize = 3;
pub(super) const S1_TO_S2_ITERATIVE: usize = 7;
pub(super) const S1_TO_S1B_TO_S2: usize = 13;
pub(super) const ROUND_WORDS_IN_S1: usize = 4;
pub(super) const ROUND_INPUTS: usize = 9;
pub(super) const ROUND_WORDS_FROM_S2_REGS: usize = 10;
pub(super) const ROUND_WORDS_IN_S2: usize = 8;
pub(super) const ROUND_WORDS_FROM_PREP: usize = 12;
pub(super) const OUTPUTS_AFTER_S2: usize = 5;
pub(super) const OUTPUTS_AFTER_S2B: usize = 15;
pub(super) const ROUND_SECOND_STAGE: usize = 16;
