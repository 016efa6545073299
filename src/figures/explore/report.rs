//! The explore table's files: reading and writing `explore.json`, the
//! Markdown page (the tables, the targets, the thesis' Xtensa
//! configurations) and the picture.
use super::picture;
use super::table::*;
use crate::figures::{si, thousands};
use anyhow::{Context, Result};
use raytri_flow::synth;
use raytri_golden::model::Exit;
use raytri_spec::thesis;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
impl Table {
    /// Reads `DIR/explore.json`.
    pub fn read(path: &Path) -> Result<Table> {
        let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        serde_json::from_str(&t).with_context(|| format!("{} is not an explore table (explore.json)", path.display()))
    }

    /// The measured rows, with their figures.
    pub fn measured(&self) -> impl Iterator<Item = (&Row, &Figures)> {
        self.rows.iter().filter_map(|r| match &r.outcome {
            Outcome::Measured(f) => Some((r, f.as_ref())),
            Outcome::Failed { .. } => None,
        })
    }

    /// The picture's points: one per measured row.
    pub fn points(&self) -> Vec<picture::Point> {
        self.measured()
            .map(|(r, f)| picture::Point { label: r.config.clone(), time_us: f.worst.time_us, area: f.nand2 })
            .collect()
    }

    /// The SVG picture.
    pub fn to_svg(&self) -> String {
        picture::svg(
            &self.points(),
            "raytri explore: area against worst-case time per intersection",
            &format!("iCE40 HX8K post-route Fmax, median of {} seed(s); NAND2 eq. on synth/cells.lib", self.seeds.len()),
        )
    }

