//! `raytri formal`: proofs of the accelerator's protocol (SPEC §3), its
//! sequencer, and the FPU's handshake (SPEC §4), for every input sequence.
//!
//! The flow, per harness top of `harness.rs` (`formal_port`, `formal_noise`,
//! `formal_fpu`):
//!
//! 1. Yosys 0.23 reads the emitted Verilog, the cut accelerator and the
//!    harness with `read_verilog -formal -sv` (immediate assertions become
//!    `$assert` cells named by their labels), removes the design's `initial`
//!    values (`setattr -unset init`: any power-up state), flattens, maps to an
//!    AIG and writes one AIGER model per property (`chformal -remove` keeps
//!    only that property; `write_aiger -zinit`);
//! 2. ABC (`yosys-abc`, shipped with Debian's yosys) proves each assertion
//!    with `pdr` (IC3: an unbounded proof, no solver to install). If PDR
//!    gives up within the time limit, `bmc3` checks it to `--depth` cycles
//!    and the report says "bounded". Each cover (written as the assertion of
//!    its negation) is searched with `bmc3` to `--depth` cycles;
//! 3. every counterexample (failed assertion) and every cover witness is
//!    replayed by Yosys' `sim` into a VCD, with a GTKWave save file opening
//!    it on the design's ports.
//!
//! Why PDR: it needs nothing beyond what `test.sh` already installs (Debian's
//! yosys package carries `yosys-abc`), it proves properties unbounded
//! without hand-written strengthening invariants (k-induction with
//! `yosys-smtbmc` would need them for the two-copy property and the latency
//! counters), and on these models it takes well under a second per property.
pub mod harness;

use raytri_golden::cycle;
use raytri_golden::model::Exit;
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// One exit of the algorithm, as the properties and covers see it.
#[derive(Clone, Debug)]
pub struct ExitSpec {
    /// Short name (`parallel`, `u`, `v`, `t`, `hit`), used in cover names.
    pub name: &'static str,
    /// SPEC §2's condition.
    pub what: &'static str,
    /// Cycles from the start strobe to `done_o` (the golden cycle model).
    pub latency: u32,
    /// The hit (`collision_o = 1`); every other exit is a miss.
    pub hit: bool,
}

/// Everything the harness needs to know about one design. The default
/// design's comes from the code that defines it; a generator configuration
/// (`--config`, later) builds another.
#[derive(Clone, Debug)]
pub struct Design {
    /// Configuration name, for the report.
    pub name: String,
    /// The accelerator's self-contained Verilog (as `raytri verilog` writes it).
    pub verilog: String,
    /// Its top module.
    pub top: String,
    /// Exit latencies, from the golden cycle model (`golden/cycle.rs`).
    pub exits: Vec<ExitSpec>,
    /// Microcode steps (`pc` runs 1‥steps−1 in `Run`), from the schedule.
    pub steps: usize,
    /// Per step: does it use an FPU result (write it, test it, forward it)?
    pub consumes: Vec<bool>,
    /// FPU latency per `op_i` code, and the division interval (`rtl/fpu`).
    pub fpu_latency: [u32; 8],
    pub div_interval: u32,
    /// Words per transaction (SPEC §3).
    pub words: u32,
}

impl Design {
    /// The default design: its Verilog, the schedule it runs, the cycle model.
    pub fn default_design() -> Design {
        use raytri_rtl::accel::schedule::Operand;
        let (s, _) = raytri_rtl::accel::default_schedule();
        let consumes = s
            .steps
            .iter()
            .map(|st| {
                st.write.is_some()
                    || st.check.is_some()
                    || st.issue.as_ref().is_some_and(|i| i.a == Operand::Forward || i.b == Operand::Forward)
            })
            .collect();
        let exits = [
            (Exit::Parallel, "parallel", "a in (-eps, eps)"),
            (Exit::U, "u", "u < 0 or u > 1"),
            (Exit::V, "v", "v < 0 or u + v > 1"),
            (Exit::T, "t", "t > eps false"),
            (Exit::Hit, "hit", "hit"),
        ]
        .into_iter()
        .map(|(e, name, what)| ExitSpec { name, what, latency: cycle::latency(&raytri_spec::config::DEFAULT, e), hit: e == Exit::Hit })
        .collect();
        Design {
            name: "default".into(),
            verilog: raytri_rtl::emit::accelerator_verilog(),
            top: "ray_triangle_intersection".into(),
            exits,
            steps: s.steps.len(),
            consumes,
            fpu_latency: raytri_spec::config::DEFAULT.fpu.latencies(),
            div_interval: raytri_spec::config::DEFAULT.fpu.div_interval(),
            words: cycle::LOAD_CYCLES - 1,
        }
    }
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
    Fpu,
}

