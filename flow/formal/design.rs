//! The design as the properties see it ([`Design`], its exits, a stream
//! top's shape), the harness tops ([`Harness`]), the groups and a property
//! ([`Prop`]): the types the catalogue (`catalogue.rs`) and the stream
//! harness (`stream.rs`) share, and a planted bug ([`Mutant`]) with its edit.
use anyhow::{anyhow, bail, Result};

/// One exit of the algorithm, as the properties and covers see it.
#[derive(Clone, Debug)]
pub struct ExitSpec {
    /// Short name (`parallel`, `u`, `v`, `t`, `hit`), used in cover names.
    pub name: &'static str,
    /// SPEC §2's condition.
    pub what: &'static str,
    /// Cycles from the start strobe to `done_o` (the configuration's schedule).
    pub latency: u32,
    /// The hit (`collision_o = 1`); every other exit is a miss.
    pub hit: bool,
}

/// Everything the harness needs to know about one design: a generator
/// configuration's emitted Verilog, its schedule and its FPU's rules.
#[derive(Clone, Debug)]
pub struct Design {
    /// Configuration name (and for a file its path and hash), for the report.
    pub name: String,
    /// The accelerator's self-contained Verilog (as `raytri verilog` writes it).
    pub verilog: String,
    /// Its top module.
    pub top: String,
    /// Exit latencies, from the configuration's schedule (`rtl/accel/latency.rs`).
    pub exits: Vec<ExitSpec>,
    /// Microcode entries (`pc` runs 1‥steps−1 in `Run`), from the schedule:
    /// one per step, or for a run-length coded ROM one per step that does
    /// something (the idle steps between are the ROM's hold counter).
    pub steps: usize,
    /// Per entry: does its step use an FPU result (write it, test it,
    /// forward it)?
    pub consumes: Vec<bool>,
    /// The ROM is run-length coded (`Microcode::coded`): while it holds, its
    /// words are 0 and `pc` stays.
    pub coded: bool,
    /// Per entry: the step (cycles after the start strobe) in which its word
    /// acts, from the schedule; for a coded ROM the idle steps before it are
    /// its hold (`pc` stays, the hold counter counts down to 0). The helper
    /// `h_lockstep` ties the monitor's cycle counter to `pc` with it.
    pub entry_steps: Vec<u32>,
    /// FPU latency per `op_i` code, and the division interval (`rtl/fpu`).
    pub fpu_latency: [u32; 8],
    pub div_interval: u32,
    /// Cycles after the start of each op in which no op may start
    /// (`FpuConfig::busy`: the iterative product, the blocking divider).
    pub fpu_busy: [u32; 8],
    /// The overlapped load (`Config::overlap_load`): the next transaction's
    /// words and strobe while the unit computes.
    pub overlap: bool,
    /// Words per transaction (SPEC §3).
    pub words: u32,
    /// The stream top (SPEC §3a) instead of the serial one: its shape. Its
    /// harness (`stream.rs`) cuts every lane's core and puts an abstract
    /// core of SPEC §3's protocol in its place.
    pub stream: Option<StreamShape>,
}

/// The stream top's shape (`Config::stream`): W words a beat, N lanes.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct StreamShape {
    pub words: u32,
    pub lanes: u32,
}

/// Which properties to run.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Group {
    /// At the ports (SPEC §3), FPU abstracted.
    Port,
    /// Inside the accelerator, FPU abstracted.
    Inside,
    /// The real FPU's handshake and reset.
    Fpu,
    /// The covers.
    Cover,
}

impl Group {
    pub const ALL: [Group; 4] = [Group::Port, Group::Inside, Group::Fpu, Group::Cover];
    pub fn name(self) -> &'static str {
        match self {
            Group::Port => "port",
            Group::Inside => "inside",
            Group::Fpu => "fpu",
            Group::Cover => "cover",
        }
    }
    pub fn parse(s: &str) -> Result<Group> {
        Group::ALL
            .into_iter()
            .find(|g| g.name() == s)
            .ok_or_else(|| anyhow!("unknown group `{s}` (one of: port, inside, fpu, cover)"))
    }
}

/// The harness top a property lives in.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Harness {
    Port,
    Noise,
    /// Two copies whose inputs differ while they compute (the overlapped load).
    Overlap,
    Fpu,
    /// The stream top, every lane's core abstracted (`stream.rs`).
    Stream,
}

impl Harness {
    pub fn top(self) -> &'static str {
        match self {
            Harness::Port => "formal_port",
            Harness::Noise => "formal_noise",
            Harness::Overlap => "formal_overlap",
            Harness::Fpu => "formal_fpu",
            Harness::Stream => "formal_stream",
        }
    }
    /// What the FPU is in this harness.
    pub fn fpu(self) -> &'static str {
        match self {
            Harness::Port => "abstract model (free values, real timing)",
            Harness::Noise => "abstract model, two copies sharing the free values",
            Harness::Overlap => "abstract model, two copies sharing the free values",
            Harness::Fpu => "real FPU (not cut)",
            Harness::Stream => "every lane's core cut: an abstract core of SPEC §3's protocol (any latency, a result made of the request's tags)",
        }
    }
}

/// One property or cover.
#[derive(Clone, Debug)]
pub struct Prop {
    /// The label in `formal_harness.sv`.
    pub name: String,
    pub group: Group,
    pub harness: Harness,
    pub cover: bool,
    pub statement: String,
}

/// One planted bug: the property it must make fail, what it does, and the
/// edit.
pub struct Mutant {
    pub prop: &'static str,
    pub what: &'static str,
    pub edit: fn(&mut Design) -> Result<()>,
}

/// Replaces the one occurrence of `from` inside module `module` of `d`'s
/// Verilog by `to`.
pub(super) fn edit_module(d: &mut Design, module: &str, from: &str, to: &str) -> Result<()> {
    let head = format!("module {module}(");
    let start = d.verilog.find(&head).ok_or_else(|| anyhow!("no module {module}"))?;
    let end = start
        + d.verilog[start..].find(&format!("endmodule // {module}\n")).ok_or_else(|| anyhow!("module {module} not closed"))?;
    let body = &d.verilog[start..end];
    match body.matches(from).count() {
        1 => {}
        n => bail!("module {module}: `{}` occurs {n} times, not once", from.trim()),
    }
    let new = body.replacen(from, to, 1);
    d.verilog.replace_range(start..end, &new);
    Ok(())
}
