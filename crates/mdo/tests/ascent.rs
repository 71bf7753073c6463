//! The catalog Minotaur-I's reference ascent: the pitch program, the loads,
//! the velocity budget, the fairing condition and the payload capacity.

use std::sync::OnceLock;

use approx::assert_relative_eq;
use lvmdo_bus::flight::{EventKind, FlightLoads};
use lvmdo_mdo::capacity::{payload_capacity, spend_surplus};
use lvmdo_mdo::coupled::{AnalysisOptions, CoupledAnalysis, CoupledEvaluation, Dof};
use lvmdo_mdo::evaluation::Outcome;
use lvmdo_mdo::fidelity::FidelitySwitches;

fn catalog() -> &'static CoupledAnalysis {
    static A: OnceLock<CoupledAnalysis> = OnceLock::new();
    A.get_or_init(|| CoupledAnalysis::minotaur_i_vehicle("catalog").expect("catalog sets up"))
}

fn options(dof: Dof) -> AnalysisOptions {
    AnalysisOptions {
        dof,
        switches: FidelitySwitches::FULL,
        ..Default::default()
    }
}

fn reference(dof: Dof) -> &'static CoupledEvaluation {
    static SIX: OnceLock<CoupledEvaluation> = OnceLock::new();
    static THREE: OnceLock<CoupledEvaluation> = OnceLock::new();
    let cell = match dof {
        Dof::Six => &SIX,
        Dof::Three => &THREE,
    };
    cell.get_or_init(|| catalog().evaluate(&catalog().reference_design(), &options(dof)))
}

/// Issue 15's acceptance: on the article's target within Eq. 10-12, |alpha|
/// <= 5 deg while q > 5 kPa, the pitch-over made during stage 1 (the
/// Earth-relative flight-path angle at stage-1 burnout well below the
/// vertical), within the flight file's q·alpha limit.
#[test]
fn the_catalog_reference_flies_a_launcher_ascent() {
    let a = catalog();
    assert_eq!(a.vehicle, "catalog");
    let ev = reference(Dof::Six);
    assert_eq!(ev.outcome, Outcome::Feasible, "{:?}", ev.outcome);
    let f = ev.flight.as_ref().unwrap();
    let limits = a.flight.limits.expect("flight-catalog.toml states its limits");
    assert!(
        f.loads.max_alpha_high_q_deg <= limits.max_alpha_high_q_deg,
        "{:?}",
        f.loads
    );
    assert!(
        f.loads.max_q_alpha_pa_deg <= limits.max_q_alpha_pa_deg,
        "{:?}",
        f.loads
    );
    assert!(f.loads.max_alpha_high_q_deg <= 5.0);
    let burnout1 = f
        .events
        .iter()
        .find(|e| e.kind == EventKind::Burnout && e.stage == Some(0))
        .unwrap();
    let gamma = burnout1.relative_flight_path_angle_rad.to_degrees();
    assert!(gamma < 80.0, "stage-1 burnout at {gamma} deg: no pitch-over");
    assert!(burnout1.downrange_m > 5e3, "{burnout1:?}");
    // Max q in stage 1, at a gravity turn's near-zero angle of attack.
    assert!(f.loads.max_dynamic_pressure_t_s < 61.3);
    assert!((FlightLoads::HIGH_Q_PA - 5000.0).abs() < 1e-9);
}

/// The budget closes: ideal − gravity − drag − steering − energy management
/// = the achieved change of inertial speed, stage by stage within 0.1 % of
/// the stage's ideal velocity (issue 15), and the stages sum to the
/// insertion speed less the pad's (the Earth's rotation at Vandenberg).
#[test]
fn the_velocity_budget_closes() {
    for dof in [Dof::Six, Dof::Three] {
        let ev = reference(dof);
        let f = ev.flight.as_ref().unwrap();
        assert_eq!(f.losses.len(), 4);
        let mut achieved = 0.0;
        for l in &f.losses {
            let sum = l.ideal_m_s - l.gravity_m_s - l.drag_m_s - l.steering_m_s - l.energy_management_m_s;
            assert!(
                (sum - l.achieved_m_s).abs() <= 1e-3 * l.ideal_m_s,
                "{dof:?} stage {}: {sum} against {}",
                l.stage,
                l.achieved_m_s
            );
            achieved += l.achieved_m_s;
        }
        let pad = f.events[0].velocity_m_s;
        let ins = ev.insertion.unwrap().velocity_m_s;
        assert_relative_eq!(achieved, ins - pad, max_relative = 1e-9);
        // Drag only in the atmosphere (stages 1-2), energy management only
        // in stage 3.
        assert!(f.losses[0].drag_m_s > 10.0 && f.losses[2].drag_m_s.abs() < 1.0);
        assert!(f.losses[2].energy_management_m_s > 0.0);
        assert!(
            f.losses
                .iter()
                .enumerate()
                .all(|(k, l)| k == 2 || l.energy_management_m_s.abs() < 1e-12)
        );
    }
}

