//! Reading a mesh for the mesh optimisations, by the benchmark's rules.
//!
//! Simplification, strips and the vertex cache all follow the surface from
//! triangle to triangle across shared edges, and they are compared with
//! meshoptimizer on meshes loaded one way (`shared/bench/mesh-optimisation.md`):
//!
//! 1. read the OBJ file with shading's loader ([`Mesh::load_obj`]), whose
//!    errors name the file and the line (a NaN coordinate, an index out of
//!    range, a malformed line, a file that is not UTF-8);
//! 2. weld positions closer than [`WELD_TOLERANCE`] × the bounding-box
//!    diagonal, drop the triangles that then repeat a vertex and the
//!    duplicates of earlier triangles, keep the winding and the triangle
//!    order ([`Mesh::welded`], in shading's mesh module because it is a
//!    mesh operation);
//! 3. refuse a file with no triangle left.
//!
//! The strips file names vertices by their `v` line in the input OBJ, so
//! [`InputMesh::file_vertex`] remembers, for each welded vertex, a `v` line
//! that holds exactly its position.

use glam::Vec3;
use shading::mesh::{Mesh, MeshError, Problem};
use std::collections::HashMap;
use std::path::Path;

/// Positions closer than this fraction of the bounding-box diagonal are one vertex (the bench's rule).
pub const WELD_TOLERANCE: f32 = 1e-6;

/// A mesh loaded by the benchmark's rules, with its name and where its vertices are in the file.
#[derive(Clone, Debug)]
pub struct InputMesh {
    /// The file's stem, e.g. `bunny` for `assets/bunny.obj`: the `mesh=` of the `RESULT` lines.
    pub name: String,
    /// The welded mesh: positions and triangles only, counter-clockwise, in the file's triangle order.
    pub mesh: Mesh,
    /// For each vertex of `mesh`, the 0-based index of a `v` line of the file with exactly its position.
    pub file_vertex: Vec<u32>,
}

/// Loads `path` by the rules of the module doc.
///
/// ```
/// let dir = lighting::output::find_workspace_root(&std::env::current_dir().unwrap()).unwrap();
/// let teapot = realtime::input::load(dir.join("shading/assets/teapot-lowpoly.obj")).unwrap();
/// assert_eq!((teapot.mesh.vertex_count(), teapot.mesh.triangle_count()), (529, 992));
/// ```
pub fn load(path: impl AsRef<Path>) -> Result<InputMesh, MeshError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let raw = Mesh::load_obj(path)?;
    // The loader has read (and checked) the file, so reading it again cannot fail but by a race.
    let text = std::fs::read_to_string(path).map_err(|e| MeshError {
        file: file.clone(),
        line: None,
        problem: Problem::Unreadable(e.to_string()),
    })?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| file.clone());
    from_parts(raw, &text, name, &file)
}

/// [`load`] for OBJ text already in memory; `file` names it in errors.
pub fn from_obj_str(text: &str, name: &str, file: &str) -> Result<InputMesh, MeshError> {
    let raw = Mesh::from_obj_str(text, file)?;
    from_parts(raw, text, name.to_owned(), file)
}

fn from_parts(raw: Mesh, text: &str, name: String, file: &str) -> Result<InputMesh, MeshError> {
    let no_triangles = || MeshError {
        file: file.to_owned(),
        line: None,
        problem: Problem::Malformed("the file has no triangles (an empty mesh)".into()),
    };
    let bounds = raw.bounds().ok_or_else(no_triangles)?;
    let mesh = raw.welded(WELD_TOLERANCE * bounds.diagonal());
    if mesh.triangles.is_empty() {
        return Err(no_triangles());
    }
    let file_vertex = file_vertices(&mesh, text);
    Ok(InputMesh {
        name,
        mesh,
        file_vertex,
    })
}

/// For each vertex of `mesh`, the first `v` line of `text` with exactly its position.
///
/// The OBJ loader numbers vertices in the order faces first use them, not in
/// the order of the `v` lines; positions are parsed the same way by both, so
/// an exact comparison finds the line. (Welding keeps the first position of
/// each group unchanged, so every welded vertex has one.)
fn file_vertices(mesh: &Mesh, text: &str) -> Vec<u32> {
    let mut first_line: HashMap<[u32; 3], u32> = HashMap::new();
    let mut count = 0u32;
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if words.next() != Some("v") {
            continue;
        }
        let xyz: Vec<f32> = words.take(3).filter_map(|w| w.parse().ok()).collect();
        if let [x, y, z] = xyz[..] {
            first_line
                .entry(Vec3::new(x, y, z).to_array().map(f32::to_bits))
                .or_insert(count);
        }
        count += 1;
    }
    mesh.positions
        .iter()
        .map(|p| first_line[&p.to_array().map(f32::to_bits)])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_vertex_of_every_welded_vertex_holds_its_position() {
        let text = "v 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\nv 1 0 0\nf 3 4 1\nf 5 1 4\n";
        let input = from_obj_str(text, "t", "t.obj").unwrap();
        // Vertex 5 is vertex 3 again, so the second face repeats the first in the other winding.
        assert_eq!(input.mesh.triangles.len(), 1);
        let positions: Vec<Vec3> = text
            .lines()
            .map(|l| {
                let v: Vec<f32> = l[2..]
                    .split(' ')
                    .map(|w| w.parse().unwrap_or(0.0))
                    .collect();
                Vec3::new(v[0], v[1], v[2])
            })
            .collect();
        for (k, &line) in input.file_vertex.iter().enumerate() {
            assert_eq!(positions[line as usize], input.mesh.positions[k]);
        }
    }

    #[test]
    fn an_empty_file_is_an_error_that_names_it() {
        let e = from_obj_str("", "empty", "empty.obj").unwrap_err();
        assert!(e.to_string().starts_with("empty.obj: "), "{e}");
        let e = from_obj_str("v 0 0 0\nv 1 0 0\nf 1 2 1\n", "flat", "flat.obj").unwrap_err();
        assert!(e.to_string().contains("no triangles"), "{e}");
    }
}
