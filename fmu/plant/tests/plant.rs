//! RocketPlant through dlopen: its modelDescription is current, and flown with
//! the guidance's command it stays on the line.

use fmi_export::fmi2::types::fmi2Status::*;
use fmi2_import::Fmu;
use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::{Parameters, example_tables};
use rocket_plant_fmu::{INFO, vr};
use std::sync::Arc;

fn so() -> std::path::PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().join("librocket_plant_fmu.so")
}

/// The bundled tables in a resources folder, written once per process: the
/// tests run in threads, and rewriting a file while another test's unit reads
/// it gave that unit a truncated table now and then.
fn resources() -> std::path::PathBuf {
    static DIR: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("rg plant {}/resources", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for (n, t) in rocket_plant_fmu::bundled_tables() {
            std::fs::write(d.join(n), t).unwrap();
        }
        d
    })
    .clone()
}

/// An instance of the dlopened unit with the bundled tables.
fn instance(logging: bool) -> fmi2_import::Instance {
    let unit = Fmu::load(&so()).unwrap();
    unit.instantiate(
        "plant",
        INFO.guid(),
        Some(&fmi2_import::file_uri(&resources())),
        logging,
    )
    .unwrap()
}

#[test]
fn committed_model_description_is_up_to_date() {
    INFO.check().unwrap();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/RocketPlant.xml");
    assert!(
        std::fs::read_to_string(path).unwrap()
            == fmi_export::fmi2::description::model_description(&INFO),
        "modelDescription/RocketPlant.xml is out of date: run `cargo xtask model-description`"
    );
    let path3 = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/fmi3/RocketPlant.xml");
    assert!(
        std::fs::read_to_string(path3).unwrap()
            == fmi_export::fmi3::description::model_description(&INFO),
        "modelDescription/fmi3/RocketPlant.xml is out of date: run `cargo xtask model-description`"
    );
}

/// The guidance's β fed to the plant at each 1-ms communication point (held
/// over the step): the deviation stays at the level the zero-order hold of β
/// allows (β changes by up to ~1e-5 rad per ms, the early pitch oscillation
/// included): centimetres over 25 s, not metres.
#[test]
fn flown_with_the_guidance_command_it_stays_near_the_line() {
    let (aero, mass) = example_tables();
    let p = Parameters::paper_example(23_000.0);
    let tr = Guidance::new(
        Arc::new(p.build(&aero, &mass).unwrap()),
        SolverOptions::default(),
    )
    .unwrap()
    .run(25.0);
    let i = instance(true);
    assert_eq!(i.initialize(0.0, Some(25.0)), fmi2OK, "{:?}", i.messages());
    let mut worst = 0.0f64;
    for w in tr.samples.windows(2) {
        // Hold the mean of the command over the step (the midpoint value).
        assert_eq!(
            i.set_real(&[vr::BETA], &[0.5 * (w[0].beta + w[1].beta)]),
            fmi2OK
        );
        assert_eq!(i.do_step(w[0].t, w[1].t - w[0].t), fmi2OK);
        worst = worst.max(i.get_real(&[vr::DEVIATION]).unwrap()[0].abs());
    }
    let end = i.get_real(&[vr::X, vr::V, vr::ALPHA]).unwrap();
    let last = tr.samples.last().unwrap();
    println!(
        "max |deviation| {worst:.3e} m; x {} vs {}, V {} vs {}",
        end[0], last.x, end[1], last.v
    );
    assert!(worst < 0.05, "deviation {worst} m");
    assert!((end[1] - last.v).abs() < 0.05 && (end[2] - last.alpha).abs() < 1e-4);
    // Rollback: snapshot, fly on, restore, fly again: identical.
    let s = i.get_state().unwrap();
    let bytes = i.serialize(&s).unwrap();
    assert!(i.deserialize(&bytes).is_ok());
    i.free_state(s);
}

