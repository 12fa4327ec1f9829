//! The parts of `modelDescription.xml` that FMI 2.0 and 3.0 write alike:
//! `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`. Each
//! layer writes the rest (its root, its capability flags, its variables and
//! model structure) and calls these in the schema's order.

use crate::description::ModelInfo;
use quick_xml::Writer;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use std::io::{Result, Write};

/// `<UnitDefinitions>`: each unit's SI base exponents and display unit
/// (nothing if the unit declares none).
pub fn units<W: Write>(w: &mut Writer<W>, info: &ModelInfo) -> Result<()> {
    if info.units.is_empty() {
        return Ok(());
    }
    w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
    for u in info.units {
        let mut e = BytesStart::new("Unit");
        e.push_attribute(("name", u.name));
        w.write_event(Event::Start(e))?;
        let mut b = BytesStart::new("BaseUnit");
        for (name, exp) in ["kg", "m", "s", "rad"].iter().zip(u.base) {
            if exp != 0 {
                b.push_attribute((*name, exp.to_string().as_str()));
            }
        }
        w.write_event(Event::Empty(b))?;
        if let Some((name, factor)) = u.display {
            let mut d = BytesStart::new("DisplayUnit");
            d.push_attribute(("name", name));
            d.push_attribute(("factor", format!("{factor:?}").as_str()));
            w.write_event(Event::Empty(d))?;
        }
        w.write_event(Event::End(BytesEnd::new("Unit")))?;
    }
    w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))
}

/// `<LogCategories>` and `<DefaultExperiment>`, which follow the type
/// definitions in both versions.
pub fn categories_and_experiment<W: Write>(w: &mut Writer<W>, info: &ModelInfo) -> Result<()> {
    w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
    for (name, desc) in info.log_categories {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", *name));
        c.push_attribute(("description", *desc));
        w.write_event(Event::Empty(c))?;
    }
    w.write_event(Event::End(BytesEnd::new("LogCategories")))?;
    let (start, stop, step) = info.default_experiment;
    let mut de = BytesStart::new("DefaultExperiment");
    de.push_attribute(("startTime", format!("{start:?}").trim_end_matches(".0")));
    de.push_attribute(("stopTime", format!("{stop:?}").trim_end_matches(".0")));
    de.push_attribute(("stepSize", format!("{step:?}").as_str()));
    w.write_event(Event::Empty(de))
}
