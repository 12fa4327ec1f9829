//! `docs/variables.md`: every variable of RocketGuidance and RocketPlant, as
//! the two versions' `modelDescription.xml` declare them. The tables are read
//! from the committed descriptions (`modelDescription/*.xml`,
//! `modelDescription/fmi3/*.xml`), which the units' own tests keep equal to
//! what the layers write from the units' variable tables (and so from the
//! parameter registry): the page says what an importer sees, the 2.0 and 3.0
//! type names, 3.0's `time`, its structural parameter and its arrays.
//! `cargo xtask docs` rewrites the page; a test fails when the committed one
//! differs. (Read from the files rather than from the units' crates: linking
//! two units, each exporting the FMI symbols, into one binary is a
//! duplicate-symbol error as soon as the linker keeps both.)

use crate::error::TaskError;
use pulldown_cmark::{Event as Md, Options, Parser, Tag, TagEnd};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// One `<ModelVariables>` entry, by its attributes.
#[derive(Debug, Default, Clone)]
pub(crate) struct Var {
    tag: String,
    attrs: BTreeMap<String, String>,
    /// The `<Dimension>` of an array: the value reference of its length.
    dimension: Option<String>,
    /// A String's `<Start value=...>`.
    string_start: Option<String>,
}

impl Var {
    pub(crate) fn get(&self, key: &str) -> &str {
        self.attrs.get(key).map(String::as_str).unwrap_or("")
    }
}

/// An element's attributes, unescaped, by name.
fn attributes(e: &BytesStart) -> Result<BTreeMap<String, String>, TaskError> {
    let mut attrs = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| TaskError::description("modelDescription.xml", e.to_string()))?;
        let v = a
            .unescape_value()
            .map_err(|e| TaskError::description("modelDescription.xml", e.to_string()))?;
        attrs.insert(
            String::from_utf8_lossy(a.key.as_ref()).into_owned(),
            v.into_owned(),
        );
    }
    Ok(attrs)
}

/// The variables of a modelDescription, in their order.
pub(crate) fn variables(xml: &str) -> Result<Vec<Var>, TaskError> {
    let mut r = Reader::from_str(xml);
    let (mut inside, mut out, mut open) = (false, Vec::new(), None::<Var>);
    loop {
        match r
            .read_event()
            .map_err(|e| TaskError::description("modelDescription.xml", e.to_string()))?
        {
            Event::Start(e) | Event::Empty(e) if inside => {
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                let attrs = attributes(&e)?;
                match (tag.as_str(), open.as_mut()) {
                    ("Dimension", Some(v)) => v.dimension = attrs.get("valueReference").cloned(),
                    ("Start", Some(v)) => v.string_start = attrs.get("value").cloned(),
                    // 2.0: <ScalarVariable ...><Real .../></ScalarVariable>.
                    (_, Some(v)) if v.tag == "ScalarVariable" => {
                        v.tag = tag;
                        v.attrs.extend(attrs);
                    }
                    _ => {
                        if let Some(v) = open.take() {
                            out.push(v);
                        }
                        open = Some(Var {
                            tag,
                            attrs,
                            ..Var::default()
                        });
                    }
                }
            }
            Event::Start(e) if e.name().as_ref() == b"ModelVariables" => inside = true,
            Event::End(e) if e.name().as_ref() == b"ModelVariables" => {
                out.extend(open.take());
                return Ok(out);
            }
            Event::Eof => {
                return Err(TaskError::description(
                    "modelDescription.xml",
                    "no </ModelVariables>",
                ));
            }
            _ => {}
        }
    }
}

/// What a unit's section needs besides the variables, from its 3.0
/// description: its name and description, the output-derivative order and
/// the enumeration types with their items (name, value, description).
#[derive(Debug, Default)]
struct Head {
    id: String,
    description: String,
    max_order: String,
    enums: Vec<(String, Vec<[String; 3]>)>,
}

