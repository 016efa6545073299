//! Waveform pictures: SVGs of one transaction from a native-simulation VCD.
//!
//! The renderer is our own (Rust-HDL's `vcd_to_svg` drew a bus that changes
//! late in the window with its first value and narrow bus values as `!`).
//! [`Waves::read`] parses a VCD with the `vcd` crate, keeping only the
//! signals asked for, addressed by dotted scope path (`uut.state.q`);
//! [`render_svg`] draws a time window of them as plain SVG 1.1:
//!
//! - one row per signal, its name (and `[msb:0]` for a bus) on the left;
//! - a 1-bit signal as a digital waveform (`x` as a red box, `z` as a
//!   mid-level amber line);
//! - a wider signal as a bus of hexagons, its value in hex (`3f800000`;
//!   `x`/`z` per nibble, `X`/`Z` for a nibble partly unknown), a string value
//!   (an enum state written by name) as the name, a real as the number;
//! - a label that does not fit its interval is cut to a prefix and `…`, or
//!   left out; every segment carries a `<title>` with its full value;
//! - a time axis in ns at the top and light grid lines at the rising edges
//!   of the clock.
//!
//! Nothing is drawn beyond the last timestamp of the VCD: a window that
//! reaches past it is cut there.
use anyhow::{anyhow, bail, Context, Result};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The signals drawn, top to bottom (VCD scope names of the native model).
pub const SIGNALS: &[&str] = &[
    "uut.clk",
    "uut.rst",
    "uut.data_av_i",
    "uut.data_i",
    "uut.state.q",
    "uut.ucode.pc_o",
    "uut.fpu.start_i",
    "uut.fpu.op_i",
    "uut.fpu.ready_o",
    "uut.fpu.result_o",
    "uut.done_o",
    "uut.collision_o",
    "uut.data_o",
];

/// Picoseconds per clock cycle in the native VCD (`sim/native.rs`).
pub const CYCLE_PS: u64 = 10_000;

/// The clock whose rising edges get grid lines.
const CLOCK: &str = "uut.clk";

/// Draws the first transaction of a VCD written by
/// `rti_requests::run_native` (a reset cycle, 15 words, the start strobe,
/// `latency` cycles to `done_o`) as three pictures next to `svg`:
/// `<stem>.svg` the whole transaction, `<stem>-load.svg` the load and the
/// first steps, `<stem>-done.svg` the last steps and `done_o`. Returns them.
///
/// Scale: [`px_per_cycle`] of the window length (24 px a cycle for long
/// windows, up to 72 for short ones so that 32-bit values are readable).
pub fn transaction_svg(vcd: &Path, svg: &Path, latency: u32) -> Result<Vec<PathBuf>> {
    let strobe = 16u64; // cycle of the start strobe
    let done = strobe + latency as u64;
    let stem = svg.with_extension("");
    let stem = stem.display();
    let windows: [(PathBuf, u64, u64); 3] = [
        (svg.to_path_buf(), 0, done + 4),
        (format!("{stem}-load.svg").into(), 0, strobe + 8),
        (
            format!("{stem}-done.svg").into(),
            done.saturating_sub(16),
            done + 4,
        ),
    ];
    let file =
        std::fs::File::open(vcd).with_context(|| format!("cannot open VCD {}", vcd.display()))?;
    let waves = Waves::read(std::io::BufReader::new(file), SIGNALS)
        .with_context(|| format!("cannot read VCD {}", vcd.display()))?;
    let mut out = vec![];
    for (path, from, to) in windows {
        // The cycles actually shown: the window is cut at the end of the VCD.
        let shown_ps = (to * CYCLE_PS).min(waves.end_ps().max(from * CYCLE_PS)) - from * CYCLE_PS;
        let cycles = (shown_ps as f64 / CYCLE_PS as f64).max(1.0);
        let px_per_ns = px_per_cycle(cycles) / (CYCLE_PS as f64 / 1000.0);
        let text = render_svg(
            &waves,
            from * CYCLE_PS,
            to * CYCLE_PS,
            px_per_ns,
            Some(CLOCK),
        )
        .with_context(|| format!("cannot draw {} from {}", path.display(), vcd.display()))?;
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        out.push(path);
    }
    Ok(out)
}

