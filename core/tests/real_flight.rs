//! The real rocket of [`rocket_guidance::plant`]: wind, the canard servo,
//! launch errors and a misaligned thrust, each checked against a reference
//! that is not the plant's own arithmetic: the force balance written with
//! vectors, the Galilean invariance of a constant horizontal wind, the
//! analytic step response of a second-order lag.

use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::FlightModel;
use rocket_guidance::plant::{Departures, LaunchErrors, Plant, Servo, derivatives_in};
use rocket_guidance::tables::parse_wind;
use rocket_guidance::vehicle::Stage;
use rocket_guidance::wind::WindProfile;
use std::sync::Arc;

fn model() -> Arc<FlightModel> {
    Arc::new(FlightModel::paper_example(23_000.0).unwrap())
}

/// The law's start: α0 and β0.
fn trim(m: &Arc<FlightModel>) -> [f64; 2] {
    let s = *Guidance::new(m.clone(), SolverOptions::default())
        .unwrap()
        .current();
    [s.alpha, s.beta]
}

/// The force balance as vectors in the ground frame: the air-relative
/// velocity v − w, drag against it, lift turned +90° from it, the thrust
/// along ϑ + ε, gravity down; V̇ and γ̇ from the force's components along
/// and across the ground velocity. The coefficients and the vehicle's
/// look-ups are the model's (shared with the plant, and verified apart).
fn reference(
    m: &FlightModel,
    d: &Departures,
    w: [f64; 2],
    t: f64,
    y: &[f64; 6],
    delta: f64,
) -> [f64; 6] {
    let [_x, z, v, gamma, theta, q] = *y;
    let p = m.vehicle.params();
    let air = m.atmosphere.at(z).unwrap();
    let vg = [v * gamma.cos(), v * gamma.sin()];
    let va = [vg[0] - w[0], vg[1] - w[1]];
    let speed = (va[0] * va[0] + va[1] * va[1]).sqrt();
    let ea = [va[0] / speed, va[1] / speed];
    let na = [-ea[1], ea[0]];
    let alpha = theta - va[1].atan2(va[0]);
    let (c, _) = m.aero.coeffs(speed / air.a);
    let veh = m.vehicle.at(t, Stage::Powered);
    let qd = 0.5 * air.rho * speed * speed * p.area;
    let lift = qd * (alpha * c.cla + delta * c.clb);
    let drag = qd * (c.cd0 + c.kd * alpha * alpha);
    let thrust = veh.thrust * d.thrust_factor;
    let dir = theta + d.thrust_angle;
    let f = [
        thrust * dir.cos() - drag * ea[0] + lift * na[0],
        thrust * dir.sin() - drag * ea[1] + lift * na[1] - veh.mass * m.g,
    ];
    let (along, across) = ([gamma.cos(), gamma.sin()], [-gamma.sin(), gamma.cos()]);
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let moment = qd
        * p.ref_length
        * (alpha * c.cma + delta * c.cmb + q * p.ref_length / (2.0 * speed) * c.cmq)
        - veh.xi * (lift * alpha.cos() + drag * alpha.sin())
        - d.nozzle_arm * thrust * d.thrust_angle.sin();
    [
        vg[0],
        vg[1],
        dot(f, along) / veh.mass,
        dot(f, across) / (veh.mass * v),
        q,
        moment / veh.j,
    ]
}

#[test]
fn the_force_balance_in_a_wind_is_the_vector_one() {
    let m = model();
    let d = Departures {
        thrust_angle: 0.01,
        nozzle_arm: 1.2,
        ..Departures::NONE
    };
    let y = [100.0, 1200.0, 850.0, 0.27, 0.29, 0.01];
    let mut worst = 0.0f64;
    for w in [
        [0.0, 0.0],
        [15.0, 0.0],
        [-20.0, 5.0],
        [3.0, -12.0],
        [0.0, 30.0],
    ] {
        for delta in [0.0, 0.03, -0.05] {
            let (got, _) = derivatives_in(&m, &d, w, Stage::Powered, 0.5, &y, delta).unwrap();
            let want = reference(&m, &d, w, 0.5, &y, delta);
            for i in 0..6 {
                let e = (got[i] - want[i]).abs() / want[i].abs().max(1e-3);
                worst = worst.max(e);
                assert!(
                    e < 1e-11,
                    "w {w:?} delta {delta} component {i}: {got:?} {want:?}"
                );
            }
        }
    }
    eprintln!("largest relative difference to the vector form: {worst:.1e}");
}

