//! Trace replay: every counterexample and cover witness ABC finds is
//! turned into an AIGER witness ([`cex_to_aiw`]), replayed by Yosys' `sim`
//! into a VCD (checked to make its property fail), and given a GTKWave save
//! file opening it on the design's ports.
use super::design::Harness;
use super::exec::{rel, run_tool, write};
use super::report::PropResult;
use anyhow::{bail, Result};
use std::fmt::Write as _;
use std::path::Path;

impl Harness {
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
            Harness::Noise | Harness::Overlap => {
                let mut v = acc("dut_a.");
                v.extend(acc("dut_b.").into_iter().skip(2));
                v
            }
            Harness::Fpu => ["fpu.clk", "fpu.rst", "fpu.start_i", "fpu.op_i[2:0]", "fpu.a_i[31:0]", "fpu.b_i[31:0]", "fpu.ready_o", "fpu.result_o[31:0]", "fpu.flags_o[4:0]", "m_ready"]
                .map(String::from)
                .to_vec(),
            Harness::Stream => ["dut.clk", "dut.rst", "dut.s_axis_tvalid", "dut.s_axis_tready", "first_word[31:0]", "dut.m_axis_tvalid", "dut.m_axis_tready", "dut.m_axis_tdata[63:0]"]
                .map(String::from)
                .to_vec(),
        }
    }
}

/// ABC's `write_cex -a` (initial latch line, one input line per frame) as
/// the AIGER witness Yosys' `sim -r` reads.
pub(super) fn cex_to_aiw(cex: &str) -> String {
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

/// Replays the traces of harness `h` (`results[i]` for each `i` of `traced`)
/// into `DIR/traces/<property>.vcd` with one Yosys run in `work`, checks each
/// makes its property fail, and writes its GTKWave file beside it.
pub(super) fn replay_traces(
    out: &Path,
    work: &Path,
    h: Harness,
    results: &mut [PropResult],
    traced: &[usize],
    commands: &mut Vec<String>,
    progress: &dyn Fn(&str),
) -> Result<()> {
    let traces = out.join("traces");
    if !traced.is_empty() {
        let mut ys = format!("read_rtlil {}.il\n", h.top());
        for &i in traced {
            let n = &results[i].prop.name;
            writeln!(ys, "log {REPLAY_MARK}{n}\nsim -clock clk -r {n}.aiw -map {n}.aim -vcd ../../traces/{n}.vcd").unwrap();
        }
        write(&work.join("traces.ys"), &ys)?;
        let argv: Vec<String> = ["yosys", "-q", "-l", "traces.log", "traces.ys"].map(String::from).to_vec();
        run_tool(work, &argv, &work.join("traces.stdout"))?;
        commands.push(format!("(cd {} && {})", rel(out, work), argv.join(" ")));
        let log = std::fs::read_to_string(work.join("traces.log")).unwrap_or_default();
        for &i in traced {
            // The trace fails the property, or (a model with helpers) one of
            // them: the simulation says which.
            let r = &mut results[i];
            let n = &r.prop.name;
            let failed = std::iter::once(n).chain(r.helpers.iter()).find(|x| replay_fails(&log, h.top(), x));
            let Some(failed) = failed else {
                bail!(
                    "the trace ABC found for {n} does not make Yosys' simulation fail {n}{} (see {}): a flow error",
                    r.helpers.iter().map(|x| format!(" or {x}")).collect::<String>(),
                    work.join("traces.log").display()
                );
            };
            if !r.prop.cover {
                r.failed = Some(failed.clone());
            }
        }
        for &i in traced {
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
    Ok(())
}
