//! JSON from outside (a scene in a link, a glTF file's JSON) read strictly and explained plainly.
//!
//! serde reads a struct from a JSON array by position and lets the last of two equal keys win,
//! so a scene written `"tree": [8, 6, ...]` or with a key given twice would be taken silently
//! with values the author did not mean; and its messages name Rust types ("expected struct
//! TerrainSpec", "expected u32") that mean nothing to the person who wrote the JSON. This module
//! parses with duplicate keys refused (`parse_unique`), deserializes structs only from JSON
//! objects (`deserialize`), and words serde's messages for people (`plain`).

use serde::de::{
    self, DeserializeOwned, DeserializeSeed, Deserializer, IntoDeserializer, MapAccess, SeqAccess,
    Visitor,
};
use serde_json::{Map, Number, Value};
use std::cell::RefCell;
use std::fmt;

/// A key that an object of the text gives twice: the path of that object's field (`tree.max_depth`).
#[derive(Debug)]
pub(crate) struct DuplicateKey {
    pub path: String,
}

/// Why `parse_unique` refused the text.
#[derive(Debug)]
pub(crate) enum ParseError {
    Syntax(serde_json::Error),
    Duplicate(DuplicateKey),
}

/// Parses JSON text into a `Value`, refusing any object that gives a key twice (serde_json's own
/// `Value` keeps the last). serde_json's nesting limit (128) bounds the recursion.
pub(crate) fn parse_unique(text: &str) -> Result<Value, ParseError> {
    let mut path = Path::default();
    let mut duplicate = None;
    let mut deserializer = serde_json::Deserializer::from_str(text);
    let parsed = Build {
        path: &mut path,
        duplicate: &mut duplicate,
    }
    .deserialize(&mut deserializer)
    .and_then(|value| deserializer.end().map(|()| value));
    match (parsed, duplicate) {
        (_, Some(path)) => Err(ParseError::Duplicate(DuplicateKey { path })),
        (Ok(value), None) => Ok(value),
        (Err(error), None) => Err(ParseError::Syntax(error)),
    }
}

/// Where a value is in a JSON document, written as a message names it: `objects[2].mesh.url`.
/// The one way a path is written, for the parser's messages here and the scene's checks.
#[derive(Clone, Debug, Default)]
pub(crate) struct Path(Vec<Step>);

#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

impl Path {
    pub(crate) fn push_key(&mut self, key: impl Into<String>) {
        self.0.push(Step::Key(key.into()));
    }

    pub(crate) fn push_index(&mut self, index: usize) {
        self.0.push(Step::Index(index));
    }

    pub(crate) fn pop(&mut self) {
        self.0.pop();
    }
}

impl fmt::Display for Path {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        // A key after nothing written yet (the first, or after empty keys) takes no dot.
        let mut written = false;
        for step in &self.0 {
            match step {
                Step::Key(key) if !written => f.write_str(key)?,
                Step::Key(key) => write!(f, ".{key}")?,
                Step::Index(index) => write!(f, "[{index}]")?,
            }
            written |= !matches!(step, Step::Key(key) if key.is_empty());
        }
        Ok(())
    }
}

/// Builds one value and everything in it, noting where it is for the message of a duplicate.
struct Build<'a> {
    path: &'a mut Path,
    duplicate: &'a mut Option<String>,
}

impl<'de> DeserializeSeed<'de> for Build<'_> {
    type Value = Value;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Value, D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Build<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        // JSON text has no NaN or infinity, so every number it holds is finite.
        Ok(Number::from_f64(v).map_or(Value::Null, Value::Number))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        loop {
            self.path.push_index(items.len());
            let item = seq.next_element_seed(Build {
                path: &mut *self.path,
                duplicate: &mut *self.duplicate,
            });
            self.path.pop();
            match item? {
                Some(item) => items.push(item),
                None => return Ok(Value::Array(items)),
            }
        }
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut object = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            self.path.push_key(key.clone());
            if object.contains_key(&key) {
                *self.duplicate = Some(self.path.to_string());
                return Err(de::Error::custom("a key is given twice"));
            }
            let value = map.next_value_seed(Build {
                path: &mut *self.path,
                duplicate: &mut *self.duplicate,
            });
            self.path.pop();
            object.insert(key, value?);
        }
        Ok(Value::Object(object))
    }
}

