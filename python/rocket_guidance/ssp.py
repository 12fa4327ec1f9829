"""FMUs and systems for other tools: ``parameterize_fmu`` (a copy of an FMU
whose start values are given ones, for importers that cannot set some
variables) and ``write_ssp`` (the closed loop as an SSP 1.0 package)."""
import os
import shutil
import tempfile
import zipfile
from pathlib import Path
from xml.etree import ElementTree
from xml.sax.saxutils import quoteattr

from .errors import ParameterError

START_VALUES = "resources/startValues.txt"
_TYPES2 = ("Real", "Integer", "Enumeration", "String", "Boolean")
_TYPES3 = {"Float64": "Real", "Int32": "Integer", "Int64": "Integer", "Enumeration": "Enumeration",
           "String": "String", "Boolean": "Boolean"}


def _description(fmu):
    """The model identifier and {name: (causality, type, declared type)} of
    an FMU's variables, and {enumeration type: {item: value}}."""
    with zipfile.ZipFile(fmu) as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    version = root.get("fmiVersion", "")
    cs = root.find("CoSimulation")
    if cs is None:
        raise ValueError(f"{fmu}: not a Co-Simulation FMU")
    variables, enums = {}, {}
    if version.startswith("2."):
        for st in root.iterfind("TypeDefinitions/SimpleType"):
            e = st.find("Enumeration")
            if e is not None:
                enums[st.get("name")] = {i.get("name"): int(i.get("value")) for i in e.iterfind("Item")}
        for sv in root.iterfind("ModelVariables/ScalarVariable"):
            t = next(c for c in sv if c.tag in _TYPES2)
            variables[sv.get("name")] = (sv.get("causality", "local"), t.tag, t.get("declaredType"))
    else:
        for et in root.iterfind("TypeDefinitions/EnumerationType"):
            enums[et.get("name")] = {i.get("name"): int(i.get("value")) for i in et.iterfind("Item")}
        for v in root.find("ModelVariables"):
            if v.tag in _TYPES3 and v.find("Dimension") is None:
                variables[v.get("name")] = (v.get("causality", "local"), _TYPES3[v.tag], v.get("declaredType"))
    return cs.get("modelIdentifier"), version, variables, enums


def _start_value(unit, name, value, variables, enums, resources):
    """A start value as startValues.txt writes it; a file given to a String
    parameter is copied into the FMU (``resources`` collects them)."""
    if name not in variables:
        raise ParameterError(name, f"{unit} has no variable '{name}'")
    causality, kind, declared = variables[name]
    if causality != "parameter":
        raise ParameterError(name, f"'{name}' is an {causality} of {unit}, not a parameter: an FMU's start "
                                   "values file sets parameters only (connect or set inputs in the tool)")
    if kind == "Real":
        try:
            return repr(float(value))
        except (TypeError, ValueError):
            raise ParameterError(name, f"{unit}: {name} = {value!r}: expected a number") from None
    if kind in ("Integer", "Enumeration"):
        items = enums.get(declared, {})
        if isinstance(value, str) and value in items:
            return str(items[value])
        if isinstance(value, bool) or not isinstance(value, int) or (items and value not in items.values()):
            expected = f"one of {', '.join(items)}" if items else "a whole number"
            raise ParameterError(name, f"{unit}: {name} = {value!r}: expected {expected}")
        return str(value)
    if kind == "String":
        text = os.fspath(value)
        if text and os.path.isfile(text):
            # The file goes inside the copy: resources/files/NAME.
            target = f"files/{Path(text).name}"
            if target in resources and Path(resources[target]).resolve() != Path(text).resolve():
                raise ParameterError(name, f"{unit}: two different files named {Path(text).name}")
            resources[target] = text
            return target
        if text and Path(text).is_absolute():
            raise ParameterError(name, f"{unit}: {name} = {text!r}: no such file")
        return text  # empty, or a file of the FMU's resources/ (aero.csv)
    raise ParameterError(name, f"{unit}: {name} is a {kind}: it cannot be set")


