//! `Fpu` — the shared IEEE-754 binary32 floating-point unit (Verilog module `fpu`).
//!
//! Ports (SPEC §4): `clk`, `rst` (synchronous, active high), `start_i`,
//! `op_i[2:0]`, `a_i[31:0]`, `b_i[31:0]` in; `result_o[31:0]`,
//! `flags_o[4:0]` = `{NV, DZ, OF, UF, NX}`, `ready_o` out.
//!
//! The FPU is built for one [`FpuConfig`] (`spec/config.rs`): pipeline depth
//! D = 3, 4 or 5, divider of k = 1, 2 or 4 quotient bits a cycle, so
//! 28 / k = 28, 14 or 7 divider cycles. Latencies and the division interval
//! are `FpuConfig::latency` and `FpuConfig::div_interval`, the one source the
//! scheduler, the cycle model and the testbenches read:
//!
//! | `op_i` | operation | latency L      | default (D 3, k 2) | accepts a new operation |
//! |--------|-----------|----------------|--------------------|-------------------------|
//! | 0      | a + b     | D              | 3                  | every cycle (pipelined) |
//! | 1      | a − b     | D              | 3                  | every cycle (pipelined) |
//! | 2      | a × b     | D (iterative: 24 / m + D − 1 = 8 or 14) | 3 | every cycle (pipelined); iterative (m = 4 or 2): no operation in the 24 / m − 1 cycles after it |
//! | 3      | a / b     | 28 / k + D − 1 | 16                 | iterative: the next div ≥ 28 / k cycles after this one (14 by default); other ops meanwhile |
//! | 4      | compare   | 1              | 1                  | every cycle |
//! | 5‥7    | reserved  | 1              | 1                  | result qNaN, flags NV |
//!
//! Latency L: with `start_i` high in cycle c (operands sampled at the end of
//! c), `ready_o` is high in cycle c + L, and `result_o`/`flags_o` hold that
//! result until the next result is produced. Compare returns
//! `{28'b0, unordered, gt, eq, lt}`. The emitted `fpu.v` states its own
//! configuration's table in its header (`rtl/emit.rs`).
//!
//! Handshake. The simple rule of SPEC §4 always works: start an operation in
//! the cycle `ready_o` is high or later. A host may also overlap operations,
//! provided (1) no two results fall due in the same cycle (cycle c + L of
//! each), and (2) a div starts ≥ `div_interval` cycles after the previous
//! div. Breaking (1) loses one of the results (priority: add/sub/mul, then
//! div, then compare); testbenches check both rules every cycle. With the
//! iterative product (`FpuConfig::mul_bits` m = 4 or 2, `mul_iter.rs`,
//! depth 3 only) there is a rule (3): no operation of any kind starts in the
//! `mul_busy` = 24 / m − 1 = 5 or 11 cycles after a mul started, since the
//! product reads its operands from the S1 registers for its 24 / m cycles; it
//! replaces `MulCore` in S1 and hands its result to S2 in its last cycle,
//! as the divider does (`fpu/stages.rs`, `S1_TO_S2_ITERATIVE`). The
//! blocking divider (`FpuConfig::div_blocking`) likewise reads its divisor
//! and fields from the S1 registers: no operation starts in the 28 / k − 1
//! cycles after a div (`FpuConfig::busy`).
//!
//! Pipeline (one stage a cycle), depth 3:
//!
//! ```text
//!  S0  a_i,b_i ─ Unpack×2 ─ Special ──────────────┐    Compare ── out regs (L=1)
//!  S1  s1 regs ─ AddCore / MulCore ───────────────┤
//!              └ Divider (28/k cycles, k bits/cycle)┤
//!  S2  s2 regs ─ Round (shared; exponent facts from RoundPrep in S1) ─ out regs (L=3; div 28/k+2)
//! ```
//!
//! Depth 4 cuts the 24 × 24-bit product (the critical path of depth 3) at
//! its partial products (`mul_split.rs`) and the add core after its
//! alignment (`addsub.rs`), and every add/sub/mul/div result passes the
//! extra stage S1b, so all keep one latency. Depth 5 also splits the rounder
//! (`round.rs`) over S2 and S2b:
//!
//! ```text
//!  S1  s1 regs  ─ AddCore (align) / MulProducts (4 multipliers) / Divider ─┐
//!  S1b s1b regs ─ AddSum / MulSum (the adders) / the divider's result ─────┤ RoundPrep
//!  S2  s2 regs  ─ Round ─ out regs (L=4; div 28/k+3)
//!                 Round, first half ─ r regs (S2b) ─ second half ─ out regs (depth 5: L=5; div 28/k+4)
//! ```
//!
//! The input stage (`FpuConfig::input_stage`) puts registers on `start_i`,
//! `op_i`, `a_i` and `b_i` in front of S0 (`input.rs`: S0 works on the
//! ports, or on those registers), so every latency above grows
//! by one, compare included, while the division interval stays. Inside the
//! accelerator it takes the path from the microcode ROM through the register
//! file and operand multiplexers off the unpack and special-case logic.
//!
//! The default configuration's Verilog is the 3-stage FPU's as it was
//! written as one `#[hdl_gen]` function, but for S0 reading the ports
//! through the pass-through block `s0` (`input.rs`, `PORTS_INTO_S0`), the same
//! logic (`parts.rs` explains how each configuration's fields and
//! statements are chosen).
//!
//! All control state (`s1_valid`, `s1b_valid`, `s2_valid`, `s2b_valid`, the
//! divider's `busy`, `ready`) is reset by `rst`; so are `result_o` and `flags_o` (to 0).
use super::addsub::{AddCore, AddSum};
use super::{code, flag};
use super::compare::Compare;
use super::divide::Divider;
use super::input::FpuInput;
use super::mul::MulCore;
use super::mul_iter::MulIter;
use super::mul_split::{MulProducts, MulSum};
use super::parts::{self, Opt};
use super::round::Round;
use super::round_prep::RoundPrep;
use super::special::Special;
use super::unpack::Unpack;
use raytri_spec::config::FpuConfig;
use crate::prelude::*;

