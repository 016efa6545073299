//! The renderer: determinism (threads, tiles), BVH against every-ray-against-
//! every-triangle, every available engine against the golden one, the
//! picture's geometry (triangle, shadow) from an independent projection, and
//! the `raytri render` command line.

mod common;

use glam::Vec3;
use raytri_golden::model::Exit;
use raytri_sim::dut::{Backend, Dut, OpenDut, Request, Response};
use raytri::render::scene::{self, Camera, Scene};
use raytri::render::trace::{self, Accel, Settings};

fn scene(name: &str) -> Scene {
    scene::load(name, None).unwrap_or_else(|e| panic!("{e:#}"))
}

fn small(w: u32, h: u32) -> Settings {
    Settings {
        width: w,
        height: h,
        tile: 8,
        ..Settings::default()
    }
}

/// The golden model as the renderer's engine.
fn golden() -> impl OpenDut {
    Backend::Golden.opener()
}

fn render(s: &Scene, f: &dyn OpenDut, settings: &Settings) -> trace::Render {
    trace::render(s, f, settings).unwrap_or_else(|e| panic!("{}: {e:#}", s.name))
}

/// Statistics that do not depend on how the image is cut into batches.
fn counts(s: &trace::Stats) -> (Vec<u64>, Vec<u64>, u64, Vec<u64>, u64, u64) {
    (
        s.rays.to_vec(),
        s.tests.to_vec(),
        s.tests_all_pairs,
        s.exits.to_vec(),
        s.latency_cycles,
        s.max_tests_per_ray,
    )
}

#[test]
fn images_do_not_depend_on_threads_or_tiles() {
    for name in scene::BUILTIN {
        let s = scene(name);
        let one = render(
            &s,
            &golden(),
            &Settings {
                threads: Some(1),
                tile: 5,
                ..small(40, 30)
            },
        );
        let two = render(
            &s,
            &golden(),
            &Settings {
                threads: Some(2),
                tile: 16,
                ..small(40, 30)
            },
        );
        assert_eq!(one.image, two.image, "{name}");
        assert_eq!(counts(&one.stats), counts(&two.stats), "{name}");
        assert!(
            one.stats.batches > two.stats.batches,
            "{name}: smaller tiles make more batches"
        );
    }
}

#[test]
fn the_bvh_changes_the_tests_not_the_image() {
    for (name, w, h) in [
        ("default", 40, 30),
        ("cube", 40, 30),
        ("teapot", 32, 24),
        ("bunny", 16, 12),
    ] {
        let s = scene(name);
        let bvh = render(&s, &golden(), &small(w, h));
        let all = render(
            &s,
            &golden(),
            &Settings {
                accel: Accel::None,
                ..small(w, h)
            },
        );
        assert_eq!(bvh.image, all.image, "{name}");
        assert_eq!(bvh.stats.rays, all.stats.rays, "{name}");
        // Without the BVH every ray meets every triangle: the count is the product.
        assert_eq!(all.stats.total_tests(), all.stats.tests_all_pairs, "{name}");
        assert_eq!(bvh.stats.tests_all_pairs, all.stats.tests_all_pairs, "{name}");
        if s.triangles.len() > 100 {
            assert!(
                bvh.stats.total_tests() * 100 < all.stats.total_tests(),
                "{name}: the BVH should cut tests 100-fold"
            );
        }
    }
}

/// The `native` and `verilator` engines render byte-identical images of
/// every scene to the golden engine's, with the same exits and cycle counts.
/// (Icarus, one process per batch, is checked on the same requests by
/// `testbench/accel.rs` and `raytri bench`.)
#[test]
fn every_available_engine_renders_the_golden_images() {
    let mut compared = 0;
    for kind in [Backend::Native, Backend::Verilator] {
        // A missing Verilator is a failure under CI=true and a loud skip
        // elsewhere; any other reason the engine cannot be made (a failed
        // build) is a failure.
        if !common::present(kind) {
            continue;
        }
        let f = kind.opener();
        for name in scene::BUILTIN {
            let s = scene(name);
            let want = render(&s, &golden(), &small(16, 12));
            let got = render(&s, &f, &small(16, 12));
            assert!(
                want.image == got.image,
                "{name}: engine {kind:?} gives a different image"
            );
            assert_eq!(want.stats.exits, got.stats.exits, "{name}: engine {kind:?}");
            assert_eq!(
                want.stats.latency_cycles, got.stats.latency_cycles,
                "{name}: {kind:?} cycles vs the cycle model"
            );
            compared += 1;
        }
    }
    println!("compared {compared} scene renderings (16x12) against the golden engine");
    assert!(compared >= scene::BUILTIN.len(), "the sim engine at least must be compared");
}

