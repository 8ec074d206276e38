//! glTF 2.0, binary (`.glb`) or JSON (`.gltf`) with embedded buffers, to one world-space mesh.
//!
//! Only the `gltf` crate's JSON schema types are used, not its loader: in 1.4 its validation
//! indexes the accessors with the POSITION number from the file, its GLB reader subtracts the
//! header size from the file's length field, and both panic on hostile bytes. So the container,
//! the buffers and the accessors are read here: every lookup goes through `get` and every byte
//! range is checked, with checked arithmetic, before it is read.

use super::limits::{
    MAX_INPUT_BYTES, MAX_JSON_CONTAINERS, MAX_JSON_SCALARS, MAX_PRIMITIVE_USES,
    MAX_SKIPPED_MESSAGES, MAX_TRIANGLES, MAX_VERTICES,
};
use super::{Import, ImportError};
use crate::geometry::Mesh;
use ::gltf::json::accessor::{ComponentType, Type};
use ::gltf::json::mesh::{Mode, Semantic};
use ::gltf::json::validation::Checked;
use ::gltf::json::{self, Root};
use glam::{Mat4, Quat, Vec3, Vec4};
use serde::Deserialize;
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::borrow::Cow;

/// Extensions that replace the accessors' data with compressed streams we cannot decode.
pub(super) fn is_compression(extension: &str) -> bool {
    COMPRESSION.contains(&extension)
}

const COMPRESSION: [&str; 3] = [
    "KHR_draco_mesh_compression",
    "EXT_meshopt_compression",
    "KHR_meshopt_compression",
];

/// Lets positions be stored as (normalised) integers; read here like any other component type.
const QUANTIZATION: &str = "KHR_mesh_quantization";

/// Required extensions that change only how a model looks, never its shape, so ignoring them
/// loses nothing a field needs. Any other required extension refuses the file, as the glTF
/// specification says of an extension a loader does not support.
/// Unsupported required extensions named in a message, at most.
const MAX_NAMED_EXTENSIONS: usize = 8;

const LOOKS_ONLY: [&str; 5] = [
    "KHR_materials_",
    "KHR_texture_",
    "EXT_texture_",
    "MSFT_texture_",
    "KHR_lights_",
];

/// Reads a `.glb` or a `.gltf` from its bytes and merges every triangle primitive of the scene,
/// placed by its node's world transform, into one mesh. Which format it is comes from the bytes:
/// a GLB starts with the magic `glTF`, a `.gltf` with a JSON object.
///
/// The scene is the default one, else the first, else (a file with no scenes) every node that
/// is nobody's child. Primitives that are not triangle lists are left out and listed in
/// `skipped`.
pub fn load(bytes: &[u8]) -> Result<Import, ImportError> {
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
    let root = parse_json(json)?;
    let mut notes = Notes::default();
    let quantized = check_extensions(&root)?;
    let buffers = resolve_buffers(&root, bin)?;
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

/// The GLB container (glTF 2.0 specification, "Binary glTF Layout"): a 12-byte header of magic,
/// version and total length, then chunks of length, type and data. The first chunk is the JSON,
/// an optional `BIN` chunk after it is buffer 0, and chunks of other types are to be ignored.
fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), ImportError> {
    let (Some(version), Some(length)) = (u32_at(bytes, 4), u32_at(bytes, 8)) else {
        return Err(cut_short("has an incomplete 12-byte header"));
    };
    if version != 2 {
        return Err(ImportError::NotGltf(format!(
            "it is a GLB of version {version}"
        )));
    }
    let file = range(bytes, 0, u64::from(length)).ok_or_else(|| {
        cut_short(format_args!(
            "header says {length} bytes, but there are {}",
            bytes.len()
        ))
    })?;
    let mut json = None;
    let mut bin = None;
    let mut at: u64 = 12;
    while at < file.len() as u64 {
        let (Some(chunk_length), Some(kind)) = (u32_at(file, at), range(file, at + 4, 4)) else {
            return Err(cut_short(format_args!(
                "has an incomplete chunk header at byte {at}"
            )));
        };
        let data = range(file, at + 8, u64::from(chunk_length)).ok_or_else(|| {
            cut_short(format_args!(
                "has a chunk of {chunk_length} bytes at byte {at} that runs past its end"
            ))
        })?;
        match kind {
            b"JSON" if json.is_none() => json = Some(data),
            _ if json.is_none() => {
                return Err(ImportError::NotGltf(
                    "the first chunk of the GLB is not its JSON".into(),
                ));
            }
            b"BIN\0" if bin.is_none() => bin = Some(data),
            _ => {}
        }
        at += 8 + u64::from(chunk_length);
    }
    let json = json.ok_or_else(|| cut_short("has no JSON chunk"))?;
    Ok((json, bin))
}