/// The logic, piece by piece (a child module: it reads the private fields).
mod stages;
/// The pieces' numbers.
mod piece;
use piece::*;

/// Operation codes of `op_i` (SPEC §4; defined in `raytri_spec::fpu`).
pub use raytri_spec::fpu::op;

#[derive(LogicBlock)]
pub struct Fpu {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// Start an operation; `op_i`, `a_i`, `b_i` are sampled this cycle.
    pub start_i: Signal<In, Bit>,
    pub op_i: Signal<In, Bits<3>>,
    pub a_i: Signal<In, Bits<32>>,
    pub b_i: Signal<In, Bits<32>>,
    /// Result bits (compare: `{28'b0, unordered, gt, eq, lt}`).
    pub result_o: Signal<Out, Bits<32>>,
    /// `{NV, DZ, OF, UF, NX}`.
    pub flags_o: Signal<Out, Bits<5>>,
    /// One-cycle pulse: `result_o`/`flags_o` hold a new result.
    pub ready_o: Signal<Out, Bit>,
    ua: Unpack,
    ub: Unpack,
    cmp: Compare,
    special: Special,
    add: AddCore,
    /// The product in S1 (depth 3).
    mul: Opt<MulCore>,
    /// The iterative product in S1 (depth 3 with `mul_bits` 4 or 2, `mul_iter.rs`).
    muli: Opt<MulIter>,
    div: Divider,
    round: Round,
    prep0: RoundPrep,
    prep1: RoundPrep,
    prep2: RoundPrep,
    // S0 → S1. Invariant: s1_valid is high in the cycle after an add, sub,
    // mul or div started (never after a reset cycle); the other s1 registers
    // then hold that operation, and are don't-care while it is low.
    s1_valid: DFF<Bit>,
    /// `op_i[1:0]`: 0 add, 1 sub, 2 mul, 3 div.
    s1_op: DFF<Bits<2>>,
    /// Unpacked a and b (`unpack.rs`); b with its effective sign (flipped
    /// for sub). Meaningful only when `s1_sp` is low: both finite, non-zero.
    s1_a_sign: DFF<Bit>,
    s1_a_exp: DFF<Bits<10>>,
    /// Bit 23 set (normalised) whenever `s1_sp` is low.
    s1_a_sig: DFF<Bits<24>>,
    s1_b_sign: DFF<Bit>,
    s1_b_exp: DFF<Bits<10>>,
    s1_b_sig: DFF<Bits<24>>,
    /// A special case applies: the result is `s1_sp_bits` with `s1_sp_flags`
    /// and the arithmetic below is discarded (`special.rs`).
    s1_sp: DFF<Bit>,
    s1_sp_bits: DFF<Bits<32>>,
    s1_sp_flags: DFF<Bits<5>>,
    /// |a| < |b|, for the add core (raw magnitudes order like the values).
    s1_swap: DFF<Bit>,
    // S1 → S2. Invariant: s2_valid is high exactly in the cycle after an
    // add/sub/mul was in S1 or the divider raised `done_o` (they never
    // coincide: the overlap rule (1) of the header); then the s2 registers
    // hold one value in the rounder's layout (`addsub.rs`):
    // `s2_sig · 2^(s2_exp − 127 − 26)`, bit 0 sticky, or a special case.
    s2_valid: DFF<Bit>,
    s2_sign: DFF<Bit>,
    s2_exp: DFF<Bits<10>>,
    /// Zero only for an exact zero sum. One of bits 27‥25 is set for every
    /// mul and div and for add/sub with at most one bit of cancellation;
    /// otherwise the value is exact and fits 24 bits (`round.rs`, near path).
    s2_sig: DFF<Bits<28>>,
    s2_sp: DFF<Bit>,
    s2_sp_bits: DFF<Bits<32>>,
    s2_sp_flags: DFF<Bits<5>>,
    /// `RoundPrep` words of `s2_exp + 1`, `s2_exp`, `s2_exp − 1` (always
    /// those of the value in `s2_exp`).
    /// (Absent with `FpuConfig::prep_in_s2`: the rounder takes the words
    /// straight from `prep0`‥`prep2`, which then work on `s2_exp` in S2.)
    s2_c0: Opt<DFF<Bits<16>>>,
    s2_c1: Opt<DFF<Bits<16>>>,
    s2_c2: Opt<DFF<Bits<16>>>,
    // Output registers. Invariant: `ready` is high for one cycle per result;
    // `result`/`flags` change only together with it (or on reset, to 0).
    result: DFF<Bits<32>>,
    flags: DFF<Bits<5>>,
    ready: DFF<Bit>,
    qnan: Param<{ code::QNAN }, 32>,
    nv_flag: Param<{ flag::NV }, 5>,
    b_eff: Signal<Local, Bits<32>>,
    s2_exp_in: Signal<Local, Bits<10>>,
    // Depth 4: the product split over S1 (`mulp`) and S1b (`muls`), and the
    // S1 → S1b registers. Invariant: s1b_valid is high exactly in the cycle
    // after an add/sub/mul was in S1 or the divider raised `done_o`; then
    // s1b holds that operation: sign, exponent and, unless `s1b_mul`, the
    // significand in the rounder's layout, or a special case; for a mul
    // (`s1b_mul`) the four partial products of its significand.
    mulp: Opt<MulProducts>,
    muls: Opt<MulSum>,
    s1b_valid: Opt<DFF<Bit>>,
    s1b_mul: Opt<DFF<Bit>>,
    s1b_sign: Opt<DFF<Bit>>,
    s1b_exp: Opt<DFF<Bits<10>>>,
    s1b_sig: Opt<DFF<Bits<28>>>,
    s1b_sp: Opt<DFF<Bit>>,
    s1b_sp_bits: Opt<DFF<Bits<32>>>,
    s1b_sp_flags: Opt<DFF<Bits<5>>>,
    s1b_ll: Opt<DFF<Bits<32>>>,
    s1b_lh: Opt<DFF<Bits<32>>>,
    s1b_hl: Opt<DFF<Bits<32>>>,
    s1b_hh: Opt<DFF<Bits<32>>>,
    // Depth 5: the rounder split over S2 and S2b (`round.rs`). Invariant:
    // s2b_valid is s2_valid one cycle later, low after a reset cycle.
    s2b_valid: Opt<DFF<Bit>>,
    // Depth 4 and 5: the add core split too: `add` aligns in S1, `adds`
    // adds in S1b. For an add/sub (`s1b_add`) s1b holds the two words to add
    // and whether to subtract.
    adds: Opt<AddSum>,
    s1b_add: Opt<DFF<Bit>>,
    s1b_sub: Opt<DFF<Bit>>,
    s1b_greater: Opt<DFF<Bits<32>>>,
    s1b_aligned: Opt<DFF<Bits<32>>>,
    /// What S0 works on: the ports, or (with the input stage) the ports of
    /// the cycle before (`input.rs`).
    s0: FpuInput,
    _cfg: FpuConfig,
}

