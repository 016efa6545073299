//! Reading what the tools wrote: the cell library, Yosys `stat`, nextpnr's
//! report, and each design's outputs gathered into a [`DesignReport`].
use super::exec::{read_json, read_text};
use super::report::{design_hash, Block, DesignReport, PnrRun, Product};
use super::target::{Family, Target};
use anyhow::{anyhow, bail, Context, Result};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

// ---------------------------------------------------------------------------
// Parsing what the tools wrote
// ---------------------------------------------------------------------------

/// Cell name → area (NAND2 equivalents) from a Liberty file's `cell(X) { area : A; …`.
pub fn liberty_areas(lib: &str) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    let mut cell: Option<String> = None;
    for line in lib.lines() {
        let l = line.trim();
        if let Some(rest) = l.strip_prefix("cell(").or_else(|| l.strip_prefix("cell (")) {
            cell = rest.split(')').next().map(|s| s.trim().trim_matches('"').to_string());
        } else if let (Some(c), Some(rest)) = (&cell, l.strip_prefix("area")) {
            let v = rest.trim_start_matches([' ', ':']).trim_end_matches(';').trim();
            if let Ok(a) = v.parse::<f64>() {
                out.insert(c.clone(), a);
            }
            cell = None;
        }
    }
    out
}

/// `"\\fpu"` → `"fpu"`.
pub(crate) fn unescape(name: &str) -> String {
    name.trim_start_matches('\\').to_string()
}

/// Module → cell type → count, from `stat -json` (read from `file`, named
/// with the field in every error: a missing or malformed field is an error,
/// never a 0).
pub(crate) fn stat_cells(file: &Path, stat: &Value) -> Result<BTreeMap<String, BTreeMap<String, u64>>> {
    let f = file.display();
    let mods = stat["modules"]
        .as_object()
        .ok_or_else(|| anyhow!("{f}: field `modules` missing or not an object"))?;
    let mut out = BTreeMap::new();
    for (m, v) in mods {
        let mut cells = BTreeMap::new();
        let by = v["num_cells_by_type"]
            .as_object()
            .ok_or_else(|| anyhow!("{f}: field `modules.{m}.num_cells_by_type` missing or not an object"))?;
        for (t, n) in by {
            let n = n
                .as_u64()
                .ok_or_else(|| anyhow!("{f}: field `modules.{m}.num_cells_by_type.{t}` is not a count: {n}"))?;
            cells.insert(unescape(t), n);
        }
        out.insert(unescape(m), cells);
    }
    Ok(out)
}

/// Module → area from `stat -liberty` text (`Chip area for module '\x': A`).
pub(crate) fn stat_areas(text: &str) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    for l in text.lines() {
        let l = l.trim();
        if let Some(rest) = l.strip_prefix("Chip area for module '") {
            if let Some((name, a)) = rest.split_once("':") {
                if let Ok(a) = a.trim().parse::<f64>() {
                    out.insert(unescape(name), a);
                }
            }
        }
    }
    out
}

/// Whether the last `check` of a Yosys log found no problem.
pub(crate) fn last_check_clean(log: &str) -> bool {
    match log.rfind("Executing CHECK pass") {
        Some(i) => log[i..].contains("Found and reported 0 problems."),
        None => false,
    }
}

pub(crate) fn is_latch(cell_type: &str) -> bool {
    let t = cell_type.to_ascii_uppercase();
    t.contains("DLATCH") || t.starts_with("$_SR_") || t == "$SR" || t.contains("LATCH")
}

