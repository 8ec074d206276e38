//! From checked primitives to one mesh: each triangle primitive planned and counted against
//! the limits before anything is allocated, then every instance's triangles placed in the world.

use super::accessors::{Context, Data, Elements, Role, accessor};
use super::buffers::shorten;
use super::nodes::Instance;
use super::{Notes, bad_accessor, missing, too_large, within};
use crate::geometry::Mesh;
use crate::import::limits::{MAX_PRIMITIVE_USES, MAX_TRIANGLES, MAX_VERTICES};
use crate::import::{Import, ImportError};
use ::gltf::json::mesh::{Mode, Semantic};
use ::gltf::json::validation::Checked;
use ::gltf::json::{self};
use glam::Vec3;

/// A triangle primitive of a mesh, checked and counted but not yet read. Skipped primitives
/// have none.
pub(super) struct Plan<'a> {
    label: String,
    positions: Data<'a>,
    indices: Option<Data<'a>>,
    topology: Topology,
    triangles: usize,
}

/// How a triangle primitive's corners make its triangles (glTF 2.0, 3.7.2.1, "Topology
/// types"): three at a time, or each corner with the two before it (a strip) or with the one
/// before it and the first (a fan).
#[derive(Clone, Copy)]
enum Topology {
    List,
    Strip,
    Fan,
}

impl Topology {
    fn of(mode: Mode) -> Option<Self> {
        match mode {
            Mode::Triangles => Some(Self::List),
            Mode::TriangleStrip => Some(Self::Strip),
            Mode::TriangleFan => Some(Self::Fan),
            _ => None,
        }
    }

    fn triangles(self, corners: usize) -> usize {
        match self {
            Self::List => corners / 3,
            Self::Strip | Self::Fan => corners.saturating_sub(2),
        }
    }

    /// Triangle `i` of `corners`, counter-clockwise as the list's are: a strip's odd triangles
    /// take their last two corners the other way round, as the spec writes them
    /// (`v_i, v_(i + 1 + i % 2), v_(i + 2 - i % 2)`), so that every face keeps the strip's side.
    fn triangle(self, corners: &[u32], i: usize) -> [u32; 3] {
        match self {
            Self::List => [corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]],
            Self::Strip => {
                let odd = i % 2;
                [corners[i], corners[i + 1 + odd], corners[i + 2 - odd]]
            }
            Self::Fan => [corners[i + 1], corners[i + 2], corners[0]],
        }
    }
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
pub(super) fn plan_meshes<'a>(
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
                Checked::Valid(mode) => match Topology::of(mode) {
                    Some(topology) => plan_triangles(context, primitive, topology, label, notes)?,
                    None => {
                        notes.skip_primitive(format!("{label}: mode {} skipped", mode_name(mode)));
                        None
                    }
                },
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
    topology: Topology,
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
    if matches!(topology, Topology::List) && corners % 3 != 0 {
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
        topology,
        triangles: topology.triangles(corners),
    }))
}

/// Counts what the scene will make, refuses it past the limits, and only then allocates and
/// reads. Indices are checked against their own primitive's vertices: once merged, an index past
/// them would silently point into the next primitive.
pub(super) fn assemble(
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
                topology,
                triangles: count,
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
            for i in 0..*count {
                let [a, b, c] = topology.triangle(&corners, i).map(|corner| base + corner);
                triangles.push(if mirrored { [a, c, b] } else { [a, b, c] });
            }
            primitives += 1;
        }
    }
    within_reach(&mut positions);
    let mut mesh = Mesh::new(positions, triangles)?;
    let turned_outward = mesh.turn_outward();
    Ok(Import {
        mesh,
        primitives,
        skipped: notes.into_messages(),
        turned_outward,
    })
}

/// A model's size, its largest extent, is brought within `2^-REACH..=2^REACH` by a power of two
/// (exact: the shape is the same to the bit), for one drawn in units so large or so small that
/// a triangle's normal, the cross product over its length (the root of the product's squares),
/// overflows `f32` (at sides near `2^32`, 4e9) or underflows (near `2^-32`), so that its
/// triangles would read as having no size and its field no direction. The page scales every
/// model to the scene anyway (`session/models.ts`). Models within reach, nearly all that came in
/// before, are left as they are: a scene keeps an object's scale and place in its model's units.
const REACH: i32 = 30;

fn within_reach(positions: &mut [Vec3]) {
    let (lo, hi) = positions.iter().fold(
        (glam::DVec3::splat(f64::MAX), glam::DVec3::splat(f64::MIN)),
        |(lo, hi), p| (lo.min(p.as_dvec3()), hi.max(p.as_dvec3())),
    );
    let extent = (hi - lo).max_element();
    if !(extent > 0.0 && extent.is_finite()) {
        return;
    }
    // The powers of two at and above the extent, from its bits (an extent of f32 differences is
    // a normal f64), without a logarithm from the maths library in the module.
    let bits = extent.to_bits();
    let floor = ((bits >> 52) & 0x7ff) as i32 - 1023;
    let ceil = floor + (bits & ((1 << 52) - 1) != 0) as i32;
    let by = if ceil > REACH {
        REACH - ceil
    } else if floor < -REACH {
        -REACH - floor
    } else {
        return;
    };
    // 2^by in f64, where a factor past f32's (a subnormal model's) is still a number.
    let scale = f64::from_bits(((by + 1023) as u64) << 52);
    for p in positions {
        *p = (p.as_dvec3() * scale).as_vec3();
    }
}
