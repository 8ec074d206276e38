use crate::{Mesh, Octree, Scene};
use wasm_bindgen::prelude::*;

/// For the in-browser benchmark (web/bench.html): the benchmark scene's terrain mesh, so the
/// octree build can be timed apart from making the mesh.
#[wasm_bindgen]
pub struct BenchTerrain {
    mesh: Mesh,
    scene: Scene,
}

#[wasm_bindgen]
impl BenchTerrain {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<BenchTerrain, JsError> {
        let scene = Scene::benchmark();
        let mesh = scene.terrain.heightfield().mesh()?;
        Ok(BenchTerrain { mesh, scene })
    }

    #[wasm_bindgen(js_name = triangleCount)]
    pub fn triangle_count(&self) -> usize {
        self.mesh.triangle_count()
    }

    /// Builds the octree and returns its leaf count.
    #[wasm_bindgen(js_name = buildTree)]
    pub fn build_tree(&self) -> Result<usize, JsError> {
        Ok(Octree::build(&self.mesh, &self.scene.tree)?.leaf_count())
    }
}
