//! Rays against the scene's triangles in batches: how the candidates are
//! chosen ([`Accel`]), the scene prepared for the engine (each triangle's
//! words and normal, the BVH) and the traversal
//! in rounds, each round one engine call holding the next leaf of every
//! unfinished ray (near to far), closest-hit ties broken by the lower
//! triangle index.
use super::stats::{RayKind, Stats};
use crate::render::bvh::Bvh;
use crate::render::scene::Scene;
use anyhow::Result;
use glam::Vec3;
use raytri_golden::cycle::exit_of;
use raytri_sim::dut::Dut;
use raytri_spec::config::Config;
use raytri_spec::Request;

/// How ray–triangle candidates are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Accel {
    /// The BVH (binned SAH).
    Bvh,
    /// Every ray against every triangle, as the thesis' software did.
    None,
}

/// The scene prepared for tracing.
pub(super) struct Prepared<'a> {
    pub(super) scene: &'a Scene,
    pub(super) bvh: Option<Bvh>,
    /// Each triangle's 9 words V0.x … V2.z.
    pub(super) words: Vec<[u32; 9]>,
    /// Each triangle's unit face normal (not yet facing the ray).
    pub(super) normals: Vec<Vec3>,
    /// The engine's configuration: its cycle model names the exits.
    pub(super) config: Config,
    /// Its latency per exit (`raytri_rtl::accel::latency_table`; the
    /// stream top's with `Settings::stream`).
    pub(super) latency: raytri_spec::latency::LatencyTable,
    /// The engine answers through the stream top.
    pub(super) stream: bool,
}

pub(super) const NO_TRIANGLE: u32 = u32::MAX;
/// Triangles per ray per round without a BVH.
const FLAT_CHUNK: usize = 64;

/// A ray to intersect with the triangles.
#[derive(Clone, Copy, Debug)]
pub(super) struct Ray {
    pub(super) o: Vec3,
    pub(super) d: Vec3,
    /// Only hits with `t < t_max` count.
    pub(super) t_max: f32,
    /// Stop at the first hit (shadow rays).
    pub(super) any_hit: bool,
    /// A triangle not to test (the one a shadow ray starts on).
    pub(super) exclude: u32,
}

struct Traversal {
    stack: Vec<(u32, f32)>,
    next: usize,
    best_t: f32,
    best_tri: u32,
    done: bool,
    tests: u64,
}

