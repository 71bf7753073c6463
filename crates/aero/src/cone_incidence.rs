//! Supersonic normal-force slope of a sharp circular cone at small
//! incidence from the exact inviscid first-order conical-flow theory of
//! A. H. Stone, "On supersonic flow past a slightly yawing cone",
//! J. Math. Phys. 27, 1948 (tabulated by Z. Kopal, "Tables of supersonic
//! flow around yawing cones", MIT Tech. Rep. 3, 1947).
//!
//! The linearized incidence term `Cp₁ = 4 α tan θc cos φ` (Tsien 1938) gives
//! every cone `CN_α = 2` per radian on the base area; the exact first-order
//! theory gives less (NACA TN 3527 Table I: 1.83–1.91 for 4°–9.5° cones at
//! Mach 3–6.3). This module computes the exact value:
//!
//! - zero order: the Taylor–Maccoll flow between the conical shock of angle
//!   β and the cone θc (velocities in units of the limiting speed, so
//!   `a² = (γ−1)(1 − u² − v²)/2`);
//! - first order, every quantity `f₀(θ) + α f₁(θ) cos φ` (the azimuthal
//!   velocity `α w₁(θ) sin φ`), α the angle between the free stream and the
//!   cone axis: continuity, the r- and φ-components of Crocco's theorem
//!   (`u₁' = v₁`; `v₀ W' + u₀ W = −a₀² σ₁/(γ(γ−1))` with `W = u₁ + w₁ sin θ`),
//!   the energy integral and the entropy perturbation `σ₁ = s₁/c_v`, which is
//!   constant across the layer;
//! - the shock displaced to `β + α ε cos φ` with the Rankine–Hugoniot
//!   relations linearized (the free stream meets it locally as a shock of
//!   angle `β + α(1 + ε) cos φ`) and transferred to `θ = β`;
//! - tangency `v₁(θc) = 0`. The equations are linear in ε: two integrations
//!   (ε = 0 and 1) are combined to meet it;
//! - `CN_α = A / (2 tan θc)` on the base area for a surface pressure
//!   `Cp = Cp₀ + A α cos φ` (the force is normal to the cone axis).
//!
//! Stone's entropy (and density) on the surface is not uniform where it
//! should be (Ferri's vortical layer, 1950); the surface pressure is correct
//! to first order and is the only output used here.
//!
//! Numerics: the independent variable is `τ = √(−v₀)` (τ falls from
//! `τ_s` behind the shock to 0 on the cone), in which the equation for W,
//! singular at the cone in θ (`W ~ √(θ − θc)`), becomes regular; every
//! right-hand side then divides only by `N = −(a₀² − v₀²) v₀'`, a₀², u₀,
//! ρ₀ and sin θ. Fixed-step fourth-order Runge–Kutta, uniform in
//! `ξ = ln((τ_s − τ + x₀)/(τ + c))`, which clusters the steps where the flow
//! behind a weak shock is nearly sonic normal to it (a near-pole at
//! `x₀ = ζ_s/(4(γ+1)τ_s³)` beyond the shock, `ζ_s = a_s² − v_s²`) and next
//! to a slender cone (`c = √(q∞ sin θc)`); [`STEPS_PER_UNIT`] steps per unit
//! of ξ, between [`MIN_STEPS`] and [`MAX_STEPS`] (16 to about 160 steps in
//! practice). Against an adaptive Dormand–Prince solution of the same
//! equations (relative tolerance 1e-12, lvmdo's Python prototype), `CN_α`
//! agrees to 2e-5 over Mach 1.05–50 and θc 0.1°–40° (largest for the weak
//! shocks of cones under 2°; 7e-6 at 5°, 2e-6 at 10°, 5e-7 from 20°). The
//! shock angle comes from a bracketed regula falsi on the zero order
//! alone.
//!
//! Checks (tests below): the slender-body limit `CN_α → 2` as θc → 0, and
//! NACA TN 3527 Table I (Syvertson & Dennis 1956, theory column for cones
//! alone), which this reproduces within 0.3 % (its two decimals).
//!
//! The zero order is the exact Taylor–Maccoll cone flow, so the same
//! integration also gives the zero-incidence surface pressure
//! ([`cone_pressure_coefficient`]), within 2e-4 of an independent
//! Taylor–Maccoll integration.
//!
//! For use inside a loop, [`ConeIncidenceTable`] holds `κ = CN_α / 2` and
//! the surface pressure on a Mach × half-angle grid (solved once, then
//! allocation-free bilinear lookups); [`cone_cp`] serves the pressure from
//! one table per process.

use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;

use lvmdo_bus::interp::locate;

/// Surface pressure coefficient of a sharp cone of half-angle
/// `half_angle_rad` at zero incidence and supersonic `mach` (Rasmussen 1967).
#[inline]
pub fn cone_cp_rasmussen(mach: f64, half_angle_rad: f64, gamma: f64) -> f64 {
    if half_angle_rad <= 0.0 {
        return 0.0;
    }
    let th = half_angle_rad;
    let k2 = (mach * th).powi(2);
    let g = gamma;
    th * th * (1.0 + ((g + 1.0) * k2 + 2.0) / ((g - 1.0) * k2 + 2.0) * ((g + 1.0) / 2.0 + 1.0 / k2).ln())
}

/// RK4 steps per unit of the clustered variable ξ in one integration from
/// the shock to the cone.
pub const STEPS_PER_UNIT: f64 = 6.0;
/// Fewest RK4 steps of one integration.
pub const MIN_STEPS: usize = 16;
/// Most RK4 steps of one integration.
pub const MAX_STEPS: usize = 400;

/// Ratio of specific heats used by [`ConeIncidenceTable::new`] (air).
pub const TABLE_GAMMA: f64 = 1.4;

/// Free-stream Mach numbers of the table rows.
const TABLE_MACH: [f64; 29] = [
    1.05, 1.1, 1.15, 1.2, 1.3, 1.4, 1.5, 1.65, 1.8, 2.0, 2.25, 2.5, 2.75, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0,
    8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0,
];

/// Cone half-angles of the table columns, degrees (dense near 0, where κ
/// varies with the hypersonic similarity parameter `M θc`).
const TABLE_HALF_ANGLE_DEG: [f64; 26] = [
    0.0, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 14.0, 16.0,
    18.0, 20.0, 22.5, 25.0, 27.5, 30.0,
];

const N_MACH: usize = TABLE_MACH.len();
const N_ANGLE: usize = TABLE_HALF_ANGLE_DEG.len();

