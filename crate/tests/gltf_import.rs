//! glTF import: fixtures built in code (`common/glb.rs`) so every count and bound below can be
//! worked out by hand, every way a file can be wrong gives its own typed error, and no bytes,
//! however broken, make `load` panic.

mod common;

use common::glb::{
    self, FLOAT, Gltf, LINES, TRIANGLES, UNSIGNED_BYTE, UNSIGNED_INT, UNSIGNED_SHORT, primitive,
    unit_cube,
};
use glam::Vec3;
use octofield::geometry::Primitive;
use octofield::import::limits::{MAX_JSON_CONTAINERS, MAX_TRIANGLES};
use octofield::import::{Import, ImportError, files_beside, load, load_with};
use serde_json::{Value, json};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

const TRIANGLE: [[f32; 3]; 3] = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.]];
const QUAD: [[f32; 3]; 4] = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
const QUAD_INDICES: [u32; 6] = [0, 1, 2, 0, 2, 3];

fn assert_near(got: Vec3, want: [f32; 3]) {
    assert!(
        (got - Vec3::from(want)).abs().max_element() < 1e-5,
        "got {got}, want {want:?}"
    );
}

fn assert_bounds(import: &Import, min: [f32; 3], max: [f32; 3]) {
    let bounds = import.mesh.bounds();
    assert_near(bounds.min, min);
    assert_near(bounds.max, max);
}

/// The error of a refused file, and its message as the user reads it.
fn refused(result: Result<Import, ImportError>) -> (ImportError, String) {
    match result {
        Err(error) => {
            let message = error.to_string();
            (error, message)
        }
        Ok(import) => panic!(
            "expected an error, got {} triangles",
            import.mesh.triangle_count()
        ),
    }
}

/// The description inside an error of one class (`BadAccessor`, say), for messages checked
/// below.
macro_rules! class {
    ($class:ident, $result:expr) => {
        match refused($result) {
            (ImportError::$class(description), _) => description,
            (other, _) => panic!("expected {}, got {other:?}", stringify!($class)),
        }
    };
}

/// One node, one mesh, one indexed primitive: the base the error cases break.
fn single_triangle() -> Gltf {
    let mut g = Gltf::new();
    let positions = g.positions(&TRIANGLE);
    let indices = g.indices(UNSIGNED_SHORT, &[0, 1, 2]);
    let mesh = g.mesh("tri", vec![primitive(positions, Some(indices), None)]);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    g
}

/// A parent at x = 10 with a triangle, and a child turned 90 degrees about y and scaled by 2,
/// with the triangle (1,0,0) (0,1,0) (0,0,1).
fn hierarchy(child_transform: Value) -> Gltf {
    let mut g = Gltf::new();
    let parent_points = g.positions(&TRIANGLE);
    let child_points = g.positions(&[[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]);
    let parent_mesh = g.mesh("parent", vec![primitive(parent_points, None, None)]);
    let child_mesh = g.mesh("child", vec![primitive(child_points, None, None)]);
    let mut child = child_transform;
    child["mesh"] = json!(child_mesh);
    let child = g.node(child);
    let parent = g.node(json!({
        "mesh": parent_mesh,
        "translation": [10.0, 0.0, 0.0],
        "children": [child],
    }));
    g.scene(&[parent]);
    g
}

fn turn_and_double() -> Value {
    let h = std::f32::consts::FRAC_1_SQRT_2;
    json!({ "rotation": [0.0, h, 0.0, h], "scale": [2.0, 2.0, 2.0] })
}

fn cube_under(node: Value) -> Gltf {
    let (corners, indices) = unit_cube();
    let mut g = Gltf::new();
    let positions = g.positions(&corners);
    let indices = g.indices(UNSIGNED_SHORT, &indices);
    let mesh = g.mesh("cube", vec![primitive(positions, Some(indices), None)]);
    let mut node = node;
    node["mesh"] = json!(mesh);
    let node = g.node(node);
    g.scene(&[node]);
    g
}

/// The triangle (0,0,0) (2,0,0) (0,2,0) interleaved with a 4-byte field before each vertex:
/// stride 16, the accessor starting at byte 4, its last element ending exactly at the view's end.
fn interleaved(g: &mut Gltf) -> usize {
    let bytes: Vec<u8> = [[0., 0., 0.], [2., 0., 0.], [0., 2., 0.]]
        .iter()
        .flat_map(|p: &[f32; 3]| [-9.0, p[0], p[1], p[2]])
        .flat_map(f32::to_le_bytes)
        .collect();
    let view = g.view(&bytes);
    g.views[view]["byteStride"] = json!(16);
    g.accessor(json!({
        "bufferView": view, "byteOffset": 4, "componentType": FLOAT, "count": 3, "type": "VEC3",
    }))
}

/// Replaces vertex 2 of accessor `positions` with (0, 5, 0) through a sparse substitution,
/// returning the view of the sparse indices.
fn make_sparse(g: &mut Gltf, positions: usize) -> usize {
    let index_view = g.view(&[2]);
    let value: Vec<u8> = [0f32, 5.0, 0.0]
        .into_iter()
        .flat_map(f32::to_le_bytes)
        .collect();
    let value_view = g.view(&value);
    g.accessors[positions]["sparse"] = json!({
        "count": 1,
        "indices": { "bufferView": index_view, "componentType": UNSIGNED_BYTE },
        "values": { "bufferView": value_view },
    });
    index_view
}

/// A bit of everything the reader handles, for the fuzz tests to break: a hierarchy, u32
/// indices, an interleaved accessor and a sparse one.
fn everything() -> Gltf {
    let mut g = hierarchy(turn_and_double());
    let quad = g.positions(&QUAD);
    let indices = g.indices(UNSIGNED_INT, &QUAD_INDICES);
    let strided = interleaved(&mut g);
    let sparse = g.positions(&TRIANGLE);
    make_sparse(&mut g, sparse);
    let primitives = g.meshes[0]["primitives"].as_array_mut().unwrap();
    primitives.push(primitive(quad, Some(indices), None));
    primitives.push(primitive(strided, None, None));
    primitives.push(primitive(sparse, None, None));
    g
}

/// Every face's normal points away from the centre of a convex solid around `centre`.
fn assert_outward(import: &Import, centre: [f32; 3]) {
    for (normal, centroid) in import.mesh.normals().zip(import.mesh.centroids()) {
        assert!(
            normal.dot(centroid - Vec3::from(centre)) > 0.0,
            "normal {normal} at {centroid} points inward"
        );
    }
}

#[test]
fn two_primitives_in_one_mesh_are_merged() {
    let mut g = Gltf::new();
    let low = g.positions(&TRIANGLE);
    let high = g.positions(&TRIANGLE.map(|[x, y, _]| [x, y, 1.0]));
    let mesh = g.mesh(
        "pair",
        vec![primitive(low, None, None), primitive(high, None, None)],
    );
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.primitives, 2);
    assert_eq!(import.mesh.triangle_count(), 2);
    assert!(import.skipped.is_empty());
    assert_bounds(&import, [0., 0., 0.], [1., 1., 1.]);
}

