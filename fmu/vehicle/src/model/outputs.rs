//! Wheel forces, safety maxima and the published outputs, evaluated at a time inside a step.

use super::*;

/// Wheel–rail quantities of one wheelset.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelForces {
    /// Position, m.
    pub x: f64,
    /// Rail-on-wheel lateral forces (left, right), N.
    pub q: [f64; 2],
    /// Rail-on-wheel vertical forces (left, right), N.
    pub p: [f64; 2],
    /// Force on the track: Fy, Fz, Mx (about the track centre line), N, N·m.
    pub on_track: [f64; 3],
}

/// Running maxima of the safety indices of one car (seed eqs. 7–10).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Safety {
    /// Largest wheelset lateral force |Q_L + Q_R|, N.
    pub q_max: f64,
    /// Largest derailment factor |Q|/P of a wheel.
    pub derailment_max: f64,
    /// Largest offload factor ΔP/P̄ = (P̄ − P)/P̄ of a wheel, P̄ its static load.
    pub offload_max: f64,
    /// Largest overturning factor |P_L − P_R|/(P_L + P_R) of a wheelset.
    pub overturning_max: f64,
}

/// Outputs at the current time.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Per wheelset (64).
    pub wheel: Vec<WheelForces>,
    /// Per gangway: dy, dz, vy, vz.
    pub gangway: Vec<[f64; 4]>,
    /// Per car: ay, az.
    pub accel: Vec<[f64; 2]>,
    /// Per car: safety maxima.
    pub safety: Vec<Safety>,
}

fmi2_export::clone_by_fields!(Outputs {
    wheel,
    gangway,
    accel,
    safety
});

impl Model {
    /// Wheel forces, safety maxima and (if `publish`) all outputs at time self.time + tau.
    pub(super) fn evaluate(&mut self, inputs: &Inputs, tau: f64, acc: &[[f64; 3]], publish: bool) {
        let at = self.at_time(self.time + tau);
        let kin: Vec<_> = (0..self.core.cars.len())
            .map(|i| self.wheelsets(i, inputs, tau, acc, &at))
            .collect();
        self.evaluate_with(inputs, tau, &kin, &at, publish);
    }

