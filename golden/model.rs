//! The golden model: the arithmetic contract of SPEC §2, bit for bit.
//!
//! Möller–Trumbore in IEEE-754 binary32, round to nearest even, subnormals
//! kept, no fused multiply-add: every `*`, `+`, `-`, `/` below is one
//! correctly rounded `f32` operation, in exactly the order SPEC §2 writes it.
//! Rust's `f32` on the targets we build for is IEEE binary32 with RNE and
//! gradual underflow, and Rust never contracts `a * b + c` into an FMA
//! (only `mul_add` does), so the plain operators are the contract.
//!
//! The vector helpers are written out on `.x/.y/.z` instead of calling
//! `glam`'s `dot`/`cross`, whose evaluation order (and possible SIMD or FMA
//! lowering) is not part of glam's API.
//!
//! Comparisons are IEEE comparisons: anything compared with a NaN is false,
//! and `-0.0 == +0.0`. That fixes where NaN and infinite inputs leave the
//! algorithm: a NaN `a` fails both halves of the parallel test, a NaN `u`
//! fails both halves of the `u` test, and so on, so a NaN that reaches `t`
//! misses at the last test ([`Exit::T`]).
//!
//! This module depends on nothing of the design under test (`raytri_rtl`,
//! `raytri_sim`): it is the independent reference the RTL is checked against.

use raytri_spec::{Request, WORDS};
use glam::Vec3;

/// `data_o` on a miss: `+Inf` (SPEC §3).
pub use raytri_spec::MISS_DATA;

/// EPSILON and the exits are the contract's (`raytri_spec::algorithm`); the
/// model is written in them.
pub use raytri_spec::{Exit, EPSILON};

/// The result of one intersection test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// Which line of the algorithm decided.
    pub exit: Exit,
    /// `data_o`: the bits of `t` on a hit, [`MISS_DATA`] (`+Inf`) on a miss.
    pub data_o: u32,
}

impl Outcome {
    /// `collision_o`.
    pub fn collision(&self) -> bool {
        self.exit == Exit::Hit
    }

    /// `t` as a float (`+Inf` on a miss).
    pub fn t(&self) -> f32 {
        f32::from_bits(self.data_o)
    }

    fn miss(exit: Exit) -> Outcome {
        Outcome {
            exit,
            data_o: MISS_DATA,
        }
    }
}

/// `sub(a, b) = (a.x - b.x, a.y - b.y, a.z - b.z)`
#[inline]
fn sub(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

/// `dot(a, b) = (a.x*b.x + a.y*b.y) + a.z*b.z`
#[inline]
fn dot(a: Vec3, b: Vec3) -> f32 {
    let xx = a.x * b.x;
    let yy = a.y * b.y;
    let zz = a.z * b.z;
    (xx + yy) + zz
}

/// `cross(a, b) = (a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x)`
#[inline]
fn cross(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)
}

/// SPEC §2 on a ray (origin `o`, direction `d`) and a triangle `v0 v1 v2`.
// The comparisons are written as SPEC §2 writes them (and as the RTL does them).
#[allow(clippy::manual_range_contains)]
pub fn intersect(o: Vec3, d: Vec3, v0: Vec3, v1: Vec3, v2: Vec3) -> Outcome {
    let edge1 = sub(v1, v0);
    let edge2 = sub(v2, v0);
    let h = cross(d, edge2);
    let a = dot(edge1, h);
    if a > -EPSILON && a < EPSILON {
        return Outcome::miss(Exit::Parallel);
    }
    let f = 1.0f32 / a;
    let s = sub(o, v0);
    let u = f * dot(s, h);
    if u < 0.0 || u > 1.0 {
        return Outcome::miss(Exit::U);
    }
    let q = cross(s, edge1);
    let v = f * dot(d, q);
    if v < 0.0 || u + v > 1.0 {
        return Outcome::miss(Exit::V);
    }
    let t = f * dot(edge2, q);
    if t > EPSILON {
        Outcome {
            exit: Exit::Hit,
            data_o: t.to_bits(),
        }
    } else {
        Outcome::miss(Exit::T)
    }
}

/// SPEC §2 on the 15 input words in the load order of SPEC §3:
/// `O.x O.y O.z D.x D.y D.z V0.x V0.y V0.z V1.x V1.y V1.z V2.x V2.y V2.z`.
pub fn intersect_words(w: &Request) -> Outcome {
    let v = |i: usize| Vec3::new(f32::from_bits(w[i]), f32::from_bits(w[i + 1]), f32::from_bits(w[i + 2]));
    intersect(v(0), v(3), v(6), v(9), v(12))
}

/// The 15 input words of a ray and a triangle, in the load order of SPEC §3.
pub fn to_words(o: Vec3, d: Vec3, v0: Vec3, v1: Vec3, v2: Vec3) -> Request {
    let mut w = [0u32; WORDS];
    for (k, p) in [o, d, v0, v1, v2].iter().enumerate() {
        w[3 * k] = p.x.to_bits();
        w[3 * k + 1] = p.y.to_bits();
        w[3 * k + 2] = p.z.to_bits();
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_round_trip() {
        let o = Vec3::new(1.0, -2.0, 3.5);
        let d = Vec3::new(-0.0, f32::INFINITY, 1e-40);
        let w = to_words(o, d, Vec3::X, Vec3::Y, Vec3::Z);
        assert_eq!(w[0], 1.0f32.to_bits());
        assert_eq!(w[3], 0x8000_0000);
        assert_eq!(w[4], 0x7F80_0000);
        assert_eq!(w[5], 1e-40f32.to_bits());
        assert_eq!(w[14], 1.0f32.to_bits());
        assert_eq!(intersect_words(&w), intersect(o, d, Vec3::X, Vec3::Y, Vec3::Z));
    }
}
