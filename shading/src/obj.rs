//! Reading Wavefront OBJ files (the bunny, the low-poly teapot) into a [`Mesh`].
//!
//! An OBJ file lists vertices (`v x y z`), optional texture coordinates
//! (`vt u v`) and normals (`vn x y z`), and faces (`f 1 2 3`, or
//! `f 1/1/1 2/2/2 3/3/3`: position / texture coordinate / normal, counted
//! from 1; a negative index counts back from the last one defined). The
//! [`tobj`] crate does the parsing; it is asked to *triangulate* polygons
//! and to build a *single index* per vertex (one `(position, uv, normal)`
//! combination per vertex, as [`Mesh`] wants).
//!
//! `tobj` says *that* a file is wrong but not *where*, and a few bad indices
//! make it panic. So each line is checked first, and a bad one becomes a
//! [`MeshError`] naming the file and the line: a malformed number, a NaN or
//! infinite coordinate, a face index out of range, a face with fewer than
//! three vertices, faces that give normals mixed with faces that do not,
//! a normal of length zero. The normals a file gives are made unit length.
//! Materials (`mtllib`, `usemtl`) are ignored: section 5.2 colours a mesh
//! with one [`lighting::Material`].

use crate::mesh::{Mesh, MeshError, Problem, read_text};
use glam::{Vec2, Vec3};
use std::path::Path;

impl Mesh {
    /// Reads the OBJ file at `path`; errors name the file and line (see [`crate::obj`]).
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// // The crate's assets folder, found at run time in the workspace.
    /// let assets = lighting::output::assets_dir("shading").unwrap();
    /// let teapot = Mesh::load_obj(assets.join("teapot-lowpoly.obj")).unwrap();
    /// assert_eq!(teapot.triangle_count(), 992);
    /// assert!(Mesh::load_obj("no/such/file.obj").unwrap_err().to_string().starts_with("no/such/file.obj: "));
    /// ```
    pub fn load_obj(path: impl AsRef<Path>) -> Result<Mesh, MeshError> {
        let path = path.as_ref();
        let text = read_text(path)?;
        Mesh::from_obj_str(&text, &path.display().to_string())
    }

    /// Parses OBJ text; `name` stands for the file in error messages.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    /// let mesh = Mesh::from_obj_str(quad, "quad.obj").unwrap();
    /// assert_eq!(mesh.triangle_count(), 2); // triangulated
    /// let bad = Mesh::from_obj_str("v 0 0 0\nf 1 2 3\n", "bad.obj").unwrap_err();
    /// assert_eq!(bad.to_string(), "bad.obj:2: vertex index 2 is out of range (OBJ counts from 1; 1 defined before this line)");
    /// ```
    pub fn from_obj_str(text: &str, name: &str) -> Result<Mesh, MeshError> {
        check_lines(text, name)?;
        let options = tobj::LoadOptions {
            triangulate: true,
            single_index: true,
            ignore_points: true,
            ignore_lines: true,
        };
        let (models, _materials) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| MeshError::whole(name, Problem::Malformed(format!("tobj: {e}"))))?;
        let mut mesh = Mesh::default();
        for model in &models {
            mesh.append(&from_tobj(&model.mesh));
        }
        Ok(mesh)
    }
}

/// One `tobj` mesh (single index, triangulated) as a [`Mesh`].
fn from_tobj(m: &tobj::Mesh) -> Mesh {
    let positions: Vec<Vec3> = m
        .positions
        .chunks_exact(3)
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    let n = positions.len();
    // A file's normals need not be unit length: they are made so here, as `Mesh` promises
    // (a zero one was refused by `check_lines`).
    let normals = (m.normals.len() == 3 * n && n > 0).then(|| {
        m.normals
            .chunks_exact(3)
            .map(|p| unit_normal(Vec3::new(p[0], p[1], p[2])).unwrap_or(Vec3::ZERO))
            .collect()
    });
    let uvs = (m.texcoords.len() == 2 * n && n > 0).then(|| {
        m.texcoords
            .chunks_exact(2)
            .map(|p| Vec2::new(p[0], p[1]))
            .collect()
    });
    Mesh {
        positions,
        normals,
        uvs,
        triangles: m
            .indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect(),
    }
}

/// `n` made unit length, scaled by its largest component first so that a
/// finite but huge or tiny normal (whose squared length would overflow or
/// underflow) keeps its direction; `None` for a zero (or non-finite) one.
/// A normal already unit to within rounding is kept bit for bit (a mesh written and read back
/// keeps its normals exactly).
fn unit_normal(n: Vec3) -> Option<Vec3> {
    if (n.length_squared() - 1.0).abs() <= 1e-5 {
        return Some(n);
    }
    (n / n.abs().max_element()).try_normalize()
}

/// How many of each element the file has defined so far, to check face indices against.
#[derive(Default)]
struct Counts {
    positions: usize,
    uvs: usize,
    normals: usize,
}

/// Whether the faces seen so far carry texture coordinates and normals, and where the first one was.
struct FaceLayout {
    has_uv: bool,
    has_normal: bool,
    line: usize,
}