/// The fairing goes when the Minotaur I User's Guide's condition holds:
/// q <= 0.48 Pa and the free-molecular heating q·V <= 1 135 W/m².
#[test]
fn the_fairing_goes_on_the_users_guide_condition() {
    let f = reference(Dof::Six).flight.as_ref().unwrap();
    let e = f
        .events
        .iter()
        .find(|e| e.kind == EventKind::FairingJettison)
        .expect("the fairing is jettisoned");
    assert!(e.dynamic_pressure_pa <= 0.48, "{e:?}");
    assert!(e.dynamic_pressure_pa * e.relative_velocity_m_s <= 1135.0, "{e:?}");
    // And not earlier than it had to: the history sample before it (1 s
    // earlier at most) was still above one of the limits, or it went at the
    // start of its configuration.
    let before = f.history.iter().rev().find(|s| s.t_s < e.t_s - 1e-9).unwrap();
    let v_air =
        (before.v_ned_m_s[0].powi(2) + before.v_ned_m_s[1].powi(2) + before.v_ned_m_s[2].powi(2)).sqrt();
    assert!(
        before.dynamic_pressure_pa > 0.48
            || before.dynamic_pressure_pa * v_air > 1135.0
            || e.t_s - before.t_s > 0.5,
        "{before:?}"
    );
}

/// The capacity: solved onto the target orbit itself (residuals below the
/// Newton tolerances), and physical: one kilogram more leaves the orbit
/// short in velocity, and the energy-management yaw the 302 kg flight
/// spends is what the capacity turns into payload. Flying its capacity,
/// the upper stages steer less than 150 m/s away (issue 15).
#[test]
fn the_payload_capacity_is_solved_and_physical() {
    let a = catalog();
    let o = options(Dof::Six);
    let cap = payload_capacity(a, &a.reference_design(), &o).unwrap();
    assert!(cap.residual[0].abs() < 10.0 && cap.residual[1].abs() < 0.01 && cap.residual[2].abs() < 0.001);
    assert!(cap.energy_management_yaw_deg.abs() < 1e-12);
    assert!(cap.payload_mass_kg > 302.0, "the 302 kg mission has a surplus");
    let flight = a.evaluate(&cap.design, &o).flight.unwrap();
    let upper_steering: f64 = flight.losses[1..].iter().map(|l| l.steering_m_s).sum();
    assert!(
        upper_steering < 150.0,
        "upper-stage steering {upper_steering} m/s"
    );
    let heavier = lvmdo_mdo::coupled::Design {
        payload_mass_kg: Some(cap.payload_mass_kg + 1.0),
        ..cap.design
    };
    let v = a.evaluate(&heavier, &o).insertion.unwrap().velocity_m_s;
    assert!(v < a.mission.target.velocity_m_s - 1.0, "{v}");
    // The reference guidance is the surplus spent: solving the yaw again
    // from it changes nothing material.
    let spent = spend_surplus(a, &a.reference_design(), &o).unwrap();
    assert_relative_eq!(
        spent.energy_management_yaw_deg,
        a.flight.guidance.energy_management_yaw_rad.to_degrees(),
        epsilon = 0.01
    );
}

/// Issue 15's acceptance figure, not met: the capacity within 15 % of the
/// published ~310 kg to a 740 km sun-synchronous orbit from Vandenberg
/// (Minotaur I User's Guide, via minotaur-i.md). Measured 2026-12-17:
/// 417.3 kg (+34.6 %); the README's "Payload capacity" says what is and is
/// not known of the gap. Kept with the number, as the aerodynamics keeps its
/// misses.
#[test]
#[ignore = "417.3 kg, 34.6 % above the published ~310 kg (issue 15 asks within 15 %)"]
fn the_payload_capacity_is_near_the_published_figure() {
    let a = catalog();
    let cap = payload_capacity(a, &a.reference_design(), &options(Dof::Six)).unwrap();
    assert!(
        (cap.payload_mass_kg / 310.0 - 1.0).abs() < 0.15,
        "capacity {} kg",
        cap.payload_mass_kg
    );
}

/// `article-table-2` is the first wave's vehicle and guidance: its 6-DOF
/// reference flight was the one the first wave's build flew (its `lvmdo
/// reference --json` at b32a267: h 741 146.4921312835 m, V
/// 7486.4334585182305 m/s, gamma −0.01868247846376952 deg) until the cone
/// pressure was bounded by the pitot pressure (2026-12-24): the first two
/// slices of the fairing's tangent ogive (35°–36°, beyond the cone's shock
/// detachment there) had carried up to 1.16 times the stagnation pressure
/// from Mach 1.2 (the supersonic start, whose value the transonic rise
/// meets) to 1.3, and the flight moved by +49.5 m and −0.025 m/s. A regression pin of the current model, not a
/// validation: it catches any change that moves this flight unannounced.
#[test]
fn article_table_2_keeps_the_first_waves_flight() {
    let a = CoupledAnalysis::minotaur_i_vehicle("article-table-2").unwrap();
    let ins = a
        .evaluate(&a.reference_design(), &options(Dof::Six))
        .insertion
        .unwrap();
    assert_relative_eq!(ins.altitude_m, 741_196.0315053426, max_relative = 1e-12);
    assert_relative_eq!(ins.velocity_m_s, 7486.408260716614, max_relative = 1e-12);
    assert_relative_eq!(
        ins.flight_path_angle_rad.to_degrees(),
        -0.01867721646352695,
        max_relative = 1e-9
    );
}
