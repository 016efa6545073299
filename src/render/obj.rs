//! A Wavefront OBJ loader for triangle meshes.
//!
//! Reads `v x y z [w]` and `f` records; a face is any number (≥ 3) of
//! vertex references `v`, `v/vt`, `v//vn` or `v/vt/vn`, 1-based, or negative
//! (relative: `-1` is the last vertex defined so far); faces of more than three
//! vertices are triangulated as fans (v0 v1 v2, v0 v2 v3, …). `vt`/`vn`
//! references are checked against the records read so far and otherwise
//! ignored (the renderer shades with face normals). `#` starts a comment,
//! `\r\n` line ends are accepted, other records (`o`, `g`, `s`, `usemtl`,
//! `mtllib`, `l`, `p`, `vp`, …) are skipped.
//!
//! Malformed input is an [`ObjError`] naming the line; the loader never
//! panics, whatever the bytes.

use glam::Vec3;
use std::fmt;

/// A triangle mesh: vertex positions and triangles as indices into them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
}

/// A malformed OBJ line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ObjError {
    /// 1-based line number.
    pub line: usize,
    pub message: String,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ObjError {}

fn shown(s: &str) -> String {
    if s.chars().count() <= 24 {
        s.to_string()
    } else {
        s.chars().take(24).chain(std::iter::once('…')).collect()
    }
}

/// Resolve a 1-based or negative OBJ index against `count` records read so far.
fn resolve(text: &str, count: usize, what: &str) -> Result<usize, String> {
    let i: i64 = text
        .parse()
        .map_err(|_| format!("{what} index \"{}\" is not an integer", shown(text)))?;
    let n = count as i64;
    let k = if i > 0 {
        i - 1
    } else if i < 0 {
        n + i
    } else {
        return Err(format!("{what} index 0 (OBJ indices start at 1)"));
    };
    if k < 0 || k >= n {
        return Err(format!("{what} index {i} out of range: {count} {what}s defined so far"));
    }
    Ok(k as usize)
}

