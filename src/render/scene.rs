//! Scenes: triangles over a checkered ground plane, a point light and a
//! camera, after the thesis' software (Rossant's `raytracing.py`, extended by
//! the thesis with triangles; thesis chapter 3 and Figure 8).
//!
//! - `default`: the thesis' chapter 4 scene — the plane through (0, −0.5, 0)
//!   with normal (0, 1, 0) and one blue triangle V0 (−0.1, 0, 0.2),
//!   V1 (0.4, 0, −0.2), V2 (0.15, 0.4, −0.1), seen from the software's camera
//!   (eye (0, 0.35, −1), screen z = 0 spanning x ∈ [−1, 1] around
//!   (0, 0.25, 0)), lit from (5, 5, −10);
//! - `cube`, `teapot`, `bunny`: the shared meshes, and any OBJ file: the mesh
//!   is scaled to a largest side of 1, set on the plane, and framed by a
//!   camera looking at it from the same side and height as the default one.

use super::obj::{self, Mesh};
use anyhow::{Context, Result};
use glam::Vec3;
use std::path::{Path, PathBuf};

/// How a surface reflects light (the software's parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub color: Vec3,
    /// Weight of the diffuse (Lambert) term.
    pub diffuse: f32,
    /// Weight of the specular (Blinn–Phong) term.
    pub specular: f32,
    /// Fraction of the reflected ray's colour added to this surface's.
    pub reflection: f32,
}

/// The ground: an infinite plane, checkered in squares of 0.5 like the
/// software's (white where ⌊2x⌋ and ⌊2z⌋, truncated toward zero, have the
/// same parity, black elsewhere).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    pub point: Vec3,
    pub normal: Vec3,
    pub colors: [Vec3; 2],
    pub diffuse: f32,
    pub specular: f32,
    pub reflection: f32,
}

impl Plane {
    pub fn material_at(&self, m: Vec3) -> Material {
        let cell = |c: f32| ((c * 2.0) as i64).rem_euclid(2);
        let color = if cell(m.x) == cell(m.z) {
            self.colors[0]
        } else {
            self.colors[1]
        };
        Material {
            color,
            diffuse: self.diffuse,
            specular: self.specular,
            reflection: self.reflection,
        }
    }
}

/// A pinhole camera with a flat screen: the ray of a pixel goes from `eye`
/// through the pixel's centre on the screen rectangle `center ± right ±
/// up·(|right|·height/width)`, so the picture keeps its proportions at any
/// image size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    /// Centre of the screen.
    pub center: Vec3,
    /// From the screen's centre to the middle of its right edge.
    pub right: Vec3,
    /// Unit vector up the screen.
    pub up: Vec3,
}

impl Camera {
    /// A camera at `eye` looking at `target` (y up) with a horizontal field of
    /// view of `hfov_deg` degrees.
    pub fn look_at(eye: Vec3, target: Vec3, hfov_deg: f32) -> Camera {
        let forward = (target - eye).normalize();
        let right = Vec3::Y.cross(forward).normalize();
        let up = forward.cross(right);
        Camera {
            eye,
            center: eye + forward,
            right: right * (hfov_deg.to_radians() * 0.5).tan(),
            up,
        }
    }

    /// Origin and unit direction of the primary ray through pixel (`px`, `py`)
    /// of a `w`×`h` image (row 0 at the top).
    pub fn ray(&self, px: u32, py: u32, w: u32, h: u32) -> (Vec3, Vec3) {
        let sx = (px as f32 + 0.5) / w as f32 * 2.0 - 1.0;
        let sy = 1.0 - (py as f32 + 0.5) / h as f32 * 2.0;
        let half_h = self.right.length() * h as f32 / w as f32;
        let s = self.center + self.right * sx + self.up * (half_h * sy);
        (self.eye, (s - self.eye).normalize())
    }
}

