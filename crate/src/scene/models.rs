//! Meshes the project makes itself, so that a scene can name them: the airplane of the paper's
//! second demo (section 4, Figure 5) and a unit box. Both are closed, with outward faces.

use crate::geometry::Mesh;
use glam::Vec3;
use serde::{Deserialize, Serialize};

#[cfg_attr(feature = "schema", derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Model {
    /// A low-poly airplane about 4.7 units long and 4.4 across, nose towards +x, up +y.
    Airplane,
    /// The cube from -0.5 to 0.5 on every axis.
    Box,
}

impl Model {
    pub fn mesh(self) -> Mesh {
        let mut parts = Parts::default();
        match self {
            // Parts meet at faces but never overlap, so a point is inside the whole exactly when
            // it is inside one part, and the ray-parity test of `mesh_contains` holds for it.
            Model::Airplane => {
                parts.cuboid(Vec3::new(-2.0, -0.25, -0.25), Vec3::new(2.0, 0.25, 0.25));
                parts.nose(Vec3::new(2.0, 0.0, 0.0), 0.25, 0.7);
                // Swept, tapered wings and tailplanes (root chord, tip chord set back), and a
                // swept fin: the outline that reads as an airplane from far away.
                parts.wing(0.25, 2.2, (-0.6, 0.7), (-1.0, -0.4), 0.05);
                parts.wing(0.25, 0.95, (-2.0, -1.35), (-2.0, -1.7), 0.04);
                parts.hexahedron([
                    Vec3::new(-2.0, 0.25, -0.04),
                    Vec3::new(-1.2, 0.25, -0.04),
                    Vec3::new(-2.0, 1.0, -0.04),
                    Vec3::new(-1.65, 1.0, -0.04),
                    Vec3::new(-2.0, 0.25, 0.04),
                    Vec3::new(-1.2, 0.25, 0.04),
                    Vec3::new(-2.0, 1.0, 0.04),
                    Vec3::new(-1.65, 1.0, 0.04),
                ]);
            }
            Model::Box => parts.cuboid(Vec3::splat(-0.5), Vec3::splat(0.5)),
        }
        Mesh::new(parts.positions, parts.triangles).expect("built-in models are valid")
    }
}

#[derive(Default)]
struct Parts {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
}

impl Parts {
    /// A box, its faces counter-clockwise seen from outside.
    fn cuboid(&mut self, min: Vec3, max: Vec3) {
        self.hexahedron(std::array::from_fn(|i| {
            let pick = |bit: usize, lo: f32, hi: f32| if i >> bit & 1 == 1 { hi } else { lo };
            Vec3::new(
                pick(0, min.x, max.x),
                pick(1, min.y, max.y),
                pick(2, min.z, max.z),
            )
        }))
    }

    /// Six planar faces on eight corners numbered as a box's (bit 0 = the +x side, bit 1 =
    /// +y, bit 2 = +z), its faces counter-clockwise seen from outside.
    fn hexahedron(&mut self, corners: [Vec3; 8]) {
        let base = self.positions.len() as u32;
        self.positions.extend(corners);
        const QUADS: [[u32; 4]; 6] = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        for q in QUADS {
            self.triangles.push([base + q[0], base + q[1], base + q[2]]);
            self.triangles.push([base + q[0], base + q[2], base + q[3]]);
        }
    }

    /// A pair of flat wings, `thickness` either side of y = 0, from the fuselage's sides at
    /// |z| = `root` out to |z| = `tip`, each edge running from its root's (trailing, leading)
    /// x to its tip's.
    fn wing(
        &mut self,
        root: f32,
        tip: f32,
        at_root: (f32, f32),
        at_tip: (f32, f32),
        thickness: f32,
    ) {
        for side in [1.0f32, -1.0] {
            // The corner with bit 2 set is on the +z side: the tip on the right, the root on the left.
            let (near, far) = if side > 0.0 {
                ((root, at_root), (tip, at_tip))
            } else {
                ((-tip, at_tip), (-root, at_root))
            };
            self.hexahedron(std::array::from_fn(|i| {
                let (z, (trailing, leading)) = if i & 4 == 0 { near } else { far };
                let x = if i & 1 == 0 { trailing } else { leading };
                let y = if i & 2 == 0 { -thickness } else { thickness };
                Vec3::new(x, y, z)
            }));
        }
    }

    /// A square pyramid on the plane x = `at.x`, of half width `half`, pointing `length` along +x.
    fn nose(&mut self, at: Vec3, half: f32, length: f32) {
        let base = self.positions.len() as u32;
        for (y, z) in [(-half, -half), (half, -half), (half, half), (-half, half)] {
            self.positions.push(at + Vec3::new(0.0, y, z));
        }
        self.positions.push(at + Vec3::new(length, 0.0, 0.0));
        let tip = base + 4;
        for i in 0..4 {
            self.triangles.push([base + i, base + (i + 1) % 4, tip]);
        }
        self.triangles.push([base, base + 3, base + 2]);
        self.triangles.push([base, base + 2, base + 1]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::mesh_contains;

    /// The signed volume (sum of `a . (b x c) / 6` over the faces) is the true volume only if
    /// every face points outward.
    fn signed_volume(mesh: &Mesh) -> f32 {
        mesh.triangles()
            .map(|t| t.0[0].dot(t.0[1].cross(t.0[2])) / 6.0)
            .sum()
    }

    #[test]
    fn models_are_closed_with_outward_faces() {
        assert!((signed_volume(&Model::Box.mesh()) - 1.0).abs() < 1e-5);
        // Fuselage 4 x 0.5 x 0.5, nose 0.5^2 x 0.7 / 3; trapezoids (mean chord x span x
        // thickness): wings 2 x (1.3 + 0.6) / 2 x 1.95 x 0.1, tailplane halves
        // 2 x (0.65 + 0.3) / 2 x 0.7 x 0.08, fin (0.8 + 0.35) / 2 x 0.75 x 0.08.
        let expected = 1.0 + 0.175 / 3.0 + 0.18525 * 2.0 + 0.0266 * 2.0 + 0.0345;
        assert!((signed_volume(&Model::Airplane.mesh()) - expected).abs() < 1e-4);
        let airplane = Model::Airplane.mesh();
        assert_eq!(airplane.triangle_count(), 6 * 12 + 6);
        let b = airplane.bounds();
        assert_eq!(
            (b.min.x, b.max.x, b.min.z, b.max.z, b.max.y),
            (-2.0, 2.7, -2.2, 2.2, 1.0)
        );
        assert!(mesh_contains(&airplane, &b, Vec3::new(0.0, 0.0, 0.0)));
        assert!(
            mesh_contains(&airplane, &b, Vec3::new(-0.4, 0.0, 1.5)),
            "in the wing"
        );
    }
}
