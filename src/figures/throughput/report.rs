//! The figures' two forms: the Markdown tables with their captions
//! ([`Throughput::to_markdown`], [`Throughput::caption`]) and
//! `throughput.json` ([`Throughput::to_json`], schema [`super::json`]).
use super::*;
use crate::figures::{si, thousands};
use std::fmt::Write as _;

impl Throughput {
    /// The Markdown tables with their captions.
    pub fn to_markdown(&self) -> String {
        let f = self.clock.mhz;
        let mut o = String::new();
        let _ = writeln!(o, "## Throughput of one accelerator unit at {f:.2} MHz\n");
        let _ = writeln!(o, "Configuration `{}`.\n", self.config.label());
        let _ = writeln!(
            o,
            "| case | exit | latency (cycles) | compute-bound: Fmax / latency | load + latency (cycles) | \
             **stream-bound: Fmax / (load + latency)** | time per intersection, stream | stream-bound at the thesis' {} MHz | \
             stream top (§3a, {} word(s) a beat, {} lane(s)): II (cycles) | stream top: Fmax / II |",
            thesis_asic::MHZ,
            self.config.stream.words,
            self.config.stream.lanes
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
        for r in &self.rows {
            let lat = if r.latency.fract() == 0.0 {
                format!("{:.0}", r.latency)
            } else {
                format!("{:.2}", r.latency)
            };
            let st = if r.stream.fract() == 0.0 {
                format!("{:.0}", r.stream)
            } else {
                format!("{:.2}", r.stream)
            };
            let bold = matches!(r.case.as_str(), "best" | "worst") || r.case.starts_with("mean");
            let b = if bold { "**" } else { "" };
            let _ = writeln!(
                o,
                "| {b}{}{b} | {} | {lat} | {}/s | {st} | {b}{}/s{b} | {:.3} µs | {}/s | {} | {}/s |",
                r.case,
                r.what,
                si(r.compute_per_s(f)),
                si(r.stream_per_s(f)),
                r.stream / f,
                si(r.stream_per_s(thesis_asic::MHZ)),
                raytri_rtl::emit::fmt_ii(r.stream_top_ii),
                si(r.stream_top_per_s(self.clock.stream_mhz())),
            );
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "{}", self.caption());

        // Beside the thesis' accelerator.
        let _ = writeln!(o, "\n## Beside the thesis' accelerator\n");
        let _ = writeln!(
            o,
            "| case | thesis: cycles | thesis: time | thesis: intersections/s | this design: load + latency (cycles) | \
             this design: time at {f:.2} MHz | this design: intersections/s at {f:.2} MHz | this design at {} MHz | cycles: thesis ÷ this design |",
            thesis_asic::MHZ
        );
        let _ = writeln!(o, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
        let pairs = [
            (
                "best (early miss)",
                "best",
                format!("≈{}", thesis_asic::BEST_CYCLES),
                thesis_asic::BEST_CYCLES,
                thesis_asic::BEST_US,
                thesis_asic::BEST_PER_S,
            ),
            (
                "worst (hit)",
                "worst",
                thesis_asic::WORST_CYCLES.to_string(),
                thesis_asic::WORST_CYCLES,
                thesis_asic::WORST_US,
                thesis_asic::WORST_PER_S,
            ),
        ];
        for (label, case, cyc_txt, cyc, us, per_s) in pairs {
            let r = self.row(case).expect("best and worst rows");
            let _ = writeln!(
                o,
                "| {label} | {cyc_txt} | {us} µs | {}/s | {:.0} | {:.3} µs | {}/s | {}/s | {:.1} |",
                si(per_s),
                r.stream,
                r.stream / f,
                si(r.stream_per_s(f)),
                si(r.stream_per_s(thesis_asic::MHZ)),
                cyc as f64 / r.stream,
            );
        }
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "Thesis (chapter 5.1.1, cited): {} MHz in 180 nm (IBM CMRF7SF), {} gate equivalents, {} mm², {} mW; \
             hit: {} cycles = {} µs ({}/s), of which cross_product 2 × 131, dot_product 4 × 72, sub_vector 3 × 35, \
             the rest the top FSM (whose 36 states include the 15 load states; the thesis does not say whether its \
             cycle counts include the load, so this design's column counts it: load + latency). \
             This design: the clock above.{}",
            thesis_asic::MHZ,
            thousands(thesis_asic::GATE_EQUIVALENTS),
            thesis_asic::AREA_MM2,
            thesis_asic::POWER_MW,
            thesis_asic::WORST_CYCLES,
            thesis_asic::WORST_US,
            si(thesis_asic::WORST_PER_S),
            match self.clock.synth.as_ref() {
                Some(s) => format!(
                    " Area from the same synthesis report: {} NAND2 equivalents on synth/cells.lib (CMOS transistors / 4: {}){}. \
                     The columns at {} MHz show the cycle counts at the thesis' clock: this design was not built in 180 nm.",
                    thousands(s.nand2),
                    thousands(s.cmos_nand2),
                    s.lcs.map(|(u, a)| format!(", {u} of {a} iCE40 logic cells")).unwrap_or_default(),
                    thesis_asic::MHZ
                ),
                None => format!(
                    " The columns at {} MHz show the cycle counts at the thesis' clock: this design was not built in 180 nm.",
                    thesis_asic::MHZ
                ),
            }
        );

        // Beside Table 11.
        let _ = writeln!(o, "\n## Beside the thesis' Table 11 (rays/s)\n");
        let _ = writeln!(o, "| Table 11 item | work | rays/s | FoM (thesis) |");
        let _ = writeln!(o, "|---:|---|---:|---:|");
        let mut entries: Vec<(f64, String)> = TABLE_11
            .iter()
            .map(|t| {
                (
                    t.rays_per_s,
                    format!(
                        "| {} | {} | {} ({}/s) | {} |",
                        t.item,
                        t.work,
                        t.printed,
                        si(t.rays_per_s),
                        t.fom.unwrap_or("–")
                    ),
                )
            })
            .collect();
        for r in &self.rows {
            let case = r.case.as_str();
            if matches!(case, "best" | "worst") || case.starts_with("mean") {
                let rate = r.stream_per_s(f);
                entries.push((
                    rate,
                    format!(
                        "| – | **raytri, this design, {case}** ({}), stream-bound at {f:.2} MHz | **{}/s** | – |",
                        r.what,
                        si(rate)
                    ),
                ));
            }
        }
        entries.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (_, line) in entries {
            let _ = writeln!(o, "{line}");
        }
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "Table 11 rows: the thesis' figures as it printed them (its sources: item 1 the maker's figure, \
             2 the mean of the DRPU8 ASIC's Table 3 (FPS × rays per scene), 3 its Table 7, 4 the best case of its \
             Table 1, 5 the mean of its Table 1; items 6–9 the thesis' own). Item 6, like the raytri rows, counts \
             one ray as one ray–triangle test with the rest of the ray tracer assumed infinitely fast (the \
             thesis' assumption, chapter 5.1.1); it is the thesis' best case. Sorted by rays/s."
        );
        o
    }