#[test]
fn node_transforms_apply_down_the_hierarchy() {
    // Child: scale by 2, then turn 90 degrees about y ((x, y, z) -> (z, y, -x)), then the
    // parent's shift by 10 in x: (1,0,0) -> (10,0,-2), (0,1,0) -> (10,2,0), (0,0,1) -> (12,0,0).
    // Parent: (10,0,0) (11,0,0) (10,1,0).
    let import = load(&hierarchy(turn_and_double()).glb()).unwrap();
    assert_eq!(import.primitives, 2);
    assert_eq!(import.mesh.triangle_count(), 2);
    assert_bounds(&import, [10., 0., -2.], [12., 2., 0.]);
    let child: Vec<Vec3> = import.mesh.positions()[3..].to_vec();
    assert_near(child[0], [10., 0., -2.]);
    assert_near(child[1], [10., 2., 0.]);
    assert_near(child[2], [12., 0., 0.]);
}

#[test]
fn a_matrix_places_a_node_like_the_same_trs() {
    // The child's turn and scale as a column-major matrix: columns are the images of x, y, z.
    let matrix = json!({ "matrix": [
        0.0, 0.0, -2.0, 0.0,
        0.0, 2.0, 0.0, 0.0,
        2.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
    ]});
    let from_trs = load(&hierarchy(turn_and_double()).glb()).unwrap();
    let from_matrix = load(&hierarchy(matrix).glb()).unwrap();
    for (a, b) in from_trs
        .mesh
        .positions()
        .iter()
        .zip(from_matrix.mesh.positions())
    {
        assert_near(*b, a.to_array());
    }
    assert_bounds(&from_matrix, [10., 0., -2.], [12., 2., 0.]);
}

#[test]
fn the_cube_faces_outward_and_a_mirroring_node_keeps_it_so() {
    let plain = load(&cube_under(json!({})).glb()).unwrap();
    assert_eq!(plain.mesh.triangle_count(), 12);
    assert_bounds(&plain, [-0.5; 3], [0.5; 3]);
    assert_outward(&plain, [0.0; 3]);

    let mirrored = load(&cube_under(json!({ "scale": [-1.0, 1.0, 1.0] })).glb()).unwrap();
    assert_outward(&mirrored, [0.0; 3]);
    let mirror_matrix = json!({ "matrix": [
        1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, -3.0, 0.0,
        5.0, 0.0, 0.0, 1.0,
    ]});
    let mirrored = load(&cube_under(mirror_matrix).glb()).unwrap();
    assert_bounds(&mirrored, [4.5, -0.5, -1.5], [5.5, 0.5, 1.5]);
    assert_outward(&mirrored, [5.0, 0.0, 0.0]);
}

#[test]
fn a_cube_wound_inside_out_is_turned_to_face_out_with_its_faces_apart_and_under_a_mirror() {
    let (corners, indices) = unit_cube();
    let inward: Vec<u32> = indices
        .chunks_exact(3)
        .flat_map(|t| [t[0], t[2], t[1]])
        .collect();
    // Each face with its own copies of its corners, as many exporters write a flat-shaded cube.
    let unrolled: Vec<[f32; 3]> = inward.iter().map(|&i| corners[i as usize]).collect();
    for node in [json!({}), json!({ "scale": [-1.0, 1.0, 1.0] })] {
        let mut g = Gltf::new();
        let positions = g.positions(&unrolled);
        let mesh = g.mesh("inside out", vec![primitive(positions, None, None)]);
        let mut node = node;
        node["mesh"] = json!(mesh);
        let node = g.node(node);
        g.scene(&[node]);
        let import = load(&g.glb()).unwrap();
        assert_eq!(import.turned_outward, 12);
        assert_outward(&import, [0.0; 3]);
    }
    assert_eq!(
        load(&cube_under(json!({})).glb()).unwrap().turned_outward,
        0
    );
}

