//! The Hertz-contact path (`contact = "hertz"`): rail geometry under each wheel and the 27-DOF
//! Newmark step with Hertzian vertical contact and linear Kalker creep.

use super::*;

impl Model {
    /// Rail geometry under each wheel of car `i` at self.time + tau (`at` = [`Model::at_time`] of
    /// that time): [wheelset][left, right] = (z_r, y_r, ∂y_r/∂t) — bridge track motion (extrapolated
    /// with its rate) plus irregularity.
    pub(super) fn rails(&self, i: usize, inputs: &Inputs, tau: f64, at: &AtTime) -> [[[f64; 3]; 2]; 4] {
        let core = &self.core;
        let v = core.speed;
        let b = core.data.general.contact_half_distance;
        let mut out = [[[0.0; 3]; 2]; 4];
        for (j, wheel) in out.iter_mut().enumerate() {
            let k = 4 * i + j;
            let tr = &inputs.track[k];
            let rate = [tr[3] + v * tr[6], tr[4] + v * tr[7], tr[5]];
            let (dy, dz, rx) = (
                tr[0] + rate[0] * tau,
                tr[1] + rate[1] * tau,
                tr[2] + rate[2] * tau,
            );
            let s = at.irregularity.get(k);
            for (side, r) in wheel.iter_mut().enumerate() {
                let sg = crate::hertz::SIDES[side];
                r[0] = dz + sg * b * rx;
                r[1] = dy;
                // Creepage uses the rail's material velocity ∂y/∂t at the contact (the bridge's vy),
                // not the rate of the geometry along the moving wheel.
                r[2] = tr[3];
                if let Some(s) = &s {
                    // z_L,R = z_v ± b θ_c, y_L,R = y_a ± g/2.
                    r[0] += s.r[0] + sg * b * s.r[2];
                    r[1] += s.r[1] + 0.5 * sg * s.r[3];
                }
            }
        }
        out
    }

    /// Rate along the moving wheelset j of car i of the mean rail geometry (y, z, φ): track rates
    /// plus V times the irregularity slopes.
    pub(super) fn rail_rates(&self, i: usize, inputs: &Inputs, j: usize, at: &AtTime) -> [f64; 3] {
        let acc = vec![[0.0; 3]; MAX_WHEELSETS];
        let (_, qd, _) = self.wheelsets(i, inputs, 0.0, &acc, at);
        [qd[3 * j], qd[3 * j + 1], qd[3 * j + 2]]
    }

    /// Quasi-static start of the 27-DOF cars (hertz): K u = F, iterating the Hertz remainder.
    pub(super) fn init_hertz(&mut self, inputs: &Inputs) -> UnitResult<()> {
        let core = self.core.clone();
        let Some(hc) = core.hertz.as_ref() else {
            return Ok(());
        };
        let mut full = Vec::with_capacity(self.core.cars.len());
        let at = self.at_time(self.time);
        for i in 0..self.core.cars.len() {
            let h = &hc[self.core.cars[i].kind];
            let chol = h.k.cholesky().ok_or_else(|| {
                fail("vehicle: the contact stiffness matrix is not positive definite".into())
            })?;
            let rails = self.rails(i, inputs, 0.0, &at);
            let base = self.full_external(i, inputs, h, &at);
            // Start from the linearised contact (the wheels follow the rails), then iterate the remainder.
            let mut u = chol.solve(&(base + h.contact_forces_with(&V27::zeros(), &rails, false)));
            for _ in 0..50 {
                let un = chol.solve(&(base + h.contact_forces(&u, &rails)));
                let done = (un - u).amax() < 1e-14;
                u = un;
                if done {
                    break;
                }
            }
            // Wheelsets start with the rate of the rail under them (a stiff Hertz contact turns any
            // velocity mismatch into a large impact), the rest at rest; a from the equation of motion.
            let mut v = V27::zeros();
            for j in 0..4 {
                let (y, z, phi) = crate::hertz::ws(j);
                let rate = self.rail_rates(i, inputs, j, &at);
                v[y] = rate[0];
                v[z] = rate[1];
                v[phi] = rate[2];
            }
            let f = base + h.contact_forces(&u, &rails) - h.k * u - h.c * v;
            let a = V27::from_fn(|d, _| f[d] / h.m[d]);
            self.state[i].u = Vf::from_fn(|d, _| u[d]);
            self.state[i].v = Vf::from_fn(|d, _| v[d]);
            self.state[i].a = Vf::from_fn(|d, _| a[d]);
            full.push([u, v, a]);
        }
        self.full = full;
        let zero = vec![[0.0; 3]; MAX_WHEELSETS];
        self.evaluate(inputs, 0.0, &zero, true);
        Ok(())
    }

