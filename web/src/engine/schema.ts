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

export type Camera = { "kind": "follow", object: number, } | { "kind": "orbit", position: [number, number, number], target: [number, number, number], } | { "kind": "fixed", position: [number, number, number], target: [number, number, number], };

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

export type Stats = { particles: number, steps: number, leaves: number, tree_depth: number, tree_bytes: number, 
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