/// What a JSON value is, in the words a message uses.
pub(crate) fn describe(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "true or false",
        Value::Number(_) => "a number",
        Value::String(_) => "text",
        Value::Array(_) => "a list [...]",
        Value::Object(_) => "an object {...}",
    }
}

/// Deserializes a `T` from `value` as `serde_json::Value` would, except that a struct must be a
/// JSON object (an array is refused, not read by position); an error comes with the path of
/// the value at fault (`objects[2].mesh.url`), or none when the whole value is at fault.
/// (The path is kept here rather than by serde_path_to_error, whose wrappers of every visitor
/// made the scene's parser larger in the WASM module.)
pub(crate) fn deserialize<T: DeserializeOwned>(
    value: Value,
) -> Result<T, (Option<String>, serde_json::Error)> {
    let trail = RefCell::new(Trail::default());
    T::deserialize(Strict {
        value,
        trail: &trail,
    })
    .map_err(|error| (trail.into_inner().failed_at, error))
}

/// Where deserializing is, and where it first failed (the deepest place: it is noted on the
/// way out).
#[derive(Default)]
struct Trail {
    steps: Path,
    failed_at: Option<String>,
}

impl Trail {
    fn fail(&mut self) {
        if self.failed_at.is_none() {
            self.failed_at = Some(self.steps.to_string());
        }
    }
}

struct Strict<'t> {
    value: Value,
    trail: &'t RefCell<Trail>,
}

macro_rules! forward_to_value {
    ($($method:ident)*) => {
        $(fn $method<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
            self.value.$method(visitor)
        })*
    };
}

impl<'de> Deserializer<'de> for Strict<'_> {
    type Error = serde_json::Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
        match self.value {
            Value::Array(items) => visit_array(items, self.trail, visitor),
            Value::Object(map) => visit_object(map, self.trail, visitor),
            other => other.deserialize_any(visitor),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        match self.value {
            Value::Object(map) => visit_object(map, self.trail, visitor),
            other => Err(de::Error::custom(format!(
                "must be an object {{...}} of named fields, not {}",
                describe(&other)
            ))),
        }
    }

    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
        match self.value {
            Value::Array(items) => visit_array(items, self.trail, visitor),
            other => other.deserialize_seq(visitor),
        }
    }

    fn deserialize_tuple<V: Visitor<'de>>(
        self,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        self.deserialize_seq(visitor)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        self.deserialize_seq(visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
        match self.value {
            Value::Object(map) => visit_object(map, self.trail, visitor),
            other => other.deserialize_map(visitor),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
        match self.value {
            Value::Null => visitor.visit_none(),
            value => visitor.visit_some(Strict {
                value,
                trail: self.trail,
            }),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        // Only unit variants are read this way here (`"preset": "canyon"`); enums with data are
        // internally tagged objects, read through `deserialize_any`.
        self.value.deserialize_enum(name, variants, visitor)
    }

    forward_to_value! {
        deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64 deserialize_f32
        deserialize_f64 deserialize_char deserialize_str deserialize_string deserialize_bytes
        deserialize_byte_buf deserialize_unit deserialize_identifier deserialize_ignored_any
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        self.value.deserialize_unit_struct(name, visitor)
    }
}

/// An array's items, each read strictly; all of them must be taken.
fn visit_array<'de, V: Visitor<'de>>(
    items: Vec<Value>,
    trail: &RefCell<Trail>,
    visitor: V,
) -> Result<V::Value, serde_json::Error> {
    let len = items.len();
    let mut seq = Items {
        iter: items.into_iter(),
        next: 0,
        trail,
    };
    let value = visitor.visit_seq(&mut seq)?;
    if seq.iter.len() == 0 {
        Ok(value)
    } else {
        Err(de::Error::invalid_length(
            len,
            &"fewer elements in the list",
        ))
    }
}

fn visit_object<'de, V: Visitor<'de>>(
    map: Map<String, Value>,
    trail: &RefCell<Trail>,
    visitor: V,
) -> Result<V::Value, serde_json::Error> {
    let mut entries = Entries {
        iter: map.into_iter(),
        value: None,
        trail,
    };
    let value = visitor.visit_map(&mut entries)?;
    match entries.iter.next() {
        None => Ok(value),
        Some((key, _)) => Err(de::Error::custom(format!("unknown field `{key}`"))),
    }
}

struct Items<'t> {
    iter: std::vec::IntoIter<Value>,
    next: usize,
    trail: &'t RefCell<Trail>,
}