impl Harness {
    pub fn top(self) -> &'static str {
        match self {
            Harness::Port => "formal_port",
            Harness::Noise => "formal_noise",
            Harness::Fpu => "formal_fpu",
        }
    }
    /// What the FPU is in this harness.
    pub fn fpu(self) -> &'static str {
        match self {
            Harness::Port => "abstract model (free values, real timing)",
            Harness::Noise => "abstract model, two copies sharing the free values",
            Harness::Fpu => "real FPU (not cut)",
        }
    }
    /// The design's ports in the flattened trace, for the GTKWave file.
    fn wave_signals(self) -> Vec<String> {
        let acc = |p: &str| {
            ["clk", "rst", "data_av_i", "data_i[31:0]", "done_o", "collision_o", "data_o[31:0]"]
                .iter()
                .map(|s| format!("{p}{s}"))
                .collect::<Vec<_>>()
        };
        match self {
            Harness::Port => {
                let mut v = acc("dut.");
                v.extend(["dut.state_o[1:0]", "dut.pc_o[6:0]", "dut.fpu_start_o", "dut.fpu_ready_i"].map(String::from));
                v
            }
            Harness::Noise => {
                let mut v = acc("dut_a.");
                v.extend(acc("dut_b.").into_iter().skip(2));
                v
            }
            Harness::Fpu => ["fpu.clk", "fpu.rst", "fpu.start_i", "fpu.op_i[2:0]", "fpu.a_i[31:0]", "fpu.b_i[31:0]", "fpu.ready_o", "fpu.result_o[31:0]", "fpu.flags_o[4:0]", "m_ready"]
                .map(String::from)
                .to_vec(),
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

/// Every property and cover of `d`, in report order.
pub fn properties(d: &Design) -> Vec<Prop> {
    let lat: Vec<String> = d.exits.iter().map(|e| format!("{} {}", e.name, e.latency)).collect();
    let mut v = vec![];
    let mut add = |name: &str, group, harness, cover, statement: String| {
        v.push(Prop { name: name.into(), group, harness, cover, statement })
    };
    use Group::*;
    add("p_done_pulse", Port, Harness::Port, false, "`done_o` is never high two cycles in a row".into());
    add("p_reset_outputs", Port, Harness::Port, false, "the cycle after `rst`, `done_o`, `collision_o` and `data_o` are 0".into());
    add(
        "p_done_after_load",
        Port,
        Harness::Port,
        false,
        format!("`done_o` rises only after {} words and a start strobe since the last reset or `done_o`", d.words),
    );
    add(
        "p_noise_ignored",
        Port,
        Harness::Noise,
        false,
        "`data_av_i`/`data_i` where SPEC §3 ignores them change nothing: two copies with different noise give the same outputs".into(),
    );
    add(
        "p_exit_latency",
        Port,
        Harness::Port,
        false,
        format!(
            "`done_o` comes exactly at an exit latency after the start strobe ({}), a hit only at the hit's, never later",
            lat.join(", ")
        ),
    );
    add("p_result_hold", Port, Harness::Port, false, "`collision_o` and `data_o` change only with `done_o` or after `rst`".into());
    add("p_miss_inf", Port, Harness::Port, false, "on a miss (`done_o`, `collision_o` = 0), `data_o` is `0x7F800000`".into());
    add(
        "i_start_in_run",
        Inside,
        Harness::Port,
        false,
        "the sequencer starts the FPU only in `Run` or on the start strobe (`WaitStart` and `data_av_i`)".into(),
    );
    add("i_one_result_per_cycle", Inside, Harness::Port, false, "no two FPU results are due in the same cycle".into());
    add(
        "i_div_interval",
        Inside,
        Harness::Port,
        false,
        format!("divisions start at least {} cycles apart", d.div_interval),
    );
    add(
        "i_ready_on_consume",
        Inside,
        Harness::Port,
        false,
        "every step that consumes an FPU result (writes, tests or forwards it) finds `ready_o` high".into(),
    );
    add(
        "i_pc_word_range",
        Inside,
        Harness::Port,
        false,
        format!(
            "word counter in 0‥{} and 0 outside `Load`; `pc` in 1‥{} in `Run` and 0 elsewhere",
            d.words - 1,
            d.steps - 1
        ),
    );
    add(
        "u_fpu_latency",
        Fpu,
        Harness::Fpu,
        false,
        format!(
            "the real FPU's `ready_o` comes exactly L cycles after `start_i`, for every op (L = {:?} for op 0‥7), from any power-up state after `rst`, `rst` at any time",
            d.fpu_latency
        ),
    );
    add("u_fpu_reset", Fpu, Harness::Fpu, false, "the cycle after `rst`, the FPU's `ready_o`, `result_o`, `flags_o` are 0".into());
    add(
        "u_fpu_hold",
        Fpu,
        Harness::Fpu,
        false,
        "the real FPU's `result_o`/`flags_o` change only with `ready_o` or after `rst` (as the abstract model's)".into(),
    );
    for e in &d.exits {
        add(
            &format!("c_exit_{}", e.name),
            Cover,
            Harness::Port,
            true,
            format!("the {} exit ({}): `done_o` {} cycles after the strobe, `collision_o` = {}", e.name, e.what, e.latency, e.hit as u8),
        );
    }
    for s in ["Load", "WaitStart", "Run", "Done"] {
        add(&format!("c_reset_in_{}", s.to_lowercase()), Cover, Harness::Port, true, format!("`rst` while the sequencer is in `{s}`"));
    }
    add("c_power_up_run", Cover, Harness::Port, true, "power-up in `Run` (the design's registers start from any value)".into());
    add("c_noise_done", Cover, Harness::Noise, true, "the two copies get different noise while computing and finish a transaction".into());
    add("c_fpu_div_ready", Cover, Harness::Fpu, true, "a division's result comes out of the real FPU".into());
    add("c_fpu_back_to_back", Cover, Harness::Fpu, true, "the real FPU gives results in two consecutive cycles".into());
    add("c_fpu_reset_in_div", Cover, Harness::Fpu, true, "`rst` while a division is in flight".into());
    v
}

/// What `raytri formal` runs.
#[derive(Clone, Debug)]
pub struct Options {
    pub out: PathBuf,
    pub design: Design,
    /// Empty: every group.
    pub groups: Vec<Group>,
    /// Only these properties (names); empty: every one of `groups`.
    pub props: Vec<String>,
    /// BMC depth (cycles) for covers and for assertions PDR does not decide.
    pub depth: u32,
    /// PDR time limit per property, seconds.
    pub pdr_timeout: u32,
}

/// The result of one property.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// PDR proved it for every cycle.
    Proved,
    /// A counterexample of this many cycles.
    Failed { cycles: u32 },
    /// PDR undecided; BMC found no counterexample in this many cycles.
    Bounded { depth: u32 },
    /// A cover reached in this many cycles.
    Reached { cycles: u32 },
    /// A cover not reached within this many cycles.
    NotReached { depth: u32 },
}

impl Outcome {
    /// Proved, or a cover reached.
    pub fn ok(&self) -> bool {
        matches!(self, Outcome::Proved | Outcome::Reached { .. })
    }
    pub fn text(&self) -> String {
        match self {
            Outcome::Proved => "proved (unbounded)".into(),
            Outcome::Failed { cycles } => format!("FAILED (counterexample, {cycles} cycles)"),
            Outcome::Bounded { depth } => format!("bounded to depth {depth} (not proved)"),
            Outcome::Reached { cycles } => format!("reached in {cycles} cycles"),
            Outcome::NotReached { depth } => format!("NOT reached within {depth} cycles"),
        }
    }
    fn key(&self) -> &'static str {
        match self {
            Outcome::Proved => "proved",
            Outcome::Failed { .. } => "failed",
            Outcome::Bounded { .. } => "bounded",
            Outcome::Reached { .. } => "reached",
            Outcome::NotReached { .. } => "not_reached",
        }
    }
}

