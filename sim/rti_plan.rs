//! Stimulus planning and scoreboard for the accelerator.
//!
//! [`plan`] turns a list of transactions (15 input words each) into a cycle
//! [`Trace`] exercising the protocol of SPEC §3 — random gaps between words,
//! random `data_av_i`/`data_i` noise while the unit computes, back-to-back
//! transactions (first word in the cycle after `done_o`), `rst` mid-load and
//! mid-computation followed by clean transactions — or, for a unit with the
//! overlapped load, that extension's protocol ([`plan_overlap`]) — together with what the
//! unit must do: for each transaction, the cycle `done_o` must be high and
//! the outputs then, from a reference model (the golden model and its cycle
//! model; passed in, so this harness does not depend on it).
//!
//! [`score`] checks a [`Log`] of any simulator against the plan, cycle by
//! cycle: `done_o` is high exactly in the expected cycles, the outputs then
//! match bit for bit, `collision_o`/`data_o` hold between results, and are 0
//! from the cycle after a `rst` until the next result.
use super::rti_driver::{CycleIn, Log, Outputs, Trace};
use raytri_spec::Request;
use rand::Rng;

/// What the reference model says of one transaction.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Expected {
    pub collision: bool,
    pub data: u32,
    /// Cycles from the start strobe to `done_o`.
    pub latency: u32,
    /// Name of the algorithm's exit (for reports).
    pub exit: &'static str,
}

impl Expected {
    /// What the golden model answers to `w`, with the latency of its exit
    /// in configuration `cfg`'s cycle model.
    pub fn golden(cfg: &raytri_spec::config::Config, w: &Request) -> Expected {
        let o = raytri_golden::model::intersect_words(w);
        Expected {
            collision: o.collision(),
            data: o.data_o,
            latency: raytri_rtl::accel::latency(cfg, o.exit),
            exit: o.exit.name(),
        }
    }
}

/// How a transaction went in the plan.
#[derive(Clone, Debug)]
pub struct Planned {
    pub words: Request,
    /// Start-strobe cycle (with the overlapped load, the cycle its
    /// computation starts: the strobe's, or the one after the previous
    /// `done_o` if the strobe was pending); `None` if `rst` interrupted the
    /// transaction.
    pub start: Option<u64>,
    /// Cycle `done_o` must be high; `None` if `rst` cancelled the result.
    pub done: Option<u64>,
    pub expected: Expected,
    /// The `rst` that interrupted the transaction, if any: its cycle and
    /// the phase it hit.
    pub reset: Option<(u64, Phase)>,
}

/// Where in a transaction a `rst` came.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Phase {
    /// While loading words (or at the start strobe).
    Load,
    /// While computing: the result is cancelled.
    Run,
    /// In the cycle `done_o` is high: the result stands, then is cleared.
    Done,
}

/// Knobs of the stimulus.
#[derive(Clone, Debug)]
pub struct Options {
    /// Probability of a gap before each word and before the start strobe.
    pub gap_prob: f64,
    /// Longest gap, in cycles.
    pub max_gap: u32,
    /// Random `data_av_i`/`data_i` while the unit computes and in the done
    /// cycle (with the overlapped load: only after a pending start strobe,
    /// where the unit ignores it).
    pub busy_noise: bool,
    /// Probability that the next transaction starts in the cycle after `done_o`.
    pub back_to_back_prob: f64,
    /// Probability of a `rst` during the load of a transaction.
    pub reset_load_prob: f64,
    /// Probability of a `rst` while a transaction computes.
    pub reset_run_prob: f64,
    /// The unit has the overlapped load (`Config::overlap_load`): `None` for
    /// the unit of SPEC §3; `Some(p)` sends the next transaction while the
    /// current one computes with probability `p` ([`plan_overlap`]).
    pub overlap: Option<f64>,
    /// With the overlapped load: put every overlapped start strobe exactly
    /// this many cycles after the current transaction's `done_o` (negative:
    /// before it), the words back to back in front of it (`None`: random).
    pub strobe_offset: Option<i64>,
}

