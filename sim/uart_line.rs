//! Board-pin designs — the board top (`rtl/board/board_top.rs`) and the
//! UART loopback fixture — driven at their pins (`uart_rx` in; `uart_tx`,
//! `leds` out), natively or as emitted Verilog under Icarus or Verilator,
//! behind one trait, [`PinDut`].
//!
//! The line is run-length encoded: the caller holds `uart_rx` at a level
//! for a number of cycles, and gets back every cycle in which an output
//! changed ([`Event`]). Cycle rules (shared with `tb/uart_line_tb.v`):
//! cycle k is the state after the k-th rising edge; the level held in a
//! command is seen by the edges of its cycles. So the same commands give
//! the same events on every simulator — the gate of the emitted Verilog —
//! and a host-side UART (`sim/host/uart.rs`) turns bytes into levels and
//! output levels back into bytes, bit for bit at the simulated baud.
use super::native::{ClockedBlock, Clocked};
use super::verilog::{self, Bench, Simulator};
use raytri_rtl::board::{self, BoardTop, LinkConfig, UartLoopback};
use anyhow::{bail, Context, Result};
use rust_hdl::prelude::*;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout};

/// The outputs in a cycle where one of them changed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Event {
    pub cycle: u64,
    pub tx: bool,
    pub leds: u8,
}

/// A design driven at its pins.
pub trait PinDut {
    /// Holds `uart_rx` at each level for its number of cycles, in order;
    /// appends every output change to `events`.
    fn drive(&mut self, segments: &[(bool, u64)], events: &mut Vec<Event>) -> Result<()>;
    /// Cycles simulated so far and the outputs now.
    fn now(&self) -> Event;
    /// The simulator's name.
    fn name(&self) -> &'static str;
}

/// Blocks with the board's pins.
pub trait PinBlock: ClockedBlock {
    fn set_rx(&mut self, level: bool);
    fn tx(&self) -> bool;
    fn leds(&self) -> u8;
}

/// The pins and the clock of a block with the board's port names.
macro_rules! board_pins {
    ($($t:ty),*) => {$(
        impl PinBlock for $t {
            fn set_rx(&mut self, level: bool) {
                self.uart_rx.next = level;
            }
            fn tx(&self) -> bool {
                self.uart_tx.val()
            }
            fn leds(&self) -> u8 {
                self.leds.val().to_u8()
            }
        }

        impl ClockedBlock for $t {
            fn clock(&mut self) -> &mut Signal<In, Clock> {
                &mut self.clk
            }
            fn inputs_changed(&self) -> bool {
                self.uart_rx.next != self.uart_rx.val()
            }
        }
    )*};
}

board_pins!(BoardTop, UartLoopback);

/// The native Rust-HDL model.
pub struct Native<B: PinBlock> {
    pub sim: Clocked<B>,
    last: Event,
}

impl<B: PinBlock> Native<B> {
    pub fn new(uut: B) -> Self {
        let mut sim = Clocked::new(uut);
        sim.uut.set_rx(true);
        sim.settle();
        let last = Event { cycle: 0, tx: sim.uut.tx(), leds: sim.uut.leds() };
        Native { sim, last }
    }
}

impl<B: PinBlock> PinDut for Native<B> {
    fn drive(&mut self, segments: &[(bool, u64)], events: &mut Vec<Event>) -> Result<()> {
        for &(level, n) in segments {
            for _ in 0..n {
                self.sim.uut.set_rx(level);
                self.sim.cycle();
                self.sim.settle();
                let (tx, leds) = (self.sim.uut.tx(), self.sim.uut.leds());
                let cycle = self.sim.cycles();
                if tx != self.last.tx || leds != self.last.leds {
                    events.push(Event { cycle, tx, leds });
                }
                self.last = Event { cycle, tx, leds };
            }
        }
        Ok(())
    }
    fn now(&self) -> Event {
        self.last
    }
    fn name(&self) -> &'static str {
        "native"
    }
}

/// The pin testbench.
pub const UART_LINE_TB: &str = include_str!("tb/uart_line_tb.v");

/// Verilator waivers for a board-pin design: the project's waivers
/// (`synth/lint.vlt`, each with its reason) for the accelerator apply to
/// the board top, which contains it, under its file name; the loopback
/// fixture, like every emitted file, needs the WIDTH and DECLFILENAME ones.
pub fn waivers(file: &str) -> String {
    let mut out = String::new();
    for line in verilog::VERILATOR_WAIVERS.lines() {
        if line.starts_with("lint_off") && line.contains("\"*ray_triangle_intersection.v\"") {
            out.push_str(&line.replace("*ray_triangle_intersection.v", &format!("*{file}")));
        } else {
            out.push_str(line);
        }
        out.push('\n');
    }
    out.push_str(
        "// WIDTH, DECLFILENAME: as for the accelerator, on the loopback fixture (a\n\
         // board-pin file without the accelerator).\n",
    );
    for rule in ["WIDTH", "DECLFILENAME"] {
        out.push_str(&format!("lint_off -rule {rule} -file \"*{file}\"\n"));
    }
    out.push_str(
        "// UNUSEDPARAM: as for the accelerator's State, Rust-HDL declares a\n\
         // localparam per variant of the UART receiver's and the bridge's FSM\n\
         // enums but compares the state registers with literal values.\n",
    );
    for e in ["RxState", "BridgeState"] {
        out.push_str(&format!("lint_off -rule UNUSEDPARAM -file \"*{file}\" -match \"*'{e}$*\"\n"));
    }
    out
}

