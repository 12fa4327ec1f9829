"""One cross-check case through ecos (ecospy), printed as CSV on stdout:
time and the case's outputs every 10th 1-ms step, 0 to 25 s. Run in a process
of its own by compatibility.py, with the tbb package's library on
LD_LIBRARY_PATH (ecospy's library links libtbb.so.12 without depending on
the package that has it), which the loader reads only at a process's start.

    LD_LIBRARY_PATH=fmu-test/.venv/lib fmu-test/.venv/bin/python fmu-test/run_ecos.py CASE.fmu NAME...
"""
import sys

from ecospy import EcosSimulation, EcosSimulationStructure


def main(fmu, names):
    with EcosSimulationStructure() as ss:
        ss.add_model("case", fmu)
        with EcosSimulation(structure=ss, step_size=1e-3) as sim:
            sim.init()
            print(",".join(["time", *names]))
            for k in range(25001):
                if k:
                    sim.step()
                if k % 10 == 0:
                    # ecos sums the steps: its clock is k H to rounding; the
                    # reference's time is k H.
                    values = [k * 1e-3] + [sim.get_real(f"case::{n}") for n in names]
                    print(",".join(repr(v) for v in values))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