impl<'a> Prepared<'a> {
    pub(super) fn new(scene: &'a Scene, accel: Accel, config: Config, stream: bool) -> Prepared<'a> {
        let words = scene
            .triangles
            .iter()
            .map(|t| {
                let mut w = [0u32; 9];
                for (k, p) in t.iter().enumerate() {
                    w[3 * k] = p.x.to_bits();
                    w[3 * k + 1] = p.y.to_bits();
                    w[3 * k + 2] = p.z.to_bits();
                }
                w
            })
            .collect();
        let normals = scene
            .triangles
            .iter()
            .map(|t| (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero())
            .collect();
        let bvh = match accel {
            Accel::Bvh => {
                // Pad every box by 1e-5 of the scene's size (see bvh.rs).
                let mut b = crate::render::bvh::Aabb::EMPTY;
                for t in &scene.triangles {
                    for p in t {
                        b.grow(*p);
                    }
                }
                let size = b.extent().max_element().max(1e-30);
                Some(Bvh::build(&scene.triangles, size * 1e-5))
            }
            Accel::None => None,
        };
        Prepared {
            scene,
            bvh,
            words,
            normals,
            latency: if stream {
                raytri_spec::latency::StreamFigures::new(&config, &raytri_rtl::accel::latency_table(&config)).latency
            } else {
                raytri_rtl::accel::latency_table(&config)
            },
            config,
            stream,
        }
    }

    /// The closest (or, for `any_hit` rays, some) triangle hit of each ray:
    /// `(t, triangle)`.
    pub(super) fn intersect(
        &self,
        rays: &[Ray],
        kind: RayKind,
        engine: &mut dyn Dut,
        stats: &mut Stats,
    ) -> Result<Vec<Option<(f32, u32)>>> {
        let n_tris = self.words.len();
        let mut states: Vec<Traversal> = rays
            .iter()
            .map(|r| {
                let traced = r.o.is_finite() && r.d.is_finite() && n_tris > 0;
                let mut stack = Vec::new();
                if traced {
                    stats.rays[kind as usize] += 1;
                    let excluded = (r.exclude as usize) < n_tris;
                    stats.tests_all_pairs += (n_tris - usize::from(excluded)) as u64;
                    if let Some(bvh) = &self.bvh {
                        if let Some(e) = bvh.nodes[0].bounds.entry(r.o, r.d, r.t_max) {
                            stack.push((0u32, e));
                        }
                    }
                }
                let done = !traced || (self.bvh.is_some() && stack.is_empty());
                Traversal {
                    stack,
                    next: 0,
                    best_t: f32::INFINITY,
                    best_tri: NO_TRIANGLE,
                    done,
                    tests: 0,
                }
            })
            .collect();
        let mut batch: Vec<Request> = Vec::new();
        let mut owner: Vec<(u32, u32)> = Vec::new();
        loop {
            batch.clear();
            owner.clear();
            for (i, (r, st)) in rays.iter().zip(states.iter_mut()).enumerate() {
                if st.done {
                    continue;
                }
                let before = batch.len();
                macro_rules! emit {
                    ($tri:expr) => {{
                        let tri: u32 = $tri;
                        if tri != r.exclude {
                            batch.push(request(r, &self.words[tri as usize]));
                            owner.push((i as u32, tri));
                        }
                    }};
                }
                match &self.bvh {
                    Some(bvh) => loop {
                        let Some((node, entry)) = st.stack.pop() else {
                            st.done = true;
                            break;
                        };
                        let limit = if r.any_hit { r.t_max } else { r.t_max.min(st.best_t) };
                        if entry > limit {
                            continue;
                        }
                        let n = bvh.nodes[node as usize];
                        if n.is_leaf() {
                            for &tri in &bvh.order[n.first as usize..(n.first + n.count) as usize] {
                                emit!(tri);
                            }
                            if batch.len() > before {
                                break;
                            }
                        } else {
                            let (a, b) = (n.first, n.first + 1);
                            let ea = bvh.nodes[a as usize].bounds.entry(r.o, r.d, limit);
                            let eb = bvh.nodes[b as usize].bounds.entry(r.o, r.d, limit);
                            // Push the far child first so the near one is visited first.
                            match (ea, eb) {
                                (Some(x), Some(y)) if x <= y => {
                                    st.stack.push((b, y));
                                    st.stack.push((a, x));
                                }
                                (Some(x), Some(y)) => {
                                    st.stack.push((a, x));
                                    st.stack.push((b, y));
                                }
                                (Some(x), None) => st.stack.push((a, x)),
                                (None, Some(y)) => st.stack.push((b, y)),
                                (None, None) => {}
                            }
                        }
                    },
                    None => {
                        let end = (st.next + FLAT_CHUNK).min(n_tris);
                        for tri in st.next..end {
                            emit!(tri as u32);
                        }
                        st.next = end;
                        if end == n_tris {
                            st.done = true;
                        }
                    }
                }
                st.tests += (batch.len() - before) as u64;
            }
            if batch.is_empty() {
                break;
            }
            let out = engine.run(&batch)?;
            anyhow::ensure!(
                out.len() == batch.len(),
                "engine answered {} of {} ray–triangle tests",
                out.len(),
                batch.len()
            );
            stats.batches += 1;
            stats.tests[kind as usize] += batch.len() as u64;
            for ((o, &(ray, tri)), w) in out.iter().zip(&owner).zip(&batch) {
                let exit = if self.stream && self.config.stream.lanes > 1 {
                    // Through several lanes a result may wait behind an
                    // earlier request's (results leave in request order):
                    // never sooner than its exit's latency.
                    let e = raytri_golden::model::intersect_words(w).exit;
                    anyhow::ensure!(
                        o.latency >= self.latency.of(e),
                        "the stream top answered a {e:?} exit after {} cycles, before its latency {}",
                        o.latency,
                        self.latency.of(e)
                    );
                    e
                } else {
                    exit_of(&self.config, &self.latency, w, o.collision, o.latency)?
                };
                stats.exits[exit as usize] += 1;
                stats.latency_cycles += o.latency as u64;
                if !o.collision {
                    continue;
                }
                let (r, st) = (&rays[ray as usize], &mut states[ray as usize]);
                let t = f32::from_bits(o.data);
                if t < r.t_max && (t < st.best_t || (t == st.best_t && tri < st.best_tri)) {
                    st.best_t = t;
                    st.best_tri = tri;
                    // Without a BVH every triangle is tested, as the software did.
                    if r.any_hit && self.bvh.is_some() {
                        st.done = true;
                        st.stack.clear();
                    }
                }
            }
        }
        for st in &states {
            stats.max_tests_per_ray = stats.max_tests_per_ray.max(st.tests);
        }
        Ok(states
            .iter()
            .map(|s| (s.best_tri != NO_TRIANGLE).then_some((s.best_t, s.best_tri)))
            .collect())
    }
}

/// The 15 words of a ray and a triangle.
#[inline]
fn request(r: &Ray, tri: &[u32; 9]) -> Request {
    let mut w = [0u32; 15];
    w[0] = r.o.x.to_bits();
    w[1] = r.o.y.to_bits();
    w[2] = r.o.z.to_bits();
    w[3] = r.d.x.to_bits();
    w[4] = r.d.y.to_bits();
    w[5] = r.d.z.to_bits();
    w[6..].copy_from_slice(tri);
    w
}