/// One property's result.
#[derive(Clone, Debug)]
pub struct PropResult {
    pub prop: Prop,
    /// The engine(s) that decided it, e.g. `abc pdr`.
    pub engine: String,
    pub outcome: Outcome,
    /// Wall time of the engine runs, seconds.
    pub seconds: f64,
    /// The trace (counterexample or cover witness) and its GTKWave file.
    pub vcd: Option<PathBuf>,
    pub gtkw: Option<PathBuf>,
    /// AIGER size: latches, AND gates.
    pub latches: u64,
    pub ands: u64,
}

/// Yosys' work on one harness.
#[derive(Clone, Debug)]
pub struct HarnessRun {
    pub harness: Harness,
    pub seconds: f64,
    pub commands: Vec<String>,
}

/// What `raytri formal` found.
#[derive(Clone, Debug)]
pub struct Report {
    pub design: String,
    pub out: PathBuf,
    pub yosys: String,
    pub abc: String,
    pub depth: u32,
    pub pdr_timeout: u32,
    pub harnesses: Vec<HarnessRun>,
    pub results: Vec<PropResult>,
    pub seconds: f64,
}

impl Report {
    /// Every property proved and every cover reached.
    pub fn ok(&self) -> bool {
        self.results.iter().all(|r| r.outcome.ok())
    }
    pub fn get(&self, name: &str) -> Option<&PropResult> {
        self.results.iter().find(|r| r.prop.name == name)
    }
}