    /// The caption of the throughput table: the method.
    pub fn caption(&self) -> String {
        let lat = raytri_rtl::accel::latency_table(&self.config);
        let mut c = format!(
            "Method: intersections/s = Fmax / cycles per intersection. Fmax: {}. \
             Latency per exit (cycles from the start strobe to `done_o`): the design's static schedule \
             (parallel {}, u {}, v {}, t {}, hit {}; rtl/accel/latency.rs), which testbench/accel.rs checks \
             against every simulated transaction. **Compute-bound** = Fmax / latency: the datapath alone, as if the \
             15 operands were already loaded. **Stream-bound** = Fmax / ({} + latency): the serial protocol takes the \
             15 words one per cycle plus the start strobe, and the next request's first word may come in the cycle \
             after `done_o`, so these {} load cycles bound one unit's stream of back-to-back intersections; with the \
             overlapped load (a protocol extension, `raytri info --config NAME`) the next request's words come while \
             the unit computes and a stream takes latency + 1 cycles an intersection. **Stream top** (SPEC §3a, \
             `ray_triangle_stream`, {} word(s) a beat, {} lane(s)) = its Fmax / II, II the cycles per request of an \
             unbroken stream (`raytri_spec::latency::StreamFigures`, measured by testbench/stream.rs; for a scene's \
             mean, of its mean latency); its clock: {}.",
            self.clock.source,
            lat.parallel,
            lat.u,
            lat.v,
            lat.t,
            lat.hit,
            raytri_spec::latency::LOAD_CYCLES,
            raytri_spec::latency::LOAD_CYCLES,
            self.config.stream.words,
            self.config.stream.lanes,
            match &self.clock.stream {
                Some((_, src)) => src.clone(),
                None => "the clock above (the synthesis report has no Fmax of the stream top)".into(),
            }
        );
        for m in &self.mixes {
            let parts: Vec<String> = Exit::ALL
                .iter()
                .zip(m.counts)
                .map(|(e, n)| format!("{} {}", e.name(), n))
                .collect();
            let _ = write!(
                c,
                " Mean ({}): {}, rendered with the golden engine (`{}`): its {} rays (primary, reflection, shadow) \
                 ran {} ray–triangle tests, by exit {}.",
                m.short,
                m.label,
                m.command,
                m.rays,
                m.tests(),
                parts.join(", ")
            );
        }
        if !self.mixes.is_empty() {
            c.push_str(
                " A mean row weights each exit's latency by its count of tests: rate = tests / Σ cycles \
                 (Fmax / mean latency), the rate of that workload, not the mean of the per-exit rates. With the BVH, \
                 only rays that reach the triangle's bounding box test it; every ray against every triangle is what \
                 the thesis' software did.",
            );
        }
        c
    }

