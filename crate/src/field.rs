//! Uniform box fields: "a uni-directional vector field in which all vectors inside this field
//! have directions pointing" one way (paper section 4). Gravity over the whole scene, wind, and
//! the driving force that pushes the airplane through the canyon are all this one thing.

use crate::geometry::Aabb;
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// What a uniform field stands for. The kind changes only how it is named and drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub enum FieldKind {
    Gravity,
    Wind,
    Drive,
}

/// A constant acceleration inside a box, or everywhere when `region` is `None`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct UniformField {
    pub kind: FieldKind,
    /// Acceleration, in units per second squared; particles have unit mass.
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub acceleration: Vec3,
    #[serde(default)]
    pub region: Option<Region>,
}

/// A field's box in world space, as the scene stores it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
pub struct Region {
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub min: Vec3,
    #[cfg_attr(feature = "schema", ts(type = "[number, number, number]"))]
    pub max: Vec3,
}

impl From<Region> for Aabb<Vec3> {
    fn from(r: Region) -> Self {
        Aabb::new(r.min, r.max)
    }
}

/// The uniform fields of a scene, arranged for the per-particle loop: the ones that act
/// everywhere are summed once, only boxed ones are tested per point. The sum starts at +0, so
/// no component of an acceleration it gives is -0 (a sum is -0 only when both terms are): the
/// particles' pass adds a kept leaf's force of +0 to it unconditionally (`Mover::chunk_pass`).
#[derive(Clone, Debug, Default)]
pub struct FieldSet {
    everywhere: Vec3,
    boxed: Vec<(Aabb<Vec3>, Vec3)>,
}

impl FieldSet {
    pub fn new(fields: &[UniformField]) -> Self {
        let mut set = Self::default();
        for f in fields {
            match f.region {
                None => set.everywhere += f.acceleration,
                Some(r) => set.boxed.push((r.into(), f.acceleration)),
            }
        }
        set
    }

    #[inline]
    pub fn acceleration_at(&self, p: Vec3) -> Vec3 {
        self.by_value().acceleration_at(p)
    }

    /// The fields by value, for a loop over many particles.
    pub(crate) fn by_value(&self) -> Fields<'_> {
        Fields {
            everywhere: self.everywhere,
            boxed: &self.boxed,
        }
    }
}

/// A `FieldSet` by value: a loop over the particles keeps the sum of the fields that act
/// everywhere, and where the boxed ones are, in registers, instead of reading them again for
/// each particle (it cannot know that its writes leave the set as it was; LLVM's code for the
/// step read them four times a particle).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fields<'a> {
    everywhere: Vec3,
    boxed: &'a [(Aabb<Vec3>, Vec3)],
}

impl Fields<'_> {
    #[inline(always)]
    pub(crate) fn acceleration_at(&self, p: Vec3) -> Vec3 {
        let mut a = self.everywhere;
        for (b, acc) in self.boxed {
            if b.contains(p) {
                a += *acc;
            }
        }
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_add_up_inside_their_boxes_only() {
        let gravity = UniformField {
            kind: FieldKind::Gravity,
            acceleration: Vec3::new(0.0, -9.8, 0.0),
            region: None,
        };
        let wind = UniformField {
            kind: FieldKind::Wind,
            acceleration: Vec3::new(-3.0, 0.0, 0.0),
            region: Some(Region {
                min: Vec3::ZERO,
                max: Vec3::splat(10.0),
            }),
        };
        let set = FieldSet::new(&[gravity, wind]);
        assert_eq!(
            set.acceleration_at(Vec3::splat(5.0)),
            Vec3::new(-3.0, -9.8, 0.0)
        );
        assert_eq!(
            set.acceleration_at(Vec3::splat(10.0)),
            Vec3::new(-3.0, -9.8, 0.0)
        );
        assert_eq!(
            set.acceleration_at(Vec3::splat(11.0)),
            Vec3::new(0.0, -9.8, 0.0)
        );
    }

    #[test]
    fn no_component_of_an_acceleration_is_negative_zero() {
        // Fields of -0 everywhere and in a box: their sums are +0, so adding +0 to one (the
        // force outside an object's volume) gives the same bits.
        let minus_zero = Vec3::splat(-0.0);
        let everywhere = UniformField {
            kind: FieldKind::Gravity,
            acceleration: minus_zero,
            region: None,
        };
        let boxed = UniformField {
            region: Some(Region {
                min: Vec3::ZERO,
                max: Vec3::ONE,
            }),
            ..everywhere
        };
        for fields in [&[][..], &[everywhere], &[everywhere, boxed], &[boxed]] {
            let set = FieldSet::new(fields);
            for p in [Vec3::splat(0.5), Vec3::splat(2.0)] {
                let a = set.acceleration_at(p);
                let bits = a.to_array().map(f32::to_bits);
                assert_eq!(bits, [0; 3], "{} fields at {p}", fields.len());
                assert_eq!((a + Vec3::ZERO).to_array().map(f32::to_bits), bits);
            }
        }
    }
}
