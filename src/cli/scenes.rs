//! `raytri scenes` — the thesis' Tables 5–8 redone: per scene, the workload,
//! the golden engine's speed here, and the accelerator's cycles and speed.
use anyhow::Result;
use raytri::render::{scene, trace};
use raytri_spec::thesis;
use raytri_sim::dut::{Backend, OpenDut};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Placeholder clock until synthesis reports this design's post-route Fmax:
/// the thesis' 180 nm ASIC clock (SPEC §1).
const PLACEHOLDER_MHZ: f64 = thesis::ASIC_MHZ;

#[derive(clap::Args)]
#[command(
    about = "Per-scene table: workload, golden-engine speed, accelerator cycles and speed, beside the thesis' figures",
    long_about = "Renders each scene with the golden engine and prints a Markdown table: triangles, \
rays traced, ray–triangle tests with the BVH and without (every ray against every triangle, as the \
thesis' software), render time and rays/s on this machine, the accelerator's cycles (cycle model of \
golden/cycle.rs: per test the 16-cycle serial load plus the exit's latency, tests back to back) \
and its rays/s and frames/s at --clock-mhz, then the thesis' own figures (Tables 4, 5, 7, 8). \
Each scene is also rendered small (--check-size) on --check-engine (default sim) and its image and cycles are \
compared with the golden engine and the cycle model (--no-check skips it)."
)]
pub struct Args {
    /// Scenes, comma separated
    #[arg(long, value_delimiter = ',', default_value = "default,teapot,bunny,cube")]
    pub scenes: Vec<String>,
    /// Image width in pixels
    #[arg(long, default_value_t = 400)]
    pub width: u32,
    /// Image height in pixels
    #[arg(long, default_value_t = 300)]
    pub height: u32,
    /// Accelerator clock in MHz [default: the Fmax of --synth-report; without either, 250, the thesis' ASIC clock, stated as a placeholder]
    #[arg(long, conflicts_with = "synth_report")]
    pub clock_mhz: Option<f64>,
    /// Take the clock from a `raytri synth` report.json: the accelerator's post-route Fmax
    #[arg(long, value_name = "FILE")]
    pub synth_report: Option<std::path::PathBuf>,
    /// Also render each scene small on this engine and check its image and cycles against the golden engine and the cycle model
    #[arg(long, default_value = "native", value_parser = super::backend_parser())]
    pub check_engine: Backend,
    /// Skip that check
    #[arg(long)]
    pub no_check: bool,
    /// Image size of the check, WxH
    #[arg(long, default_value = "32x24", value_parser = parse_size)]
    pub check_size: (u32, u32),
    /// Worker threads for the golden engine [default: one per core]
    #[arg(long)]
    pub threads: Option<usize>,
    /// Folder of the meshes [default: $RAYTRI_MESHES, else data/meshes of the source tree, else ../shared/data/meshes]
    #[arg(long, value_name = "DIR")]
    pub meshes: Option<PathBuf>,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or("expected WxH, e.g. 32x24")?;
    let w: u32 = w.parse().map_err(|_| format!("bad width {w:?}"))?;
    let h: u32 = h.parse().map_err(|_| format!("bad height {h:?}"))?;
    if w == 0 || h == 0 {
        return Err("size must be at least 1x1".into());
    }
    Ok((w, h))
}

/// 1234567 → "1.23 M" style, for wide counts.
fn si(x: f64) -> String {
    let a = x.abs();
    if a >= 1e9 {
        format!("{:.2} G", x / 1e9)
    } else if a >= 1e6 {
        format!("{:.2} M", x / 1e6)
    } else if a >= 1e4 {
        format!("{:.1} k", x / 1e3)
    } else if a >= 100.0 || x == x.trunc() {
        format!("{x:.0}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else if a >= 1e-3 {
        // Three significant digits.
        let decimals = (2.0 - a.log10().floor()) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.2e}")
    }
}

struct Measured {
    name: String,
    triangles: usize,
    r: trace::Render,
    check: String,
}

pub fn run(a: Args) -> Result<()> {
    let from_report = match &a.synth_report {
        Some(p) => Some(raytri::figures::throughput::Clock::from_synth_report(p)?),
        None => None,
    };
    let mhz = a.clock_mhz.or(from_report.as_ref().map(|c| c.mhz)).unwrap_or(PLACEHOLDER_MHZ);
    anyhow::ensure!(mhz > 0.0 && mhz.is_finite(), "--clock-mhz must be a positive number");
    let golden = Backend::Golden.opener();
    let check = (!a.no_check).then(|| (a.check_engine, a.check_engine.available().map(|()| a.check_engine.opener())));
    let mut rows = Vec::new();
    for name in &a.scenes {
        let scene = scene::load(name, a.meshes.as_deref())?;
        let settings = trace::Settings {
            width: a.width,
            height: a.height,
            threads: a.threads,
            progress: true,
            ..trace::Settings::default()
        };
        let r = trace::render(&scene, &golden, &settings)?;
        let check_note = match &check {
            None => "not run".to_string(),
            Some((k, Err(e))) => format!("not run ({k}: {e})"),
            Some((k, Ok(f))) => {
                let (w, h) = a.check_size;
                let small = trace::Settings {
                    width: w,
                    height: h,
                    ..settings.clone()
                };
                let want = trace::render(&scene, &golden, &small)?;
                let got = trace::render(&scene, f as &dyn OpenDut, &small)?;
                let same_image = want.image == got.image;
                let same_cycles = want.stats.latency_cycles == got.stats.latency_cycles;
                format!(
                    "{k} {w}×{h}: image {}, cycles {} ({} model, {} engine)",
                    if same_image { "identical" } else { "DIFFERS" },
                    if same_cycles { "agree" } else { "DISAGREE" },
                    want.stats.accelerator_cycles(),
                    got.stats.accelerator_cycles()
                )
            }
        };
        rows.push(Measured {
            name: scene.name.clone(),
            triangles: scene.triangles.len(),
            r,
            check: check_note,
        });
    }
    print!("{}", table(&rows, &a, mhz));
    Ok(())
}

