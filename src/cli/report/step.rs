//! One step of the results page: a command of this program run as a child
//! process ([`run_child`]), a step not run, or one taken from an existing
//! `raytri explore` table; and the Markdown helpers that fit a step's
//! output under the page's headings.
use anyhow::{Context, Result};
use raytri::figures::machine;
use serde_json::Value;
use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

/// One step: its command and what it gave.
pub(super) struct Step {
    pub(super) title: String,
    /// Arguments after `raytri`.
    pub(super) args: Vec<String>,
    pub(super) started: String,
    pub(super) seconds: f64,
    pub(super) ok: bool,
    /// What goes on the page.
    pub(super) markdown: String,
    /// Its JSON file, if it wrote one.
    pub(super) json: Option<Value>,
}

impl Step {
    pub(super) fn command(&self) -> String {
        std::iter::once("raytri".to_string())
            .chain(self.args.iter().map(|a| quote(a)))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

pub(super) fn quote(a: &str) -> String {
    if !a.is_empty() && a.chars().all(|c| c.is_ascii_alphanumeric() || "-_./,=:+".contains(c)) {
        a.to_string()
    } else {
        format!("'{}'", a.replace('\'', "'\\''"))
    }
}

pub(super) fn s(p: &Path) -> String {
    p.display().to_string()
}

/// Runs `raytri ARGS` (this executable); stdout captured, stderr to the terminal.
pub(super) fn run_child(title: &str, args: Vec<String>, json_file: Option<&Path>) -> Result<Step> {
    let exe = std::env::current_exe().context("cannot find this program's executable")?;
    let mut step = Step {
        title: title.into(),
        args,
        started: machine::utc_now(),
        seconds: 0.0,
        ok: false,
        markdown: String::new(),
        json: None,
    };
    eprintln!("raytri report: == {title}: {}", step.command());
    let t = Instant::now();
    let out = Command::new(&exe)
        .args(&step.args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .output()
        .with_context(|| format!("cannot run {}", exe.display()))?;
    step.seconds = t.elapsed().as_secs_f64();
    step.ok = out.status.success();
    step.markdown = String::from_utf8_lossy(&out.stdout).into_owned();
    if !step.ok {
        let _ = write!(
            step.markdown,
            "\n**This step FAILED ({}); its error is on the terminal that ran `raytri report`.**\n",
            out.status
        );
    }
    // A step that succeeded must have written its JSON; a failed one may not have.
    if let (Some(p), true) = (json_file, step.ok) {
        let t = std::fs::read_to_string(p)
            .with_context(|| format!("`{}` succeeded but wrote no {}", step.command(), p.display()))?;
        step.json = Some(
            serde_json::from_str(&t).with_context(|| format!("`{}` wrote {}: not JSON", step.command(), p.display()))?,
        );
    }
    eprintln!(
        "raytri report: {title}: {} in {:.1} s",
        if step.ok { "done" } else { "FAILED" },
        step.seconds
    );
    Ok(step)
}

/// The Summary and Bars sections of a `raytri synth` report.md.
pub(super) fn synth_sections(report_md: &str) -> String {
    let start = report_md.find("## Summary").unwrap_or(0);
    let rest = &report_md[start..];
    let end = rest.find("\n## `").map_or(rest.len(), |i| i + 1);
    rest[..end].to_string()
}

/// Headings one level down, to sit under the page's own.
pub(super) fn demote(md: &str) -> String {
    md.lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("#{l}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

pub(super) fn not_run(title: &str, args: Vec<String>, why: &str) -> Step {
    Step {
        title: title.into(),
        args,
        started: "not run".into(),
        seconds: 0.0,
        ok: false,
        markdown: format!("**Not run: {why}.**\n"),
        json: None,
    }
}

/// The design-space section from an existing `raytri explore` table (read
/// through its own structs), its picture written to `out/img/explore.svg`.
pub(super) fn explore_step(json: &Path, out: &Path) -> Result<Step> {
    use raytri::figures::explore::Table;
    let mut t = Table::read(json).with_context(|| "--explore-json (make one with `raytri explore --out DIR`)")?;
    // Rows of a design other than today's claim nothing (and fail the step).
    t.recheck().with_context(|| format!("--explore-json {}", json.display()))?;
    let img = out.join("img");
    std::fs::create_dir_all(&img).with_context(|| format!("cannot create {}", img.display()))?;
    std::fs::write(img.join("explore.svg"), t.to_svg()).with_context(|| format!("cannot write {}", img.display()))?;
    let mut pictures = String::new();
    for (name, svg) in t.further_svgs() {
        std::fs::write(img.join(&name), svg).with_context(|| format!("cannot write {}", img.join(&name).display()))?;
        pictures += &format!("![area against worst-case time per intersection, {}](img/{name})\n\n", name.trim_start_matches("explore-").trim_end_matches(".svg"));
    }
    let problems = raytri::figures::explore::problems(&t);
    Ok(Step {
        title: "Design space (existing explore run)".into(),
        args: t.invocation.split_whitespace().skip(1).map(String::from).collect(),
        started: format!("earlier ({})", t.started),
        seconds: t.seconds,
        ok: problems.is_empty(),
        markdown: format!(
            "Taken from `{}` (given with --explore-json; not rerun by this report).\n\n\
             ![area against worst-case time per intersection](img/explore.svg)\n\n{pictures}{}",
            s(json),
            t.to_markdown().replacen("## Design space: the generator's configurations\n\n", "", 1)
        ),
        json: Some(serde_json::to_value(&t).context("the explore table as JSON")?),
    })
}
