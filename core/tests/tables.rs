//! Every table error names the file, the line and the column.

use rocket_guidance::tables::{load_aero, load_mass, parse_aero, parse_mass};

const HEAD: &str = "mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq";
const ROW: &str = "0.01,1,0,1,0.1,0.1,0.3,-5";

fn aero(rows: &[&str]) -> String {
    let mut s = format!("# comment\n{HEAD}\n");
    for r in rows {
        s.push_str(r);
        s.push('\n');
    }
    s
}

fn good_rows() -> Vec<String> {
    (0..5)
        .map(|i| format!("{},{ROW}", 0.5 + i as f64 * 0.5))
        .collect()
}

fn err(text: &str) -> String {
    parse_aero(text, "a.csv").unwrap_err().to_string()
}

#[test]
fn a_valid_table_with_comments_blank_lines_padding_crlf_and_bom_is_read() {
    let rows = good_rows();
    let mut text = String::from("\u{feff}# units: per rad\r\n");
    text.push_str(" mach , CD0 ,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq\r\n\r\n");
    for r in &rows {
        text.push_str(r);
        text.push_str("\r\n# between rows\r\n");
    }
    let t = parse_aero(&text, "a.csv").unwrap();
    assert_eq!(t.rows.len(), 5);
    assert_eq!(t.rows[4][0], 2.5);
    assert_eq!(t.rows[0][8], -5.0);
}

#[test]
fn misspelt_missing_and_extra_columns() {
    let rows = good_rows();
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let e = err(&aero(&refs).replace("kD", "kd"));
    assert!(
        e.contains("a.csv, line 2, column 'kD'") && e.contains("'kd'"),
        "{e}"
    );
    let e = err(&aero(&refs).replace(",Cmq", ""));
    assert!(
        e.contains("line 2, column 'Cmq'") && e.contains("missing"),
        "{e}"
    );
    let e = err(&aero(&refs).replace("Cmq", "Cmq,extra"));
    assert!(e.contains("column 'extra'"), "{e}");
    assert!(err("").contains("no header"));
}

#[test]
fn bad_cells() {
    let mut rows = good_rows();
    rows[2] = rows[2].replace(",0.3,", ",x3,");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let e = err(&aero(&refs));
    assert!(
        e.contains("line 5, column 'Cmb'") && e.contains("'x3' is not a number"),
        "{e}"
    );
    let mut rows = good_rows();
    rows[1] = rows[1].replace(",-5", ",NaN");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let e = err(&aero(&refs));
    assert!(
        e.contains("line 4, column 'Cmq'") && e.contains("not a finite"),
        "{e}"
    );
    let mut rows = good_rows();
    rows[3] = rows[3].replace(",-5", ",inf");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    assert!(err(&aero(&refs)).contains("line 6, column 'Cmq'"));
    let mut rows = good_rows();
    rows[0].push_str(",7");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    assert!(err(&aero(&refs)).contains("line 3: row has 10 cells"));
}

#[test]
fn too_few_rows_and_non_increasing_abscissa() {
    let rows = good_rows();
    let refs: Vec<&str> = rows.iter().map(String::as_str).take(3).collect();
    assert!(
        err(&aero(&refs)).contains("3 data rows"),
        "{}",
        err(&aero(&refs))
    );
    let mut rows = good_rows();
    rows[3] = rows[3].replacen("2", "1", 1); // 2.0 -> 1.0 after 1.5
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let e = err(&aero(&refs));
    assert!(
        e.contains("line 6, column 'mach'") && e.contains("does not increase"),
        "{e}"
    );
    let mut rows = good_rows();
    rows[0] = rows[0].replacen("0.5", "-0.5", 1);
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    assert!(err(&aero(&refs)).contains("negative"));
}

#[test]
fn mass_table_errors() {
    let good = "t,J,xi\n0,124,0.5\n1,110,0.5\n2,105,0.5\n3,100,0.5\n";
    assert_eq!(parse_mass(good, "m.csv").unwrap().rows.len(), 4);
    let e = parse_mass(&good.replace("110", "-1"), "m.csv")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("m.csv, line 3, column 'J'") && e.contains("not positive"),
        "{e}"
    );
    let e = parse_mass(&good.replace("2,105", "0.5,105"), "m.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 4, column 't'"), "{e}");
    let e = parse_mass(&good.replace("xi", "ksi"), "m.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("column 'xi'"), "{e}");
}

#[test]
fn files_missing_directories_and_binary() {
    let dir = std::env::temp_dir().join(format!("rg-tables-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let e = load_aero(&dir).unwrap_err().to_string();
    assert!(e.contains("is a directory"), "{e}");
    let e = load_mass(&dir.join("none.csv")).unwrap_err().to_string();
    assert!(e.contains("none.csv") && e.contains("cannot read"), "{e}");
    let bin = dir.join("bin.csv");
    std::fs::write(&bin, b"t,J,xi\n0,1,\xff\xfe\n").unwrap();
    let e = load_mass(&bin).unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("not UTF-8"), "{e}");
    let space = dir.join("with space.csv");
    std::fs::write(
        &space,
        "t,J,xi\n0,124,0.5\n1,110,0.5\n2,105,0.5\n3,100,0.5\n",
    )
    .unwrap();
    assert_eq!(
        load_mass(&space).unwrap().source,
        space.display().to_string()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_bundled_tables_are_valid() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../data");
    let a = load_aero(&dir.join("aero.csv")).unwrap();
    assert!(a.rows[0][0] <= 0.3 && a.rows.last().unwrap()[0] >= 4.0);
    let m = load_mass(&dir.join("mass.csv")).unwrap();
    assert_eq!(
        (m.rows[0][1], m.rows.last().unwrap()[1]),
        (124.333333, 100.0)
    );
}
