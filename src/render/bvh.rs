//! A bounding volume hierarchy over the scene's triangles, built with a
//! binned surface area heuristic (SAH), and the ray–box test its traversal
//! uses.
//!
//! The BVH only chooses *which* ray–triangle tests to run; every test itself
//! goes through the engine. To never skip a triangle the engine would report
//! as hit, every box is padded by a small margin (relative to the scene's
//! size) that covers the rounding of both the binary32 ray–triangle
//! arithmetic and the box test: a rendering with the BVH equals the one
//! testing every ray against every triangle (checked by the tests).
//!
//! The build is sequential and deterministic: the same triangles give the
//! same tree on every run and thread count.

use glam::Vec3;

/// Triangles a leaf may hold when the SAH would rather not split.
pub const MAX_LEAF: usize = 4;
/// SAH bins per axis.
const BINS: usize = 16;
/// Cost of visiting one node, relative to one ray–triangle test. A test on
/// the accelerator costs hundreds of cycles, far more than the host's box
/// test, so the tree is built deep.
const TRAVERSAL_COST: f32 = 0.25;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    pub fn grow(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }

    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    pub fn extent(&self) -> Vec3 {
        if self.is_empty() {
            Vec3::ZERO
        } else {
            self.max - self.min
        }
    }

    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// Half the surface area (the SAH only compares areas).
    fn half_area(&self) -> f32 {
        let e = self.extent();
        e.x * e.y + e.y * e.z + e.z * e.x
    }

    /// The ray `o + t·d` against the box for `t` in `[0, limit]`: the entry
    /// `t` if the ray meets the box there. Exact comparisons, no NaN: an axis
    /// with `d = 0` only checks that `o` lies within the slab.
    #[inline]
    pub fn entry(&self, o: Vec3, d: Vec3, limit: f32) -> Option<f32> {
        if self.min.x > self.max.x {
            return None; // the empty box
        }
        let mut lo = 0.0f32;
        let mut hi = limit;
        for k in 0..3 {
            let (oo, dd, mn, mx) = (o[k], d[k], self.min[k], self.max[k]);
            if dd == 0.0 {
                if oo < mn || oo > mx {
                    return None;
                }
            } else {
                let t1 = (mn - oo) / dd;
                let t2 = (mx - oo) / dd;
                let (near, far) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
                if near > lo {
                    lo = near;
                }
                if far < hi {
                    hi = far;
                }
                if lo > hi {
                    return None;
                }
            }
        }
        Some(lo)
    }
}

/// A BVH node: a leaf holds `count > 0` triangles `order[first..first+count]`;
/// an inner node (`count == 0`) has its children at `first` and `first + 1`.
#[derive(Clone, Copy, Debug)]
pub struct Node {
    pub bounds: Aabb,
    pub first: u32,
    pub count: u32,
}

impl Node {
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }
}

/// The hierarchy: `nodes[0]` is the root; `order` lists triangle indices
/// (into the scene's triangle array) leaf by leaf.
#[derive(Clone, Debug)]
pub struct Bvh {
    pub nodes: Vec<Node>,
    pub order: Vec<u32>,
}

struct Prim {
    bounds: Aabb,
    centroid: Vec3,
}

