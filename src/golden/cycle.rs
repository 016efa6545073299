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
/// provisional: set by the accelerator design
pub const LATENCY: LatencyTable = LatencyTable { parallel: 0, u: 0, v: 0, t: 0, hit: 0 };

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
