//! The golden model against hand-checked geometry and an independent f64
//! solver, and the `raytri golden` command line.
//!
//! Expected values here never come from the model itself: the directed cases
//! are worked out by hand (in the comments), the property test solves the
//! same system by Cramer's rule in f64.

mod common;

use glam::Vec3;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use raytri_golden::model::{intersect, intersect_words, to_words, Exit, EPSILON, MISS_DATA};

/// The right triangle V0 (0,0,0), V1 (1,0,0), V2 (0,1,0) in the plane z = 0.
/// With D = (0,0,1): edge1 = (1,0,0), edge2 = (0,1,0), h = D × edge2 = (-1,0,0),
/// a = -1, f = -1; for O = (x, y, z): u = x, v = y, t = -z, all exact.
const V0: Vec3 = Vec3::new(0.0, 0.0, 0.0);
const V1: Vec3 = Vec3::new(1.0, 0.0, 0.0);
const V2: Vec3 = Vec3::new(0.0, 1.0, 0.0);
const DZ: Vec3 = Vec3::new(0.0, 0.0, 1.0);

fn run(o: Vec3, d: Vec3) -> (Exit, u32) {
    let r = intersect(o, d, V0, V1, V2);
    assert_eq!(r.collision(), r.exit == Exit::Hit);
    // The word entry point is the same function.
    assert_eq!(intersect_words(&to_words(o, d, V0, V1, V2)), r);
    (r.exit, r.data_o)
}

fn hit(t: f32) -> (Exit, u32) {
    (Exit::Hit, t.to_bits())
}

fn miss(exit: Exit) -> (Exit, u32) {
    (exit, MISS_DATA)
}

#[test]
fn ray_through_the_centroid_hits_at_the_right_t() {
    // Centroid (1/3, 1/3, 0) of the right triangle, origin 2.5 below: t = 2.5.
    let third = 1.0f32 / 3.0;
    assert_eq!(run(Vec3::new(third, third, -2.5), DZ), hit(2.5));
    // Direction of length 2: t halves (f = -1/2 · … exactly): t = 1.25.
    assert_eq!(run(Vec3::new(third, third, -2.5), Vec3::new(0.0, 0.0, 2.0)), hit(1.25));
}

#[test]
fn ray_through_the_thesis_triangle_centroid() {
    // The thesis' default triangle; the ray from (cx, cy, -1) straight along +z
    // meets the triangle at its centroid c = (0.15, 0.1333.., -0.0333..), so
    // t = c.z + 1 = 0.9666... Rounding of the inputs and of 9 operations keeps
    // t within a few ulps of the exact value.
    let v0 = Vec3::new(-0.1, 0.0, 0.2);
    let v1 = Vec3::new(0.4, 0.0, -0.2);
    let v2 = Vec3::new(0.15, 0.4, -0.1);
    let (cx, cy, cz) = (0.45f64 / 3.0, 0.4f64 / 3.0, -0.1f64 / 3.0);
    let r = intersect(Vec3::new(cx as f32, cy as f32, -1.0), DZ, v0, v1, v2);
    assert_eq!(r.exit, Exit::Hit);
    let want = cz + 1.0;
    assert!((r.t() as f64 - want).abs() < 1e-6, "t = {} want {want}", r.t());
}

#[test]
fn parallel_ray_misses_at_the_first_test() {
    // D = (1,0,0) lies in the plane: h = D × edge2 = (0,0,1), a = edge1·h = 0.
    assert_eq!(run(Vec3::new(-1.0, 0.25, 0.0), Vec3::X), miss(Exit::Parallel));
    assert_eq!(
        run(Vec3::new(-1.0, 0.25, -1.0), Vec3::new(1.0, 1.0, 0.0)),
        miss(Exit::Parallel)
    );
    // A triangle 1e-5 across: a = -1e-10, inside (-EPSILON, EPSILON) although
    // the ray goes through the triangle.
    let s = 1e-5f32;
    let r = intersect(Vec3::new(s / 4.0, s / 4.0, -1.0), DZ, V0 * s, V1 * s, V2 * s);
    assert_eq!((r.exit, r.data_o), miss(Exit::Parallel));
}