#[test]
fn u8_u16_u32_and_unindexed_primitives_read_alike() {
    let mut g = Gltf::new();
    let quad = g.positions(&QUAD);
    let mut prims = vec![];
    for component in [UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT] {
        let indices = g.indices(component, &QUAD_INDICES);
        prims.push(primitive(quad, Some(indices), None));
    }
    let unrolled = g.positions(&QUAD_INDICES.map(|i| QUAD[i as usize]));
    prims.push(primitive(unrolled, None, None));
    let mesh = g.mesh("quads", prims);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.primitives, 4);
    assert_eq!(import.mesh.triangle_count(), 8);
    // Three indexed copies of the 4 corners, then 6 unrolled ones.
    assert_eq!(import.mesh.positions().len(), 3 * 4 + 6);
    let triangles: Vec<[Vec3; 3]> = import.mesh.triangles().map(|t| t.0).collect();
    for copy in triangles.chunks(2) {
        assert_eq!(copy, &triangles[..2]);
    }
    assert_bounds(&import, [0., 0., 0.], [1., 1., 0.]);
}

#[test]
fn strips_and_fans_make_their_triangles_facing_as_they_wind() {
    // Worked out from glTF 2.0's "Topology types": a strip's triangle i is v_i, v_(i + 1 + i % 2),
    // v_(i + 2 - i % 2); a fan's is v_(i + 1), v_(i + 2), v_0. Every one here faces +z.
    let strip = [
        [0., 0., 0.],
        [1., 0., 0.],
        [0., 1., 0.],
        [1., 1., 0.],
        [0., 2., 0.],
    ];
    let fan = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
    let expected: [[[f32; 3]; 3]; 5] = [
        [strip[0], strip[1], strip[2]],
        [strip[1], strip[3], strip[2]],
        [strip[2], strip[3], strip[4]],
        [fan[1], fan[2], fan[0]],
        [fan[2], fan[3], fan[0]],
    ];
    const TRIANGLE_STRIP: u32 = 5;
    const TRIANGLE_FAN: u32 = 6;
    let mut g = Gltf::new();
    let strip_positions = g.positions(&strip);
    let fan_positions = g.positions(&fan);
    let fan_indices = g.indices(UNSIGNED_SHORT, &[0, 1, 2, 3]);
    let mesh = g.mesh(
        "strips",
        vec![
            primitive(strip_positions, None, Some(TRIANGLE_STRIP)),
            primitive(fan_positions, Some(fan_indices), Some(TRIANGLE_FAN)),
        ],
    );
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.primitives, 2);
    assert!(import.skipped.is_empty(), "{:?}", import.skipped);
    let triangles: Vec<[Vec3; 3]> = import.mesh.triangles().map(|t| t.0).collect();
    let expected: Vec<[Vec3; 3]> = expected.iter().map(|t| t.map(Vec3::from)).collect();
    assert_eq!(triangles, expected);
    for normal in import.mesh.normals() {
        assert!(normal.z > 0.99, "{normal}");
    }
}

#[test]
fn a_lines_primitive_is_skipped_and_reported() {
    let mut g = Gltf::new();
    let points = g.positions(&TRIANGLE);
    let lines = g.indices(UNSIGNED_BYTE, &[0, 1, 1, 2]);
    let mesh = g.mesh(
        "wing",
        vec![
            primitive(points, None, Some(TRIANGLES)),
            primitive(points, Some(lines), Some(LINES)),
        ],
    );
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.primitives, 1);
    assert_eq!(import.mesh.triangle_count(), 1);
    assert_eq!(
        import.skipped,
        ["mesh 'wing' primitive 1: mode LINES skipped"]
    );
}

#[test]
fn triangles_of_no_area_are_left_out_and_counted() {
    // The quad's two triangles, then (0,0,0) (1,0,0) (2,0,0) on one line and (1,1,0) twice.
    let mut g = Gltf::new();
    let points = g.positions(&[QUAD[0], QUAD[1], QUAD[2], QUAD[3], [2., 0., 0.]]);
    let indices = g.indices(UNSIGNED_SHORT, &[0, 1, 2, 0, 2, 3, 0, 1, 4, 2, 2, 3]);
    let mesh = g.mesh("flat", vec![primitive(points, Some(indices), None)]);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.mesh.triangle_count(), 2);
    assert_eq!(import.mesh.dropped_degenerate(), 2);
    assert!(import.skipped.is_empty(), "{:?}", import.skipped);
}

#[test]
fn a_gltf_with_a_base64_buffer_reads_like_the_glb() {
    let g = hierarchy(turn_and_double());
    let text = g.gltf();
    assert!(text.starts_with(b"{"));
    assert_eq!(load(&text).unwrap(), load(&g.glb()).unwrap());
}

