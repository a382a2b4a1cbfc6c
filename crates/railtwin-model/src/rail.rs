//! The rail: Euler-Bernoulli beam of cubic Hermite elements (Eqs. 13-15) on discrete
//! spring-dashpot fasteners (Eqs. 16-19), both ends clamped.
//!
//! Node `i` sits at `x_start + i * le`; its DOFs are the displacement `u_i` (m, downward) and
//! the rotation `th_i = du/dx` (rad). The clamped end nodes carry no DOF, so the free DOFs
//! are `2 (i - 1) + {0, 1}` for the interior nodes `i = 1 .. n_nodes - 2`.
//!
//! Options (docs/model.md, "Track options"): a Timoshenko rail (`track.rail_beam`), whose
//! element is the interdependent-interpolation element of Friedman & Kosmatka (1993) on the
//! same DOFs (`th` is then the rotation of the section); and rail pads of finite length
//! (`track.pad_length_m`), each fastener a uniform Winkler foundation over its pad.

use crate::banded::SymBanded;
use crate::scenario::{grid_index, RailBeamTheory, Scenario};

/// Where a point load or a read-out sits on the rail: the four DOFs of its element and the
/// shape-function weights. A clamped DOF has weight 0 (and index 0, so it can be read safely).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailPoint {
    /// Element index.
    pub element: usize,
    /// Free-DOF indices of `[u_j, th_j, u_j+1, th_j+1]`.
    pub dofs: [usize; 4],
    /// Shape-function values `N1..N4` at the point: Hermite (Eq. 14), or the Timoshenko
    /// element's ([`timoshenko_shape`]).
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

/// Displacement shape functions of the Timoshenko element of Friedman & Kosmatka (1993)
/// (the interdependent interpolation, exact for a beam loaded only at its nodes) at
/// `xi` in an element of length `l` (m) with the shear parameter `phi = 12 E I / (kappa G A
/// l^2)`: `N1..N4` of `[u_j, th_j, u_j+1, th_j+1]`, `th` the rotation of the section. At
/// `phi = 0` they are the Hermite functions.
pub fn timoshenko_shape(xi: f64, l: f64, phi: f64) -> [f64; 4] {
    let s = xi / l;
    let c = 1.0 / (1.0 + phi);
    [
        c * (2.0 * s * s * s - 3.0 * s * s - phi * s + 1.0 + phi),
        c * l * (s * s * s - (2.0 + 0.5 * phi) * s * s + (1.0 + 0.5 * phi) * s),
        c * (-2.0 * s * s * s + 3.0 * s * s + phi * s),
        c * l * (s * s * s - (1.0 - 0.5 * phi) * s * s - 0.5 * phi * s),
    ]
}

/// Rotation shape functions of the same element (Friedman & Kosmatka 1993): the
/// section rotation `th(xi) = sum N_k q_k`, rad per unit nodal DOF (1/m for the
/// displacements, dimensionless for the rotations).
pub fn timoshenko_rotation_shape(xi: f64, l: f64, phi: f64) -> [f64; 4] {
    let s = xi / l;
    let c = 1.0 / (1.0 + phi);
    [
        c * 6.0 * (s * s - s) / l,
        c * (3.0 * s * s - (4.0 + phi) * s + 1.0 + phi),
        -c * 6.0 * (s * s - s) / l,
        c * (3.0 * s * s - (2.0 - phi) * s),
    ]
}

/// Stiffness of the Timoshenko element (Friedman & Kosmatka 1993; Przemieniecki's exact
/// matrix): `E I / ((1 + phi) l^3) [...]`, `ei` in N m^2, `l` in m, `phi` the shear
/// parameter. At `phi = 0` it is [`element_stiffness`].
pub fn timoshenko_element_stiffness(ei_n_m2: f64, l: f64, phi: f64) -> [[f64; 4]; 4] {
    let c = ei_n_m2 / ((1.0 + phi) * l * l * l);
    let k = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l],
    ];
    k.map(|row| row.map(|v| c * v))
}

