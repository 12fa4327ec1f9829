//! The registry's parameters as command-line flags: one flag per Real
//! parameter (`--thrust`, `--theta-deg`, …, named by the registry), the
//! atmosphere and the five tables (`--aero`, `--mass`, `--path`, `--wind`,
//! `--thrust-table`). Every numeric flag takes negative values the usual way (`--theta-deg -30`). A flag not given leaves the registry's
//! default, bit for bit.

use clap::{Arg, ArgMatches, Command, FromArgMatches, value_parser};
use rocket_guidance::atmosphere::Atmosphere;
use rocket_guidance::params::{self, ATMOSPHERE, FlagUnit, Param, Parameters, REAL};
use std::path::PathBuf;

/// Old names of flags, kept working: (registry flag, alias).
pub const ALIASES: [(&str, &str); 1] = [(params::CLB_FACTOR.flag, "clb-scale")];

/// The values of the registry's flags.
#[derive(Debug, Clone)]
pub struct ParamArgs {
    /// The parameters: the registry's defaults, with the flags given applied.
    pub params: Parameters,
    /// `--aero FILE`.
    pub aero: Option<PathBuf>,
    /// `--mass FILE`.
    pub mass: Option<PathBuf>,
    /// `--path FILE` (none: the straight line at `--theta-deg`).
    pub path: Option<PathBuf>,
    /// `--wind FILE` (none: still air).
    pub wind: Option<PathBuf>,
    /// `--thrust-table FILE` (none: the law of T0, t_a, t_tr).
    pub thrust_table: Option<PathBuf>,
}

/// A number for display: at most 12 significant digits.
fn show(v: f64) -> String {
    let s = format!("{v:.12e}");
    s.parse::<f64>().map_or(s, |x| format!("{x}"))
}

/// The flag's value in the unit the command line takes.
fn flag_value(p: &Param, si: f64) -> f64 {
    match p.flag_unit {
        FlagUnit::Si => si,
        FlagUnit::Degrees => si.to_degrees(),
    }
}

/// The unit the flag's value is in.
pub fn flag_unit_name(p: &Param) -> &'static str {
    match p.flag_unit {
        FlagUnit::Si => p.unit.symbol().unwrap_or("1"),
        FlagUnit::Degrees => "deg",
    }
}

fn help(p: &Param) -> String {
    format!(
        "{} [{}; default {}; FMU parameter {}]",
        p.description,
        flag_unit_name(p),
        show(flag_value(p, p.default)),
        p.name
    )
}

impl clap::Args for ParamArgs {
    fn augment_args(mut cmd: Command) -> Command {
        for p in &REAL {
            let mut arg = Arg::new(p.flag)
                .long(p.flag)
                .value_name(flag_unit_name(p))
                .value_parser(value_parser!(f64))
                .allow_negative_numbers(true)
                .help(help(p));
            for (flag, alias) in ALIASES {
                if flag == p.flag {
                    arg = arg.alias(alias);
                }
            }
            cmd = cmd.arg(arg);
        }
        let models: Vec<&'static str> = Atmosphere::ALL.iter().map(|m| m.name()).collect();
        cmd.arg(
            Arg::new(ATMOSPHERE.flag)
                .long(ATMOSPHERE.flag)
                .value_parser(models)
                .help(format!(
                    "{} [default {}; FMU parameter {}]",
                    ATMOSPHERE.description,
                    ATMOSPHERE.default.name(),
                    ATMOSPHERE.name
                )),
        )
        .args(params::TABLES.map(|t| {
            Arg::new(t.flag)
                .long(t.flag)
                .value_name("FILE")
                .value_parser(value_parser!(PathBuf))
                .help(if t.start.is_empty() {
                    format!(
                        "{} [default: none; the example is data/{}; FMU parameter {}]",
                        t.description, t.resource, t.name
                    )
                } else {
                    format!(
                        "{} [default: the bundled {}; FMU parameter {}]",
                        t.description, t.resource, t.name
                    )
                })
        }))
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for ParamArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut params = Parameters::default();
        for p in &REAL {
            if let Some(v) = m.get_one::<f64>(p.flag) {
                let si = match p.flag_unit {
                    FlagUnit::Si => *v,
                    FlagUnit::Degrees => v.to_radians(),
                };
                (p.set)(&mut params, si);
            }
        }
        if let Some(name) = m.get_one::<String>(ATMOSPHERE.flag) {
            params.atmosphere = name
                .parse()
                .map_err(|e: String| clap::Error::raw(clap::error::ErrorKind::InvalidValue, e))?;
        }
        let path = |flag: &str| m.get_one::<PathBuf>(flag).cloned();
        Ok(ParamArgs {
            params,
            aero: path(params::AERO_TABLE.flag),
            mass: path(params::MASS_TABLE.flag),
            path: path(params::PATH_TABLE.flag),
            wind: path(params::WIND_TABLE.flag),
            thrust_table: path(params::THRUST_TABLE.flag),
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

/// The flag of the registry parameter called `name`, for messages.
pub fn flag_of(name: &str) -> Option<&'static str> {
    params::find(name)
        .map(|p| p.flag)
        .or_else(|| {
            params::TABLES
                .iter()
                .find(|t| t.name == name)
                .map(|t| t.flag)
        })
        .or_else(|| (name == ATMOSPHERE.name).then_some(ATMOSPHERE.flag))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Args;

    fn parse(args: &[&str]) -> Result<ParamArgs, clap::Error> {
        let cmd = ParamArgs::augment_args(Command::new("t").no_binary_name(true));
        ParamArgs::from_arg_matches(&cmd.try_get_matches_from(args)?)
    }

    /// Every registry parameter is a flag whose default is the registry's
    /// (nothing given: the defaults, bit for bit), and each flag sets its
    /// parameter, negative values included, in its unit.
    #[test]
    fn the_flags_are_the_registry() {
        assert_eq!(parse(&[]).unwrap().params, Parameters::default());
        for p in &REAL {
            let a = parse(&[&format!("--{}", p.flag), "-0.25"]).unwrap();
            let want = match p.flag_unit {
                FlagUnit::Si => -0.25,
                FlagUnit::Degrees => (-0.25f64).to_radians(),
            };
            assert_eq!((p.get)(&a.params), want, "--{}", p.flag);
            let mut expected = Parameters::default();
            (p.set)(&mut expected, want);
            assert_eq!(a.params, expected, "--{} set only {}", p.flag, p.name);
            assert_eq!(flag_of(p.name), Some(p.flag));
        }
        for m in Atmosphere::ALL {
            assert_eq!(
                parse(&["--atmosphere", m.name()])
                    .unwrap()
                    .params
                    .atmosphere,
                m
            );
        }
        assert!(parse(&["--atmosphere", "mars"]).is_err());
        let t = parse(&["--aero", "a.csv", "--mass", "m.csv"]).unwrap();
        assert_eq!(
            (t.aero.unwrap(), t.mass.unwrap()),
            ("a.csv".into(), "m.csv".into())
        );
    }

    #[test]
    fn old_flag_names_still_work() {
        let a = parse(&["--clb-scale", "0.5"]).unwrap();
        assert_eq!(a.params.factors.clb, 0.5);
    }

    #[test]
    fn help_shows_the_default_in_the_flag_unit() {
        let h = help(&params::THETA);
        assert!(h.contains("[deg; default 15;"), "{h}");
        assert!(help(&params::T0).contains("[N; default 23000; FMU parameter T0]"));
    }
}
