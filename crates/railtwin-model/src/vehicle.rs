//! The 10-DOF vehicle of Section 2.1 (Eqs. 1-10, corrected as in docs/model.md).
//!
//! DOFs, positive downward and front-down: `[Zv, thv, Zt1, tht1, Zt2, tht2, Zw1, Zw2, Zw3, Zw4]`.
//! The stiffness and damping are built from the six suspension elongations, so they are
//! symmetric by construction and every coefficient of Eqs. 1-10 follows:
//! secondary `Zt1 - Zv - lt thv`, `Zt2 - Zv + lt thv`; primary `Zw1 - Zt1 - lw tht1`,
//! `Zw2 - Zt1 + lw tht1`, `Zw3 - Zt2 - lw tht2`, `Zw4 - Zt2 + lw tht2`.

use nalgebra::{SMatrix, SVector};

use crate::scenario::VehicleParams;

/// Number of vehicle DOFs.
pub const VEHICLE_DOFS: usize = 10;
/// 10 x 10 matrix.
pub type Mat10 = SMatrix<f64, VEHICLE_DOFS, VEHICLE_DOFS>;
/// 10-vector.
pub type Vec10 = SVector<f64, VEHICLE_DOFS>;

/// Index of the carbody bounce DOF `Zv`.
pub const ZV: usize = 0;
/// Index of the carbody pitch DOF `thv`.
pub const THV: usize = 1;
/// Index of the front bogie bounce DOF `Zt1`.
pub const ZT1: usize = 2;
/// Index of the front bogie pitch DOF `tht1`.
pub const THT1: usize = 3;
/// Index of the rear bogie bounce DOF `Zt2`.
pub const ZT2: usize = 4;
/// Index of the rear bogie pitch DOF `tht2`.
pub const THT2: usize = 5;
/// Index of wheelset `i` (0-based) in the DOF vector.
pub const fn wheel_dof(i: usize) -> usize {
    6 + i
}

/// Names of the DOFs, for outputs.
pub const VEHICLE_DOF_NAMES: [&str; VEHICLE_DOFS] = [
    "carbody_z_m",
    "carbody_pitch_rad",
    "bogie1_z_m",
    "bogie1_pitch_rad",
    "bogie2_z_m",
    "bogie2_pitch_rad",
    "wheelset1_z_m",
    "wheelset2_z_m",
    "wheelset3_z_m",
    "wheelset4_z_m",
];

/// The vehicle's matrices and gravity load.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Mass matrix, kg and kg m^2.
    pub mass: Mat10,
    /// Damping matrix, N s/m (and N m s/rad).
    pub damping: Mat10,
    /// Stiffness matrix, N/m (and N m/rad).
    pub stiffness: Mat10,
    /// Gravity load, N.
    pub gravity_load_n: Vec10,
}

impl Vehicle {
    /// Builds the matrices of Eq. 12 from Table 1's data.
    pub fn new(p: &VehicleParams, gravity_m_s2: f64) -> Self {
        let (lt, lw) = (p.bogie_half_spacing_m, p.axle_half_spacing_m);
        let mut mass = Mat10::zeros();
        let diag = [
            p.carbody_mass_kg,
            p.carbody_pitch_inertia_kg_m2,
            p.bogie_mass_kg,
            p.bogie_pitch_inertia_kg_m2,
            p.bogie_mass_kg,
            p.bogie_pitch_inertia_kg_m2,
            p.wheelset_mass_kg,
            p.wheelset_mass_kg,
            p.wheelset_mass_kg,
            p.wheelset_mass_kg,
        ];
        for (i, m) in diag.iter().enumerate() {
            mass[(i, i)] = *m;
        }
        // Each suspension element: (elongation as a linear form of the DOFs, k, c).
        let mut elements: Vec<(Vec10, f64, f64)> = Vec::with_capacity(6);
        let (ks, cs) = (p.secondary_stiffness_n_per_m, p.secondary_damping_n_s_per_m);
        let (kp, cp) = (p.primary_stiffness_n_per_m, p.primary_damping_n_s_per_m);
        let form = |terms: &[(usize, f64)]| {
            let mut b = Vec10::zeros();
            for &(i, v) in terms {
                b[i] += v;
            }
            b
        };
        // secondary: Zt1 - Zv - lt thv ; Zt2 - Zv + lt thv
        elements.push((form(&[(ZT1, 1.0), (ZV, -1.0), (THV, -lt)]), ks, cs));
        elements.push((form(&[(ZT2, 1.0), (ZV, -1.0), (THV, lt)]), ks, cs));
        // primary: Zw1 - Zt1 - lw tht1 ; Zw2 - Zt1 + lw tht1 ; Zw3 - Zt2 - lw tht2 ; Zw4 - Zt2 + lw tht2
        for (w, t, th, s) in [
            (0, ZT1, THT1, -1.0),
            (1, ZT1, THT1, 1.0),
            (2, ZT2, THT2, -1.0),
            (3, ZT2, THT2, 1.0),
        ] {
            elements.push((
                form(&[(wheel_dof(w), 1.0), (t, -1.0), (th, s * lw)]),
                kp,
                cp,
            ));
        }
        let mut stiffness = Mat10::zeros();
        let mut damping = Mat10::zeros();
        for (b, k, c) in &elements {
            // K += k b b^T ; C += c b b^T
            let bbt = b * b.transpose();
            stiffness += bbt * *k;
            damping += bbt * *c;
        }
        let g = gravity_m_s2;
        let mut gravity_load_n = Vec10::zeros();
        gravity_load_n[ZV] = p.carbody_mass_kg * g;
        gravity_load_n[ZT1] = p.bogie_mass_kg * g;
        gravity_load_n[ZT2] = p.bogie_mass_kg * g;
        for w in 0..4 {
            gravity_load_n[wheel_dof(w)] = p.wheelset_mass_kg * g;
        }
        Self {
            mass,
            damping,
            stiffness,
            gravity_load_n,
        }
    }

    /// Static equilibrium of the vehicle with its wheelsets held at `wheel_z_m`:
    /// returns the displacements (wheel DOFs as given) and the four wheel loads, N
    /// (the contact forces that hold the vehicle up).
    ///
    /// The vehicle on its four wheels is statically determinate, so the loads do not depend
    /// on `wheel_z_m`: `K_rr z_r = F_r - K_rw z_w`, `f = F_w - K_wr z_r - K_ww z_w`.
    pub fn static_equilibrium(&self, wheel_z_m: [f64; 4]) -> (Vec10, [f64; 4]) {
        let k_rr = self.stiffness.fixed_view::<6, 6>(0, 0).into_owned();
        let k_rw = self.stiffness.fixed_view::<6, 4>(0, 6).into_owned();
        let k_ww = self.stiffness.fixed_view::<4, 4>(6, 6).into_owned();
        let zw = nalgebra::Vector4::from(wheel_z_m);
        let f_r = self.gravity_load_n.fixed_rows::<6>(0).into_owned();
        let f_w = self.gravity_load_n.fixed_rows::<4>(6).into_owned();
        let rhs = f_r - k_rw * zw;
        let z_r = k_rr
            .cholesky()
            .expect("the sprung vehicle's stiffness is positive definite for positive k_p, k_s")
            .solve(&rhs);
        let f = f_w - k_rw.transpose() * z_r - k_ww * zw;
        let mut z = Vec10::zeros();
        z.fixed_rows_mut::<6>(0).copy_from(&z_r);
        z.fixed_rows_mut::<4>(6).copy_from(&zw);
        (z, [f[0], f[1], f[2], f[3]])
    }
}
