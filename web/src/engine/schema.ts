// Generated from the Rust definitions in crate/ by crate/tests/schema.rs. Do not edit:
// change the Rust types, then run `UPDATE_SCHEMA=1 cargo test --features schema --test schema`.

export type Scene = { version: number, terrain: TerrainSpec, 
/**
 * Uniform fields: gravity, wind, driving forces.
 */
fields: Array<UniformField>, 
/**
 * Clouds of particles.
 */
emitters: Array<Emitter>, 
/**
 * The terrain's octree field.
 */
tree: TreeParams, step: StepSettings, 
/**
 * Objects with fields of their own: airplanes, obstacles, imported models.
 */
objects: Array<ObjectSpec>, 
/**
 * Where the scene is seen from. The engine ignores it; the page that shows the scene
 * starts there.
 */
camera: Camera, };

export type TerrainSpec = { preset: TerrainPreset, seed: number, size: number, 
/**
 * Vertices per side.
 */
resolution: number, 
/**
 * Height scale.
 */
amplitude: number, };

export type TerrainPreset = "valley_ridge" | "rolling" | "canyon" | "sines";

export type UniformField = { kind: FieldKind, 
/**
 * Acceleration, in units per second squared; particles have unit mass.
 */
acceleration: [number, number, number], region: Region | null, };

export type FieldKind = "gravity" | "wind" | "drive";

export type Region = { min: [number, number, number], max: [number, number, number], };

export type Emitter = { count: number, seed: number, shape: EmitterShape, };

export type EmitterShape = { "kind": "ball", center: [number, number, number], radius: number, } | { "kind": "blanket", thickness: number, };

export type StepSettings = { dt: number, substeps: number, 
/**
 * Linear drag: an acceleration of `-drag * velocity`.
 */
drag: number, 
/**
 * Whether the exact guard stops what the field lets through (`world::guard`), so that no
 * particle or object ever crosses a surface. Off shows the paper's field alone.
 */
guard: boolean, };

export type ObjectSpec = { 
/**
 * Shown in the interface.
 */
name: string, mesh: MeshSource, 
/**
 * A moving object is pushed by the uniform fields and, through the hit test, by every other
 * object's field; a static one only pushes.
 */
moving: boolean, position: [number, number, number], 
/**
 * A unit quaternion, `[x, y, z, w]`. A moving object's orientation follows its velocity.
 */
rotation: [number, number, number, number], 
/**
 * Uniform scale of the mesh.
 */
scale: number, 
/**
 * The starting velocity of a moving object.
 */
velocity: [number, number, number], 
/**
 * A moving object's own engine: an acceleration along its velocity. The paper's airplane
 * has none and is pushed by a driving field; objects on crossing courses need their own.
 */
thrust: number, 
/**
 * The object's own octree field, built once in its own frame.
 */
tree: TreeParams, 
/**
 * The paper's optional tessellation before the tree is built: the longest edge wanted.
 */
tessellate: number | null, };

export type MeshSource = { "kind": "builtin", model: Model, } | { "kind": "imported", name: string, url: string | null, };

export type Model = "airplane" | "box";

export type Camera = { "kind": "follow", object: number, } | { "kind": "overhead", object: number, } | { "kind": "orbit", position: [number, number, number], target: [number, number, number], } | { "kind": "fixed", position: [number, number, number], target: [number, number, number], };

export type TreeParams = { 
/**
 * N of the N-objects tree: a cell with more pieces than this is split.
 */
max_per_leaf: number, 
/**
 * The deepest level; the root is depth 1. Cells at this depth are leaves whatever they hold.
 */
max_depth: number, 
/**
 * The user-set "dead space" between the object's bounds and the faces of the surrounding cube.
 */
dead_space: number, 
/**
 * Magnitude per level of depth: a leaf at depth `d` has magnitude `strength * d`.
 */
strength: number, 
/**
 * Extra factor in leaves that hold surface; the paper uses an order of magnitude.
 */
surface_multiplier: number, };

export type Stats = { particles: number, steps: number, 
/**
 * The terrain's tree: its leaves, its depth and what it keeps (`Octree::memory_bytes`).
 */
terrain_leaves: number, terrain_depth: number, terrain_tree_bytes: number, 
/**
 * Particles inside an object's closed mesh (counted in `penetrations` too).
 */
inside_objects: number, 
/**
 * Objects touching the terrain or each other now, by exact triangle tests.
 */
intersections: number, 
/**
 * Whether the exact checks behind `inside_objects` and `intersections` looked at
 * everything; false when they ran out of their work budget (`STATS_WORK`), and those two
 * count only what was looked at.
 */
checks_complete: boolean, objects: number, 
/**
 * Whether the guard corrects what the field lets through (`StepSettings::guard`).
 */
guard: boolean, 
/**
 * Particle substeps of the last step that entered a surface and were stopped by the guard,
 * and since the particles were emitted (0 with the guard off, which checks nothing: the
 * penetrations say what the field alone lets through).
 */
crossings_prevented: number, crossings_prevented_total: number, 
/**
 * Body substeps of the last step shortened because the new pose touched another object or
 * the terrain, and since the scene started (0 with the guard off).
 */
contacts_prevented: number, contacts_prevented_total: number, 
/**
 * Particles above (or below) the terrain's grid, the ones measured.
 */
over_terrain: number, 
/**
 * Particles below the terrain surface.
 */
penetrations: number, 
/**
 * The least height of a particle above the surface; `None` with nothing over the terrain.
 */
min_clearance: number | null, 
/**
 * The mean height of particles above the surface.
 */
mean_clearance: number | null, 
/**
 * The mean position of all particles.
 */
center: [number, number, number], };

