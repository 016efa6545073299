//! Simulating a synthesized gate-level netlist: the accelerator mapped onto
//! `synth/cells.lib` (`DIR/<design>/<design>_cells.v`, written by
//! `synth/asic.ys` with `write_verilog -noattr`) with the cell models of
//! `synth/cells.v`, under Icarus, through the request testbench
//! `sim/tb/rti_req_tb.v` (the serial protocol, back to back), with a VCD of
//! every net from which the net toggles of each transaction are counted.
//!
//! Toggle count (a relative figure for dynamic energy): every net driven by
//! a cell output (`Y` of a gate, `Q` of a flip-flop) and every input port
//! except `clk`, each counted once; a toggle is a 0↔1 change of the net's
//! value between two time steps of the zero-delay simulation (so glitches
//! within a step and changes from or to x/z do not count). The clock net is
//! not counted (it toggles twice a cycle in every design). A transaction's
//! toggles are those of its 16 + latency cycles: the 15 load cycles, the
//! start strobe, the computation up to and including the `done_o` cycle.
use raytri_sim::rti_requests;
use raytri_sim::verilog::{self, Bench, Simulator};
use raytri_spec::{Request, Response};
use anyhow::{bail, Context, Result};
use std::collections::HashMap;
use std::path::Path;

/// The testbench top around `rti_req_tb`: dumps the netlist's nets and the
/// testbench's cycle counter to `nets.vcd` in the working directory.
fn wrapper(stuck: Option<&Stuck>) -> String {
    let force = match stuck {
        Some(s) => format!("        force tb.dut.{} = 1'b{};\n", s.path, s.value as u8),
        None => String::new(),
    };
    format!(
        "// explore_tb: rti_req_tb with a VCD of every net of its DUT (raytri explore).\n\
         `timescale 1ns / 1ps\n\
         module explore_tb;\n\
         \x20   rti_req_tb tb ();\n\
         \x20   initial begin\n\
         \x20       $dumpfile(\"nets.vcd\");\n\
         \x20       $dumpvars(0, tb.dut);\n\
         \x20       $dumpvars(0, tb.cycle);\n\
         {force}\
         \x20   end\n\
         endmodule\n"
    )
}

/// A planted fault (for the harness' own tests): the signal at hierarchical
/// path `path` below the DUT (e.g. `_20800_.Q`, a flip-flop's output) held
/// at `value` for the whole run.
#[derive(Clone, Debug)]
pub struct Stuck {
    pub path: String,
    pub value: bool,
}

/// What one netlist run gave.
#[derive(Clone, Debug)]
pub struct Run {
    /// The netlist's answers, in request order (latency measured by the testbench).
    pub responses: Vec<Response>,
    /// Net toggles of each transaction (see the module's doc).
    pub toggles: Vec<u64>,
    /// Nets counted.
    pub nets: usize,
    /// Simulated cycles, the reset cycle included.
    pub cycles: u64,
    /// Wall-clock seconds of the simulation.
    pub seconds: f64,
}

/// The Icarus bench of `netlist` (a flat `ray_triangle_intersection` on
/// the cells of `synth/cells.v`).
pub fn bench(netlist: &str, stuck: Option<&Stuck>) -> Bench {
    Bench {
        name: "explore_tb".into(),
        top: "explore_tb".into(),
        sources: vec![
            ("explore_tb.v".into(), wrapper(stuck)),
            ("rti_req_tb.v".into(), rti_requests::RTI_REQ_TB.into()),
            ("cells.v".into(), raytri_flow::synth::CELLS_V.into()),
            ("ray_triangle_intersection_cells.v".into(), netlist.into()),
        ],
        includes: verilog::includes(&[verilog::TB_FILES_VH, verilog::RTI_DUT_VH]),
        ..Default::default()
    }
}