impl<'de> SeqAccess<'de> for Items<'_> {
    type Error = serde_json::Error;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Self::Error> {
        let Some(value) = self.iter.next() else {
            return Ok(None);
        };
        self.trail.borrow_mut().steps.push_index(self.next);
        self.next += 1;
        let item = seed.deserialize(Strict {
            value,
            trail: self.trail,
        });
        let mut trail = self.trail.borrow_mut();
        if item.is_err() {
            trail.fail();
        }
        trail.steps.pop();
        item.map(Some)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.iter.len())
    }
}

struct Entries<'t> {
    iter: serde_json::map::IntoIter,
    value: Option<Value>,
    trail: &'t RefCell<Trail>,
}

impl<'de> MapAccess<'de> for Entries<'_> {
    type Error = serde_json::Error;

    /// The key stays on the trail until its value is read (`next_value_seed`).
    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Self::Error> {
        let Some((key, value)) = self.iter.next() else {
            return Ok(None);
        };
        self.value = Some(value);
        self.trail.borrow_mut().steps.push_key(key.clone());
        let read = seed.deserialize(key.into_deserializer());
        if read.is_err() {
            let mut trail = self.trail.borrow_mut();
            trail.fail();
            trail.steps.pop();
        }
        read.map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, Self::Error> {
        let value = self
            .value
            .take()
            .ok_or_else(|| de::Error::custom("a value was asked for before its key"))?;
        let read = seed.deserialize(Strict {
            value,
            trail: self.trail,
        });
        let mut trail = self.trail.borrow_mut();
        if read.is_err() {
            trail.fail();
        }
        trail.steps.pop();
        read
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.iter.len())
    }
}

/// serde's message for data of the wrong shape, in words for whoever wrote the JSON: "invalid
/// type: string \"eight\", expected u32" becomes "must be a whole number, 0 or more, not the
/// text \"eight\"", and no Rust type name (`struct TerrainSpec`, `Vec3`) is left in it.
/// A kind that is not one ("unknown variant `spin`, expected one of `follow`, ...") becomes "`spin`
/// is not one of `follow`, ..."; messages of other forms (a missing or unknown field) are kept.
pub(crate) fn plain(message: &str) -> String {
    // The last: what is expected comes from the types, never from the text, where a value may
    // hold ", expected " itself.
    let (head, rest) = message.rsplit_once(", expected ").unwrap_or((message, ""));
    // serde_json adds where the error is, for errors read from text.
    let (expected, place) = match rest.rfind(" at line ") {
        Some(at) => (&rest[..at], &rest[at..]),
        None => (rest, ""),
    };
    let found = if let Some(found) = head.strip_prefix("invalid type: ") {
        unexpected(found)
    } else if let Some(found) = head.strip_prefix("invalid value: ") {
        unexpected(found)
    } else if let Some(len) = head.strip_prefix("invalid length ") {
        format!("a list of {len}")
    } else {
        // A name that is not one, quoted as given: a kind (serde's "unknown variant") said as
        // not one of those there are, an unknown field as such.
        let name = |prefix: &str| head.strip_prefix(prefix)?.strip_suffix('`').map(clipped);
        if let Some(kind) = name("unknown variant `") {
            return format!("`{kind}` is not {rest}");
        }
        if let Some(field) = name("unknown field `") {
            return format!("unknown field `{field}`, expected {rest}");
        }
        return message.to_owned();
    };
    // A whole number's range says something only of one too large: of the text "eight", of -5
    // or of 2.5 it is 0 or more, and the scene's own limit is said once it is a whole number.
    let beyond = head
        .strip_prefix("invalid value: integer `")
        .is_some_and(|n| !n.starts_with('-'));
    format!(
        "must be {}, not {found}{place}",
        expectation(expected, beyond)
    )
}

/// A number as a message says what was given: one past `f32`'s range, which reads as an
/// infinity (1e308 does), as that, not as "inf", which nobody wrote.
pub(crate) fn given(v: f32) -> String {
    match v {
        f32::INFINITY => "3.4e38 or more".to_owned(),
        f32::NEG_INFINITY => "-3.4e38 or less".to_owned(),
        v => v.to_string(),
    }
}

/// A value from outside that a message quotes keeps this many characters.
const QUOTED: usize = 60;
/// And a whole message this many.
const MESSAGE: usize = 600;

/// A value from outside as a message quotes it: its first `QUOTED` characters.
fn clipped(value: &str) -> String {
    match value.char_indices().nth(QUOTED) {
        Some((at, _)) => format!("{}…", &value[..at]),
        None => value.to_owned(),
    }
}