impl Fpu {
    /// The FPU of configuration `cfg` (see [`raytri_spec::config::FpuConfig`]):
    /// pipeline depth 3, 4 or 5, divider of 1, 2 or 4 bits a cycle, with or
    /// without the input stage.
    pub fn new(cfg: FpuConfig) -> Fpu {
        assert!(matches!(cfg.depth, 3..=5), "the FPU pipeline is 3, 4 or 5 stages deep, not {}", cfg.depth);
        assert!(
            matches!(cfg.mul_bits, 2 | 4 | raytri_spec::config::MUL_FULL),
            "the product retires 2, 4 or 24 multiplier bits a cycle, not {}",
            cfg.mul_bits
        );
        assert!(
            !cfg.mul_iterative() || (cfg.depth == 3 && !cfg.input_stage),
            "the iterative product is built for the 3-stage FPU without the input stage"
        );
        assert!(!cfg.prep_in_s2 || cfg.depth == 3, "the rounder's exponent words move into S2 at depth 3 only");
        assert!(!cfg.div_blocking || (cfg.depth == 3 && !cfg.input_stage), "the blocking divider is built for the 3-stage FPU");
        let deep = cfg.depth >= 4;
        let iter = cfg.mul_iterative();
        Fpu {
            clk: Default::default(),
            rst: Default::default(),
            start_i: Default::default(),
            op_i: Default::default(),
            a_i: Default::default(),
            b_i: Default::default(),
            result_o: Default::default(),
            flags_o: Default::default(),
            ready_o: Default::default(),
            ua: Default::default(),
            ub: Default::default(),
            cmp: Default::default(),
            special: Default::default(),
            add: if deep { AddCore::aligner() } else { AddCore::default() },
            mul: Opt::when(!deep && !iter),
            muli: if iter { Opt::some(MulIter::new(cfg)) } else { Opt::none() },
            div: Divider::new(cfg),
            round: Round::new(cfg.depth),
            prep0: Default::default(),
            prep1: Default::default(),
            prep2: Default::default(),
            s1_valid: Default::default(),
            s1_op: Default::default(),
            s1_a_sign: Default::default(),
            s1_a_exp: Default::default(),
            s1_a_sig: Default::default(),
            s1_b_sign: Default::default(),
            s1_b_exp: Default::default(),
            s1_b_sig: Default::default(),
            s1_sp: Default::default(),
            s1_sp_bits: Default::default(),
            s1_sp_flags: Default::default(),
            s1_swap: Default::default(),
            s2_valid: Default::default(),
            s2_sign: Default::default(),
            s2_exp: Default::default(),
            s2_sig: Default::default(),
            s2_sp: Default::default(),
            s2_sp_bits: Default::default(),
            s2_sp_flags: Default::default(),
            s2_c0: Opt::when(!cfg.prep_in_s2),
            s2_c1: Opt::when(!cfg.prep_in_s2),
            s2_c2: Opt::when(!cfg.prep_in_s2),
            result: Default::default(),
            flags: Default::default(),
            ready: Default::default(),
            qnan: Default::default(),
            nv_flag: Default::default(),
            b_eff: Default::default(),
            s2_exp_in: Default::default(),
            mulp: Opt::when(deep),
            muls: Opt::when(deep),
            s1b_valid: Opt::when(deep),
            s1b_mul: Opt::when(deep),
            s1b_sign: Opt::when(deep),
            s1b_exp: Opt::when(deep),
            s1b_sig: Opt::when(deep),
            s1b_sp: Opt::when(deep),
            s1b_sp_bits: Opt::when(deep),
            s1b_sp_flags: Opt::when(deep),
            s1b_ll: Opt::when(deep),
            s1b_lh: Opt::when(deep),
            s1b_hl: Opt::when(deep),
            s1b_hh: Opt::when(deep),
            s2b_valid: Opt::when(cfg.depth == 5),
            adds: Opt::when(deep),
            s1b_add: Opt::when(deep),
            s1b_sub: Opt::when(deep),
            s1b_greater: Opt::when(deep),
            s1b_aligned: Opt::when(deep),
            s0: FpuInput::new(cfg.input_stage),
            _cfg: cfg,
        }
    }