const BOM: &[u8] = b"\xEF\xBB\xBF";

/// The first byte that is not white space (nor a byte-order mark).
fn first_byte(bytes: &[u8]) -> Option<u8> {
    let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
    bytes.iter().copied().find(|b| !b.is_ascii_whitespace())
}

fn starts_like_json(bytes: &[u8]) -> bool {
    first_byte(bytes) == Some(b'{')
}

/// Some writers pad the JSON chunk with zeros rather than spaces, and a `.gltf` saved by an
/// editor may start with a byte-order mark; neither is JSON.
fn trim_json(mut json: &[u8]) -> &[u8] {
    json = json.strip_prefix(BOM).unwrap_or(json);
    while let [rest @ .., last] = json {
        if *last == 0 || last.is_ascii_whitespace() {
            json = rest;
        } else {
            break;
        }
    }
    json
}

/// Just enough of the root to tell a glTF 2.0 file from other JSON and from glTF 1.0, whose
/// schema would otherwise fail to parse with a message about some field deep inside. The asset
/// is read as any JSON and looked at here, so that its messages are in words, not serde's.
#[derive(Deserialize)]
struct Head {
    asset: Option<serde_json::Value>,
}

fn parse_json(json: &[u8]) -> Result<Root, ImportError> {
    let json = trim_json(json);
    let not_json = |e: serde_json::Error| ImportError::BadJson(crate::json::plain(&e.to_string()));
    census(json)?;
    let head: Head = serde_json::from_slice(json).map_err(not_json)?;
    let asset = head
        .asset
        .ok_or_else(|| ImportError::NotGltf("its JSON has no `asset`".into()))?;
    let version = match asset.get("version") {
        Some(serde_json::Value::String(version)) => version.clone(),
        Some(_) => return Err(ImportError::BadJson("`asset.version` is not text".into())),
        None if asset.is_object() => {
            return Err(ImportError::BadJson("`asset` has no `version`".into()));
        }
        None => return Err(ImportError::BadJson("`asset` is not an object".into())),
    };
    if !version.starts_with("2.") {
        return Err(ImportError::NotGltf(format!(
            "it says glTF version {}",
            shorten(&version)
        )));
    }
    serde_json::from_slice(json).map_err(not_json)
}

/// Counts the JSON's values without keeping any, so that a file whose parsed form would not fit
/// in memory is refused before it is parsed.
fn census(json: &[u8]) -> Result<(), ImportError> {
    let mut counts = Census::default();
    let mut deserializer = serde_json::Deserializer::from_slice(json);
    let counted = Count(&mut counts)
        .deserialize(&mut deserializer)
        .and_then(|()| deserializer.end());
    if let Some(error) = counts.over {
        return Err(error);
    }
    counted.map_err(|e| ImportError::BadJson(crate::json::plain(&e.to_string())))
}

#[derive(Default)]
struct Census {
    containers: u64,
    scalars: u64,
    over: Option<ImportError>,
}

impl Census {
    fn container<E: de::Error>(&mut self) -> Result<(), E> {
        self.containers += 1;
        if self.containers > MAX_JSON_CONTAINERS {
            return Err(self.stop(too_large(
                "objects and arrays in the JSON",
                self.containers,
                MAX_JSON_CONTAINERS,
            )));
        }
        Ok(())
    }

    fn scalar<E: de::Error>(&mut self) -> Result<(), E> {
        self.scalars += 1;
        if self.scalars > MAX_JSON_SCALARS {
            return Err(self.stop(too_large(
                "values in the JSON",
                self.scalars,
                MAX_JSON_SCALARS,
            )));
        }
        Ok(())
    }

    fn stop<E: de::Error>(&mut self, error: ImportError) -> E {
        self.over = Some(error);
        E::custom("too large")
    }
}

/// Visits one JSON value and everything inside it. serde_json's own nesting limit (128) bounds
/// the recursion.
struct Count<'c>(&'c mut Census);

