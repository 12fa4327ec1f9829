//! Building, packaging and running the FMU.

use crate::cross::{self, Binaries, Version};
use crate::error::TaskError;
use crate::workspace::{cargo, root, target_dir};
use std::ffi::{CStr, c_char};
use std::io::Write;
use std::path::{Path, PathBuf};

/// A unit of the workspace: its cargo package, its cdylib's file stem, its
/// model identifier.
pub struct Unit {
    package: &'static str,
    lib: &'static str,
    /// modelIdentifier.
    pub id: &'static str,
}

/// The units `cargo xtask fmu` packages.
pub const UNITS: [Unit; 3] = [
    Unit {
        package: "rocket-guidance-fmu",
        lib: "rocket_guidance_fmu",
        id: "RocketGuidance",
    },
    Unit {
        package: "rocket-plant-fmu",
        lib: "rocket_plant_fmu",
        id: "RocketPlant",
    },
    // The benchmark floor: a unit that does no work, on the same layer.
    Unit {
        package: "null-fmu",
        lib: "null_fmu",
        id: "NullUnit",
    },
];

/// What the packager reads from a built binary.
struct Texts {
    /// The FMI 2.0 modelDescription.xml.
    xml2: String,
    /// The FMI 3.0 modelDescription.xml.
    xml3: String,
    /// documentation/index.html (the same for both versions).
    doc: String,
}

/// The two XML files and the documentation, read from the built binary
/// itself (its non-standard exports `fmi2slaveModelDescription`,
/// `fmi3slaveModelDescription` and `fmi2slaveDocumentation`).
fn texts(so: &Path) -> Result<Texts, TaskError> {
    // SAFETY: our own cdylib; the two functions take nothing and return
    // static NUL-terminated strings.
    unsafe {
        let library = |source| TaskError::Library {
            path: so.to_path_buf(),
            source,
        };
        let lib = libloading::Library::new(so).map_err(library)?;
        let get = |name: &[u8]| -> Result<String, TaskError> {
            let f = lib
                .get::<unsafe extern "C" fn() -> *const c_char>(name)
                .map_err(library)?;
            Ok(CStr::from_ptr(f()).to_string_lossy().into_owned())
        };
        Ok(Texts {
            xml2: get(b"fmi2slaveModelDescription\0")?,
            xml3: get(b"fmi3slaveModelDescription\0")?,
            doc: get(b"fmi2slaveDocumentation\0")?,
        })
    }
}

/// Regenerates `modelDescription/<Unit>.xml` (FMI 2.0) and
/// `modelDescription/fmi3/<Unit>.xml` (FMI 3.0) for every unit; gives the
/// paths, two per unit.
pub fn write_model_description() -> Result<Vec<PathBuf>, TaskError> {
    let mut paths = Vec::new();
    for (u, so) in build()? {
        let t = texts(&so)?;
        for (dir, xml) in [("", t.xml2), ("fmi3", t.xml3)] {
            let p = root()
                .join("modelDescription")
                .join(dir)
                .join(format!("{}.xml", u.id));
            std::fs::create_dir_all(p.parent().unwrap())
                .map_err(TaskError::io(p.parent().unwrap()))?;
            std::fs::write(&p, xml).map_err(TaskError::io(&p))?;
            paths.push(p);
        }
    }
    Ok(paths)
}

fn build() -> Result<Vec<(&'static Unit, PathBuf)>, TaskError> {
    let mut args = vec!["build", "--release", "--lib"];
    for u in &UNITS {
        args.extend(["--package", u.package]);
    }
    cargo(&args)?;
    Ok(UNITS
        .iter()
        .map(|u| {
            (
                u,
                target_dir()
                    .join("release")
                    .join(format!("lib{}.so", u.lib)),
            )
        })
        .collect())
}

/// Builds and packages `<out>/<Unit>.fmu` for every unit (`out` defaults to
/// `target/fmu`), with a binary for each platform [`cross::build`] can build;
/// returns their paths.
pub fn fmu(out: Option<PathBuf>) -> Result<Vec<PathBuf>, TaskError> {
    let out_dir = out.unwrap_or_else(|| target_dir().join("fmu"));
    let md = write_model_description()?;
    let native = build()?;
    let packages: Vec<&str> = UNITS.iter().map(|u| u.package).collect();
    let platforms = cross::build(&packages, &target_dir().join("release"))?;
    for b in &platforms {
        eprintln!("xtask: {:?}: {}", b.platform, b.how);
    }
    let mut out_paths = Vec::new();
    for ((u, so), xml_paths) in native.into_iter().zip(md.chunks(2)) {
        let doc = crate::docs::documentation(u.id, &texts(&so)?.doc)?;
        let licenses = crate::licenses::files(u.package)?;
        for (version, xml_path) in [
            (Version::Fmi2, &xml_paths[0]),
            (Version::Fmi3, &xml_paths[1]),
        ] {
            let xml = std::fs::read(xml_path).map_err(TaskError::io(xml_path))?;
            let out = match version {
                Version::Fmi2 => out_dir.join(format!("{}.fmu", u.id)),
                Version::Fmi3 => out_dir.join("fmi3").join(format!("{}.fmu", u.id)),
            };
            write_fmu(&out, u, version, &xml, (&doc, &licenses), &platforms)?;
            out_paths.push(out);
        }
    }
    Ok(out_paths)
}

