//! glTF 2.0, binary (`.glb`) or JSON (`.gltf`), its buffers embedded or in files beside it, to one
//! world-space mesh.
//!
//! Only the `gltf` crate's JSON schema types are used, not its loader: in 1.4 its validation
//! indexes the accessors with the POSITION number from the file, its GLB reader subtracts the
//! header size from the file's length field, and both panic on hostile bytes. So the container,
//! the buffers and the accessors are read here: every lookup goes through `get` and every byte
//! range is checked, with checked arithmetic, before it is read.

mod accessors;
mod assembly;
mod buffers;
mod container;
mod extensions;
mod nodes;

use super::limits::{MAX_FILES_BESIDE, MAX_INPUT_BYTES, MAX_SKIPPED_MESSAGES};
use super::{Import, ImportError};

use accessors::Context;
use assembly::{assemble, plan_meshes};
use buffers::{external_uris, resolve_buffers};
use container::{first_byte, parse_json, split_glb, starts_like_json};
use extensions::{COMPRESSION, check_extensions};
use nodes::instances;

pub(super) use extensions::is_compression;

/// Reads a `.glb` or a `.gltf` from its bytes and merges every triangle primitive of the scene,
/// placed by its node's world transform, into one mesh. Which format it is comes from the bytes:
/// a GLB starts with the magic `glTF`, a `.gltf` with a JSON object.
///
/// The scene is the default one, else the first, else (a file with no scenes) every node that
/// is nobody's child. Primitives that are not triangle lists are left out and listed in
/// `skipped`.
pub fn load(bytes: &[u8]) -> Result<Import, ImportError> {
    load_with(bytes, &[])
}

/// As `load`, with the files the model's buffers name (`files_beside`) in `beside`, each under
/// its URI as the model writes it; a buffer in a file that is not there is refused with its name.
pub fn load_with(bytes: &[u8], beside: &[(&str, &[u8])]) -> Result<Import, ImportError> {
    let beside_bytes: usize = beside.iter().map(|(_, b)| b.len()).sum();
    if bytes.len().saturating_add(beside_bytes) > MAX_INPUT_BYTES {
        return Err(too_large(
            "bytes in the model and its files",
            bytes.len() as u64 + beside_bytes as u64,
            MAX_INPUT_BYTES as u64,
        ));
    }
    let (root, bin) = read_root(bytes)?;
    counted_uris(&root)?;
    let mut notes = Notes::default();
    let quantized = check_extensions(&root)?;
    let buffers = resolve_buffers(&root, bin, beside)?;
    let context = Context {
        root: &root,
        buffers: &buffers,
        quantized,
        compression_used: root
            .extensions_used
            .iter()
            .find(|e| COMPRESSION.contains(&e.as_str())),
    };
    let instances = instances(&root)?;
    let plans = plan_meshes(&context, &instances, &mut notes)?;
    assemble(&instances, &plans, notes)
}

/// The URIs, as the model writes them, of the files beside it that its buffers are in (none for
/// a `.glb` or a `.gltf` whose buffers are embedded), for the caller to find before `load`.
pub fn files_beside(bytes: &[u8]) -> Result<Vec<String>, ImportError> {
    counted_uris(&read_root(bytes)?.0)
}

/// The files beside the model, refused past `MAX_FILES_BESIDE`.
fn counted_uris(root: &::gltf::json::Root) -> Result<Vec<String>, ImportError> {
    let uris = external_uris(root);
    if uris.len() as u64 > MAX_FILES_BESIDE {
        return Err(too_large(
            "files beside the model that its buffers are in",
            uris.len() as u64,
            MAX_FILES_BESIDE,
        ));
    }
    Ok(uris)
}

/// The glTF's JSON, parsed, and a GLB's binary chunk.
fn read_root(bytes: &[u8]) -> Result<(::gltf::json::Root, Option<&[u8]>), ImportError> {
    if bytes.is_empty() {
        return Err(ImportError::Empty);
    }
    if bytes.len() > MAX_INPUT_BYTES {
        return Err(too_large(
            "bytes in the file",
            bytes.len() as u64,
            MAX_INPUT_BYTES as u64,
        ));
    }
    let (json, bin) = if bytes.starts_with(b"glTF") {
        split_glb(bytes)?
    } else if starts_like_json(bytes) {
        (bytes, None)
    } else if first_byte(bytes) == Some(b'<') {
        // What a server sends instead of the file it does not have, or will not give.
        return Err(ImportError::NotGltf(
            "it is an HTML or XML page (a server's error or sign-in page, perhaps)".into(),
        ));
    } else {
        return Err(ImportError::NotGltf(
            "expected a binary .glb or a .gltf (JSON) file".into(),
        ));
    };
    Ok((parse_json(json)?, bin))
}

/// What did not make it into the mesh, kept short enough to show.
#[derive(Default)]
struct Notes {
    messages: Vec<String>,
    left_out: usize,
    skipped_primitives: usize,
}

impl Notes {
    fn push(&mut self, message: String) {
        if self.messages.len() < MAX_SKIPPED_MESSAGES {
            self.messages.push(message);
        } else {
            self.left_out += 1;
        }
    }

    fn skip_primitive(&mut self, message: String) {
        self.skipped_primitives += 1;
        self.push(message);
    }

    fn into_messages(mut self) -> Vec<String> {
        if self.left_out > 0 {
            self.messages
                .push(format!("... and {} more like these", self.left_out));
        }
        self.messages
    }
}

fn bad_accessor(description: impl Into<String>) -> ImportError {
    ImportError::BadAccessor(description.into())
}

fn missing(description: impl Into<String>) -> ImportError {
    ImportError::IndexOutOfRange(description.into())
}

fn too_large(what: &'static str, count: u64, limit: u64) -> ImportError {
    ImportError::TooLarge { what, count, limit }
}

/// Says where a bad piece is, for errors raised deeper down that only know an accessor.
fn within(label: &str) -> impl Fn(ImportError) -> ImportError + '_ {
    move |error| match error {
        ImportError::BadAccessor(d) => bad_accessor(format!("{label}: {d}")),
        ImportError::IndexOutOfRange(d) => missing(format!("{label}: {d}")),
        other => other,
    }
}

/// `len` bytes from `start`, if they are all there. Written as two `get`s so that no sum can
/// overflow.
fn range(bytes: &[u8], start: u64, len: u64) -> Option<&[u8]> {
    let start = usize::try_from(start).ok()?;
    let len = usize::try_from(len).ok()?;
    bytes.get(start..)?.get(..len)
}

fn u32_at(bytes: &[u8], at: u64) -> Option<u32> {
    Some(u32::from_le_bytes(range(bytes, at, 4)?.try_into().ok()?))
}

fn cut_short(what: impl std::fmt::Display) -> ImportError {
    ImportError::Truncated(format!("the GLB {what}"))
}