/// Parse an OBJ file's bytes into a triangle mesh.
pub fn parse(bytes: &[u8]) -> Result<Mesh, ObjError> {
    let mut mesh = Mesh::default();
    let (mut texcoords, mut normals) = (0usize, 0usize);
    for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = i + 1;
        let err = |message: String| ObjError { line, message };
        let text = std::str::from_utf8(raw).map_err(|_| err("not valid UTF-8".into()))?;
        let text = text.split('#').next().unwrap_or("");
        let mut fields = text.split_ascii_whitespace();
        let Some(keyword) = fields.next() else { continue };
        match keyword {
            "v" => {
                let mut c = [0f32; 3];
                for (k, name) in ["x", "y", "z"].iter().enumerate() {
                    let f = fields
                        .next()
                        .ok_or_else(|| err(format!("vertex needs x y z, {name} is missing")))?;
                    let x: f32 = f
                        .parse()
                        .map_err(|_| err(format!("vertex {name} \"{}\" is not a number", shown(f))))?;
                    if !x.is_finite() {
                        return Err(err(format!("vertex {name} \"{}\" is not finite", shown(f))));
                    }
                    c[k] = x;
                }
                // An optional w (and, in some exporters, r g b colours) follows; ignored.
                mesh.positions.push(Vec3::from_array(c));
            }
            "vt" => texcoords += 1,
            "vn" => normals += 1,
            "f" => {
                let mut corners = Vec::new();
                for r in fields {
                    let mut parts = r.split('/');
                    let v = parts.next().unwrap_or("");
                    let vi = resolve(v, mesh.positions.len(), "vertex").map_err(err)?;
                    if let Some(vt) = parts.next() {
                        if !vt.is_empty() {
                            resolve(vt, texcoords, "texture coordinate").map_err(err)?;
                        }
                    }
                    if let Some(vn) = parts.next() {
                        if !vn.is_empty() {
                            resolve(vn, normals, "normal").map_err(err)?;
                        }
                    }
                    if parts.next().is_some() {
                        return Err(err(format!("face vertex \"{}\" has more than v/vt/vn", shown(r))));
                    }
                    corners.push(vi as u32);
                }
                if corners.len() < 3 {
                    return Err(err(format!("face needs at least 3 vertices, found {}", corners.len())));
                }
                for k in 1..corners.len() - 1 {
                    mesh.triangles.push([corners[0], corners[k], corners[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok(mesh)
}

/// Read and parse an OBJ file.
pub fn load(path: &std::path::Path) -> anyhow::Result<Mesh> {
    use anyhow::Context;
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    parse(&bytes).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::FileFailurePersistence;

    #[test]
    fn reads_a_quad_with_all_face_syntaxes_crlf_and_comments() {
        let text = "# a unit square\r\nv 0 0 0\r\nv 1 0 0 1.0\r\nv 1 1 0\r\nv 0 1 0 # top left\r\n\
                    vt 0 0\r\nvn 0 0 1\r\ng square\r\ns off\r\nf 1/1/1 2//1 3/1 4\r\n";
        let m = parse(text.as_bytes()).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.positions[3], Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn negative_indices_are_relative_to_the_vertices_so_far() {
        let m = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n").unwrap();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 3, 2]]);
    }

    #[test]
    fn polygons_become_fans() {
        let m = parse(b"v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n").unwrap();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
    }

    fn err(text: &str) -> ObjError {
        parse(text.as_bytes()).expect_err("should be rejected")
    }

    #[test]
    fn errors_name_the_line() {
        let e = err("v 0 0 0\nv 1 0\n");
        assert_eq!(e.line, 2);
        assert!(e.message.contains("z is missing"), "{e}");
        assert!(err("v 0 0 x\n").message.contains("not a number"));
        assert!(err("v 0 0 inf\n").message.contains("not finite"));
        assert!(err("v 0 0 nan\n").message.contains("not finite"));
        let e = err("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n");
        assert_eq!(e.line, 5);
        assert!(e.message.contains("out of range"), "{e}");
        assert!(err("v 0 0 0\nf 0 1 1\n").message.contains("index 0"));
        assert!(err("v 0 0 0\nf -2 1 1\n").message.contains("out of range"));
        assert!(err("v 0 0 0\nf 1 1\n").message.contains("at least 3"));
        assert!(err("v 0 0 0\nf 1 a 1\n").message.contains("not an integer"));
        assert!(err("v 0 0 0\nf 1/1 1 1\n")
            .message
            .contains("texture coordinate index 1 out of range"));
        assert!(err("v 0 0 0\nvn 0 0 1\nf 1//2 1 1\n")
            .message
            .contains("normal index 2 out of range"));
        assert!(err("v 0 0 0\nf 1/// 1 1\n").message.contains("more than v/vt/vn"));
        assert!(err("v 0 0 0\nf 99999999999999999999 1 1\n")
            .message
            .contains("not an integer"));
        assert_eq!(parse(b"v 0 0 0\n\xff\n").unwrap_err().line, 2);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 3000, failure_persistence: Some(Box::new(FileFailurePersistence::Direct("testbench/proptest-regressions/obj.txt"))), ..ProptestConfig::default() })]

        #[test]
        fn never_panics_on_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let _ = parse(&bytes).map_err(|e| e.to_string());
        }

        /// OBJ-shaped garbage: records with random fields.
        #[test]
        fn never_panics_on_obj_like_lines(lines in proptest::collection::vec(
            ("(v|vt|vn|f|g|#|)", proptest::collection::vec("(-?[0-9]{1,3}(/-?[0-9]{0,3}){0,3}|[0-9.e+-]{1,8}|\\PC{0,4})", 0..6)),
            0..30))
        {
            let text: String = lines.iter().map(|(k, f)| format!("{k} {}\n", f.join(" "))).collect();
            match parse(text.as_bytes()) {
                Ok(m) => {
                    for t in &m.triangles {
                        for &i in t { prop_assert!((i as usize) < m.positions.len()); }
                    }
                }
                Err(e) => prop_assert!(e.line >= 1 && e.line <= lines.len()),
            }
        }
    }
}
