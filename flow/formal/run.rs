//! The runner: writes the design and its harness, has Yosys make one AIGER
//! model per property, and has ABC prove each assertion (PDR, then BMC if
//! PDR gives up) and search each cover (BMC); traces go to [`super::replay`].
use super::catalogue::{helpers, properties};
use super::design::{Design, Group, Harness, Prop};
use super::exec::{rel, require_tools, run_tool, write};
use super::harness;
use super::replay::{self, cex_to_aiw};
use super::stream_props::prover;
use super::report::{markdown, to_json, HarnessRun, Outcome, PropResult, Report};
use anyhow::{bail, Context, Result};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
    /// Search every assertion with BMC first (to `depth`), PDR only if BMC
    /// finds no counterexample: for planted bugs, whose counterexample is
    /// what is wanted.
    pub bmc_first: bool,
    /// Prove each property together with its helper assertions
    /// ([`helpers`]): the models PDR proves fastest. Off, a model holds its
    /// property alone: what a planted bug is run on (helpers are asserted,
    /// never assumed, so the property is the same; they only lengthen the
    /// search for its counterexample).
    pub helpers: bool,
}

/// The Yosys script that turns harness `h` into one AIGER model per property.
fn prep_script(d: &Design, h: Harness, props: &[&Prop], with_helpers: bool) -> String {
    let top = &d.top;
    let cut = harness::cut_name(d);
    // The stream's cut is the whole design with its lanes' cores replaced.
    let design_files = if d.stream.is_some() { format!("../../rtl/{cut}.v") } else { format!("../../rtl/{top}.v ../../rtl/{cut}.v") };
    // The coded ROM's hold counter, for the helper `h_lockstep`.
    let hold = if h == Harness::Port && d.stream.is_none() && d.coded {
        "# the helper h_lockstep reads the ROM's hold counter\nconnect -set ucode_hold dut.ucode.hold_q\n"
    } else {
        ""
    };
    let mut s = format!(
        "# raytri formal: harness {ht} -> one AIGER model per property\n\
         read_verilog -formal -sv -DRAYTRI_COVER_AS_BAD {design_files} ../../rtl/formal_harness.sv\n\
         hierarchy -check -top {ht}\n\
         proc\n\
         # the design's registers start from any value (only rst initialises them)\n\
         setattr -unset init {top}*/w:* {cut}/w:*\n\
         flatten\n\
         {hold}\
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
    );
    for p in props {
        // The property with its helpers: the model PDR proves (a trace's
        // replay tells which of them it fails).
        let hs = if with_helpers { helpers(d, p) } else { vec![] };
        let keep: String = hs.iter().map(|x| format!(" c:{} %u", x.name)).collect();
        writeln!(
            s,
            "design -load base\nchformal -assert -remove t:$assert c:{n}{keep} %d\nopt_clean\nwrite_aiger -zinit -map {n}.aim {n}.aig",
            n = p.name
        )
        .unwrap();
    }
    s
}

/// `aig M I L O A B …`: latches, AND gates, and the properties (outputs and
/// bad-state properties) of an AIGER file.
fn aiger_size(path: &Path) -> (u64, u64, u64) {
    let mut head = String::new();
    if let Ok(b) = std::fs::read(path) {
        head = String::from_utf8_lossy(&b[..b.iter().position(|&c| c == b'\n').unwrap_or(0)]).into_owned();
    }
    let f: Vec<u64> = head.split_whitespace().skip(1).filter_map(|x| x.parse().ok()).collect();
    let at = |i: usize| f.get(i).copied().unwrap_or(0);
    (at(2), at(4), at(3) + at(5))
}

/// ABC's verdict in its output: Some(frame) for "asserted in frame N",
/// `proved` for PDR's proof.
struct AbcVerdict {
    proved: bool,
    frame: Option<u32>,
    bmc_frames: Option<u32>,
}

