//! The binding to JavaScript, and the only crate that knows wasm-bindgen (like rapier.js over
//! rapier): the running world here; with the `pages` feature (which the element's module goes
//! without) the teaching view's quadtree in `figure` and the benchmark's terrain in `bench`.
//! Errors become `JsError`s with the core's message; bulk data (particle positions,
//! the octree's leaves, the terrain mesh) is read by JavaScript through typed-array views into
//! this module's memory, at the pointers and lengths below. A view is valid until the next call
//! that can allocate or move the data: `step` (particles are re-sorted in place of a spare
//! buffer every few steps) for positions, and the next `load` that rebuilds them for the leaves
//! and the terrain (the leaves are made when the overlay first asks). Memory growth detaches
//! every view, so JavaScript checks `memory.buffer` before each read (web/src/engine/views.ts).

#[cfg(feature = "bench")]
mod bench;
#[cfg(feature = "pages")]
mod figure;

/// The threaded module's one extra export, `initThreadPool(n)` (wasm-bindgen-rayon): starts rayon's
/// pool on `n` Web Workers over this module's shared memory; the engine worker awaits it once,
/// before anything else runs, and every step after it spreads its particles over the pool.
#[cfg(feature = "threads")]
pub use wasm_bindgen_rayon::init_thread_pool;

use glam::Vec3;
use octofield::geometry::Vector;
use octofield::import;
use octofield::world::MeshLibrary;
use octofield::{Mesh, Octree, Scene, World};
use serde::Serialize;
use std::sync::Arc;
use wasm_bindgen::prelude::*;

/// Floats per leaf in `Engine::leaves_ptr`: `min.xyz, size, depth, count, direction.xyz,
/// magnitude`. Keep in sync with `LEAF_STRIDE` in web/src/engine/views.ts, which checks it
/// against `leafStride()` at start-up.
const LEAF_STRIDE: usize = 10;

/// The most leaves the octree overlay is given: past this a tree is too large to draw (and its
/// leaves, 40 bytes each here and as many on the page, are not made at all).
const MAX_OVERLAY_LEAVES: usize = 300_000;

/// The limits the page needs, read from here so that each is written once: the overlay's cap,
/// the importer's file size (checked by the page as a fetched model arrives), the ranges of
/// the panel's controls, and the largest size or scale a scene holds (a model's scale to the
/// scene is kept within it).
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Limits {
    max_overlay_leaves: usize,
    max_import_bytes: usize,
    max_particles: u32,
    max_depth: u8,
    max_name: usize,
    max_extent: f32,
}

/// `Limits` as JSON.
#[wasm_bindgen]
pub fn limits() -> String {
    serde_json::to_string(&Limits {
        max_overlay_leaves: MAX_OVERLAY_LEAVES,
        max_import_bytes: import::limits::MAX_INPUT_BYTES,
        max_particles: octofield::scene::limits::MAX_PARTICLES,
        max_depth: octofield::tree::MAX_DEPTH,
        max_name: octofield::scene::limits::MAX_NAME,
        max_extent: octofield::scene::limits::MAX_EXTENT,
    })
    .expect("limits always serialise")
}

#[wasm_bindgen(js_name = leafStride)]
pub fn leaf_stride() -> usize {
    LEAF_STRIDE
}

/// The default scene (the paper's cloud demo) as JSON.
#[wasm_bindgen(js_name = defaultScene)]
pub fn default_scene() -> String {
    Scene::default().to_json()
}

/// The benchmark scene of the performance targets as JSON.
#[wasm_bindgen(js_name = benchmarkScene)]
pub fn benchmark_scene() -> String {
    Scene::benchmark().to_json()
}

/// The named scenes of the app's preset menu, as JSON `[[name, scene], ...]`.
#[wasm_bindgen(js_name = scenePresets)]
pub fn scene_presets() -> String {
    let presets = [
        ("cloud", Scene::default()),
        ("canyon", Scene::canyon(1)),
        ("squadron", Scene::squadron(1)),
        ("head_on", Scene::head_on()),
    ];
    serde_json::to_string(&presets).expect("scenes always serialise")
}

