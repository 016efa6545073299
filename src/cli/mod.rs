//! One module per `raytri` subcommand.
pub mod bench;
pub mod bitstream;
pub mod config;
pub mod demo;
pub mod explore;
pub mod formal;
pub mod fpga;
pub mod fpu_soak;
pub mod info;
pub mod merge;
pub mod verilog;
pub mod golden;
pub mod render;
pub mod report;
pub mod scenes;
pub mod sim;
pub mod soak;
pub mod synth;
pub mod throughput;

/// The parser of a back end's name on the command line
/// (`value_parser = cli::backend_parser()`): the names of
/// [`Backend::parse`] (`sim` for `native`), each listed with its help in
/// `--help`.
///
/// [`Backend::parse`]: raytri_sim::backend::Backend::parse
pub fn backend_parser() -> impl clap::builder::TypedValueParser<Value = raytri_sim::backend::Backend> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    use raytri_sim::backend::Backend;
    let values = Backend::ALL.map(|b| PossibleValue::new(b.name()).help(b.help()).aliases(b.aliases().iter().copied()));
    PossibleValuesParser::new(values).map(|name| Backend::parse(&name).expect("a possible value is a back end"))
}

/// `--shard I/N` and `--json FILE` of a campaign (`raytri soak`, `raytri
/// fpu-soak`; `raytri merge` sums the shards' JSON).
#[derive(clap::Args, Clone, Debug)]
pub struct CampaignArg {
    /// Run only shard I of N (counted from 0): the chunks I, I+N, I+2N, … of the unsharded run; `raytri merge` sums the shards' --json reports into the whole run's
    #[arg(long, value_name = "I/N", value_parser = raytri::campaign::Shard::parse)]
    pub shard: Option<raytri::campaign::Shard>,
    /// Write the report (counts, findings, parameters, shard) as JSON to FILE
    #[arg(long, value_name = "FILE")]
    pub json: Option<std::path::PathBuf>,
}

impl CampaignArg {
    /// The shard to run (`0/1`: all of it).
    pub fn shard(&self) -> raytri::campaign::Shard {
        self.shard.unwrap_or(raytri::campaign::Shard::WHOLE)
    }

    /// Writes `c` to `--json FILE`, if given.
    pub fn write(&self, c: &raytri::campaign::Campaign) -> anyhow::Result<()> {
        if let Some(p) = &self.json {
            c.write(p)?;
            eprintln!("wrote {}", p.display());
        }
        Ok(())
    }
}

/// The scene whose ray–triangle tests give a mean (`raytri throughput`,
/// `raytri explore`).
#[derive(clap::Args, Clone, Debug)]
pub struct SceneArg {
    /// Scene whose ray–triangle tests give the mean row (and, for explore, the energy's exit mix)
    #[arg(long, default_value = "default", value_name = "NAME|FILE.obj")]
    pub scene: String,
    /// Image width of that render
    #[arg(long, default_value_t = 400)]
    pub width: u32,
    /// Image height of that render
    #[arg(long, default_value_t = 300)]
    pub height: u32,
    /// Folder of the shared meshes (for mesh scenes) [default: $RAYTRI_MESHES, else ../shared/data/meshes]
    #[arg(long, value_name = "DIR")]
    pub meshes: Option<std::path::PathBuf>,
}

/// Place and route: seeds, clock constraint, parallel tool runs
/// (`raytri synth`, `raytri explore`).
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct PnrArg {
    /// Number of nextpnr seeds (1..=N); Fmax is their median (synth: 0 skips place and route)
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub seeds: u64,
    /// Clock constraint for nextpnr (`--freq`), MHz
    #[arg(long, value_name = "MHZ", default_value_t = raytri_flow::synth::FMAX_BAR_MHZ)]
    pub freq: f64,
    /// Tool runs at once [alias: --jobs]
    #[arg(long = "threads", short = 'j', alias = "jobs", value_name = "N", default_value_t = 2)]
    pub jobs: usize,
}

impl PnrArg {
    /// Error unless the clock constraint is a positive number.
    pub fn check(&self) -> anyhow::Result<()> {
        if !(self.freq > 0.0 && self.freq.is_finite()) {
            anyhow::bail!("--freq must be a positive number of MHz, not {}", self.freq);
        }
        Ok(())
    }
}

/// `--config NAME|FILE`: one of the generator's presets (spec/config.rs)
/// or a configuration file (TOML, see `raytri config`), validated.
#[derive(clap::Args, Clone, Debug)]
pub struct ConfigArg {
    /// The generator's configuration: a preset (default, small, fast, thesis, lanes) or a configuration file FILE.toml (`raytri config` writes one; `raytri info --config NAME|FILE` describes it)
    #[arg(long = "config", value_name = "NAME|FILE", default_value = "default", value_parser = parse_config)]
    pub config: raytri_spec::config::Config,
}

/// [`raytri_spec::config::resolve`], its error with every cause (clap
/// prints only the outermost otherwise).
fn parse_config(arg: &str) -> Result<raytri_spec::config::Config, String> {
    raytri_spec::config::resolve(arg).map_err(|e| format!("{e:#}"))
}

impl ConfigArg {
    /// The default preset, as if `--config default` were given.
    pub fn default_preset() -> ConfigArg {
        ConfigArg { config: raytri_spec::config::DEFAULT }
    }
}
