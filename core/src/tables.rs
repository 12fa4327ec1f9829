//! Loading and validating the input tables.
//!
//! * The **aerodynamic table**: header exactly `mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq`;
//!   one row per Mach number, coefficients per radian, moments about the fixed
//!   body point F, referred to the area S and the length l.
//! * The **mass-properties table**: header exactly `t,J,xi`; time (s), pitch
//!   moment of inertia about the centre of mass J (kg·m²) and the distance ξ (m)
//!   from F to the centre of mass C, positive when F lies aft of C.
//! * The **path table**: header exactly `s,theta`; arc length from the start
//!   of the path (m, the first row at s = 0) and the path angle above the
//!   horizontal (rad, −π/2 < θ < π/2); see [`crate::path`].
//! * The **wind table**: header exactly `h,w_x,w_z`; altitude (m) and the
//!   wind's horizontal component along the downrange direction and its
//!   vertical component (m/s, positive downrange and upward); see
//!   [`crate::wind`].
//! * The **thrust curve**: header exactly `t,T`; time (s, the first row at
//!   t = 0) and thrust (N, ≥ 0), at least 2 rows; or a RASP `.eng` file
//!   ([`parse_eng`]); see [`crate::motor`].
//!
//! Lines whose first character is `#` are comments; blank lines are skipped;
//! cells may be padded with spaces; CRLF line ends and a UTF-8 byte-order mark
//! are accepted. A table is refused, with an error that names the file, the line
//! and the column, when a column is missing or misspelt, a cell is not a finite
//! number, it has fewer than 4 rows, the abscissa (Mach, time) is not strictly
//! increasing, Mach is negative, or J is not positive.
//!
//! The format is line-oriented (numbers only, no quoting), so it is parsed
//! here line by line rather than with the `csv` crate, whose record positions
//! skip leading blank and comment lines: errors must name the exact line.
//!
//! This module reads files; nothing else in the physics does.

use std::fmt;
use std::path::Path;

/// Column names of the aerodynamic table, in order.
pub const AERO_HEADER: [&str; 9] = [
    "mach", "CD0", "kD", "CDfd", "CLa", "CLb", "Cma", "Cmb", "Cmq",
];
/// Column names of the mass-properties table, in order.
pub const MASS_HEADER: [&str; 3] = ["t", "J", "xi"];
/// Column names of the path table, in order.
pub const PATH_HEADER: [&str; 2] = ["s", "theta"];
/// Column names of the wind table, in order.
pub const WIND_HEADER: [&str; 3] = ["h", "w_x", "w_z"];
/// Column names of the thrust curve, in order.
pub const THRUST_HEADER: [&str; 2] = ["t", "T"];
/// Fewest data rows a table may have (a not-a-knot spline needs four).
pub const MIN_ROWS: usize = 4;
/// Largest table file accepted, bytes.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// A refused table: where, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct TableError {
    /// The file (or the name given to an in-memory table).
    pub file: String,
    /// 1-based line of the file, where the problem has one.
    pub line: Option<u64>,
    /// The column concerned, where the problem has one.
    pub column: Option<String>,
    /// What is wrong, as a sentence fragment.
    pub problem: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if let Some(col) = &self.column {
            write!(f, ", column '{col}'")?;
        }
        write!(f, ": {}", self.problem)
    }
}

impl std::error::Error for TableError {}

/// A validated table: strictly increasing abscissa (first column) and rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Table<const N: usize> {
    /// Where it came from (file path or given name).
    pub source: String,
    /// The rows, the abscissa in column 0.
    pub rows: Vec<[f64; N]>,
}

impl<const N: usize> Table<N> {
    /// The first column.
    pub fn abscissa(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r[0]).collect()
    }
}

/// The aerodynamic table, columns [`AERO_HEADER`].
pub type AeroTable = Table<9>;
/// The mass-properties table, columns [`MASS_HEADER`].
pub type MassTable = Table<3>;

/// Parses an aerodynamic table from text; `source` names it in errors.
pub fn parse_aero(text: &str, source: &str) -> Result<AeroTable, TableError> {
    let t = parse(text, source, &AERO_HEADER)?;
    for (row, line) in t.table.rows.iter().zip(&t.lines) {
        if row[0] < 0.0 {
            return Err(t.err(*line, 0, format!("Mach {} is negative", row[0])));
        }
    }
    Ok(t.table)
}