impl Options {
    /// Words back to back, no noise, no reset: the plain protocol.
    pub fn plain() -> Self {
        Options {
            gap_prob: 0.0,
            max_gap: 0,
            busy_noise: false,
            back_to_back_prob: 1.0,
            reset_load_prob: 0.0,
            reset_run_prob: 0.0,
            overlap: None,
            strobe_offset: None,
        }
    }

    /// Everything the protocol allows, often.
    pub fn stress() -> Self {
        Options {
            gap_prob: 0.25,
            max_gap: 4,
            busy_noise: true,
            back_to_back_prob: 0.5,
            reset_load_prob: 0.03,
            reset_run_prob: 0.03,
            overlap: None,
            strobe_offset: None,
        }
    }

    /// These knobs for the unit of configuration `cfg`: with its overlapped
    /// load, if it has one, most transactions sent while the previous one
    /// computes (or as `self.overlap` says, if set); without, none.
    pub fn on(self, cfg: &raytri_spec::config::Config) -> Self {
        let overlap = if cfg.overlap_load { self.overlap.or(Some(0.75)) } else { None };
        Options { overlap, ..self }
    }
}

pub struct Plan {
    pub trace: Trace,
    pub txns: Vec<Planned>,
    /// Cycles in which `rst` is high.
    pub resets: Vec<u64>,
}

fn idle(rng: &mut impl Rng, noise: bool) -> CycleIn {
    if noise {
        CycleIn { rst: false, av: rng.gen(), data: rng.gen() }
    } else {
        CycleIn { rst: false, av: false, data: 0 }
    }
}

/// Maybe a gap: cycles with `data_av_i` low and `data_i` anything.
fn gap(opt: &Options, rng: &mut impl Rng, t: &mut Trace) {
    if opt.gap_prob > 0.0 && rng.gen_bool(opt.gap_prob) {
        for _ in 0..rng.gen_range(1..=opt.max_gap.max(1)) {
            t.push(CycleIn { rst: false, av: false, data: rng.gen() });
        }
    }
}

/// `rst` for 1 to 3 cycles (random `data_av_i`/`data_i` meanwhile); records
/// the cycles in `resets`.
fn reset(rng: &mut impl Rng, t: &mut Trace, resets: &mut Vec<u64>) {
    for _ in 0..rng.gen_range(1..=3) {
        resets.push(t.cycles());
        t.push(CycleIn { rst: true, av: rng.gen(), data: rng.gen() });
    }
}