impl Bvh {
    /// Build over `triangles`; every box is padded by `pad`.
    pub fn build(triangles: &[[Vec3; 3]], pad: f32) -> Bvh {
        let prims: Vec<Prim> = triangles
            .iter()
            .map(|t| {
                let mut b = Aabb::EMPTY;
                for p in t {
                    b.grow(*p);
                }
                let b = Aabb { min: b.min - Vec3::splat(pad), max: b.max + Vec3::splat(pad) };
                Prim { bounds: b, centroid: b.center() }
            })
            .collect();
        let mut bvh = Bvh { nodes: Vec::with_capacity(2 * prims.len().max(1)), order: (0..prims.len() as u32).collect() };
        bvh.nodes.push(Node { bounds: Aabb::EMPTY, first: 0, count: 0 });
        if prims.is_empty() {
            // An empty leaf with an empty box: every ray misses it.
            return bvh;
        }
        let mut work = vec![(0usize, 0usize, prims.len())];
        while let Some((node, start, end)) = work.pop() {
            let mut bounds = Aabb::EMPTY;
            let mut cbounds = Aabb::EMPTY;
            for &i in &bvh.order[start..end] {
                bounds = bounds.union(&prims[i as usize].bounds);
                cbounds.grow(prims[i as usize].centroid);
            }
            bvh.nodes[node].bounds = bounds;
            let n = end - start;
            let split = if n > 1 { Self::best_split(&prims, &bvh.order[start..end], &bounds, &cbounds) } else { None };
            let mid = match split {
                Some((axis, pos, cost)) if cost < n as f32 || n > MAX_LEAF => {
                    let slice = &mut bvh.order[start..end];
                    let left = partition(slice, |&i| prims[i as usize].centroid[axis] < pos);
                    if left == 0 || left == n {
                        start + n / 2
                    } else {
                        start + left
                    }
                }
                None if n > MAX_LEAF => {
                    // All centroids coincide: split by position in the list.
                    start + n / 2
                }
                _ => {
                    bvh.nodes[node].first = start as u32;
                    bvh.nodes[node].count = n as u32;
                    continue;
                }
            };
            let left = bvh.nodes.len();
            bvh.nodes.push(Node { bounds: Aabb::EMPTY, first: 0, count: 0 });
            bvh.nodes.push(Node { bounds: Aabb::EMPTY, first: 0, count: 0 });
            bvh.nodes[node].first = left as u32;
            bvh.nodes[node].count = 0;
            // Right first so the left subtree is built next (any order is deterministic).
            work.push((left + 1, mid, end));
            work.push((left, start, mid));
        }
        bvh
    }

    /// The best binned SAH split of `items`: `(axis, position, cost)` with
    /// cost in units of one triangle test, or None if the centroids coincide.
    fn best_split(prims: &[Prim], items: &[u32], bounds: &Aabb, cbounds: &Aabb) -> Option<(usize, f32, f32)> {
        let mut best: Option<(usize, f32, f32)> = None;
        let area = bounds.half_area();
        for axis in 0..3 {
            let (lo, hi) = (cbounds.min[axis], cbounds.max[axis]);
            if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
                continue;
            }
            let scale = BINS as f32 / (hi - lo);
            let bin_of = |c: f32| (((c - lo) * scale) as usize).min(BINS - 1);
            let mut bins = [(Aabb::EMPTY, 0u32); BINS];
            for &i in items {
                let p = &prims[i as usize];
                let b = &mut bins[bin_of(p.centroid[axis])];
                b.0 = b.0.union(&p.bounds);
                b.1 += 1;
            }
            // Sweep: left[k] covers bins 0..=k, right[k] covers k+1..
            let mut right_area = [0f32; BINS];
            let mut right_count = [0u32; BINS];
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0u32);
            for k in (1..BINS).rev() {
                acc = acc.union(&bins[k].0);
                cnt += bins[k].1;
                right_area[k - 1] = acc.half_area();
                right_count[k - 1] = cnt;
            }
            let (mut acc, mut cnt) = (Aabb::EMPTY, 0u32);
            for k in 0..BINS - 1 {
                acc = acc.union(&bins[k].0);
                cnt += bins[k].1;
                if cnt == 0 || right_count[k] == 0 {
                    continue;
                }
                let cost = TRAVERSAL_COST
                    + (acc.half_area() * cnt as f32 + right_area[k] * right_count[k] as f32) / area.max(f32::MIN_POSITIVE);
                if best.is_none_or(|b| cost < b.2) {
                    best = Some((axis, lo + (k + 1) as f32 / scale, cost));
                }
            }
        }
        best
    }

    /// Number of leaves.
    pub fn leaves(&self) -> usize {
        self.nodes.iter().filter(|n| n.is_leaf()).count()
    }
}

