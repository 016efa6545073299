//! Driving the FPU from Rust: one driver ([`drive`]) for the native
//! Rust-HDL model ([`NativeFpu`]) and the emitted `fpu.v` Verilated in
//! process ([`VerilatedFpu`]), both behind [`FpuPorts`]; and [`run`], which
//! plays an [`FpuStream`] on any back end (Icarus through the testbench of
//! `fpu_bench.rs`). Every run gives the [`Log`] the monitor checks
//! (`fpu_monitor.rs`).
use super::backend::Backend;
use super::fpu_bench;
use super::fpu_monitor::{Event, Log};
use super::fpu_stream::{Action, FpuStream, Sequencer};
use super::memo::Memo;
use super::native::Clocked;
use super::verilated;
use super::verilog::{Bench, Simulator};
use raytri_spec::config::FpuConfig;
use raytri_rtl::fpu::Fpu;
use anyhow::{bail, Context, Result};
use std::path::Path;
use std::sync::Arc;

/// The FPU's ports as the driver sees them, whichever simulator is behind
/// them: the outputs of this cycle, then the inputs for the rest of it and
/// the rising edge that ends it. The native model and the Verilated model
/// implement it, so one driver ([`drive`]) runs both.
pub trait FpuPorts {
    /// `ready_o`, `result_o`, `flags_o` now.
    fn outputs(&mut self) -> (bool, u32, u8);
    /// Sets `rst`, `start_i`, `op_i`, `a_i`, `b_i` and clocks one cycle.
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32);
    /// Flushes and closes the VCD, if any.
    fn finish(&mut self) {}
}

/// The native Rust-HDL model of [`Fpu`].
pub struct NativeFpu(Clocked<Fpu>);

impl NativeFpu {
    /// A fresh model of configuration `cfg`; `vcd` traces it.
    pub fn new(cfg: FpuConfig, vcd: Option<&Path>) -> Result<NativeFpu> {
        let mut sim = Clocked::new(Fpu::new(cfg));
        if let Some(p) = vcd {
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d)?;
            }
            let f = std::fs::File::create(p).with_context(|| format!("cannot create {}", p.display()))?;
            sim.trace_to(Box::new(std::io::BufWriter::new(f)));
        }
        Ok(NativeFpu(sim))
    }
}

impl FpuPorts for NativeFpu {
    fn outputs(&mut self) -> (bool, u32, u8) {
        let u = &self.0.uut;
        (u.ready_o.val(), u.result_o.val().to_u32(), u.flags_o.val().to_u32() as u8)
    }
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32) {
        let u = &mut self.0.uut;
        u.rst.next = rst;
        u.start_i.next = start;
        u.op_i.next = (op as u64).into();
        u.a_i.next = (a as u64).into();
        u.b_i.next = (b as u64).into();
        self.0.cycle();
    }
    fn finish(&mut self) {
        self.0.finish_trace();
    }
}

/// The emitted `fpu.v` of configuration `cfg`, Verilated in process (no testbench).
pub fn verilated_fpu_bench(cfg: FpuConfig, trace: bool) -> Bench {
    let name = if cfg == FpuConfig::default() { "fpu".to_string() } else { format!("fpu-{}", cfg.tag()) };
    Bench {
        name,
        top: "fpu".into(),
        sources: vec![("fpu.v".into(), raytri_rtl::emit::fpu_verilog_of(cfg))],
        includes: vec![],
        verilator_config: verilated::emitted_config(),
        defines: vec![],
        trace,
    }
}

/// The Verilated FPU of configuration `cfg` (built once per process and
/// configuration, cached under target/).
pub fn verilated_fpu_library(cfg: FpuConfig, trace: bool) -> Result<Arc<verilated::Library>> {
    static LIBS: Memo<(FpuConfig, bool), Arc<verilated::Library>> = Memo::new();
    LIBS.get_or((cfg, trace), || verilated::build(&verilated_fpu_bench(cfg, trace)))
}

/// The Verilated `fpu.v`, driven cycle by cycle from Rust.
pub struct VerilatedFpu {
    m: verilated::Model,
    clk: verilated::PortId,
    /// `rst`, `start_i`, `op_i`, `a_i`, `b_i`.
    ins: [verilated::PortId; 5],
    /// `ready_o`, `result_o`, `flags_o`.
    outs: [verilated::PortId; 3],
    now: [u64; 3],
}

impl VerilatedFpu {
    /// A fresh model of configuration `cfg`; `vcd` traces it.
    pub fn new(cfg: FpuConfig, vcd: Option<&Path>) -> Result<VerilatedFpu> {
        let lib = verilated_fpu_library(cfg, vcd.is_some())?;
        let mut m = lib.model();
        if let Some(p) = vcd {
            m.trace_to(p)?;
        }
        let outs = [m.port("ready_o")?, m.port("result_o")?, m.port("flags_o")?];
        Ok(VerilatedFpu {
            clk: m.port("clk")?,
            ins: [m.port("rst")?, m.port("start_i")?, m.port("op_i")?, m.port("a_i")?, m.port("b_i")?],
            now: outs.map(|p| m.get(p)),
            outs,
            m,
        })
    }
}