/// An engine that reports every test as a u-miss, and checks the batches.
#[derive(Default)]
struct AllMiss;
impl Dut for AllMiss {
    fn name(&self) -> String {
        "all-miss".into()
    }
    fn run(&mut self, r: &[Request]) -> anyhow::Result<Vec<Response>> {
        assert!(!r.is_empty(), "empty batch");
        Ok(r.iter()
            .map(|_| Response { collision: false, data: 0x7F80_0000, latency: raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, Exit::U) })
            .collect())
    }
}

/// Opens a fresh fake engine `T` (the tests' own DUTs).
struct Fake<T: Dut + Default + 'static>(std::marker::PhantomData<fn() -> T>);
impl<T: Dut + Default + 'static> OpenDut for Fake<T> {
    fn name(&self) -> String {
        T::default().name()
    }
    fn open(&self) -> anyhow::Result<Box<dyn Dut>> {
        Ok(Box::new(T::default()))
    }
}
fn fake<T: Dut + Default + 'static>() -> Fake<T> {
    Fake(std::marker::PhantomData)
}

/// An engine that answers one test short.
#[derive(Default)]
struct Short;
impl Dut for Short {
    fn name(&self) -> String {
        "short".into()
    }
    fn run(&mut self, r: &[Request]) -> anyhow::Result<Vec<Response>> {
        Backend::Golden.open()?.run(&r[1..])
    }
}

/// An engine whose answer matches no exit of the cycle model.
#[derive(Default)]
struct NoExit;
impl Dut for NoExit {
    fn name(&self) -> String {
        "no-exit".into()
    }
    fn run(&mut self, r: &[Request]) -> anyhow::Result<Vec<Response>> {
        Ok(r.iter().map(|_| Response { collision: false, data: 0x7F80_0000, latency: 7 }).collect())
    }
}

#[test]
fn the_picture_comes_from_the_engine() {
    let s = scene("default");
    let golden = render(&s, &golden(), &small(40, 30));
    let blind = render(&s, &fake::<AllMiss>(), &small(40, 30));
    assert_ne!(golden.image, blind.image);
    assert_eq!(blind.stats.latency_cycles, raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, Exit::U) as u64 * blind.stats.total_tests());
    assert_eq!(blind.stats.exits[Exit::U as usize], blind.stats.total_tests());
    let e = trace::render(&s, &fake::<Short>(), &small(8, 6)).unwrap_err();
    assert!(e.to_string().contains("answered"), "{e}");
    let e = trace::render(&s, &fake::<NoExit>(), &small(8, 6)).unwrap_err();
    assert!(format!("{e:#}").contains("matches no exit"), "{e:#}");
}

/// The pixel whose ray goes through world point `p` (independent of
/// Camera::ray: intersect the eye→p line with the screen plane).
fn project(c: &Camera, p: Vec3, w: u32, h: u32) -> (u32, u32) {
    let f = c.center - c.eye;
    let lambda = f.length_squared() / (p - c.eye).dot(f);
    let s = c.eye + (p - c.eye) * lambda - c.center;
    let sx = s.dot(c.right) / c.right.length_squared();
    let sy = s.dot(c.up) / (c.right.length() * h as f32 / w as f32);
    let px = (sx + 1.0) / 2.0 * w as f32;
    let py = (1.0 - sy) / 2.0 * h as f32;
    (px as u32, py as u32)
}

fn pixel(img: &trace::Image, (x, y): (u32, u32)) -> [u8; 3] {
    let i = ((y * img.width + x) * 3) as usize;
    [img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]]
}

#[test]
fn default_scene_shows_the_blue_triangle_and_its_shadow() {
    let s = scene("default");
    let (w, h) = (200, 150);
    let r = render(&s, &golden(), &small(w, h));
    let t = s.triangles[0];
    let centroid = (t[0] + t[1] + t[2]) / 3.0;
    let c = pixel(&r.image, project(&s.camera, centroid, w, h));
    assert!(
        c[2] > 2 * c[0].max(c[1]) && c[2] > 100,
        "triangle centroid pixel {c:?} is not blue"
    );
    // The centroid's shadow: where the line from the light through it meets
    // the floor y = -0.5. A point in shadow adds nothing: exactly black
    // (a lit black square still has the ambient term).
    let l = s.light;
    let k = (l.y - (-0.5)) / (l.y - centroid.y);
    let shadow = l + (centroid - l) * k;
    let p = project(&s.camera, shadow, w, h);
    assert_eq!(pixel(&r.image, p), [0, 0, 0], "shadow pixel {p:?}");
    // The same floor point with the triangle removed is lit.
    let mut empty = s.clone();
    empty.triangles.clear();
    let r2 = render(&empty, &golden(), &small(w, h));
    assert!(
        pixel(&r2.image, p).iter().any(|&b| b >= 10),
        "{:?}",
        pixel(&r2.image, p)
    );
    assert_eq!(r2.stats.total_tests(), 0);
}