fn head(xml: &str) -> Result<Head, TaskError> {
    let mut r = Reader::from_str(xml);
    let mut h = Head::default();
    loop {
        let e = match r
            .read_event()
            .map_err(|e| TaskError::description("modelDescription.xml", e.to_string()))?
        {
            Event::Start(e) | Event::Empty(e) => e,
            Event::Eof => return Ok(h),
            _ => continue,
        };
        let mut attr = attributes(&e)?;
        let mut get = |k: &str| attr.remove(k).unwrap_or_default();
        match e.name().as_ref() {
            b"fmiModelDescription" => h.description = get("description"),
            b"CoSimulation" => {
                h.id = get("modelIdentifier");
                h.max_order = get("maxOutputDerivativeOrder");
            }
            b"EnumerationType" => h.enums.push((get("name"), Vec::new())),
            b"Item" => {
                let item = [get("name"), get("value"), get("description")];
                h.enums
                    .last_mut()
                    .ok_or_else(|| {
                        TaskError::description(
                            "modelDescription.xml",
                            "an Item outside an EnumerationType",
                        )
                    })?
                    .1
                    .push(item);
            }
            _ => {}
        }
    }
}

/// A Markdown table cell: no `|`, no line break.
fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// When an importer may set the variable, from its causality and
/// variability (and the 3.0 flags).
fn when(v: &Var) -> &'static str {
    match (v.get("causality"), v.get("variability")) {
        ("structuralParameter", _) => "configuration mode (3.0)",
        ("parameter", _) => "before initialization ends",
        ("input", _) if v.get("intermediateUpdate") == "true" => {
            "each communication point; in an intermediate update (3.0)"
        }
        ("input", _) => "each communication point",
        // Outputs and 3.0's `time`.
        _ => "read only",
    }
}

/// The first variable of `a` that `b` has no variable of the same name for.
fn only_in_first<'a>(a: &'a [Var], b: &[Var]) -> Option<&'a str> {
    a.iter()
        .map(|v| v.get("name"))
        .find(|n| !b.iter().any(|w| w.get("name") == *n))
}

