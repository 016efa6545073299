//! The board tests' fixtures: the simulated link (clocks per bit, work
//! directories), UART stimulus and decoding, the board top under Verilator
//! behind a simulated serial line, the golden check of its answers, the
//! bad-frame recovery check, and a canned line for the host's errors.
use super::common;
use raytri_golden::model;
use raytri_rtl::board::{self, LinkConfig};
use raytri_sim::host::driver::{Answer, Driver};
use raytri_sim::host::frame::{self, Reply};
use raytri_sim::host::line::{SerialLine, SimLine};
use raytri_sim::host::uart::{self, Decoded, Decoder, Segment};
use raytri_sim::uart_line::{self, Event, PinDut};
use raytri_sim::verilog::Simulator;
use raytri_spec::Request;
use rand::{Rng, SeedableRng};
use std::time::Duration;

/// The simulations' link: 12 clocks per bit (1 Mbaud at 12 MHz).
pub const CPB: u32 = 12;

pub fn work(name: &str) -> std::path::PathBuf {
    raytri_sim::verilog::target_dir().join("board-tests").join(format!("{name}-{}", std::process::id()))
}

pub fn play(dut: &mut dyn PinDut, segs: &[Segment]) -> Vec<Event> {
    let mut ev = Vec::new();
    dut.drive(segs, &mut ev).unwrap_or_else(|e| panic!("{}: {e:#}", dut.name()));
    ev
}

pub fn decode(events: &[Event], end: u64) -> Vec<Decoded> {
    let mut d = Decoder::new(CPB as u64, true);
    for e in events {
        d.change(e.cycle, e.tx);
    }
    d.advance(end);
    let mut out = Vec::new();
    d.decode(&mut out);
    out
}

/// Bytes with random gaps, a byte sent 4 % slow, a byte with a low stop
/// bit, a glitch shorter than half a bit, and more bytes after them.
pub fn loopback_stimulus(seed: u64) -> (Vec<Segment>, Vec<u8>) {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let cpb = CPB as u64;
    let mut s = Vec::new();
    let mut sent = Vec::new();
    uart::push(&mut s, true, 40);
    let mut bytes: Vec<u8> = vec![0x00, 0xFF, 0x55, 0xAA, 0x01, 0x80];
    bytes.extend((0..20).map(|_| rng.gen::<u8>()));
    for b in &bytes {
        uart::encode(*b, cpb, &mut s);
        uart::push(&mut s, true, rng.gen_range(2..3 * cpb));
        sent.push(*b);
    }
    // 4 % slow: 12.5 cycles a bit, as alternating 12 and 13.
    let slow = 0x3Cu8;
    let levels = std::iter::once(false).chain((0..8).map(|i| slow >> i & 1 == 1)).chain(std::iter::once(true));
    for (i, l) in levels.enumerate() {
        uart::push(&mut s, l, cpb + (i as u64 % 2));
    }
    sent.push(slow);
    uart::push(&mut s, true, 3 * cpb);
    // A glitch: low for less than half a bit.
    uart::push(&mut s, false, cpb / 2 - 2);
    uart::push(&mut s, true, 3 * cpb);
    // A frame with a low stop bit (then the line high again).
    uart::push(&mut s, false, 10 * cpb);
    uart::push(&mut s, true, 3 * cpb);
    for b in [0x42u8, 0x24] {
        uart::encode(b, cpb, &mut s);
        uart::push(&mut s, true, 2 * cpb);
        sent.push(b);
    }
    uart::push(&mut s, true, 20 * cpb);
    (s, sent)
}

pub fn link() -> LinkConfig {
    LinkConfig::new(CPB)
}

pub fn requests(n: usize, seed: u64) -> Vec<Request> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(common::seed(seed));
    raytri_sim::rti_cases::random_mix(&mut rng, n)
}

/// A vector file (SPEC §5) of `n` random requests (seed `seed`) in `dir`.
pub fn vector_file(dir: &std::path::Path, n: usize, seed: u64) -> std::path::PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("v.txt");
    let cases: Vec<String> = requests(n, seed).iter().map(|r| r.iter().map(|w| format!("{w:08x}")).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(&path, cases.join("\n") + "\n").unwrap();
    path
}