#[test]
fn u_outside_misses_at_the_u_test() {
    assert_eq!(run(Vec3::new(-0.5, 0.25, -1.0), DZ), miss(Exit::U)); // u = -0.5
    assert_eq!(run(Vec3::new(1.5, -0.25, -1.0), DZ), miss(Exit::U)); // u = 1.5 (v < 0 too: u decides first)
}

#[test]
fn v_outside_misses_at_the_v_test() {
    assert_eq!(run(Vec3::new(0.25, -0.5, -1.0), DZ), miss(Exit::V)); // v = -0.5
    assert_eq!(run(Vec3::new(0.75, 0.75, -1.0), DZ), miss(Exit::V)); // u + v = 1.5
    assert_eq!(run(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0)).0, Exit::Hit);
    // from above
}

#[test]
fn triangle_behind_the_origin_misses_at_the_t_test() {
    assert_eq!(run(Vec3::new(0.25, 0.25, 1.0), DZ), miss(Exit::T)); // t = -1
    assert_eq!(run(Vec3::new(0.25, 0.25, 0.0), DZ), miss(Exit::T)); // t = 0 (origin on the triangle)
}

#[test]
fn boundaries_are_inclusive_where_the_spec_says() {
    // u = 0: s·h = -0 + 0 + -0 = +0, u = -1 · +0 = -0, and -0 < 0 is false.
    assert_eq!(run(Vec3::new(0.0, 0.5, -1.0), DZ), hit(1.0));
    assert_eq!(run(Vec3::new(-0.0, 0.5, -1.0), DZ), hit(1.0));
    // u = 1, v = 0: a corner.
    assert_eq!(run(Vec3::new(1.0, 0.0, -1.0), DZ), hit(1.0));
    // u + v = 1 exactly.
    assert_eq!(run(Vec3::new(0.5, 0.5, -1.0), DZ), hit(1.0));
    // t = EPSILON exactly is a miss (t > EPSILON is false), the next float up hits.
    assert_eq!(run(Vec3::new(0.25, 0.25, -EPSILON), DZ), miss(Exit::T));
    let up = f32::from_bits(EPSILON.to_bits() + 1);
    assert_eq!(run(Vec3::new(0.25, 0.25, -up), DZ), hit(up));
    // The smallest subnormal distance is behind EPSILON: a miss.
    assert_eq!(run(Vec3::new(0.25, 0.25, -f32::from_bits(1)), DZ), miss(Exit::T));
}

#[test]
fn nan_inputs_miss_at_the_exit_the_order_implies() {
    let nan = f32::NAN;
    // NaN in O.x: s.x = NaN, so s·h = NaN and u = NaN: both u comparisons are
    // false; q.y = s.z·1 - NaN·0 = NaN, so v = NaN passes too, and t = NaN
    // fails t > EPSILON: the miss is at the t test.
    assert_eq!(run(Vec3::new(nan, 0.25, -1.0), DZ), miss(Exit::T));
    // NaN in D.x: h = (-1, NaN, NaN), a = NaN fails both parallel comparisons,
    // and everything after is NaN: t test.
    assert_eq!(
        run(Vec3::new(0.25, 0.25, -1.0), Vec3::new(nan, 0.0, 1.0)),
        miss(Exit::T)
    );
    // NaN in a vertex: edge1 = NaN, a = NaN: t test.
    let r = intersect(Vec3::new(0.25, 0.25, -1.0), DZ, V0, Vec3::new(nan, 0.0, 0.0), V2);
    assert_eq!((r.exit, r.data_o), miss(Exit::T));
    // Every word NaN: t test.
    assert_eq!(intersect_words(&[0x7FC0_0000; 15]).exit, Exit::T);
    // A signaling NaN pattern behaves the same.
    assert_eq!(intersect_words(&[0x7F80_0001; 15]).exit, Exit::T);
}

