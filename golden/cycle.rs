//! The cycle model of the accelerator: how many clock cycles each exit of
//! the algorithm (SPEC §2) takes, and what one whole transaction costs.
//!
//! SPEC §3 makes the latency deterministic per exit, so a table of five
//! numbers predicts every transaction. The table is checked against the
//! native simulation (`raytri sim`) by the testbench; the renderer uses it to
//! count the accelerator's cycles on a real workload.

use super::model::{self, Exit};
use raytri_spec::config::{Config, FpuConfig, Scheduling};
use raytri_spec::{Request, Response};
use serde::{Deserialize, Serialize};

/// The documented latency contracts of the list-scheduled configurations,
/// in cycles, from the start strobe's edge to the edge at which `done_o` is
/// high (SPEC §3), keyed by what the list schedule depends on: the FPU, the
/// forwarding, the overlapped load (with which the next
/// transaction may start 2 steps after an exit instead of 17, so an exit
/// waits for an operation still in flight) and whether the search prefers
/// the fewest registers (`Config::fewest_registers`).
///
/// The list scheduler's search (`rtl/accel/schedule.rs`) is the design, not
/// something this model can redo independently, so these are the contracts
/// of its result; `testbench/accel.rs` checks every simulated transaction of
/// each preset against them and fails if a change of the schedule (or of an
/// FPU latency) changes a latency without this table being updated.
/// Sequential configurations need no entry: [`sequential_table`] counts
/// their latencies.
pub const LIST_CONTRACTS: [ListContract; 9] = [
    // `default`: 3-stage FPU, 2-bit divider, forwarding.
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: true, overlap_load: false, fewest_registers: false, latency: LatencyTable { parallel: 29, u: 47, v: 63, t: 65, hit: 65 } },
    // `default` without forwarding.
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: false, overlap_load: false, fewest_registers: false, latency: LatencyTable { parallel: 30, u: 58, v: 62, t: 63, hit: 63 } },
    // 1-bit divider, no forwarding (`small` before it had the iterative
    // multiplier; an ad-hoc configuration).
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: false, overlap_load: false, fewest_registers: false, latency: LatencyTable { parallel: 30, u: 68, v: 74, t: 75, hit: 75 } },
    // `small`: 1-bit blocking divider (nothing starts in the 27 cycles after
    // a div), 2-bit iterative multiplier (nor in the 11 after a mul), the
    // rounder's exponent words in S2, no forwarding, the schedule that needs
    // the fewest registers.
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: true }, forwarding: false, overlap_load: false, fewest_registers: true, latency: LatencyTable { parallel: 171, u: 222, v: 385, t: 436, hit: 436 } },
    // The same with the divider that keeps its own copies (an ad-hoc
    // configuration).
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 2, prep_in_s2: true, div_blocking: false }, forwarding: false, overlap_load: false, fewest_registers: true, latency: LatencyTable { parallel: 171, u: 206, v: 357, t: 408, hit: 408 } },
    // The same with the 4-bit multiplier (5 busy cycles) and the exponent
    // words in S1 (an ad-hoc configuration).
    ListContract { fpu: FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 4, prep_in_s2: false, div_blocking: false }, forwarding: false, overlap_load: false, fewest_registers: true, latency: LatencyTable { parallel: 105, u: 134, v: 213, t: 246, hit: 246 } },
    // A 4-stage FPU with a 4-bit divider, forwarding (an ad-hoc configuration).
    ListContract { fpu: FpuConfig { depth: 4, div_bits: 4, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: true, overlap_load: false, fewest_registers: false, latency: LatencyTable { parallel: 30, u: 46, v: 69, t: 70, hit: 70 } },
    // A 5-stage FPU, 1-bit divider, forwarding (`fast` before it had the
    // input stage; an ad-hoc configuration).
    ListContract { fpu: FpuConfig { depth: 5, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: true, overlap_load: false, fewest_registers: false, latency: LatencyTable { parallel: 49, u: 75, v: 78, t: 79, hit: 79 } },
    // `fast`: input stage, 5-stage FPU, 2-bit divider, forwarding, the
    // overlapped load. The V and T checks fall on one step.
    ListContract { fpu: FpuConfig { depth: 5, div_bits: 2, input_stage: true, mul_bits: 24, prep_in_s2: false, div_blocking: false }, forwarding: true, overlap_load: true, fewest_registers: false, latency: LatencyTable { parallel: 57, u: 70, v: 74, t: 74, hit: 74 } },
];

/// One row of [`LIST_CONTRACTS`]: what the list schedule depends on, and
/// the latencies it gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ListContract {
    pub fpu: FpuConfig,
    pub forwarding: bool,
    pub overlap_load: bool,
    pub fewest_registers: bool,
    pub latency: LatencyTable,
}