/// Reads a nextpnr `--report` file of a `family` device. With `period_ns`
/// (the run's `--freq` constraint as a period) the report must hold
/// nextpnr's `--detailed-timing-report`, whose register groups slower than
/// that period become [`PnrRun::over_constraint`].
pub fn parse_pnr(path: &Path, seed: u64, log: &str, family: Family, period_ns: Option<f64>) -> Result<PnrRun> {
    let v = read_json(path)?;
    let fmax = v["fmax"]
        .as_object()
        .ok_or_else(|| anyhow!("{}: no fmax", path.display()))?;
    let (clock, f) = fmax
        .iter()
        .next()
        .ok_or_else(|| anyhow!("{}: nextpnr found no clock", path.display()))?;
    let fmax_mhz = f["achieved"]
        .as_f64()
        .ok_or_else(|| anyhow!("{}: no achieved fmax", path.display()))?;
    let f = path.display();
    let mut utilization = BTreeMap::new();
    let u = v["utilization"]
        .as_object()
        .ok_or_else(|| anyhow!("{f}: field `utilization` missing or not an object"))?;
    for (k, x) in u {
        let count = |field: &str| {
            x[field].as_u64().ok_or_else(|| anyhow!("{f}: field `utilization.{k}.{field}` missing or not a count"))
        };
        utilization.insert(k.clone(), (count("used")?, count("available")?));
    }
    let clk_edge = format!("posedge {clock}");
    let cp = v["critical_paths"]
        .as_array()
        .and_then(|a| {
            a.iter()
                .find(|p| p["from"] == clk_edge.as_str() && p["to"] == clk_edge.as_str())
        })
        .ok_or_else(|| anyhow!("{}: no register-to-register critical path", path.display()))?;
    let steps = cp["path"]
        .as_array()
        .cloned()
        .ok_or_else(|| anyhow!("{f}: field `critical_paths[{clk_edge} → {clk_edge}].path` missing or not a list"))?;
    let mut t = 0.0;
    let mut groups: Vec<(f64, String, usize, String)> = Vec::new();
    let mut path_from = String::new();
    let mut path_to = String::new();
    for (k, st) in steps.iter().enumerate() {
        t += st["delay"]
            .as_f64()
            .ok_or_else(|| anyhow!("{f}: field `delay` of step {k} of the critical path missing or not a number"))?;
        if st["type"] != "routing" {
            continue;
        }
        let net = st["net"]
            .as_str()
            .ok_or_else(|| anyhow!("{f}: field `net` of routing step {k} of the critical path missing or not a string"))?;
        if path_from.is_empty() {
            path_from = net.to_string();
        }
        path_to = net.to_string();
        let kind = hop_kind(family, net, st);
        let sig = condense(net);
        match groups.last_mut() {
            Some(g) if g.1 == sig && g.3 == kind => {
                g.0 = t;
                g.2 += 1;
            }
            _ => groups.push((t, sig, 1, kind.to_string())),
        }
    }
    let over_constraint = match period_ns {
        Some(p) => over_period(&v, &clk_edge, p).with_context(|| format!("{f}: the detailed timing report"))?,
        None => Vec::new(),
    };
    Ok(PnrRun {
        seed,
        fmax_mhz,
        clock: clock.clone(),
        utilization,
        path: groups,
        path_ns: t,
        path_from,
        path_to: condense(&path_to),
        over_constraint,
        log: log.to_string(),
    })
}

/// From nextpnr's `detailed_net_timings` (each net's sinks with their
/// arrival times, launched and captured on `clk_edge`): the endpoint cells,
/// condensed to their register group ([`condense`]), whose worst arrival
/// exceeds `period_ns`, slowest first. An arrival is a number (nextpnr 0.4)
/// or a `[min, max]` pair (later versions): its max counts.
fn over_period(v: &Value, clk_edge: &str, period_ns: f64) -> Result<Vec<(String, f64)>> {
    let nets = v["detailed_net_timings"]
        .as_array()
        .ok_or_else(|| anyhow!("field `detailed_net_timings` missing or not a list (nextpnr run without --detailed-timing-report?)"))?;
    let mut worst: BTreeMap<String, f64> = BTreeMap::new();
    for (k, n) in nets.iter().enumerate() {
        if n["event"] != clk_edge {
            continue;
        }
        let ends = n["endpoints"].as_array().ok_or_else(|| anyhow!("field `endpoints` of net {k} missing or not a list"))?;
        for e in ends.iter().filter(|e| e["event"] == clk_edge) {
            let cell = e["cell"].as_str().ok_or_else(|| anyhow!("field `cell` of an endpoint of net {k} missing"))?;
            let d = &e["delay"];
            let ns = d
                .as_f64()
                .or_else(|| d.as_array().and_then(|a| a.iter().filter_map(Value::as_f64).reduce(f64::max)))
                .ok_or_else(|| anyhow!("field `delay` of endpoint {cell} of net {k} missing or not a number"))?;
            let w = worst.entry(condense(cell)).or_insert(ns);
            *w = w.max(ns);
        }
    }
    let mut over: Vec<(String, f64)> = worst.into_iter().filter(|(_, ns)| *ns > period_ns).collect();
    over.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    Ok(over)
}

