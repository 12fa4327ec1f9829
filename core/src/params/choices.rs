//! The parameters that are not Real numbers: the atmosphere model (a
//! choice, [`ATMOSPHERE`]) and the five table files ([`TABLES`]), with the
//! bundled tables' text.

use crate::atmosphere::Atmosphere;

/// The atmosphere model parameter: an enumeration of [`Atmosphere::ALL`].
#[derive(Debug, Clone, Copy)]
pub struct ChoiceParam {
    /// FMU variable name.
    pub name: &'static str,
    /// The command line's flag.
    pub flag: &'static str,
    /// The FMU enumeration type's name.
    pub type_name: &'static str,
    /// A stable number, unique among all the FMU variables: the value
    /// reference (Integer and Enumeration variables from 101; FMI 3.0 wants
    /// one value reference per variable across all types).
    pub id: u32,
    /// Default.
    pub default: Atmosphere,
    /// What it is.
    pub description: &'static str,
}

/// The atmosphere model.
pub const ATMOSPHERE: ChoiceParam = ChoiceParam {
    name: "atmosphere",
    flag: "atmosphere",
    type_name: "Atmosphere",
    id: 101,
    default: Atmosphere::Paper,
    description: "Atmosphere model: paper (eqs. 28-29) or isa76 (U.S. Standard Atmosphere 1976)",
};

/// A table file parameter.
#[derive(Debug, Clone, Copy)]
pub struct TableParam {
    /// FMU variable name.
    pub name: &'static str,
    /// The command line's flag.
    pub flag: &'static str,
    /// A stable number, unique among all the FMU variables: the value
    /// reference (String variables from 201).
    pub id: u32,
    /// The bundled table's file name (in the FMU's `resources/`).
    pub resource: &'static str,
    /// The start value of the FMU variable (and the command line's default):
    /// the bundled file, or empty where the table is optional.
    pub start: &'static str,
    /// The bundled table's text.
    pub bundled: &'static str,
    /// What it is: the header and what a valid table covers.
    pub description: &'static str,
}

/// The aerodynamic table.
pub const AERO_TABLE: TableParam = TableParam {
    name: "aeroTable",
    flag: "aero",
    id: 201,
    resource: "aero.csv",
    start: "aero.csv",
    bundled: EXAMPLE_AERO_CSV,
    description: "Aerodynamic table CSV (header mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq; Mach strictly increasing, at least 4 rows; outside its Mach range the end values are held): a path, absolute or relative to the resources folder (the working directory for the command line)",
};

/// The mass-properties table.
pub const MASS_TABLE: TableParam = TableParam {
    name: "massTable",
    flag: "mass",
    id: 202,
    resource: "mass.csv",
    start: "mass.csv",
    bundled: EXAMPLE_MASS_CSV,
    description: "Mass-properties table CSV (header t,J,xi; t strictly increasing, at least 4 rows, covering [0, t_a]): a path, absolute or relative to the resources folder (the working directory for the command line)",
};

/// The commanded path (optional: empty is the straight line at θ).
pub const PATH_TABLE: TableParam = TableParam {
    name: "pathTable",
    flag: "path",
    id: 203,
    resource: "path.csv",
    start: "",
    bundled: EXAMPLE_PATH_CSV,
    description: "Commanded path CSV (header s,theta: arc length in m from the start of the path at altitude h0, the first row at s = 0, and the path angle in rad, -90 deg < theta < 90 deg; s strictly increasing, at least 4 rows; splined, straight beyond the last row; overrides theta), or empty for the straight line at theta; path.csv in the resources is the example pitch-over",
};

/// The wind the law flies through (optional: empty is still air).
pub const WIND_TABLE: TableParam = TableParam {
    name: "windTable",
    flag: "wind",
    id: 204,
    resource: "wind.csv",
    start: "",
    bundled: EXAMPLE_WIND_CSV,
    description: "Wind profile CSV (header h,w_x,w_z: altitude in m, strictly increasing, at least 4 rows; the wind's horizontal component along the downrange direction and its vertical one, m/s, positive downrange and upward; splined in h, the end rows held beyond), or empty for still air; wind.csv in the resources is the example shear",
};

/// A motor's thrust curve (optional: empty is the law of T0, t_a, t_tr).
pub const THRUST_TABLE: TableParam = TableParam {
    name: "thrustTable",
    flag: "thrust-table",
    id: 205,
    resource: "motor.eng",
    start: "",
    bundled: EXAMPLE_MOTOR_ENG,
    description: "Thrust curve: a RASP .eng motor file (by its extension) or a CSV with header t,T (time in s from 0, thrust in N >= 0, at least 2 rows), linear between its points, zero after the last, which ends the burn (T0, t_a and t_tr are then unused; the mass falls with the impulse from m0 to m_f); or empty for the law of T0, t_a, t_tr; motor.eng in the resources is a notional progressive-regressive motor",
};

/// The bundled aerodynamic table of the example rocket (not the paper's
/// values: the paper's figures 3-5 are lost; see `data/README.md`).
pub const EXAMPLE_AERO_CSV: &str = include_str!("../../../data/aero.csv");
/// The bundled mass-properties table of the example rocket.
pub const EXAMPLE_MASS_CSV: &str = include_str!("../../../data/mass.csv");
/// The example's curved path: a pitch-over from 25° to 15° over 8000 m.
pub const EXAMPLE_PATH_CSV: &str = include_str!("../../../data/path.csv");

/// The example's wind: a headwind shear of 10 m/s at 1 km with a vertical
/// wind of 3 m/s (`data/README.md`).
pub const EXAMPLE_WIND_CSV: &str = include_str!("../../../data/wind.csv");

/// The example's notional motor: 200 kg of propellant, 64.8 kN·s,
/// progressive-regressive over 3 s (`data/README.md`).
pub const EXAMPLE_MOTOR_ENG: &str = include_str!("../../../data/motor.eng");

/// The five tables.
pub const TABLES: [TableParam; 5] = [AERO_TABLE, MASS_TABLE, PATH_TABLE, WIND_TABLE, THRUST_TABLE];