/// Free stream in limiting-speed units (`q² + 2a²/(γ−1) = 1`), ρ∞ = 1.
#[derive(Debug, Clone, Copy)]
struct Freestream {
    gamma: f64,
    mach: f64,
    q: f64,
    p: f64,
    k: f64,
}

/// Flow just behind an oblique shock of angle b and its b-derivatives.
#[derive(Debug, Clone, Copy)]
struct Shock {
    /// θ-velocity behind the shock (negative: towards the axis).
    v: f64,
    dv: f64,
    p: f64,
    dp: f64,
    rho: f64,
    drho: f64,
}

impl Freestream {
    fn new(mach: f64, gamma: f64) -> Self {
        let h = 0.5 * (gamma - 1.0) * mach * mach;
        let q2 = h / (1.0 + h);
        let a2 = 0.5 * (gamma - 1.0) * (1.0 - q2);
        Self {
            gamma,
            mach,
            q: q2.sqrt(),
            p: a2 / gamma,
            k: (gamma - 1.0) / (gamma + 1.0),
        }
    }

    /// Prandtl's relation `v_n1 v_n2 = k (1 − v_t²)` and the momentum and
    /// mass balances across the shock.
    fn shock(&self, b: f64) -> Shock {
        let (s, c) = b.sin_cos();
        let q = self.q;
        let q2 = q * q;
        let v = -self.k * (1.0 - q2 * c * c) / (q * s);
        let dv = -self.k * c * (q2 * (1.0 + s * s) - 1.0) / (q * s * s);
        let vn1 = -q * s;
        let dvn1 = -q * c;
        Shock {
            v,
            dv,
            p: self.p + vn1 * (vn1 - v),
            dp: dvn1 * (2.0 * vn1 - v) - vn1 * dv,
            rho: vn1 / v,
            drho: (dvn1 * v - vn1 * dv) / (v * v),
        }
    }
}

/// Zero-order state for the shock-angle search: θ, u₀, sin θ, cos θ.
const NZ: usize = 4;
/// Full state: θ, u₀, sin θ, cos θ, ρ₀, then (u₁, m₁, Y) for ε = 0 and for
/// ε = 1.
const NF: usize = 11;
/// Index of the first first-order variable in the full state.
const I1: usize = 5;

/// Step clustering of one integration: τ runs from `tau_s` to 0, uniform
/// steps in `ξ = ln((τ_s − τ + x0)/(τ + c))`.
#[derive(Debug, Clone, Copy)]
struct Mapping {
    tau_s: f64,
    x0: f64,
    c: f64,
    xi0: f64,
    steps: usize,
    h: f64,
}

impl Mapping {
    fn new(tau_s: f64, zeta_s: f64, gamma: f64, q: f64, theta_scale: f64) -> Self {
        // Distance in τ of the near-pole behind a weak shock (ζ, N → 0).
        let x0 = (zeta_s / (4.0 * (gamma + 1.0) * tau_s.powi(3))).max(1e-300);
        // τ scale of the layer next to a slender cone.
        let c = (q * theta_scale.sin()).sqrt().max(1e-6);
        let xi0 = (x0 / (tau_s + c)).ln();
        let xi1 = ((tau_s + x0) / c).ln();
        let steps = ((STEPS_PER_UNIT * (xi1 - xi0)).ceil() as usize).clamp(MIN_STEPS, MAX_STEPS);
        Self {
            tau_s,
            x0,
            c,
            xi0,
            steps,
            h: (xi1 - xi0) / steps as f64,
        }
    }

    /// τ and dτ/dξ at `e = exp(ξ)`.
    #[inline]
    fn tau(&self, e: f64) -> (f64, f64) {
        let tau = ((self.tau_s + self.x0 - self.c * e) / (1.0 + e)).clamp(0.0, self.tau_s);
        let dtau = -(self.tau_s - tau + self.x0) * (tau + self.c) / (self.tau_s + self.x0 + self.c);
        (tau, dtau)
    }

    /// Fixed-step RK4 over the whole layer of `f`, which returns dy/dτ.
    fn rk4<const N: usize>(
        &self,
        mut y: [f64; N],
        f: impl Fn(f64, &[f64; N]) -> Option<[f64; N]>,
    ) -> Option<[f64; N]> {
        let stage = |(tau, dtau): (f64, f64), y: &[f64; N]| -> Option<[f64; N]> {
            let mut d = f(tau, y)?;
            for di in &mut d {
                *di *= dtau;
            }
            Some(d)
        };
        let h = self.h;
        let half = (0.5 * h).exp();
        let mut e = self.xi0.exp();
        let mut t0 = self.tau(e);
        for _ in 0..self.steps {
            let em = e * half;
            let e1 = em * half;
            let (tm, t1) = (self.tau(em), self.tau(e1));
            let k1 = stage(t0, &y)?;
            let k2 = stage(tm, &axpy(&y, 0.5 * h, &k1))?;
            let k3 = stage(tm, &axpy(&y, 0.5 * h, &k2))?;
            let k4 = stage(t1, &axpy(&y, h, &k3))?;
            t0 = t1;
            for i in 0..N {
                y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
            }
            if !y.iter().all(|v| v.is_finite()) {
                return None;
            }
            e = e1;
        }
        Some(y)
    }
}

#[inline]
fn axpy<const N: usize>(y: &[f64; N], h: f64, k: &[f64; N]) -> [f64; N] {
    let mut o = *y;
    for (oi, ki) in o.iter_mut().zip(k) {
        *oi += h * ki;
    }
    o
}

/// The flow just behind the shock of angle `b` and the step mapping.
#[derive(Debug, Clone, Copy)]
struct Start {
    sh: Shock,
    u0: f64,
    a2: f64,
    zeta: f64,
    map: Mapping,
}

fn start(fs: &Freestream, b: f64, theta_scale: f64) -> Option<Start> {
    let sh = fs.shock(b);
    let u0 = fs.q * b.cos();
    let v0 = sh.v;
    let a2 = 0.5 * (fs.gamma - 1.0) * (1.0 - u0 * u0 - v0 * v0);
    let zeta = a2 - v0 * v0;
    let tau_s = (-v0).sqrt();
    if !(zeta > 0.0 && tau_s > 0.0 && u0 > 0.0) {
        return None;
    }
    let map = Mapping::new(tau_s, zeta, fs.gamma, fs.q, theta_scale);
    Some(Start {
        sh,
        u0,
        a2,
        zeta,
        map,
    })
}