fn table(rows: &[Measured], a: &Args, mhz: f64) -> String {
    let mut o = String::new();
    let lat = raytri_rtl::accel::latency_table(&raytri_spec::config::DEFAULT);
    raytri::figures::table_head(
        &mut o,
        &format!("## Scenes rendered through the golden model ({}×{})", a.width, a.height),
        "scene | triangles (thesis) | rays traced | ray–triangle tests, BVH | tests per ray | tests without BVH | golden time | golden rays/s | accelerator cycles (BVH) | accelerator rays/s (BVH) | accelerator frames/s (BVH)",
        "---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:",
    );
    for m in rows {
        let s = &m.r.stats;
        let secs = m.r.elapsed.as_secs_f64();
        let hw_secs = s.accelerator_cycles() as f64 / (mhz * 1e6);
        let thesis_tris = thesis::column(&m.name).map_or("–".into(), |c| thesis::TRIANGLES[c].to_string());
        let _ = writeln!(
            o,
            "| {} | {} ({}) | {} | {} | {:.2} | {} | {:.3} s | {} | {} | {} | {} |",
            m.name,
            m.triangles,
            thesis_tris,
            s.total_rays(),
            s.total_tests(),
            s.total_tests() as f64 / s.total_rays().max(1) as f64,
            s.tests_all_pairs,
            secs,
            si(s.total_rays() as f64 / secs),
            s.accelerator_cycles(),
            si(s.total_rays() as f64 / hw_secs),
            si(1.0 / hw_secs),
        );
    }
    let threads = rows.first().map_or(0, |m| m.r.threads);
    let _ = writeln!(o);
    let _ = writeln!(o, "- Golden engine: this machine, {threads} thread(s), BVH build excluded; rays = primary + reflection + shadow rays.");
    let _ = writeln!(
        o,
        "- Tests without BVH: every traced ray against every triangle (shadow rays skip the triangle they start on), as the thesis' software."
    );
    let _ = writeln!(
        o,
        "- Accelerator: one unit, tests back to back, {} load cycles + the exit's latency per test (cycle model: parallel {}, u {}, v {}, t {}, hit {} cycles); host work (plane, shading, BVH) not counted. The accelerator columns count the tests this BVH leaves (the thesis' software tested every ray against every triangle: compare the two test columns).",
        raytri_spec::latency::LOAD_CYCLES, lat.parallel, lat.u, lat.v, lat.t, lat.hit
    );
    let from_report = a.synth_report.as_deref().and_then(|p| raytri::figures::throughput::Clock::from_synth_report(p).ok());
    if let Some(c) = &from_report {
        let _ = writeln!(o, "- Clock: {} (--synth-report).", c.source);
    } else if a.clock_mhz.is_none() {
        let _ = writeln!(
            o,
            "- Clock: {mhz} MHz, a **placeholder** (the thesis' 180 nm ASIC clock, SPEC §1) until synthesis reports this design's post-route Fmax; set it with --synth-report FILE (a `raytri synth` report.json) or --clock-mhz."
        );
    } else {
        let _ = writeln!(o, "- Clock: {mhz} MHz (--clock-mhz).");
    }
    if !rows.is_empty() && rows.iter().all(|m| m.check == rows[0].check) && rows[0].check.starts_with("not run") {
        let _ = writeln!(o, "- Check on another engine: {}.", rows[0].check);
    } else {
        for m in rows {
            let _ = writeln!(o, "- Check of {} on another engine: {}.", m.name, m.check);
        }
    }
    let _ = writeln!(
        o,
        "\n## The thesis' figures (Tables 5, 7, 8: time per frame, rays/s, frames/s)\n"
    );
    let _ = writeln!(
        o,
        "| processor | MHz | {} |",
        thesis::SCENES.map(|s| format!("{s}: ms / rays/s / FPS")).join(" | ")
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|---:|");
    for (i, r) in thesis::ROWS.iter().enumerate() {
        let cells: Vec<String> = (0..4)
            .map(|c| {
                let mark = if thesis::GARBLED.contains(&(i, c)) { "†" } else { "" };
                format!("{} / {} / {}{mark}", r.ms[c], si(r.rays_per_s[c]), si(r.fps[c]))
            })
            .collect();
        let _ = writeln!(o, "| {} | {} | {} |", r.processor, r.mhz, cells.join(" | "));
    }
    let _ = writeln!(o);
    let _ = writeln!(
        o,
        "- Thesis triangles (Table 4): default {}, teapot {}, bunny {}, cube {}; its image sizes are not stated (its rays/s ÷ FPS gives about 47 k rays per frame for the default scene, 10 k for the others).",
        thesis::TRIANGLES[0], thesis::TRIANGLES[1], thesis::TRIANGLES[2], thesis::TRIANGLES[3]
    );
    let _ = writeln!(
        o,
        "- † garbled in the thesis' text (\"490\", \"1E-8\"); value from Table 5's time. The thesis' accelerator itself (SPEC §1): {} MHz, {} cycles per hit, ≈{} per early miss.",
        thesis::ASIC_MHZ, thesis::ASIC_WORST_CYCLES, thesis::ASIC_BEST_CYCLES
    );
    o
}
