//! Where and when a report was made: the date (UTC), the machine (cores,
//! CPU model, memory, kernel), the tools' versions and the commit.
use serde_json::{json, Value};
use std::process::{Command, Stdio};
use std::time::{SystemTime, UNIX_EPOCH};

/// The machine a report ran on.
#[derive(Clone, Debug)]
pub struct Machine {
    /// Hardware threads available to this process (`nproc`).
    pub nproc: usize,
    /// `model name` of /proc/cpuinfo.
    pub cpu: String,
    /// MemTotal of /proc/meminfo, GiB.
    pub mem_gib: Option<f64>,
    /// `uname -sr`-like: OS and kernel release.
    pub os: String,
    /// The 1, 5 and 15 minute load averages of /proc/loadavg when probed
    /// (other work on the machine slows a benchmark down).
    pub load: Option<String>,
}

impl Machine {
    pub fn probe() -> Machine {
        let nproc = std::thread::available_parallelism().map_or(1, |n| n.get());
        let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
        let cpu = cpuinfo
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
            .unwrap_or_else(|| "unknown (no /proc/cpuinfo model name)".into());
        let mem_gib = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
            let l = m.lines().find(|l| l.starts_with("MemTotal:"))?;
            let kb: f64 = l.split_whitespace().nth(1)?.parse().ok()?;
            Some(kb / (1024.0 * 1024.0))
        });
        let release = std::fs::read_to_string("/proc/sys/kernel/osrelease").unwrap_or_default();
        let os = format!("{} {}", std::env::consts::OS, release.trim())
            .trim()
            .to_string();
        let load = std::fs::read_to_string("/proc/loadavg")
            .ok()
            .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "));
        Machine {
            nproc,
            cpu,
            mem_gib,
            os,
            load,
        }
    }

    /// One line: "nproc 2, CPU AMD EPYC, 23.5 GiB memory, linux 6.1, load average 0.50 0.40 0.30".
    pub fn line(&self) -> String {
        format!(
            "nproc {}, CPU {}, {}memory, {}{}",
            self.nproc,
            self.cpu,
            self.mem_gib.map(|g| format!("{g:.1} GiB ")).unwrap_or_default(),
            self.os,
            self.load
                .as_ref()
                .map(|l| format!(", load average {l} (1, 5, 15 min) at the start"))
                .unwrap_or_default()
        )
    }

    pub fn to_json(&self) -> Value {
        json!({"nproc": self.nproc, "cpu": self.cpu, "mem_gib": self.mem_gib, "os": self.os, "load_average": self.load})
    }
}

/// The first non-empty line `cmd args` prints (stdout, else stderr), or
/// `None` if it cannot run.
pub fn first_line(cmd: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(cmd).args(args).stdin(Stdio::null()).output().ok()?;
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    text.lines().map(str::trim).find(|l| !l.is_empty()).map(str::to_string)
}

/// The version of every tool the figures use: raytri, the Rust toolchain,
/// and every tool of `tools.tsv` (`raytri_tools`: the one list), as (tool,
/// version or why not).
pub fn tool_versions() -> Vec<(String, String)> {
    let mut out = vec![("raytri".to_string(), env!("CARGO_PKG_VERSION").to_string())];
    for t in ["rustc", "cargo"] {
        out.push((t.to_string(), first_line(t, &["--version"]).unwrap_or_else(|| "not found on PATH".into())));
    }
    for e in raytri_tools::entries() {
        let v = raytri_tools::version(e.command).unwrap_or_else(|_| "not found".into());
        out.push((e.command.to_string(), v));
    }
    out
}

/// The marker a page made from uncommitted work carries beside its source
/// revision ([`source`]).
pub const UNCOMMITTED: &str = "**made from uncommitted work**: the working tree had changes no commit holds, so no commit remakes these figures";

/// The source revision as a page states it: `commit `REV``, and for a
/// revision `git describe --dirty` marks `-dirty` the [`UNCOMMITTED`]
/// warning after it.
pub fn source(commit: Option<&str>) -> String {
    match commit {
        None => "unknown (not a git checkout)".into(),
        Some(c) if c.ends_with("-dirty") => format!("commit `{c}` — {UNCOMMITTED}"),
        Some(c) => format!("commit `{c}`"),
    }
}

/// The commit of the source tree (`git describe --always --dirty`), if the
/// tree is a git checkout.
pub fn commit() -> Option<String> {
    let out = Command::new("git")
        .args(["describe", "--always", "--dirty", "--abbrev=12"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The date and time now, UTC, as `YYYY-MM-DD HH:MM:SS UTC`.
pub fn utc_now() -> String {
    let s = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    utc(s)
}

/// `secs` since the Unix epoch as `YYYY-MM-DD HH:MM:SS UTC`.
pub fn utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let (y, m, d) = civil_from_days(days);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// Days since 1970-01-01 → (year, month, day), proleptic Gregorian
/// (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates() {
        assert_eq!(utc(0), "1970-01-01 00:00:00 UTC");
        // 2000-02-29 12:34:56 (a leap day of a century leap year).
        assert_eq!(utc(951_827_696), "2000-02-29 12:34:56 UTC");
        // 2024-12-31 23:59:59.
        assert_eq!(utc(1_735_689_599), "2024-12-31 23:59:59 UTC");
    }
}