impl<'de> DeserializeSeed<'de> for Count<'_> {
    type Value = ();

    fn deserialize<D: de::Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Count<'_> {
    type Value = ();

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_bool<E: de::Error>(self, _: bool) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_i64<E: de::Error>(self, _: i64) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_u64<E: de::Error>(self, _: u64) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_f64<E: de::Error>(self, _: f64) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_str<E: de::Error>(self, _: &str) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_unit<E: de::Error>(self) -> Result<(), E> {
        self.0.scalar()
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        self.0.container()?;
        while seq.next_element_seed(Count(&mut *self.0))?.is_some() {}
        Ok(())
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        self.0.container()?;
        while map.next_key::<IgnoredAny>()?.is_some() {
            map.next_value_seed(Count(&mut *self.0))?;
        }
        Ok(())
    }
}

/// Refuses a file that requires an extension this importer does not honour (compressed
/// geometry among them), naming every one, and says whether positions may be quantised.
fn check_extensions(root: &Root) -> Result<bool, ImportError> {
    let unsupported: Vec<String> = root
        .extensions_required
        .iter()
        .filter(|extension| {
            *extension != QUANTIZATION
                && !LOOKS_ONLY
                    .iter()
                    .any(|prefix| extension.starts_with(prefix))
        })
        .take(MAX_NAMED_EXTENSIONS)
        .map(|extension| shorten(extension))
        .collect();
    if !unsupported.is_empty() {
        return Err(ImportError::UnsupportedExtension { names: unsupported });
    }
    Ok(root
        .extensions_used
        .iter()
        .chain(&root.extensions_required)
        .any(|e| e == QUANTIZATION))
}

/// Each buffer's bytes, cut to its declared `byteLength` (a GLB's BIN chunk may carry up to three
/// bytes of padding past it). Buffer 0 of a GLB without a `uri` is the BIN chunk.
fn resolve_buffers<'a>(
    root: &Root,
    bin: Option<&'a [u8]>,
) -> Result<Vec<Cow<'a, [u8]>>, ImportError> {
    let mut buffers = Vec::with_capacity(root.buffers.len());
    for (index, buffer) in root.buffers.iter().enumerate() {
        let data = match (&buffer.uri, bin) {
            (None, Some(bin)) if index == 0 => Cow::Borrowed(bin),
            (None, _) => {
                return Err(ImportError::MissingBuffer {
                    buffer: index,
                    why: "has no uri, and no GLB binary chunk stands for it".into(),
                });
            }
            (Some(uri), _) => Cow::Owned(
                data_uri(uri)
                    .ok_or_else(|| ImportError::MissingBuffer {
                        buffer: index,
                        why: format!(
                            "is stored in a separate file, '{}': buffers must be embedded \
                             (export a .glb, or a .gltf with embedded buffers)",
                            shorten(uri)
                        ),
                    })?
                    .map_err(|e| ImportError::MissingBuffer {
                        buffer: index,
                        why: format!("cannot be read: {e}"),
                    })?,
            ),
        };
        let declared = buffer.byte_length.0;
        if (data.len() as u64) < declared {
            return Err(ImportError::Truncated(format!(
                "buffer {index} declares {declared} bytes but holds {}",
                data.len()
            )));
        }
        let data = match data {
            Cow::Borrowed(bytes) => Cow::Borrowed(range(bytes, 0, declared).unwrap_or(bytes)),
            Cow::Owned(mut bytes) => {
                bytes.truncate(usize::try_from(declared).unwrap_or(usize::MAX));
                Cow::Owned(bytes)
            }
        };
        buffers.push(data);
    }
    Ok(buffers)
}

/// The bytes of a `data:` URI, `None` for any other URI (a file beside the model). glTF writers
/// embed buffers as `data:application/octet-stream;base64,...` (or `application/gltf-buffer`).
fn data_uri(uri: &str) -> Option<Result<Vec<u8>, &'static str>> {
    let scheme = uri.get(..5)?;
    if !scheme.eq_ignore_ascii_case("data:") {
        return None;
    }
    let rest = uri.get(5..)?;
    Some(match rest.split_once(',') {
        Some((media, data)) if media.ends_with(";base64") => {
            decode_base64(data).ok_or("its data: URI is not valid base64")
        }
        _ => Err("its data: URI is not base64 encoded"),
    })
}