#[test]
fn the_scene_is_the_default_else_the_first_else_every_root_node() {
    let mut g = Gltf::new();
    let near = g.positions(&TRIANGLE);
    let far = g.positions(&TRIANGLE.map(|[x, y, z]| [x + 100.0, y, z]));
    let near = g.mesh("near", vec![primitive(near, None, None)]);
    let far = g.mesh("far", vec![primitive(far, None, None)]);
    let child = g.node(json!({ "mesh": far }));
    let parent = g.node(json!({ "mesh": near, "children": [child] }));
    let lone = g.node(json!({ "mesh": far, "translation": [0.0, 0.0, 5.0] }));
    g.scene(&[lone]);
    g.scene(&[parent]);

    g.scene = Some(1);
    let default = load(&g.glb()).unwrap();
    assert_eq!(default.mesh.triangle_count(), 2);
    assert_bounds(&default, [0., 0., 0.], [101., 1., 0.]);

    g.scene = None;
    let first = load(&g.glb()).unwrap();
    assert_eq!(first.mesh.triangle_count(), 1);
    assert_bounds(&first, [100., 0., 5.], [101., 1., 5.]);

    g.scenes.clear();
    let roots = load(&g.glb()).unwrap();
    assert_eq!(roots.mesh.triangle_count(), 3);
    assert_bounds(&roots, [0., 0., 0.], [101., 1., 5.]);
}

#[test]
fn a_mesh_used_by_two_nodes_is_placed_twice() {
    let mut g = single_triangle();
    let again = g.node(json!({ "mesh": 0, "translation": [0.0, 0.0, 3.0] }));
    g.scenes[0]["nodes"] = json!([0, again]);
    let import = load(&g.glb()).unwrap();
    assert_eq!(import.primitives, 2);
    assert_bounds(&import, [0., 0., 0.], [1., 1., 3.]);
}

#[test]
fn a_node_chain_deeper_than_any_stack_is_walked() {
    let mut g = single_triangle();
    let depth = 100_000;
    g.nodes = (0..depth)
        .map(|i| {
            if i + 1 < depth {
                json!({ "children": [i + 1], "translation": [0.0, 0.0, 1.0] })
            } else {
                json!({ "mesh": 0 })
            }
        })
        .collect();
    let import = load(&g.glb()).unwrap();
    let z = (depth - 1) as f32;
    assert_bounds(&import, [0., 0., z], [1., 1., z]);
}