    /// External forces on all 27 DOFs (hertz) at the time of `at`: body/bogie loads and gravity,
    /// wheelset gravity + P_s.
    pub(super) fn full_external(&self, i: usize, inputs: &Inputs, h: &HertzCar, at: &AtTime) -> V27 {
        let fe = self.external(i, inputs, at);
        V27::from_fn(|d, _| if d < NF { fe[d] } else { h.f_const[d] })
    }

    pub(super) fn inverse_effective_full(
        &mut self,
        nm: &Newmark,
        hc: &[HertzCar],
    ) -> UnitResult<Arc<Vec<M27>>> {
        let key = nm.h.to_bits();
        if let Some((_, m)) = self.hcache.iter().find(|(k, _)| *k == key) {
            return Ok(m.clone());
        }
        let mut inv = Vec::with_capacity(hc.len());
        for h in hc {
            let k_hat = h.k + M27::from_diagonal(&h.m) * nm.a0 + h.c * nm.a1;
            let chol = k_hat
                .cholesky()
                .ok_or_else(|| fail("vehicle: effective 27-DOF matrix not positive definite".into()))?;
            inv.push(chol.inverse());
        }
        let arc = Arc::new(inv);
        if self.hcache.len() > 4 {
            self.hcache.remove(0);
        }
        self.hcache.push((key, arc.clone()));
        Ok(arc)
    }

    /// Hertz option: Newmark on all 27 DOFs per car with the contact remainder iterated.
    pub(super) fn step_hertz(&mut self, t_end: f64, inputs: &Inputs, dt_max: f64) -> UnitResult<()> {
        let big_h = t_end - self.time;
        if big_h.is_nan() || big_h <= 0.0 {
            return Err(fail(format!(
                "vehicle: step to {t_end} s from {} s is not forward",
                self.time
            )));
        }
        let core = self.core.clone();
        let Some(hc) = core.hertz.as_ref() else {
            return Ok(());
        };
        let n = ((big_h / dt_max) - 1e-9).ceil().max(1.0) as usize;
        let h = big_h / n as f64;
        let nm = Newmark::average_acceleration(h);
        let inv = self.inverse_effective_full(&nm, hc)?;
        let zero = vec![[0.0; 3]; MAX_WHEELSETS];
        for s in 1..=n {
            let tau = s as f64 * h;
            let at = self.at_time(self.time + tau);
            for i in 0..self.core.cars.len() {
                let kind = self.core.cars[i].kind;
                let hcar = &hc[kind];
                let rails = self.rails(i, inputs, tau, &at);
                let base = self.full_external(i, inputs, hcar, &at);
                let [u, v, a] = self.full[i];
                let mterm = u * nm.a0 + v * nm.a2 + a * nm.a3;
                let cterm = u * nm.a1 + v * nm.a4 + a * nm.a5;
                let f_hat = base + hcar.m.component_mul(&mterm) + hcar.c * cterm;
                let kinv = &inv[kind];
                let mut un = u;
                for _ in 0..30 {
                    let next = kinv * (f_hat + hcar.contact_forces(&un, &rails));
                    let done = (next - un).amax() <= 1e-13 * (1.0 + next.amax());
                    un = next;
                    if done {
                        break;
                    }
                }
                let an = (un - u) * nm.a0 - v * nm.a2 - a * nm.a3;
                let vn = v + a * nm.a6 + an * nm.a7;
                self.full[i] = [un, vn, an];
                let st = &mut self.state[i];
                st.u = Vf::from_fn(|d, _| un[d]);
                st.v = Vf::from_fn(|d, _| vn[d]);
                st.a = Vf::from_fn(|d, _| an[d]);
            }
            self.steps += 1;
            self.evaluate(inputs, tau, &zero, s == n);
        }
        self.time = t_end;
        Ok(())
    }
}
