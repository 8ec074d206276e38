use crate::geometry::Mesh;
use crate::scene::{MeshSource, ObjectSpec};
use std::collections::BTreeMap;
use std::sync::Arc;

/// The meshes a scene's imported objects name (`MeshSource::Imported`): a scene is data that can
/// travel in a link, the triangles stay where they were loaded.
#[derive(Clone, Debug, Default)]
pub struct MeshLibrary {
    /// Each mesh shared, so that copying the library (to add one more) copies no triangles.
    meshes: BTreeMap<String, Arc<Mesh>>,
}

impl MeshLibrary {
    pub fn insert(&mut self, name: impl Into<String>, mesh: Mesh) {
        self.meshes.insert(name.into(), Arc::new(mesh));
    }

    /// Lets go of a mesh (objects built from it keep their own share).
    pub fn remove(&mut self, name: &str) -> Option<Arc<Mesh>> {
        self.meshes.remove(name)
    }

    pub fn len(&self) -> usize {
        self.meshes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.meshes.is_empty()
    }

    /// The mesh of an object: built in, or imported and held here.
    pub fn resolve(&self, spec: &ObjectSpec) -> Option<Arc<Mesh>> {
        match &spec.mesh {
            MeshSource::Builtin { model } => Some(Arc::new(model.mesh())),
            MeshSource::Imported { name, .. } => self.meshes.get(name).cloned(),
        }
    }
}
