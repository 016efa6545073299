//! Net toggles of a gate-level run, counted from a VCD of every net of the
//! netlist (a relative figure for dynamic energy; `raytri explore`'s).
//!
//! Counted: every net driven by a cell output (`Y` of a gate, `Q` of a
//! flip-flop) and every input port except `clk`, each once; a toggle is a
//! 0↔1 change of the net's value between two time steps of the zero-delay
//! simulation (so glitches within a step and changes from or to x/z do not
//! count). The clock net is not counted (it toggles twice a cycle in every
//! design). Toggles are attributed to the testbench cycle their time step
//! falls in (the value of the testbench's `cycle` counter; after a cycle
//! trace, the trace's cycle: see `Netlist::play`); a request of a
//! back-to-back run takes 16 + latency cycles ([`per_transaction`]): the 15
//! load cycles, the start strobe, the computation up to and including the
//! `done_o` cycle. Any other span of cycles a transaction is charged with
//! (a stream of a configuration's own protocol, `rti_stream::Stream::windows`)
//! is summed by [`over`].
use crate::vcd_read::{extend, Change, Reader};
use anyhow::{bail, Context, Result};
use std::collections::HashMap;
use std::path::Path;
use vcd::Value;

/// The toggles of one run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Toggles {
    /// Toggles of the counted nets in each testbench cycle (index = the
    /// testbench's cycle counter; cycle 0 is the reset cycle).
    pub per_cycle: Vec<u64>,
    /// Nets counted.
    pub nets: usize,
    /// Toggles of each request of a back-to-back run ([`per_transaction`]);
    /// empty after a cycle trace (whose transactions the trace's plan knows).
    pub per_transaction: Vec<u64>,
}

impl Toggles {
    /// Cycles the VCD covers, the reset cycle included.
    pub fn cycles(&self) -> u64 {
        self.per_cycle.len() as u64
    }
}

/// Toggles of transaction `k` (0-based) of a back-to-back run: cycle 0 is
/// the reset cycle; each transaction takes 16 + its latency cycles.
pub fn per_transaction(per_cycle: &[u64], latencies: &[u32]) -> Result<Vec<u64>> {
    let load = raytri_spec::latency::LOAD_CYCLES as u64;
    let mut windows = Vec::with_capacity(latencies.len());
    let mut start = 1u64;
    for &l in latencies {
        let end = start + load + l as u64;
        windows.push((start, end - 1));
        start = end;
    }
    over(per_cycle, &windows)
}

/// Toggles in each span of cycles (first, last; inclusive) of `windows`.
/// Error if a span ends after the run.
pub fn over(per_cycle: &[u64], windows: &[(u64, u64)]) -> Result<Vec<u64>> {
    let mut out = Vec::with_capacity(windows.len());
    for (k, &(first, last)) in windows.iter().enumerate() {
        if last as usize >= per_cycle.len() || first > last {
            bail!(
                "the VCD ends in cycle {} but transaction {} runs from cycle {first} to cycle {last}",
                per_cycle.len(),
                k + 1
            );
        }
        out.push(per_cycle[first as usize..=last as usize].iter().sum());
    }
    Ok(out)
}

/// Reads a VCD of the testbench `tb` (dotted scope path, e.g.
/// `netlist_tb.tb`: its `cycle` counter, and the netlist as its instance
/// `dut`): toggles of the counted nets per testbench cycle, and the number
/// of nets counted (`per_transaction` left empty).
pub fn count(path: &Path, tb: &str) -> Result<Toggles> {
    let r = Reader::open(path)?;
    let cycle_code = r.var(&format!("{tb}.cycle")).with_context(|| format!("{}", path.display()))?.code;
    let duts = r.scopes(&format!("{tb}.dut"));
    if duts.is_empty() {
        bail!("{}: no scope {tb}.dut", path.display());
    }
    let mut index: HashMap<vcd::IdCode, usize> = HashMap::new();
    let mut widths: Vec<u32> = Vec::new();
    let mut add = |code: vcd::IdCode, size: u32| {
        index.entry(code).or_insert_with(|| {
            widths.push(size);
            widths.len() - 1
        });
    };
    for dut in duts {
        for item in &dut.children {
            match item {
                vcd::ScopeItem::Var(v) if matches!(v.reference.as_str(), "rst" | "data_av_i" | "data_i") => add(v.code, v.size),
                vcd::ScopeItem::Scope(cell) => {
                    for c in &cell.children {
                        if let vcd::ScopeItem::Var(v) = c {
                            if v.reference == "Y" || v.reference == "Q" {
                                add(v.code, v.size);
                            }
                        }
                    }
                }
                _ => {}
            }
        }
    }
    let nets: usize = widths.iter().map(|&w| w as usize).sum();
    if nets == 0 {
        bail!("{}: no cell outputs under {tb}.dut (not a netlist?)", path.display());
    }
    let mut value: Vec<Vec<Value>> = widths.iter().map(|&w| vec![Value::X; w as usize]).collect();
    // Values at the start of the current time step, of the nets changed in it.
    let mut before: HashMap<usize, Vec<Value>> = HashMap::new();
    let mut cycle: usize = 0;
    let mut per_cycle: Vec<u64> = Vec::new();
    let flush = |before: &mut HashMap<usize, Vec<Value>>, value: &[Vec<Value>], per_cycle: &mut Vec<u64>, cycle: usize| {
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
    r.for_each(|c| match c {
        Change::Time(_) => flush(&mut before, &value, &mut per_cycle, cycle),
        Change::Bits(code, bits) => {
            if code == cycle_code {
                cycle = bits.iter().fold(0usize, |c, b| (c << 1) | matches!(b, Value::V1) as usize);
            }
            if let Some(&i) = index.get(&code) {
                before.entry(i).or_insert_with(|| value[i].clone());
                value[i] = extend(bits.to_vec(), widths[i]);
            }
        }
        _ => {}
    })
    .with_context(|| format!("{}: bad VCD", path.display()))?;
    flush(&mut before, &value, &mut per_cycle, cycle);
    Ok(Toggles { per_cycle, nets, per_transaction: vec![] })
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
        assert_eq!(over(&per, &[(0, 0), (1, 45), (46, 46)]).unwrap(), vec![100, 45, 1]);
        assert!(over(&per, &[(5, 4)]).is_err());
    }
}