/// Parses a mass-properties table from text; `source` names it in errors.
pub fn parse_mass(text: &str, source: &str) -> Result<MassTable, TableError> {
    let t = parse(text, source, &MASS_HEADER)?;
    for (row, line) in t.table.rows.iter().zip(&t.lines) {
        if row[1] <= 0.0 {
            return Err(t.err(
                *line,
                1,
                format!("moment of inertia {} kg·m² is not positive", row[1]),
            ));
        }
    }
    Ok(t.table)
}

/// A commanded path, columns [`PATH_HEADER`].
pub type PathTable = Table<2>;

/// Parses a path table from text; `source` names it in errors.
pub fn parse_path(text: &str, source: &str) -> Result<PathTable, TableError> {
    let t = parse(text, source, &PATH_HEADER)?;
    path_rules(&t.table, |i| Some(t.lines[i]))?;
    Ok(t.table)
}

/// Checks a path table that did not come from a file: the same rules as
/// [`parse_path`].
pub fn check_path(table: &PathTable) -> Result<(), TableError> {
    validate(table, None, &PATH_HEADER)?;
    path_rules(table, |_| None)
}

/// The path's own rules: the first row at s = 0, every angle inside
/// (−90°, 90°). `line(i)` is row i's line in the file, if it has one.
fn path_rules(table: &PathTable, line: impl Fn(usize) -> Option<u64>) -> Result<(), TableError> {
    let err = |i: usize, col: usize, problem: String| TableError {
        file: table.source.clone(),
        line: line(i),
        column: Some(PATH_HEADER[col].to_string()),
        problem: match line(i) {
            Some(_) => problem,
            None => format!("row {}: {problem}", i + 1),
        },
    };
    let s0 = table.rows[0][0];
    if s0 != 0.0 {
        return Err(err(
            0,
            0,
            format!("the first row has s = {s0} m; a path starts at s = 0 (altitude h0)"),
        ));
    }
    let limit = std::f64::consts::FRAC_PI_2;
    if let Some(i) = table.rows.iter().position(|r| r[1].abs() >= limit) {
        return Err(err(
            i,
            1,
            format!(
                "theta = {} rad ({:.3} deg) is outside (-90 deg, 90 deg)",
                table.rows[i][1],
                table.rows[i][1].to_degrees()
            ),
        ));
    }
    Ok(())
}

/// A wind profile, columns [`WIND_HEADER`].
pub type WindTable = Table<3>;

/// Parses a wind table from text; `source` names it in errors. Its rules
/// are every table's: finite cells, altitude strictly increasing, at least
/// [`MIN_ROWS`] rows.
pub fn parse_wind(text: &str, source: &str) -> Result<WindTable, TableError> {
    Ok(parse(text, source, &WIND_HEADER)?.table)
}

/// Checks a wind table that did not come from a file: the same rules as
/// [`parse_wind`].
pub fn check_wind(table: &WindTable) -> Result<(), TableError> {
    validate(table, None, &WIND_HEADER)
}

/// Reads and parses a wind table file.
pub fn load_wind(path: &Path) -> Result<WindTable, TableError> {
    parse_wind(&read(path)?, &path.display().to_string())
}

/// A thrust curve, columns [`THRUST_HEADER`].
pub type ThrustTable = Table<2>;

/// Parses a thrust curve `t,T` from text; `source` names it in errors.
/// Besides every table's rules (finite cells, t strictly increasing), at
/// least 2 rows, the first at t = 0, every thrust ≥ 0 and one > 0.
pub fn parse_thrust(text: &str, source: &str) -> Result<ThrustTable, TableError> {
    let t = parse_rows(text, source, &THRUST_HEADER, 2)?;
    thrust_rules(&t.table, |i| Some(t.lines[i]))?;
    Ok(t.table)
}

/// Checks a thrust curve that did not come from a file: the rules of
/// [`parse_thrust`].
pub fn check_thrust(table: &ThrustTable) -> Result<(), TableError> {
    validate_rows(table, None, &THRUST_HEADER, 2)?;
    thrust_rules(table, |_| None)
}