/// Standard base64 (RFC 4648, the URL-safe letters accepted too), padding optional.
fn decode_base64(text: &str) -> Option<Vec<u8>> {
    let body = text.trim_end_matches('=');
    if text.len() - body.len() > 2 || body.len() % 4 == 1 {
        return None;
    }
    let mut out = Vec::with_capacity(body.len() / 4 * 3 + 2);
    let (mut bits, mut held) = (0u32, 0u32);
    for c in body.bytes() {
        let sextet = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        };
        bits = (bits << 6) | u32::from(sextet);
        held += 6;
        if held >= 8 {
            held -= 8;
            out.push((bits >> held) as u8);
            bits &= (1 << held) - 1;
        }
    }
    Some(out)
}

/// A file-supplied string for a message, cut to a readable length.
fn shorten(text: &str) -> String {
    const KEEP: usize = 60;
    if text.chars().count() > KEEP {
        text.chars()
            .take(KEEP)
            .chain(std::iter::once('…'))
            .collect()
    } else {
        text.to_owned()
    }
}

/// One use of a mesh by a node.
struct Instance {
    mesh: usize,
    world_from_local: Mat4,
}

/// Walks the scene's node trees with an explicit stack (a hostile file may nest nodes a million
/// deep), composing transforms on the way down. A node met twice means the hierarchy is not a
/// tree, as the specification requires; refusing it also stops cycles and the exponential
/// blow-up of a node shared down a chain.
fn instances(root: &Root) -> Result<Vec<Instance>, ImportError> {
    let scene_roots: Vec<usize> = match root.scene {
        Some(scene) => root
            .scenes
            .get(scene.value())
            .ok_or_else(|| missing(format!("the default scene {scene} does not exist")))?
            .nodes
            .iter()
            .map(|n| n.value())
            .collect(),
        None => match root.scenes.first() {
            Some(scene) => scene.nodes.iter().map(|n| n.value()).collect(),
            None => {
                let mut is_child = vec![false; root.nodes.len()];
                for child in root.nodes.iter().flat_map(|n| n.children.iter().flatten()) {
                    if let Some(flag) = is_child.get_mut(child.value()) {
                        *flag = true;
                    }
                }
                (0..root.nodes.len())
                    .filter(|&n| is_child.get(n) == Some(&false))
                    .collect()
            }
        },
    };
    let mut seen = vec![false; root.nodes.len()];
    let mut stack: Vec<(usize, Mat4)> = scene_roots
        .into_iter()
        .rev()
        .map(|n| (n, Mat4::IDENTITY))
        .collect();
    let mut instances = Vec::new();
    while let Some((index, world_from_parent)) = stack.pop() {
        let (Some(node), Some(seen)) = (root.nodes.get(index), seen.get_mut(index)) else {
            return Err(missing(format!("node {index} does not exist")));
        };
        if *seen {
            return Err(ImportError::BadNodes(format!(
                "node {index} appears twice in the scene"
            )));
        }
        *seen = true;
        let world_from_local = world_from_parent * local_transform(node, index)?;
        if let Some(mesh) = node.mesh {
            if root.meshes.get(mesh.value()).is_none() {
                return Err(missing(format!(
                    "node {index} refers to mesh {mesh}, which does not exist"
                )));
            }
            instances.push(Instance {
                mesh: mesh.value(),
                world_from_local,
            });
        }
        for child in node.children.iter().flatten().rev() {
            stack.push((child.value(), world_from_local));
        }
    }
    Ok(instances)
}

/// The node's `parent_from_node` transform: its `matrix` (column-major, as glam stores it), else
/// translation * rotation * scale. The rotation is normalised here, since exporters round it.
fn local_transform(node: &json::Node, index: usize) -> Result<Mat4, ImportError> {
    let bad = || ImportError::NonFinite(format!("the transform of node {index}"));
    let transform = match node.matrix {
        Some(columns) => Mat4::from_cols_array(&columns),
        None => {
            let rotation = node.rotation.map_or(Vec4::W, |q| Vec4::from_array(q.0));
            let length = rotation.length();
            if !(length.is_finite() && length > 0.0) {
                return Err(bad());
            }
            Mat4::from_scale_rotation_translation(
                node.scale.map_or(Vec3::ONE, Vec3::from_array),
                Quat::from_vec4(rotation / length),
                node.translation.map_or(Vec3::ZERO, Vec3::from_array),
            )
        }
    };
    if transform.is_finite() {
        Ok(transform)
    } else {
        Err(bad())
    }
}

/// What the checks of `plan_meshes` need besides the node tree.
struct Context<'a> {
    root: &'a Root,
    buffers: &'a [Cow<'a, [u8]>],
    quantized: bool,
    /// A compression extension named in `extensionsUsed`: its primitives may carry accessors
    /// without data, only a fallback that this file does not have.
    compression_used: Option<&'a String>,
}