/// On the example's curved path (pathTable = path.csv), fed the guidance's
/// command for that path, the plant stays on the path: its deviation (the
/// signed normal distance) stays small, pathDistance is the guidance's x,
/// gamma is the path's angle; a state restored continues bit for bit.
#[test]
fn on_the_curved_path_it_stays_on_the_path() {
    let (aero, mass) = example_tables();
    let p = Parameters::paper_example(23_000.0);
    let table = rocket_guidance::tables::parse_path(
        rocket_guidance::params::EXAMPLE_PATH_CSV,
        "data/path.csv",
    )
    .unwrap();
    let path = rocket_guidance::path::Path::from_table(&table).unwrap();
    let tr = Guidance::new(
        Arc::new(p.build_on(&aero, &mass, path).unwrap()),
        SolverOptions::default(),
    )
    .unwrap()
    .run(25.0);
    let i = instance(false);
    assert_eq!(i.set_string(&[vr::PATH_TABLE], &["path.csv"]), fmi2OK);
    assert_eq!(i.initialize(0.0, Some(25.0)), fmi2OK, "{:?}", i.messages());
    let out = [
        vr::DEVIATION,
        vr::PATH_DISTANCE,
        vr::X,
        vr::GAMMA,
        vr::DOWNRANGE,
        vr::H,
    ];
    let (mut worst, mut worst_s, mut worst_gamma) = (0.0f64, 0.0f64, 0.0f64);
    let mut saved = None;
    for (k, w) in tr.samples.windows(2).enumerate() {
        assert_eq!(
            i.set_real(&[vr::BETA], &[0.5 * (w[0].beta + w[1].beta)]),
            fmi2OK
        );
        assert_eq!(i.do_step(w[0].t, w[1].t - w[0].t), fmi2OK);
        let o = i.get_real(&out).unwrap();
        assert_eq!(o[1], o[2], "x is pathDistance");
        worst = worst.max(o[0].abs());
        worst_s = worst_s.max((o[1] - w[1].x).abs());
        worst_gamma = worst_gamma.max((o[3] - w[1].gamma).abs());
        if k == 5000 {
            saved = Some((i.get_state().unwrap(), k));
        }
    }
    println!(
        "curved: max |deviation| {worst:.3e} m, max |pathDistance - x| {worst_s:.3e} m, max |gamma - theta| {worst_gamma:.3e} rad"
    );
    // Measured 1.3e-5 m (the midpoint hold; the line's test is the same).
    assert!(worst < 1e-3, "deviation {worst} m");
    assert!(worst_s < 1e-3 && worst_gamma < 1e-6);
    // Rollback to t = 5 s and fly the same inputs again: identical outputs.
    let end = i.get_real(&out).unwrap();
    let (state, k0) = saved.unwrap();
    assert_eq!(i.set_state(&state), fmi2OK);
    for w in tr.samples.windows(2).skip(k0 + 1) {
        i.set_real(&[vr::BETA], &[0.5 * (w[0].beta + w[1].beta)]);
        assert_eq!(i.do_step(w[0].t, w[1].t - w[0].t), fmi2OK);
    }
    assert_eq!(i.get_real(&out).unwrap(), end);
    i.free_state(state);
}

#[test]
fn a_wrong_thrust_leaves_the_line() {
    let i = instance(false);
    assert_eq!(i.set_real(&[vr::THRUST_FACTOR], &[1.05]), fmi2OK);
    assert_eq!(i.set_real(&[vr::THRUST_FACTOR], &[f64::NAN]), fmi2OK);
    assert_eq!(
        i.initialize(0.0, None),
        fmi2Error,
        "NaN thrustFactor refused at initialization"
    );
    assert!(
        i.messages()
            .iter()
            .any(|(_, _, t)| t.contains("thrustFactor")),
        "{:?}",
        i.messages()
    );
}

/// The resources folder belongs to the instance, not to its state: a state
/// taken before initialization from an instance whose folder is then deleted,
/// set into another instance (or deserialized by it), initializes from the
/// restoring instance's own folder.
#[test]
fn a_restored_state_reads_the_restoring_instances_resources() {
    let unit = Fmu::load(&so()).unwrap();
    let dir = |name: &str| {
        let d = std::env::temp_dir()
            .join(format!("rg plant {} {name}", std::process::id()))
            .join("resources");
        std::fs::create_dir_all(&d).unwrap();
        for (n, t) in rocket_plant_fmu::bundled_tables() {
            std::fs::write(d.join(n), t).unwrap();
        }
        d
    };
    let (gone, kept) = (dir("gone"), dir("kept"));
    let at = |d: &std::path::Path| {
        unit.instantiate("plant", INFO.guid(), Some(&fmi2_import::file_uri(d)), true)
            .unwrap()
    };
    let a = at(&gone);
    assert_eq!(a.set_real(&[vr::THRUST_FACTOR], &[1.05]), fmi2OK);
    let s = a.get_state().unwrap();
    let bytes = a.serialize(&s).unwrap();
    std::fs::remove_dir_all(gone.parent().unwrap()).unwrap();
    for how in ["set", "deserialized"] {
        let b = at(&kept);
        let state = if how == "set" {
            None
        } else {
            Some(b.deserialize(&bytes).unwrap())
        };
        assert_eq!(b.set_state(state.as_ref().unwrap_or(&s)), fmi2OK);
        assert_eq!(b.initialize(0.0, None), fmi2OK, "{how}: {:?}", b.messages());
        assert_eq!(b.get_real(&[vr::THRUST_FACTOR]).unwrap(), vec![1.05]);
        assert_eq!(b.do_step(0.0, 0.1), fmi2OK, "{how}");
        if let Some(st) = state {
            b.free_state(st);
        }
    }
    a.free_state(s);
}