/// Consistent mass of the Timoshenko element (Friedman & Kosmatka 1993): the
/// translational part `m l / (210 (1 + phi)^2) [...]` (`m` kg/m) plus the rotary part
/// `rho_i / (30 (1 + phi)^2 l) [...]` (`rho_i = rho I` kg m). At `phi = 0` and `rho_i = 0` it
/// is [`element_mass`].
pub fn timoshenko_element_mass(
    m_kg_per_m: f64,
    rho_i_kg_m: f64,
    l: f64,
    phi: f64,
) -> [[f64; 4]; 4] {
    let p = phi;
    let ct = m_kg_per_m * l / (210.0 * (1.0 + p) * (1.0 + p));
    let a = 70.0 * p * p + 147.0 * p + 78.0;
    let b = (35.0 * p * p + 77.0 * p + 44.0) * l / 4.0;
    let c = 35.0 * p * p + 63.0 * p + 27.0;
    let d = (35.0 * p * p + 63.0 * p + 26.0) * l / 4.0;
    let e = (7.0 * p * p + 14.0 * p + 8.0) * l * l / 4.0;
    let f = (7.0 * p * p + 14.0 * p + 6.0) * l * l / 4.0;
    let mt = [[a, b, c, -d], [b, e, d, -f], [c, d, a, -b], [-d, -f, -b, e]];
    let cr = rho_i_kg_m / (30.0 * (1.0 + p) * (1.0 + p) * l);
    let g = (3.0 - 15.0 * p) * l;
    let h = (10.0 * p * p + 5.0 * p + 4.0) * l * l;
    let r = (5.0 * p * p - 5.0 * p - 1.0) * l * l;
    let mr = [
        [36.0, g, -36.0, g],
        [g, h, -g, r],
        [-36.0, -g, 36.0, -g],
        [g, r, -g, h],
    ];
    let mut out = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            out[i][j] = ct * mt[i][j] + cr * mr[i][j];
        }
    }
    out
}

