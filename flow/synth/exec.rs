//! Running the tools: the progress line, and every command run in its
//! working directory, timed and recorded for the report.
use super::tool::install_hint;
use anyhow::{anyhow, bail, Context, Result};
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Status line while the flow runs (a spinner on a terminal, plain lines
/// otherwise), listing the steps in progress and the phase nextpnr is in.
pub struct Progress {
    bar: indicatif::ProgressBar,
    running: Mutex<BTreeMap<String, String>>,
    quiet: bool,
    /// Printed before each line: the command's name.
    prefix: &'static str,
}

impl Progress {
    pub fn new(quiet: bool) -> Self {
        Self::named(quiet, "raytri synth")
    }

    /// A progress display whose lines start with `prefix`.
    pub fn named(quiet: bool, prefix: &'static str) -> Self {
        let bar = if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            let b = indicatif::ProgressBar::new_spinner();
            b.set_style(
                indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_msg}")
                    .expect("valid template"),
            );
            b.enable_steady_tick(Duration::from_millis(250));
            b
        };
        Progress {
            bar,
            running: Mutex::new(BTreeMap::new()),
            quiet,
            prefix,
        }
    }
    pub fn refresh(&self) {
        let r = self.running.lock().unwrap();
        let msg: Vec<String> = r
            .iter()
            .map(|(k, v)| if v.is_empty() { k.clone() } else { format!("{k}: {v}") })
            .collect();
        self.bar.set_message(msg.join(" | "));
    }
    pub fn start(&self, label: &str) {
        self.running.lock().unwrap().insert(label.to_string(), String::new());
        self.refresh();
    }
    pub fn phase(&self, label: &str, phase: &str) {
        if let Some(v) = self.running.lock().unwrap().get_mut(label) {
            *v = phase.to_string();
        }
        self.refresh();
    }
    pub fn done(&self, label: &str, line: &str) {
        self.running.lock().unwrap().remove(label);
        self.refresh();
        self.line(&format!("{label}: {line}"));
    }
    /// Prints one line above the spinner.
    pub fn line(&self, s: &str) {
        if !self.quiet {
            self.bar.suspend(|| eprintln!("{}: {s}", self.prefix));
        }
    }
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

// ---------------------------------------------------------------------------
// Running commands
// ---------------------------------------------------------------------------

/// One command the flow ran, as a person would type it.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct CommandRun {
    pub step: String,
    /// Working directory, relative to `DIR`.
    pub cwd: String,
    pub argv: Vec<String>,
    pub seconds: f64,
}

impl CommandRun {
    pub fn shell(&self) -> String {
        format!("(cd {} && {})", self.cwd, self.argv.join(" "))
    }
}

pub(crate) fn tail(path: &Path, n: usize) -> String {
    let t = std::fs::read_to_string(path).unwrap_or_default();
    let lines: Vec<&str> = t.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Runs `argv` in `out/cwd`; for nextpnr, streams its log to `progress`.
/// `argv[0]` is found where [`raytri_tools::find`] looks (a Python tool in
/// the virtual environment too); the record keeps the name as typed.
pub(crate) fn run_cmd(
    out: &Path,
    cwd: &str,
    step: &str,
    argv: &[String],
    log: &str,
    progress: &Progress,
    label: &str,
) -> Result<CommandRun> {
    let dir = out.join(cwd);
    let t0 = Instant::now();
    let exe = raytri_tools::find(&argv[0]).unwrap_or_else(|| argv[0].clone().into());
    let mut child = Command::new(&exe)
        .args(&argv[1..])
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                anyhow!(
                    "`{}` is not installed; install it with `{}`",
                    argv[0],
                    install_hint(&argv[0])
                )
            } else {
                anyhow!("cannot run `{}`: {e}", argv[0])
            }
        })?;
    let mut stderr_keep = Vec::new();
    if let Some(err) = child.stderr.take() {
        for line in BufReader::new(err).lines().map_while(|l| l.ok()) {
            let l = line.trim();
            // nextpnr's phases: "Info: Running main analytical placer.", routing iterations, …
            if let Some(p) = l.strip_prefix("Info: ") {
                if p.starts_with("Running")
                    || p.starts_with("Routing")
                    || p.contains("at iteration")
                    || p.starts_with("Packing")
                    || p.starts_with("Placing")
                    || p.starts_with("Setting up")
                    || p.contains("placer iter")
                {
                    let p: String = p.chars().take(70).collect();
                    progress.phase(label, &p);
                }
            } else if !l.is_empty() {
                stderr_keep.push(line.clone());
            }
        }
    }
    let status = child.wait()?;
    let seconds = t0.elapsed().as_secs_f64();
    if !status.success() {
        bail!(
            "step `{step}` of {cwd} failed ({status}): `{}` in {}\n--- last lines of {} ---\n{}\n{}",
            argv.join(" "),
            dir.display(),
            dir.join(log).display(),
            tail(&dir.join(log), 25),
            stderr_keep.join("\n")
        );
    }
    Ok(CommandRun {
        step: step.to_string(),
        cwd: cwd.to_string(),
        argv: argv.to_vec(),
        seconds,
    })
}

pub(crate) fn strs(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

pub(crate) fn read_json(path: &Path) -> Result<Value> {
    let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    // Yosys 0.23's `stat -json -top X` prints its hierarchy tree as plain
    // text lines (`   fpu__ua   1`) inside the JSON; JSON lines always hold
    // a quote or a brace, so drop the others.
    let t: String = t
        .lines()
        .filter(|l| l.trim().is_empty() || l.contains(['"', '{', '}', '[', ']']))
        .map(|l| format!("{l}\n"))
        .collect();
    serde_json::from_str(&t).with_context(|| format!("{} is not valid JSON", path.display()))
}

pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}
