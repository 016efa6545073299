//! The generator's configurations: what may change between two builds of the
//! accelerator, and the named presets (in the style of cvfpu's
//! `FPU_CFG`/`FPU_IMPL` pairs: one typed struct, a few named values).
//!
//! Every configuration keeps the arithmetic of SPEC §2 bit for bit and the
//! ports and protocol of SPEC §3 (the one protocol extension, the
//! overlapped load, is named, off unless a configuration asks for it, and
//! documented in the README beside the protocol); only latency, area and
//! Fmax move. The
//! scheduler, the FPU, the cycle model and the testbench take their
//! latencies and rules from a [`Config`], never from constants of their own.
use anyhow::{bail, Result};

/// Quotient bits the divider produces: 24 significand bits, guard, round,
/// and two more for the sticky bit and normalisation.
pub const QUOTIENT_BITS: u32 = 28;

/// How the microcode issues the program's FPU operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scheduling {
    /// A static list schedule: the vector units' operations overlap on the
    /// pipelined FPU, as many in flight as its rules allow.
    List,
    /// The thesis' schedule: one FPU operation in flight at a time, each
    /// vector unit's operations in program order, as the thesis' FSMs did.
    Sequential,
}

/// The shared FPU's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FpuConfig {
    /// Cycles from `start_i` to `ready_o` for add, sub and mul: 3 (S0 unpack,
    /// S1 add core / significand product, S2 round), 4 (the significand
    /// product split over two stages, S1 and S1b) or 5 (the rounding split
    /// too, S2 and S2b).
    pub depth: u32,
    /// Quotient bits the divider retires per cycle: 1, 2 or 4.
    pub div_bits: u32,
    /// An input stage: `start_i`, `op_i`, `a_i` and `b_i` are registered at
    /// the FPU's ports before S0 (unpack, special cases, compare), so no
    /// path runs from the host's operand selection into the FPU's logic.
    /// Every operation, compare included, takes one cycle more; the division
    /// interval is the same.
    pub input_stage: bool,
    /// Multiplier bits the significand product retires per cycle:
    /// [`MUL_FULL`] (24, the whole 24 × 24-bit product in one cycle, in S1
    /// or split over S1 and S1b, pipelined), 4 or 2 (an iterative radix-16
    /// or radix-4 shift-add multiplier in S1, 6 or 12 cycles a product,
    /// depth 3 only). While
    /// an iterative product runs, the FPU's S1 registers hold its operands,
    /// so no operation at all may start ([`Self::mul_busy`]).
    pub mul_bits: u32,
    /// The rounder's exponent words (`rtl/fpu/round_prep.rs`: facts about
    /// the exponents e+1, e, e−1 of the value entering the rounder) are
    /// computed in S2 from the S2 exponent register instead of in S1 and
    /// registered: 48 flip-flops fewer, a longer S2 path, the same
    /// latencies. Depth 3 only.
    pub prep_in_s2: bool,
    /// The divider reads its divisor and the division's sign, exponent and
    /// special case from the FPU's S1 registers instead of copies of its
    /// own, so no operation at all may start in the `div_cycles − 1` cycles
    /// after a div ([`Self::busy`]). Depth 3 only.
    pub div_blocking: bool,
}

/// [`FpuConfig::mul_bits`] of the one-cycle (pipelined) product.
pub const MUL_FULL: u32 = 24;

/// Significand bits of a product's operands.
pub const SIG_BITS: u32 = 24;

impl FpuConfig {
    /// Cycles the divider iterates for one quotient.
    pub const fn div_cycles(&self) -> u32 {
        QUOTIENT_BITS / self.div_bits
    }

    /// Cycles the significand product of one mul takes in S1: 1 for the
    /// one-cycle product, 24 / `mul_bits` for the iterative one.
    pub const fn mul_cycles(&self) -> u32 {
        SIG_BITS / self.mul_bits
    }

    /// The product is iterative ([`Self::mul_bits`] < [`MUL_FULL`]).
    pub const fn mul_iterative(&self) -> bool {
        self.mul_bits < MUL_FULL
    }

    /// Cycles after a mul's start in which no operation (of any kind) may
    /// start: with a mul started in cycle c, the next start comes in cycle
    /// c + 1 + `mul_busy` or later. 0 for the pipelined product; for the
    /// iterative one the cycles its operands must stay in the S1 registers
    /// after they were loaded: `mul_cycles − 1`.
    pub const fn mul_busy(&self) -> u32 {
        self.mul_cycles() - 1
    }

    /// Cycles after the start of operation `op` in which no operation (of
    /// any kind) may start: [`Self::mul_busy`] for a mul, `div_cycles − 1`
    /// for a div with [`Self::div_blocking`], 0 otherwise. With `op`
    /// started in cycle c, the next start comes in cycle c + 1 + busy or
    /// later.
    pub const fn busy(&self, op: u8) -> u32 {
        match op {
            2 => self.mul_busy(),
            3 if self.div_blocking => self.div_cycles() - 1,
            _ => 0,
        }
    }