/// Floats per object in `Engine::poses_ptr`: `position.xyz, rotation.xyzw`.
const POSE_STRIDE: usize = 7;

#[wasm_bindgen(js_name = poseStride)]
pub fn pose_stride() -> usize {
    POSE_STRIDE
}

/// What an import brought in, for the page to place and name the object.
#[derive(Serialize)]
struct Imported {
    name: String,
    triangles: usize,
    skipped: Vec<String>,
    /// Faces that pointed into their closed part and were turned to face out.
    turned: usize,
    /// Triangles of no area, left out (`Mesh::dropped_degenerate`).
    degenerate: usize,
    min: [f32; 3],
    max: [f32; 3],
}

/// What `checkScene` says of a scene it accepts.
#[derive(Serialize)]
struct Checked {
    /// The scene as this version writes it (migrated, every key once), as JSON text.
    scene: String,
    /// What bringing an older scene up to date dropped (`Parsed::dropped`).
    dropped: Vec<String>,
}

/// Parses and validates a scene's text without building it, before anything it names (a
/// model's address) is acted on: `Checked` as JSON, or the error naming the field at fault.
#[wasm_bindgen(js_name = checkScene)]
pub fn check_scene(scene_json: &str) -> Result<String, JsError> {
    let parsed = Scene::parse(scene_json)?;
    let checked = Checked {
        scene: parsed.scene.to_json(),
        dropped: parsed.dropped,
    };
    Ok(serde_json::to_string(&checked).expect("a checked scene always serialises"))
}

/// Whether a model's address may be fetched (http(s), no credentials), before it is: the rule a
/// scene's `mesh.url` is held to.
#[wasm_bindgen(js_name = checkModelUrl)]
pub fn check_model_url(url: &str) -> Result<(), JsError> {
    octofield::scene::check_model_url(url).map_err(|e| match e {
        octofield::SceneError::Field { message, .. } => JsError::new(&message),
        other => other.into(),
    })
}

/// The URIs of the files a glTF's buffers are in, as a JSON array, for the page to find (among
/// the files picked with it, or beside its address) and give to `importModel`.
#[wasm_bindgen(js_name = filesBeside)]
pub fn files_beside(bytes: &[u8]) -> Result<String, JsError> {
    Ok(serde_json::to_string(&import::files_beside(bytes)?).expect("strings always serialise"))
}

/// `beside` cut into the files `importModel` was given.
fn split_files<'a>(
    uris: &'a [String],
    beside: &'a [u8],
    lengths: &[u32],
) -> Result<Vec<(&'a str, &'a [u8])>, JsError> {
    if uris.len() != lengths.len() {
        return Err(JsError::new("each file beside a model needs its length"));
    }
    let mut files = Vec::with_capacity(uris.len());
    let mut rest = beside;
    for (uri, &length) in uris.iter().zip(lengths) {
        let Some((file, after)) = rest.split_at_checked(length as usize) else {
            return Err(JsError::new(
                "the files beside a model are shorter than their lengths",
            ));
        };
        files.push((uri.as_str(), file));
        rest = after;
    }
    Ok(files)
}

/// The imported meshes, by name, for scenes whose objects name them. It outlives engines, so
/// a model can be imported before the scene that uses it is built (a shared link's models are
/// fetched first).
#[wasm_bindgen]
#[derive(Default)]
pub struct Library {
    meshes: Arc<MeshLibrary>,
}

#[wasm_bindgen]
impl Library {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Library {
        Library::default()
    }