/// Horizontal scale of a window of `cycles` clock cycles: 24 px a cycle, more
/// (up to 72, what an 8-digit hex value needs in one cycle) while the wave
/// area stays within 1800 px. The picture is thus always wider than 800 px.
pub fn px_per_cycle(cycles: f64) -> f64 {
    (1800.0 / cycles).clamp(24.0, 72.0)
}

/// One value of a signal.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Bits, most significant first (a vector shorter than the declared
    /// width is extended on the left as the VCD format says).
    Bits(Vec<vcd::Value>),
    /// A string (`s…` in the VCD), as Rust-HDL writes an enum state.
    Text(String),
    /// A real (`r…`).
    Real(f64),
}

impl Value {
    /// The label drawn: a bit for 1-bit values, hex for vectors.
    pub fn label(&self) -> String {
        match self {
            Value::Text(s) => s.clone(),
            Value::Real(r) => format!("{r}"),
            Value::Bits(b) if b.len() == 1 => bit_char(b[0]).to_string(),
            Value::Bits(b) => hex(b),
        }
    }

    fn is_scalar(&self) -> bool {
        matches!(self, Value::Bits(b) if b.len() == 1)
    }

    fn has_unknown(&self) -> bool {
        matches!(self, Value::Bits(b) if b.iter().any(|v| matches!(v, vcd::Value::X)))
    }

    fn all_z(&self) -> bool {
        matches!(self, Value::Bits(b) if b.iter().all(|v| matches!(v, vcd::Value::Z)))
    }
}

fn bit_char(v: vcd::Value) -> char {
    match v {
        vcd::Value::V0 => '0',
        vcd::Value::V1 => '1',
        vcd::Value::X => 'x',
        vcd::Value::Z => 'z',
    }
}

/// Hex of bits given most significant first: a nibble of 0/1 as its digit,
/// all `x` as `x`, all `z` as `z`, partly `x` as `X`, partly `z` as `Z`.
fn hex(bits: &[vcd::Value]) -> String {
    use vcd::Value::*;
    let pad = (4 - bits.len() % 4) % 4;
    let fill = match bits.first() {
        Some(X) => X,
        Some(Z) => Z,
        _ => V0,
    };
    let padded: Vec<vcd::Value> = std::iter::repeat_n(fill, pad)
        .chain(bits.iter().copied())
        .collect();
    padded
        .chunks(4)
        .map(|n| {
            if n.iter().all(|b| matches!(b, V0 | V1)) {
                let d = n.iter().fold(0u32, |a, b| a * 2 + matches!(b, V1) as u32);
                char::from_digit(d, 16).unwrap()
            } else if n.iter().all(|b| matches!(b, X)) {
                'x'
            } else if n.iter().all(|b| matches!(b, Z)) {
                'z'
            } else if n.contains(&X) {
                'X'
            } else {
                'Z'
            }
        })
        .collect()
}

/// The changes of one signal.
#[derive(Clone, Debug)]
pub struct Trace {
    /// Dotted scope path, as asked for.
    pub name: String,
    /// Declared width in bits (0 for Rust-HDL's enum states).
    pub width: u32,
    /// (time in VCD units, value): times strictly increasing, consecutive
    /// values different; the last change at a timestamp wins.
    pub changes: Vec<(u64, Value)>,
}

impl Trace {
    fn push(&mut self, t: u64, v: Value) {
        if matches!(self.changes.last(), Some((lt, _)) if *lt == t) {
            self.changes.pop();
        }
        if matches!(self.changes.last(), Some((_, lv)) if *lv == v) {
            return;
        }
        self.changes.push((t, v));
    }

    /// The value at time `t` (VCD units), `None` before the first one.
    pub fn at(&self, t: u64) -> Option<&Value> {
        let i = self.changes.partition_point(|(ct, _)| *ct <= t);
        i.checked_sub(1).map(|i| &self.changes[i].1)
    }

