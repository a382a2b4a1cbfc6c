//! The rail: Euler-Bernoulli beam of cubic Hermite elements (Eqs. 13-15) on discrete
//! spring-dashpot fasteners (Eqs. 16-19), both ends clamped.
//!
//! Node `i` sits at `x_start + i * le`; its DOFs are the displacement `u_i` (m, downward) and
//! the rotation `th_i = du/dx` (rad). The clamped end nodes carry no DOF, so the free DOFs
//! are `2 (i - 1) + {0, 1}` for the interior nodes `i = 1 .. n_nodes - 2`.

use crate::banded::SymBanded;
use crate::scenario::{grid_index, Scenario};

/// Where a point load or a read-out sits on the rail: the four DOFs of its element and the
/// Hermite weights. A clamped DOF has weight 0 (and index 0, so it can be read safely).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailPoint {
    /// Element index.
    pub element: usize,
    /// Free-DOF indices of `[u_j, th_j, u_j+1, th_j+1]`.
    pub dofs: [usize; 4],
    /// Hermite shape-function values `N1..N4` (Eq. 14) at the point.
    pub weights: [f64; 4],
}

impl RailPoint {
    /// `sum_k N_k q[dof_k]`: the interpolated value of a nodal field `q`.
    #[inline]
    pub fn interpolate(&self, q: &[f64]) -> f64 {
        let mut s = 0.0;
        for k in 0..4 {
            s += self.weights[k] * q[self.dofs[k]];
        }
        s
    }

    /// The same point with DOF indices relative to a window starting at DOF `lo` (the
    /// point's DOFs must lie in the window; clamped DOFs have weight 0 and stay at 0).
    #[inline]
    pub fn shifted(&self, lo: usize) -> RailPoint {
        let mut p = *self;
        for k in 0..4 {
            debug_assert!(p.dofs[k] >= lo || p.weights[k] == 0.0);
            p.dofs[k] = p.dofs[k].saturating_sub(lo);
        }
        p
    }

    /// `q[dof_k] += N_k f`: spreads a point force `f` to the nodes.
    #[inline]
    pub fn spread(&self, f: f64, q: &mut [f64]) {
        for k in 0..4 {
            q[self.dofs[k]] += self.weights[k] * f;
        }
    }
}

/// Cubic Hermite shape functions of Eq. 14 at `xi` in an element of length `l`.
pub fn hermite(xi: f64, l: f64) -> [f64; 4] {
    let s = xi / l;
    [
        1.0 - 3.0 * s * s + 2.0 * s * s * s,
        xi * (1.0 - 2.0 * s + s * s),
        3.0 * s * s - 2.0 * s * s * s,
        xi * (s * s - s),
    ]
}

/// The rail's mesh, matrices and fasteners.
#[derive(Debug, Clone, PartialEq)]
pub struct RailBeam {
    /// Rail start (clamped end), m.
    pub x_start_m: f64,
    /// Rail end (clamped end), m.
    pub x_end_m: f64,
    /// Element length, m.
    pub element_length_m: f64,
    /// Number of elements.
    pub n_elements: usize,
    /// Consistent mass matrix (Eq. 15), free DOFs.
    pub mass: SymBanded,
    /// The same mass matrix by its node blocks: the mesh is uniform, so `M` is block
    /// Toeplitz with 2 x 2 blocks.
    pub mass_blocks: NodeBlocks,
    /// Stiffness: rail bending (Eq. 15) plus the fastener springs.
    pub stiffness: SymBanded,
    /// Damping: the fastener dashpots, on the displacement DOFs (diagonal), N s/m.
    pub damping_diag: Vec<f64>,
    /// Fasteners: node index, position (m), stiffness (N/m), damping (N s/m).
    pub fasteners: Vec<Fastener>,
}

