//! `rocket-guidance`: the command line of the guidance library.
//!
//! * `rocket-guidance example [--out DIR]`: the paper's example for its three
//!   thrusts, CSVs, the figures 6-10 and a summary.
//! * `rocket-guidance simulate [flags]`: one run with every parameter as a flag
//!   (the straight line, or a curved path with `--path`).
//! * `rocket-guidance sweep`: a dispersion study of the law on all cores.
//! * `rocket-guidance loop-design`: the loop on the measured deviation,
//!   linearised (the poles).
//! * `rocket-guidance loop-sweep`: a closed-loop dispersion study.
//! * `rocket-guidance fly`: one closed loop of the two units, every variable
//!   of either by name (the real rocket's departures among them).
//!
//! Exit codes of `simulate`: 0 success; 1 the solver stopped early (the CSV
//! holds the points up to the last good one, and the reason is printed); 2
//! bad input (flags or tables). `rocket-guidance COMMAND --help` lists each
//! command's flags.

#![forbid(unsafe_code)]

mod cli;

use clap::{Args, Parser, Subcommand, ValueEnum};
use cli::params::ParamArgs;
use cli::{csv_out, plot};
use rocket_guidance::InvalidParameter;
use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory, halving, naive};
use rocket_guidance::model;
use rocket_guidance::params::Parameters;
use rocket_guidance::tables::{self, AeroTable, MassTable};
use rocket_guidance::wind::WindProfile;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "rocket-guidance",
    version,
    about = "Command law of a canard rocket on a straight line or a curved path through the atmosphere (after A. Codoban)",
    long_about = "Computes the canard deflection beta(t), with the incidence alpha(t) and the speed V(t), \
that keeps a canard rocket on a straight line tilted by theta (or on the curved path of --path), through \
the powered stage, the thrust tail-off and the coast, by the paper's method: Runge-Kutta-Gill for (x, V), backward differences and a \
contracting fixed-point iteration for alpha, beta from the moment equation.\n\n\
Units: SI; angles in radians in the CSV output (degrees only where a flag says -deg, and in the figures).\n\
The bundled tables describe a notional rocket, not the paper's (its aero figures are lost): see data/README.md."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The paper's example: T0 = 23 000, 50 000 and 100 000 N; CSVs, figures 6-10, a summary.
    Example {
        /// Output directory (created if missing).
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// Largest internal step, s.
        #[arg(long, default_value_t = rocket_guidance::params::DT.default, allow_negative_numbers = true)]
        dt: f64,
    },
    /// One run, every parameter a flag (defaults: the paper's example with T0 = 23 000 N).
    Simulate(Box<SimulateArgs>),
    /// A dispersion study: N cases drawn from a TOML spec, on all cores.
    Sweep {
        /// Dispersion specification (TOML); default: the bundled data/dispersion.toml.
        #[arg(long, value_name = "FILE")]
        spec: Option<PathBuf>,
        /// Number of cases.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// Output directory: samples.csv, cases.csv, summary.md, plots.
        #[arg(long, default_value = "results/sweep")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Aerodynamic table (default: the bundled one).
        #[arg(long, value_name = "FILE")]
        aero: Option<PathBuf>,
        /// Mass-properties table (default: the bundled one).
        #[arg(long, value_name = "FILE")]
        mass: Option<PathBuf>,
    },
    /// The loop on the measured deviation, linearised: the pitch mode and the
    /// sampled loop's poles at launch, burn-out and 25 s (markdown).
    LoopDesign {
        #[command(flatten)]
        design: DesignArgs,
        /// Also write the report to this file.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
    },
    /// A closed-loop dispersion study: the rocket dispersed by a TOML spec,
    /// flown by the nominal law with its loop on the deviation closed.
    LoopSweep {
        /// Dispersion specification (TOML); default: the bundled data/dispersion.toml.
        #[arg(long, value_name = "FILE")]
        spec: Option<PathBuf>,
        /// Number of cases.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// Communication step of the master, s.
        #[arg(long, default_value_t = 0.01)]
        step: f64,
        /// The loop on the measured deviation (RocketGuidance's lineFeedback).
        #[arg(long, value_enum, default_value_t = OnOff::On)]
        feedback: OnOff,
        #[command(flatten)]
        design: DesignArgs,
        /// Output directory: cases.csv, summary.md.
        #[arg(long, default_value = "results/loop_sweep")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// One closed loop: RocketGuidance flying RocketPlant under a fixed-step master (the two units' own code), every variable of either set by name; the trace as CSV
    #[command(
        long_about = "One closed loop: RocketGuidance flying RocketPlant under a fixed-step Jacobi master (the two units' own code, as the Python package's closed_loop: the FMUs' numbers). At each communication point the guidance's --connect output goes to the plant's beta, the plant's x, V, deviation and gamma to the guidance's x_in, V_in, deviation_in and gamma_in; then both step.\n\n--guidance NAME=VALUE sets a variable of RocketGuidance; those RocketPlant also has (the rocket, the tables, the wind, the servo) go to it too. --plant NAME=VALUE sets RocketPlant's own (they win): the real rocket's thrustScale, gammaError0, pitchError0, tipOffRate, thrustAngle, nozzleArm, servoFrequency, servoDamping, servoRateLimit, canardLimit, windTable. `fly --variables` lists every name, its unit and start value.\n\nExit codes: 0 done; 1 a unit could not complete a step (the CSV holds the points before it); 2 bad input."
    )]
    Fly {
        /// A variable of RocketGuidance (and of RocketPlant if it has it), NAME=VALUE; repeatable.
        #[arg(long = "guidance", value_name = "NAME=VALUE", value_parser = cli::fly::parse_setting)]
        guidance: Vec<(String, rocket_system::Value)>,
        /// A variable of RocketPlant, NAME=VALUE; repeatable.
        #[arg(long = "plant", value_name = "NAME=VALUE", value_parser = cli::fly::parse_setting)]
        plant: Vec<(String, rocket_system::Value)>,
        /// Communication step of the master, s.
        #[arg(long, default_value_t = 0.01)]
        step: f64,
        /// End time, s.
        #[arg(long, default_value_t = 25.0)]
        t_final: f64,
        /// The guidance output that drives the plant's beta.
        #[arg(long, default_value = "beta_hold", value_parser = ["beta_hold", "beta"])]
        connect: String,
        /// Where the guidance takes x and V from (stateSource).
        #[arg(long, default_value = "measured", value_parser = ["measured", "internal"])]
        state_source: String,
        /// The loop on the measured deviation (lineFeedback).
        #[arg(long, value_enum, default_value_t = OnOff::On)]
        feedback: OnOff,
        /// A vertical 1-cos gust into the plant's w_z: AMPLITUDE,START,LENGTH (m/s, s, s).
        #[arg(long, value_name = "A,START,LENGTH")]
        gust: Option<String>,
        /// The trace: t, deviation, beta, command, beta_actual, alpha, V, x, gamma, saturated.
        #[arg(long, default_value = "results/fly.csv")]
        out: PathBuf,
        /// Lists every variable of both units that can be set, and exits.
        #[arg(long)]
        variables: bool,
    },
}