#[test]
fn empty_and_foreign_bytes_are_not_gltf() {
    assert_eq!(load(&[]), Err(ImportError::Empty));
    let mut rng = octofield::rng::Rng::new(7);
    let mut noise: Vec<u8> = (0..4096).map(|_| rng.next_u64() as u8).collect();
    noise[0] = 0x01;
    class!(NotGltf, load(&noise));
    class!(NotGltf, load(b"solid cube\nfacet normal 0 0 1\n"));
    // JSON, but not glTF.
    let (_, message) = refused(load(br#"{"version": 1, "terrain": {}}"#));
    assert_eq!(
        message,
        "this is not a glTF 2.0 file: its JSON has no `asset`"
    );
    // An HTML page where a model was expected (a server's "not found" page, say).
    assert_eq!(
        class!(NotGltf, load(b"\n <!doctype html><title>404</title>")),
        "it is an HTML or XML page (a server's error or sign-in page, perhaps)"
    );
}

#[test]
fn a_truncated_glb_says_it_is_cut_short() {
    let bytes = single_triangle().glb();
    let json_length = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let bin_start = 20 + json_length;
    for cut in [
        4,
        11,
        12,
        16,
        19,
        20,
        20 + json_length / 2,
        bin_start,
        bin_start + 4,
        bin_start + 8,
        bin_start + 9,
        bytes.len() - 1,
    ] {
        let (error, message) = refused(load(&bytes[..cut]));
        assert!(
            matches!(error, ImportError::Truncated(_)) && message.contains("cut short"),
            "cut at {cut}: {error:?}"
        );
    }
    for cut in 1..4 {
        class!(NotGltf, load(&bytes[..cut]));
    }
}

#[test]
fn a_gltf_whose_buffers_are_files_beside_it_reads_like_the_glb() {
    // Two buffers, the mesh's bytes split between them at a view's edge, in two files whose
    // names need escaping; a third buffer names the first file again.
    let g = hierarchy(turn_and_double());
    let mut root = g.json();
    let cut = root["bufferViews"][0]["byteLength"].as_u64().unwrap() as usize;
    let (first, second) = g.bin.split_at(cut);
    assert!(!second.is_empty(), "the mesh has views past the first");
    root["buffers"] = json!([
        { "uri": "parts/wing%20one.bin", "byteLength": first.len() },
        { "uri": "tail.bin", "byteLength": second.len() },
        { "uri": "parts/wing%20one.bin", "byteLength": first.len() },
    ]);
    for view in root["bufferViews"].as_array_mut().unwrap() {
        let offset = view["byteOffset"].as_u64().unwrap_or(0) as usize;
        if offset >= cut {
            view["buffer"] = json!(1);
            view["byteOffset"] = json!(offset - cut);
        }
    }
    let text = serde_json::to_vec(&root).unwrap();
    assert_eq!(
        files_beside(&text).unwrap(),
        ["parts/wing%20one.bin", "tail.bin"]
    );
    assert_eq!(files_beside(&g.glb()).unwrap(), Vec::<String>::new());
    let beside = [("tail.bin", second), ("parts/wing%20one.bin", first)];
    assert_eq!(load_with(&text, &beside).unwrap(), load(&g.glb()).unwrap());
    // A model naming more files than a page should fetch for it is refused by their count.
    let mut many = root.clone();
    many["buffers"] = json!(
        (0..65)
            .map(|i| json!({ "uri": format!("part{i}.bin"), "byteLength": 1 }))
            .collect::<Vec<_>>()
    );
    let many = serde_json::to_vec(&many).unwrap();
    for result in [files_beside(&many).map(|_| ()), load(&many).map(|_| ())] {
        let message = result.unwrap_err().to_string();
        assert!(
            message.contains("65 files beside the model") && message.contains("limit of 64"),
            "{message}"
        );
    }
    // Without its second file, the model names it.
    let (error, message) = refused(load_with(&text, &beside[1..]));
    assert!(
        matches!(error, ImportError::MissingBuffer { buffer: 1, .. })
            && message.contains("'tail.bin'"),
        "{message}"
    );
}

#[test]
fn an_external_buffer_is_named() {
    let mut root = single_triangle().json();
    root["buffers"][0]["uri"] = json!("model.bin");
    let error = load(&serde_json::to_vec(&root).unwrap()).unwrap_err();
    assert!(
        matches!(error, ImportError::MissingBuffer { buffer: 0, .. }),
        "{error:?}"
    );
    let message = error.to_string();
    assert!(
        message.contains("'model.bin'") && message.contains(".glb"),
        "{message}"
    );
}

#[test]
fn compressed_geometry_names_its_extension() {
    for extension in ["KHR_draco_mesh_compression", "EXT_meshopt_compression"] {
        let mut root = single_triangle().json();
        root["extensionsUsed"] = json!([extension]);
        root["extensionsRequired"] = json!([extension]);
        let error = load(&glb::glb(&root, Some(&single_triangle().bin))).unwrap_err();
        assert_eq!(
            error,
            ImportError::UnsupportedExtension {
                names: vec![extension.into()]
            }
        );
        let message = error.to_string();
        assert!(
            message.contains(extension)
                && message.contains("does not support it")
                && message.contains("without mesh compression"),
            "{message}"
        );
    }
}

#[test]
fn draco_used_but_not_required_leaves_accessors_without_data() {
    let g = single_triangle();
    let mut root = g.json();
    root["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
    root["accessors"][0]
        .as_object_mut()
        .unwrap()
        .remove("bufferView");
    assert!(matches!(
        load(&glb::glb(&root, Some(&g.bin))),
        Err(ImportError::UnsupportedExtension { .. })
    ));
}

/// The glTF specification: "If a required extension is not supported by the loader, the asset
/// must not be loaded." Extensions that change only the looks are honoured by ignoring them.
#[test]
fn unknown_required_extensions_refuse_the_file_by_name() {
    let g = single_triangle();
    let mut root = g.json();
    root["extensionsRequired"] = json!([
        "KHR_materials_unlit",
        "EXT_mesh_gpu_instancing",
        "ACME_warp"
    ]);
    let error = load(&glb::glb(&root, Some(&g.bin))).unwrap_err();
    assert_eq!(
        error,
        ImportError::UnsupportedExtension {
            names: vec!["EXT_mesh_gpu_instancing".into(), "ACME_warp".into()]
        }
    );
    assert_eq!(
        error.to_string(),
        "the model requires the extensions 'EXT_mesh_gpu_instancing', 'ACME_warp', and this \
         importer does not support them"
    );
    // Used but not required: the file must load without it, and does.
    let mut root = g.json();
    root["extensionsUsed"] = json!(["ACME_warp"]);
    assert!(load(&glb::glb(&root, Some(&g.bin))).is_ok());
    let mut root = g.json();
    root["extensionsRequired"] = json!(["KHR_materials_unlit", "KHR_texture_transform"]);
    assert!(load(&glb::glb(&root, Some(&g.bin))).is_ok());
}

#[test]
fn a_file_of_lines_only_has_no_triangles() {
    let mut g = Gltf::new();
    let points = g.positions(&TRIANGLE);
    let mesh = g.mesh("", vec![primitive(points, None, Some(LINES))]);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let error = load(&g.glb()).unwrap_err();
    assert_eq!(error, ImportError::NoTriangles { skipped: 1 });
    assert!(error.to_string().contains("no triangles"));
    let empty = json!({ "asset": { "version": "2.0" } });
    assert_eq!(
        load(&serde_json::to_vec(&empty).unwrap()),
        Err(ImportError::NoTriangles { skipped: 0 })
    );
}

#[test]
fn an_accessor_past_its_buffer_is_malformed() {
    let g = single_triangle();
    let mut root = g.json();
    root["accessors"][0]["count"] = json!(4);
    let description = class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    assert!(description.contains("runs past the end"), "{description}");
    assert!(
        description.starts_with("mesh 'tri' primitive 0: accessor 0"),
        "{description}"
    );

    let mut root = g.json();
    root["accessors"][0]["byteOffset"] = json!(4);
    class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));

    let mut root = g.json();
    root["bufferViews"][0]["byteLength"] = json!(g.bin.len() + 1);
    let description = class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    assert!(description.contains("buffer view 0"), "{description}");

    // A stride shorter than the element would let a small view claim many elements.
    let mut root = g.json();
    root["bufferViews"][0]["byteStride"] = json!(4);
    let description = class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    assert!(description.contains("byteStride"), "{description}");

    // The buffer says it is longer than the BIN chunk.
    let mut root = g.json();
    root["buffers"][0]["byteLength"] = json!(g.bin.len() + 8);
    class!(Truncated, load(&glb::glb(&root, Some(&g.bin))));
}

#[test]
fn an_index_past_the_vertex_count_is_malformed() {
    let mut g = Gltf::new();
    let points = g.positions(&TRIANGLE);
    let next = g.positions(&TRIANGLE);
    let indices = g.indices(UNSIGNED_BYTE, &[0, 1, 7]);
    // Merged, index 7 would land in the second primitive's vertices if it were not checked.
    let mesh = g.mesh(
        "",
        vec![
            primitive(points, Some(indices), None),
            primitive(next, None, None),
        ],
    );
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let description = class!(IndexOutOfRange, load(&g.glb()));
    assert_eq!(
        description,
        "mesh 0 primitive 0: index 7 is past its 3 vertices"
    );
}

#[test]
fn wrong_component_types_are_malformed() {
    let g = single_triangle();
    let mut root = g.json();
    root["accessors"][0]["componentType"] = json!(UNSIGNED_SHORT);
    let description = class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    assert!(
        description.contains("positions must be VEC3 of FLOAT"),
        "{description}"
    );

    let mut root = g.json();
    root["accessors"][1]["componentType"] = json!(FLOAT);
    let description = class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    assert!(
        description.contains("indices must be SCALAR"),
        "{description}"
    );

    let mut root = g.json();
    root["accessors"][0]["type"] = json!("VEC2");
    class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
}

#[test]
fn quantized_positions_are_read_when_the_extension_allows_them() {
    let mut g = Gltf::new();
    let bytes: Vec<u8> = [[0u16, 0, 0], [65535, 0, 0], [0, 65535, 0]]
        .iter()
        .flatten()
        .flat_map(|c| c.to_le_bytes())
        .collect();
    let view = g.view(&bytes);
    let positions = g.accessor(json!({
        "bufferView": view, "componentType": UNSIGNED_SHORT, "normalized": true,
        "count": 3, "type": "VEC3",
    }));
    let mesh = g.mesh("", vec![primitive(positions, None, None)]);
    let node = g.node(json!({ "mesh": mesh, "scale": [2.0, 2.0, 2.0] }));
    g.scene(&[node]);
    let mut root = g.json();
    class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    root["extensionsUsed"] = json!(["KHR_mesh_quantization"]);
    root["extensionsRequired"] = json!(["KHR_mesh_quantization"]);
    let import = load(&glb::glb(&root, Some(&g.bin))).unwrap();
    assert_bounds(&import, [0., 0., 0.], [2., 2., 0.]);
}

#[test]
fn interleaved_positions_are_read_with_their_stride() {
    let mut g = Gltf::new();
    let positions = interleaved(&mut g);
    let mesh = g.mesh("", vec![primitive(positions, None, None)]);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    let import = load(&g.glb()).unwrap();
    assert_bounds(&import, [0., 0., 0.], [2., 2., 0.]);
    // One more element would run 16 bytes past the view.
    g.accessors[positions]["count"] = json!(4);
    class!(BadAccessor, load(&g.glb()));
}

#[test]
fn sparse_accessors_substitute_their_values() {
    let mut g = single_triangle();
    let index_view = make_sparse(&mut g, 0);
    let import = load(&g.glb()).unwrap();
    assert_bounds(&import, [0., 0., 0.], [1., 5., 0.]);

    // A sparse index past the accessor's count.
    let mut g = g.clone();
    g.bin[g.views[index_view]["byteOffset"].as_u64().unwrap() as usize] = 3;
    class!(BadAccessor, load(&g.glb()));
}

#[test]
fn bad_base64_and_unknown_versions_are_named() {
    let mut root = single_triangle().json();
    root["buffers"][0]["uri"] = json!("data:application/octet-stream;base64,AAA*AAAA");
    let (error, message) = refused(load(&serde_json::to_vec(&root).unwrap()));
    assert!(
        matches!(error, ImportError::MissingBuffer { buffer: 0, .. }) && message.contains("base64"),
        "{message}"
    );

    let mut root = single_triangle().json();
    root["asset"]["version"] = json!("1.0");
    let description = class!(NotGltf, load(&serde_json::to_vec(&root).unwrap()));
    assert!(description.contains("version 1.0"), "{description}");

    let mut bytes = single_triangle().glb();
    bytes[4] = 1;
    let description = class!(NotGltf, load(&bytes));
    assert!(description.contains("GLB of version 1"), "{description}");
}

/// JSON of the wrong shape is said in words: no serde type names (`struct HeadAsset`, `Root`)
/// reach the user.
#[test]
fn json_of_the_wrong_shape_is_said_plainly() {
    for (asset, said) in [
        (json!([1, 2]), "`asset` is not an object"),
        (json!(5), "`asset` is not an object"),
        (json!({ "version": 2 }), "`asset.version` is not text"),
        (json!({}), "`asset` has no `version`"),
    ] {
        let text = serde_json::to_vec(&json!({ "asset": asset })).unwrap();
        assert_eq!(class!(BadJson, load(&text)), said);
    }
    let mut root = single_triangle().json();
    root["nodes"] = json!({ "mesh": 0 });
    let description = class!(BadJson, load(&serde_json::to_vec(&root).unwrap()));
    assert!(
        description.starts_with("must be a list [...], not an object {...}")
            && !description.contains("struct")
            && !description.contains("Vec<"),
        "{description}"
    );
    let description = class!(BadJson, load(br#"{"asset": {"version": "2.0"},"#));
    assert!(description.contains("line 1"), "{description}");
}

#[test]
fn a_node_cycle_is_malformed() {
    let mut g = single_triangle();
    g.nodes[0]["children"] = json!([0]);
    let description = class!(BadNodes, load(&g.glb()));
    assert!(
        description.contains("node 0 appears twice"),
        "{description}"
    );
    g.nodes[0]["children"] = json!([9]);
    class!(IndexOutOfRange, load(&g.glb()));
}

#[test]
fn non_finite_transforms_are_malformed() {
    let mut g = single_triangle();
    g.nodes[0]["translation"] = json!([1e39, 0.0, 0.0]);
    class!(NonFinite, load(&g.glb()));
    g.nodes[0] = json!({ "mesh": 0, "rotation": [1e30, 1e30, 0.0, 0.0] });
    class!(NonFinite, load(&g.glb()));
    // Every number finite, and no rotation: said as what it is.
    g.nodes[0] = json!({ "mesh": 0, "rotation": [0.0, 0.0, 0.0, 0.0] });
    assert_eq!(
        class!(BadJson, load(&g.glb())),
        "the rotation of node 0 is (0, 0, 0, 0): a rotation is a unit quaternion (x, y, z, w)"
    );
}

/// Counts and lengths that would ask for gigabytes are refused before anything is allocated.
#[test]
fn absurd_sizes_are_refused_fast() {
    let started = Instant::now();
    let g = single_triangle();
    for count in [json!(4_000_000_000u64), json!(1u64 << 53), json!(u64::MAX)] {
        let mut root = g.json();
        root["accessors"][0]["count"] = count.clone();
        root["accessors"][1]["count"] = count;
        class!(BadAccessor, load(&glb::glb(&root, Some(&g.bin))));
    }
    let mut root = g.json();
    root["bufferViews"][0]["byteLength"] = json!(u64::MAX);
    root["buffers"][0]["byteLength"] = json!(u64::MAX);
    class!(Truncated, load(&glb::glb(&root, Some(&g.bin))));

    // 1000 triangles in a few kilobytes, placed by 4001 nodes: 4,001,000 triangles.
    let mut g = Gltf::new();
    let points = g.positions(&TRIANGLE);
    let indices = g.indices(UNSIGNED_BYTE, &[0, 1, 2].repeat(1000));
    let mesh = g.mesh("", vec![primitive(points, Some(indices), None)]);
    let nodes: Vec<usize> = (0..4001).map(|_| g.node(json!({ "mesh": mesh }))).collect();
    g.scene(&nodes);
    assert_eq!(
        load(&g.glb()),
        Err(ImportError::TooLarge {
            what: "triangles",
            count: 4_001_000,
            limit: MAX_TRIANGLES
        })
    );

    // Three bytes of JSON, `{},`, parse to a record of a few hundred.
    let mut root = single_triangle().json();
    root["materials"] = Value::Array(vec![json!({}); MAX_JSON_CONTAINERS as usize + 1]);
    assert!(matches!(
        load(&serde_json::to_vec(&root).unwrap()),
        Err(ImportError::TooLarge { .. })
    ));
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "took {:?}",
        started.elapsed()
    );
}

#[test]
fn deeply_nested_json_is_refused_without_overflowing_the_stack() {
    let depth = 100_000;
    let text = format!(
        r#"{{"asset":{{"version":"2.0"}},"extras":{}{}}}"#,
        "[".repeat(depth),
        "]".repeat(depth)
    );
    class!(BadJson, load(text.as_bytes()));
}

/// Panics are caught so that a failure names the mutation that caused it.
fn never_panics(what: &str, bytes: &[u8], failures: &mut Vec<String>) {
    if catch_unwind(AssertUnwindSafe(|| load(bytes))).is_err() {
        failures.push(what.to_owned());
    }
}

fn assert_none(failures: Vec<String>) {
    assert!(
        failures.is_empty(),
        "{} inputs panicked, first: {:?}",
        failures.len(),
        &failures[..failures.len().min(10)]
    );
}

/// Every byte of a valid GLB and `.gltf` flipped in several ways, and every truncation.
#[test]
fn flipped_and_truncated_bytes_never_panic() {
    let g = everything();
    assert_eq!(load(&g.glb()).unwrap().primitives, 5);
    let mut failures = vec![];
    for (name, valid) in [("glb", g.glb()), ("gltf", g.gltf())] {
        for at in 0..valid.len() {
            for flip in [0x01u8, 0x80, 0xFF, 0x20] {
                let mut bytes = valid.clone();
                bytes[at] ^= flip;
                never_panics(
                    &format!("{name}: byte {at} ^ {flip:#x}"),
                    &bytes,
                    &mut failures,
                );
            }
            never_panics(&format!("{name}: cut at {at}"), &valid[..at], &mut failures);
        }
    }
    assert_none(failures);
}

/// Every number in the JSON replaced by the values most likely to break arithmetic.
#[test]
fn extreme_numbers_in_the_json_never_panic() {
    fn numbers(value: &Value, path: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
        match value {
            Value::Number(_) => out.push(path.clone()),
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    path.push(json!(i));
                    numbers(item, path, out);
                    path.pop();
                }
            }
            Value::Object(map) => {
                for (key, item) in map {
                    path.push(json!(key));
                    numbers(item, path, out);
                    path.pop();
                }
            }
            _ => {}
        }
    }
    fn at<'v>(mut value: &'v mut Value, path: &[Value]) -> &'v mut Value {
        for step in path {
            value = match step {
                Value::Number(i) => &mut value[i.as_u64().unwrap() as usize],
                Value::String(key) => &mut value[key.as_str()],
                _ => unreachable!(),
            };
        }
        value
    }
    let g = everything();
    let root = g.json();
    let mut paths = vec![];
    numbers(&root, &mut vec![], &mut paths);
    let extremes = [
        json!(0),
        json!(1),
        json!(3),
        json!(255),
        json!(65_535),
        json!(4_294_967_295u64),
        json!(4_294_967_296u64),
        json!(u64::MAX),
        json!(-1),
        json!(1e300),
        json!(-3.5),
    ];
    let mut failures = vec![];
    for path in &paths {
        for extreme in &extremes {
            let mut broken = root.clone();
            *at(&mut broken, path) = extreme.clone();
            never_panics(
                &format!("{path:?} = {extreme}"),
                &glb::glb(&broken, Some(&g.bin)),
                &mut failures,
            );
        }
    }
    assert!(paths.len() > 80, "only {} numbers", paths.len());
    assert_none(failures);
}

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/");