/// One unit's section: a table of both versions' variables, then the
/// enumerations.
fn section(xml2: &str, xml3: &str) -> Result<String, TaskError> {
    let v2 = variables(xml2)?;
    let v3 = variables(xml3)?;
    let info = head(xml3)?;
    let tag2: BTreeMap<&str, &str> = v2.iter().map(|v| (v.get("name"), v.tag.as_str())).collect();
    // Every 2.0 variable is a 3.0 one (3.0 adds `time`, the structural
    // parameter and the arrays): the table's rows are the 3.0 ones.
    if let Some(name) = only_in_first(&v2, &v3) {
        return Err(TaskError::description(
            info.id.clone(),
            format!("{name} is in the 2.0 description only"),
        ));
    }
    let names: BTreeMap<&str, &str> = v3
        .iter()
        .map(|v| (v.get("valueReference"), v.get("name")))
        .collect();
    let id = &info.id;
    let mut s = format!(
        "## {id}\n\n{}\n\n| name | vr | FMI 2.0 | FMI 3.0 | causality | variability | set | unit (display) | start | min | max | description |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        cell(&info.description)
    );
    for v in &v3 {
        let name = v.get("name");
        let ty3 = match (&v.dimension, v.get("declaredType")) {
            (Some(d), _) => format!("{}[{}]", v.tag, names.get(d.as_str()).unwrap_or(&"?")),
            (None, "") => v.tag.clone(),
            (None, t) => format!("{} ({t})", v.tag),
        };
        let ty2 = match tag2.get(name) {
            Some(t) if v.get("declaredType").is_empty() => t.to_string(),
            Some(t) => format!("{t} ({})", v.get("declaredType")),
            None => "—".into(),
        };
        let unit = match (v.get("unit"), v.get("displayUnit")) {
            (u, "") => u.to_string(),
            (u, d) => format!("{u} ({d})"),
        };
        let start = match (&v.dimension, &v.string_start) {
            (Some(_), _) => "the bundled aero.csv's column".to_string(),
            (None, Some(s)) if s.is_empty() => "\"\"".into(),
            (None, Some(s)) => format!("`{s}`"),
            (None, None) => {
                let item = info
                    .enums
                    .iter()
                    .find(|e| e.0 == v.get("declaredType"))
                    .and_then(|e| e.1.iter().find(|i| i[1] == v.get("start")));
                match item {
                    Some([n, ..]) => format!("{} (`{n}`)", v.get("start")),
                    None => v.get("start").to_string(),
                }
            }
        };
        // The description's own min and max (an open bound is the nearest
        // double inside it: 5e-324 for > 0).
        let bound = |b: &str| match b {
            "" => String::new(),
            "5e-324" => "5e-324 (> 0)".into(),
            b => b.to_string(),
        };
        s.push_str(&format!(
            "| `{name}` | {} | {ty2} | {ty3} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            v.get("valueReference"),
            v.get("causality"),
            v.get("variability"),
            when(v),
            cell(&unit),
            cell(&start),
            bound(v.get("min")),
            bound(v.get("max")),
            cell(v.get("description")),
        ));
    }
    if !info.enums.is_empty() {
        s.push_str("\nEnumerations (an Integer in 2.0, an Int64 in 3.0):\n\n");
        for (name, items) in &info.enums {
            let items: Vec<String> = items
                .iter()
                .map(|[n, v, d]| format!("{v} = `{n}` ({d})"))
                .collect();
            s.push_str(&format!("* `{name}`: {}\n", items.join("; ")));
        }
    }
    let derived: Vec<&str> = v3
        .iter()
        .filter(|v| v.get("causality") == "output")
        .map(|v| v.get("name"))
        .collect();
    s.push_str(&format!(
        "\nOutputs ({}): valid from the end of initialization. `maxOutputDerivativeOrder` = {}.\n",
        derived.len(),
        info.max_order
    ));
    Ok(s)
}

/// The units the page shows.
const UNITS: [&str; 2] = ["RocketGuidance", "RocketPlant"];

/// A unit's committed FMI 2.0 and FMI 3.0 descriptions.
pub(crate) fn descriptions(unit: &str) -> Result<[String; 2], TaskError> {
    let dir = crate::workspace::root().join("modelDescription");
    let read = |p: PathBuf| std::fs::read_to_string(&p).map_err(TaskError::io(&p));
    Ok([
        read(dir.join(format!("{unit}.xml")))?,
        read(dir.join("fmi3").join(format!("{unit}.xml")))?,
    ])
}

/// The whole page.
pub fn variables_page() -> Result<String, TaskError> {
    let mut page = String::from(
        "# The variables of the units\n\n\
         Generated by `cargo xtask docs` from the committed `modelDescription.xml` of each unit\n\
         and FMI version (`modelDescription/`), which the units' tests keep equal to what their\n\
         variable tables, and so the parameter registry (`core/src/params/`), generate; a test\n\
         (`xtask`, `docs_are_up_to_date`) fails when this page differs.\n\
         Do not edit it by hand. What the variables mean and how to connect them:\n\
         [the user's guide](guide.md).\n\n\
         Value references are stable and unique across all variables of a unit. \"set\" says when\n\
         an importer may set the variable: a fixed parameter until `fmi2ExitInitializationMode`\n\
         (`fmi3ExitInitializationMode`), an input at each communication point, `aero.n` in FMI\n\
         3.0's configuration mode. FMI 3.0 adds `time` (value reference 0), the structural\n\
         parameter `aero.n` and the aerodynamic table as arrays (`aero.*`); FMI 2.0 reads the\n\
         same table from `aeroTable`.\n\n\
         \"min\" and \"max\" are the descriptions' own attributes, inclusive, and exactly what\n\
         the units accept (a test, `fmu/system/tests/bounds.rs`): an open bound is the nearest\n\
         double inside it (5e-324 for a value that must be > 0; theta's 90 deg less one ulp). A\n\
         bound that is another parameter's value (t_tr <= t_a, m_f <= m0) is in the description's\n\
         words only, as are conditions such as servoRateLimit > 0 only with servoFrequency > 0.\n\n",
    );
    for unit in UNITS {
        let [xml2, xml3] = descriptions(unit)?;
        page.push_str(&section(&xml2, &xml3)?);
        page.push('\n');
    }
    Ok(page.trim_end().to_string() + "\n")
}