#[test]
fn infinite_inputs_miss_at_the_exit_the_order_implies() {
    let inf = f32::INFINITY;
    // O.x = +Inf: s·h = (Inf·-1 + 0.25·0) + -1·0 = -Inf, u = -1·-Inf = +Inf > 1: u test.
    assert_eq!(run(Vec3::new(inf, 0.25, -1.0), DZ), miss(Exit::U));
    // O.y = +Inf: s·h = (0.25·-1 + Inf·0 = NaN) …: u = NaN passes; q.x = Inf·0 - … = NaN,
    // so D·q = (0·NaN + 0·-1) + 1·-Inf = NaN, v = NaN passes, t = NaN: t test.
    assert_eq!(run(Vec3::new(0.25, inf, -1.0), DZ), miss(Exit::T));
    // O.z = -Inf: s·h = (-0.25 + 0) + (-Inf·0 = NaN): u = NaN, and NaN onwards: t test.
    assert_eq!(run(Vec3::new(0.25, 0.25, -inf), DZ), miss(Exit::T));
    // D = (0, 0, Inf): h = (-Inf, 0·0 - Inf·0 = NaN, …): a = NaN: t test.
    assert_eq!(
        run(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, inf)),
        miss(Exit::T)
    );
}

/// Cramer's rule in f64 on O + tD = V0 + u·edge1 + v·edge2, i.e.
/// [-D | edge1 | edge2] (t, u, v)ᵀ = O - V0. A formulation independent of
/// the model's operation order.
fn solve_f64(w: &raytri_spec::Request) -> (f64, f64, f64, f64) {
    let g = |i: usize| f32::from_bits(w[i]) as f64;
    let p = |i: usize| [g(i), g(i + 1), g(i + 2)];
    let (o, d, v0, v1, v2) = (p(0), p(3), p(6), p(9), p(12));
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let det3 = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1])
    };
    let nd = [-d[0], -d[1], -d[2]];
    let (e1, e2, s) = (sub(v1, v0), sub(v2, v0), sub(o, v0));
    let det = det3(nd, e1, e2);
    let t = det3(s, e1, e2) / det;
    let u = det3(nd, s, e2) / det;
    let v = det3(nd, e1, s) / det;
    // Conditioning: |det| relative to |D||e1||e2| (1 = perpendicular).
    let n = |a: [f64; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let cond = det.abs() / (n(d) * n(e1) * n(e2));
    (t, u, v, cond)
}

fn vec3(r: std::ops::Range<f32>) -> impl Strategy<Value = Vec3> {
    (r.clone(), r.clone(), r).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 20_000,
        max_global_rejects: 100_000,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("testbench/proptest-regressions/golden.txt"))),
        ..ProptestConfig::default()
    })]

    /// Random well-conditioned cases, aimed by barycentrics around the
    /// triangle and distances on both sides of the origin: away from the
    /// boundaries the exit agrees with the f64 solution, and t is close.
    #[test]
    #[allow(clippy::manual_range_contains)]
    fn agrees_with_an_f64_solver_away_from_boundaries(
        v0 in vec3(-10.0..10.0), v1 in vec3(-10.0..10.0), v2 in vec3(-10.0..10.0),
        d in vec3(-1.0..1.0), bu in -0.5f32..1.5, bv in -0.5f32..1.5, dist in -5.0f32..5.0,
    ) {
        let target = v0 + (v1 - v0) * bu + (v2 - v0) * bv;
        let o = target - d * dist;
        let w = to_words(o, d, v0, v1, v2);
        let (t, u, v, cond) = solve_f64(&w);
        let margin = 1e-3;
        prop_assume!(cond > 0.05 && d.length() > 0.1);
        prop_assume!(u.abs() > margin && (u - 1.0).abs() > margin && v.abs() > margin && (u + v - 1.0).abs() > margin);
        prop_assume!(t.abs() > margin);
        let want = if u < 0.0 || u > 1.0 { Exit::U }
            else if v < 0.0 || u + v > 1.0 { Exit::V }
            else if t <= EPSILON as f64 { Exit::T }
            else { Exit::Hit };
        let r = intersect_words(&w);
        prop_assert_eq!(r.exit, want, "u {} v {} t {} cond {}", u, v, t, cond);
        if want == Exit::Hit {
            let err = (r.t() as f64 - t).abs();
            prop_assert!(err <= 1e-4 * t.abs().max(1.0), "t {} want {} (err {})", r.t(), t, err);
        } else {
            prop_assert_eq!(r.data_o, MISS_DATA);
        }
    }

    /// Any 15 words: never panics, misses always output +Inf, hits a t > EPSILON.
    #[test]
    fn any_words_give_a_well_formed_outcome(w in proptest::array::uniform15(any::<u32>())) {
        let r = intersect_words(&w);
        if r.collision() {
            prop_assert!(r.t() > EPSILON);
        } else {
            prop_assert_eq!(r.data_o, MISS_DATA);
        }
    }
}

