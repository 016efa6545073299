//! The host driver: ray–triangle tests over a [`SerialLine`] to the board
//! (or its simulation), one request frame each, replies checked for
//! garbage (`frame.rs`).
//!
//! It keeps up to `window` requests in flight — the bridge takes the next
//! request while the accelerator computes and the reply goes out — so the
//! link runs at its own speed. A reply that does not come, a refused frame
//! or garbage is a [`LinkProblem`]: the driver resets the board with a
//! break, discards what is on the line and sends the unanswered tests
//! again, up to `retries` times; then it fails, naming the test and the
//! problem. A failing line (a port that vanished, a simulator that died)
//! fails at once.
use super::frame::{self, Reply, REPLY_BYTES, REQUEST_BYTES};
use super::line::SerialLine;
use raytri_spec::Request;
use raytri_rtl::board::BREAK_BITS;
use anyhow::{Context, Result};
use std::time::Duration;

/// A problem of the link protocol: retried after a reset.
#[derive(Debug)]
pub struct LinkProblem(pub String);

impl std::fmt::Display for LinkProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for LinkProblem {}

/// The accelerator's answer to one test, as the board sent it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Answer {
    pub collision: bool,
    pub data: u32,
    /// Cycles from the start strobe to `done_o`, measured by the bridge.
    pub latency: u32,
}

/// What a run cost.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    pub tests: u64,
    /// Resets after a link problem.
    pub retries: u64,
    /// The problems that caused them.
    pub problems: Vec<String>,
    /// Time on the line's clock, first byte sent to last reply.
    pub line_time: Duration,
}

/// Requests in flight: enough that replies held back by the FT2232H's
/// latency timer (16 ms by default) do not stall the link at 1 Mbaud.
pub const WINDOW: usize = 32;

/// Bytes discarded after a break before the line counts as babbling.
const DRAIN_LIMIT: usize = 4096;

pub struct Driver<L: SerialLine> {
    pub line: L,
    /// Requests sent before the first reply is awaited.
    pub window: usize,
    /// Resets and resends before a run fails.
    pub retries: u32,
    /// Added to the link's own time when waiting for a reply (USB latency).
    pub slack: Duration,
    pub stats: Stats,
}

impl<L: SerialLine> Driver<L> {
    pub fn new(line: L, slack: Duration) -> Self {
        Driver { line, window: WINDOW, retries: 2, slack, stats: Stats::default() }
    }

    /// Time of `bytes` bytes on the line (10 bits each).
    pub fn byte_time(&self, bytes: usize) -> Duration {
        Duration::from_secs_f64(bytes as f64 * 10.0 / self.line.baud())
    }

    /// How long to wait for a reply with `ahead` requests before it still to be sent.
    fn reply_timeout(&self, ahead: usize) -> Duration {
        self.byte_time((ahead + 1) * REQUEST_BYTES * 3 / 2 + REPLY_BYTES * 2) + self.slack
    }

    /// Resets the board: a break (twice the bridge's break length), then
    /// discards everything until the line has been quiet for the bridge's
    /// time-out.
    pub fn reset(&mut self) -> Result<()> {
        let bit = 1.0 / self.line.baud();
        self.line.send_break(Duration::from_secs_f64(bit * 2.0 * BREAK_BITS as f64))?;
        let quiet = self.byte_time(4) + self.slack;
        let mut buf = [0u8; 256];
        let mut drained = 0;
        loop {
            let n = self.line.recv(&mut buf, quiet)?;
            if n == 0 {
                return Ok(());
            }
            drained += n;
            if drained > DRAIN_LIMIT {
                anyhow::bail!(
                    "garbage on the line: {} does not go quiet after a break ({drained} bytes and counting, e.g. \
                     {:02x?}): not the raytri bitstream, or the wrong port?",
                    self.line.describe(),
                    &buf[..n.min(16)]
                );
            }
        }
    }

    /// Reads one reply, waiting at most `timeout` for each byte.
    pub fn read_reply(&mut self, timeout: Duration) -> Result<Reply> {
        let mut b = [0u8; REPLY_BYTES];
        let mut n = 0;
        while n < REPLY_BYTES {
            let got = self.line.recv(&mut b[n..], timeout)?;
            if got == 0 {
                return Err(LinkProblem(format!(
                    "time-out: {} of a reply's {REPLY_BYTES} bytes within {:.1} ms on {} (is the raytri bitstream \
                     loaded, at this baud rate?)",
                    n,
                    timeout.as_secs_f64() * 1e3,
                    self.line.describe()
                ))
                .into());
            }
            n += got;
        }
        frame::decode(&b).map_err(|e| LinkProblem(format!("{e:#}")).into())
    }

    /// Sends `reqs`, returns the answers in order (see the module comment
    /// for retries).
    pub fn run(&mut self, reqs: &[Request]) -> Result<Vec<Answer>> {
        let t0 = self.line.clock();
        let mut out = Vec::with_capacity(reqs.len());
        let mut tries = 0;
        while out.len() < reqs.len() {
            match self.run_some(&reqs[out.len()..], &mut out) {
                Ok(()) => {}
                Err(e) if e.downcast_ref::<LinkProblem>().is_some() => {
                    let what = format!("test {} of {}: {e:#}", out.len() + 1, reqs.len());
                    self.stats.problems.push(what.clone());
                    tries += 1;
                    if tries > self.retries {
                        anyhow::bail!(
                            "{what} (the board was reset and the tests resent {} times; every problem: {})",
                            self.retries,
                            self.stats.problems.join("; ")
                        );
                    }
                    self.stats.retries += 1;
                    self.reset().with_context(|| format!("resetting the board after {what}"))?;
                }
                Err(e) => return Err(e),
            }
        }
        self.stats.tests += reqs.len() as u64;
        self.stats.line_time += self.line.clock().saturating_sub(t0);
        Ok(out)
    }

    fn run_some(&mut self, reqs: &[Request], out: &mut Vec<Answer>) -> Result<()> {
        let mut sent = 0;
        let mut answered = 0;
        while answered < reqs.len() {
            while sent < reqs.len() && sent - answered < self.window {
                self.line.send(&frame::encode(&reqs[sent]))?;
                sent += 1;
            }
            let timeout = self.reply_timeout(sent - answered);
            match self.read_reply(timeout)? {
                Reply::Answer { collision, data, latency } => {
                    out.push(Answer { collision, data, latency: latency as u32 });
                    answered += 1;
                }
                r @ Reply::Refused { .. } => {
                    return Err(LinkProblem(format!("the board {r}")).into());
                }
            }
        }
        Ok(())
    }
}
