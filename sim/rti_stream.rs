//! A configuration's own protocol, back to back, on any DUT that plays
//! cycle traces ([`Dut::play`]): requests streamed with no gaps and no
//! resets, over SPEC §3 (the next request's first word in the cycle after
//! `done_o`) or, for a configuration with the overlapped load
//! (`Config::overlap_load`), over that extension (every request's 15 words
//! and start strobe while the previous one computes, so it starts in the
//! cycle after `done_o`). The plan is `rti_plan`'s (`plan`, or
//! `plan_overlap` with every request overlapped), the log is scored against
//! the golden and cycle models (`rti_plan::score`), and each answer is read
//! from the log at its `done_o`. `raytri sim` streams a configuration with
//! the overlapped load this way; `raytri explore` streams the gate-level
//! sample of every configuration this way and counts its toggles over
//! [`Stream::windows`], the cycles its time per intersection counts.
use super::dut::Dut;
use super::rti_driver::Log;
use super::rti_plan::{self, Expected, Failure, Plan};
use anyhow::{bail, ensure, Result};
use rand::SeedableRng;
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};

/// What one stream gave.
pub struct Stream {
    /// The cycles planned and what the models expect of each transaction.
    pub plan: Plan,
    /// The DUT's outputs.
    pub log: Log,
    /// Where the log departs from the plan (`rti_plan::score`; empty: it
    /// follows the golden and cycle models in every cycle).
    pub failures: Vec<Failure>,
    /// The DUT's answers in request order: the n-th `done_o` of the log is
    /// the n-th request's (its outputs then; its latency counted from the
    /// cycle the plan starts that request). Fewer than the requests if the
    /// DUT gave fewer `done_o` pulses.
    pub responses: Vec<Response>,
}

/// The back-to-back plan of `reqs` in configuration `cfg`'s protocol
/// (seed 0: the only random inputs are the start strobes' `data_i`).
pub fn plan(cfg: &Config, reqs: &[Request]) -> Plan {
    let plain = rti_plan::Options::plain();
    let opt = if cfg.overlap_load { rti_plan::Options { overlap: Some(1.0), ..plain } } else { plain };
    let mut rng = rand::rngs::StdRng::seed_from_u64(0);
    rti_plan::plan(reqs, &|w: &Request| Expected::golden(cfg, w), &opt, &mut rng)
}

/// Streams `reqs` through `dut` (configuration `cfg`) in its own protocol
/// ([`plan`]) and scores the log. A DUT that departs from the models is not
/// an error here: its failures and answers are in the [`Stream`].
pub fn run(dut: &mut dyn Dut, cfg: &Config, reqs: &[Request]) -> Result<Stream> {
    let plan = plan(cfg, reqs);
    let log = dut.play(&plan.trace)?.log;
    let failures = rti_plan::score(&plan, &log, 100);
    let starts: Vec<u64> = plan.txns.iter().filter_map(|t| t.start).collect();
    ensure!(starts.len() == reqs.len(), "the plan starts {} of {} requests", starts.len(), reqs.len());
    let responses = log
        .events
        .iter()
        .filter(|(_, o)| o.done)
        .zip(&starts)
        .map(|((c, o), s)| Response { collision: o.collision, data: o.data, latency: c.saturating_sub(*s) as u32 })
        .collect();
    Ok(Stream { plan, log, failures, responses })
}

impl Stream {
    /// The answers, if the log follows the models in every cycle; else an
    /// error naming the first failures (`who`: the DUT).
    pub fn checked_responses(self, who: &str) -> Result<Vec<Response>> {
        if !self.failures.is_empty() {
            let what: Vec<String> = self.failures.iter().take(10).map(|f| format!("cycle {}: {}", f.cycle, f.what)).collect();
            bail!(
                "{who}: the stream does not follow the golden and cycle models, so its answers cannot be read:\n  {}",
                what.join("\n  ")
            );
        }
        Ok(self.responses)
    }

    /// The cycles (first, last; trace cycles, inclusive) each transaction
    /// is charged with: the `raytri_spec::latency::stream_cycles` cycles of
    /// its latency ending at its `done_o` cycle, the count a stream's time
    /// per intersection is made of. Over SPEC §3 that is its 15 words, its
    /// strobe and its computation up to and including the done cycle; with
    /// the overlapped load its start cycle (the one after the previous
    /// `done_o`, or the first strobe) to its done cycle, while which the
    /// next request is loaded. Error unless they follow one another without
    /// a gap or an overlap (so that they count every cycle of the stream
    /// from the first one's first cycle to the last `done_o` once), or if a
    /// transaction has no planned start or done cycle.
    pub fn windows(&self, cfg: &Config) -> Result<Vec<(u64, u64)>> {
        let mut out: Vec<(u64, u64)> = Vec::with_capacity(self.plan.txns.len());
        for (k, t) in self.plan.txns.iter().enumerate() {
            let (Some(s), Some(d)) = (t.start, t.done) else {
                bail!("request {} has no start or done cycle in the plan", k + 1)
            };
            let cycles = raytri_spec::latency::stream_cycles(cfg, (d - s) as f64) as u64;
            ensure!(cycles >= 1 && cycles <= d + 1, "request {}: {cycles} cycles end in cycle {d}", k + 1);
            let first = d + 1 - cycles;
            if let Some(&(_, last)) = out.last() {
                ensure!(
                    first == last + 1,
                    "request {} is charged from cycle {first}, request {} ended in cycle {last}: the stream's time and its cycles differ",
                    k + 1,
                    k
                );
            }
            out.push((first, d));
        }
        Ok(out)
    }
}