/// Nodes and weights of the 4-point Gauss-Legendre rule on [-1, 1] (exact to degree 7).
const GAUSS4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_85),
    (-0.339_981_043_584_856_26, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_26, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_85),
];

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
    /// Damping: the fastener dashpots, on the displacement DOFs (diagonal), N s/m. All zero
    /// with rail pads, whose damping is [`Self::pad_damping`].
    pub damping_diag: Vec<f64>,
    /// Fasteners: node index, position (m), stiffness (N/m), damping (N s/m).
    pub fasteners: Vec<Fastener>,
    /// Timoshenko shear parameter of the elements `phi = 12 E I / (kappa G A l^2)`,
    /// dimensionless; 0 for the Euler-Bernoulli rail (Hermite shape functions).
    pub shear_parameter: f64,
    /// Rail pad length, m (0: point fasteners).
    pub pad_length_m: f64,
    /// With pads (`pad_length_m > 0`): the consistent damping matrix of the pads, N s/m,
    /// which then replaces `damping_diag` (all zero). None for point fasteners.
    pub pad_damping: Option<SymBanded>,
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
        let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
        let phi = t.shear_parameter(le);
        let (m_e, k_e) = match t.rail_beam {
            RailBeamTheory::EulerBernoulli => (
                element_mass(t.rail_mass_kg_per_m, le),
                element_stiffness(ei, le),
            ),
            RailBeamTheory::Timoshenko => (
                timoshenko_element_mass(t.rail_mass_kg_per_m, t.rotary_inertia_kg_m(), le, phi),
                timoshenko_element_stiffness(ei, le, phi),
            ),
        };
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
            shear_parameter: phi,
            pad_length_m: t.pad_length_m,
            pad_damping: None,
        };
        if t.pad_length_m > 0.0 {
            let mut pad_damping = SymBanded::zeros(n_free);
            for k in 0..rail.fasteners.len() {
                let f = rail.fasteners[k];
                for (i, j, w) in rail.support_pattern(f.x_m) {
                    rail.stiffness.add(i, j, w * f.stiffness_n_per_m);
                    pad_damping.add(i, j, w * f.damping_n_s_per_m);
                }
            }
            rail.pad_damping = Some(pad_damping);
        } else {
            for f in &rail.fasteners {
                if let Some(i) = rail.u_dof(f.node) {
                    rail.stiffness.add(i, i, f.stiffness_n_per_m);
                    damping_diag[i] += f.damping_n_s_per_m;
                }
            }
        }
        rail.damping_diag = damping_diag;
        rail
    }

    /// How a fastener at `x_m` (a node) of unit stiffness (1 N/m) enters the stiffness
    /// matrix: the entries `(i, j, w)` of its support matrix (free DOFs, `i >= j`,
    /// dimensionless weights; a pair shared by two elements comes twice, the entries add
    /// up). A point fastener is `(u, u, 1)` at its node; a pad of length `a` is the
    /// Winkler foundation `int N^T N / a dx` over `[x - a/2, x + a/2]` (cut at the rail
    /// ends), integrated on each element it covers with the element's displacement shape
    /// functions by 4-point Gauss quadrature (exact: the integrand is of degree 6).
    pub fn support_pattern(&self, x_m: f64) -> Vec<(usize, usize, f64)> {
        let mut out = Vec::new();
        let le = self.element_length_m;
        let a = self.pad_length_m;
        if a == 0.0 {
            let node = ((x_m - self.x_start_m) / le).round() as usize;
            if let Some(i) = self.u_dof(node) {
                out.push((i, i, 1.0));
            }
            return out;
        }
        // In coordinates from the fastener's node (exact multiples of `le`), so that the
        // pieces add up to the pad length to rounding of the pad, not of the position.
        let node = ((x_m - self.x_start_m) / le).round() as usize;
        let lo = (-0.5 * a).max(-(node as f64) * le);
        let hi = (0.5 * a).min((self.n_elements - node) as f64 * le);
        let reach = (0.5 * a / le).ceil() as usize;
        let n_nodes = self.n_nodes();
        for e in node.saturating_sub(reach)..(node + reach).min(self.n_elements) {
            let x0 = (e as f64 - node as f64) * le;
            let (a0, a1) = (lo.max(x0) - x0, hi.min(x0 + le) - x0);
            if a1 <= a0 {
                continue;
            }
            let mut m = [[0.0; 4]; 4];
            let (mid, half) = (0.5 * (a0 + a1), 0.5 * (a1 - a0));
            for (g, wg) in GAUSS4 {
                let n = self.shape(mid + half * g);
                let w = wg * half / a;
                for (r, row) in m.iter_mut().enumerate() {
                    for (c, v) in row.iter_mut().enumerate().take(r + 1) {
                        *v += w * n[r] * n[c];
                    }
                }
            }
            let dofs = element_dofs(e, n_nodes);
            for r in 0..4 {
                let Some(i) = dofs[r] else { continue };
                for c in 0..=r {
                    let Some(j) = dofs[c] else { continue };
                    out.push((i, j, m[r][c]));
                }
            }
        }
        out
    }

    /// Displacement shape functions of an element at `xi` (m from its start): Hermite for
    /// the Euler-Bernoulli rail, the interdependent interpolation for the Timoshenko rail.
    pub fn shape(&self, xi: f64) -> [f64; 4] {
        if self.shear_parameter == 0.0 {
            hermite(xi, self.element_length_m)
        } else {
            timoshenko_shape(xi, self.element_length_m, self.shear_parameter)
        }
    }

    /// `y = C_T x` on the free DOFs `lo .. lo + x.len()` (those outside count as zero): the
    /// fastener dashpots, point or pad.
    pub fn damping_mul_window(&self, lo: usize, x: &[f64], y: &mut [f64]) {
        match &self.pad_damping {
            Some(c) => c.mul_vec_window(lo, x, y),
            None => {
                for ((yi, xi), c) in y.iter_mut().zip(x).zip(&self.damping_diag[lo..]) {
                    *yi = c * xi;
                }
            }
        }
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
        let mut weights = self.shape(xi);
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
