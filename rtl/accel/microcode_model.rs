//! A word-level model of the sequencer running a microcode (the top's
//! decode, operand selection, checks and exits of
//! `ray_triangle_intersection.rs`, the ROM's hold counter of
//! `microcode_rom.rs`) on an ideal FPU that has exactly the configuration's
//! latencies, with results from the host CPU (`golden::fpu_ref::cpu`).
//!
//! What it is for: checking a configuration's schedule, register
//! allocation and microcode against the golden model before (or without)
//! building its FPU — the real check of a configuration is the
//! cross-simulation of the design (testbench/accel.rs), this one only says
//! that the microprogram computes SPEC §2 with the latencies the cycle model
//! gives. Test code only.
use super::microcode::{Microcode, SRC_EPSILON, SRC_FORWARD, SRC_ONE, SRC_ZERO};
use super::schedule::Schedule;
use crate::config::Config;
use crate::golden::fpu_ref;
use crate::spec::Request;

/// What one transaction answered: collision, data, latency (start strobe
/// cycle to `done_o` cycle).
pub fn run(cfg: &Config, s: &Schedule, m: &Microcode, w: &Request) -> (bool, u32, u32) {
    let mut rf = [0u32; 32];
    rf[..15].copy_from_slice(w);
    let (mut pc, mut wait) = (0usize, 0u32);
    let mut result = 0u32;
    // (due cycle, value) of the operations in flight.
    let mut pending: Vec<(u32, u32)> = vec![];
    let mut miss = 0u32;
    for cycle in 0..10_000u32 {
        if let Some(k) = pending.iter().position(|&(d, _)| d == cycle) {
            result = pending.remove(k).1;
            assert!(pending.iter().all(|&(d, _)| d != cycle), "two results due in cycle {cycle}");
        }
        let (iw, cw) = if wait != 0 { (0, 0) } else { (m.issue[pc], m.control[pc]) };
        let field = |w: u32, lo: u32, bits: u32| (w >> lo) & ((1 << bits) - 1);
        let operand = |src: u32| match src {
            SRC_ZERO => 0,
            SRC_ONE => 0x3F80_0000,
            SRC_EPSILON => 0x33D6_BF95,
            SRC_FORWARD => result,
            r => rf[(r & 31) as usize],
        };
        if iw & 1 != 0 {
            let op = field(iw, 1, 3) as u8;
            let mut a = operand(field(iw, 4, 6));
            if iw >> 10 & 1 != 0 {
                a &= 0x7FFF_FFFF;
            }
            let b = operand(field(iw, 11, 6));
            pending.push((cycle + cfg.fpu.latency(op), fpu_ref::cpu(op, a, b)));
        }
        if (result & 0xF) & field(cw, 6, 4) != 0 {
            miss |= field(cw, 10, 4);
        }
        if cw >> 14 & 1 != 0 && miss & field(cw, 16, 4) != 0 {
            return (false, 0x7F80_0000, cycle + 1);
        }
        if cw >> 15 & 1 != 0 {
            assert_eq!(field(iw, 4, 6), s.t_reg as u32);
            return (true, rf[s.t_reg as usize], cycle + 1);
        }
        if cw & 1 != 0 {
            rf[field(cw, 1, 5) as usize] = result;
        }
        // The ROM: hold, or the next entry.
        if wait != 0 {
            wait -= 1;
        } else {
            pc += 1;
            assert!(pc < m.issue.len(), "ran off the end of the microcode");
            wait = m.hold[pc];
        }
    }
    panic!("no exit within 10,000 cycles");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Scheduling, PRESETS};
    use crate::golden::{cycle, model};
    use crate::sim::rti_cases;
    use rand::{rngs::StdRng, SeedableRng};

    /// Every preset and every variant of its forwarding and scheduling: the
    /// microprogram computes the golden model's answers, bit for bit, with
    /// the cycle model's latencies (the FPU an ideal one with the
    /// configuration's latencies).
    #[test]
    fn every_configuration_s_microprogram_computes_spec_2() {
        let mut rng = StdRng::seed_from_u64(31);
        let mut txns = vec![];
        for c in rti_cases::CATEGORIES {
            txns.extend(rti_cases::category(c, 60, &mut rng));
        }
        txns.extend(rti_cases::random_mix(&mut rng, 1000));
        for base in PRESETS {
            for forwarding in [false, true] {
                for scheduling in [Scheduling::List, Scheduling::Sequential] {
                    let cfg = Config { forwarding, scheduling, ..base };
                    let (s, m) = super::super::schedule_of(&cfg);
                    // The cycle model's contract where it has one, else the
                    // schedule's own exit steps.
                    let table = cycle::try_latency_table(&cfg).unwrap_or_else(|_| {
                        use super::super::program::ExitKind as K;
                        let l = |k| s.exit_step[&k] + 1;
                        cycle::LatencyTable { parallel: l(K::Parallel), u: l(K::U), v: l(K::V), t: l(K::T), hit: l(K::Hit) }
                    });
                    let mut exits = std::collections::BTreeMap::new();
                    for w in &txns {
                        let g = model::intersect_words(w);
                        let got = run(&cfg, s, m, w);
                        let want = (g.collision(), g.data_o, table.of(g.exit));
                        assert_eq!(got, want, "{cfg:?}, exit {}: {w:08x?}", g.exit);
                        *exits.entry(g.exit.name()).or_insert(0) += 1;
                    }
                    if forwarding == base.forwarding && scheduling == base.scheduling {
                        println!("{}: {} transactions, exits {exits:?}, latencies {table:?}", cfg.name, txns.len());
                    }
                }
            }
        }
    }
}
