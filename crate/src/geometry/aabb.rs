use super::Vector;

/// An axis-aligned box, closed on every side: a point on a face is inside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb<V> {
    pub min: V,
    pub max: V,
}

impl<V: Vector> Aabb<V> {
    pub fn new(min: V, max: V) -> Self {
        Self { min, max }
    }

    /// The box that holds every point; `None` for no points.
    pub fn of_points(points: impl IntoIterator<Item = V>) -> Option<Self> {
        let mut it = points.into_iter();
        let first = it.next()?;
        Some(it.fold(Self::new(first, first), |b, p| b.grown_to(p)))
    }

    pub fn grown_to(self, p: V) -> Self {
        Self::new(self.min.min_by_axis(p), self.max.max_by_axis(p))
    }

    pub fn union(self, o: Self) -> Self {
        Self::new(self.min.min_by_axis(o.min), self.max.max_by_axis(o.max))
    }

    pub fn center(&self) -> V {
        (self.min + self.max) * 0.5
    }

    pub fn size(&self) -> V {
        self.max - self.min
    }

    pub fn contains(&self, p: V) -> bool {
        (0..V::DIM).all(|i| p.axis(i) >= self.min.axis(i) && p.axis(i) <= self.max.axis(i))
    }

    pub fn overlaps(&self, o: &Self) -> bool {
        (0..V::DIM).all(|i| self.min.axis(i) <= o.max.axis(i) && o.min.axis(i) <= self.max.axis(i))
    }
}