def parameterize_fmu(name_or_path, dst, *, fmi_version="2.0", **start_values):
    """A copy of an FMU whose start values are ``start_values``, named as
    its variables, for importers that cannot set some of them (libcosim and
    ecos read no Enumeration: ``parameterize_fmu("RocketGuidance", "g.fmu",
    stateSource="measured", lineFeedback="on")``).

    ``name_or_path``: ``RocketGuidance`` or ``RocketPlant`` (the package's,
    FMI ``fmi_version``) or an FMU file. The values go into the copy's
    ``resources/startValues.txt``, which the units read when instantiated
    (before anything the importer sets, which still wins); an FMU that had
    one keeps its other lines. A file given to a String parameter (a table)
    is copied into the FMU, so that the copy travels alone. Enumerations
    take an item's name or its value. Raises ParameterError naming a
    variable the unit does not have or that is not a parameter. Returns the
    copy's path."""
    from . import _UNITS, fmu_path
    src = fmu_path(name_or_path, fmi_version) if name_or_path in _UNITS else os.fspath(name_or_path)
    unit, _, variables, enums = _description(src)
    files = {}
    lines = {}
    with zipfile.ZipFile(src) as z:
        if START_VALUES in z.namelist():
            for line in z.read(START_VALUES).decode().splitlines():
                if "=" in line and not line.lstrip().startswith("#"):
                    k, v = line.split("=", 1)
                    lines[k.strip()] = v.strip()
    for name, value in start_values.items():
        lines[name] = _start_value(unit, name, value, variables, enums, files)
    dst = Path(dst)
    dst.parent.mkdir(parents=True, exist_ok=True)
    text = "# Start values written by rocket_guidance.parameterize_fmu (name = value, SI units, rad)\n"
    text += "".join(f"{k} = {v}\n" for k, v in lines.items())
    tmp = dst.with_name(dst.name + ".part")
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zout:
        skip = {START_VALUES, *(f"resources/{t}" for t in files)}
        for item in zin.infolist():
            if item.filename not in skip:
                zout.writestr(item, zin.read(item.filename))
        zout.writestr(START_VALUES, text)
        for target, source in files.items():
            zout.write(source, f"resources/{target}")
    os.replace(tmp, dst)
    return str(dst)


SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="RocketLoop" generationTool="rocket_guidance {version}">
  <ssd:System name="RocketLoop" description={description}>
    <ssd:Elements>
{components}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{t_final!r}"/>
</ssd:SystemStructureDescription>
"""

COMPONENT = """      <ssd:Component name="{name}" source="resources/{file}" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
{connectors}        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="{name}">
          <ssv:Parameters>
{parameters}          </ssv:Parameters>
        </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