/// Runs `reqs` through `netlist` under Icarus in `workdir` (left there:
/// requests, responses, and `nets.vcd` if `keep_vcd`), and counts each
/// transaction's toggles.
pub fn run(netlist: &str, reqs: &[Request], workdir: &Path, stuck: Option<&Stuck>, keep_vcd: bool) -> Result<Run> {
    let t0 = std::time::Instant::now();
    let compiled = verilog::build(Simulator::Icarus, &bench(netlist, stuck)).context("building the netlist bench")?;
    std::fs::create_dir_all(workdir).with_context(|| format!("cannot create {}", workdir.display()))?;
    // The bench runs in `workdir` and is given the file names: absolute ones.
    let workdir = &std::fs::canonicalize(workdir).with_context(|| format!("cannot resolve {}", workdir.display()))?;
    let vcd = workdir.join("nets.vcd");
    let _ = std::fs::remove_file(&vcd);
    let responses = rti_requests::run_compiled(&compiled, reqs, workdir, None)?;
    let seconds = t0.elapsed().as_secs_f64();
    let lat: Vec<u32> = responses.iter().map(|r| r.latency).collect();
    let (per_cycle, nets) = toggles_per_cycle(&vcd)?;
    let toggles = per_transaction(&per_cycle, &lat)?;
    if !keep_vcd {
        std::fs::remove_file(&vcd).with_context(|| format!("cannot remove {}", vcd.display()))?;
    }
    Ok(Run { responses, toggles, nets, cycles: per_cycle.len() as u64, seconds })
}

/// Cycles of transaction `k` (0-based) of a back-to-back run: cycle 0 is
/// the reset cycle; each transaction takes 16 + its latency cycles.
pub fn per_transaction(per_cycle: &[u64], latencies: &[u32]) -> Result<Vec<u64>> {
    let load = raytri_golden::cycle::LOAD_CYCLES as usize;
    let mut start = 1usize;
    let mut out = Vec::with_capacity(latencies.len());
    for (k, &l) in latencies.iter().enumerate() {
        let end = start + load + l as usize;
        if end > per_cycle.len() {
            bail!(
                "the VCD ends in cycle {} but transaction {} runs to cycle {}",
                per_cycle.len(),
                k + 1,
                end - 1
            );
        }
        out.push(per_cycle[start..end].iter().sum());
        start = end;
    }
    Ok(out)
}

