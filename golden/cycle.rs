//! The cycle model of the accelerator, independent of the RTL: what each
//! request must answer and when, given a latency per exit
//! ([`expected_responses`]); the latencies of a sequential schedule counted
//! from SPEC §2's operations alone ([`sequential_table`]); the exit an
//! answer's latency stands for ([`exit_of`]).
//!
//! The latency per exit of a configuration is its schedule's
//! (`raytri_rtl::accel::latency_table`: the list scheduler's search is the
//! design, not something this model can redo independently). The tests
//! check it against [`sequential_table`] for every sequential
//! configuration, and check the emitted design against it in simulation and
//! in the formal exits; `rtl/generated/latencies.tsv` is the committed
//! record a test diffs, so a latency never changes unseen.

use super::model::{self, Exit};
use raytri_spec::config::Config;
use raytri_spec::latency::{LatencyTable, LOAD_CYCLES};
use raytri_spec::{Request, Response};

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

/// The exit an answer of the accelerator of configuration `cfg`, whose
/// latency per exit is `table`, to request `w` corresponds to: a hit, or the
/// miss of that latency. Two miss exits may share a latency (the V and T checks of `fast`
/// fall on one step); the golden model's exit for `w` then tells which, if
/// it is one of them (else the first). The exit is the answer's, not the
/// golden model's: an engine that answers otherwise is counted as it
/// answered. An answer whose latency matches no exit is an error.
pub fn exit_of(
    cfg: &Config,
    table: &LatencyTable,
    w: &raytri_spec::Request,
    collision: bool,
    latency_cycles: u32,
) -> anyhow::Result<Exit> {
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
    use raytri_spec::config::{Scheduling, PRESETS};

    #[test]
    fn every_sequential_preset_exits_in_order() {
        for cfg in PRESETS {
            let t = sequential_table(&Config { scheduling: Scheduling::Sequential, ..cfg.clone() });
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
