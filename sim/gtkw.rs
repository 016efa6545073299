//! GTKWave save files (`.gtkw`) beside the accelerator's VCDs: opening
//! one shows the ports, the FSM state, the word counter and `pc`, and the
//! FPU's handshake, grouped, with the data words in hex.
//!
//! The signals are found in the VCD's own header, so one writer serves the
//! native model's VCD (`uut.state.q`) and the Verilog benches' (Icarus
//! `rti_req_tb.dut.state.q`, Verilator `TOP.rti_req_tb.dut.state$q`). The
//! dump file is named relative to the save file, so the pair can be moved
//! together.
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// The groups of the view: (heading, signals relative to the accelerator's
/// scope; each is tried as `a.b` and as `a$b`, the Verilog name of a
/// Rust-HDL register's output).
pub const GROUPS: &[(&str, &[&str])] = &[
    ("Ports", &["clk", "rst", "data_av_i", "data_i", "done_o", "collision_o", "data_o"]),
    ("FSM", &["state.q", "word.q", "ucode.pc_o"]),
    ("FPU handshake", &["fpu.start_i", "fpu.op_i", "fpu.a_i", "fpu.b_i", "fpu.ready_o", "fpu.result_o"]),
];

/// One variable of a VCD header: its scope path, name and declared range.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Var {
    pub scope: Vec<String>,
    pub name: String,
    pub width: u32,
    /// `[31:0]` when the VCD declares one.
    pub range: Option<String>,
}

impl Var {
    /// The name GTKWave shows (and a save file uses).
    pub fn gtkwave_name(&self) -> String {
        format!("{}.{}{}", self.scope.join("."), self.name, self.range.as_deref().unwrap_or(""))
    }
}

/// The variables of a VCD's header (read by `vcd_read.rs`).
pub fn read_header(vcd: &Path) -> Result<Vec<Var>> {
    let r = super::vcd_read::Reader::open(vcd)?;
    Ok(r.vars()
        .into_iter()
        .map(|(scope, v)| Var {
            scope: scope.iter().map(|s| s.to_string()).collect(),
            name: v.reference.clone(),
            width: v.size,
            range: v.index.map(|i| i.to_string()),
        })
        .collect())
}

/// The save file's path for `vcd`: the same name, `.gtkw`.
pub fn save_path(vcd: &Path) -> PathBuf {
    vcd.with_extension("gtkw")
}

/// Writes the save file beside `vcd` (an accelerator VCD) and returns its path.
pub fn write_for(vcd: &Path) -> Result<PathBuf> {
    let vars = read_header(vcd)?;
    // The accelerator's scope: the innermost one with its ports.
    let dut = vars
        .iter()
        .filter(|v| v.name == "data_av_i")
        .map(|v| v.scope.clone())
        .filter(|s| vars.iter().any(|v| &v.scope == s && v.name == "done_o"))
        .max_by_key(|s| s.len())
        .with_context(|| format!("{}: no scope with the accelerator's ports", vcd.display()))?;
    let find = |rel: &str| -> Option<&Var> {
        let (path, name) = match rel.rsplit_once('.') {
            Some((p, n)) => (Some(p), n),
            None => (None, rel),
        };
        vars.iter().find(|v| {
            let here = &v.scope[..v.scope.len().min(dut.len())] == &dut[..];
            if !here || v.scope.len() < dut.len() {
                return false;
            }
            let sub: Vec<&str> = v.scope[dut.len()..].iter().map(String::as_str).collect();
            match path {
                None => sub.is_empty() && v.name == name,
                Some(p) => {
                    let dotted = sub.join(".") == p && v.name == name;
                    let dollar = format!("{}${name}", p.replace('.', "$"));
                    dotted || (sub.is_empty() && v.name == dollar)
                }
            }
        })
    };
    let name = vcd.file_name().and_then(|n| n.to_str()).context("VCD path without a file name")?;
    let save = save_path(vcd);
    let save_name = save.file_name().and_then(|n| n.to_str()).unwrap_or("wave.gtkw").to_string();
    let mut s = format!(
        "[*] GTKWave save file written by raytri sim for {name}: the accelerator's ports, FSM and FPU handshake\n\
         [dumpfile] \"{name}\"\n[savefile] \"{save_name}\"\n[timestart] 0\n[size] 1600 900\n[pos] -1 -1\n\
         [sst_width] 260\n[signals_width] 280\n[sst_expanded] 1\n[sst_vpaned_height] 250\n"
    );
    let mut missing = Vec::new();
    for (heading, signals) in GROUPS {
        s.push_str(&format!("@200\n-{heading}\n"));
        for rel in *signals {
            match find(rel) {
                // Flags: 0x28 binary, 0x22 hexadecimal, 0x24 decimal (each right-justified).
                Some(v) => {
                    let flag = if v.width == 1 { "28" } else if v.width <= 8 { "24" } else { "22" };
                    s.push_str(&format!("@{flag}\n{}\n", v.gtkwave_name()));
                }
                None => missing.push(*rel),
            }
        }
    }
    if !missing.is_empty() {
        bail!("{}: no {} under {}", vcd.display(), missing.join(", "), dut.join("."));
    }
    std::fs::write(&save, s).with_context(|| format!("cannot write {}", save.display()))?;
    Ok(save)
}
