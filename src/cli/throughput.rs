//! `raytri throughput` — intersections/s per exit from the post-route Fmax
//! and the cycle model, beside the thesis' figures and its Table 11.
use anyhow::{bail, Context, Result};
use raytri::figures::throughput::{self, Clock, Throughput};
use raytri::render::trace::Accel;
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Throughput table: intersections/s = Fmax / cycles per exit, best, worst, scene mean, beside the thesis",
    long_about = "Prints a Markdown table of one accelerator unit's throughput: for the best case (the \
earliest exit), the worst (the longest, the hit), the mean over a scene's ray–triangle tests, and every \
exit of the algorithm, the latency (cycle model golden/cycle.rs) and two rates:\n\n\
  compute-bound  = Fmax / latency           (the datapath alone)\n\
  stream-bound   = Fmax / (16 + latency)    (one unit fed back to back: the serial protocol's\n\
                                             15 load cycles + start strobe precede every computation;\n\
                                             Fmax / (latency + 1) with the overlapped load)\n\n\
The scene means render the scene (default: the thesis' default scene at 400×300) with the golden engine \
(well under a second for the default scene), once with the BVH and once testing every ray against every \
triangle (as the thesis' software), and weight each exit's latency by its count of ray–triangle tests. \
Then the thesis' accelerator (its 180 nm clock and cycles per hit and per early miss, cited) and its Table 11 \
of rays/s, beside this design's rates.\n\n\
The clock is required, and nothing long runs silently: give --synth-report with the report.json of \
`raytri synth --out DIR` (about 5 minutes; the accelerator's post-route Fmax, median of the nextpnr seeds), \
or --fmax-mhz for a clock of your choice.",
    after_help = "Examples:\n  raytri synth --out target/synth && raytri throughput --synth-report target/synth/report.json\n  \
raytri throughput --fmax-mhz 250 --json target/throughput.json"
)]
pub struct Args {
    /// The report.json of `raytri synth --out DIR`: the accelerator's post-route Fmax (and area) are read from it
    #[arg(long, value_name = "FILE", conflicts_with = "fmax_mhz")]
    pub synth_report: Option<PathBuf>,
    /// The clock in MHz, instead of a synthesis report
    #[arg(long, value_name = "MHZ")]
    pub fmax_mhz: Option<f64>,
    #[command(flatten)]
    pub scene: super::SceneArg,
    /// Also write the figures as JSON
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub config: super::ConfigArg,
}

pub fn run(a: Args) -> Result<()> {
    let clock = match (&a.synth_report, a.fmax_mhz) {
        (Some(p), None) => Clock::from_synth_report(p)?,
        (None, Some(f)) => Clock::given(f).context("--fmax-mhz")?,
        (None, None) => bail!(
            "the throughput needs a clock: give --synth-report FILE, the report.json of `raytri synth --out DIR` \
             (about 5 minutes; e.g. `raytri synth --out target/synth`, then --synth-report target/synth/report.json), \
             or --fmax-mhz MHZ"
        ),
        (Some(_), Some(_)) => unreachable!("clap rejects both"),
    };
    eprintln!(
        "raytri throughput: rendering the {} scene at {}×{} with the golden engine (BVH, then every ray against every triangle) to count its tests by exit…",
        a.scene.scene, a.scene.width, a.scene.height
    );
    let mut mixes = Vec::new();
    for accel in [Accel::Bvh, Accel::None] {
        mixes.push(throughput::scene_mix(
            &a.scene.scene,
            a.scene.width,
            a.scene.height,
            accel,
            a.scene.meshes.as_deref(),
        )?);
    }
    raytri_rtl::accel::try_latency_table(&a.config.config)?;
    let t = Throughput::of(&a.config.config, clock, mixes);
    print!("{}", t.to_markdown());
    if let Some(p) = &a.json {
        write_json(p, &t.to_json())?;
        eprintln!("raytri throughput: wrote {}", p.display());
    }
    Ok(())
}

/// Writes `v` as pretty JSON to `path`, creating its folder.
pub fn write_json<T: serde::Serialize>(path: &std::path::Path, v: &T) -> Result<()> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
    }
    std::fs::write(path, serde_json::to_string_pretty(v)? + "\n")
        .with_context(|| format!("cannot write {}", path.display()))
}
