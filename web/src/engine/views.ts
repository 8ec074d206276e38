// Typed-array views into the WASM module's memory. Each is made fresh for one read and never
// kept: memory growth detaches every earlier view of `memory.buffer`, and particle positions
// move to a new buffer whenever the core re-sorts them (crate/wasm/src/lib.rs says when
// each pointer stays valid).

/** Floats per leaf in `Engine.leavesPtr()`: min.xyz, size, depth, count, direction.xyz, magnitude.
 * Keep in sync with LEAF_STRIDE in crate/wasm/src/lib.rs; the worker checks it at start-up. */
export const LEAF_STRIDE = 10;

/** Floats per object pose: position.xyz, rotation.xyzw. Keep in sync with POSE_STRIDE in
 * crate/wasm/src/lib.rs; the worker checks it at start-up. */
export const POSE_STRIDE = 7;

/** Where a leaf's numbers are among its LEAF_STRIDE floats (the size follows min.xyz, and the
 * magnitude the direction). */
export const Leaf = {
  MIN_X: 0,
  SIZE: 3,
  DEPTH: 4,
  COUNT: 5,
  DIR_X: 6,
  MAGNITUDE: 9,
} as const;

/** A copy of `length` floats at `ptr`: the copy can be transferred to another thread. */
export function copyFloats(memory: WebAssembly.Memory, ptr: number, length: number): Float32Array {
  return new Float32Array(memory.buffer, ptr, length).slice();
}

export function copyUints(memory: WebAssembly.Memory, ptr: number, length: number): Uint32Array {
  return new Uint32Array(memory.buffer, ptr, length).slice();
}

/** Copies `length` floats at `ptr` into `target` (which must be long enough). */
export function readFloatsInto(memory: WebAssembly.Memory, ptr: number, length: number, target: Float32Array): void {
  target.set(new Float32Array(memory.buffer, ptr, length));
}
