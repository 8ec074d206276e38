//! The extensions a file uses or requires: which this importer honours, which it may ignore
//! (looks only), and which refuse the file (glTF 2.0 specification, "Specifying Extensions").

use super::buffers::shorten;
use crate::import::ImportError;
use ::gltf::json::Root;

/// Extensions that replace the accessors' data with compressed streams we cannot decode.
pub(in crate::import) fn is_compression(extension: &str) -> bool {
    COMPRESSION.contains(&extension)
}

pub(super) const COMPRESSION: [&str; 3] = [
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

/// Refuses a file that requires an extension this importer does not honour (compressed
/// geometry among them), naming every one, and says whether positions may be quantised.
pub(super) fn check_extensions(root: &Root) -> Result<bool, ImportError> {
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