/// Plans `txns` under `opt`. Every transaction interrupted by a reset is
/// followed by the next one; the plan always begins with one `rst` cycle and
/// ends with a few idle cycles. A unit with the overlapped load
/// (`opt.overlap`) is planned by [`plan_overlap`].
pub fn plan(
    txns: &[Request],
    model: &dyn Fn(&Request) -> Expected,
    opt: &Options,
    rng: &mut impl Rng,
) -> Plan {
    if let Some(p) = opt.overlap {
        return plan_overlap(txns, model, opt, p, rng);
    }
    let mut t = Trace::default();
    let mut out = vec![];
    let mut resets = vec![0];
    t.push(CycleIn { rst: true, av: false, data: 0 });
    for w in txns {
        let e = model(w);
        if !rng.gen_bool(opt.back_to_back_prob) {
            gap(opt, rng, &mut t);
        }
        let reset_word = if opt.reset_load_prob > 0.0 && rng.gen_bool(opt.reset_load_prob) {
            Some(rng.gen_range(0..=15))
        } else {
            None
        };
        let mut p = Planned { words: *w, start: None, done: None, expected: e, reset: None };
        let mut aborted = false;
        for k in 0..16 {
            if reset_word == Some(k) {
                p.reset = Some((t.cycles(), Phase::Load));
                p.start = None;
                reset(rng, &mut t, &mut resets);
                aborted = true;
                break;
            }
            gap(opt, rng, &mut t);
            if k < 15 {
                t.push(CycleIn { rst: false, av: true, data: w[k] });
            } else {
                p.start = Some(t.cycles());
                t.push(CycleIn { rst: false, av: true, data: rng.gen() });
            }
        }
        if !aborted {
            let s = p.start.unwrap();
            let lat = e.latency as u64;
            let reset_after = if opt.reset_run_prob > 0.0 && rng.gen_bool(opt.reset_run_prob) {
                // One in five in the done cycle itself, the rest before it.
                Some(if rng.gen_bool(0.2) { lat } else { rng.gen_range(1..lat) })
            } else {
                None
            };
            match reset_after {
                Some(k) => {
                    // Busy cycles s+1 … s+k−1, then rst in cycle s+k. Before
                    // the done cycle (k < lat) it cancels the result; in the
                    // done cycle itself (k = lat) done_o is already high (a
                    // registered output) and the reset clears it afterwards.
                    for _ in 1..k {
                        let c = idle(rng, opt.busy_noise);
                        t.push(c);
                    }
                    if k == lat {
                        p.done = Some(s + lat);
                        p.reset = Some((t.cycles(), Phase::Done));
                    } else {
                        p.reset = Some((t.cycles(), Phase::Run));
                    }
                    reset(rng, &mut t, &mut resets);
                }
                None => {
                    // Cycles s+1 … s+lat: busy, then the done cycle, in which
                    // data_av_i is still ignored.
                    for _ in 1..=lat {
                        let c = idle(rng, opt.busy_noise);
                        t.push(c);
                    }
                    p.done = Some(s + lat);
                }
            }
        }
        out.push(p);
    }
    t.push_n(CycleIn::default(), 4);
    Plan { trace: t, txns: out, resets }
}

/// The load of one transaction: its 15 words and the start strobe (the last
/// cycle), with `opt`'s gaps.
fn load(w: &Request, opt: &Options, rng: &mut impl Rng) -> Vec<CycleIn> {
    let mut t = Trace::default();
    for k in 0..16 {
        gap(opt, rng, &mut t);
        let data = if k < 15 { w[k] } else { rng.gen() };
        t.push(CycleIn { rst: false, av: true, data });
    }
    t.iter().collect()
}

/// Maybe (`opt.reset_load_prob`) a reset in place of one of the cycles of
/// `load` with `data_av_i` high: its index among them.
fn reset_in_load(opt: &Options, load: &[CycleIn], rng: &mut impl Rng) -> Option<usize> {
    let words = load.iter().filter(|c| c.av).count();
    (words > 0 && opt.reset_load_prob > 0.0 && rng.gen_bool(opt.reset_load_prob)).then(|| rng.gen_range(0..words))
}

/// Pushes `load` up to its `j`-th cycle with `data_av_i` high and a `rst`
/// in its place ([`reset`]); the reset's cycle and phase.
fn cut_by_reset(load: &[CycleIn], j: usize, t: &mut Trace, resets: &mut Vec<u64>, rng: &mut impl Rng) -> (u64, Phase) {
    let upto = load.iter().enumerate().filter(|(_, c)| c.av).nth(j).map_or(load.len(), |(k, _)| k);
    for &c in &load[..upto] {
        t.push(c);
    }
    let at = t.cycles();
    reset(rng, t, resets);
    (at, Phase::Load)
}

