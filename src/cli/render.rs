//! `raytri render` — render a scene with every ray–triangle test on a chosen engine.
use anyhow::Result;
use raytri::render::{scene, trace};
use raytri_sim::host::engines;
use raytri_sim::dut::{Backend, Dut, OpenDut, Request, Response};
use std::path::PathBuf;

/// The engines: every back end of the accelerator, and the board.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Engine {
    /// The golden model (golden/), latencies from the cycle model
    Golden,
    /// The Rust-HDL model, simulated natively
    #[value(alias = "sim")]
    Native,
    /// The emitted Verilog under Icarus Verilog
    Icarus,
    /// The emitted Verilog, Verilated and driven in process
    Verilator,
    /// The board top (UART bridge and accelerator) under Verilator, driven by the host driver through a simulated serial line, bit by bit
    UartSim,
    /// The board itself, over a serial port (--port)
    Fpga,
}

impl Engine {
    /// The accelerator's back end, or `None` for the board engines.
    fn backend(self) -> Option<Backend> {
        match self {
            Engine::Golden => Some(Backend::Golden),
            Engine::Native => Some(Backend::Native),
            Engine::Icarus => Some(Backend::Icarus),
            Engine::Verilator => Some(Backend::Verilator),
            Engine::UartSim | Engine::Fpga => None,
        }
    }
}

#[derive(clap::Args)]
#[command(
    about = "Render a scene with every ray–triangle test on a model of the accelerator",
    long_about = "Renders one of the thesis' scenes (or any Wavefront OBJ file) with the thesis' \
Whitted-style shading: ambient + diffuse + specular, shadow rays, reflections. Every ray–triangle test \
goes through the chosen engine, in batches (one traversal round of one tile per batch): the golden \
model, the native Rust-HDL simulation (`native`, alias `sim`), or the emitted Verilog under Icarus or \
Verilator (in process); the ground plane, shading and BVH traversal run on the host. The engines agree \
bit for bit, so they give \
byte-identical images. Prints the rays traced, the ray–triangle tests (and what testing every ray \
against every triangle would take), the time, and the accelerator's cycles from the cycle model."
)]
pub struct Args {
    /// Scene: default, cube, teapot, bunny, or the path of an OBJ file
    #[arg(long, default_value = "default", value_name = "NAME|FILE.obj")]
    pub scene: String,
    /// Engine that runs the ray–triangle tests
    #[arg(long, value_enum, default_value = "golden")]
    pub engine: Engine,
    /// Image width in pixels
    #[arg(long, default_value_t = 400)]
    pub width: u32,
    /// Image height in pixels
    #[arg(long, default_value_t = 300)]
    pub height: u32,
    /// Output PNG [default: target/render/SCENE-ENGINE.png]
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
    /// Worker threads [default: one per core]
    #[arg(long)]
    pub threads: Option<usize>,
    /// Tile side in pixels: one batch holds one traversal round of one tile
    #[arg(long, default_value_t = 32)]
    pub tile: u32,
    /// Test every ray against every triangle (as the thesis' software did) instead of using the BVH
    #[arg(long)]
    pub no_bvh: bool,
    /// Folder of the meshes [default: $RAYTRI_MESHES, else data/meshes of the source tree, else ../shared/data/meshes]
    #[arg(long, value_name = "DIR")]
    pub meshes: Option<PathBuf>,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
    /// Also write the render's first ray–triangle tests as a vector file (SPEC §5), in the order
    /// they were run (forces one thread)
    #[arg(long, value_name = "FILE")]
    pub dump_vectors: Option<PathBuf>,
    /// The board's serial port (engine fpga), e.g. /dev/ttyUSB1 (the FT2232H's channel B); for the
    /// other simulating engines `serial` (SPEC §3, the default) or `stream` (SPEC §3a: every test
    /// through ray_triangle_stream; engines native, icarus, verilator)
    #[arg(long, value_name = "PORT")]
    pub port: Option<String>,
    /// The link's baud rate (engines fpga and uart-sim) [default: 115200 for fpga, 1000000 for uart-sim]
    #[arg(long)]
    pub baud: Option<u32>,
    /// How many tests --dump-vectors writes at most
    #[arg(long, default_value_t = 10_000)]
    pub dump_limit: usize,
    /// The accelerator's configuration (engines native, icarus, verilator; golden uses its cycle model)
    #[command(flatten)]
    pub config: super::ConfigArg,
}

/// Wraps a DUT opener and keeps the first `limit` requests, in order.
struct Recorder<'a> {
    inner: &'a dyn OpenDut,
    limit: usize,
    kept: std::sync::Arc<std::sync::Mutex<Vec<Request>>>,
}

struct Recording {
    inner: Box<dyn Dut>,
    limit: usize,
    kept: std::sync::Arc<std::sync::Mutex<Vec<Request>>>,
}

impl Dut for Recording {
    fn name(&self) -> String {
        self.inner.name()
    }
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Response>> {
        {
            let mut kept = self.kept.lock().map_err(|_| anyhow::anyhow!("recorder poisoned"))?;
            let room = self.limit.saturating_sub(kept.len());
            kept.extend_from_slice(&requests[..room.min(requests.len())]);
        }
        self.inner.run(requests)
    }
}

impl OpenDut for Recorder<'_> {
    fn name(&self) -> String {
        self.inner.name()
    }
    fn open(&self) -> Result<Box<dyn Dut>> {
        Ok(Box::new(Recording { inner: self.inner.open()?, limit: self.limit, kept: self.kept.clone() }))
    }
}