/// How one component is stored.
#[derive(Clone, Copy)]
struct Format {
    component: ComponentType,
    /// Components an element: 3 for positions, 1 for indices.
    width: usize,
    normalized: bool,
}

impl Format {
    fn size(&self) -> usize {
        self.width * self.component.size()
    }
}

/// An accessor's (or a sparse part's) elements, checked to lie inside their buffer view and
/// buffer: `bytes` runs from the first element's first byte to the last element's last.
#[derive(Clone, Copy)]
struct Elements<'a> {
    bytes: &'a [u8],
    stride: usize,
    count: usize,
    format: Format,
}

impl<'a> Elements<'a> {
    fn element(&self, i: usize) -> Option<&'a [u8]> {
        let start = i.checked_mul(self.stride)?;
        self.bytes.get(start..)?.get(..self.format.size())
    }

    fn component(&self, element: &[u8], k: usize) -> Option<f32> {
        let size = self.format.component.size();
        let bytes = element.get(k.checked_mul(size)?..)?;
        let normalized = self.format.normalized;
        Some(match self.format.component {
            ComponentType::F32 => f32::from_le_bytes(bytes.get(..4)?.try_into().ok()?),
            ComponentType::U8 => scaled(f32::from(*bytes.first()?), 255.0, normalized),
            ComponentType::I8 => scaled(f32::from(*bytes.first()? as i8), 127.0, normalized),
            ComponentType::U16 => scaled(
                f32::from(u16::from_le_bytes(bytes.get(..2)?.try_into().ok()?)),
                65535.0,
                normalized,
            ),
            ComponentType::I16 => scaled(
                f32::from(i16::from_le_bytes(bytes.get(..2)?.try_into().ok()?)),
                32767.0,
                normalized,
            ),
            ComponentType::U32 => u32::from_le_bytes(bytes.get(..4)?.try_into().ok()?) as f32,
        })
    }

    fn vec3(&self, i: usize) -> Option<Vec3> {
        let element = self.element(i)?;
        Some(Vec3::new(
            self.component(element, 0)?,
            self.component(element, 1)?,
            self.component(element, 2)?,
        ))
    }

    fn index(&self, i: usize) -> Option<u32> {
        let element = self.element(i)?;
        Some(match self.format.component {
            ComponentType::U8 => u32::from(*element.first()?),
            ComponentType::U16 => u32::from(u16::from_le_bytes(element.get(..2)?.try_into().ok()?)),
            ComponentType::U32 => u32::from_le_bytes(element.get(..4)?.try_into().ok()?),
            _ => return None,
        })
    }
}

/// A normalised integer's value: signed ones map to [-1, 1] (the most negative clamps to -1).
fn scaled(value: f32, max: f32, normalized: bool) -> f32 {
    if normalized {
        (value / max).max(-1.0)
    } else {
        value
    }
}

/// An accessor ready to read: dense elements (or none, meaning zeros, as the specification says
/// of an accessor without a buffer view), then sparse substitutions.
struct Data<'a> {
    count: usize,
    dense: Option<Elements<'a>>,
    sparse: Option<(Elements<'a>, Elements<'a>)>,
}