impl ListContract {
    /// Whether this row is the contract of list-scheduled `cfg`.
    pub fn keys(&self, cfg: &Config) -> bool {
        self.fpu == cfg.fpu
            && self.forwarding == cfg.forwarding
            && self.overlap_load == cfg.overlap_load
            && self.fewest_registers == cfg.fewest_registers
    }
}

/// The latency per exit of configuration `cfg`: counted for a sequential
/// schedule ([`sequential_table`]), the contract for a list schedule
/// ([`LIST_CONTRACTS`]); an error for a list-scheduled configuration that
/// has no contract.
pub fn try_latency_table(cfg: &Config) -> anyhow::Result<LatencyTable> {
    match cfg.scheduling {
        Scheduling::Sequential => Ok(sequential_table(cfg)),
        Scheduling::List => LIST_CONTRACTS
            .iter()
            .find(|c| c.keys(cfg))
            .map(|c| c.latency)
            .ok_or_else(|| {
                anyhow::anyhow!(
                    "configuration `{}` ({cfg:?}) has no latency contract in the cycle model \
                     (golden/cycle.rs LIST_CONTRACTS)",
                    cfg.name
                )
            }),
    }
}

/// [`try_latency_table`]; panics for a configuration without a contract
/// (every preset has one).
pub fn latency_table(cfg: &Config) -> LatencyTable {
    try_latency_table(cfg).unwrap_or_else(|e| panic!("{e:#}"))
}

/// An FPU operation of the algorithm, as the cycle model counts it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    /// `+` or `-` (SPEC §4 codes 0 and 1: the same latency).
    Add,
    Mul,
    Div,
    /// One compare, which decides (with the others of its exit) exit `Exit`.
    Cmp(Exit),
}

/// SPEC §2's operations in program order, each correctly rounded operation
/// one FPU operation, each test of an exit a compare: `a > -EPSILON and
/// a < EPSILON` is one compare (`|a| < EPSILON`, the sign bit cleared on the
/// way into the FPU), `u < 0 or u > 1` two, `v < 0` and `u + v > 1` one
/// each, `t > EPSILON` one.
fn program() -> Vec<Op> {
    use Op::*;
    let sub = [Add; 3];
    let dot = [Mul, Mul, Mul, Add, Add];
    let cross = [Mul, Mul, Add, Mul, Mul, Add, Mul, Mul, Add];
    let mut p = vec![];
    p.extend(sub); // edge1 = sub(V1, V0)
    p.extend(sub); // edge2 = sub(V2, V0)
    p.extend(cross); // h = cross(D, edge2)
    p.extend(dot); // a = dot(edge1, h)
    p.push(Cmp(Exit::Parallel)); // |a| < EPSILON
    p.push(Div); // f = 1 / a
    p.extend(sub); // s = sub(O, V0)
    p.extend(dot); // dot(s, h)
    p.push(Mul); // u = f * dot(s, h)
    p.extend([Cmp(Exit::U), Cmp(Exit::U)]); // u < 0, u > 1
    p.extend(cross); // q = cross(s, edge1)
    p.extend(dot); // dot(D, q)
    p.push(Mul); // v = f * dot(D, q)
    p.push(Cmp(Exit::V)); // v < 0
    p.push(Add); // u + v
    p.push(Cmp(Exit::V)); // u + v > 1
    p.extend(dot); // dot(edge2, q)
    p.push(Mul); // t = f * dot(edge2, q)
    p.push(Cmp(Exit::T)); // t > EPSILON
    p
}