    /// As [`Model::evaluate`], with the wheelsets' (q, q̇, q̈) per car and [`Model::at_time`] at that
    /// time already known.
    pub(super) fn evaluate_with(
        &mut self,
        inputs: &Inputs,
        tau: f64,
        kin: &[(Vw, Vw, Vw)],
        at: &AtTime,
        publish: bool,
    ) {
        let n_cars = self.core.cars.len();
        if self.outputs.wheel.is_empty() {
            self.outputs.wheel = (0..MAX_WHEELSETS)
                .map(|_| WheelForces {
                    x: PARKED_X,
                    ..WheelForces::default()
                })
                .collect();
            self.outputs.gangway = vec![[0.0; 4]; MAX_GANGWAYS];
            self.outputs.accel = vec![[0.0; 2]; MAX_CARS];
            self.outputs.safety = vec![Safety::default(); MAX_CARS];
        }
        let g = self.core.data.general.clone();
        let t = self.time + tau;
        let core = Arc::clone(&self.core);
        for (i, &(q, qd, qdd)) in kin.iter().enumerate().take(n_cars) {
            let car = &core.cars[i];
            let km = &core.kinds[car.kind];
            let st = &self.state[i];
            // Generalised suspension forces on the wheelsets, F_s = −(K_wf u + K_ww q_w + C_wf u̇ + C_ww q̇_w).
            let f_s = -(wf_mul(&km.k_wf, &st.u)
                + ww_mul(&km.k_ww, &q)
                + wf_mul(&km.c_wf, &st.v)
                + ww_mul(&km.c_ww, &qd));
            let mut safety = self.outputs.safety[i];
            let hertz = core
                .hertz
                .as_ref()
                .and_then(|h| h.get(car.kind))
                .zip(self.full.get(i));
            let rails = if hertz.is_some() {
                Some(self.rails(i, inputs, tau, at))
            } else {
                None
            };
            for j in 0..4 {
                let k = 4 * i + j;
                let mw = km.m_w[3 * j];
                // Rail on wheelset: R = M_w q̈_w − F_s − F_gravity (F_gravity = −m_w g on z).
                let ry = km.m_w[3 * j] * qdd[3 * j] - f_s[3 * j];
                let rz = km.m_w[3 * j + 1] * qdd[3 * j + 1] - f_s[3 * j + 1] + mw * g.gravity;
                let rphi = km.m_w[3 * j + 2] * qdd[3 * j + 2] - f_s[3 * j + 2];
                // ΣQ = R_y; P_L + P_R = R_z; b(P_L − P_R) + r0·ΣQ = R_φ (left wheel at +y, contact r0 below the axle).
                let b = g.contact_half_distance;
                let p_diff = (rphi - g.wheel_radius * ry) / b;
                let mut p = [0.5 * (rz + p_diff), 0.5 * (rz - p_diff)];
                // Lateral force shared equally by the two wheels (documented assumption).
                let mut qq = [0.5 * ry, 0.5 * ry];
                let (mut ry, mut rz) = (ry, rz);
                if let (Some((hcar, [u, v, _])), Some(rails)) = (hertz, &rails) {
                    for side in 0..2 {
                        let r = rails[j][side];
                        p[side] = hcar.load(j, hcar.approach(u, j, side, r[0]));
                        qq[side] = hcar.lateral(u, v, j, r[1], r[2]);
                    }
                    ry = qq[0] + qq[1];
                    rz = p[0] + p[1];
                }
                let x = car.centre0 + km.wheelset_x[j] + core.speed * t;
                let wf = WheelForces {
                    x,
                    q: qq,
                    p,
                    // Force on the track: −R; moment about the track centre line at rail level −b(P_L − P_R).
                    on_track: [-ry, -rz, -b * (p[0] - p[1])],
                };
                let p_static = km.static_wheel_load[j];
                safety.q_max = safety.q_max.max(ry.abs());
                for side in 0..2 {
                    if p[side] > 0.0 {
                        safety.derailment_max = safety.derailment_max.max(qq[side].abs() / p[side]);
                        self.unloaded[k][side] = false;
                    } else if !self.unloaded[k][side] {
                        self.unloaded[k][side] = true;
                        self.events.push(if hertz.is_some() {
                            format!(
                                "t = {t:.4} s: lift-off of the {} wheel of wheelset {} (car {}): contact lost, P = 0",
                                ["left", "right"][side],
                                k + 1,
                                i + 1
                            )
                        } else {
                            format!(
                                "t = {t:.4} s: wheel load of wheelset {} (car {}, {} wheel) fell to {:.1} N ≤ 0 (wheel unloading)",
                                k + 1,
                                i + 1,
                                ["left", "right"][side],
                                p[side]
                            )
                        });
                    }
                    safety.offload_max = safety.offload_max.max((p_static - p[side]) / p_static);
                }
                if rz > 0.0 {
                    safety.overturning_max = safety.overturning_max.max((p[0] - p[1]).abs() / rz);
                }
                self.outputs.wheel[k] = wf;
            }
            self.outputs.safety[i] = safety;
            if publish {
                let fh = g.floor_height;
                // Floor point (0, 0, h_f): a_y = ÿ − h_f φ̈, a_z = z̈.
                self.outputs.accel[i] = [st.a[0] - fh * st.a[2], st.a[1]];
            }
        }
        if publish {
            let hg = g.gangway_height;
            for j in 0..n_cars.saturating_sub(1) {
                let (a, b) = (&self.state[j], &self.state[j + 1]);
                let (ka, kb) = (
                    &self.core.kinds[self.core.cars[j].kind],
                    &self.core.kinds[self.core.cars[j + 1].kind],
                );
                let (la, lb) = (0.5 * self.core.cars[j].length, 0.5 * self.core.cars[j + 1].length);
                let end = |u: &Vf, us: &Vf, rx: f64| {
                    let d = u - us;
                    // u_y = y + ψ r_x − φ r_z, u_z = z − θ r_x at r = (r_x, 0, h_g).
                    [d[0] + d[4] * rx - d[2] * hg, d[1] - d[3] * rx]
                };
                let zero = Vf::zeros();
                let front = end(&b.u, &kb.u_static, lb);
                let rear = end(&a.u, &ka.u_static, -la);
                let vfront = end(&b.v, &zero, lb);
                let vrear = end(&a.v, &zero, -la);
                self.outputs.gangway[j] = [
                    front[0] - rear[0],
                    front[1] - rear[1],
                    vfront[0] - vrear[0],
                    vfront[1] - vrear[1],
                ];
            }
        }
    }
}