fn thrust_rules(
    table: &ThrustTable,
    line: impl Fn(usize) -> Option<u64>,
) -> Result<(), TableError> {
    let err = |i: usize, col: usize, problem: String| TableError {
        file: table.source.clone(),
        line: line(i),
        column: Some(THRUST_HEADER[col].to_string()),
        problem: match line(i) {
            Some(_) => problem,
            None => format!("row {}: {problem}", i + 1),
        },
    };
    if table.rows[0][0] != 0.0 {
        return Err(err(
            0,
            0,
            format!(
                "the first row has t = {} s; the curve starts at ignition, t = 0",
                table.rows[0][0]
            ),
        ));
    }
    if let Some(i) = table.rows.iter().position(|r| r[1] < 0.0) {
        return Err(err(
            i,
            1,
            format!("thrust {} N is negative", table.rows[i][1]),
        ));
    }
    if table.rows.iter().all(|r| r[1] == 0.0) {
        return Err(err(0, 1, "every thrust is 0: no motor".into()));
    }
    Ok(())
}

/// The header line of a RASP `.eng` file: what the motor's maker states.
#[derive(Debug, Clone, PartialEq)]
pub struct EngHeader {
    /// The motor's designation.
    pub name: String,
    /// Diameter, mm, and length, mm.
    pub size_mm: [f64; 2],
    /// The ejection delays as written (`P`: plugged).
    pub delays: String,
    /// Propellant mass, kg.
    pub propellant_mass: f64,
    /// Total (loaded) mass, kg.
    pub total_mass: f64,
    /// The maker.
    pub manufacturer: String,
}

/// Parses a RASP `.eng` motor file (the format the motor databases
/// publish): `;` comments, a header line `name diameter length delays
/// propellant-mass total-mass manufacturer` (mm, kg), then one `time thrust`
/// pair per line (s, N), the last thrust 0. The curve starts at (0, 0)
/// when its first time is later, as the format means. Errors name the file
/// and the line.
pub fn parse_eng(text: &str, source: &str) -> Result<(ThrustTable, EngHeader), TableError> {
    let err = |line: Option<u64>, column: Option<&str>, problem: String| TableError {
        file: source.to_string(),
        line,
        column: column.map(str::to_string),
        problem,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut records = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i as u64 + 1, l.split(';').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let Some((head_line, head)) = records.next() else {
        return Err(err(None, None, "has no header line (name diameter length delays propellant-mass total-mass manufacturer)".into()));
    };
    let cells: Vec<&str> = head.split_whitespace().collect();
    if cells.len() < 7 {
        return Err(err(
            Some(head_line),
            None,
            format!(
                "the header line has {} fields; a RASP header has 7: name diameter length delays propellant-mass total-mass manufacturer",
                cells.len()
            ),
        ));
    }
    let number = |i: usize, what: &str| -> Result<f64, TableError> {
        cells[i]
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                err(
                    Some(head_line),
                    Some(what),
                    format!("'{}' is not a number >= 0", cells[i]),
                )
            })
    };
    let header = EngHeader {
        name: cells[0].to_string(),
        size_mm: [number(1, "diameter")?, number(2, "length")?],
        delays: cells[3].to_string(),
        propellant_mass: number(4, "propellant mass")?,
        total_mass: number(5, "total mass")?,
        manufacturer: cells[6..].join(" "),
    };
    let mut rows = Vec::new();
    let mut lines = Vec::new();
    for (line, rec) in records {
        let v: Vec<&str> = rec.split_whitespace().collect();
        if v.len() != 2 {
            return Err(err(
                Some(line),
                None,
                format!("'{rec}' is not a pair 'time thrust'"),
            ));
        }
        let mut row = [0.0; 2];
        for (c, cell) in v.iter().enumerate() {
            row[c] = cell.parse().map_err(|_| {
                err(
                    Some(line),
                    Some(THRUST_HEADER[c]),
                    format!("'{cell}' is not a number"),
                )
            })?;
        }
        rows.push(row);
        lines.push(line);
    }
    if let Some(first) = rows.first()
        && first[0] > 0.0
    {
        rows.insert(0, [0.0, 0.0]);
        lines.insert(0, head_line);
    }
    let table = Table {
        source: source.to_string(),
        rows,
    };
    validate_rows(&table, Some(&lines), &THRUST_HEADER, 2)?;
    thrust_rules(&table, |i| Some(lines[i]))?;
    let last = table.rows[table.rows.len() - 1];
    if last[1] != 0.0 {
        return Err(err(
            lines.last().copied(),
            Some("T"),
            format!("the last thrust is {} N; a RASP curve ends at 0", last[1]),
        ));
    }
    Ok((table, header))
}

