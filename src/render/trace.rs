//! The wave tracer: Whitted-style shading after the thesis' software, with
//! every ray–triangle test sent to an [`Dut`] in batches.
//!
//! The image is cut into square tiles; each tile is traced by one engine, in
//! waves: all the tile's rays of one depth (primary rays, then reflections),
//! then the shadow rays of the points they hit. Within a wave the BVH is
//! traversed in *rounds*: each round every unfinished ray advances to its
//! next leaf (near to far, skipping boxes beyond its closest hit so far) and
//! the tests of all those leaves go to the engine as one batch.
//!
//! Shading, as `raytracing.py`: colour = ambient + diffuse·max(N·L, 0)·colour
//! plus specular·max(N·H, 0)^k·light, with H halfway between the light and the
//! viewer; a point in shadow ends its pixel's path (it adds nothing); else
//! the path goes on with the mirror ray, weighted by the surface's
//! reflection coefficient, up to `depth_max` rays. Triangles are shaded with
//! their face normal turned toward the ray; the plane is intersected on the
//! host in binary32.
//!
//! Determinism: a pixel's colour depends only on its own rays, and every
//! closest-hit tie is broken by the lower triangle index, so the image does
//! not depend on tile size, thread count, BVH or no BVH; the statistics are
//! integer sums. Engines that agree bit for bit give byte-identical images.
//!
//! This file: the settings, the shading of a tile's paths and the tiles
//! over threads; the statistics: `trace/stats.rs`; the batched traversal
//! (and the choice of candidates, [`Accel`]): `trace/traverse.rs`.

use raytri_spec::config::Config;
use raytri_golden::model::Exit;
use raytri_sim::dut::{Dut, OpenDut};
use super::scene::{Material, Scene};
use anyhow::Result;
use glam::Vec3;
use rayon::prelude::*;
use std::time::{Duration, Instant};

mod stats;
mod traverse;
pub use stats::{RayKind, Stats};
pub use traverse::Accel;
use traverse::{Prepared, Ray, NO_TRIANGLE};

/// Render settings.
#[derive(Clone, Debug)]
pub struct Settings {
    pub width: u32,
    pub height: u32,
    /// Tile side in pixels: one engine traces one tile; a batch holds at most
    /// one round of one tile.
    pub tile: u32,
    pub accel: Accel,
    /// Worker threads (`None`: rayon's default, one per core).
    pub threads: Option<usize>,
    pub progress: bool,
    /// The accelerator's configuration (the engine's): its cycle model
    /// tells the exits apart by latency.
    pub config: Config,
    /// The engine answers through the stream top (SPEC §3a): its latencies
    /// are the stream's (`raytri_spec::latency::StreamFigures`).
    pub stream: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            width: 400,
            height: 300,
            tile: 32,
            accel: Accel::Bvh,
            threads: None,
            progress: false,
            config: raytri_spec::config::DEFAULT,
            stream: false,
        }
    }
}

/// An 8-bit RGB image, rows top to bottom.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
}

/// A rendered image and what it took.
#[derive(Clone, Debug)]
pub struct Render {
    pub image: Image,
    pub stats: Stats,
    /// Wall time of the tracing (BVH build excluded).
    pub elapsed: Duration,
    /// Wall time of the BVH build.
    pub build: Duration,
    pub bvh_nodes: usize,
    pub threads: usize,
}

/// x^k by squaring (the same operations on every build).
fn powu(mut x: f32, mut k: u32) -> f32 {
    let mut r = 1.0f32;
    while k > 0 {
        if k & 1 == 1 {
            r *= x;
        }
        x *= x;
        k >>= 1;
    }
    r
}

/// Distance along the ray to the plane, `+Inf` if it does not meet it ahead.
fn plane_t(scene: &Scene, o: Vec3, d: Vec3) -> f32 {
    let p = &scene.plane;
    let denom = d.dot(p.normal);
    if denom.abs() < 1e-6 {
        return f32::INFINITY;
    }
    let t = (p.point - o).dot(p.normal) / denom;
    if t < 0.0 {
        f32::INFINITY
    } else {
        t
    }
}