/// A message that quotes text from outside (a link's values and keys, a file's names), made
/// safe to show: characters that would reorder the message's own words or hide in it
/// (controls, bidirectional overrides and isolates, zero-width and other invisible format
/// characters) written as `\u{…}`, so that a link cannot make its message read backwards or
/// say what it likes, and the message cut at `MESSAGE` characters. Shown again, it is the same.
pub(crate) fn shown(message: &str) -> String {
    let mut out = String::new();
    let mut written = 0;
    for c in message.chars() {
        let escaped = if hides(c) {
            format!("\\u{{{:x}}}", c as u32)
        } else {
            c.to_string()
        };
        let len = escaped.chars().count();
        if written + len > MESSAGE {
            out.push('…');
            break;
        }
        out.push_str(&escaped);
        written += len;
    }
    out
}

/// Whether a character reorders or hides text around it rather than showing itself: controls,
/// format characters (bidirectional marks, overrides and isolates, zero-width ones, the soft
/// hyphen, invisible operators, tags) and the line and paragraph separators.
fn hides(c: char) -> bool {
    c.is_control()
        || matches!(c as u32,
            0x00AD | 0x061C | 0x180B..=0x180E | 0x200B..=0x200F | 0x2028..=0x202E
                | 0x2060..=0x206F | 0xFEFF | 0xFFF9..=0xFFFB | 0xE0000..=0xE007F)
}

/// serde's `Unexpected`, as a message says it.
fn unexpected(found: &str) -> String {
    let literal = |s: &str| s.trim_matches('`').to_owned();
    if let Some(text) = found.strip_prefix("string ") {
        let inner = text.strip_prefix('"').and_then(|t| t.strip_suffix('"'));
        match inner {
            Some(inner) => format!("the text \"{}\"", clipped(inner)),
            None => format!("the text {text}"),
        }
    } else if let Some(n) = found.strip_prefix("floating point ") {
        scientific(&literal(n))
    } else if let Some(n) = found
        .strip_prefix("integer ")
        .or_else(|| found.strip_prefix("boolean "))
    {
        literal(n)
    } else {
        match found {
            "map" => "an object {...}".into(),
            "sequence" => "a list [...]".into(),
            "unit value" | "null" => "null".into(),
            other => other.into(),
        }
    }
}

/// A float as serde writes it, in full (1e30 as 31 digits), written with an exponent where it
/// has more than 15 digits before its point or 4 zeros after it: from the digits as written, as
/// `{:e}` would have brought 15 KiB of float formatting into the WebAssembly module.
fn scientific(n: &str) -> String {
    let (sign, digits) = n.strip_prefix('-').map_or(("", n), |d| ("-", d));
    let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
    if !digits.bytes().all(|b| b.is_ascii_digit() || b == b'.') {
        return n.to_owned();
    }
    let all = format!("{whole}{fraction}");
    let Some(first) = all.find(|c: char| c != '0') else {
        return n.to_owned();
    };
    let exponent = whole.len() as i64 - 1 - first as i64;
    if (-4..15).contains(&exponent) {
        return n.to_owned();
    }
    let significant = all[first..].trim_end_matches('0');
    let (lead, rest) = significant.split_at(1);
    let point = if rest.is_empty() { "" } else { "." };
    format!("{sign}{lead}{point}{rest}e{exponent}")
}

