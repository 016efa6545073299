//! The FPU's test sets as schedules: the grid of each op, random cases
//! packed as densely as the overlap rules allow, the start-on-ready
//! protocol with idle gaps, the directed cases with resets; the other
//! FPU configurations the presets use and the smaller sets each runs; and
//! the Icarus sample of a set.
use super::common::seed;
use raytri_golden::fpu_ref::op;
use raytri_sim::fpu_cases::{self, Case, OPS};
use raytri_sim::fpu_stream::{FpuStep, FpuStream, When};
use raytri_spec::config::FpuConfig;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Random cases per op in the default run, per simulator.
pub const RANDOM_PER_OP: usize = 20_000;
/// Random cases per op through the sequential protocol.
pub const SEQUENTIAL_PER_OP: usize = 1_000;

/// The grid of one op, streamed at its documented rate.
pub fn grid_stream(op: u8) -> FpuStream {
    FpuStream::packed(&fpu_cases::grid(op))
}

pub fn random_stream() -> FpuStream {
    random_stream_on(FpuConfig::default(), RANDOM_PER_OP)
}

/// `per_op` random cases per op, as densely as the FPU of `cfg` allows.
pub fn random_stream_on(cfg: FpuConfig, per_op: usize) -> FpuStream {
    FpuStream::packed_on(cfg, &fpu_cases::random_mix(seed(1), &OPS, per_op))
}

/// Random cases (reserved op codes too) through the start-on-ready protocol,
/// with random idle gaps after each result.
pub fn sequential_stream() -> FpuStream {
    sequential_stream_on(FpuConfig::default(), SEQUENTIAL_PER_OP)
}

pub fn sequential_stream_on(cfg: FpuConfig, per_op: usize) -> FpuStream {
    let mut rng = StdRng::seed_from_u64(seed(2) ^ 0x5EC);
    let ops = [0, 1, 2, 3, 4, 5, 6, 7];
    let cases = fpu_cases::random_mix(seed(2), &ops, per_op);
    let mut s = FpuStream::sequential(&cases).on(cfg);
    for st in s.steps.iter_mut() {
        st.when = When::AfterReady([0, 0, 0, 1, 2, 5][rng.gen_range(0..6)]);
    }
    s
}

/// Directed cases sequentially, then streamed, then reset scenarios.
pub fn directed_stream() -> FpuStream {
    directed_stream_on(FpuConfig::default())
}

pub fn directed_stream_on(cfg: FpuConfig) -> FpuStream {
    let cases: Vec<Case> = fpu_cases::directed().iter().map(|d| (d.op, d.a, d.b)).collect();
    let mut s = FpuStream::sequential(&cases).on(cfg);
    let mut streamed = FpuStream::packed_on(cfg, &cases);
    streamed.steps[0].when = When::AfterReady(0);
    s.extend(streamed);
    let op = |when, op, a, b| FpuStep { when, op, a, b };
    let rst = |after, cycles| FpuStep { when: When::Reset { after, cycles }, op: 0, a: 0, b: 0 };
    let (one, three) = (0x3F80_0000, 0x4040_0000);
    s.steps.extend([
        // A division cut short by a reset: no result, outputs cleared.
        op(When::AfterReady(0), op::DIV, one, three),
        rst(5, 1),
        // Then a normal operation, started right after the reset.
        op(When::AfterReady(0), op::MUL, three, three),
        // A full pipeline cut by a two-cycle reset: the results due in the
        // reset cycle are delivered, the later ones are not.
        op(When::AfterReady(0), op::ADD, one, one),
        op(When::After(1), op::SUB, one, three),
        op(When::After(1), op::MUL, three, three),
        rst(1, 2),
        op(When::AfterReady(3), op::CMP, one, three),
        // Reset while a compare result is being held, then a division.
        rst(4, 1),
        op(When::AfterReady(0), op::DIV, three, one),
        // Reset in the very cycle a division is due.
        op(When::AfterReady(0), op::DIV, one, three),
        rst(cfg.latency(op::DIV), 1),
        op(When::AfterReady(0), op::ADD, three, three),
    ]);
    if cfg.mul_iterative() {
        // The iterative product cut in its busy cycles, then one started
        // right after the reset, then one started as soon as rule (3) allows
        // after another.
        s.steps.extend([
            op(When::AfterReady(0), op::MUL, three, one),
            rst(3, 1),
            op(When::AfterReady(0), op::MUL, 0x3FAA_AAAB, 0x4055_5555),
            op(When::After(1 + cfg.mul_busy()), op::MUL, 0x0080_0001, 0x3F7F_FFFF),
            op(When::After(1 + cfg.mul_busy()), op::CMP, one, three),
        ]);
    }
    if cfg.div_blocking {
        // A div, then operations as soon as its busy cycles end.
        s.steps.extend([
            op(When::AfterReady(0), op::DIV, one, three),
            op(When::After(1 + cfg.busy(op::DIV)), op::ADD, one, three),
            op(When::After(1), op::DIV, 0x0080_0001, 0x3F7F_FFFF),
            op(When::After(1 + cfg.busy(op::DIV)), op::MUL, three, three),
        ]);
    }
    s
}

