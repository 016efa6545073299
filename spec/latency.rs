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

/// The stream top's figures (SPEC §3a) for a configuration whose serial
/// core has latency table `core` (start strobe to `done_o`, SPEC §3): the
/// design of `rtl/accel/stream.rs` — each lane takes a request's beats into
/// its buffer (one beat at W = 1 and 15, the whole request at W = 3 and 5:
/// either way a beat a cycle), sends the words to its core a word a cycle
/// from the cycle after the first beat, then the start strobe, and holds
/// the result in a register until it moves out; the lanes take requests and
/// give results in turn.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StreamFigures {
    /// Per exit: edges from the one that takes a request's last beat to the
    /// first that samples its `m_axis_tvalid` high, with nothing else in
    /// flight and `m_axis_tready` high: the core's latency + 18 − 15 / W.
    /// The first beat's edge is 15 / W − 1 before the last's; from it, 15
    /// edges send the words, one the start strobe, the core's latency to
    /// `done_o`, one sets the result register, and the next edge samples it:
    /// 17 + latency. At W = 1 that is the core's latency + 3, at W = 15 + 17.
    pub latency: LatencyTable,
    /// Cycles per request of an unbroken stream of requests that all leave
    /// by the hit (the longest exit), `s_axis_tvalid` and `m_axis_tready`
    /// held high: [`StreamFigures::interval`] of the hit.
    pub ii: f64,
}

impl StreamFigures {
    /// The figures of the stream top of `cfg` on a core of latencies `core`.
    pub fn new(cfg: &Config, core: &LatencyTable) -> StreamFigures {
        let latency = LatencyTable::from_fn(|e| core.of(e) + stream_tail(cfg)); // as stream_top_cycles
        let mut f = StreamFigures { latency, ii: 0.0 };
        f.ii = f.interval(cfg, Exit::Hit);
        f
    }

    /// Cycles per request of an unbroken stream whose requests all leave by
    /// `exit`. The port: a free lane takes a beat a cycle, so a request's
    /// beats span 15 / W cycles and the next lane takes the next request's
    /// first beat in the cycle after. A lane: busy from its first beat to
    /// the edge its result moves (15 / W − 1 + latency edges), free from the
    /// cycle after, so one request per 15 / W + latency cycles per lane (the
    /// core's latency + 18, whatever W). The stream runs at the slower of
    /// the two.
    pub fn interval(&self, cfg: &Config, exit: Exit) -> f64 {
        stream_interval(cfg, self.latency.of(exit) as f64)
    }
}

/// [`stream_interval`] of requests whose serial core's latency is
/// `core_latency` (the stream latency is that + [`stream_tail`], as
/// [`StreamFigures::latency`]).
pub fn stream_top_cycles(cfg: &Config, core_latency: f64) -> f64 {
    stream_interval(cfg, core_latency + stream_tail(cfg) as f64)
}

/// The stream latency less the serial core's (SPEC §3a, from the edge that
/// takes a request's last beat to the first that samples its
/// `m_axis_tvalid`): 18 − 15 / W ([`StreamFigures::latency`]).
pub fn stream_tail(cfg: &Config) -> u32 {
    18 - cfg.stream.beats()
}

/// [`StreamFigures::interval`] of requests whose stream latency is
/// `latency` (for a mix of exits, its mean: then an estimate, the lanes
/// taking turns whatever each request's latency).
pub fn stream_interval(cfg: &Config, latency: f64) -> f64 {
    let port = cfg.stream.beats() as f64;
    let lane = (port + latency) / cfg.stream.lanes as f64;
    port.max(lane)
}