fn rel(out: &Path, p: &Path) -> String {
    p.strip_prefix(out).unwrap_or(p).display().to_string()
}

/// A tool's first output line (the tool looked up through [`raytri_tools`],
/// which names the install command when it is missing).
fn version(argv: &[&str]) -> Result<String> {
    let path = raytri_tools::require(argv[0])?;
    let o = Command::new(path)
        .args(&argv[1..])
        .stdin(Stdio::null())
        .output()
        .map_err(|e| anyhow!("cannot run `{}`: {e}", argv.join(" ")))?;
    let text = String::from_utf8_lossy(&o.stdout);
    Ok(text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with("ABC command line"))
        .unwrap_or("(no version printed)")
        .to_string())
}

/// Checks that yosys and yosys-abc run; their versions.
pub fn require_tools() -> Result<(String, String)> {
    Ok((version(&["yosys", "-V"])?, version(&["yosys-abc", "-c", "version"])?))
}

/// Runs `argv` in `dir`, stdout+stderr into `log`; its wall time and output.
fn run_tool(dir: &Path, argv: &[String], log: &Path) -> Result<(f64, String)> {
    let t0 = Instant::now();
    let o = Command::new(&argv[0])
        .args(&argv[1..])
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .with_context(|| format!("cannot run `{}`", argv.join(" ")))?;
    let secs = t0.elapsed().as_secs_f64();
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    std::fs::write(log, &text).with_context(|| format!("cannot write {}", log.display()))?;
    if !o.status.success() {
        let tail: Vec<&str> = text.lines().rev().take(20).collect();
        bail!(
            "`{}` failed ({}) in {}; last lines of {}:\n{}",
            argv.join(" "),
            o.status,
            dir.display(),
            log.display(),
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        );
    }
    Ok((secs, text))
}