/// Stable-enough in-place partition: items satisfying `pred` first; returns
/// their number. Deterministic.
fn partition<T>(s: &mut [T], pred: impl Fn(&T) -> bool) -> usize {
    let mut k = 0;
    for i in 0..s.len() {
        if pred(&s[i]) {
            s.swap(i, k);
            k += 1;
        }
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(x: f32, y: f32, z: f32) -> [Vec3; 3] {
        let o = Vec3::new(x, y, z);
        [o, o + Vec3::X * 0.1, o + Vec3::Y * 0.1]
    }

    #[test]
    fn every_triangle_is_in_exactly_one_leaf_inside_its_boxes() {
        let tris: Vec<[Vec3; 3]> = (0..500)
            .map(|i| {
                let f = i as f32;
                tri((f * 0.37).sin() * 3.0, (f * 0.11).cos() * 2.0, (f * 0.05).sin())
            })
            .collect();
        let bvh = Bvh::build(&tris, 1e-4);
        let mut seen = vec![0u32; tris.len()];
        // Walk from the root, checking that each child lies in its parent.
        let mut stack = vec![(0usize, bvh.nodes[0].bounds)];
        while let Some((i, parent)) = stack.pop() {
            let n = bvh.nodes[i];
            assert!(n.bounds.min.cmpge(parent.min).all() && n.bounds.max.cmple(parent.max).all());
            if n.is_leaf() {
                assert!(n.count as usize <= MAX_LEAF, "leaf of {}", n.count);
                for &t in &bvh.order[n.first as usize..(n.first + n.count) as usize] {
                    seen[t as usize] += 1;
                    for p in tris[t as usize] {
                        assert!(p.cmpge(n.bounds.min).all() && p.cmple(n.bounds.max).all());
                    }
                }
            } else {
                stack.push((n.first as usize, n.bounds));
                stack.push((n.first as usize + 1, n.bounds));
            }
        }
        assert!(seen.iter().all(|&c| c == 1));
    }

    #[test]
    fn identical_centroids_still_split_into_small_leaves() {
        let tris = vec![tri(0.0, 0.0, 0.0); 37];
        let bvh = Bvh::build(&tris, 0.0);
        assert!(bvh.nodes.iter().filter(|n| n.is_leaf()).all(|n| n.count as usize <= MAX_LEAF));
        assert_eq!(bvh.nodes.iter().filter(|n| n.is_leaf()).map(|n| n.count).sum::<u32>(), 37);
    }

    #[test]
    fn box_entry() {
        let b = Aabb { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) };
        assert_eq!(b.entry(Vec3::new(0.0, 0.0, -5.0), Vec3::Z, f32::INFINITY), Some(4.0));
        assert_eq!(b.entry(Vec3::new(0.0, 0.0, -5.0), Vec3::Z, 3.0), None); // beyond the limit
        assert_eq!(b.entry(Vec3::new(0.0, 0.0, 5.0), Vec3::Z, f32::INFINITY), None); // behind
        assert_eq!(b.entry(Vec3::ZERO, Vec3::Z, f32::INFINITY), Some(0.0)); // inside
        assert_eq!(b.entry(Vec3::new(2.0, 0.0, -5.0), Vec3::Z, f32::INFINITY), None); // parallel, outside
        assert_eq!(b.entry(Vec3::new(1.0, 1.0, -5.0), Vec3::Z, f32::INFINITY), Some(4.0)); // on an edge
        assert_eq!(b.entry(Vec3::new(-3.0, -3.0, -3.0), Vec3::ONE, f32::INFINITY), Some(2.0));
        assert_eq!(Aabb::EMPTY.entry(Vec3::ZERO, Vec3::Z, f32::INFINITY), None);
        assert_eq!(Aabb::EMPTY.entry(Vec3::ZERO, Vec3::ONE, f32::INFINITY), None);
    }
}