/// The latency per exit of the thesis' sequential schedule on `cfg`'s FPU:
/// one operation in flight at a time, in the program order of SPEC §2
/// (`program()` here). The first operation starts in the start strobe's cycle
/// (step 0); each next one starts when the previous result is due, or one
/// cycle later without forwarding (the result goes through the register
/// file). An exit is decided in the cycle its last compare's result is due
/// (step `d`), and `done_o` is high in the next: latency `d + 1`. The hit
/// is decided with `t > EPSILON`. An exit also waits until every operation
/// started by then is due within the 17 cycles before the next
/// transaction's start (with forwarding and a slow divider, the division
/// starts in the cycle the parallel test is decided).
///
/// The rule of the iterative product and the blocking divider (no start in
/// the `busy` cycles after a mul or div) holds by construction: the next
/// operation waits for the result, which comes after those cycles.
pub fn sequential_table(cfg: &Config) -> LatencyTable {
    assert!((0..8).all(|op| cfg.fpu.latency(op) > cfg.fpu.busy(op)), "a result comes after its busy cycles");
    let hop = if cfg.forwarding { 0 } else { 1 };
    let lat = |op: Op| match op {
        Op::Add => cfg.fpu.latency(0),
        Op::Mul => cfg.fpu.latency(2),
        Op::Div => cfg.fpu.latency(3),
        Op::Cmp(_) => cfg.fpu.latency(4),
    };
    let mut decided = [0u32; 4];
    // (start, due) of every operation.
    let mut ops = vec![];
    let mut start = 0;
    for op in program() {
        let due = start + lat(op);
        if let Op::Cmp(e) = op {
            let k = Exit::MISSES.iter().position(|&x| x == e).expect("a miss exit");
            decided[k] = decided[k].max(due);
        }
        ops.push((start, due));
        start = due + hop;
    }
    // An exit waits until every operation started by then is due within
    // `LOAD_CYCLES + 1` cycles (the done cycle, then the next request's 15
    // words: its start strobe comes no sooner), so that nothing of this
    // transaction is still in the FPU when the next one starts; with the
    // overlapped load the next one may start 2 cycles after the exit (the
    // done cycle, then its step 0).
    let next = if cfg.overlap_load { 2 } else { LOAD_CYCLES + 1 };
    let mut prev = 0;
    for d in decided.iter_mut() {
        prev = prev.max(*d);
        while let Some(need) = ops
            .iter()
            .filter(|&&(s, _)| s <= prev)
            .map(|&(_, due)| due.saturating_sub(next))
            .max()
            .filter(|&n| n > prev)
        {
            prev = need;
        }
        *d = prev;
    }
    let [parallel, u, v, t] = decided.map(|d| d + 1);
    LatencyTable { parallel, u, v, t, hit: t }
}

/// One latency per exit, in cycles from the start strobe's edge to the
/// `done_o` edge: the one table type of the cycle model, the schedule's
/// contracts and the figures (explore's JSON writes it field by field).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LatencyTable {
    /// `a` in `(-EPSILON, EPSILON)`.
    pub parallel: u32,
    /// `u < 0 or u > 1`.
    pub u: u32,
    /// `v < 0 or u + v > 1`.
    pub v: u32,
    /// `t > EPSILON` false.
    pub t: u32,
    /// The hit.
    pub hit: u32,
}

/// Cycles of the serial load that precede the computation: 15 words, one per
/// edge, then the start strobe's edge (SPEC §3). Follows from the protocol,
/// not from the design.
pub const LOAD_CYCLES: u32 = 16;

impl LatencyTable {
    /// The table of latency `f(exit)` for each exit.
    pub fn from_fn(f: impl Fn(Exit) -> u32) -> LatencyTable {
        LatencyTable { parallel: f(Exit::Parallel), u: f(Exit::U), v: f(Exit::V), t: f(Exit::T), hit: f(Exit::Hit) }
    }

    /// Latency of one exit: start strobe edge to `done_o` edge.
    pub fn of(&self, exit: Exit) -> u32 {
        match exit {
            Exit::Parallel => self.parallel,
            Exit::U => self.u,
            Exit::V => self.v,
            Exit::T => self.t,
            Exit::Hit => self.hit,
        }
    }
}

