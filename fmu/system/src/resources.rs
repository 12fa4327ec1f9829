//! The bundled tables as a folder, for the units' relative table names
//! (their defaults, `aero.csv` and `mass.csv`, name files of the FMUs'
//! `resources/`).

use std::io;
use std::path::PathBuf;
use std::sync::OnceLock;

/// A folder holding the bundled tables (the files the FMUs carry in
/// `resources/`), written once per process under the system's temporary
/// folder: `rocket-guidance-VERSION-tables-UID` by the tables' content,
/// each file written to a temporary name and renamed, so that concurrent
/// processes share it safely. A file that is there with other content is
/// written again.
pub fn bundled_resources() -> io::Result<PathBuf> {
    static DIR: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    DIR.get_or_init(|| write_in(&std::env::temp_dir()).map_err(|e| e.to_string()))
        .clone()
        .map_err(io::Error::other)
}

/// Writes the folder under `root`.
fn write_in(root: &std::path::Path) -> io::Result<PathBuf> {
    let tables = rocket_plant_unit::bundled_tables();
    // FNV-1a of the contents: another version's tables get another folder.
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for (name, text) in &tables {
        for b in name.bytes().chain(text.bytes()) {
            hash = (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
    let dir = root.join(format!(
        "rocket-guidance-{}-tables-{hash:016x}",
        env!("CARGO_PKG_VERSION")
    ));
    std::fs::create_dir_all(&dir)?;
    for (name, text) in tables {
        let file = dir.join(name);
        if std::fs::read_to_string(&file).is_ok_and(|t| t == text) {
            continue;
        }
        let part = dir.join(format!(".{name}.{}", std::process::id()));
        std::fs::write(&part, text)?;
        std::fs::rename(&part, &file)?;
    }
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bundled file that is there with other content (a partial write, an
    /// edit) is written again; the others are kept. (In a folder of its own:
    /// the other tests read the shared one meanwhile.)
    #[test]
    fn a_changed_file_is_written_again() {
        let root = std::env::temp_dir().join(format!("rocket-system-{}", std::process::id()));
        let dir = write_in(&root).unwrap();
        let aero = dir.join("aero.csv");
        std::fs::write(&aero, "mach,CD0\n").unwrap();
        assert_eq!(write_in(&root).unwrap(), dir);
        let (name, text) = rocket_plant_unit::bundled_tables()
            .into_iter()
            .find(|(n, _)| *n == "aero.csv")
            .unwrap();
        assert_eq!(name, "aero.csv");
        assert_eq!(std::fs::read_to_string(&aero).unwrap(), text);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
