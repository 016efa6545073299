//! The latency per exit of a configuration, as its schedule gives it: the
//! exit's step plus one (`Schedule::exit_step`), for a list schedule and a
//! sequential one alike. This is the number every simulation, the formal
//! exits, the figures and the reports check or use; the golden cycle model
//! counts a sequential schedule's on its own (`sequential_table`) and the
//! tests compare the two. [`contracts`] is the committed record
//! (`rtl/generated/latencies.tsv`) that a test diffs.
use raytri_spec::config::{Config, Scheduling, PRESETS};
use raytri_spec::latency::LatencyTable;
use raytri_spec::Exit;

/// The latency per exit of configuration `cfg`, from its schedule. `cfg`
/// must pass `Config::validate()` (the presets and every configuration
/// read by `--config` do); [`try_latency_table`] checks that first.
pub fn latency_table(cfg: &Config) -> LatencyTable {
    let (s, _) = super::ray_triangle_intersection::schedule_of(cfg);
    LatencyTable::from_fn(|e| s.exit_step[&e] + 1)
}

/// [`latency_table`], or the configuration's problems if it cannot be built.
pub fn try_latency_table(cfg: &Config) -> anyhow::Result<LatencyTable> {
    cfg.validate()?;
    Ok(latency_table(cfg))
}

/// The latency of `exit` on configuration `cfg` ([`latency_table`]).
pub fn latency(cfg: &Config, exit: Exit) -> u32 {
    latency_table(cfg).of(exit)
}

/// Cycles one back-to-back transaction that leaves by `exit` occupies the
/// unit of configuration `cfg` (`LatencyTable::transaction_cycles`).
pub fn transaction_cycles(cfg: &Config, exit: Exit) -> u32 {
    latency_table(cfg).transaction_cycles(cfg, exit)
}

/// The configurations [`contracts`] lists: every preset, and each with its
/// forwarding and its kind of schedule turned round (where that can be
/// built), named `PRESET`, `PRESET+forwarding`/`PRESET-forwarding` and
/// `PRESET/list`/`PRESET/sequential`.
pub fn contract_configs() -> Vec<Config> {
    let mut v = vec![];
    for p in PRESETS {
        let fwd = Config {
            name: format!("{}{}forwarding", p.name, if p.forwarding { "-" } else { "+" }).into(),
            forwarding: !p.forwarding,
            ..p.clone()
        };
        let other = match p.scheduling {
            Scheduling::List => Scheduling::Sequential,
            Scheduling::Sequential => Scheduling::List,
        };
        let sched = Config {
            name: format!("{}/{}", p.name, format!("{other:?}").to_lowercase()).into(),
            scheduling: other,
            ..p.clone()
        };
        v.push(p.clone());
        // The names hold `+`, `-` and `/`, which `validate` refuses in a
        // name (it names files); the parameters are what must be buildable.
        for c in [fwd, sched] {
            if (Config { name: "check".into(), ..c.clone() }).problems().is_empty() {
                v.push(c);
            }
        }
    }
    v
}

/// The latency contracts, one tab-separated line a configuration of
/// [`contract_configs`]: what the schedule depends on, then the latency of
/// every exit. `raytri verilog --out rtl/generated` writes it as
/// `latencies.tsv`; `testbench/generated.rs` diffs the committed copy, so a
/// change of the scheduler or of an FPU latency that moves a latency shows
/// in review.
pub fn contracts() -> String {
    let mut o = String::from(
        "# The latency per exit of the presets and their neighbours, in cycles from the start strobe's\n\
         # edge to done_o's (SPEC §3), as each configuration's schedule gives it (rtl/accel/latency.rs).\n\
         # Written by `raytri verilog --out rtl/generated`; testbench/generated.rs diffs it.\n\
         configuration\tfpu\tforwarding\tscheduling\toverlap_load\tfewest_registers\tparallel\tu\tv\tt\thit\n",
    );
    for c in contract_configs() {
        let l = latency_table(&c);
        o.push_str(&format!(
            "{}\t{}\t{}\t{:?}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n",
            c.name,
            c.fpu.tag(),
            c.forwarding,
            c.scheduling,
            c.overlap_load,
            c.fewest_registers,
            l.parallel,
            l.u,
            l.v,
            l.t,
            l.hit
        ));
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_exits_in_order() {
        for cfg in PRESETS {
            let t = latency_table(&cfg);
            let miss = [t.parallel, t.u, t.v, t.t];
            assert!(miss.windows(2).all(|w| w[0] <= w[1]), "{}: {t:?}", cfg.name);
            assert_eq!(t.t, t.hit, "{}: the hit is decided with t > EPSILON", cfg.name);
        }
    }

    #[test]
    fn a_configuration_that_cannot_be_built_has_no_latency() {
        let bad = Config { fpu: raytri_spec::config::FpuConfig { depth: 7, ..PRESETS[0].fpu }, ..PRESETS[0].clone() };
        let e = try_latency_table(&bad).unwrap_err();
        assert!(format!("{e:#}").contains("depth"), "{e:#}");
    }
}