fn box_glb() -> Vec<u8> {
    cube_under(json!({})).glb()
}

/// The broken fixture: the box cut off in the middle of its binary chunk.
fn broken_glb() -> Vec<u8> {
    let bytes = box_glb();
    bytes[..bytes.len() - 20].to_vec()
}

/// Writes the fixtures the browser tests load: `cargo test -- --ignored write_fixtures`.
#[test]
#[ignore]
fn write_fixtures() {
    std::fs::create_dir_all(FIXTURES).unwrap();
    std::fs::write(format!("{FIXTURES}box.glb"), box_glb()).unwrap();
    std::fs::write(format!("{FIXTURES}broken.glb"), broken_glb()).unwrap();
}

#[test]
fn the_committed_fixtures_are_current() {
    let on_disk = |name: &str| std::fs::read(format!("{FIXTURES}{name}")).unwrap();
    assert_eq!(on_disk("box.glb"), box_glb(), "run write_fixtures again");
    assert_eq!(
        on_disk("broken.glb"),
        broken_glb(),
        "run write_fixtures again"
    );
    let cube = load(&on_disk("box.glb")).unwrap();
    assert_eq!(cube.mesh.triangle_count(), 12);
    assert_outward(&cube, [0.0; 3]);
    refused(load(&on_disk("broken.glb")));
}