/// Taylor–Maccoll in τ at (u₀, sin θ, cos θ): (a₀², ζ = a₀² − v₀²,
/// sN = N sin θ with N = −ζ v₀'), `None` outside an attached layer (N, u₀,
/// a₀², sin θ must stay positive).
#[inline]
fn layer_terms(gamma: f64, tau: f64, u0: f64, s: f64, c: f64) -> Option<(f64, f64, f64)> {
    let v0 = -tau * tau;
    let a2 = 0.5 * (gamma - 1.0) * (1.0 - u0 * u0 - v0 * v0);
    let zeta = a2 - v0 * v0;
    let sn = a2 * (2.0 * u0 * s + v0 * c) - u0 * v0 * v0 * s;
    (sn > 0.0 && s > 0.0 && u0 > 0.0 && a2 > 0.0).then_some((a2, zeta, sn))
}

/// Cone half-angle of the Taylor–Maccoll solution behind a shock of angle
/// `b`, rad (`theta_scale`: the half-angle the steps are clustered for).
fn cone_angle(fs: &Freestream, b: f64, theta_scale: f64) -> Option<f64> {
    let st = start(fs, b, theta_scale)?;
    let g = fs.gamma;
    let (sb, cb) = b.sin_cos();
    let y = st.map.rk4([b, st.u0, sb, cb], |tau, y: &[f64; NZ]| {
        let (_, zeta, sn) = layer_terms(g, tau, y[1], y[2], y[3])?;
        let j = 2.0 * tau * zeta * y[2] / sn;
        Some([j, -tau * tau * j, y[3] * j, -y[2] * j])
    })?;
    (y[0] > 0.0 && y[0] < b).then_some(y[0])
}

/// The cone flow behind a shock of angle `b`.
#[derive(Debug, Clone, Copy)]
struct ConeFlow {
    /// Cone half-angle, rad.
    theta: f64,
    /// Stone's `CN_α` per rad on the base area.
    cn_alpha: f64,
    /// Zero-incidence surface pressure coefficient (Taylor–Maccoll).
    cp: f64,
}

/// Zero- and first-order solution for shock angle `b`.
fn first_order(fs: &Freestream, b: f64, theta_scale: f64) -> Option<ConeFlow> {
    let g = fs.gamma;
    let inv_gm1 = 1.0 / (g - 1.0);
    let inv_gg = inv_gm1 / g;
    let st = start(fs, b, theta_scale)?;
    let sh = st.sh;
    let (sb, cb) = b.sin_cos();
    let (u0, v0, a2s) = (st.u0, sh.v, st.a2);
    // σ₁ per unit (1 + ε).
    let s1 = sh.dp / sh.p - g * sh.drho / sh.rho;
    let mut y0 = [0.0; NF];
    y0[..I1].copy_from_slice(&[b, u0, sb, cb, sh.rho]);
    let n_s = a2s * (2.0 * u0 + v0 * cb / sb) - u0 * v0 * v0;
    let d_s = -n_s / st.zeta; // v₀' behind the shock
    let drho0 = -sh.rho * v0 * (u0 + d_s) / a2s;
    let f_s = -a2s * inv_gg / u0;
    for (m, eps) in [0.0, 1.0].into_iter().enumerate() {
        let i = I1 + 3 * m;
        let u1 = -(1.0 + eps) * fs.q * sb - eps * v0;
        let v1 = (1.0 + eps) * sh.dv - eps * d_s;
        let rho1 = (1.0 + eps) * sh.drho - eps * drho0;
        y0[i] = u1;
        y0[i + 1] = (sh.rho * v1 + rho1 * v0) * sb;
        y0[i + 2] = -f_s / st.map.tau_s; // W(β) = 0
    }
    let y = st.map.rk4(y0, |tau, y: &[f64; NF]| {
        let [_, u0, s, c, rho0, ..] = *y;
        let (a2, zeta, sn) = layer_terms(g, tau, u0, s, c)?;
        // One division for all the reciprocals.
        let (p1, p2) = (u0 * a2, rho0 * s);
        let inv_all = 1.0 / (p1 * p2 * sn);
        let (inv_p1, inv_p2, inv_sn) = (p2 * sn * inv_all, p1 * sn * inv_all, p1 * p2 * inv_all);
        let (inv_u0, inv_a2) = (a2 * inv_p1, u0 * inv_p1);
        let (inv_rho0, inv_s) = (s * inv_p2, rho0 * inv_p2);
        let n = sn * inv_s;
        let inv_n = s * inv_sn;
        let cot = c * inv_s;
        let v0 = -tau * tau;
        let j = 2.0 * tau * zeta * inv_n; // dθ/dτ
        let rho_log = -2.0 * tau * v0 * (u0 * zeta - n) * inv_a2 * inv_n; // dlnρ₀/dτ
        let f = -a2 * inv_gg * inv_u0;
        let zeta_f_theta = v0 * inv_gg * inv_u0 * inv_u0 * ((g - 1.0) * (u0 * zeta - n) * u0 + a2 * zeta);
        let coef_y = tau * (a2 * cot + u0 * v0) * inv_n;
        let src_y = -2.0 * zeta_f_theta * inv_n;
        let mut d = [0.0; NF];
        d[..I1].copy_from_slice(&[j, v0 * j, c * j, -s * j, rho0 * rho_log]);
        for (m, eps) in [0.0, 1.0].into_iter().enumerate() {
            let i = I1 + 3 * m;
            let (u1, m1, yy) = (y[i], y[i + 1], y[i + 2]);
            let sig = (1.0 + eps) * s1;
            let w1 = (sig * (f + tau * yy) - u1) * inv_s;
            let qq = m1 * inv_rho0 * inv_s + v0 * (u0 * u1 * inv_a2 + sig * inv_gm1);
            let v1j = 2.0 * tau * a2 * qq * inv_n; // v₁ dθ/dτ
            let rho1j = rho0 * ((-u0 * u1 * inv_a2 - sig * inv_gm1) * j - v0 * v1j * inv_a2);
            d[i] = v1j;
            d[i + 1] = -2.0 * (rho0 * u1 * j + rho1j * u0) * s - rho0 * w1 * j;
            d[i + 2] = coef_y * yy + src_y;
        }
        Some(d)
    })?;
    let (th, u0c, rho0c) = (y[0], y[1], y[4]);
    if !(th > 0.0 && th < b) {
        return None;
    }
    let a2 = 0.5 * (g - 1.0) * (1.0 - u0c * u0c);
    let p0c = rho0c * a2 / g;
    // Tangency v₁(θc) = 0 ⇔ m₁(θc) = 0: the shock displacement ε.
    let (ma, mb) = (y[I1 + 1], y[I1 + 4]);
    let eps = -ma / (mb - ma);
    let u1c = y[I1] + eps * (y[I1 + 3] - y[I1]);
    let sig = (1.0 + eps) * s1;
    let p1c = p0c * (-g * u0c * u1c / a2 - sig * inv_gm1);
    let q_inf = 0.5 * fs.q * fs.q; // ρ∞ = 1
    let a = p1c / q_inf;
    let cn = a / (2.0 * th.tan());
    let cp = (p0c - fs.p) / q_inf;
    (cn.is_finite() && cp.is_finite()).then_some(ConeFlow {
        theta: th,
        cn_alpha: cn,
        cp,
    })
}