/// What the accelerator must answer to each request: the golden model's
/// result (`collision_o`, `data_o`), after the latency `table` gives its exit.
pub fn expected_responses(reqs: &[Request], table: &LatencyTable) -> Vec<Response> {
    reqs.iter()
        .map(|w| {
            let o = model::intersect_words(w);
            Response { collision: o.collision(), data: o.data_o, latency: table.of(o.exit) }
        })
        .collect()
}

/// Latency of one exit on configuration `cfg`: start strobe edge to
/// `done_o` edge ([`latency_table`]).
pub fn latency(cfg: &Config, exit: Exit) -> u32 {
    latency_table(cfg).of(exit)
}

/// Cycles one back-to-back transaction occupies the unit of configuration
/// `cfg`: the load (15 words and the start strobe) plus the latency. The
/// first word of the next transaction may be presented in the cycle after
/// `done_o` (SPEC §3), so a host that streams requests without gaps issues
/// one every this many cycles. With the overlapped load
/// (`Config::overlap_load`) the next transaction's words and strobe come
/// while this one computes, and it starts in the cycle after `done_o`: the
/// latency plus that cycle, or the load itself if the latency is shorter.
pub fn transaction_cycles(cfg: &Config, exit: Exit) -> u32 {
    stream_cycles(cfg, latency(cfg, exit) as f64) as u32
}

/// [`transaction_cycles`] for a latency of `latency` cycles (a mean over a
/// mix of exits, say).
pub fn stream_cycles(cfg: &Config, latency: f64) -> f64 {
    if cfg.overlap_load {
        (latency + 1.0).max(LOAD_CYCLES as f64)
    } else {
        LOAD_CYCLES as f64 + latency
    }
}

/// The exit an answer of the accelerator of configuration `cfg` to request
/// `w` corresponds to: a hit, or the miss whose latency the cycle model
/// gives. Two miss exits may share a latency (the V and T checks of `fast`
/// fall on one step); the golden model's exit for `w` then tells which, if
/// it is one of them (else the first). The exit is the answer's, not the
/// golden model's: an engine that answers otherwise is counted as it
/// answered. An answer whose latency matches no exit is an error.
pub fn exit_of(cfg: &Config, w: &raytri_spec::Request, collision: bool, latency_cycles: u32) -> anyhow::Result<Exit> {
    let table = try_latency_table(cfg)?;
    let exits: &[Exit] = if collision { &[Exit::Hit] } else { &Exit::MISSES };
    let fit: Vec<Exit> = exits.iter().copied().filter(|&e| table.of(e) == latency_cycles).collect();
    match fit.as_slice() {
        [] => anyhow::bail!(
            "the accelerator answered collision {} after {latency_cycles} cycles, which matches no exit of the \
             cycle model of configuration `{}` {table:?}",
            collision as u8,
            cfg.name
        ),
        [e] => Ok(*e),
        [first, ..] => {
            let g = model::intersect_words(w).exit;
            Ok(if fit.contains(&g) { g } else { *first })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytri_spec::config::PRESETS;

    #[test]
    fn every_preset_exits_in_order() {
        for cfg in PRESETS {
            let t = latency_table(&cfg);
            let miss = [t.parallel, t.u, t.v, t.t];
            assert!(miss.windows(2).all(|w| w[0] <= w[1]), "{}: {t:?}", cfg.name);
            assert_eq!(t.t, t.hit, "{}: the hit is decided with t > EPSILON", cfg.name);
        }
    }

    #[test]
    fn the_sequential_count_adds_up_the_operations() {
        // 58 operations: 24 add/sub, 27 mul, 1 div, 6 compares; each waits
        // for the previous one, plus a cycle each without forwarding.
        for cfg in PRESETS {
            for forwarding in [false, true] {
                let c = Config { forwarding, scheduling: Scheduling::Sequential, ..cfg.clone() };
                let f = c.fpu;
                let ops = 24 * f.latency(0) + 27 * f.latency(2) + f.latency(3) + 6 * f.latency(4);
                let hop = if forwarding { 0 } else { 58 - 1 };
                assert_eq!(sequential_table(&c).hit, ops + hop + 1, "{c:?}");
            }
        }
    }
}