// ---- the command line ------------------------------------------------------

use common::raytri;

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("golden-cli");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn cli_prints_one_line_per_case_in_order() {
    let third = 1.0f32 / 3.0;
    let cases = [
        to_words(Vec3::new(third, third, -2.5), DZ, V0, V1, V2), // hit at 2.5
        to_words(Vec3::new(-1.0, 0.25, 0.0), Vec3::X, V0, V1, V2), // parallel
        to_words(Vec3::new(0.25, 0.25, 1.0), DZ, V0, V1, V2),    // behind
    ];
    let mut file = Vec::new();
    raytri_spec::vectors::write_cases(&mut file, "three directed cases", cases.iter().map(|c| (c, None))).unwrap();
    file.extend_from_slice(b"\n# trailing comment\n");
    let path = tmp("three.vec");
    std::fs::write(&path, &file).unwrap();
    let out = raytri().args(["golden", "--vectors"]).arg(&path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines = raytri_spec::vectors::parse_outputs(&out.stdout).unwrap();
    assert_eq!(lines.len(), 3);
    assert_eq!((lines[0].collision, lines[0].data_o), (true, 2.5f32.to_bits()));
    assert_eq!((lines[1].collision, lines[1].data_o), (false, 0x7F80_0000));
    assert_eq!((lines[2].collision, lines[2].data_o), (false, 0x7F80_0000));
    let latency = |e| raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e);
    assert_eq!(
        [lines[0].latency, lines[1].latency, lines[2].latency],
        [latency(Exit::Hit), latency(Exit::Parallel), latency(Exit::T)]
    );

    // Standard input gives the same output.
    use std::io::Write;
    let mut child = raytri()
        .args(["golden", "--vectors", "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(&file).unwrap();
    let piped = child.wait_with_output().unwrap();
    assert!(piped.status.success());
    assert_eq!(piped.stdout, out.stdout);
}

#[test]
fn cli_rejects_a_malformed_file_and_prints_nothing() {
    let good = raytri_spec::vectors::format_case(&[0x3f80_0000; 15]);
    let path = tmp("bad.vec");
    std::fs::write(
        &path,
        format!(
            "{good}\n{good}\n# ok\n{}\n{good}\n",
            good.replacen("3f800000", "3f80000", 1)
        ),
    )
    .unwrap();
    let out = raytri().args(["golden", "--vectors"]).arg(&path).output().unwrap();
    assert!(!out.status.success());
    assert!(
        out.stdout.is_empty(),
        "printed {:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 4") && err.contains("word 1"), "{err}");

    let out = raytri()
        .args(["golden", "--vectors"])
        .arg(tmp("missing.vec"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
}
