//! The teaching view's quadtree (the paper's Figures 1-3) for JavaScript. Its trees are small
//! (tens of leaves) and rebuilt on every drag of a vertex, so results come back as copied arrays
//! rather than views into memory.

use glam::Vec2;
use octofield::figures::figure1;
use octofield::geometry::{Polyline, Vector};
use octofield::tree::{Cell, MAX_DEPTH, SurroundingVolume};
use octofield::world::trace;
use octofield::{Quadtree, TreeParams};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Floats per leaf in `Figure::leaves`: `min.xy, size, depth, coords.xy, count, averaged_from,
/// direction.xy, magnitude`. Keep in sync with `FIGURE_LEAF_STRIDE` in web/src/teach/figure.ts.
const LEAF_STRIDE: usize = 11;
/// Floats per node in `Figure::nodes`: `min.xy, size, depth, count, leaf (0 or 1)`.
const NODE_STRIDE: usize = 6;

#[wasm_bindgen(js_name = figureStrides)]
pub fn figure_strides() -> Vec<u32> {
    vec![LEAF_STRIDE as u32, NODE_STRIDE as u32]
}

#[derive(Serialize)]
struct Preset {
    vertices: Vec<f32>,
    closed: bool,
    params: TreeParams,
}

/// The object and tree parameters of the paper's Figure 1 (a 6-object quadtree of depth 4),
/// which Figures 2 and 3 show again with their force vectors and the parent rule, as JSON
/// `{ vertices, closed, params }`.
#[wasm_bindgen(js_name = figurePreset)]
pub fn figure_preset() -> String {
    let (polyline, params) = figure1();
    let preset = Preset {
        vertices: polyline
            .vertices()
            .iter()
            .flat_map(|v| v.to_array())
            .collect(),
        closed: polyline.is_closed(),
        params,
    };
    serde_json::to_string(&preset).expect("a preset always serialises")
}

/// The polyline through `vertices` (`x y x y ...`) and the tree parameters (`TreeParams` JSON).
fn shape(
    vertices: &[f32],
    closed: bool,
    params_json: &str,
) -> Result<(Polyline, TreeParams), JsError> {
    if !vertices.len().is_multiple_of(2) {
        return Err(JsError::new("vertices must come in x, y pairs"));
    }
    let params: TreeParams = serde_json::from_str(params_json)?;
    let points = vertices.chunks_exact(2).map(Vec2::from_slice).collect();
    Ok((Polyline::new(points, closed)?, params))
}

#[wasm_bindgen]
pub struct Figure {
    polyline: Polyline,
    tree: Quadtree,
}

#[wasm_bindgen]
impl Figure {
    /// A quadtree around the polyline through `vertices` (`x y x y ...`), with tree parameters
    /// as `TreeParams` JSON. Every bad input is an error naming what is wrong.
    #[wasm_bindgen(constructor)]
    pub fn new(vertices: &[f32], closed: bool, params_json: &str) -> Result<Figure, JsError> {
        let (polyline, params) = shape(vertices, closed, params_json)?;
        let tree = Quadtree::build(&polyline, &params)?;
        Ok(Figure { polyline, tree })
    }

    /// As `new`, in the square from `(x, y)` of side `size` rather than the one around the
    /// shape (the view holds it still while a vertex is dragged); segments outside it are left
    /// out of the tree.
    #[wasm_bindgen(js_name = inSquare)]
    pub fn in_square(
        vertices: &[f32],
        closed: bool,
        params_json: &str,
        x: f32,
        y: f32,
        size: f32,
    ) -> Result<Figure, JsError> {
        let (polyline, params) = shape(vertices, closed, params_json)?;
        if !(x.is_finite() && y.is_finite() && size.is_finite() && size > 0.0) {
            return Err(JsError::new(
                "the square must have a finite corner and a size above 0",
            ));
        }
        let volume = SurroundingVolume {
            min: Vec2::new(x, y),
            size,
        };
        let tree = Quadtree::build_in(&polyline, &params, volume)?;
        Ok(Figure { polyline, tree })
    }

