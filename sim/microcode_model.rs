//! A word-level model of the sequencer running a microcode (the top's
//! decode, operand selection, checks and exits of
//! `ray_triangle_intersection.rs`, the ROM's hold counter of
//! `microcode_rom.rs`) on an ideal FPU that has exactly the configuration's
//! latencies, with results from the host CPU (`raytri_golden::fpu_ref::cpu`).
//! It lives in the harness, not in `rtl/`: the RTL never sees the golden
//! models.
//!
//! What it is for: checking a configuration's schedule, register
//! allocation and microcode against the golden model before (or without)
//! building its FPU — the real check of a configuration is the
//! cross-simulation of the design (testbench/accel.rs), this one only says
//! that the microprogram computes SPEC §2 with the latencies the cycle model
//! gives. Test code only.
use raytri_rtl::accel::microcode::{self as mc, Microcode, SRC_EPSILON, SRC_FORWARD, SRC_ONE, SRC_ZERO};
use raytri_rtl::accel::schedule::Schedule;
use raytri_spec::config::Config;
use raytri_golden::fpu_ref;
use raytri_spec::Request;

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
        let operand = |src: u32| match src {
            SRC_ZERO => 0,
            SRC_ONE => raytri_rtl::accel::ray_triangle_intersection::ONE as u32,
            SRC_EPSILON => raytri_rtl::accel::ray_triangle_intersection::EPSILON as u32,
            SRC_FORWARD => result,
            r => rf[(r & 31) as usize],
        };
        if mc::ISSUE.get(iw) != 0 {
            let op = mc::OP.get(iw) as u8;
            let mut a = operand(mc::SRC_A.get(iw));
            if mc::ABS_A.get(iw) != 0 {
                a &= 0x7FFF_FFFF;
            }
            let b = operand(mc::SRC_B.get(iw));
            pending.push((cycle + cfg.fpu.latency(op), fpu_ref::cpu(op, a, b)));
        }
        if (result & 0xF) & mc::CHK_MASK.get(cw) != 0 {
            miss |= mc::CHK_GROUP.get(cw);
        }
        if mc::EXIT.get(cw) != 0 && miss & mc::EXIT_MASK.get(cw) != 0 {
            return (false, raytri_spec::MISS_DATA, cycle + 1);
        }
        if mc::LAST.get(cw) != 0 {
            assert_eq!(mc::SRC_A.get(iw), s.t_reg as u32);
            return (true, rf[s.t_reg as usize], cycle + 1);
        }
        if mc::WE.get(cw) != 0 {
            rf[mc::WADDR.get(cw) as usize] = result;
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
    use raytri_spec::config::{Scheduling, PRESETS};
    use raytri_golden::model;
    use crate::rti_cases;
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
                    let cfg = Config { forwarding, scheduling, ..base.clone() };
                    let (s, m) = raytri_rtl::accel::schedule_of(&cfg);
                    let table = raytri_rtl::accel::latency_table(&cfg);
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
