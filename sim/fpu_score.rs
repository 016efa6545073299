//! The FPU scoreboard: compares what a simulator delivered (after the
//! protocol monitor, `fpu_monitor::check`) with the oracles of
//! `golden::fpu_ref`, bit for bit, and reports mismatches readably.
//!
//! Expected values come from SoftFloat (result and flags); the CPU's own
//! `f32` result must agree with SoftFloat's on every case (else the case is
//! an oracle disagreement, also a failure).
use raytri_golden::fpu_ref::{self, flags_str, op_name};
use crate::backend::Backend;
use crate::fpu_bench::file_safe;
use crate::fpu_driver;
use crate::fpu_monitor::{self, Checked, ProtocolError};
use crate::fpu_stream::{FpuStream, When};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Mismatches (and protocol errors) kept for printing; the rest are counted.
pub const KEEP: usize = 20;

/// A case the simulator got wrong.
#[derive(Clone, Debug)]
pub struct Mismatch {
    /// Index of the step in the stream.
    pub step: usize,
    pub op: u8,
    pub a: u32,
    pub b: u32,
    /// SoftFloat (result, flags).
    pub expected: (u32, u8),
    /// What came out, or `None` if no result was delivered.
    pub actual: Option<(u32, u8)>,
}

/// The verdict on one run of one backend.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub backend: &'static str,
    /// Cases compared per op code.
    pub checked: [u64; 8],
    /// Cases whose result and flags were bit-exact.
    pub passed: [u64; 8],
    pub mismatches: Vec<Mismatch>,
    pub total_mismatches: u64,
    pub protocol: Vec<ProtocolError>,
    pub total_protocol: u64,
    /// Cases where SoftFloat and the CPU disagree on the result.
    pub oracle_disagreements: Vec<(u8, u32, u32, u32, u32)>,
    pub cycles: u64,
}

/// Formats an operand: `0x3F800000 (1)`.
pub fn operand(x: u32) -> String {
    format!("0x{x:08X} ({:e})", f32::from_bits(x))
}

/// Formats a result of `op`: binary32 with its value, or the compare bits.
pub fn result(op: u8, r: u32) -> String {
    if op == fpu_ref::op::CMP {
        let name = match r {
            fpu_ref::cmp::LT => "lt",
            fpu_ref::cmp::EQ => "eq",
            fpu_ref::cmp::GT => "gt",
            fpu_ref::cmp::UNORDERED => "unordered",
            _ => "invalid",
        };
        format!("0x{r:08X} ({name})")
    } else {
        operand(r)
    }
}

impl Mismatch {
    /// One readable paragraph: op, operands (hex and float), expected vs actual, flags.
    pub fn describe(&self) -> String {
        let mut s = format!("{} a={} b={}\n", op_name(self.op), operand(self.a), operand(self.b));
        let (er, ef) = self.expected;
        let _ = writeln!(s, "      expected {} flags {:05b} {}", result(self.op, er), ef, flags_str(ef));
        match self.actual {
            Some((ar, af)) => {
                let _ = write!(s, "      actual   {} flags {:05b} {}", result(self.op, ar), af, flags_str(af));
                if ar != er {
                    let _ = write!(s, "  [result bits differ: xor 0x{:08X}]", ar ^ er);
                }
                if af != ef {
                    let _ = write!(s, "  [flags differ]");
                }
            }
            None => {
                let _ = write!(s, "      actual   no result delivered");
            }
        }
        s
    }
}

/// Scores a run: `checked` is the monitor's verdict on `stream`.
pub fn score(backend: Backend, stream: &FpuStream, checked: &Checked) -> Report {
    let mut rep = Report { backend: backend.name(), cycles: checked.cycles, ..Default::default() };
    rep.total_protocol = checked.errors.len() as u64;
    rep.protocol = checked.errors.iter().take(KEEP).cloned().collect();
    for (i, st) in stream.steps.iter().enumerate() {
        if !st.is_op() || checked.cancelled[i] {
            continue;
        }
        let op = st.op & 7;
        let expected = fpu_ref::softfloat(op, st.a, st.b);
        let cpu = fpu_ref::cpu(op, st.a, st.b);
        if cpu != expected.0 && rep.oracle_disagreements.len() < KEEP {
            rep.oracle_disagreements.push((op, st.a, st.b, expected.0, cpu));
        }
        let actual = checked.results[i];
        rep.checked[op as usize] += 1;
        if actual == Some(expected) {
            rep.passed[op as usize] += 1;
        } else {
            rep.total_mismatches += 1;
            if rep.mismatches.len() < KEEP {
                rep.mismatches.push(Mismatch { step: i, op, a: st.a, b: st.b, expected, actual });
            }
        }
    }
    rep
}

