//! One module per `raytri` subcommand.
pub mod bench;
pub mod bitstream;
pub mod demo;
pub mod explore;
pub mod formal;
pub mod fpga;
pub mod fpu_soak;
pub mod info;
pub mod verilog;
pub mod golden;
pub mod render;
pub mod report;
pub mod scenes;
pub mod sim;
pub mod soak;
pub mod synth;
pub mod throughput;

/// `--config NAME`: one of the generator's presets (spec/config.rs).
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct ConfigArg {
    /// The generator's configuration, a preset: default, small, fast or thesis (`raytri info --config NAME` describes it)
    #[arg(long = "config", value_name = "NAME", default_value = "default", value_parser = raytri_spec::config::preset)]
    pub config: raytri_spec::config::Config,
}