    fn is_digital(&self) -> bool {
        self.width == 1 && self.changes.iter().all(|(_, v)| v.is_scalar())
    }
}

/// The signals read from a VCD.
#[derive(Clone, Debug)]
pub struct Waves {
    /// Picoseconds per VCD time unit (from `$timescale`).
    pub ps_per_unit: f64,
    /// The last timestamp of the VCD, in its units: the end of the data.
    pub end: u64,
    /// In the order asked for.
    pub traces: Vec<Trace>,
}

impl Waves {
    /// Parses a VCD, keeping the signals `names` (dotted scope paths, e.g.
    /// `uut.fpu.ready_o`). A name not in the VCD is an error naming it.
    pub fn read(r: impl Read, names: &[&str]) -> Result<Waves> {
        let mut parser = vcd::Parser::new(r);
        let header = parser.parse_header().context("bad VCD header")?;
        let (n, unit) = header
            .timescale
            .ok_or_else(|| anyhow!("the VCD has no $timescale"))?;
        let ps_per_unit = n as f64 * 1e12 / unit.divisor() as f64;
        let mut by_code: HashMap<vcd::IdCode, Vec<usize>> = HashMap::new();
        let mut traces = vec![];
        for (i, name) in names.iter().enumerate() {
            let var = find_var(&header, name).ok_or_else(|| {
                anyhow!(
                    "signal `{name}` is not in the VCD (top scopes: {})",
                    top_scopes(&header)
                )
            })?;
            by_code.entry(var.code).or_default().push(i);
            traces.push(Trace {
                name: name.to_string(),
                width: var.size,
                changes: vec![],
            });
        }
        let mut t = 0u64;
        for cmd in parser {
            let (code, v) = match cmd.context("bad VCD data")? {
                vcd::Command::Timestamp(ts) => {
                    if ts < t {
                        bail!("VCD time goes back from {t} to {ts}");
                    }
                    t = ts;
                    continue;
                }
                vcd::Command::ChangeScalar(c, v) => (c, Value::Bits(vec![v])),
                vcd::Command::ChangeVector(c, v) => (c, Value::Bits(v)),
                vcd::Command::ChangeReal(c, r) => (c, Value::Real(r)),
                vcd::Command::ChangeString(c, s) => (c, Value::Text(s)),
                _ => continue,
            };
            for &i in by_code.get(&code).into_iter().flatten() {
                let tr = &mut traces[i];
                let v = match v.clone() {
                    Value::Bits(b) => Value::Bits(extend(b, tr.width)),
                    other => other,
                };
                tr.push(t, v);
            }
        }
        Ok(Waves {
            ps_per_unit,
            end: t,
            traces,
        })
    }

    /// The end of the data in picoseconds.
    pub fn end_ps(&self) -> u64 {
        (self.end as f64 * self.ps_per_unit).round() as u64
    }

    fn units(&self, ps: u64) -> u64 {
        (ps as f64 / self.ps_per_unit).round() as u64
    }

    fn ns(&self, t: u64) -> f64 {
        t as f64 * self.ps_per_unit / 1000.0
    }
}

/// Left-extends a vector to `width` bits (with 0, or with `x`/`z` if that
/// is its leading bit), as the VCD format specifies.
fn extend(mut b: Vec<vcd::Value>, width: u32) -> Vec<vcd::Value> {
    let w = width as usize;
    if w > 1 && b.len() < w {
        let fill = match b.first() {
            Some(vcd::Value::X) => vcd::Value::X,
            Some(vcd::Value::Z) => vcd::Value::Z,
            _ => vcd::Value::V0,
        };
        b.splice(0..0, std::iter::repeat_n(fill, w - b.len()));
    }
    b
}

fn find_var<'h>(header: &'h vcd::Header, name: &str) -> Option<&'h vcd::Var> {
    let path: Vec<&str> = name.split('.').collect();
    if path.len() == 1 {
        return header.items.iter().find_map(|it| match it {
            vcd::ScopeItem::Var(v) if v.reference == name => Some(v),
            _ => None,
        });
    }
    header.find_var(&path)
}