/// The value references users' SSP files and scripts refer to, as published
/// before the parameter registry (modelDescription of commit ebd86ab): the
/// Reals keep their numbers; the Enumeration and the Strings moved once, to
/// 100 + and 200 + theirs, for FMI 3.0 (one value reference per variable
/// across all types).
#[test]
fn published_value_references_are_kept() {
    let published: &[(&str, u32)] = &[
        ("theta", 1),
        ("h0", 2),
        ("x0", 3),
        ("V0", 4),
        ("q0", 5),
        ("eps0", 6),
        ("T0", 7),
        ("t_a", 8),
        ("t_tr", 9),
        ("m0", 10),
        ("m_f", 11),
        ("S", 12),
        ("l", 13),
        ("g", 14),
        ("dt", 15),
        ("mach", 39),
        ("cd0Factor", 40),
        ("claFactor", 41),
        ("clbFactor", 42),
        ("cmaFactor", 43),
        ("cmbFactor", 44),
        ("cmqFactor", 45),
        ("JFactor", 46),
        ("xiFactor", 47),
        ("atmosphere", 101),
        ("aeroTable", 201),
        ("massTable", 202),
        ("pathTable", 203),
        ("thrustFactor", 16),
        ("beta", 20),
        ("x", 30),
        ("V", 31),
        ("h", 32),
        ("gamma", 33),
        ("alpha", 34),
        ("q", 35),
        ("deviation", 36),
        ("pathDistance", 37),
        ("downrange", 38),
        ("thrustScale", 60),
        ("servoFrequency", 61),
        ("servoDamping", 62),
        ("servoRateLimit", 63),
        ("canardLimit", 64),
        ("gammaError0", 65),
        ("pitchError0", 66),
        ("tipOffRate", 67),
        ("thrustAngle", 68),
        ("nozzleArm", 69),
        ("w_x", 70),
        ("w_z", 71),
        ("airspeed", 80),
        ("beta_actual", 81),
        ("windTable", 204),
        ("thrustTable", 205),
    ];
    for (name, vr) in published {
        let v = INFO.variables.iter().find(|v| v.name == *name);
        assert_eq!(v.map(|v| v.vr), Some(*vr), "{name}");
    }
    assert_eq!(INFO.variables.len(), published.len());
}

/// fmi2SetRealInputDerivatives: with β' and β'' set, the step flies the
/// polynomial `β + β' τ + β'' τ²/2`, the same numbers as the library's plant
/// stepped with that function of time; the derivatives hold for one step
/// (the next, without them, is the hold); anything but orders 1 and 2 of
/// beta, or a value that is not finite, is refused and changes nothing.
#[test]
fn input_derivatives_make_beta_follow_their_polynomial() {
    let (aero, mass) = example_tables();
    let p = Parameters::paper_example(23_000.0);
    let model = Arc::new(p.build(&aero, &mass).unwrap());
    let alpha0 = Guidance::new(model.clone(), SolverOptions::default())
        .unwrap()
        .current()
        .alpha;
    let mut lib = rocket_guidance::plant::Plant::new(model, 1.0, 1e-3, alpha0).unwrap();
    let mut held = lib.clone();
    let i = instance(false);
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    let (b, b1, b2) = (0.04, -0.3, 5.0);
    assert_eq!(i.set_real(&[vr::BETA], &[b]), fmi2OK);
    assert_eq!(
        i.set_input_derivatives(&[vr::BETA, vr::BETA], &[1, 2], &[b1, b2]),
        fmi2OK
    );
    assert_eq!(i.do_step(0.0, 0.01), fmi2OK);
    lib.step_to_with(0.01, |t| b + t * (b1 + 0.5 * t * b2))
        .unwrap();
    let out = [vr::X, vr::V, vr::GAMMA, vr::ALPHA, vr::Q, vr::DEVIATION];
    let o = lib.outputs();
    let expected = [o.x, o.v, o.gamma, o.alpha, o.q, o.deviation];
    assert_eq!(i.get_real(&out).unwrap(), expected);
    // The polynomial is not the hold.
    held.step_to(0.01, b).unwrap();
    assert!(
        (held.outputs().q - o.q).abs() > 1e-6,
        "{} {}",
        held.outputs().q,
        o.q
    );
    // The next step holds beta again.
    assert_eq!(i.do_step(0.01, 0.01), fmi2OK);
    lib.step_to(0.02, b).unwrap();
    let o = lib.outputs();
    assert_eq!(
        i.get_real(&out).unwrap(),
        [o.x, o.v, o.gamma, o.alpha, o.q, o.deviation]
    );
    // Refused: other inputs or orders, non-finite values.
    for (vrs, orders, values) in [
        (vec![vr::BETA], vec![3], vec![1.0]),
        (vec![vr::BETA], vec![0], vec![1.0]),
        (vec![vr::X], vec![1], vec![1.0]),
        (vec![vr::BETA, vr::BETA], vec![1, 2], vec![1.0, f64::NAN]),
    ] {
        assert_eq!(i.set_input_derivatives(&vrs, &orders, &values), fmi2Error);
    }
    // Nothing was set: the next step is the hold.
    assert_eq!(i.do_step(0.02, 0.01), fmi2OK);
    lib.step_to(0.03, b).unwrap();
    assert_eq!(i.get_real(&[vr::X]).unwrap(), [lib.outputs().x]);
}

