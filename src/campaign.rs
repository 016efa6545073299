//! Campaigns that outgrow one machine: a soak (`raytri soak`, `raytri
//! fpu-soak`) split into shards (`--shard I/N`), each shard's report as JSON
//! (`--json FILE`, [`Campaign`]), and the shards summed back into the report
//! the unsharded run gives (`raytri merge`, [`merge`]).
//!
//! A soak runs in chunks, each drawn from its own generator seeded by the
//! run's seed and the chunk's index, so a chunk's cases do not depend on who
//! runs it. Shard `I` of `N` (`0 ≤ I < N`) runs exactly the chunks `I`,
//! `I + N`, `I + 2N`, … of the unsharded run; the shards' counts summed, and
//! their findings in chunk order, are the unsharded run's, field for field
//! (apart from the times). No scheduler here: any runner that starts the
//! `N` commands (GNU parallel, a Slurm array job; see README.md) will do.
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// `--shard I/N`: shard `index` of `count`, `0 ≤ index < count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    /// The whole run: shard 0 of 1.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/N` (the error says what is wrong: clap makes it a usage
    /// error, exit status 2).
    pub fn parse(s: &str) -> Result<Shard, String> {
        let (i, n) = s.split_once('/').ok_or_else(|| format!("`{s}`: expected I/N, e.g. 3/8 (shard 3 of 8, counted from 0)"))?;
        let index: u64 = i.trim().parse().map_err(|_| format!("`{s}`: the shard index `{i}` is not a whole number"))?;
        let count: u64 = n.trim().parse().map_err(|_| format!("`{s}`: the shard count `{n}` is not a whole number"))?;
        if count == 0 {
            return Err(format!("`{s}`: the shard count must be at least 1"));
        }
        if index >= count {
            return Err(format!("`{s}`: the shard index must be below the count (shards are 0 to {})", count - 1));
        }
        Ok(Shard { index, count })
    }

    /// The chunks of a run of `chunks` chunks this shard runs: `index`,
    /// `index + count`, …
    pub fn chunks(&self, chunks: u64) -> Vec<u64> {
        (self.index..chunks).step_by(self.count as usize).collect()
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One finding (a mismatch, a protocol error, …) of chunk `chunk`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Finding {
    pub chunk: u64,
    pub what: String,
}

/// How many findings a report keeps (the first, in chunk order).
pub const KEEP_FINDINGS: usize = 20;

/// A soak's report, sharded or whole: what `--json FILE` writes and
/// `raytri merge` reads and writes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Campaign {
    /// The command (`soak`, `fpu-soak`).
    pub command: String,
    /// Everything that fixes the cases (seed, counts, chunk size,
    /// configuration, simulator, …): equal in every shard of one campaign.
    pub parameters: BTreeMap<String, String>,
    /// Chunks of the whole (unsharded) run.
    pub chunks: u64,
    /// Which shard this is (`0/1` for a whole run or a merge).
    pub shard: Shard,
    /// The chunks this report covers, ascending.
    pub chunks_run: Vec<u64>,
    /// The counts (cases, cycles, mismatches, … by name), summed over its chunks.
    pub counts: BTreeMap<String, u64>,
    /// All findings, and the first [`KEEP_FINDINGS`] of them in chunk order.
    pub findings_total: u64,
    pub findings: Vec<Finding>,
    /// Wall-clock seconds of each run summed in (one per shard): the only
    /// field a merge does not reproduce.
    pub seconds: Vec<f64>,
}

impl Campaign {
    /// The report of shard `shard` of a run of `chunks` chunks of `command`
    /// with these `parameters`: its counts, its findings in chunk order (the
    /// first [`KEEP_FINDINGS`] kept) and how many there were, and its time.
    #[allow(clippy::too_many_arguments)]
    pub fn of(
        command: &str,
        parameters: &[(&str, String)],
        chunks: u64,
        shard: Shard,
        counts: BTreeMap<String, u64>,
        mut findings: Vec<Finding>,
        findings_total: u64,
        seconds: f64,
    ) -> Campaign {
        findings.truncate(KEEP_FINDINGS);
        Campaign {
            command: command.to_string(),
            parameters: parameters.iter().map(|(k, v)| (k.to_string(), v.clone())).collect(),
            chunks,
            shard,
            chunks_run: shard.chunks(chunks),
            counts,
            findings_total,
            findings,
            seconds: vec![seconds],
        }
    }

