//! Campaigns split over machines: `raytri soak` and `raytri fpu-soak` with
//! `--shard I/N --json FILE`, summed by `raytri merge` into the report the
//! unsharded run gives, field for field apart from the times; bad shards
//! are usage errors (exit 2), an incomplete or doubled set of shards is
//! refused. Small counts: a few seconds on the native simulation.
mod common;

use raytri::campaign::{self, Campaign, Finding, Shard};
use std::path::{Path, PathBuf};

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("campaign").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `raytri ARGS --json FILE` (which must succeed) and reads its report.
fn run(args: &[&str], json: &Path) -> Campaign {
    let mut a: Vec<&str> = args.to_vec();
    a.extend(["--json", json.to_str().unwrap()]);
    let o = common::run_raytri(&a);
    assert!(o.status.success(), "raytri {a:?}: {}", String::from_utf8_lossy(&o.stderr));
    Campaign::read(json).unwrap()
}

/// The whole run, and its `n` shards (each on one thread, the whole on two)
/// merged by `raytri merge`: equal but for the times.
fn whole_equals_merged_shards(name: &str, args: &[&str], n: u64) -> Campaign {
    let d = dir(name);
    let whole = run(&[args, &["--threads", "2"]].concat(), &d.join("whole.json"));
    assert_eq!(whole.shard, Shard::WHOLE);
    assert_eq!(whole.chunks_run, (0..whole.chunks).collect::<Vec<_>>());
    let mut files = Vec::new();
    let mut parts = Vec::new();
    // Given in an order other than the shards'.
    for i in (0..n).rev() {
        let f = d.join(format!("shard{i}.json"));
        let s = format!("{i}/{n}");
        let c = run(&[args, &["--threads", "1", "--shard", &s]].concat(), &f);
        assert_eq!(c.chunks_run, Shard { index: i, count: n }.chunks(whole.chunks));
        assert!(c.chunks_run.len() < whole.chunks as usize, "shard {s} ran every chunk");
        parts.push(c);
        files.push(f.display().to_string());
    }
    let out = d.join("merged.json");
    let mut a: Vec<&str> = vec!["merge"];
    a.extend(files.iter().map(String::as_str));
    a.extend(["--json", out.to_str().unwrap()]);
    let o = common::run_raytri(&a);
    assert!(o.status.success(), "raytri merge: {}", String::from_utf8_lossy(&o.stderr));
    let merged = Campaign::read(&out).unwrap();
    assert_eq!(merged.timeless(), whole.timeless(), "merge(shards) is not the whole run");
    assert_eq!(merged.seconds.len(), n as usize, "one time per shard");
    // The shards differ from each other and from the whole: the equality is not of empty reports.
    assert!(parts.iter().all(|p| p.counts != whole.counts));
    println!("{name}: whole = merge of {n} shards: {:?}", whole.counts);
    whole
}

#[test]
fn fpu_soak_shards_merge_into_the_whole_run() {
    let args = ["fpu-soak", "--ops", "700", "--chunk", "100", "--sim", "native", "--quiet", "--seed", "5"];
    let whole = whole_equals_merged_shards("fpu-soak", &args, 3);
    assert_eq!(whole.counts["cases add"], 700);
    assert_eq!(whole.counts["cases div"], 700);
    assert!(whole.counts["cycles"] > 5 * 700);
    assert!(whole.ok());
}

#[test]
fn soak_shards_merge_into_the_whole_run() {
    let args = ["soak", "--transactions", "90", "--chunk", "20", "--simulator", "native", "--seed", "3"];
    let whole = whole_equals_merged_shards("soak", &args, 4);
    assert_eq!(whole.counts["transactions"], 90);
    assert!(whole.counts["completed"] > 0 && whole.counts["cycles"] > 90 * 16);
    assert!(whole.ok());
}

#[test]
fn bad_shards_are_usage_errors() {
    for (cmd, bad, says) in [
        (["fpu-soak", "--ops", "10"], "3/3", "the shard index must be below the count"),
        (["fpu-soak", "--ops", "10"], "1/0", "the shard count must be at least 1"),
        (["soak", "--transactions", "10"], "x", "expected I/N"),
        (["soak", "--transactions", "10"], "a/4", "is not a whole number"),
        (["explore", "--configs", "default"], "2/1", "the shard index must be below the count"),
    ] {
        let o = common::run_raytri(&[&cmd[..], &["--shard", bad]].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{cmd:?} --shard {bad}: {err}");
        assert!(err.contains(says), "{cmd:?} --shard {bad}: {err}");
    }
}

/// `merge` itself: the findings of all shards in chunk order (the first
/// [`campaign::KEEP_FINDINGS`]), every count summed; a missing, doubled or
/// foreign shard is refused.
#[test]
fn merge_sums_counts_keeps_findings_in_chunk_order_and_refuses_bad_sets() {
    let part = |index: u64, findings: &[u64]| Campaign {
        command: "soak".into(),
        parameters: [("seed".to_string(), "1".to_string())].into_iter().collect(),
        chunks: 5,
        shard: Shard { index, count: 2 },
        chunks_run: Shard { index, count: 2 }.chunks(5),
        counts: [("cases".to_string(), 10 + index), ("mismatches".to_string(), findings.len() as u64)].into_iter().collect(),
        findings_total: findings.len() as u64,
        findings: findings.iter().map(|&c| Finding { chunk: c, what: format!("bad in {c}") }).collect(),
        seconds: vec![1.0],
    };
    let m = campaign::merge(&[("b".into(), part(1, &[1, 3, 3])), ("a".into(), part(0, &[0, 4]))]).unwrap();
    assert_eq!(m.counts["cases"], 21);
    assert_eq!(m.counts["mismatches"], 5);
    assert_eq!(m.findings.iter().map(|f| f.chunk).collect::<Vec<_>>(), [0, 1, 3, 3, 4]);
    assert_eq!((m.shard, m.chunks_run.clone()), (Shard::WHOLE, vec![0, 1, 2, 3, 4]));
    assert!(!m.ok());
    let err = |parts: Vec<(String, Campaign)>| format!("{:#}", campaign::merge(&parts).unwrap_err());
    assert!(err(vec![("a".into(), part(0, &[]))]).contains("shard(s) 1/2 missing"));
    assert!(err(vec![("a".into(), part(0, &[])), ("b".into(), part(0, &[]))]).contains("given twice"));
    let mut other = part(1, &[]);
    other.parameters.insert("seed".into(), "2".into());
    assert!(err(vec![("a".into(), part(0, &[])), ("b".into(), other)]).contains("parameters differ"));
}