/// Convergence of the shock-angle search on θc, rad.
const ROOT_TOL: f64 = 1e-11;

/// Hypersonic similarity parameter `M tan θc` below which
/// [`cone_normal_force_slope`] returns the slender-body limit 2 without
/// solving.
pub const SLENDER_K: f64 = 1e-3;

/// `M tan θc` below which [`cone_normal_force_slope`] returns 2 when its
/// shock-angle search fails.
pub const SLENDER_FALLBACK_K: f64 = 5e-3;

/// Upper end of the shock-angle search, rad (u₀ → 0 at a normal shock).
const BETA_TOP: f64 = FRAC_PI_2 - 1e-4;

/// Shock angle of the attached (weak) solution for a cone of half-angle
/// `theta`, by regula falsi (Illinois) on a bracket whose lower end is on
/// the rising branch of θc(β) (`θc(μ) = 0` at the Mach angle μ) and whose
/// upper end comes from a guess, a march upward in β or the peak of θc(β).
/// `None` if θc(β) peaks below `theta` (detached shock).
fn shock_angle(fs: &Freestream, theta: f64) -> Option<f64> {
    let mu = (1.0 / fs.mach).asin();
    let bottom = mu + 1e-13;
    let h = |b: f64| cone_angle(fs, b, theta).map(|t| t - theta);
    let mach_angle = (mu, -theta);
    // Hypersonic small-disturbance guess (Rasmussen's shock angle).
    let st = theta.sin();
    let k2 = (fs.mach * st).powi(2);
    let guess = (st * (0.5 * (fs.gamma + 1.0) + 1.0 / k2).sqrt()).min(1.0).asin();
    let b0 = guess.clamp(bottom, BETA_TOP - 1e-6);
    let h0 = h(b0);
    if let Some(v0) = h0.filter(|v| *v >= 0.0) {
        return falsi(&h, mach_angle, (b0, v0));
    }
    // Below the root on the rising branch, or past the peak?
    let b1 = b0 + 1e-6;
    let rising = match (h0, h(b1)) {
        (Some(v0), Some(v1)) if v1 > v0 => Some(v1),
        _ => None,
    };
    let Some(v1) = rising else {
        let peak = peak_bracket(&h, bottom, b1)?;
        return falsi(&h, mach_angle, peak);
    };
    if v1 >= 0.0 {
        return falsi(&h, mach_angle, (b1, v1));
    }
    let step = (BETA_TOP - b1) / 12.0;
    let mut before = (b0, h0.unwrap_or(f64::NEG_INFINITY));
    let mut lo = (b1, v1);
    loop {
        let b = (lo.0 + step).min(BETA_TOP);
        match h(b) {
            Some(v) if v >= 0.0 => return falsi(&h, lo, (b, v)),
            Some(v) if v > lo.1 && b < BETA_TOP => {
                before = lo;
                lo = (b, v);
            }
            // Falling, not integrable or at the top: the peak is behind.
            _ => {
                let peak = peak_bracket(&h, before.0, b)?;
                let rising_end = if peak.0 > lo.0 { lo } else { before };
                return falsi(&h, rising_end, peak);
            }
        }
    }
}

/// Golden-section search for the peak of `val` on `[a, b]`: narrows the
/// bracket until it is at most `tol` wide (at most `max_steps` times) or the
/// better of its two interior points satisfies `accept`. Returns that point
/// `(x, val(x))` and whether it was accepted.
fn golden_peak(
    val: impl Fn(f64) -> f64,
    mut a: f64,
    mut b: f64,
    tol: f64,
    max_steps: usize,
    accept: impl Fn(f64) -> bool,
) -> ((f64, f64), bool) {
    const R: f64 = 0.618_033_988_749_894_9;
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (val(x1), val(x2));
    for _ in 0..max_steps {
        if accept(f1.max(f2)) || b - a <= tol {
            break;
        }
        if f1 > f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = val(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = val(x2);
        }
    }
    let best = if f1 >= f2 { (x1, f1) } else { (x2, f2) };
    (best, accept(best.1))
}

/// Golden-section search for the peak of `h` on `[a, b]`; the peak as an
/// upper bracket end if `h ≥ 0` there.
fn peak_bracket(h: &impl Fn(f64) -> Option<f64>, a: f64, b: f64) -> Option<(f64, f64)> {
    let val = |x: f64| h(x).unwrap_or(f64::NEG_INFINITY);
    let (peak, accepted) = golden_peak(val, a, b, 1e-12, 60, |f| f >= 0.0);
    accepted.then_some(peak)
}

