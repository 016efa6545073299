//! Running the external tools (Yosys, ABC) in a work directory, their
//! versions, and writing the flow's files.
use anyhow::{anyhow, bail, Context, Result};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

/// `p` relative to the output directory `out`, for the report.
pub(super) fn rel(out: &Path, p: &Path) -> String {
    p.strip_prefix(out).unwrap_or(p).display().to_string()
}

/// A tool's first output line (the tool looked up through [`raytri_tools`],
/// which names the install command when it is missing).
fn version(argv: &[&str]) -> Result<String> {
    let path = raytri_tools::require(argv[0])?;
    let o = Command::new(path)
        .args(&argv[1..])
        .stdin(Stdio::null())
        .output()
        .map_err(|e| anyhow!("cannot run `{}`: {e}", argv.join(" ")))?;
    let text = String::from_utf8_lossy(&o.stdout);
    Ok(text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with("ABC command line"))
        .unwrap_or("(no version printed)")
        .to_string())
}

/// Checks that yosys and yosys-abc run; their versions.
pub fn require_tools() -> Result<(String, String)> {
    Ok((version(&["yosys", "-V"])?, version(&["yosys-abc", "-c", "version"])?))
}

/// Runs `argv` in `dir`, stdout+stderr into `log`; its wall time and output.
pub(super) fn run_tool(dir: &Path, argv: &[String], log: &Path) -> Result<(f64, String)> {
    let t0 = Instant::now();
    let o = Command::new(&argv[0])
        .args(&argv[1..])
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .with_context(|| format!("cannot run `{}`", argv.join(" ")))?;
    let secs = t0.elapsed().as_secs_f64();
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    std::fs::write(log, &text).with_context(|| format!("cannot write {}", log.display()))?;
    if !o.status.success() {
        let tail: Vec<&str> = text.lines().rev().take(20).collect();
        bail!(
            "`{}` failed ({}) in {}; last lines of {}:\n{}",
            argv.join(" "),
            o.status,
            dir.display(),
            log.display(),
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        );
    }
    Ok((secs, text))
}

/// Writes `text` to `path`, creating its directory.
pub(super) fn write(path: &Path, text: &str) -> Result<()> {
    if let Some(p) = path.parent() {
        std::fs::create_dir_all(p).with_context(|| format!("cannot create {}", p.display()))?;
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// Replaces each `${KEY}` of `t` (one pass: a value may hold variables).
pub(super) fn fill_some(t: &str, vars: &[(&str, String)]) -> String {
    let mut s = t.to_string();
    for (k, v) in vars {
        s = s.replace(&format!("${{{k}}}"), v);
    }
    s
}

/// Replaces each `${KEY}` of `t`; every one must be known.
pub(super) fn fill(t: &str, vars: &[(&str, String)]) -> String {
    let s = fill_some(t, vars);
    assert!(!s.contains("${"), "unfilled template variable in {}", &s[s.find("${").unwrap()..][..20]);
    s
}

/// The `RAYTRI_COVER` macro every harness file opens with: a cover, or with
/// `RAYTRI_COVER_AS_BAD` (as `raytri formal` reads the file) the assertion of
/// its negation, whose counterexample is the witness.
pub(super) const COVER_MACRO: &str = "`ifdef RAYTRI_COVER_AS_BAD\n`define RAYTRI_COVER(name, cond) name: assert (!(cond));\n`else\n`define RAYTRI_COVER(name, cond) name: cover (cond);\n`endif\n";
