//! The integrator, shared by the world's particles and the teaching view's single probe:
//! semi-implicit Euler (velocity first, from the forces at the current position, then position
//! from the new velocity) with the linear drag taken implicitly, `v' = (v + a h) / (1 + drag h)`,
//! so that no drag setting can make it unstable.

use crate::geometry::{Primitive, Vector};
use crate::tree::Tree;
use glam::{Vec3, Vec3A};
use std::ops::{Add, AddAssign, Mul};

/// `1 / (1 + drag h)`: the implicit drag factor for a step of `h`.
#[inline(always)]
pub(crate) fn damping(drag: f32, h: f32) -> f32 {
    1.0 / (1.0 + drag * h)
}

#[inline(always)]
pub(crate) fn advance<V>(p: &mut V, v: &mut V, a: V, h: f32, damping: f32)
where
    V: Copy + Add<Output = V> + Mul<f32, Output = V> + AddAssign,
{
    *v = (*v + a * h) * damping;
    *p += *v * h;
}

/// `advance` for a particle of the world, giving its new position in SIMD lanes (glam's
/// `Vec3A`) for the kept leaf's compare that follows (`LeafKeeper::holds_lanes`). The step and
/// the floor it is measured against (`World::integrate_only`) both move particles by it.
///
/// In WebAssembly the move itself is made in lanes too (SIMD128), since `Vec3` is three floats
/// that V8's code moves one by one: the benchmark's step took 0.74-0.81 of the time (side by
/// side, in turns). Natively LLVM's code of the three floats is faster (in lanes the step took
/// 7 % longer), so there it stays. The same floats either way, lane by lane.
#[inline(always)]
pub(crate) fn advance_particle(p: &mut Vec3, v: &mut Vec3, a: Vec3, h: f32, damping: f32) -> Vec3A {
    if cfg!(target_arch = "wasm32") {
        let (mut p_lanes, mut v_lanes) = (Vec3A::from(*p), Vec3A::from(*v));
        advance(&mut p_lanes, &mut v_lanes, a.into(), h, damping);
        (*p, *v) = (p_lanes.into(), v_lanes.into());
        p_lanes
    } else {
        advance(p, v, a, h, damping);
        (*p).into()
    }
}

/// The path of one particle released at rest at `start` in one tree's field (plus a uniform
/// `acceleration`), for `steps` steps of `dt`, until it leaves the surrounding volume: the
/// teaching view's probe. The first point is `start`.
pub fn trace<P: Primitive>(
    tree: &Tree<P>,
    start: P::V,
    acceleration: P::V,
    dt: f32,
    drag: f32,
    steps: usize,
) -> Vec<P::V> {
    let damping = damping(drag, dt);
    let (mut p, mut v) = (start, P::V::ZERO);
    let mut path = vec![p];
    for _ in 0..steps {
        let Some(leaf) = tree.leaf_at(p) else { break };
        advance(&mut p, &mut v, acceleration + leaf.force(), dt, damping);
        path.push(p);
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Quadtree;
    use crate::geometry::Polyline;
    use crate::tree::TreeParams;
    use glam::Vec2;

    #[test]
    fn a_probe_above_a_floor_is_pushed_up_and_out() {
        // A floor from (-4, 0) to (4, 0), drawn right to left so its normal is +y.
        let floor = Polyline::new(vec![Vec2::new(4.0, 0.0), Vec2::new(-4.0, 0.0)], false).unwrap();
        let params = TreeParams {
            max_per_leaf: 1,
            dead_space: 2.0,
            ..TreeParams::default()
        };
        let tree = Quadtree::build(&floor, &params).unwrap();
        let path = trace(&tree, Vec2::new(0.5, 0.3), Vec2::ZERO, 0.02, 1.0, 2000);
        assert_eq!(path[0], Vec2::new(0.5, 0.3));
        assert!(
            path.windows(2).all(|w| w[1].y >= w[0].y),
            "it only ever rises"
        );
        let end = *path.last().unwrap();
        assert!(
            tree.leaf_at(end).is_none() || path.len() == 2001,
            "it leaves the volume"
        );
        assert!(
            end.y > 5.9,
            "out through the top of the volume, at y = 6: {end}"
        );
    }
}