/// Checks every line that `tobj` would act on, so that a bad one is reported with its number.
fn check_lines(text: &str, name: &str) -> Result<(), MeshError> {
    let mut counts = Counts::default();
    let mut layout: Option<FaceLayout> = None;
    for (k, line) in text.lines().enumerate() {
        let number = k + 1;
        let err = |problem| MeshError::at(name, number, problem);
        let mut words = line.split_whitespace();
        let Some(keyword) = words.next() else {
            continue;
        };
        let rest: Vec<&str> = words.collect();
        match keyword {
            "v" => {
                let values = numbers(&rest, "a vertex `v x y z`").map_err(err)?;
                match values.len() {
                    3 | 6 => {}
                    4 if values[3] != 0.0 => {}
                    4 => return Err(err(Problem::Malformed("a vertex's w is zero".into()))),
                    found => {
                        return Err(err(Problem::Malformed(format!(
                            "a vertex `v x y z` needs 3 coordinates (or 4 with w, 6 with a colour), found {found}"
                        ))));
                    }
                }
                counts.positions += 1;
            }
            "vt" => {
                let values = numbers(&rest, "a texture coordinate `vt u v`").map_err(err)?;
                if !(2..=3).contains(&values.len()) {
                    return Err(err(Problem::Malformed(format!(
                        "a texture coordinate `vt u v` needs 2 numbers, found {}",
                        values.len()
                    ))));
                }
                counts.uvs += 1;
            }
            "vn" => {
                let values = numbers(&rest, "a normal `vn x y z`").map_err(err)?;
                if values.len() != 3 {
                    return Err(err(Problem::Malformed(format!(
                        "a normal `vn x y z` needs 3 numbers, found {}",
                        values.len()
                    ))));
                }
                // Normals are made unit length when read; one of length zero has no direction.
                if unit_normal(Vec3::new(values[0], values[1], values[2])).is_none() {
                    return Err(err(Problem::Malformed(
                        "a normal `vn x y z` of length zero has no direction".into(),
                    )));
                }
                counts.normals += 1;
            }
            "f" | "l" | "p" => {
                let least = match keyword {
                    "f" => 3,
                    "l" => 2,
                    _ => 1,
                };
                if rest.len() < least {
                    return Err(err(Problem::Malformed(format!(
                        "`{keyword}` needs at least {least} vertices, found {}",
                        rest.len()
                    ))));
                }
                for reference in &rest {
                    let (has_uv, has_normal) = check_reference(reference, &counts).map_err(err)?;
                    if keyword != "f" {
                        continue;
                    }
                    match &layout {
                        None => {
                            layout = Some(FaceLayout {
                                has_uv,
                                has_normal,
                                line: number,
                            })
                        }
                        Some(first) if (first.has_uv, first.has_normal) != (has_uv, has_normal) => {
                            return Err(err(Problem::Malformed(format!(
                                "face vertex `{reference}` does not give the same attributes \
                                 (texture coordinate, normal) as the first face, line {}",
                                first.line
                            ))));
                        }
                        Some(_) => {}
                    }
                }
            }
            "usemtl" if rest.is_empty() => {
                return Err(err(Problem::Malformed("`usemtl` needs a name".into())));
            }
            _ => {}
        }
    }
    Ok(())
}

/// Parses every word as a finite number; `what` names the line's kind for the message.
fn numbers(words: &[&str], what: &str) -> Result<Vec<f32>, Problem> {
    words
        .iter()
        .map(|w| {
            let x: f32 = w
                .parse()
                .map_err(|_| Problem::Malformed(format!("`{w}` in {what} is not a number")))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(Problem::NotFinite)
            }
        })
        .collect()
}

/// Checks one face vertex `v`, `v/vt`, `v//vn` or `v/vt/vn`; returns whether it has `vt` and `vn`.
fn check_reference(reference: &str, counts: &Counts) -> Result<(bool, bool), Problem> {
    let parts: Vec<&str> = reference.split('/').collect();
    if parts.len() > 3 || parts[0].is_empty() {
        return Err(Problem::Malformed(format!(
            "`{reference}` is not a face vertex `v`, `v/vt`, `v//vn` or `v/vt/vn`"
        )));
    }
    let kinds = [
        ("vertex", counts.positions),
        ("texture coordinate", counts.uvs),
        ("normal", counts.normals),
    ];
    for (part, (element, count)) in parts.iter().zip(kinds) {
        if part.is_empty() {
            continue;
        }
        let index: i64 = part.parse().map_err(|_| {
            Problem::Malformed(format!(
                "`{part}` in face vertex `{reference}` is not an index"
            ))
        })?;
        let in_range = match index {
            1.. => index as u64 <= count as u64,
            ..0 => index.unsigned_abs() <= count as u64,
            0 => false,
        };
        if !in_range {
            return Err(Problem::IndexOutOfRange {
                element,
                index,
                count,
            });
        }
    }
    let has = |i: usize| parts.get(i).is_some_and(|p| !p.is_empty());
    Ok((has(1), has(2)))
}