/// One `.fmu`: the description, each platform's binary (one binary serves
/// both versions: it exports the 2.0 and the 3.0 functions), the bundled
/// tables, the documentation with the licences (`documentation/licenses/`,
/// where FMI 3.0 puts them; FMI 2.0 leaves the documentation folder's
/// content to the exporter, so the same folder).
fn write_fmu(
    out: &Path,
    u: &Unit,
    version: Version,
    xml: &[u8],
    (doc, licenses): (&str, &[(String, Vec<u8>)]),
    platforms: &[Binaries],
) -> Result<(), TaskError> {
    std::fs::create_dir_all(out.parent().unwrap()).map_err(TaskError::io(out.parent().unwrap()))?;
    let file = std::fs::File::create(out).map_err(TaskError::io(out))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, data: &[u8]| -> Result<(), TaskError> {
        z.start_file(name, opts).map_err(TaskError::zip(out))?;
        z.write_all(data).map_err(TaskError::io(out))
    };
    add("modelDescription.xml", xml)?;
    // Each platform's cdylib, renamed to the model identifier.
    for Binaries { platform, dir, .. } in platforms {
        let Some(folder) = platform.folder(version) else {
            continue;
        };
        let built = dir.join(platform.built_file(u.lib));
        let binary = std::fs::read(&built).map_err(TaskError::io(&built))?;
        add(
            &format!("binaries/{folder}/{}", platform.packaged_file(u.id)),
            &binary,
        )?;
    }
    // The bundled tables: aero.csv, mass.csv, and the example path.csv.
    for t in rocket_guidance::params::TABLES {
        add(&format!("resources/{}", t.resource), t.bundled.as_bytes())?;
    }
    add("documentation/index.html", doc.as_bytes())?;
    for (name, data) in licenses {
        add(&format!("documentation/licenses/{name}"), data)?;
    }
    if u.id != "NullUnit" {
        // The example's β(t), shown by index.html, and the icon where each
        // version looks for it.
        for (name, file) in [
            ("documentation/fig10_beta.png", crate::docs::FIGURE),
            (
                match version {
                    Version::Fmi2 => "model.png",
                    Version::Fmi3 => "terminalsAndIcons/icon.png",
                },
                crate::docs::ICON,
            ),
        ] {
            let path = crate::workspace::root().join(file);
            add(name, &std::fs::read(&path).map_err(TaskError::io(&path))?)?;
        }
    }
    z.finish().map_err(TaskError::zip(out))?;
    Ok(())
}

/// A variable's value reference and the GUID, read from a modelDescription.
fn attribute(xml: &str, name: &str) -> Result<String, TaskError> {
    let key = format!("{name}=\"");
    let i = xml
        .find(&key)
        .ok_or_else(|| TaskError::description("modelDescription.xml", format!("no {name}")))?
        + key.len();
    Ok(xml[i..].split('"').next().unwrap_or_default().to_string())
}

fn value_reference(xml: &str, var: &str) -> Result<u32, TaskError> {
    let key = format!("name=\"{var}\" valueReference=\"");
    let i = xml.find(&key).ok_or_else(|| {
        TaskError::description("modelDescription.xml", format!("no variable {var}"))
    })? + key.len();
    xml[i..]
        .split('"')
        .next()
        .unwrap_or_default()
        .parse()
        .map_err(|_| {
            TaskError::description(
                "modelDescription.xml",
                format!("bad valueReference of {var}"),
            )
        })
}

/// Unpacks `fmu` into a directory beside it and returns that directory.
fn unpack(fmu: &Path) -> Result<PathBuf, TaskError> {
    let dir = fmu.with_extension("unpacked");
    let _ = std::fs::remove_dir_all(&dir);
    let f = std::fs::File::open(fmu).map_err(TaskError::io(fmu))?;
    let mut z = zip::ZipArchive::new(f).map_err(TaskError::zip(fmu))?;
    for i in 0..z.len() {
        let mut e = z.by_index(i).map_err(TaskError::zip(fmu))?;
        let Some(name) = e.enclosed_name() else {
            return Err(TaskError::UnsafeEntry {
                path: fmu.to_path_buf(),
                name: e.name().to_string(),
            });
        };
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).map_err(TaskError::io(&path))?;
        let mut out = std::fs::File::create(&path).map_err(TaskError::io(&path))?;
        std::io::copy(&mut e, &mut out).map_err(TaskError::io(&path))?;
    }
    Ok(dir)
}

