//! The SVG of a time window of [`Waves`]: the canvas, the name column, the
//! time axis, the clock grid, and a row per signal (drawn by `draw.rs`; the
//! geometry, colours and text helpers both use are in `paint.rs`).
use super::draw::{draw_bus, draw_digital, Row};
use super::paint::*;
use anyhow::{anyhow, bail, Result};
use raytri_sim::vcd_read::Waves;
use std::fmt::Write as _;

/// Draws `waves` from `from_ps` to `to_ps` (cut at the end of the data) at
/// `px_per_ns`, with grid lines at the rising edges of `clock` (one of the
/// signals) if given. Returns the SVG text.
pub fn render_svg(
    waves: &Waves,
    from_ps: u64,
    to_ps: u64,
    px_per_ns: f64,
    clock: Option<&str>,
) -> Result<String> {
    let from = waves.units(from_ps);
    let to = waves.units(to_ps).min(waves.end);
    if from >= to {
        bail!(
            "empty window: {} ns to {} ns, the VCD holds data up to {} ns",
            fmt_ns(from_ps as f64 / 1000.0),
            fmt_ns(to_ps as f64 / 1000.0),
            fmt_ns(waves.ns(waves.end))
        );
    }
    if waves.traces.is_empty() {
        bail!("no signals to draw");
    }
    if !(px_per_ns > 0.0 && px_per_ns.is_finite()) {
        bail!("bad scale {px_per_ns} px/ns");
    }
    let clock = match clock {
        Some(c) => Some(
            waves
                .traces
                .iter()
                .find(|t| t.name == c)
                .ok_or_else(|| anyhow!("clock `{c}` is not one of the signals drawn"))?,
        ),
        None => None,
    };

    let names: Vec<(String, String)> = waves
        .traces
        .iter()
        .map(|t| {
            let range = if t.width > 1 {
                format!("[{}:0]", t.width - 1)
            } else {
                String::new()
            };
            (t.name.clone(), range)
        })
        .collect();
    // Sans-serif is narrower than 0.62 em a character on average.
    let name_w = names
        .iter()
        .map(|(n, r)| {
            n.chars().count() as f64 * NAME_FONT * 0.62
                + r.chars().count() as f64 * NAME_FONT * 0.56
        })
        .fold(0.0, f64::max);
    let left = PAD + name_w + 2.0 * PAD;
    let x = |t: u64| left + (waves.ns(t) - waves.ns(from)) * px_per_ns;
    let right = x(to);
    let width = (right + 2.0 * PAD).ceil();
    let top = PAD + AXIS_H;
    let bottom = top + ROW_H * waves.traces.len() as f64;
    let height = (bottom + PAD).ceil();

    let mut s = String::new();
    let w = &mut s;
    writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#)?;
    writeln!(
        w,
        r#"<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{width}" height="{height}" viewBox="0 0 {width} {height}">"#
    )?;
    writeln!(
        w,
        r##"<rect x="0" y="0" width="{width}" height="{height}" fill="#ffffff"/>"##
    )?;

    // Row stripes and the name column.
    writeln!(w, r#"<g id="rows">"#)?;
    writeln!(
        w,
        r#"<rect x="0" y="0" width="{}" height="{height}" fill="{NAMES_BG}"/>"#,
        f(left - PAD)
    )?;
    for i in (1..waves.traces.len()).step_by(2) {
        let y = top + ROW_H * i as f64;
        writeln!(
            w,
            r#"<rect x="{}" y="{}" width="{}" height="{ROW_H}" fill="{STRIPE}"/>"#,
            f(left - PAD),
            f(y),
            f(width - left + PAD)
        )?;
    }
    writeln!(
        w,
        r##"<line x1="{0}" y1="0" x2="{0}" y2="{height}" stroke="#c9d1d9" stroke-width="1"/>"##,
        f(left - PAD)
    )?;
    writeln!(w, "</g>")?;

    // Time axis: a nice step of at least 60 px, labelled in ns.
    let step = nice_step(60.0 / px_per_ns);
    let minor = step
        / if (step / 10f64.powf(step.log10().floor()) - 2.0).abs() < 1e-9 {
            4.0
        } else {
            5.0
        };
    let (ns0, ns1) = (waves.ns(from), waves.ns(to));
    let xn = |ns: f64| left + (ns - ns0) * px_per_ns;
    let axis_y = top - 6.0;
    writeln!(
        w,
        r#"<g id="axis" font-family="{SANS}" font-size="11" fill="{MUTED}" text-anchor="middle">"#
    )?;
    writeln!(
        w,
        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{MUTED}" stroke-width="1"/>"#,
        f(left),
        f(axis_y),
        f(right),
        f(axis_y)
    )?;
    let mut k = (ns0 / minor).ceil() as i64;
    while (k as f64) * minor <= ns1 + 1e-9 {
        let ns = k as f64 * minor;
        let major = ((ns / step).round() * step - ns).abs() < 1e-6 * step;
        let len = if major { 6.0 } else { 3.0 };
        writeln!(
            w,
            r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{MUTED}" stroke-width="1"/>"#,
            f(xn(ns)),
            f(axis_y - len),
            f(axis_y)
        )?;
        if major {
            writeln!(
                w,
                r#"<text x="{}" y="{}">{} ns</text>"#,
                f(xn(ns)),
                f(axis_y - 10.0),
                fmt_ns(ns)
            )?;
        }
        k += 1;
    }
    writeln!(w, "</g>")?;

    // Grid at the rising edges of the clock.
    if let Some(clk) = clock {
        writeln!(w, r#"<g id="clock-grid" stroke="{GRID}" stroke-width="1">"#)?;
        for t in clk.rising_edges().into_iter().filter(|t| *t > from && *t <= to) {
            writeln!(
                w,
                r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>"#,
                f(x(t)),
                f(top),
                f(bottom)
            )?;
        }
        writeln!(w, "</g>")?;
    }

    // Names.
    writeln!(
        w,
        r#"<g id="names" font-family="{SANS}" font-size="{NAME_FONT}" fill="{INK}">"#
    )?;
    for (i, (n, r)) in names.iter().enumerate() {
        let y = top + ROW_H * i as f64 + ROW_H / 2.0 + NAME_FONT * 0.35;
        write!(w, r#"<text x="{}" y="{}">{}"#, f(PAD), f(y), esc(n))?;
        if !r.is_empty() {
            write!(w, r#"<tspan fill="{MUTED}">{}</tspan>"#, esc(r))?;
        }
        writeln!(w, "</text>")?;
    }
    writeln!(w, "</g>")?;

    // Waves.
    for (i, tr) in waves.traces.iter().enumerate() {
        let y_top = top + ROW_H * i as f64 + (ROW_H - WAVE_H) / 2.0;
        let y_bot = y_top + WAVE_H;
        let y_mid = (y_top + y_bot) / 2.0;
        let segs = segments(tr, from, to);
        writeln!(w, r#"<g id="signal-{}">"#, esc(&tr.name))?;
        let row = Row { waves, tr, segs: &segs, x: &x, ys: (y_top, y_mid, y_bot) };
        if tr.is_digital() {
            draw_digital(w, &row, clock.map(|c| c.name == tr.name) == Some(true))?;
        } else {
            draw_bus(w, &row)?;
        }
        writeln!(w, "</g>")?;
    }
    writeln!(w, "</svg>")?;
    Ok(s)
}

/// The smallest 1, 2 or 5 times a power of ten that is at least `min`.
fn nice_step(min: f64) -> f64 {
    let p = 10f64.powf(min.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= min * (1.0 - 1e-9))
        .unwrap_or(10.0 * p)
}
