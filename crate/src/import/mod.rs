//! Bringing an existing model in. The paper allows "inputting an existing external object" which
//! "is converted into a triangular mesh" (section 3); this module does that conversion for glTF
//! 2.0, the format browsers and modelling tools exchange, and nothing else about the model
//! (materials, textures, animation) matters to a field.
//!
//! The bytes come from a user's file in the browser, so they are hostile until checked: every
//! count and offset is checked against the data it points into before anything is read, and
//! every size is bounded (`limits`) before anything big is allocated. A panic or a failed
//! allocation inside WebAssembly kills the module, so neither may depend on the file.

mod gltf;

pub use self::gltf::{files_beside, load, load_with};

use crate::geometry::{GeometryError, Mesh};
use thiserror::Error;

/// Bounds that keep an import within what a browser tab can hold. Each is checked before the
/// memory it guards is allocated.
pub mod limits {
    /// The whole file, `.glb` or `.gltf`.
    pub const MAX_INPUT_BYTES: usize = 200 * 1024 * 1024;
    /// Triangles in the merged mesh, every use of a mesh by a node counted.
    pub const MAX_TRIANGLES: u64 = 4_000_000;
    /// Vertices in the merged mesh: three a triangle, enough for unindexed data.
    pub const MAX_VERTICES: u64 = 3 * MAX_TRIANGLES;
    /// Mesh primitives read, every use counted, so that a few bytes of JSON that reuse one mesh
    /// from many nodes cannot make the loop itself endless.
    pub const MAX_PRIMITIVE_USES: u64 = 1_000_000;
    /// JSON objects and arrays. Parsed, each can become a record of a few hundred bytes, many
    /// times its size in the file (`{},` is three bytes), so they are counted first.
    pub const MAX_JSON_CONTAINERS: u64 = 500_000;
    /// JSON numbers, strings, booleans and nulls; some (`min`, `max`) parse to 32 bytes each.
    pub const MAX_JSON_SCALARS: u64 = 4_000_000;
    /// Files beside a model that its buffers are in: each is one more fetch for a model at an
    /// address, so that a few bytes of JSON cannot send the page after thousands.
    pub const MAX_FILES_BESIDE: u64 = 64;
    /// Messages kept in `Import::skipped`; past this one more says how many were left out.
    pub const MAX_SKIPPED_MESSAGES: usize = 100;
}

/// A model turned into one world-space mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Import {
    pub mesh: Mesh,
    /// Triangle primitives merged into `mesh`, each use by a node counted.
    pub primitives: usize,
    /// What was left out and why, one line each, for the user to read.
    pub skipped: Vec<String>,
    /// Closed parts that were wound inside out, turned to face out (`Mesh::turn_outward`).
    pub turned_outward: usize,
}

/// Why a model could not be imported, by what a caller may do about it: the file is not glTF,
/// was cut short, has broken JSON, breaks the rules of its accessors or refers to what it does
/// not have, needs an extension or a buffer this importer cannot have, holds nothing to import,
/// too much, or numbers that are not finite. The messages are shown to the user as they are,
/// and name the part of the file at fault.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ImportError {
    #[error("the file is empty")]
    Empty,
    /// Not glTF 2.0 at all: another format, other JSON, or glTF of another version.
    #[error("this is not a glTF 2.0 file: {0}")]
    NotGltf(String),
    #[error("the file is cut short ({0}); was the download or copy incomplete?")]
    Truncated(String),
    /// The JSON is not JSON, or not what glTF's schema says.
    #[error("the glTF file's JSON is not valid: {0}")]
    BadJson(String),
    /// An accessor (or its buffer view) of the wrong type, size or layout for what it holds.
    #[error("the model's geometry data is malformed: {0}")]
    BadAccessor(String),
    /// A reference to a node, mesh, accessor, buffer view or vertex that is not there.
    #[error("the model refers to something it does not have: {0}")]
    IndexOutOfRange(String),
    /// `extensionsRequired` names extensions this importer cannot honour; the glTF
    /// specification says such a file must not be loaded.
    #[error("{}", unsupported_message(names))]
    UnsupportedExtension { names: Vec<String> },
    #[error("buffer {buffer} {why}")]
    MissingBuffer { buffer: usize, why: String },
    /// The node hierarchy is not a tree (a node used twice, a cycle).
    #[error("the model's nodes do not form a tree: {0}")]
    BadNodes(String),
    #[error("the model has no triangles to import{}", skipped_note(*.skipped))]
    NoTriangles { skipped: usize },
    #[error("the model is too large: {count} {what}, more than the limit of {limit}")]
    TooLarge {
        what: &'static str,
        count: u64,
        limit: u64,
    },
    #[error("the model holds a number that is not finite: {0}")]
    NonFinite(String),
    #[error("the imported mesh was refused: {0}")]
    Geometry(GeometryError),
}

impl From<GeometryError> for ImportError {
    fn from(error: GeometryError) -> Self {
        match error {
            GeometryError::NonFinite { vertex } => {
                Self::NonFinite(format!("vertex {vertex} of the merged mesh"))
            }
            other => Self::Geometry(other),
        }
    }
}

fn unsupported_message(names: &[String]) -> String {
    let list = names
        .iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ");
    let (noun, it) = if names.len() == 1 {
        ("extension", "it")
    } else {
        ("extensions", "them")
    };
    let hint = if names.iter().any(|n| gltf::is_compression(n)) {
        ": export it again without mesh compression"
    } else {
        ""
    };
    format!("the model requires the {noun} {list}, and this importer does not support {it}{hint}")
}

fn skipped_note(skipped: usize) -> String {
    match skipped {
        0 => String::new(),
        1 => " (its one primitive of another kind was skipped)".into(),
        n => format!(" ({n} primitives of other kinds were skipped)"),
    }
}