    /// Imports a glTF (`.glb` or `.gltf`) and holds its mesh under `name`; returns what came in
    /// as JSON (`name, triangles, skipped, turned, degenerate, min, max`). Nothing changes on
    /// error. The files its buffers name (`filesBeside`) come as `beside`, one after another,
    /// under `uris`, of `lengths` bytes. The mesh is centred on its bounds, so that a model far
    /// from its own origin (a georeferenced one, say) can still be placed anywhere.
    #[wasm_bindgen(js_name = importModel)]
    pub fn import_model(
        &mut self,
        name: &str,
        bytes: &[u8],
        uris: Vec<String>,
        beside: &[u8],
        lengths: &[u32],
    ) -> Result<String, JsError> {
        let files = split_files(&uris, beside, lengths)?;
        let import::Import {
            mesh,
            skipped,
            turned_outward,
            ..
        } = import::load_with(bytes, &files)?;
        let degenerate = mesh.dropped_degenerate();
        let center = mesh.bounds().center();
        let centred = mesh.positions().iter().map(|p| *p - center).collect();
        let mesh = Mesh::new(centred, mesh.indices().to_vec())?;
        let bounds = mesh.bounds();
        let imported = Imported {
            name: name.to_string(),
            triangles: mesh.triangle_count(),
            skipped,
            turned: turned_outward,
            degenerate,
            min: bounds.min.to_array(),
            max: bounds.max.to_array(),
        };
        Arc::make_mut(&mut self.meshes).insert(name, mesh);
        Ok(serde_json::to_string(&imported).expect("an import summary always serialises"))
    }

    /// Lets go of the mesh held under `name` (its model was removed from the scene and from
    /// the history): engines that still share the old library keep it until `useLibrary`.
    #[wasm_bindgen(js_name = removeModel)]
    pub fn remove_model(&mut self, name: &str) {
        Arc::make_mut(&mut self.meshes).remove(name);
    }

    /// How many meshes are held.
    #[wasm_bindgen(js_name = modelCount)]
    pub fn model_count(&self) -> usize {
        self.meshes.len()
    }
}

/// A running world and the buffers JavaScript reads from it.
#[wasm_bindgen]
pub struct Engine {
    world: World,
    /// The terrain tree's leaves for the overlay, made when first asked for (`prepareLeaves`)
    /// and let go when the field is built again.
    leaves: Vec<f32>,
    /// `POSE_STRIDE` floats per body, refreshed by `step` (in place: no allocation).
    poses: Vec<f32>,
}

#[wasm_bindgen]
impl Engine {
    /// Validates and builds a scene, calling `progress(fraction)` while the terrain's octree is
    /// built. Nothing of a bad scene reaches the core.
    #[wasm_bindgen(constructor)]
    pub fn new(
        scene_json: &str,
        progress: &js_sys::Function,
        library: &Library,
    ) -> Result<Engine, JsError> {
        let mut engine = Engine {
            world: Self::build(scene_json, progress, library)?,
            leaves: Vec::new(),
            poses: Vec::new(),
        };
        engine.refresh_poses();
        Ok(engine)
    }

    /// Starts `scene` afresh (a reset).
    pub fn reset(
        &mut self,
        scene_json: &str,
        progress: &js_sys::Function,
        library: &Library,
    ) -> Result<(), JsError> {
        self.world = Self::build(scene_json, progress, library)?;
        self.leaves = Vec::new();
        self.refresh_poses();
        Ok(())
    }

    /// A new world of `scene_json`, as `new` and `reset` both make one.
    fn build(
        scene_json: &str,
        progress: &js_sys::Function,
        library: &Library,
    ) -> Result<World, JsError> {
        let scene = Scene::from_json(scene_json)?;
        Ok(World::from_scene_with(
            &scene,
            library.meshes.clone(),
            &mut reporter(progress),
        )?)
    }

    fn refresh_poses(&mut self) {
        self.poses.clear();
        for body in self.world.bodies() {
            let pose = body.pose();
            self.poses.extend(pose.translation.to_array());
            self.poses.extend(pose.rotation.to_array());
        }
    }

    #[wasm_bindgen(js_name = objectCount)]
    pub fn object_count(&self) -> usize {
        self.world.bodies().len()
    }

