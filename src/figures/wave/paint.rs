//! What the picture's parts share: the geometry (px) and colours, the
//! number and text helpers, and the stretches of constant value ([`Seg`])
//! a signal's row is drawn from.
use raytri_sim::vcd_read::{Trace, Value};

// Geometry (px) and colours of the pictures.
pub(super) const NAME_FONT: f64 = 13.0;
pub(super) const VALUE_FONT: f64 = 11.5;
/// Advance of DejaVu Sans Mono (and most monospace fonts): 0.602 em.
pub(super) const MONO_ADVANCE: f64 = 0.602;
pub(super) const ROW_H: f64 = 28.0;
pub(super) const WAVE_H: f64 = 18.0;
pub(super) const AXIS_H: f64 = 34.0;
pub(super) const PAD: f64 = 12.0;
pub(super) const SLANT: f64 = 3.0;
pub(super) const SANS: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
pub(super) const MONO: &str = "DejaVu Sans Mono, Menlo, Consolas, monospace";
pub(super) const INK: &str = "#1f2328";
pub(super) const MUTED: &str = "#656d76";
pub(super) const GRID: &str = "#dfe4ea";
pub(super) const STRIPE: &str = "#f6f8fa";
pub(super) const NAMES_BG: &str = "#eef1f5";
pub(super) const DIGITAL: &str = "#1a7f37";
pub(super) const DIGITAL_FILL: &str = "#e6f4ea";
pub(super) const CLOCK_INK: &str = "#3a5a8c";
pub(super) const BUS: &str = "#2f5f9f";
pub(super) const BUS_FILL: &str = "#e9f0fa";
pub(super) const ENUM: &str = "#8a5a00";
pub(super) const ENUM_FILL: &str = "#fff3d6";
pub(super) const UNKNOWN: &str = "#cf222e";
pub(super) const UNKNOWN_FILL: &str = "#ffe7e7";
pub(super) const HIGHZ: &str = "#bf8700";

/// Formats a coordinate (one decimal).
pub(super) fn f(x: f64) -> String {
    format!("{:.1}", x)
}

/// Formats a time in ns without needless digits.
pub(super) fn fmt_ns(ns: f64) -> String {
    let s = format!("{:.3}", ns);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

pub(super) fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// The label that fits `room` px in monospace: the whole text, else a prefix
/// of at least 3 characters and `…`, else nothing (a shorter prefix says
/// little and clutters).
pub(super) fn fit(text: &str, room: f64) -> Option<String> {
    let cw = VALUE_FONT * MONO_ADVANCE;
    let fits = (room / cw).floor().max(0.0) as usize;
    let n = text.chars().count();
    if n <= fits {
        Some(text.to_string())
    } else if fits >= 4 {
        Some(
            text.chars()
                .take(fits - 1)
                .chain(std::iter::once('…'))
                .collect(),
        )
    } else {
        None
    }
}

/// A stretch of constant value inside the window.
pub(super) struct Seg<'a> {
    pub(super) t0: u64,
    pub(super) t1: u64,
    pub(super) value: Option<&'a Value>,
    /// Begins at the left edge of the window (no transition drawn there).
    pub(super) open_left: bool,
    /// Ends at the right edge of the window.
    pub(super) open_right: bool,
}

/// The stretches of constant value of `tr` from `from` to `to` (VCD time
/// units), the first and last cut by the window.
pub(super) fn segments(tr: &Trace, from: u64, to: u64) -> Vec<Seg<'_>> {
    let first = tr.changes.partition_point(|(t, _)| *t <= from);
    let mut segs = vec![];
    let mut start = from;
    let mut value = first.checked_sub(1).map(|i| &tr.changes[i].1);
    for (t, v) in tr.changes[first..].iter().take_while(|(t, _)| *t < to) {
        segs.push(Seg {
            t0: start,
            t1: *t,
            value,
            open_left: segs.is_empty(),
            open_right: false,
        });
        start = *t;
        value = Some(v);
    }
    segs.push(Seg {
        t0: start,
        t1: to,
        value,
        open_left: segs.is_empty(),
        open_right: true,
    });
    segs
}