/// Reads a VCD of `explore_tb`: toggles of the counted nets, per testbench
/// cycle (index = the value of `tb.cycle`), and the number of nets counted.
pub fn toggles_per_cycle(path: &Path) -> Result<(Vec<u64>, usize)> {
    use vcd::{Command, ScopeItem, Value};
    let f = std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let mut p = vcd::Parser::new(std::io::BufReader::with_capacity(1 << 20, f));
    let header = p.parse_header().with_context(|| format!("{}: bad VCD header", path.display()))?;
    // explore_tb > tb > (cycle, dut > (ports, cells > pins)).
    // Icarus writes one `explore_tb > tb` scope per $dumpvars: look in each.
    let cycle_code = header
        .items
        .iter()
        .filter_map(|i| match i {
            ScopeItem::Scope(s) if s.identifier == "explore_tb" => Some(s),
            _ => None,
        })
        .flat_map(|s| s.children.iter())
        .filter_map(|i| match i {
            ScopeItem::Scope(s) if s.identifier == "tb" => s.find_var("cycle"),
            _ => None,
        })
        .next()
        .with_context(|| format!("{}: no variable explore_tb.tb.cycle", path.display()))?
        .code;
    let dut = header
        .find_scope(&["explore_tb", "tb", "dut"])
        .with_context(|| format!("{}: no scope explore_tb.tb.dut", path.display()))?;
    let mut index: HashMap<vcd::IdCode, usize> = HashMap::new();
    let mut widths: Vec<usize> = Vec::new();
    let mut add = |code: vcd::IdCode, size: u32| {
        index.entry(code).or_insert_with(|| {
            widths.push(size as usize);
            widths.len() - 1
        });
    };
    for item in &dut.children {
        match item {
            ScopeItem::Var(v) if matches!(v.reference.as_str(), "rst" | "data_av_i" | "data_i") => add(v.code, v.size),
            ScopeItem::Scope(cell) => {
                for c in &cell.children {
                    if let ScopeItem::Var(v) = c {
                        if v.reference == "Y" || v.reference == "Q" {
                            add(v.code, v.size);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    let nets: usize = widths.iter().sum();
    if nets == 0 {
        bail!("{}: no cell outputs under explore_tb.tb.dut (not a netlist?)", path.display());
    }
    let mut value: Vec<Vec<Value>> = widths.iter().map(|&w| vec![Value::X; w]).collect();
    // Values at the start of the current time step, of the nets changed in it.
    let mut before: HashMap<usize, Vec<Value>> = HashMap::new();
    let mut cycle: usize = 0;
    let mut per_cycle: Vec<u64> = Vec::new();
    let flush = |before: &mut HashMap<usize, Vec<Value>>, value: &Vec<Vec<Value>>, per_cycle: &mut Vec<u64>, cycle: usize| {
        let mut n = 0u64;
        for (i, old) in before.drain() {
            n += old
                .iter()
                .zip(&value[i])
                .filter(|(a, b)| matches!((a, b), (Value::V0, Value::V1) | (Value::V1, Value::V0)))
                .count() as u64;
        }
        if per_cycle.len() <= cycle {
            per_cycle.resize(cycle + 1, 0);
        }
        per_cycle[cycle] += n;
    };
    let set = |i: usize, new: &[Value], value: &mut Vec<Vec<Value>>, before: &mut HashMap<usize, Vec<Value>>| {
        before.entry(i).or_insert_with(|| value[i].clone());
        let w = value[i].len();
        // VCD vectors drop leading bits: extend with 0 (or x/z as given).
        let fill = match new.first() {
            Some(Value::X) => Value::X,
            Some(Value::Z) => Value::Z,
            _ => Value::V0,
        };
        let pad = w.saturating_sub(new.len());
        for b in 0..w {
            value[i][b] = if b < pad { fill } else { new[b - pad] };
        }
    };
    for cmd in p {
        let cmd = cmd.with_context(|| format!("{}: bad VCD", path.display()))?;
        match cmd {
            Command::Timestamp(_) => flush(&mut before, &value, &mut per_cycle, cycle),
            Command::ChangeScalar(code, v) => {
                if let Some(&i) = index.get(&code) {
                    set(i, &[v], &mut value, &mut before);
                }
            }
            Command::ChangeVector(code, v) => {
                if code == cycle_code {
                    let mut c = 0usize;
                    for b in &v {
                        c = (c << 1) | matches!(b, Value::V1) as usize;
                    }
                    cycle = c;
                }
                if let Some(&i) = index.get(&code) {
                    set(i, &v, &mut value, &mut before);
                }
            }
            _ => {}
        }
    }
    flush(&mut before, &value, &mut per_cycle, cycle);
    Ok((per_cycle, nets))
}

/// One disagreement between the netlist and the expected answer.
pub fn mismatches(expected: &[Response], got: &[Response], reqs: &[Request]) -> Vec<String> {
    let mut out = Vec::new();
    if expected.len() != got.len() {
        out.push(format!("{} answers for {} requests", got.len(), expected.len()));
    }
    for (k, (e, g)) in expected.iter().zip(got).enumerate() {
        if e != g {
            let words: Vec<String> = reqs[k].iter().map(|w| format!("{w:08x}")).collect();
            out.push(format!(
                "request {} ({}): expected {} {:08x} {} (golden model, cycle model), netlist gave {} {:08x} {}",
                k + 1,
                words.join(" "),
                e.collision as u8,
                e.data,
                e.latency,
                g.collision as u8,
                g.data,
                g.latency
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transactions_take_load_plus_latency_cycles_after_the_reset_cycle() {
        // cycle 0 (reset) = 100, then 1 toggle per cycle.
        let mut per = vec![100u64];
        per.extend(std::iter::repeat(1).take(16 + 29 + 16 + 65));
        assert_eq!(per_transaction(&per, &[29, 65]).unwrap(), vec![45, 81]);
        assert!(per_transaction(&per, &[29, 66]).is_err());
    }
}
