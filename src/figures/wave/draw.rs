//! One signal's row of a waveform picture: a 1-bit signal as a digital
//! waveform ([`draw_digital`]), anything wider as a bus of hexagons
//! ([`draw_bus`]).
use super::paint::*;
use anyhow::Result;
use raytri_sim::vcd_read::{Trace, Value, Waves};
use std::fmt::Write as _;

/// One signal's row of the picture: its trace and segments in the window,
/// the time axis `x` (ticks to pixels), and the row's top, middle and bottom.
#[derive(Clone, Copy)]
pub(super) struct Row<'a> {
    pub waves: &'a Waves,
    pub tr: &'a Trace,
    pub segs: &'a [Seg<'a>],
    pub x: &'a dyn Fn(u64) -> f64,
    pub ys: (f64, f64, f64),
}

/// A 1-bit signal's row: fills under high stretches (not for the clock),
/// x as a red box, z as an amber mid line, and the 0/1 line as one path.
pub(super) fn draw_digital(w: &mut String, row: &Row, is_clock: bool) -> Result<()> {
    let Row { waves, tr, segs, x, ys: (y_top, y_mid, y_bot) } = *row;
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

/// A bus row: a hexagon per value (square where the window cuts it), its
/// label fitted inside, its full value in the `<title>`.
pub(super) fn draw_bus(w: &mut String, row: &Row) -> Result<()> {
    let Row { waves, tr, segs, x, ys: (y_top, y_mid, y_bot) } = *row;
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
        let pt = |i: usize| format!("{},{}", f(pts[i].0), f(pts[i].1));
        let points: Vec<String> = (0..pts.len()).map(pt).collect();
        write!(w, "<g>{}", title(waves, tr, seg))?;
        write!(
            w,
            r#"<polygon points="{}" fill="{fill}" stroke="none"/>"#,
            points.join(" ")
        )?;
        // Outline without the window edges.
        let mut d = format!("M{} L{} L{} L{}", pt(0), pt(1), pt(2), pt(3));
        if seg.open_right {
            write!(d, " M{}", pt(4))?;
        }
        write!(d, " L{} L{} L{}", pt(5), pt(6), pt(7))?;
        if !seg.open_left {
            write!(d, " L{}", pt(0))?;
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

/// A segment's `<title>`: the signal, its value and its time span.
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