/// Shading parameters of the software.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shading {
    /// Added to every lit point's colour.
    pub ambient: f32,
    /// Blinn–Phong exponent.
    pub specular_k: u32,
    /// Rays per pixel path: the primary ray and up to `depth_max − 1` reflections.
    pub depth_max: u32,
    /// How far along the normal shadow and reflected rays start.
    pub offset: f32,
    pub light_color: Vec3,
}

/// Everything the renderer needs.
#[derive(Clone, Debug)]
pub struct Scene {
    pub name: String,
    pub triangles: Vec<[Vec3; 3]>,
    /// The material of every triangle.
    pub material: Material,
    pub plane: Plane,
    pub light: Vec3,
    pub camera: Camera,
    pub shading: Shading,
}

/// The built-in scenes' names.
pub const BUILTIN: [&str; 4] = ["default", "cube", "teapot", "bunny"];

/// The software's ground, light and shading.
fn ground() -> Plane {
    Plane {
        point: Vec3::new(0.0, -0.5, 0.0),
        normal: Vec3::Y,
        colors: [Vec3::ONE, Vec3::ZERO],
        diffuse: 0.75,
        specular: 0.5,
        reflection: 0.25,
    }
}

const LIGHT: Vec3 = Vec3::new(5.0, 5.0, -10.0);

fn shading() -> Shading {
    Shading {
        ambient: 0.05,
        specular_k: 50,
        depth_max: 5,
        offset: 1e-4,
        light_color: Vec3::ONE,
    }
}

/// The default scene's camera: from the software's side and height
/// (its eye is at (0, 0.35, −1)), stepped back and tilted down so the
/// picture holds the triangle, its shadow behind it and its reflection in
/// front of it.
fn default_camera() -> Camera {
    Camera::look_at(Vec3::new(0.05, 0.5, -2.3), Vec3::new(0.05, -0.36, 0.0), 64.0)
}

/// The thesis' chapter 4 scene.
pub fn default_scene() -> Scene {
    Scene {
        name: "default".into(),
        triangles: vec![[
            Vec3::new(-0.1, 0.0, 0.2),
            Vec3::new(0.4, 0.0, -0.2),
            Vec3::new(0.15, 0.4, -0.1),
        ]],
        material: Material {
            color: Vec3::new(0.0, 0.0, 1.0),
            diffuse: 1.0,
            specular: 1.0,
            reflection: 0.5,
        },
        plane: ground(),
        light: LIGHT,
        camera: default_camera(),
        shading: shading(),
    }
}

/// A mesh scene: the mesh turned by `yaw_deg` about y, scaled to a largest
/// side of 1, centred over the origin and set just above the plane, framed by
/// a camera from the default camera's direction.
pub fn mesh_scene(name: &str, mesh: &Mesh, yaw_deg: f32, color: Vec3) -> Result<Scene> {
    anyhow::ensure!(!mesh.triangles.is_empty(), "{name}: the mesh has no faces");
    let (sin, cos) = yaw_deg.to_radians().sin_cos();
    let turned: Vec<Vec3> = mesh
        .positions
        .iter()
        .map(|p| Vec3::new(cos * p.x + sin * p.z, p.y, -sin * p.x + cos * p.z))
        .collect();
    // Bounds of the vertices the faces use (OBJ files may carry unused ones).
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for t in &mesh.triangles {
        for &i in t {
            lo = lo.min(turned[i as usize]);
            hi = hi.max(turned[i as usize]);
        }
    }
    let size = (hi - lo).max_element();
    anyhow::ensure!(
        size.is_finite(),
        "{name}: the mesh is too large for binary32 arithmetic"
    );
    anyhow::ensure!(size > 0.0, "{name}: the mesh is a single point");
    let scale = 1.0 / size;
    let plane = ground();
    // Lift by 1e-3 so the mesh's bottom does not coincide with the floor.
    let shift = Vec3::new(
        -(lo.x + hi.x) * 0.5 * scale,
        plane.point.y + 1e-3 - lo.y * scale,
        -(lo.z + hi.z) * 0.5 * scale,
    );
    let place = |p: Vec3| p * scale + shift;
    let triangles: Vec<[Vec3; 3]> = mesh
        .triangles
        .iter()
        .map(|t| {
            [
                place(turned[t[0] as usize]),
                place(turned[t[1] as usize]),
                place(turned[t[2] as usize]),
            ]
        })
        .collect();
    let (lo, hi) = (place(lo), place(hi));
    let center = (lo + hi) * 0.5;
    let radius = (hi - lo).length() * 0.5;
    // Fit the bounding sphere in the vertical field of view of a 4:3 image.
    let hfov = 50f32;
    let vhalf = ((hfov.to_radians() * 0.5).tan() * 0.75).atan();
    let dist = radius / vhalf.sin() * 1.02;
    let dir = Vec3::new(0.0, 0.45, -1.0).normalize();
    Ok(Scene {
        name: name.to_string(),
        triangles,
        material: Material {
            color,
            diffuse: 1.0,
            specular: 1.0,
            reflection: 0.25,
        },
        plane,
        light: LIGHT,
        camera: Camera::look_at(center + dir * dist, center, hfov),
        shading: shading(),
    })
}

