//! What a run found ([`Report`]: one [`PropResult`] a property, the Yosys
//! work per harness) and its two forms, `report.md` ([`markdown`]) and
//! `report.json` ([`to_json`]).
use super::design::{Harness, Prop};
use super::exec::rel;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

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
    /// The helper assertions proved together with it (in its model).
    pub helpers: Vec<String>,
    /// For a failed property: which assertion the trace fails, the property
    /// itself or (named) a helper of its model.
    pub failed: Option<String>,
}

impl PropResult {
    /// The engine, and the helpers proved with it.
    pub fn engine_text(&self) -> String {
        if self.helpers.is_empty() {
            self.engine.clone()
        } else {
            format!("{}, with helper {}", self.engine, self.helpers.iter().map(|h| format!("`{h}`")).collect::<Vec<_>>().join(", "))
        }
    }
    /// The outcome, and for a failure which assertion failed.
    pub fn outcome_text(&self) -> String {
        match &self.failed {
            Some(f) if f != &self.prop.name => format!("{}: the helper {f} fails", self.outcome.text()),
            _ => self.outcome.text(),
        }
    }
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
            x.engine_text(),
            x.outcome_text(),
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
            "helpers": x.helpers,
            "failed_assertion": x.failed,
            "result": x.outcome.key(),
            "result_text": x.outcome_text(),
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
