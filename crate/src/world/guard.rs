//! The guard: what makes movement collision-free for certain. The paper concedes that its
//! fields do not guarantee avoidance ("collision avoidance is not absolutely guaranteed by this
//! technique", section 3): a particle met at speed by a steep slope or a thin object can pass
//! through it within one step. The field stays the mechanism that avoids; after it has moved
//! everything for a substep, the guard checks exactly what it let through and corrects only
//! that, so the paper's behaviour is unchanged wherever the field suffices.
//!
//! - **Particles.** The segment from a particle's old to its new position is tested against the
//!   triangles of the surface leaves it reaches, in each object's own frame (a moving object's
//!   with its old pose at the start and its new pose at the end, so that the object's motion
//!   counts too). A crossing that enters through a triangle's front side is stopped: the
//!   particle is put back `MARGIN` in front of the surface, on its way or out along the
//!   normal if it was nearer than that already, and loses the part
//!   of its velocity (relative to the object) that goes into it. Crossings out of a solid are
//!   allowed, so a particle that starts inside a closed object is pushed out by the field and
//!   never held in. Most particles never get that far, settled by a test of a few instructions
//!   made right after the field's pass over their chunk: over the terrain, one that stayed in
//!   one empty leaf of its tree (which the step keeps for every particle, `KnownLeaf`), or a
//!   segment that moves less than a grid cell and stays above the highest vertex of the cells
//!   around it cannot meet it (`Clearance::clear_above`; the benchmark's blanket, which rests on
//!   the terrain, is nearly all settled so); past another object, one that stays inside the
//!   empty leaf it started in (`Octree::in_same_leaf`) or whose box misses the object's pieces.
//! - **Moving objects.** A body's new pose is checked exactly against the terrain and every
//!   other object's surface; on a contact the turn gives way first (attitude is outside the
//!   collision scheme, as the paper says), then the move is shortened by bisection to the last
//!   free position, `MARGIN` off the surface, and the velocity into the contact removed.
//!
//! With the guard off (`StepSettings::guard`) none of this runs: the paper's field alone, whose
//! misses the stats' penetration count shows.

use super::FieldObject;
use crate::geometry::{Entry, Heightfield, Pose, Triangle};
use crate::tree::{Located, Octree};
use glam::{Affine3A, Vec3};

/// How far in front of a surface a stopped particle is put, as a fraction of the larger of the
/// object's surrounding volume and the particle's distance from the origin: forty times the
/// rounding of an `f32` point carried from the world into an object's frame and back, so that
/// the trip never puts it behind.
const MARGIN: f32 = 1e-5;

/// A hair of slack around a segment's box, relative to the volume's size, so that a point the
/// rounding put just outside the pieces' bounds is still checked (`FieldObject` uses the same).
pub(crate) const BOX_SLACK: f32 = 1e-5;

/// How many times the particle's corrected end is checked again (a correction against one
/// object can move it towards another); after that it goes back to where the substep started.
const PASSES: usize = 3;

/// Halvings of a body's substep when its new pose touches something.
const BISECTIONS: usize = 12;

/// What each field object did over the substep, for the particles' swept segments.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Motion {
    /// The pose at the start of the substep.
    pub local_from_world_before: Affine3A,
    /// Whether the object moved in this substep: then the leaf of the field lookup (made at the
    /// new pose) says nothing of where the particle was relative to it at the start.
    pub moved: bool,
    pub velocity: Vec3,
}

impl Motion {
    /// `object` held still over the substep (a moving body's is filled in once it has moved).
    pub(crate) fn at_rest(object: &FieldObject) -> Self {
        Self {
            local_from_world_before: object.local_from_world(),
            moved: false,
            velocity: Vec3::ZERO,
        }
    }
}

/// What the guard saw in a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Seen {
    /// Particle substeps that entered a surface (stopped, with the guard on).
    pub crossings: u32,
    /// Body substeps whose new pose touched another object or the terrain (shortened).
    pub contacts: u32,
}

