//! The file around the JSON: a GLB's header and chunks, or a `.gltf`'s text; the JSON read
//! with its size counted first (`census`), so that no hostile file makes the parser allocate
//! without bound.

use super::buffers::shorten;
use super::{cut_short, range, too_large, u32_at};
use crate::import::ImportError;
use crate::import::limits::{MAX_JSON_CONTAINERS, MAX_JSON_SCALARS};
use ::gltf::json::Root;
use serde::Deserialize;
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};

/// The GLB container (glTF 2.0 specification, "Binary glTF Layout"): a 12-byte header of magic,
/// version and total length, then chunks of length, type and data. The first chunk is the JSON,
/// an optional `BIN` chunk after it is buffer 0, and chunks of other types are to be ignored.
pub(super) fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), ImportError> {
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
pub(super) fn first_byte(bytes: &[u8]) -> Option<u8> {
    let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
    bytes.iter().copied().find(|b| !b.is_ascii_whitespace())
}

pub(super) fn starts_like_json(bytes: &[u8]) -> bool {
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

pub(super) fn parse_json(json: &[u8]) -> Result<Root, ImportError> {
    let json = trim_json(json);
    let not_json = |e: serde_json::Error| {
        ImportError::BadJson(crate::json::shown(&crate::json::plain(&e.to_string())))
    };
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
    counted
        .map_err(|e| ImportError::BadJson(crate::json::shown(&crate::json::plain(&e.to_string()))))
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
