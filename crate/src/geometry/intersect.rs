//! Exact collision checks that do not rely on the fields: triangle–triangle intersection between
//! object meshes, and whether a point lies inside a closed mesh. They measure how well the
//! paper's avoidance works ("collision avoidance is not absolutely guaranteed by this technique",
//! section 3); nothing steers by them.

use super::{Aabb, Mesh, Pose, Primitive, Triangle};
use glam::Vec3;

/// Whether two triangles share a point: the separating-axis test on the two face normals and the
/// nine edge-by-edge cross products, and, for triangles in one plane, the six in-plane edge
/// normals. Touching counts.
pub fn triangles_intersect(a: &Triangle, b: &Triangle) -> bool {
    let edges = |t: &Triangle| [t.0[1] - t.0[0], t.0[2] - t.0[1], t.0[0] - t.0[2]];
    let (ea, eb) = (edges(a), edges(b));
    let (na, nb) = (a.cross(), b.cross());
    let separates = |axis: Vec3| {
        let project = |t: &Triangle| {
            let p = [axis.dot(t.0[0]), axis.dot(t.0[1]), axis.dot(t.0[2])];
            (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]))
        };
        let ((a0, a1), (b0, b1)) = (project(a), project(b));
        a1 < b0 || b1 < a0
    };
    if separates(na) || separates(nb) {
        return false;
    }
    let scale = na.length() * nb.length();
    let parallel = na.cross(nb).length_squared() <= 1e-12 * scale * scale;
    if parallel {
        // Coplanar (the normal axes did not separate them): the in-plane edge normals decide.
        return !ea
            .iter()
            .map(|e| na.cross(*e))
            .chain(eb.iter().map(|e| nb.cross(*e)))
            .any(separates);
    }
    for e in ea {
        for f in eb {
            let axis = e.cross(f);
            if axis.length_squared() > 1e-12 * e.length_squared() * f.length_squared()
                && separates(axis)
            {
                return false;
            }
        }
    }
    true
}

/// Whether two posed meshes intersect anywhere. The triangles of `b` near `a`'s bounds are the
/// only candidates, so a small object against a large terrain costs one pass over the terrain's
/// triangle bounds.
pub fn meshes_intersect(a: &Mesh, world_from_a: &Pose, b: &Mesh, world_from_b: &Pose) -> bool {
    let b_from_a = world_from_b.inverse() * *world_from_a;
    let a_in_b: Vec<Triangle> = a
        .triangles()
        .map(|t| Triangle(t.0.map(|p| b_from_a.transform_point(p))))
        .collect();
    let Some(a_bounds) = a_in_b.iter().map(|t| t.bounds()).reduce(Aabb::union) else {
        return false;
    };
    b.triangles()
        .filter(|t| t.bounds().overlaps(&a_bounds))
        .any(|tb| {
            let bb = tb.bounds();
            a_in_b
                .iter()
                .any(|ta| ta.bounds().overlaps(&bb) && triangles_intersect(ta, &tb))
        })
}

/// Whether a point is inside a closed mesh: the parity of the crossings of a ray from it. For
/// meshes that are not closed the answer has no meaning. The ray is a fixed, slightly skewed
/// direction, so it does not run along the edges of axis-aligned models.
pub fn mesh_contains(mesh: &Mesh, bounds: &Aabb<Vec3>, point_in_local: Vec3) -> bool {
    if !bounds.contains(point_in_local) {
        return false;
    }
    let dir = Vec3::new(0.211_324_87, 0.577_350_3, 0.788_675_1);
    mesh.triangles()
        .filter(|t| ray_hits(point_in_local, dir, t))
        .count()
        % 2
        == 1
}

/// Möller–Trumbore: whether the ray `origin + s dir`, `s > 0`, crosses the triangle.
pub fn ray_hits(origin: Vec3, dir: Vec3, t: &Triangle) -> bool {
    let [a, b, c] = t.0;
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return false;
    }
    let inv = 1.0 / det;
    let s = origin - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) * inv;
    v >= 0.0 && u + v <= 1.0 && e2.dot(q) * inv > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Quat;

    fn tri(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Triangle {
        Triangle([a.into(), b.into(), c.into()])
    }

    #[test]
    fn crossing_touching_and_apart() {
        let floor = tri([0., 0., 0.], [4., 0., 0.], [0., 0., 4.]);
        // Pierces the floor at (1, 0, 1).
        let spike = tri([1., -1., 1.], [1., 1., 1.], [1.5, 1., 1.]);
        assert!(triangles_intersect(&floor, &spike));
        // The same spike moved up so it only touches the floor at a vertex.
        let touching = tri([1., 0., 1.], [1., 2., 1.], [1.5, 2., 1.]);
        assert!(triangles_intersect(&floor, &touching));
        let above = tri([1., 0.1, 1.], [1., 2., 1.], [1.5, 2., 1.]);
        assert!(!triangles_intersect(&floor, &above));
        // Beyond the floor's hypotenuse x + z = 4: its plane crosses the floor's, the triangles do not.
        let beside = tri([3., -1., 3.], [3., 1., 3.], [3.5, 1., 3.]);
        assert!(!triangles_intersect(&floor, &beside));
    }

    #[test]
    fn coplanar_triangles() {
        let a = tri([0., 0., 0.], [2., 0., 0.], [0., 0., 2.]);
        let overlapping = tri([1., 0., 0.5], [3., 0., 0.5], [1., 0., 2.5]);
        let apart = tri([2., 0., 2.], [4., 0., 2.], [2., 0., 4.]);
        assert!(triangles_intersect(&a, &overlapping));
        assert!(!triangles_intersect(&a, &apart));
    }

    /// The cube [0, 1]^3: the built-in box moved by half its side.
    fn unit_cube() -> Mesh {
        let cube = crate::scene::Model::Box.mesh();
        let moved = cube.positions().iter().map(|p| *p + 0.5).collect();
        Mesh::new(moved, cube.indices().to_vec()).unwrap()
    }

    #[test]
    fn posed_meshes_and_points_inside() {
        let cube = unit_cube();
        let at = |x: f32| Pose::new(Quat::IDENTITY, Vec3::new(x, 0.0, 0.0));
        assert!(meshes_intersect(&cube, &at(0.0), &cube, &at(0.5)));
        assert!(!meshes_intersect(&cube, &at(0.0), &cube, &at(1.5)));
        // A cube turned 45 degrees about y is a diamond in plan, its corner at the pose's origin.
        // With that corner at (0.8, 1.6) in xz its bounds overlap the unit cube's, but its edge
        // towards the cube is at z = 1.4 where x = 1: apart. At (0.3, 1.2) the edge passes
        // (0.8, 0.7), inside the cube.
        let turned = |x: f32, z: f32| {
            Pose::new(
                Quat::from_rotation_y(std::f32::consts::FRAC_PI_4),
                Vec3::new(x, 0.0, z),
            )
        };
        assert!(!meshes_intersect(&cube, &at(0.0), &cube, &turned(0.8, 1.6)));
        assert!(meshes_intersect(&cube, &at(0.0), &cube, &turned(0.3, 1.2)));
        let bounds = cube.bounds();
        assert!(mesh_contains(&cube, &bounds, Vec3::splat(0.5)));
        assert!(mesh_contains(&cube, &bounds, Vec3::new(0.9, 0.1, 0.5)));
        assert!(!mesh_contains(&cube, &bounds, Vec3::new(1.2, 0.5, 0.5)));
        assert!(!mesh_contains(&cube, &bounds, Vec3::new(0.5, -0.01, 0.5)));
    }
}