/// What a routing hop `st` of the critical path through `net` feeds: a
/// carry chain, a DSP block (ECP5: from or into a MULT18X18D), else a LUT.
fn hop_kind(family: Family, net: &str, st: &Value) -> &'static str {
    let cell = |end: &str| st[end]["cell"].as_str().unwrap_or("").to_string();
    match family {
        Family::Ice40 if net.contains("SB_CARRY") || st["to"]["port"] == "CIN" => "carry",
        Family::Ice40 => "LUT",
        Family::Ecp5 if cell("from").contains("MULT18X18D") || cell("to").contains("MULT18X18D") => "DSP",
        // (Yosys names nets after a driver's inputs, so a net named after a
        // CCU2C may well feed a LUT: the cell it reaches decides.)
        Family::Ecp5 if cell("to").contains("$CCU2_COMB") || st["to"]["port"] == "FCI" => "carry",
        Family::Ecp5 => "LUT",
    }
}

/// `round.mask_SB_LUT4_O_I3[4]` → `round.mask…` (a net Yosys named after
/// one of the inputs of the LUT or carry driving it); `round.sig_i[16]` →
/// `round.sig_i`; the same for ECP5's cells (`miss.q_TRELLIS_FF_Q_1_DI…` →
/// `miss.q…`).
pub fn condense(net: &str) -> String {
    let base = net.split('[').next().unwrap_or(net);
    match [
        "_SB_LUT4", "_SB_CARRY", "_SB_DFF", "_LC", "_TRELLIS_", "_LUT4", "_CCU2C", "_PFUMX", "_L6MUX21", "_MULT18X18D",
        "_DP16KD",
    ]
    .iter()
        .filter_map(|p| base.find(p))
        .min()
    {
        Some(cut) => format!("{}…", &base[..cut]),
        None => base.to_string(),
    }
}

/// `stat -json` file `file` of the folder `dir` ([`stat_cells`]).
fn stat_file(dir: &Path, file: &str) -> Result<BTreeMap<String, BTreeMap<String, u64>>> {
    let p = dir.join(file);
    stat_cells(&p, &read_json(&p)?)
}

/// An empty report of design `name` in folder `dir` on `target`, with the
/// hash of its Verilog there.
pub(crate) fn design_report(dir: &Path, name: &str, target: Target) -> Result<DesignReport> {
    let v = dir.join(format!("{name}.v"));
    let text = std::fs::read_to_string(&v).with_context(|| format!("cannot read {}", v.display()))?;
    Ok(DesignReport { name: name.to_string(), target, verilog_hash: design_hash(&text), ..Default::default() })
}

/// Reads the outputs of the Yosys steps of one design.
pub(crate) fn collect(out: &Path, name: &str, areas: &BTreeMap<String, f64>, target: Target) -> Result<DesignReport> {
    let dir = out.join(name);
    let mut d = design_report(&dir, name, target)?;
    // generic
    let stat = |file: &str| stat_file(&dir, file);
    let g = stat("generic_stat.json")?;
    d.generic_cells = g
        .get(name)
        .cloned()
        .ok_or_else(|| anyhow!("generic_stat.json: no module {name}"))?;
    d.latches = d
        .generic_cells
        .iter()
        .filter(|(t, _)| is_latch(t))
        .map(|(_, n)| n)
        .sum();
    d.latch_messages = read_text(&dir.join("generic.log"))?
        .lines()
        .filter(|l| l.trim_start().starts_with("Latch inferred"))
        .count() as u64;
    // The last CHECK pass of the log is the script's `check -assert`.
    d.check_assert = last_check_clean(&read_text(&dir.join("generic.log"))?);
    // asic
    let a = stat("asic_stat.json")?;
    d.asic_cells = a
        .get(name)
        .cloned()
        .ok_or_else(|| anyhow!("asic_stat.json: no module {name}"))?;
    d.nand2 = *stat_areas(&read_text(&dir.join("asic_stat.txt"))?)
        .get(name)
        .ok_or_else(|| anyhow!("asic_stat.txt: no chip area for {name}"))?;
    d.nand2_flops = d.asic_cells.get("DFF").copied().unwrap_or(0) as f64 * areas.get("DFF").copied().unwrap_or(0.0);
    // cmos
    let c = read_text(&dir.join("cmos_stat.txt"))?;
    let line = c
        .lines()
        .find(|l| l.contains("Estimated number of transistors"))
        .ok_or_else(|| anyhow!("cmos_stat.txt: no transistor estimate"))?;
    let num = line.split(':').nth(1).unwrap_or("").trim();
    d.transistors_exact = !num.ends_with('+');
    d.transistors = num
        .trim_end_matches('+')
        .parse()
        .context("cmos_stat.txt: bad transistor count")?;
    // hier
    let h = stat("hier_stat.json")?;
    let harea = stat_areas(&read_text(&dir.join("hier_stat.txt"))?);
    d.blocks = breakdown(name, &h, &harea, areas)?;
    d.hier_total = d.blocks.first().map(|b| b.total).unwrap_or(0.0);
    collect_fpga(&dir, name, target, &mut d)?;
    Ok(d)
}

