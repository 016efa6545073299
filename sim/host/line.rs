//! Serial lines behind one trait, [`SerialLine`]: a real port
//! ([`PortLine`], the `serialport` crate) and a simulated one
//! ([`SimLine`]) that drives a board-pin design (`sim/uart_line.rs`) bit
//! by bit at the simulated baud, through the host's UART (`uart.rs`).
use super::uart::{self, Decoded, Decoder, Segment};
use raytri_rtl::board::LinkConfig;
use crate::uart_line::{Event, PinDut};
use anyhow::{bail, Context, Result};
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// A byte-wide serial line with time-outs.
pub trait SerialLine {
    /// Queues `bytes` for sending.
    fn send(&mut self, bytes: &[u8]) -> Result<()>;
    /// Waits at most `timeout` for bytes; returns how many were put in
    /// `buf` (at least one), or 0 on a time-out.
    fn recv(&mut self, buf: &mut [u8], timeout: Duration) -> Result<usize>;
    /// Holds the line low (a break) for `duration`, after what was sent.
    fn send_break(&mut self, duration: Duration) -> Result<()>;
    /// The line's baud rate.
    fn baud(&self) -> f64;
    /// The line's clock: wall time for a port, simulated time for a simulation.
    fn clock(&self) -> Duration;
    /// What the line is, for messages.
    fn describe(&self) -> String;
}

/// A real serial port.
pub struct PortLine {
    port: Box<dyn serialport::SerialPort>,
    path: String,
    baud: u32,
    start: Instant,
}

impl PortLine {
    /// Opens `path` at `baud`, 8N1, no flow control.
    pub fn open(path: &str, baud: u32) -> Result<Self> {
        if !std::path::Path::new(path).exists() {
            bail!(
                "serial port {path} does not exist: is the board plugged in? (the HX8K breakout's FT2232H shows \
                 two ports, /dev/ttyUSB0 for channel A, which programs the flash, and /dev/ttyUSB1 for channel B, \
                 the link)"
            );
        }
        let port = serialport::new(path, baud)
            .data_bits(serialport::DataBits::Eight)
            .parity(serialport::Parity::None)
            .stop_bits(serialport::StopBits::One)
            .flow_control(serialport::FlowControl::None)
            .timeout(Duration::from_millis(100))
            .open()
            .with_context(|| format!("cannot open serial port {path} at {baud} baud"))?;
        Ok(PortLine { port, path: path.into(), baud, start: Instant::now() })
    }
}

impl SerialLine for PortLine {
    fn send(&mut self, bytes: &[u8]) -> Result<()> {
        use std::io::Write;
        self.port.write_all(bytes).with_context(|| format!("write to {} failed", self.path))
    }
    fn recv(&mut self, buf: &mut [u8], timeout: Duration) -> Result<usize> {
        use std::io::Read;
        self.port.set_timeout(timeout.max(Duration::from_millis(1)))?;
        match self.port.read(buf) {
            Ok(n) => Ok(n),
            Err(e) if e.kind() == std::io::ErrorKind::TimedOut => Ok(0),
            Err(e) => Err(e).with_context(|| format!("read from {} failed", self.path)),
        }
    }
    fn send_break(&mut self, duration: Duration) -> Result<()> {
        use std::io::Write;
        self.port.flush()?;
        self.port.set_break()?;
        std::thread::sleep(duration);
        self.port.clear_break()?;
        Ok(())
    }
    fn baud(&self) -> f64 {
        self.baud as f64
    }
    fn clock(&self) -> Duration {
        self.start.elapsed()
    }
    fn describe(&self) -> String {
        format!("{} at {} baud", self.path, self.baud)
    }
}

/// Bit times a simulated line idles before its first byte.
pub const POWER_ON_IDLE_BITS: u64 = 4;

/// Bytes' worth of line the simulated line drives between decodes.
const CHUNK_BYTES: u64 = 16;

/// A simulated line: the host's UART on one end, a board-pin design's
/// `uart_rx`/`uart_tx` on the other. Time is the design's clock cycles.
pub struct SimLine<D: PinDut> {
    pub dut: D,
    link: LinkConfig,
    clock_hz: u32,
    /// Levels still to drive onto `uart_rx`.
    queue: VecDeque<Segment>,
    decoder: Decoder,
    got: VecDeque<u8>,
    events: Vec<Event>,
    /// `leds` as of now.
    pub leds: u8,
    /// Every `leds` bit that has been high since this was last cleared.
    pub leds_seen: u8,
}