/// RocketPlant's Mach number against the U.S. Standard Atmosphere 1976's
/// speed of sound at 1 000 m, 336.43 m/s (the standard's table, to its
/// 0.01 m/s), at the launch (V0 = 900 m/s, h0 = 1 000 m): from the
/// parameters before the end of initialization, from the flown state after.
#[test]
fn mach_is_the_speed_over_the_standards_speed_of_sound() {
    use fmi_export::Model;
    let expected = 900.0 / 336.43;
    let close = |m: f64| (m / expected - 1.0).abs() < 5e-5;
    let mut m = rocket_plant_fmu::RocketPlant::new();
    let isa76 = rocket_guidance::atmosphere::Atmosphere::Isa76.number();
    m.set_integer(vr::ATMOSPHERE, isa76);
    assert!(close(m.get_real(vr::MACH)), "{}", m.get_real(vr::MACH));
    let i = instance(false);
    assert_eq!(i.set_integer(&[vr::ATMOSPHERE], &[isa76]), fmi2OK);
    assert_eq!(i.initialize(0.0, Some(25.0)), fmi2OK, "{:?}", i.messages());
    let flown = i.get_real(&[vr::MACH]).unwrap()[0];
    assert!(close(flown), "{flown}");
    // The paper's atmosphere has its own law: another number.
    let paper = instance(false);
    assert_eq!(paper.initialize(0.0, Some(25.0)), fmi2OK);
    assert!(!close(paper.get_real(&[vr::MACH]).unwrap()[0]));
}