/// Plans `txns` for a unit with the overlapped load (`Config::overlap_load`,
/// whose rules this follows): while a transaction computes (the cycles after
/// its start strobe up to and including its done cycle), the next one's
/// words and strobe are sent with probability `overlap`, after a random
/// delay and with `opt`'s gaps (neither if `opt` has no gaps; or with the
/// strobe at `opt.strobe_offset` from `done_o`), so that they arrive all
/// within the computation (the next one then starts in the cycle after
/// `done_o`, which counts as its start strobe) or straddle its end (the rest
/// is taken after it, the next one starts at its strobe). `data_av_i` stays
/// low during a computation otherwise, since the unit would take it as a
/// word; with `opt.busy_noise` random inputs follow a strobe already
/// pending, which the unit ignores, and come in the start cycle after
/// `done_o`. `opt.reset_run_prob` puts a `rst` in a computation (cancelling
/// it), in its done cycle (the result stands) or in the cycle after (where a
/// pending transaction would start), each cancelling the next
/// transaction's words and strobe sent so far; `opt.reset_load_prob` one in
/// the load of an idle unit or in the words left after `done_o`.
pub fn plan_overlap(
    txns: &[Request],
    model: &dyn Fn(&Request) -> Expected,
    opt: &Options,
    overlap: f64,
    rng: &mut impl Rng,
) -> Plan {
    let mut t = Trace::default();
    let mut out: Vec<Planned> = txns
        .iter()
        .map(|w| Planned { words: *w, start: None, done: None, expected: model(w), reset: None })
        .collect();
    let mut resets = vec![0];
    t.push(CycleIn { rst: true, av: false, data: 0 });
    let mut next = 0;
    // The transaction computing and its start cycle.
    let mut computing: Option<(usize, u64)> = None;
    while next < txns.len() || computing.is_some() {
        let (cur, s) = match computing.take() {
            Some(c) => c,
            None => {
                // An idle unit: the plain load.
                if !rng.gen_bool(opt.back_to_back_prob) {
                    gap(opt, rng, &mut t);
                }
                let seq = load(&txns[next], opt, rng);
                if let Some(j) = reset_in_load(opt, &seq, rng) {
                    out[next].reset = Some(cut_by_reset(&seq, j, &mut t, &mut resets, rng));
                    next += 1;
                    continue;
                }
                for c in seq {
                    t.push(c);
                }
                let s = t.cycles() - 1;
                out[next].start = Some(s);
                next += 1;
                (next - 1, s)
            }
        };
        let lat = out[cur].expected.latency as u64;
        let done = s + lat;
        let overlapped = next < txns.len() && rng.gen_bool(overlap);
        let mut seq = vec![];
        if overlapped {
            // A delay before the words (only where `opt` allows gaps) makes
            // some overlaps straddle done_o.
            let delay = match opt.strobe_offset {
                Some(o) => (lat as i64 + o - 16).max(0) as u64,
                None if opt.gap_prob > 0.0 && rng.gen_bool(0.3) => rng.gen_range(0..=lat),
                None => 0,
            };
            seq.extend((0..delay).map(|_| CycleIn { rst: false, av: false, data: rng.gen() }));
            seq.extend(load(&txns[next], opt, rng));
        }
        // rst in cycle s + k: k < lat in the computation, lat its done cycle,
        // lat + 1 the cycle after (one in four at those two edges).
        let reset_at = (opt.reset_run_prob > 0.0 && rng.gen_bool(opt.reset_run_prob))
            .then(|| if rng.gen_bool(0.25) { lat + rng.gen_range(0..=1) } else { rng.gen_range(1..lat) });
        // Cycles s+1 … done, or up to the reset.
        let window = reset_at.map_or(lat, |k| (k - 1).min(lat));
        let mut sent = 0;
        for _ in 0..window {
            if sent < seq.len() {
                t.push(seq[sent]);
                sent += 1;
            } else if overlapped {
                t.push(idle(rng, opt.busy_noise));
            } else {
                t.push(CycleIn { rst: false, av: false, data: rng.gen() });
            }
        }
        if let Some(k) = reset_at {
            if k < lat {
                out[cur].reset = Some((t.cycles(), Phase::Run));
            } else {
                // done_o is high in cycle s + lat whatever comes then.
                out[cur].done = Some(done);
                if k == lat {
                    out[cur].reset = Some((t.cycles(), Phase::Done));
                }
            }
            if overlapped {
                out[next].reset = Some((t.cycles(), Phase::Load));
                next += 1;
            }
            reset(rng, &mut t, &mut resets);
            continue;
        }
        out[cur].done = Some(done);
        if overlapped {
            if sent == seq.len() {
                // Strobe pending: the next one starts in the cycle after
                // done_o, whatever the inputs then.
                t.push(idle(rng, opt.busy_noise));
                out[next].start = Some(done + 1);
                computing = Some((next, done + 1));
            } else {
                let rest = &seq[sent..];
                if let Some(j) = reset_in_load(opt, rest, rng) {
                    out[next].reset = Some(cut_by_reset(rest, j, &mut t, &mut resets, rng));
                    next += 1;
                    continue;
                }
                for &c in rest {
                    t.push(c);
                }
                let s2 = t.cycles() - 1;
                out[next].start = Some(s2);
                computing = Some((next, s2));
            }
            next += 1;
        }
    }
    t.push_n(CycleIn::default(), 4);
    Plan { trace: t, txns: out, resets }
}

