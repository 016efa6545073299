//! The explore picture: area against worst-case time per intersection, one
//! labelled point per configuration, the Pareto front (no other point has
//! both less area and less time) marked. A small SVG writer, by hand.
use std::fmt::Write as _;

/// One point: label, worst-case time per intersection (µs), area (NAND2 eq.).
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub label: String,
    pub time_us: f64,
    pub area: f64,
}

/// Indices of the points on the Pareto front (minimal in both time and
/// area: no other point is at least as good in both and better in one),
/// sorted by time.
pub fn pareto(points: &[Point]) -> Vec<usize> {
    let dominated = |i: usize| {
        points.iter().enumerate().any(|(j, q)| {
            let p = &points[i];
            j != i && q.time_us <= p.time_us && q.area <= p.area && (q.time_us < p.time_us || q.area < p.area)
        })
    };
    let mut v: Vec<usize> = (0..points.len()).filter(|&i| !dominated(i)).collect();
    v.sort_by(|&a, &b| points[a].time_us.total_cmp(&points[b].time_us));
    v
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Axis range: from zero to the largest value and a margin.
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let hi = v.fold(0.0f64, f64::max);
    (0.0, if hi > 0.0 { hi * 1.15 } else { 1.0 })
}

/// "Nice" tick values between `lo` and `hi`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let raw = (hi - lo) / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
    let mut t = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while t <= hi + 1e-9 {
        out.push(t);
        t += step;
    }
    out
}

/// The SVG picture; `title` on top, `note` under the plot.
pub fn svg(points: &[Point], title: &str, note: &str) -> String {
    let (w, h) = (720.0, 480.0);
    let (l, r, t, b) = (90.0, 30.0, 50.0, 80.0);
    let (x0, x1) = range(points.iter().map(|p| p.time_us));
    let (y0, y1) = range(points.iter().map(|p| p.area));
    let sx = |x: f64| l + (x - x0) / (x1 - x0) * (w - l - r);
    let sy = |y: f64| h - b - (y - y0) / (y1 - y0) * (h - t - b);
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
         font-family=\"sans-serif\" font-size=\"12\">"
    );
    let _ = writeln!(o, "<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>");
    let _ = writeln!(o, "<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">{}</text>", w / 2.0, esc(title));
    // Axes and ticks.
    let _ = writeln!(
        o,
        "<path d=\"M{l},{t} L{l},{} L{},{}\" fill=\"none\" stroke=\"black\"/>",
        h - b,
        w - r,
        h - b
    );
    for x in ticks(x0, x1) {
        let _ = writeln!(
            o,
            "<line x1=\"{0:.1}\" y1=\"{1}\" x2=\"{0:.1}\" y2=\"{2}\" stroke=\"black\"/><text x=\"{0:.1}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>",
            sx(x),
            h - b,
            h - b + 5.0,
            h - b + 19.0,
            fmt_tick(x)
        );
    }
    for y in ticks(y0, y1) {
        let _ = writeln!(
            o,
            "<line x1=\"{0}\" y1=\"{1:.1}\" x2=\"{2}\" y2=\"{1:.1}\" stroke=\"black\"/><text x=\"{3}\" y=\"{4:.1}\" text-anchor=\"end\">{5}</text>",
            l - 5.0,
            sy(y),
            l,
            l - 8.0,
            sy(y) + 4.0,
            super::super::thousands(y)
        );
    }
    let _ = writeln!(
        o,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">worst-case time per intersection, load + latency (µs, at the configuration's own Fmax)</text>",
        (l + w - r) / 2.0,
        h - b + 38.0
    );
    let _ = writeln!(
        o,
        "<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0})\">area (NAND2 equivalents)</text>",
        (t + h - b) / 2.0
    );
    // The Pareto front: a staircase through its points.
    let front = pareto(points);
    if !front.is_empty() {
        let mut d = String::new();
        for (k, &i) in front.iter().enumerate() {
            let p = &points[i];
            if k == 0 {
                let _ = write!(d, "M{:.1},{:.1}", sx(p.time_us), sy(p.area));
            } else {
                let prev = &points[front[k - 1]];
                let _ = write!(d, " L{:.1},{:.1} L{:.1},{:.1}", sx(p.time_us), sy(prev.area), sx(p.time_us), sy(p.area));
            }
        }
        let _ = writeln!(o, "<path d=\"{d}\" fill=\"none\" stroke=\"#c0392b\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\"/>");
    }
    for (i, p) in points.iter().enumerate() {
        let on = front.contains(&i);
        let (x, y) = (sx(p.time_us), sy(p.area));
        let _ = writeln!(
            o,
            "<circle class=\"point{}\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\" fill=\"{}\" stroke=\"black\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"{}\">{}</text>",
            if on { " pareto" } else { "" },
            if on { "#c0392b" } else { "white" },
            // Labels of points on the right half end at the point.
            if x > w / 2.0 { x - 8.0 } else { x + 8.0 },
            y - 6.0,
            if x > w / 2.0 { "end" } else { "start" },
            esc(&format!("{} ({:.3} µs, {})", p.label, p.time_us, super::super::thousands(p.area)))
        );
    }
    // Legend and note.
    let _ = writeln!(
        o,
        "<circle cx=\"{0}\" cy=\"{1}\" r=\"5\" fill=\"#c0392b\" stroke=\"black\"/><text x=\"{2}\" y=\"{3}\">on the Pareto front (dashed: the front)</text>",
        l + 10.0,
        h - 22.0,
        l + 20.0,
        h - 18.0
    );
    let _ = writeln!(o, "<text x=\"{}\" y=\"{}\" font-size=\"10\">{}</text>", l + 290.0, h - 18.0, esc(note));
    o.push_str("</svg>\n");
    o
}

fn fmt_tick(x: f64) -> String {
    let s = format!("{x:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(label: &str, time_us: f64, area: f64) -> Point {
        Point { label: label.into(), time_us, area }
    }

    #[test]
    fn the_front_keeps_only_undominated_points() {
        let pts = [p("a", 1.0, 30.0), p("b", 2.0, 10.0), p("c", 2.5, 20.0), p("d", 0.5, 40.0), p("e", 1.0, 35.0)];
        assert_eq!(pareto(&pts), vec![3, 0, 1]);
        let s = svg(&pts, "t", "n");
        assert_eq!(s.matches("<circle class=\"point").count(), 5);
        assert_eq!(s.matches("class=\"point pareto\"").count(), 3);
    }
}