/// Icarus runs every `ICARUS_EVERY`-th case of each set (a documented
/// sample; the directed set, with its resets, in full): it is 10 to 100
/// times slower than the native model and Verilator, which run every set in
/// full on the same emitted `fpu.v`. 7 is prime to the grid's side, so the
/// sample takes every operand in both positions.
pub const ICARUS_EVERY: usize = 7;

/// Icarus' sample of `s`: every `ICARUS_EVERY`-th operation, re-packed as
/// densely as the overlap rules allow if `s` was packed, with its own start
/// rule otherwise; a stream with resets is kept whole.
pub fn icarus_sample(s: FpuStream) -> FpuStream {
    if s.steps.iter().any(|i| !i.is_op()) {
        return s;
    }
    let picked: Vec<FpuStep> = s.steps.iter().step_by(ICARUS_EVERY).copied().collect();
    if picked.iter().any(|i| matches!(i.when, When::After(_))) {
        FpuStream::packed_on(s.fpu, &picked.iter().map(|i| (i.op, i.a, i.b)).collect::<Vec<_>>())
    } else {
        FpuStream { steps: picked, fpu: s.fpu }
    }
}

/// The FPUs beside the default one (`spec/config.rs`): depth 3 with the
/// 1-bit divider; depth 4 with the 4-bit and the 2-bit divider; depth 5
/// with the 2-bit and the 1-bit divider, and with the input stage and the
/// 2-bit divider (`fast`); the input stage on the 3-stage FPU: every depth,
/// every divider width, and the input stage with both output stages; then
/// the 3-stage FPU with the 1-bit divider and the iterative product (4 and 2
/// bits a cycle), the rounder's exponent words in S2 with either product,
/// and the blocking divider with the 2-bit product and the words in S2
/// (`small`).
pub const OTHER_FPUS: [FpuConfig; 11] = [
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 4, div_bits: 4, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 4, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 1, input_stage: true, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 4, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: true, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: true },
];
/// Random cases per op for each other configuration (the default runs
/// [`RANDOM_PER_OP`]).
pub const CONFIG_RANDOM_PER_OP: usize = 2_000;
/// Start-on-ready cases per op code for each other configuration.
pub const CONFIG_SEQUENTIAL_PER_OP: usize = 100;
/// Every `CONFIG_GRID_EVERY`-th case of each op's grid, streamed, for each
/// other configuration (prime to the grid's side, like [`ICARUS_EVERY`]).
pub const CONFIG_GRID_EVERY: usize = 11;

/// The sets one other configuration runs: directed (with its resets),
/// random, sequential, and a sample of every op's grid.
pub fn config_sets(cfg: FpuConfig) -> Vec<(String, FpuStream)> {
    let tag = cfg.tag();
    let grid: Vec<Case> = OPS.iter().flat_map(|&op| fpu_cases::grid(op).into_iter().step_by(CONFIG_GRID_EVERY)).collect();
    vec![
        (format!("{tag} directed"), directed_stream_on(cfg)),
        (format!("{tag} random"), random_stream_on(cfg, CONFIG_RANDOM_PER_OP)),
        (format!("{tag} sequential"), sequential_stream_on(cfg, CONFIG_SEQUENTIAL_PER_OP)),
        (format!("{tag} grid-sample"), FpuStream::packed_on(cfg, &grid)),
    ]
}
