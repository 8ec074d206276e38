//! The stats panel's numbers: the particles and the objects measured exactly against the
//! surfaces, by tests that do not rely on the fields. The paper concedes that its fields do not
//! guarantee avoidance (section 3); these counts say whether anything went through anything.
//! The particles against the terrain are `metrics`' (`Clearance`); here the particles inside
//! objects and the objects touching, each looking only at the triangles of the surface leaves
//! near it, within one work budget.

use super::{Clearance, World};
use serde::{Deserialize, Serialize};

/// What the stats panel shows, after the last step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Stats {
    pub particles: u32,
    pub steps: u64,
    /// The terrain's tree: its leaves, its depth and what it keeps (`Octree::memory_bytes`).
    pub terrain_leaves: u32,
    pub terrain_depth: u8,
    pub terrain_tree_bytes: u64,
    #[serde(flatten)]
    pub clearance: Clearance,
    /// Particles inside an object's closed mesh (counted in `penetrations` too).
    pub inside_objects: u32,
    /// Objects touching the terrain or each other now, by exact triangle tests.
    pub intersections: u32,
    /// Whether the exact checks behind `inside_objects` and `intersections` looked at
    /// everything; false when they ran out of their work budget (`STATS_WORK`), and those two
    /// count only what was looked at.
    pub checks_complete: bool,
    pub objects: u32,
    /// Whether the guard corrects what the field lets through (`StepSettings::guard`).
    pub guard: bool,
    /// Particle substeps of the last step that entered a surface and were stopped by the guard,
    /// and since the particles were emitted (0 with the guard off, which checks nothing: the
    /// penetrations say what the field alone lets through).
    pub crossings_prevented: u32,
    pub crossings_prevented_total: u64,
    /// Body substeps of the last step shortened because the new pose touched another object or
    /// the terrain, and since the scene started (0 with the guard off).
    pub contacts_prevented: u32,
    pub contacts_prevented_total: u64,
}

impl World {
    /// The numbers of the stats panel, measuring the particles against the terrain and the
    /// objects now: an O(particles) pass, so call it when the numbers are wanted (a few times a
    /// second in the app, every step in the tests). The exact checks against the objects share
    /// one `STATS_WORK` for the whole scene, so that no scene (many large objects, many
    /// particles) can make a measurement take long; past it, `checks_complete` is false and
    /// `inside_objects` and `intersections` count what was checked.
    pub fn stats(&self) -> Stats {
        let tree = self.terrain_tree();
        let mut clearance = Clearance::measure(&self.terrain, self.particles.positions());
        let mut work = Work::new(STATS_WORK);
        let inside_objects = self.particles_inside_objects(&mut work);
        let intersections = self.intersections(&mut work);
        clearance.penetrations += inside_objects;
        let guard = self.scene.step.guard;
        Stats {
            particles: self.particles.len() as u32,
            steps: self.steps,
            terrain_leaves: tree.leaf_count() as u32,
            terrain_depth: tree.depth(),
            terrain_tree_bytes: tree.memory_bytes() as u64,
            clearance,
            inside_objects,
            intersections,
            checks_complete: !work.exhausted(),
            objects: self.bodies.len() as u32,
            guard,
            crossings_prevented: self.seen.crossings,
            crossings_prevented_total: self.seen_total[0],
            contacts_prevented: self.seen.contacts,
            contacts_prevented_total: self.seen_total[1],
        }
    }

    /// Particles inside the closed mesh of any object, looking only at the triangles of the
    /// leaves along each test ray, until `work` runs out.
    fn particles_inside_objects(&self, work: &mut Work) -> u32 {
        let mut inside = 0;
        let mut seen = Vec::new();
        for field in &self.objects[1..] {
            for p in self.particles.positions() {
                match field.contains_within(field.to_local(*p), &mut seen, work) {
                    Some(found) => inside += found as u32,
                    None => return inside,
                }
            }
        }
        inside
    }

    /// Moving bodies touching the terrain, and pairs of bodies (one of them moving) touching
    /// each other, now, by exact triangle tests (against the other's leaves' triangles), until
    /// `work` runs out. Obstacles stay where the scene put them, so they are not checked
    /// against the terrain or each other.
    fn intersections(&self, work: &mut Work) -> u32 {
        let mut count = 0;
        let (mut triangles_in_world, mut triangles_in_local) = (Vec::new(), Vec::new());
        for (i, a) in self.bodies.iter().enumerate() {
            if work.exhausted() {
                break;
            }
            a.triangles_in_world(a.pose(), &mut triangles_in_world);
            if a.moving {
                // The heightfield's test looks at the cells under each triangle: a few each.
                if !work.take(triangles_in_world.len() as u64) {
                    break;
                }
                count += self.terrain.touches(&triangles_in_world) as u32;
            }
            for (j, b) in self.bodies.iter().enumerate().skip(i + 1) {
                if !(a.moving || b.moving) {
                    continue;
                }
                let other = &self.objects[j + 1];
                other.triangles_to_local(&triangles_in_world, &mut triangles_in_local);
                match other.first_contact_within(&triangles_in_local, work) {
                    Some(contact) => count += contact.is_some() as u32,
                    None => return count,
                }
            }
        }
        count
    }
}

/// How much the exact checks of one `World::stats` may do in all, in triangles looked at (a
/// ray or triangle test each, and the leaf lists gathered): about 50 ms natively. On the app's
/// scenes they need a small part of it; a scene of 64 large objects in a dense cloud needs far
/// more, and its stats stay quick.
pub const STATS_WORK: u64 = 2_000_000;

/// What a bounded computation may still do (`STATS_WORK`).
pub struct Work {
    left: u64,
    exhausted: bool,
}

impl Work {
    pub fn new(units: u64) -> Self {
        Self {
            left: units,
            exhausted: false,
        }
    }

    /// Takes `units` if they are left; once they are not, nothing more is taken.
    pub fn take(&mut self, units: u64) -> bool {
        if self.exhausted || units > self.left {
            self.exhausted = true;
            return false;
        }
        self.left -= units;
        true
    }

    pub fn exhausted(&self) -> bool {
        self.exhausted
    }
}