/// A design's figures of the target's own mapping step ([`Target::step`]),
/// read from its folder `dir` into `d`: Yosys' cells, the port bits, on
/// ECP5 the products and their DSP blocks.
pub(crate) fn collect_fpga(dir: &Path, name: &str, target: Target, d: &mut DesignReport) -> Result<()> {
    let stat = |file: &str| stat_file(dir, file);
    let step = target.step();
    let stat_name = format!("{step}_stat.json");
    let i = stat(&stat_name)?;
    d.fpga_cells = i.get(name).cloned().ok_or_else(|| anyhow!("{stat_name}: no module {name}"))?;
    let np = dir.join(format!("{name}_{step}.json"));
    let net = read_json(&np)?;
    let ports = net["modules"][name]["ports"]
        .as_object()
        .ok_or_else(|| anyhow!("{}: field `modules.{name}.ports` missing or not an object", np.display()))?;
    let mut bits = 0;
    for (port, p) in ports {
        bits += p["bits"]
            .as_array()
            .ok_or_else(|| anyhow!("{}: field `modules.{name}.ports.{port}.bits` missing or not a list", np.display()))?
            .len() as u64;
    }
    d.port_bits = bits;
    if target.family() == Family::Ecp5 {
        let listed = read_text(&dir.join("ecp5_products.txt"))?;
        let verilog = read_text(&dir.join(format!("{name}.v")))?;
        (d.products, d.dsp_unattributed) = products(&listed, &verilog, &net["modules"][name]);
        let blocks = d.fpga_cells.get("MULT18X18D").copied().unwrap_or(0);
        if d.dsp_blocks() != blocks {
            bail!("{name}: {blocks} MULT18X18D cells in ecp5_stat.json, {} in the netlist", d.dsp_blocks());
        }
    }
    Ok(())
}

/// The "Device utilisation" nextpnr prints after packing (before it places
/// anything, so also when the design does not fit): cell type → (used,
/// available), in the log's order.
pub fn device_utilisation(log: &str) -> Vec<(String, u64, u64)> {
    let mut out = Vec::new();
    let Some(i) = log.find("Device utilisation:") else { return out };
    for l in log[i..].lines().skip(1) {
        let Some(rest) = l.trim().strip_prefix("Info:") else { break };
        let Some((cell, figs)) = rest.split_once(':') else { break };
        let Some((used, avail)) = figs.split_once('/') else { break };
        let avail = avail.split_whitespace().next().unwrap_or("");
        match (used.trim().parse(), avail.parse()) {
            (Ok(u), Ok(a)) => out.push((cell.trim().to_string(), u, a)),
            _ => break,
        }
    }
    out
}

