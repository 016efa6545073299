//! Reading what the tools wrote: the cell library, Yosys `stat`, nextpnr's
//! report, and each design's outputs gathered into a [`DesignReport`].
use super::exec::{read_json, read_text};
use super::report::{design_hash, Block, DesignReport, PnrRun};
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

/// Reads a nextpnr `--report` file.
pub(crate) fn parse_pnr(path: &Path, seed: u64, log: &str) -> Result<PnrRun> {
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
        let kind = if net.contains("SB_CARRY") || st["to"]["port"] == "CIN" {
            "carry"
        } else {
            "LUT"
        };
        let sig = condense(net);
        match groups.last_mut() {
            Some(g) if g.1 == sig && g.3 == kind => {
                g.0 = t;
                g.2 += 1;
            }
            _ => groups.push((t, sig, 1, kind.to_string())),
        }
    }
    Ok(PnrRun {
        seed,
        fmax_mhz,
        clock: clock.clone(),
        utilization,
        path: groups,
        path_ns: t,
        path_from,
        path_to: condense(&path_to),
        log: log.to_string(),
    })
}

/// `round.mask_SB_LUT4_O_I3[4]` → `round.mask…` (a net Yosys named after
/// one of the inputs of the LUT or carry driving it); `round.sig_i[16]` →
/// `round.sig_i`.
pub fn condense(net: &str) -> String {
    let base = net.split('[').next().unwrap_or(net);
    match ["_SB_LUT4", "_SB_CARRY", "_SB_DFF", "_LC"]
        .iter()
        .filter_map(|p| base.find(p))
        .min()
    {
        Some(cut) => format!("{}…", &base[..cut]),
        None => base.to_string(),
    }
}

/// Reads the outputs of the Yosys steps of one design.
pub(crate) fn collect(out: &Path, name: &str, areas: &BTreeMap<String, f64>) -> Result<DesignReport> {
    let dir = out.join(name);
    let mut d = DesignReport {
        name: name.to_string(),
        ..Default::default()
    };
    let v = dir.join(format!("{name}.v"));
    d.verilog_hash = design_hash(&std::fs::read_to_string(&v).with_context(|| format!("cannot read {}", v.display()))?);
    // generic
    let stat = |file: &str| -> Result<BTreeMap<String, BTreeMap<String, u64>>> {
        let p = dir.join(file);
        stat_cells(&p, &read_json(&p)?)
    };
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
    // ice40
    let i = stat("ice40_stat.json")?;
    d.ice40_cells = i.get(name).cloned().ok_or_else(|| anyhow!("ice40_stat.json: no module {name}"))?;
    let np = dir.join(format!("{name}_ice40.json"));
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
    Ok(d)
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
