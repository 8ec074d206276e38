//! The buffers' bytes: a GLB's BIN chunk, data URIs (base64) or files beside the model, cut to
//! their declared lengths.

use super::range;
use crate::import::ImportError;
use ::gltf::json::Root;
use std::borrow::Cow;

/// Each buffer's bytes, cut to its declared `byteLength` (a GLB's BIN chunk may carry up to three
/// bytes of padding past it). Buffer 0 of a GLB without a `uri` is the BIN chunk; a `uri` that
/// is not a `data:` one names a file in `beside`.
pub(super) fn resolve_buffers<'a>(
    root: &Root,
    bin: Option<&'a [u8]>,
    beside: &[(&str, &'a [u8])],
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
            (Some(uri), _) => match data_uri(uri) {
                Some(decoded) => Cow::Owned(decoded.map_err(|e| ImportError::MissingBuffer {
                    buffer: index,
                    why: format!("cannot be read: {e}"),
                })?),
                None => Cow::Borrowed(
                    beside
                        .iter()
                        .find(|(name, _)| name == uri)
                        .map(|(_, bytes)| *bytes)
                        .ok_or_else(|| ImportError::MissingBuffer {
                            buffer: index,
                            why: format!(
                                "is in a separate file, '{}', that did not come with the model: \
                                 pick or drop both files at once (or export a .glb)",
                                shorten(uri)
                            ),
                        })?,
                ),
            },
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

/// The URIs of the buffers that are files beside the model, each once, in the model's order.
pub(super) fn external_uris(root: &Root) -> Vec<String> {
    let mut uris: Vec<String> = Vec::new();
    for uri in root.buffers.iter().filter_map(|b| b.uri.as_deref()) {
        if !is_data(uri) && !uris.iter().any(|u| u == uri) {
            uris.push(uri.to_owned());
        }
    }
    uris
}

/// The bytes of a `data:` URI, `None` for any other URI (a file beside the model). glTF writers
/// embed buffers as `data:application/octet-stream;base64,...` (or `application/gltf-buffer`).
fn data_uri(uri: &str) -> Option<Result<Vec<u8>, &'static str>> {
    if !is_data(uri) {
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

fn is_data(uri: &str) -> bool {
    uri.get(..5)
        .is_some_and(|scheme| scheme.eq_ignore_ascii_case("data:"))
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
pub(super) fn shorten(text: &str) -> String {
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