/// The example's β(t) figure (the CLI's `example` writes it), packaged as
/// `documentation/fig10_beta.png`.
pub const FIGURE: &str = "docs/fig10_beta.png";
/// The icon (`scripts/icon.py` draws it).
pub const ICON: &str = "assets/model.png";

/// A page of docs/ as HTML for the FMU's `documentation/` folder: links
/// to other pages of the repository, and to the page's own headings (which
/// the HTML does not name), are left as their text; links to other sites
/// are kept.
fn page_html(markdown: &str) -> String {
    let mut skip = Vec::new();
    let events = Parser::new_ext(markdown, Options::ENABLE_TABLES).filter(|e| match e {
        Md::Start(Tag::Link { dest_url, .. }) => {
            let local = !dest_url.contains("://");
            skip.push(local);
            !local
        }
        Md::End(TagEnd::Link) => !skip.pop().unwrap_or(false),
        _ => true,
    });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    html
}

/// A unit's `documentation/index.html`: what the binary says of itself
/// (its description, method and variables, from the same tables), then the
/// example's β(t) and the user's guide (docs/guide.md).
pub fn documentation(id: &str, from_binary: &str) -> Result<String, TaskError> {
    if id == "NullUnit" {
        return Ok(from_binary.to_string());
    }
    let path = crate::workspace::root().join("docs").join("guide.md");
    let guide = std::fs::read_to_string(&path).map_err(TaskError::io(&path))?;
    let end = from_binary
        .rfind("</body>")
        .ok_or_else(|| TaskError::description(id, "the binary's documentation has no </body>"))?;
    Ok(format!(
        "{}<h2>The example's command law</h2>\n<p><img src=\"fig10_beta.png\" alt=\"beta(t) of the paper's example for three thrusts\" style=\"max-width:100%\"></p>\n{}{}",
        &from_binary[..end],
        page_html(&guide),
        &from_binary[end..]
    ))
}

/// `docs/variables.md`.
pub fn variables_path() -> PathBuf {
    crate::workspace::root().join("docs").join("variables.md")
}

/// Writes `docs/variables.md`.
pub fn write() -> Result<Vec<PathBuf>, TaskError> {
    write_to(variables_path())
}