fn top_scopes(header: &vcd::Header) -> String {
    let names: Vec<&str> = header
        .items
        .iter()
        .filter_map(|it| match it {
            vcd::ScopeItem::Scope(s) => Some(s.identifier.as_str()),
            _ => None,
        })
        .collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

// Geometry (px) and colours of the pictures.
const NAME_FONT: f64 = 13.0;
const VALUE_FONT: f64 = 11.5;
/// Advance of DejaVu Sans Mono (and most monospace fonts): 0.602 em.
const MONO_ADVANCE: f64 = 0.602;
const ROW_H: f64 = 28.0;
const WAVE_H: f64 = 18.0;
const AXIS_H: f64 = 34.0;
const PAD: f64 = 12.0;
const SLANT: f64 = 3.0;
const SANS: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
const MONO: &str = "DejaVu Sans Mono, Menlo, Consolas, monospace";
const INK: &str = "#1f2328";
const MUTED: &str = "#656d76";
const GRID: &str = "#dfe4ea";
const STRIPE: &str = "#f6f8fa";
const NAMES_BG: &str = "#eef1f5";
const DIGITAL: &str = "#1a7f37";
const DIGITAL_FILL: &str = "#e6f4ea";
const CLOCK_INK: &str = "#3a5a8c";
const BUS: &str = "#2f5f9f";
const BUS_FILL: &str = "#e9f0fa";
const ENUM: &str = "#8a5a00";
const ENUM_FILL: &str = "#fff3d6";
const UNKNOWN: &str = "#cf222e";
const UNKNOWN_FILL: &str = "#ffe7e7";
const HIGHZ: &str = "#bf8700";

/// Formats a coordinate (one decimal).
fn f(x: f64) -> String {
    format!("{:.1}", x)
}

/// Formats a time in ns without needless digits.
fn fmt_ns(ns: f64) -> String {
    let s = format!("{:.3}", ns);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn esc(s: &str) -> String {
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
fn fit(text: &str, room: f64) -> Option<String> {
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
struct Seg<'a> {
    t0: u64,
    t1: u64,
    value: Option<&'a Value>,
    /// Begins at the left edge of the window (no transition drawn there).
    open_left: bool,
    /// Ends at the right edge of the window.
    open_right: bool,
}

fn segments(tr: &Trace, from: u64, to: u64) -> Vec<Seg<'_>> {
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
        let mut last = clk.at(from);
        for (t, v) in clk.changes.iter().filter(|(t, _)| *t > from && *t <= to) {
            let rising = v == &Value::Bits(vec![vcd::Value::V1])
                && last == Some(&Value::Bits(vec![vcd::Value::V0]));
            if rising {
                writeln!(
                    w,
                    r#"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>"#,
                    f(x(*t)),
                    f(top),
                    f(bottom)
                )?;
            }
            last = Some(v);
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
        if tr.is_digital() {
            draw_digital(
                w,
                waves,
                tr,
                &segs,
                &x,
                (y_top, y_mid, y_bot),
                clock.map(|c| c.name == tr.name) == Some(true),
            )?;
        } else {
            draw_bus(w, waves, tr, &segs, &x, (y_top, y_mid, y_bot))?;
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

fn title(waves: &Waves, tr: &Trace, seg: &Seg) -> String {
    let v = seg
        .value
        .map(|v| v.label())
        .unwrap_or_else(|| "(no value)".into());
    format!(
        "<title>{} = {} from {} ns to {} ns</title>",
        esc(&tr.name),
        esc(&v),
        fmt_ns(waves.ns(seg.t0)),
        fmt_ns(waves.ns(seg.t1))
    )
}

fn draw_digital(
    w: &mut String,
    waves: &Waves,
    tr: &Trace,
    segs: &[Seg],
    x: &dyn Fn(u64) -> f64,
    (y_top, y_mid, y_bot): (f64, f64, f64),
    is_clock: bool,
) -> Result<()> {
    let ink = if is_clock { CLOCK_INK } else { DIGITAL };
    let level = |v: Option<&Value>| match v {
        Some(Value::Bits(b)) if b[0] == vcd::Value::V1 => Some(y_top),
        Some(Value::Bits(b)) if b[0] == vcd::Value::V0 => Some(y_bot),
        _ => None,
    };
    // Fills under high stretches (not for the clock: too busy), unknowns.
    for seg in segs {
        let (x0, x1) = (x(seg.t0), x(seg.t1));
        match seg.value {
            Some(v) if level(Some(v)) == Some(y_top) && !is_clock => {
                writeln!(
                    w,
                    r#"<rect x="{}" y="{}" width="{}" height="{WAVE_H}" fill="{DIGITAL_FILL}"/>"#,
                    f(x0),
                    f(y_top),
                    f(x1 - x0)
                )?;
            }
            Some(v) if v.all_z() => {
                writeln!(
                    w,
                    r#"<g>{0}<line x1="{1}" y1="{2}" x2="{3}" y2="{2}" stroke="{HIGHZ}" stroke-width="1.5"/></g>"#,
                    title(waves, tr, seg),
                    f(x0),
                    f(y_mid),
                    f(x1)
                )?;
            }
            Some(v) if level(Some(v)).is_some() => {}
            _ => {
                writeln!(
                    w,
                    r#"<g>{}<rect x="{}" y="{}" width="{}" height="{WAVE_H}" fill="{UNKNOWN_FILL}" stroke="{UNKNOWN}" stroke-width="1"/></g>"#,
                    title(waves, tr, seg),
                    f(x0),
                    f(y_top),
                    f(x1 - x0)
                )?;
            }
        }
    }
    // The 0/1 line: one path, vertical edges where the level changes.
    let mut d = String::new();
    let mut prev: Option<f64> = None;
    for seg in segs {
        let (x0, x1) = (x(seg.t0), x(seg.t1));
        match level(seg.value) {
            Some(y) => {
                match prev {
                    Some(py) => write!(d, " L{},{} L{},{}", f(x0), f(py), f(x0), f(y))?,
                    None => write!(d, " M{},{}", f(x0), f(y))?,
                }
                write!(d, " L{},{}", f(x1), f(y))?;
                prev = Some(y);
            }
            None => prev = None,
        }
    }
    if !d.is_empty() {
        writeln!(
            w,
            r#"<path d="{}" fill="none" stroke="{ink}" stroke-width="1.5" stroke-linejoin="miter"/>"#,
            d.trim_start()
        )?;
    }
    Ok(())
}

fn draw_bus(
    w: &mut String,
    waves: &Waves,
    tr: &Trace,
    segs: &[Seg],
    x: &dyn Fn(u64) -> f64,
    (y_top, y_mid, y_bot): (f64, f64, f64),
) -> Result<()> {
    for seg in segs {
        let (x0, x1) = (x(seg.t0), x(seg.t1));
        let s = SLANT.min((x1 - x0) / 2.0);
        let (sl, sr) = (
            if seg.open_left { 0.0 } else { s },
            if seg.open_right { 0.0 } else { s },
        );
        let (ink, fill) = match seg.value {
            None => (UNKNOWN, UNKNOWN_FILL),
            Some(v) if v.has_unknown() => (UNKNOWN, UNKNOWN_FILL),
            Some(v) if v.all_z() => (HIGHZ, "none"),
            Some(Value::Text(_)) => (ENUM, ENUM_FILL),
            Some(_) => (BUS, BUS_FILL),
        };
        // Hexagon points, clockwise from the left; an open end is square.
        let pts = [
            (x0, if seg.open_left { y_top } else { y_mid }),
            (x0 + sl, y_top),
            (x1 - sr, y_top),
            (x1, if seg.open_right { y_top } else { y_mid }),
            (x1, if seg.open_right { y_bot } else { y_mid }),
            (x1 - sr, y_bot),
            (x0 + sl, y_bot),
            (x0, if seg.open_left { y_bot } else { y_mid }),
        ];
        let points: Vec<String> = pts
            .iter()
            .map(|(a, b)| format!("{},{}", f(*a), f(*b)))
            .collect();
        write!(w, "<g>{}", title(waves, tr, seg))?;
        write!(
            w,
            r#"<polygon points="{}" fill="{fill}" stroke="none"/>"#,
            points.join(" ")
        )?;
        // Outline without the window edges.
        let mut d = format!(
            "M{},{} L{},{} L{},{}",
            f(pts[0].0),
            f(pts[0].1),
            f(pts[1].0),
            f(pts[1].1),
            f(pts[2].0),
            f(pts[2].1)
        );
        write!(d, " L{},{}", f(pts[3].0), f(pts[3].1))?;
        if seg.open_right {
            write!(d, " M{},{}", f(pts[4].0), f(pts[4].1))?;
        }
        write!(
            d,
            " L{},{} L{},{} L{},{}",
            f(pts[5].0),
            f(pts[5].1),
            f(pts[6].0),
            f(pts[6].1),
            f(pts[7].0),
            f(pts[7].1)
        )?;
        if !seg.open_left {
            write!(d, " L{},{}", f(pts[0].0), f(pts[0].1))?;
        }
        write!(
            w,
            r#"<path d="{d}" fill="none" stroke="{ink}" stroke-width="1.2" stroke-linejoin="round"/>"#
        )?;
        if let Some(v) = seg.value {
            let room = (x1 - x0) - sl - sr - 2.0;
            if let Some(label) = fit(&v.label(), room) {
                write!(
                    w,
                    r#"<text x="{}" y="{}" font-family="{MONO}" font-size="{VALUE_FONT}" fill="{INK}" text-anchor="middle">{}</text>"#,
                    f((x0 + x1) / 2.0),
                    f(y_mid + VALUE_FONT * 0.36),
                    esc(&label)
                )?;
            }
        }
        writeln!(w, "</g>")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tiny VCD in ns: a clock rising at 5 + 10k, a 32-bit `data_o` that
    /// is 0 until it changes once late, at 85 ns, to 0x3f800000; an enum
    /// state written as strings in a nested scope; a 3-bit `op` given with
    /// short vectors and an `x`; a 32-bit `res` changing every 10 ns.
    fn tiny_vcd() -> String {
        let mut v = String::from(
            "$timescale 1 ns $end\n\
             $scope module top $end\n\
             $var wire 1 ! clk $end\n\
             $var wire 32 \" data_o $end\n\
             $scope module st $end\n\
             $var wire 0 # q $end\n\
             $upscope $end\n\
             $var wire 3 $ op $end\n\
             $var wire 32 % res $end\n\
             $upscope $end\n\
             $enddefinitions $end\n\
             $dumpvars\n0!\nb0 \"\nsIdle #\nbx $\nb0 %\n$end\n",
        );
        for t in (0..=100u64).step_by(5) {
            writeln!(v, "#{t}").unwrap();
            writeln!(v, "{}!", (t / 5) % 2).unwrap();
            if t % 10 == 0 && t > 0 {
                writeln!(v, "b{:b} %", res_at(t)).unwrap();
            }
            match t {
                10 => v.push_str("b10 $\n"),
                20 => v.push_str("sRun #\n"),
                30 => v.push_str("b101 $\n"),
                85 => v.push_str("b00111111100000000000000000000000 \"\nsDone #\n"),
                _ => {}
            }
        }
        v
    }

    /// The value of `res` the VCD above sets at time `t` (a multiple of 10).
    fn res_at(t: u64) -> u32 {
        if t == 0 {
            0
        } else {
            0xbe2d_0f00 + (t / 10) as u32
        }
    }

    const NAMES: &[&str] = &["top.clk", "top.st.q", "top.op", "top.res", "top.data_o"];

    fn waves() -> Waves {
        Waves::read(tiny_vcd().as_bytes(), NAMES).unwrap()
    }

    /// The x attribute of the `<text>` whose content is exactly `content`.
    fn text_x(svg: &str, content: &str) -> Vec<f64> {
        let needle = format!(">{content}</text>");
        svg.match_indices(&needle)
            .map(|(i, _)| {
                let open = svg[..i].rfind("<text").unwrap();
                attr(&svg[open..i], "x")
            })
            .collect()
    }

    fn attr(tag: &str, name: &str) -> f64 {
        let key = format!(" {name}=\"");
        let a = tag
            .find(&key)
            .unwrap_or_else(|| panic!("no {name} in {tag}"))
            + key.len();
        let b = a + tag[a..].find('"').unwrap();
        tag[a..b].parse().unwrap()
    }

    /// The segments of signal `name`: (value in the title, t0, t1, the
    /// segment's SVG text), in order.
    fn segs_of<'s>(svg: &'s str, name: &str) -> Vec<(String, f64, f64, &'s str)> {
        let start = svg
            .find(&format!("<g id=\"signal-{name}\">"))
            .unwrap_or_else(|| panic!("no row {name}"));
        let body = &svg[start..];
        let body = &body[..body.find("\n</g>").unwrap()];
        let prefix = format!("<title>{name} = ");
        body.split("<g>")
            .skip(1)
            .filter(|g| g.starts_with(&prefix))
            .map(|g| {
                let t = &g[prefix.len()..g.find("</title>").unwrap()];
                let (v, rest) = t.split_once(" from ").unwrap();
                let (a, b) = rest.trim_end_matches(" ns").split_once(" ns to ").unwrap();
                (v.to_string(), a.parse().unwrap(), b.parse().unwrap(), g)
            })
            .collect()
    }

    #[test]
    fn reads_nested_scopes_strings_and_short_vectors() {
        let w = waves();
        assert_eq!(w.ps_per_unit, 1000.0);
        assert_eq!(w.end, 100);
        let tr = |n: &str| w.traces.iter().find(|t| t.name == n).unwrap();
        assert_eq!(tr("top.st.q").at(19), Some(&Value::Text("Idle".into())));
        assert_eq!(tr("top.st.q").at(20), Some(&Value::Text("Run".into())));
        assert_eq!(tr("top.op").at(0).unwrap().label(), "x");
        assert_eq!(tr("top.op").at(10).unwrap().label(), "2");
        assert_eq!(tr("top.op").at(30).unwrap().label(), "5");
        assert_eq!(tr("top.data_o").at(84).unwrap().label(), "00000000");
        assert_eq!(tr("top.data_o").at(85).unwrap().label(), "3f800000");
        assert_eq!(
            tr("top.data_o").changes.len(),
            2,
            "one change after the dump"
        );
        for t in (0..=100).step_by(10) {
            assert_eq!(
                tr("top.res").at(t).unwrap().label(),
                format!("{:08x}", res_at(t))
            );
        }
    }

    #[test]
    fn hex_of_unknown_nibbles() {
        use vcd::Value::*;
        assert_eq!(hex(&extend(vec![X], 8)), "xx");
        assert_eq!(hex(&extend(vec![V1, X, V0, V1, Z, Z, Z, Z], 8)), "Xz");
        assert_eq!(hex(&extend(vec![V1, V0, V1], 7)), "05");
        assert_eq!(hex(&[V1, V1, V1, V1, V1, V1, V1]), "7f");
    }

    #[test]
    fn late_bus_change_is_drawn_where_and_as_it_happens() {
        let svg = render_svg(&waves(), 0, 100_000, 6.4, Some("top.clk")).unwrap();
        // Axis ticks every 10 ns; 85 ns lies halfway between 80 and 90.
        let (x80, x90) = (text_x(&svg, "80 ns")[0], text_x(&svg, "90 ns")[0]);
        assert!(
            (x90 - x80 - 64.0).abs() < 0.2,
            "10 ns at 6.4 px/ns: {x80} {x90}"
        );
        let x85 = (x80 + x90) / 2.0;
        let x100 = text_x(&svg, "100 ns")[0];

        let segs = segs_of(&svg, "top.data_o");
        let values: Vec<(&str, f64, f64)> = segs
            .iter()
            .map(|(v, a, b, _)| (v.as_str(), *a, *b))
            .collect();
        assert_eq!(values, [("00000000", 0.0, 85.0), ("3f800000", 85.0, 100.0)]);
        // The new value's hexagon starts with its transition point at 85 ns.
        let late = segs[1].3;
        let pts = &late[late.find("points=\"").unwrap() + 8..];
        let x_first: f64 = pts.split(',').next().unwrap().parse().unwrap();
        assert!(
            (x_first - x85).abs() < 0.2,
            "transition at {x_first}, 85 ns is at {x85}"
        );
        // Its label, whole, centred in 85..100 ns, and nowhere else.
        let xs = text_x(&svg, "3f800000");
        assert_eq!(xs.len(), 1, "3f800000 labelled once");
        assert!(
            (xs[0] - (x85 + x100) / 2.0).abs() < 0.2,
            "label at {}",
            xs[0]
        );
        let x0 = text_x(&svg, "0 ns")[0];
        assert!(
            text_x(&svg, "00000000")
                .iter()
                .any(|x| (x - (x0 + x85) / 2.0).abs() < 0.2),
            "0 centred in 0..85 ns"
        );

        // Enum state names, and a grid line at the rising edge at 85 ns.
        assert_eq!(text_x(&svg, "Done").len(), 1);
        assert_eq!(text_x(&svg, "Run").len(), 1);
        let grid = &svg[svg.find("<g id=\"clock-grid\"").unwrap()..];
        let grid = &grid[..grid.find("</g>").unwrap()];
        let edges: Vec<f64> = grid.split("<line").skip(1).map(|l| attr(l, "x1")).collect();
        assert_eq!(edges.len(), 10, "rising edges at 5, 15, ..., 95 ns");
        assert!(
            edges.iter().any(|e| (e - x85).abs() < 0.2),
            "edge at 85 ns: {edges:?}"
        );
    }

    #[test]
    fn labels_that_do_not_fit_are_cut_never_wrong() {
        // 4 px/ns: 40 px per 10 ns interval, too narrow for 8 hex digits.
        let svg = render_svg(&waves(), 0, 100_000, 4.0, None).unwrap();
        let segs = segs_of(&svg, "top.res");
        assert_eq!(segs.len(), 10);
        let mut cut = 0;
        for (v, t0, _, g) in &segs {
            assert_eq!(
                *v,
                format!("{:08x}", res_at(*t0 as u64)),
                "value at {t0} ns"
            );
            if let Some(i) = g.find("font-family") {
                let text = &g[i..];
                let label = &text[text.find('>').unwrap() + 1..text.find("</text>").unwrap()];
                let shown = label.trim_end_matches('…');
                assert!(
                    v.starts_with(shown) && shown.len() < v.len() || label == v,
                    "{label} for {v}"
                );
                cut += (label != v) as usize;
            }
        }
        assert!(cut > 0, "some labels were cut");
        assert!(svg.contains('…'));
    }

    #[test]
    fn window_is_cut_at_the_end_of_the_data() {
        let w = waves();
        let svg = render_svg(&w, 50_000, 400_000, 6.4, None).unwrap();
        let segs = segs_of(&svg, "top.data_o");
        assert_eq!(segs.last().unwrap().2, 100.0);
        let e = render_svg(&w, 150_000, 400_000, 6.4, None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("100 ns"), "{e}");
    }

    #[test]
    fn missing_signal_is_named() {
        let e = Waves::read(tiny_vcd().as_bytes(), &["top.clk", "top.nope"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`top.nope`"), "{e}");
        let e = Waves::read(tiny_vcd().as_bytes(), &["cpu.clk"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`cpu.clk`") && e.contains("top"), "{e}");
        let e = render_svg(&waves(), 0, 100_000, 6.4, Some("top.rst"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`top.rst`"), "{e}");
    }

    #[test]
    fn text_is_escaped() {
        let vcd =
            "$timescale 1 ns $end\n$scope module a $end\n$var wire 0 ! s $end\n$upscope $end\n\
                   $enddefinitions $end\n#0\ns<&> !\n#10\n";
        let w = Waves::read(vcd.as_bytes(), &["a.s"]).unwrap();
        let svg = render_svg(&w, 0, 10_000, 10.0, None).unwrap();
        assert!(svg.contains(">&lt;&amp;&gt;</text>"), "{svg}");
        assert!(!svg.contains("<&>"));
    }
}
