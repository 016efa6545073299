//! Stimulus for the accelerator: intersection requests (15 input words) of
//! every kind the algorithm distinguishes, in named categories.
//!
//! The geometry is chosen to reach each exit and each boundary of SPEC §2 —
//! rays aimed inside triangles, at their edges and vertices (u = 0, v = 0,
//! u + v = 1), nearly parallel to them (|a| around EPSILON), with t around
//! EPSILON or negative; degenerate triangles; tiny and huge magnitudes; every
//! input word replaced by a special value; fully random words. Which exit a
//! case actually takes is decided by the golden model, not here.
use rand::Rng;

use raytri_spec::Request;

/// EPSILON of SPEC §2.
const EPS: f32 = raytri_spec::EPSILON;

type V = [f32; 3];

fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: V, k: f32) -> V {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The 15 words of origin, direction and vertices.
pub fn words(o: V, d: V, v0: V, v1: V, v2: V) -> Request {
    let mut w = [0u32; 15];
    for (k, p) in [o, d, v0, v1, v2].iter().enumerate() {
        for j in 0..3 {
            w[3 * k + j] = p[j].to_bits();
        }
    }
    w
}

fn rv(rng: &mut impl Rng, r: f32) -> V {
    [rng.gen_range(-r..r), rng.gen_range(-r..r), rng.gen_range(-r..r)]
}

fn triangle(rng: &mut impl Rng) -> (V, V, V) {
    let c = rv(rng, 4.0);
    let s = 10f32.powf(rng.gen_range(-1.0..1.0));
    (add(c, rv(rng, s)), add(c, rv(rng, s)), add(c, rv(rng, s)))
}

/// A ray from a random origin through the point `v0 + u·e1 + v·e2`.
fn aimed(rng: &mut impl Rng, tri: (V, V, V), u: f32, v: f32) -> Request {
    let (v0, v1, v2) = tri;
    let p = add(v0, add(scale(sub(v1, v0), u), scale(sub(v2, v0), v)));
    let o = add(p, rv(rng, 6.0));
    let mut d = sub(p, o);
    if rng.gen_bool(0.3) {
        d = scale(d, 10f32.powf(rng.gen_range(-3.0..3.0)));
    }
    words(o, d, v0, v1, v2)
}

/// The categories, each a list of requests.
pub fn category(name: &str, n: usize, rng: &mut impl Rng) -> Vec<Request> {
    (0..n).map(|_| one(name, rng)).collect()
}

/// Names of the categories [`category`] knows.
pub const CATEGORIES: &[&str] = &[
    "random-geometry",
    "aimed-inside",
    "edges-vertices",
    "near-parallel",
    "t-near-epsilon",
    "behind-origin",
    "degenerate",
    "magnitudes",
    "special-words",
    "random-words",
];

/// One request of category `name`.
pub fn one(name: &str, rng: &mut impl Rng) -> Request {
    match name {
        "random-geometry" => {
            let (v0, v1, v2) = triangle(rng);
            words(rv(rng, 8.0), rv(rng, 1.0), v0, v1, v2)
        }
        "aimed-inside" => {
            let u = rng.gen_range(0.0..1.0f32);
            let v = rng.gen_range(0.0..(1.0 - u));
            {
                let tri = triangle(rng);
                aimed(rng, tri, u, v)
            }
        }
        "edges-vertices" => {
            let t: f32 = rng.gen_range(0.0..1.0);
            let (u, v) = match rng.gen_range(0..7) {
                0 => (0.0, t),
                1 => (t, 0.0),
                2 => (t, 1.0 - t),
                3 => (0.0, 0.0),
                4 => (1.0, 0.0),
                5 => (0.0, 1.0),
                _ => (0.5, 0.5),
            };
            {
                let tri = triangle(rng);
                aimed(rng, tri, u, v)
            }
        }
        "near-parallel" => {
            // Direction in the triangle's plane plus a small normal part, so
            // that a = dot(edge1, cross(D, edge2)) lands around ±EPSILON.
            let (v0, v1, v2) = triangle(rng);
            let (e1, e2) = (sub(v1, v0), sub(v2, v0));
            let n = cross(e1, e2);
            let inplane = add(scale(e1, rng.gen_range(-1.0..1.0)), scale(e2, rng.gen_range(-1.0..1.0)));
            let n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
            let k = EPS * rng.gen_range(-4.0..4.0) / n2.max(f32::MIN_POSITIVE);
            let d = add(inplane, scale(n, k));
            words(add(v0, rv(rng, 1.0)), d, v0, v1, v2)
        }
        "t-near-epsilon" => {
            // Origin on the ray through an inside point, t·|D| ≈ EPSILON·|D|.
            let (v0, v1, v2) = triangle(rng);
            let p = add(v0, add(scale(sub(v1, v0), 0.3), scale(sub(v2, v0), 0.3)));
            let d = rv(rng, 1.0);
            let t = EPS * rng.gen_range(-3.0..3.0);
            words(sub(p, scale(d, t)), d, v0, v1, v2)
        }
        "behind-origin" => {
            let tri = triangle(rng);
            let mut w = aimed(rng, tri, 0.25, 0.25);
            for k in 3..6 {
                w[k] ^= 0x8000_0000; // reverse the direction: t < 0
            }
            w
        }
        "degenerate" => {
            let (v0, v1, _) = triangle(rng);
            let v2 = match rng.gen_range(0..3) {
                0 => v0,
                1 => v1,
                _ => add(v0, scale(sub(v1, v0), rng.gen_range(-2.0..2.0))),
            };
            aimed(rng, (v0, v1, v2), 0.3, 0.3)
        }
        "magnitudes" => {
            let (tri, u, v) = (triangle(rng), rng.gen_range(0.0..0.5), rng.gen_range(0.0..0.5));
            let mut w = aimed(rng, tri, u, v);
            let e: i32 = rng.gen_range(-60..60);
            let k = 2f32.powi(e);
            for x in w.iter_mut() {
                *x = (f32::from_bits(*x) * k).to_bits();
            }
            w
        }
        "special-words" => {
            let tri = triangle(rng);
            let mut w = aimed(rng, tri, 0.2, 0.3);
            const SPECIAL: [u32; 10] = [
                0x7FC0_0000, // quiet NaN
                0xFFC1_2345, // negative quiet NaN with payload
                0x7F80_0001, // signaling NaN
                0x7FA0_0000, // signaling NaN
                0x7F80_0000, // +Inf
                0xFF80_0000, // −Inf
                0x0000_0000, // +0
                0x8000_0000, // −0
                0x0000_0001, // smallest subnormal
                0x807F_FFFF, // largest negative subnormal
            ];
            let k = rng.gen_range(0..15);
            w[k] = SPECIAL[rng.gen_range(0..SPECIAL.len())];
            w
        }
        "random-words" => {
            let mut w = [0u32; 15];
            for x in w.iter_mut() {
                *x = rng.gen();
            }
            w
        }
        _ => panic!("unknown category {name}"),
    }
}

/// Every input word of `base` replaced in turn by each special value.
pub fn each_word_special(base: &Request) -> Vec<Request> {
    const SPECIAL: [u32; 8] =
        [0x7FC0_0000, 0x7F80_0001, 0x7F80_0000, 0xFF80_0000, 0x0000_0000, 0x8000_0000, 0x0000_0001, 0x8040_0000];
    let mut out = vec![];
    for k in 0..15 {
        for s in SPECIAL {
            let mut w = *base;
            w[k] = s;
            out.push(w);
        }
    }
    out
}

/// Rays aimed at the centroid, the vertices and the edge midpoints of each
/// triangle `(v0, v1, v2)`, from `eye`.
pub fn aimed_at_mesh(tris: &[(V, V, V)], eye: V) -> Vec<Request> {
    let mut out = vec![];
    for &(v0, v1, v2) in tris {
        let pts = [
            scale(add(v0, add(v1, v2)), 1.0 / 3.0),
            v0,
            v1,
            v2,
            scale(add(v0, v1), 0.5),
            scale(add(v1, v2), 0.5),
            scale(add(v2, v0), 0.5),
        ];
        for p in pts {
            out.push(words(eye, sub(p, eye), v0, v1, v2));
        }
    }
    out
}

/// A random mix of every category (for soaks).
pub fn random_mix(rng: &mut impl Rng, n: usize) -> Vec<Request> {
    (0..n).map(|_| one(CATEGORIES[rng.gen_range(0..CATEGORIES.len())], rng)).collect()
}