/// The wind's table gives the same derivatives as the same wind given
/// directly, and the air-relative outputs see it.
#[test]
fn the_profile_is_the_wind_at_the_altitude() {
    let m = model();
    let table = "h,w_x,w_z\n0,4,-1\n1000,4,-1\n2000,4,-1\n3000,4,-1\n";
    let wind = Arc::new(WindProfile::new(&parse_wind(table, "wind.csv").unwrap()));
    let p = Plant::real(m.clone(), Departures::NONE, wind, 1e-3, trim(&m)).unwrap();
    let o = p.outputs();
    // At launch the rocket flies at 900 m/s along the line at 15 deg.
    let g = m.launch.theta;
    let (ux, uz) = (900.0 * g.cos() - 4.0, 900.0 * g.sin() + 1.0);
    assert!((o.airspeed - ux.hypot(uz)).abs() < 1e-9, "{}", o.airspeed);
    // It starts trimmed to the air: attitude = air path angle + the law's
    // α0, so the incidence to the air is α0.
    let alpha0 = trim(&m)[0];
    let attitude = p.state()[4];
    assert!(
        (attitude - (uz.atan2(ux) + alpha0)).abs() < 1e-14,
        "{attitude}"
    );
    assert!((o.alpha - alpha0).abs() < 1e-14, "{} {alpha0}", o.alpha);
    assert_eq!(o.v, 900.0);
    assert!((o.mach - o.airspeed / m.atmosphere.at(o.h).unwrap().a).abs() < 1e-14);
}

/// Galilean invariance: in a constant horizontal wind w, the air-relative
/// motion is the still-air motion (density depends on altitude alone, the
/// thrust and gravity on nothing that moves), so X(t) = X_still(t) + w t
/// and the altitude, the attitude, the pitch rate and the airspeed are the
/// still air's, to the integration error: the plant integrates the ground
/// speed and path angle, different variables in the two flights.
#[test]
fn a_constant_horizontal_wind_shifts_the_flight_and_nothing_else() {
    let m = model();
    let still = WindProfile::still();
    let w = 25.0;
    let table = format!("h,w_x,w_z\n0,{w},0\n1000,{w},0\n5000,{w},0\n9000,{w},0\n");
    let windy = WindProfile::new(&parse_wind(&table, "w.csv").unwrap());
    let start = trim(&m);
    let mut a = Plant::real(m.clone(), Departures::NONE, Arc::new(still), 1e-3, start).unwrap();
    let mut b = Plant::real(m.clone(), Departures::NONE, Arc::new(windy), 1e-3, start).unwrap();
    // The windy flight starts with the same air-relative velocity: ground
    // velocity = still air's + w.
    let [x, z, v, gamma, theta, q] = *a.state();
    let (gx, gz) = (v * gamma.cos() + w, v * gamma.sin());
    b.restore(
        0.0,
        [x, z, gx.hypot(gz), gz.atan2(gx), theta, q],
        b.servo_state(),
    )
    .unwrap();
    let beta = start[1];
    let mut worst = [0.0f64; 4];
    for k in 1..=10_000 {
        let t = k as f64 * 1e-3;
        a.step_to(t, beta).unwrap();
        b.step_to(t, beta).unwrap();
        let (sa, sb) = (a.state(), b.state());
        let (oa, ob) = (a.outputs(), b.outputs());
        worst[0] = worst[0].max((sb[0] - (sa[0] + w * t)).abs());
        worst[1] = worst[1].max((sb[1] - sa[1]).abs());
        worst[2] = worst[2].max((ob.alpha - oa.alpha).abs().max((sb[5] - sa[5]).abs()));
        worst[3] = worst[3].max((ob.airspeed - oa.v).abs());
    }
    eprintln!(
        "10 s in a {w} m/s wind: X {:.1e} m, Z {:.1e} m, alpha/q {:.1e}, airspeed {:.1e} m/s",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst[0] < 1e-6 && worst[1] < 1e-6, "{worst:?}");
    assert!(worst[2] < 1e-9 && worst[3] < 1e-8, "{worst:?}");
    // And the wind did move the flight: 250 m downrange in 10 s.
    assert!((b.state()[0] - a.state()[0] - 250.0).abs() < 1e-6);
}

fn servo_plant(servo: Servo) -> (Plant, f64) {
    let m = model();
    let start = trim(&m);
    let d = Departures {
        servo,
        ..Departures::NONE
    };
    let p = Plant::real(m, d, Arc::new(WindProfile::still()), 1e-3, start).unwrap();
    (p, start[1])
}

/// A step of the command: the deflection follows the analytic response of
/// the second-order lag, 1 − e^{−ζωt} (cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
#[test]
fn the_servo_answers_a_step_as_a_second_order_lag() {
    let servo = Servo {
        frequency: 15.0,
        damping: 0.7,
        ..Servo::IDEAL
    };
    let (mut p, beta0) = servo_plant(servo);
    assert_eq!(p.servo_state(), [beta0, 0.0]);
    let step = 0.01;
    let w = std::f64::consts::TAU * 15.0;
    let zeta: f64 = 0.7;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let mut worst = 0.0f64;
    for k in 1..=500 {
        let t = k as f64 * 1e-3;
        p.step_to(t, beta0 + step).unwrap();
        let want = beta0
            + step
                * (1.0
                    - (-zeta * w * t).exp()
                        * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin()));
        worst = worst.max((p.servo_state()[0] - want).abs());
        assert_eq!(p.outputs().beta_actual, p.servo_state()[0]);
    }
    eprintln!("15 Hz servo, 0.01 rad step: largest error {worst:.1e} rad");
    assert!(worst < step * 1e-5, "{worst}");
}

