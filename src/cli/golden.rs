//! `raytri golden --vectors FILE` — run a vector file (SPEC §5) through the
//! golden model and print `<collision> <data_o> <latency>` per case.
use anyhow::{Context, Result};
use raytri_golden::model;
use raytri_spec::vectors::{self, OutputLine};
use std::io::{Read, Write};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Run a vector file through the golden model",
    long_about = "Runs each case of a vector file through the golden model (SPEC §2) and prints one line \
per case, in input order: `<collision 0|1> <data_o as 8 hex digits> <latency in cycles>`. The latency \
comes from the cycle model (golden/cycle.rs).\n\n\
Vector file: one case per line, 15 words of exactly 8 hex digits separated by spaces, in the load order \
O.x O.y O.z D.x D.y D.z V0.x V0.y V0.z V1.x V1.y V1.z V2.x V2.y V2.z; `#` starts a comment; blank \
lines are skipped. The whole file is checked before anything is printed: a malformed line is reported \
with its number and the exit status is 1."
)]
pub struct Args {
    /// Vector file to run (`-` reads standard input)
    #[arg(long, value_name = "FILE")]
    pub vectors: PathBuf,
    /// Latencies from this configuration's cycle model
    #[command(flatten)]
    pub config: super::ConfigArg,
}

pub fn run(a: Args) -> Result<()> {
    let name = a.vectors.display().to_string();
    let bytes = if name == "-" {
        let mut b = Vec::new();
        std::io::stdin()
            .read_to_end(&mut b)
            .context("cannot read standard input")?;
        b
    } else {
        std::fs::read(&a.vectors).with_context(|| format!("cannot read {name}"))?
    };
    let cases = vectors::parse(&bytes).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    if cases.is_empty() {
        eprintln!("raytri: warning: {name} has no cases");
    }
    let table = raytri_rtl::accel::try_latency_table(&a.config.config)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for case in &cases {
        let r = model::intersect_words(case);
        let line = OutputLine {
            collision: r.collision(),
            data_o: r.data_o,
            latency: table.of(r.exit),
        };
        if let Err(e) = writeln!(out, "{line}") {
            return quiet_on_broken_pipe(e);
        }
    }
    out.flush().or_else(quiet_on_broken_pipe)
}

/// `raytri golden … | head` is not an error.
fn quiet_on_broken_pipe(e: std::io::Error) -> Result<()> {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        Ok(())
    } else {
        Err(e).context("cannot write standard output")
    }
}