/// Illinois regula falsi for `h(β) = 0` on a bracket with `h(lo) < 0 ≤ h(hi)`.
fn falsi(h: &impl Fn(f64) -> Option<f64>, lo: (f64, f64), hi: (f64, f64)) -> Option<f64> {
    let (mut a, mut fa) = lo;
    let (mut b, mut fb) = hi;
    if fb == 0.0 {
        return Some(b);
    }
    let mut side = 0i8;
    for _ in 0..100 {
        let x = (a * fb - b * fa) / (fb - fa);
        let fx = h(x)?;
        if fx.abs() < ROOT_TOL || (b - a).abs() < 1e-15 {
            return Some(x);
        }
        if fx < 0.0 {
            a = x;
            fa = fx;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = x;
            fb = fx;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    None
}

/// True if `gamma` is in the range of [`cone_normal_force_slope`], (1, 3]
/// (false for NaN).
fn gamma_in_range(gamma: f64) -> bool {
    gamma > 1.0 && gamma <= 3.0
}

/// True if the inputs of [`cone_normal_force_slope`] are in its range.
fn valid(mach: f64, half_angle_rad: f64, gamma: f64) -> bool {
    mach.is_finite()
        && mach > 1.0
        && half_angle_rad > 0.0
        && half_angle_rad < FRAC_PI_2
        && gamma_in_range(gamma)
}

/// Stone's first-order normal-force slope `CN_α` of a sharp circular cone,
/// per radian of incidence, on the base area `π r_b²`; α is measured from
/// the cone axis and the force is normal to it.
///
/// `mach`: free-stream Mach number (> 1); `half_angle_rad`: cone half-angle,
/// rad (in (0, π/2)); `gamma`: ratio of specific heats (in (1, 3]).
/// `None` outside these ranges, for non-finite inputs and where the shock
/// would be detached (θc above the peak of the Taylor–Maccoll θc(β)).
/// Returns exactly 2 (the slender-body limit) when `M tan θc` <
/// [`SLENDER_K`], or < [`SLENDER_FALLBACK_K`] if the shock-angle search
/// fails there. Allocation-free: a bracketed search of the shock angle
/// (about ten zero-order integrations) and one first-order integration;
/// 7–35 µs in release mode, up to about 130 µs for cones under 1° at low
/// supersonic Mach (weak shocks take the most steps).
pub fn cone_normal_force_slope(mach: f64, half_angle_rad: f64, gamma: f64) -> Option<f64> {
    if !valid(mach, half_angle_rad, gamma) {
        return None;
    }
    if slender(mach, half_angle_rad) {
        return Some(2.0);
    }
    let cn = solve_cone(mach, half_angle_rad, gamma).map(|f| f.cn_alpha);
    cn.or_else(|| slender_fallback(mach, half_angle_rad).then_some(2.0))
}

/// The exact (Taylor–Maccoll) surface pressure coefficient of a sharp cone
/// of half-angle `half_angle_rad` at zero incidence and free-stream `mach`,
/// from the zero-order solution of the same integration as
/// [`cone_normal_force_slope`] (same ranges; `None` also where the
/// shock-angle search fails, for `M tan θc` under about 5e-3).
pub fn cone_pressure_coefficient(mach: f64, half_angle_rad: f64, gamma: f64) -> Option<f64> {
    if !valid(mach, half_angle_rad, gamma) {
        return None;
    }
    solve_cone(mach, half_angle_rad, gamma).map(|f| f.cp)
}

/// Shock angle search and first-order integration (inputs already valid).
fn solve_cone(mach: f64, half_angle_rad: f64, gamma: f64) -> Option<ConeFlow> {
    let fs = Freestream::new(mach, gamma);
    shock_angle(&fs, half_angle_rad).and_then(|b| first_order(&fs, b, half_angle_rad))
}

/// Largest attached half-angle at `fs` (peak of θc(β)), rad, with its shock
/// angle; `beta_below` is a shock angle below the peak (the Mach angle will
/// do).
fn detachment(fs: &Freestream, beta_below: f64) -> Option<(f64, f64)> {
    // The clustering scale is a property of the target; near detachment the
    // cone is not slender, so a fixed 20° scale is used for the search.
    let scale = 20f64.to_radians();
    let val = |x: f64| cone_angle(fs, x, scale).unwrap_or(f64::NEG_INFINITY);
    // θc(β) is quadratic at its peak: 1e-5 in β is about 1e-10 in θc (the
    // bracket shrinks by 0.618 a step, so 60 steps reach it from any start).
    let ((x, f), _) = golden_peak(val, beta_below, BETA_TOP, 1e-5, 60, |_| false);
    f.is_finite().then_some((f, x))
}

/// Exact sharp-cone quantities on a Mach × half-angle grid for one γ
/// ([`TABLE_GAMMA`] by default), with bilinear interpolation:
///
/// - `κ = CN_α / 2` of Stone's first-order theory ([`Self::kappa`]): the
///   factor by which the exact conical flow scales the slender-body (Tsien)
///   normal-force slope 2 of a cone;
/// - the zero-incidence surface pressure coefficient of the Taylor–Maccoll
///   flow ([`Self::cone_cp`]), held as its ratio to Rasmussen's closed form
///   ([`cone_cp_rasmussen`]), which varies smoothly
///   (0.91–1.01 from Mach 2, up to 1.17 from Mach 1.5 and 1.78 next to
///   detachment at Mach 1.05, where the hypersonic closed form fails), so
///   that the bilinear cells follow the θ² growth of the pressure.
///
/// Rows: free-stream Mach 1.05 … 50 (29 non-uniform nodes); columns: cone
/// half-angle 0 … 30° (26 nodes, dense near 0 where κ varies with
/// `M θc`; κ = 1 at 0, and the pressure ratio of the first solved column).
/// Nodes beyond the detachment half-angle of their row (Mach ≤ 1.5 on this
/// grid: 9.7° at Mach 1.05, 19.5° at 1.2, 30.6° at 1.5) hold the values at
/// the detachment angle itself. Just below detachment Stone's κ varies as
/// the square root of the distance to it (dβ/dθc → ∞), which the bilinear
/// cells next to detachment do not follow: there the table is within 1.3 %
/// of the direct solution, elsewhere within 0.5 % (checked at every cell
/// centre), and at the nodes within 1e-6. Nodes taken as slender without
/// solving, or where the shock-angle search fails (`M tan θc` under 1e-3
/// and 5e-3, where the pressure is under 1e-4), take the pressure ratio 1.
///
/// `new()` solves every node: about 28 ms in release mode on a 2-core
/// machine; a lookup takes about 16 ns (κ) and 23 ns (pressure, with the
/// closed form) (`cargo bench --bench aero -- cone_table`, criterion
/// medians).
#[derive(Debug, Clone)]
pub struct ConeIncidenceTable {
    gamma: f64,
    kappa: [[f64; N_ANGLE]; N_MACH],
    cp_ratio: [[f64; N_ANGLE]; N_MACH],
    half_angle_rad: [f64; N_ANGLE],
}

impl Default for ConeIncidenceTable {
    fn default() -> Self {
        Self::new()
    }
}

impl ConeIncidenceTable {
    /// The table for air, γ = [`TABLE_GAMMA`].
    pub fn new() -> Self {
        Self::solve(TABLE_GAMMA)
    }

    /// The table for another ratio of specific heats; `None` outside
    /// (1, 3] or for a non-finite `gamma` (the range of
    /// [`cone_normal_force_slope`]).
    pub fn for_gamma(gamma: f64) -> Option<Self> {
        gamma_in_range(gamma).then(|| Self::solve(gamma))
    }

    /// The ratio of specific heats the table was solved for.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// Solves every node, row by row; once a node is detached, it and the
    /// rest of its row take the values at the detachment half-angle.
    fn solve(gamma: f64) -> Self {
        let half_angle_rad = TABLE_HALF_ANGLE_DEG.map(f64::to_radians);
        let mut kappa = [[1.0; N_ANGLE]; N_MACH];
        let mut cp_ratio = [[1.0; N_ANGLE]; N_MACH];
        for ((k_row, c_row), &mach) in kappa.iter_mut().zip(cp_ratio.iter_mut()).zip(&TABLE_MACH) {
            let fs = Freestream::new(mach, gamma);
            let ratio = |f: &ConeFlow| f.cp / cone_cp_rasmussen(mach, f.theta, gamma);
            let mut edge: Option<(f64, f64)> = None;
            for (col, &theta) in half_angle_rad.iter().enumerate().skip(1) {
                let (k, c) = match edge {
                    Some(e) => e,
                    // As cone_normal_force_slope: the slender-body limit
                    // without solving.
                    None if slender(mach, theta) => (1.0, 1.0),
                    None => match solve_cone(mach, theta, gamma) {
                        Some(f) => (0.5 * f.cn_alpha, ratio(&f)),
                        None if slender_fallback(mach, theta) => (1.0, 1.0),
                        None => {
                            let mu = (1.0 / mach).asin();
                            let e = detachment(&fs, mu + 1e-9)
                                .and_then(|(t, b)| first_order(&fs, b, t))
                                .map_or((1.0, 1.0), |f| (0.5 * f.cn_alpha, ratio(&f)));
                            edge = Some(e);
                            e
                        }
                    },
                };
                k_row[col] = k;
                c_row[col] = c;
            }
            c_row[0] = c_row[1];
        }
        Self {
            gamma,
            kappa,
            cp_ratio,
            half_angle_rad,
        }
    }

    /// Bilinear interpolation of `grid` at (Mach, half-angle), both clamped
    /// to the table.
    #[inline]
    fn bilinear(&self, grid: &[[f64; N_ANGLE]; N_MACH], mach: f64, half_angle_rad: f64) -> f64 {
        let (i, fm) = locate(&TABLE_MACH, mach);
        let (j, ft) = locate(&self.half_angle_rad, half_angle_rad);
        let v0 = grid[i][j] + ft * (grid[i][j + 1] - grid[i][j]);
        let v1 = grid[i + 1][j] + ft * (grid[i + 1][j + 1] - grid[i + 1][j]);
        v0 + fm * (v1 - v0)
    }

    /// κ = CN_α/2 at free-stream `mach` and cone half-angle
    /// `half_angle_rad` (rad), bilinear in Mach and half-angle.
    ///
    /// 1.0 (slender-body) below Mach 1.05 (a step: κ is 0.9–1 at Mach 1.05)
    /// and for `half_angle_rad ≤ 0`; Mach above 50 and half-angles above 30°
    /// are clamped to the table's edge (at small half-angles κ still depends
    /// on `M θc` there: from Mach 50 to 200 it rises 5 % at 1°, 0.5 % at 5°,
    /// under 0.15 % from 10°). NaN in either input gives NaN.
    /// Allocation-free.
    pub fn kappa(&self, mach: f64, half_angle_rad: f64) -> f64 {
        if mach.is_nan() || half_angle_rad.is_nan() {
            return f64::NAN;
        }
        if mach < TABLE_MACH[0] || half_angle_rad <= 0.0 {
            return 1.0;
        }
        self.bilinear(&self.kappa, mach, half_angle_rad)
    }

    /// Zero-incidence surface pressure coefficient of a sharp cone of
    /// half-angle `half_angle_rad` at free-stream `mach` (> 1): Rasmussen's
    /// closed form times the tabulated exact-to-closed-form ratio, with
    /// Mach and half-angle clamped to the table for the ratio (continuous
    /// everywhere; beyond 30° and beyond detachment the ratio of the edge),
    /// bounded by the pitot pressure ([`pitot_bounded`]). 0 for
    /// `half_angle_rad ≤ 0`, NaN for NaN input. Allocation-free.
    pub fn cone_cp(&self, mach: f64, half_angle_rad: f64) -> f64 {
        if mach.is_nan() || half_angle_rad.is_nan() {
            return f64::NAN;
        }
        if half_angle_rad <= 0.0 {
            return 0.0;
        }
        let cp = cone_cp_rasmussen(mach, half_angle_rad, self.gamma)
            * self.bilinear(&self.cp_ratio, mach, half_angle_rad);
        pitot_bounded(cp, mach, self.gamma)
    }
}

/// The table for air (γ = [`TABLE_GAMMA`]), solved on the first call in
/// the process (about 28 ms) and shared by every later one; `None` for any
/// other `gamma`, so that callers solve directly. Keyed on air alone, so
/// what a call returns never depends on which call came first.
pub(crate) fn shared_table(gamma: f64) -> Option<&'static ConeIncidenceTable> {
    static AIR: OnceLock<ConeIncidenceTable> = OnceLock::new();
    (gamma.to_bits() == TABLE_GAMMA.to_bits()).then(|| AIR.get_or_init(ConeIncidenceTable::new))
}

/// Zero-incidence surface pressure coefficient of a sharp cone, exact
/// (Taylor–Maccoll): from the air table solved once per process; for another γ a
/// direct solution per call (about 20 µs), with Rasmussen's closed form
/// where that has none (detached shock, `M tan θc` under 5e-3); either
/// bounded by the pitot pressure ([`pitot_bounded`]).
#[inline]
pub fn cone_cp(mach: f64, half_angle_rad: f64, gamma: f64) -> f64 {
    match shared_table(gamma) {
        Some(t) => t.cone_cp(mach, half_angle_rad),
        None => pitot_bounded(
            cone_pressure_coefficient(mach, half_angle_rad, gamma)
                .unwrap_or_else(|| cone_cp_rasmussen(mach, half_angle_rad, gamma)),
            mach,
            gamma,
        ),
    }
}

/// `cp` bounded above by the stagnation pressure coefficient behind a
/// normal shock (the Rayleigh pitot formula,
/// [`crate::pressure::stagnation_pressure_coefficient`]): no point of a
/// surface carries more than the stagnation point of a blunt body in the
/// same stream. An attached cone stays below it (the Taylor–Maccoll
/// solution up to detachment, Mach 1.05 to 50: test below); beyond
/// detachment there is no conical flow, and Rasmussen's closed form times
/// the edge ratio, which the table holds there, climbs without bound (4.2 ×
/// the pitot pressure for a 75° cone at Mach 1.2). So the bound binds only
/// there: on the steep tip of a blunt or short nose at low supersonic Mach
/// numbers. NaN stays NaN.
///
/// The stagnation pressure coefficient is at least 1 at every Mach number
/// (1 + M²/4 + … isentropically, and rising behind a normal shock from its
/// sonic value: 1.276 to 1.839 for air), so a `cp` of 1 or less is
/// returned without computing it: the aerodynamic regeneration calls this
/// for every slice at every Mach number, and almost every call is that.
#[inline]
pub fn pitot_bounded(cp: f64, mach: f64, gamma: f64) -> f64 {
    if cp <= 1.0 {
        return cp;
    }
    let pitot = crate::pressure::stagnation_pressure_coefficient(mach, gamma);
    if cp > pitot { pitot } else { cp }
}

/// True where the cone is so slender (`M tan θc` below
/// [`SLENDER_K`]) that `CN_α = 2` is taken without solving (Stone's value
/// is within about 1e-5 of it there).
fn slender(mach: f64, half_angle_rad: f64) -> bool {
    mach * half_angle_rad.tan() < SLENDER_K
}

/// True where `CN_α = 2` is taken if the shock-angle search fails
/// (`M tan θc` below [`SLENDER_FALLBACK_K`]): the shock lies within about
/// 1e-9 rad of the Mach wave, which the search cannot resolve in f64, and
/// Stone's value is within 3e-4 of 2.
fn slender_fallback(mach: f64, half_angle_rad: f64) -> bool {
    mach * half_angle_rad.tan() < SLENDER_FALLBACK_K
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const AIR: f64 = 1.4;

    #[test]
    fn slender_body_limit() {
        // Slender-body theory (and Tsien's linearized cone): CN_α = 2 as
        // θc → 0. Solved, not the M tan θc < SLENDER_K shortcut: M tan θc
        // ≥ 8.7e-3 here.
        for mach in [2.0, 3.0, 6.0] {
            let cn = |deg: f64| cone_normal_force_slope(mach, deg.to_radians(), AIR).unwrap();
            let mut deficit = 2.0 - cn(2.0);
            for deg in [1.0, 0.5, 0.25] {
                let d = 2.0 - cn(deg);
                assert!(d > 0.0 && d < 0.5 * deficit, "M {mach}, {deg}°: {d} vs {deficit}");
                deficit = d;
            }
            assert_relative_eq!(cn(0.25), 2.0, max_relative = 2e-3);
        }
    }

    #[test]
    #[allow(clippy::approx_constant)] // Mach 6.28 is TN 3527's, not 2π.
    fn naca_tn_3527_cones() {
        // NACA TN 3527 (Syvertson & Dennis 1956), Table I, theory column for
        // the cones alone (γ = 1.4), CN_α per rad on the base area; cones of
        // fineness 7, 5, 3 (half-angles atan(1/14), atan(1/10), atan(1/6)) at
        // Mach 3.00, 4.24, 5.05, 6.28. Two decimals are given, so 0.5 %.
        let machs = [3.00, 4.24, 5.05, 6.28];
        let table = [
            (7.0_f64, [1.91, 1.89, 1.88, 1.88]),
            (5.0, [1.88, 1.87, 1.87, 1.88]),
            (3.0, [1.83, 1.85, 1.86, 1.88]),
        ];
        for (fineness, values) in table {
            let half_angle = (0.5 / fineness).atan();
            for (mach, expected) in machs.into_iter().zip(values) {
                let cn = cone_normal_force_slope(mach, half_angle, AIR).unwrap();
                assert_relative_eq!(cn, expected, max_relative = 5e-3);
            }
        }
    }

    #[test]
    fn attached_up_to_the_peak_of_the_shock_polar() {
        // The largest attached cone: 19.47° at Mach 1.2, 40.69° at 2, 49.34°
        // at 3 from lvmdo's Python prototype (adaptive Dormand–Prince
        // Taylor–Maccoll in θ, not this integrator). Just below it the
        // solution exists, just above it is refused.
        for (mach, expected_deg) in [(1.2, 19.47), (2.0, 40.69), (3.0, 49.34)] {
            let fs = Freestream::new(mach, AIR);
            let mu = (1.0 / mach).asin();
            let (theta_max, _) = detachment(&fs, mu + 1e-9).unwrap();
            assert_relative_eq!(theta_max.to_degrees(), expected_deg, max_relative = 1e-3);
            assert!(cone_normal_force_slope(mach, 0.999 * theta_max, AIR).is_some());
            assert!(cone_normal_force_slope(mach, 1.001 * theta_max, AIR).is_none());
        }
    }

    #[test]
    fn table_agrees_with_the_direct_solution() {
        let table = ConeIncidenceTable::new();
        // At every attached node.
        for &mach in &TABLE_MACH {
            for &deg in &TABLE_HALF_ANGLE_DEG[1..] {
                let theta = f64::to_radians(deg);
                if let Some(cn) = cone_normal_force_slope(mach, theta, AIR) {
                    assert_relative_eq!(table.kappa(mach, theta), 0.5 * cn, epsilon = 2e-6);
                }
            }
        }
        // Between nodes, away from detachment.
        for (mach, deg) in [(1.75, 0.3), (2.6, 4.5), (3.2, 9.0), (7.5, 1.2), (13.0, 24.0)] {
            let theta = f64::to_radians(deg);
            let cn = cone_normal_force_slope(mach, theta, AIR).unwrap();
            assert_relative_eq!(table.kappa(mach, theta), 0.5 * cn, max_relative = 5e-3);
        }
    }

    #[test]
    fn cone_pressure_is_taylor_maccolls() {
        // The zero order of the same integration against an independent
        // Taylor–Maccoll integration (`pressure::tests`, in θ from the shock
        // with a bisection on the shock angle), and NACA Report 1135
        // Chart 6 (a 10° cone at Mach 2: Cp about 0.105; read from the
        // chart, two figures).
        for (mach, deg) in [
            (1.5, 10.0),
            (2.0, 10.0),
            (2.0, 20.0),
            (3.0, 5.0),
            (4.0, 20.0),
            (8.0, 15.0),
        ] {
            let th = f64::to_radians(deg);
            let cp = cone_pressure_coefficient(mach, th, AIR).unwrap();
            let independent = crate::pressure::tests::taylor_maccoll_cp(mach, th, AIR);
            assert_relative_eq!(cp, independent, max_relative = 2e-4);
        }
        let chart = cone_pressure_coefficient(2.0, 10f64.to_radians(), AIR).unwrap();
        assert_relative_eq!(chart, 0.105, max_relative = 0.01);
        assert!(
            cone_pressure_coefficient(1.2, 25f64.to_radians(), AIR).is_none(),
            "detached"
        );
        assert!(cone_pressure_coefficient(0.9, 0.1, AIR).is_none());
    }

    #[test]
    fn table_cone_pressure_agrees_with_the_direct_solution() {
        let table = ConeIncidenceTable::new();
        // At the nodes (the ratio times the closed form it was divided by)
        // and between them, away from detachment: within 0.2 %.
        for (mach, deg) in [
            (2.0, 10.0),
            (3.0, 5.0),
            (1.75, 0.3),
            (2.6, 4.5),
            (3.2, 9.0),
            (7.5, 1.2),
            (13.0, 24.0),
            (4.6, 15.0),
        ] {
            let theta = f64::to_radians(deg);
            let cp = cone_pressure_coefficient(mach, theta, AIR).unwrap();
            assert_relative_eq!(table.cone_cp(mach, theta), cp, max_relative = 2e-3);
        }
        // Edges: no pressure at zero slope; NaN in, NaN out; continuous
        // (clamped ratio) beyond 30° and past Mach 50.
        assert_relative_eq!(table.cone_cp(3.0, 0.0), 0.0);
        assert!(table.cone_cp(f64::NAN, 0.1).is_nan());
        let at = |m: f64, deg: f64| table.cone_cp(m, f64::to_radians(deg));
        assert_relative_eq!(at(3.0, 30.0 + 1e-9), at(3.0, 30.0), max_relative = 1e-6);
        assert_relative_eq!(at(50.0 + 1e-9, 10.0), at(50.0, 10.0), max_relative = 1e-6);
    }

    #[test]
    fn table_holds_kappa_beyond_detachment() {
        let table = ConeIncidenceTable::new();
        // Mach 1.2 detaches at 19.47°: the 20°–30° nodes hold one value,
        // Stone's κ at detachment, close to the direct value just below it.
        let held = table.kappa(1.2, 25f64.to_radians());
        assert_relative_eq!(table.kappa(1.2, 30f64.to_radians()), held, epsilon = 1e-12);
        let just_below = cone_normal_force_slope(1.2, 19.469f64.to_radians(), AIR).unwrap();
        assert_relative_eq!(held, 0.5 * just_below, max_relative = 2e-3);
        assert!(held < 0.9);
    }

    #[test]
    fn surface_pressure_never_exceeds_the_pitot_pressure() {
        use crate::pressure::stagnation_pressure_coefficient as pitot;
        let table = ConeIncidenceTable::new();
        // Attached cones stay below the pitot pressure on their own: the
        // exact Taylor-Maccoll solution up to the last half-angle with an
        // attached shock (searched here in 0.25 deg steps), so the bound
        // changes nothing there.
        for mach in [1.05, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 50.0] {
            let mut deg = 0.25;
            let mut last = None;
            while let Some(cp) = cone_pressure_coefficient(mach, f64::to_radians(deg), AIR) {
                last = Some((deg, cp));
                deg += 0.25;
            }
            let (deg, cp) = last.unwrap();
            assert!(cp < pitot(mach, AIR), "Mach {mach}, {deg} deg: {cp}");
        }
        // Beyond detachment the extrapolated closed form would exceed it
        // (Mach 1.2, 75 deg: 4.2 x); bounded, it is the pitot pressure.
        for (mach, deg) in [(1.2, 75.0), (1.5, 50.0), (3.0, 60.0), (10.0, 89.0)] {
            let t = f64::to_radians(deg);
            assert!(cone_cp_rasmussen(mach, t, AIR) > pitot(mach, AIR));
            // Exactly the bound (the same bits).
            assert_eq!(table.cone_cp(mach, t).to_bits(), pitot(mach, AIR).to_bits());
            assert_eq!(cone_cp(mach, t, 1.3).to_bits(), pitot(mach, 1.3).to_bits());
        }
        // The shortcut below Cp = 1 assumes the bound is never under 1:
        // the pitot coefficient from just above Mach 1 to Mach 50, for air
        // and for gases from γ = 1.1 to 1.67.
        for gamma in [1.1, 1.2, 1.3, AIR, 1.67] {
            for i in 0..=400 {
                let mach = 1.0 + 1e-6 + 49.0 * f64::from(i) / 400.0;
                assert!(pitot(mach, gamma) > 1.0, "Mach {mach}, gamma {gamma}");
            }
        }
        // Another gas takes the direct solution, bounded the same way; NaN
        // stays NaN.
        assert!(cone_cp(3.0, f64::NAN, 1.3).is_nan());
        assert!(pitot_bounded(f64::NAN, 3.0, AIR).is_nan());
    }

    #[test]
    fn table_edges() {
        let table = ConeIncidenceTable::new();
        let t = 10f64.to_radians();
        assert_relative_eq!(table.kappa(1.0, t), 1.0);
        assert_relative_eq!(table.kappa(3.0, 0.0), 1.0);
        assert_relative_eq!(table.kappa(3.0, -0.1), 1.0);
        assert_relative_eq!(table.kappa(1e3, t), table.kappa(50.0, t));
        assert_relative_eq!(table.kappa(3.0, 1.2), table.kappa(3.0, 30f64.to_radians()));
        assert!(table.kappa(f64::NAN, t).is_nan());
        assert!(table.kappa(3.0, f64::NAN).is_nan());
        assert!(table.kappa(3.0, t) < 0.95);
    }

    #[test]
    fn out_of_range_inputs_give_none() {
        let t = 10f64.to_radians();
        for (mach, theta, gamma) in [
            (f64::NAN, t, AIR),
            (3.0, f64::NAN, AIR),
            (3.0, t, f64::NAN),
            (f64::INFINITY, t, AIR),
            (3.0, f64::INFINITY, AIR),
            (0.8, t, AIR),
            (1.0, t, AIR),
            (-3.0, t, AIR),
            (3.0, -t, AIR),
            (3.0, 0.0, AIR),
            (3.0, FRAC_PI_2, AIR),
            (3.0, t, 1.0),
            (3.0, t, 0.5),
            // Detached: the largest cones at Mach 1.5 and 3 are 30.6° and 49.3°.
            (1.5, 35f64.to_radians(), AIR),
            (3.0, 55f64.to_radians(), AIR),
            (1.01, t, AIR),
        ] {
            assert_eq!(
                cone_normal_force_slope(mach, theta, gamma),
                None,
                "{mach} {theta} {gamma}"
            );
        }
    }

    #[test]
    fn no_panic_and_bounded_over_a_sweep() {
        // Including γ other than 1.4 and cones up to detachment.
        for gamma in [1.1, 1.4, 5.0 / 3.0, 3.0] {
            for mach in [1.02, 1.3, 2.0, 4.0, 9.0, 30.0, 80.0] {
                for deg in [0.01, 0.3, 3.0, 12.0, 25.0, 40.0, 55.0, 70.0] {
                    if let Some(cn) = cone_normal_force_slope(mach, f64::to_radians(deg), gamma) {
                        assert!(cn > 0.0 && cn < 2.2, "{gamma} {mach} {deg}: {cn}");
                    }
                }
            }
        }
    }
}