    /// The objects in flight, in order, as a JSON array of `[name, index, id]`: `index` is the
    /// object's place in the scene (objects left out leave gaps; picking goes by it), `id` the
    /// body's build (`Body::id`), which says whether the page already has its mesh.
    #[wasm_bindgen(js_name = objectNames)]
    pub fn object_names(&self) -> String {
        let names: Vec<(&str, usize, u64)> = self
            .world
            .bodies()
            .iter()
            .map(|b| (b.name.as_str(), b.index, b.id))
            .collect();
        serde_json::to_string(&names).expect("names always serialise")
    }

    /// The scene's objects left out because their imported mesh is not here, as a JSON array.
    #[wasm_bindgen(js_name = leftOut)]
    pub fn left_out(&self) -> String {
        serde_json::to_string(self.world.left_out()).expect("names always serialise")
    }

    /// Object `i`'s mesh in its own frame, `x y z` per vertex (a copy: built once per load).
    #[wasm_bindgen(js_name = objectPositions)]
    pub fn object_positions(&self, i: usize) -> Vec<f32> {
        self.world.bodies().get(i).map_or_else(Vec::new, |b| {
            b.mesh()
                .positions()
                .iter()
                .flat_map(|p| p.to_array())
                .collect()
        })
    }

    #[wasm_bindgen(js_name = objectIndices)]
    pub fn object_indices(&self, i: usize) -> Vec<u32> {
        self.world.bodies().get(i).map_or_else(Vec::new, |b| {
            b.mesh().indices().iter().flatten().copied().collect()
        })
    }

    /// `poseStride() * objectCount()` floats; valid until the next `step`.
    #[wasm_bindgen(js_name = posesPtr)]
    pub fn poses_ptr(&self) -> *const f32 {
        self.poses.as_ptr()
    }

    /// Moves to a changed scene, rebuilding only what the change needs (`World::update`), and
    /// returns what was rebuilt as JSON (`Rebuilt`). On error the engine is as it was.
    pub fn update(
        &mut self,
        scene_json: &str,
        progress: &js_sys::Function,
        library: &Library,
    ) -> Result<String, JsError> {
        let scene = Scene::from_json(scene_json)?;
        self.world.set_library(library.meshes.clone());
        let rebuilt = self.world.update(&scene, &mut reporter(progress))?;
        if rebuilt.field {
            self.leaves = Vec::new();
        }
        self.refresh_poses();
        Ok(serde_json::to_string(&rebuilt).expect("Rebuilt always serialises"))
    }

    /// Advances `steps` fixed steps.
    pub fn step(&mut self, steps: u32) {
        for _ in 0..steps {
            self.world.step();
        }
        self.refresh_poses();
    }

    #[wasm_bindgen(js_name = sceneJson)]
    pub fn scene_json(&self) -> String {
        self.world.scene().to_json()
    }

    /// The stats panel's numbers (`Stats`) as JSON; measures every particle, so a few times a
    /// second, not every frame.
    #[wasm_bindgen(js_name = statsJson)]
    pub fn stats_json(&self) -> String {
        serde_json::to_string(&self.world.stats()).expect("stats always serialise")
    }

    #[wasm_bindgen(js_name = particleCount)]
    pub fn particle_count(&self) -> usize {
        self.world.particles().len()
    }

    /// `3 * particleCount()` floats, `x y z` per particle; valid until the next `step`.
    #[wasm_bindgen(js_name = positionsPtr)]
    pub fn positions_ptr(&self) -> *const f32 {
        self.world.particles().positions().as_ptr().cast()
    }

    /// Takes its imported meshes from `library` as it is now (after `Library::removeModel`,
    /// so that the removed mesh is let go here too).
    #[wasm_bindgen(js_name = useLibrary)]
    pub fn use_library(&mut self, library: &Library) {
        self.world.set_library(library.meshes.clone());
    }