    /// Latency in cycles of FPU operation `op` (SPEC §4 codes: 0 add, 1 sub,
    /// 2 mul, 3 div, 4 compare, 5‥7 reserved): `start_i` in cycle c,
    /// `ready_o` in cycle c + latency.
    pub const fn latency(&self, op: u8) -> u32 {
        let core = match op {
            0 | 1 => self.depth,
            // S0, the product's cycles in S1, the stages after S1, the
            // output register (the one-cycle product: `depth`).
            2 => self.mul_cycles() + self.depth - 1,
            // S0, the divider's cycles (its last stands in for S1), the
            // stages after S1, the output register.
            3 => self.div_cycles() + self.depth - 1,
            _ => 1,
        };
        core + self.input_stage as u32
    }

    /// [`Self::latency`] of every operation code 0‥7.
    pub const fn latencies(&self) -> [u32; 8] {
        let mut l = [0; 8];
        let mut op = 0;
        while op < 8 {
            l[op] = self.latency(op as u8);
            op += 1;
        }
        l
    }

    /// A short name for file and test names: `d5-b2`, `-in` appended with
    /// the input stage, `-m4` with an iterative product of 4 bits a cycle,
    /// `-p2` with the rounder's exponent words in S2, `-db` with the
    /// blocking divider.
    pub fn tag(&self) -> String {
        let mul = if self.mul_iterative() { format!("-m{}", self.mul_bits) } else { String::new() };
        let prep = if self.prep_in_s2 { "-p2" } else { "" };
        let div = if self.div_blocking { "-db" } else { "" };
        format!("d{}-b{}{}{mul}{prep}{div}", self.depth, self.div_bits, if self.input_stage { "-in" } else { "" })
    }

    /// Minimum distance between the starts of two divisions: the divider
    /// takes a new one in the cycle after its last.
    pub const fn div_interval(&self) -> u32 {
        self.div_cycles()
    }
}

/// One configuration of the generator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Config {
    /// The preset's name (`--config NAME`).
    pub name: &'static str,
    /// What it is for, in a few words.
    pub summary: &'static str,
    /// The shared FPU.
    pub fpu: FpuConfig,
    /// The `result_o` → operand bypass: an operation may take a result in
    /// the cycle it appears, instead of one cycle later from the register file.
    pub forwarding: bool,
    /// How the microcode issues the program's operations.
    pub scheduling: Scheduling,
    /// A separate comparator, so that compares take no FPU issue slot.
    pub comparator: bool,
    /// The overlapped load, a protocol extension (SPEC §3 as it is when
    /// off): the next transaction's 15 words and its start strobe may be
    /// presented while the current one computes, from the cycle after its
    /// start strobe on; they wait in a shadow buffer of the register file,
    /// and the next computation starts in the cycle after `done_o`. A
    /// back-to-back stream then takes latency + 1 cycles a transaction
    /// instead of 16 + latency. A host that keeps `data_av_i` low from the
    /// cycle after a start strobe through `done_o` sees the unit of SPEC §3.
    /// When the strobe was pending, the cycle after `done_o` counts as the
    /// start strobe: `data_av_i` there is ignored, and the following
    /// transaction's words may come from the cycle after it.
    pub overlap_load: bool,
    /// The list schedule's search (`rtl/accel/schedule.rs`) takes the
    /// schedule that needs the fewest registers, then the shortest, instead
    /// of the shortest: fewer registers in the register file, for area.
    pub fewest_registers: bool,
}

/// Today's design: a 3-stage FPU, a 2-bits-a-cycle divider, forwarding on.
pub const DEFAULT: Config = Config {
    name: "default",
    summary: "3-stage FPU, 2-bit divider, forwarding, list schedule",
    fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: true,
    scheduling: Scheduling::List,
    comparator: false,
    overlap_load: false,
    fewest_registers: false,
};

/// Least area. The 1-bit divider, blocking (it keeps no copies of its
/// divisor and fields; the FPU takes nothing else in its 28 cycles); the
/// iterative product at 2 bits a cycle (12 cycles, likewise blocking) in
/// place of the 24 × 24-bit multiplier; the rounder's exponent words
/// computed in S2; no forwarding; and the list schedule that needs the
/// fewest registers (16).
pub const SMALL: Config = Config {
    name: "small",
    summary: "least area: 1-bit blocking divider, 2-bit iterative multiplier, exponent words in S2, no forwarding, fewest registers",
    fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: true },
    forwarding: false,
    scheduling: Scheduling::List,
    comparator: false,
    overlap_load: false,
    fewest_registers: true,
};

/// Highest throughput. The 5-stage FPU (product, add and rounding split)
/// behind an input stage, with the 2-bit divider. The input stage takes the
/// path from the microcode ROM through the register file's read
/// multiplexer and the operand selection off the FPU's unpack logic (the
/// accelerator's critical path without it); the divider's sticky bit is
/// found beside its second step (`rtl/fpu/divide.rs`), so two steps a cycle
/// fit the same clock as the rest of this FPU. Every operation takes one
/// cycle more than at depth 5 alone; the clock gains more than that costs.
/// With the overlapped load, a stream of transactions takes latency + 1
/// cycles each instead of 16 + latency.
pub const FAST: Config = Config {
    name: "fast",
    summary: "highest throughput: input stage + 5-stage FPU (split product, add and rounding), 2-bit divider, forwarding, overlapped load",
    fpu: FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: true,
    scheduling: Scheduling::List,
    comparator: false,
    overlap_load: true,
    fewest_registers: false,
};