    /// The configuration this FPU was built for.
    pub fn cfg(&self) -> FpuConfig {
        self._cfg
    }

    /// The pieces of the logic in order (see `parts.rs`).
    fn pieces(&self) -> Vec<usize> {
        let c = self._cfg;
        let mut v = vec![];
        if c.input_stage {
            v.push(INPUT_STAGE_CLOCK);
        }
        v.extend([PORTS_INTO_S0, S0_TO_S1]);
        if c.depth == 3 {
            // The product in S1, the divider's operands, S1 → S2.
            if c.mul_iterative() {
                v.extend([ITERATIVE_MUL, DIV_START, DIV_SIGNIFICANDS, DIV_FIELDS, S1_TO_S2_ITERATIVE]);
            } else {
                v.extend([MUL_OPERANDS, DIV_START, DIV_SIGNIFICANDS, DIV_FIELDS, S1_TO_S2]);
            }
            // The rounder's exponent words, registered or computed in S2.
            if c.prep_in_s2 {
                v.extend([ROUND_WORDS_IN_S2, ROUND_INPUTS, ROUND_WORDS_FROM_PREP]);
            } else {
                v.extend([ROUND_WORDS_IN_S1, ROUND_INPUTS, ROUND_WORDS_FROM_S2_REGS]);
            }
            v.push(OUTPUTS_AFTER_S2);
        } else {
            v.extend([SPLIT_MUL_OPERANDS, DIV_START, DIV_FIELDS, S1_TO_S1B_TO_S2]);
            v.extend([ROUND_WORDS_IN_S1, ROUND_INPUTS, ROUND_WORDS_FROM_S2_REGS]);
            if c.depth == 5 {
                v.extend([ROUND_SECOND_STAGE, OUTPUTS_AFTER_S2B]);
            } else {
                v.push(OUTPUTS_AFTER_S2);
            }
        }
        v
    }
}