/// One fastener (Eq. 17-19): spring and dashpot from a rail node to the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fastener {
    /// Node it supports.
    pub node: usize,
    /// Position, m.
    pub x_m: f64,
    /// Invalidation factor gamma in [0, 1].
    pub gamma: f64,
    /// Stiffness factor of the healthy fastener (1 = nominal `k_f`).
    pub stiffness_factor: f64,
    /// Stiffness `(1 - gamma) factor k_f`, N/m.
    pub stiffness_n_per_m: f64,
    /// Damping factor of the healthy fastener (1 = nominal `c_f`).
    pub damping_factor: f64,
    /// Damping `(1 - gamma) damping_factor c_f`, N s/m.
    pub damping_n_s_per_m: f64,
}

impl RailBeam {
    /// Builds the rail of a validated scenario.
    pub fn new(sc: &Scenario) -> Self {
        let t = &sc.track;
        let le = sc.element_length_m();
        let n_elements = ((t.x_end_m - t.x_start_m) / le).round() as usize;
        let n_nodes = n_elements + 1;
        let n_free = 2 * (n_nodes - 2);
        let mut mass = SymBanded::zeros(n_free);
        let mut stiffness = SymBanded::zeros(n_free);
        let m_e = element_mass(t.rail_mass_kg_per_m, le);
        let k_e = element_stiffness(t.rail_youngs_modulus_pa * t.rail_second_moment_m4, le);
        for e in 0..n_elements {
            let dofs = element_dofs(e, n_nodes);
            for a in 0..4 {
                let Some(i) = dofs[a] else { continue };
                for b in 0..=a {
                    let Some(j) = dofs[b] else { continue };
                    mass.add(i, j, m_e[a][b]);
                    stiffness.add(i, j, k_e[a][b]);
                }
            }
        }
        let mut damping_diag = vec![0.0; n_free];
        let n_per = t.elements_per_spacing as usize;
        // Fasteners at first_fastener_x_m + k ls, on the rail.
        let k0 = ((t.x_start_m - t.first_fastener_x_m) / t.fastener_spacing_m).ceil() as i64 - 1;
        let mut fasteners = Vec::new();
        for k in k0.. {
            let x = t.first_fastener_x_m + k as f64 * t.fastener_spacing_m;
            if x > t.x_end_m + 1e-9 {
                break;
            }
            let Some(node) = grid_index(x, t.x_start_m, le) else {
                continue;
            };
            if node < 0 || node as usize >= n_nodes {
                continue;
            }
            let node = node as usize;
            let here = |xf: f64| (xf - x).abs() <= 1e-6 * t.fastener_spacing_m;
            let gamma = t
                .failed_fasteners
                .iter()
                .find(|ff| here(ff.x_m))
                .map_or(0.0, |ff| ff.gamma);
            let (stiffness_factor, damping_factor) = t
                .fastener_stiffness
                .iter()
                .find(|fs| here(fs.x_m))
                .map_or((1.0, 1.0), |fs| (fs.factor, fs.damping_factor));
            fasteners.push(Fastener {
                node,
                x_m: x,
                gamma,
                stiffness_factor,
                stiffness_n_per_m: (1.0 - gamma) * stiffness_factor * t.fastener_stiffness_n_per_m,
                damping_factor,
                damping_n_s_per_m: (1.0 - gamma) * damping_factor * t.fastener_damping_n_s_per_m,
            });
        }
        debug_assert!(fasteners.windows(2).all(|w| w[1].node == w[0].node + n_per));
        let mut rail = Self {
            x_start_m: t.x_start_m,
            x_end_m: t.x_end_m,
            element_length_m: le,
            n_elements,
            mass_blocks: NodeBlocks::of_element(&m_e),
            mass,
            stiffness,
            damping_diag: vec![0.0; n_free],
            fasteners,
        };
        for f in &rail.fasteners {
            if let Some(i) = rail.u_dof(f.node) {
                rail.stiffness.add(i, i, f.stiffness_n_per_m);
                damping_diag[i] += f.damping_n_s_per_m;
            }
        }
        rail.damping_diag = damping_diag;
        rail
    }