impl Report {
    /// No mismatch, no protocol error, no oracle disagreement, and at least one case.
    pub fn ok(&self) -> bool {
        self.total_mismatches == 0
            && self.total_protocol == 0
            && self.oracle_disagreements.is_empty()
            && self.checked.iter().sum::<u64>() > 0
    }

    /// Total cases compared.
    pub fn total(&self) -> u64 {
        self.checked.iter().sum()
    }

    /// Per-op counts: `add 54756, sub 54756, …` (reserved ops summed as `rsv`).
    pub fn counts(&self) -> String {
        let mut parts: Vec<String> = (0..5).filter(|&o| self.checked[o] > 0).map(|o| format!("{} {}", op_name(o as u8), self.checked[o])).collect();
        let rsv: u64 = self.checked[5..].iter().sum();
        if rsv > 0 {
            parts.push(format!("rsv {rsv}"));
        }
        parts.join(", ")
    }

    /// The full failure text: mismatches, protocol errors, oracle disagreements.
    pub fn details(&self) -> String {
        let mut s = String::new();
        if self.total_mismatches > 0 {
            let _ = writeln!(s, "{} mismatches on {} (first {}):", self.total_mismatches, self.backend, self.mismatches.len());
            for m in &self.mismatches {
                let _ = writeln!(s, "  [{}] {}", m.step, m.describe());
            }
        }
        if self.total_protocol > 0 {
            let _ = writeln!(s, "{} protocol errors on {} (first {}):", self.total_protocol, self.backend, self.protocol.len());
            for e in &self.protocol {
                let _ = writeln!(s, "  cycle {}: {}{}", e.cycle, e.step.map(|i| format!("step {i}: ")).unwrap_or_default(), e.what);
            }
        }
        for &(op, a, b, sf, cpu) in &self.oracle_disagreements {
            let _ = writeln!(
                s,
                "  ORACLES DISAGREE on {} {} {}: softfloat {} cpu {}",
                op_name(op),
                operand(a),
                operand(b),
                result(op, sf),
                result(op, cpu)
            );
        }
        if self.total() == 0 {
            let _ = writeln!(s, "  no case was checked on {} (a run that checks nothing fails)", self.backend);
        }
        s
    }
}

/// Re-runs the steps around the first mismatch (or protocol error) of
/// `rep` — up to `context` steps before it, started afresh after reset —
/// on the native simulation with a VCD, and on `backend` too when it is a
/// Verilog simulator. Returns the VCD paths written (under
/// `target/fpu-mismatch/`) and whether the shortened run reproduces it.
pub fn write_mismatch_vcd(backend: Backend, stream: &FpuStream, rep: &Report, tag: &str, context: usize) -> Vec<(PathBuf, bool)> {
    let first = rep.mismatches.first().map(|m| m.step).or_else(|| rep.protocol.iter().find_map(|e| e.step));
    let Some(idx) = first else { return vec![] };
    let lo = idx.saturating_sub(context);
    let mut steps: Vec<_> = stream.steps[lo..=idx].to_vec();
    if let Some(f) = steps.first_mut() {
        if !matches!(f.when, When::Reset { .. }) {
            f.when = When::AfterReady(0);
        }
    }
    let window = FpuStream { steps, fpu: stream.fpu };
    let st = stream.steps[idx];
    let dir = crate::verilog::target_dir().join("fpu-mismatch");
    let mut out = Vec::new();
    let mut backends = vec![Backend::Native];
    if backend != Backend::Native {
        backends.push(backend);
    }
    for be in backends {
        let path = dir.join(file_safe(&format!("{tag}-{}-{}-{:08x}-{:08x}.vcd", be.name(), op_name(st.op), st.a, st.b)));
        let reproduced = match fpu_driver::run(be, &window, &format!("mismatch-{tag}"), Some(&path)) {
            Ok(log) => {
                let c = fpu_monitor::check(&window, &log);
                !score(be, &window, &c).ok()
            }
            Err(_) => false,
        };
        if path.is_file() {
            out.push((path, reproduced));
        }
    }
    out
}