    /// The figures as `throughput.json` holds them ([`json::Throughput`]).
    pub fn to_json(&self) -> json::Throughput {
        let f = self.clock.mhz;
        let by_exit = |v: &dyn Fn(Exit) -> u64| Exit::ALL.iter().map(|&e| (e.name().to_string(), v(e))).collect();
        json::Throughput {
            configuration: self.config.label(),
            clock_mhz: f,
            clock_source: self.clock.source.clone(),
            load_cycles_by_exit: by_exit(&|e| {
                (raytri_rtl::accel::transaction_cycles(&self.config, e) - raytri_rtl::accel::latency(&self.config, e)) as u64
            }),
            latency_by_exit: by_exit(&|e| raytri_rtl::accel::latency(&self.config, e) as u64),
            synth: self.clock.synth.as_ref().map(|s| json::Synth {
                design: s.design.clone(),
                invocation: s.invocation.clone(),
                device: s.device.clone(),
                fmax_median_mhz: s.fmax_mhz,
                seeds: s.seeds.iter().map(|&(seed, fmax_mhz)| json::Seed { seed, fmax_mhz }).collect(),
                logic_cells: s.lcs.map(|(used, available)| json::Used { used, available }),
                nand2_equivalents: s.nand2,
                cmos_nand2_equivalents: s.cmos_nand2,
            }),
            scenes: self
                .mixes
                .iter()
                .map(|m| json::Scene {
                    label: m.label.clone(),
                    short: m.short.clone(),
                    command: m.command.clone(),
                    rays: m.rays,
                    tests: m.tests(),
                    tests_by_exit: Exit::ALL.iter().zip(m.counts).map(|(e, n)| (e.name().to_string(), n)).collect(),
                    mean_latency: m.mean_latency(&self.config),
                })
                .collect(),
            rows: self
                .rows
                .iter()
                .map(|r| json::Row {
                    case: r.case.clone(),
                    what: r.what.clone(),
                    latency_cycles: r.latency,
                    stream_cycles: r.stream,
                    compute_bound_per_s: r.compute_per_s(f),
                    stream_bound_per_s: r.stream_per_s(f),
                    stream_bound_per_s_at_thesis_clock: r.stream_per_s(thesis_asic::MHZ),
                    stream_top_ii: r.stream_top_ii,
                    stream_top_per_s: r.stream_top_per_s(self.clock.stream_mhz()),
                })
                .collect(),
            thesis: json::Thesis {
                mhz: thesis_asic::MHZ,
                worst: json::Case { cycles: thesis_asic::WORST_CYCLES, us: thesis_asic::WORST_US, per_s: thesis_asic::WORST_PER_S },
                best: json::Case { cycles: thesis_asic::BEST_CYCLES, us: thesis_asic::BEST_US, per_s: thesis_asic::BEST_PER_S },
                gate_equivalents: thesis_asic::GATE_EQUIVALENTS,
                area_mm2: thesis_asic::AREA_MM2,
                power_mw: thesis_asic::POWER_MW,
                table_11: TABLE_11
                    .iter()
                    .map(|t| json::Table11 {
                        item: t.item,
                        work: t.work.into(),
                        rays_per_s: t.rays_per_s,
                        printed: t.printed.into(),
                        fom: t.fom.map(String::from),
                    })
                    .collect(),
            },
            caption: self.caption(),
        }
    }
}