impl<'a> Data<'a> {
    /// Appends the `count` elements to `out`, each read by `read`.
    fn read_into<T: Copy>(
        &self,
        zero: T,
        read: impl Fn(&Elements<'a>, usize) -> Option<T>,
        out: &mut Vec<T>,
    ) -> Option<()> {
        let base = out.len();
        match &self.dense {
            Some(elements) => {
                for i in 0..self.count {
                    out.push(read(elements, i)?);
                }
            }
            None => out.extend(std::iter::repeat_n(zero, self.count)),
        }
        if let Some((indices, values)) = &self.sparse {
            for j in 0..indices.count {
                let at = usize::try_from(indices.index(j)?).ok()?;
                let slot = out.get_mut(base.checked_add(at)?)?;
                *slot = read(values, j)?;
            }
        }
        Some(())
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Role {
    Positions,
    Indices,
}

fn component_name(component: ComponentType) -> &'static str {
    match component {
        ComponentType::I8 => "BYTE",
        ComponentType::U8 => "UNSIGNED_BYTE",
        ComponentType::I16 => "SHORT",
        ComponentType::U16 => "UNSIGNED_SHORT",
        ComponentType::U32 => "UNSIGNED_INT",
        ComponentType::F32 => "FLOAT",
    }
}

fn type_name(kind: Type) -> &'static str {
    match kind {
        Type::Scalar => "SCALAR",
        Type::Vec2 => "VEC2",
        Type::Vec3 => "VEC3",
        Type::Vec4 => "VEC4",
        Type::Mat2 => "MAT2",
        Type::Mat3 => "MAT3",
        Type::Mat4 => "MAT4",
    }
}

/// Checks accessor `index` for its role and against its buffer view and buffer, reading nothing.
fn accessor<'a>(context: &Context<'a>, index: usize, role: Role) -> Result<Data<'a>, ImportError> {
    let root = context.root;
    let accessor = root
        .accessors
        .get(index)
        .ok_or_else(|| missing(format!("accessor {index} does not exist")))?;
    let (Checked::Valid(component), Checked::Valid(kind)) =
        (accessor.component_type, accessor.type_)
    else {
        return Err(bad_accessor(format!(
            "accessor {index} has an unknown componentType or type"
        )));
    };
    let component = component.0;
    let fits = match role {
        Role::Positions => {
            kind == Type::Vec3
                && (component == ComponentType::F32
                    || context.quantized && component != ComponentType::U32)
        }
        Role::Indices => {
            kind == Type::Scalar
                && !accessor.normalized
                && matches!(
                    component,
                    ComponentType::U8 | ComponentType::U16 | ComponentType::U32
                )
        }
    };
    if !fits {
        let expected = match role {
            Role::Positions if context.quantized => "positions must be VEC3 (not UNSIGNED_INT)",
            Role::Positions => "positions must be VEC3 of FLOAT",
            Role::Indices => {
                "indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"
            }
        };
        return Err(bad_accessor(format!(
            "accessor {index} holds {} of {}, but {expected}",
            type_name(kind),
            component_name(component)
        )));
    }
    let format = Format {
        component,
        width: kind.multiplicity(),
        normalized: accessor.normalized,
    };
    let count = usize::try_from(accessor.count.0).map_err(|_| {
        bad_accessor(format!(
            "accessor {index} claims {} elements",
            accessor.count.0
        ))
    })?;
    let what = format!("accessor {index}");
    let dense = match accessor.buffer_view {
        Some(view) => Some(elements(
            context,
            view.value(),
            accessor.byte_offset.map_or(0, |o| o.0),
            count,
            format,
            true,
            &what,
        )?),
        None => {
            if let Some(extension) = context.compression_used {
                return Err(ImportError::UnsupportedExtension {
                    names: vec![extension.clone()],
                });
            }
            None
        }
    };
    let sparse = match &accessor.sparse {
        None => None,
        Some(sparse) => {
            let n = usize::try_from(sparse.count.0)
                .ok()
                .filter(|&n| n <= count)
                .ok_or_else(|| {
                    bad_accessor(format!(
                        "accessor {index} has {} sparse values for {count} elements",
                        sparse.count.0
                    ))
                })?;
            let Checked::Valid(index_component) = sparse.indices.component_type else {
                return Err(bad_accessor(format!(
                    "the sparse indices of accessor {index} have an unknown componentType"
                )));
            };
            let index_format = Format {
                component: index_component.0,
                width: 1,
                normalized: false,
            };
            let indices = elements(
                context,
                sparse.indices.buffer_view.value(),
                sparse.indices.byte_offset.0,
                n,
                index_format,
                false,
                &format!("the sparse indices of accessor {index}"),
            )?;
            let values = elements(
                context,
                sparse.values.buffer_view.value(),
                sparse.values.byte_offset.0,
                n,
                format,
                false,
                &format!("the sparse values of accessor {index}"),
            )?;
            Some((indices, values))
        }
    };
    Ok(Data {
        count,
        dense,
        sparse,
    })
}