/// Reads a thrust curve file: a RASP motor if its name ends in `.eng`
/// (with its header), a `t,T` table otherwise.
pub fn load_thrust(path: &Path) -> Result<(ThrustTable, Option<EngHeader>), TableError> {
    let text = read(path)?;
    let source = path.display().to_string();
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("eng"))
    {
        parse_eng(&text, &source).map(|(t, h)| (t, Some(h)))
    } else {
        parse_thrust(&text, &source).map(|t| (t, None))
    }
}

/// Reads and parses a path table file.
pub fn load_path(path: &Path) -> Result<PathTable, TableError> {
    parse_path(&read(path)?, &path.display().to_string())
}

/// Reads and parses an aerodynamic table file.
pub fn load_aero(path: &Path) -> Result<AeroTable, TableError> {
    parse_aero(&read(path)?, &path.display().to_string())
}

/// Reads and parses a mass-properties table file.
pub fn load_mass(path: &Path) -> Result<MassTable, TableError> {
    parse_mass(&read(path)?, &path.display().to_string())
}

fn read(path: &Path) -> Result<String, TableError> {
    let fail = |problem: String| TableError {
        file: path.display().to_string(),
        line: None,
        column: None,
        problem,
    };
    let meta = std::fs::metadata(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
    if meta.is_dir() {
        return Err(fail("is a directory, not a table file".into()));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(fail(format!(
            "is {} bytes, more than the {} bytes a table may have",
            meta.len(),
            MAX_FILE_BYTES
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
    String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count() as u64;
        TableError {
            line: Some(line),
            ..fail("is not UTF-8 text".into())
        }
    })
}

struct Parsed<'h, const N: usize> {
    table: Table<N>,
    lines: Vec<u64>,
    header: &'h [&'h str; N],
}

impl<const N: usize> Parsed<'_, N> {
    fn err(&self, line: u64, col: usize, problem: String) -> TableError {
        TableError {
            file: self.table.source.clone(),
            line: Some(line),
            column: Some(self.header[col].to_string()),
            problem,
        }
    }
}

/// The checks every table passes, on values: finite cells, a strictly
/// increasing first column, at least [`MIN_ROWS`] rows. `lines` are the file's
/// line numbers of the rows (None for a table that did not come from a file:
/// then errors name the row).
fn validate<const N: usize>(
    table: &Table<N>,
    lines: Option<&[u64]>,
    header: &[&str; N],
) -> Result<(), TableError> {
    validate_rows(table, lines, header, MIN_ROWS)
}

/// [`validate`] with at least `min_rows` rows.
fn validate_rows<const N: usize>(
    table: &Table<N>,
    lines: Option<&[u64]>,
    header: &[&str; N],
    min_rows: usize,
) -> Result<(), TableError> {
    let at = |i: usize| -> (Option<u64>, String) {
        match lines {
            Some(l) => (Some(l[i]), String::new()),
            None => (None, format!("row {}: ", i + 1)),
        }
    };
    let err = |i: usize, col: Option<usize>, problem: String| {
        let (line, prefix) = at(i);
        TableError {
            file: table.source.clone(),
            line,
            column: col.map(|c| header[c].to_string()),
            problem: format!("{prefix}{problem}"),
        }
    };
    for (i, row) in table.rows.iter().enumerate() {
        if let Some(c) = row.iter().position(|v| !v.is_finite()) {
            return Err(err(
                i,
                Some(c),
                format!("'{}' is not a finite number", row[c]),
            ));
        }
        if i > 0 && row[0] <= table.rows[i - 1][0] {
            let prev = match lines {
                Some(l) => format!("line {}", l[i - 1]),
                None => format!("row {}", i),
            };
            return Err(err(
                i,
                Some(0),
                format!(
                    "{} = {} does not increase strictly ({prev} has {})",
                    header[0],
                    row[0],
                    table.rows[i - 1][0]
                ),
            ));
        }
    }
    if table.rows.len() < min_rows {
        let why = if min_rows == MIN_ROWS {
            "a cubic spline needs"
        } else {
            "a curve needs"
        };
        return Err(TableError {
            file: table.source.clone(),
            line: None,
            column: None,
            problem: format!(
                "has {} data rows; {why} at least {min_rows}",
                table.rows.len()
            ),
        });
    }
    Ok(())
}