    /// The LDL^T factor of the static stiffness `K_T` (rail bending plus fasteners).
    pub fn static_factor(&self) -> Result<crate::banded::BandedLdl, crate::ModelError> {
        self.stiffness
            .factor()
            .ok_or_else(|| crate::ModelError::InvalidParameter {
                key: "track".into(),
                value: "the assembled rail".into(),
                allowed: "a positive-definite static stiffness".into(),
            })
    }

    /// Number of nodes.
    pub fn n_nodes(&self) -> usize {
        self.n_elements + 1
    }

    /// Number of free DOFs.
    pub fn n_dofs(&self) -> usize {
        self.mass.n()
    }

    /// The interior node (`1 ..= n_nodes - 2`) at or before `x_m` (`up` false) or at or
    /// after it (`up` true), the nearest interior one off the rail.
    pub fn interior_node(&self, x_m: f64, up: bool) -> usize {
        let k = (x_m - self.x_start_m) / self.element_length_m;
        let k = if up { k.ceil() } else { k.floor() };
        (k.max(1.0) as usize).clamp(1, self.n_nodes() - 2)
    }

    /// The first and last interior nodes whose free DOFs are `lo .. hi` (a window of
    /// whole nodes, as [`Self::node_window_dofs`] gives).
    pub fn window_nodes(lo: usize, hi: usize) -> (usize, usize) {
        (lo / 2 + 1, (hi.max(2) - 2) / 2 + 1)
    }

    /// The free DOFs `lo .. hi` of the interior nodes `first ..= last`.
    pub fn node_window_dofs(first: usize, last: usize) -> (usize, usize) {
        (2 * (first - 1), 2 * (last - 1) + 2)
    }

    /// Free-DOF index of the displacement of `node` (None at a clamped end).
    pub fn u_dof(&self, node: usize) -> Option<usize> {
        (node >= 1 && node + 1 < self.n_nodes()).then(|| 2 * (node - 1))
    }

    /// Position of `node`, m.
    pub fn node_x_m(&self, node: usize) -> f64 {
        self.x_start_m + node as f64 * self.element_length_m
    }

    /// Whether `x_m` is on the rail.
    pub fn contains(&self, x_m: f64) -> bool {
        x_m >= self.x_start_m && x_m <= self.x_end_m
    }

    /// The element and Hermite weights at `x_m` (clamped to the rail).
    pub fn locate(&self, x_m: f64) -> RailPoint {
        let le = self.element_length_m;
        let s = ((x_m - self.x_start_m) / le).max(0.0);
        let element = (s as usize).min(self.n_elements - 1);
        let xi = (x_m - self.x_start_m - element as f64 * le).clamp(0.0, le);
        let mut weights = hermite(xi, le);
        let mut dofs = [0usize; 4];
        for (k, d) in element_dofs(element, self.n_nodes()).iter().enumerate() {
            match d {
                Some(i) => dofs[k] = *i,
                None => weights[k] = 0.0,
            }
        }
        RailPoint {
            element,
            dofs,
            weights,
        }
    }
}

/// A symmetric block-tridiagonal matrix with the same 2 x 2 blocks on every node:
/// row block `i` is `[lower, diag, upper]` acting on nodes `i-1, i, i+1`, with
/// `lower = upper^T`. It is what a uniform mesh of identical elements assembles to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeBlocks {
    /// Block of a node with itself: the end block of one element plus the start block of the
    /// next.
    pub diag: [[f64; 2]; 2],
    /// Block coupling a node to the next one.
    pub upper: [[f64; 2]; 2],
}

impl NodeBlocks {
    /// The blocks assembled from a 4 x 4 element matrix (DOFs `u_j, th_j, u_j+1, th_j+1`).
    pub fn of_element(e: &[[f64; 4]; 4]) -> Self {
        Self {
            diag: [
                [e[2][2] + e[0][0], e[2][3] + e[0][1]],
                [e[3][2] + e[1][0], e[3][3] + e[1][1]],
            ],
            upper: [[e[0][2], e[0][3]], [e[1][2], e[1][3]]],
        }
    }