/// The loop's design (RocketGuidance's lineBandwidth, lineDamping, lineIntegral).
#[derive(clap::Args, Clone, Copy)]
struct DesignArgs {
    /// The loop's natural frequency, rad/s (lineBandwidth).
    #[arg(long, default_value_t = LineFeedback::default().bandwidth)]
    bandwidth: f64,
    /// The loop's damping ratio (lineDamping).
    #[arg(long, default_value_t = LineFeedback::default().damping)]
    damping: f64,
    /// The loop's integral pole, rad/s (lineIntegral; 0: none).
    #[arg(long, default_value_t = LineFeedback::default().integral)]
    integral: f64,
}

/// A switch.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum OnOff {
    On,
    Off,
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    /// The paper's method (backward differences and fixed point for alpha).
    Paper,
    /// Explicit RK4 on (13.c)-(13.d), for comparison only: singular as C_L^beta -> 0.
    Naive,
}

#[derive(Args)]
struct SimulateArgs {
    /// The parameters of the run: every registry parameter, the atmosphere and the tables.
    #[command(flatten)]
    run: ParamArgs,
    /// End time t_f, s.
    #[arg(long, default_value_t = 25.0, allow_negative_numbers = true)]
    t_final: f64,
    /// Step halving: repeat with dt halved until two runs agree within this relative tolerance (alpha, beta, V).
    #[arg(long, allow_negative_numbers = true)]
    tol: Option<f64>,
    /// Most halvings with --tol.
    #[arg(long, default_value_t = 8)]
    max_halvings: u32,
    /// Redo each step once with alpha interpolated through the new point (corrector pass).
    #[arg(long)]
    corrector: bool,
    /// Solution method.
    #[arg(long, value_enum, default_value = "paper")]
    method: Method,
    /// Output CSV (stdout when absent).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// An error and the exit code it maps to.
struct Failure {
    code: u8,
    message: String,
}

fn input_error(message: impl ToString) -> Failure {
    Failure {
        code: 2,
        message: message.to_string(),
    }
}

/// A refused parameter, with the flag that sets it.
fn parameter_error(e: InvalidParameter) -> Failure {
    match cli::params::flag_of(e.name) {
        Some(flag) => input_error(format!("{e} (flag --{flag})")),
        None => input_error(e),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Example { out, dt } => run_example(&out, dt),
        Command::Simulate(args) => run_simulate(&args),
        Command::Sweep {
            spec,
            samples,
            out,
            threads,
            aero,
            mass,
        } => run_sweep(
            spec.as_deref(),
            samples,
            &out,
            threads,
            aero.as_deref(),
            mass.as_deref(),
        ),
        Command::LoopDesign { design, out } => run_loop_design(design, out.as_deref()),
        Command::LoopSweep {
            spec,
            samples,
            step,
            feedback,
            design,
            out,
            threads,
        } => run_loop_sweep(
            spec.as_deref(),
            samples,
            (step, feedback == OnOff::On, design),
            &out,
            threads,
        ),
        Command::Fly {
            guidance,
            plant,
            step,
            t_final,
            connect,
            state_source,
            feedback,
            gust,
            out,
            variables,
        } => {
            if variables {
                print!("{}", cli::fly::variables());
                Ok(())
            } else {
                let mut system = rocket_system::System::new(step, t_final);
                system.command = cli::fly::command(&connect);
                system.guidance = vec![
                    (
                        "stateSource".into(),
                        rocket_system::Value::Text(state_source),
                    ),
                    (
                        "lineFeedback".into(),
                        rocket_system::Value::Text(
                            if feedback == OnOff::On { "on" } else { "off" }.into(),
                        ),
                    ),
                ];
                system.guidance.extend(guidance);
                system.plant = plant;
                run_fly(system, gust.as_deref(), &out)
            }
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

fn load_tables(
    aero: Option<&Path>,
    mass: Option<&Path>,
) -> Result<(AeroTable, MassTable), Failure> {
    let (default_aero, default_mass) = model::example_tables();
    let aero = match aero {
        Some(p) => tables::load_aero(p).map_err(input_error)?,
        None => default_aero,
    };
    let mass = match mass {
        Some(p) => tables::load_mass(p).map_err(input_error)?,
        None => default_mass,
    };
    Ok((aero, mass))
}

/// The path: the table's, or the straight line at θ.
fn load_path(file: Option<&Path>, theta: f64) -> Result<rocket_guidance::path::Path, Failure> {
    use rocket_guidance::path::Path as P;
    match file {
        None => Ok(P::line(theta)),
        Some(f) => P::from_table(&tables::load_path(f).map_err(input_error)?).map_err(input_error),
    }
}

fn run_simulate(a: &SimulateArgs) -> Result<(), Failure> {
    let (aero, mass) = load_tables(a.run.aero.as_deref(), a.run.mass.as_deref())?;
    let path = load_path(a.run.path.as_deref(), a.run.params.launch.theta)?;
    let wind = match a.run.wind.as_deref() {
        None => WindProfile::still(),
        Some(f) => WindProfile::new(&tables::load_wind(f).map_err(input_error)?),
    };
    let mut params = a.run.params;
    params.solver.corrector = a.corrector;
    if !(a.t_final.is_finite() && a.t_final > 0.0) {
        return Err(input_error(format!(
            "--t-final {} must be a finite time > 0 s",
            a.t_final
        )));
    }
    if let Some(tol) = a.tol
        && !(tol.is_finite() && tol > 0.0)
    {
        return Err(input_error(format!(
            "--tol {tol} must be a finite relative tolerance > 0"
        )));
    }
    let mut model = params
        .build_on(&aero, &mass, path)
        .map_err(parameter_error)?
        .with_wind(wind);
    if let Some(f) = a.run.thrust_table.as_deref() {
        let (table, motor) = tables::load_thrust(f).map_err(input_error)?;
        for w in rocket_guidance::motor::warnings(&params.vehicle, &table, motor.as_ref()) {
            eprintln!("warning: {w}");
        }
        model = model
            .with_thrust_curve(rocket_guidance::motor::ThrustCurve::new(&table))
            .map_err(parameter_error)?;
    }
    let model = Arc::new(model);
    let trajectory = match (a.method, a.tol) {
        (Method::Naive, _) => naive::run(&model, &params.solver, a.t_final),
        (Method::Paper, None) => solve(&model, params.solver, a.t_final)?,
        (Method::Paper, Some(tol)) => {
            let h = halving::run(model.clone(), params.solver, a.t_final, tol, a.max_halvings)
                .map_err(|e| Failure {
                    code: 1,
                    message: e.to_string(),
                })?;
            for level in &h.levels {
                match level.differences {
                    None => eprintln!("step halving: dt = {:e} s", level.max_step),
                    Some([da, db, dv]) => eprintln!(
                        "step halving: dt = {:e} s, relative change alpha {da:.3e}, beta {db:.3e}, V {dv:.3e}",
                        level.max_step
                    ),
                }
            }
            let last = h.levels.last().expect("at least one level");
            eprintln!(
                "step halving {} at dt = {:e} s (tolerance {tol:e})",
                if h.converged {
                    "converged"
                } else {
                    "did NOT converge"
                },
                last.max_step
            );
            h.trajectory
        }
    };
    for w in trajectory.diagnostics.warnings(&model) {
        eprintln!("warning: {w}");
    }
    match &a.out {
        Some(p) => csv_out::write_file(p, &trajectory.samples).map_err(input_error)?,
        None => csv_out::write(&mut std::io::stdout().lock(), &trajectory.samples)
            .map_err(|e| input_error(format!("cannot write to stdout: {e}")))?,
    }
    match trajectory.error {
        Some(e) => Err(Failure {
            code: 1,
            message: format!(
                "the solver stopped early: {e} (the output ends at the last good point)"
            ),
        }),
        None => Ok(()),
    }
}

/// The default dispersion specification.
const DEFAULT_SPEC: &str = include_str!("../data/dispersion.toml");

fn run_sweep(
    spec: Option<&Path>,
    n: usize,
    out: &Path,
    threads: Option<usize>,
    aero: Option<&Path>,
    mass: Option<&Path>,
) -> Result<(), Failure> {
    let spec = read_spec(spec)?;
    let (aero, mass) = load_tables(aero, mass)?;
    let summary = cli::sweep::run(&spec, &aero, &mass, n, threads, out).map_err(input_error)?;
    println!("{summary}");
    Ok(())
}

fn read_spec(spec: Option<&Path>) -> Result<rocket_guidance_dispersion::Spec, Failure> {
    let (text, source) = match spec {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("cannot read {}: {e}", p.display())))?,
            p.display().to_string(),
        ),
        None => (DEFAULT_SPEC.to_string(), "data/dispersion.toml".to_string()),
    };
    rocket_guidance_dispersion::Spec::parse(&text, &source).map_err(input_error)
}

fn run_loop_design(d: DesignArgs, out: Option<&Path>) -> Result<(), Failure> {
    let design = cli::loop_sweep::design(true, d.bandwidth, d.damping, d.integral)
        .map_err(input_error)?
        .unwrap_or_default();
    let text = cli::loop_design::report(&design).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    if let Some(p) = out {
        std::fs::write(p, &text)
            .map_err(|e| input_error(format!("cannot write {}: {e}", p.display())))?;
    }
    print!("{text}");
    Ok(())
}

fn run_loop_sweep(
    spec: Option<&Path>,
    n: usize,
    (step, on, d): (f64, bool, DesignArgs),
    out: &Path,
    threads: Option<usize>,
) -> Result<(), Failure> {
    let spec = read_spec(spec)?;
    if !(step.is_finite() && step > 0.0) {
        return Err(input_error(format!("--step {step}: expected a step > 0 s")));
    }
    let feedback =
        cli::loop_sweep::design(on, d.bandwidth, d.damping, d.integral).map_err(input_error)?;
    let (aero, mass) = load_tables(None, None)?;
    let options = rocket_guidance_dispersion::closed_loop::LoopOptions { step, feedback };
    let summary = cli::loop_sweep::run(&spec, (&aero, &mass), n, options, threads, out)
        .map_err(input_error)?;
    println!("{summary}");
    Ok(())
}

fn run_fly(
    mut system: rocket_system::System,
    gust: Option<&str>,
    out: &Path,
) -> Result<(), Failure> {
    if let Some(g) = gust {
        let n = system.steps();
        let w_z = cli::fly::gust(g, n, system.step).map_err(input_error)?;
        system.plant_inputs.push(("w_z".into(), w_z));
    }
    match rocket_system::run(&system, &mut |_, _| true) {
        Ok(trace) => {
            for w in &trace.warnings {
                eprintln!("warning: {w}");
            }
            cli::fly::write(&trace, out).map_err(input_error)?;
            println!("{}", cli::fly::summary(&trace));
            println!("wrote {}", out.display());
            Ok(())
        }
        Err(e) => match cli::fly::partial(&e) {
            Some(trace) => {
                cli::fly::write(trace, out).map_err(input_error)?;
                Err(Failure {
                    code: 1,
                    message: format!("{e} (the points before it: {})", out.display()),
                })
            }
            None => Err(input_error(e)),
        },
    }
}

fn solve(
    model: &Arc<FlightModel>,
    options: SolverOptions,
    t_final: f64,
) -> Result<Trajectory, Failure> {
    Ok(Guidance::new(model.clone(), options)
        .map_err(|e| Failure {
            code: 1,
            message: e.to_string(),
        })?
        .run(t_final))
}

use rocket_guidance::guidance::steer::LineFeedback;
use rocket_guidance::model::FlightModel;

/// A case of the example: thrust, trajectory, solve time.
type Case = (f64, Trajectory, std::time::Duration);
/// A figure set: draws the cases into a directory, returns the files.
type Figures = fn(&Path, &[(f64, &Trajectory)]) -> Result<Vec<PathBuf>, cli::error::CliError>;

/// The example's three thrusts on `path` (the line at θ when `None`), each
/// written to `out/T<thrust>.csv`; `label` prefixes the errors.
fn example_cases(
    out: &Path,
    dt: f64,
    path: Option<&rocket_guidance::path::Path>,
    label: &str,
) -> Result<Vec<Case>, Failure> {
    std::fs::create_dir_all(out)
        .map_err(|e| input_error(format!("cannot create {}: {e}", out.display())))?;
    let (aero, mass) = model::example_tables();
    let mut cases = Vec::new();
    for thrust in [23_000.0, 50_000.0, 100_000.0] {
        let mut params = Parameters::paper_example(thrust);
        params.solver.dt = dt;
        let built = match path {
            None => params.build(&aero, &mass),
            Some(p) => params.build_on(&aero, &mass, p.clone()),
        };
        let model = Arc::new(built.map_err(parameter_error)?);
        let started = std::time::Instant::now();
        let tr = solve(&model, params.solver, 25.0)?;
        let elapsed = started.elapsed();
        for w in tr.diagnostics.warnings(&model) {
            eprintln!("warning ({label}T0 = {thrust} N): {w}");
        }
        let file = out.join(format!("T{thrust:.0}.csv"));
        csv_out::write_file(&file, &tr.samples).map_err(input_error)?;
        if let Some(e) = &tr.error {
            return Err(Failure {
                code: 1,
                message: format!("{label}T0 = {thrust} N: {e}"),
            });
        }
        cases.push((thrust, tr, elapsed));
    }
    Ok(cases)
}

/// The figures drawn by `draw` for the cases, and the summary.
fn report(out: &Path, cases: &[Case], draw: Figures) -> Result<(), Failure> {
    let figures = draw(
        out,
        &cases.iter().map(|(t, tr, _)| (*t, tr)).collect::<Vec<_>>(),
    )
    .map_err(|e| input_error(format!("cannot draw the figures: {e}")))?;
    println!("{}", summary(cases));
    println!(
        "wrote {} CSVs and {} figures to {}",
        cases.len(),
        figures.len(),
        out.display()
    );
    Ok(())
}

fn run_example(out: &Path, dt: f64) -> Result<(), Failure> {
    let cases = example_cases(out, dt, None, "")?;
    report(out, &cases, plot::paper_figures)?;
    run_curved_example(&out.join("curved"), dt)
}

/// The curved example: the three thrusts on data/path.csv (a pitch-over from
/// 25° to 15° over 8 km, then the paper's line), CSVs and figures.
fn run_curved_example(out: &Path, dt: f64) -> Result<(), Failure> {
    use rocket_guidance::params::{EXAMPLE_PATH_CSV, PATH_TABLE};
    let table = tables::parse_path(EXAMPLE_PATH_CSV, &format!("data/{}", PATH_TABLE.resource))
        .map_err(input_error)?;
    let path = rocket_guidance::path::Path::from_table(&table).map_err(input_error)?;
    let cases = example_cases(out, dt, Some(&path), "curved path, ")?;
    println!("curved path (data/path.csv):");
    report(out, &cases, plot::path_figures)
}

fn summary(cases: &[Case]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:>8} {:>10} {:>9} {:>7} {:>17} {:>17} {:>7} {:>7} {:>8}",
        "T0 [N]",
        "x(tf) [m]",
        "V [m/s]",
        "M",
        "alpha [deg] min/max",
        "beta [deg] min/max",
        "steps",
        "iter",
        "time"
    );
    for (thrust, tr, elapsed) in cases {
        let last = tr.samples.last().expect("a run has its initial point");
        let range = |f: fn(&rocket_guidance::guidance::Sample) -> f64| {
            tr.samples
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                })
        };
        let (amin, amax) = range(|s| s.alpha.to_degrees());
        let (bmin, bmax) = range(|s| s.beta.to_degrees());
        let _ = writeln!(
            s,
            "{:>8.0} {:>10.1} {:>9.2} {:>7.3} {:>8.3}/{:<8.3} {:>8.3}/{:<8.3} {:>7} {:>7} {:>6.1}ms",
            thrust,
            last.x,
            last.v,
            last.mach,
            amin,
            amax,
            bmin,
            bmax,
            tr.diagnostics.steps,
            tr.diagnostics.iterations,
            elapsed.as_secs_f64() * 1e3
        );
    }
    s
}