/// The thesis' sequential schedule on today's FPU: the baseline that shows
/// what the scheduler buys.
pub const THESIS: Config = Config {
    name: "thesis",
    summary: "the thesis' schedule: one FPU operation at a time, program order",
    fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false },
    forwarding: false,
    scheduling: Scheduling::Sequential,
    comparator: false,
    overlap_load: false,
    fewest_registers: false,
};

/// Every preset, `default` first.
pub const PRESETS: [Config; 4] = [DEFAULT, SMALL, FAST, THESIS];

/// The preset called `name`.
pub fn preset(name: &str) -> Result<Config> {
    match PRESETS.iter().find(|c| c.name.eq_ignore_ascii_case(name.trim())) {
        Some(c) => Ok(*c),
        None => {
            let all: Vec<&str> = PRESETS.iter().map(|c| c.name).collect();
            bail!("unknown configuration `{name}`; the presets are: {}", all.join(", "))
        }
    }
}

impl Default for FpuConfig {
    /// The default configuration's FPU.
    fn default() -> FpuConfig {
        DEFAULT.fpu
    }
}

impl Default for Config {
    fn default() -> Config {
        DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_matches_the_fpu_table() {
        // SPEC §4's table: add/sub/mul 3, div 16 with an interval of 14, compare 1.
        let f = DEFAULT.fpu;
        assert_eq!([0, 1, 2, 3, 4, 5].map(|op| f.latency(op)), [3, 3, 3, 16, 1, 1]);
        assert_eq!(f.div_interval(), 14);
    }

    #[test]
    fn latencies_follow_depth_and_divider() {
        // Depth 4 with a 4-bit divider (no preset; `fast` is depth 5 with the
        // input stage and a 2-bit divider): 7 divider cycles + 3.
        let f = FpuConfig { depth: 4, div_bits: 4, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
        assert_eq!(f.latencies(), [4, 4, 4, 10, 1, 1, 1, 1]);
        assert_eq!(f.div_interval(), 7);
        // Depth 3 with a 1-bit divider and the one-cycle product (`small`'s
        // divider width, without its iterative product, exponent words in S2
        // and blocking divider): 28 divider cycles + 2.
        let s = FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
        assert_eq!(s.latencies(), [3, 3, 3, 30, 1, 1, 1, 1]);
        assert_eq!(s.div_interval(), 28);
        assert_eq!(FpuConfig::default(), DEFAULT.fpu);
        // The input stage adds a cycle to every operation, not to the interval
        // (`fast`'s FPU: input stage, depth 5, 2-bit divider).
        let i = FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: MUL_FULL, prep_in_s2: false, div_blocking: false };
        assert_eq!(i.latencies(), [6, 6, 6, 19, 2, 2, 2, 2]);
        assert_eq!(i.div_interval(), 14);
        // The pipelined product: no busy cycles.
        assert!(PRESETS.iter().all(|c| c.fpu.mul_busy() == 0 || c.fpu.mul_iterative()));
        assert_eq!(DEFAULT.fpu.mul_busy(), 0);
        // The iterative product, 4 bits a cycle: 6 cycles in S1 + S2 + the
        // output register; nothing starts in the 5 cycles after a mul.
        let m = FpuConfig { mul_bits: 4, ..s };
        assert_eq!(m.latencies(), [3, 3, 8, 30, 1, 1, 1, 1]);
        assert_eq!((m.mul_cycles(), m.mul_busy(), m.tag().as_str()), (6, 5, "d3-b1-m4"));
        let m2 = FpuConfig { mul_bits: 2, ..s };
        assert_eq!(m2.latencies(), [3, 3, 14, 30, 1, 1, 1, 1]);
        assert_eq!((m2.mul_cycles(), m2.mul_busy(), m2.tag().as_str()), (12, 11, "d3-b1-m2"));
        // The blocking divider: nothing in the 27 cycles after a div, the
        // same latency.
        let d = FpuConfig { div_blocking: true, ..m2 };
        assert_eq!(d.latencies(), m2.latencies());
        assert_eq!([0, 1, 2, 3, 4].map(|op| d.busy(op)), [0, 0, 11, 27, 0]);
        assert_eq!([0, 1, 2, 3, 4].map(|op| m2.busy(op)), [0, 0, 11, 0, 0]);
    }

    #[test]
    fn presets_are_found_by_name_and_unknown_names_are_refused() {
        for c in PRESETS {
            assert_eq!(preset(c.name).unwrap(), c);
        }
        let err = preset("huge").unwrap_err().to_string();
        assert!(err.contains("default, small, fast, thesis"), "{err}");
    }
}