pub fn run(a: Args) -> Result<()> {
    let scene = scene::load(&a.scene, a.meshes.as_deref())?;
    let stream = a.engine != Engine::Fpga && a.port.as_deref() == Some("stream");
    if a.engine != Engine::Fpga && !matches!(a.port.as_deref(), None | Some("serial") | Some("stream")) {
        anyhow::bail!("--port {}: a device is for --engine fpga; the simulating engines take --port serial or --port stream", a.port.as_deref().unwrap_or(""));
    }
    let default_baud = if a.engine == Engine::UartSim { engines::UART_SIM_BAUD } else { raytri_rtl::board::DEFAULT_BAUD };
    let baud = a.baud.unwrap_or(default_baud);
    let cfg = a.config.config;
    if a.engine.backend().is_none() && !cfg.same_design(&raytri_spec::config::DEFAULT) {
        anyhow::bail!("--engine {:?} runs the board's accelerator, the default configuration; --config {} is for the golden, native, icarus and verilator engines", a.engine, cfg.name);
    }
    raytri_rtl::accel::try_latency_table(&cfg)?;
    let factory: Box<dyn OpenDut> = match a.engine.backend() {
        Some(b) if stream => {
            if !b.simulates() || b == Backend::Netlist {
                anyhow::bail!("--port stream renders on the native, icarus or verilator engine, not {:?}", a.engine);
            }
            b.available()?;
            Box::new(raytri_sim::axis::StreamOpener { backend: b, config: cfg.clone() })
        }
        Some(b) => {
            b.available()?;
            Box::new(raytri_sim::dut::WithOptions(b, raytri_sim::dut::Options { config: cfg.clone(), ..Default::default() }))
        }
        None if a.engine == Engine::UartSim => Box::new(engines::UartSim::new(baud)?),
        None => match &a.port {
            Some(p) => Box::new(engines::Fpga::open(p, baud)?),
            None => anyhow::bail!("the fpga engine needs the board's serial port: --port /dev/ttyUSB1"),
        },
    };
    let settings = trace::Settings {
        width: a.width,
        height: a.height,
        tile: a.tile,
        accel: if a.no_bvh {
            trace::Accel::None
        } else {
            trace::Accel::Bvh
        },
        // The recorder keeps the tests in the order they ran: one thread.
        threads: if a.dump_vectors.is_some() { Some(1) } else { a.threads },
        progress: !a.quiet,
        config: cfg.clone(),
        stream,
    };
    let recorder = Recorder {
        inner: factory.as_ref(),
        limit: a.dump_limit,
        kept: Default::default(),
    };
    let r = match &a.dump_vectors {
        Some(_) => trace::render(&scene, &recorder, &settings)?,
        None => trace::render(&scene, factory.as_ref(), &settings)?,
    };
    if let Some(path) = &a.dump_vectors {
        use anyhow::Context;
        let kept = recorder.kept.lock().map_err(|_| anyhow::anyhow!("recorder poisoned"))?;
        let mut file = Vec::new();
        let header = format!(
            "{} ray–triangle tests of `raytri render --scene {} --width {} --height {}{}`, in the order they ran",
            kept.len(),
            a.scene,
            a.width,
            a.height,
            if a.no_bvh { " --no-bvh" } else { "" }
        );
        raytri_spec::vectors::write_cases(&mut file, &header, kept.iter().map(|c| (c, None)))?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        }
        std::fs::write(path, file).with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {} ({} vectors)", path.display(), kept.len());
    }
    let out = a
        .out
        .unwrap_or_else(|| PathBuf::from(format!("target/render/{}-{}.png", scene.name, factory.name())));
    trace::write_png(&r.image, &out)?;
    let s = &r.stats;
    let secs = r.elapsed.as_secs_f64();
    println!(
        "wrote {} ({}×{}, scene {}, engine {})",
        out.display(),
        a.width,
        a.height,
        scene.name,
        factory.name()
    );
    println!("triangles            {}", scene.triangles.len());
    if r.bvh_nodes > 0 {
        println!(
            "BVH                  {} nodes, built in {:.3} s",
            r.bvh_nodes,
            r.build.as_secs_f64()
        );
    } else {
        println!("BVH                  none (every ray against every triangle)");
    }
    for k in trace::RayKind::ALL {
        let (rays, tests) = (s.rays[k as usize], s.tests[k as usize]);
        println!(
            "{:<20} {} rays, {} tests ({:.1} per ray)",
            format!("{} rays", k.name()),
            rays,
            tests,
            tests as f64 / rays.max(1) as f64
        );
    }
    println!(
        "tests                {} ({:.1} per ray, at most {} for one ray; every ray against every triangle: {})",
        s.total_tests(),
        s.total_tests() as f64 / s.total_rays().max(1) as f64,
        s.max_tests_per_ray,
        s.tests_all_pairs
    );
    let exits: Vec<String> = trace::exit_names()
        .iter()
        .zip(s.exits)
        .map(|(n, c)| format!("{n} {c}"))
        .collect();
    println!("exits                {}", exits.join(", "));
    println!("batches              {}", s.batches);
    println!(
        "time                 {:.3} s on {} thread(s): {:.0} rays/s, {:.0} tests/s",
        secs,
        r.threads,
        s.total_rays() as f64 / secs,
        s.total_tests() as f64 / secs
    );
    if stream {
        println!(
            "accelerator          {} cycles of latency (SPEC §3a: last beat to m_axis_tvalid), through ray_triangle_stream",
            s.latency_cycles
        );
    } else {
        println!(
            "accelerator          {} cycles ({} of latency + {} per test for the load, SPEC §3)",
            s.accelerator_cycles(),
            s.latency_cycles,
            raytri_spec::latency::LOAD_CYCLES
        );
    }
    Ok(())
}
