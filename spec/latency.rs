//! Latencies as SPEC §3 counts them: one per exit, from the start strobe's
//! edge to the edge at which `done_o` is high, and what a transaction
//! occupies the unit for. The numbers of a configuration come from its
//! schedule (`raytri_rtl::accel::latency_table`); the cycle model of the
//! golden crate counts those of a sequential schedule on its own
//! (`raytri_golden::cycle::sequential_table`), and the tests check one
//! against the other.
use crate::config::Config;
use crate::Exit;
use serde::{Deserialize, Serialize};

/// One latency per exit, in cycles from the start strobe's edge to the
/// `done_o` edge: the one table type of the schedule, the cycle model and
/// the figures (explore's JSON writes it field by field).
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

    /// Cycles one back-to-back transaction that leaves by `exit` occupies
    /// the unit of configuration `cfg` ([`stream_cycles`]).
    pub fn transaction_cycles(&self, cfg: &Config, exit: Exit) -> u32 {
        stream_cycles(cfg, self.of(exit) as f64) as u32
    }
}

/// Cycles one back-to-back transaction of latency `latency` (a mean over a
/// mix of exits, say) occupies the unit of configuration `cfg`: the load
/// (15 words and the start strobe) plus the latency. The first word of the
/// next transaction may be presented in the cycle after `done_o` (SPEC §3),
/// so a host that streams requests without gaps issues one every this many
/// cycles. With the overlapped load (`Config::overlap_load`) the next
/// transaction's words and strobe come while this one computes, and it
/// starts in the cycle after `done_o`: the latency plus that cycle, or the
/// load itself if the latency is shorter.
pub fn stream_cycles(cfg: &Config, latency: f64) -> f64 {
    if cfg.overlap_load {
        (latency + 1.0).max(LOAD_CYCLES as f64)
    } else {
        LOAD_CYCLES as f64 + latency
    }
}
