//! octofield: collision-free object movement with octree vector fields, after Egbert and
//! Winkler, "Collision Free Object Movement Using Vector Fields".
//!
//! Every object is a triangle mesh (`geometry`) inside a surrounding volume, split as an
//! N-objects octree whose leaves carry repulsive forces (`tree`). Uniform box fields such as
//! gravity and wind (`field`) and the repulsion of every field object move the particles of a
//! `world`, which a `scene` describes completely. The 2D quadtree over a polyline is the same
//! tree, for the paper's teaching figures (`figures`). A model from a file becomes a mesh
//! through `import` (glTF).
//!
//! Plain Rust, for any target: the binding to JavaScript is a crate of its own over this one
//! (`octofield-wasm`, crate/wasm), and wasm-bindgen is nowhere in this crate's dependencies.

pub mod bench;
pub mod field;
pub mod figures;
pub mod geometry;
pub mod import;
mod json;
mod radix;
pub mod rng;
pub mod scene;
pub mod tree;
pub mod world;

pub use field::{FieldKind, UniformField};
pub use geometry::{Aabb, GeometryError, Heightfield, Mesh, Polyline, Pose, Segment, Triangle};
pub use scene::{Parsed, Scene, SceneError};
pub use tree::{
    Cell, Hit, Leaf, LeafInfo, Octree, Quadtree, SurroundingVolume, Tree, TreeError, TreeParams,
};
pub use world::{FieldObject, Stats, World, WorldError};
