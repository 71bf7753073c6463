"""The single disciplines from Python: against published tables and closed
forms (independent of lvmdo), and against the command line, bit for bit."""

import math
from pathlib import Path

import numpy as np
import pytest

import lvmdo
from conftest import normalised

_trapezoid = getattr(np, "trapezoid", None) or np.trapz  # numpy >= 2 renamed it


def test_the_installed_package_is_tested_not_the_source_tree():
    here = Path(__file__).resolve().parents[1]
    assert here not in Path(lvmdo.__file__).resolve().parents, lvmdo.__file__


# U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), Table I, at geometric
# altitude Z: T (K), p (Pa), rho (kg/m^3), five significant digits.
US1976_TABLE_I = [
    (0.0, 288.150, 1.01325e5, 1.2250),
    (11000.0, 216.774, 2.26999e4, 3.6480e-1),
    (20000.0, 216.650, 5.52929e3, 8.8910e-2),
    (50000.0, 270.650, 7.97790e1, 1.0269e-3),
    (86000.0, 186.87, 3.7338e-1, 6.958e-6),
]


def test_atmosphere_matches_the_published_table():
    z = np.array([row[0] for row in US1976_TABLE_I])
    a = lvmdo.atmosphere(z)
    for k, (_, t, p, rho) in enumerate(US1976_TABLE_I):
        assert a["temperature_k"][k] == pytest.approx(t, rel=2e-5)
        assert a["pressure_pa"][k] == pytest.approx(p, rel=2e-4)
        assert a["density_kg_m3"][k] == pytest.approx(rho, rel=2e-4)


def test_atmosphere_keeps_the_input_shape_and_gives_floats_for_scalars():
    a = lvmdo.atmosphere(11000.0)
    assert isinstance(a["temperature_k"], float)
    grid = lvmdo.atmosphere(np.linspace(0.0, 100e3, 12).reshape(3, 4))
    assert grid["pressure_pa"].shape == (3, 4)
    # Above 86 km the standard defines no speed of sound or viscosity.
    high = lvmdo.atmosphere([80e3, 90e3])
    assert math.isfinite(high["speed_of_sound_m_s"][0])
    assert math.isnan(high["speed_of_sound_m_s"][1])


def test_atmosphere_equals_the_command_line(cli):
    km = [0, 11, 20, 32, 47, 51, 71, 86, 100, 150, 500, 1000]
    rows = cli("atmosphere", "--json", "--altitude-km", ",".join(map(str, km)))
    a = lvmdo.atmosphere(np.array(km, dtype=float) * 1000.0)
    for k, row in enumerate(rows):
        ours = normalised({key: float(a[key][k]) for key in row})
        assert ours == row


@pytest.mark.parametrize(
    "value, words",
    [([0.0, float("nan")], "altitude_m[1] = NaN"), ([2.0e6], "altitude_m[0] = 2000000"), ("high", "altitude_m")],
)
def test_atmosphere_rejects_bad_input_naming_it(value, words):
    with pytest.raises(ValueError, match=words.replace("[", r"\[").replace("]", r"\]")):
        lvmdo.atmosphere(value)


def test_gravity_at_the_equator_is_the_closed_form():
    # Point mass + J2 on the equator (phi = 0) at radius r = a: the radial
    # acceleration is GM/a^2 (1 + 3/2 J2), no other component (WGS 84 GM and
    # a; J2 = -sqrt(5) C20 with the WGS 84 ellipsoid's normalised
    # C20 = -0.484166774985e-3, NIMA TR8350.2 Table 3.1).
    gm, a = 3.986004418e14, 6378137.0
    j2 = 0.484166774985e-3 * math.sqrt(5.0)
    g = lvmdo.gravity(0.0, 0.0, 0.0)
    assert g["magnitude_m_s2"] == pytest.approx(gm / a**2 * (1.0 + 1.5 * j2), rel=1e-9)
    assert g["ned_m_s2"][2] == pytest.approx(g["magnitude_m_s2"], rel=1e-12)
    point = lvmdo.gravity(0.0, 0.0, 0.0, point_mass=True)
    assert point["magnitude_m_s2"] == pytest.approx(gm / a**2, rel=1e-12)