/// `count` elements of `format` from `offset` in buffer view `view`, checked to lie inside the
/// view and the view inside its buffer. Sparse parts are tightly packed whatever the view's
/// `byteStride` says, hence `strided`.
fn elements<'a>(
    context: &Context<'a>,
    view: usize,
    offset: u64,
    count: usize,
    format: Format,
    strided: bool,
    what: &str,
) -> Result<Elements<'a>, ImportError> {
    let buffer_view = context.root.buffer_views.get(view).ok_or_else(|| {
        missing(format!(
            "{what} refers to buffer view {view}, which does not exist"
        ))
    })?;
    let buffer_index = buffer_view.buffer.value();
    let buffer = context.buffers.get(buffer_index).ok_or_else(|| {
        missing(format!(
            "buffer view {view} refers to buffer {buffer_index}, which does not exist"
        ))
    })?;
    let view_start = buffer_view.byte_offset.map_or(0, |o| o.0);
    let view_length = buffer_view.byte_length.0;
    let view_bytes = range(buffer, view_start, view_length).ok_or_else(|| {
        bad_accessor(format!(
            "buffer view {view} ({view_length} bytes from byte {view_start}) runs past the end \
             of buffer {buffer_index} ({} bytes)",
            buffer.len()
        ))
    })?;
    let size = format.size();
    let stride = match buffer_view.byte_stride {
        Some(stride) if strided => stride.0,
        _ => size,
    };
    if stride < size {
        return Err(bad_accessor(format!(
            "buffer view {view} has a byteStride of {stride}, less than the {size} bytes of an \
             element of {what}"
        )));
    }
    let span = match count.checked_sub(1) {
        None => Some(0),
        Some(last) => last.checked_mul(stride).and_then(|n| n.checked_add(size)),
    };
    let bytes = span
        .and_then(|span| range(view_bytes, offset, span as u64))
        .ok_or_else(|| {
            bad_accessor(format!(
                "{what} ({count} elements of {size} bytes from byte {offset}) runs past the end \
                 of buffer view {view} ({} bytes)",
                view_bytes.len()
            ))
        })?;
    Ok(Elements {
        bytes,
        stride,
        count,
        format,
    })
}

/// A triangle primitive of a mesh, checked and counted but not yet read. Skipped primitives
/// have none.
struct Plan<'a> {
    label: String,
    positions: Data<'a>,
    indices: Option<Data<'a>>,
    triangles: usize,
}

fn mode_name(mode: Mode) -> &'static str {
    match mode {
        Mode::Points => "POINTS",
        Mode::Lines => "LINES",
        Mode::LineLoop => "LINE_LOOP",
        Mode::LineStrip => "LINE_STRIP",
        Mode::Triangles => "TRIANGLES",
        Mode::TriangleStrip => "TRIANGLE_STRIP",
        Mode::TriangleFan => "TRIANGLE_FAN",
    }
}

/// Checks every primitive of every mesh the scene uses, once per mesh however many nodes use it.
fn plan_meshes<'a>(
    context: &Context<'a>,
    instances: &[Instance],
    notes: &mut Notes,
) -> Result<Vec<Option<Vec<Option<Plan<'a>>>>>, ImportError> {
    let meshes = &context.root.meshes;
    let mut plans: Vec<Option<Vec<Option<Plan>>>> = meshes.iter().map(|_| None).collect();
    for instance in instances {
        let (Some(slot), Some(mesh)) = (plans.get_mut(instance.mesh), meshes.get(instance.mesh))
        else {
            continue;
        };
        if slot.is_some() {
            continue;
        }
        let mesh_label = match mesh.name.as_deref() {
            Some(name) if !name.is_empty() => format!("mesh '{}'", shorten(name)),
            _ => format!("mesh {}", instance.mesh),
        };
        let mut mesh_plans = Vec::with_capacity(mesh.primitives.len());
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let label = format!("{mesh_label} primitive {p}");
            let plan = match primitive.mode {
                Checked::Valid(Mode::Triangles) => {
                    plan_triangles(context, primitive, label, notes)?
                }
                Checked::Valid(mode) => {
                    notes.skip_primitive(format!("{label}: mode {} skipped", mode_name(mode)));
                    None
                }
                Checked::Invalid => {
                    notes.skip_primitive(format!("{label}: unknown mode skipped"));
                    None
                }
            };
            mesh_plans.push(plan);
        }
        *slot = Some(mesh_plans);
    }
    Ok(plans)
}

fn plan_triangles<'a>(
    context: &Context<'a>,
    primitive: &json::mesh::Primitive,
    label: String,
    notes: &mut Notes,
) -> Result<Option<Plan<'a>>, ImportError> {
    let Some(position) = primitive
        .attributes
        .get(&Checked::Valid(Semantic::Positions))
    else {
        notes.skip_primitive(format!("{label}: no POSITION attribute, skipped"));
        return Ok(None);
    };
    let positions = accessor(context, position.value(), Role::Positions).map_err(within(&label))?;
    let indices = primitive
        .indices
        .map(|i| accessor(context, i.value(), Role::Indices))
        .transpose()
        .map_err(within(&label))?;
    let corners = indices.as_ref().map_or(positions.count, |i| i.count);
    if corners % 3 != 0 {
        return Err(bad_accessor(format!(
            "{label}: {corners} {} is not a whole number of triangles",
            if indices.is_some() {
                "indices"
            } else {
                "vertices"
            }
        )));
    }
    Ok(Some(Plan {
        label,
        positions,
        indices,
        triangles: corners / 3,
    }))
}