/// A hit and a miss of the default scene's triangle.
pub fn two_requests() -> Vec<Request> {
    use glam::Vec3;
    let (v0, v1, v2) = (Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    vec![
        model::to_words(Vec3::new(0.1, 0.0, -2.0), Vec3::new(0.0, 0.0, 1.0), v0, v1, v2),
        model::to_words(Vec3::new(3.0, 0.0, -2.0), Vec3::new(0.0, 0.0, 1.0), v0, v1, v2),
    ]
}

pub fn bytes(segs: &mut Vec<Segment>, b: &[u8]) {
    for &x in b {
        uart::encode(x, CPB as u64, segs);
    }
}

/// The board top under Verilator behind a simulated line, or `None` (a
/// loud skip; a failure under CI=true) without Verilator.
pub fn verilator_line(name: &str) -> Option<SimLine<uart_line::Verilog>> {
    if !common::tool_present("the board top under Verilator", raytri_sim::verilog::require(Simulator::Verilator)) {
        return None;
    }
    let bench = uart_line::board_bench(&link(), false);
    let v = uart_line::Verilog::start(Simulator::Verilator, &bench, &work(name), None).unwrap_or_else(|e| panic!("{e:#}"));
    Some(SimLine::new(v, link(), board::BOARD_CLOCK_HZ))
}

pub fn check_answers(reqs: &[Request], got: &[Answer]) -> [usize; 5] {
    assert_eq!(reqs.len(), got.len());
    let mut exits = [0usize; 5];
    for (i, (r, a)) in reqs.iter().zip(got).enumerate() {
        let g = model::intersect_words(r);
        let words: Vec<String> = r.iter().map(|w| format!("{w:08x}")).collect();
        assert_eq!(
            (a.collision, a.data, a.latency),
            (g.collision(), g.data_o, raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, g.exit)),
            "test {i} [{}]: board (collision, data_o, latency) vs golden, exit {:?}",
            words.join(" "),
            g.exit
        );
        exits[g.exit as usize] += 1;
    }
    exits
}

/// Expects exactly one reply, `want`, then silence for the bridge's quiet
/// period; then the next good frame works and clears the error LED.
pub fn refused_then_recovers(d: &mut Driver<SimLine<uart_line::Verilog>>, what: &str, want: Reply) {
    refused_like_then_recovers(d, what, &format!("{want}"), |r| *r == want)
}

/// [`refused_then_recovers`] for a reply `ok` accepts.
pub fn refused_like_then_recovers(
    d: &mut Driver<SimLine<uart_line::Verilog>>,
    what: &str,
    want: &str,
    ok: impl Fn(&Reply) -> bool,
) {
    let l = link();
    let byte_t = d.byte_time(1);
    let quiet = byte_t * 3 + Duration::from_secs_f64(l.timeout_cycles as f64 / board::BOARD_CLOCK_HZ as f64);
    let r = d.read_reply(quiet * 2 + d.byte_time(frame::REQUEST_BYTES)).unwrap_or_else(|e| panic!("{what}: {e:#}"));
    assert!(ok(&r), "{what}: got {r}, want {want}");
    assert!(d.line.leds & 0x08 != 0, "{what}: the error LED is on");
    // The rest of what was sent, then the bridge's quiet period.
    let mut buf = [0u8; 64];
    let mut n = 0;
    while !d.line.is_idle() && n == 0 {
        n = d.line.recv(&mut buf, Duration::ZERO).unwrap();
    }
    if n == 0 {
        n = d.line.recv(&mut buf, quiet * 2).unwrap();
    }
    assert_eq!(n, 0, "{what}: exactly one reply, then silence; got more: {:02x?}", &buf[..n]);
    let reqs = two_requests();
    let got = d.run(&reqs).unwrap_or_else(|e| panic!("{what}: the next good frames: {e:#}"));
    check_answers(&reqs, &got);
    assert_eq!(d.stats.retries, 0, "{what}: {:?}", d.stats.problems);
    assert!(d.line.leds & 0x08 == 0, "{what}: a result clears the error LED");
    println!("bad frame, {what}: {r} — then silence, and the next frames answer right");
}

/// A line that answers with fixed bytes (or nothing), for the driver's errors.
pub struct Canned {
    /// Bytes the line answers with, over and over (nothing if empty).
    pub reply: Vec<u8>,
    pub at: usize,
    pub clock: Duration,
    pub breaks: usize,
}

impl SerialLine for Canned {
    fn send(&mut self, _: &[u8]) -> anyhow::Result<()> {
        Ok(())
    }
    fn recv(&mut self, buf: &mut [u8], timeout: Duration) -> anyhow::Result<usize> {
        if self.reply.is_empty() {
            self.clock += timeout;
            return Ok(0);
        }
        let n = buf.len().min(self.reply.len() - self.at);
        buf[..n].copy_from_slice(&self.reply[self.at..self.at + n]);
        self.at = (self.at + n) % self.reply.len();
        Ok(n)
    }
    fn send_break(&mut self, _: Duration) -> anyhow::Result<()> {
        self.breaks += 1;
        Ok(())
    }
    fn baud(&self) -> f64 {
        115_200.0
    }
    fn clock(&self) -> Duration {
        self.clock
    }
    fn describe(&self) -> String {
        "a canned line".into()
    }
}
