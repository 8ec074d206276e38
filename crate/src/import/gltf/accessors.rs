//! Accessors (glTF 2.0 specification, "Accessors"): the role each is used in checked against
//! its type, then its elements read, dense or sparse, every byte range checked first.

use super::{bad_accessor, missing, range};
use crate::import::ImportError;
use ::gltf::json::Root;
use ::gltf::json::accessor::{ComponentType, Type};
use ::gltf::json::validation::Checked;
use glam::Vec3;
use std::borrow::Cow;

/// What the checks of `plan_meshes` need besides the node tree.
pub(super) struct Context<'a> {
    pub(super) root: &'a Root,
    pub(super) buffers: &'a [Cow<'a, [u8]>],
    pub(super) quantized: bool,
    /// A compression extension named in `extensionsUsed`: its primitives may carry accessors
    /// without data, only a fallback that this file does not have.
    pub(super) compression_used: Option<&'a String>,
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
pub(super) struct Elements<'a> {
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

    pub(super) fn vec3(&self, i: usize) -> Option<Vec3> {
        let element = self.element(i)?;
        Some(Vec3::new(
            self.component(element, 0)?,
            self.component(element, 1)?,
            self.component(element, 2)?,
        ))
    }

    pub(super) fn index(&self, i: usize) -> Option<u32> {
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
pub(super) struct Data<'a> {
    pub(super) count: usize,
    dense: Option<Elements<'a>>,
    sparse: Option<(Elements<'a>, Elements<'a>)>,
}

impl<'a> Data<'a> {
    /// Appends the `count` elements to `out`, each read by `read`.
    pub(super) fn read_into<T: Copy>(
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
pub(super) enum Role {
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
pub(super) fn accessor<'a>(
    context: &Context<'a>,
    index: usize,
    role: Role,
) -> Result<Data<'a>, ImportError> {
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