/// A large step with a rate limit: the deflection slews at the limit, never
/// faster, then settles; with a position limit it stops there and never
/// passes it, whatever the command.
#[test]
fn the_servo_keeps_its_rate_and_position_limits() {
    let rate = 300f64.to_radians();
    let servo = Servo {
        frequency: 15.0,
        damping: 0.7,
        rate_limit: rate,
        limit: 0.0,
    };
    let (mut p, beta0) = servo_plant(servo);
    let target = beta0 + 0.2;
    let mut at_limit = 0;
    let mut prev = p.servo_state()[0];
    for k in 1..=300 {
        p.step_to(k as f64 * 1e-3, target).unwrap();
        let [d, r] = p.servo_state();
        assert!(r.abs() <= rate, "rate {r} at step {k}");
        // Every Runge-Kutta stage moves the deflection at the clipped rate.
        assert!(
            (d - prev).abs() <= rate * 1e-3 * (1.0 + 1e-12),
            "moved {} at step {k}",
            d - prev
        );
        if r == rate {
            at_limit += 1;
        }
        prev = d;
    }
    // 0.2 rad at 5.24 rad/s: about 38 ms of slewing.
    assert!(at_limit > 20, "{at_limit} steps at the rate limit");
    assert!((p.servo_state()[0] - target).abs() < 1e-4);
    // The position limit: a command beyond it is clipped, the deflection
    // stops at it with zero rate.
    let limit = 0.05;
    let (mut p, _) = servo_plant(Servo {
        frequency: 15.0,
        damping: 0.3,
        rate_limit: 0.0,
        limit,
    });
    for k in 1..=400 {
        p.step_to(k as f64 * 1e-3, 0.4).unwrap();
        assert!(p.servo_state()[0] <= limit, "{:?}", p.servo_state());
    }
    assert_eq!(p.servo_state(), [limit, 0.0]);
    // An ideal servo with a limit: the command clipped, nothing else.
    let (mut p, _) = servo_plant(Servo {
        limit,
        ..Servo::IDEAL
    });
    p.step_to(1e-3, -0.3).unwrap();
    assert_eq!(p.outputs().beta_actual, -limit);
}

#[test]
fn bad_servos_are_refused_by_name() {
    let m = model();
    let bad = [
        (
            Servo {
                frequency: -1.0,
                ..Servo::IDEAL
            },
            "servoFrequency",
        ),
        (
            Servo {
                frequency: 10.0,
                damping: 0.0,
                ..Servo::IDEAL
            },
            "servoDamping",
        ),
        (
            Servo {
                rate_limit: 1.0,
                ..Servo::IDEAL
            },
            "servoRateLimit",
        ),
        (
            Servo {
                limit: f64::NAN,
                ..Servo::IDEAL
            },
            "canardLimit",
        ),
    ];
    for (servo, name) in bad {
        let d = Departures {
            servo,
            ..Departures::NONE
        };
        let e =
            Plant::real(m.clone(), d, Arc::new(WindProfile::still()), 1e-3, [0.0; 2]).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
}

/// Launch errors set the state at t = 0: γ, ϑ and q off the law's start by
/// the errors; the incidence to the air then differs by the attitude error
/// less the path-angle error.
#[test]
fn launch_errors_set_the_start() {
    let m = model();
    let start = trim(&m);
    let e = LaunchErrors {
        gamma: 0.5f64.to_radians(),
        pitch: -0.2f64.to_radians(),
        rate: 0.05,
    };
    let d = Departures {
        launch: e,
        ..Departures::NONE
    };
    let nominal = Plant::real(
        m.clone(),
        Departures::NONE,
        Arc::new(WindProfile::still()),
        1e-3,
        start,
    )
    .unwrap()
    .outputs();
    let p = Plant::real(m.clone(), d, Arc::new(WindProfile::still()), 1e-3, start).unwrap();
    let o = p.outputs();
    assert!((o.gamma - (m.launch.theta + e.gamma)).abs() < 1e-15);
    assert!((o.alpha - (nominal.alpha + e.pitch - e.gamma)).abs() < 1e-15);
    assert_eq!(o.q, m.launch.q0 + e.rate);
    assert_eq!(
        (o.x, o.deviation, o.v),
        (nominal.x, nominal.deviation, nominal.v)
    );
}