impl FpuPorts for VerilatedFpu {
    fn outputs(&mut self) -> (bool, u32, u8) {
        (self.now[0] != 0, self.now[1] as u32, self.now[2] as u8)
    }
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32) {
        let v = [rst as u64, start as u64, op as u64, a as u64, b as u64];
        self.m.step(self.clk, &self.ins, &v, &self.outs, &mut self.now);
    }
    fn finish(&mut self) {
        self.m.finish_trace();
    }
}

/// Runs `stream` through the native Rust-HDL simulation of [`Fpu`] (of the
/// stream's configuration), with the rules of [`Sequencer`]; optionally
/// writes a VCD of the whole run.
pub fn run_native(stream: &FpuStream, vcd: Option<&Path>) -> Result<Log> {
    let mut p = NativeFpu::new(stream.fpu, vcd)?;
    Ok(drive(&mut p, stream))
}

/// Runs `stream` through the Verilated `fpu.v` in process, with the same
/// driver as the native model; optionally writes a VCD.
pub fn run_verilated(stream: &FpuStream, vcd: Option<&Path>) -> Result<Log> {
    let mut p = VerilatedFpu::new(stream.fpu, vcd)?;
    Ok(drive(&mut p, stream))
}

/// Drives `stream` through `ports` with the rules of [`Sequencer`] (those of
/// the Verilog testbench `tb/fpu_tb.v`, cycle for cycle) and logs what the
/// FPU answers.
pub fn drive(ports: &mut dyn FpuPorts, stream: &FpuStream) -> Log {
    let mut seq = Sequencer::new(stream);
    let mut events = Vec::new();
    // Reset as the testbench does: two cycles with rst, one without, then cycle 1.
    ports.cycle(true, false, 0, 0, 0);
    ports.cycle(true, false, 0, 0, 0);
    ports.cycle(false, false, 0, 0, 0);
    let (mut op_g, mut a_g, mut b_g) = (0u8, 0u32, 0u32);
    let (mut held_r, mut held_f) = (0u32, 0u8);
    let mut rst_prev = true;
    let mut start_prev = false;
    let (mut starts, mut readies) = (0u64, 0u64);
    let mut cycle = 0u64;
    loop {
        cycle += 1;
        let (ready, result, flags) = ports.outputs();
        if ready {
            readies += 1;
            events.push(Event::Ready { cycle, result, flags });
            held_r = result;
            held_f = flags;
        } else {
            if rst_prev {
                held_r = 0;
                held_f = 0;
            }
            if result != held_r || flags != held_f {
                events.push(Event::Hold { cycle, result, flags });
                held_r = result;
                held_f = flags;
            }
        }
        // The cycle after a start, the operand inputs become garbage (as the testbench).
        if start_prev {
            op_g ^= 0b101;
            a_g = !a_g;
            b_g = b_g.rotate_left(1) ^ 0x5A5A_5A5A;
        }
        let mut start = false;
        let mut rst = false;
        match seq.step(cycle, ready) {
            Action::Start(i) => {
                let st = stream.steps[i];
                start = true;
                op_g = st.op & 7;
                a_g = st.a;
                b_g = st.b;
                starts += 1;
            }
            Action::Reset(_) => rst = true,
            Action::Idle => {}
            Action::Timeout => {
                events.push(Event::Timeout { cycle });
                break;
            }
            Action::Done => break,
        }
        rst_prev = rst;
        start_prev = start;
        ports.cycle(rst, start, op_g, a_g, b_g);
    }
    events.push(Event::End { cycle, starts, readies });
    ports.finish();
    Log { events }
}

/// Runs `stream` on `backend`: native and Verilator in process through
/// [`drive`], Icarus through the file-based testbench `tb/fpu_tb.v`; `name`
/// names Icarus' run directory and `vcd` optionally requests a waveform
/// (Verilator: a traced build is made).
pub fn run(backend: Backend, stream: &FpuStream, name: &str, vcd: Option<&Path>) -> Result<Log> {
    match (backend, backend.simulator()) {
        (Backend::Native, _) => run_native(stream, vcd),
        (Backend::Verilator, _) => run_verilated(stream, vcd),
        (_, Some(sim)) => {
            let bench = fpu_bench::build_fpu_bench(stream.fpu, sim, vcd.is_some() && sim == Simulator::Verilator)?;
            fpu_bench::run_verilog(&bench, stream, &fpu_bench::sim_run_dir(name, sim), vcd)
        }
        _ => bail!("the FPU runs on a simulator (native, icarus, verilator), not on {backend}: its oracles are in golden/fpu_ref.rs"),
    }
}

/// Removes the run directory [`run`] used for `name` on `backend`, if any
/// (only a file-based simulator has one).
pub fn remove_run_dir(backend: Backend, name: &str) {
    if let (Backend::Icarus, Some(sim)) = (backend, backend.simulator()) {
        let _ = std::fs::remove_dir_all(fpu_bench::sim_run_dir(name, sim));
    }
}