    /// `y = A x + add` on a window of whole nodes (`x.len()` even); the nodes outside the
    /// window count as zero.
    pub fn mul_vec_add(&self, x: &[f64], add: &[f64], y: &mut [f64]) {
        let nodes = x.len() / 2;
        assert!(
            x.len().is_multiple_of(2) && add.len() == x.len() && y.len() == x.len(),
            "mul_vec_add: lengths"
        );
        let (d, u) = (self.diag, self.upper);
        for i in 0..nodes {
            let (x0, x1) = (x[2 * i], x[2 * i + 1]);
            let mut y0 = add[2 * i] + d[0][0] * x0 + d[0][1] * x1;
            let mut y1 = add[2 * i + 1] + d[1][0] * x0 + d[1][1] * x1;
            if i > 0 {
                // lower = upper^T
                let (p0, p1) = (x[2 * i - 2], x[2 * i - 1]);
                y0 += u[0][0] * p0 + u[1][0] * p1;
                y1 += u[0][1] * p0 + u[1][1] * p1;
            }
            if i + 1 < nodes {
                let (q0, q1) = (x[2 * i + 2], x[2 * i + 3]);
                y0 += u[0][0] * q0 + u[0][1] * q1;
                y1 += u[1][0] * q0 + u[1][1] * q1;
            }
            y[2 * i] = y0;
            y[2 * i + 1] = y1;
        }
    }
}

/// Free-DOF indices of element `e`'s `[u_e, th_e, u_e+1, th_e+1]` (None where clamped).
fn element_dofs(e: usize, n_nodes: usize) -> [Option<usize>; 4] {
    let node_dofs = |n: usize| -> [Option<usize>; 2] {
        if n == 0 || n + 1 == n_nodes {
            [None, None]
        } else {
            [Some(2 * (n - 1)), Some(2 * (n - 1) + 1)]
        }
    };
    let a = node_dofs(e);
    let b = node_dofs(e + 1);
    [a[0], a[1], b[0], b[1]]
}

/// Consistent mass matrix of a Hermite element (Eq. 15): `m l / 420 [...]`.
pub fn element_mass(m_kg_per_m: f64, l: f64) -> [[f64; 4]; 4] {
    let c = m_kg_per_m * l / 420.0;
    let m = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
    ];
    m.map(|row| row.map(|v| c * v))
}

/// Bending stiffness of a Hermite element (Eq. 15, with `E I / l^3`).
pub fn element_stiffness(ei_n_m2: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei_n_m2 / (l * l * l);
    let k = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
    ];
    k.map(|row| row.map(|v| c * v))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The node-block product equals the banded product of the assembled matrix, on the
    /// whole rail and on a window.
    #[test]
    fn node_blocks_match_the_assembled_mass_matrix() {
        let mut sc = Scenario::default();
        sc.track.elements_per_spacing = 2;
        let rail = RailBeam::new(&sc);
        let n = rail.n_dofs();
        let x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 113) as f64 - 56.0).collect();
        let add: Vec<f64> = (0..n).map(|i| (i % 5) as f64).collect();
        for (lo, hi) in [(0, n), (40, 140)] {
            let m = hi - lo;
            let mut y_band = vec![0.0; m];
            rail.mass.mul_vec_window(lo, &x[lo..hi], &mut y_band);
            let mut y_block = vec![0.0; m];
            rail.mass_blocks
                .mul_vec_add(&x[lo..hi], &add[lo..hi], &mut y_block);
            for i in 0..m {
                let expect = y_band[i] + add[lo + i];
                assert!(
                    (y_block[i] - expect).abs() <= 1e-12 * expect.abs().max(1.0),
                    "row {i}: {} vs {expect}",
                    y_block[i]
                );
            }
        }
    }
}