impl<D: PinDut> SimLine<D> {
    /// A line to `dut`, idle (high) for its first [`POWER_ON_IDLE_BITS`]
    /// bit times: a board is configured well before a host sends, and the
    /// board top holds itself in reset for its first cycles.
    pub fn new(dut: D, link: LinkConfig, clock_hz: u32) -> Self {
        let now = dut.now();
        let mut line = SimLine {
            decoder: Decoder::new(link.clocks_per_bit as u64, now.tx),
            leds: now.leds,
            leds_seen: now.leds,
            dut,
            link,
            clock_hz,
            queue: VecDeque::new(),
            got: VecDeque::new(),
            events: Vec::new(),
        };
        line.push(true, POWER_ON_IDLE_BITS * link.clocks_per_bit as u64);
        line
    }

    /// Cycles simulated so far.
    pub fn cycles(&self) -> u64 {
        self.dut.now().cycle
    }

    fn cycles_of(&self, d: Duration) -> u64 {
        (d.as_secs_f64() * self.clock_hz as f64).ceil() as u64
    }

    /// Queues raw levels (for tests that build frames bit by bit).
    pub fn send_levels(&mut self, segments: &[Segment]) {
        for &(l, n) in segments {
            self.push(l, n);
        }
    }

    fn push(&mut self, level: bool, cycles: u64) {
        match self.queue.back_mut() {
            Some((l, n)) if *l == level => *n += cycles,
            _ if cycles > 0 => self.queue.push_back((level, cycles)),
            _ => {}
        }
    }

    /// Drives at most `max` cycles: queued levels first, then idle (high).
    fn step(&mut self, max: u64) -> Result<()> {
        let mut segs = Vec::new();
        let mut left = max;
        while left > 0 {
            let Some((l, n)) = self.queue.front_mut() else { break };
            let take = (*n).min(left);
            segs.push((*l, take));
            *n -= take;
            left -= take;
            if *n == 0 {
                self.queue.pop_front();
            }
        }
        if left == max {
            segs.push((true, max));
        }
        self.events.clear();
        self.dut.drive(&segs, &mut self.events)?;
        for e in &self.events {
            self.decoder.change(e.cycle, e.tx);
            self.leds = e.leds;
            self.leds_seen |= e.leds;
        }
        self.decoder.advance(self.dut.now().cycle);
        let mut out = Vec::new();
        self.decoder.decode(&mut out);
        for d in out {
            match d {
                Decoded::Byte(b) => self.got.push_back(b),
                Decoded::FramingError(c) => bail!(
                    "garbage on the line: a frame with a low stop bit from cycle {c} on the simulated {}'s uart_tx",
                    self.dut.name()
                ),
            }
        }
        Ok(())
    }

    /// Whether everything queued has been driven.
    pub fn is_idle(&self) -> bool {
        self.queue.is_empty()
    }

    /// Runs the simulation until everything queued has been driven.
    pub fn flush(&mut self) -> Result<()> {
        let chunk = CHUNK_BYTES * 10 * self.link.clocks_per_bit as u64;
        while !self.queue.is_empty() {
            self.step(chunk)?;
        }
        Ok(())
    }
}

impl<D: PinDut> SerialLine for SimLine<D> {
    fn send(&mut self, bytes: &[u8]) -> Result<()> {
        let mut segs = Vec::new();
        for &b in bytes {
            uart::encode(b, self.link.clocks_per_bit as u64, &mut segs);
        }
        self.send_levels(&segs);
        Ok(())
    }
    fn recv(&mut self, buf: &mut [u8], timeout: Duration) -> Result<usize> {
        let deadline = self.cycles() + self.cycles_of(timeout);
        let chunk = CHUNK_BYTES * 10 * self.link.clocks_per_bit as u64;
        while self.got.is_empty() {
            let now = self.cycles();
            if self.queue.is_empty() {
                if now >= deadline {
                    return Ok(0);
                }
                self.step(chunk.min(deadline - now))?;
            } else {
                self.step(chunk)?;
            }
        }
        let n = buf.len().min(self.got.len());
        for b in buf.iter_mut().take(n) {
            *b = self.got.pop_front().expect("non-empty");
        }
        Ok(n)
    }
    fn send_break(&mut self, duration: Duration) -> Result<()> {
        let n = self.cycles_of(duration);
        self.push(false, n);
        Ok(())
    }
    fn baud(&self) -> f64 {
        self.link.baud(self.clock_hz)
    }
    fn clock(&self) -> Duration {
        Duration::from_secs_f64(self.cycles() as f64 / self.clock_hz as f64)
    }
    fn describe(&self) -> String {
        format!(
            "a simulated line ({} clocks per bit, {:.0} baud at {} MHz) to the board top under {}",
            self.link.clocks_per_bit,
            self.baud(),
            self.clock_hz as f64 / 1e6,
            self.dut.name()
        )
    }
}
