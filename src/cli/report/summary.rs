//! The Summary table at the top of the results page: the headline figures,
//! each read from the JSON of the step that made it.
use super::step::Step;
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;

/// The headline figures, each with the section and command it comes from,
/// read from the steps' JSON (nothing typed).
pub(super) fn summary(steps: &[Step], synth_report: Option<&Path>) -> Result<String> {
    use raytri::figures::throughput::{thesis_asic, SynthSummary, ACCELERATOR};
    use raytri::figures::{si, thousands};
    let mut rows: Vec<[String; 4]> = Vec::new();
    let sec = |title: &str| {
        steps
            .iter()
            .position(|s| s.title.starts_with(title))
            .map(|i| (i + 1, &steps[i]))
    };
    if let (Some(p), Some((i, st))) = (synth_report, sec("Synthesis")) {
        {
            // A report that does not read is an error naming it, not a row left out.
            let s = SynthSummary::read(p, ACCELERATOR)?;
            let src = format!("§{i} `{}`", st.command());
            if let Some(f) = s.fmax_mhz {
                rows.push([
                    format!(
                        "Fmax, iCE40 {}, post-route, median of {} seed(s)",
                        s.device,
                        s.seeds.len()
                    ),
                    format!("{f:.2} MHz"),
                    format!("{} MHz (180 nm ASIC)", thesis_asic::MHZ),
                    src.clone(),
                ]);
            }
            rows.push([
                "Area, NAND2 equivalents (synth/cells.lib; CMOS transistors / 4)".into(),
                format!("{} ({})", thousands(s.nand2), thousands(s.cmos_nand2)),
                format!("{} gate equivalents", thousands(thesis_asic::GATE_EQUIVALENTS)),
                src.clone(),
            ]);
            if let Some((u, a)) = s.lcs {
                rows.push(["iCE40 logic cells".into(), format!("{u} / {a}"), "–".into(), src]);
            }
        }
    }
    if let Some((i, st)) = sec("Throughput") {
        if let Some(j) = &st.json {
            let src = format!("§{i} `{}`", st.command());
            let j: raytri::figures::throughput::json::Throughput = serde_json::from_value(j.clone())
                .with_context(|| format!("{}: not the throughput.json of this version", st.command()))?;
            let by_exit = |field: &str, m: &std::collections::BTreeMap<String, u64>| -> Result<Vec<u64>> {
                raytri_golden::model::Exit::ALL
                    .iter()
                    .map(|e| {
                        m.get(e.name()).copied().with_context(|| {
                            format!("{}: throughput.json has no field `{field}.{}`", st.command(), e.name())
                        })
                    })
                    .collect()
            };
            let lat = by_exit("latency_by_exit", &j.latency_by_exit)?;
            let load = by_exit("load_cycles_by_exit", &j.load_cycles_by_exit)?;
            let load = if load.iter().all(|&l| l == load[0]) {
                format!("{} load cycle(s)", load[0])
            } else {
                format!("load cycles {}", load.iter().map(u64::to_string).collect::<Vec<_>>().join("/"))
            };
            rows.push([
                format!("Latency per exit, cycles (+ {load} per intersection, {})", j.configuration),
                raytri_golden::model::Exit::ALL
                    .iter()
                    .zip(&lat)
                    .map(|(e, l)| format!("{} {l}", e.name()))
                    .collect::<Vec<_>>()
                    .join(", "),
                format!(
                    "hit {}, early miss ≈{} (load not stated)",
                    thesis_asic::WORST_CYCLES,
                    thesis_asic::BEST_CYCLES
                ),
                src.clone(),
            ]);
            let mhz = j.clock_mhz;
            for r in &j.rows {
                let case = r.case.as_str();
                if !(case == "best" || case == "worst" || case.starts_with("mean")) {
                    continue;
                }
                let thesis = match case {
                    "best" => format!("{}/s", si(thesis_asic::BEST_PER_S)),
                    "worst" => format!("{}/s", si(thesis_asic::WORST_PER_S)),
                    _ => "–".into(),
                };
                rows.push([
                    format!("Intersections/s, {case}, stream-bound (compute-bound) at {mhz:.2} MHz"),
                    format!(
                        "{}/s ({}/s)",
                        si(r.stream_bound_per_s),
                        si(r.compute_bound_per_s)
                    ),
                    thesis,
                    src.clone(),
                ]);
            }
        }
    }
    if let Some((i, st)) = sec("Simulation speed") {
        if let Some(j) = &st.json {
            let src = format!("§{i} `{}`", st.command());
            let j: raytri::figures::bench::json::Bench = serde_json::from_value(j.clone())
                .with_context(|| format!("{}: not the bench.json of this version", st.command()))?;
            for e in &j.engines {
                let name = e.name.as_str();
                let value = match (e.status.as_str(), e.intersections_per_s) {
                    ("ran", Some(rate)) => format!(
                        "{}/s{}{}",
                        si(rate),
                        e.cycles_per_s.map(|c| format!(", {} cycles/s", si(c))).unwrap_or_default(),
                        if name == "golden" {
                            " (the reference)"
                        } else if e.agrees == Some(true) {
                            ", answers = golden, bit for bit"
                        } else {
                            ", **answers DIFFER from golden**"
                        }
                    ),
                    ("ran", None) => anyhow::bail!("{}: engine {name} ran but has no rate", st.command()),
                    (s, _) => format!("**{s}**"),
                };
                rows.push([format!("Simulation speed, {name}"), value, "–".into(), src.clone()]);
            }
        }
    }
    if rows.is_empty() {
        return Ok(String::new());
    }
    let mut o =
        String::from("## Summary\n\n| figure | this design | the thesis (cited) | made by |\n|---|---:|---:|---|\n");
    for r in rows {
        let _ = writeln!(o, "| {} | {} | {} | {} |", r[0], r[1], r[2], r[3]);
    }
    o.push_str("\nEach figure is read from the JSON of the command in its row (section §N below).\n\n");
    Ok(o)
}