fn parse_abc(text: &str) -> AbcVerdict {
    // PDR's word, and `dprove`'s (its miter is the property's bad state).
    let proved = text.contains("Property proved") || text.contains("Networks are equivalent");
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
    write(&rtl.join(format!("{}.v", harness::cut_name(d))), &harness::cut_top(d)?)?;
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
        write(&work.join("prep.ys"), &prep_script(d, h, &props, opts.helpers))?;
        progress(&format!("{}: yosys: {} model(s)", h.top(), props.len()));
        let argv: Vec<String> = ["yosys", "-q", "-l", "prep.log", "prep.ys"].map(String::from).to_vec();
        let (secs, _) = run_tool(&work, &argv, &work.join("prep.stdout"))?;
        let mut commands = vec![format!("(cd {} && {})", rel(out, &work), argv.join(" "))];
        let mut traced = vec![];
        for p in props {
            let r = prove(opts, &work, p, &mut commands)?;
            progress(&format!("{}: {} ({}, {:.2} s)", p.name, r.outcome_text(), r.engine_text(), r.seconds));
            if r.vcd.is_some() {
                traced.push(results.len());
            }
            results.push(r);
        }
        // Replay every trace of this harness into a VCD (one Yosys run).
        replay::replay_traces(out, &work, h, &mut results, &traced, &mut commands, progress)?;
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
    let hs = if opts.helpers { helpers(&opts.design, p) } else { vec![] };
    let (latches, ands, checked) = aiger_size(&work.join(format!("{n}.aig")));
    // The model was cut for this one property (and its helpers): it must hold
    // exactly them (a label lost from the harness would leave a model that
    // checks nothing, or less than it says).
    let want = 1 + hs.len() as u64;
    if checked != want {
        let labels: Vec<&str> = std::iter::once(n.as_str()).chain(hs.iter().map(|x| x.name)).collect();
        bail!(
            "{n}: its model {}/{n}.aig checks {checked} properties, not {want}: are the labels {labels:?} still in formal_harness.sv?",
            rel(&opts.out, work)
        );
    }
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
    } else if opts.bmc_first {
        let (s, v) = abc(bmc, &format!("{n}.bmc.log"))?;
        match v.frame {
            Some(f) => ("abc bmc3".to_string(), Outcome::Failed { cycles: f + 1 }, s),
            None => ("abc bmc3".to_string(), Outcome::Bounded { depth: v.bmc_frames.unwrap_or(opts.depth) }, s),
        }
    } else {
        // The prover: PDR, or the harness' own (the stream top's: `stream_props::prover`).
        let (name, script) = match p.harness {
            Harness::Stream => prover(n),
            _ => ("pdr", "pdr -T {T}"),
        };
        let script = script.replace("{T}", &opts.pdr_timeout.to_string());
        let (s, v) = abc(format!("read_aiger {n}.aig; {script}; write_cex -a {cex}"), &format!("{n}.{name}.log"))?;
        if v.proved {
            (format!("abc {name}"), Outcome::Proved, s)
        } else if let Some(f) = v.frame {
            (format!("abc {name}"), Outcome::Failed { cycles: f + 1 }, s)
        } else {
            let (s2, b) = abc(bmc, &format!("{n}.bmc.log"))?;
            match b.frame {
                Some(f) => (format!("abc {name}, bmc3"), Outcome::Failed { cycles: f + 1 }, s + s2),
                None => (
                    format!("abc {name} (undecided), bmc3"),
                    Outcome::Bounded { depth: b.bmc_frames.unwrap_or(opts.depth) },
                    s + s2,
                ),
            }
        }
    };
    // With helpers in the model, a trace fails the property or a helper:
    // the replay of the trace (`replay.rs`) tells which.
    let failed = if let Outcome::Failed { .. } = outcome { Some(n.clone()) } else { None };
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
        helpers: hs.iter().map(|x| x.name.to_string()).collect(),
        failed,
    })
}