/// The paper's example through the packaged FMU, compared with the CLI.
pub fn example(fmu: &Path) -> Result<(), TaskError> {
    cargo(&[
        "run",
        "--release",
        "--quiet",
        "--bin",
        "rocket-guidance",
        "--",
        "example",
        "--out",
        "results",
    ])?;
    let dir = unpack(fmu)?;
    let unit = fmi2_import::Fmu::load(&dir.join("binaries/linux64/RocketGuidance.so"))?;
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(TaskError::io(dir.join("modelDescription.xml")))?;
    let guid = attribute(&xml, "guid")?;
    let vr = |name: &str| value_reference(&xml, name);
    let outputs = [
        "x", "h", "V", "mach", "alpha", "beta", "q", "thrust", "mass",
    ]
    .into_iter()
    .map(vr)
    .collect::<Result<Vec<u32>, _>>()?;
    let out = root().join("results").join("fmu");
    std::fs::create_dir_all(&out).map_err(TaskError::io(&out))?;
    println!(
        "the paper's example through {} (H = 1 ms), against the CLI's results/:",
        fmu.display()
    );
    let ok = fmi_export::fmi2::types::fmi2Status::fmi2OK;
    for thrust in [23_000.0, 50_000.0, 100_000.0] {
        let inst = unit
            .instantiate(
                "example",
                &guid,
                Some(&fmi2_import::file_uri(&dir.join("resources"))),
                false,
            )
            .map_err(|m| TaskError::Fmi {
                call: "fmi2Instantiate".into(),
                why: format!("{m:?}"),
            })?;
        inst.set_real(&[vr("T0")?], &[thrust]);
        let st = inst.initialize(0.0, Some(25.0));
        if st != ok {
            return Err(TaskError::Fmi {
                call: "the initialization".into(),
                why: format!("{st:?} {:?}", inst.messages()),
            });
        }
        let mut csv = String::from("t,x,h,V,mach,alpha,beta,q,thrust,mass\n");
        let mut rows = Vec::new();
        for k in 0..=25_000u32 {
            let t = k as f64 * 1e-3;
            if k > 0 {
                let st = inst.do_step((k - 1) as f64 * 1e-3, 1e-3);
                if st != ok {
                    return Err(TaskError::Fmi {
                        call: format!("fmi2DoStep at {t}"),
                        why: format!("{st:?} {:?}", inst.messages()),
                    });
                }
            }
            let v = inst.get_real(&outputs).map_err(|s| TaskError::Fmi {
                call: "fmi2GetReal".into(),
                why: format!("{s:?}"),
            })?;
            let cells: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
            csv.push_str(&format!("{t:?},{}\n", cells.join(",")));
            rows.push(v);
        }
        let name = format!("T{thrust:.0}.csv");
        std::fs::write(out.join(&name), csv).map_err(TaskError::io(out.join(&name)))?;
        // alpha, beta, V against the CLI at the same times.
        let cli_path = root().join("results").join(&name);
        let cli = std::fs::read_to_string(&cli_path).map_err(TaskError::io(&cli_path))?;
        let mut worst = [0.0f64; 3];
        for (line, v) in cli.lines().skip(1).zip(&rows) {
            let c: Vec<f64> = line
                .split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect();
            for (i, (a, b)) in [(c[5], v[4]), (c[6], v[5]), (c[3], v[2])]
                .into_iter()
                .enumerate()
            {
                worst[i] = worst[i].max((a - b).abs());
            }
        }
        let last = rows.last().expect("rows");
        println!(
            "  T0 = {thrust:>6.0} N: final beta {:.6} deg, V {:.3} m/s; max |FMU - CLI|: alpha {:.1e} rad, beta {:.1e} rad, V {:.1e} m/s -> results/fmu/{name}",
            last[5].to_degrees(),
            last[2],
            worst[0],
            worst[1],
            worst[2]
        );
    }
    Ok(())
}

/// The commit before `beta_hold` existed (its unit took one solver pass a
/// step): `benches/step.rs` measures today's step against it. Keep in step
/// with the bench's `BASE`.
const BENCH_BASE: &str = "6f95302";

/// Builds the unit of [`BENCH_BASE`] in its own worktree,
/// `target/bench-base` (its cdylib in `target/bench-base/target/release`,
/// its GUID in its committed `modelDescription/`).
pub fn bench_base() -> Result<(), TaskError> {
    let tree = target_dir().join("bench-base");
    let mut git = std::process::Command::new("git");
    if tree.join(".git").exists() {
        git.arg("-C")
            .arg(&tree)
            .args(["checkout", "--quiet", "--detach", BENCH_BASE]);
    } else {
        git.args(["worktree", "add", "--detach"])
            .arg(&tree)
            .arg(BENCH_BASE);
    }
    crate::workspace::run(git, "git worktree of the bench's base")?;
    let mut build = std::process::Command::new(std::env::var("CARGO").unwrap_or("cargo".into()));
    build
        .args([
            "build",
            "--quiet",
            "--release",
            "--package",
            "rocket-guidance-fmu",
        ])
        .env("CARGO_TARGET_DIR", tree.join("target"));
    crate::workspace::run_in(build, &tree, "the bench's base unit")
}
