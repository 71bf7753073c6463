"""OpenMDAO components of lvmdo's disciplines and of the coupled analysis.

Each is an ``openmdao.api.ExplicitComponent`` whose inputs and outputs carry
OpenMDAO units; partials are by finite differences (the models are
tabulated, event-driven and integrated, so analytic derivatives do not
exist in closed form). A design that cannot exist raises OpenMDAO's
``AnalysisError``, which drivers record as a failed case.

- :class:`AtmosphereComp`: US 1976 at ``n`` altitudes.
- :class:`GravityComp`: J2 gravity at a geodetic point.
- :class:`ThermoComp`: chamber equilibrium and nozzle performance.
- :class:`PropulsionComp`: the hybrid motor sized and its stage weighed.
- :class:`CoupledComp`: the coupled Minotaur-I analysis of one design, the
  problem file's variables in, the optimizer's evaluation out.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Any, Dict, Iterator, List, Optional

import numpy as np
import openmdao.api as om

import lvmdo

__all__ = ["AtmosphereComp", "CoupledComp", "GravityComp", "PropulsionComp", "ThermoComp", "openmdao_units"]


def openmdao_units(unit: str) -> Optional[str]:
    """The OpenMDAO unit of a problem file's unit (``1``: dimensionless)."""
    return None if unit in ("1", "", "-") else unit


@contextmanager
def _as_openmdao_errors() -> Iterator[None]:
    """lvmdo's rejection of a point as OpenMDAO's AnalysisError, which
    drivers record as a failed case."""
    try:
        yield
    except (ValueError, lvmdo.AnalysisError) as e:
        raise om.AnalysisError(str(e)) from e


class AtmosphereComp(om.ExplicitComponent):
    """U.S. Standard Atmosphere 1976 at ``n`` geometric altitudes."""

    def initialize(self) -> None:
        self.options.declare("n", default=1, types=int, desc="number of altitudes")

    def setup(self) -> None:
        n = self.options["n"]
        self.add_input("altitude", val=np.zeros(n), units="m")
        self.add_output("temperature", val=np.zeros(n), units="K")
        self.add_output("pressure", val=np.zeros(n), units="Pa")
        self.add_output("density", val=np.zeros(n), units="kg/m**3")
        self.add_output("speed_of_sound", val=np.zeros(n), units="m/s")
        rows = np.arange(n)
        self.declare_partials("*", "altitude", rows=rows, cols=rows, method="fd")

    def compute(self, inputs: Any, outputs: Any) -> None:
        a = lvmdo.atmosphere(inputs["altitude"])
        outputs["temperature"] = a["temperature_k"]
        outputs["pressure"] = a["pressure_pa"]
        outputs["density"] = a["density_kg_m3"]
        outputs["speed_of_sound"] = a["speed_of_sound_m_s"]


class GravityComp(om.ExplicitComponent):
    """Gravitational acceleration (point mass + J2) at a geodetic point, in
    local north-east-down components."""

    def initialize(self) -> None:
        self.options.declare("point_mass", default=False, types=bool, desc="point mass alone (no J2)")

    def setup(self) -> None:
        self.add_input("latitude", val=34.58, units="deg")
        self.add_input("longitude", val=-120.63, units="deg")
        self.add_input("altitude", val=0.0, units="m")
        self.add_output("g_ned", val=np.zeros(3), units="m/s**2")
        self.add_output("g", val=0.0, units="m/s**2")
        self.declare_partials("*", "*", method="fd")

    def compute(self, inputs: Any, outputs: Any) -> None:
        g = lvmdo.gravity(
            inputs["latitude"][0], inputs["longitude"][0], inputs["altitude"][0], point_mass=self.options["point_mass"]
        )
        outputs["g_ned"] = g["ned_m_s2"]
        outputs["g"] = g["magnitude_m_s2"]


class ThermoComp(om.ExplicitComponent):
    """Chamber equilibrium and nozzle performance of a propellant pair
    (Gibbs minimization as NASA CEA), frozen or shifting expansion."""

    def initialize(self) -> None:
        self.options.declare("oxidizer", default="LOX", types=str)
        self.options.declare("fuel", default="HTPB", types=str)
        self.options.declare("shifting", default=False, types=bool)

    def setup(self) -> None:
        self.add_input("of", val=2.2, desc="oxidizer-to-fuel mass ratio")
        self.add_input("pc", val=3.0e6, units="Pa")
        self.add_input("eps", val=9.0, desc="nozzle area ratio")
        self.add_output("c_star", val=1500.0, units="m/s")
        self.add_output("isp_vac", val=300.0, units="s")
        self.add_output("t_chamber", val=3000.0, units="K")
        self.add_output("gamma", val=1.2)
        self.declare_partials("*", "*", method="fd")

    def compute(self, inputs: Any, outputs: Any) -> None:
        o = self.options
        with _as_openmdao_errors():
            t = lvmdo.thermo(
                o["oxidizer"], o["fuel"], float(inputs["of"][0]), float(inputs["pc"][0]), float(inputs["eps"][0]),
                o["shifting"],
            )
        outputs["c_star"] = t["c_star_m_s"]
        outputs["isp_vac"] = t["isp_vac_s"]
        outputs["t_chamber"] = t["t_chamber_k"]
        outputs["gamma"] = t["gamma"]