/// Where `from` (world) was in `object`'s frame at the start of the substep.
#[inline(always)]
fn start_in_local(object: &FieldObject, motion: &Motion, from: Vec3) -> Vec3 {
    if motion.moved {
        motion.local_from_world_before.transform_point3(from)
    } else {
        object.to_local(from)
    }
}

/// Whether a substep from `from` to `to` (in the frame of `tree`, which did not move) surely
/// entered none of its pieces: it stayed inside the empty leaf it started in (`start`), or its
/// box misses the pieces.
#[inline(always)]
pub(crate) fn stayed(tree: &Octree, start: &Located, from: Vec3, to: Vec3) -> bool {
    (!start.surface() && tree.in_same_leaf(start, to)) || misses(tree, from, to)
}

/// Whether the box of a segment misses the tree's pieces (with a hair of slack).
#[inline(always)]
pub(crate) fn misses(tree: &Octree, from: Vec3, to: Vec3) -> bool {
    box_misses(tree, from, to, 0b111)
}

/// As `misses`, for the terrain, which is solid below its surface: a box below its pieces still
/// meets the ground there, under the grid (a particle may come in under the edge, through the
/// walls there: `Heightfield::first_entry`).
#[inline(always)]
pub(crate) fn misses_ground(tree: &Octree, from: Vec3, to: Vec3) -> bool {
    box_misses(tree, from, to, 0b101)
}

/// Whether the box of a segment lies above the pieces' bounds on some axis, or below them on
/// some axis of `below` (bit `a` for axis `a`).
#[inline(always)]
fn box_misses(tree: &Octree, from: Vec3, to: Vec3, below: u32) -> bool {
    let pieces = tree.piece_bounds();
    let slack = BOX_SLACK * tree.volume().size;
    let (lo, hi) = (from.min(to), from.max(to));
    (lo - slack).cmpgt(pieces.max).any() || (hi + slack).cmplt(pieces.min).bitmask() & below != 0
}

/// Whether a particle's substep from `from` to `to` (world) surely entered no surface: in every
/// object's tree it stayed inside the empty leaf it started in, or its box misses the object's
/// pieces. That is nearly every particle, so this is decided inline, and `particle` only runs
/// for the rest. `located[k]` is where `from` fell in object `k`'s tree.
#[inline(always)]
pub(crate) fn settled(
    objects: &[FieldObject],
    motions: &[Motion],
    located: &[Located],
    from: Vec3,
    to: Vec3,
) -> bool {
    objects
        .iter()
        .zip(motions)
        .zip(located)
        .all(|((object, motion), start)| {
            let from_local = start_in_local(object, motion, from);
            let to_local = object.to_local(to);
            if motion.moved {
                misses(object.tree(), from_local, to_local)
            } else {
                stayed(object.tree(), start, from_local, to_local)
            }
        })
}

/// Checks one particle's substep from `from` (in world space) to `*p`, after the field moved it,
/// against the terrain (by its heightfield `ground`, since the terrain's tree keeps no lists of
/// its leaves' triangles) and every other object, and stops it in front of the first surface it
/// enters. `located[k]` is where `from` fell in the tree of object `k + 1`. Whether it entered a
/// surface.
#[cold]
#[inline(never)]
pub(crate) fn particle(
    ground: &Heightfield,
    objects: &[FieldObject],
    motions: &[Motion],
    located: &[Located],
    from: Vec3,
    p: &mut Vec3,
    v: &mut Vec3,
) -> bool {
    let (terrain, others) = objects.split_first().expect("a world has its terrain");
    let mut entered = false;
    for _ in 0..PASSES {
        let mut corrected = false;
        // The terrain never moves, and its frame is the world's.
        if let Some(entry) = ground.first_entry(from, *p, terrain.edge_slack()) {
            stop(terrain, &motions[0], entry, from, (from, *p), p, v);
            corrected = true;
        }
        for ((object, motion), start) in others.iter().zip(&motions[1..]).zip(located) {
            let from_local = start_in_local(object, motion, from);
            let to_local = object.to_local(*p);
            // The leaf of `from` was found at the object's pose now: of use only if it has not
            // moved in this substep.
            let entry = if !motion.moved && start.is_inside() {
                object.first_entry_from(start, from_local, to_local)
            } else {
                object.first_entry(from_local, to_local)
            };
            if let Some(entry) = entry {
                stop(object, motion, entry, from, (from_local, to_local), p, v);
                corrected = true;
            }
        }
        entered |= corrected;
        if !corrected {
            return entered;
        }
    }
    // Still corrected on the last pass: squeezed between surfaces within one substep. Back to
    // the start, which every static surface allows; beside a moving one, carried with it.
    *p = objects
        .iter()
        .zip(motions)
        .rev()
        .find(|(_, m)| m.moved)
        .map_or(from, |(o, m)| {
            o.pose()
                .transform_point(m.local_from_world_before.transform_point3(from))
        });
    entered
}

