//! Geometry the rest of the crate is built on: vectors over dimension, boxes, the object
//! primitives (triangles and segments) with their exact box-overlap tests, meshes and polylines.

mod aabb;
mod heightfield;
mod intersect;
mod mesh;
mod outward;
mod polyline;
mod pose;
mod primitive;
mod sweep;
mod vector;

pub use aabb::Aabb;
pub use heightfield::{Clearance, Heightfield};
pub use intersect::{mesh_contains, meshes_intersect, ray_hits, triangles_intersect};
pub use mesh::{GeometryError, Mesh};
pub use polyline::Polyline;
pub use pose::Pose;
pub use primitive::{Primitive, Segment, Triangle};
pub use sweep::{Entry, segment_enters};
pub(crate) use vector::truncate;
pub use vector::{Vector, worst_direction_error_degrees};