    pub fn depth(&self) -> u8 {
        self.tree.depth()
    }

    /// `[min.x, min.y, size]` of the surrounding square.
    pub fn volume(&self) -> Vec<f32> {
        let v = self.tree.volume();
        vec![v.min.x, v.min.y, v.size]
    }

    /// `LEAF_STRIDE` floats per leaf, depth first.
    pub fn leaves(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.tree.leaf_count() * LEAF_STRIDE);
        for l in self.tree.leaves() {
            out.extend([
                l.bounds.min.x,
                l.bounds.min.y,
                l.bounds.size().axis(0),
                l.cell.depth as f32,
                l.cell.coords[0] as f32,
                l.cell.coords[1] as f32,
                l.count as f32,
                l.averaged_from as f32,
                l.direction.x,
                l.direction.y,
                l.magnitude,
            ]);
        }
        out
    }

    /// `NODE_STRIDE` floats per node, internal ones included, level by level.
    pub fn nodes(&self) -> Vec<f32> {
        let mut out = Vec::new();
        for n in self.tree.nodes() {
            let b = self.tree.cell_bounds(n.cell);
            let leaf = if n.leaf { 1.0 } else { 0.0 };
            out.extend([
                b.min.x,
                b.min.y,
                b.size().x,
                n.cell.depth as f32,
                n.count as f32,
                leaf,
            ]);
        }
        out
    }

    /// `x0 y0 x1 y1 nx ny` per segment (zero-length segments were dropped).
    pub fn segments(&self) -> Vec<f32> {
        use octofield::geometry::Primitive;
        let mut out = Vec::with_capacity(self.polyline.segments().len() * 6);
        for s in self.polyline.segments() {
            let n = s.normal();
            out.extend([s.0[0].x, s.0[0].y, s.0[1].x, s.0[1].y, n.x, n.y]);
        }
        out
    }

    /// The segments (indices into `segments`) that overlap the cell at `depth` with
    /// coordinates `(x, y)`: what a cell's direction was averaged from. Empty for a cell that
    /// does not exist.
    #[wasm_bindgen(js_name = piecesIn)]
    pub fn pieces_in(&self, depth: u8, x: u32, y: u32) -> Vec<u32> {
        let exists =
            (1..=MAX_DEPTH).contains(&depth) && x < 1 << (depth - 1) && y < 1 << (depth - 1);
        if !exists {
            return Vec::new();
        }
        let cell = Cell {
            depth,
            coords: [x, y, 0],
        };
        let pieces = self.tree.pieces_in(cell, self.polyline.segments());
        pieces.into_iter().map(|i| i as u32).collect()
    }

    /// The leaf at a point: `[depth, surface (0 or 1), direction.x, direction.y, magnitude]`,
    /// or empty outside the surrounding square.
    pub fn probe(&self, x: f32, y: f32) -> Vec<f32> {
        match self.tree.leaf_at(Vec2::new(x, y)) {
            None => Vec::new(),
            Some(l) => {
                let surface = if l.surface { 1.0 } else { 0.0 };
                vec![
                    l.depth as f32,
                    surface,
                    l.direction.x,
                    l.direction.y,
                    l.magnitude,
                ]
            }
        }
    }

    /// The path (`x y x y ...`) of a particle released at rest at a point, pushed by the field
    /// alone, for at most `steps` steps of 1/60 s with drag 1, until it leaves the square.
    pub fn trace(&self, x: f32, y: f32, steps: u32) -> Vec<f32> {
        let path = trace(
            &self.tree,
            Vec2::new(x, y),
            Vec2::ZERO,
            1.0 / 60.0,
            1.0,
            steps.min(10_000) as usize,
        );
        path.iter().flat_map(|p| p.to_array()).collect()
    }
}
