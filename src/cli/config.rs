//! `raytri config --config NAME|FILE` — a configuration as a complete file
//! (TOML) that `--config FILE.toml` reads back to the same design.
use anyhow::{Context, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Print a configuration (a preset or a file) as a complete configuration file (TOML)",
    long_about = "Prints the configuration given with --config (a preset: default, small, fast, thesis, lanes; or a \
configuration file) as a TOML file with every field and a comment on each, which --config FILE.toml \
reads back to the same design (the same Verilog). Every field of a file is optional: a field it leaves \
out takes the `default` preset's value, and a file without `name` is named after its stem. An unknown \
field, a value of the wrong type, or a combination the generator cannot build is an error that names \
the file and the field.\n\n\
Every command that takes --config takes such a file; `raytri explore --configs default,my.toml` \
explores it beside the presets, and the reports name the file and the FNV-1a hash of its contents.",
    after_help = "Examples:\n  raytri config --config fast > fast.toml\n  \
raytri verilog --config fast.toml --out target/fast\n  \
raytri info --config fast.toml"
)]
pub struct Args {
    #[command(flatten)]
    pub config: super::ConfigArg,
    /// Write the file here instead of to standard output
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let text = a.config.config.to_toml();
    match &a.out {
        Some(p) => {
            std::fs::write(p, &text).with_context(|| format!("cannot write {}", p.display()))?;
            eprintln!("wrote {}", p.display());
        }
        None => print!("{text}"),
    }
    Ok(())
}