/// One pixel's path.
#[derive(Clone, Copy)]
struct Path {
    color: Vec3,
    weight: f32,
    o: Vec3,
    d: Vec3,
    alive: bool,
}

/// A surface point a ray reached.
struct Point {
    path: usize,
    m: Vec3,
    n: Vec3,
    material: Material,
    tri: u32,
}

/// Trace the pixels of one tile; returns their RGB bytes row by row.
#[allow(clippy::too_many_arguments)]
fn trace_tile(
    prep: &Prepared,
    x0: u32,
    y0: u32,
    w: u32,
    h: u32,
    settings: &Settings,
    engine: &mut dyn Dut,
    stats: &mut Stats,
) -> Result<Vec<u8>> {
    let scene = prep.scene;
    let sh = &scene.shading;
    let mut paths: Vec<Path> = Vec::with_capacity((w * h) as usize);
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            let (o, d) = scene.camera.ray(x, y, settings.width, settings.height);
            paths.push(Path {
                color: Vec3::ZERO,
                weight: 1.0,
                o,
                d,
                alive: true,
            });
        }
    }
    for depth in 0..sh.depth_max {
        let live: Vec<usize> = (0..paths.len()).filter(|&i| paths[i].alive).collect();
        if live.is_empty() {
            break;
        }
        // Closest hit: triangles through the engine, limited by the plane.
        let plane: Vec<f32> = live.iter().map(|&i| plane_t(scene, paths[i].o, paths[i].d)).collect();
        let rays: Vec<Ray> = live
            .iter()
            .zip(&plane)
            .map(|(&i, &tp)| Ray {
                o: paths[i].o,
                d: paths[i].d,
                t_max: tp,
                any_hit: false,
                exclude: NO_TRIANGLE,
            })
            .collect();
        let kind = if depth == 0 {
            RayKind::Primary
        } else {
            RayKind::Reflection
        };
        let hits = prep.intersect(&rays, kind, engine, stats)?;
        let mut points = Vec::with_capacity(live.len());
        for (k, &i) in live.iter().enumerate() {
            let p = &paths[i];
            let (t, n, material, tri) = match hits[k] {
                Some((t, tri)) => (t, prep.normals[tri as usize], scene.material, tri),
                None if plane[k].is_finite() => {
                    let m = p.o + p.d * plane[k];
                    (plane[k], scene.plane.normal, scene.plane.material_at(m), NO_TRIANGLE)
                }
                None => {
                    paths[i].alive = false;
                    continue;
                }
            };
            let m = p.o + p.d * t;
            let n = if n.dot(p.d) > 0.0 { -n } else { n };
            points.push(Point {
                path: i,
                m,
                n,
                material,
                tri,
            });
        }
        // Shadow rays toward the light.
        let shadow: Vec<Ray> = points
            .iter()
            .map(|q| {
                let o = q.m + q.n * sh.offset;
                let to_l = scene.light - o;
                Ray {
                    o,
                    d: to_l.normalize(),
                    t_max: to_l.length(),
                    any_hit: true,
                    exclude: q.tri,
                }
            })
            .collect();
        let blocked = prep.intersect(&shadow, RayKind::Shadow, engine, stats)?;
        for (q, b) in points.iter().zip(&blocked) {
            let p = &mut paths[q.path];
            if b.is_some() {
                p.alive = false;
                continue;
            }
            let to_l = (scene.light - q.m).normalize();
            let to_o = -p.d;
            let c = &q.material;
            let mut col = Vec3::splat(sh.ambient);
            col += c.color * (c.diffuse * q.n.dot(to_l).max(0.0));
            col += sh.light_color * (c.specular * powu(q.n.dot((to_l + to_o).normalize()).max(0.0), sh.specular_k));
            p.color += col * p.weight;
            p.weight *= c.reflection;
            p.o = q.m + q.n * sh.offset;
            p.d = (p.d - q.n * (2.0 * p.d.dot(q.n))).normalize();
        }
    }
    let mut rgb = Vec::with_capacity(paths.len() * 3);
    for p in &paths {
        for c in p.color.to_array() {
            rgb.push((c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8);
        }
    }
    Ok(rgb)
}

