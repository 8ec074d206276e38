use octofield::bench::{Bench, Work};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// For the in-browser benchmark (web/bench.html): the core's benchmark work (`octofield::bench`),
/// the same blocks the native side times, and the terrain's mesh for the BVH built beside the
/// octree.
#[wasm_bindgen]
pub struct BenchTerrain {
    bench: Bench,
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
        Ok(BenchTerrain {
            bench: Bench::new()?,
        })
    }

    /// The mesh's vertices, `x y z` each, and its triangles' vertex indices: for the BVH that
    /// the benchmark builds beside the octree.
    pub fn positions(&self) -> Vec<f32> {
        let positions = self.bench.mesh().positions().iter();
        positions.flat_map(|p| p.to_array()).collect()
    }

    pub fn indices(&self) -> Vec<u32> {
        self.bench
            .mesh()
            .indices()
            .iter()
            .flatten()
            .copied()
            .collect()
    }

    /// Builds the octree as the world builds a terrain's and returns its leaf count.
    #[wasm_bindgen(js_name = buildTree)]
    pub fn build_tree(&self) -> usize {
        self.bench.build()
    }

    /// The milliseconds of each piece of one block of the work named `work` (`Work::named`),
    /// by the clock `now` (`() => performance.now()`).
    pub fn time(&self, work: &str, now: &js_sys::Function) -> Result<Vec<f64>, JsError> {
        let work = Work::named(work).ok_or_else(|| JsError::new(&format!("no work {work:?}")))?;
        let mut now = || {
            let t = now.call0(&JsValue::NULL).ok().and_then(|t| t.as_f64());
            t.unwrap_or(f64::NAN)
        };
        Ok(self.bench.time(work, &mut now))
    }

    /// `Figures` as JSON.
    pub fn figures(&self) -> String {
        let tree = self.bench.tree();
        serde_json::to_string(&Figures {
            tree_bytes: tree.memory_bytes(),
            piece_index_bytes: tree.piece_index_bytes(),
            direction_error_degrees: octofield::geometry::worst_direction_error_degrees(100_000, 5),
        })
        .expect("figures always serialise")
    }
}
