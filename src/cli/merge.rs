//! `raytri merge FILES… --json OUT` — sums the shards of a campaign
//! (`raytri soak|fpu-soak --shard I/N --json FILE`) into the report the
//! unsharded run gives.
use anyhow::{bail, Context, Result};
use raytri::campaign::{self, Campaign};
use raytri::figures::explore::{self, Table};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Sum the shards of a soak (--shard I/N --json FILE) into the report of the whole run",
    long_about = "Reads the --json reports of the N shards of one campaign (`raytri soak` or `raytri fpu-soak` \
with --shard I/N --json FILE, the same other options), checks that they are the N shards of one campaign \
(same command and parameters, every shard once), sums their counts and keeps their findings in chunk order: \
the report the unsharded run gives, field for field apart from the times. Prints the sums; exits 1 if any \
shard found a failure.",
    after_help = "Example:\n  for i in 0 1 2; do raytri fpu-soak --ops 3000 --chunk 500 --shard $i/3 --json s$i.json; done\n  \
raytri merge s0.json s1.json s2.json --json all.json"
)]
pub struct Args {
    /// The shards' reports
    #[arg(required = true, value_name = "FILES")]
    pub files: Vec<PathBuf>,
    /// Where to write the summed report
    #[arg(long, value_name = "OUT")]
    pub json: PathBuf,
}

pub fn run(a: Args) -> Result<()> {
    // An explore table (it has rows), else a soak's report.
    let mut tables = Vec::new();
    for p in &a.files {
        let t = std::fs::read_to_string(p).with_context(|| format!("cannot read {}", p.display()))?;
        let v: serde_json::Value = serde_json::from_str(&t).with_context(|| format!("{}: not JSON", p.display()))?;
        if v.get("rows").is_some() {
            tables.push((p.display().to_string(), Table::read(p)?));
        }
    }
    if !tables.is_empty() {
        if tables.len() != a.files.len() {
            bail!("explore tables and soak reports cannot be merged together");
        }
        let invocation = std::iter::once("raytri".to_string()).chain(std::env::args().skip(1)).collect::<Vec<_>>().join(" ");
        let t = explore::merge(&tables, &invocation)?;
        std::fs::write(&a.json, serde_json::to_string_pretty(&t)? + "\n").with_context(|| format!("cannot write {}", a.json.display()))?;
        println!("explore: {} shard(s), {} configuration(s); wrote {}", tables.len(), t.rows.len(), a.json.display());
        let p = explore::problems(&t);
        if !p.is_empty() {
            bail!("{} configuration(s) not measured or not claimed:\n  {}", p.len(), p.join("\n  "));
        }
        return Ok(());
    }
    let parts = a
        .files
        .iter()
        .map(|p| Ok((p.display().to_string(), Campaign::read(p)?)))
        .collect::<Result<Vec<_>>>()?;
    let m = campaign::merge(&parts)?;
    m.write(&a.json)?;
    println!("{}: {} shard(s), {} chunks; {:?}", m.command, parts.len(), m.chunks, m.counts);
    println!("findings: {}", m.findings_total);
    for f in &m.findings {
        println!("  chunk {}: {}", f.chunk, f.what);
    }
    println!("wrote {}", a.json.display());
    if !m.ok() {
        bail!("{} failures in the campaign", m.findings_total);
    }
    Ok(())
}
