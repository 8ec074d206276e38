//! The work the benchmarks compare across native and WebAssembly, written once: the native
//! side of the comparison (crate/benches/side_by_side.rs) and the bench page's module
//! (crate/wasm/src/bench.rs) time these same blocks, and `npm run bench`
//! (scripts/bench-browser.mjs) asks the two for them in turns, a block of one and then a block
//! of the other, so that `wasm_native_ratio` compares one piece of work, done alike, at
//! nearly the same moment (this machine's speed drifts by 2-3x within minutes).

use crate::tree::{Allowance, Lists};
use crate::world::MORTON_EVERY;
use crate::{Mesh, Octree, Scene, World, WorldError};
use glam::Vec3;
use std::hint::black_box;

/// What a block times.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Work {
    /// The terrain's octree built as the world builds it (`Lists::CountsOnly`), `BUILDS` times.
    Build,
    /// Every emitted particle's leaf (`Tree::leaf_at`) and its force, summed, `PASSES` times.
    LeafAt,
    /// Steps of a running benchmark world, the guard on: `STEPS_TIMED`, one at a time.
    Step,
    /// As `Step`, the guard off (the paper's field alone): the guard's price beside it.
    StepGuardOff,
}

impl Work {
    /// The work a name of `npm run bench` stands for: `build`, `leaf_at`, `step` or
    /// `step_guard_off`.
    pub fn named(name: &str) -> Option<Self> {
        Some(match name {
            "build" => Self::Build,
            "leaf_at" => Self::LeafAt,
            "step" => Self::Step,
            "step_guard_off" => Self::StepGuardOff,
            _ => return None,
        })
    }
}

const BUILDS: usize = 3;
const PASSES: usize = 10;
/// Steps after a Morton re-sort (`MORTON_EVERY`) before the timed ones, as in a running world:
/// the first steps of a new world are slower, its memory not yet where the step wants it.
const WARM: usize = 8;
/// Steps before the timed ones: the particles sorted along the Morton curve once, then `WARM`.
const STEPS_BEFORE: usize = MORTON_EVERY as usize + WARM;
/// The steps up to the next re-sort, which they stay clear of (steps 25 to 31).
const STEPS_TIMED: usize = MORTON_EVERY as usize - WARM - 1;

/// The benchmark scene (`Scene::benchmark`), its terrain's mesh and tree, and the points
/// `leaf_at` looks up (its particles as emitted).
pub struct Bench {
    scene: Scene,
    mesh: Mesh,
    tree: Octree,
    points: Vec<Vec3>,
}

impl Bench {
    pub fn new() -> Result<Self, WorldError> {
        let scene = Scene::benchmark();
        let world = World::from_scene(&scene)?;
        Ok(Self {
            mesh: world.terrain_mesh().clone(),
            tree: world.terrain_tree().clone(),
            points: world.particles().positions().to_vec(),
            scene,
        })
    }

    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    pub fn tree(&self) -> &Octree {
        &self.tree
    }

    /// The terrain's tree, as the world builds it; its leaf count.
    pub fn build(&self) -> usize {
        let params = &self.scene.tree;
        let (allowance, lists) = (Allowance::MAX, Lists::CountsOnly);
        let tree = Octree::build_within(&self.mesh, params, allowance, lists, &mut |_| {});
        tree.expect("the benchmark terrain builds").leaf_count()
    }

    /// Every point's leaf force summed: what `leaf_at` costs where its answer is used.
    pub fn leaf_at_pass(&self) -> Vec3 {
        let leaves = self.points.iter().filter_map(|p| self.tree.leaf_at(*p));
        leaves.map(|leaf| leaf.force()).sum()
    }

    /// The milliseconds of each piece of one block of `work`, by the clock `now` (in
    /// milliseconds; the caller's, as native and the browser tell time differently).
    pub fn time(&self, work: Work, now: &mut dyn FnMut() -> f64) -> Vec<f64> {
        let mut timed = |f: &mut dyn FnMut()| {
            let start = now();
            f();
            now() - start
        };
        match work {
            Work::Build => (0..BUILDS)
                .map(|_| timed(&mut || _ = black_box(self.build())))
                .collect(),
            Work::LeafAt => (0..PASSES)
                .map(|_| timed(&mut || _ = black_box(self.leaf_at_pass())))
                .collect(),
            Work::Step | Work::StepGuardOff => {
                let mut scene = self.scene.clone();
                scene.step.guard = work == Work::Step;
                let mut world = World::from_scene(&scene).expect("the benchmark scene builds");
                for _ in 0..STEPS_BEFORE {
                    world.step();
                }
                (0..STEPS_TIMED)
                    .map(|_| timed(&mut || world.step()))
                    .collect()
            }
        }
    }
}