/// The products of a design and their DSP blocks: `listed` is
/// `select -list t:$mul` after `flatten` (`top/$flatten\fpu.\mul.$top.v:1574$mul$383`:
/// instance `fpu.mul`, line `top.v:1574`), `module` the mapped netlist's top
/// module, whose MULT18X18D cells have the line of their product first in
/// `src`. Returns the products in line order and the blocks of no product.
pub(crate) fn products(listed: &str, verilog: &str, module: &Value) -> (Vec<Product>, u64) {
    let src_line = |src: &str| -> Option<String> {
        let (file, rest) = src.split('|').next()?.split_once(':')?;
        let line: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        (!line.is_empty()).then(|| format!("{file}:{line}"))
    };
    let mut out: Vec<Product> = Vec::new();
    for l in listed.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let cell = l.split_once('/').map_or(l, |(_, c)| c).replace("$flatten", "").replace('\\', "");
        // `fpu.mul.$top.v:1574$mul$383`, or `$top.v:1574$mul$383` at the top.
        let (instance, own) = match cell.rfind(".$") {
            Some(i) => (cell[..i].to_string(), &cell[i + 2..]),
            None => (String::new(), cell.trim_start_matches('$')),
        };
        let Some(line) = own.split('$').next().and_then(src_line) else { continue };
        let number: usize = line.rsplit(':').next().and_then(|n| n.parse().ok()).unwrap_or(0);
        let text = verilog.lines().nth(number.saturating_sub(1)).unwrap_or("").trim().to_string();
        out.push(Product { instance, line, verilog: text, dsp_blocks: 0 });
    }
    out.sort_by_key(|p| (p.line.rsplit(':').next().and_then(|n| n.parse::<usize>().ok()), p.line.clone()));
    let mut unattributed = 0;
    if let Some(cells) = module["cells"].as_object() {
        for c in cells.values().filter(|c| c["type"] == "MULT18X18D") {
            let line = c["attributes"]["src"].as_str().and_then(src_line);
            match out.iter_mut().find(|p| Some(&p.line) == line.as_ref()) {
                Some(p) => p.dsp_blocks += 1,
                None => unattributed += 1,
            }
        }
    }
    (out, unattributed)
}

/// The per-block table from the hierarchical run: a module whose cells are
/// all DFFs is a register and counts in its parent.
pub(crate) fn breakdown(
    top: &str,
    cells: &BTreeMap<String, BTreeMap<String, u64>>,
    area: &BTreeMap<String, f64>,
    lib: &BTreeMap<String, f64>,
) -> Result<Vec<Block>> {
    let dff_area = lib.get("DFF").copied().unwrap_or(0.0);
    let is_reg = |m: &str| cells.get(m).is_some_and(|c| c.keys().all(|t| t == "DFF"));
    let subs = |m: &str| -> Vec<(String, u64)> {
        cells
            .get(m)
            .map(|c| {
                c.iter()
                    .filter(|(t, _)| cells.contains_key(*t))
                    .map(|(t, n)| (t.clone(), *n))
                    .collect()
            })
            .unwrap_or_default()
    };
    pub(crate) fn total(
        m: &str,
        cells: &BTreeMap<String, BTreeMap<String, u64>>,
        area: &BTreeMap<String, f64>,
        depth: usize,
    ) -> f64 {
        assert!(depth < 64, "module hierarchy too deep (recursive?)");
        let own = area.get(m).copied().unwrap_or(0.0);
        let c = match cells.get(m) {
            Some(c) => c,
            None => return own,
        };
        own + c
            .iter()
            .filter(|(t, _)| cells.contains_key(*t))
            .map(|(t, n)| *n as f64 * total(t, cells, area, depth + 1))
            .sum::<f64>()
    }
    if !cells.contains_key(top) {
        bail!("hierarchical stat has no module {top}");
    }
    let mut out = Vec::new();
    let mut stack = vec![(top.to_string(), top.to_string(), 0usize)];
    while let Some((m, path, depth)) = stack.pop() {
        let own_cells = &cells[&m];
        let own_ff = own_cells.get("DFF").copied().unwrap_or(0);
        let own_area = area.get(&m).copied().unwrap_or(0.0);
        let mut regs = own_ff as f64 * dff_area;
        let mut flops = own_ff;
        let mut children = Vec::new();
        for (s, n) in subs(&m) {
            if is_reg(&s) {
                let k = cells[&s].get("DFF").copied().unwrap_or(0) * n;
                flops += k;
                regs += k as f64 * dff_area;
            } else {
                children.push(s);
            }
        }
        out.push(Block {
            path: path.clone(),
            module: m.clone(),
            depth,
            logic: own_area - own_ff as f64 * dff_area,
            regs,
            flops,
            total: total(&m, cells, area, 0),
        });
        // Depth-first, children in name order.
        for s in children.into_iter().rev() {
            let inst = s.strip_prefix(&format!("{m}__")).unwrap_or(&s).to_string();
            stack.push((s, format!("{path}.{inst}"), depth + 1));
        }
    }
    Ok(out)
}