    /// Writes `explore.json`, `explore.md` and `explore.svg` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<[PathBuf; 3]> {
        let paths = [dir.join("explore.json"), dir.join("explore.md"), dir.join("explore.svg")];
        std::fs::write(&paths[0], serde_json::to_string_pretty(self)? + "\n")
            .with_context(|| format!("cannot write {}", paths[0].display()))?;
        std::fs::write(&paths[1], self.to_markdown()).with_context(|| format!("cannot write {}", paths[1].display()))?;
        std::fs::write(&paths[2], self.to_svg()).with_context(|| format!("cannot write {}", paths[2].display()))?;
        Ok(paths)
    }

    /// The Markdown page: the table, the netlist and FoM table, the
    /// targets, the failed rows, the thesis' Xtensa configurations, the method.
    pub fn to_markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "## Design space: the generator's configurations\n");
        let _ = writeln!(
            o,
            "Made by `{}`, started {}, {:.0} s; {}; commit `{}`.\n",
            self.invocation,
            self.started,
            self.seconds,
            self.machine,
            self.commit.as_deref().unwrap_or("unknown")
        );
        let n = self.seeds.len();
        let _ = writeln!(
            o,
            "| configuration | parameters | NAND2 eq. | iCE40 LCs | Fmax (median of {n}) | critical path | latency parallel/u/v/t/hit | \
             best | worst | scene mean | area × time, worst (NAND2·µs) | area × time, scene |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|");
        for r in &self.rows {
            match &r.outcome {
                Outcome::Measured(f) => {
                    let l = f.latency;
                    let _ = writeln!(
                        o,
                        "| **{}** | {} | {} | {} / {} | {:.2} MHz | {} → {} ({:.1} ns) | {}/{}/{}/{}/{} | {}/s | {}/s | {}/s | {} | {} |",
                        r.config,
                        r.parameters,
                        thousands(f.nand2),
                        f.ice40_lcs,
                        f.ice40_lcs_available,
                        f.fmax_mhz,
                        f.critical_path.from,
                        f.critical_path.to,
                        f.critical_path.ns,
                        l.parallel,
                        l.u,
                        l.v,
                        l.t,
                        l.hit,
                        si(f.best.per_s),
                        si(f.worst.per_s),
                        si(f.scene_mean.per_s),
                        thousands(f.area_time_worst),
                        thousands(f.area_time_mean),
                    );
                }
                Outcome::Failed { stage, .. } => {
                    let _ = writeln!(
                        o,
                        "| **{}** | {} | failed ({stage}) | – | – | – | – | – | – | – | – | – |",
                        r.config, r.parameters
                    );
                }
            }
        }
        let _ = writeln!(o);
        for r in self.rows.iter().filter(|r| r.origin != "preset") {
            let _ = writeln!(o, "`{}` is read from {}.\n", r.config, r.origin.trim_start_matches("file "));
        }
        let _ = writeln!(
            o,
            "Throughput: intersections/s at the configuration's own Fmax, counting the load: Fmax / ({} + latency), \
             or Fmax / (latency + 1) with the overlapped load (the next request's words come while the unit computes). \
             Scene mean: {} (`{}`).\n",
            self.load_cycles, self.scene.label, self.scene.command
        );

        // The netlist, energy and FoM.
        let refname = self.reference.as_deref().unwrap_or("–");
        let _ = writeln!(o, "### Gate-level netlist: bit for bit, toggles, FoM\n");
        let _ = writeln!(
            o,
            "| configuration | netlist vs golden + cycle model | nets | toggles / intersection, by exit parallel/u/v/t/hit | \
             toggles / intersection, scene | energy (rel. to {refname}) | time, scene (µs) | **FoM = 1/(area·energy·time), rel. to {refname}** |"
        );
        let _ = writeln!(o, "|---|---|---:|---|---:|---:|---:|---:|");
        for (r, f) in self.measured() {
            let nl = &f.netlist;
            let by: Vec<String> = Exit::ALL
                .iter()
                .map(|e| nl.toggles_by_exit.get(e.name()).map_or("–".into(), |t| thousands(*t)))
                .collect();
            let _ = writeln!(
                o,
                "| **{}** | {} | {} | {} | {} | {} | {:.3} | **{}** |",
                r.config,
                if nl.agrees {
                    format!("{} of {} requests agree", nl.requests, nl.requests)
                } else {
                    format!("**DISAGREES** ({} of {} requests)", nl.mismatch_count, nl.requests)
                },
                thousands(nl.nets as f64),
                by.join(" / "),
                thousands(nl.toggles_scene),
                f.energy_rel.map_or("–".into(), |e| format!("{e:.3}")),
                f.scene_mean.time_us,
                f.fom_rel.map_or("–".into(), |e| format!("{e:.3}")),
            );
        }
        let _ = writeln!(o);
        let by: Vec<String> = self.sample.by_exit.iter().map(|(e, n)| format!("{e} {n}")).collect();
        let _ = writeln!(
            o,
            "Sample: {} requests (by exit: {}), drawn with seed {} from the categories {} of sim/rti_cases.rs.\n",
            self.sample.requests,
            by.join(", "),
            self.sample.seed,
            self.sample.categories.join(", ")
        );

        o.push_str(&self.targets());

        let failed: Vec<&Row> = self.rows.iter().filter(|r| matches!(r.outcome, Outcome::Failed { .. })).collect();
        if !failed.is_empty() {
            let _ = writeln!(o, "### Failed rows\n");
            for r in failed {
                if let Outcome::Failed { stage, reason } = &r.outcome {
                    let _ = writeln!(o, "- `{}` ({stage}): {}", r.config, reason.replace('\n', " "));
                }
            }
            let _ = writeln!(o);
        }
        let mism: Vec<(&Row, &Figures)> = self.measured().filter(|(_, f)| !f.netlist.agrees).collect();
        if !mism.is_empty() {
            let _ = writeln!(o, "### Netlist mismatches\n");
            for (r, f) in mism {
                for m in &f.netlist.mismatches {
                    let _ = writeln!(o, "- `{}`: {m}", r.config);
                }
            }
            let _ = writeln!(o);
        }

        o.push_str(&thesis_xtensa_markdown());
        let _ = writeln!(o, "### Method\n\n{}", self.method);
        o
    }

    /// The three design-space targets (Fmax ≥ 50 MHz, ≥ 600 k intersections/s
    /// in the worst case, ≤ 15,000 NAND2), each against the best measured row.
    pub fn targets(&self) -> String {
        let mut o = String::from("### Targets\n\n| target | best configuration | value | result |\n|---|---|---:|---|\n");
        let best = |key: &dyn Fn(&Figures) -> f64, max: bool| {
            self.measured().max_by(|a, b| {
                let (x, y) = (key(a.1), key(b.1));
                if max {
                    x.total_cmp(&y)
                } else {
                    y.total_cmp(&x)
                }
            })
        };
        let n = self.seeds.len();
        if let Some((r, f)) = best(&|f| f.fmax_mhz, true) {
            let ok = f.fmax_mhz >= 50.0;
            let _ = writeln!(
                o,
                "| post-route Fmax ≥ 50 MHz, HX8K ct256, median of {n} seed(s){} | `{}` | {:.2} MHz | {} |",
                if n == 3 { "" } else { " (the target asks for 3)" },
                r.config,
                f.fmax_mhz,
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {:.2} MHz ({:.0} %); limited by the critical path {} → {} ({:.1} ns)",
                        50.0 - f.fmax_mhz,
                        (50.0 - f.fmax_mhz) / 50.0 * 100.0,
                        f.critical_path.from,
                        f.critical_path.to,
                        f.critical_path.ns
                    )
                }
            );
        }
        if let Some((r, f)) = best(&|f| f.worst.per_s, true) {
            let ok = f.worst.per_s >= 600e3;
            let _ = writeln!(
                o,
                "| ≥ 600 k intersections/s in the worst case, own Fmax, load counted | `{}` | {}/s | {} |",
                r.config,
                si(f.worst.per_s),
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {}/s ({:.0} %): {:.0} cycles per worst-case intersection ({} load + {:.0} latency, or latency + 1 overlapped) at {:.2} MHz; \
                         600 k/s needs Fmax ≥ {:.1} MHz at these cycles, or ≤ {:.0} cycles at this Fmax",
                        si(600e3 - f.worst.per_s),
                        (600e3 - f.worst.per_s) / 600e3 * 100.0,
                        f.worst.cycles,
                        self.load_cycles,
                        f.worst.latency,
                        f.fmax_mhz,
                        600e3 * f.worst.cycles / 1e6,
                        f.fmax_mhz * 1e6 / 600e3
                    )
                }
            );
        }
        if let Some((r, f)) = best(&|f| f.nand2, false) {
            let ok = f.nand2 <= 15_000.0;
            let _ = writeln!(
                o,
                "| ≤ 15,000 NAND2 equivalents | `{}` | {} | {} |",
                r.config,
                thousands(f.nand2),
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {} ({:.0} %); {} flip-flops = {} NAND2 eq. of it",
                        thousands(f.nand2 - 15_000.0),
                        (f.nand2 - 15_000.0) / 15_000.0 * 100.0,
                        f.flops,
                        thousands(f.flops as f64 * synth::liberty_areas(synth::CELLS_LIB).get("DFF").copied().unwrap_or(f64::NAN))
                    )
                }
            );
        }
        o.push_str("\nOnly the configurations measured in this run count; a failed row is not a measurement.\n\n");
        o
    }
}