#[test]
fn the_shared_meshes_make_their_scenes() {
    for (name, tris) in [("cube", 12), ("teapot", 6320), ("bunny", 69451)] {
        let s = scene(name);
        assert_eq!(s.triangles.len(), tris, "{name}");
        // Scaled to a largest side of 1, resting just above the floor.
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for t in &s.triangles {
            for p in t {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
        }
        assert!(((hi - lo).max_element() - 1.0).abs() < 1e-5, "{name}");
        assert!(lo.y > -0.5 && lo.y < -0.49, "{name}: {lo}");
    }
    let e = scene::load("no-such-scene", None).unwrap_err();
    assert!(e.to_string().contains("unknown scene"), "{e}");
}

// ---- the command line ------------------------------------------------------

use common::raytri;

#[test]
fn cli_renders_a_png_of_the_asked_size() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("render-cli");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("cube.png");
    let _ = std::fs::remove_file(&out);
    let run = raytri()
        .args([
            "render", "--scene", "cube", "--width", "24", "--height", "18", "--quiet", "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let decoder = png::Decoder::new(std::fs::File::open(&out).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(
        (info.width, info.height, info.color_type),
        (24, 18, png::ColorType::Rgb)
    );
    // The same image as the library renders.
    let lib = render(&scene("cube"), &golden(), &small(24, 18));
    assert_eq!(&buf[..info.buffer_size()], &lib.image.rgb[..]);
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(
        text.contains(&format!("tests                {}", lib.stats.total_tests())),
        "{text}"
    );

    // The render's tests as a vector file: all of them when the limit allows, in a file the
    // vector parser reads, with as many hits as the render's hit exits.
    let vec = dir.join("cube.vec");
    let run = dump_cube(&dir, "100000000", &vec);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let cases = raytri_spec::vectors::parse(&std::fs::read(&vec).unwrap()).unwrap();
    assert_eq!(cases.len() as u64, lib.stats.total_tests());
    let hits = cases
        .iter()
        .filter(|c| raytri_golden::model::intersect_words(c).collision())
        .count() as u64;
    assert_eq!(hits, lib.stats.exits[4]);
    let run = dump_cube(&dir, "10", &vec);
    assert!(run.status.success());
    assert_eq!(raytri_spec::vectors::parse(&std::fs::read(&vec).unwrap()).unwrap().len(), 10);

    // A user's OBJ file.
    let obj = dir.join("quad.obj");
    std::fs::write(&obj, "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4\r\n").unwrap();
    let run = raytri()
        .args(["render", "--width", "8", "--height", "6", "--quiet", "--scene"])
        .arg(&obj)
        .arg("--out")
        .arg(dir.join("quad.png"))
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert!(String::from_utf8_lossy(&run.stdout).contains("triangles            2"));
}

#[test]
fn cli_errors_are_clear() {
    let run = raytri()
        .args(["render", "--scene", "nope", "--quiet"])
        .output()
        .unwrap();
    assert!(!run.status.success());
    assert!(String::from_utf8_lossy(&run.stderr).contains("unknown scene `nope`"));
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("render-cli");
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nf 1 2 3\n").unwrap();
    let run = raytri()
        .args(["render", "--quiet", "--scene"])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("line 3") && err.contains("out of range"), "{err}");
}

#[test]
fn cli_scenes_table_reports_the_renders() {
    let run = raytri()
        .args([
            "scenes",
            "--scenes",
            "default,cube",
            "--width",
            "16",
            "--height",
            "12",
            "--clock-mhz",
            "100",
        ])
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let text = String::from_utf8_lossy(&run.stdout);
    for name in ["default", "cube"] {
        let s = render(
            &scene(name),
            &golden(),
            &Settings {
                width: 16,
                height: 12,
                ..Settings::default()
            },
        )
        .stats;
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("{text}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        assert_eq!(cells[3], s.total_rays().to_string(), "{row}");
        assert_eq!(cells[4], s.total_tests().to_string(), "{row}");
        assert_eq!(cells[6], s.tests_all_pairs.to_string(), "{row}");
        assert_eq!(cells[9], s.accelerator_cycles().to_string(), "{row}");
    }
    assert!(text.contains("Clock: 100 MHz"), "{text}");
    assert!(text.contains("Intel Core i7-9750H"), "{text}");
}

/// `raytri render` of the 24×18 cube, its tests written to `vec` (at most
/// `limit` of them).
fn dump_cube(dir: &std::path::Path, limit: &str, vec: &std::path::Path) -> std::process::Output {
    raytri()
        .args(["render", "--scene", "cube", "--width", "24", "--height", "18", "--quiet", "--dump-limit", limit, "--out"])
        .arg(dir.join("cube2.png"))
        .arg("--dump-vectors")
        .arg(vec)
        .output()
        .unwrap()
}
