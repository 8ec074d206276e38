use glam::Vec3;
use octofield::tree::{Allowance, Lists};
use octofield::{Mesh, Octree, Scene, World};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// For the in-browser benchmark (web/bench.html): the benchmark scene's terrain mesh, so the
/// octree build can be timed apart from making the mesh, its tree, and the points the native
/// `leaf_at` benchmark looks up (the benchmark world's particles as emitted).
#[wasm_bindgen]
pub struct BenchTerrain {
    mesh: Mesh,
    scene: Scene,
    tree: Octree,
    points: Vec<Vec3>,
}

/// The figures of the benchmark tree that are not times (`BenchTerrain::figures`).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Figures {
    /// All the tree keeps, and of it what it keeps of its leaves' pieces: only their counts,
    /// since the terrain's heightfield answers the guard (`Octree::without_piece_lists`).
    tree_bytes: usize,
    piece_index_bytes: usize,
    direction_error_degrees: f32,
}

#[wasm_bindgen]
impl BenchTerrain {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<BenchTerrain, JsError> {
        let scene = Scene::benchmark();
        let world = World::from_scene(&scene)?;
        Ok(BenchTerrain {
            mesh: world.terrain_mesh().clone(),
            tree: world.terrain_tree().clone(),
            points: world.particles().positions().to_vec(),
            scene,
        })
    }

    #[wasm_bindgen(js_name = triangleCount)]
    pub fn triangle_count(&self) -> usize {
        self.mesh.triangle_count()
    }

    /// The mesh's vertices, `x y z` each, and its triangles' vertex indices: for the BVH that
    /// the benchmark builds beside the octree.
    pub fn positions(&self) -> Vec<f32> {
        self.mesh
            .positions()
            .iter()
            .flat_map(|p| p.to_array())
            .collect()
    }

    pub fn indices(&self) -> Vec<u32> {
        self.mesh.indices().iter().flatten().copied().collect()
    }

    /// Builds the octree as the world builds a terrain's (its leaves' counts, no lists) and
    /// returns its leaf count.
    #[wasm_bindgen(js_name = buildTree)]
    pub fn build_tree(&self) -> Result<usize, JsError> {
        let counts = Lists::CountsOnly;
        let tree = Octree::build_within(
            &self.mesh,
            &self.scene.tree,
            Allowance::MAX,
            counts,
            &mut |_| {},
        )?;
        Ok(tree.leaf_count())
    }

    /// Looks up every point's leaf, as the native `leaf_at` benchmark; returns how many were
    /// inside the volume, so that the work cannot be left out.
    #[wasm_bindgen(js_name = leafAtAll)]
    pub fn leaf_at_all(&self) -> usize {
        self.points
            .iter()
            .filter(|p| self.tree.leaf_at(**p).is_some())
            .count()
    }

    /// `Figures` as JSON.
    pub fn figures(&self) -> String {
        serde_json::to_string(&Figures {
            tree_bytes: self.tree.memory_bytes(),
            piece_index_bytes: self.tree.piece_index_bytes(),
            direction_error_degrees: octofield::geometry::worst_direction_error_degrees(100_000, 5),
        })
        .expect("figures always serialise")
    }
}