fn write(path: &Path, text: &str) -> Result<()> {
    if let Some(p) = path.parent() {
        std::fs::create_dir_all(p).with_context(|| format!("cannot create {}", p.display()))?;
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The Yosys script that turns harness `h` into one AIGER model per property.
fn prep_script(d: &Design, h: Harness, props: &[&Prop]) -> String {
    let top = &d.top;
    let mut s = format!(
        "# raytri formal: harness {ht} -> one AIGER model per property\n\
         read_verilog -formal -sv -DRAYTRI_COVER_AS_BAD ../../rtl/{top}.v ../../rtl/{cut}.v ../../rtl/formal_harness.sv\n\
         hierarchy -check -top {ht}\n\
         proc\n\
         # the design's registers start from any value (only rst initialises them)\n\
         setattr -unset init {top}*/w:* {cut}/w:*\n\
         flatten\n\
         opt_clean\n\
         memory -nomap\n\
         memory_map\n\
         opt -nodffe -nosdff\n\
         setundef -undriven -anyseq\n\
         async2sync\n\
         dffunmap\n\
         techmap\n\
         opt -fast -nodffe -nosdff\n\
         abc -g AND\n\
         opt_clean\n\
         write_rtlil {ht}.il\n\
         design -save base\n",
        ht = h.top(),
        cut = harness::CUT_TOP,
    );
    for p in props {
        writeln!(
            s,
            "design -load base\nchformal -assert -remove t:$assert c:{n} %d\nopt_clean\nwrite_aiger -zinit -map {n}.aim {n}.aig",
            n = p.name
        )
        .unwrap();
    }
    s
}

/// `aig M I L O A ...`: latches and AND gates of an AIGER file.
fn aiger_size(path: &Path) -> (u64, u64) {
    let mut head = String::new();
    if let Ok(b) = std::fs::read(path) {
        head = String::from_utf8_lossy(&b[..b.iter().position(|&c| c == b'\n').unwrap_or(0)]).into_owned();
    }
    let f: Vec<u64> = head.split_whitespace().skip(1).filter_map(|x| x.parse().ok()).collect();
    (f.get(2).copied().unwrap_or(0), f.get(4).copied().unwrap_or(0))
}

/// ABC's verdict in its output: Some(frame) for "asserted in frame N",
/// `proved` for PDR's proof.
struct AbcVerdict {
    proved: bool,
    frame: Option<u32>,
    bmc_frames: Option<u32>,
}

fn parse_abc(text: &str) -> AbcVerdict {
    let proved = text.contains("Property proved");
    let frame = text.lines().find_map(|l| {
        let i = l.find("was asserted in frame ")?;
        l[i + 22..].trim_end_matches(|c: char| !c.is_ascii_digit()).split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()
    });
    let bmc_frames = text.lines().find_map(|l| {
        let i = l.find("No output asserted in ")?;
        l[i + 22..].split_whitespace().next()?.parse().ok()
    });
    AbcVerdict { proved, frame, bmc_frames }
}

/// ABC's `write_cex -a` (initial latch line, one input line per frame) as
/// the AIGER witness Yosys' `sim -r` reads.
fn cex_to_aiw(cex: &str) -> String {
    let mut s = String::from("1\nb0\n");
    for l in cex.lines().map(str::trim).filter(|l| !l.is_empty()) {
        s.push_str(l);
        s.push('\n');
    }
    s.push_str(".\n");
    s
}

/// Marks the start of each replay in `traces.log`.
const REPLAY_MARK: &str = "raytri-replay: ";

/// Whether the replay of `name`'s trace in `log` (Yosys `sim` output) ends
/// with `name` failing: the trace really is a counterexample (or, for a
/// cover, a witness).
fn replay_fails(log: &str, top: &str, name: &str) -> bool {
    let mark = format!("{REPLAY_MARK}{name}\n");
    let Some(at) = log.find(&mark) else { return false };
    let part = &log[at + mark.len()..];
    let part = &part[..part.find(REPLAY_MARK).unwrap_or(part.len())];
    part.contains(&format!("Assert {top}.{name} ("))
}

/// A GTKWave save file opening `vcd` (a name in the same directory) on `signals`.
fn gtkw(vcd: &str, top: &str, signals: &[String]) -> String {
    let mut s = format!("[*] raytri formal: open with `gtkwave {}` from this directory\n[dumpfile] \"{vcd}\"\n[timestart] 0\n", vcd.replace(".vcd", ".gtkw"));
    for sig in signals {
        let fmt = if sig.contains('[') { "@22" } else { "@28" };
        writeln!(s, "{fmt}\n{top}.{sig}").unwrap();
    }
    s
}

/// Runs the flow: writes `opts.out`, returns the report (also written as
/// `report.md` and `report.json`). `progress` gets one line per step.
pub fn run(opts: &Options, invocation: &str, progress: &dyn Fn(&str)) -> Result<Report> {
    let t_all = Instant::now();
    let (yosys, abc) = require_tools()?;
    let d = &opts.design;
    let out = &opts.out;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let rtl = out.join("rtl");
    write(&rtl.join(format!("{}.v", d.top)), &d.verilog)?;
    write(&rtl.join(format!("{}.v", harness::CUT_TOP)), &harness::cut_top(d)?)?;
    write(&rtl.join("formal_harness.sv"), &harness::harness_sv(d)?)?;
    let traces = out.join("traces");
    std::fs::create_dir_all(&traces)?;

    let all = properties(d);
    for n in &opts.props {
        if !all.iter().any(|p| &p.name == n) {
            let names: Vec<&str> = all.iter().map(|p| p.name.as_str()).collect();
            bail!("unknown property `{n}` (one of: {})", names.join(", "));
        }
    }
    let selected: Vec<&Prop> = all
        .iter()
        .filter(|p| opts.groups.is_empty() || opts.groups.contains(&p.group))
        .filter(|p| opts.props.is_empty() || opts.props.contains(&p.name))
        .collect();
    if selected.is_empty() {
        bail!("no property selected (--group and --prop leave none)");
    }
    let mut harnesses: Vec<Harness> = selected.iter().map(|p| p.harness).collect();
    harnesses.sort();
    harnesses.dedup();

    let mut runs = vec![];
    let mut results = vec![];
    for h in harnesses {
        let props: Vec<&Prop> = selected.iter().copied().filter(|p| p.harness == h).collect();
        let work = out.join("work").join(h.top());
        std::fs::create_dir_all(&work)?;
        write(&work.join("prep.ys"), &prep_script(d, h, &props))?;
        progress(&format!("{}: yosys: {} model(s)", h.top(), props.len()));
        let argv: Vec<String> = ["yosys", "-q", "-l", "prep.log", "prep.ys"].map(String::from).to_vec();
        let (secs, _) = run_tool(&work, &argv, &work.join("prep.stdout"))?;
        let mut commands = vec![format!("(cd {} && {})", rel(out, &work), argv.join(" "))];
        let mut traced = vec![];
        for p in props {
            let r = prove(opts, &work, p, &mut commands)?;
            progress(&format!("{}: {} ({}, {:.2} s)", p.name, r.outcome.text(), r.engine, r.seconds));
            if r.vcd.is_some() {
                traced.push(results.len());
            }
            results.push(r);
        }
        // Replay every trace of this harness into a VCD (one Yosys run).
        if !traced.is_empty() {
            let mut ys = format!("read_rtlil {}.il\n", h.top());
            for &i in &traced {
                let n = &results[i].prop.name;
                writeln!(ys, "log {REPLAY_MARK}{n}\nsim -clock clk -r {n}.aiw -map {n}.aim -vcd ../../traces/{n}.vcd").unwrap();
            }
            write(&work.join("traces.ys"), &ys)?;
            let argv: Vec<String> = ["yosys", "-q", "-l", "traces.log", "traces.ys"].map(String::from).to_vec();
            run_tool(&work, &argv, &work.join("traces.stdout"))?;
            commands.push(format!("(cd {} && {})", rel(out, &work), argv.join(" ")));
            let log = std::fs::read_to_string(work.join("traces.log")).unwrap_or_default();
            for &i in &traced {
                let n = &results[i].prop.name;
                if !replay_fails(&log, h.top(), n) {
                    bail!(
                        "the trace ABC found for {n} does not make Yosys' simulation fail {n} (see {}): a flow error",
                        work.join("traces.log").display()
                    );
                }
            }
            for &i in &traced {
                let r = &mut results[i];
                let n = r.prop.name.clone();
                let vcd = traces.join(format!("{n}.vcd"));
                if !vcd.exists() {
                    bail!("yosys sim wrote no {} (see {})", vcd.display(), work.join("traces.log").display());
                }
                let g = traces.join(format!("{n}.gtkw"));
                write(&g, &gtkw(&format!("{n}.vcd"), h.top(), &h.wave_signals()))?;
                r.vcd = Some(vcd);
                r.gtkw = Some(g);
                if !r.prop.cover {
                    progress(&format!(
                        "{n}: counterexample trace {} (gtkwave {})",
                        r.vcd.as_ref().unwrap().display(),
                        r.gtkw.as_ref().unwrap().display()
                    ));
                }
            }
        }
        runs.push(HarnessRun { harness: h, seconds: secs, commands });
    }
    let report = Report {
        design: d.name.clone(),
        out: out.clone(),
        yosys,
        abc,
        depth: opts.depth,
        pdr_timeout: opts.pdr_timeout,
        harnesses: runs,
        results,
        seconds: t_all.elapsed().as_secs_f64(),
    };
    write(&out.join("report.md"), &markdown(&report, invocation))?;
    write(&out.join("report.json"), &(serde_json::to_string_pretty(&to_json(&report, invocation))? + "\n"))?;
    Ok(report)
}

/// Runs the engines on one property's model in `work`.
fn prove(opts: &Options, work: &Path, p: &Prop, commands: &mut Vec<String>) -> Result<PropResult> {
    let n = &p.name;
    let (latches, ands) = aiger_size(&work.join(format!("{n}.aig")));
    let out = &opts.out;
    let mut abc = |script: String, log: &str| -> Result<(f64, AbcVerdict)> {
        let argv = vec!["yosys-abc".to_string(), "-c".to_string(), script];
        let (secs, text) = run_tool(work, &argv, &work.join(log))?;
        commands.push(format!("(cd {} && yosys-abc -c \"{}\")", rel(out, work), argv[2]));
        Ok((secs, parse_abc(&text)))
    };
    let cex = format!("{n}.cex");
    let bmc = format!("read_aiger {n}.aig; bmc3 -F {} ; write_cex -a {cex}", opts.depth);
    let (engine, outcome, seconds) = if p.cover {
        let (s, v) = abc(bmc, &format!("{n}.bmc.log"))?;
        match v.frame {
            Some(f) => ("abc bmc3".to_string(), Outcome::Reached { cycles: f + 1 }, s),
            None => ("abc bmc3".to_string(), Outcome::NotReached { depth: v.bmc_frames.unwrap_or(opts.depth) }, s),
        }
    } else {
        let (s, v) = abc(format!("read_aiger {n}.aig; pdr -T {}; write_cex -a {cex}", opts.pdr_timeout), &format!("{n}.pdr.log"))?;
        if v.proved {
            ("abc pdr".to_string(), Outcome::Proved, s)
        } else if let Some(f) = v.frame {
            ("abc pdr".to_string(), Outcome::Failed { cycles: f + 1 }, s)
        } else {
            let (s2, b) = abc(bmc, &format!("{n}.bmc.log"))?;
            match b.frame {
                Some(f) => ("abc pdr, bmc3".to_string(), Outcome::Failed { cycles: f + 1 }, s + s2),
                None => (
                    "abc pdr (undecided), bmc3".to_string(),
                    Outcome::Bounded { depth: b.bmc_frames.unwrap_or(opts.depth) },
                    s + s2,
                ),
            }
        }
    };
    let has_trace = matches!(outcome, Outcome::Failed { .. } | Outcome::Reached { .. });
    if has_trace {
        let text = std::fs::read_to_string(work.join(&cex))
            .with_context(|| format!("ABC reported a trace for {n} but wrote no {cex}"))?;
        write(&work.join(format!("{n}.aiw")), &cex_to_aiw(&text))?;
    }
    Ok(PropResult {
        prop: p.clone(),
        engine,
        outcome,
        seconds,
        vcd: if has_trace { Some(PathBuf::new()) } else { None },
        gtkw: None,
        latches,
        ands,
    })
}

/// The report as Markdown.
pub fn markdown(r: &Report, invocation: &str) -> String {
    let mut s = format!(
        "# Formal verification: design `{}`\n\n\
         Made by `{invocation}` in {:.1} s. Tools: {}; {} (`yosys-abc`). PDR time limit {} s per property; \
         BMC depth {} cycles (covers, and assertions PDR leaves undecided).\n\n\
         Every harness drives `rst` in its first cycle and leaves it free afterwards; the design's registers \
         start from any value. Models: `rtl/formal_harness.sv` (harness tops `formal_port`, `formal_noise`, \
         `formal_fpu`), `rtl/rti_cut.v` (the accelerator with its FPU on ports); scripts and logs: `work/`.\n\n",
        r.design, r.seconds, r.yosys, r.abc, r.pdr_timeout, r.depth
    );
    s.push_str("| property | group | statement | FPU | engine | result | time | AIG latches / ANDs | trace |\n|---|---|---|---|---|---|---:|---:|---|\n");
    for x in &r.results {
        let trace = x.vcd.as_ref().map(|p| format!("`{}`", rel(&r.out, p))).unwrap_or_else(|| "–".into());
        writeln!(
            s,
            "| `{}` | {} | {} | {} | {} | {} | {:.2} s | {} / {} | {} |",
            x.prop.name,
            x.prop.group.name(),
            x.prop.statement,
            x.prop.harness.fpu(),
            x.engine,
            x.outcome.text(),
            x.seconds,
            x.latches,
            x.ands,
            trace
        )
        .unwrap();
    }
    let ok = r.results.iter().filter(|x| x.outcome.ok()).count();
    writeln!(s, "\n{} of {} proved or reached.\n\n## Commands\n", ok, r.results.len()).unwrap();
    for h in &r.harnesses {
        writeln!(s, "- `{}` (Yosys {:.1} s):", h.harness.top(), h.seconds).unwrap();
        for c in &h.commands {
            writeln!(s, "  - `{c}`").unwrap();
        }
    }
    s
}

/// The report as JSON.
pub fn to_json(r: &Report, invocation: &str) -> Value {
    json!({
        "design": r.design,
        "invocation": invocation,
        "yosys": r.yosys,
        "abc": r.abc,
        "depth": r.depth,
        "pdr_timeout_s": r.pdr_timeout,
        "seconds": r.seconds,
        "ok": r.ok(),
        "harnesses": r.harnesses.iter().map(|h| json!({
            "top": h.harness.top(), "fpu": h.harness.fpu(), "yosys_seconds": h.seconds, "commands": h.commands,
        })).collect::<Vec<_>>(),
        "properties": r.results.iter().map(|x| json!({
            "name": x.prop.name,
            "group": x.prop.group.name(),
            "kind": if x.prop.cover { "cover" } else { "assert" },
            "harness": x.prop.harness.top(),
            "fpu": x.prop.harness.fpu(),
            "statement": x.prop.statement,
            "engine": x.engine,
            "result": x.outcome.key(),
            "result_text": x.outcome.text(),
            "cycles": match x.outcome { Outcome::Failed { cycles } | Outcome::Reached { cycles } => Some(cycles), _ => None },
            "depth": match x.outcome { Outcome::Bounded { depth } | Outcome::NotReached { depth } => Some(depth), _ => None },
            "seconds": x.seconds,
            "aig_latches": x.latches,
            "aig_ands": x.ands,
            "vcd": x.vcd.as_ref().map(|p| rel(&r.out, p)),
            "gtkw": x.gtkw.as_ref().map(|p| rel(&r.out, p)),
        })).collect::<Vec<_>>(),
    })
}