"""

#: The loop's signals: (from unit, output, to unit, input); the first is the command.
WIRES = [("plant", "x", "guidance", "x_in"), ("plant", "V", "guidance", "V_in"),
         ("plant", "deviation", "guidance", "deviation_in"), ("plant", "gamma", "guidance", "gamma_in")]


def write_ssp(path, *, H=0.01, t_final=25.0, connect="beta_hold", state_source="measured", line_feedback=True,
              plant=None, fmi_version="2.0", **guidance):
    """The closed loop of ``closed_loop``, with the same keywords and
    defaults, as an SSP 1.0 package for FMI tools (fmpy's SSP master,
    libcosim, OMSimulator, ecos): ``SystemStructure.ssd`` at its root and
    the two units under ``resources/``, each a ``parameterize_fmu`` copy
    carrying its start values (so that importers that ignore Enumerations
    or String parameters still get ``stateSource``, ``lineFeedback`` and
    the tables). The connections: the guidance's ``connect`` to the plant's
    ``beta``; the plant's ``x``, ``V``, ``deviation``, ``gamma`` to the
    guidance's ``x_in``, ``V_in``, ``deviation_in``, ``gamma_in``. The
    Real and Integer parameters are also ParameterBindings, and each input's
    start value is the value its connection gives at t = 0 (a tool that
    steps before it connects starts from them). The step H is the tools'
    to set (SSP 1.0 has no step size; the system's description says it).
    The parameters are checked by a zero-length run of ``closed_loop``
    first. Returns ``path``."""
    from . import __version__, closed_loop, _refuse_renamed
    _refuse_renamed("write_ssp", [*guidance, *(plant or {})])
    plant = dict(plant or {})
    first = closed_loop(H=H, t_final=H, connect=connect, state_source=state_source, line_feedback=line_feedback,
                        plant=plant, progress=False, **guidance)
    from . import fmu_path
    g_vars = _description(fmu_path("RocketGuidance", fmi_version))[2]
    p_vars = _description(fmu_path("RocketPlant", fmi_version))[2]
    g_start = {"stateSource": state_source, "lineFeedback": "on" if line_feedback else "off", **guidance}
    shared = {k: v for k, v in guidance.items() if p_vars.get(k, ("",))[0] == "parameter"}
    p_start = {**shared, **plant}
    inputs = {("plant", "beta"): first["command"][0]}
    for (_, out, unit, name), value in zip(WIRES, (first["x"][0], first["V"][0], first["deviation"][0],
                                                    first["gamma"][0])):
        inputs[(unit, name)] = value

    def parameters(unit, start, variables):
        rows = []
        for k, v in start.items():
            kind = variables[k][1]
            if kind == "Real":
                rows.append(f'<ssv:Parameter name={quoteattr(k)}><ssv:Real value="{float(v)!r}"/></ssv:Parameter>')
            elif kind == "Integer":
                rows.append(f'<ssv:Parameter name={quoteattr(k)}><ssv:Integer value="{int(v)}"/></ssv:Parameter>')
        for (u, k), v in inputs.items():
            if u == unit:
                rows.append(f'<ssv:Parameter name={quoteattr(k)}><ssv:Real value="{float(v)!r}"/></ssv:Parameter>')
        return "".join(f"            {r}\n" for r in rows)

    def connector(name, kind):
        return f'          <ssd:Connector name={quoteattr(name)} kind="{kind}"><ssc:Real/></ssd:Connector>\n'

    g_connectors = connector(connect, "output") + "".join(connector(i, "input") for _, _, _, i in WIRES)
    p_connectors = connector("beta", "input") + "".join(connector(o, "output") for _, o, _, _ in WIRES)
    components = (COMPONENT.format(name="guidance", file="RocketGuidance.fmu", connectors=g_connectors,
                                   parameters=parameters("guidance", g_start, g_vars))
                  + COMPONENT.format(name="plant", file="RocketPlant.fmu", connectors=p_connectors,
                                     parameters=parameters("plant", p_start, p_vars)))
    connections = f'      <ssd:Connection startElement="guidance" startConnector={quoteattr(connect)} ' \
                  f'endElement="plant" endConnector="beta"/>\n'
    connections += "".join(f'      <ssd:Connection startElement="{a}" startConnector="{o}" endElement="{b}" '
                           f'endConnector="{i}"/>\n' for a, o, b, i in WIRES)
    description = (f"RocketGuidance ({connect}, stateSource {state_source}, lineFeedback "
                   f"{'on' if line_feedback else 'off'}) flying RocketPlant; communication step H = {H!r} s")
    ssd = SSD.format(version=__version__, description=quoteattr(description), components=components,
                     connections=connections, t_final=float(t_final))
    path = Path(path)
    with tempfile.TemporaryDirectory() as d:
        g = parameterize_fmu("RocketGuidance", Path(d) / "RocketGuidance.fmu", fmi_version=fmi_version, **g_start)
        p = parameterize_fmu("RocketPlant", Path(d) / "RocketPlant.fmu", fmi_version=fmi_version, **p_start)
        tmp = path.with_name(path.name + ".part")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("SystemStructure.ssd", ssd)
            z.write(g, "resources/RocketGuidance.fmu")
            z.write(p, "resources/RocketPlant.fmu")
        shutil.move(tmp, path)
    return str(path)
