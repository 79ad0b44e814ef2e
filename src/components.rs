//! Connected components.

use crate::graph::{Csr, NONE};

/// Connected components of a graph, numbered in order of their smallest
/// vertex id.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Components {
    /// Component of every vertex.
    pub of: Vec<u32>,
    /// CSR offsets into `vertices`, one range per component.
    pub offsets: Vec<usize>,
    /// Vertices grouped by component, ascending within each.
    pub vertices: Vec<u32>,
}

impl Components {
    /// Labels the components of `g` by an iterative BFS (no recursion); an
    /// isolated vertex is a component of its own, a graph without vertices
    /// has none.
    ///
    /// Cost: O(V + E) time, `12 V` bytes.
    ///
    /// ```
    /// let g = bfg::Csr::from_edges(5, [(0, 3), (1, 2)]).unwrap();
    /// let c = bfg::Components::new(&g);
    /// assert_eq!(c.of, vec![0, 1, 1, 0, 2]);
    /// assert_eq!(c.vertices_of(0), &[0, 3]);
    /// ```
    pub fn new(g: &Csr) -> Components {
        let n = g.vertex_count();
        let mut of = vec![NONE; n];
        let mut queue: Vec<u32> = Vec::new();
        let mut count = 0u32;
        for s in 0..n {
            if of[s] != NONE {
                continue;
            }
            of[s] = count;
            queue.clear();
            queue.push(s as u32);
            let mut head = 0;
            while head < queue.len() {
                let u = queue[head] as usize;
                head += 1;
                for &w in g.neighbors_slice(u) {
                    if of[w as usize] == NONE {
                        of[w as usize] = count;
                        queue.push(w);
                    }
                }
            }
            count += 1;
        }
        let (offsets, vertices) = crate::grouping::group_by_owner(&of, count as usize);
        Components {
            of,
            offsets,
            vertices,
        }
    }

    /// The single component of a connected graph with `n` vertices.
    pub(crate) fn single(n: usize) -> Components {
        Components {
            of: vec![0; n],
            offsets: vec![0, n],
            vertices: (0..n as u32).collect(),
        }
    }

    /// Number of components. O(1).
    pub fn count(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Vertices of component `c`, ascending. O(1).
    ///
    /// # Panics
    /// When `c >= count()`.
    pub fn vertices_of(&self, c: usize) -> &[u32] {
        &self.vertices[self.offsets[c]..self.offsets[c + 1]]
    }
}
