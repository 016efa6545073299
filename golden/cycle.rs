//! The cycle model of the accelerator: how many clock cycles each exit of
//! the algorithm (SPEC §2) takes, and what one whole transaction costs.
//!
//! SPEC §3 makes the latency deterministic per exit, so a table of five
//! numbers predicts every transaction. The table is checked against the
//! native simulation (`raytri sim`) by the testbench; the renderer uses it to
//! count the accelerator's cycles on a real workload.

use super::model::Exit;

/// Latency per exit, in cycles, from the start strobe's edge to the edge at
/// which `done_o` is high (SPEC §3).
///
/// This is the documented contract of the design (its static schedule, see
/// `rtl/accel/schedule.rs`); `testbench/accel.rs` checks every simulated
/// transaction against it, and fails if a change of the schedule changes a
/// latency without this table being updated.
pub const LATENCY: LatencyTable = LatencyTable { parallel: 29, u: 47, v: 63, t: 65, hit: 65 };

/// One latency per exit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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

/// Latency of one exit: start strobe edge to `done_o` edge.
pub fn latency(exit: Exit) -> u32 {
    match exit {
        Exit::Parallel => LATENCY.parallel,
        Exit::U => LATENCY.u,
        Exit::V => LATENCY.v,
        Exit::T => LATENCY.t,
        Exit::Hit => LATENCY.hit,
    }
}

/// Cycles one back-to-back transaction occupies the unit: the load (15 words
/// and the start strobe) plus the latency. The first word of the next
/// transaction may be presented in the cycle after `done_o` (SPEC §3), so a
/// host that streams requests without gaps issues one every this many cycles.
pub fn transaction_cycles(exit: Exit) -> u32 {
    LOAD_CYCLES + latency(exit)
}

/// The exit an answer of the accelerator corresponds to: a hit, or the miss
/// whose latency the cycle model gives (the four miss exits have distinct
/// latencies). An answer that matches no exit is an error.
pub fn exit_of(collision: bool, latency_cycles: u32) -> anyhow::Result<Exit> {
    let exit = if collision {
        Some(Exit::Hit)
    } else {
        [Exit::Parallel, Exit::U, Exit::V, Exit::T].into_iter().find(|&e| latency(e) == latency_cycles)
    };
    match exit {
        Some(e) if latency(e) == latency_cycles => Ok(e),
        _ => anyhow::bail!(
            "the accelerator answered collision {} after {latency_cycles} cycles, which matches no exit of the \
             cycle model {:?}",
            collision as u8,
            LATENCY
        ),
    }
}