/// The pin testbench with `verilog` as module `module`.
pub fn bench(module: &str, verilog: String, trace: bool) -> Bench {
    let file = format!("{module}.v");
    Bench {
        name: format!("uart_line_{module}"),
        top: "uart_line_tb".into(),
        sources: vec![("uart_line_tb.v".into(), UART_LINE_TB.into()), (file.clone(), verilog)],
        includes: vec![],
        verilator_config: vec![("lint.vlt".into(), waivers(&file))],
        defines: {
            let mut d = vec![format!("DUT={module}")];
            if trace {
                d.push("TB_TRACE".into());
            }
            d
        },
        trace,
    }
}

/// The HX8K board top's pin testbench for `link`.
pub fn board_bench(link: &LinkConfig, trace: bool) -> Bench {
    bench(board::board_top::MODULE, board::board_verilog(link), trace)
}

/// The pin testbench of `board`'s board top at `clock_hz` (on the ULX3S the
/// PLL's clock: the bench's clock is the board top's) for `link`.
pub fn board_bench_for(board: board::Board, clock_hz: u32, link: &LinkConfig, trace: bool) -> Bench {
    bench(board.core_module(), board::board_core_verilog(board, clock_hz, link), trace)
}

/// The loopback fixture's pin testbench.
pub fn loopback_bench(clocks_per_bit: u32, trace: bool) -> Bench {
    bench(board::LOOPBACK_MODULE, board::loopback_verilog(clocks_per_bit), trace)
}

/// Segments per round trip: the commands of one round fit a pipe's buffer
/// (64 KiB), so writing them never waits for the bench to read.
const ROUND: usize = 512;

/// Emitted Verilog under a simulator, over pipes (`tb/uart_line_tb.v`).
pub struct Verilog {
    sim: Simulator,
    child: Child,
    input: BufWriter<ChildStdin>,
    output: BufReader<ChildStdout>,
    last: Event,
    line: String,
}

impl Verilog {
    /// Builds (or takes from the cache) `bench` for `sim` and starts it in
    /// `workdir`; `vcd` traces every signal (the bench must have `trace`).
    pub fn start(sim: Simulator, bench: &Bench, workdir: &Path, vcd: Option<&Path>) -> Result<Self> {
        let compiled = verilog::build(sim, bench)?;
        std::fs::create_dir_all(workdir).with_context(|| format!("cannot create {}", workdir.display()))?;
        let mut args = Vec::new();
        if let Some(v) = vcd {
            args.push(format!("vcd={}", v.display()));
        }
        let mut child = compiled.spawn_piped(&args, workdir)?;
        let input = BufWriter::new(child.stdin.take().expect("piped stdin"));
        let output = BufReader::new(child.stdout.take().expect("piped stdout"));
        let mut v = Verilog { sim, child, input, output, last: Event { cycle: 0, tx: true, leds: 0 }, line: String::new() };
        match v.next_line()? {
            Reply::Event(e) if e.cycle == 0 => v.last = e,
            _ => bail!("{} pin bench: no initial outputs ({:?})", sim.name(), v.line.trim()),
        }
        Ok(v)
    }

    fn next_line(&mut self) -> Result<Reply> {
        self.line.clear();
        let n = self.output.read_line(&mut self.line).with_context(|| format!("{} pin bench: read failed", self.sim.name()))?;
        if n == 0 {
            let status = self.child.try_wait().ok().flatten();
            bail!("{} pin bench ended unexpectedly (exit {status:?})", self.sim.name());
        }
        let f: Vec<&str> = self.line.split_whitespace().collect();
        let num = |s: &str| -> Result<u64> {
            s.parse().with_context(|| format!("{} pin bench: bad line {:?} (x or z on a pin?)", self.sim.name(), self.line.trim()))
        };
        Ok(match f.as_slice() {
            ["T", c, tx, leds] => {
                let tx = num(tx)?;
                let leds = num(leds)?;
                if tx > 1 || leds > 255 {
                    bail!("{} pin bench: bad line {:?}", self.sim.name(), self.line.trim());
                }
                Reply::Event(Event { cycle: num(c)?, tx: tx == 1, leds: leds as u8 })
            }
            ["K", c] => Reply::Done(num(c)?),
            _ => bail!("{} pin bench: bad line {:?}", self.sim.name(), self.line.trim()),
        })
    }
}

enum Reply {
    Event(Event),
    Done(u64),
}

impl PinDut for Verilog {
    fn drive(&mut self, segments: &[(bool, u64)], events: &mut Vec<Event>) -> Result<()> {
        for round in segments.chunks(ROUND) {
            let mut expect = self.last.cycle;
            for &(level, n) in round {
                writeln!(self.input, "{} {n}", level as u8)?;
                expect += n;
            }
            self.input.flush().with_context(|| format!("{} pin bench: write failed", self.sim.name()))?;
            let mut done = 0;
            while done < round.len() {
                match self.next_line()? {
                    Reply::Event(e) => {
                        self.last = Event { cycle: e.cycle, ..e };
                        events.push(e);
                    }
                    Reply::Done(c) => {
                        self.last.cycle = c;
                        done += 1;
                    }
                }
            }
            if self.last.cycle != expect {
                bail!("{} pin bench: at cycle {}, expected {expect}", self.sim.name(), self.last.cycle);
            }
        }
        Ok(())
    }
    fn now(&self) -> Event {
        self.last
    }
    fn name(&self) -> &'static str {
        self.sim.name()
    }
}

impl Drop for Verilog {
    fn drop(&mut self) {
        let _ = writeln!(self.input, "q");
        let _ = self.input.flush();
        let _ = self.child.wait();
    }
}