/// Where the meshes are: `dir` if given, else `$RAYTRI_MESHES`, else the
/// copy shipped in the repository (`data/meshes/`), else
/// `../shared/data/meshes` beside the source tree, else beside the working
/// directory.
pub fn mesh_dir(dir: Option<&Path>) -> PathBuf {
    if let Some(d) = dir {
        return d.to_path_buf();
    }
    if let Some(d) = std::env::var_os("RAYTRI_MESHES") {
        return PathBuf::from(d);
    }
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/meshes");
    if shipped.is_dir() {
        return shipped;
    }
    let beside_source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/meshes");
    if beside_source.is_dir() {
        return beside_source;
    }
    PathBuf::from("../shared/data/meshes")
}

/// A scene by name (`default`, `cube`, `teapot`, `bunny`) or from an OBJ file
/// (any name ending in `.obj`, or naming an existing file).
pub fn load(name: &str, meshes: Option<&Path>) -> Result<Scene> {
    let builtin = |file: &str| -> Result<Mesh> {
        let path = mesh_dir(meshes).join(file);
        obj::load(&path)
            .with_context(|| format!("scene `{name}` needs {file} (give the folder with --meshes or $RAYTRI_MESHES)"))
    };
    match name {
        "default" => Ok(default_scene()),
        "cube" => mesh_scene("cube", &builtin("cube.obj")?, 30.0, Vec3::new(0.1, 0.45, 0.9)),
        "teapot" => mesh_scene("teapot", &builtin("teapot.obj")?, -20.0, Vec3::new(1.0, 0.572, 0.184)),
        "bunny" => mesh_scene("bunny", &builtin("stanford-bunny.obj")?, 0.0, Vec3::new(0.85, 0.8, 0.7)),
        file if file.ends_with(".obj") || Path::new(file).is_file() => {
            let path = Path::new(file);
            let mesh = obj::load(path)?;
            let stem = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| file.into());
            mesh_scene(&stem, &mesh, 0.0, Vec3::new(0.8, 0.8, 0.8))
        }
        other => anyhow::bail!(
            "unknown scene `{other}`: use one of {} or the path of a Wavefront OBJ file",
            BUILTIN.join(", ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shared_meshes_load_with_their_documented_counts() {
        // Counts from data/meshes/README.md.
        let dir = mesh_dir(None);
        for (file, tris, verts) in [
            ("cube.obj", 12, 8),
            ("teapot.obj", 6320, 3644),
            ("stanford-bunny.obj", 69451, 35947),
        ] {
            let m = obj::load(&dir.join(file)).unwrap();
            assert_eq!((m.triangles.len(), m.positions.len()), (tris, verts), "{file}");
        }
    }
}
