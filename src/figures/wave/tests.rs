//! The waveform pictures, drawn from a tiny VCD read by `raytri_sim::vcd_read`.
use super::render_svg;
use raytri_sim::vcd_read::{Value, Waves};
use std::fmt::Write as _;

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