/// Counts what the scene will make, refuses it past the limits, and only then allocates and
/// reads. Indices are checked against their own primitive's vertices: once merged, an index past
/// them would silently point into the next primitive.
fn assemble(
    instances: &[Instance],
    plans: &[Option<Vec<Option<Plan>>>],
    notes: Notes,
) -> Result<Import, ImportError> {
    let plans_of = |instance: &Instance| {
        plans
            .get(instance.mesh)
            .and_then(Option::as_deref)
            .unwrap_or(&[])
    };
    let uses = instances
        .iter()
        .map(|i| plans_of(i).len() as u64)
        .fold(0u64, u64::saturating_add);
    if uses > MAX_PRIMITIVE_USES {
        return Err(too_large(
            "mesh primitives (each use by a node counted)",
            uses,
            MAX_PRIMITIVE_USES,
        ));
    }
    let (mut triangle_total, mut vertex_total) = (0u64, 0u64);
    for plan in instances.iter().flat_map(plans_of).flatten() {
        triangle_total = triangle_total.saturating_add(plan.triangles as u64);
        vertex_total = vertex_total.saturating_add(plan.positions.count as u64);
    }
    if triangle_total == 0 {
        return Err(ImportError::NoTriangles {
            skipped: notes.skipped_primitives,
        });
    }
    if triangle_total > MAX_TRIANGLES {
        return Err(too_large("triangles", triangle_total, MAX_TRIANGLES));
    }
    if vertex_total > MAX_VERTICES {
        return Err(too_large("vertices", vertex_total, MAX_VERTICES));
    }
    // Both totals are below the limits, so they fit in usize and in u32.
    let mut positions = Vec::with_capacity(vertex_total as usize);
    let mut triangles = Vec::with_capacity(triangle_total as usize);
    let mut corners = Vec::new();
    let mut primitives = 0;
    for instance in instances {
        let world_from_local = instance.world_from_local;
        // A mirroring transform turns counter-clockwise faces clockwise; swapping two corners
        // keeps the normals outward.
        let mirrored = world_from_local.determinant() < 0.0;
        for plan in plans_of(instance).iter().flatten() {
            let Plan {
                label,
                positions: data,
                indices,
                ..
            } = plan;
            let unreadable = || bad_accessor(format!("{label}: its data could not be read"));
            let base = positions.len();
            data.read_into(Vec3::ZERO, Elements::vec3, &mut positions)
                .ok_or_else(unreadable)?;
            for p in positions.iter_mut().skip(base) {
                *p = (world_from_local * p.extend(1.0)).truncate();
            }
            corners.clear();
            match indices {
                Some(indices) => {
                    indices
                        .read_into(0, Elements::index, &mut corners)
                        .ok_or_else(unreadable)?;
                    if let Some(&index) = corners.iter().find(|&&i| i as usize >= data.count) {
                        return Err(missing(format!(
                            "{label}: index {index} is past its {} vertices",
                            data.count
                        )));
                    }
                }
                None => corners.extend(0..data.count as u32),
            }
            let base = base as u32;
            for corner in corners.chunks_exact(3) {
                if let [a, b, c] = *corner {
                    let (a, b, c) = (base + a, base + b, base + c);
                    triangles.push(if mirrored { [a, c, b] } else { [a, b, c] });
                }
            }
            primitives += 1;
        }
    }
    Ok(Import {
        mesh: Mesh::new(positions, triangles)?,
        primitives,
        skipped: notes.into_messages(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_decodes_the_rfc_4648_vectors() {
        for (text, bytes) in [
            ("", ""),
            ("Zg==", "f"),
            ("Zm8=", "fo"),
            ("Zm9v", "foo"),
            ("Zm9vYg", "foob"),
            ("Zm9vYmFy", "foobar"),
        ] {
            assert_eq!(decode_base64(text).as_deref(), Some(bytes.as_bytes()));
        }
        for bad in ["Z", "Zm9vY", "Zg===", "Zm 9v", "Zm9v\n"] {
            assert_eq!(decode_base64(bad), None, "{bad}");
        }
    }
}