/// A visitor's `expecting`, as a message says it.
fn expectation(expected: &str, beyond: bool) -> String {
    let whole = |max: u64| match beyond {
        true => format!("a whole number from 0 to {max}"),
        false => "a whole number, 0 or more".to_owned(),
    };
    match expected {
        "u8" => whole(u8::MAX.into()),
        "u16" => whole(u16::MAX.into()),
        "u32" => whole(u32::MAX.into()),
        "u64" | "usize" => whole(u64::MAX),
        "i8" | "i16" | "i32" | "i64" | "isize" => "a whole number".into(),
        "f32" | "f64" => "a number".into(),
        "a boolean" => "true or false".into(),
        "a string" | "a borrowed string" | "a char" => "text".into(),
        "option" => "a value or null".into(),
        _ => {
            if let Some(n) = expected
                .strip_prefix("a sequence of ")
                .and_then(|rest| rest.split(' ').next())
            {
                format!("a list of {n} numbers")
            } else if expected.starts_with("struct ") || expected.starts_with("internally tagged") {
                "an object {...}".into()
            } else if expected.starts_with("a sequence") || expected.starts_with("tuple") {
                "a list [...]".into()
            } else if expected.starts_with("fewer elements") {
                "a shorter list".into()
            } else {
                // Already words (a variant list, "a nonempty string"): no type names in it.
                expected.to_owned()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicate_keys_are_found_where_they_are() {
        let path = |text: &str| match parse_unique(text) {
            Err(ParseError::Duplicate(d)) => d.path,
            other => panic!("expected a duplicate, got {other:?}"),
        };
        assert_eq!(path(r#"{"a": 1, "a": 2}"#), "a");
        assert_eq!(path(r#"{"a": [{"b": 1}, {"c": 1, "c": 1}]}"#), "a[1].c");
        assert!(parse_unique(r#"{"a": {"b": 1}, "b": {"a": 1}}"#).is_ok());
        assert!(matches!(
            parse_unique("{\"a\": 1,"),
            Err(ParseError::Syntax(_))
        ));
    }

    #[test]
    fn serde_messages_lose_their_type_names() {
        for (serde, plain_words) in [
            (
                "invalid type: string \"eight\", expected u32",
                "must be a whole number, 0 or more, not the text \"eight\"",
            ),
            (
                "invalid value: integer `-5`, expected u32",
                "must be a whole number, 0 or more, not -5",
            ),
            (
                "invalid value: integer `5000000000`, expected u32",
                "must be a whole number from 0 to 4294967295, not 5000000000",
            ),
            (
                "invalid type: null, expected f32",
                "must be a number, not null",
            ),
            (
                "invalid type: sequence, expected struct HeadAsset at line 1 column 12",
                "must be an object {...}, not a list [...] at line 1 column 12",
            ),
            (
                "invalid type: map, expected a sequence of 3 Vec3 values",
                "must be a list of 3 numbers, not an object {...}",
            ),
            ("missing field `kind`", "missing field `kind`"),
            (
                "invalid type: floating point `1000000000000000000000000000000`, expected u32",
                "must be a whole number, 0 or more, not 1e30",
            ),
            (
                "invalid type: floating point `2.5`, expected u32",
                "must be a whole number, 0 or more, not 2.5",
            ),
        ] {
            assert_eq!(plain(serde), plain_words);
        }
    }

    #[test]
    fn a_float_in_full_is_written_with_an_exponent_where_it_is_long() {
        for (serde, words) in [
            ("1000000000000000000000000000000", "1e30"),
            ("-123456789012345680000", "-1.2345678901234568e20"),
            ("0.000012", "1.2e-5"),
            ("0.001", "0.001"),
            ("2.5", "2.5"),
            ("100000000000000", "100000000000000"),
            ("0", "0"),
        ] {
            assert_eq!(scientific(serde), words);
        }
    }

    #[test]
    fn a_quoted_value_cannot_reorder_its_message_or_run_on() {
        // A right-to-left override and a NUL in a preset's name, as a hostile link gives them.
        let text = r#"{"version": 1, "terrain": {"preset": "\ud83d\udca5\u0000\u202e"}}"#;
        let message = crate::Scene::from_json(text).unwrap_err().to_string();
        assert!(message.contains("💥\\u{0}\\u{202e}`"), "{message}");
        assert!(
            !message.contains('\u{202e}') && !message.contains('\0'),
            "{message}"
        );
        // A value of 50,000 characters: 60 of them, and the message's own words after it, even
        // where the value holds a backtick, a quote or the words that come after it.
        let y = "y".repeat(50_000);
        for long in [
            "x".repeat(50_000),
            format!("x`{y}"),
            format!("x\", expected \"{y}"),
        ] {
            let kept: String = long.chars().take(60).collect();
            let message = plain(&format!("unknown variant `{long}`, expected `cloud`"));
            assert_eq!(message, format!("`{kept}…` is not `cloud`"));
            let message = plain(&format!("invalid type: string \"{long}\", expected u32"));
            let words = "must be a whole number, 0 or more, not the text";
            assert_eq!(message, format!("{words} \"{kept}…\""));
        }
        // Any message stops at its limit, escapes counted whole; shown again, it is the same.
        let words = shown(&"word\u{202e} ".repeat(1000));
        assert_eq!(words.chars().count(), MESSAGE + 1);
        assert!(words.ends_with('…'));
        assert_eq!(shown(&words), words);
    }
}