/// The triangle (0,0,0) (s,0,0) (0,s,0), imported.
fn right_triangle(s: f32) -> Result<Import, ImportError> {
    let mut g = Gltf::new();
    let positions = g.positions(&[[0., 0., 0.], [s, 0., 0.], [0., s, 0.]]);
    let mesh = g.mesh("tri", vec![primitive(positions, None, None)]);
    let node = g.node(json!({ "mesh": mesh }));
    g.scene(&[node]);
    load(&g.glb())
}

#[test]
fn a_model_in_huge_or_tiny_units_keeps_its_triangle_and_its_shape() {
    // Its cross product overflows f32 at s = 1e30 and underflows at 1e-30, where it would read
    // as having no size.
    for s in [1e30f32, 1e-30] {
        let import = right_triangle(s).unwrap_or_else(|e| panic!("at {s}: {e}"));
        assert_eq!(import.mesh.triangle_count(), 1, "at {s}");
        let p = import.mesh.positions();
        // Scaled by a power of two into 2^-30..=2^30: the same right isosceles triangle.
        let side = p[1].x;
        assert!(
            (2f32.powi(-30)..=2f32.powi(30)).contains(&side),
            "at {s}: {side}"
        );
        assert_eq!(p[2], Vec3::new(0., side, 0.), "at {s}");
        assert_eq!(p[0], Vec3::ZERO, "at {s}");
        let normal = import.mesh.triangles().next().unwrap().normal();
        assert!((normal - Vec3::Z).length() < 1e-6, "at {s}: {normal}");
    }
}

#[test]
fn a_model_within_reach_keeps_its_own_units() {
    // A kilometre drawn in millimetres, and a micrometre in metres: scenes made before keep
    // their objects' scale in these units, so they come in as they are.
    for s in [1e6f32, 1e-6] {
        let import = right_triangle(s).unwrap();
        assert_eq!(import.mesh.positions()[1], Vec3::new(s, 0., 0.));
    }
}
