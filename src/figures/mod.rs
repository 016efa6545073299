//! The project's published figures, each made by a command anyone can rerun:
//!
//! - [`throughput`] — `raytri throughput`: intersections/s = Fmax / cycles,
//!   per exit of the algorithm, best, worst and the mean over a scene's
//!   ray–triangle tests, beside the thesis' accelerator and its Table 11;
//! - [`bench`] — `raytri bench`: simulation speed of the golden model, the
//!   native Rust-HDL simulation, Icarus and Verilator on the same vectors,
//!   with a bit-for-bit check of every engine's answers against the golden
//!   model;
//! - [`explore`] — `raytri explore`: the design-space table of the
//!   configurations (area, Fmax, latency, throughput, netlist simulation,
//!   toggles, FoM) and its picture;
//! - [`wave`] — the waveform pictures of a transaction (`raytri sim`
//!   without vectors), SVGs drawn from a VCD of the native simulation;
//! - [`machine`] — what a report says about where it was made: date,
//!   machine, tool versions, commit.
//!
//! `raytri report` (src/cli/report.rs) runs them all and writes the results
//! page the README's figures are taken from.
pub mod bench;
pub mod explore;
pub mod machine;
pub mod throughput;
pub mod wave;

/// Writes a Markdown section heading and a table's head: `columns` are the
/// header cells joined by `|`, `align` the separator row's cells (`---`,
/// `---:`) joined likewise.
pub fn table_head(o: &mut String, heading: &str, columns: &str, align: &str) {
    o.push_str(&format!("{heading}\n\n| {columns} |\n|{align}|\n"));
}

/// 1234567 → "1.23 M": a rate with an SI prefix and three significant digits.
pub fn si(x: f64) -> String {
    let a = x.abs();
    let (v, p) = if a >= 1e9 {
        (x / 1e9, " G")
    } else if a >= 1e6 {
        (x / 1e6, " M")
    } else if a >= 1e3 {
        (x / 1e3, " k")
    } else {
        (x, " ")
    };
    let digits = if v.abs() >= 100.0 {
        0
    } else if v.abs() >= 10.0 {
        1
    } else {
        2
    };
    format!("{v:.digits$}{p}").trim_end().to_string()
}

/// 44389.4 → "44,389": rounded to an integer, with thousands separators.
pub fn thousands(x: f64) -> String {
    let s = format!("{:.0}", x);
    let (sign, digits) = s.strip_prefix('-').map_or(("", s.as_str()), |d| ("-", d));
    let mut out = String::new();
    for (i, ch) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(ch);
    }
    format!("{sign}{out}")
}

/// A duration in seconds as "12.3 ms", "4.56 s", "789 µs".
pub fn secs(s: f64) -> String {
    if s >= 100.0 {
        format!("{s:.0} s")
    } else if s >= 1.0 {
        format!("{s:.2} s")
    } else if s >= 1e-3 {
        format!("{:.1} ms", s * 1e3)
    } else if s >= 1e-6 {
        format!("{:.1} µs", s * 1e6)
    } else {
        format!("{:.0} ns", s * 1e9)
    }
}

/// Median of `v` (the mean of the two middle values for an even count).
/// `None` for an empty slice.
pub fn median(v: &[f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    Some(if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn durations() {
        assert_eq!(secs(123.4), "123 s");
        assert_eq!(secs(1.5), "1.50 s");
        assert_eq!(secs(0.0123), "12.3 ms");
        assert_eq!(secs(2.5e-5), "25.0 µs");
        assert_eq!(secs(4.2e-8), "42 ns");
    }

    #[test]
    fn thousands_separators() {
        assert_eq!(thousands(44_389.0), "44,389");
        assert_eq!(thousands(999.0), "999");
        assert_eq!(thousands(1_234_567.4), "1,234,567");
        assert_eq!(thousands(-1234.0), "-1,234");
    }

    #[test]
    fn si_prefixes() {
        assert_eq!(si(537_800.0), "538 k");
        assert_eq!(si(1_360_000.0), "1.36 M");
        assert_eq!(si(10e9), "10.0 G");
        assert_eq!(si(42.0), "42.0");
    }
}

/// The markers of the block of a README that `raytri report --readme` writes.
pub const README_BEGIN: &str = "<!-- results:begin -->";
pub const README_END: &str = "<!-- results:end -->";

/// The block `raytri report --readme` writes: the summary of `results.md`
/// (its `## Summary` section) and its per-scene tables, under a line naming
/// the report.
pub fn readme_block(results_md: &str, page: &str) -> Option<String> {
    let start = results_md.find("## Summary\n")?;
    let rest = &results_md[start + "## Summary\n".len()..];
    let end = rest.find("\n## ").unwrap_or(rest.len());
    let made = results_md.lines().find(|l| l.starts_with("Made by `"))?;
    let made = made.split(", started").next()?.trim_start_matches("Made by ");
    let machine = results_md.lines().find(|l| l.starts_with("- Machine: "))?.trim_start_matches("- Machine: ");
    let machine = machine.split(", load average").next()?;
    let table = rest[..end].trim_end().replace("(section §N below)", &format!("(section §N of `{page}`)"));
    // The per-scene tables (the thesis' Tables 5–8, redone), if the page has them.
    let scenes = results_md.find("### Scenes rendered through").map(|a| {
        let s = &results_md[a..];
        let e = s.find("\n## ").unwrap_or(s.len());
        format!("\n\n{}", s[..e].trim_end().replacen("### ", "#### ", 2))
    });
    // The design-space table and picture (`raytri explore`), if the page has them.
    let dir = std::path::Path::new(page).parent().map(|d| d.display().to_string()).unwrap_or_default();
    let explore = results_md.lines().find(|l| l.starts_with("## ") && l.contains("Design space")).map(|h| {
        let a = results_md.find(h).unwrap_or(0) + h.len();
        let s = &results_md[a..];
        let e = s.find("\n## ").unwrap_or(s.len());
        let prefix = if dir.is_empty() { String::new() } else { format!("{dir}/") };
        format!("\n\n#### Design space (`raytri explore`)\n{}", s[..e].trim_end().replace("](img/", &format!("]({prefix}img/")).replace("\n### ", "\n##### "))
    });
    Some(format!(
        "{README_BEGIN}\n*Generated by {made} (see [`{page}`]({page}); machine: {machine}). Do not edit by hand.*\n{table}{}{}\n{README_END}",
        scenes.unwrap_or_default(),
        explore.unwrap_or_default()
    ))
}

/// Replaces the generated block of `readme` (text) with `block`.
pub fn replace_block(readme: &str, block: &str) -> Option<String> {
    let a = readme.find(README_BEGIN)?;
    let b = readme[a..].find(README_END)? + a + README_END.len();
    Some(format!("{}{}{}", &readme[..a], block, &readme[b..]))
}