/// The thesis' Tables 3 and 10 (its four Xtensa configurations), cited.
pub fn thesis_xtensa_markdown() -> String {
    let mut o = String::from(
        "### Beside the thesis' four Xtensa configurations (cited: Table 3, chapter 4.3.1; FoM: Table 10, chapter 5.1.2)\n\n",
    );
    let _ = writeln!(
        o,
        "| configuration | MHz | pipeline stages | memory interface (bits) | AR registers | FLIX | prefetch | FPU | area (gates) | area (mm²) | power (mW) | FoM rel. to Controle: default / teapot / bunny / cube |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|---|---|---|---:|---:|---:|---|");
    let yn = |b: bool| if b { "yes" } else { "no" };
    for c in thesis::XTENSA_CONFIGS {
        let fom: Vec<String> = c.fom_rel.iter().map(|x| format!("{x}")).collect();
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {} |",
            c.name,
            c.mhz,
            c.pipeline_stages,
            c.memory_bits,
            c.ar_registers,
            yn(c.flix),
            yn(c.prefetch),
            yn(c.fpu),
            thousands(c.gates),
            c.area_mm2,
            c.power_mw,
            fom.join(" / ")
        );
    }
    let v: Vec<String> = thesis::VHDL_FOM_REL.iter().map(|x| format!("{x:.3e}")).collect();
    let _ = writeln!(
        o,
        "\nThe thesis' figures as printed (28 nm HPM, Xtensa Xplorer's estimates; the power \"does not consider the \
         execution of the applications\"). Its FoM = 1 / (area · energy · time), with gates, mJ and ms of each \
         scene's run, normalized to Controle; its VHDL accelerator's row in Table 10 is {} (best case applied to each \
         scene). Table 3's text extraction reads 871 MHz for Controle_FPU, its text 874 MHz. The FoM of the table \
         above is of the same form, relative to `default`: area in NAND2 equivalents, energy as net toggles per \
         intersection of the gate-level netlist, time per intersection over the scene; the two are not on one scale.\n",
        v.join(" / ")
    );
    o
}

// ---------------------------------------------------------------------------
// The run
// ---------------------------------------------------------------------------