/// A disagreement between a log and the plan.
#[derive(Clone, Debug)]
pub struct Failure {
    pub cycle: u64,
    pub what: String,
    /// The transaction concerned, if any.
    pub txn: Option<usize>,
}

/// Checks `log` against `plan` (see the module header). Returns every
/// failure found, at most `limit`.
pub fn score(plan: &Plan, log: &Log, limit: usize) -> Vec<Failure> {
    let mut f = vec![];
    let cycles = log.expand();
    if log.end != plan.trace.cycles() {
        f.push(Failure {
            cycle: log.end,
            what: format!("log ends at cycle {}, trace has {} cycles", log.end, plan.trace.cycles()),
            txn: None,
        });
        return f;
    }
    let mut done_at = std::collections::BTreeMap::new();
    for (i, p) in plan.txns.iter().enumerate() {
        if let Some(d) = p.done {
            done_at.insert(d, i);
        }
    }
    let reset: std::collections::BTreeSet<u64> = plan.resets.iter().copied().collect();
    let mut held: Option<Outputs> = None; // what collision/data must hold
    for (c, o) in cycles.iter().enumerate() {
        let c = c as u64;
        if f.len() >= limit {
            break;
        }
        if c > 0 && reset.contains(&(c - 1)) {
            let zero = Outputs::default();
            if *o != zero {
                f.push(Failure { cycle: c, what: format!("outputs after rst are {o:?}, not 0"), txn: None });
            }
            held = Some(zero);
            continue;
        }
        match done_at.get(&c) {
            Some(&i) => {
                let e = plan.txns[i].expected;
                let want = Outputs { done: true, collision: e.collision, data: e.data };
                if *o != want {
                    f.push(Failure {
                        cycle: c,
                        what: if !o.done {
                            format!("done_o low where the model expects it (latency {})", e.latency)
                        } else {
                            format!(
                                "result collision {} data {:08x}, expected collision {} data {:08x}",
                                o.collision as u8, o.data, e.collision as u8, e.data
                            )
                        },
                        txn: Some(i),
                    });
                }
                held = Some(Outputs { done: false, ..want });
            }
            None => {
                if o.done {
                    f.push(Failure { cycle: c, what: "done_o high where no result is due".into(), txn: None });
                }
                if let Some(h) = held {
                    if o.collision != h.collision || o.data != h.data {
                        f.push(Failure {
                            cycle: c,
                            what: format!(
                                "collision_o/data_o changed to {} {:08x} without a result (held {} {:08x})",
                                o.collision as u8, o.data, h.collision as u8, h.data
                            ),
                            txn: None,
                        });
                        held = Some(Outputs { done: false, ..*o });
                    }
                }
            }
        }
    }
    f
}
