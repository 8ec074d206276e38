//! The scenes the app offers and the benchmarks run: the paper's two demos (section 4: the
//! cloud over terrain, Figure 4; the airplane through a canyon, Figure 5), their variants, and
//! the benchmark scene.

use super::{
    Camera, Emitter, EmitterShape, ObjectSpec, SCENE_VERSION, Scene, StepSettings, TerrainPreset,
    TerrainSpec,
};
use crate::field::{FieldKind, Region, UniformField};
use crate::tree::TreeParams;
use glam::Vec3;

impl Default for Scene {
    /// The paper's first demo (section 4, Figure 4): a cloud blown by wind over a valley and a
    /// ridge, with gravity over the whole scene. The numbers are chosen for how the cloud moves:
    ///
    /// - N = 1: with N = 8, a cell 7 units on a side that catches only the tops of a few bumps
    ///   of the flat ground is a surface leaf, ten times as strong as the empty leaves around it
    ///   (section 3) throughout its 7 units, and throws the particles that drift into it 20
    ///   units up (the jet of earlier versions). With N = 1 every cell that holds more than one
    ///   triangle is split, so a surface leaf is about as small as the triangles it holds.
    /// - strength 1.8: the push of an empty leaf (strength x depth) beats gravity from depth 6
    ///   down, so the cloud floats within a depth-5 cell (7 units) of the ground, where the
    ///   paper's cloud "deforms to roughly follow the contour of the terrain". At strength 2 it
    ///   beat gravity from depth 5, in cells of 14 units: the cloud rode at whatever height the
    ///   14-unit grid put their tops, and a slope rising into the next cell lifted it 14 more.
    /// - drag 2 with a wind of 12 (a steady speed of 6 units a second over flat ground): the
    ///   cloud follows the field rather than overshooting it, so rising ground lifts it instead
    ///   of throwing it; it reaches the ridge after about 10 seconds (600 steps).
    fn default() -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::ValleyRidge,
            seed: 1,
            size: 100.0,
            resolution: 65,
            amplitude: 14.0,
        };
        Self {
            version: SCENE_VERSION,
            terrain,
            fields: vec![
                UniformField {
                    kind: FieldKind::Gravity,
                    acceleration: Vec3::new(0.0, -9.8, 0.0),
                    region: None,
                },
                UniformField {
                    kind: FieldKind::Wind,
                    acceleration: Vec3::new(-12.0, 0.0, 0.0),
                    region: None,
                },
            ],
            emitters: vec![Emitter {
                count: 10_000,
                seed: 7,
                shape: EmitterShape::Ball {
                    center: Vec3::new(40.0, 8.0, 0.0),
                    radius: 7.0,
                },
            }],
            tree: TreeParams {
                max_per_leaf: 1,
                strength: 1.8,
                ..TreeParams::default()
            },
            step: StepSettings {
                dt: 1.0 / 60.0,
                substeps: 2,
                drag: 2.0,
                guard: true,
            },
            objects: Vec::new(),
            camera: Camera::overview(&terrain),
        }
    }
}

impl Scene {
    /// The benchmark scene of the project's performance targets, the same natively and in the
    /// browser: the `Sines` terrain of 256 x 256 vertices over 100 x 100 units (130,050
    /// triangles), N = 8, max depth 10, dead space 6, and 100,000 particles spread uniformly
    /// within 6 units above the surface, in random order. Gravity is its only uniform field, so
    /// the particles settle over the terrain and every step costs about the same: a wind would
    /// blow them off it during a long benchmark.
    pub fn benchmark() -> Self {
        let default = Self::default();
        let terrain = TerrainSpec {
            preset: TerrainPreset::Sines,
            seed: 0,
            size: 100.0,
            resolution: 256,
            amplitude: 1.0,
        };
        Self {
            fields: default
                .fields
                .iter()
                .filter(|f| f.kind == FieldKind::Gravity)
                .copied()
                .collect(),
            terrain,
            camera: Camera::overview(&terrain),
            tree: TreeParams {
                max_per_leaf: 8,
                max_depth: 10,
                dead_space: 6.0,
                ..TreeParams::default()
            },
            emitters: vec![Emitter {
                count: 100_000,
                seed: 1,
                shape: EmitterShape::Blanket { thickness: 6.0 },
            }],
            // The step of the benchmark as first measured, whatever the demo's settings.
            step: StepSettings {
                dt: 1.0 / 60.0,
                substeps: 1,
                drag: 1.0,
                guard: true,
            },
            ..default
        }
    }