def test_gravity_broadcasts_and_equals_the_command_line(cli):
    lat = np.array([-45.0, 0.0, 34.58, 90.0])
    g = lvmdo.gravity(lat, -120.63, 1000.0)
    assert g["magnitude_m_s2"].shape == (4,)
    assert g["ned_m_s2"].shape == (4, 3)
    for k, phi in enumerate(lat):
        row = cli("gravity", "--json", f"--lat-deg={phi}", "--lon-deg=-120.63", "--alt-km=1")
        ours = {key: (g[key] if isinstance(g[key], str) else g[key][k].tolist()) for key in row}
        assert ours == row


def test_gravity_rejects_bad_input_naming_it():
    with pytest.raises(ValueError, match=r"lat_deg\[0\] = 91 is outside"):
        lvmdo.gravity(91.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="broadcast"):
        lvmdo.gravity([0.0, 1.0], [0.0, 1.0, 2.0], 0.0)


def test_thermo_equals_the_command_line(cli):
    for shifting in (False, True):
        args = ["thermo", "--json", "--of", "2.2", "--pc-mpa", "3", "--eps", "9"] + (["--shifting"] if shifting else [])
        assert lvmdo.thermo("LOX", "HTPB", 2.2, 3.0e6, 9.0, shifting) == cli(*args)


def test_thermo_rejects_bad_input_naming_it():
    with pytest.raises(ValueError, match="of = -1"):
        lvmdo.thermo(of=-1.0)
    with pytest.raises(ValueError, match="fuel: unknown propellant"):
        lvmdo.thermo(fuel="XX")
    with pytest.raises(ValueError, match=r"pc_pa = 10: the chamber pressure must be in \[1000, 10000000000\] Pa"):
        lvmdo.thermo(pc_pa=10.0)
    with pytest.raises(ValueError, match="pc_pa = NaN"):
        lvmdo.thermo(pc_pa=float("nan"))


def test_hybrid_design_defaults_to_design_20245_and_checks_its_values():
    d = lvmdo.HybridDesign()
    assert (d.t_burn_s, d.p1_pa, d.mixture_ratio, d.expansion_ratio, d.d_throat_m) == pytest.approx(
        (36.65, 2.678e6, 2.765, 8.55, 0.095)
    )
    assert lvmdo.HybridDesign(t_burn_s=40.0) == lvmdo.HybridDesign(t_burn_s=40.0)
    with pytest.raises(ValueError, match="t_burn_s = NaN"):
        lvmdo.HybridDesign(t_burn_s=float("nan"))
    with pytest.raises(ValueError, match="d_throat_m = -0.1"):
        lvmdo.HybridDesign(d_throat_m=-0.1)


def test_size_motor_equals_the_command_line_and_its_curves_conserve_impulse(cli):
    m = lvmdo.size_motor(lvmdo.HybridDesign(t_burn_s=40.0), hardware="modern")
    row = cli("motor", "--json", "--t-burn-s", "40", "--hardware", "modern")
    curve, ballistics = m.pop("curve"), m.pop("ballistics")
    assert normalised(m) == row
    # The thrust curve integrates to the total impulse it reports, and the
    # flow to the propellant (trapezoids on the sizing's own grid).
    t = curve["time_s"]
    assert _trapezoid(curve["thrust_vac_n"], t) == pytest.approx(m["total_impulse_ns"], rel=2e-3)
    assert _trapezoid(curve["mass_flow_kg_s"], t) == pytest.approx(m["propellant_mass_kg"], rel=2e-3)
    assert ballistics["chamber_pressure_pa"][0] == pytest.approx(m["design"]["p1_pa"], rel=1e-6)


def test_a_motor_that_cannot_exist_raises_design_error():
    with pytest.raises(lvmdo.DesignError, match="cannot exist"):
        lvmdo.size_motor(lvmdo.HybridDesign(expansion_ratio=1000.0))
    assert issubclass(lvmdo.DesignError, lvmdo.AnalysisError)
    with pytest.raises(ValueError, match="unknown fuel"):
        lvmdo.size_motor(fuel="wood")
    with pytest.raises(ValueError, match="unknown hardware preset"):
        lvmdo.size_motor(hardware="nope")