/// Writes the variables page to `path`.
fn write_to(path: PathBuf) -> Result<Vec<PathBuf>, TaskError> {
    std::fs::write(&path, variables_page()?).map_err(TaskError::io(&path))?;
    Ok(vec![path])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn docs_are_up_to_date() {
        let committed = std::fs::read_to_string(variables_path()).unwrap_or_default();
        assert!(
            committed == variables_page().unwrap(),
            "docs/variables.md is out of date: run `cargo xtask docs` and commit it"
        );
    }

    #[test]
    fn every_variable_of_both_versions_has_a_row() {
        let page = variables_page().unwrap();
        for unit in UNITS {
            for xml in descriptions(unit).unwrap() {
                for v in variables(&xml).unwrap() {
                    let row = format!("| `{}` | {} |", v.get("name"), v.get("valueReference"));
                    assert!(page.contains(&row), "{unit}: no row {row}");
                }
            }
        }
        // Variables the registry has and the page must show with their type
        // in each version.
        assert!(page.contains("| `T0` | 7 | Real | Float64 |"), "{page}");
        assert!(page.contains("| `time` | 0 | — | Float64 |"));
        assert!(page.contains("| `aero.n` | 300 | — | UInt64 |"));
        assert!(page.contains("Float64[aero.n]"));
        assert!(page.contains(
            "| `atmosphere` | 101 | Enumeration (Atmosphere) | Enumeration (Atmosphere) |"
        ));
    }

    #[test]
    fn the_documentation_keeps_the_guide_and_drops_its_outside_links() {
        let html = page_html(
            "# A\n\nsee [the tables](variables.md), [below](#a), [fmpy](https://fmpy.org)\n\n| x | y |\n|---|---|\n| 1 | 2 |\n",
        );
        assert!(html.contains("see the tables, below, <a href"), "{html}");
        assert!(html.contains("<a href=\"https://fmpy.org\">fmpy</a>"));
        assert!(html.contains("<table>"));
        let page = documentation("RocketGuidance", "<html><body><h1>R</h1></body></html>").unwrap();
        assert!(page.starts_with("<html><body><h1>R</h1>") && page.ends_with("</body></html>"));
        assert!(page.contains("fig10_beta.png") && page.contains("Connecting the two units"));
        assert!(documentation("RocketGuidance", "no body").is_err());
    }

    #[test]
    fn a_variable_missing_from_the_3_0_description_is_found() {
        let v = |n: &str| Var {
            attrs: [("name".to_string(), n.to_string())].into(),
            ..Var::default()
        };
        assert_eq!(
            only_in_first(&[v("a"), v("b")], &[v("b"), v("a"), v("c")]),
            None
        );
        assert_eq!(only_in_first(&[v("a"), v("b")], &[v("a")]), Some("b"));
    }

    #[test]
    fn the_page_is_written_where_asked() {
        let path = std::env::temp_dir().join(format!("variables-{}.md", std::process::id()));
        assert_eq!(write_to(path.clone()).unwrap(), vec![path.clone()]);
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            variables_page().unwrap()
        );
        std::fs::remove_file(path).unwrap();
        assert!(write_to(PathBuf::from("/nonexistent-dir/x.md")).is_err());
    }

    #[test]
    fn the_head_has_the_name_the_order_and_the_enumerations() {
        let h = head(r#"<fmiModelDescription description="d"><CoSimulation modelIdentifier="U" maxOutputDerivativeOrder="2"/>
            <TypeDefinitions><EnumerationType name="E"><Item name="a" value="1" description="A"/>
            <Item name="b" value="2" description="B"/></EnumerationType></TypeDefinitions></fmiModelDescription>"#).unwrap();
        assert_eq!(
            (h.id.as_str(), h.description.as_str(), h.max_order.as_str()),
            ("U", "d", "2")
        );
        assert_eq!(h.enums.len(), 1);
        assert_eq!(h.enums[0].0, "E");
        assert_eq!(h.enums[0].1[1], ["b".to_string(), "2".into(), "B".into()]);
        assert!(head("<Item name=\"x\"/>").is_err());
    }

    #[test]
    fn the_reader_sees_attributes_dimensions_and_string_starts() {
        let xml = r#"<fmiModelDescription><ModelVariables>
            <Float64 name="a" valueReference="1" start="2.5"/>
            <String name="s" valueReference="2"><Start value="x.csv"/></String>
            <Float64 name="arr" valueReference="3"><Dimension valueReference="4"/></Float64>
            <ScalarVariable name="b" valueReference="5"><Real unit="m"/></ScalarVariable>
            </ModelVariables></fmiModelDescription>"#;
        let v = variables(xml).unwrap();
        assert_eq!(v.len(), 4);
        assert_eq!(
            (v[3].tag.as_str(), v[3].get("name"), v[3].get("unit")),
            ("Real", "b", "m")
        );
        assert_eq!((v[0].tag.as_str(), v[0].get("start")), ("Float64", "2.5"));
        assert_eq!(v[1].string_start.as_deref(), Some("x.csv"));
        assert_eq!(v[2].dimension.as_deref(), Some("4"));
        assert!(variables("<ModelVariables>").is_err());
    }
}
