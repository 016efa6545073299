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

    /// The measured rows that claim something: their netlist agreed and
    /// their Verilog is today's ([`Figures::doubt`]).
    pub fn claimed(&self) -> impl Iterator<Item = (&Row, &Figures)> {
        self.measured().filter(|(_, f)| f.doubt().is_none())
    }

    /// The picture's points: one per claimed row.
    pub fn points(&self) -> Vec<picture::Point> {
        self.claimed()
            .map(|(r, f)| picture::Point { label: r.config.clone(), time_us: f.worst.time_us, area: f.nand2 })
            .collect()
    }

    /// The points of target `name`: one per claimed row that fits it, its
    /// worst-case time at that target's Fmax.
    pub fn points_on(&self, name: &str) -> Vec<picture::Point> {
        self.claimed()
            .filter_map(|(r, f)| {
                let t = f.on(name)?.figures()?;
                Some(picture::Point { label: r.config.clone(), time_us: t.worst.time_us, area: f.nand2 })
            })
            .collect()
    }

    /// The first target (the rows' main figures).
    pub fn first_target(&self) -> synth::Target {
        self.targets.first().and_then(|t| synth::Target::parse(t).ok()).unwrap_or_default()
    }

    /// The SVG picture (of the first target).
    pub fn to_svg(&self) -> String {
        self.svg_of(self.first_target(), &self.points())
    }

    fn svg_of(&self, t: synth::Target, points: &[picture::Point]) -> String {
        picture::svg(
            points,
            "raytri explore: area against worst-case time per intersection",
            &format!("{} post-route Fmax, median of {} seed(s); NAND2 eq. on synth/cells.lib", t.part(), self.seeds.len()),
        )
    }

    /// The pictures of the targets after the first: (file name
    /// `explore-<target>.svg`, SVG) each.
    pub fn further_svgs(&self) -> Vec<(String, String)> {
        self.targets
            .iter()
            .skip(1)
            .filter_map(|n| synth::Target::parse(n).ok())
            .map(|t| (format!("explore-{t}.svg"), self.svg_of(t, &self.points_on(t.name()))))
            .collect()
    }

    /// Writes `explore.json`, `explore.md` and `explore.svg` into `dir`
    /// (and `explore-<target>.svg` for each target after the first).
    pub fn write(&self, dir: &Path) -> Result<[PathBuf; 3]> {
        let paths = [dir.join("explore.json"), dir.join("explore.md"), dir.join("explore.svg")];
        std::fs::write(&paths[0], serde_json::to_string_pretty(self)? + "\n")
            .with_context(|| format!("cannot write {}", paths[0].display()))?;
        std::fs::write(&paths[1], self.to_markdown()).with_context(|| format!("cannot write {}", paths[1].display()))?;
        std::fs::write(&paths[2], self.to_svg()).with_context(|| format!("cannot write {}", paths[2].display()))?;
        for (name, svg) in self.further_svgs() {
            std::fs::write(dir.join(&name), svg).with_context(|| format!("cannot write {}", dir.join(&name).display()))?;
        }
        Ok(paths)
    }

    /// The table per target (two or more targets; empty otherwise): each
    /// configuration's cells, DSP blocks, Fmax, throughput, area × time and
    /// FoM on every target, or that it does not fit, or why it failed.
    pub fn per_target(&self) -> String {
        let mut o = String::new();
        if self.targets.len() < 2 {
            return o;
        }
        let refname = self.reference.as_deref().unwrap_or("–");
        let _ = writeln!(o, "### Per FPGA target (`--targets {}`)\n", self.targets.join(","));
        let _ = writeln!(
            o,
            "| configuration | target | logic cells | DSP blocks (MULT18X18D) | Fmax (median of {}) | critical path | best | worst | \
             scene mean | area × time, scene (NAND2·µs) | FoM rel. to {refname} on the target |",
            self.seeds.len()
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|");
        for (r, f) in self.measured() {
            let name = match f.doubt() {
                Some(_) => format!("**{}** (not claimed)", r.config),
                None => format!("**{}**", r.config),
            };
            for t in &f.targets {
                let _ = match &t.fit {
                    Fit::Fits(x) => writeln!(
                        o,
                        "| {name} | `{}` | {} {} / {} | {} | {:.2} MHz | {} → {} ({:.1} ns) | {}/s | {}/s | {}/s | {} | {} |",
                        t.target,
                        x.logic_cell,
                        x.logic_cells,
                        x.logic_cells_available,
                        x.dsp_blocks.map_or("–".into(), |d| format!("{d} / {}", x.dsp_blocks_available.unwrap_or(0))),
                        x.fmax_mhz,
                        x.critical_path.from,
                        x.critical_path.to,
                        x.critical_path.ns,
                        si(x.best.per_s),
                        si(x.worst.per_s),
                        si(x.scene_mean.per_s),
                        thousands(x.area_time_mean),
                        x.fom_rel.map_or("–".into(), |e| format!("{e:.3}")),
                    ),
                    Fit::DoesNotFit { over } => writeln!(
                        o,
                        "| {name} | `{}` | **does not fit**: {} (nextpnr's device utilisation) | – | – | – | – | – | – | – | – |",
                        t.target,
                        over.join(", ")
                    ),
                    Fit::Failed { reason } => writeln!(
                        o,
                        "| {name} | `{}` | failed: {} | – | – | – | – | – | – | – | – |",
                        t.target,
                        reason.lines().next().unwrap_or("").replace('|', "\\|")
                    ),
                };
            }
        }
        let pics: Vec<String> = self.further_svgs().into_iter().map(|(n, _)| format!("`{n}`")).collect();
        let _ = writeln!(
            o,
            "\nThroughput, area × time and FoM at each target's own Fmax (area and energy: the row's NAND2 and toggles). \
             The Pareto picture of the first target is `explore.svg`; of the others {}.\n",
            pics.join(", ")
        );
        o
    }

    /// The Markdown page: the table, the netlist and FoM table, the
    /// targets, the failed rows, the thesis' Xtensa configurations, the method.
    pub fn to_markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "## Design space: the generator's configurations\n");
        let _ = writeln!(
            o,
            "Made by `{}`, started {}, {:.0} s; {}; {}.\n",
            self.invocation,
            self.started,
            self.seconds,
            self.machine,
            crate::figures::machine::source(self.commit.as_deref())
        );
        if self.shard != crate::campaign::Shard::WHOLE {
            let _ = writeln!(
                o,
                "**Shard {} only**: the configurations {}, {} + {}, … of the list (`raytri merge` puts the shards together).\n",
                self.shard, self.shard.index, self.shard.index, self.shard.count
            );
        }
        let n = self.seeds.len();
        let _ = writeln!(
            o,
            "| configuration | parameters | NAND2 eq. | {} | Fmax (median of {n}) | critical path | latency parallel/u/v/t/hit | \
             best | worst | scene mean | area × time, worst (NAND2·µs) | area × time, scene |",
            super::targets::lcs_label(self.first_target())
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|");
        for r in &self.rows {
            match &r.outcome {
                Outcome::Measured(f) => {
                    let l = f.latency;
                    let _ = writeln!(
                        o,
                        "| **{}**{} | {} | {} | {} / {} | {:.2} MHz | {} → {} ({:.1} ns) | {}/{}/{}/{}/{} | {}/s | {}/s | {}/s | {} | {} |",
                        r.config,
                        f.doubt().map_or(String::new(), |why| format!(" (**not claimed**: {why})")),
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
        for (k, r) in self.rows.iter().enumerate() {
            let measured = |t: &&super::table::Row| matches!(t.outcome, Outcome::Measured(_));
            if let Some(twin) = self.rows[..k].iter().filter(measured).find(|t| measured(&r) && t.design.serial_design() == r.design.serial_design()) {
                let _ = writeln!(
                    o,
                    "`{}`'s serial top is `{}`'s design (they differ in the stream top only): its row repeats that measurement.\n",
                    r.config, twin.config
                );
            }
        }
        let _ = writeln!(
            o,
            "Throughput: intersections/s at the configuration's own Fmax, counting the load: Fmax / ({} + latency), \
             or Fmax / (latency + 1) with the overlapped load (the next request's words come while the unit computes). \
             Scene mean: {} (`{}`).\n",
            self.load_cycles, self.scene.label, self.scene.command
        );
        o.push_str(&self.per_target());
        o.push_str(&self.stream_markdown());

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
                match (nl.agrees, f.doubt()) {
                    (true, None) => format!("{} of {} requests agree", nl.requests, nl.requests),
                    (true, Some(why)) => format!("{} of {} requests agree; **not claimed**: {why}", nl.requests, nl.requests),
                    (false, _) => format!(
                        "**DISAGREES** ({} of {} requests: {} answer(s) vs golden, {} latency(ies) vs its table)",
                        nl.mismatch_count, nl.requests, nl.wrong_answers, nl.wrong_latencies
                    ),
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
    /// in the worst case, ≤ 15,000 NAND2), each against the best row that
    /// claims something ([`Table::claimed`]). When the best measured row is
    /// one that claims nothing (its netlist disagrees, its Verilog is not
    /// today's) and no claimed row meets the target, the result is `not met:`
    /// and why.
    pub fn targets(&self) -> String {
        let mut o = String::from("### Targets\n\n| target | best configuration | value | result |\n|---|---|---:|---|\n");
        let n = self.seeds.len();
        let dff = synth::liberty_areas(synth::CELLS_LIB).get("DFF").copied().unwrap_or(f64::NAN);
        let targets: [Target; 3] = [
            Target {
                what: format!(
                    "post-route Fmax ≥ 50 MHz, {} {}, median of {n} seed(s){}",
                    self.first_target().short(),
                    self.first_target().package(),
                    if n == 3 { "" } else { " (the target asks for 3)" }
                ),
                key: |f| f.fmax_mhz,
                more_is_better: true,
                bound: 50.0,
                value: |f| format!("{:.2} MHz", f.fmax_mhz),
                missed: Box::new(|f| {
                    format!(
                        "**missed** by {:.2} MHz ({:.0} %); limited by the critical path {} → {} ({:.1} ns)",
                        50.0 - f.fmax_mhz,
                        (50.0 - f.fmax_mhz) / 50.0 * 100.0,
                        f.critical_path.from,
                        f.critical_path.to,
                        f.critical_path.ns
                    )
                }),
            },
            Target {
                what: "≥ 600 k intersections/s in the worst case, own Fmax, load counted".into(),
                key: |f| f.worst.per_s,
                more_is_better: true,
                bound: 600e3,
                value: |f| format!("{}/s", si(f.worst.per_s)),
                missed: Box::new(|f| {
                    format!(
                        "**missed** by {}/s ({:.0} %): {:.0} cycles per worst-case intersection ({:.0} load + {:.0} latency) at {:.2} MHz; \
                         600 k/s needs Fmax ≥ {:.1} MHz at these cycles, or ≤ {:.0} cycles at this Fmax",
                        si(600e3 - f.worst.per_s),
                        (600e3 - f.worst.per_s) / 600e3 * 100.0,
                        f.worst.cycles,
                        f.worst.cycles - f.worst.latency,
                        f.worst.latency,
                        f.fmax_mhz,
                        600e3 * f.worst.cycles / 1e6,
                        f.fmax_mhz * 1e6 / 600e3
                    )
                }),
            },
            Target {
                what: "≤ 15,000 NAND2 equivalents".into(),
                key: |f| f.nand2,
                more_is_better: false,
                bound: 15_000.0,
                value: |f| thousands(f.nand2),
                missed: Box::new(move |f| {
                    format!(
                        "**missed** by {} ({:.0} %); {} flip-flops = {} NAND2 eq. of it",
                        thousands(f.nand2 - 15_000.0),
                        (f.nand2 - 15_000.0) / 15_000.0 * 100.0,
                        f.flops,
                        thousands(f.flops as f64 * dff)
                    )
                }),
            },
        ];
        for t in &targets {
            let best = |rows: &mut dyn Iterator<Item = (&Row, &Figures)>| -> Option<(String, Figures)> {
                rows.max_by(|a, b| {
                    let (x, y) = ((t.key)(a.1), (t.key)(b.1));
                    if t.more_is_better {
                        x.total_cmp(&y)
                    } else {
                        y.total_cmp(&x)
                    }
                })
                .map(|(r, f)| (r.config.clone(), f.clone()))
            };
            let meets = |f: &Figures| if t.more_is_better { (t.key)(f) >= t.bound } else { (t.key)(f) <= t.bound };
            let claimed = best(&mut self.claimed());
            let measured = best(&mut self.measured());
            let (name, f, result) = match (claimed, measured) {
                (Some((c, f)), _) if meets(&f) => (c, f, "met".to_string()),
                (claimed, Some((m, g))) if g.doubt().is_some() => {
                    let why = g.doubt().unwrap_or_default();
                    let next = claimed.map_or(String::new(), |(c, f)| {
                        format!("; the best row claimed, `{c}` ({}): {}", (t.value)(&f), (t.missed)(&f))
                    });
                    (m, g, format!("**not met: {why}**{next}"))
                }
                (Some((c, f)), _) => {
                    let why = (t.missed)(&f);
                    (c, f, why)
                }
                (None, _) => continue,
            };
            let _ = writeln!(o, "| {} | `{name}` | {} | {result} |", t.what, (t.value)(&f));
        }
        o.push_str(
            "\nOnly the configurations measured in this run count; a failed row is not a measurement, and a row whose \
             netlist disagrees with the golden model or with its latency table, or whose Verilog is not what the \
             generator emits today, claims nothing (no FoM, no target met).\n\n",
        );
        o
    }
}

/// One design-space target: the figure it is about, its bound, how it is
/// printed and what a miss says.
struct Target {
    what: String,
    key: fn(&Figures) -> f64,
    more_is_better: bool,
    bound: f64,
    value: fn(&Figures) -> String,
    missed: Box<dyn Fn(&Figures) -> String>,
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