// The FPU's registers, listed once (`parts::registers!`), in the order the
// 3-stage FPU always set them up.
parts::registers!(Fpu {
    |_: &Fpu| true => [
        s1_valid, s1_op, s1_a_sign, s1_a_exp, s1_a_sig, s1_b_sign, s1_b_exp, s1_b_sig, s1_sp, s1_sp_bits,
        s1_sp_flags, s1_swap,
    ],
    |f: &Fpu| f._cfg.depth >= 4 => [
        s1b_valid, s1b_mul, s1b_sign, s1b_exp, s1b_sig, s1b_sp, s1b_sp_bits, s1b_sp_flags, s1b_ll, s1b_lh,
        s1b_hl, s1b_hh, s1b_add, s1b_sub, s1b_greater, s1b_aligned,
    ],
    |_: &Fpu| true => [s2_valid, s2_sign, s2_exp, s2_sig, s2_sp, s2_sp_bits, s2_sp_flags],
    |f: &Fpu| !f._cfg.prep_in_s2 => [s2_c0, s2_c1, s2_c2],
    |_: &Fpu| true => [result, flags, ready],
    |f: &Fpu| f._cfg.depth == 5 => [s2b_valid],
});

impl Default for Fpu {
    /// Today's FPU, of the default configuration.
    fn default() -> Fpu {
        Fpu::new(raytri_spec::config::DEFAULT.fpu)
    }
}

parts::pieces_logic!(
    Fpu,
    [
        INPUT_STAGE_CLOCK, PORTS_INTO_S0, S0_TO_S1, MUL_OPERANDS, SPLIT_MUL_OPERANDS, ITERATIVE_MUL, DIV_START,
        DIV_SIGNIFICANDS, DIV_FIELDS, S1_TO_S2, S1_TO_S2_ITERATIVE, S1_TO_S1B_TO_S2, ROUND_WORDS_IN_S1,
        ROUND_WORDS_IN_S2, ROUND_INPUTS, ROUND_WORDS_FROM_S2_REGS, ROUND_WORDS_FROM_PREP, ROUND_SECOND_STAGE,
        OUTPUTS_AFTER_S2, OUTPUTS_AFTER_S2B
    ],
    registers
);
