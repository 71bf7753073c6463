"""The OpenMDAO components: the same numbers as the package's functions,
units declared, a DOE recorded by OpenMDAO's case recorder, and the
examples run."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

om = pytest.importorskip("openmdao.api", reason="the OpenMDAO components need openmdao (pip install lvmdo[openmdao])")

import lvmdo  # noqa: E402
from lvmdo.openmdao import AtmosphereComp, CoupledComp, GravityComp, PropulsionComp, ThermoComp  # noqa: E402

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run_component(comp, **inputs):
    p = om.Problem(reports=False)
    p.model.add_subsystem("c", comp, promotes=["*"])
    p.setup()
    for k, v in inputs.items():
        p.set_val(k, v)
    p.run_model()
    return p


def test_discipline_components_give_the_package_numbers():
    z = np.array([0.0, 11e3, 40e3])
    p = run_component(AtmosphereComp(n=3), altitude=z)
    assert np.array_equal(p.get_val("density"), lvmdo.atmosphere(z)["density_kg_m3"])
    # Units convert: 11 km given in km.
    p = run_component(AtmosphereComp(n=1))
    p.set_val("altitude", 11.0, units="km")
    p.run_model()
    assert p.get_val("temperature")[0] == lvmdo.atmosphere(11e3)["temperature_k"]
    p = run_component(GravityComp(), latitude=0.0, longitude=0.0, altitude=0.0)
    assert p.get_val("g")[0] == lvmdo.gravity(0.0, 0.0, 0.0)["magnitude_m_s2"]
    p = run_component(ThermoComp(), of=2.5, pc=4.0e6, eps=10.0)
    assert p.get_val("isp_vac")[0] == lvmdo.thermo(of=2.5, pc_pa=4.0e6, eps=10.0)["isp_vac_s"]
    p = run_component(PropulsionComp(), t_burn=40.0)
    assert p.get_val("stage_mass")[0] == lvmdo.size_motor(lvmdo.HybridDesign(t_burn_s=40.0))["stage_mass_kg"]


def test_a_motor_that_cannot_exist_is_an_openmdao_analysis_error():
    with pytest.raises(om.AnalysisError, match="cannot exist"):
        run_component(PropulsionComp(), expansion_ratio=1000.0)


def test_a_recorded_doe_over_the_design_box_equals_evaluate_batch(tmp_path):
    analysis = lvmdo.CoupledAnalysis.minotaur_i()
    p = om.Problem(reports=False)
    p.model.add_subsystem("lv", CoupledComp(analysis=analysis), promotes=["*"])
    for name, (lower, upper) in zip(analysis.variables, analysis.bounds):
        p.model.add_design_var(name, lower=lower, upper=upper)
    p.model.add_objective("it_over_w0", scaler=-1.0)
    p.model.add_constraint("g", upper=0.0)
    p.driver = om.DOEDriver(om.UniformGenerator(num_samples=3, seed=5))
    p.driver.recording_options["includes"] = ["*"]
    p.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cases.sql")))
    p.setup()
    p.run_driver()
    p.cleanup()
    cases = om.CaseReader(str(tmp_path / "cases.sql")).get_cases("driver")
    assert len(cases) == 3
    x = np.array([[c.get_val(name)[0] for name in analysis.variables] for c in cases])
    y = analysis.evaluate_batch(x)
    altitude = analysis.columns.index("out_altitude_m")
    for case, row in zip(cases, y):
        assert case.get_val("altitude", units="m")[0] == row[altitude]
        assert case.get_val("feasible")[0] == (1.0 if row[0] == lvmdo.FEASIBLE else 0.0)


def test_the_examples_run(tmp_path):
    subprocess.run([sys.executable, str(EXAMPLES / "size_and_fly.py"), str(tmp_path)], check=True, capture_output=True)
    pytest.importorskip("pydoe", reason="the Latin hypercube of the DOE example needs pydoe (openmdao[doe])")
    r = subprocess.run(
        [sys.executable, str(EXAMPLES / "openmdao_doe.py"), "4", "3", str(tmp_path)],
        check=True, capture_output=True, text=True,
    )
    assert "DOE: 4 cases recorded" in r.stdout
    assert (tmp_path / "opt_cases.sql").exists()