    /// The paper's second demo (section 4, Figure 5): an airplane at the mouth of a winding
    /// canyon, with gravity over the whole scene and a driving force that pushes along the
    /// canyon: a chain of uniform boxes down its course, each pushing along the course where it
    /// is, so the airplane is steered by the walls' fields only where it strays.
    ///
    /// A box every 5 units, so that the push turns with the bends: with boxes 14 units long the
    /// push at a bend still pointed the old way and carried the airplane into the outer wall,
    /// whose surface leaves (ten times as strong) threw it out of the canyon. Drag 2 with a
    /// drive of 10 keeps the cruising speed of 5 units a second and damps what a wall gives.
    pub fn canyon(seed: u32) -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::Canyon,
            seed,
            size: 200.0,
            resolution: 129,
            amplitude: 40.0,
        };
        let start = terrain.size * -0.5 + 12.0;
        let airplane = ObjectSpec::airplane(
            "Airplane",
            terrain.above_canyon_floor(start, 6.0),
            terrain.along_canyon(start) * 6.0,
        );
        let mut scene = Self::flight(terrain, vec![airplane]);
        scene.fields.truncate(1);
        scene.fields.extend(canyon_drive(&terrain, 40, 10.0));
        scene.step.drag = 2.0;
        scene
    }

    /// Three airplanes in the canyon, one behind another, 22 units apart: farther than the
    /// follow camera sits behind the leader, and far enough that when they bunch up in a bend
    /// one's field never throws the next against a wall.
    pub fn squadron(seed: u32) -> Self {
        let mut scene = Self::canyon(seed);
        let terrain = scene.terrain;
        let last = terrain.size * -0.5 + 12.0;
        scene.objects = (0..3)
            .map(|i| {
                let x = last + 22.0 * (2 - i) as f32;
                ObjectSpec::airplane(
                    &format!("Airplane {}", i + 1),
                    terrain.above_canyon_floor(x, 6.0),
                    terrain.along_canyon(x) * 6.0,
                )
            })
            .collect();
        scene
    }

    /// Two airplanes on a head-on course, 3 units apart across it so that their wings (4.4 units
    /// across) overlap by 1.4, high over the
    /// terrain (out of its field) with no gravity: each flies on its own thrust, and only their
    /// fields keep them apart as they meet.
    pub fn head_on() -> Self {
        let terrain = TerrainSpec {
            preset: TerrainPreset::Rolling,
            seed: 3,
            size: 120.0,
            resolution: 65,
            amplitude: 2.0,
        };
        let flying = |name: &str, x: f32, z: f32, vx: f32| ObjectSpec {
            thrust: 9.0,
            ..ObjectSpec::airplane(name, Vec3::new(x, 80.0, z), Vec3::new(vx, 0.0, 0.0))
        };
        let objects = vec![
            flying("West", -40.0, 1.5, 6.0),
            flying("East", 40.0, -1.5, -6.0),
        ];
        let mut scene = Self::flight(terrain, objects);
        scene.fields.clear();
        scene
    }

    /// A flight scene: gravity, a driving force along +x, no cloud. The terrain's field is
    /// weaker than the cloud's, so that strength x depth balances gravity at depth 7, a few
    /// units over the ground, and the heavier hits of a whole airplane stay gentle.
    fn flight(terrain: TerrainSpec, objects: Vec<ObjectSpec>) -> Self {
        let default = Self::default();
        Self {
            tree: TreeParams {
                strength: 1.4,
                ..TreeParams::default()
            },
            terrain,
            fields: vec![
                default.fields[0],
                UniformField {
                    kind: FieldKind::Drive,
                    acceleration: Vec3::new(5.0, 0.0, 0.0),
                    region: None,
                },
            ],
            emitters: Vec::new(),
            step: StepSettings {
                drag: 1.5,
                ..default.step
            },
            camera: Camera::default_for(&terrain, &objects),
            objects,
            ..default
        }
    }
}

/// `boxes` driving-force boxes along the canyon of `terrain`, each pushing with `strength`
/// along the canyon's course at its middle, covering the canyon's width and height. The last
/// reaches a quarter of the terrain past its end, so that airplanes through the canyon fly on
/// out of the scene instead of slowing down in the way of the ones behind.
fn canyon_drive(terrain: &TerrainSpec, boxes: usize, strength: f32) -> Vec<UniformField> {
    let half = terrain.size * 0.5;
    let length = terrain.size / boxes as f32;
    let center = |x: f32| terrain.canyon_center(x).unwrap_or(0.0);
    (0..boxes)
        .map(|i| {
            let x0 = -half + i as f32 * length;
            let x1 = if i + 1 == boxes {
                half + 0.25 * terrain.size
            } else {
                x0 + length
            };
            let zs = (0..=8).map(|k| center(x0 + (x1 - x0) * k as f32 / 8.0));
            let (z0, z1) = zs.fold((f32::MAX, f32::MIN), |(lo, hi), z| (lo.min(z), hi.max(z)));
            let course = terrain.along_canyon(0.5 * (x0 + x1.min(half)));
            UniformField {
                kind: FieldKind::Drive,
                acceleration: course * strength,
                region: Some(Region {
                    min: Vec3::new(x0, -20.0, z0 - 0.15 * terrain.size),
                    max: Vec3::new(x1, terrain.amplitude * 2.0, z1 + 0.15 * terrain.size),
                }),
            }
        })
        .collect()
}