    /// Whether nothing failed: no finding.
    pub fn ok(&self) -> bool {
        self.findings_total == 0
    }

    /// Writes the report as JSON.
    pub fn write(&self, path: &Path) -> Result<()> {
        let t = serde_json::to_string_pretty(self)? + "\n";
        std::fs::write(path, t).with_context(|| format!("cannot write {}", path.display()))
    }

    /// Reads a report `--json FILE` wrote.
    pub fn read(path: &Path) -> Result<Campaign> {
        let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        serde_json::from_str(&t).with_context(|| format!("{}: not a campaign report (`--json FILE` of soak or fpu-soak)", path.display()))
    }

    /// The same report without its times: what a merge must reproduce.
    pub fn timeless(&self) -> Campaign {
        Campaign { seconds: vec![], ..self.clone() }
    }
}

/// Adds `n` to the count `name`.
pub fn add(counts: &mut BTreeMap<String, u64>, name: &str, n: u64) {
    *counts.entry(name.to_string()).or_insert(0) += n;
}

/// Sums shards into the report of the whole run: every shard of one
/// campaign (same command, parameters and chunk count, the same shard count,
/// each shard once) must be there, else an error says which is missing or
/// doubled. Counts are summed, findings kept in chunk order.
pub fn merge(parts: &[(String, Campaign)]) -> Result<Campaign> {
    let Some((first_name, first)) = parts.first() else { bail!("nothing to merge") };
    let n = first.shard.count;
    let mut seen: BTreeMap<u64, &str> = BTreeMap::new();
    for (name, p) in parts {
        for (what, same) in [
            ("command", p.command == first.command),
            ("parameters", p.parameters == first.parameters),
            ("chunk count", p.chunks == first.chunks),
            ("shard count", p.shard.count == n),
        ] {
            if !same {
                bail!("{name} and {first_name} are not shards of one campaign: their {what} differ");
            }
        }
        if let Some(other) = seen.insert(p.shard.index, name) {
            bail!("shard {} is given twice: {other} and {name}", p.shard);
        }
        if p.chunks_run != p.shard.chunks(p.chunks) {
            bail!("{name}: shard {} of {} chunks should cover chunks {:?}, it covers {:?}", p.shard, p.chunks, p.shard.chunks(p.chunks), p.chunks_run);
        }
    }
    let missing: Vec<String> = (0..n).filter(|i| !seen.contains_key(i)).map(|i| format!("{i}/{n}")).collect();
    if !missing.is_empty() {
        bail!("shard(s) {} missing: a merge sums every shard of the campaign", missing.join(", "));
    }
    let mut counts = BTreeMap::new();
    let mut findings: Vec<Finding> = Vec::new();
    let mut findings_total = 0;
    let mut chunks_run = Vec::new();
    let mut seconds = Vec::new();
    for (_, p) in parts {
        for (k, v) in &p.counts {
            add(&mut counts, k, *v);
        }
        findings.extend(p.findings.iter().cloned());
        findings_total += p.findings_total;
        chunks_run.extend(&p.chunks_run);
        seconds.extend(&p.seconds);
    }
    findings.sort_by_key(|f| f.chunk); // stable: each chunk's own order kept
    findings.truncate(KEEP_FINDINGS);
    chunks_run.sort_unstable();
    Ok(Campaign {
        command: first.command.clone(),
        parameters: first.parameters.clone(),
        chunks: first.chunks,
        shard: Shard::WHOLE,
        chunks_run,
        counts,
        findings_total,
        findings,
        seconds,
    })
}