/// Puts a particle that entered `object`'s surface (`entry`, on its way from `from_local` to
/// `to_local` in the object's frame; `from` is where it started in the world) back `MARGIN` in
/// front of it, and takes its velocity into the surface away.
fn stop(
    object: &FieldObject,
    motion: &Motion,
    entry: Entry,
    from: Vec3,
    (from_local, to_local): (Vec3, Vec3),
    p: &mut Vec3,
    v: &mut Vec3,
) {
    let scale = object.tree().volume().size.max(from.abs().max_element());
    let stop = entry.stop(from_local, to_local, MARGIN * scale);
    *p = object.pose().transform_point(stop);
    remove_approach(v, object.to_world_vector(entry.normal), motion.velocity);
}

/// Takes out of `v` the part that moves into a surface with unit normal `normal` (pointing out
/// of it) whose own velocity is `surface_velocity`.
pub(crate) fn remove_approach(v: &mut Vec3, normal: Vec3, surface_velocity: Vec3) {
    let into = (*v - surface_velocity).dot(normal);
    if into < 0.0 {
        *v -= normal * into;
    }
}

/// The normal (world) of a surface that a body's triangles (world) touch: the terrain's, or any
/// field object's but the body's own (`own`). `triangles_in_local` is scratch space.
pub(crate) fn body_contact(
    terrain: &Heightfield,
    objects: &[FieldObject],
    own: usize,
    triangles_in_world: &[Triangle],
    triangles_in_local: &mut Vec<Triangle>,
) -> Option<Vec3> {
    if let Some(normal) = terrain.first_contact(triangles_in_world) {
        return Some(normal);
    }
    for (k, object) in objects.iter().enumerate().skip(1) {
        if k == own {
            continue;
        }
        object.triangles_to_local(triangles_in_world, triangles_in_local);
        if let Some(normal) = object.first_contact(triangles_in_local) {
            return Some(object.to_world_vector(normal));
        }
    }
    None
}

/// What the guard made of a body's substep from `start` to `end` (which touches something):
/// the pose to take instead, and the normal of the surface whose approach to take out of the
/// velocity (none when only the turn had to give way). `contact` is the exact test of a pose
/// (`body_contact`); `scale` the size of the scene, for the margin. `None` when `start` itself
/// touches: then nothing is held back, and the fields push the body out.
pub(crate) fn body_substep(
    start: Pose,
    end: Pose,
    scale: f32,
    mut contact: impl FnMut(Pose) -> Option<Vec3>,
) -> Option<(Pose, Option<Vec3>)> {
    if contact(start).is_some() {
        return None;
    }
    // The body's attitude is not the collision scheme's (the paper: it "is handled outside of
    // that subsystem"), so a turn that would touch gives way first.
    let unturned = Pose::new(start.rotation, end.translation);
    let Some(normal) = contact(unturned) else {
        return Some((unturned, None));
    };
    let at = |s: f32| Pose::new(start.rotation, start.translation.lerp(end.translation, s));
    let (mut free, mut touching) = (0.0, 1.0);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (free + touching);
        if contact(at(mid)).is_some() {
            touching = mid;
        } else {
            free = mid;
        }
    }
    // A margin off the surface, so that the next substep starts clearly free.
    let stopped = at(free);
    let off = Pose::new(
        stopped.rotation,
        stopped.translation + normal * (MARGIN * scale),
    );
    let pose = if contact(off).is_none() { off } else { stopped };
    Some((pose, Some(normal)))
}
