//! A small glTF writer for the import tests: fixtures are built in code from a few points and
//! indices, so every expected count and bound can be worked out by hand. It writes only what
//! the tests need, and lets a test edit the JSON before the file is packed, to break it on
//! purpose.

use serde_json::{Value, json};

pub const UNSIGNED_BYTE: u32 = 5121;
pub const UNSIGNED_SHORT: u32 = 5123;
pub const UNSIGNED_INT: u32 = 5125;
pub const FLOAT: u32 = 5126;

pub const LINES: u32 = 1;
pub const TRIANGLES: u32 = 4;

/// A glTF document under construction: one binary buffer and the JSON that points into it.
#[derive(Clone, Default)]
pub struct Gltf {
    pub bin: Vec<u8>,
    pub accessors: Vec<Value>,
    pub views: Vec<Value>,
    pub meshes: Vec<Value>,
    pub nodes: Vec<Value>,
    pub scenes: Vec<Value>,
    pub scene: Option<usize>,
}

impl Gltf {
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends `bytes` at a 4-byte boundary as a new buffer view.
    pub fn view(&mut self, bytes: &[u8]) -> usize {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        self.views.push(json!({
            "buffer": 0,
            "byteOffset": self.bin.len(),
            "byteLength": bytes.len(),
        }));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    pub fn accessor(&mut self, accessor: Value) -> usize {
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    pub fn positions(&mut self, points: &[[f32; 3]]) -> usize {
        let bytes: Vec<u8> = points
            .iter()
            .flatten()
            .flat_map(|c| c.to_le_bytes())
            .collect();
        let view = self.view(&bytes);
        let (min, max) = min_max(points);
        self.accessor(json!({
            "bufferView": view,
            "componentType": FLOAT,
            "count": points.len(),
            "type": "VEC3",
            "min": min,
            "max": max,
        }))
    }

    /// Indices stored as `component` (`UNSIGNED_BYTE`, `UNSIGNED_SHORT` or `UNSIGNED_INT`).
    pub fn indices(&mut self, component: u32, indices: &[u32]) -> usize {
        let bytes: Vec<u8> = match component {
            UNSIGNED_BYTE => indices.iter().map(|&i| i as u8).collect(),
            UNSIGNED_SHORT => indices
                .iter()
                .flat_map(|&i| (i as u16).to_le_bytes())
                .collect(),
            _ => indices.iter().flat_map(|&i| i.to_le_bytes()).collect(),
        };
        let view = self.view(&bytes);
        self.accessor(json!({
            "bufferView": view,
            "componentType": component,
            "count": indices.len(),
            "type": "SCALAR",
        }))
    }

    /// A mesh of the given primitives (see `primitive`), named unless `name` is empty.
    pub fn mesh(&mut self, name: &str, primitives: Vec<Value>) -> usize {
        let mut mesh = json!({ "primitives": primitives });
        if !name.is_empty() {
            mesh["name"] = json!(name);
        }
        self.meshes.push(mesh);
        self.meshes.len() - 1
    }

    pub fn node(&mut self, node: Value) -> usize {
        self.nodes.push(node);
        self.nodes.len() - 1
    }

    pub fn scene(&mut self, nodes: &[usize]) -> usize {
        self.scenes.push(json!({ "nodes": nodes }));
        self.scenes.len() - 1
    }

    /// The JSON of a `.glb`, whose buffer 0 is the BIN chunk.
    pub fn json(&self) -> Value {
        let mut root = json!({
            "asset": { "version": "2.0", "generator": "octofield tests" },
            "buffers": [{ "byteLength": self.bin.len() }],
            "bufferViews": self.views,
            "accessors": self.accessors,
            "meshes": self.meshes,
            "nodes": self.nodes,
            "scenes": self.scenes,
        });
        if let Some(scene) = self.scene {
            root["scene"] = json!(scene);
        }
        root
    }

    pub fn glb(&self) -> Vec<u8> {
        glb(&self.json(), Some(&self.bin))
    }

    /// The same document as a `.gltf`, its buffer embedded as a base64 `data:` URI.
    pub fn gltf(&self) -> Vec<u8> {
        let mut root = self.json();
        root["buffers"][0]["uri"] = json!(format!(
            "data:application/octet-stream;base64,{}",
            base64(&self.bin)
        ));
        serde_json::to_vec_pretty(&root).unwrap()
    }
}

/// A primitive: `POSITION` from accessor `positions`, optional indices, and a mode (TRIANGLES
/// when `None`, as the specification defaults).
pub fn primitive(positions: usize, indices: Option<usize>, mode: Option<u32>) -> Value {
    let mut p = json!({ "attributes": { "POSITION": positions } });
    if let Some(i) = indices {
        p["indices"] = json!(i);
    }
    if let Some(m) = mode {
        p["mode"] = json!(m);
    }
    p
}

fn min_max(points: &[[f32; 3]]) -> ([f32; 3], [f32; 3]) {
    let mut min = [f32::INFINITY; 3];
    let mut max = [f32::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    (min, max)
}

/// The GLB container: a 12-byte header, the JSON chunk padded with spaces and the BIN chunk
/// padded with zeros, each to a multiple of 4 bytes.
pub fn glb(json: &Value, bin: Option<&[u8]>) -> Vec<u8> {
    let mut json = serde_json::to_vec(json).unwrap();
    json.resize(json.len().next_multiple_of(4), b' ');
    let mut chunks = chunk(b"JSON", &json);
    if let Some(bin) = bin {
        let mut bin = bin.to_vec();
        bin.resize(bin.len().next_multiple_of(4), 0);
        chunks.extend(chunk(b"BIN\0", &bin));
    }
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    out.extend((12 + chunks.len() as u32).to_le_bytes());
    out.extend(chunks);
    out
}

fn chunk(kind: &[u8; 4], data: &[u8]) -> Vec<u8> {
    let mut out = (data.len() as u32).to_le_bytes().to_vec();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    out
}

pub fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for group in bytes.chunks(3) {
        let b = [
            group[0],
            *group.get(1).unwrap_or(&0),
            *group.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= group.len() {
                out.push(ALPHABET[(n >> (18 - 6 * k)) as usize & 63] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A closed cube of side 1 centred at the origin: 8 shared corners, 12 triangles, each face
/// counter-clockwise seen from outside. Corner `i` is at (±0.5, ±0.5, ±0.5), with bit 0 of `i`
/// for x, bit 1 for y and bit 2 for z set meaning +0.5.
pub fn unit_cube() -> (Vec<[f32; 3]>, Vec<u32>) {
    let corners = (0..8)
        .map(|i| {
            let c = |bit: u32| if i & (1 << bit) != 0 { 0.5 } else { -0.5 };
            [c(0), c(1), c(2)]
        })
        .collect();
    // Each face as a quad a b c d, counter-clockwise from outside, split along a-c.
    let faces: [[u32; 4]; 6] = [
        [1, 3, 7, 5], // +x
        [0, 4, 6, 2], // -x
        [2, 6, 7, 3], // +y
        [0, 1, 5, 4], // -y
        [4, 5, 7, 6], // +z
        [0, 2, 3, 1], // -z
    ];
    let indices = faces
        .iter()
        .flat_map(|&[a, b, c, d]| [a, b, c, a, c, d])
        .collect();
    (corners, indices)
}