export type Clearance = { 
/**
 * Particles above (or below) the terrain's grid, the ones measured.
 */
over_terrain: number, 
/**
 * Particles below the terrain surface.
 */
penetrations: number, 
/**
 * The least height of a particle above the surface; `None` with nothing over the terrain.
 */
min_clearance: number | null, 
/**
 * The mean height of particles above the surface.
 */
mean_clearance: number | null, 
/**
 * The mean position of all particles.
 */
center: [number, number, number], };

export type Rebuilt = { terrain: boolean, 
/**
 * The terrain's octree field.
 */
field: boolean, particles: boolean, objects: boolean, };

export type Inspection = { point: [number, number, number], 
/**
 * Every object whose surrounding volume holds the point, the terrain first.
 */
trees: Array<TreeHere>, fields: Array<FieldHere>, 
/**
 * The acceleration of a particle there: the fields' and the trees' forces together.
 */
resultant: [number, number, number], 
/**
 * Where a particle released there at rest goes, one point per step for `PATH_SECONDS`.
 */
path: Array<[number, number, number]>, };

export type TreeHere = { 
/**
 * The scene's index of the object, or `None` for the terrain.
 */
object: number | null, name: string, world_from_local: Placement, max_per_leaf: number, 
/**
 * The leaf that holds the point.
 */
leaf: CellView, 
/**
 * For an empty leaf, its parent: the cell whose pieces gave it its direction.
 */
parent: CellView | null, 
/**
 * The leaf's repulsion, in world space: unit direction, magnitude, and the force.
 */
direction: [number, number, number], magnitude: number, force: [number, number, number], 
/**
 * The pieces whose normals were averaged for the direction (the leaf's own, or an empty
 * leaf's parent's), as indices of the mesh the tree was built from.
 */
averaged_from: Array<number>, 
/**
 * Those triangles in world space, 9 numbers each, the first `MAX_SHOWN_TRIANGLES`.
 */
triangles: Array<number>, 
/**
 * How many of `averaged_from` are not in `triangles`.
 */
triangles_left_out: number, 
/**
 * The build around the point, level by level from the root to the leaf's depth: the cells
 * next to the point's at each level, with their counts.
 */
levels: Array<Array<CellView>>, };

export type CellView = { depth: number, 
/**
 * Pieces that overlap the cell: against N (`max_per_leaf`), why it was split or not.
 */
count: number, min: [number, number, number], size: number, leaf: boolean, surface: boolean, };

export type Placement = { position: [number, number, number], 
/**
 * `[x, y, z, w]`.
 */
rotation: [number, number, number, number], };

export type FieldHere = { 
/**
 * Its index in the scene's `fields`.
 */
index: number, kind: FieldKind, acceleration: [number, number, number], };

export type BodyInspection = { object: number, name: string, position: [number, number, number], velocity: [number, number, number], 
/**
 * The objects whose volumes some of its samples are in.
 */
hits: Array<HitHere>, fields: Array<FieldHere>, 
/**
 * Its own engine's push.
 */
thrust: [number, number, number], resultant: [number, number, number], };

export type HitHere = { object: number | null, name: string, world_from_local: Placement, 
/**
 * The samples (triangle centroids) inside that object's volume, in world space.
 */
samples: Array<[number, number, number]>, 
/**
 * The leaves they fell in, each once, in that object's frame.
 */
leaves: Array<CellView>, 
/**
 * The greatest depth among them, whose magnitude the force takes (section 3).
 */
depth: number, force: [number, number, number], };

export type TreeMemory = { object: number | null, name: string, 
/**
 * What the tree keeps, its leaves' piece lists for the exact checks included. Byte counts
 * are doubles, as JSON numbers are: a dense grid of the deepest tree allowed has 2^57 cells.
 */
tree_bytes: number, 
/**
 * A dense grid of `(direction, magnitude)` at the finest leaf's size: what represents the
 * same field exactly.
 */
dense_finest_bytes: number, 
/**
 * A dense grid at the coarsest surface leaf's size: the same worst-case resolution at the
 * surface as the tree.
 */
dense_same_error_bytes: number, 
/**
 * The depth of the finest leaf, and the edge of its cell in the tree's units: the cells of
 * `dense_finest_bytes`.
 */
finest_depth: number, finest_cell: number, 
/**
 * The depth of the coarsest leaf that holds surface, and its cell's edge: the cells of
 * `dense_same_error_bytes`, whose worst error at the surface is the tree's.
 */
same_error_depth: number, same_error_cell: number, };