    /// Makes the terrain tree's leaves for the overlay, unless there are more than
    /// `MAX_OVERLAY_LEAVES` (then nothing is made, and false comes back): the cap is applied
    /// before a leaf is made, not after all of them are.
    #[wasm_bindgen(js_name = prepareLeaves)]
    pub fn prepare_leaves(&mut self) -> bool {
        let tree = self.world.terrain_tree();
        if tree.leaf_count() > MAX_OVERLAY_LEAVES {
            self.leaves = Vec::new();
            return false;
        }
        if self.leaves.is_empty() {
            self.leaves = flatten_leaves(tree);
        }
        true
    }

    /// Leaves made by `prepareLeaves`.
    #[wasm_bindgen(js_name = leafCount)]
    pub fn leaf_count(&self) -> usize {
        self.leaves.len() / LEAF_STRIDE
    }

    /// `leafStride() * leafCount()` floats, see `LEAF_STRIDE`.
    #[wasm_bindgen(js_name = leavesPtr)]
    pub fn leaves_ptr(&self) -> *const f32 {
        self.leaves.as_ptr()
    }

    #[wasm_bindgen(js_name = terrainVertexCount)]
    pub fn terrain_vertex_count(&self) -> usize {
        self.world.terrain_mesh().positions().len()
    }

    /// `3 * terrainVertexCount()` floats.
    #[wasm_bindgen(js_name = terrainPositionsPtr)]
    pub fn terrain_positions_ptr(&self) -> *const f32 {
        self.world.terrain_mesh().positions().as_ptr().cast()
    }

    #[wasm_bindgen(js_name = terrainIndexCount)]
    pub fn terrain_index_count(&self) -> usize {
        3 * self.world.terrain_mesh().triangle_count()
    }

    /// `terrainIndexCount()` vertex indices, three per triangle.
    #[wasm_bindgen(js_name = terrainIndicesPtr)]
    pub fn terrain_indices_ptr(&self) -> *const u32 {
        self.world.terrain_mesh().indices().as_ptr().cast()
    }
}

/// A progress callback for the core from a JavaScript function. A throwing callback only loses
/// progress reports, never the build.
fn reporter(progress: &js_sys::Function) -> impl FnMut(f32) + '_ {
    |fraction| {
        let _ = progress.call1(&JsValue::NULL, &JsValue::from_f64(fraction as f64));
    }
}

fn flatten_leaves(tree: &Octree) -> Vec<f32> {
    let mut out = Vec::with_capacity(tree.leaf_count() * LEAF_STRIDE);
    for leaf in tree.leaves() {
        let Vec3 { x, y, z } = leaf.bounds.min;
        let d = leaf.direction;
        out.extend([
            x,
            y,
            z,
            leaf.bounds.size().axis(0),
            leaf.cell.depth as f32,
            leaf.count as f32,
            d.x,
            d.y,
            d.z,
            leaf.magnitude,
        ]);
    }
    out
}

/// The forces explained, for the app's inspector and memory panel (`pages`): the element's
/// module is built without them, as no docs page shows them.
#[cfg(feature = "pages")]
#[wasm_bindgen]
impl Engine {
    /// Everything that acts at a world point, explained (`World::inspect`), as JSON.
    pub fn inspect(&self, x: f32, y: f32, z: f32) -> Result<String, JsError> {
        let point = Vec3::new(x, y, z);
        if !point.is_finite() {
            return Err(JsError::new(
                "the point to inspect must be three finite numbers",
            ));
        }
        Ok(serde_json::to_string(&self.world.inspect(point))
            .expect("an inspection always serialises"))
    }

    /// What moves object `i` of `objectNames()` now (`World::inspect_body`), as JSON, or `null`.
    #[wasm_bindgen(js_name = inspectBody)]
    pub fn inspect_body(&self, i: usize) -> String {
        serde_json::to_string(&self.world.inspect_body(i)).expect("an inspection always serialises")
    }

    /// Every tree's memory beside the dense grids it stands in for (`World::memory`), as JSON.
    #[wasm_bindgen(js_name = memoryJson)]
    pub fn memory_json(&self) -> String {
        serde_json::to_string(&self.world.memory()).expect("memory figures always serialise")
    }
}