/// Render `scene` with ray–triangle tests on DUTs from `factory`, one per
/// tile in flight.
pub fn render(scene: &Scene, factory: &dyn OpenDut, settings: &Settings) -> Result<Render> {
    anyhow::ensure!(
        settings.width > 0 && settings.height > 0,
        "image size must be at least 1×1"
    );
    anyhow::ensure!(
        settings.width as u64 * settings.height as u64 <= 1 << 28,
        "image of {}×{} pixels is too large (at most 2^28 pixels)",
        settings.width,
        settings.height
    );
    anyhow::ensure!(settings.tile > 0, "tile size must be at least 1");
    let t0 = Instant::now();
    let prep = Prepared::new(scene, settings.accel, settings.config.clone(), settings.stream);
    let build = t0.elapsed();
    let (w, h, ts) = (settings.width, settings.height, settings.tile);
    let tiles: Vec<(u32, u32)> = (0..h.div_ceil(ts))
        .flat_map(|ty| (0..w.div_ceil(ts)).map(move |tx| (tx * ts, ty * ts)))
        .collect();
    let threads = settings.threads.unwrap_or_else(rayon::current_num_threads).max(1);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    let bar = if settings.progress {
        let b = indicatif::ProgressBar::new(tiles.len() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{prefix} [{bar:40}] {pos}/{len} tiles {elapsed_precise} (eta {eta})",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        b.set_prefix(format!("{} {}×{} {}", scene.name, w, h, factory.name()));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let t1 = Instant::now();
    let results: Vec<Result<(Vec<u8>, Stats)>> = pool.install(|| {
        tiles
            .par_iter()
            .map(|&(x0, y0)| {
                let mut engine = factory.open()?;
                let mut stats = Stats::default();
                let (tw, th) = (ts.min(w - x0), ts.min(h - y0));
                let rgb = trace_tile(&prep, x0, y0, tw, th, settings, engine.as_mut(), &mut stats)?;
                bar.inc(1);
                Ok((rgb, stats))
            })
            .collect()
    });
    bar.finish_and_clear();
    let elapsed = t1.elapsed();
    let mut image = Image {
        width: w,
        height: h,
        rgb: vec![0; (w * h * 3) as usize],
    };
    let mut stats = Stats::default();
    for (&(x0, y0), r) in tiles.iter().zip(results) {
        let (rgb, s) = r?;
        stats.add(&s);
        let tw = ts.min(w - x0) as usize;
        for (row, chunk) in rgb.chunks(tw * 3).enumerate() {
            let start = (((y0 as usize + row) * w as usize) + x0 as usize) * 3;
            image.rgb[start..start + tw * 3].copy_from_slice(chunk);
        }
    }
    let bvh_nodes = prep.bvh.as_ref().map_or(0, |b| b.nodes.len());
    Ok(Render {
        image,
        stats,
        elapsed,
        build,
        bvh_nodes,
        threads,
    })
}

/// Write an image as PNG (8-bit RGB).
pub fn write_png(image: &Image, path: &std::path::Path) -> Result<()> {
    use anyhow::Context;
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        }
    }
    let file = std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), image.width, image.height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc
        .write_header()
        .with_context(|| format!("cannot write {}", path.display()))?;
    writer
        .write_image_data(&image.rgb)
        .with_context(|| format!("cannot write {}", path.display()))?;
    writer
        .finish()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Exit names in the order of [`Stats::exits`].
pub fn exit_names() -> [&'static str; 5] {
    Exit::ALL.map(|e| e.name())
}
