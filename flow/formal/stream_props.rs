//! The stream top's properties and covers (SPEC §3a, harness
//! `formal_stream`), its BMC depth and the harness' widths: what the
//! catalogue (`catalogue.rs`) lists and the stream harness (`stream.rs`)
//! builds on.
use super::design::{Design, Group, Harness, Prop, StreamShape};

/// The cut stream top's file (`rtl/rts_cut.v`): the design with every
/// lane's core abstracted; its module names are the emitted ones.
pub const CUT: &str = "rts_cut";

/// The stream top's prover for property `prop`: (its name in the report,
/// the ABC script after `read_aiger`; `{T}` is `--timeout`). ABC's `dprove`
/// without interpolation (`-j`): sequential cleanup, retiming, latch
/// correspondence and k-step induction shrink the model, then BDD-based
/// reachability (BDDs of up to 2·10⁶ nodes, `-B`) decides it, or if the
/// BDDs blow up PDR (`-T`), unbounded; a counterexample is mapped back to
/// the model's inputs. `s_hold` (the 64-bit result compared with the last
/// cycle's) goes straight to PDR after the reductions (`-V 0`): its BDDs
/// take 19 s to blow up with two lanes, PDR then 0.4 s. With two lanes PDR
/// alone leaves `s_no_spurious` undecided after 120 s; this proves every
/// property in seconds (measured: `testbench/formal_stream.rs`).
pub fn prover(prop: &str) -> (&'static str, &'static str) {
    match prop {
        "s_hold" => ("dprove", "dprove -j -V 0 -T {T}"),
        _ => ("dprove", "dprove -j -B 2000000 -T {T}"),
    }
}

/// Bits of the request tag: requests in flight (one per lane, and one
/// arriving) must have distinct tags.
pub(super) fn tag_bits(sh: StreamShape) -> u32 {
    u32::BITS - (sh.lanes + 1).leading_zeros()
}

/// The bound of `s_none_lost`: the cycles a request waits for its result
/// to be offered, from the edge that takes its last beat (or moves the
/// result before it), not counting those in which a core computes: the
/// words still to go to the core (W with a one-beat buffer, 15 − 15 / W + 1
/// with the request buffer of W = 3 and 5), the strobe, the core's `done_o`
/// cycle (the lane holds the result at that edge): SPEC §3a's latency less
/// the core's, `raytri_spec::latency::stream_tail` (18 − 15 / W; W + 2 at
/// W = 1 and 15).
pub(super) fn lost_bound(sh: StreamShape) -> u32 {
    use raytri_spec::config::{Config, StreamConfig, DEFAULT};
    raytri_spec::latency::stream_tail(&Config { stream: StreamConfig { words: sh.words, lanes: sh.lanes }, ..DEFAULT })
}

/// Bits enough for `n`.
pub(super) fn bits_for(n: u32) -> u32 {
    (u32::BITS - n.leading_zeros()).max(1)
}

/// The BMC depth that reaches every cover: the forced reset and a request
/// more than there are lanes (the abstract core finishes as soon as it
/// may), with a margin; at least 60.
pub(super) fn cover_depth(sh: StreamShape) -> u32 {
    let one = 15 + sh.words + 4;
    (1 + (sh.lanes + 1) * one + 10).max(60)
}

/// The stream top's properties and covers (harness `formal_stream`).
pub(super) fn properties(_d: &Design, sh: StreamShape) -> Vec<Prop> {
    let mut v = vec![];
    let mut add = |name: &str, group, cover, statement: String| {
        v.push(Prop { name: name.into(), group, harness: Harness::Stream, cover, statement })
    };
    use Group::*;
    add("s_no_spurious", Port, false, "`m_axis_tvalid` only while a request whose last beat moved has not had its result moved: no result without a request".into());
    add(
        "s_none_lost",
        Port,
        false,
        format!(
            "none lost: the oldest request's result is offered within {} cycles in which no core computes, from the edge its last beat \
             moved or the result before it moved (SPEC §3a's latency less the core's L, 18 − 15 / W; W = {})",
            lost_bound(sh),
            sh.words
        ),
    );
    add(
        "s_none_twice",
        Port,
        false,
        format!("none twice: a result that moves carries none of the tags of the {} result(s) moved before it since the reset", sh.lanes),
    );
    add(
        "s_order",
        Port,
        false,
        "request order: the k-th result that moves since the reset carries the k-th request's tag (and its `collision_o` is that request's exit)".into(),
    );
    add("s_hold", Port, false, "`m_axis_tvalid` and `m_axis_tdata` hold while `m_axis_tready` is low (AXI4-Stream), until a cycle with `rst` (which drops the result)".into());
    add(
        "s_no_drop",
        Port,
        false,
        format!(
            "no beat without room: none moves while all {} lane(s) hold a request, and each result's core got its request's 15 words in order (none dropped or doubled)",
            sh.lanes
        ),
    );
    add(
        "s_reset",
        Port,
        false,
        "reset clears all: in a cycle with `rst` no handshake is offered (`s_axis_tready` = `m_axis_tvalid` = 0), from the edge that samples it \
         `m_axis_tvalid` = 0, and no result offered after a reset is of a request from before it"
            .into(),
    );
    add("c_stream_hit", Cover, true, "a hit's result moves".into());
    add("c_stream_stall", Cover, true, "a result moves after a cycle stalled by `m_axis_tready` low".into());
    add("c_stream_second", Cover, true, "two results move since the reset, in order".into());
    add("c_stream_full", Cover, true, format!("every lane holds a request ({})", sh.lanes));
    add("c_stream_reset_in_flight", Cover, true, "`rst` while a request is in flight".into());
    v
}
