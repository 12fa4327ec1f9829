"""The compatibility checker can fail: a result off by more than its
tolerance, or short of points, is not passed; the case FMUs of both versions
carry their thrust."""
import numpy as np
from fmpy import read_model_description

import compatibility
import cross_check
import rocketsim


def fake(n=2501):
    t = np.arange(n) * 1e-2
    return {"time": t, **{name: np.sin(t + i) + 2 for i, name in enumerate(compatibility.NAMES[1:])}}


def test_the_checker_sees_an_error_above_its_tolerance():
    ref = fake()
    assert max(compatibility.compare(ref, ref).values()) == 0.0
    off = {k: v.copy() for k, v in ref.items()}
    off["beta"][1234] += 5e-6 * np.ptp(ref["beta"])
    errs = compatibility.compare(off, ref)
    assert errs["beta"] > compatibility.TOLERANCE and errs["alpha"] == 0.0


def test_each_version_s_case_fmu_starts_at_its_thrust(tmp_path):
    for fmi, src in cross_check.SOURCE.items():
        dst = tmp_path / f"case{fmi}.fmu"
        cross_check.variant(src, dst, 77000.0)
        md = read_model_description(str(dst))
        assert md.fmiVersion == fmi
        assert next(v.start for v in md.modelVariables if v.name == "T0") in ("77000.0", 77000.0)
        u = rocketsim.Unit(dst, "case")                  # no start values given: the FMU's own
        u.initialize(1.0)
        assert u.get("thrust")[0] == 77000.0
        u.close()


def test_the_table_lists_every_platform_of_both_versions():
    rows = [("2.0", "linux64", "fmpy 1", "3 of 3 passed")]
    text = compatibility.table(rows)
    assert text.startswith(compatibility.BEGIN) and text.endswith(compatibility.END)
    page = compatibility.PAGE.read_text()
    for fmi, platforms in cross_check.PLATFORMS.items():
        for p in platforms:
            assert f"| {fmi} | `{p}` |" in page, (fmi, p)