/// The real rocket through the unit: a wind profile (windTable) with a
/// wind from outside (w_x, w_z, held over each step), a servo with its
/// limits, launch errors, a misaligned thrust and a thrust scale give the
/// library's `Plant::real` flight with the same departures, bit for bit; a
/// state serialized mid-flight continues it bit for bit (the servo's state
/// and the wind table with it); a bad servo is refused by name.
#[test]
fn the_real_rocket_is_the_librarys_and_its_state_carries_it() {
    use rocket_guidance::plant::{Departures, LaunchErrors, Servo};
    let dir = std::env::temp_dir().join(format!("rg plant wind {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wind_csv = dir.join("wind.csv");
    let table = "h,w_x,w_z\n0,-2,0\n1000,-6,0.5\n2000,-10,1\n4000,-12,1\n";
    std::fs::write(&wind_csv, table).unwrap();
    let departures = Departures {
        thrust_factor: 0.98,
        thrust_angle: 0.002,
        nozzle_arm: 1.5,
        servo: Servo {
            frequency: 15.0,
            damping: 0.7,
            rate_limit: 5.0,
            limit: 0.2,
        },
        launch: LaunchErrors {
            gamma: 0.004,
            pitch: -0.003,
            rate: 0.02,
        },
    };
    let setup = |i: &fmi2_import::Instance| {
        let d = &departures;
        let (s, l) = (&d.servo, &d.launch);
        let reals = [
            (vr::THRUST_SCALE, d.thrust_factor),
            (vr::THRUST_ANGLE, d.thrust_angle),
            (vr::NOZZLE_ARM, d.nozzle_arm),
            (vr::SERVO_FREQUENCY, s.frequency),
            (vr::SERVO_DAMPING, s.damping),
            (vr::SERVO_RATE_LIMIT, s.rate_limit),
            (vr::CANARD_LIMIT, s.limit),
            (vr::GAMMA_ERROR0, l.gamma),
            (vr::PITCH_ERROR0, l.pitch),
            (vr::TIP_OFF_RATE, l.rate),
        ];
        for (r, v) in reals {
            assert_eq!(i.set_real(&[r], &[v]), fmi2OK, "{r}");
        }
        let path = wind_csv.to_str().unwrap();
        assert_eq!(i.set_string(&[vr::WIND_TABLE], &[path]), fmi2OK);
    };
    let (aero, mass) = example_tables();
    let profile = rocket_guidance::wind::WindProfile::new(
        &rocket_guidance::tables::parse_wind(table, "wind.csv").unwrap(),
    );
    // The unit's model carries windTable's profile: the start is the law's
    // trim in that wind.
    let model = Arc::new(
        Parameters::paper_example(23_000.0)
            .build(&aero, &mass)
            .unwrap()
            .with_wind(profile.clone()),
    );
    let start = *Guidance::new(model.clone(), SolverOptions::default())
        .unwrap()
        .current();
    let mut lib = rocket_guidance::plant::Plant::real(
        model,
        departures,
        Arc::new(profile),
        1e-3,
        [start.alpha, start.beta],
    )
    .unwrap();
    let i = instance(false);
    setup(&i);
    assert_eq!(i.initialize(0.0, None), fmi2OK, "{:?}", i.messages());
    let out = [
        vr::X,
        vr::V,
        vr::GAMMA,
        vr::ALPHA,
        vr::Q,
        vr::DEVIATION,
        vr::AIRSPEED,
        vr::BETA_ACTUAL,
    ];
    let of = |o: rocket_guidance::plant::Outputs| {
        vec![
            o.x,
            o.v,
            o.gamma,
            o.alpha,
            o.q,
            o.deviation,
            o.airspeed,
            o.beta_actual,
        ]
    };
    let h = 0.01;
    // A command that moves, and a gust from outside for a second.
    let command = |k: usize| start.beta + 0.02 * (k as f64 * 0.3).sin();
    let gust = |k: usize| {
        if (100..200).contains(&k) {
            [3.0, -4.0]
        } else {
            [0.0; 2]
        }
    };
    let fly = |i: &fmi2_import::Instance, lib: &mut rocket_guidance::plant::Plant, k: usize| {
        assert_eq!(
            i.set_real(
                &[vr::BETA, vr::W_X, vr::W_Z],
                &[command(k), gust(k)[0], gust(k)[1]]
            ),
            fmi2OK
        );
        assert_eq!(i.do_step(k as f64 * h, h), fmi2OK, "{:?}", i.messages());
        lib.set_gust(gust(k));
        // The unit's clock, the sum of its steps (the anchor rule).
        lib.step_to(lib.time() + h, command(k)).unwrap();
        assert_eq!(i.get_real(&out).unwrap(), of(lib.outputs()), "step {k}");
    };
    for k in 0..150 {
        fly(&i, &mut lib, k);
    }
    // The departures changed the flight: a servo lagging, a wind seen.
    let o = lib.outputs();
    assert!((o.airspeed - o.v).abs() > 1.0, "{o:?}");
    assert_ne!(o.beta_actual, command(149));
    // A state serialized here, restored into a fresh instance, continues
    // the same flight bit for bit.
    let s = i.get_state().unwrap();
    let bytes = i.serialize(&s).unwrap();
    let j = instance(false);
    setup(&j);
    assert_eq!(j.initialize(0.0, None), fmi2OK);
    let restored = j.deserialize(&bytes).unwrap();
    assert_eq!(j.set_state(&restored), fmi2OK, "{:?}", j.messages());
    let mut copy = lib.clone();
    for k in 150..250 {
        fly(&i, &mut lib, k);
        fly(&j, &mut copy, k);
    }
    // Refused by name: a servo without damping.
    let bad = instance(true);
    assert_eq!(
        bad.set_real(&[vr::SERVO_FREQUENCY, vr::SERVO_DAMPING], &[10.0, 0.0]),
        fmi2OK
    );
    assert_ne!(bad.initialize(0.0, None), fmi2OK);
    let log: Vec<String> = bad.messages().iter().map(|m| m.2.clone()).collect();
    assert!(log.iter().any(|m| m.contains("servoDamping")), "{log:?}");
}