class PropulsionComp(om.ExplicitComponent):
    """The LOX hybrid motor sized from its design variables, its ballistics
    marched and its stage weighed by the structure discipline."""

    def initialize(self) -> None:
        self.options.declare("hardware", default=None, types=(str, type(None)), desc="hardware preset or file")
        self.options.declare("fuel", default=None, types=(str, type(None)))
        self.options.declare("feed", default=None, types=(str, type(None)))

    def setup(self) -> None:
        d = lvmdo.HybridDesign()
        self.add_input("t_burn", val=d.t_burn_s, units="s")
        self.add_input("p1", val=d.p1_pa, units="Pa")
        self.add_input("mixture_ratio", val=d.mixture_ratio)
        self.add_input("expansion_ratio", val=d.expansion_ratio)
        self.add_input("d_throat", val=d.d_throat_m, units="m")
        self.add_output("isp", val=250.0, units="s")
        self.add_output("thrust_avg", val=1.0e5, units="N")
        self.add_output("propellant_mass", val=1000.0, units="kg")
        self.add_output("inert_mass", val=500.0, units="kg")
        self.add_output("stage_mass", val=1500.0, units="kg")
        self.add_output("it_over_w0", val=200.0, units="s")
        self.add_output("stage_length", val=2.0, units="m")
        self.declare_partials("*", "*", method="fd")

    def compute(self, inputs: Any, outputs: Any) -> None:
        o = self.options
        with _as_openmdao_errors():
            design = lvmdo.HybridDesign(
                t_burn_s=float(inputs["t_burn"][0]),
                p1_pa=float(inputs["p1"][0]),
                mixture_ratio=float(inputs["mixture_ratio"][0]),
                expansion_ratio=float(inputs["expansion_ratio"][0]),
                d_throat_m=float(inputs["d_throat"][0]),
            )
            m = lvmdo.size_motor(design, hardware=o["hardware"], fuel=o["fuel"], feed=o["feed"])
        outputs["isp"] = m["isp_s"]
        outputs["thrust_avg"] = m["thrust_avg_n"]
        outputs["propellant_mass"] = m["propellant_mass_kg"]
        outputs["inert_mass"] = m["inert_mass_kg"]
        outputs["stage_mass"] = m["stage_mass_kg"]
        outputs["it_over_w0"] = m["it_over_w0_s"]
        outputs["stage_length"] = m["stage_length_m"]


#: The coupled analysis's outputs as CoupledComp declares them: output
#: name, column of ``evaluate_batch``, OpenMDAO unit.
COUPLED_OUTPUTS = [
    ("altitude", "out_altitude_m", "m"),
    ("velocity", "out_velocity_m_s", "m/s"),
    ("flight_path_angle", "out_flight_path_angle_deg", "deg"),
    ("inclination", "out_inclination_deg", "deg"),
    ("isp", "out_isp_s", "s"),
    ("it_over_w0", "out_it_over_w0_s", "s"),
    ("propellant_mass", "out_propellant_mass_kg", "kg"),
    ("stage_mass", "out_stage_mass_kg", "kg"),
    ("stage_length", "out_stage_length_m", "m"),
    ("thrust_avg", "out_thrust_avg_n", "N"),
    ("max_q", "out_max_q_pa", "Pa"),
]


class CoupledComp(om.ExplicitComponent):
    """The coupled Minotaur-I analysis of one design: the problem file's
    variables in (names and units as the file declares them; the article's
    problem by default), the optimizer's evaluation out: the outputs of
    :data:`COUPLED_OUTPUTS`, ``g`` (the problem's constraints, normalised:
    met when <= 0), ``objectives`` (raw, in the problem's order) and
    ``feasible`` (1 or 0). The evaluation is the optimizer's, bit for bit.

    Options: ``analysis``, a :class:`lvmdo.CoupledAnalysis` (default: the
    Minotaur-I ``catalog`` vehicle, 6-DOF, with the article's problem)."""

    def initialize(self) -> None:
        self.options.declare(
            "analysis", default=None, recordable=False, desc="lvmdo.CoupledAnalysis (default: minotaur_i())"
        )

    def setup(self) -> None:
        analysis = self.options["analysis"]
        if analysis is None:
            analysis = lvmdo.CoupledAnalysis.minotaur_i()
        self._analysis: lvmdo.CoupledAnalysis = analysis
        columns: List[str] = analysis.columns
        self._column: Dict[str, int] = {c: k for k, c in enumerate(columns)}
        self._g = [k for k, c in enumerate(columns) if c.startswith("g_")]
        self._obj = [k for k, c in enumerate(columns) if c.startswith("obj_")]
        for name, unit, (lower, upper) in zip(analysis.variables, analysis.units, analysis.bounds):
            self.add_input(name, val=0.5 * (lower + upper), units=openmdao_units(unit))
        for name, column, unit in COUPLED_OUTPUTS:
            self.add_output(name, val=0.0, units=unit, desc=column)
        self.add_output("g", val=np.zeros(len(self._g)), desc=", ".join(columns[k] for k in self._g))
        self.add_output("objectives", val=np.zeros(len(self._obj)), desc=", ".join(columns[k] for k in self._obj))
        self.add_output("feasible", val=0.0)
        self.declare_partials("*", "*", method="fd")

    def compute(self, inputs: Any, outputs: Any) -> None:
        x = np.array([[float(inputs[name][0]) for name in self._analysis.variables]])
        row = self._analysis.evaluate_batch(x)[0]
        if row[0] == lvmdo.REJECTED:
            raise om.AnalysisError(f"lvmdo rejected the design {x[0].tolist()}")
        for name, column, _ in COUPLED_OUTPUTS:
            outputs[name] = row[self._column[column]]
        outputs["g"] = row[self._g]
        outputs["objectives"] = row[self._obj]
        outputs["feasible"] = 1.0 if row[0] == lvmdo.FEASIBLE else 0.0