/// Checks an aerodynamic table that did not come from a file (a restored
/// state): the same rules as [`parse_aero`].
pub fn check_aero(table: &AeroTable) -> Result<(), TableError> {
    validate(table, None, &AERO_HEADER)?;
    if let Some(i) = table.rows.iter().position(|r| r[0] < 0.0) {
        return Err(TableError {
            file: table.source.clone(),
            line: None,
            column: Some("mach".into()),
            problem: format!("row {}: Mach {} is negative", i + 1, table.rows[i][0]),
        });
    }
    Ok(())
}

/// Checks a mass-properties table that did not come from a file: the same
/// rules as [`parse_mass`].
pub fn check_mass(table: &MassTable) -> Result<(), TableError> {
    validate(table, None, &MASS_HEADER)?;
    if let Some(i) = table.rows.iter().position(|r| r[1] <= 0.0) {
        return Err(TableError {
            file: table.source.clone(),
            line: None,
            column: Some("J".into()),
            problem: format!(
                "row {}: moment of inertia {} kg·m² is not positive",
                i + 1,
                table.rows[i][1]
            ),
        });
    }
    Ok(())
}

fn parse<'h, const N: usize>(
    text: &str,
    source: &str,
    header: &'h [&'h str; N],
) -> Result<Parsed<'h, N>, TableError> {
    parse_rows(text, source, header, MIN_ROWS)
}

/// [`parse`] with at least `min_rows` data rows.
fn parse_rows<'h, const N: usize>(
    text: &str,
    source: &str,
    header: &'h [&'h str; N],
    min_rows: usize,
) -> Result<Parsed<'h, N>, TableError> {
    let err = |line: Option<u64>, column: Option<&str>, problem: String| TableError {
        file: source.to_string(),
        line,
        column: column.map(str::to_string),
        problem,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // Lines that are neither blank nor comments, with their 1-based numbers.
    let mut records = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i as u64 + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .map(|(n, l)| (n, l.split(',').map(str::trim).collect::<Vec<_>>()));
    let expected = header.join(",");

    // The header: the first line that is neither blank nor a comment.
    let Some((head_line, head)) = records.next() else {
        return Err(err(
            None,
            None,
            format!("has no header; expected '{expected}'"),
        ));
    };
    for (i, want) in header.iter().enumerate() {
        match head.get(i) {
            Some(got) if got == want => {}
            Some(got) => {
                return Err(err(
                    Some(head_line),
                    Some(want),
                    format!(
                        "header cell {} is '{got}' where '{want}' is expected; the header must be '{expected}'",
                        i + 1
                    ),
                ));
            }
            None => {
                return Err(err(
                    Some(head_line),
                    Some(want),
                    format!("missing column; the header must be '{expected}'"),
                ));
            }
        }
    }
    if head.len() > N {
        return Err(err(
            Some(head_line),
            Some(head[N]),
            format!("unexpected extra column; the header must be '{expected}'"),
        ));
    }

    let mut rows: Vec<[f64; N]> = Vec::new();
    let mut lines = Vec::new();
    for (line, rec) in records {
        if rec.len() != N {
            return Err(err(
                Some(line),
                None,
                format!("row has {} cells where the header has {N}", rec.len()),
            ));
        }
        let mut row = [0.0; N];
        for (c, cell) in rec.iter().enumerate() {
            let v: f64 = cell.parse().map_err(|_| {
                err(
                    Some(line),
                    Some(header[c]),
                    format!("'{cell}' is not a number"),
                )
            })?;
            row[c] = v;
        }
        rows.push(row);
        lines.push(line);
    }
    let table = Table {
        source: source.to_string(),
        rows,
    };
    validate_rows(&table, Some(&lines), header, min_rows)?;
    Ok(Parsed {
        table,
        lines,
        header,
    })
}
